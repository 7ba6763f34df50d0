"""Wire-format benchmark: zenav.messages encode and decode against pickle of the same message.

    python -m bench.messages_bench [--repeats N] [--json]

Times :func:`zenav.messages.encode` and :func:`zenav.messages.decode` (msgpack with full
validation) on a 720-beam scan, an odometry, a cmd_vel, a route planned across the office map
(380 points, lines and arcs) and a 1000 x 1000 map, and ``pickle`` (protocol 5, no validation)
of the same Struct in the same run. Each figure is the median over ``--repeats`` batches of the
per-call time (µs); a batch runs long enough (about 2 ms) that the timer's resolution does not
matter. Times are the benchmarking thread's CPU time, so other processes on a shared machine do
not inflate them, and zenav's batches alternate with pickle's so that both see the same caches
and clock speed. Ratios are pickle / zenav: above 1, zenav is faster.
"""

from __future__ import annotations

import argparse
import json
import math
import pickle
import statistics
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from zenav.costmap import InflationParams, inflate
from zenav.mapio import load_map
from zenav.messages import (
    CmdVel,
    Header,
    LaserScan,
    Message,
    OccupancyGrid,
    Odometry,
    Pose2D,
    Route,
    Twist,
    decode,
    encode,
)
from zenav.planning.global_planner import GlobalPlannerParams, plan_path
from zenav.tables import markdown_table

REPO = Path(__file__).resolve().parents[1]
DEMO_ROUTE = ((3.0, 1.2), (38.5, 28.5))
"""The README's route across the office map, resampled every 0.15 m: 380 points, 17 segments."""
BATCH_S = 2e-3


@dataclass(frozen=True)
class Row:
    """One message: payload sizes (bytes) and median per-call times (µs)."""

    message: str
    bytes: int
    pickle_bytes: int
    encode_us: float
    decode_us: float
    pickle_dumps_us: float
    pickle_loads_us: float

    @property
    def encode_ratio(self) -> float:
        return self.pickle_dumps_us / self.encode_us

    @property
    def decode_ratio(self) -> float:
        return self.pickle_loads_us / self.decode_us


def messages() -> dict[str, Message]:
    """The benchmark's messages, seeded."""
    rng = np.random.default_rng(0)
    header = Header(stamp=1_700_000_000_000_000_000, frame_id="map", seq=12345)
    ranges = rng.uniform(0.1, 8.0, 720).astype(np.float32)
    ranges[::9] = np.inf
    scan = LaserScan.from_ranges(
        ranges,
        header=Header(stamp=header.stamp, frame_id="base_scan", seq=12345),
        angle_min=-math.pi,
        angle_increment=2.0 * math.pi / 720,
        range_min=0.12,
        range_max=8.0,
        scan_time=0.1,
    )
    pose, twist = Pose2D(12.5, 3.25, 0.7), Twist(0.45, -0.3)
    office = inflate(load_map(REPO / "maps" / "office.yaml"), InflationParams())
    plan = plan_path(office, *DEMO_ROUTE, GlobalPlannerParams(sample_spacing=0.15))
    route = Route.from_plan(
        plan, header=header, goal_id="0f8e3c1d9b2a4e6f8a7b6c5d4e3f2a1b", route_id=3, map_id="office"
    )
    cells = rng.choice(np.array([-1, 0, 100], dtype=np.int8), size=(1000, 1000), p=[0.1, 0.8, 0.1])
    grid = OccupancyGrid.from_array(cells, header=header, resolution=0.05, origin=Pose2D(-25, -25))
    return {
        "LaserScan (720 beams)": scan,
        "Odometry": Odometry(header=header, child_frame_id="base_link", pose=pose, twist=twist),
        "CmdVel": CmdVel(header=header, twist=twist),
        f"Route ({route.path_array().shape[0]} points)": route,
        "OccupancyGrid (1000 x 1000)": grid,
    }


def _batch_size(call: Callable[[], object]) -> int:
    """How many calls make a batch of at least ``BATCH_S`` (doubled from one)."""
    number = 1
    while True:
        start = time.thread_time()
        for _ in range(number):
            call()
        if time.thread_time() - start >= BATCH_S:
            return number
        number *= 2


def paired_median_us(
    zenav: Callable[[], object], baseline: Callable[[], object], repeats: int
) -> tuple[float, float]:
    """The median per-call time (µs) of each of two calls over ``repeats`` batches, their
    batches interleaved so that both see the same load on a shared machine."""
    calls = (zenav, baseline)
    numbers = [_batch_size(call) for call in calls]
    times: tuple[list[float], list[float]] = ([], [])
    for _ in range(repeats):
        for call, number, samples in zip(calls, numbers, times, strict=True):
            start = time.thread_time()
            for _ in range(number):
                call()
            samples.append((time.thread_time() - start) / number * 1e6)
    return statistics.median(times[0]), statistics.median(times[1])


def measure(name: str, msg: Message, repeats: int) -> Row:
    cls = type(msg)
    data, pickled = encode(msg), pickle.dumps(msg, protocol=5)
    assert decode(data, cls) == msg and pickle.loads(pickled) == msg
    encode_us, dumps_us = paired_median_us(
        lambda: encode(msg), lambda: pickle.dumps(msg, protocol=5), repeats
    )
    decode_us, loads_us = paired_median_us(
        lambda: decode(data, cls), lambda: pickle.loads(pickled), repeats
    )
    return Row(name, len(data), len(pickled), encode_us, decode_us, dumps_us, loads_us)


def table(rows: list[Row]) -> str:
    columns = (
        "message",
        "bytes",
        "encode µs",
        "pickle.dumps µs",
        "ratio",
        "decode µs",
        "pickle.loads µs",
        "ratio",
    )
    cells = [
        (
            r.message,
            str(r.bytes),
            f"{r.encode_us:.2f}",
            f"{r.pickle_dumps_us:.2f}",
            f"{r.encode_ratio:.2f}",
            f"{r.decode_us:.2f}",
            f"{r.pickle_loads_us:.2f}",
            f"{r.decode_ratio:.2f}",
        )
        for r in rows
    ]
    return markdown_table(columns, cells, "lrrrrrrr")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=301, help="batches per figure (median)")
    parser.add_argument("--json", action="store_true", help="print the rows as JSON")
    args = parser.parse_args()
    rows = [measure(name, msg, args.repeats) for name, msg in messages().items()]
    if args.json:
        ratios = [{"encode_ratio": r.encode_ratio, "decode_ratio": r.decode_ratio} for r in rows]
        print(json.dumps([asdict(r) | q for r, q in zip(rows, ratios, strict=True)], indent=2))
    else:
        print(table(rows))


if __name__ == "__main__":
    main()
