"""No contact while the robot moves, by construction: the collision guard's space-time rule
(:mod:`zenav.local.guard`) held against the simulator's own robot model, with adversarial timings.

Every check here drives the robot with :func:`zenav.sim.robot.step_kinematic`, the simulator's
motion, and moves each obstacle exactly as predicted (constant velocity), so that a contact while
moving could only be the guard's fault. The planner is left out or made adversarial: it asks for
full speed at the obstacle, and the guard alone must keep the robot out of its way.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import pytest
import yaml
from helpers.worlds import walled_grid
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from zenav.local.guard import (
    PASS,
    GuardLimits,
    TrackedDiscs,
    braking_continuation,
    guard,
    run_into_at_rest,
    shortfall,
)
from zenav.local.limits import RobotLimits
from zenav.local.types import Pose2D, Twist2D
from zenav.mapio import save_map
from zenav.navigation.outcome import Outcome
from zenav.sim.robot import RobotState, integrate_unicycle, limit_command, step_kinematic
from zenav.sim.runner import run
from zenav.sim.scenario import load_scenario

ROBOT = RobotLimits(radius=0.25, max_speed=0.8, max_yaw_rate=2.0, max_accel=1.0, max_yaw_accel=3.0)
PERIOD = 0.05
TRACK_MARGIN, GROWTH, SIGMAS, RESTART = 0.05, 0.1, 1.0, 1.0
LIMITS = GuardLimits(ROBOT, 0.01, TRACK_MARGIN, GROWTH, SIGMAS, RESTART, PERIOD)
EVADING = LIMITS._replace(rest_horizon=2.0)
"""The guard that lets a robot about to be run into at rest step away (``guard_rest_horizon``)."""
NO_POINTS = np.empty((0, 2))
SAMPLES = 50
"""The reference samples each period this often (every millisecond)."""


def discs(*rows: tuple[float, float, float, float, float], pace: float = 0.0) -> TrackedDiscs:
    """Tracked discs from rows ``(x, y, vx, vy, radius)``, their velocities known exactly, each
    seen at ``pace`` (m/s, straight ahead) at most before (none: its velocity is its pace)."""
    a = np.array(rows, dtype=np.float64).reshape(-1, 5)
    velocities = a[:, 2:4].copy()
    paces = velocities.copy()
    slow = np.hypot(paces[:, 0], paces[:, 1]) < pace
    paces[slow] = (pace, 0.0)
    return a[:, :2].copy(), velocities, a[:, 4].copy(), np.zeros(len(a)), paces


def clearance_while_moving(
    pose: Pose2D,
    twist: Twist2D,
    command: Twist2D,
    tracked: TrackedDiscs,
    age: float = 0.0,
    restart: float = RESTART,
) -> float:
    """The smallest gap (m) from the robot disc to each tracked disc's predicted place grown by
    the guard's margin (with ``restart`` times its shortfall from its pace), while the robot
    moves (inf: it never does): ``command`` held for one period, then the braking continuation,
    driven by the simulator's robot model and sampled every millisecond; the discs move as
    predicted. >= 0: the command is admissible."""
    centres, velocities, radii, stds, paces = tracked
    slowed = np.maximum(np.hypot(*paces.T) - np.hypot(*velocities.T), 0.0)
    spread = GROWTH + SIGMAS * stds + restart * slowed
    state, current, t, worst = RobotState(pose, twist), command, 0.0, math.inf
    while current.v != 0.0:
        driven = limit_command(current, state.twist, ROBOT, PERIOD)
        assert (driven.v, driven.omega) == pytest.approx((current.v, current.omega), rel=1e-12)
        for j in range(SAMPLES + 1):
            p = integrate_unicycle(state.pose, current, PERIOD * j / SAMPLES)
            tau = age + t + PERIOD * j / SAMPLES
            o = centres + velocities * tau
            gaps = np.hypot(o[:, 0] - p.x, o[:, 1] - p.y) - ROBOT.radius - radii
            worst = min(worst, float((gaps - TRACK_MARGIN - spread * tau).min()))
        state = step_kinematic(state, current, ROBOT, PERIOD)
        t += PERIOD
        current = braking_continuation(state.twist, ROBOT, PERIOD)
    return worst


def guarded(
    command: Twist2D,
    twist: Twist2D,
    pose: Pose2D,
    tracked: TrackedDiscs,
    age: float = 0.0,
    limits: GuardLimits = LIMITS,
) -> Twist2D:
    return guard(command, twist, NO_POINTS, tracked, (pose.x, pose.y, pose.yaw), limits, age)


def test_the_braking_continuation_is_driven_as_is_and_keeps_to_its_arc() -> None:
    for twist in (Twist2D(0.8, 0.5), Twist2D(-0.4, 1.0), Twist2D(0.1, 2.0), Twist2D(0.03, -1.0)):
        brake = braking_continuation(twist, ROBOT, PERIOD)
        driven = limit_command(brake, twist, ROBOT, PERIOD)  # to the last bit, at the window's edge
        assert (driven.v, driven.omega) == pytest.approx((brake.v, brake.omega), rel=1e-12)
        assert abs(brake.v) < abs(twist.v) and brake.v * twist.v >= 0.0
        if brake.v:
            assert brake.omega / brake.v == pytest.approx(twist.omega / twist.v)
    assert braking_continuation(Twist2D(0.8, 0.0), ROBOT, PERIOD) == Twist2D(0.75, 0.0)
    # On a tight arc the yaw rate sets the pace: 0.1 m/s at 2 rad/s brakes at 0.15 m/s^2.
    assert braking_continuation(Twist2D(0.1, 2.0), ROBOT, PERIOD).v == pytest.approx(0.0925)


twists = st.tuples(st.floats(-0.5, 0.8), st.floats(-2.0, 2.0))
changes = st.tuples(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0))
obstacle = st.tuples(
    st.floats(-math.pi, math.pi),  # bearing
    st.floats(-0.05, 2.5),  # surface gap now
    st.floats(-math.pi, math.pi),  # heading
    st.floats(0.0, 1.0),  # speed
    st.floats(0.1, 0.4),  # radius
    st.floats(0.0, 0.3),  # velocity std
    st.floats(0.0, 1.0),  # how much slower than its pace it is now (paused: its whole pace)
)


def within_reach(twist: Twist2D, change: tuple[float, float]) -> Twist2D:
    """A command one period's acceleration from ``twist`` can reach, within the limits."""
    v = min(max(twist.v + change[0] * ROBOT.max_accel * PERIOD, -0.5), ROBOT.max_speed)
    w = twist.omega + change[1] * ROBOT.max_yaw_accel * PERIOD
    return Twist2D(v, min(max(w, -ROBOT.max_yaw_rate), ROBOT.max_yaw_rate))


