"""``zenav bench replay``: a long recording replayed in lockstep, against the same work in-process.

:func:`corridor_recording` makes the recording as a recorder keeps the lockstep sim bridge's: a
robot driven straight down a corridor (pillars at its walls, walkers pacing in lanes beside the
robot's, so the tracker has tracks to keep) at 0.5 m/s for ``minutes``, odometry at 50 Hz and
360-beam scans at 10 Hz from the simulator's world, the map and a goal at the corridor's far end,
which the recording never reaches. local-apf controls at 20 Hz (``CONTROL_PERIOD_S``, Nav2's usual
controller frequency), holding its command on the odometry between. :func:`measure` replays it
through global-planner and local-apf processes in lockstep
(:func:`~zenav.replay.player.replay_through_services`) and reports the recorded seconds per wall
second (``speedup``). The baseline, in the same run: the same instants (as lockstep sends them: the
scan and the step) decoded and run through an in-process
:class:`~zenav.navigation.local_stack.LocalStack` (each scan perceived, a cycle at each due odometry
by the same :class:`~zenav.navigation.control_rate.ControlRate`), routes planned in-process. Where
the time goes, per instant: decoding (timed here, as the services decode), the control step (the
baseline less decoding) and the services' own cost (transport, thread hops, waiting: the replay less
the baseline).
"""

from __future__ import annotations

import dataclasses
import math
import os
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from zenav.grid import OccupancyGrid as Grid
from zenav.local.types import Pose2D, Twist2D
from zenav.mapio import save_map
from zenav.messages import (
    Goal,
    Header,
    LaserScan,
    OccupancyGrid,
    Step,
    decode,
    encode,
    to_seconds,
)
from zenav.messages import Pose2D as WirePose
from zenav.messages.keys import RobotKeys, type_of
from zenav.navigation.control_rate import ControlRate
from zenav.replay.player import replay_through_services
from zenav.replay.robot_side import Instant, Recorded, lockstep_instants
from zenav.services.sim_robot import SimRobot
from zenav.sim.runner import hybrid_stack
from zenav.sim.scenario import Scenario, load_scenario

SPEED = 0.5
"""m/s down the corridor."""
CONTROL_PERIOD_S = 0.05
WIDTH, RESOLUTION = 5.0, 0.05
FLOOR_SPEEDUP, AIM_SPEEDUP = 50.0, 200.0


def corridor_scenario(folder: Path, minutes: float) -> Path:
    """A straight corridor long enough for ``minutes`` at ``SPEED`` and its scenario (50 Hz
    control, 10 Hz lidar), written to ``folder``."""
    length = SPEED * 60.0 * minutes + 15.0
    cells = np.zeros((round(WIDTH / RESOLUTION), round(length / RESOLUTION)), dtype=np.int8)
    cells[[0, -1], :] = 100
    cells[:, [0, -1]] = 100
    for x in np.arange(5.0, length - 5.0, 10.0):  # a pillar against each wall every 10 m
        column = round(x / RESOLUTION)
        cells[1:7, column : column + 6] = 100
        cells[-7:-1, column + 100 : column + 106] = 100
    save_map(Grid(cells, RESOLUTION, (0.0, 0.0, 0.0)), folder / "corridor.yaml")
    lanes = [(x, 0.9 if k % 2 else WIDTH - 0.9) for k, x in enumerate(np.arange(8.0, length, 25.0))]
    walkers = "".join(
        f"- {{radius: 0.25, speed: 0.6, motion: pingpong, waypoints: [[{x:g}, {y}], "
        f"[{x + 12.0:g}, {y}]]}}\n"
        for x, y in lanes
    )
    scenario = folder / "corridor_scenario.yaml"
    scenario.write_text(
        f"name: corridor_{minutes:g}min\nmap: corridor.yaml\nstart: [2.0, {WIDTH / 2}, 0.0]\n"
        f"goal: [{length - 3.0:g}, {WIDTH / 2}]\ndt: 0.02\ntimeout: {120.0 * minutes + 60:g}\n"
        f"lidar: {{beams: 360, rate_hz: 10.0}}\nobstacles:\n{walkers}"
    )
    return scenario


def corridor_recording(scenario: Scenario, minutes: float, robot: str = "robot") -> Recorded:
    """``minutes`` of the robot driven straight down ``scenario``'s corridor, each instant as a
    recording of the lockstep sim bridge holds it (a heading loop keeps it on the centre line)."""
    keys, sim = RobotKeys(robot), SimRobot(scenario)
    grid = OccupancyGrid.from_grid(scenario.load_map(), header=Header(stamp=0, frame_id="map"))
    goal = Goal(header=Header(stamp=0), goal_id="corridor",
                pose=WirePose(*scenario.goal), tolerance=scenario.goal_tolerance)  # fmt: skip
    instants = []
    for _ in range(round(minutes * 60.0 / scenario.dt)):
        sensing = sim.sense()
        messages = [(keys.clock, encode(sensing.clock)), (keys.truth, encode(sensing.truth))]
        if sensing.scan is not None:
            messages.append((keys.scan, encode(sensing.scan)))
        messages.append((keys.odom, encode(sensing.odometry)))
        instants.append(Instant(sensing.clock.stamp, messages))
        pose = sensing.odometry.pose
        heading = -1.5 * (pose.y - WIDTH / 2) - 2.0 * math.remainder(pose.yaw, math.tau)
        sim.drive(Twist2D(SPEED, heading))
    return Recorded(robot, encode(grid), [encode(goal)], instants)


def decode_seconds(instants: list[Instant]) -> float:
    """Wall time (s) to decode and validate every message of ``instants``, as the services do."""
    started = time.perf_counter()
    for instant in instants:
        for key, data in instant.messages:
            decode(data, type_of(key))
    return time.perf_counter() - started


