"""The navigator's own collision check: scan returns inside the robot's footprint, or its centre
in an occupied cell or off the map.

One stray return (range noise) is no contact: it takes ``min_points`` of them, as in Nav2's
collision monitor. The check runs once per control cycle, before anything else is decided.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap

FloatArray = npt.NDArray[np.float64]


class FootprintContact:
    """Contact of a disc footprint of ``radius`` (m) on ``costmap``'s grid and a scan's points."""

    def __init__(self, costmap: Costmap, radius: float, min_points: int) -> None:
        grid = costmap.grid
        self._data = grid.data
        self._origin = (grid.origin[0], grid.origin[1], grid.resolution)
        self._lethal = costmap.params.lethal_threshold
        self.radius = radius
        self.min_points = min_points

    def touches(self, position: tuple[float, float], points: FloatArray) -> bool:
        """Whether the footprint at ``position`` has ``min_points`` of ``points`` (map frame)
        inside it, or its centre lies in a lethal cell or off the grid."""
        x, y = position
        return bool(
            _contact(
                self._data, self._origin, self._lethal, points, x, y, self.radius,
                self.min_points,
            )
        )  # fmt: skip


@numba.njit(cache=True)
def _contact(
    data: npt.NDArray[np.int8],
    origin: tuple[float, float, float],
    lethal: int,
    points: FloatArray,
    x: float,
    y: float,
    radius: float,
    min_points: int,
) -> bool:
    """Whether ``(x, y)`` lies off the grid ``data`` (``origin = (x0, y0, resolution)``) or in a
    cell at or above ``lethal``, or at least ``min_points`` points lie within ``radius`` of it."""
    x0, y0, res = origin
    row, col = math.floor((y - y0) / res), math.floor((x - x0) / res)
    if not (0 <= row < data.shape[0] and 0 <= col < data.shape[1]) or data[row, col] >= lethal:
        return True
    count = 0
    for i in range(points.shape[0]):
        if (points[i, 0] - x) ** 2 + (points[i, 1] - y) ** 2 < radius * radius:
            count += 1
    return count >= min_points
