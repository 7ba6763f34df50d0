"""local-apf's inputs kept by stamp: lockstep instants complete whatever order their steps and
scans come in, scans are taken newest first, and the pose a scan was taken at is interpolated."""

from __future__ import annotations

import math
import random
from collections.abc import Sequence

import pytest

from zenav.local.types import Pose2D as LocalPose
from zenav.messages import GroundTruth, Header, LaserScan, Odometry, Pose2D, Step, Twist
from zenav.services.robot_inputs import Instants, OdometryHistory, PendingScans

MS = 1_000_000


def odometry(stamp: int, x: float, yaw: float = 0.0) -> Odometry:
    return Odometry(header=Header(stamp=stamp), child_frame_id="base_link",
                    pose=Pose2D(x, 0.0, yaw), twist=Twist(0.0, 0.0))  # fmt: skip


def scan(stamp: int) -> LaserScan:
    return LaserScan.from_ranges([1.0, 2.0], header=Header(stamp=stamp), angle_min=0.0,
                                 angle_increment=0.1, range_min=0.05, range_max=8.0)  # fmt: skip


def instant_messages(k: int) -> list[object]:
    stamp = k * 50 * MS
    named = stamp if k % 2 == 0 else (k - 1) * 50 * MS  # a scan every other instant
    truth = GroundTruth(header=Header(stamp=stamp), pose=Pose2D(0.1 * k, 0.0), twist=Twist())
    messages: list[object] = [Step(odometry=odometry(stamp, 0.1 * k), truth=truth, scan=named)]
    return messages + ([scan(stamp)] if k % 2 == 0 else [])


def answered(order: Sequence[object]) -> list[int]:
    instants, history, scans = Instants(), OdometryHistory(), PendingScans()
    done = []
    for message in order:
        if isinstance(message, Step):
            instants.add(message)
            history.add(message.odometry)
        else:
            assert isinstance(message, LaserScan)
            scans.add(message)
        for odom, truth in instants.complete(history, scans):
            assert truth is not None and truth.header.stamp == odom.header.stamp
            scans.take(odom.header.stamp)
            done.append(odom.header.stamp)
    return done


def test_instants_complete_in_stamp_order_whatever_order_their_messages_come_in() -> None:
    """Each key's messages come in order (one publisher each), the keys interleaved at random."""
    messages = [m for k in range(20) for m in instant_messages(k)]
    expected = [k * 50 * MS for k in range(20)]
    assert answered(messages) == expected
    streams = [[m for m in messages if type(m) is kind] for kind in (Step, LaserScan)]
    rng = random.Random(5)
    for _ in range(50):
        queues = [list(stream) for stream in streams]
        interleaved = []
        while any(queues):
            interleaved.append(rng.choice([q for q in queues if q]).pop(0))
        assert answered(interleaved) == expected


def test_the_newest_due_scan_is_taken_and_older_ones_dropped() -> None:
    scans = PendingScans()
    for stamp in (10, 20, 30):
        scans.add(scan(stamp))
    taken = scans.take(25)
    assert taken is not None and taken.header.stamp == 20 and scans.perceived == 20
    assert sorted(scans.scans) == [30] and scans.has(10) and not scans.has(40)
    scans.add(scan(15))  # older than one perceived: never used
    assert sorted(scans.scans) == [30]


def test_the_pose_at_a_stamp_is_the_samples_own_or_interpolated() -> None:
    history = OdometryHistory()
    assert history.add(odometry(0, 0.0, math.pi - 0.1)) and history.add(
        odometry(100, 1.0, -math.pi + 0.1)
    )
    assert not history.add(odometry(100, 5.0))
    assert history.pose_at(0) == LocalPose(0.0, 0.0, math.pi - 0.1)
    middle = history.pose_at(50)
    assert middle is not None and middle.x == pytest.approx(0.5)
    assert abs(math.remainder(middle.yaw - math.pi, math.tau)) == pytest.approx(0.0, abs=1e-12)
    assert history.pose_at(-1) is None and history.pose_at(101) is None
