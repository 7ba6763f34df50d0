"""A replay's robot side in lockstep: each recorded instant's clock, ground truth and odometry go
out as one Step beside its scan, whatever the recording held."""

from __future__ import annotations

import pytest

from zenav.messages import Clock, GroundTruth, Header, LaserScan, Odometry, Step, decode, encode
from zenav.messages.keys import RobotKeys
from zenav.replay.robot_side import (
    Instant,
    PoseSample,
    ReplayError,
    lockstep_instants,
    robot_instants,
)

KEYS = RobotKeys("r1")
MS = 1_000_000


def scan(stamp: int) -> LaserScan:
    return LaserScan.from_ranges([1.0, 2.0, 3.0], header=Header(stamp=stamp), angle_min=-0.1,
                                 angle_increment=0.1, range_min=0.05, range_max=8.0)  # fmt: skip


def recorded() -> list[Instant]:
    """Odometry every 20 ms for 200 ms, a scan every 100 ms (at 0, 100 and 200 ms)."""
    poses = [PoseSample(k * 20 * MS, 0.01 * k, 0.0, 0.0, v=0.5) for k in range(11)]
    return robot_instants(KEYS, [scan(t * MS) for t in (0, 100, 200)], poses)


def test_each_instant_goes_out_as_its_scan_and_one_step_of_its_clock_truth_and_odometry() -> None:
    instants = recorded()
    lockstep = lockstep_instants(KEYS, instants)
    assert [i.stamp for i in lockstep] == [i.stamp for i in instants]
    for before, after in zip(instants, lockstep, strict=True):
        sent = dict(before.messages)
        expected_keys = ([KEYS.scan] if KEYS.scan in sent else []) + [KEYS.step]
        assert [key for key, _ in after.messages] == expected_keys
        if KEYS.scan in sent:
            assert after.messages[0][1] == sent[KEYS.scan]  # the scan's bytes unchanged
        step = decode(after.messages[-1][1], Step)
        assert step.odometry == decode(sent[KEYS.odom], Odometry)
        assert step.truth == decode(sent[KEYS.truth], GroundTruth)
        assert step.scan == decode(sent[KEYS.clock], Clock).scan
        assert step.stamp == before.stamp
    assert [decode(i.messages[-1][1], Step).scan for i in lockstep] == [
        0, 0, 0, 0, 0, 100 * MS, 100 * MS, 100 * MS, 100 * MS, 100 * MS, 200 * MS
    ]  # fmt: skip


def test_without_a_clock_a_step_names_the_newest_scan_and_without_odometry_the_scan_goes_alone(
) -> None:  # fmt: skip
    instants = [
        Instant(i.stamp, [(k, d) for k, d in i.messages if k not in (KEYS.clock, KEYS.truth)])
        for i in recorded()
    ]
    instants.insert(3, Instant(50 * MS, [(KEYS.scan, encode(scan(50 * MS)))]))  # no odometry
    lockstep = lockstep_instants(KEYS, instants)
    assert [key for key, _ in lockstep[3].messages] == [KEYS.scan]
    steps = [decode(i.messages[-1][1], Step) for i in lockstep if i.messages[-1][0] == KEYS.step]
    assert all(step.truth is None for step in steps)
    assert [step.scan for step in steps] == [
        t * MS for t in (0, 0, 0, 50, 50, 100, 100, 100, 100, 100, 200)
    ]


def test_a_malformed_recorded_odometry_is_a_replay_error_naming_the_instant() -> None:
    instants = recorded()
    broken = [(k, b"\xc1" if k == KEYS.odom else d) for k, d in instants[4].messages]
    instants[4] = Instant(instants[4].stamp, broken)
    with pytest.raises(ReplayError, match=r"the instant at 0\.080 s: invalid Odometry"):
        lockstep_instants(KEYS, instants)


def test_scans_a_newer_one_passes_before_the_next_odometry_are_told() -> None:
    """A laser at 40 Hz beside odometry at 10 Hz: each instant takes the newest scan (the three
    after the last odometry answer no instant)."""
    poses = [PoseSample(k * 100 * MS, 0.0, 0.0, 0.0) for k in range(4)]
    problems: list[str] = []
    instants = robot_instants(KEYS, [scan(t * MS) for t in range(0, 400, 25)], poses, problems)
    assert len(instants) == 4
    assert problems == [
        "scan: 9 of 16 scans are left out, each followed by a newer one before the next "
        "odometry (local-apf takes the newest scan at each instant: a laser faster than the "
        "odometry, or stamps that repeat)"
    ]
