"""Global-planner benchmark: zenav's grid searches against pyastar2d and a pure-Python A*.

    python -m bench.astar_bench [grid] [--data DIR] [--queries N] [--reference-queries K] [--json]
    python -m bench.astar_bench movingai [--data DIR] [--json]
    python -m bench.astar_bench latency [--runs N]

``grid`` plans seeded solvable queries, short, medium and long apart (:mod:`bench.plan_queries`),
on (a) the Nav2 warehouse (no inflation: a binary grid, unknown space traversable) and (b) a
seeded 1000 x 1000 grid with 20 % obstacles, with every zenav search: one-off plans (``zenav
plan``: the grid padded and the arrays allocated per plan, JPS scanning online) and a planner
per map (:class:`~zenav.planning.grid_planner.GridPlanner`, as the planner service holds it:
A*, JPS+ and both with landmark bounds; and the service configuration, the map planner the
service holds with its default parameters). It prints median times per class, the long queries'
time split into setup, search and path extraction, pyastar2d's times on the same queries in the
same run, and a verdict per target. Every zenav search must find the same cost on every query,
and the pure-Python reference the same on the first queries of each class. Cost-aware plans
(``cost_weight`` 1, the maps inflated) are timed on their long queries too. ``movingai`` plans
every scenario of the five Moving AI sets, by length class, and reports mismatches against the
optimal lengths (there must be none). ``latency`` times, in fresh processes with numba's cache
warm, the kernels' loading and the first plan against the steady-state plan, one-off and as the
planner service plans (:mod:`bench.plan_latency`).

pyastar2d solves an easier problem than zenav: every move, diagonal or not, costs the weight of
the cell entered (no sqrt(2)), and diagonals may cut corners. Its times are a yardstick, not a
like-for-like comparison; it does not report expansions.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import pyastar2d

from bench.plan_latency import print_latency, run_latency
from bench.plan_queries import CLASSES, Query, class_queries
from bench.reference_astar import reference_astar
from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.mapio import load_map
from zenav.planning.astar import GridPlan
from zenav.planning.global_planner import GlobalPlannerParams, map_planner
from zenav.planning.grid_planner import GridPlanner, plan_cells
from zenav.planning.movingai_bench import MovingAiReport, run_movingai
from zenav.shipped import data_folder
from zenav.tables import markdown_table

BINARY = InflationParams(robot_radius=0.0, inflation_radius=0.0)
MOVINGAI_SETS = ["arena", "den312d", "Berlin_1_256", "random512-10-0", "maze512-1-0"]
LANDMARKS = 16
"""Landmarks of the map planners that use them (more: fewer expansions, longer setup)."""
COST_WEIGHT = 1.0
REFERENCE = "pure-Python A* (bench/reference_astar.py), first queries of each class only"
SERVICE = "service configuration"
"""The map planner the planner service holds with its default parameters
(:func:`~zenav.planning.global_planner.map_planner`: JPS+ table, ``landmarks="auto"``)."""
TARGET_RATIO = 1.0
"""Long queries: at most this times pyastar2d's median time."""
Planner = Callable[[Query], GridPlan]


@dataclass
class PlannerResult:
    """One planner on one map: median ms per class, and the long queries' medians."""

    planner: str
    median_ms: dict[str, float]
    long_expansions: float | None = None
    long_split_ms: tuple[float, float, float] | None = None  # setup, search, extract
    long_vs_pyastar2d: float | None = None


@dataclass
class MapResult:
    name: str
    shape: tuple[int, int]
    queries: dict[str, int]
    planners: list[PlannerResult]
    cost_mismatches: int
    reference_checked: int
    setup_ms: dict[str, float]
    bytes_per_cell: dict[str, float]
    cost_aware: list[PlannerResult] = field(default_factory=list)
    cost_aware_setup_ms: dict[str, float] = field(default_factory=dict)
    cost_aware_bytes_per_cell: dict[str, float] = field(default_factory=dict)


