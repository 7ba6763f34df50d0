"""Disc sweeps: how far the robot disc drives before it touches an obstacle, or how near one it
comes, straight on or along an arc.

Each user asks its own question:

- :func:`free_distance_ahead`, the APF drive's admissible speed: the distance to the first
  contact with points or discs (map frame); closed form straight on, sampled every ``ARC_STEP``
  on an arc (the result then one step short of the contact).
- :func:`contact_distance`, DWA's ``dist``: the arc length to the first contact with points
  (robot frame) for each sampled ``(v, omega)``, in closed form on the arc too.
- :func:`sweep_gap`, the collision guard: not where contact happens but the smallest gap over an
  arc of a given length, sampled every ``SWEEP_STEP``.
- :func:`moving_shortfall`, the collision guard too: the braking sweep in space-time against
  moving discs, the robot at time t against each disc's predicted place at time t.

Straight on, the first two are one computation, :func:`line_contact`. A point the disc already
overlaps counts in both only while the motion approaches it.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from zenav.local.fields import FloatArray


@numba.njit(cache=True)
def line_contact(ahead: float, side: float, radius: float) -> float:
    """How far a disc of ``radius`` drives straight on before it touches a point ``ahead`` of its
    centre along its heading and ``side`` off it: 0 when the disc already overlaps a point ahead
    of its centre, ``inf`` when the point is off its track or not ahead."""
    if ahead <= 0.0 or abs(side) >= radius:
        return np.inf
    return max(ahead - math.sqrt(radius * radius - side * side), 0.0)


ARC_STEP = 0.05
"""Sampling step (m) of :func:`free_distance_ahead` along an arc."""


@numba.njit(cache=True)
def _source(
    points: FloatArray, centres: FloatArray, radii: FloatArray, radius: float, i: int
) -> tuple[float, float, float]:
    """Obstacle ``i`` of the points followed by the discs: its centre and the contact distance
    for a disc of ``radius``."""
    n = points.shape[0]
    if i < n:
        return points[i, 0], points[i, 1], radius
    return centres[i - n, 0], centres[i - n, 1], radius + radii[i - n]


@numba.njit(cache=True)
def free_distance_ahead(
    points: FloatArray,
    x: float,
    y: float,
    yaw: float,
    radius: float,
    centres: FloatArray,
    radii: FloatArray,
    curvature: float = 0.0,
    limit: float = np.inf,
) -> float:
    """How far a disc of ``radius`` at ``(x, y)`` can move along ``yaw`` before touching a point
    or a disc ``(centres, radii)``: 0 when one is already inside it ahead, ``inf`` when none.

    With a ``curvature`` (1/m, counter-clockwise positive) the disc follows that arc instead,
    sampled every ``ARC_STEP`` up to ``limit``: a point it already touches blocks it only while
    it comes nearer. The result is then at most ``limit``.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    n_points = points.shape[0]
    if curvature == 0.0:
        best = np.inf
        for i in range(n_points + centres.shape[0]):
            px, py, reach = _source(points, centres, radii, radius, i)
            ahead = (px - x) * c + (py - y) * s
            side = -(px - x) * s + (py - y) * c
            best = min(best, line_contact(ahead, side, reach))
        return best
    near = np.empty(n_points + centres.shape[0], dtype=np.int64)
    start = np.empty(near.shape[0])
    m = 0
    for i in range(near.shape[0]):  # the arc stays within ``limit`` of its start: skip the rest
        px, py, reach = _source(points, centres, radii, radius, i)
        bound = limit + reach + 1e-6
        if (px - x) ** 2 + (py - y) ** 2 <= bound * bound:
            near[m], start[m] = i, math.hypot(px - x, py - y)
            m += 1
    arc = 0.0
    while arc < limit:
        arc = min(arc + ARC_STEP, limit)
        heading = yaw + curvature * arc
        qx = x + (math.sin(heading) - s) / curvature
        qy = y - (math.cos(heading) - c) / curvature
        for j in range(m):
            px, py, reach = _source(points, centres, radii, radius, near[j])
            d = math.hypot(px - qx, py - qy)
            if d < reach and d < start[j]:
                return max(arc - ARC_STEP, 0.0)
    return limit


MIN_YAW_RATE = 1e-6
"""Yaw rates below this (rad/s) are predicted as this one: a huge-radius arc, i.e. a line."""


LINE_RADIUS = 1e3
"""Arcs of a larger turning radius (m) are treated as straight lines in contact tests."""


