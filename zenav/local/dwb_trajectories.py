"""DWB's StandardTrajectoryGenerator for a differential-drive robot: the twists it samples and
the trajectory it simulates for each.

Twists: ``vx_samples`` forward speeds and ``vtheta_samples`` yaw rates, each evenly spread over
what is reachable from the current velocity within ``sim_time`` under the acceleration limits
(DWB's XYThetaIterator; over 1.7 s that is the whole range for most robots), a zero yaw rate
added where the range crosses it, and the standstill twist left out. They are ordered speed
first, then yaw rate, as DWB iterates them, so that ties go the way DWB's do.

Trajectory: from the current pose and velocity, the velocity moves toward the sampled twist at
the acceleration limits and the pose follows it (forward Euler), over ``sim_time`` split into
steps no longer than ``linear_granularity`` of travel or ``angular_granularity`` of turn. The
pose after ``k`` steps is at time ``k * step_time``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
import numpy.typing as npt

from zenav.local.fields import FloatArray
from zenav.local.limits import RobotLimits
from zenav.params import ParamError, require_non_negative, require_positive

_EPSILON = 1e-5  # DWB's OneDVelocityIterator tolerance
NAV2_SIM_TIME = 1.7
"""Nav2's DWB horizon (s), for its reference robot's top speed :data:`NAV2_MAX_VEL_X`."""
NAV2_MAX_VEL_X = 0.26
"""The top speed (m/s) of Nav2's reference robot (TurtleBot 3), in its DWB configuration."""
BRAKING_MARGIN = 1.25
"""The shortest horizon, in times the robot's stopping time from top speed."""


@dataclass(frozen=True)
class TrajectoryParams:
    """DWB's trajectory generation (Nav2's DWB configuration; lengths in m, times in s).

    - ``sim_time``: the horizon each twist is simulated over; None: scaled to the robot
      (:meth:`horizon`).
    - ``vx_samples``, ``vtheta_samples``: samples of forward speed and of yaw rate.
    - ``min_vel_x``: the slowest forward speed sampled (0: DWB never reverses; the recovery's
      back-up does).
    - ``linear_granularity``, ``angular_granularity``: the longest step of travel (m) and of
      turn (rad) between two simulated poses.
    """

    sim_time: float | None = None
    vx_samples: int = 20
    vtheta_samples: int = 20
    min_vel_x: float = 0.0
    linear_granularity: float = 0.05
    angular_granularity: float = 0.025

    def __post_init__(self) -> None:
        require_positive(self, "linear_granularity", "angular_granularity")
        if self.sim_time is not None:
            require_positive(self, "sim_time")
        require_non_negative(self, "min_vel_x")
        for name in ("vx_samples", "vtheta_samples"):
            value = getattr(self, name)
            if value < 1:
                raise ParamError(type(self).__name__, name, f"must be >= 1, got {value}")

    def horizon(self, robot: RobotLimits) -> float:
        """``sim_time``, or scaled to ``robot``: Nav2's 1.7 s is for its reference robot at
        0.26 m/s (TurtleBot 3), whose fastest trajectory is then 0.44 m long; a faster robot
        keeps that reach, but never a horizon shorter than 1.25 times the time it needs to stop
        from top speed, so that a legal trajectory still leaves it room to brake. For zenav's
        simulated robot (0.8 m/s, 1 m/s^2) that is 1.0 s: at 1.7 s its trajectories would be
        1.36 m long, longer than the spacing of clutter, and hardly any stays legal there."""
        if self.sim_time is not None:
            return self.sim_time
        reach = NAV2_SIM_TIME * NAV2_MAX_VEL_X / robot.max_speed
        return max(min(reach, NAV2_SIM_TIME), BRAKING_MARGIN * robot.max_speed / robot.max_accel)


@numba.njit(cache=True)
def project_velocity(v0: float, accel: float, dt: float, target: float) -> float:
    """``v0`` moved toward ``target`` by at most ``accel * dt`` (DWB's projectVelocity)."""
    return min(target, v0 + accel * dt) if v0 < target else max(target, v0 - accel * dt)


