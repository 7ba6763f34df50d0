"""Occupancy grid mapping from scans at known poses: a square room seen from two poses maps its
walls occupied, its inside free and what lies beyond unknown."""

from __future__ import annotations

import math

import numpy as np

from zenav.grid import FREE, OCCUPIED, UNKNOWN
from zenav.local.types import Pose2D
from zenav.perception.scan import LaserScan
from zenav.perception.scan_map import scan_map

HALF = 2.0
"""The room spans [-2, 2] in x and y."""


def room_scan(pose: Pose2D, beams: int = 720) -> LaserScan:
    """The ranges a lidar at ``pose`` measures to the room's walls (a gap of no returns too)."""
    angles = pose.yaw + -math.pi + 2 * math.pi / beams * np.arange(beams)
    c, s = np.cos(angles), np.sin(angles)
    with np.errstate(divide="ignore"):
        tx = np.where(c > 0, (HALF - pose.x) / c, np.where(c < 0, (-HALF - pose.x) / c, np.inf))
        ty = np.where(s > 0, (HALF - pose.y) / s, np.where(s < 0, (-HALF - pose.y) / s, np.inf))
    ranges = np.minimum(tx, ty).astype(np.float32)
    ranges[:20] = np.inf  # beams that met nothing: they tell nothing
    return LaserScan(0.0, -math.pi, 2 * math.pi / beams, 0.05, 12.0, ranges)


def test_a_room_maps_its_walls_occupied_its_inside_free_and_beyond_unknown() -> None:
    poses = [Pose2D(-0.5, 0.3, 0.2), Pose2D(0.8, -0.4, 2.0)]
    grid = scan_map([(p, room_scan(p)) for p in poses], resolution=0.05, margin_m=1.0)
    centres = grid.cells_to_world(np.argwhere(grid.data == OCCUPIED))
    to_wall = np.min(np.abs(np.abs(centres) - HALF), axis=1)
    assert len(centres) > 300 and to_wall.max() <= 0.05 + 1e-9  # within a cell of a wall
    for x, y in [(0.0, 0.0), (1.5, 1.5), (-1.5, -1.0)]:
        assert grid.data[grid.world_to_cell(x, y)] == FREE
    for x, y in [(2.6, 0.0), (0.0, -2.7)]:
        assert grid.data[grid.world_to_cell(x, y)] == UNKNOWN
    xmin, xmax, ymin, ymax = grid.extent
    assert xmin <= -HALF - 1.0 and xmax >= HALF + 1.0 and ymin <= -HALF - 1.0 <= HALF + 1.0 <= ymax
    again = scan_map([(p, room_scan(p)) for p in poses], resolution=0.05, margin_m=1.0)
    assert np.array_equal(grid.data, again.data) and grid.origin == again.origin
