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
from zenav.planning.astar import (
    _CLOSED,
    _OPEN,
    NO_CANDIDATE,
    heuristic_cells,
    new_search,
    next_node,
    relax,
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


@numba.njit(cache=True)
def jps_kernel(
    cost: npt.NDArray[np.uint8],
    width: int,
    start: int,
    goal: int,
    kind: int,
) -> tuple[npt.NDArray[np.int64], int]:
    """JPS on the padded flat ``cost`` grid (same layout and search arrays as the A* kernel).

    Returns the full cell path (flat indices) and the number of expanded jump points.
    """
    diagonal = math.sqrt(2.0)
    goal_row, goal_col = goal // width, goal % width
    g, parent, state, heap = new_search(cost.size, start)
    directions = np.empty((8, 2), dtype=np.int64)
    current, size, counter, expansions = start, 0, 1, 0
    while current >= 0:
        if current == goal:
            return _interpolate(trace_back(parent, goal), width), expansions
        state[current] = _CLOSED
        expansions += 1
        best = NO_CANDIDATE
        for k in range(_directions(cost, width, current, parent[current], directions)):
            drow, dcol = directions[k, 0], directions[k, 1]
            jp, steps = _scan(cost, width, current, drow, dcol, goal)
            if jp < 0:
                continue
            new_g = g[current] + steps * (diagonal if drow != 0 and dcol != 0 else 1.0)
            if state[jp] == _CLOSED or (state[jp] == _OPEN and new_g >= g[jp]):
                continue
            h = heuristic_cells(kind, jp // width - goal_row, jp % width - goal_col)
            best, size, counter = relax(
                jp, new_g, h, current, best, size, counter, g, parent, state, heap
            )
        current, size = next_node(best, size, heap)
    return np.empty(0, dtype=np.int64), expansions
