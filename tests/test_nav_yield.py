"""What moving obstacles cost in path length: the obstacle-free replay and the table."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from bench.nav_yield import YieldRun, _run, render, tabulate, trajectory_gap
from zenav.local.apf_params import ApfParams
from zenav.sim.obstacles import Motion, MovingObstacle

PAPER = Path(__file__).resolve().parents[1] / "scenarios" / "paper"


def test_trajectory_gap_replays_the_obstacles_at_the_trajectory_times() -> None:
    # A disc of 0.3 m crossing y = 1 at 1 m/s from x = 0, a robot disc of 0.2 m standing at
    # (2, 0): nearest at t = 2 s, 1 m centre to centre, so 0.5 m surface to surface.
    walker = MovingObstacle(0.3, ((0.0, 1.0), (10.0, 1.0)), speed=1.0, motion=Motion.PINGPONG)
    standing = np.array([[0.1 * k, 2.0, 0.0, 0.0] for k in range(31)])
    assert trajectory_gap(standing, (walker,), 0.2) == pytest.approx(0.5)
    # Driving into its way instead: an overlap, negative.
    crossing = np.array([[0.1 * k, 2.0, 0.1 * k - 1.0, math.pi / 2] for k in range(31)])
    assert trajectory_gap(crossing, (walker,), 0.2) < 0.0
    assert trajectory_gap(standing, (), 0.2) == math.inf


def run(scenario: str, planner: str, length: float, free: float, gap: float) -> YieldRun:
    return YieldRun(scenario, planner, True, length, True, free, gap)


def test_the_table_separates_following_from_giving_way() -> None:
    runs = [
        run("a", "hybrid", 11.0, 10.0, -0.2),  # met the obstacle, went round: 10 % longer
        run("a", "dwa", 10.0, 10.0, 0.4),  # never met it at its pace
        run("b", "hybrid", 20.0, 20.0, 0.5),
        run("b", "dwa", 20.0, 19.0, -0.1),  # met it, waited: length of its own free run + 1 m
        run("c", "hybrid", 5.0, 5.0, 1.0),
        YieldRun("c", "dwa", False, 3.0, True, 5.0, 1.0),  # not reached: c is left out
    ]
    table = {r["planner"]: r for r in tabulate(runs, "hybrid")}
    assert table["hybrid"]["both_reached"] == table["dwa"]["both_reached"] == 2
    assert table["hybrid"]["length_ratio"] == 1.0
    assert table["dwa"]["length_ratio"] == pytest.approx((1.1 + 1.0) / 2)
    assert table["dwa"]["free_length_ratio"] == pytest.approx((1.0 + 20.0 / 19.0) / 2)
    assert table["hybrid"]["yield_cost"] == pytest.approx(1.05)
    assert table["dwa"]["yield_cost"] == pytest.approx((1.0 + 20.0 / 19.0) / 2)
    assert table["hybrid"]["met_share"] == table["dwa"]["met_share"] == 0.5
    assert "| dwa | 2 | 1.050 |" in render(list(table.values()), "hybrid")


def test_a_dynamic_scenario_run_with_and_without_its_obstacles() -> None:
    result = _run((str(PAPER / "fig10a_dynamic.yaml"), "hybrid"))
    assert result.reached and result.free_reached
    # Fig. 10(a)'s obstacle crosses the route: replayed against it, the obstacle-free run
    # passes it closer than the evasion gap the hybrid keeps. The hybrid gives way to it on
    # its course, waiting rather than going round: it costs time, not length.
    assert math.isfinite(result.free_gap_m) and result.free_gap_m < ApfParams().evasion.evasion_gap
    assert result.length_m == pytest.approx(result.free_length_m, rel=0.01)
