"""A fleet: robots in their own namespaces sharing one map service and one global planner.

The services run as ``zenav run`` processes on a private loopback endpoint (multicast off),
through :func:`~zenav.services.local_net.fleet_network`; the benchmark through its CLI. Nothing
here depends on the machine's speed: the missions run in lockstep, and the benchmark's figures
are only checked for consistency.
"""

from __future__ import annotations

import json
import queue
from collections import defaultdict
from collections.abc import Callable
from functools import partial
from pathlib import Path
from typing import Any

import zenoh
from helpers.zenoh_net import REPO, run_zenav

from zenav.messages import (
    CmdVel,
    Goal,
    Header,
    NavigationStatus,
    NavOutcome,
    Pose2D,
    Route,
    decode,
    encode,
)
from zenav.messages.keys import ANY_PLAN, RobotKeys, any_robot, robot_of
from zenav.services.local_net import fleet_network
from zenav.sim.scenario import load_scenario

STATIC = REPO / "scenarios" / "generated" / "gen002_room_00_static.yaml"
MISSION_TIMEOUT_S = 300.0


def test_each_robots_cmd_vel_goes_to_that_robot_alone_with_a_shared_map_and_planner(
    zenav_sim: Callable[[Path], dict[str, Any]],
) -> None:
    """Two robots in one room, each its own goal, one map and one planner for both:
    each reaches its own goal on routes to it, robot a exactly as ``zenav sim`` drives it, and
    every cmd_vel a robot's local-apf sends reaches that robot's bridge and no other."""
    spec = load_scenario(STATIC)
    goals = {"a": spec.goal, "b": (8.0, 6.0)}
    sim = zenav_sim(STATIC)
    flags = ["--scenario", str(STATIC), "--lockstep"]
    ended: queue.SimpleQueue[NavigationStatus] = queue.SimpleQueue()
    commands: dict[str, int] = defaultdict(int)  # cmd_vel seen here, per key
    routes: dict[str, list[Route]] = defaultdict(list)

    def on_status(sample: zenoh.Sample) -> None:
        status = decode(sample.payload.to_bytes(), NavigationStatus)
        if status.state.terminal:
            ended.put(status)

    def on_cmd_vel(sample: zenoh.Sample) -> None:
        decode(sample.payload.to_bytes(), CmdVel)
        commands[str(sample.key_expr)] += 1

    def on_route(sample: zenoh.Sample) -> None:
        routes[robot_of(str(sample.key_expr))].append(decode(sample.payload.to_bytes(), Route))

    with fleet_network(("map", "global-planner"), list(goals), ("robot-bridge", "local-apf"),
                       flags) as net:  # fmt: skip
        session = net.session
        subscribers = [
            session.declare_subscriber(any_robot(name), handler)
            for name, handler in (
                ("status", on_status), ("cmd_vel", on_cmd_vel), ("route", on_route),
            )
        ]  # fmt: skip
        for robot in goals:
            keys = RobotKeys(robot)
            net.wait_until(f"{robot}'s local-apf holding the map and odometry",
                           partial(net.received, "local-apf", keys.map, keys.step, robot=robot),
                           60.0)  # fmt: skip
        for robot, (x, y) in goals.items():
            goal = Goal(header=Header(stamp=0), goal_id=f"goal-{robot}", pose=Pose2D(x, y),
                        tolerance=spec.goal_tolerance)  # fmt: skip
            session.put(RobotKeys(robot).goal, encode(goal))
        done: dict[str, NavigationStatus] = {}
        while len(done) < len(goals):
            status = ended.get(timeout=MISSION_TIMEOUT_S)
            done[status.goal_id.removeprefix("goal-")] = status
        healths = {
            (robot, service): net.health(service, robot=robot)
            for robot in goals
            for service in ("robot-bridge", "local-apf")
        }
        planner = net.health("global-planner")
        for subscriber in subscribers:
            subscriber.undeclare()
    assert {r: s.outcome for r, s in done.items()} == {r: NavOutcome.REACHED for r in goals}
    assert (done["a"].time_s, done["a"].path_length_m) == (sim["time_s"], sim["path_length_m"])
    for robot, goal_xy in goals.items():
        assert routes[robot] and all(r.goal == goal_xy for r in routes[robot]), robot
        key = RobotKeys(robot).cmd_vel
        bridge, apf = healths[robot, "robot-bridge"], healths[robot, "local-apf"]
        assert bridge is not None and apf is not None
        sent = apf.keys[key].published
        assert sent > 0 and bridge.keys[key].received == sent == commands[key], robot
    assert sorted(commands) == sorted(RobotKeys(r).cmd_vel for r in goals)
    assert planner is not None and planner.keys[ANY_PLAN].received >= len(goals)


def test_the_fleet_benchmark_runs_its_smallest_step() -> None:
    """``zenav bench fleet`` with one robot: a consistent report (its speed is not checked)."""
    done = run_zenav(
        "bench", "fleet", "--max-robots", "1", "--seconds", "2", "--json", timeout_s=300.0
    )
    assert done.returncode == 0, done.stdout + done.stderr
    report = json.loads(done.stdout)
    (step,) = report["steps"]
    assert step["robots"] == 1 and step["goals"] >= 1
    assert step["published"] > 0 and step["apf_odometry"] > 0 and step["counted"] > 0
    assert 0 <= step["late"] <= step["counted"]
    rate = (step["late"] + step["skipped"]) / (step["counted"] + step["skipped"])
    assert step["missed_deadline_rate"] == rate
    held = rate < report["max_missed_rate"]
    assert (report["max_robots"], report["limit_found"]) == ((1, False) if held else (0, True))
    assert report["missed_deadline_rate"] == rate
    assert report["plan_p99_ms"] == step["plan_p99_ms"] >= step["plan_p50_ms"] > 0.0
    assert step["plans"] > 0  # the probe's routes, planned (one may time out on a busy machine:
    assert 0 <= step["probe_failed"] < step["plans"]  # probe_failed counts it, speed unchecked)
