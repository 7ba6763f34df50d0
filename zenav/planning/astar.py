"""Grid A* on a costmap: 8-connected, exactly optimal, with typed failures (paper Section I).

Moves follow the paper and the Moving AI benchmark: 8-connected, a diagonal costs sqrt(2) x
resolution, and no corner cutting (a diagonal needs both orthogonal side cells traversable).
Costs are in metres. With ``cost_weight > 0`` (cost-aware mode) a step into cell ``n`` costs
``base * (1 + cost_weight * cost[n] / 252)`` with the Nav2 cost 0..252 of the costmap; the heuristic
stays the geometric one, which is still admissible because steps only get more expensive.
``cost_weight == 0`` is the paper's binary-grid A*.

The search runs in a numba kernel, in cell units, over a flat copy of the cost grid padded with
a one-cell lethal border (no bounds checks). The open list is an indexed binary heap with
decrease-key; ties are broken deterministically: lower f, then larger g, then the node first
inserted earlier. Closed nodes are never reopened, which is exact for every consistent heuristic
here (all but ``manhattan``). The reported cost and length are summed from the returned cells in
metres. Memory: 41 bytes per cell of search arrays plus the 1-byte padded copy.
``algorithm="jps"`` selects jump-point search (:mod:`zenav.planning.jps`) for binary grids: the
same optimal cost, far fewer expansions on open maps.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from enum import StrEnum
from typing import Literal

import numba
import numpy as np
import numpy.typing as npt

from zenav.choices import Heuristic as Heuristic
from zenav.costmap import INSCRIBED, LETHAL, MAX_NON_OBSTACLE, NO_INFORMATION, Costmap
from zenav.grid import Cell

Algorithm = Literal["astar", "jps"]

_UNSEEN, _OPEN, _CLOSED = 0, 1, 2
_BORDER = LETHAL
"""Cost of the padding ring: lethal, so the kernels never need a bounds check."""

Heap = tuple[
    npt.NDArray[np.float64],
    npt.NDArray[np.float64],
    npt.NDArray[np.int32],
    npt.NDArray[np.int32],
    npt.NDArray[np.int32],
]
"""The open list, an indexed binary heap: per slot f, g, insertion order and node (stored inline
so sifting touches contiguous memory), and per node its slot (for decrease-key)."""

_KEY_QUANTUM = 1e-9
_KEY_SCALE = 1.0 / _KEY_QUANTUM
# The small helpers of the hot loop are inlined at numba level (``inline="always"``): the arrays the
# kernel allocated then stay provably unaliased, which LLVM cannot know of arrays passed across a
# call (about 1.2x faster measured).


class PlanStatus(StrEnum):
    """Outcome of a plan request, named after Nav2's ComputePathToPose error codes."""

    OK = "ok"
    START_OUTSIDE_MAP = "start_outside_map"
    GOAL_OUTSIDE_MAP = "goal_outside_map"
    START_OCCUPIED = "start_occupied"
    GOAL_OCCUPIED = "goal_occupied"
    NO_VALID_PATH = "no_valid_path"


_HEURISTIC_CODE = {
    Heuristic.OCTILE: 0,
    Heuristic.EUCLIDEAN: 1,
    Heuristic.PAPER_EQ3: 2,
    Heuristic.MANHATTAN: 3,
    Heuristic.ZERO: 4,
}


@dataclass(frozen=True, eq=False)
class GridPlan:
    """A grid plan: ``cells`` (n, 2) int64 ``(row, col)`` from start to goal, empty on failure.

    ``cost`` is the search objective in metres (equal to ``length_m`` when ``cost_weight == 0``),
    ``length_m`` the geometric length of the cell path, ``expansions`` the nodes popped and
    expanded (jump points for JPS). ``goal`` is the goal cell actually used, which differs from the
    requested one only when ``goal_adjusted``.
    """

    status: PlanStatus
    cells: npt.NDArray[np.int64]
    cost: float
    length_m: float
    expansions: int
    plan_time_ms: float
    start: Cell
    goal: Cell
    goal_adjusted: bool = False
    message: str = ""

    @property
    def ok(self) -> bool:
        return self.status is PlanStatus.OK


# --------------------------------------------------------------------------------------------
# numba kernels: the heuristic, the indexed binary heap and the A* search.


