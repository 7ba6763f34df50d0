"""What obstacles the map does not show cost each planner in path length: every dynamic (or
standing) scenario run as it is and again with its obstacles taken out.

    python -m bench.nav_yield [SCENARIO_DIR] [--kind dynamic|standing]
                              [--planner hybrid --planner iastar-dwa] [--jobs 2] [--json]

``zenav bench nav`` pairs the planners on the scenarios both reach. That ratio mixes two
things: how each follows the route (the same route for both) and what each does about the
obstacles. Here each planner also runs every scenario without its obstacles, which separates them:

- *obstacle-free ratio*: the paired length ratio of the obstacle-free runs (how they follow);
- *yield cost*: the median of each run's length over its own obstacle-free run's (what giving
  way cost it);
- *met*: the share of runs whose obstacle-free trajectory, replayed against the obstacles' true
  motion, would have touched one (at that planner's pace the obstacle was in its way).

All on the scenarios every planner reached both ways. Default: the committed set's dynamic
scenarios; ``--kind standing`` asks the same of the boxes the map does not show.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from zenav.choices import PlannerName, ScenarioKind
from zenav.cli.common import progress_bar
from zenav.experiments.navbench import map_jobs, median
from zenav.navigation.outcome import Outcome
from zenav.sim.obstacles import MovingObstacle, snapshot
from zenav.sim.runner import RunSettings, run
from zenav.sim.scenario import load_scenario
from zenav.tables import markdown_table

REPO = Path(__file__).resolve().parents[1]
COMMITTED = REPO / "scenarios" / "generated"


@dataclass(frozen=True)
class YieldRun:
    """One planner on one dynamic scenario, with and without its obstacles."""

    scenario: str
    planner: str
    reached: bool  # with the obstacles
    length_m: float
    free_reached: bool  # without them
    free_length_m: float
    free_gap_m: float  # the obstacle-free trajectory's smallest gap to the obstacles' true motion


def trajectory_gap(
    trajectory: npt.NDArray[np.float64], obstacles: tuple[MovingObstacle, ...], radius: float
) -> float:
    """The smallest surface gap (m, negative: overlap) between a robot disc of ``radius`` driving
    ``trajectory`` (rows ``t, x, y, yaw``) and ``obstacles`` moving as they would at those times."""
    gap = math.inf
    for t, x, y, _ in trajectory:
        now = snapshot(obstacles, float(t))
        if now.radii.size:
            d = np.hypot(now.centres[:, 0] - x, now.centres[:, 1] - y) - now.radii - radius
            gap = min(gap, float(d.min()))
    return gap


def _run(job: tuple[str, str]) -> YieldRun:
    path, planner = job
    scenario = load_scenario(path)
    settings = RunSettings(planner=PlannerName(planner))
    with_obstacles = run(scenario, dataclasses.replace(settings, record_trajectory=False))
    free = run(dataclasses.replace(scenario, obstacles=()), settings)
    return YieldRun(
        scenario=Path(path).stem,
        planner=planner,
        reached=with_obstacles.outcome is Outcome.REACHED,
        length_m=with_obstacles.path_length_m,
        free_reached=free.outcome is Outcome.REACHED,
        free_length_m=free.path_length_m,
        free_gap_m=trajectory_gap(free.trajectory, scenario.obstacles, scenario.robot.radius),
    )


def run_yield(
    folder: Path, planners: list[PlannerName], jobs: int, kind: ScenarioKind = ScenarioKind.DYNAMIC
) -> list[YieldRun]:
    """Every planner on every ``kind`` scenario of ``folder``, with and without its obstacles."""
    paths = [str(p) for p in sorted(folder.glob("gen*.yaml")) if load_scenario(p).kind is kind]
    work = [(p, planner.value) for planner in planners for p in paths]
    with progress_bar(f"{kind} scenarios, with and without obstacles", len(work)) as advance:
        return map_jobs(_run, work, jobs=jobs, progress=advance)


def tabulate(runs: list[YieldRun], reference: str) -> list[dict[str, float | int | str]]:
    """Per planner, over the scenarios every planner reached with and without obstacles: the
    paired length ratios to ``reference`` both ways, the yield cost and the share met."""
    by = {(r.planner, r.scenario): r for r in runs}
    planners = list(dict.fromkeys(r.planner for r in runs))
    scenarios = sorted({r.scenario for r in runs})
    both = [
        s
        for s in scenarios
        if all((p, s) in by and by[(p, s)].reached and by[(p, s)].free_reached for p in planners)
    ]
    table: list[dict[str, float | int | str]] = []
    for planner in planners:
        own = [by[(planner, s)] for s in both]
        pairs = [(by[(reference, s)], o) for s, o in zip(both, own, strict=True)]
        table.append(
            {
                "planner": planner,
                "both_reached": len(both),
                "length_ratio": median([r.length_m / o.length_m for r, o in pairs]),
                "free_length_ratio": median([r.free_length_m / o.free_length_m for r, o in pairs]),
                "yield_cost": median([o.length_m / o.free_length_m for o in own]),
                "met_share": sum(o.free_gap_m < 0.0 for o in own) / len(own) if own else math.nan,
            }
        )
    return table


def render(table: list[dict[str, float | int | str]], reference: str) -> str:
    """The :func:`tabulate` rows as markdown."""
    columns = (
        "planner",
        "both reached",
        f"{reference} / it, length",
        f"{reference} / it, obstacle-free",
        "length / its obstacle-free length",
        "its obstacle-free run meets an obstacle",
    )
    rows = [
        (
            str(r["planner"]),
            str(r["both_reached"]),
            f"{r['length_ratio']:.3f}",
            f"{r['free_length_ratio']:.3f}",
            f"{r['yield_cost']:.3f}",
            f"{100 * float(r['met_share']):.0f} %",
        )
        for r in table
    ]
    return markdown_table(columns, rows, "lrrrrr")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("folder", type=Path, nargs="?", default=COMMITTED, help="scenario folder")
    parser.add_argument(
        "--planner",
        type=PlannerName,
        action="append",
        help="planners (default: hybrid and iastar-dwa); the first is the reference",
    )
    parser.add_argument(
        "--kind",
        type=ScenarioKind,
        choices=[ScenarioKind.DYNAMIC, ScenarioKind.STANDING],
        default=ScenarioKind.DYNAMIC,
        help="which scenarios (default: dynamic)",
    )
    parser.add_argument("--jobs", type=int, default=2, help="worker processes")
    parser.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    args = parser.parse_args(argv)
    planners = args.planner or [PlannerName.HYBRID, PlannerName.IASTAR_DWA]
    runs = run_yield(args.folder, planners, args.jobs, args.kind)
    table = tabulate(runs, planners[0].value)
    if args.json:
        print(json.dumps(table, indent=2))
    else:
        print(render(table, planners[0].value))
    return 0


if __name__ == "__main__":
    sys.exit(main())
