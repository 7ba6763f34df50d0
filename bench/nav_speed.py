"""Navigation speed benchmark: the hybrid's control step and a 60 s simulated run, with baselines.

    python -m bench.nav_speed [--repeats N] [--data DIR] [--case NAME ...] [--json]

Control step (tracker update + navigator step, as ``zenav sim`` times it): the hybrid on
Fig. 10(b) and two generated dynamic scenarios (small maps), on one of them with its map grown
six times (:data:`GROWN`: the same run bit for bit on 2.95 M cells), and on building-sized maps
of ``$ZENAV_DATA`` (:data:`BUILDINGS`: the Nav2 warehouse, the Willow Garage map as it is and
resampled three times finer), at 360 and 720 lidar beams, each run to its outcome (at most 60
simulated seconds). The baseline is Khatib's APF (``--planner apf``) on the same scenario and
scans, run alternately with the hybrid. Each figure is the median over the repeats of one run's
p50 or p99.

On the building maps walkers pace the robot's own route back and forth, starting from its far
end, so that they meet it head-on first (:mod:`bench.buildings`).

Replanning: what the navigator does in the control cycle that replans round a box on the route
of each building case (the costmap with the box re-inflated round it, the route, the test that
adopts it), against inflating the whole map with the box anew and planning on that. CPU time
of this thread (the shared machine's scheduling left out), medians of the repeats, the two
alternating.

60 s run: a generated office scenario stopped after 60 simulated seconds (1200 cycles at 20 Hz),
wall time of the whole run (set-up included). The baseline is the simulator alone for the same
simulated time: lidar, moving obstacles and contact checks with the robot standing at the start,
no perception or planning. Medians over the repeats, the two alternating.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import json
import statistics
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from bench.buildings import (
    BUILDINGS,
    GROWN,
    Building,
    building_grid,
    building_route,
    building_scenario,
    grown_scenario,
)
from zenav.choices import PlannerName
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.local.types import Twist2D
from zenav.navigation.lanes import Lane
from zenav.navigation.params import NavigatorParams
from zenav.navigation.replanner import InProcessPlanner, Replanner, plan_route
from zenav.navigation.route import RouteFollower
from zenav.planning.global_planner import GlobalPlannerParams
from zenav.shipped import data_folder
from zenav.sim.robot import SIMULATED_ROBOT
from zenav.sim.runner import RunSettings, route_costmap, run
from zenav.sim.scenario import Scenario, load_scenario
from zenav.tables import markdown_table

REPO = Path(__file__).resolve().parents[1]
STEP_SCENARIOS = (
    "scenarios/paper/fig10b_dynamic.yaml",
    "scenarios/generated/gen001_office_dynamic.yaml",
    "scenarios/generated/gen003_room_00_dynamic.yaml",
)


LONG_SCENARIO = "scenarios/generated/gen029_office_dynamic.yaml"
"""An office run the hybrid needs more than 60 s for, so the 60 s cut always applies."""
BEAMS = (360, 720)
SIM_SECONDS = 60.0


@dataclass
class StepResult:
    """Control-step times (ms) of the hybrid and the APF baseline on one scenario and beam count."""

    scenario: str
    beams: int
    cells: int
    hybrid_p50: float
    hybrid_p99: float
    apf_p50: float
    apf_p99: float

    @property
    def ratio(self) -> float:
        return self.hybrid_p50 / self.apf_p50


@dataclass
class ReplanResult:
    """One replan round a box on a building case's route (CPU ms), as the navigator makes it and
    by inflating the whole map with the box anew, and one with a lane across the route there
    (the route that crosses it, then the one round it)."""

    case: str
    cells: int
    replan_ms: float
    anew_ms: float
    lane_ms: float

    @property
    def ratio(self) -> float:
        return self.replan_ms / self.anew_ms


@dataclass
class WallResult:
    """Wall time (s) of the 60 s run and of the simulator alone over the same simulated time."""

    scenario: str
    beams: int
    cycles: int
    hybrid_s: float
    simulator_s: float

    @property
    def ratio(self) -> float:
        return self.hybrid_s / self.simulator_s


def scenario_with(scenario: Scenario, beams: int) -> Scenario:
    """``scenario`` with ``beams`` lidar beams, stopped after ``SIM_SECONDS``."""
    lidar = dataclasses.replace(scenario.lidar, beams=beams)
    return dataclasses.replace(scenario, lidar=lidar, timeout=min(scenario.timeout, SIM_SECONDS))


def step_cases(data: Path, folder: Path, only: list[str] | None) -> list[tuple[str, Scenario]]:
    """The control-step cases by name (those in ``only``, if given), maps made in ``folder``."""
    makers: dict[str, Callable[[], Scenario]] = {
        Path(p).stem: functools.partial(load_scenario, REPO / p) for p in STEP_SCENARIOS
    }
    grown = Path(GROWN[0]).stem + "_grown"
    makers[grown] = functools.partial(grown_scenario, *GROWN, folder)
    for b in BUILDINGS:
        makers[b.name] = functools.partial(building_scenario, b, data, folder)
    return [(name, make()) for name, make in makers.items() if not only or name in only]


def step_percentiles(scenario: Scenario, planner: PlannerName) -> tuple[float, float]:
    """(p50, p99) in ms of one run's control steps."""
    steps = run(scenario, RunSettings(planner=planner, record_trajectory=False)).control_step_ms
    return float(np.percentile(steps, 50)), float(np.percentile(steps, 99))


