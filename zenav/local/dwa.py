"""The Dynamic Window Approach (Fox, Burgard & Thrun, 1997) for a differential-drive robot.

Each control cycle samples a grid of ``(v, omega)`` inside the dynamic window (the velocities
reachable from the current twist within one control period ``dt``) and predicts each as a
constant command over ``sim_time`` with the unicycle model. ``dist`` is Fox et al.'s distance to
the nearest obstacle on the curvature: the arc length the robot disc can travel along it before it
touches one (inf when none within ``max_speed * sim_time``). A command is admissible when the
robot disc padded by ``contact_margin`` (against range noise) can still brake to rest within its
``dist`` (``v^2 / (2 max_accel) <= dist``, Fox
et al.'s admissible velocities) and keeps clear of every tracked obstacle over the horizon. The
best admissible command maximises ``alpha * heading + beta * clearance + gamma * velocity``, each
term normalised to [0, 1] by its fixed range: heading ``1 - |err| / pi`` (err = bearing of the
goal from the trajectory end minus the end heading), clearance ``min(dist, clearance_cap) /
clearance_cap`` with ``dist`` of the disc padded by ``safety_margin``, velocity ``(v - min_speed)
/ (max_speed - min_speed)``.

Deviations from Fox et al.: the clearance is scored with a ``safety_margin`` around the robot (a
soft band, as Nav2's inflation: admissibility keeps a thinner ``contact_margin``), ``dist`` is
measured along the curvature whatever the speed, and an obstacle the disc already overlaps but
moves away from does not count.

Obstacles: the scan points that belong to no tracked obstacle (the scan frame decides which,
:mod:`zenav.perception.scan_frame`), thinned to one per ``point_resolution``
cell (the nearest to the robot, as a 0.05 m costmap would hold them), and the tracked obstacles
at their predicted positions (constant velocity). A constant command traces a circular arc, so
the contact distance to every scan point is computed in closed form
(:func:`zenav.local.sweep.contact_distance`); tracked obstacles are checked at ``sim_step``
intervals. Toward the final goal the speed is capped at ``sqrt(2 max_accel d)`` (Fox et al.'s
admissible velocity, applied to the goal distance d) so the robot can stop there. When no sample
is admissible the command brakes as hard as the window allows, turning toward the most
clearance, and ``direction`` is zero. The planner is stateless and deterministic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from zenav.geometry import wrap_angle
from zenav.local.fields import FloatArray
from zenav.local.limits import RobotLimits, velocity_window
from zenav.local.obstacle_model import points_within, tracked_arrays
from zenav.local.sweep import MIN_YAW_RATE, contact_distance
from zenav.local.types import LocalCommand, Observation, Twist2D
from zenav.params import ParamError, require_non_negative, require_positive


@dataclass(frozen=True)
class DwaParams:
    """DWA parameters (lengths in m, times in s); the weights are Fox et al.'s (alpha 2, beta 0.2,
    gamma 0.2).

    - ``robot``: the robot's radius and limits.
    - ``min_speed``: the slowest speed sampled (m/s); negative allows reversing.
    - ``dt``: the control period: the window is what is reachable within it.
    - ``sim_time``: the prediction horizon.
    - ``sim_step``: the time step of the tracked-obstacle check.
    - ``v_samples``: samples across the window's speed range.
    - ``omega_samples``: samples across the window's yaw-rate range.
    - ``alpha``: heading weight.
    - ``beta``: clearance weight.
    - ``gamma``: velocity weight.
    - ``delta``: goal-distance weight (Nav2 DWB's GoalDist; not in Fox et al.).
    - ``clearance_cap``: clearance beyond this scores the same.
    - ``point_resolution``: the scan is thinned to one point per cell this size (costmap-like).
    - ``safety_margin``: the band around the robot disc the clearance term scores (soft).
    - ``contact_margin``: the padding of the disc admissibility keeps off obstacles (hard).
    - ``goal_tolerance``: the command is zero within this distance of the goal.
    """

    robot: RobotLimits = field(default_factory=RobotLimits)
    min_speed: float = 0.0
    dt: float = 0.1
    sim_time: float = 1.0
    sim_step: float = 0.1
    v_samples: int = 11
    omega_samples: int = 21
    alpha: float = 2.0
    beta: float = 0.2
    gamma: float = 0.2
    delta: float = 1.0
    clearance_cap: float = 1.0
    point_resolution: float = 0.05
    safety_margin: float = 0.1
    contact_margin: float = 0.03
    goal_tolerance: float = 0.1

    def __post_init__(self) -> None:
        require_positive(self, "dt", "sim_time", "sim_step", "clearance_cap", "point_resolution")
        require_non_negative(
            self,
            "alpha",
            "beta",
            "gamma",
            "delta",
            "safety_margin",
            "contact_margin",
            "goal_tolerance",
        )
        if self.min_speed >= self.robot.max_speed:
            raise ParamError(
                type(self).__name__,
                "min_speed",
                f"must be < max_speed ({self.robot.max_speed}), got {self.min_speed}",
            )
        if self.v_samples < 1 or self.omega_samples < 1:
            name = "v_samples" if self.v_samples < 1 else "omega_samples"
            raise ParamError(type(self).__name__, name, f"must be >= 1, got {getattr(self, name)}")

    @property
    def body_radius(self) -> float:
        """The radius collision checks use: robot radius plus safety margin."""
        return self.robot.radius + self.safety_margin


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
    w = np.where(np.abs(omega) < MIN_YAW_RATE, MIN_YAW_RATE, omega)[:, None]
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
        top = prm.robot.max_speed
        if obs.final_goal:  # slow enough to stop at the goal
            distance = math.hypot(obs.goal[0] - obs.pose.x, obs.goal[1] - obs.pose.y)
            top = max(min(top, math.sqrt(2.0 * prm.robot.max_accel * distance)), prm.min_speed)
        v_lo, v_hi = velocity_window(obs.twist.v, prm.min_speed, top, prm.robot.max_accel, prm.dt)
        robot = prm.robot
        w_lo, w_hi = velocity_window(
            obs.twist.omega, -robot.max_yaw_rate, robot.max_yaw_rate, robot.max_yaw_accel, prm.dt
        )
        v, w = np.meshgrid(
            np.linspace(v_lo, v_hi, prm.v_samples), np.linspace(w_lo, w_hi, prm.omega_samples)
        )
        return v.ravel(), w.ravel()

    def clearances(
        self, obs: Observation, v: FloatArray, omega: FloatArray
    ) -> tuple[FloatArray, FloatArray]:
        """Fox et al.'s ``dist`` (S,) twice: along each curvature, until the disc padded by
        ``safety_margin``, and by ``contact_margin``, touches a scan point (inf if none within the
        horizon); 0 when the path runs into a tracked obstacle's prediction (with that padding)."""
        prm = self.params
        margin, contact = np.full(v.shape, np.inf), np.full(v.shape, np.inf)
        length = prm.robot.max_speed * prm.sim_time
        reach = length + prm.body_radius
        candidates, _ = obs.scan.obstacle_points(obs.obstacle_ids, mapped_first=False)
        points, _ = points_within(candidates, 0, obs.pose.x, obs.pose.y, reach)
        position = np.array([obs.pose.x, obs.pose.y])
        points = thin_points(points, position, prm.point_resolution)
        if points.shape[0]:
            c, s = math.cos(obs.pose.yaw), math.sin(obs.pose.yaw)
            local = (points - position) @ np.array([[c, -s], [s, c]])  # into the robot frame
            margin = contact_distance(v, omega, length, local, prm.body_radius)
            contact = contact_distance(
                v, omega, length, local, prm.robot.radius + prm.contact_margin
            )
        if obs.obstacles:
            gap = self._tracked_clearance(obs, v, omega)
            margin[gap < prm.body_radius] = 0.0
            contact[gap < prm.robot.radius + prm.contact_margin] = 0.0
        return margin, contact

    def _tracked_clearance(self, obs: Observation, v: FloatArray, omega: FloatArray) -> FloatArray:
        """Closest approach (S,) of each predicted path to a tracked obstacle's surface."""
        prm = self.params
        steps = max(1, math.ceil(prm.sim_time / prm.sim_step))
        times = np.linspace(0.0, prm.sim_time, steps + 1)
        x, y, _ = unicycle_states((obs.pose.x, obs.pose.y, obs.pose.yaw), v, omega, times)
        centres, velocities, radii = tracked_arrays(obs.obstacles)
        ox = centres[None, None, :, 0] + velocities[None, None, :, 0] * times[None, :, None]
        oy = centres[None, None, :, 1] + velocities[None, None, :, 1] * times[None, :, None]
        gap = np.hypot(x[:, :, None] - ox, y[:, :, None] - oy) - radii[None, None, :]
        return np.asarray(np.min(gap, axis=(1, 2)))

    def scores(
        self,
        obs: Observation,
        v: FloatArray,
        omega: FloatArray,
        margin: FloatArray,
        contact: FloatArray,
    ) -> FloatArray:
        """``alpha * heading + beta * clearance + gamma * velocity`` (S,), -inf if inadmissible.

        The clearance term scores ``dist`` with the safety margin; admissibility is Fox et al.'s
        braking test on the disc padded by the (smaller) contact margin, so the safety margin is
        soft (Nav2's inflation band): a robot that a tight door put inside it is not frozen there.
        """
        prm = self.params
        pose = (obs.pose.x, obs.pose.y, obs.pose.yaw)
        x, y, yaw = unicycle_states(pose, v, omega, np.array([prm.sim_time]))
        bearing = np.arctan2(obs.goal[1] - y[:, 0], obs.goal[0] - x[:, 0])
        err = np.abs(wrap_angle(bearing - yaw[:, 0]))
        reach = np.hypot(obs.goal[0] - x[:, 0], obs.goal[1] - y[:, 0])
        span = prm.robot.max_speed * prm.sim_time
        score = (
            prm.alpha * (1.0 - err / np.pi)
            + prm.delta * (1.0 - np.minimum(reach, span) / span)
            + prm.beta * np.minimum(margin, prm.clearance_cap) / prm.clearance_cap
            + prm.gamma * (v - prm.min_speed) / (prm.robot.max_speed - prm.min_speed)
        )
        admissible = (v * v <= 2.0 * prm.robot.max_accel * contact) & ((v == 0.0) | (contact > 0.0))
        return np.where(admissible, score, -np.inf)

    def compute(self, obs: Observation) -> LocalCommand:
        """The best admissible ``(v, omega)`` and the heading at the end of its trajectory."""
        prm = self.params
        if math.hypot(obs.goal[0] - obs.pose.x, obs.goal[1] - obs.pose.y) <= prm.goal_tolerance:
            return LocalCommand(cmd_vel=Twist2D(0.0, 0.0), direction=(0.0, 0.0))
        v, omega = self.samples(obs)
        margin, contact = self.clearances(obs, v, omega)
        score = self.scores(obs, v, omega, margin, contact)
        if np.isfinite(score).any():
            best = int(np.argmax(score))
            end_yaw = obs.pose.yaw + float(omega[best]) * prm.sim_time
            direction = (math.cos(end_yaw), math.sin(end_yaw))
        else:  # no admissible sample: brake, turning toward the most clearance
            slowest = np.flatnonzero(v == v.min())
            best = int(slowest[np.argmax(margin[slowest])])
            direction = (0.0, 0.0)
        command = Twist2D(float(v[best]), float(omega[best]))
        return LocalCommand(cmd_vel=command, direction=direction)
