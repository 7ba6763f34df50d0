"""Moving AI benchmark: A* and JPS reproduce the oracle lengths of all five scenario sets.

A deterministic sample (every k-th scenario) keeps this fast; ``python -m bench.astar_bench
movingai`` runs every scenario.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from helpers.worlds import point_costmap

from zenav.mapio.movingai import load_movingai_map, load_scenarios
from zenav.planning.astar import Algorithm, PlanStatus
from zenav.planning.grid_planner import plan_cells
from zenav.planning.movingai_bench import length_tolerance, run_movingai, sample

# map name -> scenarios checked here (of 160, 320, 910, 1670 and 11960)
SETS = {
    "arena": 160,
    "den312d": 320,
    "Berlin_1_256": 300,
    "random512-10-0": 240,
    "maze512-1-0": 120,
}


def paths(shared_data: Path, name: str) -> tuple[Path, Path]:
    root = shared_data / "movingai"
    return root / "maps" / f"{name}.map", root / "scen" / f"{name}.map.scen"


@pytest.mark.parametrize("algorithm", ["astar", "jps"])
@pytest.mark.parametrize("name", list(SETS))
def test_sampled_scenarios_match_the_oracle(
    shared_data: Path, name: str, algorithm: Algorithm
) -> None:
    report = run_movingai(*paths(shared_data, name), limit=SETS[name], algorithm=algorithm)
    assert report.mismatches == ()
    assert report.checked >= SETS[name] // 2
    assert report.max_error <= 1e-3
    if name == "Berlin_1_256":  # printed with eight decimals: the strict 1e-4 applies
        assert report.max_error <= 1e-4


def test_scenario_xy_is_grid_row_y_col_x(shared_data: Path) -> None:
    """On the non-square den312d map, swapping x and y leaves the map or changes the length."""
    map_path, scen_path = paths(shared_data, "den312d")
    costmap = point_costmap(load_movingai_map(map_path))
    scenario = load_scenarios(scen_path)[-1]
    (sx, sy), (gx, gy) = scenario.start, scenario.goal
    plan = plan_cells(costmap, (sy, sx), (gy, gx))
    assert plan.ok and abs(plan.cost - scenario.optimal_length) <= length_tolerance(
        scenario.optimal_length
    )
    # Swapped, the goal (x 63, y 76) would be row 63, column 76: beyond the map's 65 columns.
    swapped = plan_cells(costmap, (sx, sy), (gx, gy))
    assert swapped.status is PlanStatus.GOAL_OUTSIDE_MAP


def test_length_tolerance_follows_the_printed_precision() -> None:
    assert length_tolerance(361.20815277) == 1e-4  # eight decimals
    assert length_tolerance(3.41421) == pytest.approx(1e-4, abs=1e-8)  # %g, unit 1e-5
    assert length_tolerance(668.087) == pytest.approx(1e-3, abs=1e-8)  # %g, unit 1e-3
    assert length_tolerance(4786.0) == pytest.approx(1e-2, abs=1e-8)


def test_sample_is_an_even_deterministic_spread() -> None:
    assert list(sample(10, None)) == list(range(10))
    assert list(sample(10, 20)) == list(range(10))
    assert list(sample(10, 4)) == [0, 3, 6, 9]


def test_mismatched_files_are_rejected(shared_data: Path) -> None:
    map_path, _ = paths(shared_data, "arena")
    _, scen_path = paths(shared_data, "den312d")
    with pytest.raises(ValueError, match="pair the scen file"):
        run_movingai(map_path, scen_path, limit=1)