def bench_steps(name: str, scenario: Scenario, beams: int, repeats: int) -> StepResult:
    scenario = scenario_with(scenario, beams)
    cells = scenario.load_map().data.size
    planners = (PlannerName.HYBRID, PlannerName.APF)
    for planner in planners:  # load the compiled kernels and warm the caches
        step_percentiles(scenario, planner)
    samples: dict[PlannerName, list[tuple[float, float]]] = {p: [] for p in planners}
    for _ in range(repeats):
        for planner in planners:
            samples[planner].append(step_percentiles(scenario, planner))

    def median(planner: PlannerName, which: int) -> float:
        return statistics.median(s[which] for s in samples[planner])

    return StepResult(
        name,
        beams,
        cells,
        median(PlannerName.HYBRID, 0),
        median(PlannerName.HYBRID, 1),
        median(PlannerName.APF, 0),
        median(PlannerName.APF, 1),
    )


BOX = 0.2 * np.array([(x, y) for x in (-1.0, 0.0, 1.0) for y in (-1.0, 0.0, 1.0) if x or y])
"""The outline of a 0.4 m box, as a scan's blockers (m, from its centre)."""


def bench_replan(case: Building, data: Path, repeats: int) -> ReplanResult:
    """A replan from the start of ``case``'s route round :data:`BOX` a third of the way along."""
    grid = building_grid(case, data)
    radius, padding = SIMULATED_ROBOT.radius, RunSettings().footprint_padding
    costmap = route_costmap(grid, radius, padding)
    plan = building_route(case, grid)
    params = NavigatorParams()
    route = RouteFollower(plan, costmap, params, radius)
    here = (float(plan.path[0, 0]), float(plan.path[0, 1]))
    third = len(plan.path) // 3
    box = plan.path[third] + BOX
    lane = lane_across(plan.path, third + 1)

    planner = InProcessPlanner()  # set up at its first query (warm-up), as at a run's first plan

    def replan(lanes: tuple[Lane, ...] = ()) -> None:
        replanner = Replanner(planner, costmap, case.goal, params, 0.0)
        replanner.replan(0.0, here, box, abandon=False, lanes=lanes)
        replanner.collect(here, route)

    def anew() -> None:
        cells = grid.world_to_cells(box)
        blocked = grid.data.copy()
        blocked[cells[:, 0], cells[:, 1]] = OCCUPIED
        updated = OccupancyGrid(blocked, grid.resolution, grid.origin)
        anew_map = route_costmap(updated, radius, padding)
        plan_route(anew_map, here, case.goal, GlobalPlannerParams(), params.start_search)

    works = (("replan", replan), ("anew", anew), ("lane", lambda: replan((lane,))))
    times: dict[str, list[float]] = {name: [] for name, _ in works}
    for k in range(repeats + 1):  # the first round warms up
        for name, work in works[:: 1 if k % 2 else -1]:
            t0 = time.thread_time()
            work()
            if k:
                times[name].append(1e3 * (time.thread_time() - t0))
    medians = {name: statistics.median(values) for name, values in times.items()}
    return ReplanResult(
        case.name, grid.data.size, medians["replan"], medians["anew"], medians["lane"]
    )


def lane_across(path: npt.NDArray[np.float64], index: int) -> Lane:
    """A 2 m lane of a 0.3 m walker across ``path`` at its vertex ``index``."""
    a, b = path[index - 1], path[min(index + 1, len(path) - 1)]
    u = (b - a) / max(float(np.hypot(*(b - a))), 1e-9)
    normal = np.array([-u[1], u[0]])
    start, end = path[index] - normal, path[index] + normal
    return Lane((float(start[0]), float(start[1])), (float(end[0]), float(end[1])), 0.3)


