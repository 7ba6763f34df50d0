"""The artificial-potential-field local planner (paper Section II): traditional APF, the
improved APF (IAPF) and the terms between, as one :class:`PotentialFieldPlanner`.

Two choices, both made where the planner is built:

- :class:`FieldTerms`, which field: Khatib's (Section II.A), the goal-distance repulsion of
  Eq. 13-16 alone, or the paper's IAPF, Eq. 13-16 with the dynamic field of Eq. 17-25.
- :class:`~zenav.local.obstacle_model.ObstacleModel`, what the field sees: the paper's obstacles,
  or the hybrid's map-aware model on its costmap.

Each control cycle: the :class:`~zenav.local.obstacle_model.Scene` of the observation, the field
at the robot (:func:`total_field`, Eq. 12's total of :mod:`zenav.local.fields`' terms),
``direction`` the unit force (the paper's geometric mode moves its fixed step along it), and a
cmd_vel that follows it (:mod:`zenav.local.drive`; with the dynamic field and no tracked
obstacle toward :func:`~zenav.local.drive.steering_direction`, which keeps Eq. 17's damping near
walls). With tracked obstacles near, the command is given way (:mod:`zenav.local.give_way`,
map-aware model), passes beside walkers met head-on (:mod:`zenav.local.pass_beside`, map-aware
model) or passes the evasion check (:mod:`zenav.local.evasion`); last, the collision
guard (:mod:`zenav.local.guard`) holds its braking arc off every obstacle. Within
``goal_tolerance`` of the goal the command is zero.

Deviations from the paper, all for a differential-drive robot on metre-scale indoor maps (the
paper's gains were tuned on a 30 x 30 grid of 1 m cells and stay the defaults):

- ``d_star``: Choset's goal-distance saturation (see :mod:`zenav.local.fields`). The attraction
  (Eq. 9, 17) is conic beyond ``d_star`` and the Ge-Cui factor of Eq. 13-16 uses
  ``min(rho_g, d_star)``, so a sub-goal 10 m away does not multiply the repulsion by 100.
- ``safety_margin`` is added to the robot radius in ``rho`` (Eq. 10-16), so the field keeps the
  robot that much off obstacles and the clamp ``rho_min`` acts before contact.
- Eq. 17's goal velocity is a reference velocity, see :meth:`PotentialFieldPlanner.goal_velocity`.
- The map-aware model gives each obstacle its own influence radius in place of ``r``
  (:mod:`zenav.local.repulsion_sources` says why).
- The control mode caps the speed by the free distance ahead, backs off from moving obstacles,
  and checks every command against their predicted motion.

The planner is deterministic and keeps no state between cycles but whether the start alignment
is done, how long giving way holds off, the side it passes walkers on, and a cache of what depends
on the scan and the tracked obstacles alone (callers pass the same objects again until the next
scan, as the navigator does).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum
from typing import NamedTuple

import numba
import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap
from zenav.local import fields
from zenav.local.apf_params import ApfParams
from zenav.local.blind_corners import BlindCorners
from zenav.local.clusters import cluster_representatives
from zenav.local.drive import Drive, steering_direction
from zenav.local.evasion import EvasionCheck
from zenav.local.fields import FloatArray
from zenav.local.give_way import GiveWay
from zenav.local.guard import GuardLimits, guard
from zenav.local.obstacle_model import ObstacleModel, Scene, SceneBuilder
from zenav.local.pass_beside import PassBeside
from zenav.local.repulsion_sources import LaneModel, StaticModel, lane_sources, static_sources
from zenav.local.types import LocalCommand, Observation, Twist2D


class FieldTerms(StrEnum):
    """Which field the planner follows (paper Section II).

    - ``khatib``: traditional APF, Khatib's attraction ``1/2 k_att rho_g^2`` and repulsion
      ``1/2 k_rep (1/rho - 1/r)^2`` (Section II.A; ``zenav sim --planner apf``).
    - ``goal-distance``: Khatib's attraction and Ge and Cui's goal-distance repulsion of Eq. 13-16
      alone, the paper's fix of the unreachable goal (Section II.B.1).
    - ``iapf``: the paper's improved APF: Eq. 13-16 and the dynamic field of Eq. 17-25, attraction
      ``1/2 k_att rho_g^p + 1/2 k_v |v - v_goal|^p`` (see
      :meth:`PotentialFieldPlanner.goal_velocity`) and ``-k_rep e`` from each tracked obstacle
      being approached (Section II.B; ``--planner iapf`` and the hybrid).
    """

    KHATIB = "khatib"
    GOAL_DISTANCE = "goal-distance"
    IAPF = "iapf"

    @property
    def improved_repulsion(self) -> bool:
        """Whether the repulsion is Eq. 13-16's (else Khatib's)."""
        return self is not FieldTerms.KHATIB

    @property
    def dynamic_field(self) -> bool:
        """Whether Eq. 17-25's velocity terms join the field."""
        return self is FieldTerms.IAPF


