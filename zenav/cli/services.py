"""``zenav run|up|router``: the services, one in this process or a profile's supervised.

The services code is imported only when a command runs, so ``zenav --help`` stays free of Zenoh
and numba.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO, TYPE_CHECKING, Annotated

import typer

from zenav.cli.common import EXIT_BAD_INPUT, fail, robot_name
from zenav.cli.session import (
    DEFAULT_ENDPOINT,
    CredentialsOption,
    ZenohConfigOption,
    checked,
    connected_to,
    opened,
)

if TYPE_CHECKING:
    from zenav.messages.keys import RobotKeys
    from zenav.replay.recorder import Recorder
    from zenav.services.client import Progress
    from zenav.services.config import ServicesConfig
    from zenav.services.launch import Profile
    from zenav.services.supervisor import Supervisor
    from zenav.services.transport import Session
    from zenav.sim.scenario import Scenario

ConfigOption = Annotated[
    Path | None, typer.Option("--config", help="services config YAML (sections per service)")
]
ScenarioOption = Annotated[
    Path | None, typer.Option("--scenario", help="a scenario: the simulated world, map and robot")
]
RobotOption = Annotated[
    str | None,
    typer.Option("--robot", help="robot namespace [default: robot]", callback=robot_name),
]
RecordOption = Annotated[
    Path | None, typer.Option("--record", help="record the robot's keys to this MCAP file")
]
BackendOption = Annotated[
    str | None,
    typer.Option(help="robot bridge: sim | ros2-rmw-zenoh | ros2-zenoh-bridge [default: config]"),
]
RobotConnectOption = Annotated[
    str | None,
    typer.Option(help="the ROS 2 robot's Zenoh endpoint, e.g. rmw_zenoh's tcp/127.0.0.1:7447"),
]


def services_config(path: Path | None, **overrides: object) -> ServicesConfig:
    """The config at ``path`` with the command line's overrides; a bad one is a one-line error."""
    from zenav.services.config import Backend, ConfigError, load_config
    from zenav.services.launch import with_overrides
    from zenav.sim.scenario import ScenarioError, load_scenario

    backend = overrides.get("backend")
    if backend is not None and backend not in set(Backend):
        fail(f"backend: unknown backend {backend!r}; use one of {', '.join(Backend)}")
    if backend is not None:
        overrides["backend"] = Backend(str(backend))
    try:
        config = with_overrides(load_config(path), **overrides)
        if overrides.get("robot_connect") and config.robot_bridge.backend is Backend.SIM:
            fail("robot-connect: the simulator (backend sim) has no endpoint of its own; give "
                 "--backend ros2-rmw-zenoh or ros2-zenoh-bridge for a ROS 2 robot, or drop "
                 "--robot-connect")  # fmt: skip
        given = {"scenario": "--scenario" if overrides.get("scenario") else f"{path}: scenario",
                 "map.file": f"{path}: map.file"}  # fmt: skip
        for key, named in (("scenario", config.scenario), ("map.file", config.map.file)):
            if named and not Path(named).is_file():
                fail(f"{given[key]}: no such file, {named}; fix the path (a config's paths are "
                     "relative to it)")  # fmt: skip
        # a bad scenario or local planner section is a one-line error here, not a failing
        # handler in local-apf once the map arrives
        scenario = load_scenario(config.scenario) if config.scenario else None
        check_local_planner(config, path, scenario)
    except (ConfigError, ScenarioError) as error:
        fail(str(error))
    except ValueError as error:
        fail(f"{path or 'config'}: {error}; fix the value")
    return config


def check_speed(speed: float | None, lockstep: bool) -> None:
    """Fail with one line unless ``--speed`` is > 0 and at most ``MAX_SIM_SPEED``, and not given
    with ``--lockstep``."""
    from zenav.services.config import MAX_SIM_SPEED

    if speed is not None and lockstep:
        fail("speed: --speed and --lockstep exclude each other; pick one")
    if speed is not None and not 0.0 < speed <= MAX_SIM_SPEED:
        fail(
            f"speed: must be > 0 and at most {MAX_SIM_SPEED:g}, got {speed}: faster, the services "
            "fall behind the simulated clock; use --lockstep to run as fast as they answer"
        )


def check_local_planner(
    config: ServicesConfig, path: Path | None, scenario: Scenario | None
) -> None:
    """Raise :class:`~zenav.sim.scenario.ScenarioError` naming the file and the key if the
    config's ``local_apf.planner`` section, or the ``scenario``'s ``planner:`` mapping, would
    not build the hybrid's local planner (``scenario`` None: the config's robot)."""
    import dataclasses

    from zenav.choices import PlannerName
    from zenav.services.controller import robot_scenario
    from zenav.sim.runner import local_params, route_setup

    base = scenario or robot_scenario(config)
    named = dataclasses.replace(base, source=path or Path("config"))
    local_params(PlannerName.HYBRID, named, config.local_apf.planner, field="local_apf.planner")
    if scenario is not None:
        local_params(PlannerName.HYBRID, scenario, route_setup(scenario).local)


