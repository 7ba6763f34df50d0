"""The hybrid on fresh generated sets: does what was tuned on the committed set carry over?

    python -m bench.nav_seeds [--seeds 7 8 9] [--jobs 2] [--json]

Every change is tuned on ``scenarios/generated/`` (seed 0), so its figures there flatter it.
This benchmark generates a set of the same kind for each other seed (the code of
``zenav scenarios generate``, into a temporary folder) and runs the hybrid on all of them and on
the committed set. One row per set: static, standing and dynamic reached rates, dynamic collision
and timeout-or-stuck rates, and the runs that failed; a last row sums the sets.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from dataclasses import asdict, dataclass, fields
from pathlib import Path

from zenav.choices import PlannerName, ScenarioKind
from zenav.cli.common import progress_bar
from zenav.cli.scenarios import write_set
from zenav.experiments.navbench import BatchRow, run_batch
from zenav.mapio import load_map
from zenav.navigation.outcome import Outcome
from zenav.sim.generate import generate_scenarios
from zenav.tables import markdown_table

REPO = Path(__file__).resolve().parents[1]
COMMITTED = REPO / "scenarios" / "generated"
OFFICE = REPO / "maps" / "office.yaml"
COUNT = 200


@dataclass
class SetResult:
    """The hybrid's outcomes on one generated set."""

    name: str
    static_runs: int
    static_reached: int
    standing_runs: int
    standing_reached: int
    dynamic_runs: int
    dynamic_reached: int
    dynamic_collisions: int
    failures: list[str]

    @classmethod
    def of(cls, name: str, rows: list[BatchRow]) -> SetResult:
        """Count the outcomes of one set's ``rows``."""
        runs = {kind: [r for r in rows if r.kind == kind] for kind in ScenarioKind}
        reached = {
            kind: sum(r.summary["outcome"] == Outcome.REACHED for r in members)
            for kind, members in runs.items()
        }
        dynamic = runs[ScenarioKind.DYNAMIC]
        return cls(
            name=name,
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
    """A failed run as ``gen067 collision (wall)``: the scenario, its outcome, what it hit; a
    static or standing one names its kind (``gen054 standing timeout``)."""
    kind = "" if row.kind is ScenarioKind.DYNAMIC else f" {row.kind}"
    label = f"{Path(row.scenario).stem[:6]}{kind} {row.summary['outcome']}"
    contact = row.summary["collision_kind"]
    return label if contact is None else f"{label} ({contact})"


def run_set(name: str, folder: Path, jobs: int) -> SetResult:
    """The hybrid on every scenario of ``folder``."""
    paths = sorted(folder.glob("gen*.yaml"))
    with progress_bar(name, len(paths)) as advance:
        rows = run_batch(paths, [PlannerName.HYBRID], jobs=jobs, progress=advance)
    return SetResult.of(name, rows)


def generated_set(seed: int, root: Path) -> Path:
    """Write the ``seed`` set (scenarios and room maps) below ``root``; its scenario folder."""
    out, maps_out = root / f"seed{seed}" / "scen", root / f"seed{seed}" / "maps"
    write_set(generate_scenarios(seed, COUNT, load_map(OFFICE)), seed, out, maps_out, OFFICE)
    return out


def total(results: list[SetResult]) -> SetResult:
    """The sets summed into one row."""
    counts = {
        f.name: sum(getattr(r, f.name) for r in results)
        for f in fields(SetResult)
        if f.type in (int, "int")
    }
    return SetResult(name="all", failures=[], **counts)


def _rate(count: int, runs: int) -> str:
    return f"{100.0 * count / runs:.2f} %" if runs else "n/a"


def render(results: list[SetResult]) -> str:
    """The results as a markdown table."""
    columns = (
        "set",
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
                _rate(r.static_reached, r.static_runs),
                _rate(r.standing_reached, r.standing_runs),
                _rate(r.dynamic_reached, r.dynamic_runs),
                _rate(r.dynamic_collisions, r.dynamic_runs),
                _rate(other, r.dynamic_runs),
                ", ".join(r.failures),
            )
        )
    return markdown_table(columns, rows, "lrrrrrl")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--seeds", type=int, nargs="+", default=[7, 8, 9], help="fresh sets")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes")
    parser.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    args = parser.parse_args(argv)
    results = [run_set("committed (seed 0)", COMMITTED, args.jobs)]
    with tempfile.TemporaryDirectory(prefix="zenav-seeds-") as tmp:
        for seed in args.seeds:
            results.append(run_set(f"seed {seed}", generated_set(seed, Path(tmp)), args.jobs))
    results.append(total(results))
    if args.json:
        print(json.dumps([asdict(r) for r in results], indent=2))
    else:
        print(render(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
