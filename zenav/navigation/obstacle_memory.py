"""The navigator's obstacle memory: unmapped obstacles stay marked while out of view.

Replanning round only what the current scan shows forgets a box the moment another hides it,
and the route flips back through it. As Nav2's obstacle layer does, a cell where a blocker was
seen stays marked until a later scan sees through it (a return from farther along the same
bearing) or ``memory_s`` passes without it being seen again. What lies on a moving obstacle is
cleared too: its points were marked while its track was young, and they trail behind it.
Pure numpy; time comes from scan stamps.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]


class ObstacleMemory:
    """Blocker points kept by map cell (the latest point seen in each), with their last sighting.

    ``resolution`` is the cell size (m); a remembered point is cleared by a scan return within
    ``bearing_tolerance`` (rad) of its bearing and more than ``see_through`` (m) farther away.
    """

    def __init__(
        self,
        resolution: float,
        memory_s: float,
        bearing_tolerance: float = math.radians(1.0),
        see_through: float = 0.1,
    ) -> None:
        self.resolution = resolution
        self.memory_s = memory_s
        self.bearing_tolerance = bearing_tolerance
        self.see_through = see_through
        self._keys = np.empty(0, dtype=np.int64)  # one per cell, see _cell_keys
        self._points = np.empty((0, 2))
        self._stamps = np.empty(0)

    @property
    def points(self) -> FloatArray:
        """The remembered blocker points, (n, 2)."""
        return self._points

    def update(
        self,
        stamp: float,
        origin: tuple[float, float],
        scan: FloatArray,
        blockers: FloatArray,
        moving: tuple[FloatArray, FloatArray] = (np.empty((0, 2)), np.empty(0)),
    ) -> FloatArray:
        """Clear what ``scan`` (all returns, from ``origin``) sees through, what has expired and
        what lies within the ``moving = (centres, reach)`` discs, mark ``blockers``; the
        remembered points, the new ones included."""
        if not len(self._points) and not len(blockers):
            return self._points
        keys, first = np.unique(self._cell_keys(blockers), return_index=True)
        keep = stamp - self._stamps <= self.memory_s
        keep &= ~np.isin(self._keys, keys)  # a cell seen again takes the new point and stamp
        keep &= ~self._seen_through(origin, scan)
        centres, reach = moving
        for (cx, cy), r in zip(centres, reach, strict=True):
            keep &= np.hypot(self._points[:, 0] - cx, self._points[:, 1] - cy) > r
        self._keys = np.concatenate((self._keys[keep], keys))
        self._points = np.concatenate((self._points[keep], blockers[first]))
        self._stamps = np.concatenate((self._stamps[keep], np.full(len(keys), stamp)))
        return self._points

    def _cell_keys(self, points: FloatArray) -> npt.NDArray[np.int64]:
        """One integer per cell of side ``resolution`` (row and column packed in 64 bits)."""
        cells = np.floor(points / self.resolution).astype(np.int64)
        return (cells[:, 1] << np.int64(32)) + cells[:, 0]

    def _seen_through(self, origin: tuple[float, float], scan: FloatArray) -> npt.NDArray[np.bool_]:
        """Which remembered points a return of ``scan`` lies beyond, on the same bearing."""
        if not len(self._points) or not len(scan):
            return np.zeros(len(self._points), dtype=np.bool_)
        dx, dy = scan[:, 0] - origin[0], scan[:, 1] - origin[1]
        bearings, ranges = np.arctan2(dy, dx), np.hypot(dx, dy)
        order = np.argsort(bearings)
        bearings, ranges = bearings[order], ranges[order]
        mx, my = self._points[:, 0] - origin[0], self._points[:, 1] - origin[1]
        at, distance = np.arctan2(my, mx), np.hypot(mx, my)
        # The nearest return by bearing on either side (wrapping round at +-pi).
        right = np.searchsorted(bearings, at) % len(bearings)
        left = (right - 1) % len(bearings)
        seen = np.zeros(len(at), dtype=np.bool_)
        for side in (left, right):
            gap = np.abs((bearings[side] - at + math.pi) % (2.0 * math.pi) - math.pi)
            seen |= (gap <= self.bearing_tolerance) & (ranges[side] > distance + self.see_through)
        return seen
