"""The evasion check: the field's command held against tracked obstacles' predicted motion, and
the primitive driven instead when holding it would lose the gap to one.

The check is :func:`choose_primitive`; :class:`EvasionCheck` holds its fan of primitives and
limits for the planner. Giving way (:mod:`zenav.local.give_way`) predicts with the same
:func:`predict_primitive`.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

from zenav.local.apf_params import EvasionParams
from zenav.local.fields import FloatArray
from zenav.local.guard import GuardSettings, guard_brakes
from zenav.local.limits import RobotLimits
from zenav.local.obstacle_model import Paced, Scene
from zenav.local.types import Observation, Twist2D

EVASION_SPEEDS = (1.0, 0.5, 0.0, -1.0)
"""The fan's speeds, as shares of ``max_speed`` (negative: of ``reverse_speed``)."""
EVASION_RATES = (-1.0, -0.5, 0.0, 0.5, 1.0)
"""The fan's yaw rates, as shares of ``max_yaw_rate``."""
EVASION_STEP = 0.1
"""The prediction's time step (s)."""
NO_GUARD: GuardSettings = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
"""Guard settings (a zero period) of a prediction that does not ask where the collision guard
would brake."""
GUARD_EVERY = 0.3
"""How often (s) a prediction holds the robot's states to the collision guard's rule."""


class EvasionLimits(NamedTuple):
    """How :func:`predict_primitive` predicts the robot and the tracked obstacles (m, s).

    - ``max_accel``, ``max_yaw_accel``: the robot's acceleration limits.
    - ``horizon``: how far ahead the gap is predicted (``evasion_horizon``).
    - ``step``: the prediction's time step.
    - ``robot_radius``: the robot's radius (gaps are surface to surface).
    - ``turn``: a primitive turns this long, then drives straight on (``evasion_turn``).
    - ``near``: static obstacles must not be met this soon, and tracked ones may turn back
      within it (``near_horizon``).
    - ``keep``: the gap to tracked obstacles a command must keep while the robot moves
      (``evasion_gap``; giving way: ``yield_gap``).
    - ``lead``: the first step of a two-step primitive lasts this long (``evasion_lead``).
    - ``rest_keep``: the gap to keep once the robot stands (``rest_gap``; giving way:
      ``wait_gap``).
    """

    max_accel: float
    max_yaw_accel: float
    horizon: float
    step: float
    robot_radius: float
    turn: float
    near: float
    keep: float
    lead: float
    rest_keep: float


class EvasionScales(NamedTuple):
    """How :func:`best_primitive` scores a primitive (m, s, rad).

    - ``horizon``: the contact time counts up to this (``evasion_horizon``).
    - ``gap``: the gap to tracked obstacles counts up to this (``evasion_gap``).
    - ``margin``: the gap to static obstacles counts up to this (``safety_margin``).
    - ``max_speed``, ``max_yaw_rate``: the scales of a primitive's distance to the command.
    - ``slack``: how far a primitive may dip into the conservative static band
      (``evasion_slack``).
    """

    horizon: float
    gap: float
    margin: float
    max_speed: float
    max_yaw_rate: float
    slack: float


def evasion_fan(robot: RobotLimits, reverse_speed: float) -> FloatArray:
    """The primitives ``(v, omega, v after the turn)`` the check may drive, row 0 a placeholder
    for the field's own command: every speed with every rate, and pivots (turn on the spot, then
    drive off at full speed)."""
    speeds = [s * (robot.max_speed if s >= 0.0 else reverse_speed) for s in EVASION_SPEEDS]
    rates = [w * robot.max_yaw_rate for w in EVASION_RATES]
    return np.array(
        [(0.0, 0.0, 0.0)]
        + [(v, w, v) for v in speeds for w in rates]
        + [(0.0, w, robot.max_speed) for w in rates if w != 0.0]
    )


