"""The 2D lidar scan (sensor_msgs/LaserScan semantics) and its projection into the map frame."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
import numpy.typing as npt

from zenav.local.types import Pose2D


@dataclass(frozen=True, eq=False)
class LaserScan:
    """One sweep of a planar lidar, as sensor_msgs/LaserScan.

    Beam ``i`` points at ``angle_min + i * angle_increment`` in the sensor's frame, which sits at
    ``mount`` (x, y, yaw) in the robot's (ROS's base_link -> laser transform; zero: the robot's
    own). A range outside ``[range_min, range_max)`` (including ``inf`` and ``nan``) is "no
    return".
    """

    stamp: float
    angle_min: float
    angle_increment: float
    range_min: float
    range_max: float
    ranges: npt.NDArray[np.float32]
    mount: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def sensor_pose(self, pose: Pose2D) -> Pose2D:
        """Where the sensor is when the robot is at ``pose``."""
        mx, my, myaw = self.mount
        if mx == my == myaw == 0.0:
            return pose
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        return Pose2D(pose.x + c * mx - s * my, pose.y + s * mx + c * my, pose.yaw + myaw)

    @property
    def angles(self) -> npt.NDArray[np.float64]:
        return self.angle_min + self.angle_increment * np.arange(self.ranges.size, dtype=np.float64)

    @property
    def valid(self) -> npt.NDArray[np.bool_]:
        r = self.ranges
        return np.isfinite(r) & (r >= self.range_min) & (r < self.range_max)

    def points(self, pose: Pose2D) -> npt.NDArray[np.float64]:
        """Map-frame hit points ``(n, 2)`` of the valid returns, the robot at ``pose``."""
        pose = self.sensor_pose(pose)
        r, theta = _valid_polar(
            self.ranges, self.angle_min, self.angle_increment, self.range_min, self.range_max,
            pose.yaw,
        )  # fmt: skip
        return _to_map(r, np.cos(theta), np.sin(theta), pose.x, pose.y)

    def clear_points(self, pose: Pose2D) -> npt.NDArray[np.float64]:
        """Map-frame ends ``(n, 2)``, at ``range_max``, of the beams that met nothing within it
        (``inf`` or at least ``range_max``; ``nan`` and too-near readings tell nothing): space
        those beams saw free."""
        pose = self.sensor_pose(pose)
        r = self.ranges
        clear = np.isinf(r) | (r >= self.range_max)
        theta = pose.yaw + self.angles[clear]
        ranges = np.full(theta.size, self.range_max)
        return _to_map(ranges, np.cos(theta), np.sin(theta), pose.x, pose.y)


@numba.njit(cache=True)
def _valid_polar(
    ranges: npt.NDArray[np.float32],
    angle_min: float,
    increment: float,
    range_min: float,
    range_max: float,
    yaw: float,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Range (m) and map-frame bearing of each valid return: one pass, no temporaries."""
    r = np.empty(ranges.size)
    theta = np.empty(ranges.size)
    n = 0
    for i in range(ranges.size):
        value = ranges[i]
        if np.isfinite(value) and value >= range_min and value < range_max:
            r[n] = value
            theta[n] = yaw + (angle_min + increment * i)
            n += 1
    return r[:n], theta[:n]


@numba.njit(cache=True)
def _to_map(
    r: npt.NDArray[np.float64],
    cos: npt.NDArray[np.float64],
    sin: npt.NDArray[np.float64],
    x: float,
    y: float,
) -> npt.NDArray[np.float64]:
    """Points ``(x + r cos, y + r sin)`` as an ``(n, 2)`` array."""
    out = np.empty((r.size, 2))
    for i in range(r.size):
        out[i, 0] = x + r[i] * cos[i]
        out[i, 1] = y + r[i] * sin[i]
    return out
