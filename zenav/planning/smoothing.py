"""Angle-bisector tangent-point smoothing (paper Section I.C.2, Eq. 4-8), made collision-safe.

At each turning key node B between A and C the corner is replaced by a fillet: with unit vectors
``u1 = (A - B)/|A - B|``, ``u2 = (C - B)/|C - B|``, interior angle ``phi`` between them and tangent
length ``t``, the circle of radius ``r = t * tan(phi / 2)`` centred on the bisector at
``O = B + t / cos(phi / 2) * (u1 + u2)/|u1 + u2|`` touches BA and BC at distance ``t`` from B.
This is Eq. 6-8 in vector form (the printed slope formulas fail on vertical segments). The paper
takes ``t = |BA|``: the circle is tangent to AB at A and to BC at T with ``|BT| = |BA|``.

zenav keeps that choice where it is safe and shrinks it where it is not:

- Budget: a segment between two interior key nodes gives half its length to each fillet; the first
  and last segments give their full length to their only fillet. So ``t = min(|BA|, budgets)`` and
  fillets never overlap; unclamped (first turn, long enough BC) this is the paper's circle.
- Collision: every arc is checked exactly against ``costmap.traversable`` (split at every grid-line
  crossing, see :func:`zenav.planning.geometry.closed_cells_free`); a colliding fillet is retried
  with ``t`` halved until ``t`` is at most half a cell, and if all collide the corner is kept sharp
  (``t = 0``). A fillet with ``t`` of half a cell lies inside the corner's own cell, so at a key
  node on a cell centre (as :func:`zenav.planning.keynodes.key_nodes` gives) it is always free.
- Minimum turning radius: ``r >= min_turn_radius`` needs ``t >= min_turn_radius / tan(phi / 2)``;
  the shortest admissible ``t`` is tried last, and a turn without room for it stays sharp.

Sharp corners left on the path are the *turning points* of Table I. Near-collinear nodes need no
arc and 180-degree reversals cannot be filleted; both keep their corner (only the reversal counts
as a turning point). The straight parts are pieces of the key-node polyline, so the smoothed path
is collision-free whenever the polyline is (consecutive key nodes in line of sight).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap
from zenav.planning.geometry import closed_cells_free, grid_lines

Point = tuple[float, float]

COLLINEAR_TOL = 1e-7
"""Heading change (rad) below which a key node counts as straight on: no arc, no turning point."""
REVERSAL_TOL = 1e-7
"""A heading change within this of pi (rad) is a reversal: no fillet exists, the corner stays."""
MERGE_TOL = 1e-9
"""Straight pieces shorter than this (m) are dropped and their ends merged."""
SHRINK_FACTOR = 0.5
MAX_TRIES = 24
"""A colliding fillet is retried at ``t * SHRINK_FACTOR**k``, at most this many lengths in all."""


def _turn_angle(d_in: npt.NDArray[np.float64], d_out: npt.NDArray[np.float64]) -> float:
    """Heading change (rad, in [0, pi]) from direction ``d_in`` to ``d_out``: ``pi - phi``."""
    cross = d_in[0] * d_out[1] - d_in[1] * d_out[0]
    return math.atan2(abs(cross), float(d_in @ d_out))


@dataclass(frozen=True)
class LineSegment:
    """A straight piece of the path from ``start`` to ``end`` (map frame, m)."""

    start: Point
    end: Point

    @property
    def length(self) -> float:
        return math.dist(self.start, self.end)

    @property
    def curvature(self) -> float:
        return 0.0

    def start_tangent(self) -> npt.NDArray[np.float64]:
        """Unit direction of travel (zero for a zero-length segment)."""
        delta = np.subtract(self.end, self.start)
        norm = float(np.hypot(*delta))
        return delta / norm if norm > 0.0 else np.zeros(2)

    def end_tangent(self) -> npt.NDArray[np.float64]:
        return self.start_tangent()

    def sample(self, spacing: float) -> npt.NDArray[np.float64]:
        """Points at most ``spacing`` apart, exact ``start`` first and exact ``end`` last."""
        n = max(1, math.ceil(self.length / spacing))
        start = np.asarray(self.start)
        points = start + np.linspace(0.0, 1.0, n + 1)[:, None] * (np.asarray(self.end) - start)
        points[-1] = self.end
        return points

    def to_dict(self) -> dict[str, Any]:
        return {
            "type": "line",
            "start": list(self.start),
            "end": list(self.end),
            "length": self.length,
        }


@dataclass(frozen=True)
class ArcSegment:
    """A circular arc about ``center`` from ``start`` (at ``start_angle``) to ``end``.

    ``sweep`` is signed (rad, counter-clockwise positive); ``radius`` is in metres.
    """

    center: Point
    radius: float
    start: Point
    end: Point
    start_angle: float
    sweep: float

    @property
    def length(self) -> float:
        return self.radius * abs(self.sweep)

    @property
    def curvature(self) -> float:
        return 1.0 / self.radius

    def _tangent(self, angle: float) -> npt.NDArray[np.float64]:
        return math.copysign(1.0, self.sweep) * np.array([-math.sin(angle), math.cos(angle)])

    def start_tangent(self) -> npt.NDArray[np.float64]:
        return self._tangent(self.start_angle)

    def end_tangent(self) -> npt.NDArray[np.float64]:
        return self._tangent(self.start_angle + self.sweep)

    def points_at(self, offsets: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """Points at signed angle ``offsets`` from the start.

        Written as start plus chord (``2 r sin(s/2)`` along angle ``a0 + s/2 + pi/2``) so that the
        huge radii of nearly straight fillets lose no precision.
        """
        s = np.asarray(offsets, dtype=np.float64)
        half = self.start_angle + 0.5 * s
        chord = 2.0 * self.radius * np.sin(0.5 * s)
        return np.asarray(self.start) + chord[:, None] * np.column_stack(
            [-np.sin(half), np.cos(half)]
        )

    def sample(self, spacing: float) -> npt.NDArray[np.float64]:
        """Points at most ``spacing`` apart, exact ``start`` first and exact ``end`` last."""
        n = max(1, math.ceil(self.length / spacing))
        points = self.points_at(np.linspace(0.0, self.sweep, n + 1))
        points[0], points[-1] = self.start, self.end
        return points

    def to_dict(self) -> dict[str, Any]:
        return {
            "type": "arc",
            "center": list(self.center),
            "radius": self.radius,
            "start": list(self.start),
            "end": list(self.end),
            "start_angle": self.start_angle,
            "sweep": self.sweep,
            "length": self.length,
        }


Segment = LineSegment | ArcSegment


@dataclass(frozen=True)
class SmoothPath:
    """A path of line and arc segments, each starting exactly where the previous one ends."""

    segments: tuple[Segment, ...]

    @property
    def length_m(self) -> float:
        return float(sum(segment.length for segment in self.segments))

    def join_turns(self) -> npt.NDArray[np.float64]:
        """Heading change (rad) at each join between consecutive segments: 0 where tangent."""
        return np.array(
            [
                _turn_angle(before.end_tangent(), after.start_tangent())
                for before, after in itertools.pairwise(self.segments)
            ]
        )

    @property
    def turning_points(self) -> int:
        """Sharp corners left on the path (key nodes that turn but could not be filleted)."""
        return int(np.count_nonzero(self.join_turns() > COLLINEAR_TOL))

    @property
    def max_curvature(self) -> float:
        """Largest curvature (1/m): 1 / least arc radius; 0 if straight, inf at a sharp corner."""
        if self.turning_points:
            return math.inf
        return max((segment.curvature for segment in self.segments), default=0.0)

    def sample(self, spacing: float) -> npt.NDArray[np.float64]:
        """The path as an ``(n, 2)`` polyline with points at most ``spacing`` apart, exact ends."""
        if not spacing > 0.0:
            raise ValueError(f"spacing must be > 0, got {spacing}")
        parts = [segment.sample(spacing) for segment in self.segments]
        return np.concatenate([parts[0]] + [part[1:] for part in parts[1:]])

    def min_clearance(self, costmap: Costmap, spacing: float | None = None) -> float:
        """Smallest ``costmap.clearance_at`` along the path (sampled at resolution / 4 if unset)."""
        points = self.sample(spacing or costmap.grid.resolution / 4.0)
        return float(np.min(costmap.clearance_at(points)))


def fillet(a: npt.ArrayLike, b: npt.ArrayLike, c: npt.ArrayLike, t: float) -> ArcSegment:
    """The tangent arc at corner ``b`` of ``a -> b -> c`` with tangent length ``t`` (Eq. 6-8).

    The arc runs from ``b + t u1`` to ``b + t u2`` (exactly ``a`` or ``c`` when ``t`` is the whole
    segment). The corner must turn: neither straight on nor a reversal.
    """
    a_xy, b_xy, c_xy = (np.asarray(p, dtype=np.float64) for p in (a, b, c))
    len_in, len_out = math.dist(a_xy, b_xy), math.dist(b_xy, c_xy)
    u1, u2 = (a_xy - b_xy) / len_in, (c_xy - b_xy) / len_out
    deflection = _turn_angle(-u1, u2)
    radius = t / math.tan(0.5 * deflection)  # = t * tan(phi / 2)
    side = math.copysign(1.0, -u1[0] * u2[1] + u1[1] * u2[0])  # +1: left turn, counter-clockwise
    normal = side * np.array([u1[1], -u1[0]])  # unit normal to AB pointing at the centre
    start = a_xy if t >= len_in else b_xy + t * u1
    end = c_xy if t >= len_out else b_xy + t * u2
    center = start + radius * normal
    return ArcSegment(
        center=(float(center[0]), float(center[1])),
        radius=radius,
        start=(float(start[0]), float(start[1])),
        end=(float(end[0]), float(end[1])),
        start_angle=math.atan2(-normal[1], -normal[0]),
        sweep=side * deflection,
    )


def arc_free(costmap: Costmap, arc: ArcSegment) -> bool:
    """Whether ``arc`` touches only traversable cells.

    Exact: the arc is split at every crossing with a grid line, and the crossing points, the piece
    midpoints and samples every resolution / 4 are checked with ``closed_cells_free``.
    """
    grid = costmap.grid
    samples = arc.sample(grid.resolution / 4.0)
    lo, hi = samples.min(axis=0) - grid.resolution, samples.max(axis=0) + grid.resolution
    angles = []
    for axis in range(2):
        lines = grid_lines(costmap, axis, lo[axis], hi[axis])
        ratio = (lines - arc.center[axis]) / arc.radius
        ratio = ratio[np.abs(ratio) <= 1.0]
        if axis == 0:  # x = cx + r cos(angle)
            base = np.arccos(ratio)
            angles += [base, -base]
        else:  # y = cy + r sin(angle)
            base = np.arcsin(ratio)
            angles += [base, math.pi - base]
    direction = math.copysign(1.0, arc.sweep)
    offsets = np.mod(direction * (np.concatenate(angles) - arc.start_angle), 2.0 * math.pi)
    offsets = np.unique(np.concatenate([[0.0, abs(arc.sweep)], offsets[offsets <= abs(arc.sweep)]]))
    offsets = direction * np.concatenate([offsets, 0.5 * (offsets[:-1] + offsets[1:])])
    return closed_cells_free(costmap, np.concatenate([samples, arc.points_at(offsets)]))


def _tangent_lengths(t_max: float, t_min: float, t_floor: float) -> list[float]:
    """Tangent lengths to try, longest first.

    ``t_max`` is halved until a length at most ``t_floor`` has been tried; lengths below ``t_min``
    (the minimum turning radius) are skipped, and ``t_min`` itself is tried last instead.
    """
    lengths: list[float] = []
    t = t_max
    while t >= t_min and len(lengths) < MAX_TRIES:
        lengths.append(t)
        if t <= t_floor:
            break
        t *= SHRINK_FACTOR
    if 0.0 < t_min <= t_max and (not lengths or lengths[-1] > t_min):
        lengths.append(t_min)
    return lengths


def _corner_arc(
    points: npt.NDArray[np.float64],
    i: int,
    t_max: float,
    costmap: Costmap,
    min_turn_radius: float,
) -> ArcSegment | None:
    """The longest safe fillet at key node ``i`` within ``t_max``; ``None`` keeps the corner."""
    a, b, c = points[i - 1], points[i], points[i + 1]
    deflection = _turn_angle(b - a, c - b)
    if deflection <= COLLINEAR_TOL or deflection >= math.pi - REVERSAL_TOL:
        return None
    t_min = min_turn_radius * math.tan(0.5 * deflection)
    for t in _tangent_lengths(t_max, t_min, 0.5 * costmap.grid.resolution):
        arc = fillet(a, b, c, t)
        if arc_free(costmap, arc):
            return arc
    return None


def _distinct(points_xy: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """Key points as ``(k, 2)`` floats with repeated points removed; the exact goal stays last."""
    points = np.array(points_xy, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 2 or len(points) == 0:
        raise ValueError(f"key points must have shape (k, 2) with k >= 1, got {points.shape}")
    step = np.hypot(*np.diff(points, axis=0).T)
    kept = points[np.concatenate([[True], step > MERGE_TOL])]
    if len(kept) == 1:
        return points[[0, -1]]
    kept[-1] = points[-1]
    return kept


def _assemble(points: npt.NDArray[np.float64], arcs: list[ArcSegment | None]) -> SmoothPath:
    """Chain lines and the arcs at interior key nodes (``None``: sharp corner) into one path."""
    segments: list[Segment] = []

    def line_to(cursor: Point, target: Point) -> Point:
        if math.dist(cursor, target) <= MERGE_TOL:
            return cursor
        segments.append(LineSegment(cursor, target))
        return target

    cursor: Point = (float(points[0, 0]), float(points[0, 1]))
    for i, arc in enumerate(arcs, start=1):
        if arc is None:
            cursor = line_to(cursor, (float(points[i, 0]), float(points[i, 1])))
        else:
            cursor = line_to(cursor, arc.start)
            segments.append(replace(arc, start=cursor))
            cursor = arc.end
    goal = (float(points[-1, 0]), float(points[-1, 1]))
    if line_to(cursor, goal) != goal and segments:
        # The last piece was too short to keep: end the previous segment exactly at the goal.
        segments[-1] = replace(segments[-1], end=goal)
    if not segments:  # start and goal coincide
        segments.append(LineSegment(cursor, goal))
    return SmoothPath(tuple(segments))


def polyline_path(key_points_xy: npt.ArrayLike) -> SmoothPath:
    """The key-node polyline itself as a :class:`SmoothPath` (every turn a sharp corner)."""
    points = _distinct(key_points_xy)
    return _assemble(points, [None] * (len(points) - 2))


def smooth_path(
    key_points_xy: npt.ArrayLike, costmap: Costmap, *, min_turn_radius: float = 0.0
) -> SmoothPath:
    """Fillet every turn of the key-node polyline that can be filleted safely (Eq. 4-8).

    ``key_points_xy`` is ``(k, 2)`` map-frame points whose consecutive pairs are in line of sight;
    the result starts and ends exactly at its first and last point and is never longer than it.
    """
    if min_turn_radius < 0.0:
        raise ValueError(f"min_turn_radius must be >= 0, got {min_turn_radius}")
    points = _distinct(key_points_xy)
    if len(points) < 3:
        return _assemble(points, [])
    lengths = np.hypot(*np.diff(points, axis=0).T)
    n_segments = len(lengths)
    # Half of each segment per fillet; the first and last segments serve only one fillet.
    budget = 0.5 * lengths
    budget[[0, -1]] = lengths[[0, -1]]
    arcs = [
        _corner_arc(points, i, float(min(budget[i - 1], budget[i])), costmap, min_turn_radius)
        for i in range(1, n_segments)
    ]
    return _assemble(points, arcs)
