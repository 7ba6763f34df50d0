"""The hybrid navigator's decisions: sub-goal rules, stall escapes, replanning and honest outcomes.

The robot is driven by a tiny kinematic point integration (pose += step * direction, refused when
it would enter an obstacle cell: a bumper) and sees a synthetic scan (the centres of the world's
obstacle cells in range), so only the navigator's logic is under test.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt
import pytest
from helpers.worlds import walled_room

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.local.apf import FieldTerms, PotentialFieldPlanner
from zenav.local.apf_params import ApfParams
from zenav.local.dwa import DwaParams, DwaPlanner
from zenav.local.limits import RobotLimits
from zenav.local.obstacle_model import ObstacleModel
from zenav.local.types import (
    LocalCommand,
    LocalPlanner,
    Observation,
    Pose2D,
    TrackedObstacle,
    Twist2D,
)
from zenav.navigation import (
    Event,
    InProcessPlanner,
    Navigator,
    NavigatorParams,
    NavigatorStep,
    Outcome,
    ProgressMonitor,
    ProgressParams,
    SubGoal,
    SubGoalKind,
    SubGoalParams,
    SubGoalQueue,
)
from zenav.navigation.replanner import PlanTicket, Replanner, RouteQuery
from zenav.navigation.route import RouteFollower
from zenav.params import replace_fields
from zenav.perception.scan_frame import MapMatch, ScanFrame
from zenav.planning.geometry import polyline_gap
from zenav.planning.global_planner import GlobalPlan, GlobalPlannerParams, plan_path
from zenav.sim.lidar import cast_rays, chessboard_clearance
from zenav.sim.robot import integrate_unicycle

RES = 0.25
DT = 0.1
STEP = 0.1
SCAN_RANGE = 3.0


# ----------------------------------------------------------------------------- stand-ins


class StraightPlanner:
    """The naive local planner: head straight for ``obs.goal`` at one step per cycle."""

    def reset(self) -> None:
        pass

    def compute(self, obs: Observation) -> LocalCommand:
        dx, dy = obs.goal[0] - obs.pose.x, obs.goal[1] - obs.pose.y
        norm = math.hypot(dx, dy)
        if norm < 1e-9:
            return LocalCommand(Twist2D(), (0.0, 0.0))
        return LocalCommand(Twist2D(STEP / DT, 0.0), (dx / norm, dy / norm))


class StillPlanner:
    """A planner stuck in a local minimum: it never moves."""

    def reset(self) -> None:
        pass

    def compute(self, obs: Observation) -> LocalCommand:
        return LocalCommand(Twist2D(), (0.0, 0.0))


@dataclass
class ParkPlanner:
    """Drives to a fixed point and parks there, whatever the sub-goal."""

    point: tuple[float, float]

    def reset(self) -> None:
        pass

    def compute(self, obs: Observation) -> LocalCommand:
        dx, dy = self.point[0] - obs.pose.x, self.point[1] - obs.pose.y
        norm = math.hypot(dx, dy)
        if norm < STEP:
            return LocalCommand(Twist2D(), (0.0, 0.0))
        return LocalCommand(Twist2D(STEP / DT, 0.0), (dx / norm, dy / norm))


# ----------------------------------------------------------------------------- worlds


def empty_room() -> npt.NDArray[np.int8]:
    """A 10 m room: 40 x 40 cells inside one-cell walls."""
    return walled_room(10.0, 10.0, RES)


def costmap_of(data: npt.NDArray[np.int8]) -> Costmap:
    return inflate(
        OccupancyGrid(data, RES), InflationParams(robot_radius=0.3, inflation_radius=0.3)
    )


def pillar_room() -> npt.NDArray[np.int8]:
    """A 10 m room with a pillar (x 4.5-5.5, y 3.5-6.5): equal routes above and below it."""
    data = empty_room()
    data[14:26, 18:22] = OCCUPIED
    return data


def u_trap_room() -> npt.NDArray[np.int8]:
    """A U open towards the start: its bottom at x = 5.5, arms at y = 3.5 and 6.5."""
    data = empty_room()
    data[14:27, 22] = OCCUPIED
    data[14, 12:23] = OCCUPIED
    data[26, 12:23] = OCCUPIED
    return data


def fake_scan(world: npt.NDArray[np.bool_], pose: Pose2D) -> npt.NDArray[np.float64]:
    """Centres of the world's obstacle cells within SCAN_RANGE (no occlusion)."""
    rows, cols = np.nonzero(world)
    points = np.column_stack(((cols + 0.5) * RES, (rows + 0.5) * RES))
    near = np.hypot(points[:, 0] - pose.x, points[:, 1] - pose.y) <= SCAN_RANGE
    return points[near]


def see(
    nav: Navigator,
    stamp: float,
    pose: Pose2D,
    points: npt.ArrayLike,
    tracks: tuple[TrackedObstacle, ...] = (),
    clear: npt.ArrayLike | None = None,
) -> None:
    """Hand ``nav`` the frame of a scan at ``pose`` (returns ``points``, beams that met nothing
    ending at ``clear``), split by its static map and with ``tracks`` attached, as the local
    stack does."""
    match = MapMatch.from_costmap(nav.costmap)
    frame = ScanFrame.of_points(stamp, (pose.x, pose.y), points, clear, match)
    nav.observe(frame.with_tracks(tracks))


def quiet_params(**overrides: object) -> NavigatorParams:
    """Test defaults: a point-sized collision check (the scan returns cell centres)."""
    values: dict[str, object] = {"collision_radius": 0.05}
    values.update(overrides)
    return NavigatorParams(**values)  # type: ignore[arg-type]


@dataclass
class Run:
    outcome: Outcome | None
    steps: list[NavigatorStep] = field(default_factory=list)
    stamps: list[float] = field(default_factory=list)
    poses: list[Pose2D] = field(default_factory=list)

    def events(self) -> list[str]:
        return [event for step in self.steps for event in step.events]

    def stamps_of(self, event: Event) -> list[float]:
        return [t for t, s in zip(self.stamps, self.steps, strict=True) if event in s.events]


def drive(
    nav: Navigator,
    world: npt.NDArray[np.bool_],
    start: tuple[float, float],
    goal: tuple[float, float],
    limit_s: float = 120.0,
    world_at: Callable[[float], npt.NDArray[np.bool_]] | None = None,
    on_step: Callable[[float, Navigator], Pose2D | None] | None = None,
    unicycle: bool = False,
) -> Run:
    """Run the navigator with the bumper robot until it decides (or the caller's timeout).

    The point robot moves ``STEP`` along the commanded direction; the ``unicycle`` follows cmd_vel.
    """
    pose = Pose2D(start[0], start[1], 0.0)
    twist = Twist2D()
    started = nav.start(0.0, pose, goal)
    run = Run(started)
    k = 0
    while run.outcome is None:
        stamp = k * DT
        current = world if world_at is None else world_at(stamp)
        if on_step is not None:
            pose = on_step(stamp, nav) or pose
        if nav.check_timeout(stamp, limit_s) is not None:
            run.outcome = nav.outcome
            break
        see(nav, stamp, pose, fake_scan(current, pose))
        out = nav.step(stamp, pose, twist)
        run.steps.append(out)
        run.stamps.append(stamp)
        run.poses.append(pose)
        run.outcome = out.outcome
        if unicycle:
            twist = out.command.cmd_vel
            nxt = integrate_unicycle(pose, twist, DT)
        else:
            dx, dy = out.command.direction
            nxt = Pose2D(pose.x + STEP * dx, pose.y + STEP * dy, pose.yaw)
        row, col = int(nxt.y // RES), int(nxt.x // RES)
        if not world[row, col] and not current[row, col]:
            pose = nxt
        k += 1
    return run


# ----------------------------------------------------------------------------- sub-goal queue

ROUTE = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (4.0, 2.0)]


