"""Passing beside walkers met head-on: the robot keeps to the side of their lanes that the static
map leaves room on, as a pedestrian keeps to one side of a corridor (map-aware obstacle model
only).

Giving way (:mod:`zenav.local.give_way`) is for walkers crossing the robot's course. One coming
head-on down a corridor the paper's dynamic field pushes back, and the robot backs away in front
of it for as long as it walks. So, when giving way does not apply and tracked walkers at least
their band's width ahead (below) pace along the course line (within ``pass_angle`` of it, either
way), one of them toward the robot:

1. *the band*: each such walker's width about its line, grown by the robot's radius and
   ``pass_gap``; the bands that overlap the robot's place across the line merge into one;
2. *the side*: from each edge of that band outward, the stretch across the line where the robot
   keeps off the static map over ``pass_check`` ahead (``evasion_slack`` allowed); the side
   chosen before while it has room, else the nearer edge with room;
3. *the course*: toward the middle of that stretch, at least ``pass_lookahead`` ahead; the
   robot already beside the band drives along the line. Its speed is giving way's hold
   (:meth:`~zenav.local.give_way.GiveWay.hold`): the first share that keeps ``yield_gap`` off
   every tracked obstacle, else standing where that keeps ``wait_gap``. So the robot walks on
   beside the walkers or waits beside them while they pass.

Where neither side has room or neither holding nor standing keeps its gap, the field steers as
the paper's does (and the evasion check holds it); so it does for a walker already beside the
robot, too late to step aside for (and one turning a corner of its round there, which the
straight lane of the prediction does not foresee).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from zenav.local.apf_params import PassParams
from zenav.local.drive import Drive
from zenav.local.evasion import static_gap
from zenav.local.fields import FloatArray
from zenav.local.give_way import GiveWay
from zenav.local.obstacle_model import Scene
from zenav.local.types import Observation, Twist2D

MIN_PACE = 0.05
"""A walker slower than this (m/s) walks no lane to pass beside."""
ROOM_STEP = 0.05
"""The stretch beside the band is searched this far apart across the line (m), and as far as
``MAX_ROOM`` from its edge."""
MAX_ROOM = 2.0
CHECK_STEP = 0.5
"""It has room where the robot keeps off the static map at points this far apart along the line."""


class PassBeside:
    """The passing-beside rule; its state is the side it keeps to (+1 left of the line, -1 right,
    0 none yet)."""

    def __init__(self, params: PassParams, give_way: GiveWay, radius: float, slack: float) -> None:
        self.params = params
        self._give_way = give_way
        self._radius = radius
        self._slack = slack
        self.reset()

    def reset(self) -> None:
        """A new run: no side kept yet."""
        self._side = 0.0

    def command(
        self,
        obs: Observation,
        scene: Scene,
        rho_g: float,
        static_field: tuple[float, float],
        drive: Drive,
        statics: tuple[FloatArray, FloatArray, tuple[float, float, float]],
    ) -> Twist2D | None:
        """The course beside the walkers met head-on (see the module docstring), at giving way's
        hold; None, and the field steers, when none is met, neither side has room or neither
        holding nor standing keeps its gap. ``static_field`` is the field less the tracked
        obstacles' part."""
        line = self._line(obs, scene, static_field)
        if line is None:
            self._side = 0.0
            return None
        (ux, uy), lateral, needs = line
        points, clearance, grid = statics
        side, offset = side_offset(
            (obs.pose.x, obs.pose.y, ux, uy), lateral, needs, points, clearance, grid,
            self._radius, self.params.pass_check, self._slack, self._side,
        )  # fmt: skip
        if side == 0.0:
            return None
        self._side = side
        ahead = max(self.params.pass_lookahead, abs(offset))  # at most 45 degrees off the line
        direction = (ux * ahead - uy * offset, uy * ahead + ux * offset)
        course = drive.follow(direction, rho_g, scene, obs)
        share = self._give_way.hold(obs, course, scene, statics)
        if share < 0.0:
            return None
        return drive.limit(course.v * share, course.omega, obs.twist)

    def _line(
        self, obs: Observation, scene: Scene, static_field: tuple[float, float]
    ) -> tuple[tuple[float, float], FloatArray, FloatArray] | None:
        """The walkers' line (unit, along the course), and their places across it and bands'
        half-widths; None unless one of them comes toward the robot. Those that count are at
        least their band's half-width ahead and at most ``pass_reach``."""
        prm = self.params
        strength = math.hypot(*static_field)
        if prm.pass_angle == 0.0 or not strength > 0.0:
            return None
        ux, uy = static_field[0] / strength, static_field[1] / strength
        speeds = np.hypot(scene.paces[:, 0], scene.paces[:, 1])
        moving = speeds >= MIN_PACE
        paces = scene.paces[moving] / speeds[moving, None]
        offsets = scene.centres[moving] - (obs.pose.x, obs.pose.y)
        radii = scene.radii[moving]
        along = paces @ (ux, uy)
        ahead = offsets @ (ux, uy)
        met = (
            (np.abs(along) >= math.cos(prm.pass_angle))
            & (ahead >= radii + self._radius + prm.pass_gap)
            & (ahead <= prm.pass_reach)
        )
        if not np.any(along[met] < 0.0):
            return None
        sx, sy = (np.sign(along[met])[:, None] * paces[met]).sum(axis=0)
        norm = math.hypot(sx, sy)
        ux, uy = sx / norm, sy / norm
        lateral = offsets[met] @ (-uy, ux)
        return (ux, uy), lateral, radii[met] + self._radius + prm.pass_gap