def random_grid(size: int = 1000, density: float = 0.2, seed: int = 0) -> OccupancyGrid:
    rng = np.random.default_rng(seed)
    data = np.where(rng.random((size, size)) < density, OCCUPIED, 0).astype(np.int8)
    return OccupancyGrid(data, 1.0)


def _timed(planner: Planner, query: Query) -> tuple[float, GridPlan]:
    t0 = time.perf_counter()
    plan = planner(query)
    return (time.perf_counter() - t0) * 1e3, plan


def _planners(
    costmap: Costmap, landmarks: int, cost_weight: float
) -> tuple[dict[str, Planner], dict[str, float], dict[str, GridPlanner]]:
    """The zenav searches to time, the per-map setup each needs (ms) and the map planners."""
    plain = GridPlanner(costmap)
    t0 = time.perf_counter()
    plain.build_jump_table()
    table_ms = (time.perf_counter() - t0) * 1e3
    bounded = GridPlanner(costmap, landmarks=landmarks)
    bounded.build_jump_table()
    params = GlobalPlannerParams(cost_weight=cost_weight)
    service = map_planner(costmap, params)
    setup = {
        "map planner": plain.setup_ms,
        "JPS+ table": table_ms,
        "landmarks": bounded.setup_ms,
        SERVICE: service.setup_ms,
    }
    lm = f" + {landmarks} landmarks"
    service_row = (
        f"{SERVICE}: {params.search}, {service.landmarks.shape[1]} landmarks",
        lambda q: service.plan(*q, cost_weight=cost_weight, algorithm=params.search),
    )
    if cost_weight > 0.0:
        weighted = GridPlanner(costmap, landmarks=landmarks, landmark_cost_weight=cost_weight)
        setup[f"landmarks at cost_weight {cost_weight:g}"] = weighted.setup_ms
        planners: dict[str, Planner] = {
            "A* one-off": lambda q: plan_cells(costmap, *q, cost_weight=cost_weight),
            "A* map planner": lambda q: plain.plan(*q, cost_weight=cost_weight),
            f"A* map planner{lm}": lambda q: bounded.plan(*q, cost_weight=cost_weight),
            f"A* map planner{lm} at cost_weight {cost_weight:g}": lambda q: weighted.plan(
                *q, cost_weight=cost_weight
            ),
            service_row[0]: service_row[1],
        }
        return (
            planners,
            setup,
            {"map planner": plain, f"map planner{lm} (weighted)": weighted, SERVICE: service},
        )
    else:
        planners = {
            "A* one-off": lambda q: plan_cells(costmap, *q),
            "JPS one-off (zenav plan)": lambda q: plan_cells(costmap, *q, algorithm="jps"),
            "A* map planner": lambda q: plain.plan(*q),
            "JPS+ map planner": lambda q: plain.plan(*q, algorithm="jps"),
            f"A* map planner{lm}": lambda q: bounded.plan(*q),
            f"JPS map planner{lm}, online scans": lambda q: bounded.plan(
                *q, algorithm="jps", precomputed=False
            ),
            f"JPS+ map planner{lm}": lambda q: bounded.plan(*q, algorithm="jps"),
            service_row[0]: service_row[1],
        }
    return planners, setup, {"map planner": plain, f"map planner{lm}": bounded, SERVICE: service}


def _weights(costmap: Costmap, cost_weight: float) -> np.ndarray:
    """pyastar2d's cell weights for the same costmap (>= 1; inf where zenav may not go)."""
    weights = 1.0 + cost_weight * costmap.cost.astype(np.float32) / 252.0
    return np.where(costmap.traversable, weights, np.inf).astype(np.float32)