class EvasionCheck:
    """The evasion check as the planner runs it: its fan, limits and scales, built once."""

    def __init__(
        self,
        params: EvasionParams,
        robot: RobotLimits,
        reverse_speed: float,
        safety_margin: float,
        guard: GuardSettings = NO_GUARD,
    ) -> None:
        self.fan = evasion_fan(robot, reverse_speed)
        self.guard = guard
        self.limits = EvasionLimits(
            max_accel=robot.max_accel,
            max_yaw_accel=robot.max_yaw_accel,
            horizon=params.evasion_horizon,
            step=EVASION_STEP,
            robot_radius=robot.radius,
            turn=params.evasion_turn,
            near=params.near_horizon,
            keep=params.evasion_gap,
            lead=params.evasion_lead,
            rest_keep=params.rest_gap,
        )
        scales = EvasionScales(
            horizon=params.evasion_horizon,
            gap=params.evasion_gap,
            margin=safety_margin,
            max_speed=robot.max_speed,
            max_yaw_rate=robot.max_yaw_rate,
            slack=params.evasion_slack,
        )
        self._limits, self._scales = tuple(self.limits), tuple(scales)

    def target(
        self,
        command: Twist2D,
        scene: Scene,
        obs: Observation,
        statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
    ) -> tuple[float, float] | None:
        """The ``(v, omega)`` to drive instead of ``command``, None to keep it."""
        pose = (obs.pose.x, obs.pose.y, obs.pose.yaw, obs.twist.v, obs.twist.omega)
        tracked = scene.paced
        held = (command.v, command.omega)
        best = choose_primitive(
            pose, held, self.fan, self._limits, tracked, statics, self._scales, self.guard
        )
        if best == 0:
            return None
        return float(self.fan[best, 0]), float(self.fan[best, 1])


