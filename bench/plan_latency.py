"""The first plan of a fresh process against the steady state, numba's cache warm.

Each run is a fresh interpreter that imports zenav, loads a map, makes the kernels ready
(:func:`~zenav.planning.grid_planner.load_kernels`: numba's start-up and the cached kernels) and
plans one query six times; the first plan is compared with the median of the other five. A first
untimed run of each case warms the cache. The cases: ``zenav plan``'s one-off pipeline
(:func:`~zenav.planning.global_planner.plan_path`) on the office map, and the planner service's
configuration (a :class:`~zenav.navigation.replanner.MapPlanner` with the default parameters, on
the costmap the service plans on) on the office and on the Nav2 warehouse, where
``landmarks="auto"`` builds landmarks. The map planner is set up (its landmarks built, as the
navigator in process builds them) before the first plan: that setup is timed apart, never in
the first plan. The planner service's first answer after a map arrives, before its landmarks
are in, is ``python -m bench.planner_start``'s.
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from zenav.shipped import data_folder
from zenav.tables import markdown_table

REPO = Path(__file__).resolve().parents[1]
TARGET_S = 0.1
"""The first plan may take at most this much longer than a steady-state one."""
SCRIPT = """
import json, time
t0 = time.perf_counter()
from zenav.costmap import inflate
from zenav.mapio import load_map
from zenav.navigation.replanner import MapPlanner
from zenav.planning.global_planner import GlobalPlannerParams, plan_path
from zenav.planning.grid_planner import load_kernels
from zenav.sim.runner import RunSettings, route_costmap
t1 = time.perf_counter()
start, goal = {start!r}, {goal!r}
if {service!r}:
    costmap = route_costmap(load_map({map!r}), 0.22, RunSettings().footprint_padding)
    load = load_kernels()
    t = time.perf_counter()
    held = MapPlanner(costmap, GlobalPlannerParams())
    setup_s, landmarks = time.perf_counter() - t, int(held.grid.landmarks.shape[1])
    plan_once = lambda: held.plan(costmap, start, goal, 0.5)
else:
    costmap = inflate(load_map({map!r}))
    load = load_kernels()
    setup_s, landmarks = 0.0, 0
    plan_once = lambda: plan_path(costmap, start, goal)
walls, grid_ms = [], []
for _ in range(6):
    t = time.perf_counter()
    plan = plan_once()
    walls.append(time.perf_counter() - t)
    grid_ms.append(plan.grid_plan.plan_time_ms)
assert plan.ok
print(json.dumps({{"import_s": t1 - t0, "kernels_s": load.seconds, "compiled": load.compiled,
                  "setup_s": setup_s, "landmarks": landmarks, "walls": walls,
                  "grid_ms": grid_ms}}))
"""


@dataclass(frozen=True)
class LatencyCase:
    """A map and a query (map-frame metres), planned one-off or as the planner service does."""

    name: str
    map_file: Path
    start: tuple[float, float]
    goal: tuple[float, float]
    service: bool


def latency_cases(data: Path) -> tuple[LatencyCase, ...]:
    office, warehouse = REPO / "maps" / "office.yaml", data / "maps" / "nav2" / "warehouse.yaml"
    return (
        LatencyCase("zenav plan, office", office, (3.0, 1.2), (38.5, 28.5), False),
        LatencyCase("planner service, office", office, (3.0, 1.2), (38.5, 28.5), True),
        LatencyCase("planner service, Nav2 warehouse", warehouse, (-5.5, -23.5), (-5.5, 1.5), True),
    )


@dataclass
class LatencyRun:
    """One fresh process: import, kernel loading, the map planner's setup (the service's; 0
    one-off), the first plan and the steady state (s)."""

    case: str
    import_s: float
    kernels_s: float
    compiled: bool
    setup_s: float
    landmarks: int
    first_s: float
    steady_s: float
    first_grid_ms: float
    steady_grid_ms: float


def run_latency(runs: int = 5, data: Path | None = None) -> list[LatencyRun]:
    out = []
    for case in latency_cases(data or data_folder()):
        script = SCRIPT.format(
            map=str(case.map_file), start=case.start, goal=case.goal, service=case.service
        )
        for i in range(runs + 1):
            done = subprocess.run(
                [sys.executable, "-c", script], check=True, capture_output=True, text=True, cwd=REPO
            )
            if i == 0:
                continue
            r = json.loads(done.stdout)
            out.append(
                LatencyRun(
                    case.name,
                    r["import_s"],
                    r["kernels_s"],
                    r["compiled"],
                    r["setup_s"],
                    r["landmarks"],
                    r["walls"][0],
                    statistics.median(r["walls"][1:]),
                    r["grid_ms"][0],
                    statistics.median(r["grid_ms"][1:]),
                )
            )
    return out


def print_latency(runs: list[LatencyRun]) -> None:
    columns = (
        "case",
        "import (s)",
        "kernels ready (s)",
        "map planner setup (s)",
        "first plan (s)",
        "steady plan (s)",
        "first - steady (s)",
        "grid search first / steady (ms)",
    )
    rows = [
        (
            f"{r.case} ({r.landmarks} landmarks)",
            f"{r.import_s:.3f}",
            f"{r.kernels_s:.3f}" + (" compiled" if r.compiled else ""),
            f"{r.setup_s:.3f}",
            f"{r.first_s:.4f}",
            f"{r.steady_s:.4f}",
            f"{r.first_s - r.steady_s:.4f}",
            f"{r.first_grid_ms:.2f} / {r.steady_grid_ms:.2f}",
        )
        for r in runs
    ]
    print(markdown_table(columns, rows, "lrrrrrrr"))
    print(
        "\nFresh processes, numba's cache warm; a plan is the global planner's pipeline (grid "
        "search, key nodes, arcs): zenav plan's one-off plan_path, or the planner service's "
        "MapPlanner.plan on the map planner it sets up when the map arrives (its setup: the JPS+ "
        "table and the landmarks, timed apart, before the first plan)."
    )
    for case in dict.fromkeys(r.case for r in runs):
        mine = [r for r in runs if r.case == case]
        excess = [r.first_s - r.steady_s for r in mine]
        state = "met" if max(excess) <= TARGET_S else "not met"
        print(
            f"- Target, {case}: a fresh process's first plan at most {TARGET_S} s beyond the "
            f"steady state: {state} (median {statistics.median(excess):.4f} s, worst "
            f"{max(excess):.4f} s). Kernels ready, once per process: a median "
            f"{statistics.median(r.kernels_s for r in mine):.3f} s; the map planner's setup, "
            f"once per map: {statistics.median(r.setup_s for r in mine):.3f} s."
        )
