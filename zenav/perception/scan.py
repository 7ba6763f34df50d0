"""The 2D lidar scan (sensor_msgs/LaserScan semantics) and its projection into the map frame."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from zenav.local.types import Pose2D


@dataclass(frozen=True, eq=False)
class LaserScan:
    """One sweep of a planar lidar, as sensor_msgs/LaserScan.

    Beam ``i`` points at ``angle_min + i * angle_increment`` in the robot frame. A range outside
    ``[range_min, range_max)`` (including ``inf`` and ``nan``) is "no return".
    """

    stamp: float
    angle_min: float
    angle_increment: float
    range_min: float
    range_max: float
    ranges: npt.NDArray[np.float32]

    @property
    def angles(self) -> npt.NDArray[np.float64]:
        return self.angle_min + self.angle_increment * np.arange(self.ranges.size, dtype=np.float64)

    @property
    def valid(self) -> npt.NDArray[np.bool_]:
        r = self.ranges
        return np.isfinite(r) & (r >= self.range_min) & (r < self.range_max)

    def points(self, pose: Pose2D) -> npt.NDArray[np.float64]:
        """Map-frame hit points ``(n, 2)`` of the valid returns, seen from ``pose``."""
        valid = self.valid
        theta = pose.yaw + self.angles[valid]
        r = self.ranges[valid].astype(np.float64)
        return np.column_stack((pose.x + r * np.cos(theta), pose.y + r * np.sin(theta)))