@numba.njit(cache=True)
def static_gap(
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
def predict_primitive(
    pose: tuple[float, float, float, float, float],
    target: tuple[float, float, float],
    limits: EvasionLimits,
    tracked: Paced,
    statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
    floor: float,
    lead: tuple[float, float, float] = (0.0, 0.0, 0.0),
    stop_at: float = np.inf,
    guard: GuardSettings = NO_GUARD,
    guard_every: float = 0.0,
) -> tuple[float, float, float, float]:
    """One primitive of :func:`choose_primitive`: its contact time, its smallest gap to the
    tracked obstacles (:data:`~zenav.local.obstacle_model.Paced`), its smallest gap to the static
    ones ``(points, clearance, grid)`` within ``near`` seconds, and the first instant at which the
    collision guard brakes it (``inf``: none seen). ``lead = (v, omega, duration)`` is driven
    first (a two-step escape), the primitive after it; ``stop_at`` is an arc length (m) to come
    to rest at, braking at ``max_accel``.

    With ``guard_every > 0``, the robot's state is held to the collision guard's rule
    (``guard``: its :meth:`~zenav.local.guard.GuardLimits.settings`) every ``guard_every``
    seconds while it moves, and from the first state it fails, predicted braking along its arc
    to rest as the guard will brake it: a primitive is judged by what will be driven. The
    guard's restart spread (``guard_restart``) is left out of that: these predictions walk a
    slowed walker on at its pace themselves, and a spread grown over seconds ahead would have the
    guard brake beside every walker turning at its lane's end. A contact
    is a gap under ``keep`` while the robot moves, under ``rest_keep`` once it stands (an
    obstacle passing a robot at rest may pass nearer), each grown by the track's velocity
    standard deviation times the time ahead: a young track's course is not known yet."""
    centres, velocities, radii, stds, paces, ahead = tracked
    predicted = (centres, velocities, radii, stds, velocities)  # the guard's, without restart
    points, clearance, grid = statics
    accel, yaw_accel, robot_radius = limits.max_accel, limits.max_yaw_accel, limits.robot_radius
    horizon, step, turn = limits.horizon, limits.step, limits.turn
    near, keep, rest_keep = limits.near, limits.keep, limits.rest_keep
    contact = moving = still = binds = np.inf
    px, py, th, v, w = pose
    halted = False
    travelled = 0.0
    checks = round(guard_every / step) if guard_every > 0.0 and guard[-1] > 0.0 else 0
    k = 0
    t = 0.0
    while t < horizon:
        t += step
        k += 1
        if not halted:
            if binds < np.inf:  # braked by the guard, along its arc
                slower = max(abs(v) - accel * step, 0.0)
                w = w * slower / abs(v) if v != 0.0 else 0.0
                v = math.copysign(slower, v)
            else:
                if t <= lead[2]:
                    rate, speed = lead[1], lead[0]
                elif t - lead[2] <= turn:
                    rate, speed = target[1], target[0]
                else:
                    rate, speed = 0.0, target[2]
                if stop_at < np.inf:
                    cap = math.sqrt(2.0 * accel * max(stop_at - travelled - abs(v) * step, 0.0))
                    speed = min(max(speed, -cap), cap)
                v += min(max(speed - v, -accel * step), accel * step)
                w += min(max(rate - w, -yaw_accel * step), yaw_accel * step)
            qx = px + v * step * math.cos(th + w * step)
            qy = py + v * step * math.sin(th + w * step)
            gap = static_gap(qx, qy, points, clearance, grid, robot_radius)
            if t <= near:
                still = min(still, gap)
            if gap < floor and t > near:
                halted = True
            else:
                th += w * step
                px, py = qx, qy
                travelled += abs(v) * step
        standing = halted or v == 0.0
        for i in range(centres.shape[0]):
            for h in range(3):  # its velocity; within ``near``, its pace on or turning back
                if h == 0:
                    on, ux, uy = t, velocities[i, 0], velocities[i, 1]
                elif t > near:
                    break
                else:
                    on, ux, uy = t, paces[i, 0], paces[i, 1]
                    if h == 2:  # on to where it turned back before, then back
                        pace = math.hypot(ux, uy)
                        back = ahead[i] / pace if pace > 0.0 else 0.0
                        on = t if t <= back else 2.0 * back - t
                ox, oy = centres[i, 0] + ux * on, centres[i, 1] + uy * on
                gap = math.hypot(px - ox, py - oy) - radii[i] - robot_radius
                moving = min(moving, gap)
                if gap < (rest_keep if standing else keep) + stds[i] * t:
                    contact = min(contact, t)
        due = checks and k % checks == 0 and binds == np.inf and not halted and v != 0.0
        if due and guard_brakes((px, py, th), (v, w), predicted, t, guard):
            binds = t
    return contact, moving, still, binds


@numba.njit(cache=True)
def within_reach(
    x: float,
    y: float,
    speed: float,
    tracked: Paced,
    limits: EvasionLimits,
) -> bool:
    """Whether a tracked obstacle ``(centres, velocities, radii, _, paces, _)`` could come within
    ``keep`` of the robot at ``(x, y)`` within ``horizon``, the robot no faster than ``speed``:
    the others need no prediction."""
    centres, velocities, radii, _, paces, _ = tracked
    horizon, robot_radius, keep = limits.horizon, limits.robot_radius, limits.keep
    for i in range(centres.shape[0]):
        fastest = max(
            math.hypot(velocities[i, 0], velocities[i, 1]), math.hypot(paces[i, 0], paces[i, 1])
        )
        closing = (speed + fastest) * horizon + keep
        if math.hypot(centres[i, 0] - x, centres[i, 1] - y) - radii[i] - robot_radius <= closing:
            return True
    return False


@numba.njit(cache=True)
def choose_primitive(
    pose: tuple[float, float, float, float, float],
    command: tuple[float, float],
    fan: FloatArray,
    evasion_limits: tuple[float, ...],
    tracked: Paced,
    statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
    evasion_scales: tuple[float, ...],
    guard: GuardSettings = NO_GUARD,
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

    ``pose = (x, y, yaw, v, omega)``; ``tracked``: :data:`~zenav.local.obstacle_model.Paced`;
    ``statics = (points, clearance, grid)``; ``evasion_limits`` and ``evasion_scales`` hold an
    :class:`EvasionLimits` and :class:`EvasionScales` as plain tuples (numba types a named tuple
    anew on every call from Python, a plain one from its cache).

    A primitive turns at ``omega`` for ``turn`` seconds at ``v``, then drives straight on at its
    last speed (a side-step needs both; a pivot turns on the spot first, the way out for a robot
    facing a wall). After ``near`` seconds it halts where it would go deeper into static
    obstacles than it starts (later cycles brake for them). Obstacles keep their velocity;
    within ``near`` seconds they may also walk on at their pace, or turn back at it once as far
    along as they have been before (an obstacle pacing a corridor turns back at its end, and
    slows through rest to do so). Static
    obstacles are the ``points`` plus the map's obstacle cells through its ``clearance`` field
    (m, to cell centres, less a cell diagonal; ``grid = (x0, y0, resolution)``; a 1 x 1 ``inf``
    field: none). Gaps are surface to surface (negative: overlap); a robot already inside the
    (conservative) static band may not go deeper.
    """
    limits, scales = EvasionLimits(*evasion_limits), EvasionScales(*evasion_scales)
    x, y, _, v, _ = pose
    if not within_reach(x, y, abs(v), tracked, limits):
        return 0
    targets = fan.copy()
    targets[0, 0], targets[0, 1], targets[0, 2] = command[0], command[1], command[0]
    points, clearance, grid = statics
    now = static_gap(x, y, points, clearance, grid, limits.robot_radius)
    floor = min(now, 0.0)
    n = targets.shape[0]
    contact, moving, still = np.full(n, np.inf), np.full(n, np.inf), np.full(n, np.inf)
    for k in range(n):
        target = (targets[k, 0], targets[k, 1], targets[k, 2])
        contact[k], moving[k], still[k], _ = predict_primitive(
            pose, target, limits, tracked, statics, floor, guard=guard, guard_every=GUARD_EVERY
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
        lead = (targets[k, 0], targets[k, 1], limits.lead)
        for j in range(1, n):
            target = (targets[j, 0], targets[j, 1], targets[j, 2])
            c, m, s, _ = predict_primitive(pose, target, limits, tracked, statics, floor, lead)
            if s < floor - scales.slack:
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
    scales: EvasionScales,
) -> float:
    """The score :func:`best_primitive` ranks row ``k`` of ``targets`` by (higher: better)."""
    dv = (targets[k, 0] - targets[0, 0]) / scales.max_speed
    dw = (targets[k, 1] - targets[0, 1]) / scales.max_yaw_rate
    return (
        min(contact, scales.horizon)
        + min(moving, scales.gap)
        + min(still, scales.margin)
        - 1e-3 * math.sqrt(dv * dv + dw * dw)
    )


@numba.njit(cache=True)
def best_primitive(
    targets: FloatArray,
    contact: FloatArray,
    moving: FloatArray,
    still: FloatArray,
    floor: float,
    scales: EvasionScales,
) -> int:
    """The primitive that loses the gap to tracked obstacles latest (``contact``, capped at the
    horizon), then keeps the largest gaps, to them up to ``gap`` and to static ones up to
    ``margin``, among those whose static gap stays at or above ``floor - slack``; ties go to the
    one nearest to ``targets[0]`` (row 0: the field's own command, returned when no other is
    strictly better). The slack is there because the
    static band takes a whole cell diagonal off the clearance to cell centres, the worst case,
    and a robot held off it by a millimetre would stand in an oncoming obstacle's way."""
    best, best_score = 0, -np.inf
    for k in range(targets.shape[0]):
        if still[k] < floor - scales.slack:
            continue
        score = _score(targets, k, contact[k], moving[k], still[k], scales)
        if score > best_score:
            best, best_score = k, score
    return best
