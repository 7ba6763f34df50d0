"""Batch navigation benchmark: many scenarios, several planners, one table of rates and medians."""

from __future__ import annotations

import statistics
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from zenav.choices import ScenarioKind
from zenav.navigation.outcome import Outcome
from zenav.sim.runner import PlannerName, RunSettings, run
from zenav.sim.scenario import load_scenario
from zenav.tables import markdown_table

J = TypeVar("J")
R = TypeVar("R")


@dataclass(frozen=True)
class BatchRow:
    """One scenario run, without its trajectory (small enough to ship between processes)."""

    scenario: str
    planner: str
    kind: ScenarioKind
    summary: dict[str, Any]


def _run_one(job: tuple[str, str]) -> BatchRow:
    path, planner = job
    scenario = load_scenario(path)
    result = run(scenario, RunSettings(planner=PlannerName(planner), record_trajectory=False))
    return BatchRow(str(path), planner, scenario.kind, result.summary(trajectory=False))


def map_jobs(
    function: Callable[[J], R],
    work: Sequence[J],
    *,
    jobs: int = 1,
    progress: Callable[[R], None] | None = None,
) -> list[R]:
    """``function`` over ``work`` in order, in ``jobs`` worker processes (``function`` must be a
    module-level function and the jobs picklable); ``progress`` sees each result as it comes."""
    out: list[R] = []
    results: Iterable[R]
    if jobs > 1:
        pool = ProcessPoolExecutor(max_workers=jobs)
        results = pool.map(function, work)
    else:
        pool, results = None, map(function, work)
    try:
        for result in results:
            out.append(result)
            if progress is not None:
                progress(result)
    finally:
        if pool is not None:
            pool.shutdown()
    return out


def run_batch(
    scenarios: Sequence[Path],
    planners: Sequence[PlannerName],
    *,
    jobs: int = 1,
    progress: Callable[[BatchRow], None] | None = None,
) -> list[BatchRow]:
    """Run every planner on every scenario; ``jobs`` worker processes (each run is independent)."""
    work = [(str(path), planner.value) for planner in planners for path in scenarios]
    return map_jobs(_run_one, work, jobs=jobs, progress=progress)


def median(values: list[float]) -> float:
    """The median, ``nan`` for no values (a planner that reached nothing has no median)."""
    return statistics.median(values) if values else float("nan")


def _sets(rows: Sequence[BatchRow]) -> list[str]:
    """``all``, then each kind of scenario the rows hold, in :class:`ScenarioKind` order."""
    return ["all", *(str(kind) for kind in ScenarioKind if any(r.kind == kind for r in rows))]


def spl(summary: dict[str, Any]) -> float:
    """One run's success weighted by path length (Anderson et al. 2018, "On Evaluation of
    Embodied Navigation Agents"): ``l / max(p, l)`` if reached, else 0, ``l`` the planned
    start-to-goal route's length and ``p`` the driven one. Their mean scores success and
    length together, over every run: a detour costs a little, a failure all."""
    route = summary["route_length_m"]  # None: no route was planned
    if summary["outcome"] != Outcome.REACHED or not route:
        return 0.0
    return float(route / max(summary["path_length_m"], route))


def tabulate(rows: Sequence[BatchRow]) -> list[dict[str, Any]]:
    """Per planner (all runs, then by :class:`ScenarioKind`): outcome rates, SPL (the mean of
    :func:`spl`) and medians over reached runs."""
    table = []
    groups: dict[tuple[str, str], list[BatchRow]] = {}
    for row in rows:
        for key in ((row.planner, "all"), (row.planner, str(row.kind))):
            groups.setdefault(key, []).append(row)
    planners = list(dict.fromkeys(row.planner for row in rows))
    order = [(planner, kind) for planner in planners for kind in _sets(rows)]
    for planner, kind in (key for key in order if key in groups):
        members = groups[(planner, kind)]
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
                "spl": statistics.fmean(spl(m.summary) for m in members),
                "time_s_median": median([s["time_s"] for s in reached]),
                "path_length_m_median": median([s["path_length_m"] for s in reached]),
                "min_clearance_m_median": median([m.summary["min_clearance_m"] for m in members]),
                "control_step_ms_p50": median([m.summary["control_step_ms_p50"] for m in members]),
            }
        )
    return table


