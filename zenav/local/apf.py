"""Artificial-potential-field local planners: traditional APF, improved APF (IAPF) and dynamic IAPF.

One implementation, :class:`PotentialFieldPlanner`, whose flags select the terms (paper Section II):

- :class:`ApfPlanner`: Khatib's attraction and repulsion ``1/2 k_rep (1/rho - 1/r)^2``;
- :class:`IapfPlanner`: the goal-distance repulsion of Eq. 13-16;
- :class:`DynamicIapfPlanner`: Eq. 13-16 plus the dynamic field of Eq. 17-25.

Obstacle model. The robot is a disc of ``robot_radius``; ``rho`` is the distance from the robot
centre to an obstacle minus the robot radius and ``safety_margin`` (minus the obstacle's radius for
a tracked obstacle), clamped to ``rho_min``. Summing the repulsion of every lidar point (Eq. 11-12)
would make a wall as strong as its number of returns, so each *obstacle* contributes once:

1. Scan points within ``radius + obstacle_margin`` of a tracked obstacle belong to it and are
   dropped; the tracked obstacle repels from its centre (and, in the dynamic field, by velocity).
2. The remaining scan points, plus (when a :class:`~zenav.costmap.Costmap` is given) the centres
   of the map's obstacle cells within reach, are binned by bearing around the robot, keeping the
   nearest point per ``bearing_bin`` (what an ideal lidar sees, so a wall seen both by the scan and
   in the map counts once). With a costmap, the points the map explains (in a cell within
   ``map_match`` plus a cell diagonal of an obstacle cell: a return lands on the wall's face, in
   the neighbouring cell) and the others (unexpected obstacles) are handled apart from here on.
3. In bearing order, consecutive points farther apart than ``cluster_gap`` start a new cluster
   (an obstacle).
4. Each cluster's point nearest to the robot is its representative. A cluster wider than
   ``local_min_window`` of bearing (a room, a closed corridor) keeps one point per local range
   minimum instead, so that both walls of a corridor repel.

Deviations from the paper, all for a differential-drive robot on metre-scale indoor maps (the
paper's gains were tuned on a 30 x 30 grid of 1 m cells and stay the defaults):

- ``d_star``: Choset's goal-distance saturation (see :mod:`zenav.local.fields`). The attraction
  (Eq. 9, 17) is conic beyond ``d_star`` and the Ge-Cui factor of Eq. 13-16 uses
  ``min(rho_g, d_star)``, so a sub-goal 10 m away does not multiply the repulsion by 100.
- ``safety_margin`` is added to the robot radius in ``rho`` (Eq. 10-16), so the field keeps the
  robot that much off obstacles and the clamp ``rho_min`` acts before contact.
- Eq. 17's goal velocity is a reference velocity, see :meth:`PotentialFieldPlanner.goal_velocity`.
- With a costmap (the hybrid) each obstacle has its own influence radius in place of ``r``
  (Eq. 10-16, 19): with the paper's gains anything within about 1 m of the robot out-pushes the
  attraction (Khatib's repulsion grows as 1/rho^2), so with ``r = 3`` a 1 m door turns the robot
  back, an aisle between desks makes it zig-zag and a person walking 1 m beside it blocks a 3 m
  corridor. Obstacles the static map explains repel within ``map_influence`` only: the global
  route already keeps clear of them, so they are a safety band. Any other obstacle (unmapped scan
  points, tracked obstacles) repels within ``min(r, obstacle_band + time_headway * c)``, ``c``
  the speed at which the robot closes in on it (relative velocity toward it, >= 0): what the
  robot is about to run into is felt early, what it passes or leaves behind only up close.
  A tracked obstacle also repels (Eq. 14-16, within ``obstacle_band``) from the nearest point
  of the lane it sweeps within ``prediction_horizon`` at constant velocity: a robot ahead of it
  in its lane is pushed sideways out of the lane (toward the goal's side) instead of fleeing
  along it, and one about to cross the lane waits for it to pass. Its velocity repulsion (Eq. 25)
  keeps the current position and the closing-speed radius.
  Without a costmap (the standalone baselines) every obstacle has the paper's ``r``.
- The control mode (below) caps the speed by the free distance ahead, backs off from moving
  obstacles, and checks every command against their predicted motion.

Output. ``direction`` is the unit total force (the paper's geometric mode moves ``step`` along it
per cycle). ``cmd_vel`` steers a differential-drive robot toward it (with the dynamic field and no
tracked obstacle, toward :func:`steering_direction`, which keeps Eq. 17's damping near walls):
``omega = k_heading * err`` and ``v = max_speed * max(0, cos err)``, scaled by
``rho_g / slowdown_radius`` near the final goal, capped at
``sqrt(corner_speed^2 + 2 max_accel rho_g)`` toward a sub-goal (a key node is a turn) and at
``sqrt(2 max_accel d)``, where ``d`` is how far the robot disc (radius plus ``safety_margin``) can
drive straight ahead before it touches a scan point or a tracked obstacle (Fox et al.'s admissible
velocity: it can always stop in time). When tracked obstacles out-push the attraction and the force
points behind the robot, it backs off at up to ``reverse_speed`` instead of turning around (too slow
to clear a moving obstacle's way). With tracked obstacles near, the command then passes the evasion
check of :meth:`PotentialFieldPlanner.evade`. Last, the collision guard (:mod:`zenav.local.guard`)
holds the command's braking arc ``guard_margin`` off the scan points and ``guard_track_margin``
off the tracked obstacles. Commands are clamped to the speed limits and to the acceleration
limits over one ``control_period``. Within ``goal_tolerance`` of the goal the command is zero.
The planners are deterministic and keep no state between cycles but whether the start alignment
is done and a cache of what depends on the scan and the tracked obstacles alone (callers pass the
same objects again until the next scan, as the navigator does).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numba
import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap
from zenav.geometry import wrap_angle
from zenav.local import fields
from zenav.local.apf_params import ApfParams
from zenav.local.clusters import cluster_representatives
from zenav.local.fields import FloatArray
from zenav.local.guard import GuardLimits, guard
from zenav.local.limits import velocity_window
from zenav.local.obstacle_model import Scene, SceneBuilder
from zenav.local.repulsion_sources import LaneModel, StaticModel, lane_sources, static_sources
from zenav.local.sweep import ARC_STEP, free_distance_ahead
from zenav.local.types import LocalCommand, Observation, Twist2D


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


@numba.njit(cache=True)
def _static_gap(
    x: float,
    y: float,
    points: FloatArray,
    clearance: FloatArray,
    grid: tuple[float, float, float],
    robot_radius: float,
) -> float:
    """The robot disc's gap to the points and (conservatively) to the map's obstacle cells."""
    nearest = np.inf
    for j in range(points.shape[0]):
        dx, dy = x - points[j, 0], y - points[j, 1]
        nearest = min(nearest, dx * dx + dy * dy)
    bound = nearest * (1.0 + 1e-9)  # only points this near can hold the smallest gap
    gap = np.inf
    for j in range(points.shape[0]):
        dx, dy = x - points[j, 0], y - points[j, 1]
        if dx * dx + dy * dy <= bound:
            gap = min(gap, math.hypot(dx, dy) - robot_radius)
    x0, y0, res = grid
    row, col = math.floor((y - y0) / res), math.floor((x - x0) / res)
    if 0 <= row < clearance.shape[0] and 0 <= col < clearance.shape[1]:
        gap = min(gap, clearance[row, col] - math.sqrt(2.0) * res - robot_radius)
    return gap


@numba.njit(cache=True)
def _primitive(
    pose: tuple[float, float, float, float, float],
    target: tuple[float, float, float],
    limits: FloatArray,
    tracked: tuple[FloatArray, FloatArray, FloatArray],
    statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
    floor: float,
    lead: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> tuple[float, float, float]:
    """One primitive of :func:`choose_primitive`: its contact time, its smallest gap to the
    tracked obstacles ``(centres, velocities, radii)`` and its smallest gap to the static ones
    ``(points, clearance, grid)`` within ``near`` seconds. ``lead = (v, omega, duration)`` is
    driven first (a two-step escape), the primitive after it."""
    centres, velocities, radii = tracked
    points, clearance, grid = statics
    accel, yaw_accel, horizon, step = limits[0], limits[1], limits[2], limits[3]
    robot_radius, turn, near, keep = limits[4], limits[5], limits[6], limits[7]
    contact = moving = still = np.inf
    px, py, th, v, w = pose
    halted = False
    t = 0.0
    while t < horizon:
        t += step
        if not halted:
            if t <= lead[2]:
                rate, speed = lead[1], lead[0]
            elif t - lead[2] <= turn:
                rate, speed = target[1], target[0]
            else:
                rate, speed = 0.0, target[2]
            v += min(max(speed - v, -accel * step), accel * step)
            w += min(max(rate - w, -yaw_accel * step), yaw_accel * step)
            qx = px + v * step * math.cos(th + w * step)
            qy = py + v * step * math.sin(th + w * step)
            gap = _static_gap(qx, qy, points, clearance, grid, robot_radius)
            if t <= near:
                still = min(still, gap)
            if gap < floor and t > near:
                halted = True
            else:
                th += w * step
                px, py = qx, qy
        for i in range(centres.shape[0]):
            for sign in (1.0, -1.0):
                if sign < 0.0 and t > near:
                    break
                ox = centres[i, 0] + sign * velocities[i, 0] * t
                oy = centres[i, 1] + sign * velocities[i, 1] * t
                gap = math.hypot(px - ox, py - oy) - radii[i] - robot_radius
                moving = min(moving, gap)
                if gap < keep:
                    contact = min(contact, t)
    return contact, moving, still


@numba.njit(cache=True)
def _within_reach(
    x: float,
    y: float,
    speed: float,
    tracked: tuple[FloatArray, FloatArray, FloatArray],
    limits: FloatArray,
) -> bool:
    """Whether a tracked obstacle ``(centres, velocities, radii)`` could come within ``keep`` of
    the robot at ``(x, y)`` within ``horizon``, the robot no faster than ``speed`` (``limits`` as
    for :func:`choose_primitive`): the others need no prediction."""
    centres, velocities, radii = tracked
    horizon, robot_radius, keep = limits[2], limits[4], limits[7]
    for i in range(centres.shape[0]):
        closing = (speed + math.hypot(velocities[i, 0], velocities[i, 1])) * horizon + keep
        if math.hypot(centres[i, 0] - x, centres[i, 1] - y) - radii[i] - robot_radius <= closing:
            return True
    return False


@numba.njit(cache=True)
def yield_share(
    pose: tuple[float, float, float, float, float],
    command: tuple[float, float],
    shares: FloatArray,
    limits: FloatArray,
    tracked: tuple[FloatArray, FloatArray, FloatArray],
    statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
) -> float:
    """The largest of ``shares`` of ``command``'s speed whose hold keeps every tracked obstacle
    beyond ``keep`` over ``horizon``, as :func:`_primitive` predicts them (turning back within
    ``near`` included); -1 when none does, or when braking to a stop would not keep it: the
    robot slows down only where it may also stand and wait. ``limits`` as for
    :func:`choose_primitive`."""
    fastest = max(abs(pose[3]), abs(command[0]))  # the robot's speed stays within these
    if not _within_reach(pose[0], pose[1], fastest, tracked, limits):
        return shares[0]  # none can come within keep: every share keeps it
    points, clearance, grid = statics
    floor = min(_static_gap(pose[0], pose[1], points, clearance, grid, limits[4]), 0.0)
    stop = (0.0, 0.0, 0.0)
    if _primitive(pose, stop, limits, tracked, statics, floor)[0] != np.inf:
        return -1.0
    for share in shares:
        v = command[0] * share
        if _primitive(pose, (v, command[1], v), limits, tracked, statics, floor)[0] == np.inf:
            return share
    return -1.0


@numba.njit(cache=True)
def choose_primitive(
    pose: tuple[float, float, float, float, float],
    command: tuple[float, float],
    fan: FloatArray,
    limits: FloatArray,
    centres: FloatArray,
    velocities: FloatArray,
    radii: FloatArray,
    points: FloatArray,
    clearance: FloatArray,
    grid: tuple[float, float, float],
    scales: tuple[float, float, float, float, float, float],
) -> int:
    """The evasion check: the row of ``fan`` (primitives ``(v, omega, v after the turn)``, row 0
    a placeholder) to drive, 0 (keep ``command``, the field's own) unless holding it brings a
    tracked obstacle within ``keep``. Obstacles that cannot come that close within ``horizon``
    at the robot's speed plus theirs are not looked at.

    Each target is predicted approached from the current twist at the limits: when a tracked
    obstacle first comes within ``keep`` (``inf``: not within ``horizon``), the smallest gap to
    them and to static obstacles within ``near`` seconds. The others are predicted only when
    row 0 loses the gap, and :func:`best_primitive` picks among them; that row 0 also meets a
    static obstacle is then one more reason to replace it, never a reason to keep it. When every
    row loses the gap too, two-step primitives are predicted (each row for ``lead`` seconds, then
    each row from there: back off and then turn away, turn on the spot and then drive round),
    and the first step of one that scores higher (:func:`_score`) is driven instead: a robot
    boxed in by a wall and an obstacle often has only such a way out. The search is quadratic in
    the rows (576 predictions for the planner's 24), so it is run only then.

    ``pose = (x, y, yaw, v, omega)``; ``limits = (max_accel, max_yaw_accel, horizon, step,
    robot_radius, turn, near, keep, lead)``; ``scales`` as for :func:`best_primitive`. A
    primitive turns at ``omega`` for ``turn`` seconds at ``v``, then drives straight on at its
    last speed (a side-step needs both; a pivot turns on the spot first, the way out for a robot
    facing a wall). After ``near`` seconds it halts where it would go deeper into static
    obstacles than it starts (later cycles brake for them). Obstacles keep their velocity;
    within ``near`` seconds they may also turn back at once (an obstacle pacing a corridor may
    reverse at any time). Static obstacles are the ``points`` plus the map's obstacle cells
    through its ``clearance`` field (m, to cell centres, less a cell diagonal; ``grid = (x0, y0,
    resolution)``; a 1 x 1 ``inf`` field: none). Gaps are surface to surface (negative:
    overlap); a robot already inside the (conservative) static band may not go deeper.
    """
    if not _within_reach(pose[0], pose[1], abs(pose[3]), (centres, velocities, radii), limits):
        return 0
    targets = fan.copy()
    targets[0, 0], targets[0, 1], targets[0, 2] = command[0], command[1], command[0]
    now = _static_gap(pose[0], pose[1], points, clearance, grid, limits[4])
    floor = min(now, 0.0)
    n = targets.shape[0]
    contact, moving, still = np.full(n, np.inf), np.full(n, np.inf), np.full(n, np.inf)
    for k in range(n):
        target = (targets[k, 0], targets[k, 1], targets[k, 2])
        contact[k], moving[k], still[k] = _primitive(
            pose, target, limits, (centres, velocities, radii), (points, clearance, grid), floor
        )
        if k == 0 and contact[0] == np.inf:
            return 0
    best = best_primitive(targets, contact, moving, still, floor, scales)
    if contact[best] == np.inf:
        return best
    # No primitive keeps the gap: two steps, each row for ``lead`` seconds, then each row.
    best_score = _score(targets, best, contact[best], moving[best], still[best], scales)
    lead_best = best
    for k in range(1, n):
        lead = (targets[k, 0], targets[k, 1], limits[8])
        for j in range(1, n):
            target = (targets[j, 0], targets[j, 1], targets[j, 2])
            c, m, s = _primitive(
                pose, target, limits, (centres, velocities, radii), (points, clearance, grid),
                floor, lead,
            )  # fmt: skip
            if s < floor - scales[5]:
                continue
            score = _score(targets, k, c, m, s, scales)
            if score > best_score:
                lead_best, best_score = k, score
    return lead_best


@numba.njit(cache=True)
def _score(
    targets: FloatArray,
    k: int,
    contact: float,
    moving: float,
    still: float,
    scales: tuple[float, float, float, float, float, float],
) -> float:
    """The score :func:`best_primitive` ranks row ``k`` of ``targets`` by (higher: better)."""
    horizon, gap, margin, max_speed, max_yaw_rate, _ = scales
    dv = (targets[k, 0] - targets[0, 0]) / max_speed
    dw = (targets[k, 1] - targets[0, 1]) / max_yaw_rate
    return (
        min(contact, horizon)
        + min(moving, gap)
        + min(still, margin)
        - 1e-3 * math.sqrt(dv * dv + dw * dw)
    )


@numba.njit(cache=True)
def best_primitive(
    targets: FloatArray,
    contact: FloatArray,
    moving: FloatArray,
    still: FloatArray,
    floor: float,
    scales: tuple[float, float, float, float, float, float],
) -> int:
    """The primitive that loses the gap to tracked obstacles latest (``contact``, capped at the
    horizon), then keeps the largest gaps, to them up to ``gap`` and to static ones up to
    ``margin``, among those whose static gap stays at or above ``floor - slack``; ties go to the
    one nearest to ``targets[0]`` (row 0: the field's own command, returned when no other is
    strictly better). ``scales = (horizon, gap, margin, max_speed, max_yaw_rate, slack)``: the
    static band takes a whole cell diagonal off the clearance to cell centres, the worst case,
    and a robot held off it by a millimetre would stand in an oncoming obstacle's way."""
    best, best_score = 0, -np.inf
    for k in range(targets.shape[0]):
        if still[k] < floor - scales[5]:
            continue
        score = _score(targets, k, contact[k], moving[k], still[k], scales)
        if score > best_score:
            best, best_score = k, score
    return best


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


_EVASION_SPEEDS = (1.0, 0.5, 0.0, -1.0)  # of max_speed (reverse: of reverse_speed)
_EVASION_RATES = (-1.0, -0.5, 0.0, 0.5, 1.0)  # of max_yaw_rate
_EVASION_STEP = 0.1  # s, the evasion check's time step


class PotentialFieldPlanner:
    """The APF family as one :class:`~zenav.local.types.LocalPlanner`; flags select the terms.

    ``improved_repulsion`` uses Eq. 13-16 instead of Khatib's repulsion; ``dynamic_field`` adds
    Eq. 17-25 (attraction ``1/2 k_att rho_g^p + 1/2 k_v |v - v_goal|^p``, see
    :meth:`goal_velocity`, and ``-k_rep e`` from each tracked obstacle being approached). Without
    the dynamic field the attraction is Khatib's quadratic one. ``costmap`` is the static map (the
    hybrid's): its obstacle cells join the scan, and obstacles get their own influence radii.
    """

    def __init__(
        self,
        params: ApfParams | None = None,
        costmap: Costmap | None = None,
        *,
        improved_repulsion: bool,
        dynamic_field: bool,
    ) -> None:
        self.params = params or ApfParams()
        self.costmap = costmap
        self.improved_repulsion = improved_repulsion
        self.dynamic_field = dynamic_field
        prm = self.params
        robot, fld, model, evasion = prm.robot, prm.field, prm.obstacles, prm.evasion
        reverse = prm.drive.reverse_speed
        speeds = [s * (robot.max_speed if s >= 0.0 else reverse) for s in _EVASION_SPEEDS]
        rates = [w * robot.max_yaw_rate for w in _EVASION_RATES]
        self._fan = np.array(  # row 0 is a placeholder for the field's own command
            [(0.0, 0.0, 0.0)]
            + [(v, w, v) for v in speeds for w in rates]
            + [(0.0, w, robot.max_speed) for w in rates if w != 0.0]  # pivots
        )
        self._evasion_limits = np.array(
            [robot.max_accel, robot.max_yaw_accel, evasion.evasion_horizon, _EVASION_STEP,
             robot.radius, evasion.evasion_turn, evasion.near_horizon, evasion.evasion_gap,
             evasion.evasion_lead]
        )  # fmt: skip
        self._yield_shares = np.array(prm.give_way.yield_shares, dtype=np.float64)
        self._yield_limits = self._evasion_limits.copy()
        self._yield_limits[7] = prm.give_way.yield_gap
        self._evasion_scales = (
            evasion.evasion_horizon, evasion.evasion_gap, model.safety_margin, robot.max_speed,
            robot.max_yaw_rate, evasion.evasion_slack,
        )  # fmt: skip
        self._reach = max(fld.r, robot.max_speed * evasion.evasion_horizon) + prm.body_radius
        self._static_model = tuple(
            StaticModel(
                cluster_gap=model.cluster_gap,
                bearing_bin=model.bearing_bin,
                local_min_window=model.local_min_window,
                reach=fld.r + prm.body_radius,
                wall_reach=model.map_influence + prm.body_radius,
                map_influence=model.map_influence,
                obstacle_band=model.obstacle_band,
                time_headway=model.time_headway,
                r=fld.r,
            )
        )
        self._lane_model = tuple(
            LaneModel(
                body=prm.body_radius,
                obstacle_band=model.obstacle_band,
                time_headway=model.time_headway,
                r=fld.r,
                prediction_horizon=model.prediction_horizon,
            )
        )
        self._gains = tuple(
            FieldGains(
                k_att=fld.k_att,
                attraction_exponent=fld.p if dynamic_field else 2.0,
                k_rep=fld.k_rep,
                k_v=fld.k_v,
                p=fld.p,
                d_star=fld.d_star,
                rho_min=model.rho_min,
            )
        )
        self._switches = tuple(
            FieldSwitches(
                map_aware=costmap is not None,
                improved_repulsion=improved_repulsion,
                dynamic_field=dynamic_field,
            )
        )
        self._scenes = SceneBuilder(costmap, model, self._reach)
        self._guard_limits = GuardLimits(
            robot=prm.robot,
            margin=prm.drive.guard_margin,
            track_margin=prm.drive.guard_track_margin,
            period=prm.drive.control_period,
        )
        self._aligning = True
        self._steer_until, self._steer_count = -math.inf, 0

    def reset(self) -> None:
        """A new run: align with the field before driving (the per-scan cache is keyed on the scan
        and the tracks, so it needs no reset)."""
        self._aligning = True
        self._steer_until, self._steer_count = -math.inf, 0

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
        wx, wy = self.goal_velocity(obs) if self.dynamic_field else (0.0, 0.0)
        state = (obs.pose.x, obs.pose.y, vx, vy, float(obs.goal[0]), float(obs.goal[1]), wx, wy)
        tracked = (scene.centres, scene.velocities, scene.radii)
        cells, origin = self._scenes.obstacle_cells, self._scenes.origin
        return total_field(
            state, scene.points, scene.n_mapped, tracked, cells, origin, self._static_model,
            self._lane_model, self._gains, self._switches,
        )  # fmt: skip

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
            return LocalCommand(cmd_vel=self._limit(0.0, 0.0, obs.twist), direction=(0.0, 0.0))
        direction = (fx / magnitude, fy / magnitude)
        evading = math.hypot(mx, my) > math.hypot(ax, ay)
        heading = direction
        if not scene.centres.shape[0]:  # yielding to tracked obstacles leaves the course on purpose
            heading = steering_direction((fx, fy), (bx, by))
        command = self._give_way(obs, scene, rho_g, (ax + rx - mx, ay + ry - my), (bx, by))
        if command is None:
            command = self._follow(heading, rho_g, scene, obs, evading)
            if scene.centres.shape[0]:
                command = self.evade(command, scene, obs)
        pose = (obs.pose.x, obs.pose.y, obs.pose.yaw)
        tracked = (scene.centres, scene.radii)
        guarded = guard(command, obs.twist, scene.points, tracked, pose, self._guard_limits)
        return LocalCommand(
            cmd_vel=self._limit(guarded.v, guarded.omega, obs.twist), direction=direction
        )

    def _give_way(
        self,
        obs: Observation,
        scene: Scene,
        rho_g: float,
        static_field: tuple[float, float],
        velocity_term: tuple[float, float],
    ) -> Twist2D | None:
        """With a costmap, to tracked obstacles crossing the robot's heading: its course (the
        command of the field without them), slowed to the first of ``yield_shares`` that keeps
        them ``yield_gap`` away (:func:`yield_share`), as a driver gives way at a crossing.

        None, and the dynamic field steers round them as the paper's does, when no share keeps
        the gap, when one moves along the robot's line (slowing down lets one from behind catch
        up) or within ``yield_hold`` (doubling, up to 8 times, while giving way keeps failing
        again at once) of the last time no share did: a short pacing lane beside the robot would
        otherwise hold it in a loop of creeping up and backing off.
        """
        prm = self.params
        if self.costmap is None or not scene.centres.shape[0] or not prm.give_way.yield_shares:
            return None
        speeds = np.hypot(scene.velocities[:, 0], scene.velocities[:, 1])
        c, s = math.cos(obs.pose.yaw), math.sin(obs.pose.yaw)
        along = np.abs(scene.velocities[:, 0] * c + scene.velocities[:, 1] * s)
        crossing = math.cos(prm.give_way.yield_angle) * speeds
        if obs.stamp < self._steer_until or np.any(along > crossing):
            return None
        if not math.hypot(*static_field) > 0.0:
            return None
        course = self._follow(steering_direction(static_field, velocity_term), rho_g, scene, obs)
        pose = (obs.pose.x, obs.pose.y, obs.pose.yaw, obs.twist.v, obs.twist.omega)
        share = yield_share(
            pose, (course.v, course.omega), self._yield_shares, self._yield_limits,
            (scene.centres, scene.velocities, scene.radii), self._scenes.statics(scene),
        )  # fmt: skip
        if share >= 0.0:
            return self._limit(course.v * share, course.omega, obs.twist)
        again = obs.stamp - self._steer_until < prm.give_way.yield_hold
        self._steer_count = self._steer_count + 1 if again else 0
        self._steer_until = obs.stamp + prm.give_way.yield_hold * 2.0 ** min(self._steer_count, 3)
        return None

    def _follow(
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
        prm = self.params
        err = wrap_angle(math.atan2(direction[1], direction[0]) - obs.pose.yaw)
        backward = evading and prm.drive.reverse_speed > 0.0 and math.cos(err) < 0.0
        if backward:
            err = wrap_angle(err - math.pi)
        self._aligning = self._aligning and not evading and abs(err) > prm.drive.start_alignment
        speed = 0.0 if self._aligning else max(0.0, math.cos(err))
        speed *= prm.drive.reverse_speed if backward else prm.robot.max_speed
        if obs.final_goal:
            speed *= min(1.0, rho_g / prm.drive.slowdown_radius)
        else:  # a sub-goal is a turning point: arrive slowly enough to turn there
            corner = prm.drive.corner_speed
            speed = min(speed, math.sqrt(corner**2 + 2.0 * prm.robot.max_accel * rho_g))
        heading = obs.pose.yaw + (math.pi if backward else 0.0)
        x, y = obs.pose.x, obs.pose.y
        body, centres, radii = prm.body_radius, scene.centres, scene.radii
        free = free_distance_ahead(scene.points, x, y, heading, body, centres, radii, 0.0, math.inf)
        omega = min(max(prm.drive.k_heading * err, -prm.robot.max_yaw_rate), prm.robot.max_yaw_rate)
        stopping = obs.twist.v**2 / (2.0 * prm.robot.max_accel) + ARC_STEP
        if omega != 0.0 and obs.twist.v != 0.0 and free >= stopping:  # does its braking arc hit?
            curvature = omega / max(abs(obs.twist.v), ARC_STEP)  # either way round
            swept = free_distance_ahead(
                scene.points, x, y, heading, body, centres, radii, curvature, stopping
            )
            if swept < stopping:
                omega = 0.0  # brake straight, where it can stop in time
        speed = min(speed, math.sqrt(2.0 * prm.robot.max_accel * free))
        return self._limit(-speed if backward else speed, omega, obs.twist)

    def evade(self, command: Twist2D, scene: Scene, obs: Observation) -> Twist2D:
        """The safety check on the field's command against tracked obstacles.

        If holding ``command`` would bring a tracked obstacle (keeping its velocity, or turning
        back) within ``evasion_gap`` over ``evasion_horizon``, the target command among a fan
        of primitives (forward, stop, reverse, pivot; turning both ways) that touches no static
        obstacle (or, already touching the conservative static band, goes no deeper;
        ``evasion_slack`` allowed either way) and keeps the largest gaps (:func:`best_primitive`;
        when none keeps the gap, the first ``evasion_lead`` seconds of a two-step one may do
        better) is taken instead, its first step within the acceleration limits.
        """
        statics, clearance, grid = self._scenes.statics(scene)
        pose = (obs.pose.x, obs.pose.y, obs.pose.yaw, obs.twist.v, obs.twist.omega)
        best = choose_primitive(
            pose, (command.v, command.omega), self._fan, self._evasion_limits, scene.centres,
            scene.velocities, scene.radii, statics, clearance, grid, self._evasion_scales,
        )  # fmt: skip
        if best == 0:
            return command
        return self._limit(float(self._fan[best, 0]), float(self._fan[best, 1]), obs.twist)

    def _limit(self, v: float, omega: float, twist: Twist2D) -> Twist2D:
        robot, dt = self.params.robot, self.params.drive.control_period
        reverse = self.params.drive.reverse_speed
        v_lo, v_hi = velocity_window(twist.v, -reverse, robot.max_speed, robot.max_accel, dt)
        w_lo, w_hi = velocity_window(
            twist.omega, -robot.max_yaw_rate, robot.max_yaw_rate, robot.max_yaw_accel, dt
        )
        return Twist2D(v=min(max(v, v_lo), v_hi), omega=min(max(omega, w_lo), w_hi))


class ApfPlanner(PotentialFieldPlanner):
    """Traditional APF: Khatib's attraction and repulsion (Section II.A)."""

    def __init__(self, params: ApfParams | None = None, costmap: Costmap | None = None) -> None:
        super().__init__(params, costmap, improved_repulsion=False, dynamic_field=False)


class IapfPlanner(PotentialFieldPlanner):
    """Improved APF: the goal-distance repulsion of Eq. 13-16 (Section II.B.1)."""

    def __init__(self, params: ApfParams | None = None, costmap: Costmap | None = None) -> None:
        super().__init__(params, costmap, improved_repulsion=True, dynamic_field=False)


class DynamicIapfPlanner(PotentialFieldPlanner):
    """Improved APF plus the dynamic field of Eq. 17-25 (Section II.B.2)."""

    def __init__(self, params: ApfParams | None = None, costmap: Costmap | None = None) -> None:
        super().__init__(params, costmap, improved_repulsion=True, dynamic_field=True)
