"""The global pipeline (A*, key nodes, smoothing) on the shipped office map."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.mapio import load_map
from zenav.planning.astar import PlanStatus
from zenav.planning.geometry import segment_free
from zenav.planning.global_planner import GlobalPlannerParams, plan_path

MAPS = Path(__file__).resolve().parents[1] / "maps"


@pytest.fixture(scope="module")
def office() -> Costmap:
    return inflate(load_map(MAPS / "office.yaml"), InflationParams())


def polyline_length(points: np.ndarray) -> float:
    return float(np.sum(np.hypot(*np.diff(points, axis=0).T)))


def free_points(costmap: Costmap, count: int, seed: int) -> list[tuple[float, float]]:
    """Seeded off-centre points in traversable cells (the office's free space is connected)."""
    rng = np.random.default_rng(seed)
    cells = np.argwhere(costmap.traversable)[rng.choice(int(costmap.traversable.sum()), count)]
    jitter = rng.uniform(-0.4, 0.4, (count, 2)) * costmap.grid.resolution
    return [tuple(p) for p in costmap.grid.cells_to_world(cells) + jitter]


@pytest.mark.parametrize("seed", range(6))
def test_route_is_free_exact_and_no_longer_than_its_key_nodes(office: Costmap, seed: int) -> None:
    start, goal = free_points(office, 2, seed)
    plan = plan_path(office, start, goal)
    assert plan.ok and plan.route is not None
    assert tuple(plan.path[0]) == start and tuple(plan.path[-1]) == goal
    pairs = zip(plan.key_nodes, plan.key_nodes[1:], strict=False)
    assert all(segment_free(office, a, b) for a, b in pairs)
    dense = plan.route.sample(office.grid.resolution / 4)
    assert office.free_at(dense).all()
    assert plan.route.length_m <= polyline_length(plan.key_nodes) + 1e-9
    assert plan.route.length_m <= plan.grid_plan.length_m + 1e-9
    assert plan.route.turning_points == 0
    assert plan.min_clearance_m >= office.params.robot_radius


def test_variants_keep_every_cell_when_asked(office: Costmap) -> None:
    raw = plan_path(
        office, (3.0, 1.2), (38.5, 28.5), GlobalPlannerParams(prune=False, smooth=False)
    )
    assert raw.ok and raw.route is not None
    assert len(raw.key_nodes) >= len(raw.grid_plan.cells)
    assert math.isinf(raw.route.max_curvature) and raw.route.turning_points > 0
    assert raw.route.length_m == pytest.approx(raw.grid_plan.length_m, abs=office.grid.resolution)


def test_failures_are_typed_and_empty(office: Costmap) -> None:
    outside = plan_path(office, (-5.0, 1.0), (38.5, 28.5))
    assert outside.status is PlanStatus.START_OUTSIDE_MAP and not outside.ok
    assert outside.route is None and len(outside.path) == 0
    assert outside.summary()["status"] == "start_outside_map"
    in_wall = plan_path(office, (3.0, 1.2), (0.0, 0.0))
    assert in_wall.status is PlanStatus.GOAL_OCCUPIED


def test_goal_tolerance_ends_at_the_adjusted_cell(office: Costmap) -> None:
    params = GlobalPlannerParams(goal_tolerance=0.5)
    plan = plan_path(office, (3.0, 1.2), (0.2, 0.2), params)
    assert plan.ok and plan.grid_plan.goal_adjusted
    assert math.dist(plan.goal, (0.2, 0.2)) <= 0.5
    assert tuple(plan.path[-1]) == plan.goal


def test_same_request_same_route(office: Costmap) -> None:
    a = plan_path(office, (3.0, 1.2), (38.5, 28.5))
    b = plan_path(office, (3.0, 1.2), (38.5, 28.5))
    assert np.array_equal(a.path, b.path) and np.array_equal(a.key_nodes, b.key_nodes)
