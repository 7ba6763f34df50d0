"""Nav2's recovery: the progress checker, the round robin of actions, their bound, and a stalled
robot that recovers in closed loop, the same way every time."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from helpers.worlds import walled_room

from zenav.grid import OccupancyGrid
from zenav.local.types import Pose2D, Twist2D
from zenav.mapio import save_map
from zenav.navigation.local_stack import LocalStack
from zenav.navigation.outcome import Event, Outcome
from zenav.navigation.recovery import Recovery, RecoveryParams
from zenav.navigation.replanner import InProcessPlanner
from zenav.sim.runner import PlannerName, RunSettings, navigator_for, route_costmap, route_setup
from zenav.sim.scenario import load_scenario

DT = 0.05
NONE = np.empty((0, 2))
ACTIONS: dict[str, str] = {
    Event.RECOVERY_CLEAR: "clear",
    Event.RECOVERY_SPIN: "spin",
    Event.RECOVERY_WAIT: "wait",
    Event.RECOVERY_BACKUP: "backup",
}


def drive(
    recovery: Recovery, seconds: float, legal: bool, points: np.ndarray = NONE
) -> list[tuple[float, Pose2D, Twist2D | None, list[Event]]]:
    """Feed ``recovery`` a robot that obeys its commands exactly and stands still otherwise."""
    pose, out = Pose2D(0.0, 0.0, 0.0), []
    for k in range(round(seconds / DT) + 1):
        stamp = k * DT
        command, events = recovery.update(stamp, pose, legal, points)
        out.append((stamp, pose, command, events))
        if Event.ESCALATE_STUCK in events:
            break
        if command is not None:
            yaw = pose.yaw + command.omega * DT
            pose = Pose2D(pose.x + command.v * DT * math.cos(pose.yaw),
                          pose.y + command.v * DT * math.sin(pose.yaw), yaw)  # fmt: skip
    return out


def test_no_progress_for_ten_seconds_restarts_the_controller_then_recovers() -> None:
    steps = drive(Recovery(RecoveryParams(), 0.25), 25.0, legal=True)
    flagged = [(stamp, events) for stamp, _, _, events in steps if events]
    # Nav2's progress checker: within 0.5 m for more than 10 s. The first failure only restarts
    # the controller (the tree's FollowPath retry); the second clears, at once.
    assert flagged[0] == (pytest.approx(10.05), [Event.NO_PROGRESS])
    assert flagged[1] == (
        pytest.approx(20.15),  # the new baseline is taken at the next cycle
        [Event.NO_PROGRESS, Event.RECOVERY_CLEAR, Event.RECOVERY_DONE],
    )


def test_a_robot_that_moves_makes_progress() -> None:
    recovery, pose = Recovery(RecoveryParams(), 0.25), Pose2D(0.0, 0.0, 0.0)
    for k in range(1000):  # 50 s at 0.06 m/s: 0.6 m every 10 s
        pose = Pose2D(0.003 * k, 0.0, 0.0)
        assert recovery.update(k * DT, pose, True, NONE) == (None, [])


def test_the_round_robin_spins_waits_backs_up_and_gives_up_after_six() -> None:
    steps = drive(Recovery(RecoveryParams(), 0.25), 60.0, legal=False)
    actions = [(s, ACTIONS[e]) for s, _, _, events in steps for e in events if e in ACTIONS]
    assert [name for _, name in actions] == ["clear", "spin", "wait", "backup", "clear", "spin"]
    assert Event.ESCALATE_STUCK in steps[-1][3]  # the seventh failure is final
    # Each action follows two failures of 0.3 s without a legal command (more than 0.3 s).
    assert actions[0][0] == pytest.approx(0.65, abs=0.06)
    by_stamp = {round(stamp, 2): (pose, command) for stamp, pose, command, _ in steps}
    done = [round(s, 2) for s, _, _, events in steps if Event.RECOVERY_DONE in events]
    spin, wait, backup = (round(s, 2) for s, _ in actions[1:4])
    spun = by_stamp[next(d for d in done if d > spin)][0].yaw
    assert spun == pytest.approx(1.57, abs=0.05)  # a quarter turn, counter-clockwise
    spinning = [by_stamp[round(spin + k * DT, 2)][1] for k in range(1, 25)]
    rates = [command.omega for command in spinning if command is not None]
    assert len(rates) == len(spinning)
    assert max(rates) == pytest.approx(1.0) and min(rates) >= 0.4  # max_ and min_rotational_vel
    assert next(d for d in done if d > wait) - wait == pytest.approx(5.0, abs=DT)
    start = by_stamp[backup][0]
    end = by_stamp[next(d for d in done if d > backup)][0]
    assert math.dist((start.x, start.y), (end.x, end.y)) == pytest.approx(0.30, abs=0.01)
    assert by_stamp[backup][1] == Twist2D(-0.15, 0.0)
    # Backing goes against the heading the spin left.
    assert math.atan2(end.y - start.y, end.x - start.x) == pytest.approx(spun - math.pi, abs=0.01)


def test_a_back_up_that_would_hit_something_is_aborted() -> None:
    params = RecoveryParams(number_of_retries=4)
    behind = np.array([[-0.1, -0.45]])  # a return beside the robot, until the spin turns it
    steps = drive(Recovery(params, 0.25), 30.0, legal=False, points=behind)
    backup = next(k for k, (_, _, _, events) in enumerate(steps) if Event.RECOVERY_BACKUP in events)
    # After the quarter turn the back-up heads for (0, -0.3): within 0.25 m of the return.
    assert steps[backup][2] is None and Event.RECOVERY_DONE in steps[backup][3]


def test_a_back_up_stops_short_of_touching_but_may_leave_a_wall() -> None:
    recovery = Recovery(RecoveryParams(), 0.25)
    here = Pose2D(0.0, 0.0, 0.0)
    # A return 0.5 m behind: backing 0.3 m would leave 0.2 m, short of the 0.25 m disc.
    assert not recovery._backing_clear(here, 0.3, np.array([[-0.5, 0.0]]))
    # 0.3 m behind: backing 0.025 m would leave it 0.025 m short of touching, within 0.03 m.
    assert not recovery._backing_clear(here, 0.025, np.array([[-0.3, 0.0]]))
    assert recovery._backing_clear(here, 0.01, np.array([[-0.3, 0.0]]))
    # A wall 0.26 m ahead, within the padding already: backing away from it goes on.
    assert recovery._backing_clear(here, 0.3, np.array([[0.26, y] for y in (-0.1, 0.0, 0.1)]))


def test_recovery_is_deterministic() -> None:
    first = drive(Recovery(RecoveryParams(), 0.25), 40.0, legal=False)
    second = drive(Recovery(RecoveryParams(), 0.25), 40.0, legal=False)
    assert first == second


def stalled_against_a_wall(tmp_path: Path) -> Path:
    """A 5 x 2.5 m room; the robot starts 0.02 m off its north wall, heading along it, inside the
    local costmap's padded inscribed radius (0.33 m here), where DWB finds nothing legal."""
    grid = OccupancyGrid(walled_room(5.0, 2.5, 0.05, wall=0.05), 0.05)
    save_map(grid, tmp_path / "room.yaml")
    scenario = {
        "map": "room.yaml", "start": [1.0, 2.18, 0.0], "goal": [4.0, 1.25],
        "robot": {"radius": 0.25}, "timeout": 60.0, "planner": {"costmap_padding": 0.08},
    }  # fmt: skip
    path = tmp_path / "stalled.yaml"
    path.write_text(yaml.safe_dump(scenario), encoding="utf-8")
    return path


