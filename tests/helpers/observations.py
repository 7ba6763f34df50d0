"""One local-planner observation for the planner tests: a pose, a twist, scan points, a goal."""

from __future__ import annotations

import numpy as np

from zenav.local.types import Observation, Pose2D, TrackedObstacle, Twist2D
from zenav.perception.scan_frame import MapMatch, ScanFrame


def observe(
    x: float = 0.0,
    y: float = 0.0,
    yaw: float = 0.0,
    *,
    goal: tuple[float, float] = (10.0, 0.0),
    scan: np.ndarray | None = None,
    twist: Twist2D | None = None,
    obstacles: tuple[TrackedObstacle, ...] = (),
    final_goal: bool = True,
    match: MapMatch | None = None,
    path: np.ndarray | None = None,
    stamp: float = 0.0,
) -> Observation:
    """The robot at ``(x, y, yaw)`` seeing map-frame ``scan`` points (none by default), the
    ``obstacles`` tracked (and moving); ``match`` is the static map's rule (none: no point is the
    map's); ``path`` the route ahead, for route followers; ``stamp`` the scan's and the cycle's."""
    points = np.empty((0, 2)) if scan is None else scan
    frame = ScanFrame.of_points(stamp, (x, y), points, match=match).with_tracks(obstacles)
    return Observation(
        stamp=stamp,
        pose=Pose2D(x, y, yaw),
        twist=twist or Twist2D(),
        scan=frame,
        goal=goal,
        final_goal=final_goal,
        obstacles=obstacles,
        path=path,
    )
