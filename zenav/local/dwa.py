"""The Dynamic Window Approach (Fox, Burgard & Thrun, 1997) for a differential-drive robot.

Each control cycle samples a grid of ``(v, omega)`` inside the dynamic window (the velocities
reachable from the current twist within one control period ``dt``), predicts each as a constant
command over ``sim_time`` with the unicycle model, rejects those whose predicted path comes closer
than ``robot_radius`` to an obstacle, and picks the best of
``alpha * heading + beta * clearance + gamma * velocity``. Each term is normalised to [0, 1] by its
fixed range: heading ``1 - |err| / pi`` (err = bearing of the goal from the trajectory end minus
the end heading), clearance ``min(gap, clearance_cap) / clearance_cap`` (gap = closest approach
minus robot radius), velocity ``(v - min_speed) / (max_speed - min_speed)``.

Obstacles: the scan points not covered by a tracked obstacle (see
:func:`zenav.local.apf.untracked_points`), thinned to one per ``point_resolution`` cell (the
nearest to the robot, as a 0.05 m costmap would hold them), and the tracked obstacles at their
predicted positions (constant velocity). A constant command traces a circular arc, so the
distance from every scan point to every arc is computed in closed form, all samples at once;
tracked obstacles are checked at ``sim_step`` intervals. Toward the final goal the speed is
capped at ``sqrt(2 max_accel d)`` (Fox et al.'s admissible velocity, applied to the goal distance
d) so the robot can stop there.
When no sample is collision-free the command brakes as hard as the window allows, turning toward
the most clearance, and ``direction`` is zero. The planner is stateless and deterministic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from zenav.local.apf import untracked_points, velocity_window
from zenav.local.fields import FloatArray
from zenav.local.types import LocalCommand, Observation, TrackedObstacle, Twist2D

_MIN_YAW_RATE = 1e-6
"""Yaw rates below this (rad/s) are predicted as this one: a huge-radius arc, i.e. a line."""


@dataclass(frozen=True)
class DwaParams:
    """DWA parameters; the weights are Fox et al.'s (alpha 2, beta 0.2, gamma 0.2)."""

    max_speed: float = 0.5  # m/s
    min_speed: float = 0.0  # m/s; negative allows reversing
    max_yaw_rate: float = 1.5  # rad/s
    max_accel: float = 1.0  # m/s^2
    max_yaw_accel: float = 3.0  # rad/s^2
    dt: float = 0.1  # control period: the window is what is reachable within it, s
    sim_time: float = 1.5  # prediction horizon, s
    sim_step: float = 0.1  # time step of the tracked-obstacle check, s
    v_samples: int = 11  # samples across the window's speed range
    omega_samples: int = 21  # samples across the window's yaw-rate range
    alpha: float = 2.0  # heading weight
    beta: float = 0.2  # clearance weight
    gamma: float = 0.2  # velocity weight
    clearance_cap: float = 1.0  # clearance beyond this scores the same, m
    point_resolution: float = 0.05  # scan thinned to one point per cell this size (costmap-like), m
    robot_radius: float = 0.22  # m
    obstacle_margin: float = 0.1  # scan points this close to a tracked obstacle belong to it, m
    goal_tolerance: float = 0.1  # zero command within this distance of the goal, m

    def __post_init__(self) -> None:
        positive = (
            "max_speed", "max_yaw_rate", "max_accel", "max_yaw_accel", "dt", "sim_time",
            "sim_step", "clearance_cap", "point_resolution",
        )  # fmt: skip
        for name in positive:
            if not getattr(self, name) > 0.0:
                raise ValueError(f"DwaParams.{name} must be > 0, got {getattr(self, name)}")
        for name in ("alpha", "beta", "gamma", "robot_radius", "obstacle_margin", "goal_tolerance"):
            if getattr(self, name) < 0.0:
                raise ValueError(f"DwaParams.{name} must be >= 0, got {getattr(self, name)}")
        if self.min_speed >= self.max_speed:
            raise ValueError(f"DwaParams.min_speed must be < max_speed, got {self.min_speed}")
        if self.v_samples < 1 or self.omega_samples < 1:
            raise ValueError("DwaParams.v_samples and omega_samples must be >= 1")


