"""The per-map grid planner: JPS+ plans as JPS does, landmarks keep plans optimal (the planner
service's configuration too, round blockers), blockers update the table locally, the heap grows,
landmarks measured apart are the planner's own, and plans report where their time went."""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers.grid_oracle import BINARY, Case, assert_valid_path, oracle_cost, random_case

from zenav.costmap import InflationParams, inflate
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.params import ParamError
from zenav.planning.astar import PlanStatus
from zenav.planning.global_planner import (
    AUTO_LANDMARK_CELLS,
    AUTO_LANDMARKS,
    GlobalPlannerParams,
    map_planner,
    plan_path,
)
from zenav.planning.grid_planner import (
    GridPlanner,
    LandmarksCancelledError,
    load_kernels,
    measure_landmarks,
    plan_cells,
)
from zenav.planning.open_list import Workspace


@pytest.fixture(scope="module")
def cases() -> list[Case]:
    return [random_case(seed, inflated=False) for seed in range(120)]


def test_jps_plus_expands_the_same_jump_points_as_online_jps(cases: list[Case]) -> None:
    for case in cases:
        planner = GridPlanner(case.costmap)
        for start, goal in case.queries:
            online = planner.plan(start, goal, algorithm="jps", precomputed=False)
            table = planner.plan(start, goal, algorithm="jps")
            assert table.status is online.status
            assert np.array_equal(table.cells, online.cells)
            assert table.expansions == online.expansions
        assert planner.has_jump_table or not case.queries


@pytest.mark.parametrize("algorithm", ["astar", "jps"])
def test_landmark_plans_cost_the_optimum(algorithm: str, cases: list[Case]) -> None:
    for case in cases:
        planner = GridPlanner(case.costmap, landmarks=4)
        for start, goal in case.queries:
            plan = planner.plan(start, goal, algorithm=algorithm)  # type: ignore[arg-type]
            expected = oracle_cost(case.costmap, start, goal)
            if math.isinf(expected):
                assert plan.status is PlanStatus.NO_VALID_PATH
            else:
                assert plan.cost == pytest.approx(expected, abs=1e-9)
                assert_valid_path(case.costmap, plan, start)


def test_cost_aware_landmark_plans_cost_the_optimum() -> None:
    for seed in range(60):
        case = random_case(1000 + seed, inflated=True)
        planner = GridPlanner(case.costmap, landmarks=3)
        for start, goal in case.queries:
            plan = planner.plan(start, goal, cost_weight=3.0)
            expected = oracle_cost(case.costmap, start, goal, 3.0)
            if not math.isinf(expected):
                assert plan.cost == pytest.approx(expected, abs=1e-9)
                assert_valid_path(case.costmap, plan, start, 3.0)


def test_landmarks_measured_with_a_cost_weight_keep_every_plan_optimal() -> None:
    for seed in range(60):
        case = random_case(2000 + seed, inflated=True)
        planner = GridPlanner(case.costmap, landmarks=3, landmark_cost_weight=2.0)
        for start, goal in case.queries:
            for weight in (0.0, 2.0, 5.0):  # below the landmarks' weight they are not used
                plan = planner.plan(start, goal, cost_weight=weight)
                expected = oracle_cost(case.costmap, start, goal, weight)
                if math.isinf(expected):
                    assert plan.status is PlanStatus.NO_VALID_PATH
                else:
                    assert plan.cost == pytest.approx(expected, abs=1e-9)


def _blocked(grid: OccupancyGrid, rng: np.random.Generator, cells: int) -> OccupancyGrid:
    data = grid.data.copy()
    rows = rng.integers(grid.height, size=cells)
    cols = rng.integers(grid.width, size=cells)
    data[rows, cols] = OCCUPIED
    return OccupancyGrid(data, grid.resolution)


def test_blockers_move_the_planner_to_the_new_map() -> None:
    rng = np.random.default_rng(3)
    grid = OccupancyGrid(np.where(rng.random((60, 70)) < 0.2, OCCUPIED, 0).astype(np.int8), 1.0)
    static = GridPlanner(inflate(grid, BINARY), landmarks=4)
    static.build_jump_table()
    for _ in range(10):
        blocked = inflate(_blocked(grid, rng, 40), BINARY)
        moved = static.with_costmap(blocked)
        fresh = GridPlanner(blocked)  # JPS+: its table built at its first query
        fresh.use_landmarks(static.landmarks)
        assert moved.landmarks is static.landmarks  # only blocked
        free = np.argwhere(blocked.traversable)
        for _ in range(5):
            a, b = free[rng.integers(len(free), size=2)]
            start, goal = (int(a[0]), int(a[1])), (int(b[0]), int(b[1]))
            expected = fresh.plan(start, goal, algorithm="jps")
            plan = moved.plan(start, goal, algorithm="jps")  # scanned online: the same plan
            assert plan.status is expected.status
            assert np.array_equal(plan.cells, expected.cells)
            if plan.ok:
                assert plan.cost == pytest.approx(oracle_cost(blocked, start, goal), abs=1e-9)
        assert fresh.has_jump_table and not moved.has_jump_table
    freed = inflate(OccupancyGrid(np.zeros((60, 70), dtype=np.int8), 1.0), BINARY)
    assert static.with_costmap(freed).landmarks is not static.landmarks  # rebuilt


