"""The services' cost over Zenoh: plan queries and lockstep missions, each against in-process.

    python -m bench.services_bench plan [--data DIR] [--pairs N] [--repeats K] [--json]
    python -m bench.services_bench lockstep [SCENARIO...] [--repeats K] [--json]

``plan``: PlanRequest -> PlanResult round trips to the global-planner service (``zenav run
global-planner`` and ``zenav run map`` as processes, pointed by a config file at the Nav2
warehouse map, ``$ZENAV_DATA/maps/nav2/warehouse.yaml``) against the same plan made here
(a :class:`~zenav.navigation.replanner.MapPlanner` on the costmap the service plans on, the
service's planning code path, set up before the first plan; the queries start once the service
holds the map and its landmarks, measured on a worker thread, up to :data:`FIRST_ANSWER_S`; its
first answers are ``python -m bench.planner_start``'s). Seeded
start/goal pairs of that map's free space, the two alternating, medians of ``repeats`` per pair;
the service's own handler time (its health) is shown apart.

``lockstep``: simulated seconds per wall second of a lockstep mission across the four services
(map, global-planner, local-apf, robot-bridge as processes; the trajectory is ``zenav sim``'s
bit for bit) against ``zenav sim F --planner hybrid``'s run in this process, on committed
scenarios. Process start-up is not timed: the goal is sent once every service is alive, the
local-apf and global-planner hold the map and the local-apf has odometry. Nor are the services'
first calls (fresh processes load their compiled kernels then, the route is first planned): the
clock starts at the ground truth of the mission's first step and stops at its final status, the
simulated time counted over the same span. The whole mission's wall time, from the goal's put,
is shown too. The in-process figure is the median of warm runs (kernels loaded by a first one).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import queue
import statistics
import sys
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import zenoh

from zenav.choices import PlannerName
from zenav.costmap import Costmap
from zenav.mapio import load_map
from zenav.messages import (
    Goal,
    GroundTruth,
    Header,
    NavigationStatus,
    PlanRequest,
    PlanResult,
    PlanStatus,
    Pose2D,
    decode,
    encode,
)
from zenav.navigation.replanner import MapPlanner, plan_route
from zenav.planning.global_planner import GlobalPlannerParams
from zenav.services.config import load_config
from zenav.services.local_net import LocalNetwork, local_network
from zenav.services.planner_server import BUILDING_LANDMARKS, planning_setup
from zenav.shipped import data_folder
from zenav.sim.runner import RunSettings, route_costmap, run
from zenav.sim.scenario import load_scenario

REPO = Path(__file__).resolve().parents[1]
WAREHOUSE = Path("maps") / "nav2" / "warehouse.yaml"
LOCKSTEP_SCENARIOS = (
    "scenarios/demo/office_doorway.yaml",
    "scenarios/generated/gen002_room_00_static.yaml",
    "scenarios/generated/gen003_room_00_dynamic.yaml",
)
START_SEARCH_M = 0.5
MIN_PAIR_M = 10.0
"""Start/goal pairs at least this far apart (straight line), so each plan crosses the map."""
FIRST_ANSWER_S = 300.0
"""How long the service may take to hold the map and its landmarks (on the warehouse, the JPS+
table and 16 landmarks: seconds on a loaded machine)."""
MISSION_TIMEOUT_S = 600.0


# ----------------------------------------------------------------- plan queries


@dataclass
class PlanPair:
    """One start/goal pair, its route's length and the medians (ms) of the plan made in-process
    and of the service's round trip."""

    start: tuple[float, float]
    goal: tuple[float, float]
    route_m: float
    in_process_ms: float
    service_ms: float

    @property
    def ratio(self) -> float:
        return self.service_ms / self.in_process_ms


@dataclass
class PlanReport:
    map: str
    repeats: int
    pairs: list[PlanPair]
    in_process_ms: float
    service_ms: float
    handler_p50_ms: float
    """The global-planner's own time per query (decode, plan, encode), from its health."""

    @property
    def ratio(self) -> float:
        return self.service_ms / self.in_process_ms