def recover_in_closed_loop(path: Path) -> tuple[Outcome, list[tuple[float, str]], list[tuple]]:
    """Run A* + DWA on ``path``: the outcome, the recovery actions and the trajectory."""
    scenario = load_scenario(path)
    settings = RunSettings(planner=PlannerName.ASTAR_DWA)
    setup = route_setup(scenario, settings)
    grid = scenario.load_map()
    world = scenario.world(grid)
    costmap = route_costmap(grid, scenario.robot.radius, setup.padding)
    navigator = navigator_for(
        settings.planner, scenario, setup.local, costmap, InProcessPlanner(setup.planner)
    )
    stack = LocalStack(navigator, costmap)
    outcome = stack.start(world.time, world.pose, scenario.goal)
    actions, trajectory = [], []
    while outcome is None:
        pose = world.odom_pose
        scan, fresh = world.scan()
        if fresh:
            stack.perceive(scan, pose)
        step = stack.cycle(world.time, pose, world.twist)
        actions += [(world.time, ACTIONS[e]) for e in step.events if e in ACTIONS]
        trajectory.append((world.time, world.pose.x, world.pose.y, world.pose.yaw))
        outcome = step.outcome or navigator.check_timeout(world.time, scenario.timeout)
        if outcome is None:
            assert not world.step(step.command.cmd_vel, scenario.dt)
    return outcome, actions, trajectory


def test_a_robot_stalled_against_a_wall_spins_backs_up_replans_and_reaches(
    tmp_path: Path,
) -> None:
    path = stalled_against_a_wall(tmp_path)
    outcome, actions, trajectory = recover_in_closed_loop(path)
    assert [name for _, name in actions] == ["clear", "spin", "wait", "backup"]
    assert outcome is Outcome.REACHED
    # The back-up took it away from the wall (the spin had turned it to face it).
    backed = next(row for row in trajectory if row[0] > actions[-1][0] + 2.5)
    assert backed[2] < 2.18 - 0.25
    assert recover_in_closed_loop(path) == (outcome, actions, trajectory)
