"""Seeded benchmark scenarios: cluttered random rooms; start, goal and obstacles on a map.

Pure: a seed in, :class:`~zenav.grid.OccupancyGrid` rooms and scenario mappings (the YAML keys of
:mod:`zenav.sim.scenario`) out; ``zenav scenarios generate`` writes them. Scenario ``i`` and room
``k`` each draw from their own generator, seeded by ``(seed, 0, i)`` and ``(seed, 1, k)``, so a
shorter run reproduces the first scenarios of a longer one exactly; a standing scenario's
obstacles draw from ``(seed, 2, i)``, so its start and goal are those of a static one.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numba
import numpy as np
import numpy.typing as npt

from zenav.choices import ScenarioKind
from zenav.costmap import InflationParams, inflate, with_obstacles
from zenav.grid import FREE, OCCUPIED, OccupancyGrid
from zenav.planning.global_planner import plan_path
from zenav.sim.obstacles import Motion
from zenav.sim.placement import (
    DECIMALS,
    ROUTE_PLANNER,
    FloatArray,
    GenerationError,
    MapContext,
    Point,
    Range,
    Traffic,
    draw_count,
    draw_endpoints,
    path_length,
    path_ok,
    round_point,
    route_point,
    scenario_mapping,
    travelled_legs,
    uniform,
)
from zenav.sim.robot import SIMULATED_ROBOT

BoolArray = npt.NDArray[np.bool_]

ROBOT_SPEED = SIMULATED_ROBOT.max_speed
"""The generated robots' top speed (the default): an appearing obstacle appears before the
robot can be near it."""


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
    (shared by every scenario of that room), or ``None`` for a map the set does not write: the
    caller's office map, or ``map_ref``, a map named as it is (``$ZENAV_DATA/maps/...``).
    """

    name: str
    map_name: str
    scenario: dict[str, Any]
    grid: OccupancyGrid | None
    kind: ScenarioKind
    map_ref: str | None = None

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
    length = uniform(rng, p.partition_length) * p.size
    at = uniform(rng, (0.25 * p.size, 0.75 * p.size))
    side = int(rng.integers(4))  # 0 south, 1 north, 2 west, 3 east
    lo, hi = (0.0, length) if side in (0, 2) else (p.size - length, p.size)
    if side < 2:
        return canvas.box(at, lo, at + p.wall, hi)
    return canvas.box(lo, at, hi, at + p.wall)


def _box(rng: np.random.Generator, canvas: _RoomCanvas) -> BoolArray:
    p = canvas.p
    w, h = uniform(rng, p.box_side), uniform(rng, p.box_side)
    x0 = uniform(rng, (p.wall, p.size - p.wall - w))
    y0 = uniform(rng, (p.wall, p.size - p.wall - h))
    return canvas.box(x0, y0, x0 + w, y0 + h)


def _disc(rng: np.random.Generator, canvas: _RoomCanvas) -> BoolArray:
    p = canvas.p
    radius = uniform(rng, p.disc_radius)
    cx = uniform(rng, (p.wall + radius, p.size - p.wall - radius))
    cy = uniform(rng, (p.wall + radius, p.size - p.wall - radius))
    return canvas.disc(cx, cy, radius)


def _clutter(rng: np.random.Generator, canvas: _RoomCanvas) -> Iterator[BoolArray]:
    """Partitions first, then boxes and discs in a random order."""
    p = canvas.p
    for _ in range(draw_count(rng, p.partitions)):
        yield _partition(rng, canvas)
    kinds = [_box] * draw_count(rng, p.boxes) + [_disc] * draw_count(rng, p.discs)
    for index in rng.permutation(len(kinds)):
        yield kinds[index](rng, canvas)