@numba.njit(cache=True)
def heuristic_cells(kind: int, drow: int, dcol: int) -> float:
    """The heuristic ``kind`` (see ``_HEURISTIC_CODE``) for an offset in cells, in cells."""
    ax = float(abs(drow))
    ay = float(abs(dcol))
    lo = min(ax, ay)
    hi = max(ax, ay)
    if kind == 0:
        return (math.sqrt(2.0) - 1.0) * lo + hi
    if kind == 1:
        return math.sqrt(ax * ax + ay * ay)
    if kind == 2:
        return (math.sqrt(2.0) - 1.0) * hi + lo
    if kind == 3:
        return ax + ay
    return 0.0


@numba.njit(cache=True, inline="always")
def _before(f1: float, g1: float, o1: int, f2: float, g2: float, o2: int) -> bool:
    """Heap order: lower f, then larger g (deeper first), then earlier first insertion.

    Keys are quantised (:func:`_key`), so float noise cannot split ties between equal costs.
    """
    if f1 != f2:
        return f1 < f2
    if g1 != g2:
        return g1 > g2
    return o1 < o2


@numba.njit(cache=True, inline="always")
def _key(cells: float) -> float:
    """A cost in cells rounded to ``_KEY_QUANTUM`` cells, as an exact integer-valued float.

    Sums of 1 and sqrt(2) that are equal in exact arithmetic differ in their last bits after
    rounding; unquantised, those ulps would decide the tie-breaking (hundreds of extra expansions
    on an empty map). Quantised, a node may be expanded before one whose f is lower by less than
    the quantum, so the cost found is optimal to within that order (1e-9 cells), not to the ulp.
    """
    return np.rint(cells * _KEY_SCALE)


@numba.njit(cache=True, inline="always")
def _sift_up(heap: Heap, i: int, f: float, g: float, o: int, node: int) -> None:
    """Place the entry (f, g, insertion order o, node) at slot ``i`` or above."""
    hf, hg, ho, hn, pos = heap
    while i > 0:
        up = (i - 1) >> 1
        if not _before(f, g, o, hf[up], hg[up], ho[up]):
            break
        hf[i], hg[i], ho[i], hn[i] = hf[up], hg[up], ho[up], hn[up]
        pos[hn[i]] = i
        i = up
    hf[i], hg[i], ho[i], hn[i] = f, g, o, node
    pos[node] = i


@numba.njit(cache=True, inline="always")
def heap_pop(heap: Heap, size: int) -> int:
    """Remove and return the top node of a heap of ``size`` entries (the caller decrements size)."""
    hf, hg, ho, hn, pos = heap
    top = int(hn[0])
    size -= 1
    f, g, o, node = hf[size], hg[size], ho[size], hn[size]
    i = 0
    while True:
        child = 2 * i + 1
        if child >= size:
            break
        right = child + 1
        if right < size and _before(
            hf[right], hg[right], ho[right], hf[child], hg[child], ho[child]
        ):
            child = right
        if not _before(hf[child], hg[child], ho[child], f, g, o):
            break
        hf[i], hg[i], ho[i], hn[i] = hf[child], hg[child], ho[child], hn[child]
        pos[hn[i]] = i
        i = child
    if size > 0:
        hf[i], hg[i], ho[i], hn[i] = f, g, o, node
        pos[node] = i
    return top


@numba.njit(cache=True, inline="always")
def new_search(
    n: int, start: int
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int32], npt.NDArray[np.uint8], Heap]:
    """Search arrays for ``n`` cells, ``start`` open at g = 0: g, parent, state and the heap.

    41 bytes per cell, allocated inside the kernel (so LLVM knows they do not alias). Only
    ``state`` is initialised; every other entry is written before it is read.
    """
    heap = (
        np.empty(n, dtype=np.float64),
        np.empty(n, dtype=np.float64),
        np.empty(n, dtype=np.int32),
        np.empty(n, dtype=np.int32),
        np.empty(n, dtype=np.int32),
    )
    g, parent, state = (
        np.empty(n, dtype=np.float64),
        np.empty(n, dtype=np.int32),
        np.zeros(n, dtype=np.uint8),
    )
    g[start], parent[start], state[start] = 0.0, -1, _OPEN
    return g, parent, state, heap


Candidate = tuple[int, float, float, int]
"""The best node opened by the current expansion, held out of the heap: (node, f, g, order) keys.

When it pops before the heap top, it is expanded next without a push and a pop (about 15 % of
the kernel's time); the expansion order is exactly that of the plain heap."""
NO_CANDIDATE: Candidate = (-1, 0.0, 0.0, 0)


