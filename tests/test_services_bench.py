"""``zenav bench latency`` and ``zenav bench replay`` end to end: real service processes over
loopback, a JSON report.

A correctness test: it checks that the benchmark runs, cleans up and reports sensible fields,
never how fast anything is.
"""

from __future__ import annotations

import json

from helpers.zenoh_net import run_zenav

FIELDS = (
    "p50_ms", "p99_ms", "step_p50_ms", "step_p99_ms", "transport_p50_ms", "transport_share",
    "inprocess_p50_ms", "inprocess_p99_ms", "paced_p50_ms", "paced_p99_ms", "ratio_p50",
    "ratio_p99", "step_ratio_paced", "frames", "answered", "probe_us", "probe_paced_us",
)  # fmt: skip


def test_bench_latency_reports_the_round_trip_the_step_and_the_baseline() -> None:
    done = run_zenav("bench", "latency", "--seconds", "2", "--json", timeout_s=300.0)
    assert done.returncode == 0, done.stdout + done.stderr
    report = json.loads(done.stdout)
    assert set(FIELDS) <= set(report)
    assert report["frames"] == 40 and 0 < report["answered"] <= report["frames"]  # 2 s, 20 Hz
    assert report["beams"] == 720 and report["goals"] >= 1
    assert 0.0 < report["p50_ms"] <= report["p99_ms"]
    assert 0.0 < report["step_p50_ms"] <= report["step_p99_ms"]
    assert 0.0 < report["inprocess_p50_ms"] <= report["inprocess_p99_ms"]
    assert 0.0 < report["paced_p50_ms"] <= report["paced_p99_ms"]
    assert 0.0 <= report["transport_share"] <= 1.0
    assert report["ratio_p50"] > 0.0
    assert report["probe_us"] > 0.0 and report["probe_paced_us"] > 0.0


def test_bench_replay_answers_every_instant_of_its_recording_and_reports_the_baseline() -> None:
    args = ("bench", "replay", "--minutes", "0.2", "--repeats", "2", "--json")
    done = run_zenav(*args, timeout_s=300.0)
    assert done.returncode == 0, done.stdout + done.stderr
    report = json.loads(done.stdout)
    assert report["instants"] == report["answered"] == 600  # 12 s of 50 Hz odometry
    assert report["repeats"] == len(report["speedups"]) == 2
    assert min(report["speedups"]) <= report["speedup"] <= max(report["speedups"])
    assert report["scans"] == 120  # at 10 Hz
    assert report["recorded_s"] == 11.98
    assert report["speedup"] > 0.0 and report["in_process_speedup"] > 0.0
    assert report["decode_ms"] > 0.0 and report["step_ms"] > 0.0
