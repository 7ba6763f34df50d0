"""Giving way: crossing tracked obstacles' lanes when they leave time to, waiting outside them
when not, as a pedestrian crosses a street (map-aware obstacle model only).

The paper's dynamic field steers round every moving obstacle. When every tracked obstacle crosses
the robot's heading at ``yield_angle`` or more, the robot keeps to its course, the command of the
field without them, and decides only its speed on it (:func:`yield_share`):

1. *cross*: at the first of ``yield_shares`` of its speed whose hold keeps ``yield_gap`` off them
   and is never braked by the collision guard on the way (the guard's rule, held at the states
   the prediction passes through): a crossing once begun is not stopped in the lane;
2. else *wait*: drive the course and come to rest as far along it as it can (the first of
   ``yield_stops`` reachable), where waiting keeps ``wait_gap`` off them: the kerb;
3. else, with no kerb left (already in a lane), cross at the first share keeping ``wait_gap``.

Each is predicted as the evasion check predicts (:func:`~zenav.local.evasion.predict_primitive`),
with the obstacles walking on or turning back at their pace over the whole horizon, not only
``near_horizon``: a walker pacing its lane may turn back at any time once past where it turned
before. So the robot enters a lane only if it clears it before the next walker can be back, or
stops outside it. Where none works, and for ``yield_hold`` after (doubling while it keeps
failing again at once), the field steers as the paper's does.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from zenav.local.apf_params import GiveWayParams
from zenav.local.drive import Drive, steering_direction
from zenav.local.evasion import (
    GUARD_EVERY,
    EvasionLimits,
    predict_primitive,
    static_gap,
    within_reach,
)
from zenav.local.fields import FloatArray
from zenav.local.guard import GuardSettings
from zenav.local.obstacle_model import Paced, Scene
from zenav.local.types import Observation, Twist2D


class GiveWay:
    """The giving-way rule; its state is how long the field steers round after giving way
    failed."""

    def __init__(self, params: GiveWayParams, limits: EvasionLimits, guard: GuardSettings) -> None:
        self.params = params
        self._shares = np.array(params.yield_shares, dtype=np.float64)
        self._stops = np.array(params.yield_stops, dtype=np.float64)
        self._limits = tuple(
            limits._replace(keep=params.yield_gap, rest_keep=params.wait_gap, near=limits.horizon)
        )
        self._waiting = tuple(
            limits._replace(keep=params.wait_gap, rest_keep=params.wait_gap, near=limits.horizon)
        )
        self._guard = guard
        self.reset()

    def reset(self) -> None:
        """A new run: nothing to steer round yet."""
        self._steer_until, self._steer_count = -math.inf, 0

    def command(
        self,
        obs: Observation,
        scene: Scene,
        rho_g: float,
        static_field: tuple[float, float],
        velocity_term: tuple[float, float],
        drive: Drive,
        statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
    ) -> Twist2D | None:
        """To tracked obstacles crossing the robot's heading: its course (``drive`` following the
        field less the tracked obstacles' part, ``static_field``), crossing their lanes or
        waiting outside them (see the module docstring).

        None, and the dynamic field steers round them as the paper's does, when neither works,
        when one moves along the robot's line (slowing down lets one from behind catch up) or
        within ``yield_hold`` (doubling, up to 8 times, while giving way keeps failing again at
        once) of the last time neither did: a short pacing lane beside the robot would
        otherwise hold it in a loop of creeping up and backing off.
        """
        prm = self.params
        if not scene.centres.shape[0] or not prm.yield_shares:
            return None
        speeds = np.hypot(scene.velocities[:, 0], scene.velocities[:, 1])
        c, s = math.cos(obs.pose.yaw), math.sin(obs.pose.yaw)
        along = np.abs(scene.velocities[:, 0] * c + scene.velocities[:, 1] * s)
        crossing = math.cos(prm.yield_angle) * speeds
        if obs.stamp < self._steer_until or np.any(along > crossing):
            return None
        if not math.hypot(*static_field) > 0.0:
            return None
        course = drive.follow(steering_direction(static_field, velocity_term), rho_g, scene, obs)
        pose = (obs.pose.x, obs.pose.y, obs.pose.yaw, obs.twist.v, obs.twist.omega)
        held = (course.v, course.omega)
        share, stop_at = yield_share(
            pose, held, self._shares, self._stops, (self._limits, self._waiting), scene.paced,
            statics, self._guard,
        )  # fmt: skip
        if share >= 0.0:
            v = course.v * share
            if stop_at < math.inf:  # as fast as it can go and still stop there
                brake = drive.robot.max_accel * drive.params.control_period
                cap = math.sqrt(brake * brake + 2.0 * drive.robot.max_accel * stop_at) - brake
                v = math.copysign(min(abs(v), cap), v)
            return drive.limit(v, course.omega, obs.twist)
        again = obs.stamp - self._steer_until < prm.yield_hold
        self._steer_count = self._steer_count + 1 if again else 0
        self._steer_until = obs.stamp + prm.yield_hold * 2.0 ** min(self._steer_count, 3)
        return None

    def hold(
        self,
        obs: Observation,
        course: Twist2D,
        scene: Scene,
        statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
    ) -> float:
        """The share of ``course``'s speed to hold it at: the first of ``yield_shares`` that keeps
        ``yield_gap`` off the tracked obstacles and that the collision guard never brakes, else 0
        (stand, turning as ``course`` does) where standing keeps ``wait_gap``; -1 when neither.
        Predicted as crossing is (:func:`yield_share`)."""
        pose = (obs.pose.x, obs.pose.y, obs.pose.yaw, obs.twist.v, obs.twist.omega)
        return hold_share(
            pose, (course.v, course.omega), self._shares, (self._limits, self._waiting),
            scene.paced, statics, self._guard,
        )  # fmt: skip


@numba.njit(cache=True)
def hold_share(
    pose: tuple[float, float, float, float, float],
    command: tuple[float, float],
    shares: FloatArray,
    evasion_limits: tuple[tuple[float, ...], tuple[float, ...]],
    tracked: Paced,
    statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
    guard: GuardSettings,
) -> float:
    """The kernel of :meth:`GiveWay.hold`; its arguments are :func:`yield_share`'s."""
    limits, waiting = EvasionLimits(*evasion_limits[0]), EvasionLimits(*evasion_limits[1])
    points, clearance, grid = statics
    floor = min(static_gap(pose[0], pose[1], points, clearance, grid, limits.robot_radius), 0.0)
    share = _crossing(pose, command, shares, limits, tracked, statics, floor, guard)
    if share >= 0.0:
        return share
    target = (0.0, command[1], 0.0)
    contact, _, _, _ = predict_primitive(
        pose, target, waiting, tracked, statics, floor, guard=guard, guard_every=GUARD_EVERY
    )
    return 0.0 if contact == np.inf else -1.0


