"""The batch benchmark's tables: outcome rates, medians, and the paired comparison."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml
from helpers.worlds import walled_room

from zenav.choices import ScenarioKind
from zenav.experiments.navbench import (
    BatchRow,
    paired,
    render,
    render_obstacles,
    render_paired,
    spl,
    tabulate,
)
from zenav.experiments.oracle import OracleStatus
from zenav.experiments.oracle_bench import OracleRow, against_oracle, render_oracle
from zenav.grid import OccupancyGrid
from zenav.mapio import save_map


def row(
    scenario: str,
    planner: str,
    outcome: str,
    length: float,
    time: float,
    route: float | None = 8.0,
    *,
    gap: float | None = None,
    at_rest: bool = False,
    family: str | None = None,
) -> BatchRow:
    """A run of ``scenario`` ("dyn..." has moving obstacles, ``gap`` the closest it came to one;
    a collision is with one of them, ``at_rest`` or not)."""
    dynamic = scenario.startswith("dyn")
    collided = outcome == "collision"
    summary: dict[str, Any] = {
        "route_length_m": route,
        "outcome": outcome,
        "path_length_m": length,
        "time_s": time,
        "collisions": int(collided),
        "min_clearance_m": 0.1,
        "control_step_ms_p50": 0.2,
        "min_obstacle_clearance_m": (gap if gap is not None else 0.3) if dynamic else None,
        "collision_moving": int(collided and not at_rest),
        "collision_at_rest": int(collided and at_rest),
    }
    kind = ScenarioKind.DYNAMIC if dynamic else ScenarioKind.STATIC
    return BatchRow(scenario, planner, kind, summary, family)


ROWS = [
    row("static_a", "hybrid", "reached", 10.0, 20.0),
    row("static_a", "dwa", "reached", 12.0, 30.0),
    row("static_b", "hybrid", "reached", 5.0, 10.0),
    row("static_b", "dwa", "timeout", 1.0, 99.0),  # not reached: left out of the pairs
    row("dyn_a", "hybrid", "collision", 3.0, 4.0, gap=-0.01),
    row("dyn_a", "dwa", "reached", 8.0, 16.0),
]


def test_rates_and_medians_per_planner_and_set() -> None:
    rows = tabulate(ROWS)
    # Planner by planner: all runs first, then each kind the runs have (none standing here).
    assert [(r["planner"], r["set"]) for r in rows] == [
        (planner, kind) for planner in ("hybrid", "dwa") for kind in ("all", "static", "dynamic")
    ]
    table = {(r["planner"], r["set"]): r for r in rows}
    assert table[("hybrid", "static")]["reached_rate"] == 1.0
    assert table[("hybrid", "dynamic")]["collision_rate"] == 1.0
    assert table[("dwa", "all")]["timeout_rate"] == pytest.approx(1 / 3)
    assert table[("dwa", "all")]["path_length_m_median"] == 10.0  # over its reached runs


def test_a_run_that_never_moved_leaves_the_clearance_median_alone() -> None:
    moved = row("static_a", "hybrid", "reached", 10.0, 20.0)
    unplanned = row("static_b", "hybrid", "no_path", 0.0, 0.0)
    unplanned.summary.update(min_clearance_m=math.inf, control_step_ms_p50=None)
    (everything, _) = tabulate([moved, unplanned])
    assert everything["min_clearance_m_median"] == 0.1 and everything["no_path_rate"] == 0.5


def test_paired_compares_only_scenarios_both_reached() -> None:
    table = {(r["other"], r["set"]): r for r in paired(ROWS, "hybrid")}
    static = table[("dwa", "static")]
    assert static["both_reached"] == 1
    assert static["reference_length_m_median"] == 10.0 and static["other_length_m_median"] == 12.0
    assert static["length_ratio_median"] == pytest.approx(10.0 / 12.0)
    assert static["time_ratio_median"] == pytest.approx(20.0 / 30.0)
    assert table[("dwa", "dynamic")]["both_reached"] == 0
    assert "| hybrid | dwa | static | 1 | 10.00 | 12.00 | 0.833 |" in render_paired(
        list(table.values())
    )


def test_spl_weights_success_by_the_route_over_the_driven_length() -> None:
    assert spl(row("s", "p", "reached", 10.0, 1.0, route=8.0).summary) == pytest.approx(0.8)
    # Stopping within the goal tolerance drives less than the route: capped at 1.
    assert spl(row("s", "p", "reached", 7.8, 1.0, route=8.0).summary) == 1.0
    assert spl(row("s", "p", "collision", 3.0, 1.0).summary) == 0.0
    assert spl(row("s", "p", "reached", 5.0, 1.0, route=None).summary) == 0.0
    table = {(r["planner"], r["set"]): r for r in tabulate(ROWS)}
    # hybrid: 8/10 and 8/8 reached, one collision; dwa: 8/12 and 8/8 reached, one timeout.
    assert table[("hybrid", "all")]["spl"] == pytest.approx((0.8 + 1.0 + 0.0) / 3)
    assert table[("dwa", "static")]["spl"] == pytest.approx((8.0 / 12.0 + 0.0) / 2)
    assert "| hybrid | static | 2 | 100.0 % | 0.0 % | 0.0 % | 0.0 % | 0.0 % | 0.900 |" in render(
        list(table.values())
    )


def test_contacts_and_clearance_to_obstacles_per_set() -> None:
    rows = [
        *ROWS,
        row("dyn_b", "hybrid", "collision", 3.0, 4.0, gap=-0.02, at_rest=True),
        row("dyn_c", "hybrid", "reached", 9.0, 12.0, gap=0.04),
        row("dyn_d", "hybrid", "reached", 9.0, 12.0, gap=0.2),
    ]
    table = {(r["planner"], r["set"]): r for r in tabulate(rows)}
    dynamic = table[("hybrid", "dynamic")]
    assert dynamic["collision_moving_rate"] == dynamic["collision_at_rest_rate"] == 0.25
    assert dynamic["obstacle_runs"] == 4 and dynamic["min_obstacle_clearance_m"] == -0.02
    assert dynamic["close_pass_rate"] == 0.75  # -0.01, -0.02 and 0.04 are under 0.05 m
    everything = table[("hybrid", "all")]  # the static runs met no obstacle: not in the share
    assert everything["obstacle_runs"] == 4 and everything["close_pass_rate"] == 0.75
    assert everything["collision_moving_rate"] == pytest.approx(1 / 6)
    static = table[("hybrid", "static")]
    assert static["min_obstacle_clearance_m"] is None and static["close_pass_rate"] is None
    text = render_obstacles(list(table.values()))
    assert "| hybrid | dynamic | 4 | 4 | 25.0 % | 25.0 % | -0.020 | 75.0 % |" in text
    assert "| hybrid | static |" not in text  # a set without obstacles has no row


def test_families_are_sets_of_their_own_beside_the_kinds_of_the_rest() -> None:
    rows = [
        *ROWS,
        row("dyn_x", "hybrid", "reached", 9.0, 12.0, family="crossing"),
        row("dyn_y", "hybrid", "reached", 9.0, 14.0, family="crossing"),
        row("static_z", "hybrid", "reached", 9.0, 14.0, family="forest"),
    ]
    table = tabulate(rows)
    assert [r["set"] for r in table if r["planner"] == "hybrid"] == [
        "all", "crossing", "forest", "static", "dynamic"
    ]  # fmt: skip
    crossing = next(r for r in table if r["set"] == "crossing")
    assert crossing["runs"] == 2 and crossing["time_s_median"] == 13.0
    # The committed set alone keeps its kind rows.
    assert [r["set"] for r in tabulate(ROWS) if r["planner"] == "hybrid"] == [
        "all", "static", "dynamic"
    ]  # fmt: skip


def oracle_row(scenario: str, arrival: float | None, family: str | None = None) -> OracleRow:
    status = OracleStatus.SOLVED if arrival is not None else OracleStatus.UNREACHABLE
    return OracleRow(scenario, ScenarioKind.DYNAMIC, family, status, arrival, 10, 20, 1.0)


def test_against_the_oracle_on_the_scenarios_both_finish() -> None:
    rows = [
        row("dyn_a", "hybrid", "reached", 9.0, 20.0, family="crossing"),
        row("dyn_b", "hybrid", "reached", 9.0, 30.0, family="crossing"),
        row("dyn_c", "hybrid", "timeout", 9.0, 90.0, family="crossing"),
        row("dyn_d", "hybrid", "reached", 9.0, 50.0, family="crossing"),
        row("dyn_a", "apf", "stuck", 1.0, 10.0, family="crossing"),
    ]
    oracle = [
        oracle_row("dyn_a", 10.0, "crossing"),
        oracle_row("dyn_b", 12.0, "crossing"),
        oracle_row("dyn_c", 11.0, "crossing"),
        oracle_row("dyn_d", None, "crossing"),  # the oracle finds no way: not compared
    ]
    table = {(r["planner"], r["set"]): r for r in against_oracle(rows, oracle)}
    hybrid = table[("hybrid", "crossing")]
    assert (hybrid["scenarios"], hybrid["oracle_solved"], hybrid["both_finished"]) == (4, 3, 2)
    assert hybrid["time_ratio_median"] == pytest.approx((2.0 + 2.5) / 2)
    assert hybrid["solved_not_reached"] == 1  # dyn_c: solved by the oracle, timed out
    apf = table[("apf", "crossing")]
    assert (apf["scenarios"], apf["both_finished"], apf["solved_not_reached"]) == (1, 0, 1)
    text = render_oracle(list(table.values()))
    assert "| hybrid | crossing | 4 | 3 | 0 | 2 | 25.00 | 11.00 | 2.250 | 1 |" in text


def test_bench_nav_json_carries_the_ground_truth_and_the_oracle(tmp_path: Path) -> None:
    # The real command on a corridor that a walker crosses, the hybrid and the oracle.
    grid = OccupancyGrid(walled_room(9.0, 3.0, 0.05, wall=0.1), 0.05)
    save_map(grid, tmp_path / "corridor.yaml")
    lane = [[4.5, 0.5], [4.5, 2.5]]
    walker = {"radius": 0.25, "speed": 0.4, "motion": "pingpong", "waypoints": lane}
    scenario = {
        "map": "corridor.yaml", "start": [1.0, 1.5, 0.0], "goal": [8.0, 1.5],
        "obstacles": [walker], "timeout": 60.0, "seed": 5, "family": "crossing",
    }  # fmt: skip
    path = tmp_path / "crossing.yaml"
    path.write_text(yaml.safe_dump(scenario), encoding="utf-8")
    index = tmp_path / "index.yaml"
    index.write_text(yaml.safe_dump({"scenarios": [{"file": "crossing.yaml"}]}), encoding="utf-8")
    zenav = str(Path(sys.executable).parent / "zenav")
    given = [str(tmp_path), str(path), str(index)]  # the set's folder, file and index: one run
    done = subprocess.run(
        [zenav, "bench", "nav", *given, "--jobs", "1", "--oracle-gap", "0.05", "--json"],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    (run,) = out["runs"]
    assert run["family"] == "crossing" and run["summary"]["outcome"] == "reached"
    assert run["summary"]["collision_moving"] == run["summary"]["collision_at_rest"] == 0
    assert run["summary"]["min_obstacle_clearance_m"] > 0.0
    (oracle,) = out["oracle"]
    assert oracle["status"] == "solved" and oracle["gap_m"] == 0.05
    assert (7.0 - 0.25) / 0.8 <= oracle["arrival_time_s"] <= run["summary"]["time_s"]
    sets = {r["set"]: r for r in out["against_oracle"]}
    assert sets["crossing"]["both_finished"] == 1 and sets["crossing"]["time_ratio_median"] >= 1.0
    assert [r["set"] for r in out["table"]] == ["all", "crossing"]
