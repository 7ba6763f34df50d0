"""A* and JPS against an independent oracle: scipy's Dijkstra on the same 8-connected graph."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pytest
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import OCCUPIED, UNKNOWN, Cell, OccupancyGrid
from zenav.planning.astar import Algorithm, GridPlan, Heuristic, PlanStatus, plan_cells

BINARY = InflationParams(robot_radius=0.0, inflation_radius=0.0)
ADMISSIBLE = [Heuristic.OCTILE, Heuristic.EUCLIDEAN, Heuristic.PAPER_EQ3, Heuristic.ZERO]
ALGORITHMS: tuple[Algorithm, ...] = ("astar", "jps")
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
    assert plan.cells.shape == (0, 2) and math.isinf(plan.cost) and plan.expansions == 0


def test_unreachable_goal_is_no_valid_path() -> None:
    data = np.zeros((6, 6), dtype=np.int8)
    data[:, 3] = OCCUPIED
    costmap = inflate(OccupancyGrid(data, 1.0), BINARY)
    plan = plan_cells(costmap, (0, 0), (5, 5))
    assert plan.status is PlanStatus.NO_VALID_PATH and "no path" in plan.message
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