@numba.njit(cache=True)
def yield_share(
    pose: tuple[float, float, float, float, float],
    command: tuple[float, float],
    shares: FloatArray,
    stops: FloatArray,
    evasion_limits: tuple[tuple[float, ...], tuple[float, ...]],
    tracked: Paced,
    statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
    guard: GuardSettings,
) -> tuple[float, float]:
    """``(share, stop_at)``: the share of ``command``'s speed to drive its course at and the
    arc length to come to rest within (``inf``: none), by the rule of the module docstring;
    ``(-1, inf)`` when none works. ``evasion_limits`` are two
    :class:`~zenav.local.evasion.EvasionLimits` as plain tuples, for crossing and for waiting:
    a crossing keeps the first's ``keep`` (``yield_gap``), then the second's (``wait_gap``), off
    the tracked obstacles over ``horizon`` and is never braked by the collision guard
    (``guard``: its settings) on the way; waiting keeps the second's. The other arguments are
    :func:`~zenav.local.evasion.choose_primitive`'s."""
    limits, waiting = EvasionLimits(*evasion_limits[0]), EvasionLimits(*evasion_limits[1])
    x, y, _, v, _ = pose
    fastest = max(abs(v), abs(command[0]))  # the robot's speed stays within these
    if not within_reach(x, y, fastest, tracked, limits):
        return shares[0], np.inf  # none can come within keep: every share keeps it
    points, clearance, grid = statics
    floor = min(static_gap(x, y, points, clearance, grid, limits.robot_radius), 0.0)
    share = _crossing(pose, command, shares, limits, tracked, statics, floor, guard)
    if share >= 0.0:
        return share, np.inf
    braking = v * v / (2.0 * limits.max_accel)
    target = (command[0], command[1], command[0])
    for stop_at in stops:
        if stop_at < braking and stop_at > 0.0:
            continue  # beyond reach: it cannot stop that soon
        contact, _, _, _ = predict_primitive(
            pose, target, waiting, tracked, statics, floor, stop_at=max(stop_at, braking),
            guard=guard, guard_every=GUARD_EVERY,
        )  # fmt: skip
        if contact == np.inf:
            return 1.0, max(stop_at, braking)
    return _crossing(pose, command, shares, waiting, tracked, statics, floor, guard), np.inf


@numba.njit(cache=True)
def _crossing(
    pose: tuple[float, float, float, float, float],
    command: tuple[float, float],
    shares: FloatArray,
    limits: EvasionLimits,
    tracked: Paced,
    statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
    floor: float,
    guard: GuardSettings,
) -> float:
    """The first of ``shares`` of ``command``'s speed whose hold keeps ``limits.keep`` off the
    tracked obstacles and that the collision guard never brakes on the way; -1 when none."""
    for share in shares:
        slowed = command[0] * share
        target = (slowed, command[1], slowed)
        contact, _, _, binds = predict_primitive(
            pose, target, limits, tracked, statics, floor, guard=guard, guard_every=GUARD_EVERY
        )
        if contact == np.inf and binds == np.inf:
            return share
    return -1.0
