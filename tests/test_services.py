"""The services end to end, as a user runs them: ``zenav up`` and ``zenav goal`` as processes.

Each ``zenav up`` runs on a free loopback endpoint (multicast off); a test talks to it only
through the CLI or a Zenoh session of its own, and it is stopped with SIGINT. A test whose
mission is compared with ``zenav sim`` starts its own; the tests that only ask the services, or
whose outcome does not depend on where the robot stands, share one (static_lockstep: the
session's).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
from collections.abc import Callable, Iterator
from contextlib import ExitStack
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import zenoh
from helpers.up import SERVICES, all_alive, goal, goal_args, services
from helpers.zenoh_net import REPO, Running, eventually, run_zenav, zenav, zenav_process

from zenav.messages import (
    CmdVel,
    GroundTruth,
    Header,
    NavigationStatus,
    NavState,
    PlanRequest,
    PlanResult,
    PlanStatus,
    Pose2D,
    Twist,
    decode,
    encode,
)
from zenav.messages.keys import RobotKeys
from zenav.services.client import Client
from zenav.services.transport import ZenohSettings, free_loopback_endpoint, open_session
from zenav.sim.scenario import load_scenario

KEYS = RobotKeys()
DEMO = REPO / "scenarios" / "demo" / "office_doorway.yaml"
STATIC = REPO / "scenarios" / "generated" / "gen002_room_00_static.yaml"
STANDING = REPO / "tests" / "fixtures" / "box_hidden_behind_a_box.yaml"  # replans, remotely
DYNAMIC = REPO / "scenarios" / "generated" / "gen003_room_00_dynamic.yaml"
LANDMARKS = REPO / "tests" / "fixtures" / "box_hidden_behind_a_box_landmarks.yaml"  # replans too


@pytest.fixture(scope="module")
def static_up() -> Iterator[tuple[str, Running]]:
    """``zenav up`` on STATIC in real time, for the tests that drive no mission."""
    with services(STATIC) as running:
        yield running


@pytest.mark.parametrize("scenario", [STANDING, LANDMARKS], ids=lambda p: p.stem)
def test_lockstep_drives_the_simulators_trajectory_bit_for_bit(
    scenario: Path, zenav_sim: Callable[[Path], dict[str, Any]]
) -> None:
    """Four processes, stamps as integer nanoseconds, routes over the wire: the same run, on the
    scenarios that replan, without and with landmarks (the two rooms of the next test are
    driven the same way)."""
    sim = zenav_sim(scenario)
    with services(scenario, "--lockstep") as (endpoint, _):
        session = open_session(ZenohSettings(connect=[endpoint]))
        truths = _truths(session, "robot")
        done = goal(endpoint, scenario)
        session.close()
    _assert_the_same_run(done.returncode, json.loads(done.stdout), truths, sim)


def _truths(session: zenoh.Session, robot: str) -> dict[int, GroundTruth]:
    """Robot ``robot``'s ground truth from now on, by stamp (the first of each instant)."""
    truths: dict[int, GroundTruth] = {}

    def take(sample: zenoh.Sample) -> None:
        truth = decode(sample.payload.to_bytes(), GroundTruth)
        truths.setdefault(truth.header.stamp, truth)

    session.declare_subscriber(RobotKeys(robot).truth, take)
    return truths


def _assert_the_same_run(
    code: int, result: dict[str, Any], truths: dict[int, GroundTruth], sim: dict[str, Any]
) -> None:
    """A mission's ``zenav goal --json`` and ground truth are ``zenav sim``'s run, pose for pose."""
    assert result["outcome"] == sim["outcome"] == "reached" and code == 0
    assert (result["time_s"], result["path_length_m"]) == (sim["time_s"], sim["path_length_m"])
    assert result["replans"] == sim["replans"]
    for t, x, y, yaw in sim["trajectory"]:
        truth = truths[round(t * 1e9)]
        assert (truth.pose.x, truth.pose.y, truth.pose.yaw) == (x, y, yaw), t


def test_two_robots_share_one_network_without_crosstalk(
    zenav_sim: Callable[[Path], dict[str, Any]],
) -> None:
    """Robot a in one room through ``zenav up``, robot b in another through ``zenav run``
    processes joining the same network: each drives its own ``zenav sim`` run in lockstep, bit
    for bit."""
    sims = {"a": zenav_sim(STATIC), "b": zenav_sim(DYNAMIC)}
    with services(STATIC, "--lockstep", robot="a") as (endpoint, _), ExitStack() as stack:
        for name in SERVICES:
            argv = ["run", name, "--robot", "b", "--scenario", str(DYNAMIC), "--lockstep"]
            stack.enter_context(zenav_process([*argv, "--connect", endpoint]))
        assert all_alive(endpoint, "b")
        session = open_session(ZenohSettings(connect=[endpoint]))
        truths = {robot: _truths(session, robot) for robot in sims}
        first = subprocess.Popen(
            zenav(*goal_args(STATIC, endpoint, "--robot", "a")),
            stdout=subprocess.PIPE, text=True, cwd=REPO,
        )  # fmt: skip
        second = goal(endpoint, DYNAMIC, "--robot", "b")
        out, _ = first.communicate(timeout=120)
        session.close()
    ends = {"a": (first.returncode, out), "b": (second.returncode, second.stdout)}
    for robot, (code, printed) in ends.items():
        _assert_the_same_run(code, json.loads(printed), truths[robot], sims[robot])


