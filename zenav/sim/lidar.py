"""A simulated planar lidar: exact ray casting against the true occupancy grid and moving circles.

Grid rays use the Amanatides-Woo traversal (DDA): the range is the distance to the boundary of the
first cell with occupancy >= 65 (unknown cells are transparent). Circles are intersected in
closed form. Beams without a return read ``inf``; Gaussian noise comes from a seeded generator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
import numpy.typing as npt

from zenav.grid import OccupancyGrid
from zenav.local.types import Pose2D
from zenav.perception.scan import LaserScan
from zenav.sim.robot import check_param

FULL_CIRCLE_TOL = 1e-3
"""A field of view within this of 2*pi (rad) counts as a full circle (e.g. the YAML's 6.2832)."""

CLEARANCE_CAP = 255
"""Largest stored free-space clearance (cells)."""


MAX_BEAMS = 16384
"""The most beams a simulated scan takes: four times a 0.1-degree 2D lidar's (a scenario
asking for more is a slip, and would raycast for hours)."""


@dataclass(frozen=True)
class LidarParams:
    """Beam layout, range limits (m), range noise std (m) and scan rate (Hz) of a 2D lidar.

    Beams are centred on the robot heading, starting at ``-fov/2``. A full circle spaces them by
    ``fov/beams`` (no duplicate last beam), a partial fan by ``fov/(beams-1)`` (both edges hit).
    """

    beams: int = 360
    fov: float = 2.0 * math.pi
    range_max: float = 8.0
    range_min: float = 0.05
    noise_std: float = 0.0
    rate_hz: float = 10.0

    def __post_init__(self) -> None:
        check_param(1 <= self.beams <= MAX_BEAMS, "beams", f"must be 1 to {MAX_BEAMS}", self.beams)
        check_param(
            0.0 < self.fov <= 2.0 * math.pi + FULL_CIRCLE_TOL,
            "fov",
            "must be in (0, 2*pi]",
            self.fov,
        )
        check_param(self.range_min >= 0.0, "range_min", "must be >= 0", self.range_min)
        check_param(
            self.range_max > self.range_min, "range_max", "must be > range_min", self.range_max
        )
        check_param(self.noise_std >= 0.0, "noise_std", "must be >= 0", self.noise_std)
        check_param(self.rate_hz > 0.0, "rate_hz", "must be > 0", self.rate_hz)

    @property
    def full_circle(self) -> bool:
        return self.fov >= 2.0 * math.pi - FULL_CIRCLE_TOL

    @property
    def angle_min(self) -> float:
        return -0.5 * self.fov

    @property
    def angle_increment(self) -> float:
        if self.full_circle:
            return self.fov / self.beams
        return self.fov / (self.beams - 1) if self.beams > 1 else 0.0

    @property
    def period(self) -> float:
        """Seconds between scans."""
        return 1.0 / self.rate_hz


@numba.njit(cache=True)
def _slab(p: float, d: float, size: int, t0: float, t1: float) -> tuple[float, float]:
    """The parameter interval ``[t0, t1]`` of the ray ``p + t d`` narrowed to ``0 <= p <= size``."""
    if d == 0.0:
        return (t0, t1) if 0.0 <= p <= size else (np.inf, -np.inf)
    ta, tb = (0.0 - p) / d, (size - p) / d
    return max(t0, min(ta, tb)), min(t1, max(ta, tb))


@numba.njit(cache=True)
def chessboard_clearance(walls: npt.NDArray[np.bool_]) -> npt.NDArray[np.uint8]:
    """Chessboard distance (cells) from every cell to the nearest wall cell, capped at 255.

    The exact two-pass transform; 0 on walls. Any point of a cell with clearance ``k`` is at least
    ``k - 1`` cells (Euclidean) from every wall square, which lets rays skip free space safely.
    The cap keeps that true and fits one byte per cell: ray casting is bound by memory latency.
    """
    h, w = walls.shape
    d = np.empty((h, w), dtype=np.int32)
    for r in range(h):
        for c in range(w):
            d[r, c] = 0 if walls[r, c] else h + w
    for r in range(h):
        for c in range(w):
            v = d[r, c]
            if c > 0:
                v = min(v, d[r, c - 1] + 1)
            if r > 0:
                v = min(v, d[r - 1, c] + 1)
                if c > 0:
                    v = min(v, d[r - 1, c - 1] + 1)
                if c < w - 1:
                    v = min(v, d[r - 1, c + 1] + 1)
            d[r, c] = v
    for r in range(h - 1, -1, -1):
        for c in range(w - 1, -1, -1):
            v = d[r, c]
            if c < w - 1:
                v = min(v, d[r, c + 1] + 1)
            if r < h - 1:
                v = min(v, d[r + 1, c] + 1)
                if c > 0:
                    v = min(v, d[r + 1, c - 1] + 1)
                if c < w - 1:
                    v = min(v, d[r + 1, c + 1] + 1)
            d[r, c] = v
    return np.minimum(d, CLEARANCE_CAP).astype(np.uint8)


@numba.njit(cache=True)
def _next_boundary(cell: int, offset: float, g: float, d: float, inv_d: float) -> float:
    """Ray parameter of the next cell boundary along one axis (``inf`` for an axis-parallel ray)."""
    return (cell + offset - g) * inv_d if d != 0.0 else np.inf


@numba.njit(cache=True)
def _grid_ray(
    clear: npt.NDArray[np.uint8], gx: float, gy: float, dx: float, dy: float, tmax: float
) -> float:
    """Distance (cells) along unit ``(dx, dy)`` from ``(gx, gy)`` to the first wall cell.

    Amanatides-Woo traversal in cell units; where ``clear`` (see :func:`chessboard_clearance`)
    guarantees ``k - 1`` cells of free space the ray jumps ahead, which changes no result. A ray
    that starts outside the grid is first clipped to it. ``inf`` when no wall lies within ``tmax``.
    """
    h, w = clear.shape
    t, t1 = _slab(gx, dx, w, 0.0, tmax)
    t, t1 = _slab(gy, dy, h, t, t1)
    if t > t1:
        return np.inf
    col = min(max(math.floor(gx + t * dx), 0), w - 1)
    row = min(max(math.floor(gy + t * dy), 0), h - 1)
    sx, offx = (1, 1.0) if dx > 0.0 else (-1, 0.0)
    sy, offy = (1, 1.0) if dy > 0.0 else (-1, 0.0)
    inv_dx = 1.0 / dx if dx != 0.0 else 0.0
    inv_dy = 1.0 / dy if dy != 0.0 else 0.0
    tx = _next_boundary(col, offx, gx, dx, inv_dx)
    ty = _next_boundary(row, offy, gy, dy, inv_dy)
    while True:
        k = clear[row, col]
        if k == 0:
            return t
        if k >= 3:
            t += k - 1
            col = math.floor(gx + t * dx)
            row = math.floor(gy + t * dy)
            tx = _next_boundary(col, offx, gx, dx, inv_dx)
            ty = _next_boundary(row, offy, gy, dy, inv_dy)
        elif tx < ty:
            t = tx
            col += sx
            tx = _next_boundary(col, offx, gx, dx, inv_dx)
        else:
            t = ty
            row += sy
            ty = _next_boundary(row, offy, gy, dy, inv_dy)
        if t >= tmax or col < 0 or col >= w or row < 0 or row >= h:
            return np.inf


@numba.njit(cache=True)
def _circle_ray(
    x: float, y: float, dx: float, dy: float, cx: float, cy: float, radius: float
) -> float:
    """Distance along unit ``(dx, dy)`` to the circle's boundary; 0 inside it, ``inf`` on a miss."""
    mx, my = x - cx, y - cy
    b = mx * dx + my * dy
    c = mx * mx + my * my - radius * radius
    if c <= 0.0:
        return 0.0
    if b > 0.0:
        return np.inf
    disc = b * b - c
    if disc < 0.0:
        return np.inf
    return -b - math.sqrt(disc)


@numba.njit(cache=True)
def cast_rays(
    clear: npt.NDArray[np.uint8],
    resolution: float,
    origin_x: float,
    origin_y: float,
    pose: tuple[float, float, float],
    beams: npt.NDArray[np.float64],
    range_max: float,
    centres: npt.NDArray[np.float64],
    radii: npt.NDArray[np.float64],
) -> npt.NDArray[np.float64]:
    """Exact ranges (m) from ``pose = (x, y, yaw)`` along the robot-frame unit ``beams`` (n, 2);
    ``inf`` when nothing is hit before ``range_max``.

    ``clear`` is :func:`chessboard_clearance` of the wall mask (any array that is 0 on walls,
    positive and at most the true clearance elsewhere gives the same ranges); ``centres`` (m, 2)
    and ``radii`` (m,) are the circles. Beams are rotated by ``yaw`` rather than re-evaluating
    trigonometry per beam.
    """
    x, y, yaw = pose
    cy, sy = math.cos(yaw), math.sin(yaw)
    n = beams.shape[0]
    out = np.empty(n)
    gx = (x - origin_x) / resolution
    gy = (y - origin_y) / resolution
    tmax = range_max / resolution
    for i in range(n):
        dx = cy * beams[i, 0] - sy * beams[i, 1]
        dy = sy * beams[i, 0] + cy * beams[i, 1]
        best = _grid_ray(clear, gx, gy, dx, dy, tmax) * resolution
        for k in range(radii.shape[0]):
            best = min(best, _circle_ray(x, y, dx, dy, centres[k, 0], centres[k, 1], radii[k]))
        out[i] = best if best < range_max else np.inf
    return out


class Lidar:
    """A lidar mounted at the robot centre, looking at one true occupancy grid."""

    def __init__(self, grid: OccupancyGrid, params: LidarParams) -> None:
        self.grid = grid
        self.params = params
        self._clear = chessboard_clearance(np.ascontiguousarray(grid.occupied()))
        angles = params.angle_min + params.angle_increment * np.arange(params.beams)
        self._beams = np.column_stack((np.cos(angles), np.sin(angles)))

    def scan(
        self,
        pose: Pose2D,
        stamp: float,
        centres: npt.NDArray[np.float64],
        radii: npt.NDArray[np.float64],
        rng: np.random.Generator | None = None,
    ) -> LaserScan:
        """The scan seen from ``pose`` with circles ``centres`` (m, 2) / ``radii`` (m,) present.

        With ``noise_std > 0`` and an ``rng``, every beam with a return gets Gaussian range noise
        (one normal is drawn per beam, hit or not, so the stream is independent of the scene).
        """
        p = self.params
        ranges = cast_rays(
            self._clear,
            self.grid.resolution,
            self.grid.origin[0],
            self.grid.origin[1],
            (pose.x, pose.y, pose.yaw),
            self._beams,
            p.range_max,
            np.ascontiguousarray(centres, dtype=np.float64).reshape(-1, 2),
            np.ascontiguousarray(radii, dtype=np.float64).reshape(-1),
        )
        if p.noise_std > 0.0 and rng is not None:
            ranges = ranges + p.noise_std * rng.standard_normal(ranges.size)
        return LaserScan(
            stamp=stamp,
            angle_min=p.angle_min,
            angle_increment=p.angle_increment,
            range_min=p.range_min,
            range_max=p.range_max,
            ranges=ranges.astype(np.float32),
        )
