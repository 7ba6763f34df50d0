"""Angle-bisector tangent-arc smoothing (Eq. 4-8): hand-computed fillets and safety invariants."""

from __future__ import annotations

import itertools
import math

import numpy as np
import numpy.typing as npt
import pytest
from helpers.worlds import point_costmap, random_plan

from zenav.costmap import Costmap
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.planning.keynodes import key_nodes
from zenav.planning.smoothing import (
    ArcSegment,
    LineSegment,
    SmoothPath,
    arc_free,
    fillet,
    polyline_path,
    smooth_path,
)

SEEDS = range(40)
"""The seeds of the random maps and plans (as test_keynodes')."""


def open_costmap(
    size: int = 80,
    resolution: float = 1.0,
    blocked: tuple[tuple[int, int], ...] = (),
    origin: tuple[float, float] = (-10.0, -10.0),
) -> Costmap:
    """An obstacle-free map (cells listed in ``blocked`` are lethal), with no inflation."""
    data = np.zeros((size, size), dtype=np.int8)
    for cell in blocked:
        data[cell] = OCCUPIED
    return point_costmap(OccupancyGrid(data, resolution, origin=(*origin, 0.0)))


def polyline_length(points: npt.ArrayLike) -> float:
    return float(np.sum(np.hypot(*np.diff(np.asarray(points, dtype=float), axis=0).T)))


def arcs(path: SmoothPath) -> list[ArcSegment]:
    return [segment for segment in path.segments if isinstance(segment, ArcSegment)]


def paper_centre(
    a: npt.ArrayLike, b: npt.ArrayLike, c: npt.ArrayLike, t: float
) -> npt.NDArray[np.float64]:
    """``O = B + t / cos(phi/2) * (u1 + u2)/|u1 + u2|`` as printed in the design notes."""
    a, b, c = (np.asarray(p, dtype=float) for p in (a, b, c))
    u1, u2 = (a - b) / np.linalg.norm(a - b), (c - b) / np.linalg.norm(c - b)
    phi = math.acos(float(np.clip(u1 @ u2, -1.0, 1.0)))
    bisector = (u1 + u2) / np.linalg.norm(u1 + u2)
    return b + t / math.cos(phi / 2) * bisector


def assert_tangent_at(arc: ArcSegment, point: npt.ArrayLike, direction: npt.ArrayLike) -> None:
    """The arc's circle passes through ``point`` and is tangent there to ``direction``."""
    radial = np.asarray(point, dtype=float) - np.asarray(arc.center)
    assert np.linalg.norm(radial) == pytest.approx(arc.radius, abs=1e-9)
    assert float(radial @ np.asarray(direction, dtype=float)) == pytest.approx(0.0, abs=1e-9)


def test_right_angle_turn_is_the_papers_circle() -> None:
    points = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]])
    path = smooth_path(points, open_costmap())
    assert len(path.segments) == 1
    (arc,) = arcs(path)
    assert arc.radius == pytest.approx(2.0)
    np.testing.assert_allclose(arc.center, (0.0, 2.0), atol=1e-12)
    assert arc.length == pytest.approx(math.pi)
    assert arc.sweep == pytest.approx(math.pi / 2)  # a left turn is counter-clockwise
    assert path.length_m == pytest.approx(math.pi)
    assert path.max_curvature == pytest.approx(0.5)
    assert path.turning_points == 0
    sampled = path.sample(0.1)
    assert tuple(sampled[0]) == (0.0, 0.0) and tuple(sampled[-1]) == (2.0, 2.0)
    assert np.allclose(np.hypot(*(sampled - arc.center).T), 2.0)
    assert np.max(np.hypot(*np.diff(sampled, axis=0).T)) <= 0.1


def test_obtuse_turn_is_tangent_at_a_and_at_t_with_bt_equal_ba() -> None:
    a, b = np.array([0.0, 0.0]), np.array([2.0, 0.0])
    u2 = np.array([math.cos(math.radians(-50.0)), math.sin(math.radians(-50.0))])
    c = b + 3.0 * u2  # a right turn by 50 degrees: interior angle phi = 130 degrees
    path = smooth_path(np.array([a, b, c]), open_costmap())
    arc = arcs(path)[0]
    t = 2.0  # |BA|: the first segment gives its whole length, |BC| = 3 leaves room
    phi = math.radians(130.0)
    assert arc.radius == pytest.approx(t * math.tan(phi / 2))
    np.testing.assert_allclose(arc.center, paper_centre(a, b, c, t), atol=1e-12)
    np.testing.assert_allclose(arc.start, a, atol=1e-12)
    np.testing.assert_allclose(arc.end, b + t * u2, atol=1e-12)
    assert math.dist(arc.end, b) == pytest.approx(math.dist(a, b))  # |BT| = |BA|
    assert_tangent_at(arc, a, b - a)
    assert_tangent_at(arc, arc.end, u2)
    assert arc.sweep == pytest.approx(-math.radians(50.0))  # clockwise
    assert [type(s) for s in path.segments] == [ArcSegment, LineSegment]
    assert path.segments[-1].end == tuple(c)
    assert np.max(path.join_turns()) < 1e-12


