"""Moving AI benchmark runner: plan every scenario of a ``.scen`` file and compare to its oracle.

The Moving AI optimal lengths assume the moves zenav's A* uses (8-connected, diagonal sqrt(2),
no corner cutting), so an optimal planner must reproduce every one of them. The map is planned at
resolution 1 with no inflation (only blocked cells are obstacles), as the benchmark intends, by
one :class:`~zenav.planning.grid_planner.GridPlanner` (JPS with its JPS+ table). Times are also
given per length class: a scenario is long when its start and goal are more than ``LONG`` of the
free space's height plus width apart (Manhattan), short below ``SHORT``.
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import Cell
from zenav.mapio.movingai import Scenario, load_movingai_map, load_scenarios
from zenav.planning.astar import Algorithm
from zenav.planning.grid_planner import GridPlanner

SHORT, LONG = 0.1, 0.6
"""Length classes: Manhattan distance over the free space's height plus width."""
ABS_TOLERANCE = 1e-4
"""Required agreement with the oracle where the file prints enough digits."""
_G_DIGITS = 6
"""Significant digits of ``%g``, the format of the older ``.scen`` files."""


@dataclass(frozen=True)
class MovingAiMismatch:
    """A scenario whose planned length differs from the oracle (``got`` is inf without a path)."""

    index: int
    start: tuple[int, int]
    goal: tuple[int, int]
    expected: float
    got: float
    status: str


@dataclass(frozen=True)
class MovingAiReport:
    """Outcome of one map's scenarios: mismatches (must be none), timing and search effort."""

    map_name: str
    algorithm: str
    total: int
    checked: int
    mismatches: tuple[MovingAiMismatch, ...]
    max_error: float
    median_ms: float
    expansions_per_s: float
    median_ms_by_class: dict[str, float]

    @property
    def ok(self) -> bool:
        return not self.mismatches


def free_extent(costmap: Costmap) -> int:
    """Height plus width, in cells, of the bounding box of the traversable cells (1 if none)."""
    free = np.argwhere(costmap.traversable)
    return int((free.max(axis=0) - free.min(axis=0)).sum()) + 2 if free.size else 1


def length_class(start: Cell, goal: Cell, extent: int) -> str:
    """ "short", "medium" or "long": the Manhattan distance over ``extent`` (see the module)."""
    share = (abs(goal[0] - start[0]) + abs(goal[1] - start[1])) / extent
    return "short" if share < SHORT else "long" if share > LONG else "medium"


def length_tolerance(expected: float) -> float:
    """``ABS_TOLERANCE``, widened to one unit of the last digit for six-significant-digit lengths.

    Older scenario files print lengths with ``%g`` (six significant digits, ``668.087``) rounded
    from single-precision sums, so a correct length can differ from the print by about half a unit
    of the last digit (5.02e-4 is seen on random512-10-0). Any suboptimal grid path is longer by at
    least 3 - 2 * sqrt(2) = 0.17 on these maps, far above that. Eight-decimal files use 1e-4.
    """
    digits = len(repr(expected).replace(".", "").replace("-", "").strip("0"))
    if expected <= 0.0 or digits > _G_DIGITS:
        return ABS_TOLERANCE
    unit = 10.0 ** (math.floor(math.log10(expected)) - _G_DIGITS + 1)
    return max(ABS_TOLERANCE, unit) + 1e-9


def sample(count: int, limit: int | None) -> range:
    """A deterministic spread of at most ``limit`` of ``count`` scenarios: every k-th one."""
    if limit is None or limit >= count:
        return range(count)
    return range(0, count, math.ceil(count / max(limit, 1)))


def _check_size(scenario: Scenario, height: int, width: int, scen_path: Path) -> None:
    if (scenario.width, scenario.height) != (width, height):
        raise ValueError(
            f"{scen_path}: scenarios are for a {scenario.width}x{scenario.height} map but the map "
            f"is {width}x{height}; pair the scen file with its own map"
        )


def run_movingai(
    map_path: str | Path,
    scen_path: str | Path,
    limit: int | None = None,
    *,
    algorithm: Algorithm = "astar",
) -> MovingAiReport:
    """Plan the scenarios of ``scen_path`` on ``map_path`` (``limit``: every k-th of them).

    Raises MapError for unreadable files and ValueError when the files do not belong together.
    """
    grid = load_movingai_map(map_path)
    costmap = inflate(grid, InflationParams(robot_radius=0.0, inflation_radius=0.0))
    scenarios = load_scenarios(scen_path)
    mismatches: list[MovingAiMismatch] = []
    times: list[float] = []
    by_class: dict[str, list[float]] = {"short": [], "medium": [], "long": []}
    expansions = 0
    max_error = 0.0
    indices = sample(len(scenarios), limit)
    planner = GridPlanner(costmap)
    extent = free_extent(costmap)
    for index in indices:
        scenario = scenarios[index]
        _check_size(scenario, grid.height, grid.width, Path(scen_path))
        plan = planner.plan(scenario.start_cell, scenario.goal_cell, algorithm=algorithm)
        times.append(plan.plan_time_ms)
        by_class[length_class(scenario.start_cell, scenario.goal_cell, extent)].append(
            plan.plan_time_ms
        )
        expansions += plan.expansions
        error = abs(plan.cost - scenario.optimal_length)
        max_error = max(max_error, error)
        if not (plan.ok and error <= length_tolerance(scenario.optimal_length)):
            mismatches.append(
                MovingAiMismatch(
                    index,
                    scenario.start,
                    scenario.goal,
                    scenario.optimal_length,
                    plan.cost,
                    plan.status,
                )
            )
    total_s = sum(times) / 1e3
    return MovingAiReport(
        map_name=Path(map_path).name,
        algorithm=algorithm,
        total=len(scenarios),
        checked=len(indices),
        mismatches=tuple(mismatches),
        max_error=max_error,
        median_ms=statistics.median(times) if times else math.nan,
        expansions_per_s=expansions / total_s if total_s > 0 else math.nan,
        median_ms_by_class={k: statistics.median(v) for k, v in by_class.items() if v},
    )