def arc_clearance(
    v: FloatArray, omega: FloatArray, duration: float, points: FloatArray
) -> FloatArray:
    """Distance (S,) from the path of each constant ``(v, omega)`` to the nearest robot-frame point.

    The robot starts at the origin heading +x; the path is the arc about ``(0, v / omega)`` swept
    through ``omega * duration`` (a line in the limit, a point when v = 0). A point whose angle
    about the centre lies in the swept sector is ``| |q - c| - |R| |`` from the arc; any other
    point is nearest to an end of the arc, and no end is nearer to a point than its arc is.
    """
    w = np.where(np.abs(omega) < _MIN_YAW_RATE, _MIN_YAW_RATE, omega)
    radius = (v / w)[:, None]
    sweep = (w * duration)[:, None]
    qx, qy = points[None, :, 0], points[None, :, 1]
    dy = qy - radius
    to_arc = np.abs(np.sqrt(qx * qx + dy * dy) - np.abs(radius))
    # In the sector iff on the turning side of the start radius (c1) and of the end radius (c2).
    side = np.sign(w[:, None] * radius)
    c1 = side * qx >= 0.0
    c2 = side * (qx * np.cos(sweep) + dy * np.sin(sweep)) <= 0.0
    sector = np.where(np.abs(sweep) <= np.pi, c1 & c2, c1 | c2) | (np.abs(sweep) >= 2.0 * np.pi)
    on_arc = np.min(np.where(sector, to_arc, np.inf), axis=1)
    end_x, end_y = radius * np.sin(sweep), radius * (1.0 - np.cos(sweep))
    to_end = np.sqrt(np.min((qx - end_x) ** 2 + (qy - end_y) ** 2, axis=1))
    to_start = float(np.sqrt(np.min(qx * qx + qy * qy)))
    return np.minimum(np.minimum(on_arc, to_end), to_start)


def thin_points(points: FloatArray, centre: FloatArray, resolution: float) -> FloatArray:
    """Keep the point nearest to ``centre`` in each ``resolution`` square cell around it."""
    if points.shape[0] == 0:
        return points
    offset = points - centre
    cells = np.floor(offset / resolution).astype(np.int64)
    cells -= cells.min(axis=0)
    key = cells[:, 0] * (int(cells[:, 1].max()) + 1) + cells[:, 1]
    order = np.lexsort((np.einsum("ij,ij->i", offset, offset), key))
    first = np.ones(order.size, dtype=bool)
    first[1:] = key[order[1:]] != key[order[:-1]]
    return points[order[first]]


