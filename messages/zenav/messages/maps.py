"""The map on the wire: nav_msgs/OccupancyGrid semantics, convertible to :mod:`zenav.grid`."""

from __future__ import annotations

import hashlib
import struct

import numpy as np
import numpy.typing as npt

from zenav import grid as zgrid
from zenav.messages.common import (
    Header,
    Message,
    Pose2D,
    PositiveFloat,
    PositiveInt,
    require_finite,
)
from zenav.messages.packing import INT8, pack


class OccupancyGrid(Message, frozen=True, kw_only=True):
    """A 2D occupancy grid in ``header.frame_id`` (nav_msgs/OccupancyGrid, as map_server gives).

    ``data`` is ``width * height`` int8 cells, row-major starting at cell ``(0, 0)``, whose
    lower-left corner is ``origin``; rows grow with +y. Values: -1 unknown, 0 free .. 100
    occupied. ``map_id`` names the map's content (by default a digest of it), so a replaced map
    is recognisable whoever sends it, and a route can say which map it was planned on.
    """

    header: Header
    map_id: str
    resolution: PositiveFloat
    width: PositiveInt
    height: PositiveInt
    origin: Pose2D
    data: bytes

    def __post_init__(self) -> None:
        require_finite(self, "resolution")
        if len(self.data) != self.width * self.height:
            raise ValueError(
                f"data holds {len(self.data)} cells but width * height is "
                f"{self.width} * {self.height}"
            )
        cells = np.frombuffer(self.data, dtype=INT8)
        low, high = int(cells.min()), int(cells.max())
        if low < zgrid.UNKNOWN or high > zgrid.OCCUPIED:
            bad = low if low < zgrid.UNKNOWN else high
            raise ValueError(f"cell values must be -1 (unknown) or 0..100, got {bad}")

    def data_array(self) -> npt.NDArray[np.int8]:
        """The cells as a read-only ``(height, width)`` int8 view of ``data`` (no copy)."""
        return np.frombuffer(self.data, dtype=INT8).reshape(self.height, self.width)

    def to_grid(self) -> zgrid.OccupancyGrid:
        """zenav's in-memory grid, sharing this message's cells (read-only)."""
        origin = (self.origin.x, self.origin.y, self.origin.yaw)
        return zgrid.OccupancyGrid(self.data_array(), self.resolution, origin)

    @classmethod
    def from_array(
        cls,
        data: npt.ArrayLike,
        *,
        header: Header,
        resolution: float,
        origin: Pose2D,
        map_id: str | None = None,
    ) -> OccupancyGrid:
        """A map of the ``(height, width)`` cells ``data`` (converted to int8); ``map_id``
        defaults to :func:`map_digest` of it."""
        cells = np.asarray(data)
        if cells.ndim != 2:
            raise ValueError(f"data must be 2D (height, width), got shape {cells.shape}")
        packed = pack(cells, INT8)
        height, width = cells.shape
        if map_id is None:
            map_id = map_digest(packed, width, height, resolution, origin)
        return cls(
            header=header,
            map_id=map_id,
            resolution=resolution,
            width=width,
            height=height,
            origin=origin,
            data=packed,
        )

    @classmethod
    def from_grid(
        cls, grid: zgrid.OccupancyGrid, *, header: Header, map_id: str | None = None
    ) -> OccupancyGrid:
        """The message for zenav's grid; ``to_grid`` gives back equal cells, resolution, origin."""
        x, y, yaw = grid.origin
        return cls.from_array(
            grid.data,
            header=header,
            resolution=grid.resolution,
            origin=Pose2D(x, y, yaw),
            map_id=map_id,
        )


def map_digest(data: bytes, width: int, height: int, resolution: float, origin: Pose2D) -> str:
    """A 16-hex-digit BLAKE2b digest of a map's geometry and cells: equal maps, equal ids."""
    geometry = struct.pack("<QQdddd", width, height, resolution, origin.x, origin.y, origin.yaw)
    digest = hashlib.blake2b(geometry, digest_size=8)
    digest.update(data)
    return digest.hexdigest()
