"""A* and JPS against an independent oracle: scipy's Dijkstra on the same 8-connected graph."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from helpers.grid_oracle import (
    BINARY,
    Case,
    assert_valid_path,
    oracle_cost,
    oracle_graph,
    random_case,
    recomputed_cost,
)
from scipy.sparse.csgraph import dijkstra

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import OCCUPIED, UNKNOWN, Cell, OccupancyGrid
from zenav.planning.astar import Algorithm, GridPlan, Heuristic, PlanStatus
from zenav.planning.grid_planner import plan_cells

ADMISSIBLE = [Heuristic.OCTILE, Heuristic.EUCLIDEAN, Heuristic.PAPER_EQ3, Heuristic.ZERO]
ALGORITHMS: tuple[Algorithm, ...] = ("astar", "jps")


@pytest.fixture(scope="module")
def binary_cases() -> list[Case]:
    return [random_case(seed, inflated=False) for seed in range(250)]


@pytest.fixture(scope="module")
def binary_oracle(binary_cases: list[Case]) -> list[list[float]]:
    return [[oracle_cost(c.costmap, s, g) for s, g in c.queries] for c in binary_cases]


@pytest.fixture(scope="module")
def inflated_cases() -> list[Case]:
    return [random_case(1000 + seed, inflated=True) for seed in range(150)]


def check_against_oracle(
    costmap: Costmap, start: Cell, goal: Cell, expected: float, plan: GridPlan, weight: float = 0.0
) -> None:
    if math.isinf(expected):
        assert plan.status is PlanStatus.NO_VALID_PATH
        assert plan.cells.shape == (0, 2) and math.isinf(plan.cost)
    else:
        assert plan.ok, plan.message
        assert plan.cost == pytest.approx(expected, abs=1e-9)
        assert_valid_path(costmap, plan, start, weight)


def test_random_cases_cover_unreachable_and_long_queries(
    binary_cases: list[Case], binary_oracle: list[list[float]]
) -> None:
    costs = [c for row in binary_oracle for c in row]
    assert len(costs) >= 600
    assert sum(math.isinf(c) for c in costs) >= 20
    assert sum(c == 0.0 for c in costs) < 10


@pytest.mark.parametrize("heuristic", ADMISSIBLE)
def test_astar_cost_equals_oracle(
    heuristic: Heuristic, binary_cases: list[Case], binary_oracle: list[list[float]]
) -> None:
    for case, expected in zip(binary_cases, binary_oracle, strict=True):
        for (start, goal), cost in zip(case.queries, expected, strict=True):
            plan = plan_cells(case.costmap, start, goal, heuristic=heuristic)
            check_against_oracle(case.costmap, start, goal, cost, plan)
            if plan.ok:
                assert plan.cost == plan.length_m


@pytest.mark.parametrize("heuristic", [Heuristic.OCTILE, Heuristic.EUCLIDEAN, Heuristic.ZERO])
def test_jps_cost_equals_oracle(
    heuristic: Heuristic, binary_cases: list[Case], binary_oracle: list[list[float]]
) -> None:
    for case, expected in zip(binary_cases, binary_oracle, strict=True):
        for (start, goal), cost in zip(case.queries, expected, strict=True):
            plan = plan_cells(case.costmap, start, goal, heuristic=heuristic, algorithm="jps")
            check_against_oracle(case.costmap, start, goal, cost, plan)


def test_manhattan_is_never_better_than_optimal_and_sometimes_worse(
    binary_cases: list[Case], binary_oracle: list[list[float]]
) -> None:
    worse = 0
    for case, expected in zip(binary_cases, binary_oracle, strict=True):
        for (start, goal), cost in zip(case.queries, expected, strict=True):
            plan = plan_cells(case.costmap, start, goal, heuristic=Heuristic.MANHATTAN)
            if math.isinf(cost):
                assert plan.status is PlanStatus.NO_VALID_PATH
                continue
            assert plan.ok
            assert_valid_path(case.costmap, plan, start)
            assert plan.cost >= cost - 1e-9
            worse += plan.cost > cost + 1e-6
    assert worse > 0, "manhattan overestimates diagonals, so some paths must be suboptimal"


@pytest.mark.parametrize("weight", [0.5, 3.0, 25.0])
def test_cost_aware_equals_weighted_oracle(weight: float, inflated_cases: list[Case]) -> None:
    adjusted = 0
    for case in inflated_cases:
        for start, goal in case.queries:
            expected = oracle_cost(case.costmap, start, goal, weight)
            plan = plan_cells(case.costmap, start, goal, cost_weight=weight)
            check_against_oracle(case.costmap, start, goal, expected, plan, weight)
            if plan.ok:
                assert plan.length_m <= plan.cost + 1e-12
                adjusted += plan.length_m < plan.cost
    assert adjusted > 50, "the inflated maps must exercise non-zero cell costs"


def test_cost_aware_detours_around_high_cost_cells() -> None:
    """A wall with a gap: weighting the inflation cost trades length for clearance."""
    data = np.zeros((21, 31), dtype=np.int8)
    data[10, :] = OCCUPIED
    data[10, 15] = 0  # a one-cell gap on the direct line
    data[10, 27:31] = 0  # a wide opening further away
    params = InflationParams(robot_radius=0.0, inflation_radius=3.0, cost_scaling_factor=1.0)
    costmap = inflate(OccupancyGrid(data, 1.0), params)
    short = plan_cells(costmap, (2, 15), (18, 15))
    mild = plan_cells(costmap, (2, 15), (18, 15), cost_weight=10)
    safe = plan_cells(costmap, (2, 15), (18, 15), cost_weight=50)
    assert short.ok and mild.ok and safe.ok
    assert short.length_m == short.cost == mild.length_m == 16.0
    assert mild.cost == pytest.approx(16.0 + 10 * (26 + 61 + 92 + 61 + 26) / 252)
    assert safe.length_m > 30.0
    assert safe.cost < recomputed_cost(costmap, short.cells, 50.0)[0]


def test_heuristic_strength_order_on_an_empty_map() -> None:
    """Octile is the exact free-space cost; Eq. 3 as printed is weaker than Euclidean."""
    costmap = inflate(OccupancyGrid(np.zeros((30, 30), dtype=np.int8), 1.0), BINARY)
    queries = [((0, 0), (29, 29)), ((2, 3), (25, 10)), ((15, 0), (15, 29)), ((0, 5), (29, 20))]
    totals = {}
    for heuristic in Heuristic:
        plans = [plan_cells(costmap, s, g, heuristic=heuristic) for s, g in queries]
        assert all(p.ok for p in plans)
        totals[heuristic] = sum(p.expansions for p in plans)
    assert totals[Heuristic.OCTILE] == sum(
        max(abs(g[0] - s[0]), abs(g[1] - s[1])) for s, g in queries
    )
    assert (
        totals[Heuristic.OCTILE]
        < totals[Heuristic.EUCLIDEAN]
        < totals[Heuristic.PAPER_EQ3]
        < totals[Heuristic.ZERO]
    )


def test_resolution_scales_cost_not_path() -> None:
    data = random_case(7, inflated=False).costmap.grid.data
    coarse_map = inflate(OccupancyGrid(data, 1.0), BINARY)
    fine_map = inflate(OccupancyGrid(data, 0.05), BINARY)
    width = data.shape[1]
    dist = dijkstra(oracle_graph(coarse_map, 0.0), indices=0)
    far = int(np.argmax(np.where(np.isfinite(dist), dist, -1.0)))
    start, goal = (0, 0), (far // width, far % width)
    coarse = plan_cells(coarse_map, start, goal)
    fine = plan_cells(fine_map, start, goal)
    assert coarse.ok and fine.ok and coarse.length_m > 10.0
    np.testing.assert_array_equal(coarse.cells, fine.cells)
    assert fine.cost == pytest.approx(coarse.cost * 0.05, rel=1e-12)


@pytest.mark.parametrize("algorithm", ALGORITHMS)
def test_same_request_gives_identical_cells(algorithm: Algorithm) -> None:
    for seed in range(20):
        case = random_case(500 + seed, inflated=False)
        for start, goal in case.queries:
            first = plan_cells(case.costmap, start, goal, algorithm=algorithm)
            again = plan_cells(case.costmap, start, goal, algorithm=algorithm)
            assert first.status == again.status and first.expansions == again.expansions
            np.testing.assert_array_equal(first.cells, again.cells)


def test_start_equal_to_goal() -> None:
    costmap = inflate(OccupancyGrid(np.zeros((4, 4), dtype=np.int8), 0.5), BINARY)
    for algorithm in ALGORITHMS:
        plan = plan_cells(costmap, (1, 2), (1, 2), algorithm=algorithm)
        assert plan.ok and plan.cost == 0.0 and plan.length_m == 0.0 and plan.expansions == 0
        np.testing.assert_array_equal(plan.cells, [[1, 2]])


def test_diagonal_squeeze_is_not_allowed() -> None:
    """Two obstacles touching at a corner block the diagonal between them."""
    data = np.zeros((3, 3), dtype=np.int8)
    data[0, 1] = data[1, 0] = OCCUPIED
    data[1, 2] = data[2, 1] = OCCUPIED
    costmap = inflate(OccupancyGrid(data, 1.0), BINARY)
    for algorithm in ALGORITHMS:
        plan = plan_cells(costmap, (0, 0), (2, 2), algorithm=algorithm)
        assert plan.status is PlanStatus.NO_VALID_PATH


def small_map() -> Costmap:
    """5 x 6 at 0.1 m: a lethal cell at (2, 2) whose four neighbours are inscribed (the diagonal
    ones are 0.14 m away, beyond the 0.1 m radius), and an unknown cell at (4, 5) that is blocked
    (allow_unknown is false)."""
    data = np.zeros((5, 6), dtype=np.int8)
    data[2, 2] = OCCUPIED
    data[4, 5] = UNKNOWN
    params = InflationParams(robot_radius=0.1, inflation_radius=0.1, allow_unknown=False)
    return inflate(OccupancyGrid(data, 0.1), params)


@pytest.mark.parametrize(
    ("start", "goal", "status", "words"),
    [
        ((-1, 0), (0, 0), PlanStatus.START_OUTSIDE_MAP, "outside"),
        ((0, 6), (0, 0), PlanStatus.START_OUTSIDE_MAP, "outside"),
        ((0, 0), (5, 0), PlanStatus.GOAL_OUTSIDE_MAP, "outside"),
        ((2, 2), (0, 0), PlanStatus.START_OCCUPIED, "lethal"),
        ((2, 3), (0, 0), PlanStatus.START_OCCUPIED, "inscribed"),
        ((4, 5), (0, 0), PlanStatus.START_OCCUPIED, "unknown"),
        ((0, 0), (2, 2), PlanStatus.GOAL_OCCUPIED, "lethal"),
        ((0, 0), (1, 2), PlanStatus.GOAL_OCCUPIED, "inscribed"),
    ],
)
def test_bad_requests_come_back_typed(
    start: Cell, goal: Cell, status: PlanStatus, words: str
) -> None:
    plan = plan_cells(small_map(), start, goal)
    assert plan.status is status and not plan.ok
    assert words in plan.message
    if not status.name.endswith("OUTSIDE_MAP"):  # a cell on the map is named, with its place
        cell = start if status.name.startswith("START") else goal
        x, y = 0.1 * cell[1] + 0.05, 0.1 * cell[0] + 0.05
        assert f"cell {cell} at ({x:.2f}, {y:.2f}) m is" in plan.message
    assert plan.cells.shape == (0, 2) and math.isinf(plan.cost) and plan.expansions == 0


def test_unreachable_goal_is_no_valid_path() -> None:
    data = np.zeros((6, 6), dtype=np.int8)
    data[:, 3] = OCCUPIED
    costmap = inflate(OccupancyGrid(data, 1.0), BINARY)
    plan = plan_cells(costmap, (0, 0), (5, 5))
    assert plan.status is PlanStatus.NO_VALID_PATH
    assert plan.message == (
        "no path from cell (0, 0) at (0.50, 0.50) m to cell (5, 5) at (5.50, 5.50) m"
    )
    assert plan.expansions == 18  # the whole reachable side was searched
    jps = plan_cells(costmap, (0, 0), (5, 5), algorithm="jps")
    assert jps.status is PlanStatus.NO_VALID_PATH and 0 < jps.expansions < 18


def test_unknown_is_traversable_when_allowed() -> None:
    data = np.full((3, 5), UNKNOWN, dtype=np.int8)
    costmap = inflate(OccupancyGrid(data, 1.0), BINARY)
    plan = plan_cells(costmap, (1, 0), (1, 4))
    assert plan.ok and plan.cost == pytest.approx(4.0)


def test_goal_tolerance_moves_a_blocked_goal_to_the_nearest_free_cell() -> None:
    costmap = small_map()
    plan = plan_cells(costmap, (0, 5), (2, 2), goal_tolerance=0.25)
    assert plan.ok and plan.goal_adjusted
    assert plan.goal == (1, 1)  # 0.14 m away like (1, 3), (3, 1), (3, 3): lowest row, then col
    assert "nearest traversable" in plan.message
    assert tuple(plan.cells[-1]) == (1, 1)
    assert_valid_path(costmap, plan, (0, 5))


def test_goal_tolerance_too_small_or_unused() -> None:
    costmap = small_map()
    tight = plan_cells(costmap, (0, 5), (2, 2), goal_tolerance=0.12)
    assert tight.status is PlanStatus.GOAL_OCCUPIED and "0.12" in tight.message
    free = plan_cells(costmap, (0, 5), (4, 0), goal_tolerance=1.0)
    assert free.ok and not free.goal_adjusted and free.goal == (4, 0) and free.message == ""
    outside = plan_cells(costmap, (0, 5), (9, 9), goal_tolerance=10.0)
    assert outside.status is PlanStatus.GOAL_OUTSIDE_MAP


def test_adjusted_goal_that_is_unreachable_keeps_the_adjustment() -> None:
    data = np.zeros((5, 5), dtype=np.int8)
    data[:, 2] = OCCUPIED
    data[2, 3] = OCCUPIED
    costmap = inflate(OccupancyGrid(data, 1.0), BINARY)
    plan = plan_cells(costmap, (0, 0), (2, 3), goal_tolerance=1.0)
    assert plan.status is PlanStatus.NO_VALID_PATH
    assert plan.goal_adjusted and plan.goal == (1, 3)


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"cost_weight": -1.0}, "cost_weight must be finite and >= 0"),
        ({"cost_weight": math.nan}, "cost_weight must be finite and >= 0"),
        ({"goal_tolerance": -0.1}, "goal_tolerance must be >= 0"),
        ({"heuristic": "chebyshev"}, "'chebyshev' is not a valid Heuristic"),
        ({"algorithm": "dijkstra"}, "algorithm must be 'astar' or 'jps'"),
        ({"algorithm": "jps", "cost_weight": 1.0}, "jump-point search needs a binary grid"),
    ],
)
def test_invalid_arguments_raise(kwargs: dict[str, object], words: str) -> None:
    costmap = inflate(OccupancyGrid(np.zeros((3, 3), dtype=np.int8), 1.0), BINARY)
    with pytest.raises(ValueError, match=re.escape(words)):
        plan_cells(costmap, (0, 0), (2, 2), **kwargs)  # type: ignore[arg-type]


def test_heuristic_accepts_its_string_value() -> None:
    costmap = inflate(OccupancyGrid(np.zeros((3, 3), dtype=np.int8), 1.0), BINARY)
    assert plan_cells(costmap, (0, 0), (2, 2), heuristic="paper-eq3").cost == pytest.approx(
        2 * math.sqrt(2.0)
    )