def _pairs(
    costmap: Costmap, params: GlobalPlannerParams, count: int, seed: int
) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """``count`` seeded solvable (start, goal, route length) pairs in the free space."""
    rng = np.random.default_rng(seed)
    free = np.argwhere(costmap.traversable)
    grid = costmap.grid
    found: list[tuple[np.ndarray, np.ndarray, float]] = []
    for _ in range(50 * count):
        a, b = (grid.cells_to_world(free[rng.integers(len(free))][None, :])[0] for _ in "ab")
        if float(np.hypot(*(a - b))) < MIN_PAIR_M:
            continue
        plan = plan_route(costmap, tuple(a), tuple(b), params, START_SEARCH_M)
        if plan.ok:
            length = plan.route.length_m if plan.route is not None else plan.grid_plan.length_m
            found.append((a, b, float(length)))
            if len(found) == count:
                break
    return found


def plan_bench(data: Path, count: int, repeats: int, seed: int = 0) -> PlanReport:
    """Plan ``count`` seeded pairs ``repeats`` times each, here and through the service."""
    map_file = (data / WAREHOUSE).resolve()
    if not map_file.is_file():
        raise SystemExit(f"{map_file}: not found; set ZENAV_DATA to the shared data folder")
    with tempfile.TemporaryDirectory() as folder:
        config_file = Path(folder) / "planner.yaml"
        config_file.write_text(f"map:\n  file: {json.dumps(str(map_file))}\n")
        setup, radius = planning_setup(load_config(config_file), None)
        costmap = route_costmap(load_map(map_file), radius, setup.padding)
        pairs = _pairs(costmap, setup.planner, count, seed)
        held = MapPlanner(costmap, setup.planner)  # what the service sets up as the map arrives
        services = ("map", "global-planner")
        with local_network(services, ["--config", str(config_file)]) as net:
            net.wait_until(
                "global-planner holding the map and its landmarks",
                lambda: net.received("global-planner", net.keys.map) and _planner_ready(net),
                FIRST_ANSWER_S,
            )
            rows = []
            request_id = 0
            for start, goal, length in pairs:
                local, remote = [], []
                for i in range(repeats + 1):  # the first of each: warm-up
                    tick = time.perf_counter()
                    held.plan(costmap, tuple(start), tuple(goal), START_SEARCH_M)
                    in_process = time.perf_counter() - tick
                    request_id += 1
                    request = PlanRequest(
                        header=Header(stamp=0), request_id=request_id,
                        start=Pose2D(float(start[0]), float(start[1])),
                        goal=(float(goal[0]), float(goal[1])), start_search=START_SEARCH_M,
                    )  # fmt: skip
                    payload = encode(request)
                    tick = time.perf_counter()
                    result = _ask(net, payload)
                    round_trip = time.perf_counter() - tick
                    if result.request_id != request_id or result.status is not PlanStatus.OK:
                        raise RuntimeError(f"plan {request_id}: {result.status}: {result.message}")
                    if i:
                        local.append(1e3 * in_process)
                        remote.append(1e3 * round_trip)
                a, b = (float(start[0]), float(start[1])), (float(goal[0]), float(goal[1]))
                rows.append(
                    PlanPair(a, b, length, statistics.median(local), statistics.median(remote))
                )
            health = net.health("global-planner")
    handler = health.keys[net.keys.plan].p50_ms if health and net.keys.plan in health.keys else 0.0
    return PlanReport(
        map=str(WAREHOUSE),
        repeats=repeats,
        pairs=rows,
        in_process_ms=statistics.median(p.in_process_ms for p in rows),
        service_ms=statistics.median(p.service_ms for p in rows),
        handler_p50_ms=handler,
    )


def _planner_ready(net: LocalNetwork) -> bool:
    """Whether the global-planner plans as the in-process baseline does: with its landmarks."""
    health = net.health("global-planner")
    return health is not None and health.state != BUILDING_LANDMARKS


def _ask(net: LocalNetwork, payload: bytes, timeout_s: float = 30.0) -> PlanResult:
    """One plan query's reply (the first, valid one)."""
    for reply in net.session.get(net.keys.plan, payload=payload, timeout=timeout_s):
        if reply.ok is not None:
            return decode(reply.ok.payload.to_bytes(), PlanResult)
        error = reply.err.payload.to_bytes() if reply.err is not None else b""
        raise RuntimeError(f"plan query failed: {error!r}")
    raise RuntimeError(f"plan query: no reply within {timeout_s:g} s")


