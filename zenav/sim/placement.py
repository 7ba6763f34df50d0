"""Placing a generated scenario on a map: start and goal, obstacle paths, gaps between obstacles.

Pure pieces shared by every scenario generator (:mod:`zenav.sim.generate` and the families of
:mod:`zenav.sim.families`): free cells and wall clearance per radius, endpoints joined by A*,
obstacle polylines checked against walls and keep-outs, and moving obstacles sampled over the
run so that they pass each other, never through each other. Coordinates are rounded to mm before
any check, so the checked values are the written ones.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import FREE, OccupancyGrid
from zenav.planning.global_planner import GlobalPlannerParams, plan_path
from zenav.sim.obstacles import Motion, MovingObstacle

ROUTE_PLANNER = GlobalPlannerParams(algorithm="astar")
"""Plain A* pins the routes obstacles are placed across, so the sets never change with defaults."""

Point = tuple[float, float]
Range = tuple[float, float]
FloatArray = npt.NDArray[np.float64]

DECIMALS = 3
"""Coordinates are rounded to mm before any check, so the checked values are the written ones."""

GAP_STEP = 0.05
"""Sampling period (s) of the obstacle-gap check: at 2 x 0.6 m/s closing, 0.06 m per sample."""

OBSTACLE_KEYS = ("speed", "motion", "start_time", "pause")
"""The optional keys of a generated obstacle mapping beside ``radius`` and ``waypoints``."""


class GenerationError(RuntimeError):
    """No valid scenario was found within the attempt budget (the map is too cramped)."""


def uniform(rng: np.random.Generator, bounds: Range) -> float:
    return float(rng.uniform(bounds[0], bounds[1]))


def draw_count(rng: np.random.Generator, bounds: tuple[int, int]) -> int:
    return int(rng.integers(bounds[0], bounds[1] + 1))


def round_point(point: npt.ArrayLike) -> Point:
    x, y = np.asarray(point, dtype=np.float64)
    return round(float(x), DECIMALS), round(float(y), DECIMALS)


@dataclass
class MapContext:
    """A map with its costmaps and free cells cached per planning radius."""

    grid: OccupancyGrid
    _costmaps: dict[float, Costmap] = field(default_factory=dict)
    _cells: dict[float, npt.NDArray[np.int64]] = field(default_factory=dict)

    def costmap(self, radius: float) -> Costmap:
        if radius not in self._costmaps:
            self._costmaps[radius] = inflate(
                self.grid, InflationParams(robot_radius=radius, inflation_radius=radius)
            )
        return self._costmaps[radius]

    def free_cells(self, radius: float) -> npt.NDArray[np.int64]:
        """Flat indices of known-free cells a disc of ``radius`` may centre on."""
        if radius not in self._cells:
            ok = self.costmap(radius).traversable & (self.grid.data == FREE)
            self._cells[radius] = np.flatnonzero(ok)
        return self._cells[radius]

    def discs_free(self, points: FloatArray, radius: float) -> npt.NDArray[np.bool_]:
        """Per point: whether a disc of ``radius`` there stays in known-free cells, off walls.

        The clearance is between cell centres, so one cell of slack covers the disc's offset
        from its cell centre and the obstacle square's half width.
        """
        cells = self.grid.world_to_cells(points)
        rows, cols = cells[:, 0], cells[:, 1]
        inside = (rows >= 0) & (rows < self.grid.height) & (cols >= 0) & (cols < self.grid.width)
        rows, cols = rows[inside], cols[inside]
        known = self.grid.data[rows, cols] == FREE
        clear = self.costmap(0.0).clearance[rows, cols] >= radius + self.grid.resolution
        ok = np.zeros(len(points), dtype=np.bool_)
        ok[inside] = known & clear
        return ok

    def disc_free(self, points: FloatArray, radius: float) -> bool:
        """Whether discs of ``radius`` at all ``points`` stay in known-free cells, off walls."""
        return bool(self.discs_free(points, radius).all())

    def free_reach(
        self, point: FloatArray, direction: FloatArray, radius: float, most: float
    ) -> float:
        """How far (m, up to ``most``) a disc of ``radius`` slides from ``point`` along the unit
        ``direction`` staying free (:meth:`discs_free`, every half cell); 0 if it starts blocked."""
        step = 0.5 * self.grid.resolution
        offsets = np.arange(0.0, most + 0.5 * step, step)
        ok = self.discs_free(point + offsets[:, np.newaxis] * direction, radius)
        blocked = np.flatnonzero(~ok)
        if blocked.size == 0:
            return float(offsets[-1])
        return 0.0 if blocked[0] == 0 else float(offsets[blocked[0] - 1])


def wall_radius(ctx: MapContext, radius: float) -> float:
    """The radius to check a disc of ``radius`` with (:meth:`MapContext.disc_free`) so that it is
    clear of every occupied cell square wherever in its cell it is: the cell-centre clearance
    with its one cell of slack falls short by ``(sqrt 2 - 1)`` cells along a diagonal."""
    return radius + (math.sqrt(2.0) - 1.0) * ctx.grid.resolution


def segment_distance(p: Point, a: Point, b: Point) -> float:
    """Distance from point ``p`` to the segment ``a``-``b``."""
    ax, ay, bx, by = a[0], a[1], b[0], b[1]
    dx, dy = bx - ax, by - ay
    length2 = dx * dx + dy * dy
    t = (
        0.0
        if length2 == 0.0
        else min(max(((p[0] - ax) * dx + (p[1] - ay) * dy) / length2, 0.0), 1.0)
    )
    return math.hypot(p[0] - (ax + t * dx), p[1] - (ay + t * dy))


def travelled_legs(waypoints: list[Point], motion: Motion) -> list[tuple[Point, Point]]:
    """The segments an obstacle runs along, the closing leg of a ``loop`` included."""
    points = [*waypoints, waypoints[0]] if motion is Motion.LOOP else list(waypoints)
    return list(itertools.pairwise(points))


def path_ok(
    ctx: MapContext,
    legs: list[tuple[Point, Point]],
    radius: float,
    keep: list[tuple[Point, float]],
) -> bool:
    """Every leg is free for the disc and keeps each ``(point, distance)`` clearance."""
    step = 0.5 * ctx.grid.resolution
    for a, b in legs:
        if any(segment_distance(p, a, b) < d for p, d in keep):
            return False
        n = max(2, math.ceil(math.dist(a, b) / step) + 1)
        samples = np.linspace(a, b, n)
        if not ctx.disc_free(samples, radius):
            return False
    return True


def route_point(path: FloatArray, s: float) -> tuple[FloatArray, FloatArray]:
    """Point at arc length ``s`` along ``path`` and the unit tangent there."""
    steps = np.linalg.norm(np.diff(path, axis=0), axis=1)
    cum = np.concatenate(([0.0], np.cumsum(steps)))
    i = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(steps) - 1))
    while steps[i] == 0.0 and i > 0:
        i -= 1
    f = (s - cum[i]) / steps[i] if steps[i] > 0.0 else 0.0
    tangent = (path[i + 1] - path[i]) / steps[i]
    return path[i] + f * (path[i + 1] - path[i]), tangent


def path_length(path: FloatArray) -> float:
    """Length (m) of the polyline ``path``."""
    return float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))


def moving_obstacle(obstacle: dict[str, Any]) -> MovingObstacle:
    """The simulator's obstacle for a generated obstacle mapping."""
    optional = {key: obstacle[key] for key in OBSTACLE_KEYS if key in obstacle}
    if "motion" in optional:
        optional["motion"] = Motion(optional["motion"])
    waypoints = tuple(tuple(q) for q in obstacle["waypoints"])
    return MovingObstacle(radius=obstacle["radius"], waypoints=waypoints, **optional)


