"""Jump-point search (Harabor & Grastien 2011) for binary grids, no-corner-cutting variant.

JPS is A* over "jump points": from each expanded node it scans straight lines and diagonals and
only stops at the goal or at a cell with a forced neighbour, so symmetric paths are never put on
the open list. The cost is the same optimum as plain A* (``cost_weight == 0`` only: every step of
a scan must cost the same); ``expansions`` counts expanded jump points.

Rules without corner cutting (a diagonal needs both side cells free): a diagonal move has no forced
neighbours, and it spawns the two straight scans along its components. A straight move east at
``x`` has a forced neighbour above when the cell above ``x`` is free but the cell above its
predecessor is blocked (the diagonal into it was not allowed); then ``x`` continues up and
up-east as well. Vertical and westward moves are the same rule rotated.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import numpy.typing as npt

from zenav.costmap import INSCRIBED
from zenav.planning.astar import heuristic_cells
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
    trace_back,
)


@numba.njit(cache=True)
def _forced(cost: npt.NDArray[np.uint8], node: int, step: int, side: int) -> bool:
    """Whether ``node``, entered by a straight ``step``, has a free neighbour on ``side``
    that its predecessor could not reach diagonally."""
    return cost[node + side] < INSCRIBED and cost[node - step + side] >= INSCRIBED


@numba.njit(cache=True)
def _jump_straight(
    cost: npt.NDArray[np.uint8], node: int, step: int, side: int, goal: int
) -> tuple[int, int]:
    """Scan from ``node`` by ``step`` (``side`` is the perpendicular offset): (jump point, steps).

    The jump point is -1 when the scan runs into an obstacle first. The side cells of the cell
    behind are carried along, so a step loads three cells.
    """
    steps = 0
    left_behind = cost[node + side] < INSCRIBED
    right_behind = cost[node - side] < INSCRIBED
    while True:
        node += step
        steps += 1
        if cost[node] >= INSCRIBED:
            return -1, 0
        left = cost[node + side] < INSCRIBED
        right = cost[node - side] < INSCRIBED
        if node == goal or (left and not left_behind) or (right and not right_behind):
            return node, steps
        left_behind, right_behind = left, right


@numba.njit(cache=True)
def _jump_diagonal(
    cost: npt.NDArray[np.uint8], node: int, vstep: int, hstep: int, width: int, goal: int
) -> tuple[int, int]:
    """Scan diagonally by ``vstep + hstep``; a cell is a jump point if a straight scan from it
    along either component finds one."""
    steps = 0
    while True:
        if (
            cost[node + vstep] >= INSCRIBED
            or cost[node + hstep] >= INSCRIBED
            or cost[node + vstep + hstep] >= INSCRIBED
        ):
            return -1, 0
        node += vstep + hstep
        steps += 1
        if (
            node == goal
            or _jump_straight(cost, node, hstep, width, goal)[0] >= 0
            or _jump_straight(cost, node, vstep, 1, goal)[0] >= 0
        ):
            return node, steps


@numba.njit(cache=True)
def _directions(
    cost: npt.NDArray[np.uint8], width: int, node: int, came_from: int, out: npt.NDArray[np.int64]
) -> int:
    """Fill ``out`` with the (drow, dcol) scan directions of ``node`` (pruning rules); count."""
    if came_from < 0:
        n = 0
        for r in (-1, 0, 1):
            for c in (-1, 0, 1):
                if r != 0 or c != 0:
                    out[n, 0], out[n, 1] = r, c
                    n += 1
        return n
    drow = np.sign(node // width - came_from // width)
    dcol = np.sign(node % width - came_from % width)
    out[0, 0], out[0, 1] = drow, dcol
    if drow != 0 and dcol != 0:
        out[1, 0], out[1, 1] = drow, 0
        out[2, 0], out[2, 1] = 0, dcol
        return 3
    n = 1
    step = drow * width + dcol
    side_row = 1 if drow == 0 else 0  # the perpendicular, as (row, col) offsets
    for sign in (1, -1):
        srow, scol = sign * side_row, sign * (1 - side_row)
        if _forced(cost, node, step, srow * width + scol):
            out[n, 0], out[n, 1] = srow, scol
            out[n + 1, 0], out[n + 1, 1] = drow + srow, dcol + scol
            n += 2
    return n


@numba.njit(cache=True)
def _interpolate(jump_points: npt.NDArray[np.int64], width: int) -> npt.NDArray[np.int64]:
    """Every cell of the path through ``jump_points`` (consecutive ones lie on a line)."""
    n = 1
    for i in range(1, jump_points.size):
        a, b = jump_points[i - 1], jump_points[i]
        n += max(abs(b // width - a // width), abs(b % width - a % width))
    cells = np.empty(n, dtype=np.int64)
    cells[0] = jump_points[0]
    k = 1
    for i in range(1, jump_points.size):
        a, b = jump_points[i - 1], jump_points[i]
        step = np.sign(b // width - a // width) * width + np.sign(b % width - a % width)
        node = a
        while node != b:
            node += step
            cells[k] = node
            k += 1
    return cells


@numba.njit(cache=True)
def _scan(
    cost: npt.NDArray[np.uint8], width: int, node: int, drow: int, dcol: int, goal: int
) -> tuple[int, int]:
    """The jump point (or -1) reached from ``node`` in direction (drow, dcol), and its steps."""
    if drow != 0 and dcol != 0:
        return _jump_diagonal(cost, node, drow * width, dcol, width, goal)
    if drow != 0:
        return _jump_straight(cost, node, drow * width, 1, goal)
    return _jump_straight(cost, node, dcol, width, goal)


JumpTable = npt.NDArray[np.int16]
"""JPS+'s precomputed scans: per padded cell and direction (:func:`direction_index`), the steps
to the jump point the scan reaches (> 0), or minus the free steps before it runs into an obstacle
(<= 0). The goal is not in it: a query checks for it on the line scanned. Empty: scan online."""
NO_TABLE: JumpTable = np.empty((0, 8), dtype=np.int16)
MAX_SIDE = 32767
"""The longest row or column (padded) a table holds: its steps are int16."""


@numba.njit(cache=True, inline="always")
def direction_index(drow: int, dcol: int) -> int:
    """The column of a jump table for direction (drow, dcol), each in -1..1 and not both 0."""
    t = (drow + 1) * 3 + dcol + 1
    return t if t < 4 else t - 1


_DIRECTIONS = ((0, 1), (0, -1), (1, 0), (-1, 0), (1, 1), (1, -1), (-1, 1), (-1, -1))
"""The table's directions in the order they are filled: a diagonal reads its two straights."""