def run(
    service: Annotated[str, typer.Argument(help="map | global-planner | local-apf | robot-bridge")],
    config_path: ConfigOption = None,
    scenario: ScenarioOption = None,
    robot: RobotOption = None,
    connect: Annotated[
        list[str] | None, typer.Option(help="Zenoh endpoint to connect to (again: another)")
    ] = None,
    listen: Annotated[str | None, typer.Option(help="Zenoh endpoint to listen on")] = None,
    speed: Annotated[float | None, typer.Option(help="simulated s per wall s (sim bridge)")] = None,
    lockstep: Annotated[bool, typer.Option(help="step the simulator on each cmd_vel")] = False,
    backend: BackendOption = None,
    robot_connect: RobotConnectOption = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
    fleet: Annotated[bool, typer.Option(help="map, global-planner: serve every robot")] = False,
) -> None:
    """Run one service in this process until Ctrl-C or SIGTERM."""
    from zenav.mapio import MapError
    from zenav.params import ParamError
    from zenav.services.config import ConfigError
    from zenav.services.launch import Service, run_service
    from zenav.services.transport import SessionError, TransportConfigError
    from zenav.sim.scenario import ScenarioError

    try:
        chosen = Service(service)
    except ValueError:
        fail(f"service: unknown service {service!r}; use one of {', '.join(Service)}")
    check_speed(speed, lockstep)
    config = services_config(
        config_path,
        scenario=scenario,
        robot_name=robot,
        connect=connect or None,
        listen=[listen] if listen else None,
        speed=speed,
        lockstep=lockstep or None,
        backend=backend,
        robot_connect=[robot_connect] if robot_connect else None,
        config_file=zenoh_config,
        credentials=credentials,
        fleet=fleet or None,
    )
    try:
        code = run_service(chosen, config)
    except (ConfigError, ScenarioError, TransportConfigError, MapError) as error:
        fail(str(error))
    except ParamError as error:  # a value of the config's robot or planner sections
        fail(f"{config_path or 'config'}: {error}; fix the value")
    except SessionError as error:  # a client whose router is not up yet: zenav up restarts it
        fail(str(error), 1)
    raise typer.Exit(code)


def up(
    profile: Annotated[str, typer.Option(help="all | laptop | robot")] = "all",
    scenario: ScenarioOption = None,
    config_path: ConfigOption = None,
    robot: RobotOption = None,
    speed: Annotated[float | None, typer.Option(help="simulated s per wall s")] = None,
    lockstep: Annotated[bool, typer.Option(help="step the simulator on each cmd_vel")] = False,
    listen: Annotated[
        str, typer.Option(help="Zenoh endpoint the services are reached at", show_default=True)
    ] = DEFAULT_ENDPOINT,
    record: RecordOption = None,
    backend: BackendOption = None,
    robot_connect: RobotConnectOption = None,
    connect: Annotated[
        str | None,
        typer.Option(help="another machine's router to connect to [default: the config's]"),
    ] = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
) -> None:
    """Start a profile's services as supervised processes; Ctrl-C stops them all."""
    from zenav.services.launch import Profile

    try:
        chosen = Profile(profile)
    except ValueError:
        fail(f"profile: unknown profile {profile!r}; use one of {', '.join(Profile)}")
    config = services_config(
        config_path,
        scenario=scenario,
        robot_name=robot,
        backend=backend,
        robot_connect=[robot_connect] if robot_connect else None,
        connect=[connect] if connect else None,
        config_file=zenoh_config,
        credentials=credentials,
    )

    def say(line: str) -> None:
        typer.echo(f"zenav up: {line}")

    robot_side = {"--backend": backend, "--robot-connect": robot_connect}
    launch = launched(chosen, config, config_path, listen, speed=speed, lockstep=lockstep, say=say,
                      robot_side=robot_side)  # fmt: skip
    with launch as (supervisor, session, where), recording(session, record, config.robot_name):
        typer.echo(f"zenav up: {chosen.value} profile, robot {config.robot_name!r}, {where}")
        code = supervisor.run()
    if code:
        raise typer.Exit(code)


