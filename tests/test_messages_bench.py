"""The wire benchmark runs and reports every message (its figures are not checked: speed is
measured, never asserted)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_the_benchmark_reports_every_message() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "bench.messages_bench", "--repeats", "1", "--json"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
        timeout=120,
    )
    rows = json.loads(out.stdout)
    assert [row["message"] for row in rows] == [
        "LaserScan (720 beams)",
        "Odometry",
        "CmdVel",
        "Route (380 points)",
        "OccupancyGrid (1000 x 1000)",
    ]
    assert all(row["decode_us"] > 0 and row["encode_ratio"] > 0 for row in rows)
    assert rows[-1]["bytes"] > 1_000_000
