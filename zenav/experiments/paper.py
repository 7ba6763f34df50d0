"""Tables I-IV of the paper, rebuilt on zenav's shipped maps and scenarios.

Every figure comes from one run of the same code paths as ``zenav plan`` and ``zenav sim``;
where the paper's claim does not hold, the line says so with the measured figure. The paper's
times are MATLAB wall-clock seconds; zenav's run times are simulated seconds (Tables II-IV) or
median planning milliseconds (Table I), so only directions and ratios are compared.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from zenav.costmap import InflationParams, inflate
from zenav.experiments import table1
from zenav.mapio import load_map
from zenav.navigation.outcome import Outcome
from zenav.planning.global_planner import TRADITIONAL, plan_path
from zenav.shipped import maps_folder, scenarios_folder
from zenav.sim.runner import PlannerName, RunResult, RunSettings, run
from zenav.sim.scenario import SimMode, load_scenario
from zenav.tables import markdown_table

SCENARIOS = scenarios_folder() / "paper"
GRID30 = maps_folder() / "grid30.yaml"
GRID30_ROUTE = ((1.5, 1.5), (28.5, 28.5))


@dataclass(frozen=True)
class Claim:
    """One claim of the paper and whether zenav's measurement supports it."""

    text: str
    holds: bool
    measured: str
    claimed: str

    def render(self) -> str:
        verdict = "holds" if self.holds else "does not hold"
        return f"- {self.text}: **{verdict}** — measured {self.measured}; paper: {self.claimed}."


def _run(name: str, planner: PlannerName, mode: SimMode | None = None) -> RunResult:
    return run(load_scenario(SCENARIOS / name), RunSettings(planner=planner, mode=mode))


def _length(result: RunResult) -> str:
    return f"{result.path_length_m:.2f}" if result.outcome is Outcome.REACHED else "∞"


def _time(result: RunResult) -> str:
    """Time to the goal: infinite for a run that never got there."""
    return f"{result.time_s:.2f}" if result.outcome is Outcome.REACHED else "∞"


RUN_COLUMNS = ("outcome", "path length / m", "time / s")
"""The columns of :func:`_row` after the label."""


def _row(label: str, result: RunResult, *extra: str) -> tuple[str, ...]:
    """A table row of one run: ``label``, the :data:`RUN_COLUMNS`, then the ``extra`` cells."""
    return (label, result.outcome.value, _length(result), _time(result), *extra)


def _change(new: float, old: float) -> str:
    """The relative change from ``old`` to ``new`` as the paper prints it: "-10.3 %" is less."""
    return f"{100.0 * (new / old - 1.0):+.1f} %" if old else "nan"


UNITS = {"path_length_m": ("m", ".2f"), "time_s": ("s", ".2f"), "cycles": ("cycles", "d")}
"""The unit and format of each run figure a claim compares."""


def _versus(text: str, old: RunResult, new: RunResult, what: str, claimed: str) -> Claim:
    """The claim that ``new`` has the smaller ``what`` (a key of :data:`UNITS`) than ``old``:
    measurable only if both reached the goal."""
    if not (old.outcome is Outcome.REACHED and new.outcome is Outcome.REACHED):
        reached = ", ".join(r.planner.value for r in (old, new) if r.outcome is Outcome.REACHED)
        return Claim(text, False, f"not both reached (reached: {reached or 'none'})", claimed)
    unit, spec = UNITS[what]
    a, b = getattr(old, what), getattr(new, what)
    measured = f"{a:{spec}} -> {b:{spec}} {unit} ({_change(b, a)})"
    return Claim(text, b < a, measured, claimed)


ABLATION = "no claim, improved A* + DWA follows the hybrid's route"


def table_i(repeats: int = 25) -> str:
    """Table I on the 30 x 30 m grid (see :mod:`zenav.experiments.table1`)."""
    costmap = inflate(load_map(GRID30), InflationParams(robot_radius=0.0, inflation_radius=0.0))
    rows = table1.measure(costmap, *GRID30_ROUTE, repeats=repeats)
    return "### Table I: A* against improved A*\n\n" + table1.render(rows)


