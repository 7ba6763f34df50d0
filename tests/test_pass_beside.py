"""Passing beside walkers met head-on (zenav/local/pass_beside.py): the side with room, the band
of several walkers, the side kept, and the closed loop down a corridor."""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers.observations import observe
from helpers.worlds import point_costmap

from zenav.costmap import Costmap
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.local.apf import FieldTerms, PotentialFieldPlanner
from zenav.local.apf_params import ApfParams
from zenav.local.obstacle_model import ObstacleModel
from zenav.local.pass_beside import side_offset
from zenav.local.types import Pose2D, TrackedObstacle, Twist2D
from zenav.params import ParamError, replace_fields
from zenav.sim.robot import RobotState, step_kinematic

RADIUS = ApfParams().robot.radius
WIDTH = 2.0
"""The corridor's width between its walls (m): a walker in its lower half leaves room above."""


def corridor() -> Costmap:
    """A 12 m corridor along x, walls of one 0.05 m cell at y = 0 and y = ``WIDTH``."""
    data = np.zeros((round(WIDTH / 0.05) + 1, 240), dtype=np.int8)
    data[0, :] = data[-1, :] = OCCUPIED
    return point_costmap(OccupancyGrid(data, 0.05))


def offset(lateral: list[float], kept: float = 0.0, y: float = 1.0) -> tuple[float, float]:
    """:func:`side_offset` of the robot at ``(1, y)`` in the corridor, line along +x, walkers
    ``lateral`` across it (left positive), each band the walker's radius 0.25, the robot's and
    0.15 either side."""
    statics = (np.empty((0, 2)), corridor().clearance, (0.0, 0.0, 0.05))
    needs = np.full(len(lateral), 0.25 + RADIUS + 0.15)
    return side_offset(
        (1.0, y, 1.0, 0.0), np.array(lateral), needs, *statics, RADIUS, 2.0, 0.02, kept
    )


def test_a_walker_in_the_lower_half_is_passed_above() -> None:
    side, across = offset([-0.3])  # the walker at y = 0.7: its band to y = 1.32
    assert side == 1.0
    band_edge = -0.3 + 0.62
    assert band_edge < across < WIDTH - 1.0 - RADIUS  # within the room between band and wall


def test_a_pair_side_by_side_is_one_band_and_a_narrow_side_has_no_room() -> None:
    # Walkers at y = 0.65 and 1.2: their bands overlap, and leave no room for the robot's disc
    # below (to y = 0.03) or above (from y = 1.82, the wall at 2).
    assert offset([-0.35, 0.2]) == (0.0, 0.0)
    side, across = offset([-0.55, -0.05], y=1.0)  # at y = 0.45 and 0.95: room above their band
    assert side == 1.0 and across > -0.05 + 0.62


def test_the_side_kept_wins_while_it_has_room() -> None:
    # A walker on the line in the middle: both sides have room, the nearer edge is either.
    nearer, _ = offset([0.0], y=1.0)
    kept, _ = offset([0.0], kept=-nearer, y=1.0)
    assert kept == -nearer


def test_a_robot_beside_the_band_drives_along_the_line() -> None:
    assert offset([-0.9], y=1.5) == (1.0, 0.0)  # the walker 0.9 m to its right: keep left
    assert offset([-0.9], kept=1.0, y=1.5) == (1.0, 0.0)


def test_down_a_corridor_the_robot_passes_a_walker_met_head_on_beside_it() -> None:
    # A walker comes down the corridor's lower half at 0.5 m/s, toward the robot on its centre
    # line. The robot steps up into the room above the walker's lane and passes it there, never
    # nearer than wait_gap (0.1 m), without backing away, and is by it within 10 s (12 s with
    # pass_angle 0).
    params = ApfParams()
    planner = PotentialFieldPlanner(FieldTerms.IAPF, params, ObstacleModel.MAP_AWARE, corridor())
    state = RobotState(Pose2D(1.0, 1.0, 0.0), Twist2D(0.0, 0.0))
    lane_y, walker_r, speed = 0.7, 0.25, 0.5
    nearest, farthest_back = math.inf, state.pose.x
    passed_at: tuple[float, float] | None = None
    for k in range(400):
        t = 0.05 * k
        x = 9.0 - speed * t
        walker = TrackedObstacle((x, lane_y), (-speed, 0.0), walker_r, track_id=1)
        obs = observe(
            state.pose.x, state.pose.y, state.pose.yaw, goal=(11.0, 1.0), twist=state.twist,
            obstacles=(walker,), final_goal=False, stamp=t,
        )  # fmt: skip
        gap = math.hypot(state.pose.x - x, state.pose.y - lane_y) - walker_r - RADIUS
        nearest = min(nearest, gap)
        farthest_back = min(farthest_back, state.pose.x)
        if passed_at is None and x < state.pose.x:
            passed_at = (t, state.pose.y)
        state = step_kinematic(state, planner.compute(obs).cmd_vel, params.robot, 0.05)
    assert nearest >= params.give_way.wait_gap
    assert passed_at is not None and passed_at[1] > lane_y + walker_r + RADIUS + 0.1
    assert passed_at[0] < 10.0
    assert farthest_back >= 1.0 - 1e-9  # never backed off
    assert state.pose.x > 9.0  # and went on: with pass_angle 0 it is at 6.5 m by then, having
    # slowed before the walker until it was by


def test_pass_angle_must_be_below_a_right_angle() -> None:
    with pytest.raises(ParamError, match="pass_angle"):
        replace_fields(ApfParams(), pass_angle=math.pi / 2)
    assert replace_fields(ApfParams(), pass_angle=0.0).passing.pass_angle == 0.0  # off