def random_room(rng: np.random.Generator, params: RoomParams | None = None) -> OccupancyGrid:
    """A cluttered square room (origin (0, 0), outer walls) whose free space is one region.

    Clutter that would disconnect the free space for a disc of ``params.passage`` is skipped
    (the passage costmap is updated round each item, :func:`~zenav.costmap.with_obstacles`);
    free pockets left behind clutter (unreachable even for a point) are filled as occupied.
    """
    p = params or RoomParams()
    canvas = _RoomCanvas(p)
    n = canvas.xs.shape[1]
    wall = max(1, round(p.wall / p.resolution))
    data = np.full((n, n), OCCUPIED, dtype=np.int8)
    data[wall:-wall, wall:-wall] = FREE
    passage = InflationParams(robot_radius=p.passage, inflation_radius=p.passage)
    costmap = inflate(OccupancyGrid(data, p.resolution, (0.0, 0.0, 0.0)), passage)
    for mask in _clutter(rng, canvas):
        added = np.argwhere(mask & (costmap.grid.data != OCCUPIED))
        if len(added):
            trial = with_obstacles(costmap, added)
            if _one_region(trial.traversable):
                costmap = trial
    seed = _first_cell(costmap.traversable)
    if seed is None:
        raise GenerationError(f"room of size {p.size} m has no room for passage {p.passage} m")
    data = costmap.grid.data
    free = data == FREE
    data = np.where(free & ~_flood(free, *seed), OCCUPIED, data).astype(np.int8)
    return OccupancyGrid(data, p.resolution, (0.0, 0.0, 0.0))


def _crossing_obstacle(
    rng: np.random.Generator,
    ctx: MapContext,
    path: FloatArray,
    keep: list[Point],
    robot_radius: float,
    p: ScenarioParams,
) -> dict[str, Any] | None:
    """A disc shuttling or looping across the route at a random point, or ``None`` if invalid."""
    radius = round(uniform(rng, p.obstacle_radius), DECIMALS)
    speed = round(uniform(rng, p.obstacle_speed), DECIMALS)
    motion = Motion.PINGPONG if rng.random() < 0.5 else Motion.LOOP
    total = path_length(path)
    centre, tangent = route_point(path, uniform(rng, p.route_window) * total)
    normal = np.array([-tangent[1], tangent[0]])
    a = centre - uniform(rng, p.crossing_half_length) * normal
    b = centre + uniform(rng, p.crossing_half_length) * normal
    points = [a, b]
    if motion is Motion.LOOP:
        depth = uniform(rng, p.loop_depth) * (1.0 if rng.random() < 0.5 else -1.0)
        points += [b + depth * tangent, a + depth * tangent]
    waypoints = [round_point(q) for q in points]
    margin = robot_radius + radius + p.keep_out
    if not path_ok(ctx, travelled_legs(waypoints, motion), radius, [(q, margin) for q in keep]):
        return None
    return {
        "radius": radius,
        "speed": speed,
        "motion": str(motion),
        "waypoints": [list(q) for q in waypoints],
    }


def _obstacles(
    rng: np.random.Generator,
    ctx: MapContext,
    path: FloatArray,
    keep: list[Point],
    robot_radius: float,
    horizon: float,
    p: ScenarioParams,
) -> list[dict[str, Any]]:
    """Up to a drawn number of crossing obstacles (fewer where the route leaves no room), each
    keeping ``obstacle_gap`` from the ones before it over ``horizon`` seconds."""
    traffic = Traffic(horizon, p.obstacle_gap)
    for _ in range(draw_count(rng, p.obstacle_count)):
        for _ in range(p.obstacle_attempts):
            obstacle = _crossing_obstacle(rng, ctx, path, keep, robot_radius, p)
            if obstacle is not None and traffic.add(obstacle):
                break
    return traffic.obstacles


