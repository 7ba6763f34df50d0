"""Lanes that walkers pace: where a replan's route goes round traffic when a way round exists.

A moving track that has turned back (it has been seen farther along its pace than it is:
``lane_ahead``) paces a lane: the stretch of its pace's line that its trail of the last
``lane_memory`` covers, as wide as the walker. A route that crosses a lane meets the walker there
again and again, and a robot waiting at its edge may wait long; a route round it meets it never.
So a replan whose route crosses lanes asks for a second route with every lane's band as
blockers, and takes it unless it is longer by more than ``lane_cost`` per lane the first one
crosses: a cost on the lanes, not a wall (Nav2's costmaps know no such layer). Parameters:
:class:`~zenav.navigation.params.NavigatorParams`.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import NamedTuple

import numpy as np
import numpy.typing as npt

from zenav.local.types import TrackedObstacle
from zenav.planning.geometry import polyline_gap

FloatArray = npt.NDArray[np.float64]
_NONE = np.empty((0, 2))
CROSS_STEP = 0.05
"""A lane's stretch is sampled this far apart (m) to tell whether a route crosses it."""


class Lane(NamedTuple):
    """A stretch ``start -> end`` (m, map frame) that a walker of ``radius`` paces."""

    start: tuple[float, float]
    end: tuple[float, float]
    radius: float


def pacing_lane(
    obstacle: TrackedObstacle, trail: Iterable[tuple[float, float]], turn: float
) -> Lane | None:
    """The lane ``obstacle`` paces, from the places of its ``trail``: the stretch of its pace's
    line through its position that the trail's projections span. None unless it has turned
    back (``lane_ahead`` at least ``turn``)."""
    pace = obstacle.pace or obstacle.velocity
    speed = math.hypot(*pace)
    if obstacle.lane_ahead < turn or speed == 0.0:
        return None
    x, y = obstacle.position
    ux, uy = pace[0] / speed, pace[1] / speed
    along = [(px - x) * ux + (py - y) * uy for px, py in trail]
    low, high = min(along, default=0.0), max(along, default=0.0)
    start = (x + min(low, 0.0) * ux, y + min(low, 0.0) * uy)
    end = (x + max(high, 0.0) * ux, y + max(high, 0.0) * uy)
    return Lane(start, end, obstacle.radius)


def lane_points(lanes: Iterable[Lane], spacing: float) -> FloatArray:
    """Points ``spacing`` apart filling each lane's band: the walker's width either side of the
    stretch and beyond its ends, as blockers for a replan to go round."""
    bands = [_NONE]
    for lane in lanes:
        a, b = np.asarray(lane.start), np.asarray(lane.end)
        length = float(np.hypot(*(b - a)))
        u = (b - a) / length if length > 0.0 else np.array([1.0, 0.0])
        normal = np.array([-u[1], u[0]])
        along = np.arange(-lane.radius, length + lane.radius + spacing / 2, spacing)
        across = np.arange(-lane.radius, lane.radius + spacing / 2, spacing)
        s, t = np.meshgrid(along, across, indexing="ij")
        bands.append(a + s.reshape(-1, 1) * u + t.reshape(-1, 1) * normal)
    return np.vstack(bands)


def lanes_crossed(path: FloatArray, lanes: Iterable[Lane], clearance: float) -> int:
    """How many ``lanes`` the polyline ``path`` comes nearer than ``clearance`` (the robot's
    radius) to the walker's band (the stretch sampled :data:`CROSS_STEP` apart: a path across
    it passes within half of that of a sample)."""
    if len(path) == 0:
        return 0
    count = 0
    for lane in lanes:
        a, b = np.asarray(lane.start), np.asarray(lane.end)
        n = max(2, math.ceil(float(np.hypot(*(b - a))) / CROSS_STEP) + 1)
        stretch = a + np.linspace(0.0, 1.0, n)[:, None] * (b - a)
        count += polyline_gap(stretch, path) < lane.radius + clearance
    return count
