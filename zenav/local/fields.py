"""Potential-field forces: Khatib's APF, Ge & Cui's repulsion (Eq. 13-16), dynamic field (17-25).

Every force is the negative gradient of a potential (Eq. 9, 12), summed over obstacles (Eq. 11-12).
Positions and velocities are map-frame ``(2,)`` arrays; obstacles are ``(n, 2)`` points. The
distance to an obstacle is its surface distance ``rho = |x - q| - radius`` (``radius`` = robot
radius, plus the obstacle's own radius for a tracked obstacle), clamped to ``rho_min > 0`` so that a
robot touching an obstacle gets a large, finite push. ``r`` is the influence radius: obstacles with
``rho > r`` exert no force. Force units are arbitrary; only directions and relative sizes matter.

Deviation from the paper: the goal-distance saturation ``d_star`` (Choset et al., *Principles of
Robot Motion*, Sec. 4.1). Every goal-distance term is evaluated with ``min(rho_g, d_star)`` in
place of ``rho_g``: the attraction of Eq. 9 / 17 is conic beyond ``d_star`` (constant magnitude, the
potential continues linearly) and Ge & Cui's factor of Eq. 13-16 becomes ``min(rho_g,
d_star)^p``, with ``F_rep2`` taken at ``d_star`` too. Beyond ``d_star`` the field is thus exactly
the paper's field for a virtual goal ``d_star`` ahead on the line to the real one (a carrot), so a
sub-goal 10 m away neither pulls harder nor multiplies the repulsion by 100. With the default
``d_star = inf`` the equations are the paper's, and every force is minus the gradient of its
potential; within ``d_star`` that stays true for any ``d_star``.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
ArrayLike = npt.ArrayLike

RHO_MIN = 1e-3
"""Default clamp (m) on the surface distance ``rho``."""


def _rows(points: ArrayLike) -> FloatArray:
    return np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 2)


def _radii(radius: ArrayLike, n: int) -> FloatArray:
    return np.ascontiguousarray(np.broadcast_to(np.asarray(radius, dtype=np.float64), (n,)))


@numba.njit(cache=True)
def goal_factor(rho_g: float, p: float, d_star: float) -> tuple[float, float]:
    """Ge & Cui's goal-distance factor ``g = rho^p`` and ``g' = p rho^(p-1)`` at
    ``rho = min(rho_g, d_star)`` (Eq. 13-16 for a goal at most ``d_star`` away)."""
    rho = min(rho_g, d_star)
    if rho <= 0.0:
        return 0.0, 0.0
    return rho**p, p * rho ** (p - 1.0)


@numba.njit(cache=True)
def _surface(
    x: float, y: float, px: float, py: float, radius: float, rho_min: float
) -> tuple[float, float, float]:
    """Surface distance of one obstacle and the unit vector obstacle -> robot (0 at its centre)."""
    dx, dy = x - px, y - py
    d = math.sqrt(dx * dx + dy * dy)
    rho = max(d - radius, rho_min)
    if d > 0.0:
        return rho, dx / d, dy / d
    return rho, 0.0, 0.0


@numba.njit(cache=True)
def _geometry(
    x: float, y: float, points: FloatArray, radius: FloatArray, rho_min: float
) -> tuple[FloatArray, FloatArray]:
    """Surface distances (n,) and unit vectors obstacle -> robot (n, 2)."""
    n = points.shape[0]
    rho = np.empty(n)
    away = np.empty((n, 2))
    for i in range(n):
        rho[i], away[i, 0], away[i, 1] = _surface(
            x, y, points[i, 0], points[i, 1], radius[i], rho_min
        )
    return rho, away


def obstacle_geometry(
    position: ArrayLike, points: ArrayLike, radius: ArrayLike = 0.0, rho_min: float = RHO_MIN
) -> tuple[FloatArray, FloatArray]:
    """Surface distances ``rho`` (n,) and unit vectors obstacle -> robot (n, 2) for ``points``."""
    x, y = np.asarray(position, dtype=np.float64)
    xy = _rows(points)
    return _geometry(float(x), float(y), xy, _radii(radius, xy.shape[0]), rho_min)


def _goal_distance(position: ArrayLike, goal: ArrayLike) -> tuple[FloatArray, float]:
    to_goal = np.asarray(goal, dtype=np.float64) - np.asarray(position, dtype=np.float64)
    return to_goal, math.hypot(float(to_goal[0]), float(to_goal[1]))


def attractive_potential(
    position: ArrayLike, goal: ArrayLike, k_att: float, p: float = 2.0, d_star: float = math.inf
) -> float:
    """``U_att = 1/2 k_att rho_g^p`` within ``d_star`` (Khatib for p = 2; Eq. 17's position term).

    Beyond ``d_star`` it continues linearly with the slope it has at ``d_star`` (the conic well).
    """
    _, rho_g = _goal_distance(position, goal)
    if rho_g <= d_star:
        return 0.5 * k_att * rho_g**p
    return 0.5 * k_att * d_star**p + 0.5 * p * k_att * d_star ** (p - 1.0) * (rho_g - d_star)


@numba.njit(cache=True)
def attraction(
    x: float, y: float, gx: float, gy: float, k_att: float, p: float, d_star: float
) -> tuple[float, float]:
    """The kernel of :func:`attractive_force`, on scalars."""
    tx, ty = gx - x, gy - y
    rho_g = math.sqrt(tx * tx + ty * ty)
    if rho_g == 0.0:
        return 0.0, 0.0
    magnitude = 0.5 * p * k_att * min(rho_g, d_star) ** (p - 1.0) / rho_g
    return magnitude * tx, magnitude * ty


def attractive_force(
    position: ArrayLike, goal: ArrayLike, k_att: float, p: float = 2.0, d_star: float = math.inf
) -> FloatArray:
    """``F_att = p/2 k_att min(rho_g, d_star)^(p-1)`` along robot -> goal (Eq. 18's position term).

    For p = 2 and ``d_star = inf`` this is Khatib's ``k_att (goal - x)``.
    """
    x, y = np.asarray(position, dtype=np.float64)
    gx, gy = np.asarray(goal, dtype=np.float64)
    return np.array(attraction(float(x), float(y), float(gx), float(gy), k_att, p, d_star))


def khatib_repulsive_potential(
    position: ArrayLike,
    points: ArrayLike,
    k_rep: float,
    r: float,
    radius: ArrayLike = 0.0,
    rho_min: float = RHO_MIN,
) -> float:
    """Khatib's ``U_rep = 1/2 k_rep (1/rho - 1/r)^2`` for rho <= r, else 0, summed (Eq. 11)."""
    rho, _ = obstacle_geometry(position, points, radius, rho_min)
    inside = rho <= r
    return float(np.sum(0.5 * k_rep * (1.0 / rho[inside] - 1.0 / r) ** 2))


@numba.njit(cache=True)
def _repulsion(
    x: float,
    y: float,
    points: FloatArray,
    radius: FloatArray,
    influence: FloatArray,
    gx: float,
    gy: float,
    k_rep: float,
    p: float,
    d_star: float,
    rho_min: float,
    improved: bool,
    rep1: FloatArray,
    rep2: FloatArray,
) -> tuple[float, float]:
    """The summed repulsion of :func:`repulsion_components`; when ``rep1`` and ``rep2`` have a
    row per obstacle (zero-filled), each obstacle's ``F_rep1`` and ``F_rep2`` are stored there."""
    store = rep1.shape[0] > 0
    tx, ty = gx - x, gy - y
    rho_g = math.sqrt(tx * tx + ty * ty)
    factor, slope = goal_factor(rho_g, p, d_star) if improved else (1.0, 0.0)
    ux, uy = (tx / rho_g, ty / rho_g) if rho_g > 0.0 else (0.0, 0.0)
    fx = fy = 0.0
    for i in range(points.shape[0]):
        rho, ax, ay = _surface(x, y, points[i, 0], points[i, 1], radius[i], rho_min)
        if rho > influence[i]:
            continue
        excess = 1.0 / rho - 1.0 / influence[i]
        m1 = k_rep * excess * factor / (rho * rho)
        m2 = 0.5 * k_rep * excess * excess * slope
        r1x, r1y, r2x, r2y = m1 * ax, m1 * ay, m2 * ux, m2 * uy
        fx += r1x + r2x
        fy += r1y + r2y
        if store:
            rep1[i, 0], rep1[i, 1], rep2[i, 0], rep2[i, 1] = r1x, r1y, r2x, r2y
    return fx, fy


@numba.njit(cache=True)
def repulsion_components(
    x: float,
    y: float,
    points: FloatArray,
    radius: FloatArray,
    influence: FloatArray,
    gx: float,
    gy: float,
    k_rep: float,
    p: float,
    d_star: float,
    rho_min: float,
    improved: bool,
) -> tuple[FloatArray, FloatArray]:
    """Per-obstacle ``F_rep1`` and ``F_rep2`` (n, 2) of Eq. 15-16, or Khatib's force (and zeros).

    ``influence`` is each obstacle's influence radius r. Khatib: ``k_rep (1/rho - 1/r) / rho^2``
    along obstacle -> robot. Improved: that times the goal factor ``g = min(rho_g, d_star)^p``
    (``F_rep1``), and ``1/2 k_rep (1/rho - 1/r)^2 g'`` along robot -> goal (``F_rep2``,
    ``g' = p min(rho_g, d_star)^(p-1)``).
    """
    n = points.shape[0]
    rep1, rep2 = np.zeros((n, 2)), np.zeros((n, 2))
    _repulsion(
        x, y, points, radius, influence, gx, gy, k_rep, p, d_star, rho_min, improved, rep1, rep2
    )
    return rep1, rep2


@numba.njit(cache=True)
def repulsion_total(
    x: float,
    y: float,
    points: FloatArray,
    radius: FloatArray,
    influence: FloatArray,
    gx: float,
    gy: float,
    k_rep: float,
    p: float,
    d_star: float,
    rho_min: float,
    improved: bool,
) -> tuple[float, float]:
    """The sum over obstacles of :func:`repulsion_components` (Eq. 12), without per-obstacle
    arrays: the local planner's hot path."""
    none = np.zeros((0, 2))
    return _repulsion(
        x, y, points, radius, influence, gx, gy, k_rep, p, d_star, rho_min, improved, none, none
    )


def khatib_repulsive_force(
    position: ArrayLike,
    points: ArrayLike,
    k_rep: float,
    r: float,
    radius: ArrayLike = 0.0,
    rho_min: float = RHO_MIN,
) -> FloatArray:
    """Khatib's ``F_rep = k_rep (1/rho - 1/r) / rho^2`` along obstacle -> robot, summed (Eq. 12).

    This is the correct form of the garbled Eq. 10.
    """
    x, y = np.asarray(position, dtype=np.float64)
    xy = _rows(points)
    n = xy.shape[0]
    radii, influence = _radii(radius, n), np.full(n, r)
    rep, _ = repulsion_components(
        float(x),
        float(y),
        xy,
        radii,
        influence,
        gx=0.0,
        gy=0.0,
        k_rep=k_rep,
        p=1.0,
        d_star=math.inf,
        rho_min=rho_min,
        improved=False,
    )
    return np.asarray(rep.sum(axis=0))


def improved_repulsive_potential(
    position: ArrayLike,
    points: ArrayLike,
    goal: ArrayLike,
    k_rep: float,
    r: float,
    p: float,
    radius: ArrayLike = 0.0,
    rho_min: float = RHO_MIN,
    d_star: float = math.inf,
) -> float:
    """Ge & Cui's ``U_rep = 1/2 k_rep (1/rho - 1/r)^2 min(rho_g, d_star)^p``, summed (Eq. 13)."""
    _, rho_g = _goal_distance(position, goal)
    return khatib_repulsive_potential(position, points, k_rep, r, radius, rho_min) * (
        min(rho_g, d_star) ** p
    )


def improved_repulsive_components(
    position: ArrayLike,
    points: ArrayLike,
    goal: ArrayLike,
    k_rep: float,
    r: float,
    p: float,
    radius: ArrayLike = 0.0,
    rho_min: float = RHO_MIN,
    d_star: float = math.inf,
) -> tuple[FloatArray, FloatArray]:
    """Per-obstacle ``F_rep1`` (Eq. 15) and ``F_rep2`` (Eq. 16), each ``(n, 2)``.

    ``F_rep1 = k_rep (1/rho - 1/r) rho_g^p / rho^2`` along obstacle -> robot (Eq. 15 prints
    ``m - m_pobs^2`` for ``rho^2``); ``F_rep2 = p/2 k_rep (1/rho - 1/r)^2 rho_g^(p-1)`` along
    robot -> goal. Both vanish beyond ``r`` and as ``rho_g -> 0`` (for p > 1), which makes a goal
    beside an obstacle reachable. Beyond ``d_star`` both use ``rho_g = d_star``.
    """
    x, y = np.asarray(position, dtype=np.float64)
    gx, gy = np.asarray(goal, dtype=np.float64)
    xy = _rows(points)
    n = xy.shape[0]
    radii, influence = _radii(radius, n), np.full(n, r)
    return repulsion_components(
        float(x),
        float(y),
        xy,
        radii,
        influence,
        float(gx),
        float(gy),
        k_rep=k_rep,
        p=p,
        d_star=d_star,
        rho_min=rho_min,
        improved=True,
    )


def improved_repulsive_force(
    position: ArrayLike,
    points: ArrayLike,
    goal: ArrayLike,
    k_rep: float,
    r: float,
    p: float,
    radius: ArrayLike = 0.0,
    rho_min: float = RHO_MIN,
    d_star: float = math.inf,
) -> FloatArray:
    """``F_rep = F_rep1 + F_rep2`` summed over obstacles (Eq. 14, 12)."""
    rep1, rep2 = improved_repulsive_components(
        position, points, goal, k_rep, r, p, radius, rho_min, d_star
    )
    return np.asarray((rep1 + rep2).sum(axis=0))


def velocity_attractive_potential(
    velocity: ArrayLike, goal_velocity: ArrayLike, k_v: float, p: float = 2.0
) -> float:
    """The dynamic attraction's velocity term ``1/2 k_v |v - v_goal|^p`` (Eq. 17, gain k_v)."""
    dv = np.asarray(velocity, dtype=np.float64) - np.asarray(goal_velocity, dtype=np.float64)
    return 0.5 * k_v * math.hypot(float(dv[0]), float(dv[1])) ** p


def velocity_attractive_force(
    velocity: ArrayLike, goal_velocity: ArrayLike, k_v: float, p: float = 2.0
) -> FloatArray:
    """``p/2 k_v |v - v_goal|^(p-1)`` along ``v_goal - v`` (Eq. 18's velocity term).

    It is minus the gradient, with respect to the robot velocity, of Eq. 17's velocity term:
    the attraction toward the goal in velocity space.
    """
    vx, vy = np.asarray(velocity, dtype=np.float64)
    gx, gy = np.asarray(goal_velocity, dtype=np.float64)
    return np.array(attraction(float(vx), float(vy), float(gx), float(gy), k_v, p, math.inf))


@numba.njit(cache=True)
def velocity_repulsion(
    x: float,
    y: float,
    vx: float,
    vy: float,
    positions: FloatArray,
    velocities: FloatArray,
    radius: FloatArray,
    k_rep: float,
    influence: FloatArray,
    rho_min: float,
) -> tuple[float, float, float]:
    """Eq. 19-25 summed: the force ``-k_rep e`` and the potential ``k_rep |v - v_obs|``, over the
    obstacles approached within their influence radius."""
    rho, _ = _geometry(x, y, positions, radius, rho_min)
    fx = fy = potential = 0.0
    for i in range(positions.shape[0]):
        rx, ry = vx - velocities[i, 0], vy - velocities[i, 1]
        toward = rx * (positions[i, 0] - x) + ry * (positions[i, 1] - y)
        if rho[i] > influence[i] or toward <= 0.0:
            continue
        speed = math.sqrt(rx * rx + ry * ry)
        fx -= k_rep * rx / speed
        fy -= k_rep * ry / speed
        potential += k_rep * speed
    return fx, fy, potential


def _velocity_terms(
    position: ArrayLike,
    velocity: ArrayLike,
    obstacle_positions: ArrayLike,
    obstacle_velocities: ArrayLike,
    k_rep: float,
    r: float | FloatArray,
    radius: ArrayLike,
    rho_min: float,
) -> tuple[float, float, float]:
    x, y = np.asarray(position, dtype=np.float64)
    vx, vy = np.asarray(velocity, dtype=np.float64)
    centres = _rows(obstacle_positions)
    n = centres.shape[0]
    velocities, radii, influence = _rows(obstacle_velocities), _radii(radius, n), _radii(r, n)
    return velocity_repulsion(
        float(x),
        float(y),
        float(vx),
        float(vy),
        centres,
        velocities,
        radii,
        k_rep=k_rep,
        influence=influence,
        rho_min=rho_min,
    )


def velocity_repulsive_potential(
    position: ArrayLike,
    velocity: ArrayLike,
    obstacle_positions: ArrayLike,
    obstacle_velocities: ArrayLike,
    k_rep: float,
    r: float,
    radius: ArrayLike = 0.0,
    rho_min: float = RHO_MIN,
) -> float:
    """The velocity repulsion ``k_rep |v - v_obs|`` over approached obstacles inside r (Eq. 19, 21).

    Eq. 21 prints ``k_att (v - v_pobs)^e``; it is read as the potential whose negative velocity
    gradient is Eq. 25's ``-k_rep e``.
    """
    args = (position, velocity, obstacle_positions, obstacle_velocities, k_rep, r, radius, rho_min)
    return _velocity_terms(*args)[2]


def velocity_repulsive_force(
    position: ArrayLike,
    velocity: ArrayLike,
    obstacle_positions: ArrayLike,
    obstacle_velocities: ArrayLike,
    k_rep: float,
    r: float | FloatArray,
    radius: ArrayLike = 0.0,
    rho_min: float = RHO_MIN,
) -> FloatArray:
    """``F_rep(v) = -k_rep e``, e the unit relative velocity ``v - v_obs`` (Eq. 22, 25), summed.

    Present only while the robot approaches the obstacle inside ``r`` (one value, or one per
    obstacle); it vanishes once the robot moves away (Eq. 19's second case read as "moving away").
    """
    args = (position, velocity, obstacle_positions, obstacle_velocities, k_rep, r, radius, rho_min)
    fx, fy, _ = _velocity_terms(*args)
    return np.array([fx, fy])
