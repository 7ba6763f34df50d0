"""From a building's map arriving to the planner service's first answer, and its long queries
while its landmarks are measured and after.

    python -m bench.planner_start [--data DIR] [--runs N] [--queries K] [--cost-weight W] [--json]

Each run starts ``zenav run global-planner`` as a process, twice: live, where the landmarks
(``landmarks="auto"``: 16 on the Nav2 warehouse's 1.7 M cells) are measured on a worker thread
and plans are answered without them meanwhile; and ``--lockstep``, where a plan waits for them,
as every plan did before they moved off the service's thread (the baseline, in the same run).
Once the service is alive, the bench puts the warehouse map on its map key and at once asks for
the first of ``K`` long queries (:func:`~bench.plan_queries.class_queries`), again on
``no_map``, until it is answered: the first answer's time counts from the put. It then
asks all ``K``, keeping the replies after which the health still says ``building_landmarks``;
the landmarks are ready (from the put) when it first says ``ok``, after a reply or, once all
``K`` are asked, polled for. Then it asks all ``K`` again, with them. Times are wall-clock
round trips over loopback Zenoh and the grid search's own time the reply reports, medians.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

from bench.plan_queries import class_queries
from zenav.mapio import load_map
from zenav.messages import Header, PlanRequest, PlanResult, PlanStatus, Pose2D, decode, encode
from zenav.services.config import ServicesConfig
from zenav.services.local_net import LocalNetwork, local_network
from zenav.services.map_server import map_message
from zenav.services.planner_server import BUILDING_LANDMARKS, planning_setup
from zenav.shipped import data_folder
from zenav.sim.runner import route_costmap
from zenav.tables import markdown_table

WAREHOUSE = Path("maps") / "nav2" / "warehouse.yaml"
WAIT_S = 300.0
"""The bound on every wait (an answer, the landmarks), on a loaded machine."""
ASK_AGAIN_S = 0.02
"""The pause before a plan the service could not make yet (no map, setting it up) is asked
again: short against the landmarks' seconds, long enough not to load the service meanwhile."""


@dataclass
class StartRun:
    """One service start: the first answer after the map's put and when the landmarks were
    ready (s), and the long queries' (round trip, grid search) times without landmarks (while
    they were measured) and with them (ms)."""

    mode: str
    first_answer_s: float
    landmarks_ready_s: float
    without_ms: list[tuple[float, float]]
    with_ms: list[tuple[float, float]]


def _requests(data: Path, count: int) -> tuple[bytes, list[PlanRequest]]:
    """The warehouse's map message and ``count`` long plan requests across it."""
    grid = load_map((data / WAREHOUSE).resolve())
    setup, radius = planning_setup(ServicesConfig(), None)
    costmap = route_costmap(grid, radius, setup.padding)
    requests = []
    for i, (a, b) in enumerate(class_queries(costmap, count, seed=0)["long"]):
        (x0, y0), (x1, y1) = grid.cell_to_world(a), grid.cell_to_world(b)
        start, goal = Pose2D(float(x0), float(y0)), (float(x1), float(y1))
        header = Header(stamp=0)
        requests.append(PlanRequest(header=header, request_id=i, start=start, goal=goal))
    return encode(map_message(grid)), requests


def _ask(net: LocalNetwork, request: PlanRequest) -> PlanResult:
    """The service's answer to ``request``, asked again while it has no map or is still
    setting it up (a lockstep planner waits for its landmarks)."""
    deadline = time.monotonic() + WAIT_S
    while time.monotonic() < deadline:
        for reply in net.session.get(net.keys.plan, payload=encode(request), timeout=WAIT_S):
            if reply.ok is not None:
                result = decode(reply.ok.payload.to_bytes(), PlanResult)
                if result.status is PlanStatus.OK:
                    return result
                if result.status not in (PlanStatus.NO_MAP, PlanStatus.PREPARING):
                    raise RuntimeError(f"plan {request.request_id}: {result.message}")
        net.check()
        time.sleep(ASK_AGAIN_S)
    raise RuntimeError(f"plan {request.request_id}: no answer within {WAIT_S:g} s")


def _timed(net: LocalNetwork, request: PlanRequest) -> tuple[float, float]:
    """A plan's round trip and its grid search's time as the service reports it (ms)."""
    tick = time.perf_counter()
    result = _ask(net, request)
    assert result.route is not None
    return 1e3 * (time.perf_counter() - tick), result.route.search.plan_time_ms


