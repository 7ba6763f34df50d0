"""Blind corners: the scan's shadows and their phantom walkers (:mod:`zenav.perception.occlusion`),
and the collision guard holding the robot off them (:mod:`zenav.local.blind_corners`), against a
walker that steps round the corner at the worst moment.

The world is an L: a corridor along +x turning north at its end, the robot coming down it, the
walker hidden in the north branch. Scans come from the simulator's lidar on the same map.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import FREE, OCCUPIED, OccupancyGrid
from zenav.local.apf import FieldTerms, PotentialFieldPlanner
from zenav.local.apf_params import ApfParams, DriveParams
from zenav.local.blind_corners import BlindCorners
from zenav.local.guard import GuardLimits, TrackedDiscs, guard
from zenav.local.limits import RobotLimits
from zenav.local.obstacle_model import ObstacleModel
from zenav.local.types import Observation, Pose2D, TrackedObstacle, Twist2D
from zenav.perception.occlusion import shadow_walkers
from zenav.perception.scan_frame import MapMatch, ScanFrame
from zenav.sim.lidar import Lidar, LidarParams
from zenav.sim.robot import RobotState, integrate_unicycle, limit_command, step_kinematic
from zenav.sim.world import AT_REST_SPEED

RESOLUTION = 0.05
ROBOT = RobotLimits(radius=0.22, max_speed=0.8, max_yaw_rate=1.5, max_accel=1.0, max_yaw_accel=3.0)
PERIOD = 0.1
LIMITS = GuardLimits(ROBOT, 0.01, 0.02, 0.05, 0.0, 1.0, PERIOD)
SPEED, RADIUS = 1.0, 0.2
CORNER = (5.0, 1.4)
"""The inner corner of the L: the corridor is y in [0.2, 1.4], the north branch x in [5, 6.4]."""


def l_corridor() -> tuple[OccupancyGrid, Costmap]:
    """The L-shaped corridor's grid and its costmap (no inflation: the phantom's clearance is
    the true map's)."""
    data = np.full((round(6.0 / RESOLUTION), round(7.0 / RESOLUTION)), OCCUPIED, dtype=np.int8)
    row = lambda y: round(y / RESOLUTION)  # noqa: E731
    data[row(0.2) : row(1.4), row(0.2) : row(6.4)] = FREE
    data[row(0.2) : row(5.8), row(5.0) : row(6.4)] = FREE
    grid = OccupancyGrid(data, RESOLUTION)
    return grid, inflate(grid, InflationParams(robot_radius=0.0, inflation_radius=0.0))


GRID, COSTMAP = l_corridor()
LIDAR = Lidar(GRID, LidarParams(beams=720))
MATCH = MapMatch.from_costmap(COSTMAP)
CORNERS = BlindCorners(SPEED, RADIUS, COSTMAP, ROBOT, PERIOD)


def frame_at(pose: Pose2D, walker: tuple[float, float] | None = None) -> ScanFrame:
    """The frame of the scan at ``pose``, a walker disc of ``RADIUS`` at ``walker`` if given."""
    centres = np.array([walker]) if walker is not None else np.empty((0, 2))
    scan = LIDAR.scan(pose, 0.0, centres, np.full(len(centres), RADIUS))
    return ScanFrame.build(scan, pose, MATCH)


def phantoms(frame: ScanFrame, reach: float = 3.0) -> np.ndarray:
    bearings, ranges, _ = frame.beams.by_bearing
    return shadow_walkers(bearings, ranges, frame.occluders, frame.origin, RADIUS, reach,
                          COSTMAP.clearance, (0.0, 0.0, RESOLUTION))  # fmt: skip


@pytest.mark.parametrize("x", [3.0, 3.8, 4.4])
def test_the_north_branch_hides_a_phantom_walker_that_no_beam_saw(x: float) -> None:
    frame = frame_at(Pose2D(x, 0.8, 0.0))
    found = phantoms(frame)
    north = found[found[:, 1] > CORNER[1]]
    assert len(north) >= 1
    bearings, ranges, _ = frame.beams.by_bearing
    ox, oy = frame.origin
    for cx, cy in north:
        assert COSTMAP.clearance_at([(cx, cy)])[0] >= RADIUS
        # no beam entered the disc: each one ends before it, or passes it by
        t = np.linspace(0.0, 1.0, 400)[:, None] * ranges
        xs, ys = ox + t * np.cos(bearings), oy + t * np.sin(bearings)
        assert np.hypot(xs - cx, ys - cy).min() >= RADIUS - 1e-6


def test_a_straight_wall_and_a_tracked_walker_hide_nothing() -> None:
    assert len(phantoms(frame_at(Pose2D(1.0, 0.8, 0.0)), reach=2.0)) == 0
    frame = frame_at(Pose2D(1.0, 0.8, 0.0), walker=(2.0, 0.8))
    walker = TrackedObstacle((2.0, 0.8), (0.0, 0.0), RADIUS, track_id=1)
    assert len(phantoms(frame.with_tracks([walker]), reach=2.0)) == 0


