"""What the robot side publishes and consumes: scans, odometry, cmd_vel, the clock, ground truth,
and in lockstep the step that bundles an instant for the controller."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from zenav.messages.common import (
    Header,
    Message,
    NonNegFloat,
    NonNegInt,
    Pose2D,
    Twist,
    require_finite,
    to_seconds,
)
from zenav.messages.packing import FLOAT32, pack

if TYPE_CHECKING:
    from zenav.perception.scan import LaserScan as PerceptionScan

SCAN_COUNT_TOL = 0.01
"""How far (in beams) the beam count may sit from ``(angle_max - angle_min) / angle_increment + 1``:
float32 angles put it within 1e-4 beams of a whole number, a missing beam a whole beam off."""


class LaserScan(Message, frozen=True, kw_only=True):
    """One sweep of a planar lidar, with sensor_msgs/LaserScan semantics.

    Beam ``i`` points at ``angle_min + i * angle_increment`` (rad, sensor frame) and there are
    exactly ``(angle_max - angle_min) / angle_increment + 1`` beams (within ``SCAN_COUNT_TOL``).
    ``ranges`` (m) and ``intensities`` (empty, or one per beam) are packed little-endian float32.
    A range outside ``[range_min, range_max]``, ``inf`` or ``nan`` is "no return" (REP 117); a
    negative range is invalid. ``time_increment`` (s) separates beams, ``scan_time`` (s) scans.
    ``mount`` is the sensor's pose in the robot's frame (base_link -> laser; None: the robot's
    origin, facing forward).
    """

    header: Header
    angle_min: float
    angle_max: float
    angle_increment: float
    time_increment: NonNegFloat = 0.0
    scan_time: NonNegFloat = 0.0
    range_min: NonNegFloat
    range_max: float
    ranges: bytes
    intensities: bytes = b""
    mount: Pose2D | None = None

    def __post_init__(self) -> None:
        require_finite(
            self,
            "angle_min",
            "angle_max",
            "angle_increment",
            "time_increment",
            "scan_time",
            "range_min",
            "range_max",
        )
        if self.angle_increment == 0.0:
            raise ValueError("angle_increment must not be 0")
        if not self.range_max > self.range_min:
            raise ValueError(f"range_max ({self.range_max}) must be > range_min ({self.range_min})")
        if len(self.ranges) % FLOAT32.itemsize:
            raise ValueError(f"ranges must be packed float32: {len(self.ranges)} bytes")
        beams = len(self.ranges) // FLOAT32.itemsize
        expected = (self.angle_max - self.angle_min) / self.angle_increment + 1.0
        if beams < 1 or not abs(beams - expected) <= SCAN_COUNT_TOL:
            raise ValueError(
                f"ranges holds {beams} beams but (angle_max - angle_min) / angle_increment + 1 "
                f"is {expected:.6g}"
            )
        if self.intensities and len(self.intensities) != len(self.ranges):
            raise ValueError(
                f"intensities must be empty or one float32 per beam: {len(self.intensities)} "
                f"bytes for {beams} beams"
            )
        # The last byte of each little-endian float32 holds its sign bit: all of them ASCII
        # (< 0x80) means no range is negative, checked without making an array (the hot path).
        if not self.ranges[FLOAT32.itemsize - 1 :: FLOAT32.itemsize].isascii():
            ranges = self.ranges_array()
            negative = np.flatnonzero(ranges < 0.0)  # -0.0 and -nan carry a sign but pass
            if negative.size:
                i = int(negative[0])
                raise ValueError(
                    f"ranges must not be negative: beam {i} is {ranges[i]} "
                    "(inf or nan mean no return)"
                )

    @property
    def beams(self) -> int:
        return len(self.ranges) // FLOAT32.itemsize

    def to_scan(self) -> PerceptionScan:
        """The scan as zenav's perception takes it, sharing this message's ranges (read-only)."""
        from zenav.perception.scan import LaserScan as Scan  # numba: imported when first used

        mount = self.mount
        return Scan(
            stamp=to_seconds(self.header.stamp),
            angle_min=self.angle_min,
            angle_increment=self.angle_increment,
            range_min=self.range_min,
            range_max=self.range_max,
            ranges=self.ranges_array(),
            mount=(mount.x, mount.y, mount.yaw) if mount is not None else (0.0, 0.0, 0.0),
        )

    def ranges_array(self) -> npt.NDArray[np.float32]:
        """The ranges as a read-only float32 view of the message's bytes (no copy)."""
        return np.frombuffer(self.ranges, dtype=FLOAT32)

    def intensities_array(self) -> npt.NDArray[np.float32]:
        """The intensities as a read-only float32 view (empty when the sensor gives none)."""
        return np.frombuffer(self.intensities, dtype=FLOAT32)

    def angles(self) -> npt.NDArray[np.float64]:
        """Each beam's angle (rad, sensor frame): ``angle_min + i * angle_increment``."""
        return self.angle_min + self.angle_increment * np.arange(self.beams, dtype=np.float64)

    @classmethod
    def from_ranges(
        cls,
        ranges: npt.ArrayLike,
        *,
        header: Header,
        angle_min: float,
        angle_increment: float,
        range_min: float,
        range_max: float,
        time_increment: float = 0.0,
        scan_time: float = 0.0,
        intensities: npt.ArrayLike | None = None,
    ) -> LaserScan:
        """A scan of the beams in ``ranges`` (converted to float32); ``angle_max`` follows from
        the beam count, ``angle_min + (n - 1) * angle_increment``."""
        packed = pack(np.ravel(ranges), FLOAT32)
        beams = len(packed) // FLOAT32.itemsize
        return cls(
            header=header,
            angle_min=angle_min,
            angle_max=angle_min + (beams - 1) * angle_increment,
            angle_increment=angle_increment,
            time_increment=time_increment,
            scan_time=scan_time,
            range_min=range_min,
            range_max=range_max,
            ranges=packed,
            intensities=b"" if intensities is None else pack(np.ravel(intensities), FLOAT32),
        )


