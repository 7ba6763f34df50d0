"""Moving circular obstacles that follow waypoint lists at constant speed.

Position and velocity are closed-form functions of simulated time (arc length = speed * elapsed),
so they never drift and any instant can be queried directly. ``start_time`` with ``appear`` models
the obstacles that show up during a run (the paper's Fig. 10(a)/(b)).
"""

from __future__ import annotations

import itertools
import math
from bisect import bisect_right
from dataclasses import dataclass
from enum import StrEnum
from functools import cached_property

import numpy as np
import numpy.typing as npt

from zenav.sim.robot import check_param


class Motion(StrEnum):
    """How an obstacle runs through its waypoints."""

    LOOP = "loop"
    """Last waypoint back to the first, forever."""
    PINGPONG = "pingpong"
    """Forward to the last waypoint, then back to the first, forever."""
    ONCE = "once"
    """Forward to the last waypoint and stop there."""


@dataclass(frozen=True)
class MovingObstacle:
    """A disc of ``radius`` (m) moving at ``speed`` (m/s) through ``waypoints`` (map frame, m).

    Before ``start_time`` (s) it is absent when ``appear`` is true, otherwise present and still at
    its first waypoint. A single waypoint or zero speed makes a static obstacle.
    """

    radius: float
    waypoints: tuple[tuple[float, float], ...]
    speed: float = 0.0
    motion: Motion = Motion.LOOP
    start_time: float = 0.0
    appear: bool = False

    def __post_init__(self) -> None:
        check_param(self.radius > 0.0, "radius", "must be > 0", self.radius)
        check_param(0.0 <= self.speed < math.inf, "speed", "must be finite and >= 0", self.speed)
        check_param(math.isfinite(self.start_time), "start_time", "must be finite", self.start_time)
        check_param(
            self.motion in tuple(Motion),
            "motion",
            f"must be one of {[str(m) for m in Motion]}",
            self.motion,
        )
        check_param(
            len(self.waypoints) >= 1, "waypoints", "needs at least one [x, y]", self.waypoints
        )
        points = tuple((float(p[0]), float(p[1])) for p in self.waypoints)
        for i in range(1, len(points)):
            check_param(
                points[i] != points[i - 1],
                f"waypoints[{i}]",
                "must differ from the previous waypoint",
                points[i],
            )
        object.__setattr__(self, "waypoints", points)
        object.__setattr__(self, "motion", Motion(self.motion))

    @cached_property
    def _path(self) -> tuple[tuple[tuple[float, float], ...], tuple[float, ...]]:
        """The polyline actually travelled and its cumulative arc lengths (starting at 0)."""
        points = self.waypoints
        if self.motion is Motion.LOOP and len(points) > 1 and points[-1] != points[0]:
            points = (*points, points[0])
        cum = [0.0]
        for a, b in itertools.pairwise(points):
            cum.append(cum[-1] + math.hypot(b[0] - a[0], b[1] - a[1]))
        return points, tuple(cum)

    @property
    def length(self) -> float:
        """Length (m) of one pass along the path (the closing leg included for ``loop``)."""
        return self._path[1][-1]

    def present(self, t: float) -> bool:
        return not (self.appear and t < self.start_time)

    @property
    def moving(self) -> bool:
        """Whether it ever moves: a speed and a second waypoint."""
        return self.speed > 0.0 and len(self.waypoints) > 1

    def state(self, t: float) -> tuple[tuple[float, float], tuple[float, float]]:
        """Position (m) and velocity (m/s) at time ``t`` (also defined while absent)."""
        points, cum = self._path
        total = cum[-1]
        s = self.speed * (t - self.start_time)
        if s <= 0.0 or total == 0.0:
            return points[0], (0.0, 0.0)
        sign = 1.0
        if self.motion is Motion.LOOP:
            s = s % total
        elif self.motion is Motion.PINGPONG:
            s = s % (2.0 * total)
            if s > total:
                s, sign = 2.0 * total - s, -1.0
        elif s >= total:
            return points[-1], (0.0, 0.0)
        i = min(bisect_right(cum, s) - 1, len(cum) - 2)
        (ax, ay), (bx, by) = points[i], points[i + 1]
        seg = cum[i + 1] - cum[i]
        ux, uy = (bx - ax) / seg, (by - ay) / seg
        f = s - cum[i]
        return (ax + f * ux, ay + f * uy), (sign * self.speed * ux, sign * self.speed * uy)


@dataclass(frozen=True, eq=False)
class ObstacleSnapshot:
    """The present obstacles at one instant, as arrays: ``index`` into the obstacle list,
    ``centres`` (k, 2) m, ``velocities`` (k, 2) m/s and ``radii`` (k,) m."""

    index: npt.NDArray[np.int64]
    centres: npt.NDArray[np.float64]
    velocities: npt.NDArray[np.float64]
    radii: npt.NDArray[np.float64]


def snapshot(obstacles: tuple[MovingObstacle, ...], t: float) -> ObstacleSnapshot:
    """The obstacles present at time ``t`` with their true positions and velocities.

    The arrays are read-only, so one snapshot can be shared by every reader of that instant.
    """
    index = [i for i, ob in enumerate(obstacles) if ob.present(t)]
    states = np.array([[*p, *v] for p, v in (obstacles[i].state(t) for i in index)])
    states = states.reshape(-1, 4)
    out = ObstacleSnapshot(
        index=np.array(index, dtype=np.int64),
        centres=states[:, :2],
        velocities=states[:, 2:],
        radii=np.array([obstacles[i].radius for i in index], dtype=np.float64),
    )
    for array in (out.index, out.centres, out.velocities, out.radii):
        array.flags.writeable = False
    return out