def test_queue_targets_key_nodes_in_turn_and_ends_at_the_final_goal() -> None:
    queue = SubGoalQueue(ROUTE)
    assert queue.current.point == (2.0, 0.0) and len(queue) == 3
    assert queue.update((1.0, 0.0)) == ()
    assert queue.update((1.8, 0.1)) == (Event.SUBGOAL_REACHED,)
    assert queue.current.point == (2.0, 2.0)
    assert queue.update((2.0, 1.8)) == (Event.SUBGOAL_REACHED,)
    assert queue.is_final and queue.current.kind is SubGoalKind.FINAL
    # The final goal is neither reached, passed nor skipped by the queue.
    assert queue.update((4.0, 2.0)) == ()
    assert queue.update((5.0, 2.0)) == ()
    assert not queue.skip()
    assert queue.current.point == (4.0, 2.0)


def test_queue_advances_a_passed_key_node_only_near_it() -> None:
    queue = SubGoalQueue(ROUTE)
    # Beyond x = 2 on the incoming segment but 2.2 m away: not passed (pass_radius 1 m).
    assert queue.update((2.5, -2.1)) == ()
    # Overshot by 0.6 m, within the pass radius: passed, although never within the reach radius.
    assert queue.update((2.6, 0.2)) == (Event.SUBGOAL_PASSED,)
    assert queue.current.point == (2.0, 2.0)
    # Short of the node on its incoming segment: not passed.
    assert queue.update((2.6, 1.0)) == ()


def test_queue_skips_key_nodes_inside_an_obstacle_influence_but_never_the_final_goal() -> None:
    queue = SubGoalQueue(ROUTE, SubGoalParams(obstacle_influence=1.0))
    walker = TrackedObstacle(position=(2.0, 1.0), velocity=(0.5, 0.0), radius=0.3)
    # Both (2, 0) and (2, 2) lie within r of the walker's edge: both are dropped (paper Fig. 8).
    assert queue.update((0.0, 0.0), [walker]) == (Event.SUBGOAL_SKIPPED, Event.SUBGOAL_SKIPPED)
    assert queue.is_final
    on_goal = TrackedObstacle(position=(4.0, 2.0), velocity=(0.0, 0.0), radius=0.3)
    assert queue.update((0.0, 0.0), [on_goal]) == ()
    assert queue.current.point == (4.0, 2.0)


def test_queue_skips_a_key_node_crowded_by_new_scan_points() -> None:
    queue = SubGoalQueue(ROUTE, SubGoalParams(scan_clearance=0.5))
    far = np.array([[2.0, 0.8], [0.0, 3.0]])
    assert queue.update((0.0, 0.0), obstacle_points=far) == ()
    near = np.array([[2.3, 0.2]])
    assert queue.update((0.0, 0.0), obstacle_points=near) == (Event.SUBGOAL_SKIPPED,)
    assert queue.current.point == (2.0, 2.0)


def test_virtual_subgoal_comes_first_and_is_reached_only_by_radius() -> None:
    queue = SubGoalQueue(ROUTE)
    queue.push_virtual((1.0, 1.0), anchor=(0.0, 0.0))
    assert queue.current.kind is SubGoalKind.VIRTUAL and len(queue) == 4
    assert queue.update((1.5, 1.5)) == ()  # beyond it, but a virtual sub-goal is never "passed"
    assert queue.update((1.1, 0.9)) == (Event.VIRTUAL_REACHED,)
    assert queue.current.point == (2.0, 0.0)


def test_route_of_one_point_is_the_final_goal() -> None:
    queue = SubGoalQueue([(1.0, 1.0)])
    assert queue.is_final and queue.final == (1.0, 1.0)


# ----------------------------------------------------------------------------- progress monitor


def test_no_progress_fires_after_the_window_and_progress_defers_it() -> None:
    monitor = ProgressMonitor(ProgressParams(window_s=2.0, min_progress=0.3))
    stamps = np.arange(0.0, 5.0, 0.1)
    fired = [t for t in stamps if monitor.update(float(t), 5.0, 9.0).no_progress]
    assert fired and fired[0] == pytest.approx(2.0)

    monitor.reset()
    verdicts = []
    for t in stamps:  # 0.2 m per second: one 0.3 m improvement every 1.5 s
        distance = 5.0 - 0.2 * float(t)
        verdicts.append(monitor.update(float(t), distance, distance + 4.0).no_progress)
    assert not any(verdicts)


def test_progress_towards_the_final_goal_alone_counts() -> None:
    monitor = ProgressMonitor(ProgressParams(window_s=2.0, min_progress=0.3))
    for t in np.arange(0.0, 5.0, 0.1):
        status = monitor.update(float(t), 5.0, 9.0 - 0.5 * float(t))
        assert not status.stalled


def test_reset_gives_a_full_window() -> None:
    monitor = ProgressMonitor(ProgressParams(window_s=2.0))
    for t in np.arange(0.0, 1.95, 0.1):
        assert not monitor.update(float(t), 5.0, 9.0).no_progress
    monitor.reset(1.9)
    assert not monitor.update(3.8, 5.0, 9.0).no_progress
    assert monitor.update(3.9, 5.0, 9.0).no_progress


def test_standing_still_stalls_however_often_the_target_is_reset() -> None:
    # Each replan hands the robot a new target at its own position (reset every 2 s, a target
    # distance that "improves" each time): the distance window never fills, the robot's own
    # displacement does. Moving 0.4 m restarts it; a verdict starts the next window.
    params = ProgressParams(window_s=6.0, min_progress=0.3, still_window_s=5.0)
    monitor = ProgressMonitor(params)
    fired = []
    for k in range(121):
        t = 0.1 * k
        if k % 20 == 0:
            monitor.reset(t)
        x = 0.4 if t >= 3.0 else 0.01 * (k % 3)  # jitters in place, steps 0.4 m at 3 s
        if monitor.update(t, 5.0 - 0.35 * (k % 20 == 0), 9.0, position=(x, 0.0)).no_progress:
            fired.append(round(t, 1))
    assert fired == [8.0]
    monitor = ProgressMonitor(params)  # driving 0.05 m per cycle, targets reset as often
    for k in range(100):
        if k % 20 == 0:
            monitor.reset(0.1 * k)
        assert not monitor.update(0.1 * k, 5.0, 9.0, position=(0.05 * k, 0.0)).stalled


def test_yaw_rate_oscillation_in_place_is_a_stall_but_a_zigzag_that_advances_is_not() -> None:
    params = ProgressParams(window_s=10.0, oscillation_window_s=2.0, max_sign_changes=6)
    monitor = ProgressMonitor(params)
    first = None
    for k in range(40):
        status = monitor.update(k * 0.1, 5.0, 9.0, yaw_rate=0.8 * (-1) ** k)
        if status.oscillating and first is None:
            first = k * 0.1
    assert first == pytest.approx(2.0)
    assert not ProgressMonitor(params).update(0.0, 5.0, 9.0).stalled

    monitor = ProgressMonitor(params)
    for k in range(60):
        t = k * 0.1
        status = monitor.update(t, 5.0 - 0.5 * t, 9.0 - 0.5 * t, yaw_rate=0.8 * (-1) ** k)
        assert not status.stalled


def test_heading_oscillation_of_the_commanded_direction() -> None:
    params = ProgressParams(window_s=10.0, oscillation_window_s=2.0, max_sign_changes=6)
    monitor = ProgressMonitor(params)
    left, right = (math.cos(0.4), math.sin(0.4)), (math.cos(-0.4), math.sin(-0.4))
    verdicts = [
        monitor.update(k * 0.1, 5.0, 9.0, direction=left if k % 2 else right).oscillating
        for k in range(40)
    ]
    assert verdicts[-1] and not any(verdicts[:15])
    # A steady turn (heading changes of one sign) is no oscillation.
    monitor = ProgressMonitor(params)
    for k in range(40):
        heading = 0.1 * k
        status = monitor.update(k * 0.1, 5.0, 9.0, direction=(math.cos(heading), math.sin(heading)))
        assert not status.oscillating


# ----------------------------------------------------------------------------- route pieces


