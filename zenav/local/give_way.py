"""Giving way: slowing down on the course for tracked obstacles that cross it, as a driver gives
way at a crossing, instead of steering round them (map-aware obstacle model only).

The paper's dynamic field steers round every moving obstacle. When every tracked obstacle crosses
the robot's heading at ``yield_angle`` or more, the robot drives its course, the command of the
field without them, at the first of ``yield_shares`` of its speed that the evasion check's
prediction keeps ``yield_gap`` off them (:func:`yield_share`), and only where braking to a stop
would keep it too. Otherwise, and for ``yield_hold`` after giving way failed (doubling while it
keeps failing again at once), the field steers as the paper's does.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from zenav.local.apf_params import GiveWayParams
from zenav.local.drive import Drive, steering_direction
from zenav.local.evasion import EvasionLimits, predict_primitive, static_gap, within_reach
from zenav.local.fields import FloatArray
from zenav.local.obstacle_model import Scene
from zenav.local.types import Observation, Twist2D


class GiveWay:
    """The giving-way rule; its state is how long the field steers round after giving way
    failed."""

    def __init__(self, params: GiveWayParams, limits: EvasionLimits) -> None:
        self.params = params
        self._shares = np.array(params.yield_shares, dtype=np.float64)
        self._limits = tuple(limits._replace(keep=params.yield_gap))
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
        field less the tracked obstacles' part, ``static_field``), slowed to the first of
        ``yield_shares`` that keeps them ``yield_gap`` away, as a driver gives way at a crossing.

        None, and the dynamic field steers round them as the paper's does, when no share keeps
        the gap, when one moves along the robot's line (slowing down lets one from behind catch
        up) or within ``yield_hold`` (doubling, up to 8 times, while giving way keeps failing
        again at once) of the last time no share did: a short pacing lane beside the robot would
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
        tracked = (scene.centres, scene.velocities, scene.radii)
        held = (course.v, course.omega)
        share = yield_share(pose, held, self._shares, self._limits, tracked, statics)
        if share >= 0.0:
            return drive.limit(course.v * share, course.omega, obs.twist)
        again = obs.stamp - self._steer_until < prm.yield_hold
        self._steer_count = self._steer_count + 1 if again else 0
        self._steer_until = obs.stamp + prm.yield_hold * 2.0 ** min(self._steer_count, 3)
        return None


@numba.njit(cache=True)
def yield_share(
    pose: tuple[float, float, float, float, float],
    command: tuple[float, float],
    shares: FloatArray,
    evasion_limits: tuple[float, ...],
    tracked: tuple[FloatArray, FloatArray, FloatArray],
    statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
) -> float:
    """The largest of ``shares`` of ``command``'s speed whose hold keeps every tracked obstacle
    beyond ``keep`` over ``horizon``, as :func:`~zenav.local.evasion.predict_primitive` predicts
    them (turning back within ``near`` included); -1 when none does, or when braking to a stop
    would not keep it: the robot slows down only where it may also stand and wait. The
    arguments are :func:`~zenav.local.evasion.choose_primitive`'s (``evasion_limits`` an
    :class:`~zenav.local.evasion.EvasionLimits` as a plain tuple)."""
    limits = EvasionLimits(*evasion_limits)
    x, y, _, v, _ = pose
    fastest = max(abs(v), abs(command[0]))  # the robot's speed stays within these
    if not within_reach(x, y, fastest, tracked, limits):
        return shares[0]  # none can come within keep: every share keeps it
    points, clearance, grid = statics
    floor = min(static_gap(x, y, points, clearance, grid, limits.robot_radius), 0.0)
    stop = (0.0, 0.0, 0.0)
    if predict_primitive(pose, stop, limits, tracked, statics, floor)[0] != np.inf:
        return -1.0
    for share in shares:
        slowed = command[0] * share
        target = (slowed, command[1], slowed)
        if predict_primitive(pose, target, limits, tracked, statics, floor)[0] == np.inf:
            return share
    return -1.0