def unicycle_states(
    pose: tuple[float, float, float], v: FloatArray, omega: FloatArray, times: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Map-frame ``x, y, yaw`` (S, K) of each constant command at ``times`` (closed form)."""
    x0, y0, yaw0 = pose
    w = np.where(np.abs(omega) < _MIN_YAW_RATE, _MIN_YAW_RATE, omega)[:, None]
    yaw = yaw0 + w * times[None, :]
    radius = v[:, None] / w
    x = x0 + radius * (np.sin(yaw) - math.sin(yaw0))
    y = y0 - radius * (np.cos(yaw) - math.cos(yaw0))
    return x, y, yaw


class DwaPlanner:
    """Fox et al.'s DWA as a :class:`~zenav.local.types.LocalPlanner`."""

    def __init__(self, params: DwaParams | None = None) -> None:
        self.params = params or DwaParams()

    def reset(self) -> None:
        """Nothing to forget: the planner is stateless."""

    def samples(self, obs: Observation) -> tuple[FloatArray, FloatArray]:
        """The ``(v, omega)`` grid (S,) over the dynamic window, goal-speed cap applied."""
        prm = self.params
        top = prm.max_speed
        if obs.final_goal:  # slow enough to stop at the goal
            distance = math.hypot(obs.goal[0] - obs.pose.x, obs.goal[1] - obs.pose.y)
            top = max(min(top, math.sqrt(2.0 * prm.max_accel * distance)), prm.min_speed)
        v_lo, v_hi = velocity_window(obs.twist.v, prm.min_speed, top, prm.max_accel, prm.dt)
        w_lo, w_hi = velocity_window(
            obs.twist.omega, -prm.max_yaw_rate, prm.max_yaw_rate, prm.max_yaw_accel, prm.dt
        )
        v, w = np.meshgrid(
            np.linspace(v_lo, v_hi, prm.v_samples), np.linspace(w_lo, w_hi, prm.omega_samples)
        )
        return v.ravel(), w.ravel()

    def clearances(self, obs: Observation, v: FloatArray, omega: FloatArray) -> FloatArray:
        """Closest approach (S,) of each predicted path to an obstacle surface, m (inf if none)."""
        prm = self.params
        nearest = np.full(v.shape, np.inf)
        position = np.array([obs.pose.x, obs.pose.y])
        points = untracked_points(obs.scan_points, obs.obstacles, prm.obstacle_margin)
        reach = float(np.max(np.abs(v))) * prm.sim_time + prm.robot_radius + prm.clearance_cap
        points = points[np.linalg.norm(points - position, axis=1) <= reach]
        points = thin_points(points, position, prm.point_resolution)
        if points.shape[0]:
            c, s = math.cos(obs.pose.yaw), math.sin(obs.pose.yaw)
            offset = points - position
            local = offset @ np.array([[c, -s], [s, c]])  # rotate into the robot frame
            nearest = arc_clearance(v, omega, prm.sim_time, local)
        if obs.obstacles:
            nearest = np.minimum(nearest, self._tracked_clearance(obs, v, omega))
        return nearest

    def _tracked_clearance(self, obs: Observation, v: FloatArray, omega: FloatArray) -> FloatArray:
        prm = self.params
        steps = max(1, math.ceil(prm.sim_time / prm.sim_step))
        times = np.linspace(0.0, prm.sim_time, steps + 1)
        x, y, _ = unicycle_states((obs.pose.x, obs.pose.y, obs.pose.yaw), v, omega, times)
        centres, velocities, radii = _tracked_arrays(obs.obstacles)
        ox = centres[None, None, :, 0] + velocities[None, None, :, 0] * times[None, :, None]
        oy = centres[None, None, :, 1] + velocities[None, None, :, 1] * times[None, :, None]
        gap = np.hypot(x[:, :, None] - ox, y[:, :, None] - oy) - radii[None, None, :]
        return np.asarray(np.min(gap, axis=(1, 2)))

    def scores(
        self, obs: Observation, v: FloatArray, omega: FloatArray, clearance: FloatArray
    ) -> FloatArray:
        """``alpha * heading + beta * clearance + gamma * velocity`` (S,), -inf when colliding."""
        prm = self.params
        pose = (obs.pose.x, obs.pose.y, obs.pose.yaw)
        x, y, yaw = unicycle_states(pose, v, omega, np.array([prm.sim_time]))
        bearing = np.arctan2(obs.goal[1] - y[:, 0], obs.goal[0] - x[:, 0])
        err = np.abs((bearing - yaw[:, 0] + np.pi) % (2.0 * np.pi) - np.pi)
        gap = clearance - prm.robot_radius
        score = (
            prm.alpha * (1.0 - err / np.pi)
            + prm.beta * np.minimum(gap, prm.clearance_cap) / prm.clearance_cap
            + prm.gamma * (v - prm.min_speed) / (prm.max_speed - prm.min_speed)
        )
        return np.where(gap >= 0.0, score, -np.inf)

    def compute(self, obs: Observation) -> LocalCommand:
        """The best admissible ``(v, omega)`` and the heading at the end of its trajectory."""
        prm = self.params
        if math.hypot(obs.goal[0] - obs.pose.x, obs.goal[1] - obs.pose.y) <= prm.goal_tolerance:
            return LocalCommand(cmd_vel=Twist2D(0.0, 0.0), direction=(0.0, 0.0))
        v, omega = self.samples(obs)
        clearance = self.clearances(obs, v, omega)
        score = self.scores(obs, v, omega, clearance)
        if np.isfinite(score).any():
            best = int(np.argmax(score))
            end_yaw = obs.pose.yaw + float(omega[best]) * prm.sim_time
            direction = (math.cos(end_yaw), math.sin(end_yaw))
        else:  # no admissible sample: brake, turning toward the most clearance
            slowest = np.flatnonzero(v == v.min())
            best = int(slowest[np.argmax(clearance[slowest])])
            direction = (0.0, 0.0)
        command = Twist2D(float(v[best]), float(omega[best]))
        return LocalCommand(cmd_vel=command, direction=direction)


def _tracked_arrays(
    obstacles: tuple[TrackedObstacle, ...],
) -> tuple[FloatArray, FloatArray, npt.NDArray[np.float64]]:
    centres = np.array([o.position for o in obstacles], dtype=np.float64).reshape(-1, 2)
    velocities = np.array([o.velocity for o in obstacles], dtype=np.float64).reshape(-1, 2)
    radii = np.array([o.radius for o in obstacles], dtype=np.float64)
    return centres, velocities, radii
