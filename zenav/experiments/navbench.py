"""Batch navigation benchmark: many scenarios, several planners, one table of rates and medians.

A run belongs to the set ``all`` and to its scenario's family, or, outside every family (the
generated set), to its :class:`ScenarioKind`. Contacts and clearance to obstacles are the
simulator's ground truth (:class:`zenav.sim.runner.RunResult`).
"""

from __future__ import annotations

import math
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


CLOSE_PASS_M = 0.05
"""A run "comes close" when the robot disc came within this of an obstacle disc (m)."""


@dataclass(frozen=True)
class BatchRow:
    """One scenario run, without its trajectory (small enough to ship between processes)."""

    scenario: str
    planner: str
    kind: ScenarioKind
    summary: dict[str, Any]
    family: str | None = None

    @property
    def set(self) -> str:
        """The set it is tabulated in beside ``all``: its family, else its kind."""
        return self.family or str(self.kind)


def _run_one(job: tuple[str, str]) -> BatchRow:
    path, planner = job
    scenario = load_scenario(path)
    result = run(scenario, RunSettings(planner=PlannerName(planner), record_trajectory=False))
    summary = result.summary(trajectory=False)
    return BatchRow(str(path), planner, scenario.kind, summary, scenario.family)


def map_jobs(
    function: Callable[[J], R],
    work: Sequence[J],
    *,
    jobs: int = 1,
    progress: Callable[[R], None] | None = None,
) -> list[R]:
    """``function`` over ``work`` in order, in ``jobs`` worker processes (``function`` must be a
    module-level function, or a partial of one, and the jobs picklable); ``progress`` sees each
    result as it comes."""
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


def sets(rows: Sequence[Any]) -> list[str]:
    """``all``, then the families the rows hold (by name), then the kinds of those in no
    family (in :class:`ScenarioKind` order)."""
    families = sorted({r.family for r in rows if r.family})
    kinds = [str(k) for k in ScenarioKind if any(not r.family and r.kind == k for r in rows)]
    return ["all", *families, *kinds]


def spl(summary: dict[str, Any]) -> float:
    """One run's success weighted by path length (Anderson et al. 2018, "On Evaluation of
    Embodied Navigation Agents"): ``l / max(p, l)`` if reached, else 0, ``l`` the planned
    start-to-goal route's length and ``p`` the driven one (1 for a goal reached where it
    starts: no route, no detour). Their mean scores success and length together, over every run:
    a detour costs a little, a failure all."""
    route = summary["route_length_m"]  # None: no route was planned
    if summary["outcome"] != Outcome.REACHED or route is None:
        return 0.0
    driven = summary["path_length_m"]
    return float(route / max(driven, route)) if max(driven, route) > 0.0 else 1.0


def tabulate(rows: Sequence[BatchRow]) -> list[dict[str, Any]]:
    """Per planner (all runs, then by family or :class:`ScenarioKind`): outcome rates, SPL (the
    mean of :func:`spl`), medians over reached runs (the clearance's over the runs that moved),
    and the contacts with obstacles (rates of
    runs with one while moving, at rest) and clearance to them over the runs that met any: the
    least, and the share that came within :data:`CLOSE_PASS_M` (None without such runs)."""
    table = []
    groups: dict[tuple[str, str], list[BatchRow]] = {}
    for row in rows:
        for key in ((row.planner, "all"), (row.planner, row.set)):
            groups.setdefault(key, []).append(row)
    planners = list(dict.fromkeys(row.planner for row in rows))
    order = [(planner, kind) for planner in planners for kind in sets(rows)]
    for planner, kind in (key for key in order if key in groups):
        members = groups[(planner, kind)]
        outcomes = [m.summary["outcome"] for m in members]
        reached = [m.summary for m in members if m.summary["outcome"] == Outcome.REACHED]
        gaps = [
            m.summary["min_obstacle_clearance_m"]
            for m in members
            if m.summary["min_obstacle_clearance_m"] is not None
        ]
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
                "min_clearance_m_median": median(
                    [c for m in members if (c := m.summary["min_clearance_m"]) < math.inf]
                ),  # a run that found no path never moved: its clearance is inf
                "control_step_ms_p50": median(
                    [p for m in members if (p := m.summary["control_step_ms_p50"]) is not None]
                ),  # a run that found no path ran no cycle
                **{
                    f"{key}_rate": sum(m.summary[key] > 0 for m in members) / n
                    for key in ("collision_moving", "collision_at_rest")
                },
                "obstacle_runs": len(gaps),
                "min_obstacle_clearance_m": min(gaps, default=None),
                "close_pass_rate": (
                    sum(gap < CLOSE_PASS_M for gap in gaps) / len(gaps) if gaps else None
                ),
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
        for kind in sets(rows):
            pairs = [
                (runs[(reference, row.scenario)].summary, row.summary)
                for row in rows
                if row.planner == other
                and kind in ("all", row.set)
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


def render_obstacles(table: Sequence[dict[str, Any]]) -> str:
    """The :func:`tabulate` rows of sets that met obstacles, as markdown: contact rates over
    every run (in %), the least clearance to an obstacle and the share of the runs with
    obstacles that came within :data:`CLOSE_PASS_M`."""
    columns = (
        "planner",
        "set",
        "runs",
        "with obstacles",
        "contact moving",
        "contact at rest",
        "min obstacle clearance / m",
        "within 0.05 m",
    )
    rows = [
        (
            str(r["planner"]),
            str(r["set"]),
            str(r["runs"]),
            str(r["obstacle_runs"]),
            f"{100 * r['collision_moving_rate']:.1f} %",
            f"{100 * r['collision_at_rest_rate']:.1f} %",
            f"{r['min_obstacle_clearance_m']:.3f}",
            f"{100 * r['close_pass_rate']:.1f} %",
        )
        for r in table
        if r["obstacle_runs"]
    ]
    return markdown_table(columns, rows, "llrrrrrr")
