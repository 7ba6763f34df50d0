"""The collision guard: the last check on a cmd_vel, against the scan and the tracked obstacles.

A circular differential-drive robot can always avoid driving into what it sees: turning on the
spot sweeps nothing. The guard holds a command to that. It predicts the robot disc along the
command's arc for one control period and then braking at ``max_accel`` on the same arc (both
wheels slowed alike), and requires that the gap to the scan points never falls below
``min(margin, gap now)``: a robot already closer than ``margin`` may slide along or back away,
never come nearer. The tracked obstacles, which the planner takes out of the scan, are discs
held to ``track_margin`` alike, at their current place: the guard keeps the robot from running
into them, evading one that runs into it is the planner's job (holding the robot to a moving
obstacle's predicted place vetoes the side-steps that clear its way). A command that fails is
slowed toward the slowest speed the acceleration limit allows, then, at that speed, turned; if
none passes, the one falling least short wins.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from zenav.local.fields import FloatArray
from zenav.local.limits import RobotLimits
from zenav.local.sweep import braking_travel, sweep_gap
from zenav.local.types import Twist2D


class GuardLimits(NamedTuple):
    """What the guard holds a command to (lengths in m, times in s).

    - ``robot``: the robot's radius and acceleration limits.
    - ``margin``: the gap it keeps to every scan point.
    - ``track_margin``: the gap it keeps to every tracked obstacle.
    - ``period``: the control period, over which the acceleration limits apply.
    """

    robot: RobotLimits
    margin: float
    track_margin: float
    period: float


def _shortfall(
    command: tuple[float, float],
    points: FloatArray,
    tracked: tuple[FloatArray, FloatArray],
    pose: tuple[float, float, float],
    limits: GuardLimits,
) -> float:
    """How far ``command`` falls short of the guard's gaps (<= 0: it passes)."""
    radius, margin, track_margin = limits.robot.radius, limits.margin, limits.track_margin
    travel = braking_travel(command[0], limits.period, limits.robot.max_accel)
    now, smallest = sweep_gap(
        points, np.zeros(points.shape[0]), pose, command, travel, radius, margin
    )
    centres, radii = tracked
    now_t, smallest_t = sweep_gap(centres, radii, pose, command, travel, radius, track_margin)
    return max(min(margin, now) - smallest, min(track_margin, now_t) - smallest_t)


def guard(
    command: Twist2D,
    twist: Twist2D,
    points: FloatArray,
    tracked: tuple[FloatArray, FloatArray],
    pose: tuple[float, float, float],
    limits: GuardLimits,
) -> Twist2D:
    """``command`` if its braking arc keeps clear of ``points`` and of the ``tracked`` discs
    ``(centres, radii)``, else the nearest command within one period's acceleration
    of ``twist`` that does (see the module docstring); ``command`` is already within the
    acceleration limits."""
    if command.v == 0.0 or points.shape[0] + tracked[0].shape[0] == 0:
        return command
    short = _shortfall((command.v, command.omega), points, tracked, pose, limits)
    if short <= 1e-9:
        return command  # the common case: nothing to slow for
    accel, yaw_accel, period = limits.robot.max_accel, limits.robot.max_yaw_accel, limits.period
    brake = max(abs(twist.v) - accel * period, 0.0) * math.copysign(1.0, command.v)
    if abs(brake) > abs(command.v):
        brake = command.v
    speeds = [command.v + (brake - command.v) * k / 4.0 for k in range(1, 5)]
    top = limits.robot.max_yaw_rate  # the drive clamps to it: the guard checks what is driven
    turn = yaw_accel * period
    turns = (max(twist.omega - turn, -top), min(twist.omega + turn, top))
    candidates = [(v, command.omega) for v in speeds] + [(brake, w) for w in turns]
    best, best_short = (command.v, command.omega), short
    for v, w in candidates:
        if v == 0.0:
            return Twist2D(0.0, w)
        short = _shortfall((v, w), points, tracked, pose, limits)
        if short <= 1e-9:
            return Twist2D(v, w)
        if short < best_short:
            best, best_short = (v, w), short
    return Twist2D(*best)