def test_a_goal_in_a_wall_fails_with_no_path_and_says_why(
    static_lockstep: tuple[str, Running],
) -> None:
    endpoint, _ = static_lockstep
    done = run_zenav("goal", "0.02", "0.02", "--wait", "--json", "--connect", endpoint)
    assert done.returncode == 3, done.stdout + done.stderr
    result = json.loads(done.stdout)
    assert result["outcome"] == "no_path"
    assert "goal" in result["message"]


def test_a_plan_request_outside_the_map_gets_goal_outside_map(
    static_up: tuple[str, Running],
) -> None:
    endpoint, _ = static_up
    request = PlanRequest(
        header=Header(stamp=0), request_id=7, start=Pose2D(1.0, 1.0), goal=(500.0, 3.0)
    )
    results: list[PlanResult] = []

    def answered_on_the_map() -> bool:  # a planner just up may not have the map yet: no_map
        replies = list(c.session.get(KEYS.plan, payload=encode(request), timeout=10.0))
        results[:] = [decode(r.ok.payload.to_bytes(), PlanResult) for r in replies if r.ok]
        return bool(results) and results[0].status is not PlanStatus.NO_MAP

    with Client.connect(ZenohSettings(connect=[endpoint]), "robot") as c:
        assert c.wait_for("global-planner", 10.0)  # this new session has its route to it
        assert eventually(answered_on_the_map, 30.0, poll_s=0.2), results
    assert [(r.request_id, r.status) for r in results] == [(7, PlanStatus.GOAL_OUTSIDE_MAP)]
    assert results[0].route is None and results[0].message


def test_cancel_stops_the_robot_and_the_goal_says_canceled() -> None:
    with services(DEMO) as (endpoint, _):
        spec = load_scenario(DEMO)
        commands: list[CmdVel] = []
        session = open_session(ZenohSettings(connect=[endpoint]))
        session.declare_subscriber(
            KEYS.cmd_vel, lambda s: commands.append(decode(s.payload.to_bytes(), CmdVel))
        )
        statuses: list[NavigationStatus] = []
        session.declare_subscriber(
            KEYS.status,
            lambda s: statuses.append(decode(s.payload.to_bytes(), NavigationStatus)),
        )
        waiting = subprocess.Popen(
            zenav("goal", str(spec.goal[0]), str(spec.goal[1]), "--wait", "--json", "--connect",
                  endpoint),
            stdout=subprocess.PIPE, text=True, cwd=REPO,
        )  # fmt: skip
        assert eventually(lambda: any(s.state is NavState.ACTIVE for s in statuses), 30.0)
        assert eventually(lambda: any(c.twist.v > 0.1 for c in commands), 10.0)
        assert run_zenav("cancel", "--connect", endpoint).returncode == 0
        out, _ = waiting.communicate(timeout=30)
        # The zero command follows the canceled status: the newest command, before another goal.
        stopped = eventually(lambda: commands[-1].twist.v == commands[-1].twist.omega == 0.0, 10.0)
        # A second goal counts its own distance, not the simulator's since its start.
        second = run_zenav("goal", str(spec.start.x), str(spec.start.y), "--wait", "--json",
                           "--timeout", "4", "--connect", endpoint)  # fmt: skip
        session.close()
    assert waiting.returncode == 8, out
    assert json.loads(out)["outcome"] == "canceled"
    assert stopped, commands[-3:]
    first, back = json.loads(out), json.loads(second.stdout)
    assert first["path_length_m"] > 0.05  # it drove before the cancel
    # Back to the start: as far as it had come and braked after the cancel (at most from its
    # fastest command), not that and the way out again.
    braking = max(c.twist.v for c in commands) ** 2 / (2.0 * spec.robot.max_accel)
    assert back["path_length_m"] <= first["path_length_m"] + braking + 0.05, (first, back)


def test_status_lists_every_live_service_and_the_goal(static_up: tuple[str, Running]) -> None:
    endpoint, _ = static_up
    with Client.connect(ZenohSettings(connect=[endpoint]), "robot") as client:
        # all four, a map killed by another test back too
        assert eventually(lambda: len(client.live_services()) == len(SERVICES), 60.0)
    shown = run_zenav("status", "--json", "--connect", endpoint)
    assert shown.returncode == 0, shown.stderr
    report = json.loads(shown.stdout)
    assert sorted(s["service"] for s in report["services"]) == list(SERVICES)
    assert not report["versions_differ"]
    nobody = run_zenav("status", "--robot", "nobody", "--connect", endpoint)
    assert nobody.returncode == 1
    assert nobody.stdout == f"zenav status: no robot 'nobody' at {endpoint}; live: robot\n"
    sent = run_zenav("goal", "1", "1", "--robot", "nobody", "--timeout", "1", "--connect", endpoint)
    assert sent.returncode == 9  # unavailable
    assert sent.stderr.endswith("; live: robot; pick one with --robot\n"), sent.stderr