@contextmanager
def launched(
    profile: Profile,
    config: ServicesConfig,
    config_path: Path | None,
    listen: str,
    *,
    speed: float | None,
    lockstep: bool,
    say: Callable[[str], None],
    output: IO[bytes] | None = None,
    robot_side: dict[str, str | None] | None = None,
) -> Iterator[tuple[Supervisor, Session, str]]:
    """A supervisor of ``profile``'s services (each a ``zenav run`` process), not yet started,
    with this machine's rendezvous open for the block, and where it is (for the status line).

    The rendezvous is a Zenoh router listening at ``listen``, connected to the config's
    ``zenoh.connect`` endpoints (another machine's router: see deploy/), and every service
    connects to it; with ``zenoh.mode: client`` (deploy/secure/) there is none, and the
    rendezvous and the services are all clients of the router at ``zenoh.connect``. ``say``
    prints the status lines, ``output`` takes the services' own (None: the terminal),
    ``robot_side`` holds the robot bridge's flags (``--backend``, ``--robot-connect``). The
    kernels are compiled first (:func:`~zenav.services.launch.warm_once`)."""
    import msgspec

    from zenav.services.launch import PROFILES, service_commands, warm_once
    from zenav.services.supervisor import Supervisor
    from zenav.services.transport import Mode, resolve

    check_speed(speed, lockstep)
    flags = ["--robot", config.robot_name]
    zenoh = config.zenoh
    for flag, value in (
        ("--config", config_path),
        ("--scenario", config.scenario),
        ("--zenoh-config", zenoh.config_file),
        ("--credentials", zenoh.credentials),
        *(robot_side or {}).items(),
    ):
        if value is not None:
            flags += [flag, str(value)]
    if speed is not None:
        flags += ["--speed", repr(speed)]
    if lockstep:
        flags += ["--lockstep"]
    names = [s.value for s in PROFILES[profile]]
    if resolve(zenoh).mode is Mode.CLIENT:
        rendezvous, identity = zenoh, "cli"
        router = [arg for e in resolve(zenoh).connect or [] for arg in ("--connect", e)]
        commands = {name: ["run", name, *router, *flags] for name in names}
        where = f"clients of {connected_to(zenoh)}"
    else:
        rendezvous = msgspec.structs.replace(zenoh, mode=Mode.ROUTER, listen=[listen])
        identity = "router"
        commands = service_commands(names, listen, flags)
        uplink = connected_to(rendezvous)
        where = f"at {listen}" + (f", connected to {uplink}" if uplink else "")
    checked(rendezvous, identity)
    warm_once(names, say)
    session = opened(rendezvous, EXIT_BAD_INPUT, identity)
    try:
        yield Supervisor(commands, say, output), session, where
    finally:
        session.close()


@contextmanager
def recording(session: Session, path: Path | None, robot: str) -> Iterator[Recorder | None]:
    """Record ``robot``'s keys from ``session`` to ``path`` for the block (None: nothing); the
    block gets the recorder (see :func:`recorded_to_end`)."""
    if path is None:
        yield None
        return
    from zenav.replay.recorder import Recorder
    from zenav.replay.recording import RecordingWriter

    try:
        writer = RecordingWriter(path, views=True)
    except OSError as error:
        fail(f"{path}: file: cannot write it ({error.strerror}); fix the path")
    recorder = Recorder(session, writer, robot)
    try:
        yield recorder
    finally:
        recorder.close()


END_WAIT_S = 2.0
"""How long a recording waits for a goal's last status and ground truth once the client has them."""


def recorded_to_end(recorder: Recorder | None, progress: Progress, keys: RobotKeys) -> None:
    """Let ``recorder`` (None: no recording) write the goal's end before it closes: the status
    that ended it and the ground truth at that instant."""
    status = progress.status
    if recorder is not None and status is not None:
        end = status.header.stamp
        recorder.wait_written({keys.status: end, keys.truth: end}, END_WAIT_S)


def router(
    listen: Annotated[
        str | None,
        typer.Option(
            help="endpoint to listen on [default: the --zenoh-config file's, else tcp/0.0.0.0:7447]"
        ),
    ] = None,
    connect: Annotated[
        str | None, typer.Option(help="another router to connect to (the other machine's)")
    ] = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
) -> None:
    """Run a Zenoh router (for a robot and a laptop on one network) until Ctrl-C."""
    import threading

    from zenav.services.signals import stop_on_signals
    from zenav.services.transport import Mode, ZenohSettings, resolve

    settings = ZenohSettings(
        mode=Mode.ROUTER,
        connect=[connect] if connect else None,
        listen=[listen] if listen else None,
        config_file=str(zenoh_config) if zenoh_config else None,
        credentials=str(credentials) if credentials else None,
    )
    checked(settings, "router")
    stop = threading.Event()
    stop_on_signals(stop.set)
    session = opened(settings, EXIT_BAD_INPUT, "router")
    endpoints = ", ".join(resolve(settings).listen or [])  # the file's, where it names them
    typer.echo(f"zenav router: listening at {endpoints}")
    try:
        stop.wait()
    finally:
        session.close()
