"""CARMEN logs (``.clf`` or ``.log``, optionally ``.bz2`` or ``.gz``) as a replay's robot side: the
classic 2D datasets.

One message per line, fields separated by spaces, ``#`` lines comments. zenav reads

- ``ODOM x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp``: the odometry;
- the front laser, from the one of these kinds the log holds the most lines of (a log may write
  one laser as several, or a stray line of another; only one plays):

  - ``ROBOTLASER1 type start_angle fov resolution max_range accuracy remission_mode n r_1 ... r_n
    m e_1 ... e_m laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv forward_safety
    side_safety turn_axis ipc_timestamp ...`` (CARMEN 0.7): its beams as it states them, mounted
    where its laser pose lies from its robot pose;
  - ``FLASER n r_1 ... r_n x y theta odom_x odom_y odom_theta ipc_timestamp ...``: ``n`` beams
    over 180 degrees, the first at -90 degrees (the robot's right);
  - ``RAWLASER1 type start_angle fov resolution max_range accuracy remission_mode n r_1 ... r_n
    m e_1 ... e_m ipc_timestamp ...``: beams as stated, no pose;

  the last two mounted ``PARAM robot_frontlaser_offset`` ahead of the robot's centre.

Times are the ``ipc_timestamp`` (s), as integer nanoseconds. A reading at or beyond the laser's
maximum range (a FLASER's: ``MAX_RANGE_M``, the Sick's out-of-range readings) is "nothing seen",
as the logs' users treat them. Lines of other messages, and broken lines, are counted and
skipped, never fatal. A file is taken for a CARMEN log by its name, or by a first line that
names a CARMEN message (:func:`is_carmen`).
"""

from __future__ import annotations

import bz2
import gzip
import itertools
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import TextIO, cast

import numpy as np

from zenav.messages import Header, LaserScan, Pose2D
from zenav.messages.keys import RobotKeys
from zenav.replay.robot_side import PoseSample, Recorded, ReplayError, robot_instants

MAX_RANGE_M = 40.0
"""A FLASER reading at or beyond this is "no return"."""
MAX_STAMP_S = 1e10
"""The latest stamp (s) a log line may carry: in the year 2286, past any robot's clock."""
FIELD_OF_VIEW = math.pi
"""A FLASER line's beams span 180 degrees."""
LASERS = ("ROBOTLASER1", "FLASER", "RAWLASER1")
"""The front laser's line kinds; of those a log holds as many lines of, the first plays."""
MESSAGES = frozenset(
    (
        *LASERS,
        "ODOM",
        "PARAM",
        "RLASER",
        "ROBOTLASER2",
        "RAWLASER2",
        "TRUEPOS",
        "SYNC",
        "NMEAGGA",
        "NMEARMC",
        "GPSNMEA",
        "SONAR",
        "BUMPER",
        "SCANMARK",
    )
)
"""Line kinds that mark a file as a CARMEN log (:func:`is_carmen`)."""
NAMES = (".clf", ".clf.bz2", ".clf.gz")
MCAP_MAGIC = b"\x89MCAP"
SNIFFED_LINES = 50
"""How many lines :func:`is_carmen` reads of a file not named as a log."""


@dataclass
class CarmenLog:
    """What a log held: its scans and odometry (wire scans, pose samples), the laser line kind
    played and the lines skipped."""

    scans: list[LaserScan]
    poses: list[PoseSample]
    laser: str
    skipped: int
    """Lines of other messages (and of the lasers not played)."""
    broken: dict[str, Broken] = field(default_factory=dict)
    """The lines of a kind zenav reads that it could not, by kind."""

    @property
    def problems(self) -> list[str]:
        """What of the log does not play."""
        other = [f"{self.skipped} lines of other messages skipped"] if self.skipped else []
        return [*(b.problem(kind) for kind, b in self.broken.items()), *other]


@dataclass
class Broken:
    """How many lines of one kind could not be read, and the first of them (its number, why)."""

    count: int
    line: int
    reason: str

    def problem(self, kind: str) -> str:
        return f"{self.count} {kind} lines broken, the first at line {self.line}: {self.reason}"


def _open(path: Path) -> TextIO:
    opener = {".bz2": bz2.open, ".gz": gzip.open}.get(path.suffix, open)
    return cast(TextIO, opener(path, "rt", encoding="ascii", errors="replace"))


def _lines(path: Path) -> list[str]:
    try:
        with _open(path) as stream:
            return list(stream)
    except (OSError, EOFError) as error:
        raise ReplayError(f"{path}: cannot read it as a CARMEN log ({error})") from None


def _ns(seconds: str) -> int:
    """A stamp (ns) from a log's seconds; ValueError unless it is a finite time."""
    value = float(seconds)
    if not math.isfinite(value) or abs(value) > MAX_STAMP_S:
        raise ValueError(f"stamp {seconds} is not a time in seconds")
    return round(value * 1e9)