@numba.njit(cache=True, inline="always")
def relax(
    node: int,
    new_g: float,
    h: float,
    came_from: int,
    best: Candidate,
    size: int,
    counter: int,
    g: npt.NDArray[np.float64],
    parent: npt.NDArray[np.int32],
    state: npt.NDArray[np.uint8],
    heap: Heap,
) -> tuple[Candidate, int, int]:
    """Give ``node`` (unseen, or open with a higher g) the cost ``new_g``, in cells.

    An open node gets a decrease-key. A new one replaces the candidate if it pops before it (the
    old candidate is pushed), else it is pushed. Returns the new (candidate, size, counter).
    """
    f_key, g_key = _key(new_g + h), _key(new_g)
    g[node] = new_g
    parent[node] = came_from
    if state[node] == _OPEN:
        slot = heap[4][node]
        _sift_up(heap, slot, f_key, g_key, heap[2][slot], node)
        return best, size, counter
    state[node] = _OPEN
    entry = (node, f_key, g_key, counter)
    if best[0] < 0:
        return entry, size, counter + 1
    if _before(f_key, g_key, counter, best[1], best[2], best[3]):
        _sift_up(heap, size, best[1], best[2], best[3], best[0])
        return entry, size + 1, counter + 1
    _sift_up(heap, size, f_key, g_key, counter, node)
    return best, size + 1, counter + 1


@numba.njit(cache=True, inline="always")
def next_node(best: Candidate, size: int, heap: Heap) -> tuple[int, int]:
    """The next node to expand (-1 once the open list is empty) and the new heap size."""
    if best[0] >= 0:
        if size == 0 or _before(best[1], best[2], best[3], heap[0][0], heap[1][0], heap[2][0]):
            return best[0], size
        _sift_up(heap, size, best[1], best[2], best[3], best[0])
        size += 1
    if size == 0:
        return -1, 0
    return heap_pop(heap, size), size - 1


@numba.njit(cache=True)
def trace_back(parent: npt.NDArray[np.int32], goal: int) -> npt.NDArray[np.int64]:
    """Flat indices from the start (parent -1) to ``goal``."""
    n = 1
    node = goal
    while parent[node] >= 0:
        node = parent[node]
        n += 1
    path = np.empty(n, dtype=np.int64)
    node = goal
    for i in range(n - 1, -1, -1):
        path[i] = node
        node = parent[node]
    return path


@numba.njit(cache=True)
def _astar_kernel(
    cost: npt.NDArray[np.uint8],
    width: int,
    start: int,
    goal: int,
    kind: int,
    cost_weight: float,
) -> tuple[npt.NDArray[np.int64], int]:
    """A* on the padded flat ``cost`` grid of row length ``width``; (path, expansions).

    Costs are in cells: a step is 1 or sqrt(2) times ``1 + cost_weight * cost / 252``.
    """
    drow = np.array([1, -1, 0, 0, 1, 1, -1, -1])
    dcol = np.array([0, 0, 1, -1, 1, -1, 1, -1])
    sides = np.array([0, 0, 0, 0, 1 | 4, 1 | 8, 2 | 4, 2 | 8])  # a diagonal's two orthogonals
    diagonal = math.sqrt(2.0)
    scale = cost_weight / MAX_NON_OBSTACLE
    goal_row, goal_col = goal // width, goal % width
    g, parent, state, heap = new_search(cost.size, start)
    current, size, counter, expansions = start, 0, 1, 0
    while current >= 0:
        if current == goal:
            return trace_back(parent, goal), expansions
        state[current] = _CLOSED
        expansions += 1
        row, col = current // width, current % width
        best, passable = NO_CANDIDATE, 0
        for k in range(8):
            nb = current + drow[k] * width + dcol[k]
            c = cost[nb]
            if c >= INSCRIBED:
                continue
            base = 1.0
            if k < 4:
                passable |= 1 << k
            elif passable & sides[k] != sides[k]:
                continue  # no corner cutting
            else:
                base = diagonal
            seen = state[nb]
            new_g = g[current] + base * (1.0 + scale * c)
            if seen == _CLOSED or (seen == _OPEN and new_g >= g[nb]):
                continue
            h = heuristic_cells(kind, row + drow[k] - goal_row, col + dcol[k] - goal_col)
            best, size, counter = relax(
                nb, new_g, h, current, best, size, counter, g, parent, state, heap
            )
        current, size = next_node(best, size, heap)
    return np.empty(0, dtype=np.int64), expansions


