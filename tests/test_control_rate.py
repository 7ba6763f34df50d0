"""The control cycle's rate against the odometry's: every odometry when they match, the nearest
odometry to each period when odometry comes faster, the first after a gap."""

from __future__ import annotations

import numpy as np

from zenav.navigation.control_rate import ControlRate

MS = 1_000_000


def cycles(period_ms: int, stamps_ns: list[int]) -> list[int]:
    rate = ControlRate(period_ms * MS)
    return [stamp for stamp in stamps_ns if rate.due(stamp)]


def test_odometry_at_the_control_period_gets_a_cycle_each() -> None:
    stamps = [k * 50 * MS for k in range(100)]
    assert cycles(50, stamps) == stamps


def test_faster_odometry_cycles_on_the_nearest_to_each_period() -> None:
    stamps = [k * 20 * MS for k in range(1001)]  # 50 Hz odometry, 20 Hz control
    chosen = cycles(50, stamps)
    gaps = set(np.diff(chosen) // MS)
    assert gaps <= {40, 60}
    assert abs((chosen[-1] - chosen[0]) / (len(chosen) - 1) / MS - 50.0) < 0.1


def test_jittered_odometry_keeps_the_period_on_average() -> None:
    rng = np.random.default_rng(3)
    stamps = list(np.cumsum(rng.integers(8 * MS, 12 * MS, 5000)).astype(int))  # ~100 Hz
    chosen = cycles(50, stamps)
    mean_ms = (chosen[-1] - chosen[0]) / (len(chosen) - 1) / MS
    assert abs(mean_ms - 50.0) < 0.5
    assert min(np.diff(chosen)) >= 38 * MS


def test_a_gap_in_the_odometry_cycles_on_the_first_after_it() -> None:
    stamps = [0, 50 * MS, 100 * MS, 900 * MS, 950 * MS, 1000 * MS]
    assert cycles(50, stamps) == stamps
