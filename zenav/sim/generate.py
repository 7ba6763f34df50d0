"""Seeded benchmark scenarios: cluttered random rooms; start, goal and obstacles on a map.

Pure: a seed in, :class:`~zenav.grid.OccupancyGrid` rooms and scenario mappings (the YAML keys of
:mod:`zenav.sim.scenario`) out; ``zenav scenarios generate`` writes them. Scenario ``i`` and room
``k`` each draw from their own generator, seeded by ``(seed, 0, i)`` and ``(seed, 1, k)``, so a
shorter run reproduces the first scenarios of a longer one exactly; a standing scenario's
obstacles draw from ``(seed, 2, i)``, so its start and goal are those of a static one.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numba
import numpy as np
import numpy.typing as npt

from zenav.choices import ScenarioKind
from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import FREE, OCCUPIED, OccupancyGrid
from zenav.planning.global_planner import GlobalPlannerParams, plan_path
from zenav.sim.obstacles import Motion, MovingObstacle
from zenav.sim.robot import SIMULATED_ROBOT

ROUTE_PLANNER = GlobalPlannerParams(algorithm="astar")
"""Plain A* pins the routes obstacles are placed across, so the set never changes with defaults."""

Point = tuple[float, float]
Range = tuple[float, float]
BoolArray = npt.NDArray[np.bool_]
FloatArray = npt.NDArray[np.float64]

DECIMALS = 3
"""Coordinates are rounded to mm before any check, so the checked values are the written ones."""

GAP_STEP = 0.05
"""Sampling period (s) of the obstacle-gap check: at 2 x 0.6 m/s closing, 0.06 m per sample."""

ROBOT_SPEED = SIMULATED_ROBOT.max_speed
"""The generated robots' top speed (the default): an appearing obstacle appears before the
robot can be near it."""


class GenerationError(RuntimeError):
    """No valid scenario was found within the attempt budget (the map is too cramped)."""


@dataclass(frozen=True)
class RoomParams:
    """A square room: outer walls, interior partitions, boxes and round clutter.

    Every item that would split the free space (as seen by a disc of ``passage`` radius, m) is
    left out, so any two free points are joined by a corridor at least ``2 * passage`` wide.
    Counts are inclusive ranges; lengths are metres; partition lengths are fractions of ``size``.
    """

    size: float = 10.0
    resolution: float = 0.05
    wall: float = 0.1
    partitions: tuple[int, int] = (1, 3)
    partition_length: Range = (0.3, 0.7)
    boxes: tuple[int, int] = (8, 16)
    box_side: Range = (0.3, 1.6)
    discs: tuple[int, int] = (4, 10)
    disc_radius: Range = (0.15, 0.5)
    passage: float = 0.4


@dataclass(frozen=True)
class ScenarioParams:
    """Draw ranges and checks for generated scenarios (metres, m/s).

    Start and goal are checked (free, connected by A*) for the robot radius plus
    ``planning_margin``, the footprint padding a navigator adds for global planning. Moving
    obstacle paths cross the A* route and keep ``robot_radius + radius + keep_out`` from the
    start and the goal along their whole polyline. Moving obstacles keep ``obstacle_gap`` between
    their edges at every instant of the run (sampled every ``GAP_STEP`` up to the timeout): they
    pass each other, as people and robots do, never through each other.

    Standing obstacles (boxes, carts: discs the map does not show) stand on or beside the route,
    up to ``standing_offset`` off it, off walls and as far from the start and the goal as moving
    ones; with ``standing_appear`` chance one appears on its spot at a time the robot, at top
    speed, cannot yet be that near. The goal stays reachable round all of them (A* for the
    planning radius on the map with the discs drawn in).
    """

    robot_radii: tuple[float, ...] = (0.15, 0.18, 0.22, 0.25)
    planning_margin: float = 0.1
    min_distance: float = 5.0
    obstacle_count: tuple[int, int] = (1, 3)
    obstacle_radius: Range = (0.2, 0.35)
    obstacle_speed: Range = (0.2, 0.6)
    crossing_half_length: Range = (0.8, 2.5)
    loop_depth: Range = (0.6, 1.5)
    keep_out: float = 0.5
    obstacle_gap: float = 0.1
    standing_count: tuple[int, int] = (1, 3)
    standing_radius: Range = (0.2, 0.5)
    standing_offset: float = 0.6
    standing_appear: float = 0.5
    route_window: Range = (0.2, 0.8)
    scenarios_per_room: int = 5
    attempts: int = 200
    obstacle_attempts: int = 300


@dataclass(frozen=True, eq=False)
class GeneratedScenario:
    """One generated scenario: its YAML mapping and the map it runs on.

    ``scenario["map"]`` is the map's file name (``<map_name>.yaml``); :meth:`with_map` puts the
    path relative to the written scenario file in its place. ``grid`` is the random room to save
    (shared by every scenario of that room), or ``None`` for the caller's office map.
    """

    name: str
    map_name: str
    scenario: dict[str, Any]
    grid: OccupancyGrid | None
    kind: ScenarioKind

    def with_map(self, map_path: str) -> dict[str, Any]:
        """The scenario mapping with ``map`` set to ``map_path`` (key order kept)."""
        return {key: (map_path if key == "map" else value) for key, value in self.scenario.items()}


@numba.njit(cache=True)
def _flood(mask: BoolArray, row: int, col: int) -> BoolArray:
    """Cells of ``mask`` 4-connected to ``(row, col)`` (iterative, each cell pushed once)."""
    h, w = mask.shape
    seen = np.zeros((h, w), dtype=np.bool_)
    stack = np.empty(h * w, dtype=np.int64)
    seen[row, col] = True
    stack[0] = row * w + col
    top = 1
    while top > 0:
        top -= 1
        r, c = divmod(stack[top], w)
        for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            rr, cc = r + dr, c + dc
            if 0 <= rr < h and 0 <= cc < w and mask[rr, cc] and not seen[rr, cc]:
                seen[rr, cc] = True
                stack[top] = rr * w + cc
                top += 1
    return seen


def _first_cell(mask: BoolArray) -> tuple[int, int] | None:
    flat = np.flatnonzero(mask)
    if flat.size == 0:
        return None
    row, col = divmod(int(flat[0]), mask.shape[1])
    return row, col


def _one_region(mask: BoolArray) -> bool:
    """Whether the true cells of ``mask`` form one non-empty 4-connected region."""
    seed = _first_cell(mask)
    return seed is not None and int(_flood(mask, *seed).sum()) == int(mask.sum())


def _uniform(rng: np.random.Generator, bounds: Range) -> float:
    return float(rng.uniform(bounds[0], bounds[1]))


def _count(rng: np.random.Generator, bounds: tuple[int, int]) -> int:
    return int(rng.integers(bounds[0], bounds[1] + 1))


class _RoomCanvas:
    """Cell-centre coordinates of a square room, for painting boxes and discs in metres."""

    def __init__(self, p: RoomParams) -> None:
        self.p = p
        n = round(p.size / p.resolution)
        centres = (np.arange(n) + 0.5) * p.resolution
        self.xs = centres[np.newaxis, :]
        self.ys = centres[:, np.newaxis]

    def box(self, x0: float, y0: float, x1: float, y1: float) -> BoolArray:
        inside: BoolArray = (self.xs >= x0) & (self.xs < x1) & (self.ys >= y0) & (self.ys < y1)
        return inside

    def disc(self, cx: float, cy: float, radius: float) -> BoolArray:
        inside: BoolArray = (self.xs - cx) ** 2 + (self.ys - cy) ** 2 <= radius**2
        return inside


def _partition(rng: np.random.Generator, canvas: _RoomCanvas) -> BoolArray:
    """A wall of the outer-wall thickness from a random outer wall into the room."""
    p = canvas.p
    length = _uniform(rng, p.partition_length) * p.size
    at = _uniform(rng, (0.25 * p.size, 0.75 * p.size))
    side = int(rng.integers(4))  # 0 south, 1 north, 2 west, 3 east
    lo, hi = (0.0, length) if side in (0, 2) else (p.size - length, p.size)
    if side < 2:
        return canvas.box(at, lo, at + p.wall, hi)
    return canvas.box(lo, at, hi, at + p.wall)


def _box(rng: np.random.Generator, canvas: _RoomCanvas) -> BoolArray:
    p = canvas.p
    w, h = _uniform(rng, p.box_side), _uniform(rng, p.box_side)
    x0 = _uniform(rng, (p.wall, p.size - p.wall - w))
    y0 = _uniform(rng, (p.wall, p.size - p.wall - h))
    return canvas.box(x0, y0, x0 + w, y0 + h)


def _disc(rng: np.random.Generator, canvas: _RoomCanvas) -> BoolArray:
    p = canvas.p
    radius = _uniform(rng, p.disc_radius)
    cx = _uniform(rng, (p.wall + radius, p.size - p.wall - radius))
    cy = _uniform(rng, (p.wall + radius, p.size - p.wall - radius))
    return canvas.disc(cx, cy, radius)


def _clutter(rng: np.random.Generator, canvas: _RoomCanvas) -> Iterator[BoolArray]:
    """Partitions first, then boxes and discs in a random order."""
    p = canvas.p
    for _ in range(_count(rng, p.partitions)):
        yield _partition(rng, canvas)
    kinds = [_box] * _count(rng, p.boxes) + [_disc] * _count(rng, p.discs)
    for index in rng.permutation(len(kinds)):
        yield kinds[index](rng, canvas)


def _passable(data: npt.NDArray[np.int8], p: RoomParams) -> bool:
    """Whether the cells a disc of ``p.passage`` radius may centre on form one region."""
    grid = OccupancyGrid(data, p.resolution, (0.0, 0.0, 0.0))
    params = InflationParams(robot_radius=p.passage, inflation_radius=p.passage)
    return _one_region(inflate(grid, params).traversable)


def random_room(rng: np.random.Generator, params: RoomParams | None = None) -> OccupancyGrid:
    """A cluttered square room (origin (0, 0), outer walls) whose free space is one region.

    Clutter that would disconnect the free space for a disc of ``params.passage`` is skipped;
    free pockets left behind clutter (unreachable even for a point) are filled as occupied.
    """
    p = params or RoomParams()
    canvas = _RoomCanvas(p)
    n = canvas.xs.shape[1]
    wall = max(1, round(p.wall / p.resolution))
    data = np.full((n, n), OCCUPIED, dtype=np.int8)
    data[wall:-wall, wall:-wall] = FREE
    for mask in _clutter(rng, canvas):
        trial = data.copy()
        trial[mask] = OCCUPIED
        if _passable(trial, p):
            data = trial
    grid = OccupancyGrid(data, p.resolution, (0.0, 0.0, 0.0))
    passage = InflationParams(robot_radius=p.passage, inflation_radius=p.passage)
    seed = _first_cell(inflate(grid, passage).traversable)
    if seed is None:
        raise GenerationError(f"room of size {p.size} m has no room for passage {p.passage} m")
    free = data == FREE
    data = np.where(free & ~_flood(free, *seed), OCCUPIED, data).astype(np.int8)
    return OccupancyGrid(data, p.resolution, (0.0, 0.0, 0.0))


@dataclass
class _MapContext:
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

    def disc_free(self, points: FloatArray, radius: float) -> bool:
        """Whether discs of ``radius`` at all ``points`` stay in known-free cells, off walls.

        The clearance is between cell centres, so one cell of slack covers the disc's offset
        from its cell centre and the obstacle square's half width.
        """
        clearance = self.costmap(0.0)
        cells = self.grid.world_to_cells(points)
        rows, cols = cells[:, 0], cells[:, 1]
        inside = (rows >= 0) & (rows < self.grid.height) & (cols >= 0) & (cols < self.grid.width)
        if not inside.all():
            return False
        known = self.grid.data[rows, cols] == FREE
        clear = clearance.clearance[rows, cols] >= radius + self.grid.resolution
        return bool(np.all(known & clear))


def _round(point: npt.ArrayLike) -> Point:
    x, y = np.asarray(point, dtype=np.float64)
    return round(float(x), DECIMALS), round(float(y), DECIMALS)


def _segment_distance(p: Point, a: Point, b: Point) -> float:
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


def _path_ok(
    ctx: _MapContext,
    legs: list[tuple[Point, Point]],
    radius: float,
    keep: list[tuple[Point, float]],
) -> bool:
    """Every leg is free for the disc and keeps each ``(point, distance)`` clearance."""
    step = 0.5 * ctx.grid.resolution
    for a, b in legs:
        if any(_segment_distance(p, a, b) < d for p, d in keep):
            return False
        n = max(2, math.ceil(math.dist(a, b) / step) + 1)
        samples = np.linspace(a, b, n)
        if not ctx.disc_free(samples, radius):
            return False
    return True


def _route_point(path: FloatArray, s: float) -> tuple[FloatArray, FloatArray]:
    """Point at arc length ``s`` along ``path`` and the unit tangent there."""
    steps = np.linalg.norm(np.diff(path, axis=0), axis=1)
    cum = np.concatenate(([0.0], np.cumsum(steps)))
    i = int(np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(steps) - 1))
    while steps[i] == 0.0 and i > 0:
        i -= 1
    f = (s - cum[i]) / steps[i] if steps[i] > 0.0 else 0.0
    tangent = (path[i + 1] - path[i]) / steps[i]
    return path[i] + f * (path[i + 1] - path[i]), tangent


def _crossing_obstacle(
    rng: np.random.Generator,
    ctx: _MapContext,
    path: FloatArray,
    keep: list[Point],
    robot_radius: float,
    p: ScenarioParams,
) -> dict[str, Any] | None:
    """A disc shuttling or looping across the route at a random point, or ``None`` if invalid."""
    radius = round(_uniform(rng, p.obstacle_radius), DECIMALS)
    speed = round(_uniform(rng, p.obstacle_speed), DECIMALS)
    motion = Motion.PINGPONG if rng.random() < 0.5 else Motion.LOOP
    total = float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
    centre, tangent = _route_point(path, _uniform(rng, p.route_window) * total)
    normal = np.array([-tangent[1], tangent[0]])
    a = centre - _uniform(rng, p.crossing_half_length) * normal
    b = centre + _uniform(rng, p.crossing_half_length) * normal
    points = [a, b]
    if motion is Motion.LOOP:
        depth = _uniform(rng, p.loop_depth) * (1.0 if rng.random() < 0.5 else -1.0)
        points += [b + depth * tangent, a + depth * tangent]
    waypoints = [_round(q) for q in points]
    margin = robot_radius + radius + p.keep_out
    if not _path_ok(ctx, travelled_legs(waypoints, motion), radius, [(q, margin) for q in keep]):
        return None
    return {
        "radius": radius,
        "speed": speed,
        "motion": str(motion),
        "waypoints": [list(q) for q in waypoints],
    }


def _obstacles(
    rng: np.random.Generator,
    ctx: _MapContext,
    path: FloatArray,
    keep: list[Point],
    robot_radius: float,
    horizon: float,
    p: ScenarioParams,
) -> list[dict[str, Any]]:
    """Up to a drawn number of crossing obstacles (fewer where the route leaves no room), each
    keeping ``obstacle_gap`` from the ones before it over ``horizon`` seconds."""
    times = np.arange(0.0, horizon + GAP_STEP, GAP_STEP)
    found: list[dict[str, Any]] = []
    tracks: list[tuple[FloatArray, float]] = []
    for _ in range(_count(rng, p.obstacle_count)):
        for _ in range(p.obstacle_attempts):
            obstacle = _crossing_obstacle(rng, ctx, path, keep, robot_radius, p)
            if obstacle is None:
                continue
            track, radius = _track(obstacle, times), obstacle["radius"]
            if all(
                np.hypot(*(track - other).T).min() >= radius + other_radius + p.obstacle_gap
                for other, other_radius in tracks
            ):
                found.append(obstacle)
                tracks.append((track, radius))
                break
    return found


def _standing_obstacle(
    rng: np.random.Generator,
    ctx: _MapContext,
    path: FloatArray,
    ends: tuple[Point, Point],
    robot_radius: float,
    p: ScenarioParams,
) -> dict[str, Any] | None:
    """A still disc on or beside the route, maybe appearing, or ``None`` if invalid."""
    radius = round(_uniform(rng, p.standing_radius), DECIMALS)
    total = float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1)))
    centre, tangent = _route_point(path, _uniform(rng, p.route_window) * total)
    normal = np.array([-tangent[1], tangent[0]])
    spot = _round(centre + _uniform(rng, (-p.standing_offset, p.standing_offset)) * normal)
    clear = robot_radius + radius + p.keep_out
    if not ctx.disc_free(np.array([spot]), radius) or min(math.dist(spot, q) for q in ends) < clear:
        return None
    obstacle: dict[str, Any] = {"radius": radius, "waypoints": [list(spot)]}
    if rng.random() < p.standing_appear:  # the robot needs longer than this to come that near
        latest = (math.dist(spot, ends[0]) - clear) / ROBOT_SPEED
        obstacle |= {"appear": True, "start_time": round(_uniform(rng, (0.3, 0.9)) * latest, 1)}
    return obstacle


def _overlap(a: dict[str, Any], b: dict[str, Any], gap: float) -> bool:
    """Whether two standing obstacles come nearer than ``gap`` edge to edge."""
    return math.dist(a["waypoints"][0], b["waypoints"][0]) < a["radius"] + b["radius"] + gap


def _reachable(
    ctx: _MapContext, ends: tuple[Point, Point], radius: float, discs: list[dict[str, Any]]
) -> bool:
    """Whether A* joins the ends for a disc of ``radius`` on the map with ``discs`` drawn in
    (every cell whose centre is within a disc's radius plus half a cell)."""
    grid = ctx.grid
    data = grid.data.copy()
    rows, cols = np.indices(data.shape)
    xs = grid.origin[0] + (cols + 0.5) * grid.resolution
    ys = grid.origin[1] + (rows + 0.5) * grid.resolution
    for disc in discs:
        (cx, cy), reach = disc["waypoints"][0], disc["radius"] + 0.5 * grid.resolution
        data[(xs - cx) ** 2 + (ys - cy) ** 2 <= reach * reach] = OCCUPIED
    blocked = OccupancyGrid(data, grid.resolution, grid.origin)
    costmap = inflate(blocked, InflationParams(robot_radius=radius, inflation_radius=radius))
    return plan_path(costmap, ends[0], ends[1], ROUTE_PLANNER).ok


def _standing(
    rng: np.random.Generator,
    ctx: _MapContext,
    path: FloatArray,
    ends: tuple[Point, Point],
    radii: tuple[float, float],
    p: ScenarioParams,
) -> list[dict[str, Any]]:
    """Up to a drawn number of standing obstacles (:func:`_standing_obstacle`), ``obstacle_gap``
    apart, each kept only if the goal stays reachable for the planning radius;
    ``radii = (robot, planning)``."""
    found: list[dict[str, Any]] = []
    for _ in range(_count(rng, p.standing_count)):
        for _ in range(p.obstacle_attempts):
            obstacle = _standing_obstacle(rng, ctx, path, ends, radii[0], p)
            if obstacle is None or any(
                _overlap(obstacle, other, p.obstacle_gap) for other in found
            ):
                continue
            if _reachable(ctx, ends, radii[1], [*found, obstacle]):
                found.append(obstacle)
                break
    return found


def _track(obstacle: dict[str, Any], times: FloatArray) -> FloatArray:
    """Centres (n, 2) of a generated obstacle at ``times``, as the simulator moves it."""
    moving = MovingObstacle(
        radius=obstacle["radius"],
        waypoints=tuple(tuple(q) for q in obstacle["waypoints"]),
        speed=obstacle["speed"],
        motion=Motion(obstacle["motion"]),
    )
    return np.array([moving.state(float(t))[0] for t in times])


def _draw(
    rng: np.random.Generator,
    ctx: _MapContext,
    name: str,
    map_name: str,
    seed: int,
    kind: ScenarioKind,
    p: ScenarioParams,
    standing_rng: np.random.Generator,
) -> dict[str, Any]:
    """Start, goal, robot radius and the ``kind``'s obstacles (crossing ones, or standing ones
    drawn from ``standing_rng``), all validated."""
    grid = ctx.grid
    for _ in range(p.attempts):
        robot_radius = float(p.robot_radii[int(rng.integers(len(p.robot_radii)))])
        planning_radius = robot_radius + p.planning_margin
        cells = ctx.free_cells(planning_radius)
        picks = cells[rng.integers(len(cells), size=2)]
        start, goal = (_round(grid.cell_to_world(divmod(int(c), grid.width))) for c in picks)
        yaw = round(_uniform(rng, (-math.pi, math.pi)), 4)
        if math.dist(start, goal) < p.min_distance:
            continue
        plan = plan_path(ctx.costmap(planning_radius), start, goal, ROUTE_PLANNER)
        if not plan.ok or plan.route is None:
            continue
        timeout = float(10 * math.ceil((60.0 + 4.0 * plan.route.length_m) / 10))
        obstacles: list[dict[str, Any]] = []
        if kind is ScenarioKind.DYNAMIC:
            obstacles = _obstacles(rng, ctx, plan.path, [start, goal], robot_radius, timeout, p)
        elif kind is ScenarioKind.STANDING:
            radii = (robot_radius, planning_radius)
            obstacles = _standing(standing_rng, ctx, plan.path, (start, goal), radii, p)
        if kind is not ScenarioKind.STATIC and not obstacles:
            continue
        scenario: dict[str, Any] = {
            "name": name,
            "map": f"{map_name}.yaml",
            "start": [start[0], start[1], yaw],
            "goal": list(goal),
            "robot": {"radius": robot_radius},
        }
        if obstacles:
            scenario["obstacles"] = obstacles
        scenario["timeout"] = timeout
        scenario["seed"] = seed
        return scenario
    raise GenerationError(f"{name}: no valid start/goal on {map_name} in {p.attempts} attempts")


def generate_scenarios(
    seed: int,
    count: int,
    office_grid: OccupancyGrid,
    params: ScenarioParams | None = None,
    room: RoomParams | None = None,
) -> list[GeneratedScenario]:
    """``count`` scenarios: by index ``i % 4`` office static, office dynamic, room static, room
    dynamic (so half office, half random rooms, half with moving obstacles), every other
    static pair standing instead (``i % 8`` 4 and 6: a quarter of the set); each random room is
    shared by ``params.scenarios_per_room`` consecutive room scenarios."""
    p = params or ScenarioParams()
    office = _MapContext(office_grid)
    rooms: dict[int, _MapContext] = {}
    out: list[GeneratedScenario] = []
    for i in range(count):
        kind = ScenarioKind.DYNAMIC if i % 2 else ScenarioKind.STATIC
        if kind is ScenarioKind.STATIC and i % 8 >= 4:
            kind = ScenarioKind.STANDING
        if i % 4 < 2:
            ctx, map_name = office, "office"
        else:
            k = (2 * (i // 4) + i % 4 - 2) // p.scenarios_per_room
            if k not in rooms:
                rooms[k] = _MapContext(random_room(np.random.default_rng([seed, 1, k]), room))
            ctx, map_name = rooms[k], f"room_{k:02d}"
        name = f"gen{i:03d}_{map_name}_{kind}"
        rng, standing_rng = (np.random.default_rng([seed, stream, i]) for stream in (0, 2))
        scenario = _draw(rng, ctx, name, map_name, i, kind, p, standing_rng)
        grid = None if ctx is office else ctx.grid
        out.append(GeneratedScenario(name, map_name, scenario, grid, kind))
    return out