class Odometry(Message, frozen=True, kw_only=True):
    """The robot's planar pose in ``header.frame_id`` and its velocity in ``child_frame_id``."""

    header: Header
    child_frame_id: str
    pose: Pose2D
    twist: Twist


class CmdVel(Message, frozen=True, kw_only=True):
    """A velocity command. ``header.stamp`` is the stamp of the odometry (or scan) it answers, so
    the robot side can tell a fresh command from a stale one and replays stay deterministic."""

    header: Header
    twist: Twist


class Clock(Message, frozen=True, kw_only=True):
    """The simulation clock (int ns), which every service reads time from when it runs.

    ``scan`` is the stamp of the newest scan published at or before this instant (None: none
    yet): a lockstep controller waits for it before it answers the instant, since messages on
    different keys may arrive in any order.
    """

    stamp: NonNegInt
    scan: NonNegInt | None = None


class GroundTruth(Message, frozen=True, kw_only=True):
    """The simulator's true pose and velocity, the distance (m) driven so far and how many
    contacts have begun so far (its bumper: a new one ends the goal as a collision)."""

    header: Header
    pose: Pose2D
    twist: Twist
    distance_m: NonNegFloat = 0.0
    collisions: NonNegInt = 0

    def __post_init__(self) -> None:
        require_finite(self, "distance_m")


class Step(Message, frozen=True, kw_only=True):
    """One lockstep instant of the robot side in one message, for the controller that answers it:
    the odometry (its stamp is the instant's), the ground truth at it (None: a robot without one)
    and ``scan``, the stamp of the newest scan published at or before it (None: none yet), as the
    clock names it. The scan itself travels apart on its own key; the controller answers the
    step once that scan has come. In lockstep local-apf takes it in place of three messages
    (clock, ground truth, odometry), which the sim bridge still publishes for everyone else.
    """

    odometry: Odometry
    truth: GroundTruth | None = None
    scan: NonNegInt | None = None

    def __post_init__(self) -> None:
        stamp = self.odometry.header.stamp
        if self.truth is not None and self.truth.header.stamp != stamp:
            raise ValueError(
                f"truth.header.stamp ({self.truth.header.stamp}) must equal the odometry's "
                f"({stamp})"
            )
        if self.scan is not None and self.scan > stamp:
            raise ValueError(f"scan ({self.scan}) must not be after the odometry's stamp ({stamp})")

    @property
    def stamp(self) -> int:
        """The instant's stamp (ns): the odometry's."""
        return self.odometry.header.stamp