@numba.njit(cache=True, inline="always")
def _extend(after: int) -> int:
    """A cell's entry one step before a cell whose entry is ``after`` (no jump point between)."""
    return after + 1 if after > 0 else after - 1


@numba.njit(cache=True)
def _entry(cost: npt.NDArray[np.uint8], width: int, table: JumpTable, x: int, d: int) -> int:
    """Cell ``x``'s entry in direction column ``d``, from the entry of the next cell along it."""
    drow, dcol = _DIRECTIONS[d]
    column = direction_index(drow, dcol)
    vstep, hstep = drow * width, dcol
    y = x + vstep + hstep
    if cost[x] >= INSCRIBED or y < 0 or y >= cost.size or cost[y] >= INSCRIBED:
        return 0
    if drow == 0 or dcol == 0:
        side = 1 if dcol == 0 else width
        step = vstep + hstep
        if _forced(cost, y, step, side) or _forced(cost, y, step, -side):
            return 1
        return _extend(table[y, column])
    if cost[x + vstep] >= INSCRIBED or cost[x + hstep] >= INSCRIBED:
        return 0
    if table[y, direction_index(drow, 0)] > 0 or table[y, direction_index(0, dcol)] > 0:
        return 1  # a straight scan from the next diagonal cell finds a jump point
    return _extend(table[y, column])


@numba.njit(cache=True)
def jump_table(cost: npt.NDArray[np.uint8], width: int) -> JumpTable:
    """The JPS+ table of the padded flat ``cost`` grid: 16 bytes per cell, linear time (each
    cell's entry from the next cell's, filled from the far end back). Rows and columns must be
    at most ``MAX_SIDE`` cells."""
    n = cost.size
    table = np.empty((n, 8), dtype=np.int16)
    for d in range(8):
        drow, dcol = _DIRECTIONS[d]
        column = direction_index(drow, dcol)
        forward = drow * width + dcol > 0
        for i in range(n):
            x = n - 1 - i if forward else i
            table[x, column] = _entry(cost, width, table, x, d)
    return table


@numba.njit(cache=True, inline="always")
def _goal_on_line(table: JumpTable, node: int, steps: int, along: int, goal: int, d: int) -> bool:
    """Whether ``goal`` lies ``steps >= 0`` steps of ``along`` from ``node``, within the scan
    of direction column ``d`` from ``node``."""
    return 0 <= steps <= abs(table[node, d]) and node + steps * along == goal