def test_a_route_is_blocked_after_block_cycles_and_its_carrot_runs_along_it() -> None:
    costmap = costmap_of(empty_room())
    plan = plan_path(costmap, (2.0, 5.0), (8.0, 5.0))
    params = quiet_params(block_cycles=2)
    route = RouteFollower(plan, costmap, params, 0.05)
    final = SubGoal((8.0, 5.0), (2.0, 5.0), SubGoalKind.FINAL)
    box = np.array([[3.5, 5.1]])  # on the route, 1.5 m ahead
    assert route.follow(0.0, (2.0, 5.0), box, final) == [] and not route.blocked
    assert route.follow(0.1, (2.0, 5.0), box, final) == [Event.PATH_BLOCKED] and route.blocked
    assert route.follow(0.2, (2.0, 5.0), box, final) == [] and route.blocked  # said once
    assert route.follow(0.3, (2.0, 5.0), box[:0], final) == [] and not route.blocked
    assert route.remaining_length((2.0, 5.0)) == pytest.approx(6.0)
    ahead = route.point_ahead(0.5)
    assert ahead is not None and ahead == pytest.approx((2.5, 5.0))
    assert route.point_ahead(6.0) is None  # beyond the route's end


def test_replanning_is_due_when_needed_or_periodic_never_within_the_minimum_interval() -> None:
    costmap = costmap_of(empty_room())
    params = quiet_params(replan_min_interval_s=2.0, replan_period_s=5.0)
    replanner = Replanner(InProcessPlanner(), costmap, (8.0, 5.0), params, stamp=10.0)
    assert not replanner.due(11.9, needed=True)  # the first plan counts
    assert replanner.due(12.0, needed=True)
    assert not replanner.due(14.9, needed=False) and replanner.due(15.0, needed=False)


# ----------------------------------------------------------------------------- navigator


class SeeingPlanner(StillPlanner):
    """Records the tracked obstacles it is handed."""

    def __init__(self) -> None:
        self.seen: list[tuple[TrackedObstacle, ...]] = []

    def compute(self, obs: Observation) -> LocalCommand:
        self.seen.append(obs.obstacles)
        return super().compute(obs)


Disc = tuple[tuple[float, float], float]  # centre (m), radius (m)