def render_plan(report: PlanReport) -> str:
    lines = [
        f"PlanRequest -> PlanResult on {report.map}: medians of {report.repeats} per pair",
        "",
        "| start | goal | route / m | in-process / ms | service round trip / ms | ratio |",
        "|---|---|---:|---:|---:|---:|",
    ]
    for p in report.pairs:
        lines.append(
            f"| ({p.start[0]:.1f}, {p.start[1]:.1f}) | ({p.goal[0]:.1f}, {p.goal[1]:.1f}) "
            f"| {p.route_m:.1f} | {p.in_process_ms:.2f} | {p.service_ms:.2f} | {p.ratio:.2f} |"
        )
    lines.append(
        f"| **median** | | | **{report.in_process_ms:.2f}** | **{report.service_ms:.2f}** "
        f"| **{report.ratio:.2f}** |"
    )
    rest = report.service_ms - report.handler_p50_ms
    lines += ["", f"The service's own handler time per query (p50 from its health: decode, "
              f"plan, PlanResult, reply) {report.handler_p50_ms:.2f} ms; the rest of the median "
              f"round trip, {rest:.2f} ms, is Zenoh both ways and the thread hops."]  # fmt: skip
    return "\n".join(lines)


# ----------------------------------------------------------------- lockstep speed


@dataclass
class LockstepRow:
    """One scenario: outcomes, simulated and wall seconds in-process (warm, median) and across
    the services (the timed span: after the first step, see the module docstring; and the whole
    mission from the goal's put, their first calls included)."""

    scenario: str
    sim_outcome: str
    services_outcome: str
    sim_time_s: float
    services_time_s: float
    in_process_wall_s: float
    services_timed_sim_s: float
    services_timed_wall_s: float
    services_mission_wall_s: float

    @property
    def in_process_speed(self) -> float:
        return self.sim_time_s / self.in_process_wall_s

    @property
    def services_speed(self) -> float:
        return self.services_timed_sim_s / self.services_timed_wall_s

    @property
    def ratio(self) -> float:
        return self.services_speed / self.in_process_speed


@dataclass
class Mission:
    """One lockstep mission across the services: its outcome and simulated time, and the
    timed span (simulated and wall s) from the end of its first step to its final status."""

    outcome: str
    time_s: float
    timed_sim_s: float
    timed_wall_s: float
    wall_s: float


def _in_process(path: Path, repeats: int) -> tuple[str, float, float]:
    """(outcome, simulated s, median wall s) of ``zenav sim F --planner hybrid``'s run, warm."""
    scenario = load_scenario(path)
    settings = RunSettings(planner=PlannerName.HYBRID)
    run(scenario, settings)  # warm-up: the compiled kernels loaded
    walls = []
    for _ in range(repeats):
        tick = time.perf_counter()
        result = run(scenario, settings)
        walls.append(time.perf_counter() - tick)
    return result.outcome.value, result.time_s, statistics.median(walls)


def _services_mission(path: Path) -> Mission:
    """One lockstep mission across the four services, started afresh."""
    scenario = load_scenario(path)
    services = ("map", "global-planner", "local-apf", "robot-bridge")
    flags = ["--scenario", str(path.resolve()), "--lockstep"]
    with local_network(services, flags) as net:
        keys = net.keys
        net.wait_until(
            "global-planner holding the map", lambda: net.received("global-planner", keys.map), 30
        )
        net.wait_until(
            "local-apf holding the map and odometry",
            lambda: net.received("local-apf", keys.map, keys.step),
            30.0,
        )
        statuses: queue.SimpleQueue[NavigationStatus] = queue.SimpleQueue()
        first: list[tuple[float, int]] = []  # (perf_counter, stamp) of the first step's truth

        def on_truth(sample: zenoh.Sample) -> None:
            now = time.perf_counter()
            stamp = decode(sample.payload.to_bytes(), GroundTruth).header.stamp
            if stamp > 0 and not first:
                first.append((now, stamp))

        subscribers = [
            net.session.declare_subscriber(
                keys.status, lambda s: statuses.put(decode(s.payload.to_bytes(), NavigationStatus))
            ),
            net.session.declare_subscriber(keys.truth, on_truth),
        ]
        goal = Goal(header=Header(stamp=0), goal_id="lockstep-bench",
                    pose=Pose2D(*scenario.goal), tolerance=scenario.goal_tolerance)  # fmt: skip
        tick = time.perf_counter()
        net.session.put(keys.goal, encode(goal))
        deadline = time.monotonic() + MISSION_TIMEOUT_S
        try:
            while True:
                net.check()
                if time.monotonic() > deadline:
                    raise RuntimeError(f"{path}: no final status in {MISSION_TIMEOUT_S:g} s")
                try:
                    status = statuses.get(timeout=0.5)
                except queue.Empty:
                    continue
                if status.goal_id == goal.goal_id and status.state.terminal:
                    end = time.perf_counter()
                    break
        finally:
            for subscriber in subscribers:
                subscriber.undeclare()
    if not first:
        raise RuntimeError(f"{path}: the mission ended before its first step")
    began, stamp = first[0]
    outcome = status.outcome.value if status.outcome is not None else "none"
    return Mission(outcome, status.time_s, status.time_s - stamp / 1e9, end - began, end - tick)