def _standing_obstacle(
    rng: np.random.Generator,
    ctx: MapContext,
    path: FloatArray,
    ends: tuple[Point, Point],
    robot_radius: float,
    p: ScenarioParams,
) -> dict[str, Any] | None:
    """A still disc on or beside the route, maybe appearing, or ``None`` if invalid."""
    radius = round(uniform(rng, p.standing_radius), DECIMALS)
    total = path_length(path)
    centre, tangent = route_point(path, uniform(rng, p.route_window) * total)
    normal = np.array([-tangent[1], tangent[0]])
    spot = round_point(centre + uniform(rng, (-p.standing_offset, p.standing_offset)) * normal)
    clear = robot_radius + radius + p.keep_out
    if not ctx.disc_free(np.array([spot]), radius) or min(math.dist(spot, q) for q in ends) < clear:
        return None
    obstacle: dict[str, Any] = {"radius": radius, "waypoints": [list(spot)]}
    if rng.random() < p.standing_appear:  # the robot needs longer than this to come that near
        latest = (math.dist(spot, ends[0]) - clear) / ROBOT_SPEED
        obstacle |= {"appear": True, "start_time": round(uniform(rng, (0.3, 0.9)) * latest, 1)}
    return obstacle


def _overlap(a: dict[str, Any], b: dict[str, Any], gap: float) -> bool:
    """Whether two standing obstacles come nearer than ``gap`` edge to edge."""
    return math.dist(a["waypoints"][0], b["waypoints"][0]) < a["radius"] + b["radius"] + gap


def _reachable(
    ctx: MapContext, ends: tuple[Point, Point], radius: float, discs: list[dict[str, Any]]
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
    ctx: MapContext,
    path: FloatArray,
    ends: tuple[Point, Point],
    radii: tuple[float, float],
    p: ScenarioParams,
) -> list[dict[str, Any]]:
    """Up to a drawn number of standing obstacles (:func:`_standing_obstacle`), ``obstacle_gap``
    apart, each kept only if the goal stays reachable for the planning radius;
    ``radii = (robot, planning)``."""
    found: list[dict[str, Any]] = []
    for _ in range(draw_count(rng, p.standing_count)):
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


def _draw(
    rng: np.random.Generator,
    ctx: MapContext,
    name: str,
    map_name: str,
    seed: int,
    kind: ScenarioKind,
    p: ScenarioParams,
    standing_rng: np.random.Generator,
) -> dict[str, Any]:
    """Start, goal, robot radius and the ``kind``'s obstacles (crossing ones, or standing ones
    drawn from ``standing_rng``), all validated."""
    for _ in range(p.attempts):
        ends = draw_endpoints(
            rng, ctx, p.robot_radii, p.planning_margin, (p.min_distance, math.inf)
        )
        if ends is None:
            continue
        obstacles: list[dict[str, Any]] = []
        if kind is ScenarioKind.DYNAMIC:
            keep = [ends.start, ends.goal]
            obstacles = _obstacles(rng, ctx, ends.path, keep, ends.robot_radius, ends.timeout, p)
        elif kind is ScenarioKind.STANDING:
            radii = (ends.robot_radius, ends.planning_radius)
            obstacles = _standing(standing_rng, ctx, ends.path, (ends.start, ends.goal), radii, p)
        if kind is not ScenarioKind.STATIC and not obstacles:
            continue
        return scenario_mapping(name, map_name, ends, obstacles, seed)
    raise GenerationError(
        f"{name}: no start and goal {p.min_distance:g} m or more apart, free for the robot and "
        f"joined by a path, on {map_name} in {p.attempts} attempts; give a map with more free space"
    )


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
    office = MapContext(office_grid)
    rooms: dict[int, MapContext] = {}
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
                rooms[k] = MapContext(random_room(np.random.default_rng([seed, 1, k]), room))
            ctx, map_name = rooms[k], f"room_{k:02d}"
        name = f"gen{i:03d}_{map_name}_{kind}"
        rng, standing_rng = (np.random.default_rng([seed, stream, i]) for stream in (0, 2))
        scenario = _draw(rng, ctx, name, map_name, i, kind, p, standing_rng)
        grid = None if ctx is office else ctx.grid
        out.append(GeneratedScenario(name, map_name, scenario, grid, kind))
    return out
