"""Table I of the paper: traditional A* against the improved A* (heuristic, key nodes, arcs).

Every variant runs plain A* (not jump-point search), so expansions compare the heuristics.

Each variant runs the same global planner pipeline as ``zenav plan``; planning time is the median
of repeated runs in one process, so the variants are compared on the same machine state.
"""

from __future__ import annotations

import statistics
import time
from dataclasses import dataclass

from zenav.costmap import Costmap
from zenav.planning.astar import Heuristic
from zenav.planning.global_planner import TRADITIONAL, GlobalPlan, GlobalPlannerParams, plan_path
from zenav.tables import markdown_table

PAPER: dict[str, dict[str, float]] = {
    "traditional": {"length_m": 22.42, "time_s": 5.9, "expansions": 166},
    "improved": {"length_m": 21.56, "time_s": 5.5, "expansions": 59},
}
"""Table I as printed (the traditional path has turning points, the improved one none)."""

VARIANTS: dict[str, GlobalPlannerParams] = {
    "traditional": TRADITIONAL,
    "improved": GlobalPlannerParams(heuristic=Heuristic.OCTILE, algorithm="astar"),
    "paper-eq3": GlobalPlannerParams(heuristic=Heuristic.PAPER_EQ3, algorithm="astar"),
}
LABELS = {
    "traditional": "A* (Euclidean, raw cells)",
    "improved": "improved A* (octile, key nodes, arcs)",
    "paper-eq3": "A* with Eq. 3 as printed (key nodes, arcs)",
}


@dataclass(frozen=True)
class Row:
    """One Table I row as measured by zenav."""

    name: str
    plan: GlobalPlan
    search_ms: float
    total_ms: float

    @property
    def length_m(self) -> float:
        assert self.plan.route is not None
        return self.plan.route.length_m

    @property
    def expansions(self) -> int:
        return self.plan.grid_plan.expansions

    @property
    def turning_points(self) -> int:
        assert self.plan.route is not None
        return self.plan.route.turning_points


def measure(
    costmap: Costmap, start: tuple[float, float], goal: tuple[float, float], repeats: int = 25
) -> list[Row]:
    """Plan with every variant; times are medians over ``repeats`` runs, the variants interleaved,
    after one untimed run of each (the first plans load the kernels and build what later plans
    reuse, which would otherwise be counted against whichever variant runs first).

    ``search_ms`` is the A* search alone; ``total_ms`` adds key-node pruning and smoothing.
    """
    plans: dict[str, list[GlobalPlan]] = {name: [] for name in VARIANTS}
    totals: dict[str, list[float]] = {name: [] for name in VARIANTS}
    for params in VARIANTS.values():
        plan_path(costmap, start, goal, params)
    for _ in range(repeats):
        for name, params in VARIANTS.items():
            tick = time.perf_counter()
            plans[name].append(plan_path(costmap, start, goal, params))
            totals[name].append(1e3 * (time.perf_counter() - tick))
    rows = []
    for name, runs in plans.items():
        if not runs[0].ok:
            raise ValueError(f"{name}: {runs[0].grid_plan.message}")
        search_ms = statistics.median(p.grid_plan.plan_time_ms for p in runs)
        rows.append(Row(name, runs[0], search_ms, statistics.median(totals[name])))
    return rows


def _verdict(holds: bool) -> str:
    return "holds" if holds else "does not hold"


def _time_verdict(new_ms: float, old_ms: float, noise: float = 0.05) -> str:
    """Timing differences below ``noise`` (relative) are not evidence either way."""
    if abs(new_ms - old_ms) <= noise * old_ms:
        return "not measurable (within 5 %)"
    return _verdict(new_ms < old_ms)


def render(rows: list[Row]) -> str:
    """The markdown table in the style of Table I, then one sentence per claim of the paper."""
    by_name = {row.name: row for row in rows}
    old, new, eq3 = by_name["traditional"], by_name["improved"], by_name["paper-eq3"]
    columns = (
        "algorithm",
        "path length / m",
        "A* search / ms",
        "whole plan / ms",
        "expanded nodes",
        "turning points",
    )
    cells = [
        (
            LABELS[row.name],
            f"{row.length_m:.2f}",
            f"{row.search_ms:.3f}",
            f"{row.total_ms:.3f}",
            str(row.expansions),
            str(row.turning_points),
        )
        for row in rows
    ]
    lines = [markdown_table(columns, cells, "lrrrrr")]
    paper_old, paper_new = PAPER["traditional"], PAPER["improved"]
    shorter = 100.0 * (1.0 - new.length_m / old.length_m)
    fewer = 100.0 * (1.0 - new.expansions / old.expansions)
    faster = 100.0 * (1.0 - new.search_ms / old.search_ms)
    eq3_more = eq3.expansions >= old.expansions
    lines += [
        "",
        f"- Shorter path: {_verdict(new.length_m < old.length_m)} — measured {shorter:.1f} % "
        f"shorter ({old.length_m:.2f} -> {new.length_m:.2f} m); the paper claims "
        f"{100 * (1 - paper_new['length_m'] / paper_old['length_m']):.1f} % "
        f"({paper_old['length_m']} -> {paper_new['length_m']} m).",
        f"- Fewer expanded nodes: {_verdict(new.expansions < old.expansions)} — measured "
        f"{fewer:.1f} % fewer ({old.expansions} -> {new.expansions}) with the octile heuristic; "
        f"the paper claims {100 * (1 - paper_new['expansions'] / paper_old['expansions']):.1f} % "
        f"({paper_old['expansions']} -> {paper_new['expansions']}).",
        f"- Eq. 3 as printed is the improvement: {_verdict(not eq3_more)} — it expands "
        f"{eq3.expansions} nodes against Euclidean's {old.expansions}: it is admissible but weaker "
        "than the Euclidean distance (0.41 dy for dx = 0), so the octile distance must be what "
        "was meant.",
        f"- Less search time: {_time_verdict(new.search_ms, old.search_ms)} — measured "
        f"{faster:.1f} % "
        f"less ({old.search_ms:.3f} -> {new.search_ms:.3f} ms, medians); the paper claims "
        f"{100 * (1 - paper_new['time_s'] / paper_old['time_s']):.1f} % in MATLAB seconds. "
        f"Pruning and smoothing cost {new.total_ms - new.search_ms:.3f} ms more, so the whole "
        f"improved plan takes {new.total_ms:.3f} ms against {old.total_ms:.3f} ms.",
        f"- Turning points eliminated: {_verdict(new.turning_points == 0)} — {old.turning_points} "
        f"sharp turns on the raw A* path, {new.turning_points} after tangent-arc smoothing.",
    ]
    return "\n".join(lines)
