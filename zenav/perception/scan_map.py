"""An occupancy grid from scans taken at known poses: log-odds along each beam, the standard
occupancy grid mapping (Thrun, Burgard and Fox, Probabilistic Robotics, ch. 9).

For a recording without a map (a CARMEN log, a ROS 2 bag), the map its own scans show: its
walls are then mapped, so the tracker follows what moves rather than every wall. Each return
makes the cells its beam crosses more likely free and the cell it ends in more likely occupied;
a beam with no return tells nothing here. Cells no beam reached are unknown. The poses are the
recording's odometry, which drifts: over minutes a wall maps thicker, so map a window rather
than a whole long log.
"""

from __future__ import annotations

from collections.abc import Sequence

import numba
import numpy as np
import numpy.typing as npt

from zenav.grid import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from zenav.local.types import Pose2D
from zenav.perception.scan import LaserScan

HIT, MISS = 0.85, -0.4
"""Log-odds a return adds to the cell it ends in, and to each cell its beam crosses."""
CLAMP = 5.0
"""Log-odds are kept within +-CLAMP, so a cell seen often can still change."""


def scan_map(
    scans: Sequence[tuple[Pose2D, LaserScan]], resolution: float, margin_m: float
) -> OccupancyGrid:
    """The occupancy grid of ``scans`` (each with the robot's pose when it was taken), covering
    every sensor position and return with ``margin_m`` to spare: occupied where the log-odds
    exceed one return's, free where beams crossed more than they ended, else unknown."""
    sensors = np.array([[*_xy(s.sensor_pose(p))] for p, s in scans]).reshape(-1, 2)
    ends = [scan.points(pose) for pose, scan in scans]
    everything = np.vstack([sensors, *ends]) if len(sensors) else np.zeros((1, 2))
    low = everything.min(axis=0) - margin_m
    width, height = (np.ceil((everything.max(axis=0) + margin_m - low) / resolution) + 1).astype(
        int
    )
    odds = np.zeros((height, width), dtype=np.float64)
    seen = np.zeros((height, width), dtype=np.bool_)
    for sensor, points in zip(sensors, ends, strict=True):
        start = np.floor((sensor - low) / resolution).astype(np.int64)
        cells = np.floor((points - low) / resolution).astype(np.int64)
        _trace(odds, seen, start[0], start[1], cells)
    data = np.full((height, width), UNKNOWN, dtype=np.int8)
    data[seen] = FREE
    data[odds >= HIT] = OCCUPIED
    return OccupancyGrid(data, resolution, (float(low[0]), float(low[1]), 0.0))


def _xy(pose: Pose2D) -> tuple[float, float]:
    return pose.x, pose.y


@numba.njit(cache=True)
def _trace(
    odds: npt.NDArray[np.float64],
    seen: npt.NDArray[np.bool_],
    x0: int,
    y0: int,
    ends: npt.NDArray[np.int64],
) -> None:  # pragma: no cover - compiled
    """Each beam from cell (x0, y0) to its end cell: MISS on the cells it crosses (Bresenham's
    line), HIT on its end."""
    for k in range(ends.shape[0]):
        x1, y1 = ends[k, 0], ends[k, 1]
        dx, dy = abs(x1 - x0), -abs(y1 - y0)
        sx = 1 if x0 < x1 else -1
        sy = 1 if y0 < y1 else -1
        error, x, y = dx + dy, x0, y0
        while x != x1 or y != y1:
            odds[y, x] = max(odds[y, x] + MISS, -CLAMP)
            seen[y, x] = True
            doubled = 2 * error
            if doubled >= dy:
                error += dy
                x += sx
            if doubled <= dx:
                error += dx
                y += sy
        odds[y1, x1] = min(odds[y1, x1] + HIT, CLAMP)
        seen[y1, x1] = True
