"""Global-planner benchmark: zenav A* and JPS against a pure-Python A* and pyastar2d.

    python -m bench.astar_bench [--data DIR] [--queries N] [--reference-queries K] [--json]
    python -m bench.astar_bench movingai [--data DIR] [--json]
    python -m bench.astar_bench latency

The first form plans the same seeded, solvable start/goal queries on (a) the Nav2 warehouse map
(no inflation: a binary grid, unknown space traversable) and (b) a seeded 1000 x 1000 grid with
20 % obstacles, and prints median query times, expansions per second, the ratios and the peak
memory per cell. The second plans every scenario of the five Moving AI sets and reports
mismatches against the optimal lengths (there must be none). The third times, in fresh
interpreters, the first plan after ``import zenav.planning.astar`` (numba cache warm).

pyastar2d solves an easier problem than zenav: every move, diagonal or not, costs the weight of
the cell entered (no sqrt(2)), and diagonals may cut corners. Its times are a yardstick, not a
like-for-like comparison; it does not report expansions.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time
import tracemalloc
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pyastar2d

from bench.reference_astar import reference_astar
from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import OCCUPIED, Cell, OccupancyGrid
from zenav.mapio import load_map
from zenav.planning.astar import Algorithm, GridPlan, plan_cells
from zenav.planning.movingai_bench import MovingAiReport, run_movingai
from zenav.tables import markdown_table

BINARY = InflationParams(robot_radius=0.0, inflation_radius=0.0)
MOVINGAI_SETS = ["arena", "den312d", "Berlin_1_256", "random512-10-0", "maze512-1-0"]
ALGORITHMS: tuple[Algorithm, ...] = ("astar", "jps")
Query = tuple[Cell, Cell]


@dataclass
class PlannerResult:
    """Timing of one planner on one map (times in ms; expansions None when not reported)."""

    planner: str
    queries: int
    median_ms: float
    median_expansions: float | None
    expansions_per_s: float | None
    speedup_vs_reference: float | None = None
    speedup_vs_pyastar2d: float | None = None
    note: str = ""


@dataclass
class MapResult:
    name: str
    shape: tuple[int, int]
    planners: list[PlannerResult]
    cost_mismatches: int
    bytes_per_cell: dict[str, float]


def default_data_dir() -> Path:
    """``$ZENAV_DATA``, or ``../shared/data`` beside the repository (as the tests use)."""
    repo = Path(__file__).resolve().parents[1]
    return Path(os.environ.get("ZENAV_DATA", repo.parent / "shared" / "data")).resolve()


def random_grid(size: int = 1000, density: float = 0.2, seed: int = 0) -> Costmap:
    rng = np.random.default_rng(seed)
    data = np.where(rng.random((size, size)) < density, OCCUPIED, 0).astype(np.int8)
    return inflate(OccupancyGrid(data, 1.0), BINARY)


def solvable_queries(costmap: Costmap, count: int, seed: int) -> list[Query]:
    """``count`` seeded start/goal pairs of traversable cells joined by a path."""
    rng = np.random.default_rng(seed)
    free = np.argwhere(costmap.traversable)
    queries: list[Query] = []
    while len(queries) < count:
        a, b = free[rng.integers(len(free), size=2)]
        query = ((int(a[0]), int(a[1])), (int(b[0]), int(b[1])))
        if plan_cells(costmap, *query, algorithm="jps").ok:
            queries.append(query)
    return queries


def timed_plan(costmap: Costmap, query: Query, algorithm: Algorithm) -> tuple[float, GridPlan]:
    """(wall time in ms, plan) of one zenav query, Python wrapper included."""
    t0 = time.perf_counter()
    plan = plan_cells(costmap, *query, algorithm=algorithm)
    return (time.perf_counter() - t0) * 1e3, plan


def summarise(
    name: str, times: list[float], expansions: list[int] | None, note: str = ""
) -> PlannerResult:
    rate = None
    if expansions is not None:
        rate = sum(expansions) / (sum(times) / 1e3)
    return PlannerResult(
        planner=name,
        queries=len(times),
        median_ms=statistics.median(times),
        median_expansions=statistics.median(expansions) if expansions is not None else None,
        expansions_per_s=rate,
        note=note,
    )


def peak_bytes_per_cell(costmap: Costmap, query: Query, algorithm: Algorithm) -> float:
    """(tracemalloc peak of one plan + the costmap's own arrays) / cells.

    numpy and numba both allocate through the Python allocator hooks, so tracemalloc sees the
    padded grid, every search array and the path; the inputs (occupancy, cost and clearance
    grids) are added by their size.
    """
    inputs = costmap.grid.data.nbytes + costmap.cost.nbytes + costmap.clearance.nbytes
    plan_cells(costmap, *query, algorithm=algorithm)
    tracemalloc.start()
    plan_cells(costmap, *query, algorithm=algorithm)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return (peak + inputs) / costmap.cost.size


def bench_map(
    name: str, costmap: Costmap, queries: list[Query], reference_queries: int
) -> MapResult:
    free = costmap.traversable
    weights = np.where(free, 1.0, np.inf).astype(np.float32)
    free_lists = free.tolist()
    res = costmap.grid.resolution
    for algorithm in ALGORITHMS:  # load the compiled kernels before timing
        plan_cells(costmap, *queries[0], algorithm=algorithm)
    pyastar2d.astar_path(weights, *queries[0], allow_diagonal=True)

    times: dict[str, list[float]] = {k: [] for k in ("astar", "jps", "pyastar2d", "reference")}
    expansions: dict[str, list[int]] = {k: [] for k in ("astar", "jps", "reference")}
    mismatches = 0
    for i, (start, goal) in enumerate(queries):
        costs = []
        for algorithm in ALGORITHMS:
            ms, plan = timed_plan(costmap, (start, goal), algorithm)
            times[algorithm].append(ms)
            expansions[algorithm].append(plan.expansions)
            costs.append(plan.cost)
        t0 = time.perf_counter()
        pyastar2d.astar_path(weights, start, goal, allow_diagonal=True)
        times["pyastar2d"].append((time.perf_counter() - t0) * 1e3)
        if i < reference_queries:
            t0 = time.perf_counter()
            cost, _, expanded = reference_astar(free_lists, start, goal, res)
            times["reference"].append((time.perf_counter() - t0) * 1e3)
            expansions["reference"].append(expanded)
            costs.append(cost)
        mismatches += max(costs) - min(costs) > 1e-9 * max(1.0, min(costs))

    k = len(times["reference"])
    ref_median = statistics.median(times["reference"])
    py_median = statistics.median(times["pyastar2d"])
    results = [
        summarise("zenav A* (octile)", times["astar"], expansions["astar"]),
        summarise("zenav JPS", times["jps"], expansions["jps"], "expansions = jump points"),
        summarise(
            "pure-Python A* (bench/reference_astar.py)",
            times["reference"],
            expansions["reference"],
            f"first {k} queries only (slow)",
        ),
        summarise(
            "pyastar2d", times["pyastar2d"], None, "easier problem: unit diagonals, corner cutting"
        ),
    ]
    for result, key in zip(results, ("astar", "jps", "reference", "pyastar2d"), strict=True):
        same = statistics.median(times[key][:k])  # the queries the reference also ran
        result.speedup_vs_reference = ref_median / same
        result.speedup_vs_pyastar2d = py_median / result.median_ms
    longest = max(queries, key=lambda q: math.dist(*q))
    memory: dict[str, float] = {a: peak_bytes_per_cell(costmap, longest, a) for a in ALGORITHMS}
    return MapResult(name, (costmap.grid.height, costmap.grid.width), results, mismatches, memory)


def fmt(value: float | None, spec: str) -> str:
    return "n/a" if value is None else format(value, spec)


def print_map(result: MapResult) -> None:
    height, width = result.shape
    print(f"\n### {result.name} ({height} x {width} cells)\n")
    columns = (
        "planner",
        "queries",
        "median ms",
        "median expansions",
        "expansions/s",
        "x vs reference",
        "x vs pyastar2d",
        "note",
    )
    rows = [
        (
            p.planner,
            str(p.queries),
            f"{p.median_ms:.2f}",
            fmt(p.median_expansions, ".0f"),
            fmt(p.expansions_per_s, ".3g"),
            fmt(p.speedup_vs_reference, ".1f"),
            fmt(p.speedup_vs_pyastar2d, ".2f"),
            p.note,
        )
        for p in result.planners
    ]
    print(markdown_table(columns, rows, "lrrrrrrl"))
    memory = ", ".join(f"{k} {v:.1f}" for k, v in result.bytes_per_cell.items())
    print(f"\nCost mismatches between zenav A*, JPS and the reference: {result.cost_mismatches}.")
    print(f"Peak memory, bytes per cell (longest query): {memory}: the tracemalloc peak of one")
    print(
        "plan_cells call (numpy and numba allocations: padded grid, search arrays, path) plus the"
    )
    print("costmap's own arrays (occupancy, cost, clearance: 10 bytes per cell).")
    print("'x vs reference' compares medians over the queries the reference ran; 'x vs pyastar2d'")
    print("is pyastar2d's median time over this planner's (> 1: faster than pyastar2d).")


def run_grid(data: Path, n_queries: int, reference_queries: int) -> list[MapResult]:
    warehouse = inflate(load_map(data / "maps" / "nav2" / "warehouse.yaml"), BINARY)
    random = random_grid()
    maps = [("Nav2 warehouse (0.03 m)", warehouse), ("random 1000 x 1000, 20 % obstacles", random)]
    return [
        bench_map(name, costmap, solvable_queries(costmap, n_queries, seed), reference_queries)
        for seed, (name, costmap) in enumerate(maps, start=1)
    ]


def run_movingai_sets(data: Path) -> list[MovingAiReport]:
    root = data / "movingai"
    return [
        run_movingai(root / "maps" / f"{name}.map", root / "scen" / f"{name}.map.scen", algorithm=a)
        for name in MOVINGAI_SETS
        for a in ALGORITHMS
    ]


def print_movingai(reports: list[MovingAiReport]) -> None:
    columns = (
        "set",
        "algorithm",
        "scenarios",
        "mismatches",
        "max error",
        "median ms",
        "expansions/s",
    )
    rows = [
        (
            r.map_name,
            r.algorithm,
            str(r.checked),
            str(len(r.mismatches)),
            f"{r.max_error:.1e}",
            f"{r.median_ms:.3f}",
            f"{r.expansions_per_s:.3g}",
        )
        for r in reports
    ]
    print(markdown_table(columns, rows, "llrrrrr"))
    for r in reports:
        for m in r.mismatches[:5]:
            print(
                f"MISMATCH {r.map_name} {r.algorithm} #{m.index}: {m.start} -> {m.goal} "
                f"expected {m.expected}, got {m.got} ({m.status})"
            )


FIRST_PLAN = """
import time
t0 = time.perf_counter()
import numpy as np
import zenav.planning.astar as astar
from zenav.costmap import InflationParams, inflate
from zenav.grid import OccupancyGrid
t1 = time.perf_counter()
costmap = inflate(OccupancyGrid(np.zeros((20, 20), dtype=np.int8), 0.05), InflationParams())
plan = astar.plan_cells(costmap, (0, 0), (19, 19))
t2 = time.perf_counter()
assert plan.ok
print(t1 - t0, t2 - t1)
"""


def first_plan_latency(runs: int = 5) -> list[tuple[float, float]]:
    """(import s, first plan s) in fresh interpreters; a first untimed run warms the numba cache."""
    times = []
    for i in range(runs + 1):
        out = subprocess.run(
            [sys.executable, "-c", FIRST_PLAN], check=True, capture_output=True, text=True
        )
        if i > 0:
            imported, planned = (float(v) for v in out.stdout.split())
            times.append((imported, planned))
    return times


def print_latency(times: list[tuple[float, float]]) -> None:
    totals = sorted(a + b for a, b in times)
    columns = ("run", "import zenav.planning.astar (s)", "first plan (s)", "total (s)")
    rows = [
        (str(i), f"{imported:.3f}", f"{planned:.3f}", f"{imported + planned:.3f}")
        for i, (imported, planned) in enumerate(times, start=1)
    ]
    print(markdown_table(columns, rows, "rrrr"))
    print(f"\nmedian total {statistics.median(totals):.3f} s (numba cache warm, fresh processes)")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("mode", nargs="?", choices=["grid", "movingai", "latency"], default="grid")
    parser.add_argument(
        "--data", type=Path, default=default_data_dir(), help="the shared data folder"
    )
    parser.add_argument("--queries", type=int, default=30, help="queries per map")
    parser.add_argument(
        "--reference-queries", type=int, default=3, help="queries for the slow reference"
    )
    parser.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    args = parser.parse_args(argv)
    if args.mode == "latency":
        times = first_plan_latency()
        if args.json:
            print(json.dumps([{"import_s": a, "first_plan_s": b} for a, b in times]))
        else:
            print_latency(times)
        return 0
    if args.mode == "movingai":
        reports = run_movingai_sets(args.data)
        if args.json:
            print(json.dumps([asdict(r) for r in reports], indent=2, default=str))
        else:
            print_movingai(reports)
        return 1 if any(r.mismatches for r in reports) else 0
    results = run_grid(args.data, args.queries, min(args.reference_queries, args.queries))
    if args.json:
        print(json.dumps([asdict(r) for r in results], indent=2))
    else:
        for result in results:
            print_map(result)
    return 1 if any(r.cost_mismatches for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
