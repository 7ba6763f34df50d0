"""Blind corners: the phantom walkers of a scan's shadows, as the collision guard predicts them.

Each occlusion edge of the scan next to free map space may hide a walker
(:mod:`zenav.perception.occlusion`); the guard holds the robot's braking sweep off each phantom
walking straight at the robot at ``speed`` (:class:`~zenav.local.apf_params.DriveParams`'
``guard_occlusion_speed``), as it holds it off a tracked walker. The robot thus comes round a
corner no faster than it can stop before anyone stepping round it at that pace reaches it, and
at full speed where it sees far enough. A phantom is never seen as a track: it shapes no field,
no evasion and no route, only how fast the robot may go.
"""

from __future__ import annotations

import math

import numpy as np

from zenav.costmap import Costmap
from zenav.local.guard import TrackedDiscs
from zenav.local.limits import RobotLimits
from zenav.local.obstacle_model import grid_origin
from zenav.local.types import Pose2D
from zenav.perception.occlusion import shadow_walkers
from zenav.perception.scan_frame import ScanFrame


class BlindCorners:
    """Phantom walkers of ``radius`` at ``speed`` (m, m/s) on ``costmap``'s free space, looked
    for as far as they could reach a ``robot`` braking from its top speed within two control
    ``period``-s of scan age."""

    def __init__(
        self, speed: float, radius: float, costmap: Costmap, robot: RobotLimits, period: float
    ) -> None:
        self.speed = speed
        self.radius = radius
        self._clearance = costmap.clearance
        self._origin = grid_origin(costmap)
        stopping = 3.0 * period + robot.max_speed / robot.max_accel
        self._reach = robot.radius + 2.0 * radius + (speed + robot.max_speed) * stopping

    def with_phantoms(self, tracked: TrackedDiscs, frame: ScanFrame, pose: Pose2D) -> TrackedDiscs:
        """``tracked`` followed by the phantom walkers of ``frame``'s shadows, each walking at
        the robot at ``pose``."""
        bearings, ranges, _ = frame.beams.by_bearing
        centres = shadow_walkers(
            bearings, ranges, frame.occluders, frame.origin, self.radius, self._reach,
            self._clearance, self._origin,
        )  # fmt: skip
        k = centres.shape[0]
        if k == 0:
            return tracked
        toward = np.array([pose.x, pose.y]) - centres
        distance = np.maximum(np.hypot(toward[:, 0], toward[:, 1]), math.ulp(1.0))
        velocities = toward * (self.speed / distance)[:, None]
        own_centres, own_velocities, radii, stds, paces = tracked
        return (
            np.concatenate((own_centres, centres)),
            np.concatenate((own_velocities, velocities)),
            np.concatenate((radii, np.full(k, self.radius))),
            np.concatenate((stds, np.zeros(k))),
            np.concatenate((paces, velocities)),
        )