def scene(rows: list[tuple[float, ...]]) -> TrackedDiscs:
    """Tracked discs from drawn ``(bearing, gap, heading, speed, radius, std, slowed)`` rows, the
    gap measured from a robot at the origin, each ``slowed`` below its pace along ``heading``."""
    tracked = []
    for bearing, gap, heading, speed, radius, *_ in rows:
        reach = ROBOT.radius + radius + gap
        tracked.append((
            reach * math.cos(bearing), reach * math.sin(bearing),
            speed * math.cos(heading), speed * math.sin(heading), radius,
        ))  # fmt: skip
    centres, velocities, radii, _, _ = discs(*tracked)
    paces = np.array(
        [(row[3] + row[6]) * np.array([math.cos(row[2]), math.sin(row[2])]) for row in rows]
    )
    return centres, velocities, radii, np.array([row[5] for row in rows]), paces.reshape(-1, 2)


@pytest.mark.parametrize("limits", [LIMITS, EVADING])
@settings(max_examples=150, derandomize=True, deadline=None, database=None)
@given(
    twists, changes, st.floats(-math.pi, math.pi), st.lists(obstacle, min_size=1, max_size=3),
    st.floats(0.0, 0.1),
)  # fmt: skip
def test_what_the_guard_sends_keeps_out_of_every_predicted_disc_while_moving(
    limits: GuardLimits,
    twist_vw: tuple[float, float],
    change: tuple[float, float],
    yaw: float,
    rows: list[tuple[float, ...]],
    age: float,
) -> None:
    # Any twist, any command in reach, any obstacles: what the guard sends stands at once, or
    # keeps out of every predicted disc while the robot moves (the simulator's motion, sampled
    # every millisecond), or is the braking continuation, and then only because no admissible
    # command was found. With guard_rest_horizon, a robot that a track keeping its velocity
    # would run into where it comes to rest is held to the discs without the restart spread;
    # any other is guarded exactly as without the horizon.
    twist, pose, tracked = Twist2D(*twist_vw), Pose2D(0.0, 0.0, yaw), scene(rows)
    command = within_reach(twist, change)
    out = guarded(command, twist, pose, tracked, age, limits)
    xy = (0.0, 0.0, yaw)
    evading = run_into_at_rest(xy, twist_vw, tracked, age, limits.settings())
    if not evading:
        assert out == guarded(command, twist, pose, tracked, age)
    if out.v == 0.0:
        assert abs(twist.v) <= ROBOT.max_accel * PERIOD  # a standstill it can reach at once
        return
    held = limits._replace(restart=0.0) if evading else limits
    if shortfall(out, NO_POINTS, tracked, xy, held, age) <= PASS:
        assert clearance_while_moving(pose, twist, out, tracked, age, held.restart) >= -1e-9
    else:
        assert out == braking_continuation(twist, ROBOT, PERIOD)


