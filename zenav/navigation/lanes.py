"""Lanes that walkers pace: where a replan's route goes round traffic when a way round exists.

A moving track has walked the stretch of its pace's line that its trail of the last
``lane_memory`` covers, as wide as the walker, and paces it as a lane once the trail has turned
back at both ends. A route that crosses a lane meets the walker there again and again, and a
robot waiting at its edge may wait long; a route round it meets it never. So a replan whose
route crosses lanes asks for a second route with every walked stretch's band as blockers (a way
round one lane through another walker's way is none), and takes it unless it is longer by more
than ``lane_cost`` per lane the first one crosses: a cost on the lanes, not a wall (Nav2's costmaps
know no such layer). A route along a lane (a walker met head-on in a corridor) does not cross
it. Parameters: :class:`~zenav.navigation.params.NavigatorParams`.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from typing import NamedTuple

import numba
import numpy as np
import numpy.typing as npt

from zenav.local.types import TrackedObstacle

FloatArray = npt.NDArray[np.float64]
_NONE = np.empty((0, 2))
CROSS_STEP = 0.05
"""A route is sampled this far apart (m) to tell whether it crosses a lane."""


class Lane(NamedTuple):
    """A stretch ``start -> end`` (m, map frame) that a walker of ``radius`` has walked;
    ``paced`` if it has turned back at both of its ends."""

    start: tuple[float, float]
    end: tuple[float, float]
    radius: float
    paced: bool = True


def walked_lane(
    obstacle: TrackedObstacle, trail: Sequence[tuple[float, float]], turn: float
) -> Lane | None:
    """The stretch ``obstacle`` has walked, from the places of its ``trail`` (oldest first): the
    stretch of its pace's line through its position that the trail's projections span, paced
    once the trail has turned back at both ends, each time by ``turn`` (m); a walker seen to
    turn at one end may walk on at the other as far as it likes. None without a pace."""
    pace = obstacle.pace or obstacle.velocity
    speed = math.hypot(*pace)
    if speed == 0.0:
        return None
    x, y = obstacle.position
    ux, uy = pace[0] / speed, pace[1] / speed
    along = [(px - x) * ux + (py - y) * uy for px, py in trail] + [0.0]
    low, high = min(along), max(along)
    start, end = (x + low * ux, y + low * uy), (x + high * ux, y + high * uy)
    return Lane(start, end, obstacle.radius, _turns(along, turn) >= 2)


def _turns(along: list[float], turn: float) -> int:
    """How often the sequence ``along`` turns back by at least ``turn`` from its farthest."""
    count, heading, farthest = 0, 0.0, along[0]
    for p in along[1:]:
        if heading == 0.0:
            if abs(p - farthest) >= turn:
                heading, farthest = math.copysign(1.0, p - farthest), p
        elif (p - farthest) * heading > 0.0:
            farthest = p
        elif (farthest - p) * heading >= turn:
            count, heading, farthest = count + 1, -heading, p
    return count


def lane_points(lanes: Iterable[Lane], spacing: float, beyond: float = 0.0) -> FloatArray:
    """Points ``spacing`` apart filling each lane's band, as blockers for a replan to go round:
    the walker's width either side of the stretch, and that plus ``beyond`` (m) past its ends
    (a walker turns back where it did give or take its step)."""
    bands = [_NONE]
    for lane in lanes:
        a, b = np.asarray(lane.start), np.asarray(lane.end)
        length = float(np.hypot(*(b - a)))
        u = (b - a) / length if length > 0.0 else np.array([1.0, 0.0])
        normal = np.array([-u[1], u[0]])
        reach = lane.radius + beyond
        along = np.arange(-reach, length + reach + spacing / 2, spacing)
        across = np.arange(-lane.radius, lane.radius + spacing / 2, spacing)
        s, t = np.meshgrid(along, across, indexing="ij")
        bands.append(a + s.reshape(-1, 1) * u + t.reshape(-1, 1) * normal)
    return np.vstack(bands)


def lanes_crossed(path: FloatArray, lanes: Iterable[Lane], clearance: float) -> int:
    """How many of the paced ``lanes`` the polyline ``path`` crosses: sampled ``CROSS_STEP``
    apart, it comes nearer than ``clearance`` (the robot's radius) to the walker's band, and
    goes farther across the lane there than along it.
    A route that runs along a lane (a walker pacing a corridor, met head-on) does not cross it:
    going round it would only squeeze past beside it."""
    paced = [lane for lane in lanes if lane.paced]
    if len(path) == 0 or not paced:
        return 0
    ends = np.array([(*lane.start, *lane.end) for lane in paced], dtype=np.float64)
    radii = np.array([lane.radius for lane in paced], dtype=np.float64)
    return int(_lanes_crossed(np.ascontiguousarray(path, dtype=np.float64), ends, radii,
                              clearance, CROSS_STEP))  # fmt: skip


@numba.njit(cache=True)
def _lanes_crossed(
    path: FloatArray, ends: FloatArray, radii: FloatArray, clearance: float, spacing: float
) -> int:
    """The kernel of :func:`lanes_crossed`: lane ``k`` from ``ends[k, :2]`` to ``ends[k, 2:]``.
    Each segment is sampled at its end and at most ``spacing`` apart before it (the path's first
    vertex once), and skipped where its box keeps off the lane's grown box."""
    count = 0
    for k in range(ends.shape[0]):
        ax, ay, bx, by = ends[k, 0], ends[k, 1], ends[k, 2], ends[k, 3]
        length = math.hypot(bx - ax, by - ay)
        ux, uy = ((bx - ax) / length, (by - ay) / length) if length > 0.0 else (1.0, 0.0)
        reach = radii[k] + clearance
        low_x, high_x = min(ax, bx) - reach, max(ax, bx) + reach
        low_y, high_y = min(ay, by) - reach, max(ay, by) + reach
        inside = False
        along_min, along_max = math.inf, -math.inf
        across_min, across_max = math.inf, -math.inf
        for i in range(-1, path.shape[0] - 1):
            if i < 0:  # the first vertex
                px, py, sx, sy, samples = path[0, 0], path[0, 1], 0.0, 0.0, 1
            else:
                px, py = path[i, 0], path[i, 1]
                sx, sy = path[i + 1, 0] - px, path[i + 1, 1] - py
                if (min(px, px + sx) > high_x or max(px, px + sx) < low_x
                        or min(py, py + sy) > high_y or max(py, py + sy) < low_y):  # fmt: skip
                    continue
                samples = max(1, math.ceil(math.hypot(sx, sy) / spacing))
            for j in range(1, samples + 1):
                t = j / samples if i >= 0 else 0.0
                dx, dy = px + t * sx - ax, py + t * sy - ay
                along, across = dx * ux + dy * uy, dx * -uy + dy * ux
                gap = math.hypot(along - min(max(along, 0.0), length), across)
                if gap < reach:
                    inside = True
                    along_min, along_max = min(along_min, along), max(along_max, along)
                    across_min, across_max = min(across_min, across), max(across_max, across)
        if inside and along_max - along_min <= across_max - across_min:
            count += 1
    return count