def bench_costmap(
    costmap: Costmap,
    queries: dict[str, list[Query]],
    reference_queries: int,
    landmarks: int,
    cost_weight: float = 0.0,
) -> tuple[list[PlannerResult], int, int, dict[str, float], dict[str, GridPlanner]]:
    """Time every planner and pyastar2d on ``queries``; (results, cost mismatches, queries the
    reference checked, per-map setup ms, the map planners)."""
    planners, setup, map_planners = _planners(costmap, landmarks, cost_weight)
    weights = _weights(costmap, cost_weight)
    first = next(q for qs in queries.values() for q in qs)
    for planner in planners.values():  # load the compiled kernels before timing
        planner(first)
    pyastar2d.astar_path(weights, *first, allow_diagonal=True)
    free_lists = costmap.traversable.tolist()
    res = costmap.grid.resolution
    times: dict[str, dict[str, list[float]]] = {n: {c: [] for c in CLASSES} for n in planners}
    times["pyastar2d"] = {c: [] for c in CLASSES}
    times[REFERENCE] = {c: [] for c in CLASSES}
    long_plans: dict[str, list[GridPlan]] = {n: [] for n in planners}
    mismatches = checked = 0
    for name in CLASSES:
        for i, query in enumerate(queries[name]):
            costs = []
            for planner_name, planner in planners.items():
                ms, plan = _timed(planner, query)
                times[planner_name][name].append(ms)
                costs.append(plan.cost)
                if name == "long":
                    long_plans[planner_name].append(plan)
            t0 = time.perf_counter()
            pyastar2d.astar_path(weights, *query, allow_diagonal=True)
            times["pyastar2d"][name].append((time.perf_counter() - t0) * 1e3)
            if i < reference_queries and cost_weight == 0.0:
                t0 = time.perf_counter()
                costs.append(reference_astar(free_lists, *query, res)[0])
                times[REFERENCE][name].append((time.perf_counter() - t0) * 1e3)
                checked += 1
            mismatches += max(costs) - min(costs) > 1e-9 * max(1.0, min(costs))
    py_long = _median(times["pyastar2d"]["long"])
    results = []
    for planner_name in [*planners, "pyastar2d", *([REFERENCE] if checked else [])]:
        medians = {c: _median(times[planner_name][c]) for c in CLASSES}
        result = PlannerResult(planner_name, medians)
        plans = long_plans.get(planner_name)
        if plans:
            result.long_expansions = statistics.median(p.expansions for p in plans)
            result.long_split_ms = (
                statistics.median(p.setup_ms for p in plans),
                statistics.median(p.search_ms for p in plans),
                statistics.median(p.extract_ms for p in plans),
            )
        if planner_name != REFERENCE:
            result.long_vs_pyastar2d = medians["long"] / py_long if py_long > 0 else None
        results.append(result)
    return results, mismatches, checked, setup, map_planners


def _median(values: list[float]) -> float:
    return statistics.median(values) if values else float("nan")


def bytes_per_cell(costmap: Costmap, planner: GridPlanner) -> float:
    """A map planner's arrays (padded grid, search arrays, JPS+ table, landmarks) and the
    costmap's own (occupancy, cost, clearance), per cell."""
    inputs = costmap.grid.data.nbytes + costmap.cost.nbytes + costmap.clearance.nbytes
    return (planner.nbytes + inputs) / costmap.cost.size


def bench_map(
    name: str,
    grid: OccupancyGrid,
    inflation: InflationParams,
    count: int,
    seed: int,
    reference_queries: int,
    landmarks: int,
) -> MapResult:
    costmap = inflate(grid, BINARY)
    queries = class_queries(costmap, count, seed)
    results, mismatches, checked, setup, planners = bench_costmap(
        costmap, queries, reference_queries, landmarks
    )
    memory = {k: bytes_per_cell(costmap, p) for k, p in planners.items()}
    inflated = inflate(grid, inflation)
    long_only = {"short": [], "medium": [], "long": class_queries(inflated, count, seed)["long"]}
    aware, aware_mismatches, _, aware_setup, aware_planners = bench_costmap(
        inflated, long_only, 0, landmarks, cost_weight=COST_WEIGHT
    )
    sizes = {c: len(q) for c, q in queries.items()}
    shape = (grid.height, grid.width)
    return MapResult(
        name,
        shape,
        sizes,
        results,
        mismatches + aware_mismatches,
        checked,
        setup,
        memory,
        aware,
        aware_setup,
        {k: bytes_per_cell(inflated, p) for k, p in aware_planners.items()},
    )