def timed_run(scenario: Scenario) -> tuple[float, int]:
    """(wall s, cycles) of one hybrid run, set-up included."""
    t0 = time.perf_counter()
    result = run(scenario, RunSettings(record_trajectory=False))
    return time.perf_counter() - t0, result.cycles


def timed_simulator(scenario: Scenario, cycles: int) -> float:
    """Wall s of ``cycles`` world steps with a standing robot, scanning at the lidar rate."""
    t0 = time.perf_counter()
    world = scenario.world()
    for _ in range(cycles):
        world.scan()
        world.obstacle_snapshot()
        world.step(Twist2D(), scenario.dt)
    return time.perf_counter() - t0


def bench_wall(beams: int, repeats: int) -> WallResult:
    scenario = scenario_with(load_scenario(REPO / LONG_SCENARIO), beams)
    _, cycles = timed_run(scenario)  # warm-up
    timed_simulator(scenario, cycles)
    hybrid, simulator = [], []
    for _ in range(repeats):
        wall, cycles = timed_run(scenario)
        hybrid.append(wall)
        simulator.append(timed_simulator(scenario, cycles))
    return WallResult(
        LONG_SCENARIO, beams, cycles, statistics.median(hybrid), statistics.median(simulator)
    )


def print_tables(
    steps: list[StepResult], replans: list[ReplanResult], walls: list[WallResult], repeats: int
) -> None:
    print(f"\n### Control step (medians of {repeats} runs each)\n")
    step_columns = (
        "scenario",
        "beams",
        "map cells",
        "hybrid p50 / ms",
        "hybrid p99 / ms",
        "apf p50 / ms",
        "apf p99 / ms",
        "hybrid / apf (p50)",
    )
    step_rows = [
        (
            s.scenario,
            str(s.beams),
            f"{s.cells / 1e6:.2f} M",
            f"{s.hybrid_p50:.3f}",
            f"{s.hybrid_p99:.3f}",
            f"{s.apf_p50:.3f}",
            f"{s.apf_p99:.3f}",
            f"{s.ratio:.2f}",
        )
        for s in steps
    ]
    print(markdown_table(step_columns, step_rows, "lrrrrrrr"))
    if replans:
        print(f"\n### Replanning round a box on the route (medians of {repeats})\n")
        replan_columns = (
            "case", "map cells", "replan / CPU ms", "inflated anew / CPU ms", "ratio",
            "round a lane / CPU ms",
        )  # fmt: skip
        replan_rows = [
            (r.case, f"{r.cells / 1e6:.2f} M", f"{r.replan_ms:.2f}", f"{r.anew_ms:.2f}",
             f"{r.ratio:.2f}", f"{r.lane_ms:.2f}")
            for r in replans
        ]  # fmt: skip
        print(markdown_table(replan_columns, replan_rows, "lrrrrr"))
    if not walls:
        return
    print(f"\n### {SIM_SECONDS:g} s simulated at 20 Hz (medians of {repeats} runs)\n")
    wall_columns = (
        "scenario",
        "beams",
        "cycles",
        "hybrid run / s",
        "simulator alone / s",
        "run / simulator",
    )
    wall_rows = [
        (
            Path(w.scenario).stem,
            str(w.beams),
            str(w.cycles),
            f"{w.hybrid_s:.3f}",
            f"{w.simulator_s:.3f}",
            f"{w.ratio:.2f}",
        )
        for w in walls
    ]
    print(markdown_table(wall_columns, wall_rows, "lrrrrr"))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--repeats", type=int, default=5, help="runs per figure (median)")
    parser.add_argument(
        "--data", type=Path, default=data_folder(), help="the third-party data folder"
    )
    parser.add_argument(
        "--case", action="append", help="time only this control-step case (by name; repeatable)"
    )
    parser.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        cases = step_cases(args.data, Path(folder), args.case)
        steps = [
            bench_steps(name, scenario, beams, args.repeats)
            for beams in BEAMS
            for name, scenario in cases
        ]
    chosen = [b for b in BUILDINGS if not args.case or b.name in args.case]
    replans = [bench_replan(b, args.data, args.repeats) for b in chosen]
    walls = [] if args.case else [bench_wall(beams, args.repeats) for beams in BEAMS]
    if args.json:
        print(
            json.dumps(
                {
                    "control_step": [asdict(s) | {"ratio": s.ratio} for s in steps],
                    "replan": [asdict(r) | {"ratio": r.ratio} for r in replans],
                    "sim_60s": [asdict(w) | {"ratio": w.ratio} for w in walls],
                },
                indent=2,
            )
        )
    else:
        print_tables(steps, replans, walls, args.repeats)
    return 0


if __name__ == "__main__":
    sys.exit(main())
