"""Lidar ray casting against closed forms: a box room, circles, unknown cells, range limits."""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt
import pytest
from helpers.worlds import walled_grid

from zenav.grid import UNKNOWN, OccupancyGrid
from zenav.local.types import Pose2D
from zenav.perception.scan import LaserScan
from zenav.sim.lidar import Lidar, LidarParams, cast_rays, chessboard_clearance

RES = 0.1
NO_CIRCLES = (np.zeros((0, 2)), np.zeros(0))


def box_room() -> OccupancyGrid:
    """A 4 m square room with a one-cell wall: free interior from RES to 4 - RES."""
    return walled_grid(4.0, 4.0, RES)


def box_ranges(x: float, y: float, angles: npt.NDArray[np.float64], lo: float, hi: float) -> list:
    """Closed form: distance from (x, y) inside the box [lo, hi]^2 to its boundary per angle."""
    out = []
    for a in angles:
        c, s = math.cos(a), math.sin(a)
        tx = (hi - x) / c if c > 1e-12 else (lo - x) / c if c < -1e-12 else math.inf
        ty = (hi - y) / s if s > 1e-12 else (lo - y) / s if s < -1e-12 else math.inf
        out.append(min(tx, ty))
    return out


def test_box_room_axes_and_diagonals() -> None:
    scan = Lidar(box_room(), LidarParams()).scan(Pose2D(1.5, 2.0, 0.0), 0.0, *NO_CIRCLES)
    deg = {round(math.degrees(a)): r for a, r in zip(scan.angles, scan.ranges, strict=True)}
    assert deg[0] == pytest.approx(2.4, abs=1e-6)
    assert deg[-180] == pytest.approx(1.4, abs=1e-6)
    assert deg[90] == pytest.approx(1.9, abs=1e-6)
    assert deg[-90] == pytest.approx(1.9, abs=1e-6)
    assert deg[45] == pytest.approx(1.9 * math.sqrt(2.0), abs=1e-6)
    assert deg[-135] == pytest.approx(1.4 * math.sqrt(2.0), abs=1e-6)