def paired(rows: Sequence[BatchRow], reference: str) -> list[dict[str, Any]]:
    """``reference`` against each other planner on the scenarios both reached, per set: medians
    of length and time, and of the per-scenario ratio reference / other (below 1: shorter,
    faster). A planner's own medians cover different scenarios; these compare like with like."""
    runs = {(row.planner, row.scenario): row for row in rows}
    others = sorted({row.planner for row in rows} - {reference})
    table = []
    for other in others:
        for kind in _sets(rows):
            pairs = [
                (runs[(reference, row.scenario)].summary, row.summary)
                for row in rows
                if row.planner == other
                and kind in ("all", row.kind)
                and (reference, row.scenario) in runs
                and row.summary["outcome"] == Outcome.REACHED
                and runs[(reference, row.scenario)].summary["outcome"] == Outcome.REACHED
            ]
            ratio = {
                key: median([a[key] / b[key] for a, b in pairs if b[key] > 0.0])
                for key in ("path_length_m", "time_s")
            }
            table.append(
                {
                    "reference": reference,
                    "other": other,
                    "set": kind,
                    "both_reached": len(pairs),
                    "reference_length_m_median": median([a["path_length_m"] for a, _ in pairs]),
                    "other_length_m_median": median([b["path_length_m"] for _, b in pairs]),
                    "length_ratio_median": ratio["path_length_m"],
                    "reference_time_s_median": median([a["time_s"] for a, _ in pairs]),
                    "other_time_s_median": median([b["time_s"] for _, b in pairs]),
                    "time_ratio_median": ratio["time_s"],
                }
            )
    return table


def render_paired(table: Sequence[dict[str, Any]]) -> str:
    """The :func:`paired` table as markdown."""
    columns = (
        "planner",
        "against",
        "set",
        "both reached",
        "length / m",
        "its length / m",
        "length ratio",
        "time / s",
        "its time / s",
        "time ratio",
    )
    rows = [
        (
            str(r["reference"]),
            str(r["other"]),
            str(r["set"]),
            str(r["both_reached"]),
            f"{r['reference_length_m_median']:.2f}",
            f"{r['other_length_m_median']:.2f}",
            f"{r['length_ratio_median']:.3f}",
            f"{r['reference_time_s_median']:.2f}",
            f"{r['other_time_s_median']:.2f}",
            f"{r['time_ratio_median']:.3f}",
        )
        for r in table
    ]
    return markdown_table(columns, rows, "lllrrrrrrr")


def render(table: Sequence[dict[str, Any]]) -> str:
    """The batch table as markdown (rates in %, medians over reached runs)."""
    columns = (
        "planner",
        "set",
        "runs",
        "reached",
        "collision",
        "timeout",
        "stuck",
        "no_path",
        "SPL",
        "time / s",
        "length / m",
        "min clearance / m",
        "step p50 / ms",
    )
    rates = ("reached_rate", "collision_rate", "timeout_rate", "stuck_rate", "no_path_rate")
    rows = [
        (
            str(r["planner"]),
            str(r["set"]),
            str(r["runs"]),
            *(f"{100 * r[rate]:.1f} %" for rate in rates),
            f"{r['spl']:.3f}",
            f"{r['time_s_median']:.2f}",
            f"{r['path_length_m_median']:.2f}",
            f"{r['min_clearance_m_median']:.3f}",
            f"{r['control_step_ms_p50']:.3f}",
        )
        for r in table
    ]
    return markdown_table(columns, rows, "llrrrrrrrrrrr")
