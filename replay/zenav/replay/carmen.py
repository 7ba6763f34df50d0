"""CARMEN logs (``.clf``, optionally ``.bz2``) as a replay's robot side: the classic 2D datasets.

One message per line, fields separated by spaces, ``#`` lines comments. zenav reads two:

- ``ODOM x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp``: the odometry;
- ``FLASER n r_1 ... r_n x y theta odom_x odom_y odom_theta ipc_timestamp ...``: a front laser
  of ``n`` beams over 180 degrees, the first at -90 degrees (the robot's right);

and ``PARAM robot_frontlaser_offset`` (the laser's distance ahead of the robot's centre).
Times are the ``ipc_timestamp`` (s), as integer nanoseconds. Ranges of ``MAX_RANGE_M`` or more
are "nothing seen", as the logs' users treat them (the Sick's out-of-range readings). Lines of
other messages, and broken lines, are counted and skipped, never fatal.
"""

from __future__ import annotations

import bz2
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from zenav.messages import Header, LaserScan, Pose2D
from zenav.messages.keys import RobotKeys
from zenav.replay.robot_side import PoseSample, Recorded, ReplayError, robot_instants

MAX_RANGE_M = 40.0
"""Readings at or beyond this are "no return"."""
FIELD_OF_VIEW = math.pi
"""A FLASER line's beams span 180 degrees."""


@dataclass
class CarmenLog:
    """What a log held: its scans and odometry (wire scans, pose samples), lines skipped."""

    scans: list[LaserScan]
    poses: list[PoseSample]
    skipped: int


def _lines(path: Path) -> list[str]:
    opener = bz2.open if path.suffix == ".bz2" else open
    try:
        with opener(path, "rt", encoding="ascii", errors="replace") as stream:
            return list(stream)
    except (OSError, EOFError) as error:
        raise ReplayError(f"{path}: cannot read it as a CARMEN log ({error})") from None


def _ns(seconds: str) -> int:
    return round(float(seconds) * 1e9)


def read_carmen(path: Path) -> CarmenLog:
    """The FLASER scans and ODOM samples of the log at ``path``."""
    scans: list[LaserScan] = []
    poses: list[PoseSample] = []
    offset, skipped = 0.0, 0
    for line in _lines(path):
        fields = line.split()
        if not fields or fields[0].startswith("#"):
            continue
        try:
            if fields[0] == "PARAM" and fields[1] == "robot_frontlaser_offset":
                offset = float(fields[2])
            elif fields[0] == "ODOM":
                x, y, theta, tv, rv = (float(v) for v in fields[1:6])
                poses.append(PoseSample(_ns(fields[7]), x, y, theta, tv, rv))
            elif fields[0] == "FLASER":
                scans.append(_flaser(fields, offset))
            else:
                skipped += 1
        except (ValueError, IndexError):
            skipped += 1
    if not scans or not poses:
        raise ReplayError(f"{path}: no FLASER and ODOM lines; is it a CARMEN log?")
    return CarmenLog(scans, poses, skipped)


def _flaser(fields: list[str], offset: float) -> LaserScan:
    n = int(fields[1])
    ranges = np.array([float(v) for v in fields[2 : 2 + n]], dtype="<f4")
    if ranges.size != n or n < 2:
        raise ValueError("a FLASER line with fewer readings than it says")
    ranges[ranges >= MAX_RANGE_M] = np.inf
    ranges[ranges < 0.0] = np.nan
    stamp = _ns(fields[2 + n + 6])
    increment = FIELD_OF_VIEW / (n if n % 2 == 0 else n - 1)  # 180 beams: 1 degree apart
    return LaserScan(
        header=Header(stamp=stamp, frame_id="frontlaser"),
        angle_min=-math.pi / 2,
        angle_max=-math.pi / 2 + increment * (n - 1),
        angle_increment=increment,
        range_min=0.0,
        range_max=MAX_RANGE_M,
        ranges=ranges.tobytes(),
        mount=Pose2D(offset, 0.0, 0.0),
    )


def carmen_robot_side(path: Path, robot: str = "robot") -> Recorded:
    """The log at ``path`` as a replay's instants (no map, no goal)."""
    log = read_carmen(path)
    return Recorded(robot, None, [], robot_instants(RobotKeys(robot), log.scans, log.poses))


def is_carmen(path: Path) -> bool:
    """Whether ``path`` is named as a CARMEN log (``.clf`` or ``.clf.bz2``)."""
    return path.name.endswith((".clf", ".clf.bz2"))
