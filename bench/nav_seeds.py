"""The hybrid on fresh generated sets: does what was tuned on the committed set carry over?

    python -m bench.nav_seeds [--seeds 7 8 9] [--family crossing ...] [--planner hybrid ...]
                              [--jobs 2] [--json]

Every change is tuned on ``scenarios/generated/`` (seed 0), so its figures there flatter it.
This benchmark generates a set of the same kind for each other seed (the code of
``zenav scenarios generate``, into a temporary folder) and runs the hybrid on all of them and on
the committed set. With ``--family`` (repeat for several) it does the same for each scenario
family instead: its committed set (``scenarios/<family>/``) and a set of the committed size per
seed. One row per family, set and planner: static, standing and dynamic reached rates, dynamic
collision and timeout-or-stuck rates, and the runs that failed; a last row per family and
planner sums its sets.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from dataclasses import asdict, dataclass, fields
from pathlib import Path

from zenav.choices import PlannerName, ScenarioFamily, ScenarioKind
from zenav.cli.common import progress_bar
from zenav.cli.scenarios import load_buildings, write_set
from zenav.experiments.navbench import BatchRow, run_batch
from zenav.mapio import load_map
from zenav.navigation.outcome import Outcome
from zenav.sim.families import COMMITTED_COUNT, generate_family
from zenav.sim.generate import generate_scenarios
from zenav.sim.scenario_sets import INDEX, indexed
from zenav.tables import markdown_table

REPO = Path(__file__).resolve().parents[1]
COMMITTED = REPO / "scenarios" / "generated"
OFFICE = REPO / "maps" / "office.yaml"
COUNT = 200


@dataclass
class SetResult:
    """One planner's outcomes on one set."""

    name: str
    planner: str
    static_runs: int
    static_reached: int
    standing_runs: int
    standing_reached: int
    dynamic_runs: int
    dynamic_reached: int
    dynamic_collisions: int
    failures: list[str]

    @classmethod
    def of(cls, name: str, planner: str, rows: list[BatchRow]) -> SetResult:
        """Count the outcomes of one set's ``rows`` (one planner's)."""
        runs = {kind: [r for r in rows if r.kind == kind] for kind in ScenarioKind}
        reached = {
            kind: sum(r.summary["outcome"] == Outcome.REACHED for r in members)
            for kind, members in runs.items()
        }
        dynamic = runs[ScenarioKind.DYNAMIC]
        return cls(
            name=name,
            planner=planner,
            static_runs=len(runs[ScenarioKind.STATIC]),
            static_reached=reached[ScenarioKind.STATIC],
            standing_runs=len(runs[ScenarioKind.STANDING]),
            standing_reached=reached[ScenarioKind.STANDING],
            dynamic_runs=len(dynamic),
            dynamic_reached=reached[ScenarioKind.DYNAMIC],
            dynamic_collisions=sum(r.summary["outcome"] == Outcome.COLLISION for r in dynamic),
            failures=[_failure(r) for r in rows if r.summary["outcome"] != Outcome.REACHED],
        )


def _failure(row: BatchRow) -> str:
    """A failed run as ``gen067 collision (wall)``: the scenario's number, its outcome, what it
    hit; a static or standing one names its kind (``gen054 standing timeout``)."""
    kind = "" if row.kind is ScenarioKind.DYNAMIC else f" {row.kind}"
    label = f"{Path(row.scenario).stem.split('_')[0]}{kind} {row.summary['outcome']}"
    contact = row.summary["collision_kind"]
    return label if contact is None else f"{label} ({contact})"


def run_set(name: str, folder: Path, planners: list[PlannerName], jobs: int) -> list[SetResult]:
    """Every planner on every scenario of ``folder``: one result per planner."""
    paths = indexed(folder / INDEX)
    with progress_bar(name, len(paths) * len(planners)) as advance:
        rows = run_batch(paths, planners, jobs=jobs, progress=advance)
    return [
        SetResult.of(name, planner.value, [r for r in rows if r.planner == planner.value])
        for planner in planners
    ]


def generated_set(seed: int, root: Path, family: ScenarioFamily | None = None) -> Path:
    """Write the ``seed`` set of ``family`` (or of the generated set) with its maps below
    ``root``; its scenario folder."""
    out, maps_out = root / f"seed{seed}" / "scen", root / f"seed{seed}" / "maps"
    if family is None:
        items = generate_scenarios(seed, COUNT, load_map(OFFICE))
    else:
        items = generate_family(family, seed, COMMITTED_COUNT[family], load_buildings(family))
    write_set(items, seed, out, maps_out, OFFICE)
    return out


def total(results: list[SetResult], name: str = "all") -> list[SetResult]:
    """The sets summed into one row per planner."""
    out = []
    for planner in dict.fromkeys(r.planner for r in results):
        counts = {
            f.name: sum(getattr(r, f.name) for r in results if r.planner == planner)
            for f in fields(SetResult)
            if f.type in (int, "int")
        }
        out.append(SetResult(name=name, planner=planner, failures=[], **counts))
    return out


def _rate(count: int, runs: int) -> str:
    return f"{100.0 * count / runs:.2f} %" if runs else "n/a"


def render(results: list[SetResult]) -> str:
    """The results as a markdown table."""
    columns = (
        "set",
        "planner",
        "static reached",
        "standing reached",
        "dynamic reached",
        "dynamic collisions",
        "dynamic timeout or stuck",
        "failed runs",
    )
    rows = []
    for r in results:
        other = r.dynamic_runs - r.dynamic_reached - r.dynamic_collisions
        rows.append(
            (
                r.name,
                r.planner,
                _rate(r.static_reached, r.static_runs),
                _rate(r.standing_reached, r.standing_runs),
                _rate(r.dynamic_reached, r.dynamic_runs),
                _rate(r.dynamic_collisions, r.dynamic_runs),
                _rate(other, r.dynamic_runs),
                ", ".join(r.failures),
            )
        )
    return markdown_table(columns, rows, "llrrrrrl")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--seeds", type=int, nargs="+", default=[7, 8, 9], help="fresh sets")
    parser.add_argument(
        "--family",
        type=ScenarioFamily,
        action="append",
        choices=list(ScenarioFamily),
        help="a scenario family instead of the generated set (repeat for several)",
    )
    parser.add_argument(
        "--planner",
        type=PlannerName,
        action="append",
        choices=list(PlannerName),
        help="planner to run (repeat for several; default: hybrid)",
    )
    parser.add_argument("--jobs", type=int, default=2, help="worker processes")
    parser.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    args = parser.parse_args(argv)
    planners = args.planner or [PlannerName.HYBRID]
    for family in args.family or []:
        load_buildings(family)  # the data folder is there before any run
    results: list[SetResult] = []
    for family in args.family or [None]:
        label = "" if family is None else f"{family} "
        committed = COMMITTED if family is None else REPO / "scenarios" / str(family)
        sets = run_set(f"{label}committed (seed 0)", committed, planners, args.jobs)
        with tempfile.TemporaryDirectory(prefix="zenav-seeds-") as tmp:
            for seed in args.seeds:
                folder = generated_set(seed, Path(tmp), family)
                sets += run_set(f"{label}seed {seed}", folder, planners, args.jobs)
        results += [*sets, *total(sets, f"{label}all")]
    if args.json:
        print(json.dumps([asdict(r) for r in results], indent=2))
    else:
        print(render(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