def _fmt(value: float | None, spec: str) -> str:
    return "n/a" if value is None or value != value else format(value, spec)


def _rows(results: list[PlannerResult], classes: tuple[str, ...]) -> list[tuple[str, ...]]:
    rows = []
    for p in results:
        split = p.long_split_ms
        rows.append(
            (
                p.planner,
                *(_fmt(p.median_ms[c], ".2f") for c in classes),
                _fmt(p.long_expansions, ".0f"),
                " / ".join(f"{v:.2f}" for v in split) if split else "n/a",
                _fmt(p.long_vs_pyastar2d, ".3g"),
            )
        )
    return rows


def verdict(results: list[PlannerResult], label: str, service: bool = False) -> str:
    """The target's sentence for one map: met or not, with the figures, by the fastest zenav
    search or (``service``) by what the planner service runs."""
    zenav = [p for p in results if p.planner != "pyastar2d" and p.long_vs_pyastar2d is not None]
    py = next(p for p in results if p.planner == "pyastar2d").median_ms["long"]
    if service:
        best = next(p for p in zenav if p.planner.startswith(SERVICE))
        who = f"as the planner service runs it ({best.planner})"
    else:
        best = min(zenav, key=lambda p: p.long_vs_pyastar2d or float("inf"))
        who = f"the fastest zenav search, {best.planner},"
    ratio = best.long_vs_pyastar2d or float("inf")
    state = "met" if ratio <= TARGET_RATIO else "not met"
    return (
        f"- Target, {label}: long queries at most {TARGET_RATIO:.1f}x pyastar2d's median time: "
        f"{state}; {who} takes {best.median_ms['long']:.2f} ms"
        f" against pyastar2d's {py:.2f} ms ({ratio:.3g}x)."
    )


def print_map(result: MapResult) -> None:
    height, width = result.shape
    sizes = ", ".join(f"{n} {c}" for c, n in result.queries.items())
    print(f"\n### {result.name} ({height} x {width} cells; queries: {sizes})\n")
    columns = (
        "planner",
        "short ms",
        "medium ms",
        "long ms",
        "long: expansions",
        "long: setup / search / extract ms",
        "long: x pyastar2d",
    )
    print(markdown_table(columns, _rows(result.planners, CLASSES), "lrrrrrr"))
    setup = ", ".join(f"{k} {v:.1f} ms" for k, v in result.setup_ms.items())
    memory = ", ".join(f"{k} {v:.1f}" for k, v in result.bytes_per_cell.items())
    print(f"\nSet up once per map: {setup}. Bytes per cell (with the costmap's 10): {memory}.")
    print(
        f"Cost mismatches between the zenav searches on every query, and the pure-Python "
        f"reference on {result.reference_checked} of them: {result.cost_mismatches}."
    )
    print("Times are wall medians of the call; 'x pyastar2d' is this over pyastar2d's median.")
    print(f"\nCost-aware (cost_weight {COST_WEIGHT:g}, the map inflated), long queries:\n")
    columns_aware = ("planner", "long ms", *columns[4:])
    print(markdown_table(columns_aware, _rows(result.cost_aware, ("long",)), "lrrrr"))
    setup = ", ".join(f"{k} {v:.1f} ms" for k, v in result.cost_aware_setup_ms.items())
    memory = ", ".join(f"{k} {v:.1f}" for k, v in result.cost_aware_bytes_per_cell.items())
    print(f"\nSet up once per map: {setup}. Bytes per cell: {memory}.")
    print()
    aware = f"cost-aware (cost_weight {COST_WEIGHT:g})"
    for service in (False, True):
        print(verdict(result.planners, "binary grid", service))
        print(verdict(result.cost_aware, aware, service))
    print(
        f"The {SERVICE}'s setup (JPS+ table and landmarks, built once when the map arrives, "
        f"never in a plan's time) is its 'Set up once per map' figure above."
    )


