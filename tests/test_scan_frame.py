"""The scan frame: one projection, one rule for "the map's", each return to at most one track."""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers.worlds import point_costmap, walled_room

from zenav.grid import OccupancyGrid
from zenav.local.types import Pose2D, TrackedObstacle
from zenav.perception.scan import LaserScan
from zenav.perception.scan_frame import Beams, FrameParams, MapMatch, ScanFrame

RES = 0.05


def room_match(map_match: float = FrameParams.map_match) -> MapMatch:
    """A 4 x 3 m room with 0.05 m walls round it (walls at x, y = 0 and x = 4, y = 3)."""
    grid = OccupancyGrid(walled_room(4.0, 3.0, RES, wall=RES), RES)
    return MapMatch.from_costmap(point_costmap(grid), map_match)


def test_a_return_is_the_maps_within_a_cell_diagonal_and_the_range_noise() -> None:
    match = room_match()
    assert match.tolerance == pytest.approx(0.05 + math.sqrt(2.0) * RES)
    # The wall's cell spans x 0-0.05 (centre 0.025). Cells whose centre lies within 0.12 m of
    # that centre explain their returns: x 0.05-0.15; then farther off, and off the map.
    points = np.array([[0.06, 1.0], [0.14, 1.0], [0.16, 1.0], [0.3, 1.0], [-5.0, 1.0]])
    np.testing.assert_array_equal(match.explains(points), [True, True, False, False, False])


def test_the_frame_projects_once_from_the_pose_it_was_taken_at() -> None:
    ranges = np.array([1.0, np.inf, 0.5, np.nan, 30.0], dtype=np.float32)
    scan = LaserScan(2.5, -math.pi / 2, math.pi / 4, 0.1, 8.0, ranges)
    pose = Pose2D(1.0, 1.0, math.pi / 2)
    frame = ScanFrame.build(scan, pose, room_match())
    np.testing.assert_allclose(frame.points, [[2.0, 1.0], [1.0, 1.5]], atol=1e-12)
    assert frame.stamp == 2.5 and frame.origin == (1.0, 1.0)
    assert len(frame.clear) == 2  # the inf beam and the one beyond range_max saw free space
    assert not frame.points.flags.writeable and not frame.mapped.flags.writeable


def test_each_unmapped_return_belongs_to_the_nearest_track_that_holds_it() -> None:
    walker = TrackedObstacle((2.0, 1.5), (0.5, 0.0), 0.3, track_id=7)
    box = TrackedObstacle((2.8, 1.5), (0.0, 0.0), 0.2, track_id=9)
    points = [[2.2, 1.5], [2.45, 1.5], [2.55, 1.5], [2.0, 2.1], [0.06, 1.0]]
    frame = ScanFrame.of_points(0.0, (1.0, 1.5), points, match=room_match()).with_tracks(
        (walker, box), margin=0.1
    )
    # Reach: the walker's 0.4 m, the box's 0.3 m. x 2.45 lies 0.45 m from one, 0.35 m from the
    # other: neither's; x 2.55 is the box's.
    np.testing.assert_array_equal(frame.track_of, [0, -1, 1, -1, -1])
    np.testing.assert_array_equal(frame.track_points(0), [[2.2, 1.5]])
    # When the walker moves, its returns pass; the rest stand (the wall's return is the map's).
    np.testing.assert_array_equal(frame.off_tracks({7}), [[2.45, 1.5], [2.55, 1.5], [2.0, 2.1]])
    points_first, n_mapped = frame.obstacle_points({7, 9})
    np.testing.assert_array_equal(points_first, [[0.06, 1.0], [2.45, 1.5], [2.0, 2.1]])
    assert n_mapped == 1
    in_order, none_mapped = frame.obstacle_points({7, 9}, mapped_first=False)
    np.testing.assert_array_equal(in_order, [[2.45, 1.5], [2.0, 2.1], [0.06, 1.0]])
    assert none_mapped == 0


def test_a_frame_without_a_map_explains_nothing_and_without_tracks_keeps_everything() -> None:
    frame = ScanFrame.of_points(0.0, (0.0, 0.0), [[1.0, 0.0], [2.0, 0.0]])
    assert not frame.mapped.any()
    np.testing.assert_array_equal(frame.off_tracks({1}), frame.points)
    assert len(ScanFrame.empty().points) == 0


def scan_beams(rng: np.random.Generator, ties: bool) -> Beams:
    """A 720-beam scan from a random pose: returns and clear beams (at 8 m), each in beam order;
    with ``ties``, some returns repeated and some on another's bearing."""
    origin = (float(rng.uniform(-1.0, 1.0)), float(rng.uniform(-1.0, 1.0)))
    angles = rng.uniform(-math.pi, math.pi) + np.linspace(0.0, 2.0 * math.pi, 720, endpoint=False)
    ranges = np.where(rng.random(720) < 0.6, rng.uniform(0.5, 6.0, 720), 8.0)
    ends = np.column_stack((np.cos(angles), np.sin(angles))) * ranges[:, None] + origin
    hit = ranges < 8.0
    returns = ends[hit]
    if ties:
        doubled = returns[rng.integers(0, len(returns), 20)]
        nearer = origin + 0.5 * (doubled - origin)
        returns = np.concatenate((returns, doubled, nearer))
    return Beams(origin, returns, ends[~hit])


@pytest.mark.parametrize("ties", [False, True])
@pytest.mark.parametrize("seed", range(5))
def test_beams_are_ordered_by_bearing_as_the_default_sort_orders_them(
    seed: int, ties: bool
) -> None:
    beams = scan_beams(np.random.default_rng(seed), ties)
    ends = np.concatenate((beams.scan, beams.clear))
    dx, dy = ends[:, 0] - beams.origin[0], ends[:, 1] - beams.origin[1]
    bearings = np.arctan2(dy, dx)
    order = np.argsort(bearings)
    bearing, ranges, source = beams.by_bearing
    np.testing.assert_array_equal(bearing, bearings[order])
    np.testing.assert_array_equal(ranges, np.hypot(dx, dy)[order])
    np.testing.assert_array_equal(bearing, bearings[source])
