"""``zenav up`` for the tests: the four services on a free loopback endpoint, and goals to them."""

from __future__ import annotations

import subprocess
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from helpers.zenoh_net import Running, eventually, run_zenav, zenav_process
from zenav.messages.keys import RobotKeys
from zenav.services.client import Client
from zenav.services.transport import ZenohSettings, free_loopback_endpoint
from zenav.sim.scenario import load_scenario

SERVICES = ("global-planner", "local-apf", "map", "robot-bridge")


@contextmanager
def services(scenario: Path, *flags: str, robot: str = "robot") -> Iterator[tuple[str, Running]]:
    """``zenav up`` on ``scenario`` until every service is alive: its endpoint and process."""
    endpoint = free_loopback_endpoint()
    argv = ["up", "--scenario", str(scenario), "--listen", endpoint, "--robot", robot, *flags]
    with zenav_process(argv) as up:
        assert all_alive(endpoint, robot), up.output()
        yield endpoint, up


def all_alive(endpoint: str, robot: str, timeout_s: float = 120.0) -> bool:
    """Whether robot ``robot``'s four services are alive at ``endpoint`` within ``timeout_s``."""
    with Client.connect(ZenohSettings(connect=[endpoint]), robot) as client:
        key = RobotKeys(robot).any_health
        return eventually(lambda: len(client.live_services(key)) == len(SERVICES), timeout_s)


def goal_args(scenario: Path, endpoint: str, *extra: str) -> list[str]:
    """``zenav goal``'s arguments to the scenario's goal, at its tolerance, waiting, as JSON."""
    spec = load_scenario(scenario)
    x, y = spec.goal
    args = [str(x), str(y), "--tolerance", str(spec.goal_tolerance), "--wait", "--json"]
    return ["goal", *args, "--connect", endpoint, *extra]


def goal(endpoint: str, scenario: Path, *extra: str) -> subprocess.CompletedProcess[str]:
    """``zenav goal --wait --json`` to the scenario's goal, run to its end."""
    return run_zenav(*goal_args(scenario, endpoint, *extra))
