"""The first plan of a fresh process against the steady state, numba's cache warm.

Each run is a fresh interpreter that imports zenav, loads the office map, makes the kernels ready
(:func:`~zenav.planning.grid_planner.load_kernels`: numba's start-up and the cached kernels) and
plans the README's ``zenav plan`` query six times; the first plan is compared with the median of
the other five. A first untimed run warms the cache.
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from zenav.tables import markdown_table

REPO = Path(__file__).resolve().parents[1]
TARGET_S = 0.1
"""The first plan may take at most this much longer than a steady-state one."""
SCRIPT = """
import json, time
t0 = time.perf_counter()
from zenav.costmap import inflate
from zenav.mapio import load_map
from zenav.planning.global_planner import plan_path
from zenav.planning.grid_planner import load_kernels
t1 = time.perf_counter()
costmap = inflate(load_map({map!r}))
load = load_kernels()
walls, grid_ms = [], []
for _ in range(6):
    t = time.perf_counter()
    plan = plan_path(costmap, (3.0, 1.2), (38.5, 28.5))
    walls.append(time.perf_counter() - t)
    grid_ms.append(plan.grid_plan.plan_time_ms)
assert plan.ok
print(json.dumps({{"import_s": t1 - t0, "kernels_s": load.seconds, "compiled": load.compiled,
                  "walls": walls, "grid_ms": grid_ms}}))
"""


@dataclass
class LatencyRun:
    """One fresh process: import, kernel loading, the first plan and the steady state (s)."""

    import_s: float
    kernels_s: float
    compiled: bool
    first_s: float
    steady_s: float
    first_grid_ms: float
    steady_grid_ms: float


def run_latency(runs: int = 5) -> list[LatencyRun]:
    script = SCRIPT.format(map=str(REPO / "maps" / "office.yaml"))
    out = []
    for i in range(runs + 1):
        done = subprocess.run(
            [sys.executable, "-c", script], check=True, capture_output=True, text=True, cwd=REPO
        )
        if i == 0:
            continue
        r = json.loads(done.stdout)
        out.append(
            LatencyRun(
                r["import_s"],
                r["kernels_s"],
                r["compiled"],
                r["walls"][0],
                statistics.median(r["walls"][1:]),
                r["grid_ms"][0],
                statistics.median(r["grid_ms"][1:]),
            )
        )
    return out


def print_latency(runs: list[LatencyRun]) -> None:
    columns = (
        "run",
        "import (s)",
        "kernels ready (s)",
        "first plan (s)",
        "steady plan (s)",
        "first - steady (s)",
        "grid search first / steady (ms)",
    )
    rows = [
        (
            str(i),
            f"{r.import_s:.3f}",
            f"{r.kernels_s:.3f}" + (" compiled" if r.compiled else ""),
            f"{r.first_s:.4f}",
            f"{r.steady_s:.4f}",
            f"{r.first_s - r.steady_s:.4f}",
            f"{r.first_grid_ms:.2f} / {r.steady_grid_ms:.2f}",
        )
        for i, r in enumerate(runs, start=1)
    ]
    print(markdown_table(columns, rows, "rrrrrrr"))
    excess = statistics.median(r.first_s - r.steady_s for r in runs)
    kernels = statistics.median(r.kernels_s for r in runs)
    state = "met" if max(r.first_s - r.steady_s for r in runs) <= TARGET_S else "not met"
    print(
        "\nFresh processes, numba's cache warm; a plan is zenav plan's pipeline (plan_path) on "
        "maps/office.yaml from (3.0, 1.2) to (38.5, 28.5)."
    )
    print(
        f"- Target: a fresh process's first plan at most {TARGET_S} s beyond the steady state: "
        f"{state} (median {excess:.4f} s, worst {max(r.first_s - r.steady_s for r in runs):.4f} "
        f"s). Making the kernels ready, once per process before the first plan (numba's "
        f"start-up and its cache), takes a median {kernels:.3f} s of its own."
    )