def test_a_full_heap_grows_and_the_plan_is_unchanged(cases: list[Case]) -> None:
    case = max(cases, key=lambda c: c.costmap.cost.size)
    cells = (case.costmap.grid.height + 2) * (case.costmap.grid.width + 2)
    roomy = Workspace.for_cells(cells)
    tight = Workspace(
        roomy.g.copy(),
        roomy.parent.copy(),
        roomy.state.copy(),
        roomy.order.copy(),
        np.empty((9, 3), dtype=np.int64),
    )
    planner = GridPlanner(case.costmap, workspace=tight)
    for start, goal in case.queries:
        assert np.array_equal(
            planner.plan(start, goal).cells, plan_cells(case.costmap, start, goal).cells
        )
    assert planner.workspace.heap.shape[0] > 9


def test_a_plan_reports_its_setup_search_and_extraction() -> None:
    costmap = inflate(OccupancyGrid(np.zeros((40, 40), dtype=np.int8), 0.05), InflationParams())
    one_off = plan_cells(costmap, (2, 2), (37, 37), algorithm="jps")
    planner = GridPlanner(costmap)
    first = planner.plan((2, 2), (37, 37), algorithm="jps")  # builds the JPS+ table
    second = planner.plan((2, 2), (37, 37), algorithm="jps")
    for plan in (one_off, first, second):
        parts = (plan.setup_ms, plan.search_ms, plan.extract_ms)
        assert min(parts) >= 0.0 and sum(parts) <= plan.plan_time_ms
    assert load_kernels() is load_kernels()


def test_plan_path_with_the_map_planner_equals_a_one_off_plan() -> None:
    from zenav.mapio import load_map
    from zenav.shipped import maps_folder

    costmap = inflate(load_map(maps_folder() / "office.yaml"))
    planner = GridPlanner(costmap)
    for start, goal in (((3.0, 1.2), (38.5, 28.5)), ((10.0, 20.0), (30.0, 5.0))):
        one_off = plan_path(costmap, start, goal)
        held = plan_path(costmap, start, goal, planner=planner)
        assert np.array_equal(one_off.grid_plan.cells, held.grid_plan.cells)
        assert np.array_equal(one_off.path, held.path)
    with pytest.raises(ValueError, match="another costmap"):
        plan_path(
            inflate(load_map(maps_folder() / "office.yaml")),
            (3.0, 1.2),
            (38.5, 28.5),
            planner=planner,
        )


def test_auto_landmarks_go_to_large_maps_only() -> None:
    auto = GlobalPlannerParams()
    assert auto.landmarks == "auto"
    assert auto.landmark_count(AUTO_LANDMARK_CELLS - 1) == 0
    assert auto.landmark_count(AUTO_LANDMARK_CELLS) == AUTO_LANDMARKS
    assert GlobalPlannerParams(landmarks=3).landmark_count(10) == 3
    assert GlobalPlannerParams(landmarks=0).landmark_count(AUTO_LANDMARK_CELLS) == 0
    for bad in (-1, "many", 2.5, True):
        with pytest.raises(ParamError, match="landmarks"):
            GlobalPlannerParams(landmarks=bad)  # type: ignore[arg-type]


