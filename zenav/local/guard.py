"""The collision guard: the last check on a cmd_vel, against the scan and the tracked obstacles.

A command is *admissible* when the robot, holding it for one control period and then braking at
its deceleration limit along the same arc to rest (both wheels slowed alike, the speed dropping
by ``max_accel * period`` at each period's start: :func:`~zenav.local.sweep.braking_decel` on a
tight arc), keeps

- a gap of ``min(margin, gap now)`` to every scan point over that whole braking sweep: a robot
  already closer than ``margin`` may slide along or back away, never come nearer;
- out of every tracked obstacle's predicted disc *while it moves*: at each instant t the robot's
  place against the obstacle's constant-velocity place at t, its radius grown by
  ``track_margin + (margin_growth + velocity_std) tau`` and by how far it may turn off its line
  in that time, ``tau`` the time since the scan it was seen in
  (:func:`~zenav.local.sweep.moving_shortfall`). Once the robot stands still nothing is
  asked: an obstacle that runs into a robot at rest has made the contact (Fraichard's passive
  safety; an inevitable collision state is one from which every motion meets an obstacle).

The guard sends the command if it is admissible, else the first admissible one of: the command
slowed toward the hardest braking in reach, then at that speed turned either way as far as one
period allows; a standstill (``v = 0``, a turn on the spot sweeps nothing) always is. If none
is, it brakes as hard as it can along the arc it is on (the *braking continuation*).

Why there always is one while the predictions hold: the command sent at the last cycle was
admissible, and its braking continuation is the first period of that very braking sweep, so its
own sweep is the rest of it, already checked against the same predictions, which a cycle later
are only more certain (the margin of an instant ``tau`` away only shrinks as ``tau`` does). By
induction, from a robot at rest, no contact while moving unless an obstacle leaves its
prediction by more than the margin (it turns back, or the tracker was wrong); even then the
continuation is what is sent, the motion that ends soonest, never a turn into the obstacle. A
robot may thus enter an obstacle's lane only if its sweep clears the lane before the obstacle
arrives or stops short of it; planning to clear lanes is the planner's job (giving way, the
evasion check), which drives the same rule.

The continuation's exactness asks the base to do what the simulator does, hold each cmd_vel for
its period; a base that ramps to it instead is ahead of the model by at most
``max_accel period^2 / 2`` (5 mm at 1 m/s^2 and 0.1 s), which ``track_margin`` covers. Tracks
reach the guard once the navigator finds them moving; until then their returns are scan points,
held at their place.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

from zenav.local.fields import FloatArray
from zenav.local.limits import RobotLimits
from zenav.local.sweep import (
    REST_SPEED,
    arc_point,
    braking_decel,
    braking_travel,
    moving_shortfall,
    sweep_gap,
)
from zenav.local.types import Twist2D

TrackedDiscs = tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]
"""Tracked obstacles as the guard predicts them: centres (k, 2), velocities (k, 2), radii (k,),
velocity standard deviations (k,) and paces (k, 2), as seen at one scan."""

GuardSettings = tuple[
    float, float, float, float, float, float, float, float, float, float, float, float
]
""":class:`GuardLimits` as the kernels take them (:meth:`GuardLimits.settings`)."""

PASS = 1e-9
"""A shortfall up to this (m) passes: rounding, not a gap."""


class GuardLimits(NamedTuple):
    """What the guard holds a command to (lengths in m, times in s).

    - ``robot``: the robot's radius and acceleration limits.
    - ``margin``: the gap it keeps to every scan point.
    - ``track_margin``: the gap it keeps to every tracked obstacle's predicted place...
    - ``margin_growth``: ...growing by this much per second of prediction (m/s)...
    - ``velocity_sigmas``: ...and by this many of the track's velocity standard deviations...
    - ``restart``: ...and by this share of how much slower the track is than its pace (a walker
      paused, or slowing to turn back, may resume its pace any way)...
    - ``period``: the control period, over which the acceleration limits apply.
    - ``rest_horizon``: ...unless a track keeping its velocity would run into the robot at rest
      within this long (s; 0: never): then the restart spread is dropped, so that the robot may
      step out of its way rather than wait to be hit (:func:`run_into_at_rest`).
    - ``turn_accel``: ...and by how far a walking track may turn off its line in that time, at
      up to this lateral acceleration (m/s^2; ``turn_accel tau^2 / 2``, at most twice its walk).
    """

    robot: RobotLimits
    margin: float
    track_margin: float
    margin_growth: float
    velocity_sigmas: float
    restart: float
    period: float
    rest_horizon: float = 0.0
    turn_accel: float = 0.0

    def settings(self) -> GuardSettings:
        """The limits as the kernel takes them, a plain tuple (numba types a named tuple anew on
        every call from Python, a plain one from its cache)."""
        robot = self.robot
        return (
            robot.radius, robot.max_accel, robot.max_yaw_accel, robot.max_yaw_rate, self.margin,
            self.track_margin, self.margin_growth, self.velocity_sigmas, self.restart,
            self.rest_horizon, self.turn_accel, self.period,
        )  # fmt: skip


def guard(
    command: Twist2D,
    twist: Twist2D,
    points: FloatArray,
    tracked: TrackedDiscs,
    pose: tuple[float, float, float],
    limits: GuardLimits | GuardSettings,
    age: float = 0.0,
) -> Twist2D:
    """``command`` if it is admissible (see the module docstring) against the scan ``points``
    and the ``tracked`` discs as seen ``age`` seconds ago, else the first admissible command
    within one period's acceleration of ``twist``, else the braking continuation of ``twist``;
    ``command`` is already within the acceleration limits. ``limits`` may be given as
    :meth:`GuardLimits.settings`, as the planner does each cycle."""
    settings = limits.settings() if isinstance(limits, GuardLimits) else limits
    v, w = _guarded(
        (command.v, command.omega), (twist.v, twist.omega), points, tracked, pose, age, settings
    )
    return Twist2D(v, w)


def shortfall(
    command: Twist2D,
    points: FloatArray,
    tracked: TrackedDiscs,
    pose: tuple[float, float, float],
    limits: GuardLimits,
    age: float = 0.0,
) -> float:
    """How far ``command`` falls short of being admissible (<= ``PASS``: it is), in metres: the
    larger of its shortfalls to the scan and to the predicted discs."""
    command_vw = (command.v, command.omega)
    return float(_shortfall(command_vw, points, tracked, pose, age, limits.settings()))


def braking_continuation(twist: Twist2D, robot: RobotLimits, period: float) -> Twist2D:
    """The command that brakes ``twist`` as hard as it can along its arc for one period."""
    v, w = _continuation((twist.v, twist.omega), robot.max_accel, robot.max_yaw_accel, period)
    return Twist2D(v, w)


@numba.njit(cache=True)
def guard_brakes(
    pose: tuple[float, float, float],
    twist: tuple[float, float],
    tracked: TrackedDiscs,
    age: float,
    settings: GuardSettings,
) -> bool:
    """Whether the guard would refuse to hold ``twist`` at ``pose`` against the ``tracked``
    discs seen ``age`` seconds ago (their part of the rule alone, sampled once a period: a
    little stricter than the guard): a planner predicting its own motion asks this of the
    states on its way."""
    radius, accel, yaw_accel, _, _, track_margin, growth, sigmas, restart, _, turn, period = (
        settings
    )
    decel = braking_decel(twist[0], twist[1], accel, yaw_accel)
    margin = (track_margin, growth, sigmas, restart, turn)
    shortfall = moving_shortfall(pose, twist, decel, period, radius, tracked, age, margin, period)
    return shortfall > PASS


@numba.njit(cache=True)
def run_into_at_rest(
    pose: tuple[float, float, float],
    twist: tuple[float, float],
    tracked: TrackedDiscs,
    age: float,
    settings: GuardSettings,
) -> bool:
    """Whether a tracked obstacle keeping its velocity would come within ``track_margin`` of the
    robot standing where braking from ``twist`` along its arc brings it to rest, within
    ``rest_horizon`` seconds (the discs seen ``age`` seconds ago). Waiting there is then no
    safety at all, and the guard drops the restart spread: an obstacle that may walk on at its
    pace is no reason to stand in the way of one that is walking at the robot."""
    radius, accel, yaw_accel, _, _, track_margin, _, _, _, horizon, _, _ = settings
    centres, velocities, radii, _, _ = tracked
    if horizon <= 0.0 or centres.shape[0] == 0:
        return False
    x, y = pose[0], pose[1]
    v, w = twist
    if v != 0.0:
        decel = braking_decel(v, w, accel, yaw_accel)
        x, y = arc_point(pose, 1.0 if v > 0.0 else -1.0, w / abs(v), v * v / (2.0 * decel))
    for i in range(centres.shape[0]):
        ux, uy = velocities[i, 0], velocities[i, 1]
        dx, dy = centres[i, 0] + ux * age - x, centres[i, 1] + uy * age - y
        speed2 = ux * ux + uy * uy
        t = min(max(-(dx * ux + dy * uy) / speed2, 0.0), horizon) if speed2 > 0.0 else 0.0
        if math.hypot(dx + ux * t, dy + uy * t) - radius - radii[i] <= track_margin:
            return True
    return False


@numba.njit(cache=True)
def _continuation(
    twist: tuple[float, float], accel: float, yaw_accel: float, period: float
) -> tuple[float, float]:
    """:func:`braking_continuation` in the kernel."""
    v, w = twist
    slower = abs(v) - braking_decel(v, w, accel, yaw_accel) * period if v != 0.0 else 0.0
    if slower <= REST_SPEED:
        return 0.0, 0.0
    return math.copysign(slower, v), w * slower / abs(v)


@numba.njit(cache=True)
def _shortfall(
    command: tuple[float, float],
    points: FloatArray,
    tracked: TrackedDiscs,
    pose: tuple[float, float, float],
    age: float,
    settings: GuardSettings,
) -> float:
    """:func:`shortfall` in the kernel (``settings``: :meth:`GuardLimits.settings`)."""
    radius, accel, yaw_accel, _, margin, track_margin, growth, sigmas, restart, _, turn, period = (
        settings
    )
    if command[0] == 0.0:
        return -np.inf
    decel = braking_decel(command[0], command[1], accel, yaw_accel)
    travel = braking_travel(command[0], period, decel)
    sizes = np.zeros(points.shape[0])
    now, smallest = sweep_gap(points, sizes, pose, command, travel, radius, margin)
    spread = (track_margin, growth, sigmas, restart, turn)
    moving = moving_shortfall(pose, command, decel, period, radius, tracked, age, spread)
    return max(min(margin, now) - smallest, moving)


@numba.njit(cache=True)
def _guarded(
    command: tuple[float, float],
    twist: tuple[float, float],
    points: FloatArray,
    tracked: TrackedDiscs,
    pose: tuple[float, float, float],
    age: float,
    settings: GuardSettings,
) -> tuple[float, float]:
    """:func:`guard` in the kernel."""
    if _shortfall(command, points, tracked, pose, age, settings) <= PASS:
        return command
    if settings[8] > 0.0 and run_into_at_rest(pose, twist, tracked, age, settings):
        r, accel, yaw_accel, top, margin, gap, growth, sigmas, _, rest, turn, period = settings
        settings = (r, accel, yaw_accel, top, margin, gap, growth, sigmas, 0.0, rest, turn, period)
        if _shortfall(command, points, tracked, pose, age, settings) <= PASS:
            return command
    _, accel, yaw_accel, top, _, _, _, _, _, _, _, period = settings
    v, w = command
    brake = max(abs(twist[0]) - accel * period, 0.0) * (1.0 if v > 0.0 else -1.0)
    if abs(brake) > abs(v):
        brake = v
    turn = yaw_accel * period  # the drive clamps to ``top``: the guard checks what is driven
    for k in range(1, 7):
        if k <= 4:  # slowed on the command's yaw rate, the hardest braking last
            candidate = (v + (brake - v) * k / 4.0, w)
        elif k == 5:
            candidate = (brake, max(twist[1] - turn, -top))
        else:
            candidate = (brake, min(twist[1] + turn, top))
        if candidate[0] == 0.0:
            return candidate
        if _shortfall(candidate, points, tracked, pose, age, settings) <= PASS:
            return candidate
    return _continuation(twist, accel, yaw_accel, period)
