"""Where landmarks pay: their build time and memory against what they save a long query, per map.

    python -m bench.landmark_payoff [--data DIR] [--queries N] [--json]

On the costmaps the planner service plans on (the robot's 0.22 m plus the footprint padding
inscribed, :func:`~zenav.sim.runner.route_costmap`) of the Nav2 warehouse, Willow Garage (unknown
space as walls), the committed office, clutter and room maps, and on the benchmark's seeded
1000 x 1000 grid with 20 % obstacles (binary), it builds a map planner with 0, 4, 8 and 16
landmarks and times the map's long queries (:mod:`bench.plan_queries`): JPS+ on the binary
grid, and A* at ``cost_weight`` 1 with landmarks measured at that weight. A query saves the
difference of the medians; the landmarks pay once a map has served their build time over that
many queries. ``GlobalPlannerParams.landmarks="auto"`` is chosen from these figures.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from bench.astar_bench import BINARY, random_grid
from bench.plan_queries import Query, class_queries
from zenav.costmap import Costmap, inflate
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.mapio import load_map
from zenav.planning.astar import Algorithm
from zenav.planning.global_planner import AUTO_LANDMARKS
from zenav.planning.grid_planner import GridPlanner, load_kernels
from zenav.shipped import data_folder, maps_folder
from zenav.sim.runner import RunSettings, route_costmap
from zenav.tables import markdown_table

COUNTS = (0, 4, 8, 16)
COST_WEIGHT = 1.0


@dataclass
class Payoff:
    """One map, one kind of plan: per landmark count, build ms, MB and the long queries' median."""

    map_name: str
    cells: int
    plans: str
    queries: int
    build_ms: dict[int, float]
    megabytes: dict[int, float]
    long_ms: dict[int, float]


def _route(grid: OccupancyGrid) -> Costmap:
    return route_costmap(grid, 0.22, RunSettings().footprint_padding)


def payoff_maps(data: Path) -> list[tuple[str, Costmap]]:
    willow = load_map(data / "maps" / "willow" / "willow-2010-02-18-0.10.yaml")
    walls = np.where(willow.data < 0, np.int8(OCCUPIED), willow.data)
    maps = maps_folder()
    return [
        ("random 1000 x 1000, 20 % (binary)", inflate(random_grid(), BINARY)),
        ("Nav2 warehouse", _route(load_map(data / "maps" / "nav2" / "warehouse.yaml"))),
        ("office (committed)", _route(load_map(maps / "office.yaml"))),
        ("Willow Garage", _route(OccupancyGrid(walls, willow.resolution, willow.origin))),
        ("clutter_00 (committed)", _route(load_map(maps / "crossing" / "clutter_00.yaml"))),
        ("room (committed)", _route(load_map(maps / "room.yaml"))),
    ]


def _median_ms(planner: GridPlanner, queries: list[Query], cost_weight: float) -> float:
    algorithm: Algorithm = "jps" if cost_weight == 0.0 else "astar"
    planner.plan(*queries[0], cost_weight=cost_weight, algorithm=algorithm)  # warm the arrays
    times = []
    for query in queries:
        t0 = time.perf_counter()
        planner.plan(*query, cost_weight=cost_weight, algorithm=algorithm)
        times.append((time.perf_counter() - t0) * 1e3)
    return statistics.median(times)


def measure(name: str, costmap: Costmap, count: int, cost_weight: float) -> Payoff:
    queries = class_queries(costmap, count, 1)["long"]
    plans = "JPS+" if cost_weight == 0.0 else f"A*, cost_weight {cost_weight:g}"
    result = Payoff(name, costmap.cost.size, plans, len(queries), {}, {}, {})
    for landmarks in COUNTS:
        planner = GridPlanner(costmap, landmark_cost_weight=cost_weight)
        planner.build_jump_table()
        t0 = time.perf_counter()
        planner.build_landmarks(landmarks)
        result.build_ms[landmarks] = (time.perf_counter() - t0) * 1e3
        result.megabytes[landmarks] = planner.landmarks.nbytes / 1e6
        if queries:
            result.long_ms[landmarks] = _median_ms(planner, queries, cost_weight)
    return result


def run_payoff(data: Path, count: int) -> list[Payoff]:
    load_kernels()
    out = []
    for name, costmap in payoff_maps(data):
        out.append(measure(name, costmap, count, 0.0))
        out.append(measure(name, costmap, count, COST_WEIGHT))
    return out


def print_payoff(results: list[Payoff]) -> None:
    columns = (
        "map",
        "cells",
        "plans",
        *(f"{k} landmarks: long ms" for k in COUNTS),
        *(f"{k}: build s / MB" for k in COUNTS[1:]),
        f"{AUTO_LANDMARKS}: queries to pay",
    )
    rows = []
    for r in results:
        saved = r.long_ms.get(0, float("nan")) - r.long_ms.get(AUTO_LANDMARKS, float("nan"))
        pays = f"{r.build_ms[AUTO_LANDMARKS] / saved:.0f}" if saved > 0 else "never"
        rows.append(
            (
                r.map_name,
                f"{r.cells / 1e6:.2f} M",
                r.plans,
                *(f"{r.long_ms[k]:.2f}" if k in r.long_ms else "n/a" for k in COUNTS),
                *(f"{r.build_ms[k] / 1e3:.2f} / {r.megabytes[k]:.0f}" for k in COUNTS[1:]),
                pays,
            )
        )
    print(markdown_table(columns, rows, "lrl" + "r" * (len(columns) - 3)))
    print(
        "\nMedians of the long queries on one map planner per count (JPS+ table built); the "
        "landmarks' build is setup, once per map. 'queries to pay': the build time of auto's "
        f"{AUTO_LANDMARKS} landmarks over what they save a long query."
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--data", type=Path, default=data_folder(), help="the shared data folder")
    parser.add_argument("--queries", type=int, default=10, help="long queries per map")
    parser.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    args = parser.parse_args(argv)
    results = run_payoff(args.data, args.queries)
    if args.json:
        print(json.dumps([asdict(r) for r in results], indent=2))
    else:
        print_payoff(results)
    return 0


if __name__ == "__main__":
    sys.exit(main())
