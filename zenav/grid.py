"""The occupancy grid: zenav's one in-memory map type, with nav_msgs/OccupancyGrid conventions.

Cell values follow ROS: 0 is free, 100 is occupied, values in between are occupancy
probabilities in percent (``scale`` mode) and -1 is unknown. Row 0 is the *bottom* row of the
map image (map_server flips the image), so row index grows with +y in the map frame.
The paper's own 0 = occupied / 1 = free convention is not used anywhere in zenav.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

FREE = 0
OCCUPIED = 100
UNKNOWN = -1
FAR_CELL = 2**62
"""A cell index this far stands for any beyond it (a point at 1e308 m has no integer cell)."""

Cell = tuple[int, int]
"""A grid index ``(row, col)``; row grows with +y, col with +x."""


@dataclass(frozen=True, eq=False)
class OccupancyGrid:
    """A 2D occupancy grid in the map frame.

    ``data`` is an ``int8`` array of shape ``(height, width)``. ``origin`` is the map-frame pose
    ``(x, y, yaw)`` of the lower-left corner of cell ``(0, 0)``. The yaw is kept as the map file
    gives it, but like Nav2's costmap zenav plans in the unrotated grid frame: lookups ignore it.
    """

    data: npt.NDArray[np.int8]
    resolution: float
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        if self.data.ndim != 2 or self.data.dtype != np.int8:
            raise ValueError(
                f"data must be a 2D int8 array, got {self.data.dtype} {self.data.shape}"
            )
        if not self.resolution > 0.0:
            raise ValueError(f"resolution must be > 0, got {self.resolution}")

    @property
    def height(self) -> int:
        return int(self.data.shape[0])

    @property
    def width(self) -> int:
        return int(self.data.shape[1])

    def occupied(self, threshold: int = 65) -> npt.NDArray[np.bool_]:
        """Cells whose occupancy is at least ``threshold`` percent (unknown is not occupied)."""
        return self.data >= threshold

    def unknown(self) -> npt.NDArray[np.bool_]:
        return self.data < 0

    def contains(self, cell: Cell) -> bool:
        row, col = cell
        return 0 <= row < self.height and 0 <= col < self.width

    def world_to_cell(self, x: float, y: float) -> Cell:
        """The cell that contains map-frame point ``(x, y)`` (it may lie outside the grid; a
        point beyond ``2**62`` cells is taken there, still outside)."""
        col = np.floor((x - self.origin[0]) / self.resolution)
        row = np.floor((y - self.origin[1]) / self.resolution)
        return int(np.clip(row, -FAR_CELL, FAR_CELL)), int(np.clip(col, -FAR_CELL, FAR_CELL))

    def cell_to_world(self, cell: Cell) -> tuple[float, float]:
        """The map-frame centre of ``cell``."""
        row, col = cell
        return (
            self.origin[0] + (col + 0.5) * self.resolution,
            self.origin[1] + (row + 0.5) * self.resolution,
        )

    def cells_to_world(self, cells: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Vectorised :meth:`cell_to_world` for an ``(n, 2)`` array of ``(row, col)``."""
        rc = np.asarray(cells, dtype=np.float64).reshape(-1, 2)
        xy = np.empty_like(rc)
        xy[:, 0] = self.origin[0] + (rc[:, 1] + 0.5) * self.resolution
        xy[:, 1] = self.origin[1] + (rc[:, 0] + 0.5) * self.resolution
        return xy

    def world_to_cells(self, points: npt.ArrayLike) -> npt.NDArray[np.int64]:
        """Vectorised :meth:`world_to_cell` for an ``(n, 2)`` array of ``(x, y)``."""
        xy = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        rc = np.empty(xy.shape, dtype=np.int64)
        rc[:, 0] = np.floor((xy[:, 1] - self.origin[1]) / self.resolution)
        rc[:, 1] = np.floor((xy[:, 0] - self.origin[0]) / self.resolution)
        return rc

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """``(xmin, xmax, ymin, ymax)`` of the grid in the map frame, for plotting."""
        x0, y0 = self.origin[0], self.origin[1]
        return (x0, x0 + self.width * self.resolution, y0, y0 + self.height * self.resolution)

    def holds_disc(self, x: float, y: float, radius: float) -> bool:
        """Whether a disc of ``radius`` at ``(x, y)`` lies within the map's edges."""
        xmin, xmax, ymin, ymax = self.extent
        return xmin + radius <= x <= xmax - radius and ymin + radius <= y <= ymax - radius
