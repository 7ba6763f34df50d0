"""Small worlds for the tests: walled rooms, costmaps without inflation, seeded random maps with a
plan across them, walls as scan points, and the sweep's gap to them."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import FREE, OCCUPIED, OccupancyGrid
from zenav.local.sweep import sweep_gap
from zenav.planning.grid_planner import plan_cells


def walled_room(
    width: float, height: float, resolution: float, wall: float = 0.0
) -> npt.NDArray[np.int8]:
    """A free ``width`` x ``height`` m room of ``resolution`` m cells (row 0 at y = 0) inside
    occupied outer walls ``wall`` m thick, and at least one cell."""
    data = np.full((round(height / resolution), round(width / resolution)), FREE, dtype=np.int8)
    t = max(1, round(wall / resolution))
    data[:t, :] = data[-t:, :] = data[:, :t] = data[:, -t:] = OCCUPIED
    return data


def point_costmap(grid: OccupancyGrid) -> Costmap:
    """``grid`` as a point robot's costmap: occupied cells lethal, nothing inflated."""
    return inflate(grid, InflationParams(robot_radius=0.0, inflation_radius=0.0))


def wall(x: float, y0: float, y1: float, spacing: float = 0.05) -> npt.NDArray[np.float64]:
    """Scan points on the line ``x`` from ``y0`` to ``y1`` (both ends), ``spacing`` m apart."""
    ys = np.linspace(y0, y1, round((y1 - y0) / spacing) + 1)
    return np.column_stack((np.full(ys.size, x), ys))


def walled_grid(width: float, height: float, resolution: float, wall: float = 0.0) -> OccupancyGrid:
    """:func:`walled_room` as an occupancy grid with its origin at (0, 0)."""
    return OccupancyGrid(walled_room(width, height, resolution, wall), resolution)


def random_costmap(seed: int, size: int = 60, resolution: float = 0.1) -> Costmap:
    """A seeded map with 10-25 % of its cells under small random blocks, inflated by one cell."""
    rng = np.random.default_rng(seed)
    data = np.zeros((size, size), dtype=np.int8)
    density = rng.uniform(0.10, 0.25)
    while np.mean(data > 0) < density:
        row, col = rng.integers(0, size, 2)
        height, width = rng.integers(1, 5, 2)
        data[row : row + height, col : col + width] = OCCUPIED
    grid = OccupancyGrid(data, resolution, origin=(-1.3, 2.1, 0.0))
    return inflate(grid, InflationParams(robot_radius=resolution, inflation_radius=3 * resolution))


def random_plan(seed: int) -> tuple[Costmap, npt.NDArray[np.int64]]:
    """A random map and an A* path of at least 20 cells between two random traversable cells."""
    costmap = random_costmap(seed)
    rng = np.random.default_rng(1000 + seed)
    free = np.argwhere(costmap.traversable)
    while True:
        start, goal = free[rng.integers(len(free), size=2)]
        plan = plan_cells(costmap, (int(start[0]), int(start[1])), (int(goal[0]), int(goal[1])))
        if plan.ok and len(plan.cells) >= 20:
            return costmap, plan.cells


def scan_gap(
    points: np.ndarray,
    pose: tuple[float, float, float],
    command: tuple[float, float],
    travel: float,
    radius: float,
) -> tuple[float, float]:
    """:func:`~zenav.local.sweep.sweep_gap` to scan points (size 0): the gap now and the
    smallest along the braking arc."""
    return sweep_gap(points, np.zeros(len(points)), pose, command, travel, radius)