@numba.njit(cache=True)
def side_offset(
    place: tuple[float, float, float, float],
    lateral: FloatArray,
    needs: FloatArray,
    points: FloatArray,
    clearance: FloatArray,
    grid: tuple[float, float, float],
    radius: float,
    check: float,
    slack: float,
    kept: float,
) -> tuple[float, float]:
    """``(side, offset)``: the side of the walkers' band to pass on (+1 left of the line, -1
    right; 0: neither has room) and how far across the line (m, left positive) the robot steers
    to. ``place = (x, y, ux, uy)``: the robot and the line's unit vector; walker ``i`` is
    ``lateral[i]`` across the line and its band ``needs[i]`` either side. A robot outside the
    band keeps its side (offset 0): the one kept before, else the one away from the nearest
    walker. Room is where the robot keeps ``-slack`` or more off the static obstacles
    ``(points, clearance, grid)`` (:func:`~zenav.local.evasion.static_gap`) at ``CHECK_STEP``
    apart over ``check`` ahead; ``kept`` is the side chosen before."""
    low = high = 0.0
    inside = False
    grown = True
    while grown:  # the bands that overlap the robot's place, merged
        grown = False
        for i in range(lateral.shape[0]):
            a, b = lateral[i] - needs[i], lateral[i] + needs[i]
            if a < high and b > low and (a < low or b > high):
                low, high, inside, grown = min(low, a), max(high, b), True, True
    if not inside:  # beside the band already: on the side away from the nearest walker
        nearest = np.argmin(np.abs(lateral) - needs)
        return (kept if kept != 0.0 else (-1.0 if lateral[nearest] > 0.0 else 1.0)), 0.0
    x, y, ux, uy = place
    nx, ny = -uy, ux
    best_side, best_offset, best_edge = 0.0, 0.0, np.inf
    for side in (1.0, -1.0):
        edge = high if side > 0.0 else low
        limit, found = edge, False
        across = edge
        while abs(across - edge) <= MAX_ROOM:
            free = True
            ahead = 0.0
            while ahead <= check + 1e-9 and free:
                px, py = x + ux * ahead + nx * across, y + uy * ahead + ny * across
                free = static_gap(px, py, points, clearance, grid, radius) >= -slack
                ahead += CHECK_STEP
            if not free:
                break
            limit, found = across, True
            across += ROOM_STEP * side
        if not found:
            continue
        offset = 0.5 * (edge + limit)
        if side == kept:
            return side, offset
        if abs(edge) < best_edge:
            best_side, best_offset, best_edge = side, offset, abs(edge)
    return best_side, best_offset
