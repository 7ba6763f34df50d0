"""The map-aware model's sources: lanes, and influence radii that grow with the closing speed."""

from __future__ import annotations

import numpy as np
import pytest

from zenav.local.repulsion_sources import closing_influence, lane_points


def test_lane_points_push_a_robot_out_of_an_oncoming_obstacles_way() -> None:
    # An obstacle 2 m ahead comes at the robot along the robot's own line (robot on its lane).
    centres, velocities = np.array([[2.0, 0.0]]), np.array([[-0.5, 0.0]])
    lane = lane_points(0.0, 0.0, 5.0, 1.0, centres, velocities, 4.0)
    # The lane reaches 2 m toward the robot: the source is just across the line from it, on the
    # side away from the goal (which is up, +y), so the push out of the lane is sideways, up.
    assert lane[0, 0] == pytest.approx(0.0) and lane[0, 1] < 0.0
    # Beside the lane (0.8 m up), the source is the lane's nearest point, straight below.
    lane = lane_points(1.0, 0.8, 5.0, 1.0, centres, velocities, 4.0)
    np.testing.assert_allclose(lane, [[1.0, 0.0]])


def test_influence_grows_with_the_closing_speed_up_to_r() -> None:
    points, still = np.array([[2.0, 0.0], [0.0, 2.0], [-2.0, 0.0]]), np.zeros((3, 2))
    # At 1 m/s along +x the robot closes in on the first at 1 m/s, passes the second and leaves
    # the third: 0.3 + 1.0 * 1, 0.3 and 0.3; at 5 m/s the first is capped at r = 3.
    np.testing.assert_allclose(
        closing_influence(0.0, 0.0, 1.0, 0.0, points, still, 0.3, 1.0, 3.0), [1.3, 0.3, 0.3]
    )
    assert closing_influence(0.0, 0.0, 5.0, 0.0, points, still, 0.3, 1.0, 3.0)[0] == 3.0
    # An obstacle coming at a robot at rest closes in by its own speed.
    coming = np.array([[-0.5, 0.0], [0.0, 0.0], [0.0, 0.0]])
    assert closing_influence(0.0, 0.0, 0.0, 0.0, points, coming, 0.3, 1.0, 3.0)[0] == pytest.approx(
        0.8
    )