def velocity_samples(
    current: float, low: float, high: float, accel: float, horizon: float, count: int
) -> list[float]:
    """``count`` values evenly over what ``current`` reaches within ``horizon`` in ``[low, high]``,
    and 0 where they step over it (DWB's OneDVelocityIterator)."""
    current = min(max(current, low), high)
    top = project_velocity(current, accel, horizon, high)
    bottom = project_velocity(current, accel, horizon, low)
    if abs(top - bottom) < _EPSILON:
        return [bottom]
    step = (top - bottom) / (max(2, count) - 1)
    values = [bottom + i * step for i in range(max(2, count))]
    values = [v for v in values if v <= top + _EPSILON]
    crossing = [i for i in range(len(values) - 1) if values[i] < 0.0 < values[i + 1]]
    for i in reversed(crossing):
        values.insert(i + 1, 0.0)
    return values


def twist_samples(
    v: float, omega: float, robot: RobotLimits, params: TrajectoryParams
) -> tuple[FloatArray, FloatArray]:
    """The sampled twists ``(vx, vtheta)`` (S,) from the current ``(v, omega)``, standstill left
    out, speed-major."""
    horizon = params.horizon(robot)
    speeds = velocity_samples(
        v, params.min_vel_x, robot.max_speed, robot.max_accel, horizon, params.vx_samples
    )
    rates = velocity_samples(
        omega,
        -robot.max_yaw_rate,
        robot.max_yaw_rate,
        robot.max_yaw_accel,
        horizon,
        params.vtheta_samples,
    )
    vx = np.repeat(np.array(speeds), len(rates))
    vtheta = np.tile(np.array(rates), len(speeds))
    moving = (vx != 0.0) | (vtheta != 0.0)
    return vx[moving], vtheta[moving]


@dataclass(frozen=True, eq=False)
class Trajectories:
    """Simulated trajectories: ``poses`` (S, K, 3) map-frame ``x, y, yaw``, of which the first
    ``counts[s]`` are trajectory ``s``'s (the start pose first), ``step_time`` (S,) the time
    between two of its poses, and the twist ``vx, vtheta`` (S,) each one samples."""

    poses: FloatArray
    counts: npt.NDArray[np.int64]
    step_time: FloatArray
    vx: FloatArray
    vtheta: FloatArray


def simulate(
    pose: tuple[float, float, float],
    velocity: tuple[float, float],
    vx: FloatArray,
    vtheta: FloatArray,
    robot: RobotLimits,
    params: TrajectoryParams,
) -> Trajectories:
    """The trajectory of every sampled twist from ``pose`` moving at ``velocity``."""
    horizon = params.horizon(robot)
    steps = np.maximum(
        np.ceil(
            np.maximum(
                np.abs(vx) * horizon / params.linear_granularity,
                np.abs(vtheta) * horizon / params.angular_granularity,
            )
        ),
        1,
    ).astype(np.int64)
    poses = np.empty((vx.size, int(steps.max(initial=1)) + 1, 3))
    step_time = horizon / steps
    _simulate(
        pose[0], pose[1], pose[2], velocity[0], velocity[1], vx, vtheta, steps, step_time,
        robot.max_accel, robot.max_yaw_accel, poses,
    )  # fmt: skip
    return Trajectories(poses, steps + 1, step_time, vx, vtheta)


@numba.njit(cache=True)
def _simulate(
    x0: float,
    y0: float,
    yaw0: float,
    v0: float,
    w0: float,
    vx: FloatArray,
    vtheta: FloatArray,
    steps: npt.NDArray[np.int64],
    step_time: FloatArray,
    accel: float,
    yaw_accel: float,
    poses: FloatArray,
) -> None:
    """Fill ``poses`` with each twist's trajectory (see :func:`simulate`)."""
    for s in range(vx.size):
        x, y, yaw, v, w, dt = x0, y0, yaw0, v0, w0, step_time[s]
        poses[s, 0, 0], poses[s, 0, 1], poses[s, 0, 2] = x, y, yaw
        for k in range(1, steps[s] + 1):
            v = project_velocity(v, accel, dt, vx[s])
            w = project_velocity(w, yaw_accel, dt, vtheta[s])
            x += v * math.cos(yaw) * dt
            y += v * math.sin(yaw) * dt
            yaw += w * dt
            poses[s, k, 0], poses[s, k, 1], poses[s, k, 2] = x, y, yaw
