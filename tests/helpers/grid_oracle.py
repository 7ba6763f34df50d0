"""An independent oracle for the grid searches: scipy's Dijkstra on the same 8-connected graph,
seeded random maps and queries, and a check that a plan is a valid path of the cost it claims."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pytest
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import OCCUPIED, Cell, OccupancyGrid
from zenav.planning.astar import GridPlan

BINARY = InflationParams(robot_radius=0.0, inflation_radius=0.0)
MOVES = [(dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if dr or dc]


def oracle_graph(costmap: Costmap, cost_weight: float) -> csr_matrix:
    """The planning graph as a sparse matrix: 8-connected, no corner cutting, weighted steps."""
    trav = costmap.traversable
    height, width = trav.shape
    index = np.arange(height * width).reshape(height, width)
    res = costmap.grid.resolution
    sources, targets, weights = [], [], []
    for dr, dc in MOVES:
        r0, r1 = max(0, -dr), height - max(0, dr)
        c0, c1 = max(0, -dc), width - max(0, dc)
        src = (slice(r0, r1), slice(c0, c1))
        dst = (slice(r0 + dr, r1 + dr), slice(c0 + dc, c1 + dc))
        ok = trav[src] & trav[dst]
        if dr and dc:
            ok &= trav[r0 + dr : r1 + dr, c0:c1] & trav[r0:r1, c0 + dc : c1 + dc]
        base = res * math.sqrt(2.0) if dr and dc else res
        step = base * (1.0 + cost_weight * costmap.cost[dst].astype(np.float64) / 252.0)
        sources.append(index[src][ok])
        targets.append(index[dst][ok])
        weights.append(step[ok])
    n = height * width
    return csr_matrix(
        (np.concatenate(weights), (np.concatenate(sources), np.concatenate(targets))), shape=(n, n)
    )


def oracle_cost(costmap: Costmap, start: Cell, goal: Cell, cost_weight: float = 0.0) -> float:
    width = costmap.grid.width
    dist = dijkstra(oracle_graph(costmap, cost_weight), indices=start[0] * width + start[1])
    return float(dist[goal[0] * width + goal[1]])


def recomputed_cost(
    costmap: Costmap, cells: npt.NDArray[np.int64], weight: float
) -> tuple[float, float]:
    """(objective, length) of a cell path, summed in plain Python."""
    res = costmap.grid.resolution
    total = length = 0.0
    for (r0, c0), (r1, c1) in zip(cells[:-1].tolist(), cells[1:].tolist(), strict=True):
        base = res * math.sqrt(2.0) if r0 != r1 and c0 != c1 else res
        total += base * (1.0 + weight * int(costmap.cost[r1, c1]) / 252.0)
        length += base
    return total, length


def assert_valid_path(
    costmap: Costmap, plan: GridPlan, start: Cell, cost_weight: float = 0.0
) -> None:
    """Start..goal, every cell traversable, unit steps, no corner cutting, cost from the cells."""
    cells = plan.cells
    assert cells.dtype == np.int64 and cells.ndim == 2 and cells.shape[1] == 2
    assert tuple(cells[0]) == start and tuple(cells[-1]) == plan.goal
    trav = costmap.traversable
    assert trav[cells[:, 0], cells[:, 1]].all()
    steps = np.diff(cells, axis=0)
    assert (np.abs(steps).max(axis=1) == 1).all(), "consecutive cells must be 8-adjacent"
    diagonal = (steps != 0).all(axis=1)
    side_row = trav[cells[:-1, 0] + steps[:, 0], cells[:-1, 1]]
    side_col = trav[cells[:-1, 0], cells[:-1, 1] + steps[:, 1]]
    assert (side_row & side_col)[diagonal].all(), "a diagonal step cuts a corner"
    total, length = recomputed_cost(costmap, cells, cost_weight)
    assert plan.cost == pytest.approx(total, abs=1e-9)
    assert plan.length_m == pytest.approx(length, abs=1e-9)


@dataclass(frozen=True)
class Case:
    costmap: Costmap
    queries: tuple[tuple[Cell, Cell], ...]


def random_case(seed: int, inflated: bool) -> Case:
    """A seeded random map (5..40 cells a side, 0..40 % obstacles) with traversable queries."""
    rng = np.random.default_rng(seed)
    height, width = (int(v) for v in rng.integers(5, 41, size=2))
    density = rng.uniform(0.0, 0.4)
    data = np.where(rng.random((height, width)) < density, OCCUPIED, 0).astype(np.int8)
    resolution = float(rng.choice([1.0, 0.25, 0.05]))
    params = BINARY
    if inflated:
        params = InflationParams(
            robot_radius=0.0, inflation_radius=4 * resolution, cost_scaling_factor=0.5 / resolution
        )
    costmap = inflate(OccupancyGrid(data, resolution), params)
    free = np.argwhere(costmap.traversable)
    queries: list[tuple[Cell, Cell]] = []
    if len(free):
        for _ in range(3):
            a, b = rng.integers(len(free), size=2)
            queries.append(((int(free[a, 0]), int(free[a, 1])), (int(free[b, 0]), int(free[b, 1]))))
    return Case(costmap, tuple(queries))
