"""Which services exist, which run together, and how one is started in its own process.

``zenav run <service>`` calls :func:`run_service`; ``zenav up`` starts a profile's services, each
through ``zenav run``, under a :class:`~zenav.services.supervisor.Supervisor`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from enum import StrEnum
from pathlib import Path

import msgspec

from zenav.services.config import ConfigError, ServicesConfig
from zenav.services.node import Node
from zenav.sim.scenario import Scenario, load_scenario
from zenav.sim.warmup import warm_up


class Service(StrEnum):
    """zenav's services."""

    MAP = "map"
    GLOBAL_PLANNER = "global-planner"
    LOCAL_APF = "local-apf"
    ROBOT_BRIDGE = "robot-bridge"


class Profile(StrEnum):
    """Which services run on this machine: all of them, a laptop's or a robot's share."""

    ALL = "all"
    LAPTOP = "laptop"
    ROBOT = "robot"


PROFILES: dict[Profile, tuple[Service, ...]] = {
    Profile.ALL: tuple(Service),
    Profile.LAPTOP: (Service.MAP, Service.GLOBAL_PLANNER),
    Profile.ROBOT: (Service.LOCAL_APF, Service.ROBOT_BRIDGE),
}
"""The robot keeps the controller and the deadman: a dropped link never leaves it without one."""


def scenario_of(config: ServicesConfig) -> Scenario | None:
    """The config's scenario, loaded (None without one)."""
    return load_scenario(config.scenario) if config.scenario else None


def map_path(config: ServicesConfig, scenario: Scenario | None) -> Path:
    """The map file the services use: the config's, else the scenario's."""
    if config.map.file:
        return Path(config.map.file)
    if scenario is not None:
        return scenario.map_path
    raise ConfigError("config: map.file: no map; name a map file or a scenario")


def _map(node: Node, config: ServicesConfig, scenario: Scenario | None) -> object:
    from zenav.services.map_server import MapServer

    return MapServer(node, map_path(config, scenario), shared=config.fleet)


def _global_planner(node: Node, config: ServicesConfig, scenario: Scenario | None) -> object:
    from zenav.services.planner_server import PlannerServer

    return PlannerServer(node, config, scenario)


def _local_apf(node: Node, config: ServicesConfig, scenario: Scenario | None) -> object:
    from zenav.services.controller import Controller

    return Controller(node, config, scenario)


def _robot_bridge(node: Node, config: ServicesConfig, scenario: Scenario | None) -> object:
    from zenav.services.config import Backend

    if config.robot_bridge.backend is not Backend.SIM:
        from zenav.services.ros2_robot import Ros2Robot

        return Ros2Robot(node, config.robot_bridge)
    from zenav.services.robot_bridge import RobotBridge
    from zenav.services.sim_robot import SimRobot

    if scenario is None:
        raise ConfigError("config: scenario: the sim backend needs a scenario (its world)")
    return RobotBridge(node, SimRobot(scenario), config.robot_bridge)


BUILDERS: dict[Service, Callable[[Node, ServicesConfig, Scenario | None], object]] = {
    Service.MAP: _map,
    Service.GLOBAL_PLANNER: _global_planner,
    Service.LOCAL_APF: _local_apf,
    Service.ROBOT_BRIDGE: _robot_bridge,
}


WARMED = (Service.GLOBAL_PLANNER, Service.LOCAL_APF, Service.ROBOT_BRIDGE)
"""The services whose numba kernels are compiled before they go live (:func:`warm_up`)."""


def run_service(service: Service, config: ServicesConfig) -> int:
    """Run ``service`` until SIGINT or SIGTERM; its exit code. Bad config raises
    :class:`ConfigError` (or the scenario's :class:`~zenav.sim.scenario.ScenarioError`) before
    any session is opened, and a warmed service compiles its kernels first."""
    scenario = scenario_of(config)
    warm = warm_up() if service in WARMED else None
    node = Node(service.value, config.robot_name, config.zenoh)
    if warm is not None:
        node.log.info("warmed_up", seconds=round(warm, 3))
    try:
        BUILDERS[service](node, config, scenario)
    except BaseException:
        node.close()
        raise
    return node.run()


def service_commands(
    services: Iterable[str], connect: str, flags: Sequence[str]
) -> dict[str, list[str]]:
    """Each service's ``zenav run`` arguments, connecting to ``connect``, with ``flags``
    (``--scenario F``, ``--robot R``, ``--lockstep``...)."""
    return {name: ["run", name, "--connect", connect, *flags] for name in services}


def warm_once(services: Iterable[str], say: Callable[[str], None]) -> None:
    """Compile the kernels here, once, into numba's cache, if any of ``services`` warms up: the
    services then load them in well under a second, where compiling them side by side on a fresh
    machine takes minutes."""
    if any(Service(name) in WARMED for name in services):
        say("compiling the kernels once for all services (a minute on a first run)")
        say(f"kernels ready in {warm_up():.1f} s")


def with_overrides(config: ServicesConfig, **changes: object) -> ServicesConfig:
    """``config`` with the command line's options applied (None leaves a field as it is)."""
    given = {k: v for k, v in changes.items() if v is not None}
    bridge: dict[str, object] = {
        k: given.pop(k) for k in ("speed", "lockstep", "backend") if k in given
    }
    if "robot_connect" in given:  # the ROS 2 robot's endpoints
        ros2 = config.robot_bridge.ros2
        bridge["ros2"] = msgspec.structs.replace(ros2, connect=given.pop("robot_connect"))
    zenoh: dict[str, object] = {k: given.pop(k) for k in ("connect", "listen") if k in given}
    zenoh |= {
        k: str(Path(str(given.pop(k))).resolve())
        for k in ("config_file", "credentials")
        if k in given
    }
    if "scenario" in given:
        given["scenario"] = str(Path(str(given["scenario"])).resolve())
    config = msgspec.structs.replace(config, **given)
    if bridge:
        config = msgspec.structs.replace(
            config, robot_bridge=msgspec.structs.replace(config.robot_bridge, **bridge)
        )
    if zenoh:
        config = msgspec.structs.replace(
            config, zenoh=msgspec.structs.replace(config.zenoh, **zenoh)
        )
    return config