def disc_beams(
    pose: Pose2D, discs: list[Disc], range_max: float = 20.0
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """The returns of a 360-beam lidar at ``pose`` in the empty room with ``discs`` in it, and
    the ends (at ``range_max``) of its beams that met nothing (none by default: the room is
    within range)."""
    angles = np.linspace(-math.pi, math.pi, 360, endpoint=False)
    beams = np.column_stack((np.cos(angles), np.sin(angles)))
    centres = np.array([c for c, _ in discs], dtype=np.float64).reshape(-1, 2)
    radii = np.array([r for _, r in discs], dtype=np.float64)
    field = chessboard_clearance(empty_room() > 0)
    here = (pose.x, pose.y, 0.0)
    ranges = cast_rays(field, RES, 0.0, 0.0, here, beams, range_max, centres, radii)
    hit = np.isfinite(ranges)
    origin = np.array([pose.x, pose.y])
    return origin + ranges[hit, None] * beams[hit], origin + range_max * beams[~hit]


def disc_scan(pose: Pose2D, discs: list[Disc]) -> npt.NDArray[np.float64]:
    """The returns of :func:`disc_beams` alone."""
    return disc_beams(pose, discs)[0]


def watch(
    nav: Navigator, here: Pose2D, stamps: list[float], world: Callable[[float], list[Disc]],
    tracks: Callable[[float], tuple[TrackedObstacle, ...]], range_max: float = 20.0,
    clear: bool = True,
) -> list[NavigatorStep]:  # fmt: skip
    """Step ``nav`` at ``stamps`` with the scan of ``world(t)`` (its beams that met nothing
    passed too unless not ``clear``) and the tracks ``tracks(t)``."""
    steps = []
    for t in stamps:
        points, ends = disc_beams(here, world(t), range_max)
        free = ends if clear else None
        see(nav, t, here, points, tracks(t), free)
        steps.append(nav.step(t, here))
    return steps


def pacing(t: float, centre: tuple[float, float], axis: int) -> tuple[Disc, TrackedObstacle]:
    """A person (radius 0.25 m) pacing 1 m to and fro at 0.5 m/s along ``axis`` (0: x, 1: y)
    about ``centre``: the disc a scan sees and its (true) track."""
    phase = (0.5 * t) % 2.0
    along, speed = (phase - 0.5, 0.5) if phase < 1.0 else (1.5 - phase, -0.5)
    position = (centre[0] + along * (axis == 0), centre[1] + along * (axis == 1))
    velocity = (speed * (axis == 0), speed * (axis == 1))
    return (position, 0.25), TrackedObstacle(position, velocity, 0.25, track_id=7)


@pytest.mark.parametrize(
    ("lane_memory", "pause_walk", "kept"),
    [(30.0, 1.0, True), (2.0, 1.0, False), (30.0, 2.0, False)],
)
def test_the_local_planner_is_handed_moving_tracks_and_ones_that_just_slowed_down(
    lane_memory: float, pause_walk: float, kept: bool
) -> None:
    planner = SeeingPlanner()
    params = quiet_params(moving_speed=0.1, lane_memory=lane_memory, pause_walk=pause_walk)
    nav = Navigator(costmap_of(empty_room()), planner, params)
    here = Pose2D(5.0, 1.0, 0.0)
    nav.start(0.0, here, (8.0, 8.0))

    def pacer_x(t: float) -> float:  # 0.5 m/s until 2.4 s, then 0.05 m/s, standing from 3.4 s
        return 4.0 + 0.5 * min(t, 2.4) + 0.05 * min(max(t - 2.4, 0.0), 1.0)

    def speed(t: float) -> float:
        return 0.5 if t <= 2.4 else 0.05 if t <= 3.4 else 0.0

    def world(t: float) -> list[Disc]:
        return [((3.0, 4.0), 0.2), ((pacer_x(t), 4.0), 0.2)]

    def tracks(t: float) -> tuple[TrackedObstacle, ...]:
        box = TrackedObstacle((3.0, 4.0), (0.02, 0.0), 0.2, track_id=1)  # standing throughout
        return box, TrackedObstacle((pacer_x(t), 4.0), (speed(t), 0.0), 0.2, track_id=2)

    watch(nav, here, [0.1 * k for k in range(1, 61)], world, tracks)
    handed = [[o.track_id for o in seen] for seen in planner.seen]
    # First seen, nothing is known to move. Then the pacer, crossing the robot's view, enters
    # space seen free: it is moving, and stays so for moving_memory (2 s) after it was last
    # fast (at 2.4 s) even when it stands. Having walked 1.25 m, it stays so for lane_memory,
    # with the pace it walked at: a paused walker may walk on (not one that walked less than
    # pause_walk, as a box whose fitted centre drifts). The box never is.
    assert handed[0] == [] and all(h == [2] for h in handed[5:40])
    assert handed[-1] == ([2] if kept else [])
    assert not any(1 in h for h in handed)
    paces = [math.hypot(*o.pace) for seen in planner.seen[30:] for o in seen if o.pace]
    assert paces and all(pace == pytest.approx(0.5) for pace in paces)


@pytest.mark.parametrize(("offset", "kept"), [(0.0, True), (1.0, False)])
def test_a_moving_track_lost_and_born_again_where_it_would_be_keeps_moving_with_its_pace(
    offset: float, kept: bool
) -> None:
    # A walker crossing the view at 0.5 m/s is tracked as 2 until 2.0 s, lost for 0.3 s, then
    # born again as 3, whose filtered velocity starts at 0 and takes until 3.0 s to build. Born
    # where 2 would be by now, 3 is 2 again: moving from its first sighting, at 2's pace. Born
    # 1 m (beyond rebirth_gap) off, it is a new track: nothing known of it until it moves.
    planner = SeeingPlanner()
    nav = Navigator(costmap_of(empty_room()), planner, quiet_params())
    here = Pose2D(5.0, 1.0, 0.0)
    nav.start(0.0, here, (8.0, 8.0))

    def walker(t: float) -> tuple[float, float]:
        return 3.0 + 0.5 * t, 4.0 + (offset if t >= 2.25 else 0.0)

    def tracks(t: float) -> tuple[TrackedObstacle, ...]:
        if t < 2.05:
            return (TrackedObstacle(walker(t), (0.5, 0.0), 0.2, track_id=2),)
        if t < 2.25:
            return ()
        return (TrackedObstacle(walker(t), (0.5 * (t >= 3.0), 0.0), 0.2, track_id=3),)

    watch(nav, here, [0.1 * k for k in range(1, 29)], lambda t: [(walker(t), 0.2)], tracks)
    reborn = [o for seen in planner.seen[22:] for o in seen]
    assert all(h == [2] for h in ([o.track_id for o in seen] for seen in planner.seen[8:20]))
    if kept:
        assert [o.track_id for o in reborn] == [3] * 6
        assert all(o.pace == pytest.approx((0.5, 0.0)) for o in reborn)
    else:
        assert reborn == []


def test_a_pacing_track_keeps_its_pace_through_a_turn_and_knows_its_lane() -> None:
    # A person pacing 1 m to and fro at 0.5 m/s: turning back at either end, its velocity goes
    # through 0, its pace (the fastest velocity of the last moving_memory) does not; once it
    # has walked its lane both ways, it is known to go on to the lane's end before turning back.
    planner = SeeingPlanner()
    nav = Navigator(costmap_of(empty_room()), planner, quiet_params())
    here = Pose2D(5.0, 1.0, 0.0)
    nav.start(0.0, here, (8.0, 8.0))
    watch(
        nav, here, [0.1 * k for k in range(1, 81)],
        lambda t: [pacing(t, (5.0, 4.0), 0)[0]], lambda t: (pacing(t, (5.0, 4.0), 0)[1],),
    )  # fmt: skip
    seen = [(0.1 * k, o) for k, handed in enumerate(planner.seen, start=1) for o in handed]
    assert all(math.hypot(*o.pace) == pytest.approx(0.5) for _, o in seen if o.pace)
    ends = (4.5, 5.5)
    for t, o in seen:
        assert o.pace is not None
        if t > 4.5:  # both ends seen
            end = ends[1] if o.pace[0] > 0.0 else ends[0]
            assert o.lane_ahead == pytest.approx(abs(end - o.position[0]), abs=0.06)
    assert any(t > 4.5 and o.lane_ahead > 0.5 for t, o in seen)


def test_a_box_whose_fitted_centre_drifts_is_not_moving_a_walker_is() -> None:
    # The centre fitted to a box drifts as the robot moves round it or another box hides part
    # of it: here 0.2 m/s for 2 s, which the filter reads as speed and which displaces the track
    # as much as a walker's. Only its returns tell them apart: the walker's enter space that
    # beams passed through a moment before, the box's stay where the beams stopped.
    planner = SeeingPlanner()
    nav = Navigator(costmap_of(empty_room()), planner, quiet_params())
    here = Pose2D(2.0, 2.0, 0.0)
    nav.start(0.0, here, (8.0, 8.0))

    def world(t: float) -> list[Disc]:
        return [((4.0, 4.0), 0.2), ((1.0 + 0.3 * t, 6.0), 0.2)]

    def tracks(t: float) -> tuple[TrackedObstacle, ...]:
        box = TrackedObstacle((3.8 + 0.2 * t, 4.0), (0.2, 0.0), 0.25, track_id=1)
        return box, TrackedObstacle((1.0 + 0.3 * t, 6.0), (0.3, 0.0), 0.2, track_id=2)

    watch(nav, here, [0.1 * k for k in range(1, 21)], world, tracks)
    handed = [[o.track_id for o in seen] for seen in planner.seen]
    assert all(h == [2] for h in handed[10:]) and not any(1 in h for h in handed)


@pytest.mark.parametrize("clear", [True, False])
def test_a_walker_in_open_space_is_seen_to_move_by_the_beams_that_met_nothing(
    clear: bool,
) -> None:
    # The lidar reaches 3 m and nothing stands behind the walker, who circles the robot 2 m
    # away: its returns enter space that only beams without a return saw free. Without them
    # there is no evidence that it moves.
    planner = SeeingPlanner()
    nav = Navigator(costmap_of(empty_room()), planner, quiet_params())
    here = Pose2D(5.0, 5.0, 0.0)
    nav.start(0.0, here, (8.0, 8.0))

    def centre(t: float) -> tuple[float, float]:
        return 5.0 + 2.0 * math.cos(0.15 * t), 5.0 + 2.0 * math.sin(0.15 * t)

    def world(t: float) -> list[Disc]:
        return [(centre(t), 0.2)]

    def tracks(t: float) -> tuple[TrackedObstacle, ...]:
        velocity = (-0.3 * math.sin(0.15 * t), 0.3 * math.cos(0.15 * t))
        return (TrackedObstacle(centre(t), velocity, 0.2, track_id=2),)

    watch(nav, here, [0.1 * k for k in range(1, 21)], world, tracks, range_max=3.0, clear=clear)
    handed = [[o.track_id for o in seen] for seen in planner.seen]
    assert all(h == ([2] if clear else []) for h in handed[10:])


def test_a_track_out_of_view_keeps_what_it_was() -> None:
    # No returns near a track (it coasts behind something): no evidence either way. One seen
    # moving stays moving for lane_memory; one never seen moving is not made so by its drift.
    planner = SeeingPlanner()
    nav = Navigator(costmap_of(empty_room()), planner, quiet_params(lane_memory=2.0))
    here = Pose2D(2.0, 2.0, 0.0)
    nav.start(0.0, here, (8.0, 8.0))

    def world(t: float) -> list[Disc]:
        return [((1.0 + 0.3 * t, 6.0), 0.2)] if t <= 1.0 else []

    def tracks(t: float) -> tuple[TrackedObstacle, ...]:
        ghost = TrackedObstacle((6.0 + 0.3 * t, 3.0), (0.3, 0.0), 0.2, track_id=1)
        return ghost, TrackedObstacle((1.0 + 0.3 * t, 6.0), (0.3, 0.0), 0.2, track_id=2)

    watch(nav, here, [0.1 * k for k in range(1, 36)], world, tracks)
    handed = [[o.track_id for o in seen] for seen in planner.seen]
    assert handed[5] == [2] and handed[25] == [2] and handed[-1] == []


@pytest.mark.parametrize("memory_s", [20.0, 0.0])
def test_a_blocker_out_of_view_keeps_the_route_round_it_while_remembered(memory_s: float) -> None:
    # A box on the straight route is seen for 3 s, then drops out of the scan (hidden, say,
    # behind another). Replans every second would take the straight route back through it;
    # remembered, the box keeps the route round it, forgotten (memory 0) it does not.
    params = quiet_params(blocker_memory_s=memory_s, replan_period_s=1.0, route_margin=0.0)
    nav = Navigator(costmap_of(empty_room()), StillPlanner(), params)
    here = Pose2D(1.0, 2.0, 0.0)
    nav.start(0.0, here, (8.0, 2.0))
    box = np.array([[4.0 + dx, 2.0 + dy] for dx in (-0.1, 0.0, 0.1) for dy in (-0.1, 0.0, 0.1)])
    for k in range(1, 31):
        see(nav, 0.1 * k, here, box)
        nav.step(0.1 * k, here)
    assert nav.plan is not None and polyline_gap(box, nav.plan.path) > 0.3  # replanned round it
    for k in range(31, 81):
        see(nav, 0.1 * k, here, np.empty((0, 2)))
        nav.step(0.1 * k, here)
    gap = polyline_gap(box, nav.plan.path)
    assert gap > 0.3 if memory_s else gap < 0.1


def test_hybrid_reaches_the_goal_around_a_pillar() -> None:
    data = pillar_room()
    nav = Navigator(costmap_of(data), StraightPlanner(), quiet_params())
    run = drive(nav, data > 0, (2.0, 5.0), (8.0, 5.0))
    assert run.outcome is Outcome.REACHED
    final = run.poses[-1]
    assert math.dist((final.x, final.y), (8.0, 5.0)) <= nav.params.goal_tolerance
    assert nav.plan is not None and len(nav.plan.key_nodes) >= 3
    # Each key node between start and goal is reached or passed, once.
    events = run.events()
    visited = events.count(Event.SUBGOAL_REACHED) + events.count(Event.SUBGOAL_PASSED)
    assert visited == len(nav.plan.key_nodes) - 2
    assert nav.escalations == nav.replans == nav.skips == nav.virtual_subgoals == 0
    # After the outcome the navigator only says stop.
    after = nav.step(999.0, final)
    assert after.outcome is Outcome.REACHED and after.command.direction == (0.0, 0.0)


def test_standalone_baseline_has_the_final_goal_as_its_only_subgoal() -> None:
    data = empty_room()
    nav = Navigator(costmap_of(data), StraightPlanner(), quiet_params(use_global_plan=False))
    run = drive(nav, data > 0, (2.0, 2.0), (8.0, 7.0))
    assert run.outcome is Outcome.REACHED and nav.plan is None
    assert {step.subgoal for step in run.steps} == {(8.0, 7.0)}


def test_no_path_for_an_unreachable_goal() -> None:
    data = empty_room()
    data[25:35, 25] = data[25:35, 35] = data[25, 25:36] = data[35, 25:36] = OCCUPIED
    costmap = costmap_of(data)
    start, goal = Pose2D(2.0, 2.0, 0.0), (7.5, 7.5)  # goal sealed inside a box
    nav = Navigator(costmap, StraightPlanner(), quiet_params())
    assert nav.start(0.0, start, goal) is Outcome.NO_PATH
    step = nav.step(0.1, start)
    assert step.outcome is Outcome.NO_PATH and step.command.direction == (0.0, 0.0)
    standalone = Navigator(costmap, StraightPlanner(), quiet_params(use_global_plan=False))
    assert standalone.start(0.0, start, (6.25, 7.5)) is Outcome.NO_PATH  # goal on the wall
    assert standalone.start(0.0, start, (7.5, 7.5)) is None  # no map knowledge: it will try


def test_reached_only_at_the_final_goal_not_at_an_intermediate_subgoal() -> None:
    data = pillar_room()
    probe = Navigator(costmap_of(data), StillPlanner(), quiet_params())
    assert probe.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None
    assert probe.plan is not None
    key_node = (float(probe.plan.key_nodes[1, 0]), float(probe.plan.key_nodes[1, 1]))

    params = quiet_params(goal_tolerance=0.25, subgoals=SubGoalParams(reach_radius=0.5))
    nav = Navigator(costmap_of(data), ParkPlanner(key_node), params)
    run = drive(nav, data > 0, (2.0, 5.0), (8.0, 5.0))
    assert Event.SUBGOAL_REACHED in run.events()
    assert Outcome.REACHED not in [s.outcome for s in run.steps]
    assert run.outcome is Outcome.STUCK
    last = run.poses[-1]
    assert math.dist((last.x, last.y), key_node) < STEP
    assert math.dist((last.x, last.y), (8.0, 5.0)) > params.goal_tolerance


# From here the key node after the first is already in sight (for a point robot), so skipping the
# first one is an escape that applies; with the look-ahead off, only the ladder may skip it.
SKIP_START = (2.0, 3.5)


def skip_params(**overrides: object) -> NavigatorParams:
    return quiet_params(collision_radius=0.0, lookahead_nodes=0, **overrides)


def test_escalation_order_is_skip_virtual_replan_stuck() -> None:
    data = pillar_room()
    window = 2.0
    params = skip_params(progress=ProgressParams(window_s=window))
    nav = Navigator(costmap_of(data), StillPlanner(), params)
    run = drive(nav, data > 0, SKIP_START, (8.0, 5.0))
    ladder = [e for e in run.events() if e.startswith("escalate_")]
    assert ladder == [
        Event.ESCALATE_SKIP,
        Event.ESCALATE_VIRTUAL,
        Event.ESCALATE_REPLAN,
        Event.ESCALATE_STUCK,
    ]
    assert run.outcome is Outcome.STUCK
    stall_stamps = run.stamps_of(Event.NO_PROGRESS)
    assert stall_stamps == pytest.approx([window, 2 * window, 3 * window, 4 * window])
    assert (nav.skips, nav.virtual_subgoals, nav.replans, nav.escalations) == (1, 1, 1, 4)
    assert Event.REPLAN in run.events()


def test_standalone_ladder_passes_over_rungs_that_do_not_apply() -> None:
    data = empty_room()
    params = quiet_params(use_global_plan=False, progress=ProgressParams(window_s=2.0))
    nav = Navigator(costmap_of(data), StillPlanner(), params)
    run = drive(nav, data > 0, (2.0, 5.0), (8.0, 5.0))
    ladder = [e for e in run.events() if e.startswith("escalate_")]
    assert ladder == [Event.ESCALATE_VIRTUAL, Event.ESCALATE_STUCK]
    assert run.outcome is Outcome.STUCK and nav.skips == nav.replans == 0


def test_virtual_subgoal_is_free_and_beside_the_blocker() -> None:
    data = u_trap_room()
    params = quiet_params(use_global_plan=False, progress=ProgressParams(window_s=2.0))
    costmap = costmap_of(data)
    nav = Navigator(costmap, StraightPlanner(), params)
    run = drive(nav, data > 0, (2.0, 5.0), (8.5, 5.0))
    virtual = [s.subgoal for s in run.steps if Event.ESCALATE_VIRTUAL in s.events]
    assert len(virtual) == 1
    assert costmap.free_at(np.array(virtual))[0]
    assert abs(virtual[0][1] - 5.0) >= params.virtual_offset - 0.2  # sideways of the approach


def test_u_trap_with_a_naive_planner_ends_stuck_never_reached() -> None:
    data = u_trap_room()
    params = quiet_params(use_global_plan=False, progress=ProgressParams(window_s=3.0))
    nav = Navigator(costmap_of(data), StraightPlanner(), params)
    goal = (8.5, 5.0)
    run = drive(nav, data > 0, (2.0, 5.0), goal, limit_s=300.0)
    # Straight at the goal it runs into the U's bottom; the virtual sub-goal does not lead it
    # out, so the ladder ends STUCK there, and never says REACHED on the way.
    assert run.outcome is Outcome.STUCK
    ladder = [e for e in run.events() if e.startswith("escalate_")]
    assert ladder == [Event.ESCALATE_VIRTUAL, Event.ESCALATE_STUCK]
    assert Outcome.REACHED not in [s.outcome for s in run.steps]
    last = run.poses[-1]
    assert 3.0 < last.x < 5.5 and 3.5 < last.y < 6.5  # still inside the U


def test_hybrid_avoids_the_u_trap() -> None:
    data = u_trap_room()
    nav = Navigator(costmap_of(data), StraightPlanner(), quiet_params())
    run = drive(nav, data > 0, (2.0, 5.0), (8.5, 5.0))
    assert run.outcome is Outcome.REACHED and nav.escalations == 0


def test_collision_is_reported_not_reached() -> None:
    data = pillar_room()
    costmap = costmap_of(data)
    nav = Navigator(costmap, StraightPlanner(), quiet_params(goal_tolerance=2.0))
    assert nav.start(0.0, Pose2D(2.0, 5.0, 0.0), (5.0, 7.0)) is None
    inside_pillar = Pose2D(4.6, 5.6, 0.0)  # within tolerance of the goal, but inside the pillar
    assert nav.step(0.1, inside_pillar).outcome is Outcome.COLLISION

    nav = Navigator(costmap, StraightPlanner(), NavigatorParams(collision_radius=0.2))
    assert nav.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None
    here = Pose2D(2.0, 5.0, 0.0)
    see(nav, 0.1, here, [[3.0, 5.0]])
    assert nav.step(0.1, here).outcome is None
    see(nav, 0.2, here, [[2.15, 5.0], [3.0, 5.0]])
    stray = nav.step(0.2, here)
    assert stray.outcome is None  # one return inside the footprint is range noise
    see(nav, 0.3, here, [[2.15, 4.98], [2.15, 5.0], [2.15, 5.02]])
    touching = nav.step(0.3, here)
    assert touching.outcome is Outcome.COLLISION and Event.COLLISION in touching.events


def test_timeout_helper_uses_stamp_time() -> None:
    data = empty_room()
    nav = Navigator(costmap_of(data), StillPlanner(), quiet_params())
    pose = Pose2D(2.0, 2.0, 0.0)
    assert nav.start(10.0, pose, (8.0, 8.0)) is None
    assert nav.check_timeout(14.9, limit_s=5.0) is None
    assert nav.check_timeout(15.0, limit_s=5.0) is Outcome.TIMEOUT
    assert nav.step(15.1, pose).outcome is Outcome.TIMEOUT


def test_a_route_ending_short_of_the_goal_is_no_path() -> None:
    data = pillar_room()
    costmap = costmap_of(data)
    lenient = InProcessPlanner(GlobalPlannerParams(goal_tolerance=1.5))  # may end by the pillar
    start, goal = Pose2D(2.0, 5.0, 0.0), (5.0, 5.0)  # the pillar's centre
    nav = Navigator(costmap, StillPlanner(), quiet_params(), lenient)
    assert nav.start(0.0, start, goal) is Outcome.NO_PATH
    nav = Navigator(costmap, StillPlanner(), quiet_params(goal_tolerance=1.5), lenient)
    assert nav.start(0.0, start, goal) is None


@dataclass
class JitterPlanner:
    """Turns left, right, left, ... on the spot: a heading oscillation without progress."""

    calls: int = 0

    def reset(self) -> None:
        self.calls = 0

    def compute(self, obs: Observation) -> LocalCommand:
        self.calls += 1
        return LocalCommand(Twist2D(0.0, (-1.0) ** self.calls), (0.0, 0.0))


def test_oscillation_escalates_before_the_no_progress_window() -> None:
    data = pillar_room()
    progress = ProgressParams(window_s=6.0, oscillation_window_s=2.0)
    nav = Navigator(costmap_of(data), JitterPlanner(), skip_params(progress=progress))
    run = drive(nav, data > 0, SKIP_START, (8.0, 5.0))
    first = run.stamps_of(Event.OSCILLATION)[0]
    assert first == pytest.approx(2.0)
    assert Event.ESCALATE_SKIP in run.steps[run.stamps.index(first)].events
    assert run.outcome is Outcome.STUCK and not run.stamps_of(Event.NO_PROGRESS)


@dataclass
class ScriptedPlanner:
    """Still, then straight to ``obs.goal`` during ``[go, stop)`` s, then still again."""

    go: float
    stop: float

    def reset(self) -> None:
        pass

    def compute(self, obs: Observation) -> LocalCommand:
        if self.go <= obs.stamp < self.stop:
            return StraightPlanner().compute(obs)
        return LocalCommand(Twist2D(), (0.0, 0.0))


def test_progress_after_an_escape_restarts_the_ladder() -> None:
    data = empty_room()
    params = quiet_params(use_global_plan=False, progress=ProgressParams(window_s=2.0))
    nav = Navigator(costmap_of(data), ScriptedPlanner(go=2.5, stop=8.0), params)
    run = drive(nav, data > 0, (2.0, 5.0), (8.5, 5.0))
    ladder = [e for e in run.events() if e.startswith("escalate_")]
    # Without the restart the second stall would already give up.
    assert ladder == [Event.ESCALATE_VIRTUAL, Event.ESCALATE_VIRTUAL, Event.ESCALATE_STUCK]
    assert run.outcome is Outcome.STUCK and nav.virtual_subgoals == 2


def _blocker_on_route(nav: Navigator, arc: float) -> npt.NDArray[np.bool_]:
    """A 2 x 2-cell box on the current route, ``arc`` metres along it."""
    assert nav.plan is not None
    path = nav.plan.path
    along = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
    x, y = path[int(np.searchsorted(along, arc))]
    box = np.zeros((40, 40), dtype=bool)
    row, col = int(y // RES), int(x // RES)
    box[row - 1 : row + 1, col - 1 : col + 1] = True
    return box


def _side(nav: Navigator) -> float:
    """+1 when the route passes above the pillar, -1 below."""
    assert nav.plan is not None
    return float(np.sign(np.mean(nav.plan.key_nodes[1:-1, 1]) - 5.0))


def test_blocked_route_is_replanned_and_the_run_completes() -> None:
    data = pillar_room()
    nav = Navigator(costmap_of(data), StraightPlanner(), quiet_params())
    assert nav.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None
    blocker = _blocker_on_route(nav, 2.5)
    run = drive(nav, (data > 0) | blocker, (2.0, 5.0), (8.0, 5.0))
    assert run.outcome is Outcome.REACHED
    assert Event.PATH_BLOCKED in run.events() and nav.replans >= 1
    assert nav.plan is not None
    rows, cols = OccupancyGrid(data, RES).world_to_cells(nav.plan.path).T
    assert not blocker[rows, cols].any()  # the adopted route goes around the blocker


@dataclass
class RecordingRoutePlanner:
    """The in-process route planner, remembering every request: on which costmap, from where."""

    requests: list[RouteQuery] = field(default_factory=list)

    def request(self, query: RouteQuery) -> PlanTicket:
        self.requests.append(query)
        return InProcessPlanner().request(query)


@dataclass
class LatePlanner:
    """The in-process planner answering each request ``delay`` cycles late, as a planner service
    answers after the round trip; :meth:`tick` is one control cycle."""

    delay: int
    waiting: list[tuple[RouteQuery, list[GlobalPlan], list[int]]] = field(default_factory=list)

    def request(self, query: RouteQuery) -> PlanTicket:
        box: list[GlobalPlan] = []
        self.waiting.append((query, box, [self.delay]))
        return LateTicket(box)

    def tick(self) -> None:
        for query, box, left in list(self.waiting):
            left[0] -= 1
            if left[0] <= 0:
                box.append(InProcessPlanner().request(query).result())
                self.waiting.remove((query, box, left))


@dataclass
class LateTicket:
    box: list[GlobalPlan]

    def result(self) -> GlobalPlan | None:
        return self.box[0] if self.box else None


def test_a_late_first_route_is_waited_for_standing_then_followed() -> None:
    planner = LatePlanner(delay=5)
    nav = Navigator(costmap_of(empty_room()), StraightPlanner(), quiet_params(), planner)
    assert nav.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None and nav.planning

    def answer(stamp: float, nav: Navigator) -> None:
        planner.tick()

    run = drive(nav, empty_room() > 0, (2.0, 5.0), (8.0, 5.0), on_step=answer)
    assert run.outcome is Outcome.REACHED
    waited = [step.command.direction for step in run.steps[:4]]
    assert waited == [(0.0, 0.0)] * 4 and run.poses[4] == Pose2D(2.0, 5.0, 0.0)
    assert run.steps[5].command.direction != (0.0, 0.0)  # the route came: it drives


def test_a_late_replan_keeps_the_robot_on_its_route_until_the_route_is_blocked() -> None:
    data = pillar_room()
    costmap = costmap_of(data)
    planner = LatePlanner(delay=8)
    nav = Navigator(costmap, StraightPlanner(), quiet_params(), planner)
    nav.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0))
    for _ in range(8):
        planner.tick()
    assert nav.step(0.0, Pose2D(2.0, 5.0, 0.0)).outcome is None and not nav.planning
    blocker = _blocker_on_route(nav, 2.5)

    def answer(stamp: float, nav: Navigator) -> None:
        planner.tick()

    run = drive(nav, (data > 0) | blocker, (2.0, 5.0), (8.0, 5.0), on_step=answer)
    assert run.outcome is Outcome.REACHED and nav.replans >= 1
    asked = next(i for i, step in enumerate(run.steps) if Event.REPLAN_PENDING in step.events)
    came = next(i for i, step in enumerate(run.steps) if Event.REPLAN in step.events)
    assert came > asked + 1  # the answer came cycles later
    waiting = [step.command.direction for step in run.steps[asked:came]]
    assert waiting == [(0.0, 0.0)] * (came - asked)  # its route blocked, the robot stood
    assert run.steps[came].command.direction != (0.0, 0.0)  # then drove on the new route


