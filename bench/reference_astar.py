"""The readable reference: a plain pure-Python A* with exactly zenav's rules.

8-connected, a diagonal costs sqrt(2) x resolution, no corner cutting (a diagonal needs both side
cells free), octile heuristic, closed set, ``heapq`` open list with lazy deletion and the same
tie-breaking as :mod:`zenav.planning.astar` (lower f, then larger g, then earlier insertion; the
kernel also rounds its keys to 1e-9 cells, so the two may expand slightly different sets).
It exists to check the fast kernel and to measure how much faster that kernel is.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence

Cell = tuple[int, int]
SQRT2 = math.sqrt(2.0)
MOVES = [(1, 0), (-1, 0), (0, 1), (0, -1), (1, 1), (1, -1), (-1, 1), (-1, -1)]


def octile(a: Cell, b: Cell) -> float:
    """The exact obstacle-free 8-connected distance in cells."""
    dr, dc = abs(a[0] - b[0]), abs(a[1] - b[1])
    return (SQRT2 - 1.0) * min(dr, dc) + max(dr, dc)


def reference_astar(
    free: Sequence[Sequence[bool]], start: Cell, goal: Cell, resolution: float = 1.0
) -> tuple[float, list[Cell], int]:
    """(cost in metres, cells start..goal, expansions); cost is inf and cells empty without a path.

    ``free[row][col]`` is true where the robot may go (lists of lists: plain Python throughout).
    """
    height, width = len(free), len(free[0])
    g = {start: 0.0}
    parent: dict[Cell, Cell] = {}
    closed: set[Cell] = set()
    counter = 0
    open_list = [(octile(start, goal), -0.0, counter, start)]
    expansions = 0
    while open_list:
        _, _, _, cell = heapq.heappop(open_list)
        if cell in closed:
            continue  # a stale entry: the cell was reached more cheaply before
        if cell == goal:
            path = [cell]
            while path[-1] in parent:
                path.append(parent[path[-1]])
            return g[goal] * resolution, path[::-1], expansions
        closed.add(cell)
        expansions += 1
        row, col = cell
        for dr, dc in MOVES:
            r, c = row + dr, col + dc
            if not (0 <= r < height and 0 <= c < width) or not free[r][c] or (r, c) in closed:
                continue
            if dr and dc and not (free[row + dr][col] and free[row][col + dc]):
                continue  # no corner cutting
            new_g = g[cell] + (SQRT2 if dr and dc else 1.0)
            if new_g < g.get((r, c), math.inf):
                g[(r, c)] = new_g
                parent[(r, c)] = cell
                counter += 1
                heapq.heappush(open_list, (new_g + octile((r, c), goal), -new_g, counter, (r, c)))
    return math.inf, [], expansions
