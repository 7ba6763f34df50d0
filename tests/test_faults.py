"""Faults survived, with real processes: the global planner killed mid-mission, local-apf killed
(the deadman stops the robot, the goal ends ``lost``), and the robot bridge frozen (its scan and
odometry stall: ``sensor_timeout``, zero commands, then the mission resumes). No goal or status
is lost: every ``zenav goal --wait`` ends with a typed reason.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import zenoh
from helpers.up import goal_args, services
from helpers.zenoh_net import REPO, eventually, zenav

from zenav.messages import CmdVel, GroundTruth, Message, NavigationStatus, NavState, decode
from zenav.messages.keys import RobotKeys
from zenav.services.client import Client
from zenav.services.transport import ZenohSettings

DEMO = REPO / "scenarios" / "demo" / "office_doorway.yaml"
KEYS = RobotKeys()
DEADMAN_S, STEP_S, MAX_ACCEL = 0.25, 0.05, 1.0
"""The robot bridge's deadman, the demo's step (its control period) and its robot's braking."""
FAST = ("--speed", "4")
"""The demo at 4x: the deadman and staleness checks run on simulated time, so every fault reads
the same in simulated seconds as at 1x, in a quarter of the wall time."""


class Watch:
    """Everything robot's cmd_vel, ground truth and status say, as it comes."""

    def __init__(self, session: zenoh.Session) -> None:
        self.commands: list[tuple[float, CmdVel]] = []
        self.truths: list[GroundTruth] = []
        self.statuses: list[NavigationStatus] = []
        self._subscribers = [
            session.declare_subscriber(KEYS.cmd_vel, self._on(self.commands, CmdVel, True)),
            session.declare_subscriber(KEYS.truth, self._on(self.truths, GroundTruth)),
            session.declare_subscriber(KEYS.status, self._on(self.statuses, NavigationStatus)),
        ]

    @staticmethod
    def _on(
        into: list[Any], kind: type[Message], timed: bool = False
    ) -> Callable[[zenoh.Sample], None]:
        def take(sample: zenoh.Sample) -> None:
            message: Message = decode(sample.payload.to_bytes(), kind)
            into.append((time.monotonic(), message) if timed else message)

        return take

    def moving(self) -> bool:
        return bool(self.truths) and self.truths[-1].twist.v > 0.3

    def close(self) -> None:
        for subscriber in self._subscribers:
            subscriber.undeclare()


@contextmanager
def mission(endpoint: str) -> Iterator[tuple[Client, Watch, subprocess.Popen[str]]]:
    """The demo's goal sent with ``zenav goal --wait --json`` in the background, watched."""
    with Client.connect(ZenohSettings(connect=[endpoint]), "robot") as client:
        watch = Watch(client.session)
        waiting = subprocess.Popen(zenav(*goal_args(DEMO, endpoint, "--timeout", "90")),
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                   cwd=REPO)  # fmt: skip
        try:
            yield client, watch, waiting
        finally:
            if waiting.poll() is None:
                waiting.kill()
            waiting.wait()
            watch.close()


def pid_of(client: Client, service: str) -> int:
    (health,) = client.health(KEYS.health(service))
    return health.pid


def ended(waiting: subprocess.Popen[str]) -> tuple[int, dict[str, object]]:
    out, err = waiting.communicate(timeout=120)
    assert "Traceback" not in err, err
    return waiting.returncode, json.loads(out)


def test_the_planner_killed_mid_mission_the_robot_keeps_its_route_and_arrives() -> None:
    with services(DEMO, *FAST) as (endpoint, up), mission(endpoint) as (client, watch, waiting):
        assert eventually(watch.moving, 60.0), up.output()
        os.kill(pid_of(client, "global-planner"), signal.SIGKILL)
        code, summary = ended(waiting)
        assert (code, summary["outcome"]) == (0, "reached"), summary
    assert "global-planner: exited with code -9; restarting" in up.output()


def test_local_apf_killed_the_deadman_stops_the_robot_and_the_goal_ends_lost() -> None:
    with services(DEMO, *FAST) as (endpoint, up), mission(endpoint) as (client, watch, waiting):
        assert eventually(watch.moving, 60.0), up.output()
        os.kill(pid_of(client, "local-apf"), signal.SIGKILL)
        killed = time.monotonic()
        code, summary = ended(waiting)  # the supervisor restarts it, without the goal
        assert (code, summary["outcome"]) == (10, "lost"), summary
        last = max(c.header.stamp for t, c in watch.commands if t < killed)
        after = [(t.header.stamp, t.twist.v) for t in watch.truths if t.header.stamp >= last]
        still = next(i for i, (_, v) in enumerate(after) if v == 0.0)
        brake = still  # back from standstill to the step braking began from: the speed's peak
        while brake > 0 and after[brake - 1][1] > after[brake][1]:
            brake -= 1
        (braked, top), stop = after[brake], after[still][0]
        deadman_s, stop_s = (braked - last) / 1e9, (stop - last) / 1e9
        print(
            f"the deadman braked {deadman_s:.3f} s after the last cmd_vel's stamp, from "
            f"{top:.2f} m/s; standstill {stop_s:.3f} s after it"
        )  # docs/services.md
        assert deadman_s <= DEADMAN_S + STEP_S + 1e-9  # the floor: one control period
        assert stop_s <= deadman_s + top / MAX_ACCEL + STEP_S + 1e-9


def test_a_frozen_robot_bridge_gives_sensor_timeout_and_the_mission_resumes() -> None:
    with services(DEMO, *FAST) as (endpoint, up), mission(endpoint) as (client, watch, waiting):
        assert eventually(watch.moving, 60.0), up.output()
        bridge = pid_of(client, "robot-bridge")
        os.kill(bridge, signal.SIGSTOP)  # its scan and odometry stop coming
        try:
            stale = eventually(
                lambda: any(s.message.startswith("sensor_timeout") for s in watch.statuses), 10.0
            )
            frozen = time.monotonic()
        finally:
            os.kill(bridge, signal.SIGCONT)
        assert stale, up.output()
        after = [c for t, c in watch.commands if t > frozen]
        assert not after or all(c.twist.v == 0.0 for c in after[:1])
        code, summary = ended(waiting)
        assert (code, summary["outcome"]) == (0, "reached"), summary
        assert watch.statuses[-1].state is NavState.SUCCEEDED


def test_a_restarted_robot_bridge_ends_the_goal_and_the_next_one_is_reached() -> None:
    """The supervisor starts a killed robot bridge again, its simulated clock from zero: local-apf
    ends the goal (``sensor_timeout``, saying the clock went back) instead of waiting for the
    old clock, and drives the next goal on the new one."""
    with services(DEMO, *FAST) as (endpoint, up), mission(endpoint) as (client, watch, waiting):

        def under_way() -> bool:  # well past the clock's first second
            return watch.moving() and watch.truths[-1].header.stamp > 5e9

        assert eventually(under_way, 60.0), up.output()
        os.kill(pid_of(client, "robot-bridge"), signal.SIGKILL)
        code, summary = ended(waiting)
        assert (code, summary["outcome"]) == (7, "sensor_timeout"), summary
        assert "clock went back" in str(summary["message"]), summary
        again = subprocess.run(zenav(*goal_args(DEMO, endpoint, "--timeout", "90")),
                               capture_output=True, text=True, timeout=120, cwd=REPO)  # fmt: skip
        assert again.returncode == 0, again.stdout + again.stderr + up.output()
    assert "robot-bridge: exited with code -9; restarting" in up.output()
