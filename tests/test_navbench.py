"""The batch benchmark's tables: outcome rates, medians, and the paired comparison."""

from __future__ import annotations

from typing import Any

import pytest

from zenav.choices import ScenarioKind
from zenav.experiments.navbench import BatchRow, paired, render, render_paired, spl, tabulate


def row(
    scenario: str, planner: str, outcome: str, length: float, time: float, route: float | None = 8.0
) -> BatchRow:
    summary: dict[str, Any] = {
        "route_length_m": route,
        "outcome": outcome,
        "path_length_m": length,
        "time_s": time,
        "collisions": int(outcome == "collision"),
        "min_clearance_m": 0.1,
        "control_step_ms_p50": 0.2,
    }
    kind = ScenarioKind.DYNAMIC if scenario.startswith("dyn") else ScenarioKind.STATIC
    return BatchRow(scenario, planner, kind, summary)


ROWS = [
    row("static_a", "hybrid", "reached", 10.0, 20.0),
    row("static_a", "dwa", "reached", 12.0, 30.0),
    row("static_b", "hybrid", "reached", 5.0, 10.0),
    row("static_b", "dwa", "timeout", 1.0, 99.0),  # not reached: left out of the pairs
    row("dyn_a", "hybrid", "collision", 3.0, 4.0),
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