@settings(max_examples=150, derandomize=True, deadline=None, database=None)
@given(
    twists, changes, changes, st.floats(-math.pi, math.pi),
    st.lists(obstacle, min_size=1, max_size=3), st.booleans(),
)  # fmt: skip
def test_after_an_admissible_command_there_is_always_an_admissible_one(
    twist_vw: tuple[float, float],
    first: tuple[float, float],
    then: tuple[float, float],
    yaw: float,
    rows: list[tuple[float, ...]],
    fresh_scan: bool,
) -> None:
    # The induction behind "no contact while moving": one period after an admissible command,
    # with the obstacles where they were predicted (seen afresh, or still the old scan), any
    # command the planner asks for is guarded into an admissible one, never into a fallback:
    # the braking continuation of the last command is admissible.
    twist, pose, tracked = Twist2D(*twist_vw), Pose2D(0.0, 0.0, yaw), scene(rows)
    sent = guarded(within_reach(twist, first), twist, pose, tracked)
    assume(sent.v != 0.0 and shortfall(sent, NO_POINTS, tracked, (0.0, 0.0, yaw), LIMITS) <= PASS)
    after = step_kinematic(RobotState(pose, twist), sent, ROBOT, PERIOD)
    centres, velocities, radii, stds, paces = tracked
    age = 0.0 if fresh_scan else PERIOD
    seen = (
        (centres + velocities * PERIOD, velocities, radii, stds, paces) if fresh_scan else tracked
    )
    out = guarded(within_reach(after.twist, then), after.twist, after.pose, seen, age)
    if out.v != 0.0:
        xy = (after.pose.x, after.pose.y, after.pose.yaw)
        assert shortfall(out, NO_POINTS, seen, xy, LIMITS, age) <= PASS
        assert clearance_while_moving(after.pose, after.twist, out, seen, age) >= -1e-9


def step_away(limits: GuardLimits, seconds: float = 5.0) -> tuple[float, float, float]:
    """A robot at rest at the origin heading +x, a walker paused 0.1 m ahead of it (pace
    1 m/s: it may walk on any moment) and another walking at it from 2 m to its left at
    0.8 m/s; a planner asking to back away at 0.5 m/s every period, guarded by ``limits``. The
    smallest true gap to either walker while the robot moves, at rest, and the robot's x (m)."""
    state = RobotState(Pose2D(0.0, 0.0, 0.0), Twist2D(0.0, 0.0))
    moving_gap = resting_gap = math.inf
    for k in range(round(seconds / PERIOD)):
        t = k * PERIOD
        seen = discs((0.6, 0.0, 0.0, 0.0, 0.25), (0.0, 2.0 - 0.8 * t, 0.0, -0.8, 0.25), pace=1.0)
        command = limit_command(Twist2D(-0.5, 0.0), state.twist, ROBOT, PERIOD)
        sent = guarded(command, state.twist, state.pose, seen, limits=limits)
        for j in range(SAMPLES + 1):
            dt = PERIOD * j / SAMPLES
            p = integrate_unicycle(state.pose, sent, dt)
            walkers = ((0.6, 0.0), (0.0, 2.0 - 0.8 * (t + dt)))
            gap = min(math.hypot(x - p.x, y - p.y) - 0.5 for x, y in walkers)
            if sent.v != 0.0:
                moving_gap = min(moving_gap, gap)
            else:
                resting_gap = min(resting_gap, gap)
        state = step_kinematic(state, sent, ROBOT, PERIOD)
    return moving_gap, resting_gap, state.pose.x


