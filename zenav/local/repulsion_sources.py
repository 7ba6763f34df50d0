"""The map-aware obstacle model's repulsion sources: which points repel, and within which
radius (paper Eq. 10-16 and 19 take one ``r`` for all; here each obstacle has its own).

With the paper's gains anything within about 1 m of the robot out-pushes the attraction (Khatib's
repulsion grows as 1/rho^2), so with ``r = 3`` a 1 m door turns the robot back, an aisle between
desks makes it zig-zag and a person walking 1 m beside it blocks a 3 m corridor. So:

- Obstacles the static map explains (its walls) repel within ``map_influence`` only: the global
  route already keeps clear of them, so they are a safety band.
- Any other obstacle (unmapped scan points, tracked obstacles) repels within ``min(r,
  obstacle_band + time_headway * c)``, ``c`` the speed at which the robot closes in on it
  (relative velocity toward it, >= 0): what the robot is about to run into is felt early, what
  it passes or leaves behind only up close.
- A tracked obstacle also repels (Eq. 14-16, within ``obstacle_band``) from the nearest point of
  the lane it sweeps within ``prediction_horizon`` at constant velocity: a robot ahead of it in
  its lane is pushed sideways out of the lane (toward the goal's side) instead of fleeing along
  it, and one about to cross the lane waits for it to pass. Its velocity repulsion (Eq. 25) keeps
  the current position and the closing-speed radius.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np
import numpy.typing as npt

from zenav.local.clusters import cluster_representatives
from zenav.local.fields import FloatArray


class StaticModel(NamedTuple):
    """How :func:`static_sources` turns static points into sources (lengths in m, times in s).

    - ``cluster_gap``, ``bearing_bin``, ``local_min_window``: the clustering
      (:func:`~zenav.local.clusters.cluster_representatives`).
    - ``reach``: points farther from the robot centre do not repel (``r`` plus the body radius).
    - ``wall_reach``: the map's walls within this repel (``map_influence`` plus the body radius).
    - ``map_influence``: the walls' influence radius.
    - ``obstacle_band``: other obstacles' influence radius at rest.
    - ``time_headway``: that radius grows by the closing speed times this.
    - ``r``: and stays within the paper's influence radius.
    """

    cluster_gap: float
    bearing_bin: float
    local_min_window: float
    reach: float
    wall_reach: float
    map_influence: float
    obstacle_band: float
    time_headway: float
    r: float


class LaneModel(NamedTuple):
    """How :func:`lane_sources` turns tracked obstacles into sources (lengths in m, times in s).

    - ``body``: the robot's radius plus its safety margin.
    - ``obstacle_band``, ``time_headway``, ``r``: the closing-speed influence radius, as in
      :class:`StaticModel`.
    - ``prediction_horizon``: the lanes reach this far ahead at constant velocity.
    """

    body: float
    obstacle_band: float
    time_headway: float
    r: float
    prediction_horizon: float


@numba.njit(cache=True)
def _map_cells(
    mask: npt.NDArray[np.bool_], x0: float, y0: float, res: float, x: float, y: float, reach: float
) -> FloatArray:
    """Centres (n, 2) of the ``mask`` cells within ``reach`` of ``(x, y)``."""
    r0 = max(math.floor((y - reach - y0) / res), 0)
    r1 = min(math.floor((y + reach - y0) / res) + 1, mask.shape[0])
    c0 = max(math.floor((x - reach - x0) / res), 0)
    c1 = min(math.floor((x + reach - x0) / res) + 1, mask.shape[1])
    out = np.empty((max(r1 - r0, 0) * max(c1 - c0, 0), 2))
    n = 0
    for r in range(r0, r1):
        cy = y0 + (r + 0.5) * res
        for c in range(c0, c1):
            if not mask[r, c]:
                continue
            cx = x0 + (c + 0.5) * res
            if (cx - x) ** 2 + (cy - y) ** 2 <= reach * reach:
                out[n, 0], out[n, 1] = cx, cy
                n += 1
    return out[:n]


@numba.njit(cache=True)
def closing_influence(
    x: float,
    y: float,
    vx: float,
    vy: float,
    points: FloatArray,
    velocities: FloatArray,
    band: float,
    headway: float,
    cap: float,
) -> FloatArray:
    """Per-obstacle influence radius ``min(cap, band + headway * c)`` (n,), ``c`` the closing
    speed: the relative velocity ``v - v_obs`` along robot -> obstacle, or 0 when receding."""
    out = np.empty(points.shape[0])
    for i in range(points.shape[0]):
        dx, dy = points[i, 0] - x, points[i, 1] - y
        d = math.sqrt(dx * dx + dy * dy)
        closing = 0.0
        if d > 0.0:
            closing = ((vx - velocities[i, 0]) * dx + (vy - velocities[i, 1]) * dy) / d
        out[i] = min(cap, band + headway * max(closing, 0.0))
    return out


@numba.njit(cache=True)
def lane_points(
    x: float,
    y: float,
    gx: float,
    gy: float,
    centres: FloatArray,
    velocities: FloatArray,
    horizon: float,
) -> FloatArray:
    """For each obstacle, the point of its lane nearest to the robot (k, 2): the segment from
    where it is to where it will be after ``horizon`` at constant velocity, as the source of a
    repulsion out of the lane.

    A robot (nearly) on the lane's centre line gets a source just across the line from it, on
    the side away from the goal, so that the push out of the lane is sideways, toward the goal's
    side, rather than along the lane.
    """
    out = centres.copy()
    for i in range(centres.shape[0]):
        px, py = centres[i, 0], centres[i, 1]
        speed = math.hypot(velocities[i, 0], velocities[i, 1])
        if speed == 0.0:
            continue
        ux, uy = velocities[i, 0] / speed, velocities[i, 1] / speed
        s = min(max((x - px) * ux + (y - py) * uy, 0.0), speed * horizon)
        qx, qy = px + s * ux, py + s * uy
        if math.hypot(x - qx, y - qy) < 1e-3:
            nx, ny = -uy, ux  # a normal of the lane, toward the goal's side
            if nx * (gx - x) + ny * (gy - y) < 0.0:
                nx, ny = -nx, -ny
            qx, qy = x - 1e-3 * nx, y - 1e-3 * ny
        out[i, 0], out[i, 1] = qx, qy
    return out


@numba.njit(cache=True)
def static_sources(
    points: FloatArray,
    n_mapped: int,
    mask: npt.NDArray[np.bool_],
    origin: tuple[float, float, float],
    x: float,
    y: float,
    vx: float,
    vy: float,
    model: StaticModel,
) -> tuple[FloatArray, FloatArray]:
    """The representative static obstacle points and their influence radii, walls (the
    ``n_mapped`` points the map explains and the ``mask`` cells within ``wall_reach``, ``origin =
    (x0, y0, resolution)``) first."""
    cells = _map_cells(mask, origin[0], origin[1], origin[2], x, y, model.wall_reach)
    seen = np.concatenate((points[:n_mapped], cells))
    gap, bearing_bin, window = model.cluster_gap, model.bearing_bin, model.local_min_window
    walls = cluster_representatives(seen, x, y, gap, bearing_bin, window, model.wall_reach)
    others = cluster_representatives(points[n_mapped:], x, y, gap, bearing_bin, window, model.reach)
    band, headway, still = model.obstacle_band, model.time_headway, np.zeros_like(others)
    influence = closing_influence(x, y, vx, vy, others, still, band, headway, model.r)
    radii = np.concatenate((np.full(walls.shape[0], model.map_influence), influence))
    return np.concatenate((walls, others)), radii


@numba.njit(cache=True)
def lane_sources(
    x: float,
    y: float,
    vx: float,
    vy: float,
    gx: float,
    gy: float,
    centres: FloatArray,
    velocities: FloatArray,
    radii: FloatArray,
    model: LaneModel,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """The tracked obstacles' repulsion sources (centres, then their lanes' nearest points),
    their radii plus ``body``, field influence radii, and the closing-speed influence radii of
    their velocity term."""
    band, headway, r = model.obstacle_band, model.time_headway, model.r
    radius = radii + model.body
    closing = closing_influence(x, y, vx, vy, centres, velocities, band, headway, r)
    lanes = lane_points(x, y, gx, gy, centres, velocities, model.prediction_horizon)
    lane_influence = np.full(radii.shape[0], min(r, band))
    points = np.concatenate((centres, lanes))
    influence = np.concatenate((closing, lane_influence))
    return points, np.concatenate((radius, radius)), influence, closing
