"""What the potential field sees of the world: the scan points and tracked obstacles near the
robot, and, in the map-aware model, the static map (:class:`ObstacleModel`).

The robot is a disc; ``rho`` is the distance from its centre to an obstacle less its radius and
the ``safety_margin`` (less the obstacle's radius for a tracked obstacle), clamped to
``rho_min``. Summing the repulsion of every lidar point (Eq. 11-12) would make a wall as strong as
its number of returns, so each *obstacle* contributes once:

1. The scan points that belong to a tracked obstacle (the scan frame decides which,
   :mod:`zenav.perception.scan_frame`) are dropped; the tracked obstacle repels from its centre
   (and, in the dynamic field, by velocity).
2. In the map-aware model, the points the map explains (by the frame's one rule) and the others
   (unexpected obstacles) are handled apart from here on.
3. Each part is reduced to one point per obstacle (:mod:`zenav.local.clusters`), the map's
   obstacle cells within reach joining the points it explains
   (:mod:`zenav.local.repulsion_sources`).

The frame holds steps 1-2 for each scan (computed once per set of tracked obstacles); a
:class:`SceneBuilder` cuts them to the field's reach each control cycle: the :class:`Scene`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

import numba
import numpy as np

from zenav.costmap import Costmap
from zenav.local.fields import FloatArray
from zenav.local.types import Observation, TrackedObstacle

Paced = tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]
"""Tracked obstacles as the evasion check predicts them: centres (k, 2), velocities (k, 2),
radii (k,), velocity standard deviations (k,), paces (k, 2) and lanes ahead (k,)."""
NO_CELLS = np.zeros((1, 1), dtype=np.bool_)
"""A 1 x 1 cell mask without obstacles: the map of a model without one."""
NO_CLEARANCE = np.full((1, 1), np.inf)
"""A 1 x 1 clearance field without obstacles: the map of a model without one."""
NO_ORIGIN = (0.0, 0.0, 1.0)
"""The origin ``(x0, y0, resolution)`` of those 1 x 1 grids."""
_NO_POINTS = np.empty((0, 2))


class ObstacleModel(StrEnum):
    """How the field sees obstacles: chosen where the planner is built, never by what it is given.

    - ``paper``: the paper's (Section II): every obstacle, a scan cluster's representative or a
      tracked obstacle's centre, repels within the one influence radius ``r``; the standalone
      APF baselines.
    - ``map-aware``: the hybrid's, on the costmap its route is planned on. The map's obstacle
      cells join the scan; what the map explains repels within ``map_influence`` (a safety band)
      and anything else within a radius that grows with the speed the robot closes in on it;
      tracked obstacles also repel from their lanes (:mod:`zenav.local.repulsion_sources`); the
      evasion check counts the map's clearance field as static obstacles; and the robot gives way
      to obstacles crossing its course (:mod:`zenav.local.give_way`).
    """

    PAPER = "paper"
    MAP_AWARE = "map-aware"


@dataclass(frozen=True, eq=False)
class Scene:
    """The obstacle model of one observation, built once per control cycle.

    ``points``: scan points within the field's reach that no tracked obstacle explains, the
    ``n_mapped`` ones the static map explains first (none in the paper's model); ``centres``,
    ``velocities``, ``radii``, ``velocity_stds``, ``paces``: the tracked obstacles (a pace
    unknown is the velocity); ``velocity``: the robot's.
    """

    points: FloatArray
    n_mapped: int
    centres: FloatArray
    velocities: FloatArray
    radii: FloatArray
    velocity: tuple[float, float]
    velocity_stds: FloatArray
    paces: FloatArray
    lanes_ahead: FloatArray

    @property
    def predicted(self) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
        """The tracked obstacles as the collision guard predicts them: centres, velocities,
        radii, velocity standard deviations and paces."""
        return self.centres, self.velocities, self.radii, self.velocity_stds, self.paces

    @property
    def paced(self) -> Paced:
        """:attr:`predicted` with the obstacles' paces (k, 2) and lanes ahead (k,), as the
        evasion check predicts them."""
        return (
            self.centres, self.velocities, self.radii, self.velocity_stds, self.paces,
            self.lanes_ahead,
        )  # fmt: skip

    @property
    def unmapped(self) -> FloatArray:
        """The points the static map does not explain: unexpected obstacles."""
        return self.points[self.n_mapped :]


def grid_origin(costmap: Costmap) -> tuple[float, float, float]:
    """``(x0, y0, resolution)`` of the costmap's grid, as the kernels take it."""
    grid = costmap.grid
    return grid.origin[0], grid.origin[1], grid.resolution


class SceneBuilder:
    """Builds the :class:`Scene` of each observation under ``model``: the map-aware model needs
    the ``costmap``, the paper's takes none and no point is the map's to it. ``reach`` is how far
    from the robot points matter."""

    def __init__(self, model: ObstacleModel, costmap: Costmap | None, reach: float) -> None:
        if model is ObstacleModel.MAP_AWARE and costmap is None:
            raise ValueError("the map-aware obstacle model needs the costmap")
        if model is ObstacleModel.PAPER and costmap is not None:
            raise ValueError("the paper's obstacle model takes no costmap: use the map-aware one")
        self.model = model
        self.costmap = costmap
        self._reach = reach
        self.obstacle_cells, self.origin = NO_CELLS, NO_ORIGIN
        if costmap is not None:
            self.obstacle_cells = costmap.clearance <= 0.0
            self.origin = grid_origin(costmap)

    def scene(self, obs: Observation) -> Scene:
        """The obstacle model of ``obs``."""
        map_aware = self.model is ObstacleModel.MAP_AWARE
        candidates, n_candidates = obs.scan.obstacle_points(
            obs.obstacle_ids, mapped_first=map_aware
        )
        points, n_mapped = points_within(
            candidates, n_candidates, obs.pose.x, obs.pose.y, self._reach
        )
        centres, velocities, radii = tracked_arrays(obs.obstacles)
        stds = np.array([o.velocity_std for o in obs.obstacles], dtype=np.float64)
        paces = np.array(
            [o.velocity if o.pace is None else o.pace for o in obs.obstacles], dtype=np.float64
        ).reshape(-1, 2)
        ahead = np.array([o.lane_ahead for o in obs.obstacles], dtype=np.float64)
        velocity = _velocity(obs)
        return Scene(points, n_mapped, centres, velocities, radii, velocity, stds, paces, ahead)

    def statics(self, scene: Scene) -> tuple[FloatArray, FloatArray, tuple[float, float, float]]:
        """The static obstacles of ``scene`` as the evasion check takes them, ``(points, clearance,
        origin)``: in the map-aware model, the points the map does not explain and its clearance
        field (it stands for the rest); in the paper's, all the points."""
        if self.costmap is None:
            return scene.points, NO_CLEARANCE, NO_ORIGIN
        return scene.unmapped, self.costmap.clearance, self.origin


def _velocity(obs: Observation) -> tuple[float, float]:
    """The robot's map-frame velocity (forward speed along the heading)."""
    return obs.twist.v * math.cos(obs.pose.yaw), obs.twist.v * math.sin(obs.pose.yaw)


def tracked_arrays(
    obstacles: tuple[TrackedObstacle, ...],
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Centres (k, 2), velocities (k, 2) and radii (k,) of tracked obstacles."""
    k = len(obstacles)
    centres, velocities, radii = np.empty((k, 2)), np.empty((k, 2)), np.empty(k)
    for i, o in enumerate(obstacles):
        centres[i], velocities[i], radii[i] = o.position, o.velocity, o.radius
    return centres, velocities, radii


@numba.njit(cache=True)
def points_within(
    points: FloatArray, n_mapped: int, x: float, y: float, reach: float
) -> tuple[FloatArray, int]:
    """The points within ``reach`` of ``(x, y)``, in order, and how many of them are among the
    first ``n_mapped``."""
    out = np.empty_like(points)
    n = mapped = 0
    for i in range(points.shape[0]):
        if (points[i, 0] - x) ** 2 + (points[i, 1] - y) ** 2 > reach * reach:
            continue
        out[n, 0], out[n, 1] = points[i, 0], points[i, 1]
        n += 1
        mapped += i < n_mapped
    return out[:n], mapped
