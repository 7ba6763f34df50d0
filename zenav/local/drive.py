"""The control mode: the differential-drive command that follows the field's direction.

``omega = k_heading * err`` and ``v = max_speed * max(0, cos err)``, ``err`` the heading error,
scaled by ``rho_g / slowdown_radius`` near the final goal, capped at ``sqrt(corner_speed^2 + 2
max_accel rho_g)`` toward a sub-goal (a key node is a turn) and at ``sqrt(2 max_accel d)``, where
``d`` is how far the robot disc (radius plus ``safety_margin``) can drive straight ahead before it
touches a scan point or a tracked obstacle (Fox et al.'s admissible velocity: it can always stop
in time). When tracked obstacles out-push the attraction and the force points behind the robot,
it backs off at up to ``reverse_speed`` instead of turning around (too slow to clear a moving
obstacle's way). Every command is clamped to the speed limits and to the acceleration limits over
one ``control_period``.
"""

from __future__ import annotations

import math

from zenav.geometry import wrap_angle
from zenav.local.apf_params import DriveParams
from zenav.local.limits import RobotLimits, velocity_window
from zenav.local.obstacle_model import Scene
from zenav.local.sweep import ARC_STEP, free_distance_ahead
from zenav.local.types import Observation, Twist2D


class Drive:
    """Turns a direction into a cmd_vel; its one state is whether the start alignment is done."""

    def __init__(self, params: DriveParams, robot: RobotLimits, body_radius: float) -> None:
        self.params = params
        self.robot = robot
        self.body_radius = body_radius
        self._aligning = True

    def reset(self) -> None:
        """A new run: align with the field before driving."""
        self._aligning = True

    def follow(
        self,
        direction: tuple[float, float],
        rho_g: float,
        scene: Scene,
        obs: Observation,
        evading: bool = False,
    ) -> Twist2D:
        """Turn toward ``direction``; drive forward as far as aligned and as the way ahead is free.

        When tracked obstacles out-push the attraction (``evading``) and the force points behind
        the robot, back off instead (at most ``reverse_speed``), steering the rear toward
        ``direction``: turning around first is too slow to get out of a moving obstacle's way.
        At the start of a run it turns on the spot until within ``start_alignment`` of
        ``direction`` (as Nav2's rotation shim does): driving off while turning sweeps an arc.
        """
        prm, robot = self.params, self.robot
        err = wrap_angle(math.atan2(direction[1], direction[0]) - obs.pose.yaw)
        backward = evading and prm.reverse_speed > 0.0 and math.cos(err) < 0.0
        if backward:
            err = wrap_angle(err - math.pi)
        self._aligning = self._aligning and not evading and abs(err) > prm.start_alignment
        speed = 0.0 if self._aligning else max(0.0, math.cos(err))
        speed *= prm.reverse_speed if backward else robot.max_speed
        if obs.final_goal:
            speed *= min(1.0, rho_g / prm.slowdown_radius)
        else:  # a sub-goal is a turning point: arrive slowly enough to turn there
            speed = min(speed, math.sqrt(prm.corner_speed**2 + 2.0 * robot.max_accel * rho_g))
        heading = obs.pose.yaw + (math.pi if backward else 0.0)
        x, y = obs.pose.x, obs.pose.y
        body, centres, radii = self.body_radius, scene.centres, scene.radii
        free = free_distance_ahead(scene.points, x, y, heading, body, centres, radii, 0.0, math.inf)
        omega = min(max(prm.k_heading * err, -robot.max_yaw_rate), robot.max_yaw_rate)
        stopping = obs.twist.v**2 / (2.0 * robot.max_accel) + ARC_STEP
        if omega != 0.0 and obs.twist.v != 0.0 and free >= stopping:  # does its braking arc hit?
            curvature = omega / max(abs(obs.twist.v), ARC_STEP)  # either way round
            swept = free_distance_ahead(
                scene.points, x, y, heading, body, centres, radii, curvature, stopping
            )
            if swept < stopping:
                omega = 0.0  # brake straight, where it can stop in time
        speed = min(speed, math.sqrt(2.0 * robot.max_accel * free))
        return self.limit(-speed if backward else speed, omega, obs.twist)

    def limit(self, v: float, omega: float, twist: Twist2D) -> Twist2D:
        """``(v, omega)`` clamped to the speed limits and to what one control period's
        acceleration reaches from ``twist``."""
        robot, dt, reverse = self.robot, self.params.control_period, self.params.reverse_speed
        v_lo, v_hi = velocity_window(twist.v, -reverse, robot.max_speed, robot.max_accel, dt)
        w_lo, w_hi = velocity_window(
            twist.omega, -robot.max_yaw_rate, robot.max_yaw_rate, robot.max_yaw_accel, dt
        )
        return Twist2D(v=min(max(v, v_lo), v_hi), omega=min(max(omega, w_lo), w_hi))


def steering_direction(
    field: tuple[float, float], velocity_term: tuple[float, float]
) -> tuple[float, float]:
    """The unit heading the drive steers to: the bisector of the field less Eq. 17's velocity term
    ``k_v (v_goal - v)`` and that term's direction; ``field`` (not zero) includes the term.

    Summed as in Eq. 17, the velocity term (a few units) vanishes beside the repulsion near a wall
    (growing as 1/rho^2), so the damping it brings is lost where it is needed: in a passage
    between two safety bands the robot bounces from one to the other. Taking its direction with
    the field's weight keeps that damping at any field strength. The bisector stays within 90
    degrees of the field less the term (the potential's negative gradient), so the robot still
    descends the potential; exactly against it, the field's direction is kept. Not used while an
    obstacle is tracked: yielding leaves the course on purpose, and the term would pull the robot
    back into the obstacle's way.
    """
    total = math.hypot(*field)
    own = (field[0] / total, field[1] / total)
    bx, by = velocity_term
    fx, fy = field[0] - bx, field[1] - by
    f, b = math.hypot(fx, fy), math.hypot(bx, by)
    if f == 0.0 or b == 0.0:  # the field is the velocity term alone, or has none
        return own
    hx, hy = fx / f + bx / b, fy / f + by / b
    h = math.hypot(hx, hy)
    return (hx / h, hy / h) if h > 0.0 else own