def walk(emerges: float, heading_off: float, seconds: float = 6.0) -> tuple[float, float, float]:
    """The guard with the blind corners alone (the planner asks for full speed straight on every
    period) down the corridor to the corner; at ``emerges`` s a walker steps out of the phantom
    place nearest the robot, walking at ``SPEED`` at the robot ``heading_off`` (rad) aside, and
    is tracked exactly from then on: the smallest true gap while the robot moves, the smallest
    at rest, and how far it got."""
    state = RobotState(Pose2D(1.0, 0.8, 0.0), Twist2D(0.0, 0.0))
    walker: tuple[float, float, float, float] | None = None
    moving_gap = resting_gap = math.inf
    for k in range(round(seconds / PERIOD)):
        t = k * PERIOD
        frame = frame_at(state.pose, None if walker is None else walker[:2])
        if walker is None and t >= emerges:
            found = phantoms(frame, reach=10.0)
            found = found[found[:, 1] > CORNER[1] - RADIUS]
            if len(found):
                p = state.pose
                nearest = found[np.argmin(np.hypot(found[:, 0] - p.x, found[:, 1] - p.y))]
                at = math.atan2(p.y - nearest[1], p.x - nearest[0]) + heading_off
                walker = (nearest[0], nearest[1], SPEED * math.cos(at), SPEED * math.sin(at))
        seen: TrackedDiscs = (np.empty((0, 2)), np.empty((0, 2)), np.empty(0), np.empty(0),
                              np.empty((0, 2)))  # fmt: skip
        if walker is not None:
            w = np.array([walker[2:]])
            seen = (np.array([walker[:2]]), w, np.array([RADIUS]), np.zeros(1), w)
        tracked = CORNERS.with_phantoms(seen, frame, state.pose)
        ahead = Twist2D(min(state.twist.v + ROBOT.max_accel * PERIOD, ROBOT.max_speed), 0.0)
        command = limit_command(ahead, state.twist, ROBOT, PERIOD)
        pose = (state.pose.x, state.pose.y, state.pose.yaw)
        sent = guard(command, state.twist, frame.points, tracked, pose, LIMITS)
        for j in range(51):
            dt = PERIOD * j / 50
            p = integrate_unicycle(state.pose, sent, dt)
            if walker is not None:
                wx, wy = walker[0] + walker[2] * dt, walker[1] + walker[3] * dt
                gap = math.hypot(wx - p.x, wy - p.y) - ROBOT.radius - RADIUS
                if abs(sent.v) > AT_REST_SPEED:  # the simulator's ground truth
                    moving_gap = min(moving_gap, gap)
                else:
                    resting_gap = min(resting_gap, gap)
        state = step_kinematic(state, sent, ROBOT, PERIOD)
        if walker is not None:
            walker = (walker[0] + walker[2] * PERIOD, walker[1] + walker[3] * PERIOD, *walker[2:])
    return moving_gap, resting_gap, state.pose.x


@pytest.mark.parametrize("emerges", [0.0, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0])
@pytest.mark.parametrize("heading_off", [-0.3, 0.0, 0.3])
def test_a_walker_stepping_round_the_corner_at_the_worst_moment_never_meets_the_moving_robot(
    emerges: float, heading_off: float
) -> None:
    moving_gap, _, _ = walk(emerges, heading_off)
    assert moving_gap >= 0.0


def test_with_nobody_there_the_robot_still_comes_round_the_corner() -> None:
    _, _, x = walk(math.inf, 0.0, seconds=8.0)
    assert x > CORNER[0] - 0.6


def test_the_hybrids_planner_slows_for_a_blind_corner_only_when_asked_to() -> None:
    # The map-aware planner at full speed down the corridor, past the north branch's opening:
    # with ``guard_occlusion_speed`` it is slower at some place and never faster, and never
    # slower than ``guard_occlusion_creep`` for the shadows alone.
    drive = DriveParams(guard_occlusion_speed=SPEED, guard_occlusion_radius=RADIUS)
    on = PotentialFieldPlanner(
        FieldTerms.IAPF, ApfParams(robot=ROBOT, drive=drive), ObstacleModel.MAP_AWARE, COSTMAP
    )
    off = PotentialFieldPlanner(
        FieldTerms.IAPF, ApfParams(robot=ROBOT), ObstacleModel.MAP_AWARE, COSTMAP
    )
    slower = 0
    for x in (3.0, 3.5, 4.0, 4.4):
        pose, twist = Pose2D(x, 0.8, 0.0), Twist2D(ROBOT.max_speed, 0.0)
        obs = Observation(0.0, pose, twist, frame_at(pose), (6.0, 0.8), False, ())
        v_on, v_off = on.compute(obs).cmd_vel.v, off.compute(obs).cmd_vel.v
        assert min(v_off, drive.guard_occlusion_creep) - 1e-12 <= v_on <= v_off + 1e-12
        slower += v_on < v_off - 1e-9
    assert slower >= 1
