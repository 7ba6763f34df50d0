"""What local-apf has heard from the robot and not yet used: its odometry history, its scans not
yet perceived and, in lockstep, the steps waiting for their scan.

Messages on different keys may arrive in any order, and a replay keeps several instants in
flight, so each is kept by its stamp until its turn. Pure: no Zenoh.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Iterator

from zenav.local.types import Pose2D
from zenav.messages import GroundTruth, LaserScan, Odometry, Step
from zenav.messages.keys import RobotKeys

PENDING = 100
"""Messages of this many instants at most wait to be used (scans, steps)."""
ODOM_HISTORY = 200
"""Odometry samples kept to find the pose a scan was taken at."""


def pose_of(odom: Odometry) -> Pose2D:
    return Pose2D(odom.pose.x, odom.pose.y, odom.pose.yaw)


def _newest(pending: dict[int, Step] | dict[int, LaserScan]) -> None:
    """Keep the ``PENDING`` newest of ``pending`` (by stamp), in place."""
    if len(pending) <= PENDING:
        return
    for stamp in sorted(pending)[:-PENDING]:
        del pending[stamp]


class OdometryHistory:
    """The latest ``ODOM_HISTORY`` odometry samples, in stamp order."""

    def __init__(self) -> None:
        self.samples: list[tuple[int, Odometry]] = []

    def add(self, odom: Odometry) -> bool:
        """Keep ``odom`` if it is newer than every sample; whether it was."""
        stamp = odom.header.stamp
        if self.samples and stamp <= self.samples[-1][0]:
            return False
        self.samples.append((stamp, odom))
        del self.samples[:-ODOM_HISTORY]
        return True

    def after(self, stamp: int) -> int:
        """The index of the first sample newer than ``stamp``."""
        return bisect.bisect_left(self.samples, (stamp + 1,))  # a 1-tuple sorts before its kin

    def pose_at(self, stamp: int) -> Pose2D | None:
        """The pose at ``stamp``: the sample's own, or interpolated between the two either side
        (None when no sample brackets it)."""
        samples = self.samples
        i = self.after(stamp - 1)
        if i < len(samples) and samples[i][0] == stamp:
            return pose_of(samples[i][1])
        if i == 0 or i == len(samples):
            return None
        (t0, a), (t1, b) = self.samples[i - 1], self.samples[i]
        w = (stamp - t0) / (t1 - t0)
        yaw = a.pose.yaw + w * math.remainder(b.pose.yaw - a.pose.yaw, 2.0 * math.pi)
        x, y = a.pose.x + w * (b.pose.x - a.pose.x), a.pose.y + w * (b.pose.y - a.pose.y)
        return Pose2D(x, y, yaw)


class PendingScans:
    """Scans not yet perceived, by stamp; ``perceived`` is the newest one taken (ns, -1: none)."""

    def __init__(self) -> None:
        self.scans: dict[int, LaserScan] = {}
        self.perceived = -1

    def add(self, scan: LaserScan) -> bool:
        """Keep ``scan`` if it is newer than the newest taken; whether it was."""
        if scan.header.stamp <= self.perceived:
            return False
        self.scans[scan.header.stamp] = scan
        _newest(self.scans)
        return True

    def has(self, stamp: int | None) -> bool:
        """Whether the scan at ``stamp`` has come (taken already, or waiting; None: no scan)."""
        return stamp is None or stamp <= self.perceived or stamp in self.scans

    def take(self, until: int) -> LaserScan | None:
        """The newest scan at or before ``until`` (older ones it passed are dropped)."""
        due = [t for t in self.scans if t <= until]
        if not due:
            return None
        newest = max(due)
        scan = self.scans[newest]
        self.scans = {t: s for t, s in self.scans.items() if t > newest}
        self.perceived = newest
        return scan


class Instants:
    """Lockstep: an instant is complete once its step (odometry, ground truth) has come and the
    scan the step names; :meth:`complete` gives the complete ones in stamp order."""

    def __init__(self) -> None:
        self.steps: dict[int, Step] = {}
        self.answered = -1  # the newest instant given

    def add(self, step: Step) -> None:
        if step.stamp > self.answered:
            self.steps[step.stamp] = step
            _newest(self.steps)

    def complete(
        self, odometry: OdometryHistory, scans: PendingScans
    ) -> Iterator[tuple[Odometry, GroundTruth | None]]:
        """The next complete instants (odometry and ground truth), in stamp order, each once."""
        samples = odometry.samples
        i = odometry.after(self.answered)
        while i < len(samples):
            stamp, odom = samples[i]
            step = self.steps.get(stamp)
            if step is None or not scans.has(step.scan):
                return
            self.answered = stamp
            self.steps = {t: s for t, s in self.steps.items() if t > stamp}
            yield odom, step.truth
            i = odometry.after(stamp)  # the consumer may have added samples meanwhile


def odometry_key(keys: RobotKeys, lockstep: bool) -> str:
    """The key local-apf takes its odometry on: the step in lockstep, else odom (for a check
    that it has some, in its health)."""
    return keys.step if lockstep else keys.odom