def test_malformed_payloads_are_dropped_counted_and_the_mission_still_arrives(
    static_lockstep: tuple[str, Running],
) -> None:
    rng = np.random.default_rng(18)
    junk = [rng.bytes(int(n)) for n in rng.integers(0, 400, 1000)]
    junk.append(encode(CmdVel(header=Header(stamp=1), twist=Twist())))  # valid, the wrong type
    topics = [c.key.replace("/*", "/x") for c in KEYS.channels() if c.kind == "topic"]
    endpoint, up = static_lockstep
    client = Client.connect(ZenohSettings(connect=[endpoint]), "robot")
    assert eventually(lambda: len(client.live_services()) == len(SERVICES), 30.0)
    waiting = subprocess.Popen(
        zenav(*_goal_args(STATIC), "--connect", endpoint), stdout=subprocess.PIPE,
        text=True, cwd=REPO,
    )  # fmt: skip
    for payload in junk:
        for key in topics:
            if key not in (KEYS.goal, KEYS.cancel):  # a valid goal would replace the mission
                client.session.put(key, payload)
    for payload in junk[::20]:
        list(client.session.get(KEYS.plan, payload=payload, timeout=1.0))
    out, _ = waiting.communicate(timeout=120)
    healths = client.health()
    client.close()
    assert up.alive()
    assert waiting.returncode == 0 and json.loads(out)["outcome"] == "reached", out
    assert sorted(h.service for h in healths) == list(SERVICES)
    rejected = {h.service: sum(k.rejected for k in h.keys.values()) for h in healths}
    # the map's queryable reads no payload, so nothing sent to it is malformed; it stays up
    assert all(rejected[name] > 0 for name in SERVICES if name != "map"), rejected


def _goal_args(scenario: Path) -> list[str]:
    spec = load_scenario(scenario)
    return ["goal", str(spec.goal[0]), str(spec.goal[1]), "--wait", "--json"]


def test_a_killed_service_is_started_again(static_up: tuple[str, Running]) -> None:
    endpoint, up = static_up
    with Client.connect(ZenohSettings(connect=[endpoint]), "robot") as client:
        assert client.discover() == sorted(KEYS.health(name) for name in SERVICES)
        (before,) = client.health(KEYS.health("map"))
        os.kill(before.pid, signal.SIGKILL)

        def restarted() -> bool:
            return [h.pid for h in client.health(KEYS.health("map"))] not in ([], [before.pid])

        assert eventually(restarted, 30.0), up.output()
    assert "map: exited with code -9; restarting" in up.output()


def test_up_stops_every_service_and_exits_2_when_one_exits_on_bad_input(tmp_path: Path) -> None:
    config = tmp_path / "nomap.yaml"
    config.write_text("robot_bridge: {backend: sim}\n")  # no scenario and no map: bad input
    done = run_zenav("up", "--config", str(config), "--listen", free_loopback_endpoint())
    assert done.returncode == 2, done.stdout + done.stderr
    assert "exited on bad input (its error is above); stopping" in done.stdout
    assert "restarting" not in done.stdout
    assert "zenav: " in done.stderr and "map.file: no map" in done.stderr


def test_up_stops_every_service_on_sigint() -> None:
    endpoint = free_loopback_endpoint()
    with (
        zenav_process(["up", "--scenario", str(STATIC), "--listen", endpoint]) as up,
        Client.connect(ZenohSettings(connect=[endpoint]), "robot") as client,
    ):
        assert eventually(lambda: len(client.live_services()) == len(SERVICES), 60.0)
        up.process.send_signal(signal.SIGINT)
        assert up.process.wait(20) == 0
        assert eventually(lambda: client.live_services() == [], 15.0)
    assert all(f"{name}: stopped" in up.output() for name in SERVICES)


def test_services_stop_when_their_supervisor_is_killed_outright() -> None:
    endpoint = free_loopback_endpoint()
    with (
        zenav_process(["up", "--scenario", str(STATIC), "--listen", endpoint]) as up,
        Client.connect(ZenohSettings(connect=[endpoint]), "robot") as client,
    ):
        assert eventually(lambda: len(client.live_services()) == len(SERVICES), 60.0)
        pids = [h.pid for h in client.health()]
        up.process.send_signal(signal.SIGKILL)  # it cannot stop its services
        assert eventually(lambda: not any(_running(pid) for pid in pids), 15.0), pids


def _running(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True