def run_grid(data: Path, count: int, reference_queries: int, landmarks: int) -> list[MapResult]:
    warehouse = load_map(data / "maps" / "nav2" / "warehouse.yaml")
    maps = [
        ("Nav2 warehouse (0.03 m)", warehouse, InflationParams()),
        (
            "random 1000 x 1000, 20 % obstacles",
            random_grid(),
            InflationParams(robot_radius=0.0, inflation_radius=3.0, cost_scaling_factor=1.0),
        ),
    ]
    return [
        bench_map(name, grid, inflation, count, seed, reference_queries, landmarks)
        for seed, (name, grid, inflation) in enumerate(maps, start=1)
    ]


def run_movingai_sets(data: Path) -> list[MovingAiReport]:
    root = data / "movingai"
    return [
        run_movingai(root / "maps" / f"{name}.map", root / "scen" / f"{name}.map.scen", algorithm=a)
        for name in MOVINGAI_SETS
        for a in ("astar", "jps")
    ]


def print_movingai(reports: list[MovingAiReport]) -> None:
    columns = (
        "set",
        "algorithm",
        "scenarios",
        "mismatches",
        "max error",
        *(f"{c} ms" for c in CLASSES),
        "expansions/s",
    )
    rows = [
        (
            r.map_name,
            r.algorithm,
            str(r.checked),
            str(len(r.mismatches)),
            f"{r.max_error:.1e}",
            *(_fmt(r.median_ms_by_class.get(c), ".3f") for c in CLASSES),
            f"{r.expansions_per_s:.3g}",
        )
        for r in reports
    ]
    print(markdown_table(columns, rows, "llrrrrrrr"))
    print(
        "\nJPS plans with the map's JPS+ table; classes as in the grid benchmark (long: start and"
    )
    print("goal more than 0.6 of the free space's height plus width apart); n/a: none in the set.")
    for r in reports:
        for m in r.mismatches[:5]:
            print(
                f"MISMATCH {r.map_name} {r.algorithm} #{m.index}: {m.start} -> {m.goal} "
                f"expected {m.expected}, got {m.got} ({m.status})"
            )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("mode", nargs="?", choices=["grid", "movingai", "latency"], default="grid")
    parser.add_argument("--data", type=Path, default=data_folder(), help="the shared data folder")
    parser.add_argument("--queries", type=int, default=20, help="queries per class and map")
    parser.add_argument(
        "--reference-queries", type=int, default=1, help="queries per class for the slow reference"
    )
    parser.add_argument("--landmarks", type=int, default=LANDMARKS, help="landmarks per map")
    parser.add_argument("--runs", type=int, default=5, help="fresh processes (latency)")
    parser.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    args = parser.parse_args(argv)
    if args.mode == "latency":
        runs = run_latency(args.runs, args.data)
        if args.json:
            print(json.dumps([asdict(r) for r in runs]))
        else:
            print_latency(runs)
        return 0
    if args.mode == "movingai":
        reports = run_movingai_sets(args.data)
        if args.json:
            print(json.dumps([asdict(r) for r in reports], indent=2, default=str))
        else:
            print_movingai(reports)
        return 1 if any(r.mismatches for r in reports) else 0
    results = run_grid(args.data, args.queries, args.reference_queries, args.landmarks)
    if args.json:
        print(json.dumps([asdict(r) for r in results], indent=2))
    else:
        for result in results:
            print_map(result)
    return 1 if any(r.cost_mismatches for r in results) else 0


if __name__ == "__main__":
    sys.exit(main())