@pytest.mark.parametrize("pose", [Pose2D(1.5, 2.0, 0.0), Pose2D(0.73, 3.21, 2.2)])
def test_every_beam_matches_the_closed_form_box(pose: Pose2D) -> None:
    scan = Lidar(box_room(), LidarParams(beams=720)).scan(pose, 0.0, *NO_CIRCLES)
    expected = box_ranges(pose.x, pose.y, pose.yaw + scan.angles, 0.1, 3.9)
    np.testing.assert_allclose(scan.ranges, expected, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(scan.points(pose).clip(0.1, 3.9), scan.points(pose), atol=1e-5)


def test_scan_points_drop_invalid_returns_and_rotate_with_the_pose() -> None:
    ranges = np.array([1.0, np.inf, 0.01, 2.0, np.nan, 8.0], dtype=np.float32)
    scan = LaserScan(0.0, -np.pi / 2, np.pi / 4, 0.05, 8.0, ranges)
    points = scan.points(Pose2D(1.0, 2.0, np.pi / 2))
    # beams 0 and 3 remain (too short, inf, nan and range_max are no returns), at robot-frame
    # bearings -90 and 45 degrees, i.e. map bearings 0 and 135 degrees
    expected = [[2.0, 2.0], [1.0 - math.sqrt(2.0), 2.0 + math.sqrt(2.0)]]
    np.testing.assert_allclose(points, expected, atol=1e-12)
    # Beams 1 (inf) and 5 (range_max) met nothing: their ends at range_max, map bearings 45
    # and 225 degrees. Too near (2) and nan (4) say nothing of the space beyond.
    clear = scan.clear_points(Pose2D(1.0, 2.0, np.pi / 2))
    h = 8.0 / math.sqrt(2.0)
    np.testing.assert_allclose(clear, [[1.0 + h, 2.0 + h], [1.0 - h, 2.0 - h]], atol=1e-9)


def test_beam_layout_is_centred_on_the_heading() -> None:
    full = LidarParams(beams=360, fov=6.2832)
    assert full.angle_min == pytest.approx(-3.1416)
    assert full.angle_increment == pytest.approx(6.2832 / 360)
    fan = LidarParams(beams=181, fov=math.pi)
    assert fan.angle_min == pytest.approx(-math.pi / 2)
    assert fan.angle_min + 180 * fan.angle_increment == pytest.approx(math.pi / 2)
    # the heading rotates the fan: beam 90 of the half-circle fan looks along yaw
    scan = Lidar(box_room(), fan).scan(Pose2D(1.5, 2.0, math.pi / 2), 0.0, *NO_CIRCLES)
    assert scan.ranges[90] == pytest.approx(1.9, abs=1e-6)


def test_circle_ahead_returns_distance_minus_radius() -> None:
    lidar = Lidar(box_room(), LidarParams(beams=360))
    centre, radius = np.array([[2.5, 2.0]]), np.array([0.3])
    scan = lidar.scan(Pose2D(1.0, 2.0, 0.0), 0.0, centre, radius)
    assert scan.ranges[180] == pytest.approx(1.5 - 0.3, abs=1e-6)
    # a beam at angle a hits the circle at t = d cos a - sqrt(r^2 - d^2 sin^2 a)
    a = scan.angles[185]
    assert scan.ranges[185] == pytest.approx(
        1.5 * math.cos(a) - math.sqrt(0.09 - (1.5 * math.sin(a)) ** 2), abs=1e-6
    )
    # beams that miss the circle still see the wall behind it
    assert scan.ranges[180 + 20] == pytest.approx(2.9 / math.cos(math.radians(20)), abs=1e-6)
    inside = lidar.scan(Pose2D(2.5, 2.1, 0.0), 0.0, centre, radius)
    assert np.all(inside.ranges == 0.0)


def test_unknown_and_sub_threshold_cells_are_transparent() -> None:
    room = box_room()
    data = room.data.copy()
    data[5:35, 25:30] = UNKNOWN
    data[5:35, 30:32] = 64
    grey = OccupancyGrid(data, RES)
    pose = Pose2D(1.5, 2.0, 0.0)
    clean = Lidar(room, LidarParams()).scan(pose, 0.0, *NO_CIRCLES)
    seen = Lidar(grey, LidarParams()).scan(pose, 0.0, *NO_CIRCLES)
    np.testing.assert_array_equal(clean.ranges, seen.ranges)
    data[20, 33] = 65
    wall = Lidar(OccupancyGrid(data, RES), LidarParams()).scan(pose, 0.0, *NO_CIRCLES)
    assert wall.ranges[180] == pytest.approx(3.3 - 1.5, abs=1e-6)


def test_no_return_beyond_range_max_is_inf() -> None:
    lidar = Lidar(box_room(), LidarParams(range_max=2.0))
    scan = lidar.scan(Pose2D(1.5, 2.0, 0.0), 0.0, *NO_CIRCLES)
    assert np.isinf(scan.ranges[180])  # wall at 2.4 m
    assert scan.ranges[0] == pytest.approx(1.4, abs=1e-6)
    assert not scan.valid[180] and scan.valid[0]
    open_space = OccupancyGrid(np.zeros((50, 50), dtype=np.int8), RES)
    empty = Lidar(open_space, LidarParams()).scan(Pose2D(2.0, 2.0, 0.0), 0.0, *NO_CIRCLES)
    assert np.all(np.isinf(empty.ranges))


def test_ray_starting_outside_the_grid_enters_it() -> None:
    scan = Lidar(box_room(), LidarParams()).scan(Pose2D(-1.0, 2.05, 0.0), 0.0, *NO_CIRCLES)
    assert scan.ranges[180] == pytest.approx(1.0, abs=1e-6)  # hits the outer face of the wall
    assert np.isinf(scan.ranges[0])


def test_seeded_noise_is_reproducible_and_gaussian() -> None:
    lidar = Lidar(box_room(), LidarParams(beams=720, noise_std=0.01))
    pose = Pose2D(1.5, 2.0, 0.0)
    a = lidar.scan(pose, 0.0, *NO_CIRCLES, rng=np.random.default_rng(7))
    b = lidar.scan(pose, 0.0, *NO_CIRCLES, rng=np.random.default_rng(7))
    np.testing.assert_array_equal(a.ranges, b.ranges)
    exact = lidar.scan(pose, 0.0, *NO_CIRCLES)
    error = a.ranges.astype(np.float64) - exact.ranges
    assert np.std(error) == pytest.approx(0.01, rel=0.1)
    assert abs(np.mean(error)) < 0.002


def test_free_space_skipping_changes_no_range() -> None:
    rng = np.random.default_rng(3)
    walls = rng.random((120, 160)) < 0.01
    walls[40:80, 60:64] = True
    plain = (~walls).astype(np.uint8)  # clearance 1 everywhere: pure cell-by-cell traversal
    clear = chessboard_clearance(walls)
    angles = rng.uniform(-math.pi, math.pi, 64)
    beams = np.column_stack((np.cos(angles), np.sin(angles)))
    for _ in range(30):
        pose = (rng.uniform(-0.5, 16.5), rng.uniform(-0.5, 12.5), rng.uniform(-math.pi, math.pi))
        fast = cast_rays(clear, RES, 0.0, 0.0, pose, beams, 8.0, *NO_CIRCLES)
        slow = cast_rays(plain, RES, 0.0, 0.0, pose, beams, 8.0, *NO_CIRCLES)
        np.testing.assert_array_equal(fast, slow)


def test_chessboard_clearance_matches_brute_force() -> None:
    rng = np.random.default_rng(5)
    walls = rng.random((17, 23)) < 0.05
    rows, cols = np.nonzero(walls)
    r, c = np.mgrid[0:17, 0:23]
    brute = np.max(np.abs(np.stack([r[..., None] - rows, c[..., None] - cols])), axis=0).min(
        axis=-1
    )
    np.testing.assert_array_equal(chessboard_clearance(walls), brute)