def table_ii() -> str:
    """Table II: APF against IAPF in the paper's fixed-step mode (cycles), static and complex."""
    rows = []
    runs = {}
    for experiment, name in (
        ("path planning", "table2_static.yaml"),
        ("complex obstacles", "complex_obstacle.yaml"),
    ):
        for planner in (PlannerName.APF, PlannerName.IAPF):
            result = _run(name, planner, SimMode.GEOMETRIC)
            runs[experiment, planner] = result
            cycles = str(result.cycles) if result.outcome is Outcome.REACHED else "∞"
            rows.append(_row(f"{experiment}: {planner.value}", result, cycles))
    apf, iapf = runs["path planning", PlannerName.APF], runs["path planning", PlannerName.IAPF]
    c_apf = runs["complex obstacles", PlannerName.APF]
    c_iapf = runs["complex obstacles", PlannerName.IAPF]
    claims = [
        _versus(
            "IAPF's path is shorter than APF's (static)",
            apf,
            iapf,
            "path_length_m",
            "49.97 -> 48.00 m (-3.9 %)",
        ),
        _versus(
            "IAPF needs fewer cycles than APF (static)", apf, iapf, "cycles", "447 -> 440 cycles"
        ),
        Claim(
            "traditional APF fails with the goal among obstacles, IAPF reaches it",
            c_apf.outcome is not Outcome.REACHED and c_iapf.outcome is Outcome.REACHED,
            f"APF {c_apf.outcome.value}, IAPF {c_iapf.outcome.value} ({_length(c_iapf)} m)",
            "APF ∞, IAPF 51.52 m",
        ),
    ]
    table = markdown_table(("experiment / algorithm", *RUN_COLUMNS, "cycles"), rows, "llrrr")
    title = "### Table II: APF against improved APF (fixed-step point robot, step 0.1 m)\n"
    return "\n".join([title, table, "", *(c.render() for c in claims)])


def table_iii() -> str:
    """Table III: A*, IAPF, DWA and the hybrid in the static environment."""
    runs = {
        p: _run("table3_static.yaml", p)
        for p in (PlannerName.IAPF, PlannerName.DWA, PlannerName.HYBRID)
    }
    astar = run(
        load_scenario(SCENARIOS / "table3_static.yaml"), RunSettings(planner=PlannerName.HYBRID)
    )
    astar_length = float(
        sum(math.dist(a, b) for a, b in zip(astar.global_path, astar.global_path[1:], strict=False))
    )
    planning = f"{astar.plan_time_ms / 1e3:.4f} (planning)"
    rows: list[tuple[str, ...]] = [
        ("A* (global path only)", "planned", f"{astar_length:.2f}", planning, "no")
    ]
    rows += [_row(planner.value, result, "yes") for planner, result in runs.items()]
    hybrid, iapf, dwa = runs[PlannerName.HYBRID], runs[PlannerName.IAPF], runs[PlannerName.DWA]
    reached = [r for r in runs.values() if r.outcome is Outcome.REACHED]
    claims = [
        Claim(
            "the hybrid's path is shorter than IAPF's and DWA's",
            hybrid.outcome is Outcome.REACHED
            and all(hybrid.path_length_m <= r.path_length_m for r in reached),
            f"hybrid {_length(hybrid)}, IAPF {_length(iapf)}, DWA {_length(dwa)} m",
            "hybrid 46.54, IAPF 48.00, DWA 48.86 m",
        ),
        Claim(
            "the hybrid is faster than IAPF and DWA",
            hybrid.outcome is Outcome.REACHED and all(hybrid.time_s <= r.time_s for r in reached),
            f"hybrid {_time(hybrid)}, IAPF {_time(iapf)}, DWA {_time(dwa)} s simulated",
            "hybrid 8.14, IAPF 10.43, DWA 28.21 s",
        ),
        Claim(
            "the global A* path is the shortest",
            all(astar_length <= r.path_length_m for r in reached),
            f"A* {astar_length:.2f} m against the driven paths",
            "A* 45.36 m",
        ),
    ]
    columns = ("algorithm", *RUN_COLUMNS, "handles moving obstacles")
    table = markdown_table(columns, rows, "llrrl")
    return "\n".join(
        ["### Table III: static environment\n", table, "", *(c.render() for c in claims)]
    )


