"""The paper experiment's claim lines: measured only where both runs reached, signed as printed."""

from __future__ import annotations

import numpy as np

from zenav.choices import PlannerName, SimMode
from zenav.experiments.paper import _versus
from zenav.navigation.outcome import Outcome
from zenav.sim.runner import RunResult


def result(planner: PlannerName, outcome: Outcome, length: float, time: float) -> RunResult:
    """A run's result with the figures a claim compares (the rest empty)."""
    return RunResult(
        scenario="room", planner=planner, mode=SimMode.KINEMATIC, outcome=outcome, time_s=time,
        path_length_m=length, cycles=round(10 * time), min_clearance_m=0.1, collisions=0,
        contact=None, plan_time_ms=0.0, control_step_ms=np.empty(0), replans=0, skips=0,
        escalations=0, velocity_error_median=None, trajectory=np.empty((0, 4)),
        global_path=np.empty((0, 2)), route_length_m=length, obstacle_tracks=np.empty((0, 0, 2)),
        obstacle_radii=np.empty(0),
    )  # fmt: skip


def test_a_shorter_run_holds_and_its_change_is_negative_as_the_paper_prints_it() -> None:
    old = result(PlannerName.ASTAR_DWA, Outcome.REACHED, 3.66, 54.42)
    new = result(PlannerName.HYBRID, Outcome.REACHED, 3.24, 48.36)
    claim = _versus("shorter", old, new, "path_length_m", "3.66 -> 3.24 m (-10.3 %)")
    assert claim.holds and claim.measured == "3.66 -> 3.24 m (-11.5 %)"
    slower = _versus("faster", new, old, "time_s", "-")
    assert not slower.holds and slower.measured == "48.36 -> 54.42 s (+12.5 %)"
    assert _versus("fewer", old, new, "cycles", "-").measured == "544 -> 484 cycles (-11.0 %)"


def test_a_run_that_did_not_arrive_makes_the_claim_unmeasurable_not_true() -> None:
    old = result(PlannerName.ASTAR_DWA, Outcome.TIMEOUT, 1.75, 120.0)  # stood still: "short"
    new = result(PlannerName.HYBRID, Outcome.REACHED, 3.64, 19.0)
    claim = _versus("shorter", old, new, "path_length_m", "-")
    assert not claim.holds
    assert claim.measured == "not both reached (reached: hybrid)"
    neither = _versus("shorter", old, old, "path_length_m", "-")
    assert neither.measured == "not both reached (reached: none)"