@pytest.mark.parametrize("cost_weight", [0.0, 2.0])
def test_landmarks_measured_apart_and_handed_over_plan_as_the_planners_own(
    cost_weight: float,
) -> None:
    """What the planner service does on a worker thread: the landmarks measured on search arrays
    of their own are the very ones ``map_planner`` builds, and once handed to a planner set up
    without them it makes the same plans, path for path; before, it plans without them."""
    rng = np.random.default_rng(5)
    inflation = InflationParams(robot_radius=0.0, inflation_radius=2.0, cost_scaling_factor=1.0)
    params = GlobalPlannerParams(cost_weight=cost_weight, landmarks=6)
    grid = OccupancyGrid(np.where(rng.random((60, 70)) < 0.2, OCCUPIED, 0).astype(np.int8), 1.0)
    costmap = inflate(grid, inflation)
    built = map_planner(costmap, params)
    later = map_planner(costmap, params, landmarks=False)
    assert later.landmarks.shape[0] == 0 and later.has_jump_table
    landmarks = measure_landmarks(costmap, 6, cost_weight)
    assert landmarks.dtype == built.landmarks.dtype
    assert np.array_equal(landmarks, built.landmarks)
    free = np.argwhere(costmap.traversable)
    queries = [tuple(map(tuple, free[rng.integers(len(free), size=2)])) for _ in range(20)]
    for start, goal in queries:
        plain = later.plan(start, goal, cost_weight=cost_weight, algorithm=params.search)
        bounded = built.plan(start, goal, cost_weight=cost_weight, algorithm=params.search)
        assert plain.status is bounded.status
        if plain.ok:
            assert plain.cost == pytest.approx(bounded.cost, abs=1e-9)  # both optimal
    later.use_landmarks(landmarks)
    for start, goal in queries:
        handed = later.plan(start, goal, cost_weight=cost_weight, algorithm=params.search)
        bounded = built.plan(start, goal, cost_weight=cost_weight, algorithm=params.search)
        assert np.array_equal(handed.cells, bounded.cells)
        assert (handed.cost, handed.expansions) == (bounded.cost, bounded.expansions)
    with pytest.raises(ValueError, match="cells"):
        later.use_landmarks(landmarks[:5])  # another map's


def test_a_cancelled_landmark_build_stops_before_its_next_search() -> None:
    """A build asked to stop (the planner service got a newer map) runs no further Dijkstra
    search: it stops after as many as it was let run."""
    grid = OccupancyGrid(np.zeros((20, 20), dtype=np.int8), 1.0)
    costmap = inflate(grid, BINARY)
    asked: list[int] = []

    def cancelled() -> bool:
        asked.append(1)
        return len(asked) > 3

    with pytest.raises(LandmarksCancelledError):
        measure_landmarks(costmap, 8, 0.0, cancelled)
    assert len(asked) == 4  # the seed search and two landmarks ran; the fourth ask stopped it
    assert measure_landmarks(costmap, 2, 0.0, lambda: False).shape == (22 * 22, 2, 2)


@pytest.mark.parametrize("cost_weight", [0.0, 2.0])
def test_the_service_configuration_stays_optimal_round_blockers(cost_weight: float) -> None:
    """The planner service's configuration on a large map (``AUTO_LANDMARKS``, measured at the
    plans' cost weight), moved to blockers by ``with_costmap``: every cost the optimum."""
    rng = np.random.default_rng(11)
    inflation = InflationParams(robot_radius=0.0, inflation_radius=2.0, cost_scaling_factor=1.0)
    params = GlobalPlannerParams(cost_weight=cost_weight, landmarks=AUTO_LANDMARKS)
    for _ in range(4):
        grid = OccupancyGrid(np.where(rng.random((50, 60)) < 0.2, OCCUPIED, 0).astype(np.int8), 1.0)
        static = map_planner(inflate(grid, inflation), params)
        assert static.has_jump_table and static.landmarks.shape[1] == AUTO_LANDMARKS
        assert (static.landmarks.shape[2] == 1) == (cost_weight > 0.0)  # weighted distances
        for _ in range(3):
            blocked = inflate(_blocked(grid, rng, 30), inflation)
            moved = static.with_costmap(blocked)
            assert moved.landmarks is static.landmarks  # only blocked: the bounds still hold
            free = np.argwhere(blocked.traversable)
            for _ in range(6):
                a, b = free[rng.integers(len(free), size=2)]
                start, goal = (int(a[0]), int(a[1])), (int(b[0]), int(b[1]))
                plan = moved.plan(start, goal, cost_weight=cost_weight, algorithm=params.search)
                expected = oracle_cost(blocked, start, goal, cost_weight)
                if math.isinf(expected):
                    assert plan.status is PlanStatus.NO_VALID_PATH
                else:
                    assert plan.cost == pytest.approx(expected, abs=1e-9)
                    assert_valid_path(blocked, plan, start, cost_weight)
        freed = inflate(OccupancyGrid(np.zeros_like(grid.data), 1.0), inflation)
        rebuilt = static.with_costmap(freed)
        assert rebuilt.landmarks is not static.landmarks  # a cell freed: measured again
        plan = rebuilt.plan((0, 0), (49, 59), cost_weight=cost_weight, algorithm=params.search)
        assert plan.cost == pytest.approx(oracle_cost(freed, (0, 0), (49, 59), cost_weight))
