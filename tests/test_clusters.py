"""One point per obstacle: walls, gaps, the rear bearing and a closed room."""

from __future__ import annotations

import math

import numpy as np

from zenav.local.clusters import cluster_representatives

BIN, WINDOW, GAP = math.radians(1.0), math.radians(30.0), 0.3


def wall(x: float, y0: float, y1: float, n: int = 41) -> np.ndarray:
    ys = np.linspace(y0, y1, n)
    return np.column_stack((np.full(n, x), ys))


def representatives(points: np.ndarray, centre: tuple[float, float]) -> np.ndarray:
    """The representatives of all ``points`` seen from ``centre``, at the planner's defaults."""
    return cluster_representatives(points, centre[0], centre[1], GAP, BIN, WINDOW, math.inf)


def test_a_wall_is_one_obstacle_at_its_nearest_point() -> None:
    points = wall(2.0, -1.0, 1.0)  # 41 points, nearest to the origin is (2, 0)
    np.testing.assert_allclose(representatives(points, (0.0, 0.0)), [[2.0, 0.0]])


def test_separate_clusters_are_separate_obstacles() -> None:
    points = np.vstack((wall(2.0, -1.0, -0.2), wall(2.0, 0.6, 1.4)))  # a 0.8 m gap
    reps = representatives(points, (0.0, 0.0))
    np.testing.assert_allclose(sorted(map(tuple, reps)), [(2.0, -0.2), (2.0, 0.6)])


def test_a_cluster_across_the_rear_bearing_is_one_obstacle() -> None:
    points = wall(-2.0, -1.0, 1.0)  # behind the robot: bearings wrap through +-pi
    reps = representatives(points, (0.0, 0.0))
    np.testing.assert_allclose(reps, [[-2.0, 0.0]])


def test_each_wall_of_a_closed_room_repels() -> None:
    # Square room [-2, 2]^2 seen from (0.5, 0.3): one closed cluster, four walls facing the robot.
    centre = np.array([0.5, 0.3])
    angles = np.linspace(-np.pi, np.pi, 720, endpoint=False) + np.radians(0.25)  # off the axes
    d = np.column_stack((np.cos(angles), np.sin(angles)))
    t = np.minimum(
        np.where(d[:, 0] > 0, 2 - centre[0], -2 - centre[0]) / d[:, 0],
        np.where(d[:, 1] > 0, 2 - centre[1], -2 - centre[1]) / d[:, 1],
    )
    points = centre + t[:, None] * d
    reps = representatives(points, (centre[0], centre[1]))
    expected = [(-2.0, 0.3), (0.5, -2.0), (0.5, 2.0), (2.0, 0.3)]  # the walls' feet
    np.testing.assert_allclose(sorted(map(tuple, reps)), expected, atol=0.02)


def test_points_beyond_reach_are_left_out() -> None:
    points = np.vstack((wall(2.0, -1.0, 1.0), wall(-4.0, -1.0, 1.0)))
    near = cluster_representatives(points, 0.0, 0.0, GAP, BIN, WINDOW, 3.0)
    np.testing.assert_allclose(near, [[2.0, 0.0]])