def test_a_robot_steps_out_of_the_way_of_a_walker_rather_than_wait_to_be_hit() -> None:
    # Held to the paused walker's restart spread alone, the robot may not move (backing away
    # from it sweeps less than the spread grows) and the other walker walks into it at rest.
    # With guard_rest_horizon the paused walker is held to its velocity, so the robot backs
    # out of the walker's way, and meets neither while moving.
    moving_gap, resting_gap, x = step_away(LIMITS)
    assert x == 0.0 and resting_gap < 0.0
    moving_gap, resting_gap, x = step_away(EVADING)
    assert moving_gap > 0.0 and resting_gap > 0.0 and x < -0.5


def full_ahead(twist: Twist2D) -> Twist2D:
    """The adversarial planner: as fast as it can, straight on."""
    return Twist2D(min(twist.v + ROBOT.max_accel * PERIOD, ROBOT.max_speed), 0.0)


def drive_past(
    walker: tuple[float, float, float, float, float],
    speed: float,
    seconds: float = 10.0,
    appears: float = 0.0,
    stands_until: float = 0.0,
) -> tuple[float, float, float]:
    """The guard alone against one walker ``(x, y, vx, vy, radius)`` at t = 0, standing until
    ``stands_until`` and from then on moving at ``(vx, vy)`` (its pace, known while it stands),
    seen afresh every period from ``appears`` on, the robot starting at the origin heading +x at
    ``speed`` and asking for full speed ahead every period: the smallest true gap while the
    robot moves, the smallest at rest and how far it got (m)."""
    state = RobotState(Pose2D(0.0, 0.0, 0.0), Twist2D(speed, 0.0))
    x, y, vx, vy, radius = walker
    pace = math.hypot(vx, vy)

    def place(t: float) -> tuple[float, float]:
        walked = max(t - stands_until, 0.0)
        return x + vx * walked, y + vy * walked

    moving_gap = resting_gap = math.inf
    for k in range(round(seconds / PERIOD)):
        t = k * PERIOD
        u = (vx, vy) if t >= stands_until else (0.0, 0.0)
        seen = discs((*place(t), *u, radius), pace=pace) if t >= appears else discs()
        command = limit_command(full_ahead(state.twist), state.twist, ROBOT, PERIOD)
        sent = guarded(command, state.twist, state.pose, seen)
        for j in range(SAMPLES + 1):
            dt = PERIOD * j / SAMPLES
            p = integrate_unicycle(state.pose, sent, dt)
            ox, oy = place(t + dt)
            gap = math.hypot(ox - p.x, oy - p.y) - 0.25 - radius
            if sent.v != 0.0:
                moving_gap = min(moving_gap, gap)
            else:
                resting_gap = min(resting_gap, gap)
        state = step_kinematic(state, sent, ROBOT, PERIOD)
    return moving_gap, resting_gap, state.pose.x


@pytest.mark.parametrize("speed", [0.0, 0.4, 0.8])
@pytest.mark.parametrize("walker_speed", [0.3, 0.7, 1.0])
@pytest.mark.parametrize("offset", [-0.6, -0.2, 0.0, 0.2, 0.6])
def test_a_walker_timed_to_meet_the_robot_in_its_lane(
    speed: float, walker_speed: float, offset: float
) -> None:
    # The walker crosses 2 m ahead, timed to reach the robot's line ``offset`` s after the
    # robot, driving full speed ahead, would be there: the guard holds it back until the lane
    # is clear, or lets it through in front of the walker, and it never touches it moving.
    meet = 2.0
    reach = (meet - speed * speed / 2.0) / ROBOT.max_speed if speed < ROBOT.max_speed else 0.0
    arrive = max(0.0, (ROBOT.max_speed - speed) / ROBOT.max_accel) + reach + offset
    walker = (meet, -walker_speed * arrive, 0.0, walker_speed, 0.25)
    moving_gap, _, travelled = drive_past(walker, speed)
    assert moving_gap > 0.0
    assert travelled > meet + 2.0  # it got past