def _state(net: LocalNetwork) -> str:
    health = net.health("global-planner", 10.0)
    return health.state if health is not None else ""


def start_run(mode: str, config_file: Path, grid: bytes, requests: list[PlanRequest]) -> StartRun:
    """One start of the service in ``mode`` ("live" or "lockstep"); see the module docstring."""
    flags = ["--config", str(config_file), *(["--lockstep"] if mode == "lockstep" else [])]
    with local_network(["global-planner"], flags) as net:
        put = time.perf_counter()
        net.session.put(net.keys.map, grid)
        _ask(net, requests[0])
        first = time.perf_counter() - put
        without, ready = [], None
        for request in requests:
            elapsed = _timed(net, request)
            if _state(net) == BUILDING_LANDMARKS:
                without.append(elapsed)
            elif ready is None:
                ready = time.perf_counter() - put
        if ready is None:
            net.wait_until("the landmarks", lambda: _state(net) == "ok", WAIT_S)
            ready = time.perf_counter() - put
        with_landmarks = [_timed(net, request) for request in requests]
    return StartRun(mode, first, ready, without, with_landmarks)


def run_starts(data: Path, runs: int, count: int, cost_weight: float) -> list[StartRun]:
    """``runs`` rounds of a live start and a lockstep one, their order alternating."""
    grid, requests = _requests(data, count)
    out = []
    with tempfile.TemporaryDirectory() as folder:
        config_file = Path(folder) / "planner.yaml"
        config_file.write_text(f"global_planner: {{cost_weight: {cost_weight}}}\n")
        for i in range(runs):
            modes = ("live", "lockstep") if i % 2 == 0 else ("lockstep", "live")
            for mode in modes:
                out.append(start_run(mode, config_file, grid, requests))
                print(f"{mode}: first answer {out[-1].first_answer_s:.2f} s", file=sys.stderr)
    return out


def _median(values: list[float]) -> float:
    return statistics.median(values) if values else float("nan")


def _times(runs: list[StartRun], without: bool) -> str:
    """The median round trip and grid search (ms) of ``runs``' queries, and their count."""
    pairs = [pair for r in runs for pair in (r.without_ms if without else r.with_ms)]
    if not pairs:
        return "-"
    trip, search = _median([p[0] for p in pairs]), _median([p[1] for p in pairs])
    return f"{trip:.2f} / {search:.2f} ({len(pairs)})"


def print_starts(runs: list[StartRun], cost_weight: float) -> None:
    live = [r for r in runs if r.mode == "live"]
    waiting = [r for r in runs if r.mode == "lockstep"]
    first_live = _median([r.first_answer_s for r in live])
    first_wait = _median([r.first_answer_s for r in waiting])
    rows = [
        (
            "live: landmarks on a worker thread",
            f"{first_live:.2f}",
            f"{_median([r.landmarks_ready_s for r in live]):.2f}",
            _times(live, without=True),
            _times(live, without=False),
        ),
        (
            "lockstep: a plan waits for the landmarks (the service before)",
            f"{first_wait:.2f}",
            f"{_median([r.landmarks_ready_s for r in waiting]):.2f}",
            _times(waiting, without=True),
            _times(waiting, without=False),
        ),
    ]
    columns = (
        "global-planner",
        "map put to first answer (s)",
        "map put to landmarks ready (s)",
        "long query without landmarks: round trip / search ms (replies)",
        "long query with landmarks: round trip / search ms (replies)",
    )
    print(markdown_table(columns, rows, "lrrrr"))
    print(
        f"\nNav2 warehouse, cost_weight {cost_weight:g}, {len(live)} live and {len(waiting)} "
        f"lockstep starts, medians; the first answer {first_wait / first_live:.0f}x sooner live."
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", type=Path, default=None, help="the shared data folder")
    parser.add_argument("--runs", type=int, default=3, help="starts of each mode")
    parser.add_argument("--queries", type=int, default=10, help="long queries")
    parser.add_argument("--cost-weight", type=float, default=0.0, help="the service's cost_weight")
    parser.add_argument("--json", action="store_true", help="print the runs as JSON")
    args = parser.parse_args(argv)
    runs = run_starts(args.data or data_folder(), args.runs, args.queries, args.cost_weight)
    if args.json:
        print(json.dumps([asdict(r) for r in runs], indent=2))
    else:
        print_starts(runs, args.cost_weight)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
