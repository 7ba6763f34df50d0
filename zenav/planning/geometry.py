"""Line of sight on the costmap: the visibility tests behind key-node pruning, path checks and the
navigator's sight of its sub-goals.

:func:`line_of_sight` and :func:`segment_free` are exact *conservative supercover* tests: every
cell the segment touches must be traversable, and where the segment passes exactly through a cell
corner all four cells sharing that corner count. That is the A* rule "no corner cutting" (a
diagonal step needs both side cells free) extended to straight lines of any slope, so a diagonal
A* step is always in line of sight. :func:`segment_clear` is the sampled test the navigator runs
every cycle, with a clearance that may ramp up from the segment's start and scan points to keep
off; :func:`polyline_gap` is the distance from points to a polyline.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import numpy.typing as npt

from zenav.costmap import INSCRIBED, Costmap
from zenav.grid import Cell

_ON_LINE_TOL = 1e-9
"""A point within this many cells of a grid line is treated as lying on it (touching both sides)."""


@numba.njit(cache=True)
def _supercover_free(
    traversable: npt.NDArray[np.bool_], r0: int, c0: int, r1: int, c1: int
) -> bool:
    """Walk the supercover of the segment between two cell centres with exact integer arithmetic.

    Along the segment the k-th row boundary is crossed at parameter (2k+1)/(2|dr|) and the k-th
    column boundary at (2k+1)/(2|dc|); comparing (2k+1)|dc| with (2j+1)|dr| orders the crossings
    exactly, and a tie is a corner, where both side cells are checked before stepping diagonally.
    """
    height, width = traversable.shape
    n_rows, n_cols = abs(r1 - r0), abs(c1 - c0)
    step_r = 1 if r1 > r0 else -1
    step_c = 1 if c1 > c0 else -1
    r, c = r0, c0
    if not (0 <= r < height and 0 <= c < width and traversable[r, c]):
        return False
    i = j = 0
    while i < n_rows or j < n_cols:
        cross_r = (2 * i + 1) * n_cols
        cross_c = (2 * j + 1) * n_rows
        if i < n_rows and j < n_cols and cross_r == cross_c:
            # Through a corner: the two side cells are touched too.
            if not (traversable[r + step_r, c] and traversable[r, c + step_c]):
                return False
            r += step_r
            c += step_c
            i += 1
            j += 1
        elif i < n_rows and (j >= n_cols or cross_r < cross_c):
            r += step_r
            i += 1
        else:
            c += step_c
            j += 1
        if not (0 <= r < height and 0 <= c < width and traversable[r, c]):
            return False
    return True


def line_of_sight(traversable: npt.NDArray[np.bool_], a: Cell, b: Cell) -> bool:
    """Whether the segment between the centres of cells ``a`` and ``b`` touches only free cells.

    ``traversable`` is a boolean ``(H, W)`` mask (e.g. ``Costmap.traversable``); cells outside it
    are blocked. Exact (integer arithmetic), symmetric in ``a`` and ``b``.
    """
    return bool(_supercover_free(traversable, int(a[0]), int(a[1]), int(b[0]), int(b[1])))


def closed_cells_free(costmap: Costmap, points: npt.ArrayLike) -> bool:
    """Whether every cell whose closed square contains one of ``points`` is inside and traversable.

    A point on a grid line belongs to the cells on both sides of it (four at a corner); this is what
    makes sampled checks agree with :func:`line_of_sight` at corners.
    """
    grid = costmap.grid
    xy = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    u = (xy[:, 0] - grid.origin[0]) / grid.resolution
    v = (xy[:, 1] - grid.origin[1]) / grid.resolution
    col_lo, col_hi = _cell_span(u)
    row_lo, row_hi = _cell_span(v)
    rows = np.concatenate([row_lo, row_lo, row_hi, row_hi])
    cols = np.concatenate([col_lo, col_hi, col_lo, col_hi])
    inside = (rows >= 0) & (rows < grid.height) & (cols >= 0) & (cols < grid.width)
    if not inside.all():
        return False
    # Costmap.traversable, read only at these cells instead of building the whole mask.
    return bool(np.all(costmap.cost[rows, cols] < INSCRIBED))


def _cell_span(u: npt.NDArray[np.float64]) -> tuple[npt.NDArray[np.int64], npt.NDArray[np.int64]]:
    """Lowest and highest cell index whose closed interval ``[k, k+1]`` contains each ``u``."""
    nearest = np.round(u)
    on_line = np.abs(u - nearest) < _ON_LINE_TOL
    base = np.floor(u)
    lo = np.where(on_line, nearest - 1.0, base).astype(np.int64)
    hi = np.where(on_line, nearest, base).astype(np.int64)
    return lo, hi


def grid_lines(costmap: Costmap, axis: int, lo: float, hi: float) -> npt.NDArray[np.float64]:
    """Map-frame coordinates of the cell boundaries along ``axis`` (0: x, 1: y) in ``[lo, hi]``."""
    grid = costmap.grid
    offset = grid.origin[axis]
    first = np.ceil((lo - offset) / grid.resolution)
    last = np.floor((hi - offset) / grid.resolution)
    return offset + grid.resolution * np.arange(first, last + 1.0)


def segment_free(costmap: Costmap, p: npt.ArrayLike, q: npt.ArrayLike) -> bool:
    """Whether the map-frame segment ``p``-``q`` touches only traversable cells (exact).

    The segment is split at every grid-line crossing; each piece lies inside one cell, so checking
    the crossing points and the piece midpoints with :func:`closed_cells_free` covers every cell the
    segment touches. For two cell centres this equals :func:`line_of_sight`.
    """
    p_xy = np.asarray(p, dtype=np.float64).reshape(2)
    q_xy = np.asarray(q, dtype=np.float64).reshape(2)
    delta = q_xy - p_xy
    params = [np.array([0.0, 1.0])]
    for axis in range(2):
        if delta[axis] == 0.0:
            continue
        lines = grid_lines(costmap, axis, *sorted((p_xy[axis], q_xy[axis])))
        params.append(np.clip((lines - p_xy[axis]) / delta[axis], 0.0, 1.0))
    t = np.unique(np.concatenate(params))
    t = np.concatenate([t, 0.5 * (t[:-1] + t[1:])])
    return closed_cells_free(costmap, p_xy + t[:, None] * delta)


@numba.njit(cache=True)
def polyline_gap(points: npt.NDArray[np.float64], path: npt.NDArray[np.float64]) -> float:
    """Smallest distance (m) from the points (n, 2) to the polyline ``path`` (a single vertex is
    a point); inf without points."""
    best = np.inf
    for i in range(points.shape[0]):
        px, py = points[i, 0], points[i, 1]
        if path.shape[0] == 1:
            best = min(best, math.hypot(px - path[0, 0], py - path[0, 1]))
            continue
        for j in range(path.shape[0] - 1):
            ax, ay = path[j, 0], path[j, 1]
            ux, uy = path[j + 1, 0] - ax, path[j + 1, 1] - ay
            length2 = max(ux * ux + uy * uy, 1e-18)
            t = min(max(((px - ax) * ux + (py - ay) * uy) / length2, 0.0), 1.0)
            best = min(best, math.hypot(px - ax - t * ux, py - ay - t * uy))
    return best


_NO_POINTS = np.empty((0, 2))


def segment_clear(
    costmap: Costmap,
    a: tuple[float, float],
    b: tuple[float, float],
    *,
    spacing: float,
    clearance: float = 0.0,
    start_clearance: float = 0.0,
    points: npt.NDArray[np.float64] = _NO_POINTS,
    gap: float = 0.0,
) -> bool:
    """Whether the segment ``a -> b`` keeps ``clearance`` (m) on the costmap and ``gap`` off
    ``points``, sampled every ``spacing`` cells at most, ``a`` and ``b`` included.

    Each sample, ``s`` metres from ``a``, must lie on the map in a cell whose
    :attr:`Costmap.clearance` exceeds ``min(clearance, start_clearance + s)``: with the inscribed
    radius as ``clearance`` that is traversability (the key-node test), relaxed near ``a`` down to
    ``start_clearance`` so that a robot inside the inflated band can still see out of it; the
    defaults ask only for no obstacle cell. Sampled, not exact as :func:`segment_free` is (every
    cell touched, corners closed): a robot touching a wall would fail the exact test at the
    segment's start, and the exact test has no ramp.
    """
    grid = costmap.grid
    origin = (grid.origin[0], grid.origin[1], grid.resolution)
    return bool(
        _segment_clear(
            costmap.clearance, origin, a, b, spacing, clearance, start_clearance, points, gap
        )
    )


@numba.njit(cache=True)
def _segment_clear(
    clearance: npt.NDArray[np.float64],
    origin: tuple[float, float, float],
    a: tuple[float, float],
    b: tuple[float, float],
    spacing: float,
    full: float,
    start: float,
    points: npt.NDArray[np.float64],
    gap: float,
) -> bool:
    """The kernel of :func:`segment_clear` on the grid at ``origin = (x0, y0, resolution)``."""
    x0, y0, res = origin
    dx, dy = b[0] - a[0], b[1] - a[1]
    length = math.sqrt(dx * dx + dy * dy)
    count = max(math.ceil(length / (spacing * res)), 1)
    for i in range(count + 1):
        t = i / count
        row = math.floor((a[1] + t * dy - y0) / res)
        col = math.floor((a[0] + t * dx - x0) / res)
        if not (0 <= row < clearance.shape[0] and 0 <= col < clearance.shape[1]):
            return False
        if clearance[row, col] <= min(full, start + t * length):
            return False
    if points.shape[0] == 0:
        return True
    return polyline_gap(points, np.array([[a[0], a[1]], [b[0], b[1]]])) >= gap
