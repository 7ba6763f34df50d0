"""The navigator's obstacle memory: marked on sight, kept out of view, cleared by seeing through."""

from __future__ import annotations

import math

import numpy as np

from zenav.navigation.obstacle_memory import ObstacleMemory

ORIGIN = (0.0, 0.0)
BOX = np.array([[2.0, 0.0]])  # a blocker 2 m ahead, bearing 0


def ring(radius: float, n: int = 360) -> np.ndarray:
    """Scan returns all round at ``radius`` (1 deg apart)."""
    angles = np.linspace(-math.pi, math.pi, n, endpoint=False)
    return radius * np.column_stack((np.cos(angles), np.sin(angles)))


def test_a_blocker_out_of_view_is_kept_until_it_expires() -> None:
    memory = ObstacleMemory(0.05, memory_s=5.0)
    np.testing.assert_array_equal(memory.update(0.0, ORIGIN, BOX, BOX), BOX)
    # Later scans see nothing on its bearing (no return at all there): still marked.
    np.testing.assert_array_equal(memory.update(4.0, ORIGIN, np.empty((0, 2)), BOX[:0]), BOX)
    assert len(memory.update(5.5, ORIGIN, np.empty((0, 2)), BOX[:0])) == 0


def test_an_occluder_keeps_it_a_return_beyond_it_clears_it() -> None:
    memory = ObstacleMemory(0.05, memory_s=60.0)
    memory.update(0.0, ORIGIN, BOX, BOX)
    assert len(memory.update(1.0, ORIGIN, ring(1.0), BOX[:0])) == 1  # a nearer return: hidden
    assert len(memory.update(2.0, ORIGIN, ring(2.05), BOX[:0])) == 1  # its own face, noisy
    assert len(memory.update(3.0, ORIGIN, ring(3.0), BOX[:0])) == 0  # seen through: gone


def test_seen_from_elsewhere_the_same_bearing_test_applies() -> None:
    memory = ObstacleMemory(0.05, memory_s=60.0)
    memory.update(0.0, ORIGIN, BOX, BOX)
    # From (2, -2) the box is straight up, 2 m away; a wall 3 m up is seen past it.
    wall = np.column_stack((np.linspace(1.0, 3.0, 201), np.full(201, 1.0)))
    assert len(memory.update(1.0, (2.0, -2.0), wall, BOX[:0])) == 0


def test_what_lies_on_a_moving_obstacle_is_cleared() -> None:
    memory = ObstacleMemory(0.05, memory_s=60.0)
    memory.update(0.0, ORIGIN, BOX, BOX)
    far = (np.array([[3.0, 0.0]]), np.array([0.5]))
    assert len(memory.update(0.1, ORIGIN, BOX[:0], BOX[:0], far)) == 1
    near = (np.array([[2.3, 0.0]]), np.array([0.5]))
    assert len(memory.update(0.2, ORIGIN, BOX[:0], BOX[:0], near)) == 0


def test_one_point_per_cell_the_latest() -> None:
    memory = ObstacleMemory(0.1, memory_s=60.0)
    first, again = np.array([[2.01, 0.01]]), np.array([[2.04, 0.02]])  # one 0.1 m cell
    memory.update(0.0, ORIGIN, first, first)
    np.testing.assert_array_equal(memory.update(1.0, ORIGIN, again, again), again)
    two = np.array([[2.01, 0.01], [2.04, 0.02], [2.5, 0.0]])
    assert len(memory.update(2.0, ORIGIN, two, two)) == 2
