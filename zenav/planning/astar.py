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
from dataclasses import dataclass
from enum import StrEnum
from typing import Literal

import numba
import numpy as np
import numpy.typing as npt

from zenav.choices import Heuristic as Heuristic
from zenav.costmap import INSCRIBED, LETHAL, MAX_NON_OBSTACLE, NO_INFORMATION, Costmap
from zenav.grid import Cell, OccupancyGrid
from zenav.planning.landmarks import Landmarks, goal_steps, landmark_bound
from zenav.planning.open_list import (
    CLOSED,
    FOUND,
    HEAP_FULL,
    NO_CANDIDATE,
    NO_PATH,
    OPEN,
    Heap,
    begin,
    next_node,
    open_node,
    room,
)

Algorithm = Literal["astar", "jps"]

_BORDER = LETHAL
"""Cost of the padding ring: lethal, so the kernels never need a bounds check."""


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
    requested one only when ``goal_adjusted``. ``plan_time_ms`` is the whole request, split into
    ``setup_ms`` (work for this query that does not search: building a jump table the map did
    not have yet, or for a one-off plan padding the grid and allocating the search arrays),
    ``search_ms`` (the kernel) and ``extract_ms`` (the cells and their cost); request checks make
    up the rest. It never includes compiling the kernels (:func:`load_kernels`).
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
    setup_ms: float = 0.0
    search_ms: float = 0.0
    extract_ms: float = 0.0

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


@numba.njit(cache=True, nogil=True)
def astar_kernel(
    cost: npt.NDArray[np.uint8],
    width: int,
    start: int,
    goal: int,
    kind: int,
    cost_weight: float,
    landmarks: Landmarks,
    g: npt.NDArray[np.float64],
    parent: npt.NDArray[np.int32],
    state: npt.NDArray[np.uint8],
    order: npt.NDArray[np.int32],
    heap: Heap,
) -> tuple[int, int]:
    """A* on the padded flat ``cost`` grid of row length ``width``: (outcome, expansions).

    The outcome is FOUND, NO_PATH or HEAP_FULL (:mod:`~zenav.planning.open_list`); the path is
    left in ``parent`` (:func:`~zenav.planning.open_list.trace_back`). Costs are in
    cells: a step is 1 or sqrt(2) times ``1 + cost_weight * cost / 252``. It releases the GIL:
    the landmarks' Dijkstra searches run on a worker thread beside the planner service's plans.
    """
    drow = np.array([1, -1, 0, 0, 1, 1, -1, -1])
    dcol = np.array([0, 0, 1, -1, 1, -1, 1, -1])
    sides = np.array([0, 0, 0, 0, 1 | 4, 1 | 8, 2 | 4, 2 | 8])  # a diagonal's two orthogonals
    diagonal = math.sqrt(2.0)
    scale = cost_weight / MAX_NON_OBSTACLE
    goal_row, goal_col = goal // width, goal % width
    bounded = landmarks.shape[0] > 0
    to_goal = goal_steps(landmarks, goal) if bounded else np.empty((0, 2))
    begin(start, g, parent, state, order)
    current, size, counter, expansions = start, 0, 1, 0
    while current >= 0:
        if current == goal:
            return FOUND, expansions
        if not room(heap, size):
            return HEAP_FULL, expansions
        state[current] = CLOSED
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
            if seen == CLOSED or (seen == OPEN and new_g >= g[nb]):
                continue
            h = heuristic_cells(kind, row + drow[k] - goal_row, col + dcol[k] - goal_col)
            if bounded:
                h = landmark_bound(landmarks, nb, to_goal, h)
            best, size, counter = open_node(
                nb, new_g, h, current, best, size, counter, g, parent, state, order, heap
            )
        current, size = next_node(best, size, heap, state)
    return NO_PATH, expansions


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


def check_arguments(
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


def check_endpoints(
    costmap: Costmap, start: Cell, goal: Cell, goal_tolerance: float | None
) -> tuple[PlanStatus | None, Cell, str]:
    """(failure status or None, the goal to plan to, message) for a request; the message names
    each cell on the map by its place (:func:`place`)."""
    grid = costmap.grid
    if not grid.contains(start):
        return PlanStatus.START_OUTSIDE_MAP, goal, "start is outside the map"
    if not grid.contains(goal):
        return PlanStatus.GOAL_OUTSIDE_MAP, goal, "goal is outside the map"
    if costmap.cost[start] >= INSCRIBED:
        return (
            PlanStatus.START_OCCUPIED,
            goal,
            f"start {place(grid, start)} is {_blocked_reason(costmap.cost[start])}",
        )
    if costmap.cost[goal] < INSCRIBED:
        return None, goal, ""
    blocked = f"goal {place(grid, goal)} is {_blocked_reason(costmap.cost[goal])}"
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
        f"{blocked}; using the nearest traversable cell, {place(grid, nearest)} ({shift:.3f} m "
        "away)",
    )


def place(grid: OccupancyGrid, cell: Cell) -> str:
    """``cell`` as a user reads it: its (row, col), then its centre in map-frame metres."""
    x, y = grid.cell_to_world(cell)
    return f"cell {cell} at ({x:.2f}, {y:.2f}) m"
