"""Simulated robot motion: a differential-drive (unicycle) disc, the paper's fixed-step point robot,
and wheel odometry with noise and drift. Pure functions of the previous state and simulated dt."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from zenav.geometry import wrap_angle
from zenav.local.limits import RobotLimits
from zenav.local.types import Pose2D, Twist2D

STRAIGHT_EPS = 1e-9
"""Below this turn per step (rad) the arc is integrated as a straight chord (no v/omega blow-up)."""


def check_param(ok: bool, name: str, requirement: str, value: object) -> None:
    """Raise ``ValueError("name: requirement, got value")`` unless ``ok``; shared by zenav.sim."""
    if not ok:
        raise ValueError(f"{name}: {requirement}, got {value!r}")


SIMULATED_ROBOT = RobotLimits(max_speed=0.8, max_yaw_rate=2.0)
"""The robot of a scenario whose ``robot:`` leaves a limit out: faster than
:class:`RobotLimits`' defaults. Speeds are symmetric in the simulator: ``|v| <= max_speed``
(reverse allowed), ``|omega| <= max_yaw_rate``."""


@dataclass(frozen=True)
class RobotState:
    """The true robot state: map-frame pose and the velocity applied during the last step."""

    pose: Pose2D
    twist: Twist2D = field(default_factory=Twist2D)


def limit_command(command: Twist2D, current: Twist2D, params: RobotLimits, dt: float) -> Twist2D:
    """``command`` clamped to the speed limits, then to the change the accelerations allow in dt."""
    v = min(max(command.v, -params.max_speed), params.max_speed)
    w = min(max(command.omega, -params.max_yaw_rate), params.max_yaw_rate)
    dv, dw = params.max_accel * dt, params.max_yaw_accel * dt
    v = min(max(v, current.v - dv), current.v + dv)
    w = min(max(w, current.omega - dw), current.omega + dw)
    return Twist2D(v, w)


def integrate_unicycle(pose: Pose2D, twist: Twist2D, dt: float) -> Pose2D:
    """Exact unicycle motion for constant ``(v, omega)`` over ``dt``: a circular arc, or a line."""
    v, w = twist.v, twist.omega
    yaw1 = pose.yaw + w * dt
    if abs(w * dt) < STRAIGHT_EPS:
        mid = pose.yaw + 0.5 * w * dt
        x = pose.x + v * dt * math.cos(mid)
        y = pose.y + v * dt * math.sin(mid)
    else:
        r = v / w
        x = pose.x + r * (math.sin(yaw1) - math.sin(pose.yaw))
        y = pose.y - r * (math.cos(yaw1) - math.cos(pose.yaw))
    return Pose2D(x, y, wrap_angle(yaw1))


def step_kinematic(
    state: RobotState, command: Twist2D, params: RobotLimits, dt: float
) -> RobotState:
    """One control period: the limited command is held constant (zero-order hold) for ``dt``."""
    twist = limit_command(command, state.twist, params, dt)
    return RobotState(integrate_unicycle(state.pose, twist, dt), twist)


def step_geometric(
    state: RobotState, direction: tuple[float, float], step: float, dt: float
) -> RobotState:
    """The paper's point robot (Table II "cycles"): move exactly ``step`` m along ``direction``.

    ``direction`` is normalised; a zero direction leaves the robot in place. The heading is set to
    the direction of motion and the twist reports the equivalent ``step / dt`` speed.
    """
    dx, dy = float(direction[0]), float(direction[1])
    norm = math.hypot(dx, dy)
    if norm == 0.0 or not math.isfinite(norm):
        return RobotState(state.pose, Twist2D())
    yaw = math.atan2(dy, dx)
    pose = Pose2D(state.pose.x + step * dx / norm, state.pose.y + step * dy / norm, yaw)
    omega = wrap_angle(yaw - state.pose.yaw) / dt
    return RobotState(pose, Twist2D(step / dt, omega))


@dataclass(frozen=True)
class OdometryParams:
    """Wheel-odometry error model, as random walks in distance travelled so dt does not matter.

    Per step with body-frame displacement ``d`` (m) and turn ``dyaw`` (rad): each body-frame
    translation component gets noise of std ``noise_std_xy * sqrt(d)``, the yaw increment gets
    noise of std ``noise_std_yaw * sqrt(d + |dyaw|)`` plus a systematic heading drift
    ``drift_per_m * d`` (rad per metre, as from a wheel-base calibration error).
    """

    noise_std_xy: float = 0.0
    noise_std_yaw: float = 0.0
    drift_per_m: float = 0.0

    def __post_init__(self) -> None:
        check_param(self.noise_std_xy >= 0.0, "noise_std_xy", "must be >= 0", self.noise_std_xy)
        check_param(self.noise_std_yaw >= 0.0, "noise_std_yaw", "must be >= 0", self.noise_std_yaw)
        check_param(
            math.isfinite(self.drift_per_m), "drift_per_m", "must be finite", self.drift_per_m
        )


def odometry_update(
    odom: Pose2D, before: Pose2D, after: Pose2D, params: OdometryParams, rng: np.random.Generator
) -> Pose2D:
    """The odometry pose after the true motion ``before -> after``, with the modelled errors.

    The true increment is expressed in the robot frame at ``before``, corrupted, and composed onto
    ``odom``. Three normals are drawn every call, so the random stream never depends on motion.
    """
    c, s = math.cos(before.yaw), math.sin(before.yaw)
    gx, gy = after.x - before.x, after.y - before.y
    fx, fy = c * gx + s * gy, -s * gx + c * gy
    dyaw = wrap_angle(after.yaw - before.yaw)
    dist = math.hypot(fx, fy)
    nx, ny, nyaw = rng.standard_normal(3)
    fx += params.noise_std_xy * math.sqrt(dist) * float(nx)
    fy += params.noise_std_xy * math.sqrt(dist) * float(ny)
    dyaw += params.noise_std_yaw * math.sqrt(dist + abs(dyaw)) * float(nyaw)
    dyaw += params.drift_per_m * dist
    co, so = math.cos(odom.yaw), math.sin(odom.yaw)
    return Pose2D(
        odom.x + co * fx - so * fy, odom.y + so * fx + co * fy, wrap_angle(odom.yaw + dyaw)
    )