@dataclass(frozen=True, eq=False)
class FieldForces:
    """The field at the robot: attraction and repulsion (each including its velocity term), (2,);
    ``moving`` is the part of the repulsion that tracked obstacles exert, ``velocity`` the part of
    the attraction that is Eq. 17's velocity term ``k_v (v_goal - v)``."""

    attraction: FloatArray
    repulsion: FloatArray
    moving: FloatArray
    velocity: FloatArray

    @property
    def total(self) -> FloatArray:
        """``F_total = F_att + sum F_rep`` (Eq. 12)."""
        return self.attraction + self.repulsion


class FieldGains(NamedTuple):
    """The gains of :func:`total_field`.

    - ``k_att``, ``k_rep``, ``k_v``, ``p``, ``d_star``: as in
      :class:`~zenav.local.apf_params.FieldParams`.
    - ``attraction_exponent``: Eq. 17's ``p`` with the dynamic field, Khatib's 2 without.
    - ``rho_min``: the clamp on the surface distance rho.
    """

    k_att: float
    attraction_exponent: float
    k_rep: float
    k_v: float
    p: float
    d_star: float
    rho_min: float


class FieldSwitches(NamedTuple):
    """Which sources and terms :func:`total_field` sums.

    - ``map_aware``: the sources of :mod:`zenav.local.repulsion_sources`, each obstacle with its
      own influence radius; without, every obstacle repels within ``r`` (the paper's).
    - ``improved_repulsion``: Eq. 13-16 in place of Khatib's repulsion.
    - ``dynamic_field``: the velocity terms of Eq. 17-25.
    """

    map_aware: bool
    improved_repulsion: bool
    dynamic_field: bool


