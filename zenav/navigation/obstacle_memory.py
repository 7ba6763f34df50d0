"""The navigator's obstacle memory: unmapped obstacles stay marked while out of view.

Replanning round only what the current scan shows forgets a box the moment another hides it,
and the route flips back through it. As Nav2's obstacle layer does, a cell where a blocker was
seen stays marked until a later scan sees through it (a return from farther along the same
bearing) or ``memory_s`` passes without it being seen again. What lies along a moving
obstacle's trail is cleared too: its points were marked while it was not yet known to move, and
they trail behind it. :class:`Beams` answers "which points did this scan see through", for the
memory and the free-space test of :mod:`~zenav.navigation.track_motion` alike, by one rule
(:meth:`ObstacleMemory.seen_through`). Numpy and one numba kernel; time comes from scan stamps.
"""

from __future__ import annotations

import math
from functools import cached_property

import numba
import numpy as np
import numpy.typing as npt

from zenav.geometry import wrap_angle

FloatArray = npt.NDArray[np.float64]


_NO_TRAILS = (np.empty((0, 2)), np.empty((0, 2)), np.empty(0))


class ObstacleMemory:
    """Blocker points kept by map cell (the latest point seen in each), with their last sighting.

    ``resolution`` is the cell size (m); a remembered point is cleared by a scan return within
    ``bearing_tolerance`` (rad) of its bearing, on a beam passing within half a cell of it, and
    more than ``see_through`` (m) farther away (a beam grazing past a box's edge does not clear
    the box).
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
        self.lateral = 0.5 * resolution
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
        scan: Beams,
        blockers: FloatArray,
        moving: tuple[FloatArray, FloatArray, FloatArray] = _NO_TRAILS,
    ) -> FloatArray:
        """Clear what ``scan`` (all returns, as beams) sees through, what has expired and
        what lies within ``reach[k]`` of the segment from ``starts[k]`` to ``ends[k]``, ``moving =
        (starts, ends, reach)`` (the trails of moving obstacles), mark ``blockers``; the
        remembered points, the new ones included."""
        if not len(self._points) and not len(blockers):
            return self._points
        keys, first = np.unique(self._cell_keys(blockers), return_index=True)
        keep = stamp - self._stamps <= self.memory_s
        keep &= ~np.isin(self._keys, keys)  # a cell seen again takes the new point and stamp
        keep &= ~self.seen_through(scan, self._points)
        starts, ends, reach = moving
        for a, b, r in zip(starts, ends, reach, strict=True):
            keep &= segment_distance(self._points, a, b) > r
        self._keys = np.concatenate((self._keys[keep], keys))
        self._points = np.concatenate((self._points[keep], blockers[first]))
        self._stamps = np.concatenate((self._stamps[keep], np.full(len(keys), stamp)))
        return self._points

    def seen_through(self, scan: Beams, points: FloatArray) -> npt.NDArray[np.bool_]:
        """Which ``points`` ``scan`` sees through, by the rule that clears this memory."""
        return scan.seen_through(points, self.bearing_tolerance, self.see_through, self.lateral)

    def _cell_keys(self, points: FloatArray) -> npt.NDArray[np.int64]:
        """One integer per cell of side ``resolution`` (row and column packed in 64 bits)."""
        cells = np.floor(points / self.resolution).astype(np.int64)
        return (cells[:, 1] << np.int64(32)) + cells[:, 0]


class Beams:
    """A scan's beams from ``origin``, where it was taken, for :meth:`seen_through`: its returns
    ``scan`` and the ends of its beams that met nothing (``clear``, at the range limit). Their
    bearings are sorted on the first question (once per scan, and not at all for a scan nobody
    asks about)."""

    def __init__(
        self, origin: tuple[float, float], scan: FloatArray, clear: FloatArray | None = None
    ) -> None:
        self.origin = origin
        self.scan = scan
        self.clear = np.empty((0, 2)) if clear is None else clear

    @cached_property
    def _sorted(self) -> tuple[FloatArray, FloatArray]:
        """Bearings (rad, ascending) and ranges (m) of every beam."""
        ends = np.concatenate((self.scan, self.clear)) if len(self.clear) else self.scan
        dx, dy = ends[:, 0] - self.origin[0], ends[:, 1] - self.origin[1]
        bearings = np.arctan2(dy, dx)
        order = np.argsort(bearings)
        return bearings[order], np.hypot(dx, dy)[order]

    def seen_through(
        self, points: FloatArray, bearing_tolerance: float, margin: float, lateral: float = math.inf
    ) -> npt.NDArray[np.bool_]:
        """Which ``points`` a beam ends beyond, on the same bearing (within
        ``bearing_tolerance``, and passing within ``lateral`` of the point) and more than
        ``margin`` farther: the beam passed through them, so they were free when it was cast."""
        (ox, oy), (bearings, ranges) = self.origin, self._sorted
        return _seen_through(
            bearings, ranges, ox, oy, np.ascontiguousarray(points, dtype=np.float64),
            bearing_tolerance, margin, lateral,
        )  # fmt: skip


@numba.njit(cache=True)
def _seen_through(
    bearings: FloatArray,
    ranges: FloatArray,
    ox: float,
    oy: float,
    points: FloatArray,
    bearing_tolerance: float,
    margin: float,
    lateral: float,
) -> npt.NDArray[np.bool_]:
    """The kernel of :meth:`Beams.seen_through`: the nearest beam by bearing on either side of
    each point (wrapping round at +-pi)."""
    n = bearings.shape[0]
    seen = np.zeros(points.shape[0], dtype=np.bool_)
    if n == 0:
        return seen
    for i in range(points.shape[0]):
        mx, my = points[i, 0] - ox, points[i, 1] - oy
        at, distance = math.atan2(my, mx), math.hypot(mx, my)
        right = np.searchsorted(bearings, at) % n
        for side in ((right - 1) % n, right):
            gap = abs(wrap_angle(bearings[side] - at))
            if gap <= bearing_tolerance and gap * distance <= lateral:
                seen[i] = seen[i] or ranges[side] > distance + margin
    return seen


def segment_distance(
    points: FloatArray, a: npt.ArrayLike, b: npt.ArrayLike
) -> npt.NDArray[np.float64]:
    """Each point's distance (m) to the segment from ``a`` to ``b`` (a point when they meet)."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    ab = b - a
    length2 = float(ab @ ab)
    t = np.zeros(len(points)) if length2 == 0.0 else np.clip((points - a) @ ab / length2, 0.0, 1.0)
    nearest = a + t[:, None] * ab
    return np.hypot(points[:, 0] - nearest[:, 0], points[:, 1] - nearest[:, 1])