# --------------------------------------------------------------------------------------------
# Python side: request checks, goal tolerance, padding and result assembly.


def padded_cost(cost: npt.NDArray[np.uint8]) -> npt.NDArray[np.uint8]:
    """The cost grid with a one-cell lethal ring, flattened (row length ``width + 2``)."""
    height, width = cost.shape
    out = np.full((height + 2, width + 2), _BORDER, dtype=np.uint8)
    out[1:-1, 1:-1] = cost
    return out.ravel()


def _blocked_reason(value: int | np.integer) -> str:
    if value == LETHAL:
        return "lethal"
    if value == NO_INFORMATION:
        return "unknown (allow_unknown is false)"
    return "inscribed (within robot_radius of an obstacle)"


def nearest_traversable(costmap: Costmap, cell: Cell, tolerance: float) -> Cell | None:
    """The traversable cell nearest to ``cell`` (centre distance <= ``tolerance`` m), or None.

    Ties go to the lower row, then the lower column, so the choice is deterministic.
    """
    reach = math.floor(tolerance / costmap.grid.resolution)
    row, col = cell
    r0, r1 = max(row - reach, 0), min(row + reach, costmap.grid.height - 1)
    c0, c1 = max(col - reach, 0), min(col + reach, costmap.grid.width - 1)
    rows, cols = np.mgrid[r0 : r1 + 1, c0 : c1 + 1]
    dist = costmap.grid.resolution * np.hypot(rows - row, cols - col)
    ok = (costmap.cost[r0 : r1 + 1, c0 : c1 + 1] < INSCRIBED) & (dist <= tolerance)
    if not ok.any():
        return None
    rows, cols, dist = rows[ok], cols[ok], dist[ok]
    best = np.lexsort((cols, rows, dist))[0]
    return int(rows[best]), int(cols[best])


def path_cost(
    costmap: Costmap, cells: npt.NDArray[np.int64], cost_weight: float
) -> tuple[float, float]:
    """(objective, geometric length) of a cell path, summed step by step like the search's g."""
    if len(cells) < 2:
        return 0.0, 0.0
    res = costmap.grid.resolution
    steps = np.abs(np.diff(cells, axis=0)).sum(axis=1)
    base = np.where(steps == 2, math.sqrt(2.0) * res, res)
    dest = costmap.cost[cells[1:, 0], cells[1:, 1]].astype(np.float64)
    step_cost = base * (1.0 + (cost_weight / MAX_NON_OBSTACLE) * dest)
    return float(np.cumsum(step_cost)[-1]), float(np.cumsum(base)[-1])


def _failure(
    status: PlanStatus,
    start: Cell,
    goal: Cell,
    t0: float,
    message: str,
    adjusted: bool = False,
    expansions: int = 0,
) -> GridPlan:
    return GridPlan(
        status=status,
        cells=np.empty((0, 2), dtype=np.int64),
        cost=math.inf,
        length_m=math.inf,
        expansions=expansions,
        plan_time_ms=(time.perf_counter() - t0) * 1e3,
        start=start,
        goal=goal,
        goal_adjusted=adjusted,
        message=message,
    )


def _check_arguments(
    heuristic: Heuristic | str, cost_weight: float, goal_tolerance: float | None, algorithm: str
) -> int:
    """The heuristic's kernel code; programming errors (not bad requests) raise ValueError."""
    if not (math.isfinite(cost_weight) and cost_weight >= 0.0):
        raise ValueError(f"cost_weight must be finite and >= 0, got {cost_weight}")
    if goal_tolerance is not None and not goal_tolerance >= 0.0:
        raise ValueError(f"goal_tolerance must be >= 0 m or None, got {goal_tolerance}")
    if algorithm not in ("astar", "jps"):
        raise ValueError(f"algorithm must be 'astar' or 'jps', got {algorithm!r}")
    if algorithm == "jps" and cost_weight != 0.0:
        raise ValueError("jump-point search needs a binary grid: use cost_weight=0 or 'astar'")
    return _HEURISTIC_CODE[Heuristic(heuristic)]