def track(obstacle: dict[str, Any], times: FloatArray) -> FloatArray:
    """Centres (n, 2) of a generated obstacle at ``times``, as the simulator moves it."""
    moving = moving_obstacle(obstacle)
    return np.array([moving.state(float(t))[0] for t in times])


class Traffic:
    """The moving obstacles of one scenario so far, each kept ``gap`` (m, edge to edge) from the
    others at every instant up to ``horizon`` (s), sampled every :data:`GAP_STEP`."""

    def __init__(self, horizon: float, gap: float) -> None:
        self.times = np.arange(0.0, horizon + GAP_STEP, GAP_STEP)
        self.gap = gap
        self.obstacles: list[dict[str, Any]] = []
        self._tracks: list[tuple[FloatArray, float]] = []

    def add(self, obstacle: dict[str, Any]) -> bool:
        """Keep ``obstacle`` if it keeps the gap from every kept one; whether it was kept."""
        centres, radius = track(obstacle, self.times), obstacle["radius"]
        if all(
            np.hypot(*(centres - other).T).min() >= radius + other_radius + self.gap
            for other, other_radius in self._tracks
        ):
            self.obstacles.append(obstacle)
            self._tracks.append((centres, radius))
            return True
        return False

    def add_all(self, obstacles: Iterable[dict[str, Any]]) -> bool:
        """Keep all of ``obstacles`` or, if one of them breaks the gap, none."""
        kept = (list(self.obstacles), list(self._tracks))
        if all(self.add(obstacle) for obstacle in obstacles):
            return True
        self.obstacles, self._tracks = kept
        return False


