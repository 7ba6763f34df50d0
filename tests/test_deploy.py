"""deploy/: the Zenoh configs as shipped, and a robot and a laptop as two Zenoh machines.

The two-machine test runs the laptop's router, ``zenav up --profile laptop`` and ``zenav up
--profile robot`` as processes on this host, with the shipped configs, each machine on free
loopback ports of its own and multicast off, the two linked only through the laptop's router;
a mission sent from the laptop's side drives the robot's side to its goal.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable
from importlib.metadata import version
from pathlib import Path
from typing import Any

import pytest
import zenoh
from helpers.machines import DEPLOY, crossing_links, two_machines
from helpers.zenoh_net import REPO, eventually, run_zenav, zenav_process

from zenav.messages import Header, Health, encode
from zenav.messages.keys import RobotKeys
from zenav.services.client import Client
from zenav.services.config import load_config
from zenav.services.launch import PROFILES, Profile
from zenav.services.transport import (
    ZenohSettings,
    free_loopback_endpoint,
    open_session,
    zenoh_config,
)
from zenav.sim.scenario import load_scenario

ZENOH_CONFIGS = sorted((DEPLOY / "zenoh").glob("*.json5"))


def test_the_demo_config_file_is_the_one_zenav_builds() -> None:
    """deploy/zenoh/demo.json5 says, key for key, what zenav's defaults make in code."""
    shipped = zenoh.Config.from_file(str(DEPLOY / "zenoh" / "demo.json5"))
    assert json.loads(str(shipped)) == json.loads(str(zenoh_config(ZenohSettings())))


@pytest.mark.parametrize("path", ZENOH_CONFIGS, ids=lambda p: p.name)
def test_every_shipped_zenoh_config_is_valid_and_keeps_multicast_off(path: Path) -> None:
    config = zenoh.Config.from_file(str(path))  # Zenoh refuses an unknown key
    assert json.loads(config.get_json("scouting/multicast/enabled")) is False


@pytest.mark.parametrize("side", ["robot", "laptop"])
def test_a_sides_config_names_its_zenoh_file_and_the_demo_world(side: str) -> None:
    config = load_config(DEPLOY / f"{side}.yaml")
    assert config.zenoh.config_file == str(DEPLOY / "zenoh" / f"{side}.json5")
    assert config.scenario == str(REPO / "scenarios" / "demo" / "office_doorway.yaml")


def test_the_robot_and_the_laptop_drive_a_mission_across_one_link(
    zenav_sim: Callable[[Path], dict[str, Any]],
) -> None:
    """Lockstep across the two machines: the goal, sent on the laptop's side, reaches the
    robot's local-apf through the one link, and the run is ``zenav sim``'s."""
    scenario = REPO / "scenarios" / "demo" / "office_doorway.yaml"
    sim = zenav_sim(scenario)
    spec = load_scenario(scenario)
    with two_machines("--lockstep") as net:
        x, y = spec.goal
        tolerance = str(spec.goal_tolerance)
        done = run_zenav("goal", str(x), str(y), "--tolerance", tolerance, "--wait", "--json",
                         "--zenoh-config", str(DEPLOY / "zenoh" / "laptop.json5"),
                         "--connect", net.router)  # fmt: skip
        crossing = crossing_links(net)
        shown = run_zenav("status", "--json", "--connect", net.robot)
    result = json.loads(done.stdout)
    assert done.returncode == 0 and result["outcome"] == "reached", done.stdout + done.stderr
    assert (result["time_s"], result["path_length_m"]) == (sim["time_s"], sim["path_length_m"])
    # the robot's one connection off board: its zenav up's to the laptop's router; the
    # laptop's sessions are all clients of that router, and none reaches the robot
    router_port = int(net.router.rsplit(":", 1)[1])
    off_board = {(side, pid, port) for side, pid, port in crossing if side == "robot"}
    assert off_board == {("robot", net.processes["robot"].process.pid, router_port)}, crossing
    laptop = net.side_pids()["laptop"]
    assert {port for side, _, port in crossing if side == "laptop"} == {router_port}, crossing
    assert {pid for side, pid, _ in crossing if side == "laptop"} == laptop, crossing
    # each side's zenav up started exactly its profile's services, the live ones
    for side in ("robot", "laptop"):
        started = re.findall(r"zenav up: ([a-z-]+): started \(pid (\d+)\)",
                             net.processes[side].output())  # fmt: skip
        expected = {s.value: net.pids[s.value] for s in PROFILES[Profile(side)]}
        assert {name: int(pid) for name, pid in started} == expected, side
    report = json.loads(shown.stdout)
    assert sorted(s["service"] for s in report["services"]) == sorted(
        s.value for s in PROFILES[Profile.ALL]
    )
    assert not report["versions_differ"]


def test_status_warns_when_one_robots_services_run_different_versions() -> None:
    """A real map service and, beside it, a service of the same robot that reports another
    zenav version in its Health: ``zenav status`` names the robot, the versions and who runs
    which; another robot's services are not compared with them."""
    endpoint = free_loopback_endpoint()
    scenario = REPO / "scenarios" / "demo" / "office_doorway.yaml"
    session = open_session(ZenohSettings(connect=[], listen=[endpoint]))
    keys = RobotKeys("robot")
    with zenav_process(["run", "map", "--scenario", str(scenario), "--connect", endpoint]) as up:
        mine = session.liveliness().declare_token(keys.health("global-planner"))
        old = Health(header=Header(stamp=0), service="global-planner", robot="robot", pid=1,
                     zenav_version="0.0.9", zenoh_version="1.10.2", uptime_s=1.0)  # fmt: skip
        answer = session.declare_queryable(
            keys.health("global-planner"), lambda q: q.reply(q.key_expr, encode(old))
        )
        with Client.connect(ZenohSettings(connect=[endpoint]), "robot") as client:
            assert eventually(lambda: len(client.live_services()) == 2, 60.0), up.output()
        shown = run_zenav("status", "--connect", endpoint)
        report = json.loads(run_zenav("status", "--json", "--connect", endpoint).stdout)
        answer.undeclare()
        mine.undeclare()
    session.close()
    assert shown.returncode == 0, shown.stderr
    assert "robot/global-planner: ok, pid 1, up 1 s" in shown.stdout
    assert (
        "zenav status: warning: robot 'robot' runs different versions: zenav 0.0.9 zenoh 1.10.2 "
        f"(global-planner); zenav {version('zenav')} zenoh {version('eclipse-zenoh')} (map)"
    ) in shown.stderr
    assert report["versions_differ"] and len(report["warnings"]) == 1


def test_status_warns_of_a_service_running_twice_for_one_robot() -> None:
    """Two local-apf services of one robot both take its goals and command it."""
    from zenav.cli.goals import duplicate_warnings

    def health(service: str, robot: str, pid: int) -> Health:
        return Health(header=Header(stamp=0), service=service, robot=robot, pid=pid,
                      zenav_version="1", zenoh_version="1", uptime_s=1.0)  # fmt: skip

    healths = [health("local-apf", "r1", 7), health("local-apf", "r1", 3),
               health("local-apf", "r2", 5), health("map", "r1", 4)]  # fmt: skip
    assert duplicate_warnings(healths) == [
        "robot 'r1' runs 2 local-apf services (pids 3, 7): each acts on the robot alone; stop "
        "all but one"
    ]