def test_the_first_plan_and_every_replan_go_through_the_route_planner() -> None:
    data = pillar_room()
    costmap = costmap_of(data)
    planner = RecordingRoutePlanner()
    nav = Navigator(costmap, StraightPlanner(), quiet_params(), planner)
    assert nav.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None
    assert [(q.costmap, q.start, q.goal) for q in planner.requests] == [
        (costmap, (2.0, 5.0), (8.0, 5.0))
    ]
    blocker = _blocker_on_route(nav, 2.5)
    planner.requests.clear()
    run = drive(nav, (data > 0) | blocker, (2.0, 5.0), (8.0, 5.0))
    assert run.outcome is Outcome.REACHED and nav.replans >= 1
    first, *replans = planner.requests
    assert (first.costmap, first.start, first.goal) == (costmap, (2.0, 5.0), (8.0, 5.0))
    tried = [e for e in run.events() if e in (Event.REPLAN, Event.REPLAN_REJECTED)]
    assert tried and len(tried) == len(replans)  # one request each (a start in the band included)
    blocked_costmap, start, goal = replans[0].costmap, replans[0].start, replans[0].goal
    assert len(replans[0].blockers) > 0
    assert goal == (8.0, 5.0) and start != (2.0, 5.0)  # from where the robot was then
    added = (blocked_costmap.grid.data == OCCUPIED) & (data != OCCUPIED)
    assert added.any() and not (added & ~blocker).any()  # round the blocker, and it alone


