"""What the potential field sees of the world: the scan points and tracked obstacles near the
robot, and, in the map-aware model, the static map (:class:`ObstacleModel`).

The robot is a disc; ``rho`` is the distance from its centre to an obstacle less its radius and
the ``safety_margin`` (less the obstacle's radius for a tracked obstacle), clamped to
``rho_min``. Summing the repulsion of every lidar point (Eq. 11-12) would make a wall as strong as
its number of returns, so each *obstacle* contributes once:

1. Scan points within ``radius + obstacle_margin`` of a tracked obstacle belong to it and are
   dropped; the tracked obstacle repels from its centre (and, in the dynamic field, by velocity).
2. In the map-aware model, the points the map explains (in a cell within ``map_match`` plus a
   cell diagonal of an obstacle cell: a return lands on the wall's face, in the neighbouring
   cell) and the others (unexpected obstacles) are handled apart from here on.
3. Each part is reduced to one point per obstacle (:mod:`zenav.local.clusters`), the map's
   obstacle cells within reach joining the points it explains
   (:mod:`zenav.local.repulsion_sources`).

A :class:`SceneBuilder` does steps 1-2 once per scan and cuts the result to the field's reach
each control cycle: the :class:`Scene`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

import numba
import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap
from zenav.local.apf_params import ObstacleModelParams
from zenav.local.fields import FloatArray
from zenav.local.types import Observation, TrackedObstacle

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
    ``velocities``, ``radii``: the tracked obstacles; ``velocity``: the robot's.
    """

    points: FloatArray
    n_mapped: int
    centres: FloatArray
    velocities: FloatArray
    radii: FloatArray
    velocity: tuple[float, float]

    @property
    def unmapped(self) -> FloatArray:
        """The points the static map does not explain: unexpected obstacles."""
        return self.points[self.n_mapped :]


def grid_origin(costmap: Costmap) -> tuple[float, float, float]:
    """``(x0, y0, resolution)`` of the costmap's grid, as the kernels take it."""
    grid = costmap.grid
    return grid.origin[0], grid.origin[1], grid.resolution


class SceneBuilder:
    """Builds the :class:`Scene` of each observation under ``model``.

    What depends on the scan and the tracks alone (steps 1-2) is kept until either changes:
    callers pass the same objects again until the next scan, as the navigator does. The
    map-aware model needs the ``costmap``; the paper's takes none, and no point is the map's.
    ``reach`` is how far from the robot points matter.
    """

    def __init__(
        self,
        model: ObstacleModel,
        costmap: Costmap | None,
        params: ObstacleModelParams,
        reach: float,
    ) -> None:
        if model is ObstacleModel.MAP_AWARE and costmap is None:
            raise ValueError("the map-aware obstacle model needs the costmap")
        if model is ObstacleModel.PAPER and costmap is not None:
            raise ValueError("the paper's obstacle model takes no costmap: use the map-aware one")
        self.model = model
        self.costmap = costmap
        self._margin = params.obstacle_margin
        self._reach = reach
        self.obstacle_cells, self.origin, self._explained = NO_CELLS, NO_ORIGIN, NO_CELLS
        if costmap is not None:
            match = params.map_match + math.sqrt(2.0) * costmap.grid.resolution
            self.obstacle_cells = costmap.clearance <= 0.0
            self.origin = grid_origin(costmap)
            self._explained = explained_cells(costmap, match)
        self._tracked_key: tuple[TrackedObstacle, ...] | None = None
        self._scan_key: object = None
        self._per_scan = ((_NO_POINTS, 0), tracked_arrays(()))

    def scene(self, obs: Observation) -> Scene:
        """The obstacle model of ``obs``."""
        if obs.obstacles is not self._tracked_key or obs.scan_points is not self._scan_key:
            centres, velocities, radii = tracked_arrays(obs.obstacles)
            xy = np.ascontiguousarray(obs.scan_points, dtype=np.float64).reshape(-1, 2)
            covers = radii + self._margin
            split = split_scan(xy, centres, covers, self._explained, self.origin)
            self._per_scan = split, (centres, velocities, radii)
            self._tracked_key, self._scan_key = obs.obstacles, obs.scan_points
        (candidates, n_candidates), (centres, velocities, radii) = self._per_scan
        points, n_mapped = points_within(
            candidates, n_candidates, obs.pose.x, obs.pose.y, self._reach
        )
        return Scene(points, n_mapped, centres, velocities, radii, _velocity(obs))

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


