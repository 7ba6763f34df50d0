"""Navigation speed benchmark: the hybrid's control step and a 60 s simulated run, with baselines.

    python -m bench.nav_speed [--repeats N] [--json]

Control step (tracker update + navigator step, as ``zenav sim`` times it): the hybrid on
Fig. 10(b) and two generated dynamic scenarios, at 360 and 720 lidar beams, each run to its
outcome (at most 60 simulated seconds). The baseline is Khatib's APF (``--planner apf``) on the same
scenario and scans, run alternately with the hybrid. Each figure is the median over the repeats of
one run's p50 or p99.

60 s run: a generated office scenario stopped after 60 simulated seconds (1200 cycles at 20 Hz),
wall time of the whole run (set-up included). The baseline is the simulator alone for the same
simulated time: lidar, moving obstacles and contact checks with the robot standing at the start,
no perception or planning. Medians over the repeats, the two alternating.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from zenav.choices import PlannerName
from zenav.local.types import Twist2D
from zenav.sim.runner import RunSettings, run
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
    hybrid_p50: float
    hybrid_p99: float
    apf_p50: float
    apf_p99: float

    @property
    def ratio(self) -> float:
        return self.hybrid_p50 / self.apf_p50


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


def scenario_with(path: str, beams: int) -> Scenario:
    """The scenario at ``path`` with ``beams`` lidar beams, stopped after ``SIM_SECONDS``."""
    scenario = load_scenario(REPO / path)
    lidar = dataclasses.replace(scenario.lidar, beams=beams)
    return dataclasses.replace(scenario, lidar=lidar, timeout=min(scenario.timeout, SIM_SECONDS))


def step_percentiles(scenario: Scenario, planner: PlannerName) -> tuple[float, float]:
    """(p50, p99) in ms of one run's control steps."""
    steps = run(scenario, RunSettings(planner=planner, record_trajectory=False)).control_step_ms
    return float(np.percentile(steps, 50)), float(np.percentile(steps, 99))


def bench_steps(path: str, beams: int, repeats: int) -> StepResult:
    scenario = scenario_with(path, beams)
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
        path,
        beams,
        median(PlannerName.HYBRID, 0),
        median(PlannerName.HYBRID, 1),
        median(PlannerName.APF, 0),
        median(PlannerName.APF, 1),
    )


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
    scenario = scenario_with(LONG_SCENARIO, beams)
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


def print_tables(steps: list[StepResult], walls: list[WallResult], repeats: int) -> None:
    print(f"\n### Control step (medians of {repeats} runs each)\n")
    step_columns = (
        "scenario",
        "beams",
        "hybrid p50 / ms",
        "hybrid p99 / ms",
        "apf p50 / ms",
        "apf p99 / ms",
        "hybrid / apf (p50)",
    )
    step_rows = [
        (
            Path(s.scenario).stem,
            str(s.beams),
            f"{s.hybrid_p50:.3f}",
            f"{s.hybrid_p99:.3f}",
            f"{s.apf_p50:.3f}",
            f"{s.apf_p99:.3f}",
            f"{s.ratio:.2f}",
        )
        for s in steps
    ]
    print(markdown_table(step_columns, step_rows, "lrrrrrr"))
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
    parser.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    args = parser.parse_args(argv)
    steps = [bench_steps(path, beams, args.repeats) for beams in BEAMS for path in STEP_SCENARIOS]
    walls = [bench_wall(beams, args.repeats) for beams in BEAMS]
    if args.json:
        print(
            json.dumps(
                {
                    "control_step": [asdict(s) | {"ratio": s.ratio} for s in steps],
                    "sim_60s": [asdict(w) | {"ratio": w.ratio} for w in walls],
                },
                indent=2,
            )
        )
    else:
        print_tables(steps, walls, args.repeats)
    return 0


if __name__ == "__main__":
    sys.exit(main())