@pytest.mark.parametrize("seed", range(20))
def test_fillet_matches_the_bisector_formula(seed: int) -> None:
    rng = np.random.default_rng(seed)
    a, b, c = rng.uniform(-5.0, 5.0, size=(3, 2))
    t = rng.uniform(0.1, 1.0) * min(math.dist(a, b), math.dist(b, c))
    arc = fillet(a, b, c, t)
    np.testing.assert_allclose(arc.center, paper_centre(a, b, c, t), atol=1e-9)
    assert_tangent_at(arc, arc.start, b - a)
    assert_tangent_at(arc, arc.end, c - b)
    np.testing.assert_allclose(arc.points_at(np.array([arc.sweep]))[0], arc.end, atol=1e-9)
    np.testing.assert_allclose(arc.start_tangent(), (b - a) / np.linalg.norm(b - a), atol=1e-12)
    np.testing.assert_allclose(arc.end_tangent(), (c - b) / np.linalg.norm(c - b), atol=1e-12)
    assert arc.length < 2.0 * t  # an arc is shorter than the corner it replaces


def test_shared_segment_is_split_between_its_two_fillets() -> None:
    points = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 2.0], [20.0, 2.0]])
    path = smooth_path(points, open_costmap())
    first, second = arcs(path)
    # Each fillet gets half of the shared 2 m segment: t = 1 at both, radius 1 for 90 degrees.
    assert first.radius == pytest.approx(1.0) and second.radius == pytest.approx(1.0)
    assert first.end == second.start  # the fillets meet, they never overlap
    np.testing.assert_allclose(first.end, (10.0, 1.0), atol=1e-12)
    assert np.max(path.join_turns()) < 1e-12
    assert path.length_m < polyline_length(points)


def corner_case(*blocked: tuple[int, int]) -> tuple[npt.NDArray[np.float64], Costmap]:
    """An L turn through cell centres (0,0) -> (0,8) -> (8,8) on a 1 m grid at the origin."""
    return np.array([[0.5, 0.5], [8.5, 0.5], [8.5, 8.5]]), open_costmap(12, 1.0, blocked, (0, 0))


def test_colliding_fillet_is_shrunk_until_free() -> None:
    points, costmap = corner_case((2, 6))  # row 2, col 6: inside the full fillet's corner region
    assert not arc_free(costmap, fillet(points[0], points[1], points[2], 8.0))
    path = smooth_path(points, costmap)
    (arc,) = arcs(path)
    assert arc.radius == pytest.approx(4.0)  # t = 8 collides, t = 4 is free
    assert costmap.free_at(path.sample(0.01)).all()
    assert path.turning_points == 0


def test_minimum_turning_radius_raises_a_shrunk_fillet_or_keeps_the_corner() -> None:
    points, costmap = corner_case((2, 6))
    (arc,) = arcs(smooth_path(points, costmap, min_turn_radius=5.0))
    assert arc.radius == pytest.approx(5.0)  # t = 4 is too tight; t = 5 is free
    assert costmap.free_at(arc.sample(0.01)).all()

    path = smooth_path(points, costmap, min_turn_radius=7.0)  # t = 7 collides, t = 8 too
    assert not arcs(path)
    assert path.turning_points == 1
    assert path.max_curvature == math.inf

    path = smooth_path(points, open_costmap(), min_turn_radius=9.0)  # needs t = 9 > 8
    assert not arcs(path) and path.turning_points == 1


def test_fillet_shrinks_into_a_one_cell_corridor() -> None:
    # In a one-cell L corridor only t < 1.7 fits: 64 m is halved down to t = 1.
    data = np.full((70, 70), 100, dtype=np.int8)
    data[0, :65] = 0
    data[:65, 64] = 0
    costmap = point_costmap(OccupancyGrid(data, 1.0))
    points = np.array([[0.5, 0.5], [64.5, 0.5], [64.5, 64.5]])
    path = smooth_path(points, costmap)
    (arc,) = arcs(path)
    assert arc.radius == pytest.approx(1.0)
    assert costmap.free_at(path.sample(0.01)).all()
    assert path.min_clearance(costmap) == pytest.approx(1.0)


def test_corner_is_kept_when_every_fillet_collides() -> None:
    # The corner B = (1, 1) is a cell corner, the lines run on cell edges and the whole inside of
    # the turn (x < 1, y < 1) is blocked: every fillet, however small, enters it.
    data = np.zeros((10, 10), dtype=np.int8)
    data[:6, :6] = 100
    costmap = point_costmap(OccupancyGrid(data, 1.0, origin=(-5.0, -5.0, 0.0)))
    points = np.array([[1.0, -3.0], [1.0, 1.0], [-3.0, 1.0]])
    path = smooth_path(points, costmap)
    assert not arcs(path)
    assert path.turning_points == 1 and path.max_curvature == math.inf
    assert path.length_m == pytest.approx(polyline_length(points))