def _check_endpoints(
    costmap: Costmap, start: Cell, goal: Cell, goal_tolerance: float | None
) -> tuple[PlanStatus | None, Cell, str]:
    """(failure status or None, the goal to plan to, message) for a request."""
    grid = costmap.grid
    if not grid.contains(start):
        return PlanStatus.START_OUTSIDE_MAP, goal, f"start {start} is outside the map"
    if not grid.contains(goal):
        return PlanStatus.GOAL_OUTSIDE_MAP, goal, f"goal {goal} is outside the map"
    if costmap.cost[start] >= INSCRIBED:
        return (
            PlanStatus.START_OCCUPIED,
            goal,
            f"start {start} is {_blocked_reason(costmap.cost[start])}",
        )
    if costmap.cost[goal] < INSCRIBED:
        return None, goal, ""
    blocked = f"goal {goal} is {_blocked_reason(costmap.cost[goal])}"
    if goal_tolerance is None:
        return PlanStatus.GOAL_OCCUPIED, goal, blocked
    nearest = nearest_traversable(costmap, goal, goal_tolerance)
    if nearest is None:
        return (
            PlanStatus.GOAL_OCCUPIED,
            goal,
            f"{blocked} and no traversable cell within {goal_tolerance} m",
        )
    shift = grid.resolution * math.hypot(nearest[0] - goal[0], nearest[1] - goal[1])
    return (
        None,
        nearest,
        f"{blocked}; using nearest traversable cell {nearest} ({shift:.3f} m away)",
    )


def _search(
    costmap: Costmap, start: Cell, goal: Cell, kind: int, cost_weight: float, algorithm: str
) -> tuple[npt.NDArray[np.int64], int]:
    """Run a kernel on the padded grid: ((n, 2) cells, empty if no path; expansions)."""
    width = costmap.grid.width + 2
    flat_cost = padded_cost(costmap.cost)
    flat_start = (start[0] + 1) * width + start[1] + 1
    flat_goal = (goal[0] + 1) * width + goal[1] + 1
    if algorithm == "jps":
        from zenav.planning.jps import jps_kernel  # compiled code loaded only when asked for

        flat_path, expansions = jps_kernel(flat_cost, width, flat_start, flat_goal, kind)
    else:
        flat_path, expansions = _astar_kernel(
            flat_cost, width, flat_start, flat_goal, kind, cost_weight
        )
    cells = np.stack((flat_path // width - 1, flat_path % width - 1), axis=1)
    return cells, int(expansions)


def plan_cells(
    costmap: Costmap,
    start: Cell,
    goal: Cell,
    *,
    heuristic: Heuristic | str = Heuristic.OCTILE,
    cost_weight: float = 0.0,
    goal_tolerance: float | None = None,
    algorithm: Algorithm = "astar",
) -> GridPlan:
    """Plan an optimal 8-connected path from ``start`` to ``goal`` cells on ``costmap``.

    Bad requests (start or goal outside the map or not traversable, no path) come back as a
    :class:`GridPlan` with a failure status and a message, never as an exception. With
    ``goal_tolerance`` (m) and a blocked goal, the nearest traversable cell within that distance
    becomes the goal (``goal_adjusted``), like Nav2's planner tolerance; it is not checked for
    reachability. ``algorithm="jps"`` (opt-in, ``cost_weight == 0`` only) runs jump-point search:
    identical cost, possibly another optimal path among ties, and ``expansions`` counts expanded
    jump points. Invalid arguments (negative ``cost_weight``, unknown heuristic or algorithm, JPS
    with ``cost_weight > 0``) raise ValueError.
    """
    t0 = time.perf_counter()
    kind = _check_arguments(heuristic, cost_weight, goal_tolerance, algorithm)
    cost_weight = float(cost_weight)
    start, requested = (int(start[0]), int(start[1])), (int(goal[0]), int(goal[1]))
    failure, goal, message = _check_endpoints(costmap, start, requested, goal_tolerance)
    adjusted = goal != requested
    if failure is not None:
        return _failure(failure, start, goal, t0, message)
    cells, expansions = _search(costmap, start, goal, kind, cost_weight, algorithm)
    if len(cells) == 0:
        message = f"{message}; " if message else ""
        message += f"no path from {start} to {goal}"
        return _failure(PlanStatus.NO_VALID_PATH, start, goal, t0, message, adjusted, expansions)
    cost, length = path_cost(costmap, cells, cost_weight)
    return GridPlan(
        status=PlanStatus.OK,
        cells=cells,
        cost=cost,
        length_m=length,
        expansions=expansions,
        plan_time_ms=(time.perf_counter() - t0) * 1e3,
        start=start,
        goal=goal,
        goal_adjusted=adjusted,
        message=message,
    )