@pytest.mark.parametrize("angle", [30.0, 60.0, 90.0, 120.0, 150.0])
def test_a_walker_coming_from_the_side_at_the_top_tracked_speed(angle: float) -> None:
    # 1 m/s, aimed at where the robot will be 1.5 s on at full speed, from either side.
    for side in (1.0, -1.0):
        heading = side * math.radians(angle)
        target = (0.4 + ROBOT.max_speed * 1.5, 0.0)
        walker = (
            target[0] - 1.5 * math.cos(heading), target[1] - 1.5 * math.sin(heading),
            math.cos(heading), math.sin(heading), 0.3,
        )  # fmt: skip
        moving_gap, _, _ = drive_past(walker, 0.8)
        assert moving_gap > 0.0


@pytest.mark.parametrize("restart", [0.0, 0.5, 1.0, 1.5, 2.0, 3.0])
@pytest.mark.parametrize("angle", [90.0, 135.0, 180.0])
def test_a_paused_walker_that_walks_on_at_once(restart: float, angle: float) -> None:
    # A walker stands 1.5 m ahead of a robot at rest, then walks at its pace of 0.9 m/s at
    # the robot's course (across it, or straight at it) the instant the robot has built up
    # speed: its constant-velocity prediction said it stands. The guard grows a paused
    # track's disc by its pace, so the robot never meets it moving.
    heading = math.radians(angle)
    walker = (1.5, -0.8 * math.sin(heading), 0.9 * math.cos(heading), 0.9 * math.sin(heading), 0.25)
    moving_gap, _, _ = drive_past(walker, 0.0, seconds=6.0, stands_until=restart)
    assert moving_gap > 0.0


TURN = 2.0
"""The lateral acceleration (m/s^2) the turning walkers below keep to, and the guard allows."""


@pytest.mark.parametrize("bend", [-1.0, 1.0])
@pytest.mark.parametrize("starts", [(2.5, -1.2, 90.0), (3.0, 1.2, -90.0), (4.0, 0.3, 180.0)])
def test_a_walker_turning_toward_the_robot_outside_its_straight_prediction(
    bend: float, starts: tuple[float, float, float]
) -> None:
    # A walker at 0.9 m/s on a circle of lateral acceleration TURN (either way), seen every
    # period with its true velocity: each prediction is a straight line that its walk leaves
    # at once. The guard's turn margin (``turn_accel``) covers it, and the robot, asking for
    # full speed ahead throughout, never meets it moving.
    limits = LIMITS._replace(turn_accel=TURN)
    x0, y0, heading = starts[0], starts[1], math.radians(starts[2])
    speed, radius = 0.9, 0.25
    rate = bend * TURN / speed  # its heading's turn rate (rad/s)

    def walker(t: float) -> tuple[float, float, float, float, float]:
        h = heading + rate * t
        x = x0 + speed / rate * (math.sin(h) - math.sin(heading))
        y = y0 - speed / rate * (math.cos(h) - math.cos(heading))
        return x, y, speed * math.cos(h), speed * math.sin(h), radius

    state = RobotState(Pose2D(0.0, 0.0, 0.0), Twist2D(0.0, 0.0))
    for k in range(round(6.0 / PERIOD)):
        t = k * PERIOD
        command = limit_command(full_ahead(state.twist), state.twist, ROBOT, PERIOD)
        sent = guarded(command, state.twist, state.pose, discs(walker(t)), limits=limits)
        for j in range(SAMPLES + 1):
            dt = PERIOD * j / SAMPLES
            p = integrate_unicycle(state.pose, sent, dt)
            wx, wy, _, _, _ = walker(t + dt)
            if sent.v != 0.0:
                assert math.hypot(wx - p.x, wy - p.y) - ROBOT.radius - radius > 0.0
        state = step_kinematic(state, sent, ROBOT, PERIOD)