def dynamic() -> str:
    """Fig. 10: the dynamic tests; reached without collision is the paper's claim."""
    rows = []
    results = []
    for name in ("fig10a_dynamic.yaml", "fig10b_dynamic.yaml"):
        for planner in (
            PlannerName.HYBRID,
            PlannerName.ASTAR_DWA,
            PlannerName.IASTAR_DWA,
            PlannerName.APF,
        ):
            result = _run(name, planner)
            results.append((planner, result))
            error = result.velocity_error_median
            rows.append(
                _row(
                    f"{Path(name).stem}: {planner.value}",
                    result,
                    f"{result.min_clearance_m:.3f}",
                    f"{error:.3f}" if error is not None else "-",
                )
            )
    hybrids = [r for p, r in results if p is PlannerName.HYBRID]
    claim = Claim(
        "the hybrid avoids the moving obstacles and reaches the goal",
        all(r.outcome is Outcome.REACHED and r.collisions == 0 for r in hybrids),
        ", ".join(f"{r.scenario} {r.outcome.value}" for r in hybrids),
        "reached without collision",
    )
    columns = (
        "scenario / algorithm",
        *RUN_COLUMNS,
        "min clearance / m",
        "tracker velocity error / m/s",
    )
    table = markdown_table(columns, rows, "llrrrr")
    return "\n".join(["### Fig. 10: moving obstacles\n", table, "", claim.render()])


def table_iv() -> str:
    """Table IV: the 4.5 m room, A* + DWA (the traditional hybrid) against the hybrid.

    The paper's "nodes" are the global path's nodes: all A* cells for the traditional hybrid,
    the key nodes for the improved one. Improved A* + DWA (the hybrid's route, DWA's tracking)
    is shown beside them, so that what the route and what the local planner bring can be told
    apart: the paper's claims are against its traditional hybrid, two more lines compare the
    hybrid with improved A* + DWA.
    """
    scenario = load_scenario(SCENARIOS / "table4_room.yaml")
    old = run(scenario, RunSettings(planner=PlannerName.ASTAR_DWA))
    routed = run(scenario, RunSettings(planner=PlannerName.IASTAR_DWA))
    new = run(scenario, RunSettings(planner=PlannerName.HYBRID))
    radius = scenario.robot.radius
    costmap = inflate(scenario.load_map(), InflationParams(robot_radius=radius))
    start = (scenario.start.x, scenario.start.y)
    cells = len(plan_path(costmap, start, scenario.goal, TRADITIONAL).grid_plan.cells)
    keys = len(plan_path(costmap, start, scenario.goal).key_nodes)
    rows = [
        _row("A* + DWA", old, f"{cells} (A* cells)"),
        _row("improved A* + DWA", routed, f"{keys} (key nodes)"),
        _row("hybrid", new, f"{keys} (key nodes)"),
    ]
    claims = [
        _versus(
            "the hybrid's path is shorter than A* + DWA's",
            old,
            new,
            "path_length_m",
            "3.66 -> 3.24 m (-10.3 %)",
        ),
        _versus(
            "the hybrid is faster than A* + DWA", old, new, "time_s", "54.42 -> 48.36 s (-12.5 %)"
        ),
        _versus(
            "the hybrid's path is shorter than improved A* + DWA's",
            routed,
            new,
            "path_length_m",
            ABLATION,
        ),
        _versus("the hybrid is faster than improved A* + DWA", routed, new, "time_s", ABLATION),
        Claim(
            "key-node pruning removes redundant nodes",
            keys < cells,
            f"{cells} -> {keys} nodes ({cells - keys} removed)",
            "126 -> 92 (34 removed)",
        ),
    ]
    table = markdown_table(("algorithm", *RUN_COLUMNS, "global path nodes"), rows, "llrrr")
    return "\n".join(["### Table IV: the 4.5 m room\n", table, "", *(c.render() for c in claims)])


TABLES: dict[str, Callable[[], str]] = {
    "I": table_i,
    "II": table_ii,
    "III": table_iii,
    "fig10": dynamic,
    "IV": table_iv,
}