@numba.njit(cache=True)
def total_field(
    state: tuple[float, float, float, float, float, float, float, float],
    points: FloatArray,
    n_mapped: int,
    tracked: tuple[FloatArray, FloatArray, FloatArray],
    mask: npt.NDArray[np.bool_],
    origin: tuple[float, float, float],
    static_model: tuple[float, ...],
    lane_model: tuple[float, ...],
    gains: tuple[float, ...],
    switches: tuple[bool, ...],
) -> tuple[float, float, float, float, float, float, float, float]:
    """The field at the robot, ``F_total = F_att + sum F_rep`` (Eq. 12) in its parts:
    ``(attraction, repulsion, moving, velocity)`` as four ``(x, y)`` pairs, ``moving`` being the
    part of the repulsion that tracked obstacles exert and ``velocity`` Eq. 17's velocity term
    (part of the attraction; 0 without the dynamic field).

    The terms are :mod:`zenav.local.fields`': the attraction of Eq. 9 (or 17's position term),
    the repulsion of Eq. 10-11 (or 13-16) from each static and each tracked source, and with the
    dynamic field Eq. 17-18's velocity attraction and Eq. 19-25's velocity repulsion.

    ``state = (x, y, vx, vy, gx, gy, wx, wy)``: the robot, its velocity, the goal and Eq. 17's
    goal velocity; ``tracked = (centres, velocities, radii)``; ``mask`` the map's obstacle cells
    at ``origin = (x0, y0, resolution)``. ``static_model``, ``lane_model``, ``gains`` and
    ``switches`` hold a :class:`~zenav.local.repulsion_sources.StaticModel`, a
    :class:`~zenav.local.repulsion_sources.LaneModel`, :class:`FieldGains` and
    :class:`FieldSwitches` as plain tuples: numba types a named tuple anew on every call from
    Python (some microseconds), a plain one from its cache.
    """
    x, y, vx, vy, gx, gy, wx, wy = state
    centres, velocities, radii = tracked
    model, lanes, g = StaticModel(*static_model), LaneModel(*lane_model), FieldGains(*gains)
    terms = FieldSwitches(*switches)
    k_rep, p, d_star, rho_min = g.k_rep, g.p, g.d_star, g.rho_min
    improved = terms.improved_repulsion
    body, r = lanes.body, lanes.r
    if terms.map_aware:
        static, influence = static_sources(points, n_mapped, mask, origin, x, y, vx, vy, model)
    else:
        gap, bearing_bin, window = model.cluster_gap, model.bearing_bin, model.local_min_window
        static = cluster_representatives(points, x, y, gap, bearing_bin, window, model.reach)
        influence = np.full(static.shape[0], r)
    radius = np.full(static.shape[0], body)
    sx, sy = fields.repulsion_total(
        x, y, static, radius, influence, gx, gy, k_rep, p, d_star, rho_min, improved
    )
    mx = my = 0.0
    bodies = radii + body
    velocity_influence = np.full(radii.shape[0], r)
    if centres.shape[0] > 0:
        moving, moving_radius, influence = centres, bodies, velocity_influence
        if terms.map_aware:
            moving, moving_radius, influence, velocity_influence = lane_sources(
                x, y, vx, vy, gx, gy, centres, velocities, radii, lanes
            )
        mx, my = fields.repulsion_total(
            x, y, moving, moving_radius, influence, gx, gy, k_rep, p, d_star, rho_min, improved
        )
    ax, ay = fields.attraction(x, y, gx, gy, g.k_att, g.attraction_exponent, d_star)
    if terms.dynamic_field:  # Eq. 18's velocity term: the same form, in velocity space
        bx, by = fields.attraction(vx, vy, wx, wy, g.k_v, p, np.inf)
        ax, ay = ax + bx, ay + by
        if centres.shape[0] > 0:
            ex, ey, _ = fields.velocity_repulsion(
                x, y, vx, vy, centres, velocities, bodies, k_rep, velocity_influence, rho_min
            )
            mx, my = mx + ex, my + ey
    else:
        bx = by = 0.0
    return ax, ay, sx + mx, sy + my, mx, my, bx, by


