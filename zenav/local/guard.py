"""The collision guard: the last check on a cmd_vel, against the scan it was computed from.

A circular differential-drive robot can always avoid driving into what it sees: turning on the
spot sweeps nothing. The guard holds a command to that. It predicts the robot disc along the
command's arc for one control period and then braking at ``max_accel`` on the same arc (both
wheels slowed alike), and requires that the gap to the scan points never falls below
``min(margin, gap now)``: a robot already closer than ``margin`` may slide along or back away,
never come nearer. A command that fails is slowed toward the slowest speed the acceleration
limit allows, then, at that speed, turned; if none passes, the one keeping the largest gap wins.
Points of moving obstacles count at their current place only: the guard keeps the robot from
running into them, evading them is the planner's job.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from zenav.local.fields import FloatArray
from zenav.local.types import Twist2D

SWEEP_STEP = 0.02
"""Sampling step (m) along the guarded arc."""


@numba.njit(cache=True)
def sweep_gap(
    points: FloatArray,
    pose: tuple[float, float, float],
    command: tuple[float, float],
    travel: float,
    radius: float,
    bound: float = 1.0,
) -> tuple[float, float]:
    """The disc's gap (surface to nearest point) now, and its smallest over the arc of
    ``command = (v, omega)`` (its curvature; backward when ``v < 0``) for ``travel`` metres,
    to the points that can come within ``bound`` of it (the others' gap stays above that)."""
    x, y, yaw = pose
    reach = travel + radius + bound
    near = np.empty(points.shape[0], dtype=np.int64)
    m = 0
    now = np.inf
    for i in range(points.shape[0]):
        d = math.hypot(points[i, 0] - x, points[i, 1] - y)
        now = min(now, d - radius)
        if d <= reach:
            near[m] = i
            m += 1
    if travel <= 0.0 or m == 0:
        return now, now
    sign = 1.0 if command[0] >= 0.0 else -1.0
    curvature = command[1] / abs(command[0])
    smallest = now
    n = max(1, math.ceil(travel / SWEEP_STEP))
    for k in range(1, n + 1):
        s = travel * k / n
        heading = yaw + curvature * s  # the yaw turns by curvature per metre driven, either way
        if abs(curvature) * s < 1e-9:
            qx, qy = x + sign * s * math.cos(yaw), y + sign * s * math.sin(yaw)
        else:
            qx = x + sign * (math.sin(heading) - math.sin(yaw)) / curvature
            qy = y - sign * (math.cos(heading) - math.cos(yaw)) / curvature
        for j in range(m):
            i = near[j]
            smallest = min(smallest, math.hypot(points[i, 0] - qx, points[i, 1] - qy) - radius)
    return now, smallest


def braking_travel(speed: float, period: float, accel: float) -> float:
    """How far the robot drives holding ``speed`` for ``period`` and then braking at ``accel``."""
    return abs(speed) * period + speed * speed / (2.0 * accel)


def guard(
    command: Twist2D,
    twist: Twist2D,
    points: FloatArray,
    pose: tuple[float, float, float],
    limits: tuple[float, float, float, float, float],
) -> Twist2D:
    """``command`` if its braking arc keeps clear of ``points``, else the nearest command within
    one period's acceleration of ``twist`` that does (see the module docstring).

    ``limits = (radius, margin, max_accel, max_yaw_accel, period)``: ``radius`` is the robot's,
    ``command`` is already within the acceleration limits.
    """
    radius, margin, accel, yaw_accel, period = limits
    if command.v == 0.0 or points.shape[0] == 0:
        return command
    travel = braking_travel(command.v, period, accel)
    now, smallest = sweep_gap(points, pose, (command.v, command.omega), travel, radius, margin)
    if smallest >= min(margin, now) - 1e-9:
        return command  # the common case: nothing to slow for
    brake = max(abs(twist.v) - accel * period, 0.0) * math.copysign(1.0, command.v)
    if abs(brake) > abs(command.v):
        brake = command.v
    speeds = [command.v + (brake - command.v) * k / 4.0 for k in range(1, 5)]
    turns = (twist.omega - yaw_accel * period, twist.omega + yaw_accel * period)
    candidates = [(v, command.omega) for v in speeds] + [(brake, w) for w in turns]
    best, best_gap = (command.v, command.omega), smallest
    for v, w in candidates:
        if v == 0.0:
            return Twist2D(0.0, w)
        travel = braking_travel(v, period, accel)
        now, smallest = sweep_gap(points, pose, (v, w), travel, radius, margin)
        if smallest >= min(margin, now) - 1e-9:
            return Twist2D(v, w)
        if smallest > best_gap:
            best, best_gap = (v, w), smallest
    return Twist2D(*best)
