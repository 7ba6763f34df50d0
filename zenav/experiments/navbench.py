"""Batch navigation benchmark: many scenarios, several planners, one table of rates and medians."""

from __future__ import annotations

import statistics
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from zenav.navigation.outcome import Outcome
from zenav.sim.runner import PlannerName, RunSettings, run
from zenav.sim.scenario import load_scenario


@dataclass(frozen=True)
class BatchRow:
    """One scenario run, without its trajectory (small enough to ship between processes)."""

    scenario: str
    planner: str
    dynamic: bool
    summary: dict[str, Any]


def _run_one(job: tuple[str, str]) -> BatchRow:
    path, planner = job
    scenario = load_scenario(path)
    result = run(scenario, RunSettings(planner=PlannerName(planner), record_trajectory=False))
    return BatchRow(str(path), planner, bool(scenario.obstacles), result.summary(trajectory=False))


def run_batch(
    scenarios: Sequence[Path],
    planners: Sequence[PlannerName],
    *,
    jobs: int = 1,
    progress: Callable[[BatchRow], None] | None = None,
) -> list[BatchRow]:
    """Run every planner on every scenario; ``jobs`` worker processes (each run is independent)."""
    work = [(str(path), planner.value) for planner in planners for path in scenarios]
    rows: list[BatchRow] = []
    results: Iterable[BatchRow]
    if jobs > 1:
        pool = ProcessPoolExecutor(max_workers=jobs)
        results = pool.map(_run_one, work)
    else:
        pool, results = None, map(_run_one, work)
    try:
        for row in results:
            rows.append(row)
            if progress is not None:
                progress(row)
    finally:
        if pool is not None:
            pool.shutdown()
    return rows


def _median(values: list[float]) -> float:
    return statistics.median(values) if values else float("nan")


def tabulate(rows: Sequence[BatchRow]) -> list[dict[str, Any]]:
    """Per planner (and static/dynamic split): outcome rates and medians over reached runs."""
    table = []
    groups: dict[tuple[str, str], list[BatchRow]] = {}
    for row in rows:
        kind = "dynamic" if row.dynamic else "static"
        for key in ((row.planner, "all"), (row.planner, kind)):
            groups.setdefault(key, []).append(row)
    for (planner, kind), members in groups.items():
        outcomes = [m.summary["outcome"] for m in members]
        reached = [m.summary for m in members if m.summary["outcome"] == Outcome.REACHED]
        n = len(members)
        table.append(
            {
                "planner": planner,
                "set": kind,
                "runs": n,
                **{f"{o.value}_rate": outcomes.count(o.value) / n for o in Outcome},
                "collisions": sum(m.summary["collisions"] for m in members),
                "time_s_median": _median([s["time_s"] for s in reached]),
                "path_length_m_median": _median([s["path_length_m"] for s in reached]),
                "min_clearance_m_median": _median([m.summary["min_clearance_m"] for m in members]),
                "control_step_ms_p50": _median([m.summary["control_step_ms_p50"] for m in members]),
            }
        )
    return table


def render(table: Sequence[dict[str, Any]]) -> str:
    """The batch table as markdown (rates in %, medians over reached runs)."""
    lines = [
        "| planner | set | runs | reached | collision | timeout | stuck | no_path | time / s "
        "| length / m | min clearance / m | step p50 / ms |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in table:
        lines.append(
            f"| {r['planner']} | {r['set']} | {r['runs']} | {100 * r['reached_rate']:.1f} % "
            f"| {100 * r['collision_rate']:.1f} % | {100 * r['timeout_rate']:.1f} % "
            f"| {100 * r['stuck_rate']:.1f} % | {100 * r['no_path_rate']:.1f} % "
            f"| {r['time_s_median']:.2f} | {r['path_length_m_median']:.2f} "
            f"| {r['min_clearance_m_median']:.3f} | {r['control_step_ms_p50']:.3f} |"
        )
    return "\n".join(lines)