class PotentialFieldPlanner:
    """The APF family as one :class:`~zenav.local.types.LocalPlanner`: the field ``terms``
    (:class:`FieldTerms`) under the obstacle ``model``
    (:class:`~zenav.local.obstacle_model.ObstacleModel`; the map-aware one on ``costmap``, the
    static map the route is planned on).
    """

    def __init__(
        self,
        terms: FieldTerms,
        params: ApfParams | None = None,
        model: ObstacleModel = ObstacleModel.PAPER,
        costmap: Costmap | None = None,
    ) -> None:
        self.terms = terms
        self.params = params or ApfParams()
        self.model = model
        prm = self.params
        robot, fld, obstacles = prm.robot, prm.field, prm.obstacles
        self._drive = Drive(prm.drive, robot, prm.body_radius)
        reach = max(fld.r, robot.max_speed * prm.evasion.evasion_horizon) + prm.body_radius
        self._static_model = tuple(
            StaticModel(
                cluster_gap=obstacles.cluster_gap,
                bearing_bin=obstacles.bearing_bin,
                local_min_window=obstacles.local_min_window,
                reach=fld.r + prm.body_radius,
                wall_reach=obstacles.map_influence + prm.body_radius,
                map_influence=obstacles.map_influence,
                obstacle_band=obstacles.obstacle_band,
                time_headway=obstacles.time_headway,
                r=fld.r,
            )
        )
        self._lane_model = tuple(
            LaneModel(
                body=prm.body_radius,
                obstacle_band=obstacles.obstacle_band,
                time_headway=obstacles.time_headway,
                r=fld.r,
                prediction_horizon=obstacles.prediction_horizon,
            )
        )
        self._gains = tuple(
            FieldGains(
                k_att=fld.k_att,
                attraction_exponent=fld.p if terms.dynamic_field else 2.0,
                k_rep=fld.k_rep,
                k_v=fld.k_v,
                p=fld.p,
                d_star=fld.d_star,
                rho_min=obstacles.rho_min,
            )
        )
        self._switches = tuple(
            FieldSwitches(
                map_aware=model is ObstacleModel.MAP_AWARE,
                improved_repulsion=terms.improved_repulsion,
                dynamic_field=terms.dynamic_field,
            )
        )
        self._scenes = SceneBuilder(model, costmap, reach)
        self._guard = GuardLimits(
            robot=prm.robot,
            margin=prm.drive.guard_margin,
            track_margin=prm.drive.guard_track_margin,
            margin_growth=prm.drive.guard_margin_growth,
            velocity_sigmas=prm.drive.guard_velocity_sigmas,
            restart=prm.drive.guard_restart,
            period=prm.drive.control_period,
            rest_horizon=prm.drive.guard_rest_horizon,
            turn_accel=prm.drive.guard_turn_accel,
        ).settings()
        self._evasion = EvasionCheck(
            prm.evasion, robot, prm.drive.reverse_speed, obstacles.safety_margin, self._guard
        )
        self._give_way = GiveWay(prm.give_way, self._evasion.limits, self._guard)
        self._pass = PassBeside(
            prm.passing, self._give_way, robot.radius, prm.evasion.evasion_slack
        )
        drive = prm.drive
        self._blind_corners = None
        if costmap is not None and drive.guard_occlusion_speed > 0.0:
            self._blind_corners = BlindCorners(
                drive.guard_occlusion_speed, drive.guard_occlusion_radius, costmap, robot,
                drive.control_period,
            )  # fmt: skip

    def reset(self) -> None:
        """A new run: align with the field before driving, forget giving way and the side passed
        on (the per-scan cache is keyed on the scan and the tracks, so it needs no reset)."""
        self._drive.reset()
        self._give_way.reset()
        self._pass.reset()

    def scene(self, obs: Observation) -> Scene:
        """The obstacle model of ``obs`` (:mod:`zenav.local.obstacle_model`)."""
        return self._scenes.scene(obs)

    def forces(self, obs: Observation, scene: Scene | None = None) -> FieldForces:
        """Attraction and summed repulsion at the robot (Eq. 12)."""
        ax, ay, rx, ry, mx, my, bx, by = self._field(obs, scene or self.scene(obs))
        return FieldForces(
            np.array([ax, ay]), np.array([rx, ry]), np.array([mx, my]), np.array([bx, by])
        )

    def _field(self, obs: Observation, scene: Scene) -> tuple[float, ...]:
        """The kernel of :meth:`forces`: attraction, repulsion, moving part and velocity term."""
        vx, vy = scene.velocity
        wx, wy = self.goal_velocity(obs) if self.terms.dynamic_field else (0.0, 0.0)
        state = (obs.pose.x, obs.pose.y, vx, vy, float(obs.goal[0]), float(obs.goal[1]), wx, wy)
        tracked = (scene.centres, scene.velocities, scene.radii)
        cells, origin = self._scenes.obstacle_cells, self._scenes.origin
        return total_field(
            state,
            scene.points,
            scene.n_mapped,
            tracked,
            cells,
            origin,
            self._static_model,
            self._lane_model,
            self._gains,
            self._switches,
        )

    def goal_velocity(self, obs: Observation) -> tuple[float, float]:
        """Eq. 17's ``v_goal``: the velocity the robot should have, toward the (sub-)goal.

        The paper's static goal has ``v_goal = 0``, which brakes the robot everywhere (``k_v v``
        out-pulls the attraction below ``k_v v / k_att`` of the goal) and at every key node. Here
        a sub-goal is passed through at ``max_speed``, and the final goal is approached with the
        braking profile ``min(max_speed, sqrt(2 max_accel rho_g))``, which is 0 at the goal.
        """
        prm = self.params
        dx, dy = obs.goal[0] - obs.pose.x, obs.goal[1] - obs.pose.y
        rho_g = math.hypot(dx, dy)
        if rho_g == 0.0:
            return 0.0, 0.0
        speed = prm.robot.max_speed
        if obs.final_goal:
            speed = min(speed, math.sqrt(2.0 * prm.robot.max_accel * rho_g))
        return speed * dx / rho_g, speed * dy / rho_g

    def compute(self, obs: Observation) -> LocalCommand:
        """Unit force direction and the differential-drive command that follows it."""
        prm = self.params
        rho_g = math.hypot(obs.goal[0] - obs.pose.x, obs.goal[1] - obs.pose.y)
        if rho_g <= prm.drive.goal_tolerance:
            return LocalCommand(cmd_vel=Twist2D(0.0, 0.0), direction=(0.0, 0.0))
        scene = self.scene(obs)
        ax, ay, rx, ry, mx, my, bx, by = self._field(obs, scene)
        fx, fy = ax + rx, ay + ry
        magnitude = math.hypot(fx, fy)
        if not magnitude > 0.0:
            stop = self._drive.limit(0.0, 0.0, obs.twist)
            return LocalCommand(cmd_vel=self.guard(stop, scene, obs), direction=(0.0, 0.0))
        direction = (fx / magnitude, fy / magnitude)
        evading = math.hypot(mx, my) > math.hypot(ax, ay)
        heading = direction
        if not scene.centres.shape[0]:  # yielding to tracked obstacles leaves the course on purpose
            heading = steering_direction((fx, fy), (bx, by))
        command = None
        if self.model is ObstacleModel.MAP_AWARE and scene.centres.shape[0]:
            course_field = (ax + rx - mx, ay + ry - my)  # the field less the tracked obstacles'
            statics = self._scenes.statics(scene)
            command = self._give_way.command(
                obs, scene, rho_g, course_field, (bx, by), self._drive, statics
            )
            if command is None:
                command = self._pass.command(obs, scene, rho_g, course_field, self._drive, statics)
        if command is None:
            command = self._drive.follow(heading, rho_g, scene, obs, evading)
            if scene.centres.shape[0]:
                command = self.evade(command, scene, obs)
        return LocalCommand(cmd_vel=self.guard(command, scene, obs), direction=direction)

    def guard(self, command: Twist2D, scene: Scene, obs: Observation) -> Twist2D:
        """``command`` held to the collision guard (:mod:`zenav.local.guard`) against the
        scene's points and its tracked obstacles as predicted from the scan's stamp, then
        clamped to the limits. On a costmap the walkers its shadows may hide count too
        (:mod:`zenav.local.blind_corners`), down to ``guard_occlusion_creep``: no slower, or a
        robot beside a blind corner would never see round it."""
        pose = (obs.pose.x, obs.pose.y, obs.pose.yaw)
        age = max(obs.stamp - obs.scan.stamp, 0.0)
        tracked, limits = scene.predicted, self._guard
        guarded = guard(command, obs.twist, scene.points, tracked, pose, limits, age)
        corners = self._blind_corners
        if corners is not None and guarded.v != 0.0:
            unseen = corners.with_phantoms(tracked, obs.scan, obs.pose)
            slowed = guard(guarded, obs.twist, scene.points, unseen, pose, limits, age)
            creep = min(abs(guarded.v), self.params.drive.guard_occlusion_creep)
            if abs(slowed.v) < creep:
                slowed = self._drive.limit(
                    math.copysign(creep, guarded.v), guarded.omega, obs.twist
                )
                slowed = guard(slowed, obs.twist, scene.points, tracked, pose, limits, age)
            guarded = slowed
        return self._drive.limit(guarded.v, guarded.omega, obs.twist)

    def evade(self, command: Twist2D, scene: Scene, obs: Observation) -> Twist2D:
        """The safety check on the field's command against tracked obstacles.

        If holding ``command`` would bring a tracked obstacle (keeping its velocity, or turning
        back) within ``evasion_gap`` over ``evasion_horizon``, the target command among a fan
        of primitives (forward, stop, reverse, pivot; turning both ways) that touches no static
        obstacle (or, already touching the conservative static band, goes no deeper;
        ``evasion_slack`` allowed either way) and keeps the largest gaps
        (:func:`~zenav.local.evasion.choose_primitive`) is taken instead, its first step within
        the acceleration limits.
        """
        target = self._evasion.target(command, scene, obs, self._scenes.statics(scene))
        return command if target is None else self._drive.limit(*target, obs.twist)
