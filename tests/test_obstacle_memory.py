"""The navigator's obstacle memory: marked on sight, kept out of view, cleared by seeing through."""

from __future__ import annotations

import math

import numpy as np

from zenav.navigation.obstacle_memory import Beams, ObstacleMemory, segment_distance

ORIGIN = (0.0, 0.0)
BOX = np.array([[2.0, 0.0]])  # a blocker 2 m ahead, bearing 0


def ring(radius: float, n: int = 360) -> np.ndarray:
    """Scan returns all round at ``radius`` (1 deg apart)."""
    angles = np.linspace(-math.pi, math.pi, n, endpoint=False)
    return radius * np.column_stack((np.cos(angles), np.sin(angles)))


def test_a_blocker_out_of_view_is_kept_until_it_expires() -> None:
    memory = ObstacleMemory(0.05, memory_s=5.0)
    np.testing.assert_array_equal(memory.update(0.0, Beams(ORIGIN, BOX), BOX), BOX)
    # Later scans see nothing on its bearing (no return at all there): still marked.
    np.testing.assert_array_equal(memory.update(4.0, Beams(ORIGIN, np.empty((0, 2))), BOX[:0]), BOX)
    assert len(memory.update(5.5, Beams(ORIGIN, np.empty((0, 2))), BOX[:0])) == 0


def test_an_occluder_keeps_it_a_return_beyond_it_clears_it() -> None:
    memory = ObstacleMemory(0.05, memory_s=60.0)
    memory.update(0.0, Beams(ORIGIN, BOX), BOX)
    assert (
        len(memory.update(1.0, Beams(ORIGIN, ring(1.0)), BOX[:0])) == 1
    )  # a nearer return: hidden
    assert len(memory.update(2.0, Beams(ORIGIN, ring(2.05)), BOX[:0])) == 1  # its own face, noisy
    assert len(memory.update(3.0, Beams(ORIGIN, ring(3.0)), BOX[:0])) == 0  # seen through: gone


def test_a_beam_that_met_nothing_sees_through_as_a_return_beyond_does() -> None:
    none = np.empty((0, 2))
    tolerance = math.radians(1.0)
    assert not Beams(ORIGIN, none, ring(1.5)).seen_through(BOX, tolerance, 0.1)  # short of it
    assert Beams(ORIGIN, none, ring(8.0)).seen_through(BOX, tolerance, 0.1)  # range_max beyond
    assert Beams(ORIGIN, ring(3.0)).seen_through(BOX, tolerance, 0.1)  # a return beyond


def test_seen_from_elsewhere_the_same_bearing_test_applies() -> None:
    memory = ObstacleMemory(0.05, memory_s=60.0)
    memory.update(0.0, Beams(ORIGIN, BOX), BOX)
    # From (2, -2) the box is straight up, 2 m away; a wall 3 m up is seen past it.
    wall = np.column_stack((np.linspace(1.0, 3.0, 201), np.full(201, 1.0)))
    assert len(memory.update(1.0, Beams((2.0, -2.0), wall), BOX[:0])) == 0


def test_a_beam_grazing_past_it_does_not_clear_it() -> None:
    # A return 3 m away 0.8 deg off the box's bearing passes 2.8 cm from it at its range, more
    # than half a cell (2.5 cm): it grazed past. At 0.5 deg (1.7 cm) it went through the cell.
    memory = ObstacleMemory(0.05, memory_s=60.0)
    memory.update(0.0, Beams(ORIGIN, BOX), BOX)

    def beam(degrees: float) -> np.ndarray:
        return 3.0 * np.array([[math.cos(math.radians(degrees)), math.sin(math.radians(degrees))]])

    assert len(memory.update(1.0, Beams(ORIGIN, beam(0.8)), BOX[:0])) == 1
    assert len(memory.update(2.0, Beams(ORIGIN, beam(0.5)), BOX[:0])) == 0


def test_what_lies_on_a_moving_obstacle_s_trail_is_cleared() -> None:
    memory = ObstacleMemory(0.05, memory_s=60.0)
    memory.update(0.0, Beams(ORIGIN, BOX), BOX)
    reach = np.array([0.5])
    far = (np.array([[3.0, 2.0]]), np.array([[3.0, 1.0]]), reach)  # 1.4 m off the box
    assert len(memory.update(0.1, Beams(ORIGIN, BOX[:0]), BOX[:0], far)) == 1
    # From (3, 1) to (2.2, 0.2): both ends are more than 0.5 m away, the trail passes 0.28 m off.
    near = (np.array([[3.0, 1.0]]), np.array([[2.2, 0.2]]), reach)
    assert len(memory.update(0.2, Beams(ORIGIN, BOX[:0]), BOX[:0], near)) == 0


def test_segment_distance() -> None:
    points = np.array([[0.0, 1.0], [-1.0, 0.0], [3.0, 4.0]])
    np.testing.assert_allclose(
        segment_distance(points, (0.0, 0.0), (2.0, 0.0)), [1.0, 1.0, 4.123105625617661]
    )
    np.testing.assert_allclose(segment_distance(points, (0.0, 0.0), (0.0, 0.0)), [1.0, 1.0, 5.0])


def test_one_point_per_cell_the_latest() -> None:
    memory = ObstacleMemory(0.1, memory_s=60.0)
    first, again = np.array([[2.01, 0.01]]), np.array([[2.04, 0.02]])  # one 0.1 m cell
    memory.update(0.0, Beams(ORIGIN, first), first)
    np.testing.assert_array_equal(memory.update(1.0, Beams(ORIGIN, again), again), again)
    two = np.array([[2.01, 0.01], [2.04, 0.02], [2.5, 0.0]])
    assert len(memory.update(2.0, Beams(ORIGIN, two), two)) == 2