@numba.njit(cache=True)
def _arc_contact(qx: float, qy: float, turn: float, sweep: float, radius: float) -> float:
    """Arc length a disc on the circle of signed radius ``turn`` about ``(0, turn)``, starting at
    the origin and turning through ``sweep`` (signed, rad), travels before touching q."""
    cx, cy = 0.0, turn
    big = abs(turn)
    d = math.hypot(qx - cx, qy - cy)
    if d == 0.0:
        return np.inf if big > radius else 0.0
    cos_half = (big * big + d * d - radius * radius) / (2.0 * big * d)
    if cos_half >= 1.0:
        return np.inf
    if cos_half <= -1.0:
        return 0.0  # the whole circle is within reach of q
    half = math.acos(cos_half)
    start = -0.5 * math.pi if turn > 0.0 else 0.5 * math.pi  # the robot's angle about the centre
    direction = 1.0 if sweep > 0.0 else -1.0
    offset = (direction * (math.atan2(qy - cy, qx - cx) - start)) % (2.0 * math.pi)
    if offset <= half or offset >= 2.0 * math.pi - half:  # inside at the start
        return 0.0 if offset <= half else np.inf  # a contact only if turning toward q
    angle = offset - half
    return angle * big if angle <= abs(sweep) else np.inf


@numba.njit(cache=True)
def contact_distance(
    v: FloatArray, omega: FloatArray, length: float, points: FloatArray, radius: float
) -> FloatArray:
    """Fox et al.'s ``dist`` (S,): the arc length the robot disc of ``radius`` travels along the
    curvature ``omega / v`` of each sample, from the origin (heading +x, backward for ``v < 0``),
    before it touches a robot-frame point; inf when it touches none within ``length``.

    ``dist`` belongs to the curvature, not to the speed: a creeping sample toward a wall scores
    as little as a fast one. A turn in place (``v = 0``, ``omega != 0``) touches nothing, and a
    standstill counts as the straight line ahead. A point already inside the disc counts (at
    distance 0) only if the motion approaches it.
    """
    out = np.full(v.shape[0], np.inf)
    for k in range(v.shape[0]):
        if v[k] == 0.0 and omega[k] != 0.0:
            continue
        straight = abs(omega[k]) < MIN_YAW_RATE or abs(v[k] / omega[k]) > LINE_RADIUS
        sign = -1.0 if v[k] < 0.0 else 1.0
        best = np.inf
        for i in range(points.shape[0]):
            if straight:
                d = line_contact(sign * points[i, 0], points[i, 1], radius)
            else:
                turn = v[k] / omega[k]
                sweep = math.copysign(length / abs(turn), omega[k])
                d = _arc_contact(points[i, 0], points[i, 1], turn, sweep, radius)
            best = min(best, d)
        out[k] = best if best <= length else np.inf
    return out


SWEEP_STEP = 0.02
"""Sampling step (m) along the guarded arc."""


@numba.njit(cache=True)
def arc_point(
    pose: tuple[float, float, float], sign: float, curvature: float, s: float
) -> tuple[float, float]:
    """Where the robot centre is after driving ``s`` metres (backward when ``sign < 0``) on the
    arc of ``curvature`` from ``pose``."""
    x, y, yaw = pose
    if abs(curvature) * s < 1e-9:
        return x + sign * s * math.cos(yaw), y + sign * s * math.sin(yaw)
    heading = yaw + curvature * s  # the yaw turns by curvature per metre driven, either way
    qx = x + sign * (math.sin(heading) - math.sin(yaw)) / curvature
    qy = y - sign * (math.cos(heading) - math.cos(yaw)) / curvature
    return qx, qy


@numba.njit(cache=True)
def sweep_gap(
    points: FloatArray,
    sizes: FloatArray,
    pose: tuple[float, float, float],
    command: tuple[float, float],
    travel: float,
    radius: float,
    bound: float = 1.0,
) -> tuple[float, float]:
    """The disc's gap (surface to surface) now, and its smallest over the arc of
    ``command = (v, omega)`` (its curvature; backward when ``v < 0``) for ``travel`` metres, to
    the discs ``(points, sizes)`` (scan points: size 0) that can come within ``bound`` of it (the
    others' gap stays above that)."""
    x, y, _ = pose
    reach = travel + radius + bound
    near = np.empty(points.shape[0], dtype=np.int64)
    m = 0
    now = np.inf
    for i in range(points.shape[0]):
        d = math.hypot(points[i, 0] - x, points[i, 1] - y) - sizes[i]
        now = min(now, d - radius)
        if d <= reach:
            near[m] = i
            m += 1
    if travel <= 0.0 or m == 0:
        return now, now
    sign = 1.0 if command[0] >= 0.0 else -1.0
    curvature = command[1] / abs(command[0])
    smallest = now
    n = max(1, math.ceil(travel / SWEEP_STEP))
    for k in range(1, n + 1):
        qx, qy = arc_point(pose, sign, curvature, travel * k / n)
        for j in range(m):
            i = near[j]
            d = math.hypot(points[i, 0] - qx, points[i, 1] - qy) - sizes[i]
            smallest = min(smallest, d - radius)
    return now, smallest


@numba.njit(cache=True)
def braking_travel(speed: float, period: float, accel: float) -> float:
    """How far the robot drives holding ``speed`` for ``period`` and then braking at ``accel``
    (continuously: no shorter than braking by ``accel * period`` at each period's start)."""
    return abs(speed) * period + speed * speed / (2.0 * accel)