def read_carmen(path: Path) -> CarmenLog:
    """The front laser's scans and the ODOM samples of the log at ``path``."""
    lasers: dict[str, list[LaserScan]] = {kind: [] for kind in LASERS}
    poses: list[PoseSample] = []
    broken: dict[str, Broken] = {}
    offset, skipped = 0.0, 0
    for number, line in enumerate(_lines(path), 1):
        fields = line.split()
        if not fields or fields[0].startswith("#"):
            continue
        kind = fields[0]
        try:
            if kind == "PARAM" and fields[1] == "robot_frontlaser_offset":
                offset = float(fields[2])
            elif kind == "ODOM":
                x, y, theta, tv, rv = (float(v) for v in fields[1:6])
                if not all(math.isfinite(v) for v in (x, y, theta, tv, rv)):
                    raise ValueError("a pose or velocity that is not a finite number")
                poses.append(PoseSample(_ns(fields[7]), x, y, theta, tv, rv))
            elif kind in lasers:
                lasers[kind].append(_laser(kind, fields, offset))
            else:
                skipped += 1
        except (ValueError, IndexError) as error:
            short = isinstance(error, IndexError)
            reason = "fewer fields than its kind has" if short else str(error)
            seen = broken.setdefault(kind, Broken(0, number, reason))
            seen.count += 1
    held = [kind for kind in LASERS if lasers[kind]]  # the most lines; a tie, in LASERS' order
    laser = max(held, key=lambda kind: len(lasers[kind])) if held else None
    if laser is None or not poses:
        missing = [what for what, none in ((f"laser ({', '.join(LASERS)})", laser is None),
                                           ("ODOM", not poses)) if none]  # fmt: skip
        unread = [b.problem(kind) for kind, b in broken.items() if kind in (*LASERS, "ODOM")]
        why = f" ({'; '.join(unread)})" if unread else ""
        raise ReplayError(
            f"{path}: no readable {' and '.join(missing)} lines{why}; is it a CARMEN log?"
        )
    skipped += sum(len(lasers[kind]) for kind in LASERS if kind != laser)
    return CarmenLog(lasers[laser], poses, laser, skipped, broken)


def _laser(kind: str, fields: list[str], offset: float) -> LaserScan:
    """A laser line's scan (see the module docstring); ValueError or IndexError if broken."""
    mount = Pose2D(offset, 0.0, 0.0)
    if kind == "FLASER":
        n, first = int(fields[1]), 2
        if n < 2:
            raise ValueError(f"a FLASER line of {n} readings (a scan has 2 or more)")
        increment = FIELD_OF_VIEW / (n if n % 2 == 0 else n - 1)  # 180 beams: 1 degree apart
        start, max_range, stamp = -math.pi / 2, MAX_RANGE_M, fields[first + n + 6]
    else:
        start, _, increment, max_range = (float(v) for v in fields[2:6])
        n, first = int(fields[8]), 9
        tail = first + n + 1 + int(fields[first + n])  # past the remissions
        stamp = fields[tail]
        if kind == "ROBOTLASER1":
            lx, ly, lth, rx, ry, rth = (float(v) for v in fields[tail : tail + 6])
            c, s = math.cos(rth), math.sin(rth)
            yaw = math.remainder(lth - rth, math.tau)
            mount = Pose2D(c * (lx - rx) + s * (ly - ry), c * (ly - ry) - s * (lx - rx), yaw)
            stamp = fields[tail + 11]
    ranges = np.array([float(v) for v in fields[first : first + n]], dtype="<f4")
    if ranges.size != n or n < 2:
        raise ValueError(f"a {kind} line with fewer readings than it says")
    max_range = max_range if max_range > 0.0 else MAX_RANGE_M
    ranges[ranges >= max_range] = np.inf
    ranges[ranges < 0.0] = np.nan
    return LaserScan(
        header=Header(stamp=_ns(stamp), frame_id="frontlaser"),
        angle_min=start,
        angle_max=start + increment * (n - 1),
        angle_increment=increment,
        range_min=0.0,
        range_max=max_range,
        ranges=ranges.tobytes(),
        mount=mount,
    )


def carmen_robot_side(path: Path, robot: str = "robot") -> Recorded:
    """The log at ``path`` as a replay's instants (no map, no goal)."""
    log = read_carmen(path)
    problems = list(log.problems)
    instants = robot_instants(RobotKeys(robot), log.scans, log.poses, problems)
    return Recorded(robot, None, [], instants, problems)


def is_carmen(path: Path) -> bool:
    """Whether ``path`` is a CARMEN log: named as one (``.clf``, optionally ``.bz2`` or
    ``.gz``), or, not an MCAP file, its first line that is no comment names a CARMEN message."""
    if path.name.endswith(NAMES):
        return True
    try:
        with path.open("rb") as raw:
            if raw.read(len(MCAP_MAGIC)) == MCAP_MAGIC:
                return False
        with _open(path) as stream:
            for line in itertools.islice(stream, SNIFFED_LINES):
                fields = line.split()
                if fields and not fields[0].startswith("#"):
                    return fields[0] in MESSAGES
    except (OSError, EOFError, UnicodeError, ValueError):
        return False
    return False
