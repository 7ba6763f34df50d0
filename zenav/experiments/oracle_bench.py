"""The navigation benchmark against the space-time oracle (:mod:`zenav.experiments.oracle`): per
scenario its earliest arrival, per planner and set the planner's time over the oracle's on the
scenarios both finish, and the scenarios the oracle solves that the planner does not reach."""

from __future__ import annotations

import functools
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from zenav.choices import ScenarioKind
from zenav.experiments.navbench import BatchRow, map_jobs, median, sets
from zenav.experiments.oracle import OracleParams, OracleStatus, scenario_oracle
from zenav.navigation.outcome import Outcome
from zenav.sim.scenario import load_scenario
from zenav.tables import markdown_table


@dataclass(frozen=True)
class OracleRow:
    """The oracle's answer for one scenario, keeping ``gap_m`` to moving obstacles; ``solve_ms``
    is its wall time, reported only."""

    scenario: str
    kind: ScenarioKind
    family: str | None
    status: OracleStatus
    arrival_time_s: float | None  # None unless solved
    expansions: int
    states: int
    solve_ms: float
    gap_m: float = 0.0


def _oracle_one(path: str, gap: float = 0.0) -> OracleRow:
    scenario = load_scenario(path)
    tick = time.perf_counter()
    result = scenario_oracle(scenario, OracleParams(gap=gap))
    ms = 1e3 * (time.perf_counter() - tick)
    arrival = result.arrival_time_s if result.solved else None
    return OracleRow(
        path, scenario.kind, scenario.family, result.status, arrival, result.expansions,
        result.states, ms, gap,
    )  # fmt: skip


def run_oracles(
    scenarios: Sequence[Path],
    *,
    jobs: int = 1,
    gap: float = 0.0,
    progress: Callable[[OracleRow], None] | None = None,
) -> list[OracleRow]:
    """The oracle, keeping ``gap`` (m) to moving obstacles, on every scenario, in ``jobs`` worker
    processes."""
    one = functools.partial(_oracle_one, gap=gap)
    return map_jobs(one, [str(p) for p in scenarios], jobs=jobs, progress=progress)


def against_oracle(rows: Sequence[BatchRow], oracle: Sequence[OracleRow]) -> list[dict[str, Any]]:
    """Per planner and set, over the scenarios the oracle was asked: how many it solved, the
    median of the planner's time over the oracle's on the ones both finish (the planner
    reached, the oracle solved), and how many it solved that the planner did not reach."""
    answers = {o.scenario: o for o in oracle}
    asked = [row for row in rows if row.scenario in answers]
    planners = list(dict.fromkeys(row.planner for row in asked))
    table = []
    for planner in planners:
        for name in sets(asked):
            members = [row for row in asked if row.planner == planner and name in ("all", row.set)]
            arrivals = {row.scenario: answers[row.scenario].arrival_time_s for row in members}
            solved = [row for row in members if arrivals[row.scenario] is not None]
            times = [
                (float(row.summary["time_s"]), float(arrival))
                for row in solved
                if row.summary["outcome"] == Outcome.REACHED
                and (arrival := arrivals[row.scenario]) is not None
            ]
            table.append(
                {
                    "planner": planner,
                    "set": name,
                    "scenarios": len(members),
                    "oracle_solved": len(solved),
                    "oracle_undecided": sum(
                        answers[row.scenario].status is OracleStatus.UNDECIDED for row in members
                    ),
                    "both_finished": len(times),
                    "time_s_median": median([t for t, _ in times]),
                    "oracle_time_s_median": median([o for _, o in times]),
                    "time_ratio_median": median([t / o for t, o in times if o]),
                    "solved_not_reached": len(solved) - len(times),
                }
            )
    return table


def render_oracle(table: Sequence[dict[str, Any]]) -> str:
    """The :func:`against_oracle` table as markdown."""
    columns = (
        "planner",
        "set",
        "scenarios",
        "oracle solved",
        "undecided",
        "both finished",
        "time / s",
        "oracle time / s",
        "time ratio",
        "solved, not reached",
    )
    rows = [
        (
            str(r["planner"]),
            str(r["set"]),
            str(r["scenarios"]),
            str(r["oracle_solved"]),
            str(r["oracle_undecided"]),
            str(r["both_finished"]),
            f"{r['time_s_median']:.2f}",
            f"{r['oracle_time_s_median']:.2f}",
            f"{r['time_ratio_median']:.3f}",
            str(r["solved_not_reached"]),
        )
        for r in table
    ]
    return markdown_table(columns, rows, "llrrrrrrrr")