def test_replan_hysteresis_no_flip_flop_between_equal_routes() -> None:
    data = pillar_room()
    costmap = costmap_of(data)
    params = quiet_params(
        replan_period_s=0.5,
        replan_min_interval_s=2.0,
        progress=ProgressParams(window_s=100.0),
    )
    nav = Navigator(costmap, StillPlanner(), params)
    assert nav.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None
    first_side = _side(nav)
    blocker = (data > 0) | _blocker_on_route(nav, 1.5)

    def world_at(stamp: float) -> npt.NDArray[np.bool_]:
        return blocker if stamp < 3.0 else data > 0  # the blocker walks away at t = 3 s

    sides: list[float] = []
    run = drive(
        nav,
        data > 0,
        (2.0, 5.0),
        (8.0, 5.0),
        limit_s=12.0,
        world_at=world_at,
        on_step=lambda _t, n: sides.append(_side(n)),
    )
    assert run.outcome is Outcome.TIMEOUT
    replans = run.stamps_of(Event.REPLAN)
    assert replans == [pytest.approx(2.0)]  # the first replan waits for the minimum interval
    assert nav.replans == 1 and _side(nav) == -first_side
    # Later periodic replans find the equal route but keep the current one.
    rejected = run.stamps_of(Event.REPLAN_REJECTED)
    assert len(rejected) >= 3
    assert np.all(np.diff([2.0, *rejected]) >= params.replan_min_interval_s - 1e-9)
    assert sides.count(first_side) == 21  # 0.0 .. 2.0 s, then never again