def test_degenerate_turns() -> None:
    costmap = open_costmap()
    straight = smooth_path(np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 1e-9]]), costmap)
    assert not arcs(straight) and straight.turning_points == 0

    reversal = smooth_path(np.array([[0.0, 0.0], [2.0, 0.0], [1.0, 0.0]]), costmap)
    assert not arcs(reversal) and reversal.turning_points == 1

    hairpin = smooth_path(np.array([[0.0, 0.0], [2.0, 0.0], [0.0, 0.1]]), costmap)
    (arc,) = arcs(hairpin)
    assert abs(arc.sweep) > 3.0
    assert np.max(hairpin.join_turns()) < 1e-9
    assert hairpin.length_m <= polyline_length([[0.0, 0.0], [2.0, 0.0], [0.0, 0.1]])

    repeated = smooth_path(
        np.array([[0.0, 0.0], [0.0, 0.0], [2.0, 0.0], [2.0, 0.0], [2.0, 2.0]]), costmap
    )
    assert len(arcs(repeated)) == 1 and repeated.length_m == pytest.approx(math.pi)


def test_fewer_than_three_points_are_lines() -> None:
    costmap = open_costmap()
    line = smooth_path(np.array([[0.0, 0.0], [3.0, 4.0]]), costmap)
    assert line.segments == (LineSegment((0.0, 0.0), (3.0, 4.0)),)
    assert line.length_m == 5.0 and line.max_curvature == 0.0 and line.turning_points == 0

    point = smooth_path(np.array([[1.0, 2.0]]), costmap)
    assert point.length_m == 0.0
    np.testing.assert_array_equal(point.sample(0.5), [[1.0, 2.0], [1.0, 2.0]])

    with pytest.raises(ValueError, match="shape"):
        smooth_path(np.empty((0, 2)), costmap)
    with pytest.raises(ValueError, match="min_turn_radius"):
        smooth_path(np.zeros((3, 2)), costmap, min_turn_radius=-1.0)


def test_polyline_path_keeps_every_corner() -> None:
    points = np.array([[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [4.0, 2.0]])
    path = polyline_path(points)
    assert all(isinstance(segment, LineSegment) for segment in path.segments)
    assert path.turning_points == 2 and path.max_curvature == math.inf
    assert path.length_m == pytest.approx(6.0)
    smoothed = smooth_path(points, open_costmap())
    assert [s.to_dict()["type"] for s in smoothed.segments] == ["line", "arc", "arc", "line"]


def assert_smooth_path_invariants(
    path: SmoothPath, points: npt.NDArray[np.float64], costmap: Costmap
) -> None:
    resolution = costmap.grid.resolution
    for spacing in (resolution / 4, resolution / 10, resolution / 37):
        assert costmap.free_at(path.sample(spacing)).all()
    sampled = path.sample(resolution / 4)
    assert tuple(sampled[0]) == tuple(points[0]) and tuple(sampled[-1]) == tuple(points[-1])
    for before, after in itertools.pairwise(path.segments):
        assert before.end == after.start  # joins are exact
    turns = path.join_turns()
    for k, (before, after) in enumerate(itertools.pairwise(path.segments)):
        if isinstance(before, ArcSegment) or isinstance(after, ArcSegment):
            assert turns[k] < 1e-6
    assert path.length_m <= polyline_length(points) + 1e-9
    assert path.min_clearance(costmap) > costmap.params.robot_radius


@pytest.mark.parametrize("seed", SEEDS)
def test_smoothing_invariants_on_random_maps(seed: int) -> None:
    costmap, cells = random_plan(seed)
    points = costmap.grid.cells_to_world(key_nodes(cells, costmap.traversable))
    path = smooth_path(points, costmap)
    assert_smooth_path_invariants(path, points, costmap)
    if len(points) > 2:
        assert arcs(path)
        assert path.length_m < polyline_length(points)


@pytest.mark.parametrize("seed", SEEDS[::4])
def test_minimum_turning_radius_on_random_maps(seed: int) -> None:
    costmap, cells = random_plan(seed)
    points = costmap.grid.cells_to_world(key_nodes(cells, costmap.traversable))
    radius = 0.15
    path = smooth_path(points, costmap, min_turn_radius=radius)
    assert_smooth_path_invariants(path, points, costmap)
    assert all(arc.radius >= radius * (1 - 1e-9) for arc in arcs(path))
    assert path.max_curvature <= 1.0 / radius * (1 + 1e-9) or path.turning_points > 0
