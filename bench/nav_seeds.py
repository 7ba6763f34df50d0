"""The hybrid on fresh generated sets: does what was tuned on the committed set carry over?

    python -m bench.nav_seeds [--seeds 7 8 9] [--jobs 2] [--json]

Every change is tuned on ``scenarios/generated/`` (seed 0), so its figures there flatter it.
This benchmark generates a set of the same kind for each other seed (the code of
``zenav scenarios generate``, into a temporary folder) and runs the hybrid on all of them and on
the committed set. One row per set: static and dynamic reached rates, dynamic collision and
timeout-or-stuck rates, and the dynamic runs that failed; a last row sums the sets.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from zenav.choices import PlannerName
from zenav.cli.scenarios import write_set
from zenav.experiments.navbench import BatchRow, run_batch
from zenav.mapio import load_map
from zenav.navigation.outcome import Outcome
from zenav.sim.generate import generate_scenarios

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
    dynamic_runs: int
    dynamic_reached: int
    dynamic_collisions: int
    dynamic_failures: list[str]

    @classmethod
    def of(cls, name: str, rows: list[BatchRow]) -> SetResult:
        """Count the outcomes of one set's ``rows``."""
        static = [r.summary["outcome"] for r in rows if not r.dynamic]
        dynamic = [r for r in rows if r.dynamic]
        failed = [r for r in dynamic if r.summary["outcome"] != Outcome.REACHED]
        return cls(
            name=name,
            static_runs=len(static),
            static_reached=static.count(Outcome.REACHED),
            dynamic_runs=len(dynamic),
            dynamic_reached=len(dynamic) - len(failed),
            dynamic_collisions=sum(r.summary["outcome"] == Outcome.COLLISION for r in dynamic),
            dynamic_failures=[_failure(r.scenario, r.summary) for r in failed],
        )


def _failure(scenario: str, summary: dict[str, Any]) -> str:
    """A failed run as ``gen067 collision (wall)``: the scenario, its outcome, what it hit."""
    label = f"{Path(scenario).stem[:6]} {summary['outcome']}"
    kind = summary["collision_kind"]
    return label if kind is None else f"{label} ({kind})"


def run_set(name: str, folder: Path, jobs: int) -> SetResult:
    """The hybrid on every scenario of ``folder``."""
    paths = sorted(folder.glob("gen*.yaml"))
    return SetResult.of(name, run_batch(paths, [PlannerName.HYBRID], jobs=jobs))


def generated_set(seed: int, root: Path) -> Path:
    """Write the ``seed`` set (scenarios and room maps) below ``root``; its scenario folder."""
    out, maps_out = root / f"seed{seed}" / "scen", root / f"seed{seed}" / "maps"
    write_set(generate_scenarios(seed, COUNT, load_map(OFFICE)), seed, out, maps_out, OFFICE)
    return out


def total(results: list[SetResult]) -> SetResult:
    """The sets summed into one row."""
    return SetResult(
        name="all",
        static_runs=sum(r.static_runs for r in results),
        static_reached=sum(r.static_reached for r in results),
        dynamic_runs=sum(r.dynamic_runs for r in results),
        dynamic_reached=sum(r.dynamic_reached for r in results),
        dynamic_collisions=sum(r.dynamic_collisions for r in results),
        dynamic_failures=[],
    )


def _rate(count: int, runs: int) -> str:
    return f"{100.0 * count / runs:.2f} %" if runs else "n/a"


def render(results: list[SetResult]) -> str:
    """The results as a markdown table."""
    lines = [
        "| set | static reached | dynamic reached | dynamic collisions "
        "| dynamic timeout or stuck | failed dynamic runs |",
        "|---|---:|---:|---:|---:|---|",
    ]
    for r in results:
        other = r.dynamic_runs - r.dynamic_reached - r.dynamic_collisions
        lines.append(
            f"| {r.name} | {_rate(r.static_reached, r.static_runs)} "
            f"| {_rate(r.dynamic_reached, r.dynamic_runs)} "
            f"| {_rate(r.dynamic_collisions, r.dynamic_runs)} | {_rate(other, r.dynamic_runs)} "
            f"| {', '.join(r.dynamic_failures)} |"
        )
    return "\n".join(lines)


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