def lockstep_bench(paths: list[Path], repeats: int, local_repeats: int) -> list[LockstepRow]:
    """Each scenario in-process (``local_repeats`` warm runs) and across the services
    (``repeats`` missions, each on fresh processes); medians."""
    rows = []
    for path in paths:
        outcome, sim_time, in_process = _in_process(path, local_repeats)
        runs = [_services_mission(path) for _ in range(repeats)]
        median = statistics.median
        rows.append(LockstepRow(
            str(path.relative_to(REPO)) if path.is_relative_to(REPO) else str(path),
            outcome, runs[0].outcome, sim_time, runs[0].time_s, in_process,
            median(r.timed_sim_s for r in runs), median(r.timed_wall_s for r in runs),
            median(r.wall_s for r in runs),
        ))  # fmt: skip
    return rows


def render_lockstep(rows: list[LockstepRow], repeats: int, local_repeats: int) -> str:
    lines = [
        f"Lockstep missions, simulated s per wall s: in-process the median of {local_repeats} "
        f"warm runs, the services the median of {repeats} mission(s) on fresh processes, timed "
        "from the end of the first step (start-up and first calls not timed)",
        "",
        "| scenario | outcome (sim / services) | simulated / s | in-process / wall s "
        "| services / wall s (timed) | services, whole mission / wall s | in-process speed "
        "| services speed | services / in-process |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        same = "" if r.sim_time_s == r.services_time_s else f" (services {r.services_time_s:g})"
        lines.append(
            f"| {Path(r.scenario).stem} | {r.sim_outcome} / {r.services_outcome} "
            f"| {r.sim_time_s:.2f}{same} | {r.in_process_wall_s:.3f} "
            f"| {r.services_timed_wall_s:.2f} | {r.services_mission_wall_s:.2f} "
            f"| {r.in_process_speed:.1f} | {r.services_speed:.1f} | {r.ratio:.3f} |"
        )
    return "\n".join(lines)


# ----------------------------------------------------------------- command line


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = parser.add_subparsers(dest="command", required=True)
    plan = sub.add_parser("plan", help="plan queries against in-process planning")
    plan.add_argument("--data", type=Path, default=data_folder(), help="shared data folder")
    plan.add_argument("--pairs", type=int, default=5, help="start/goal pairs")
    plan.add_argument("--repeats", type=int, default=7, help="queries per pair (median)")
    plan.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    lockstep = sub.add_parser("lockstep", help="lockstep missions against zenav sim")
    lockstep.add_argument("scenarios", nargs="*", type=Path, help="scenario files")
    lockstep.add_argument("--repeats", type=int, default=1, help="missions per scenario (median)")
    lockstep.add_argument(
        "--local-repeats", type=int, default=5, help="in-process runs per scenario (median)"
    )
    lockstep.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    args = parser.parse_args(argv)
    if args.command == "plan":
        report = plan_bench(args.data, args.pairs, args.repeats)
        if args.json:
            out = asdict(report) | {"ratio": report.ratio}
            out["pairs"] = [asdict(p) | {"ratio": p.ratio} for p in report.pairs]
            print(json.dumps(out, indent=2))
        else:
            print(render_plan(report))
        return 0
    paths = [p.resolve() for p in args.scenarios] or [REPO / p for p in LOCKSTEP_SCENARIOS]
    rows = lockstep_bench(paths, args.repeats, args.local_repeats)
    if args.json:
        print(json.dumps([dataclasses.asdict(r) | {
            "in_process_speed": r.in_process_speed, "services_speed": r.services_speed,
            "ratio": r.ratio} for r in rows], indent=2))  # fmt: skip
    else:
        print(render_lockstep(rows, args.repeats, args.local_repeats))
    return 0


if __name__ == "__main__":
    sys.exit(main())