def untracked_points(
    points: npt.ArrayLike,
    obstacles: tuple[TrackedObstacle, ...],
    margin: float,
    centre: tuple[float, float] = (0.0, 0.0),
    reach: float = math.inf,
) -> FloatArray:
    """Scan points within ``reach`` of ``centre``, not within ``radius + margin`` of any tracked
    obstacle's centre (step 1)."""
    xy = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 2)
    centres, _, radii = tracked_arrays(obstacles)
    return _untracked_near(xy, centre[0], centre[1], reach, centres, radii + margin)


def explained_cells(costmap: Costmap, match: float) -> npt.NDArray[np.bool_]:
    """The cells within ``match`` (m) of an obstacle cell of the map: a scan point in one is
    the map's."""
    return np.asarray(costmap.clearance <= match)


def unexplained_points(
    points: FloatArray, explained: npt.NDArray[np.bool_], costmap: Costmap
) -> FloatArray:
    """The points (n, 2) in no ``explained`` cell (:func:`explained_cells`) of the costmap's
    grid: what the static map does not explain, in order."""
    xy = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 2)
    return _unexplained(xy, explained, grid_origin(costmap))


@numba.njit(cache=True)
def _covered(px: float, py: float, centres: FloatArray, covers: FloatArray) -> bool:
    """Whether ``(px, py)`` lies in one of the discs ``(centres, covers)``."""
    for k in range(centres.shape[0]):
        if (px - centres[k, 0]) ** 2 + (py - centres[k, 1]) ** 2 <= covers[k] * covers[k]:
            return True
    return False


@numba.njit(cache=True)
def _untracked_near(
    points: FloatArray, x: float, y: float, reach: float, centres: FloatArray, covers: FloatArray
) -> FloatArray:
    """Points within ``reach`` of ``(x, y)`` and outside every disc ``(centres, covers)``."""
    out = np.empty_like(points)
    n = 0
    for i in range(points.shape[0]):
        px, py = points[i, 0], points[i, 1]
        if (px - x) ** 2 + (py - y) ** 2 > reach * reach or _covered(px, py, centres, covers):
            continue
        out[n, 0], out[n, 1] = px, py
        n += 1
    return out[:n]


@numba.njit(cache=True)
def split_scan(
    points: FloatArray,
    centres: FloatArray,
    covers: FloatArray,
    explained: npt.NDArray[np.bool_],
    origin: tuple[float, float, float],
) -> tuple[FloatArray, int]:
    """The points outside every disc ``(centres, covers)``, those the map explains (in an
    ``explained`` cell of the grid at ``origin = (x0, y0, resolution)``) first, each part in scan
    order: ``(points, n_mapped)``."""
    out, rest = np.empty_like(points), np.empty_like(points)
    n = m = 0
    for i in range(points.shape[0]):
        px, py = points[i, 0], points[i, 1]
        if _covered(px, py, centres, covers):
            continue
        if _in_cell(px, py, explained, origin):
            out[n, 0], out[n, 1] = px, py
            n += 1
        else:
            rest[m, 0], rest[m, 1] = px, py
            m += 1
    for j in range(m):
        out[n + j, 0], out[n + j, 1] = rest[j, 0], rest[j, 1]
    return out[: n + m], n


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


@numba.njit(cache=True)
def _in_cell(
    px: float, py: float, cells: npt.NDArray[np.bool_], origin: tuple[float, float, float]
) -> bool:
    """Whether ``(px, py)`` lies in a true cell of ``cells`` (grid at ``origin = (x0, y0,
    resolution)``)."""
    x0, y0, res = origin
    row = math.floor((py - y0) / res)
    col = math.floor((px - x0) / res)
    return 0 <= row < cells.shape[0] and 0 <= col < cells.shape[1] and bool(cells[row, col])


@numba.njit(cache=True)
def _unexplained(
    points: FloatArray, explained: npt.NDArray[np.bool_], origin: tuple[float, float, float]
) -> FloatArray:
    out = np.empty_like(points)
    n = 0
    for i in range(points.shape[0]):
        if not _in_cell(points[i, 0], points[i, 1], explained, origin):
            out[n, 0], out[n, 1] = points[i, 0], points[i, 1]
            n += 1
    return out[:n]
