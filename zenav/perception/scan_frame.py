"""One lidar scan as every consumer sees it: projected once, split once, tracks attached once.

A :class:`ScanFrame` is built once per scan from the scan, the odometry pose it was taken at and
the static map, and then handed as it is to the tracker, the navigator and the local planner
until the next scan: nobody projects, filters or clusters the scan again, and nobody needs to
recognise a scan it has seen, so a service that decodes each scan into a fresh buffer gets
exactly what the simulator gets. It holds:

- the returns in the map frame, in beam order, and the ends (at the range limit) of the beams
  that met nothing: space seen free;
- which returns the static map explains, by one rule (:class:`MapMatch`): a return in a cell
  within ``tolerance`` of an occupied cell is the map's. The rest are unexpected obstacles: the
  tracker's input, the navigator's blockers and the field's unmapped obstacles;
- after tracking (:meth:`ScanFrame.with_tracks`), which of those belong to a tracked obstacle:
  each to the nearest whose circle, grown by ``track_margin``, holds it.

:class:`Beams` answers "which points did this scan see through" for the navigator's obstacle
memory and its free-space test alike.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import Any, TypeVar

import numba
import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap
from zenav.geometry import wrap_angle
from zenav.local.types import Pose2D, TrackedObstacle
from zenav.params import require_non_negative
from zenav.perception.scan import LaserScan

FloatArray = npt.NDArray[np.float64]
A = TypeVar("A", bound=npt.NDArray[Any])
BoolArray = npt.NDArray[np.bool_]
IntArray = npt.NDArray[np.int64]
_NO_POINTS = np.empty((0, 2))
_NO_POINTS.flags.writeable = False


@dataclass(frozen=True)
class FrameParams:
    """How scans become frames.

    - ``map_match`` (m) 0.05: range noise allowed to a return the map explains, beyond a cell
      diagonal (a return on a wall's face lands in a free cell beside the occupied one,
      diagonally at worst).
    - ``track_margin`` (m) 0.3: an unexplained return this far outside a tracked obstacle's
      circle still belongs to it (a person's arms and legs, the fitted circle and the filter's
      lag miss the obstacle's edge by up to about this much); its returns then never block the
      route, and the planners avoid the track, not them.
    """

    map_match: float = 0.05
    track_margin: float = 0.3

    def __post_init__(self) -> None:
        require_non_negative(self, "map_match", "track_margin")


@dataclass(frozen=True, eq=False)
class MapMatch:
    """The static map's answer to "is this return mine?": ``explained`` marks the cells whose
    centre lies within ``tolerance`` (m) of an occupied cell's centre; points off the map are
    never explained."""

    explained: BoolArray
    origin: tuple[float, float, float]  # x0, y0, resolution
    tolerance: float

    @classmethod
    def from_costmap(cls, costmap: Costmap, map_match: float = FrameParams.map_match) -> MapMatch:
        """The rule on ``costmap``'s obstacle cells: ``map_match`` plus a cell diagonal."""
        grid = costmap.grid
        tolerance = map_match + math.sqrt(2.0) * grid.resolution
        explained = np.ascontiguousarray(costmap.clearance <= tolerance)
        return cls(explained, (grid.origin[0], grid.origin[1], grid.resolution), tolerance)

    def explains(self, points: FloatArray) -> BoolArray:
        """Which of ``points`` (n, 2) the map explains."""
        xy = np.ascontiguousarray(points, dtype=np.float64)
        return _explained(xy, self.explained, self.origin)


@dataclass(frozen=True, eq=False)
class ScanFrame:
    """One scan, projected and split (see the module docstring); its arrays are read-only.

    ``stamp`` is the scan's (s) and ``origin`` where it was taken (the sensor, at the odometry
    pose); ``points`` (n, 2) are the returns and ``mapped`` (n,) says which the map explains;
    ``clear`` (m, 2) are the ends of the beams that met nothing. ``tracks`` are the tracked
    obstacles of this scan and ``track_of`` (n,) the index in ``tracks`` each return belongs to
    (-1: none; always -1 for a mapped return).
    """

    stamp: float
    origin: tuple[float, float]
    points: FloatArray
    clear: FloatArray
    mapped: BoolArray
    tracks: tuple[TrackedObstacle, ...] = ()
    track_of: IntArray | None = None
    _without: dict[frozenset[int | None], tuple[FloatArray, int]] = field(
        default_factory=dict, repr=False
    )

    @classmethod
    def build(cls, scan: LaserScan, pose: Pose2D, match: MapMatch | None = None) -> ScanFrame:
        """The frame of ``scan`` taken with the robot at ``pose`` (its beams start at the
        sensor); without ``match`` no return is the map's."""
        sensor = scan.sensor_pose(pose)
        return cls.of_points(scan.stamp, (sensor.x, sensor.y), scan.points(pose),
                             scan.clear_points(pose), match)  # fmt: skip

    @classmethod
    def of_points(
        cls,
        stamp: float,
        origin: tuple[float, float],
        points: npt.ArrayLike,
        clear: npt.ArrayLike | None = None,
        match: MapMatch | None = None,
    ) -> ScanFrame:
        """The frame of map-frame returns ``points`` (and beam ends ``clear``) seen from
        ``origin``."""
        xy = _read_only(np.array(points, dtype=np.float64).reshape(-1, 2))
        ends = _read_only(np.array(clear if clear is not None else _NO_POINTS, dtype=np.float64))
        mapped = match.explains(xy) if match is not None else np.zeros(len(xy), dtype=np.bool_)
        return cls(stamp, origin, xy, ends.reshape(-1, 2), _read_only(mapped))

    @classmethod
    def empty(cls) -> ScanFrame:
        """A frame with no returns: what a robot has seen before its first scan."""
        return cls.of_points(0.0, (0.0, 0.0), _NO_POINTS)

    @cached_property
    def unmapped(self) -> FloatArray:
        """The returns the map does not explain, in beam order."""
        return _read_only(self.points[~self.mapped])

    @cached_property
    def mapped_points(self) -> FloatArray:
        """The returns the map explains, in beam order."""
        return _read_only(self.points[self.mapped])

    @cached_property
    def returns(self) -> Beams:
        """The returns as beams (which of them a later scan sees through clears the memory)."""
        return Beams(self.origin, self.points)

    @cached_property
    def beams(self) -> Beams:
        """Every beam, those that met nothing included: the space this scan saw free."""
        return Beams(self.origin, self.points, self.clear) if len(self.clear) else self.returns

    @cached_property
    def occluders(self) -> BoolArray:
        """By the bearing order of :attr:`beams`, which beams ended on a return the static map
        explains: a wall's end, a doorway's side, a shelf, round which a walker may come
        (:mod:`zenav.perception.occlusion`)."""
        solid = np.concatenate((self.mapped, np.zeros(len(self.clear), dtype=np.bool_)))
        return _read_only(solid[self.beams.by_bearing[2]])

    def with_tracks(
        self, tracks: Sequence[TrackedObstacle], margin: float = FrameParams.track_margin
    ) -> ScanFrame:
        """This frame with ``tracks`` attached (see :attr:`track_of`)."""
        tracks = tuple(tracks)
        centres = np.array([t.position for t in tracks], dtype=np.float64).reshape(-1, 2)
        reach = np.array([t.radius for t in tracks], dtype=np.float64) + margin
        labels = _read_only(_owners(self.points, self.mapped, centres, reach))
        return replace(self, tracks=tracks, track_of=labels, _without={})

    def track_points(self, index: int) -> FloatArray:
        """The returns that belong to ``tracks[index]``."""
        if self.track_of is None:
            return _NO_POINTS
        return self.points[self.track_of == index]

    def off_tracks(self, ids: Collection[int | None]) -> FloatArray:
        """The unmapped returns that belong to none of the tracks with ``ids``, in beam order:
        what stands, when those tracks move."""
        points, n_mapped = self.obstacle_points(ids)
        return points[n_mapped:]

    def obstacle_points(
        self, ids: Collection[int | None], *, mapped_first: bool = True
    ) -> tuple[FloatArray, int]:
        """The returns that belong to none of the tracks with ``ids`` (which a planner avoids as
        tracked obstacles), and how many of them the map explains: those come first with
        ``mapped_first``, else all stay in beam order. Computed once per set of ids."""
        key = frozenset(ids)
        if not mapped_first:
            points = self.points[self._kept(key)]
            return _read_only(points), 0
        if key not in self._without:
            kept = self._kept(key)
            mapped, unmapped = self.points[kept & self.mapped], self.points[kept & ~self.mapped]
            self._without[key] = (_read_only(np.concatenate((mapped, unmapped))), len(mapped))
        return self._without[key]

    def _kept(self, ids: frozenset[int | None]) -> BoolArray:
        """The returns that belong to none of the tracks with ``ids``."""
        if self.track_of is None or not ids:
            return np.ones(len(self.points), dtype=np.bool_)
        chosen = np.array([t.track_id in ids for t in self.tracks] + [False], dtype=np.bool_)
        return ~chosen[self.track_of]  # -1 indexes the trailing False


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
        self.clear = _NO_POINTS if clear is None else clear

    @cached_property
    def by_bearing(self) -> tuple[FloatArray, FloatArray, IntArray]:
        """Bearings (rad, ascending) and ranges (m) of every beam, and where each comes from:
        its index in the returns followed by the clear beams.

        A scan's returns and its clear beams each come in beam order, a few sorted runs that a
        stable sort merges in linear time; without equal bearings any sort orders them alike,
        and with some, the default sort orders them as it always has.
        """
        ends = np.concatenate((self.scan, self.clear)) if len(self.clear) else self.scan
        dx, dy = ends[:, 0] - self.origin[0], ends[:, 1] - self.origin[1]
        bearings = np.arctan2(dy, dx)
        order = np.argsort(bearings, kind="stable")
        ordered = bearings[order]
        if np.any(ordered[1:] == ordered[:-1]):
            order = np.argsort(bearings)
            ordered = bearings[order]
        return ordered, np.hypot(dx, dy)[order], order

    def seen_through(
        self, points: FloatArray, bearing_tolerance: float, margin: float, lateral: float = math.inf
    ) -> BoolArray:
        """Which ``points`` a beam ends beyond, on the same bearing (within
        ``bearing_tolerance``, and passing within ``lateral`` of the point) and more than
        ``margin`` farther: the beam passed through them, so they were free when it was cast."""
        (ox, oy), (bearings, ranges, _) = self.origin, self.by_bearing
        xy = np.ascontiguousarray(points, dtype=np.float64)
        return _seen_through(bearings, ranges, ox, oy, xy, bearing_tolerance, margin, lateral)


def _read_only(array: A) -> A:
    array.flags.writeable = False
    return array


@numba.njit(cache=True)
def _explained(
    points: FloatArray, explained: BoolArray, origin: tuple[float, float, float]
) -> BoolArray:
    """Whether each point lies in an ``explained`` cell of the grid at ``origin``."""
    x0, y0, res = origin
    out = np.zeros(points.shape[0], dtype=np.bool_)
    for i in range(points.shape[0]):
        row = math.floor((points[i, 1] - y0) / res)
        col = math.floor((points[i, 0] - x0) / res)
        if 0 <= row < explained.shape[0] and 0 <= col < explained.shape[1]:
            out[i] = explained[row, col]
    return out


@numba.njit(cache=True)
def _owners(
    points: FloatArray, mapped: BoolArray, centres: FloatArray, reach: FloatArray
) -> IntArray:
    """For each unmapped point, the nearest centre within its ``reach``; else -1."""
    out = np.full(points.shape[0], -1, dtype=np.int64)
    for i in range(points.shape[0]):
        if mapped[i]:
            continue
        best = np.inf
        for k in range(centres.shape[0]):
            d = math.hypot(points[i, 0] - centres[k, 0], points[i, 1] - centres[k, 1])
            if d <= reach[k] and d < best:
                best, out[i] = d, k
    return out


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
) -> BoolArray:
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