def test_replan_adopts_a_route_shorter_by_the_margin() -> None:
    data = pillar_room()
    params = quiet_params(replan_period_s=1.0, progress=ProgressParams(window_s=100.0))
    nav = Navigator(costmap_of(data), StillPlanner(), params)
    assert nav.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None
    first_side = _side(nav)
    moved = Pose2D(5.0, 5.0 - first_side * 2.5, 0.0)  # pushed to the pillar's other side

    def teleport(stamp: float, _nav: Navigator) -> Pose2D | None:
        return moved if stamp >= 0.5 else None

    run = drive(nav, data > 0, (2.0, 5.0), (8.0, 5.0), limit_s=3.0, on_step=teleport)
    assert run.stamps_of(Event.REPLAN) == [pytest.approx(2.0)]
    assert nav.plan is not None and nav.plan.start == (moved.x, moved.y)


def test_navigator_params_are_validated() -> None:
    with pytest.raises(ValueError, match="goal_tolerance"):
        NavigatorParams(goal_tolerance=0.0)
    with pytest.raises(ValueError, match="replan_period_s"):
        NavigatorParams(replan_period_s=0.0)
    with pytest.raises(ValueError, match="pass_radius"):
        SubGoalParams(reach_radius=1.0, pass_radius=0.5)
    with pytest.raises(ValueError, match="window_s"):
        ProgressParams(window_s=0.0)


def test_global_params_reach_the_planner() -> None:
    data = pillar_room()
    rough = Navigator(
        costmap_of(data),
        StillPlanner(),
        quiet_params(),
        InProcessPlanner(GlobalPlannerParams(prune=False)),
    )
    assert rough.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None
    pruned = Navigator(costmap_of(data), StillPlanner(), quiet_params())
    assert pruned.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None
    assert rough.plan is not None and pruned.plan is not None
    assert len(rough.plan.key_nodes) > len(pruned.plan.key_nodes)


# ----------------------------------------------------------------------------- real planners


def real_planner(name: str, costmap: Costmap) -> LocalPlanner:
    """``dwa``, or the potential field of the terms ``name`` on the map-aware obstacle model."""
    if name == "dwa":
        return DwaPlanner(DwaParams(robot=RobotLimits(radius=0.1)))
    apf = replace_fields(ApfParams(), r=1.0, radius=0.1)
    return PotentialFieldPlanner(FieldTerms(name), apf, ObstacleModel.MAP_AWARE, costmap)


@pytest.mark.parametrize("name", [*FieldTerms, "dwa"])
def test_hybrid_with_each_real_local_planner_reaches_the_goal(name: str) -> None:
    data = pillar_room()
    costmap = costmap_of(data)
    nav = Navigator(costmap, real_planner(name, costmap), quiet_params())
    run = drive(nav, data > 0, (2.0, 5.0), (8.0, 5.0), unicycle=name == "dwa")
    assert run.outcome is Outcome.REACHED and nav.escalations == 0
    last = run.poses[-1]
    assert math.dist((last.x, last.y), (8.0, 5.0)) <= nav.params.goal_tolerance


def test_standalone_goal_distance_field_escapes_the_pillar_minimum_with_a_virtual_subgoal() -> None:
    data = pillar_room()  # symmetric: straight at the pillar is a local minimum of the field
    costmap = costmap_of(data)
    planner = real_planner(FieldTerms.GOAL_DISTANCE, costmap)
    nav = Navigator(costmap, planner, quiet_params(use_global_plan=False))
    run = drive(nav, data > 0, (2.0, 5.0), (8.0, 5.0))
    assert Event.ESCALATE_VIRTUAL in run.events() and nav.virtual_subgoals == 1
    assert run.outcome is Outcome.REACHED


# ----------------------------------------------------------------------------- production rules