@numba.njit(cache=True)
def braking_decel(v: float, omega: float, accel: float, yaw_accel: float) -> float:
    """The deceleration (m/s^2) at which a robot driving ``(v, omega)`` brakes along its arc:
    ``accel``, unless its yaw rate cannot slow down in proportion at ``yaw_accel`` (an arc
    tighter than ``yaw_accel / accel``), then as fast as the yaw rate can."""
    if abs(omega) * accel <= abs(v) * yaw_accel:
        return accel
    return yaw_accel * abs(v) / abs(omega)


SWEEP_TIME = 0.01
"""Longest sampling step (s) of :func:`moving_shortfall`; a whole number of them make a period."""
REST_SPEED = 1e-9
"""Speeds up to this (m/s) are rest: what braking by repeated subtraction leaves of a speed."""


@numba.njit(cache=True)
def _turned(turn: float, speed: float, tau: float) -> float:
    """How far off its straight line a walker at ``speed`` may be ``tau`` seconds on, turning
    with up to ``turn`` of lateral acceleration: ``turn tau^2 / 2``, at most twice its walk."""
    return min(0.5 * turn * tau * tau, 2.0 * speed * tau)


@numba.njit(cache=True)
def moving_shortfall(
    pose: tuple[float, float, float],
    command: tuple[float, float],
    decel: float,
    period: float,
    radius: float,
    tracked: tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray],
    age: float,
    margin: tuple[float, float, float, float, float],
    sweep_time: float = SWEEP_TIME,
) -> float:
    """How far the robot disc of ``radius``, holding ``command = (v, omega)`` for ``period`` and
    then braking on its arc (its speed falling by ``decel * period`` at each period's start, as
    a base follows a cmd_vel stream), comes inside the predicted discs ``tracked = (centres,
    velocities, radii, velocity_stds, paces)`` while it moves (<= 0: it keeps out of them).

    Space-time, not swept regions: at each instant t, the robot's place on its arc against
    each disc's constant-velocity place at t, ``age + t`` seconds after it was seen, grown by
    ``margin = (gap, growth, sigmas, restart, turn)``: ``gap + spread tau + min(turn tau^2 / 2,
    2 |velocity| tau)`` at ``tau = age + t``, the disc's spread ``growth + sigmas velocity_std +
    restart max(|pace| - |velocity|, 0)`` (m/s): a track slower now than its pace (paused, or
    turning back) may resume it, any way; and a walking one may turn off its line with up to
    ``turn`` (m/s^2) of lateral acceleration, never farther than it walks.
    From the instant it stands still, nothing is required. Sampled every ``sweep_time`` or
    less, a whole number of samples per period (so a command's samples are its braking
    continuation's too), each held to the margin of the next instant plus half of what robot and
    disc can close in by in between: the check is exact, not sampled, for a disc moving as
    predicted (a coarser ``sweep_time`` only makes it stricter). A disc too far to come within
    its margin over the whole sweep is not sampled.
    """
    centres, velocities, radii, stds, paces = tracked
    speed = abs(command[0])
    if speed == 0.0 or centres.shape[0] == 0:
        return -np.inf
    sign = 1.0 if command[0] > 0.0 else -1.0
    curvature = command[1] / speed
    n = max(1, math.ceil(period / sweep_time - 1e-9))
    step = period / n
    gap, growth, sigmas, restart, turn = margin
    spread = np.empty(centres.shape[0])
    for i in range(centres.shape[0]):
        slowed = math.hypot(paces[i, 0], paces[i, 1]) - math.hypot(
            velocities[i, 0], velocities[i, 1]
        )
        spread[i] = growth + sigmas * stds[i] + restart * max(slowed, 0.0)
    duration = period + speed / decel + step  # it stands by then
    reach = braking_travel(speed, period, decel)
    near = np.empty(centres.shape[0], dtype=np.int64)
    m = 0
    for i in range(centres.shape[0]):
        fast = math.hypot(velocities[i, 0], velocities[i, 1])
        farthest = gap + spread[i] * (age + duration) + (speed + fast) * step
        farthest += _turned(turn, fast, age + duration)
        now = math.hypot(centres[i, 0] - pose[0], centres[i, 1] - pose[1]) - radius - radii[i]
        if now - reach - fast * (age + duration) <= farthest:
            near[m] = i
            m += 1
    worst = -np.inf
    travelled = 0.0  # arc length at the start of the period
    k = 0
    while True:
        v = speed - k * decel * period
        samples = n if v > REST_SPEED else 1  # at rest: the instant it stops, the last one
        for j in range(samples):
            t = k * period + j * step
            qx, qy = arc_point(pose, sign, curvature, travelled + v * j * step)
            for j_near in range(m):
                i = near[j_near]
                tau = age + t
                ux, uy = velocities[i, 0], velocities[i, 1]
                ox, oy = centres[i, 0] + ux * tau, centres[i, 1] + uy * tau
                fast = math.hypot(ux, uy)
                closing = 0.5 * (speed + fast) * step
                need = gap + spread[i] * (tau + step) + _turned(turn, fast, tau + step) + closing
                worst = max(worst, need - (math.hypot(qx - ox, qy - oy) - radius - radii[i]))
        if samples == 1:
            return worst
        travelled += v * period
        k += 1