def timeout_for(route_length: float) -> float:
    """A run's timeout (s): 60 s plus 4 s per metre of route, rounded up to 10 s."""
    return float(10 * math.ceil((60.0 + 4.0 * route_length) / 10))


@dataclass(frozen=True, eq=False)
class Endpoints:
    """A start pose and a goal joined by A* for the planning radius, with the route (m)."""

    robot_radius: float
    planning_radius: float
    start: Point
    yaw: float
    goal: Point
    path: FloatArray
    route_length: float

    @property
    def timeout(self) -> float:
        return timeout_for(self.route_length)


def draw_endpoints(
    rng: np.random.Generator,
    ctx: MapContext,
    robot_radii: Sequence[float],
    planning_margin: float,
    distance: Range,
) -> Endpoints | None:
    """One attempt at a robot radius, a start pose and a goal ``distance`` apart (straight line,
    m), both free for the radius plus ``planning_margin`` and joined by A*; ``None`` if it fails."""
    grid = ctx.grid
    robot_radius = float(robot_radii[int(rng.integers(len(robot_radii)))])
    planning_radius = robot_radius + planning_margin
    cells = ctx.free_cells(planning_radius)
    if not len(cells):  # no free space for this radius at all
        return None
    picks = cells[rng.integers(len(cells), size=2)]
    start, goal = (round_point(grid.cell_to_world(divmod(int(c), grid.width))) for c in picks)
    yaw = round(uniform(rng, (-math.pi, math.pi)), 4)
    if not distance[0] <= math.dist(start, goal) <= distance[1]:
        return None
    if not grid.holds_disc(*start, robot_radius):  # a free cell at the map's edge
        return None
    plan = plan_path(ctx.costmap(planning_radius), start, goal, ROUTE_PLANNER)
    if not plan.ok or plan.route is None:
        return None
    return Endpoints(
        robot_radius, planning_radius, start, yaw, goal, plan.path, plan.route.length_m
    )


def scenario_mapping(
    name: str,
    map_name: str,
    ends: Endpoints,
    obstacles: list[dict[str, Any]],
    seed: int,
    family: str | None = None,
) -> dict[str, Any]:
    """A generated scenario's YAML mapping, keys in the order written; ``map`` is the map's file
    name (``<map_name>.yaml``) until the set is written."""
    scenario: dict[str, Any] = {
        "name": name,
        "map": f"{map_name}.yaml",
        "start": [ends.start[0], ends.start[1], ends.yaw],
        "goal": list(ends.goal),
        "robot": {"radius": ends.robot_radius},
    }
    if obstacles:
        scenario["obstacles"] = obstacles
    scenario["timeout"] = ends.timeout
    scenario["seed"] = seed
    if family is not None:
        scenario["family"] = family
    return scenario