def test_at_full_speed_a_walker_appears_ahead() -> None:
    # A walker crossing at 0.7 m/s is first seen at t = 0, `ahead` metres in front of a robot
    # doing full speed. Where braking at once keeps out of its predicted disc, the guard keeps
    # the robot out of it while moving; nearer, nothing can, and it brakes as hard as it can.
    robot = Pose2D(0.0, 0.0, 0.0)
    twist = Twist2D(ROBOT.max_speed, 0.0)
    kept = 0
    for ahead in np.arange(0.6, 2.6, 0.1):
        walker = (float(ahead), -0.6, 0.0, 0.7, 0.25)
        first = guarded(full_ahead(twist), twist, robot, discs(walker))
        if clearance_while_moving(robot, twist, first, discs(walker)) >= 0.0:
            kept += 1
            assert drive_past(walker, ROBOT.max_speed)[0] > 0.0
        else:
            assert first == braking_continuation(twist, ROBOT, PERIOD)
    assert 0 < kept < 20  # both cases occur


ROOM = (10.0, 8.0)
"""The closed-loop runs' walled room (m): the robot drives across it on y = 4."""


def scenario(tmp_path: Path, name: str, obstacles: list[dict[str, Any]]) -> Path:
    """The room and a run across it, from (1, 4) facing the goal (9, 4)."""
    save_map(walled_grid(*ROOM, 0.05, wall=0.1), tmp_path / f"{name}_map.yaml")
    path = tmp_path / f"{name}.yaml"
    fields = {
        "map": f"{name}_map.yaml", "start": [1.0, 4.0, 0.0], "goal": [9.0, 4.0],
        "robot": {"radius": 0.25}, "obstacles": obstacles, "timeout": 40.0,
    }  # fmt: skip
    path.write_text(yaml.safe_dump(fields), encoding="utf-8")
    return path


def walker_across(x: float, speed: float, offset: float, up: bool) -> dict[str, Any]:
    """A walker crossing the room once at ``x``, straight and at constant ``speed`` from before
    the run starts, timed to cross the robot's line ``offset`` s after the robot, at full speed
    from the start, would be there."""
    robot_there = 0.8 + (x - 1.0 - 0.32) / 0.8  # accelerate to 0.8 m/s, then hold it
    ends = [[x, 0.45], [x, ROOM[1] - 0.45]]
    return {
        "radius": 0.25, "speed": speed, "motion": "once",
        "start_time": robot_there + offset - (4.0 - 0.45) / speed,
        "waypoints": ends if up else ends[::-1],
    }  # fmt: skip


def true_gaps(result: Any) -> npt.NDArray[np.float64]:
    """Per recorded cycle, the robot disc's true gap to each obstacle."""
    xy = result.trajectory[:, None, 1:3]
    offset = result.obstacle_tracks - xy
    return np.hypot(offset[..., 0], offset[..., 1]) - result.obstacle_radii - 0.25


@pytest.mark.parametrize(
    "walkers",
    [
        [(4.0, 0.7, 0.0, True)],  # at the robot's line just when the robot would be
        [(4.0, 0.7, 0.3, False), (5.0, 0.5, -0.4, True)],
        [(3.5, 0.6, -0.3, True), (4.1, 0.6, 0.0, False), (4.7, 0.6, 0.3, True)],  # three lanes
    ],
)
def test_closed_loop_walkers_that_keep_their_velocity_never_meet_the_moving_robot(
    tmp_path: Path, walkers: list[tuple[float, float, float, bool]]
) -> None:
    # The whole hybrid in the simulator, lidar and tracker included, against walkers that
    # cross the room once at constant velocity (the prediction, exactly): no contact, and
    # wherever the robot moved, its true gap stayed positive. It still gets there.
    path = scenario(tmp_path, "walkers", [walker_across(*w) for w in walkers])
    result = run(load_scenario(path))
    assert result.outcome is Outcome.REACHED and result.collisions == 0
    assert true_gaps(result).min() > 0.0