def in_process_seconds(recorded: Recorded, instants: list[Instant], scenario: Scenario) -> float:
    """Wall time (s) of ``instants`` (the recording's, as lockstep sends them) decoded and run
    through one in-process LocalStack: each scan perceived, a cycle at each due odometry, as
    local-apf runs them."""
    stack = hybrid_stack(scenario)
    keys = RobotKeys(recorded.robot)
    goal = decode(recorded.goals[0], Goal)
    rate = ControlRate(round(CONTROL_PERIOD_S * 1e9))
    started, outcome = time.perf_counter(), None
    for k, instant in enumerate(instants):
        messages = dict(instant.messages)
        odom = decode(messages[keys.step], Step).odometry
        pose, stamp = Pose2D(odom.pose.x, odom.pose.y, odom.pose.yaw), to_seconds(odom.header.stamp)
        if keys.scan in messages:
            stack.perceive(decode(messages[keys.scan], LaserScan).to_scan(), pose)
        if k == 0:
            outcome = stack.start(stamp, pose, (goal.pose.x, goal.pose.y), goal.tolerance)
        if outcome is None and rate.due(odom.header.stamp):
            outcome = stack.cycle(stamp, pose, Twist2D(odom.twist.v, odom.twist.omega)).outcome
    return time.perf_counter() - started


@dataclass(frozen=True)
class ReplayBench:
    """What ``zenav bench replay`` measured (times in s, per instant in ms): the medians of
    ``repeats`` replays and as many baselines, run in turn, and each replay's speedup."""

    minutes: float
    repeats: int
    instants: int
    scans: int
    answered: int
    recorded_s: float
    wall_s: float
    speedup: float
    speedups: list[float]
    in_process_s: float
    in_process_speedup: float
    ratio: float
    decode_ms: float
    step_ms: float
    services_ms: float
    load_1min: float


def measure(minutes: float, progress: Callable[[int, int], None], repeats: int = 3) -> ReplayBench:
    """Make the corridor recording; ``repeats`` times, replay it in lockstep through the
    services and run the in-process baseline on it (in turn, so that both see the machine's
    same minutes); the medians."""
    walls, in_process, answered = [], [], set()
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch)
        path = corridor_scenario(folder, minutes)
        config = folder / "services.yaml"
        config.write_text(f"local_apf: {{control_period_s: {CONTROL_PERIOD_S}}}\n")
        scenario = load_scenario(path)
        recorded = corridor_recording(scenario, minutes)
        keys = RobotKeys(recorded.robot)
        lockstep = lockstep_instants(keys, recorded.instants)
        for _ in range(repeats):
            run = replay_through_services(recorded, folder / "answers.mcap", progress,
                                          scenario=path, config=config)  # fmt: skip
            walls.append(run.wall_s)
            answered.add(run.answered)
            in_process.append(in_process_seconds(recorded, lockstep, scenario))
    count = len(recorded.instants)
    decode_ms = 1e3 * decode_seconds(lockstep) / count
    wall_s, in_process_s = float(np.median(walls)), float(np.median(in_process))
    return ReplayBench(
        minutes=minutes,
        repeats=repeats,
        instants=count,
        scans=sum(keys.scan in dict(i.messages) for i in recorded.instants),
        answered=min(answered),
        recorded_s=run.recorded_s,
        wall_s=wall_s,
        speedup=run.recorded_s / wall_s,
        speedups=[run.recorded_s / wall for wall in walls],
        in_process_s=in_process_s,
        in_process_speedup=run.recorded_s / in_process_s,
        ratio=wall_s / in_process_s,
        decode_ms=decode_ms,
        step_ms=1e3 * in_process_s / count - decode_ms,
        services_ms=1e3 * (wall_s - in_process_s) / count,
        load_1min=os.getloadavg()[0],
    )


def render(r: ReplayBench) -> str:
    """The report as a markdown table and a line on the targets."""
    met = "met" if r.speedup >= FLOOR_SPEEDUP else "not met"
    return "\n".join([
        f"Lockstep replay of a {r.minutes:g}-minute recording ({r.instants} instants: 50 Hz "
        f"odometry, {r.scans} scans at 10 Hz; control at {1 / CONTROL_PERIOD_S:g} Hz) through "
        f"global-planner and local-apf processes; {r.answered} instants answered; medians of "
        f"{r.repeats} replays, each followed by the baseline; load average {r.load_1min:.1f}",
        "",
        "| | wall / s | recorded s per wall s |",
        "|---|---:|---:|",
        f"| services, lockstep | {r.wall_s:.2f} | {r.speedup:.1f} "
        f"({', '.join(f'{x:.1f}' for x in r.speedups)}) |",
        f"| in-process LocalStack, same instants | {r.in_process_s:.2f} "
        f"| {r.in_process_speedup:.1f} |",
        f"| services / in-process | {r.ratio:.2f} | |",
        "",
        "| per instant (mean) | ms |",
        "|---|---:|",
        f"| decode (an instant's messages, timed here) | {r.decode_ms:.3f} |",
        f"| control step (in-process less decode: perception, cycles) | {r.step_ms:.3f} |",
        f"| the services' own (transport, thread hops, waiting) | {r.services_ms:.3f} |",
        "",
        f"Floor {FLOOR_SPEEDUP:g}x real time: {met} ({r.speedup:.1f}x, the median); aim "
        f"{AIM_SPEEDUP:g}x.",
    ])  # fmt: skip


def as_builtins(report: ReplayBench) -> dict[str, object]:
    """The report as JSON-ready builtins."""
    return dataclasses.asdict(report) | {"floor_speedup": FLOOR_SPEEDUP}
