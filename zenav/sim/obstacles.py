"""Moving circular obstacles that follow waypoint lists at constant speed.

Position and velocity are closed-form functions of simulated time (arc length = speed * elapsed),
so they never drift and any instant can be queried directly. ``start_time`` with ``appear`` models
the obstacles that show up during a run (the paper's Fig. 10(a)/(b)); ``pause`` the walkers that
stop a moment at each waypoint, as people do at the end of a lane.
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
    its first waypoint (a negative ``start_time`` starts it part-way through its cycle). It stands
    still ``pause`` (s) at every waypoint it reaches: both ends and the corners of a ``pingpong``,
    every corner of a ``loop``, the intermediate waypoints of a ``once``. A single waypoint or zero
    speed makes a static obstacle.
    """

    radius: float
    waypoints: tuple[tuple[float, float], ...]
    speed: float = 0.0
    motion: Motion = Motion.LOOP
    start_time: float = 0.0
    appear: bool = False
    pause: float = 0.0

    def __post_init__(self) -> None:
        check_param(self.radius > 0.0, "radius", "must be > 0", self.radius)
        check_param(0.0 <= self.speed < math.inf, "speed", "must be finite and >= 0", self.speed)
        check_param(math.isfinite(self.start_time), "start_time", "must be finite", self.start_time)
        check_param(0.0 <= self.pause < math.inf, "pause", "must be finite and >= 0", self.pause)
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

    @cached_property
    def _dwells(self) -> tuple[tuple[float, ...], tuple[float, ...], float]:
        """With a ``pause``: the arc lengths along one cycle at which it reaches a waypoint, the
        instants (s into the cycle) it does, and the cycle's period (s). The last waypoint of a
        ``once`` ends its motion rather than starting a pause."""
        _, cum = self._path
        total = cum[-1]
        if self.motion is Motion.PINGPONG:
            stops = (*cum[1:], *(2.0 * total - c for c in reversed(cum[:-1])))
        else:
            stops = cum[1:] if self.motion is Motion.LOOP else cum[1:-1]
        arrivals = tuple(s / self.speed + k * self.pause for k, s in enumerate(stops))
        period = (stops[-1] if stops else total) / self.speed + len(stops) * self.pause
        return stops, arrivals, period

    def _travelled(self, elapsed: float) -> tuple[float, bool]:
        """The arc length run ``elapsed`` s after ``start_time`` (within one cycle when it
        pauses), and whether it is moving then rather than pausing at a waypoint."""
        if self.pause == 0.0 or not self.moving or elapsed <= 0.0:
            return self.speed * elapsed, True
        stops, arrivals, period = self._dwells
        if self.motion is not Motion.ONCE:
            elapsed %= period
        k = bisect_right(arrivals, elapsed)  # waypoints reached so far in this cycle
        if k and elapsed < arrivals[k - 1] + self.pause:
            return stops[k - 1], False
        return self.speed * (elapsed - k * self.pause), True

    @property
    def legs(self) -> list[tuple[tuple[float, float], tuple[float, float]]]:
        """The straight legs it walks, waypoint to waypoint (a ``loop``'s closing one too)."""
        return list(itertools.pairwise(self._path[0]))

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
        s, moving = self._travelled(t - self.start_time)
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
        speed = sign * self.speed if moving else 0.0
        return (ax + f * ux, ay + f * uy), (speed * ux, speed * uy)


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
