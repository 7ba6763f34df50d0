"""Seeded start/goal queries for the planner benchmarks, drawn per length class.

A query's class is its start-goal Manhattan distance over the extent of the map's free space,
the height plus the width of its bounding box (:func:`zenav.planning.movingai_bench.length_class`):
short below 0.1, long above 0.6 (on a 1000 x 1000 grid, more than 1,200 cells apart). The long
class opens with the corner-to-corner query: the free cells nearest two opposite corners.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from zenav.costmap import Costmap
from zenav.grid import Cell
from zenav.planning.grid_planner import GridPlanner
from zenav.planning.movingai_bench import free_extent, length_class

Query = tuple[Cell, Cell]
CLASSES = ("short", "medium", "long")
MAX_DRAWS = 200_000
"""Random pairs drawn per class before giving up on filling it (a map may have few long ones)."""


def _corner_to_corner(costmap: Costmap) -> Query:
    free = np.argwhere(costmap.traversable)
    sums = free.sum(axis=1)
    a, b = free[np.argmin(sums)], free[np.argmax(sums)]
    return (int(a[0]), int(a[1])), (int(b[0]), int(b[1]))


def class_queries(costmap: Costmap, count: int, seed: int) -> dict[str, list[Query]]:
    """``count`` seeded solvable queries per class (fewer where the map has too few)."""
    rng = np.random.default_rng(seed)
    planner = GridPlanner(costmap)
    solvable: Callable[[Query], bool] = lambda q: planner.plan(*q, algorithm="jps").ok  # noqa: E731
    extent = free_extent(costmap)
    free = np.argwhere(costmap.traversable)
    queries: dict[str, list[Query]] = {name: [] for name in CLASSES}
    corner = _corner_to_corner(costmap)
    if length_class(*corner, extent) == "long" and solvable(corner):
        queries["long"].append(corner)
    for name in CLASSES:
        draws = 0
        while len(queries[name]) < count and draws < MAX_DRAWS:
            draws += 1
            a, b = free[rng.integers(len(free), size=2)]
            query = ((int(a[0]), int(a[1])), (int(b[0]), int(b[1])))
            if length_class(*query, extent) == name and solvable(query):
                queries[name].append(query)
    return queries