@numba.njit(cache=True, inline="always")
def _scan_table(
    table: JumpTable,
    width: int,
    node: int,
    row: int,
    col: int,
    drow: int,
    dcol: int,
    goal: int,
    goal_row: int,
    goal_col: int,
) -> tuple[int, int]:
    """:func:`_scan` read from the table, the goal checked on the line: the same result
    (``row``, ``col`` and ``goal_row``, ``goal_col``: the node's and the goal's cells)."""
    jump = table[node, direction_index(drow, dcol)]
    reach = abs(jump)
    if drow == 0 or dcol == 0:
        steps = (goal_row - row) * drow + (goal_col - col) * dcol
        if 1 <= steps <= reach and node + steps * (drow * width + dcol) == goal:
            return goal, steps
        return (node + jump * (drow * width + dcol), jump) if jump > 0 else (-1, 0)
    # On a diagonal the goal stops the scan where the diagonal crosses its row or column, if the
    # straight scan from there reaches it; each is one cell, so both are checked directly.
    stop = jump if jump > 0 else reach + 1
    diagonal = drow * width + dcol
    dh, dv = direction_index(0, dcol), direction_index(drow, 0)
    k = (goal_row - row) * drow
    if 1 <= k < stop:
        cell = node + k * diagonal
        if _goal_on_line(table, cell, (goal_col - col - k * dcol) * dcol, dcol, goal, dh):
            stop = k
    k = (goal_col - col) * dcol
    if 1 <= k < stop:
        cell = node + k * diagonal
        if _goal_on_line(table, cell, (goal_row - row - k * drow) * drow, drow * width, goal, dv):
            stop = k
    if stop > reach and jump <= 0:
        return -1, 0
    return node + stop * diagonal, stop


@numba.njit(cache=True)
def jps_kernel(
    cost: npt.NDArray[np.uint8],
    width: int,
    start: int,
    goal: int,
    kind: int,
    table: JumpTable,
    landmarks: Landmarks,
    g: npt.NDArray[np.float64],
    parent: npt.NDArray[np.int32],
    state: npt.NDArray[np.uint8],
    order: npt.NDArray[np.int32],
    heap: Heap,
) -> tuple[int, int]:
    """JPS on the padded flat ``cost`` grid (the A* kernel's layout and search arrays), scanning
    online or, with a ``table`` (:func:`jump_table`), reading the scans from it (JPS+): the same
    jump points either way. Returns (outcome as the A* kernel's, expanded jump points); the jump
    points are
    left in ``parent`` (:func:`path_cells` makes them a path)."""
    diagonal = math.sqrt(2.0)
    goal_row, goal_col = goal // width, goal % width
    precomputed = table.shape[0] > 0
    bounded = landmarks.shape[0] > 0
    to_goal = goal_steps(landmarks, goal) if bounded else np.empty((0, 2))
    begin(start, g, parent, state, order)
    directions = np.empty((8, 2), dtype=np.int64)
    current, size, counter, expansions = start, 0, 1, 0
    while current >= 0:
        if current == goal:
            return FOUND, expansions
        if not room(heap, size):
            return HEAP_FULL, expansions
        state[current] = CLOSED
        expansions += 1
        best = NO_CANDIDATE
        row, col = current // width, current % width
        for k in range(_directions(cost, width, current, parent[current], directions)):
            drow, dcol = directions[k, 0], directions[k, 1]
            if precomputed:
                jp, steps = _scan_table(
                    table, width, current, row, col, drow, dcol, goal, goal_row, goal_col
                )
            else:
                jp, steps = _scan(cost, width, current, drow, dcol, goal)
            if jp < 0:
                continue
            new_g = g[current] + steps * (diagonal if drow != 0 and dcol != 0 else 1.0)
            if state[jp] == CLOSED or (state[jp] == OPEN and new_g >= g[jp]):
                continue
            h = heuristic_cells(kind, jp // width - goal_row, jp % width - goal_col)
            if bounded:
                h = landmark_bound(landmarks, jp, to_goal, h)
            best, size, counter = open_node(
                jp, new_g, h, current, best, size, counter, g, parent, state, order, heap
            )
        current, size = next_node(best, size, heap, state)
    return NO_PATH, expansions


@numba.njit(cache=True)
def path_cells(parent: npt.NDArray[np.int32], goal: int, width: int) -> npt.NDArray[np.int64]:
    """Every cell (flat) of the path to ``goal`` through the jump points in ``parent``."""
    return _interpolate(trace_back(parent, goal), width)
