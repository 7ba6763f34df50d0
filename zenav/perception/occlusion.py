"""Occlusion edges: where a walker the scan cannot see may stand, next to space it does see.

A blind corner hides whoever walks toward it from the other side: the tracker knows of them only
once they step round it, too near for a robot at speed to stop. Where two neighbouring beams'
ranges jump by more than a walker's width and the nearer one ended on the static map (a wall's
end, a doorway's side, a shelf), the space behind the near one is a *scan shadow*. Its *phantom
walker* is the disc of ``radius`` nearest to the robot that the scan did not see into: tangent
to the far beam's ray on the shadow's side, no nearer than the near return, and standing in free
map space (clearance at least ``radius``). Searched every ``radius / 2`` along the ray up to
``reach``; a shadow too narrow to hold one (behind a thin post, until well beyond it) yields
none. The collision guard then treats each phantom as a walker coming at the robot
(:mod:`zenav.local.guard`), so the robot slows where its way passes a shadow, to a speed it can
stop from before anything emerging at that pace reaches it: passive safety against what it
cannot see, as a careful driver approaches a blind corner.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]

NEIGHBOUR_GAP = 4.0
"""Neighbouring beams further apart than this many mean beam spacings (a scan's edge, beams
lost) bound no shadow."""


@numba.njit(cache=True)
def shadow_walkers(
    bearings: FloatArray,
    ranges: FloatArray,
    solid: BoolArray,
    sensor: tuple[float, float],
    radius: float,
    reach: float,
    clearance: FloatArray,
    origin: tuple[float, float, float],
) -> FloatArray:
    """The phantom walkers' centres (k, 2) of one scan (see the module docstring): its beams from
    ``sensor`` by ascending ``bearings`` (rad) with their ``ranges`` (m), ``solid`` where a beam
    ended on an occluder; ``clearance`` (m) the static map's, its grid at ``origin =
    (x0, y0, resolution)``. Only shadows whose near return lies within ``reach`` of the sensor."""
    n = bearings.shape[0]
    out = np.empty((n, 2))
    k = 0
    if n < 2:
        return out[:0]
    spacing = 2.0 * math.pi / n
    for i in range(n):
        j = (i + 1) % n
        gap = bearings[j] - bearings[i] + (2.0 * math.pi if j == 0 else 0.0)
        if gap <= 0.0 or gap > NEIGHBOUR_GAP * spacing:
            continue
        near, far, side = (i, j, -1) if ranges[i] < ranges[j] else (j, i, 1)
        if not solid[near] or ranges[near] > reach or ranges[far] - ranges[near] < 2.0 * radius:
            continue
        found, cx, cy = _phantom(bearings, ranges, sensor, near, far, side, radius, reach,
                                 clearance, origin)  # fmt: skip
        if found:
            out[k, 0], out[k, 1] = cx, cy
            k += 1
    return out[:k]


@numba.njit(cache=True)
def _phantom(
    bearings: FloatArray,
    ranges: FloatArray,
    sensor: tuple[float, float],
    near: int,
    far: int,
    side: int,
    radius: float,
    reach: float,
    clearance: FloatArray,
    origin: tuple[float, float, float],
) -> tuple[bool, float, float]:
    """The nearest unseen disc on free map space tangent to beam ``far``'s ray on the side of
    beam ``near`` (``side``: -1, lower bearings; 1, higher), if any within ``reach``."""
    ux, uy = math.cos(bearings[far]), math.sin(bearings[far])
    ox, oy = -uy * side * radius, ux * side * radius  # to the centre, off the ray
    end = min(ranges[far] - radius, reach)
    along = ranges[near]
    while along <= end:
        cx, cy = sensor[0] + along * ux + ox, sensor[1] + along * uy + oy
        if _clearance_at(clearance, origin, cx, cy) >= radius and _unseen(
            bearings, ranges, sensor, near, side, cx, cy, radius
        ):
            return True, cx, cy
        along += 0.5 * radius
    return False, 0.0, 0.0


@numba.njit(cache=True)
def _unseen(
    bearings: FloatArray,
    ranges: FloatArray,
    sensor: tuple[float, float],
    near: int,
    side: int,
    cx: float,
    cy: float,
    radius: float,
) -> bool:
    """Whether no beam from ``near`` on round the ``side`` entered the disc at ``(cx, cy)``."""
    n = bearings.shape[0]
    dx, dy = cx - sensor[0], cy - sensor[1]
    distance = math.hypot(dx, dy)
    if distance <= radius:
        return False
    centre = math.atan2(dy, dx)
    half = math.asin(radius / distance)
    index = near
    for _ in range(n):
        offset = bearings[index] - centre
        offset = math.atan2(math.sin(offset), math.cos(offset))
        if abs(offset) > half:
            if offset * side > 0.0:  # past the disc the far way: the beams are done
                return True
        else:
            across = distance * math.sin(abs(offset))
            enters = distance * math.cos(offset) - math.sqrt(max(radius * radius - across**2, 0.0))
            if ranges[index] > enters:
                return False
        index = (index + side) % n
    return True


@numba.njit(cache=True)
def _clearance_at(
    clearance: FloatArray, origin: tuple[float, float, float], x: float, y: float
) -> float:
    """The clearance (m) of the cell holding ``(x, y)``; 0 off the map."""
    x0, y0, resolution = origin
    row, col = math.floor((y - y0) / resolution), math.floor((x - x0) / resolution)
    if 0 <= row < clearance.shape[0] and 0 <= col < clearance.shape[1]:
        return float(clearance[row, col])
    return 0.0