def test_a_key_node_coming_into_sight_is_targeted_early() -> None:
    data = pillar_room()
    nav = Navigator(costmap_of(data), StillPlanner(), quiet_params())
    assert nav.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None
    assert nav.plan is not None
    first, second = (tuple(node) for node in nav.plan.key_nodes[1:3])
    assert nav.step(0.1, Pose2D(2.0, 5.0, 0.0)).subgoal == first
    # Pushed above the route, short of the first key node: the second one is in sight.
    aside = Pose2D(first[0] - 0.5, first[1] + 0.2, 0.0)
    step = nav.step(0.2, aside)
    assert Event.SUBGOAL_LOOKAHEAD in step.events and step.subgoal == second
    # Without the look-ahead the first key node stays the target.
    plain = Navigator(costmap_of(data), StillPlanner(), quiet_params(lookahead_nodes=0))
    assert plain.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None
    assert plain.step(0.1, aside).subgoal == first


def test_the_skip_rung_is_passed_over_when_the_next_node_is_hidden() -> None:
    data = pillar_room()  # from (2, 5) the pillar hides the second key node
    params = quiet_params(progress=ProgressParams(window_s=2.0))
    nav = Navigator(costmap_of(data), StillPlanner(), params)
    run = drive(nav, data > 0, (2.0, 5.0), (8.0, 5.0))
    ladder = [e for e in run.events() if e.startswith("escalate_")]
    assert ladder == [Event.ESCALATE_VIRTUAL, Event.ESCALATE_REPLAN, Event.ESCALATE_STUCK]
    assert nav.skips == 0


@pytest.mark.parametrize(("offset", "climbs"), [(0.8, False), (2.0, True)])
def test_a_stall_giving_way_to_a_moving_obstacle_climbs_no_rung(
    offset: float, climbs: bool
) -> None:
    # A person pacing 0.8 m from the robot's edge is within yield_radius (1 m): the stall is the
    # robot giving way, and a skipped or virtual sub-goal would send it round or into the person.
    # At 2 m (within wait_radius only) the ladder is climbed, and its last rung waits.
    data = empty_room()
    nav = Navigator(
        costmap_of(data), StillPlanner(), quiet_params(progress=ProgressParams(window_s=1.0))
    )
    pose = Pose2D(2.0, 5.0, 0.0)
    assert nav.start(0.0, pose, (8.0, 5.0)) is None
    lane = (2.0, 5.0 + offset + 0.25)
    steps = watch(
        nav, pose, [k * DT for k in range(1, 100)],
        lambda t: [pacing(t, lane, 0)[0]], lambda t: (pacing(t, lane, 0)[1],),
    )  # fmt: skip
    events = [e for step in steps for e in step.events]
    assert Event.WAITING in events and nav.outcome is None
    assert any(e.startswith("escalate_") for e in events) is climbs


def test_a_stall_beside_a_moving_obstacle_waits_instead_of_giving_up() -> None:
    data = empty_room()
    params = quiet_params(progress=ProgressParams(window_s=1.0))
    nav = Navigator(costmap_of(data), StillPlanner(), params)
    pose = Pose2D(2.0, 5.0, 0.0)
    assert nav.start(0.0, pose, (8.0, 5.0)) is None
    steps = watch(
        nav, pose, [k * DT for k in range(1, 200)],
        lambda t: [pacing(t, (3.0, 5.5), 1)[0]], lambda t: (pacing(t, (3.0, 5.5), 1)[1],),
    )  # fmt: skip
    events = [e for step in steps for e in step.events]
    assert all(step.outcome is None for step in steps)  # never STUCK while the way may clear
    assert Event.WAITING in events and Event.ESCALATE_STUCK not in events
    # Once the person has gone (the scans show nothing), the same stall gives up honestly.
    for k in range(200, 400):
        see(nav, k * DT, pose, np.empty((0, 2)))
        if nav.step(k * DT, pose).outcome is not None:
            break
    assert nav.outcome is Outcome.STUCK


def test_a_subgoal_hidden_for_a_while_triggers_a_replan() -> None:
    data = pillar_room()
    params = quiet_params(
        progress=ProgressParams(window_s=100.0), sight_lost_s=0.5, lookahead_nodes=0
    )
    nav = Navigator(costmap_of(data), StillPlanner(), params)
    assert nav.start(0.0, Pose2D(2.0, 5.0, 0.0), (8.0, 5.0)) is None
    behind = Pose2D(5.0, 5.0 - _side(nav) * 2.5, 0.0)  # pushed to the pillar's other side

    def teleport(stamp: float, _nav: Navigator) -> Pose2D | None:
        return behind if stamp >= 2.5 else None

    run = drive(nav, data > 0, (2.0, 5.0), (8.0, 5.0), limit_s=5.0, on_step=teleport)
    hidden = run.stamps_of(Event.SUBGOAL_HIDDEN)
    assert hidden and hidden[0] == pytest.approx(3.0)  # 0.5 s after the teleport
    assert Event.REPLAN in run.steps[run.stamps.index(hidden[0])].events
    assert nav.replans == 1 and nav.plan is not None
    assert nav.plan.start == (behind.x, behind.y)  # the new route leads on from where it is


def test_a_robot_inside_the_inflated_band_still_gets_a_route() -> None:
    data = pillar_room()
    costmap = costmap_of(data)
    start = Pose2D(4.3, 5.0, 0.0)  # 0.2 m from the pillar: inside the 0.3 m band
    assert not costmap.free_at(np.array([[start.x, start.y]]))[0]
    nav = Navigator(costmap, StillPlanner(), quiet_params())
    assert nav.start(0.0, start, (8.0, 5.0)) is None
    assert nav.plan is not None
    np.testing.assert_allclose(nav.plan.key_nodes[0], [start.x, start.y])
    assert costmap.free_at(nav.plan.key_nodes[1:2])[0]  # the step out of the band


@dataclass
class RecordingPlanner:
    """Straight to the goal, remembering every observation's goal and route ahead."""

    goals: list[tuple[float, float]] = field(default_factory=list)
    paths: list[npt.NDArray[np.float64] | None] = field(default_factory=list)

    def reset(self) -> None:
        self.goals.clear()
        self.paths.clear()

    def compute(self, obs: Observation) -> LocalCommand:
        self.goals.append(obs.goal)
        self.paths.append(obs.path)
        return StraightPlanner().compute(obs)


def test_with_a_carrot_the_local_goal_is_the_route_point_ahead() -> None:
    data = pillar_room()
    planner = RecordingPlanner()
    nav = Navigator(costmap_of(data), planner, quiet_params(carrot_distance=0.5))
    run = drive(nav, data > 0, (2.0, 5.0), (8.0, 5.0))
    assert run.outcome is Outcome.REACHED
    assert nav.plan is not None
    path = nav.plan.path
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
    for goal, pose in zip(planner.goals[:-10], run.poses, strict=False):
        on_route = polyline_gap(np.array([goal]), path)
        assert on_route < 1e-9  # on the route...
        nearest = np.argmin(np.hypot(path[:, 0] - pose.x, path[:, 1] - pose.y))
        assert math.dist(goal, path[nearest]) <= 0.5 + 1e-9  # ...0.5 m along it from the robot
        ahead = (
            np.interp(0.5 + arc[nearest], arc, path[:, 0]),
            np.interp(0.5 + arc[nearest], arc, path[:, 1]),
        )
        assert goal == pytest.approx(ahead)
    # The planner sees the route from the robot's vertex to the carrot, as Nav2's path handler
    # prunes it; the last one, past the route's end, runs to the goal.
    for goal, stretch in zip(planner.goals, planner.paths, strict=True):
        assert stretch is not None and tuple(stretch[-1]) == pytest.approx(goal)
        assert polyline_gap(stretch, path) < 1e-9
        assert float(np.sum(np.hypot(*np.diff(stretch, axis=0).T))) <= 0.5 + 1e-9
    last = planner.paths[-1]
    assert last is not None and tuple(last[-1]) == pytest.approx((8.0, 5.0))


def test_without_a_carrot_the_local_planner_sees_no_route() -> None:
    data = pillar_room()
    planner = RecordingPlanner()
    run = drive(Navigator(costmap_of(data), planner, quiet_params()), data > 0, (2.0, 5.0),
                (8.0, 5.0))  # fmt: skip
    assert run.outcome is Outcome.REACHED and all(p is None for p in planner.paths)
