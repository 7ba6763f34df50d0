"""The ``oncoming`` family: walkers coming head-on down the robot's own route, alone or in pairs.

Each walker paces back and forth along a stretch of the robot's A* route, starting at the far
end so that it meets the robot head-on first. Walkers of one scenario walk side by side, each
on its own line parallel to the route (``gap`` apart edge to edge), so they pass each other and
never through each other; everywhere along their stretch the corridor leaves the robot room to
pass them on one side (two planning radii between the walkers and the wall).

By index ``i % 4``: a generated corridor (:mod:`zenav.sim.families.corridors`) with one walker,
a corridor with a pair (level or staggered), and the two building maps of :data:`BUILDINGS`
with one to three walkers each on its own stretch and pace. A building scenario's route runs
through the map's known free space (all but 5 % of it: Willow Garage's walls are grey, unknown
to a trinary map, and a route hugs them). Scenario ``i`` draws from ``(seed, 0, i)`` and
corridor ``k`` from ``(seed, 1, k)``.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import partial
from typing import Any

import numpy as np

from zenav.choices import ScenarioFamily
from zenav.grid import FREE, OccupancyGrid
from zenav.sim.families.corridors import CorridorParams, corridor
from zenav.sim.families.course import CourseParams, DrawnMaps, draw_scenario, family_scenario
from zenav.sim.generate import GeneratedScenario
from zenav.sim.obstacles import Motion
from zenav.sim.placement import (
    DECIMALS,
    Endpoints,
    FloatArray,
    GenerationError,
    MapContext,
    Range,
    Traffic,
    draw_count,
    path_ok,
    round_point,
    route_point,
    travelled_legs,
    uniform,
    wall_radius,
)

BUILDINGS = {
    "warehouse": "$ZENAV_DATA/maps/nav2/warehouse.yaml",
    "willow": "$ZENAV_DATA/maps/willow/willow-2010-02-18-0.10.yaml",
}
"""The real building maps (third-party, never copied: named through the data folder)."""


@dataclass(frozen=True)
class WalkerParams:
    """Walkers along the route (m, m/s). ``together``: one stretch and pace for all, the second
    ``stagger`` behind the first (0 for level); otherwise each draws its own. A stretch is at
    least ``min_stretch`` long and keeps ``robot radius + radius + keep_out`` from the start and
    the goal; ``offset`` moves the group's centre line off the route's. A route whose share of
    points in known free cells is below ``known_route`` is refused: a building map's unknown
    space is no corridor (the simulator and the navigator treat it as free)."""

    walkers: tuple[int, int] = (1, 1)
    together: bool = False
    radius: Range = (0.2, 0.3)
    speed: Range = (0.4, 1.0)
    gap: Range = (0.1, 0.3)
    offset: Range = (-0.2, 0.2)
    stagger: Range = (0.0, 0.0)
    min_stretch: float = 4.0
    keep_out: float = 0.3
    obstacle_gap: float = 0.1
    planning_margin: float = 0.1
    known_route: float = 0.95
    attempts: int = 40


BUILDING_ATTEMPTS = 5000
"""Course draws on a building map before giving up: on Willow Garage about one draw in 400 has
a route through known free space with room for its walkers, so 500 draws failed one scenario in
four or so (seed 13); 5000 fail about one in 250,000, in about 17 s at worst."""

ALONE = WalkerParams()
PAIR = WalkerParams(walkers=(2, 2), together=True, stagger=(0.0, 1.5))
CROWD = WalkerParams(walkers=(1, 3))


def simplify(points: FloatArray, tolerance: float) -> FloatArray:
    """The polyline ``points`` with every vertex within ``tolerance`` (m) of the chord of its
    neighbours dropped (Ramer-Douglas-Peucker); the ends stay."""
    keep = np.zeros(len(points), dtype=bool)
    keep[[0, -1]] = True
    spans = [(0, len(points) - 1)]
    while spans:
        a, b = spans.pop()
        if b - a < 2:
            continue
        chord = points[b] - points[a]
        rel = points[a + 1 : b] - points[a]
        length = math.hypot(*chord)
        cross = np.abs(chord[0] * rel[:, 1] - chord[1] * rel[:, 0])
        off = cross / length if length > 0.0 else np.hypot(*rel.T)
        i = int(np.argmax(off))
        if off[i] > tolerance:
            keep[a + 1 + i] = True
            spans += [(a, a + 1 + i), (a + 1 + i, b)]
    return points[keep]


def _offset(line: FloatArray, by: float) -> FloatArray:
    """``line`` moved ``by`` (m) to its left, each vertex along its mean segment normal."""
    tangents = np.diff(line, axis=0)
    tangents /= np.hypot(*tangents.T)[:, np.newaxis]
    at = np.vstack([tangents[:1], tangents[:-1] + tangents[1:], tangents[-1:]])
    at /= np.hypot(*at.T)[:, np.newaxis]
    return line + by * np.column_stack([-at[:, 1], at[:, 0]])


def _stretch(ends: Endpoints, lo: float, hi: float) -> FloatArray:
    """The route between arc lengths ``lo`` and ``hi``, simplified to its turns."""
    steps = np.hypot(*np.diff(ends.path, axis=0).T)
    cum = np.concatenate(([0.0], np.cumsum(steps)))
    inner = ends.path[(cum > lo) & (cum < hi)]
    points = np.vstack([route_point(ends.path, lo)[0], inner, route_point(ends.path, hi)[0]])
    return simplify(points, 0.05)


def _room_to_pass(
    ctx: MapContext,
    ends: Endpoints,
    band: tuple[float, float],
    lo: float,
    hi: float,
    p: WalkerParams,
) -> bool:
    """Whether along the stretch ``lo``-``hi`` the free space beside the walkers' ``band``
    (lateral extent off the route, m, left positive) leaves the robot two planning radii on one
    side, sampled every 0.25 m."""
    need = 2.0 * (ends.robot_radius + p.planning_margin)
    for s in np.arange(lo, hi, 0.25):
        centre, tangent = route_point(ends.path, float(s))
        normal = np.array([-tangent[1], tangent[0]])
        left = ctx.free_reach(centre, normal, 0.0, band[1] + need + 0.1)
        right = ctx.free_reach(centre, -normal, 0.0, need - band[0] + 0.1)
        if max(left - band[1], right + band[0]) < need:
            return False
    return True


def _walker(line: FloatArray, radius: float, speed: float, delay: float) -> dict[str, Any]:
    """A walker pacing along ``line`` from its far end (the last point) back towards the start."""
    waypoints = [list(round_point(q)) for q in line[::-1]]
    walker: dict[str, Any] = {
        "radius": radius,
        "speed": speed,
        "motion": str(Motion.PINGPONG),
        "waypoints": waypoints,
    }
    if delay > 0.0:
        walker["start_time"] = delay
    return walker


def _group(
    rng: np.random.Generator, ctx: MapContext, ends: Endpoints, p: WalkerParams
) -> list[dict[str, Any]] | None:
    """One draw of the walkers, or ``None`` if it does not fit."""
    count = draw_count(rng, p.walkers)
    radii = [round(uniform(rng, p.radius), DECIMALS) for _ in range(count)]
    lateral = [uniform(rng, p.offset)]
    for before, after in itertools.pairwise(radii):
        lateral.append(lateral[-1] + before + uniform(rng, p.gap) + after)
    shift = (lateral[-1] - lateral[0]) / 2.0  # centre the group on the drawn offset
    lateral = [round(y - shift, DECIMALS) for y in lateral]
    band = (min(y - r for y, r in zip(lateral, radii, strict=True)),
            max(y + r for y, r in zip(lateral, radii, strict=True)))  # fmt: skip
    clear = max(
        ends.robot_radius + r + p.keep_out + abs(y) for r, y in zip(radii, lateral, strict=True)
    )
    lo, hi = clear + uniform(rng, (0.0, 1.0)), ends.route_length - clear
    if hi - lo < p.min_stretch:
        return None

    def stretch() -> tuple[float, float, float]:
        near = uniform(rng, (lo, hi - p.min_stretch))
        return near, uniform(rng, (near + p.min_stretch, hi)), uniform(rng, p.speed)

    shared, stagger = stretch(), uniform(rng, p.stagger)
    walkers = []
    for j, (radius, by) in enumerate(zip(radii, lateral, strict=True)):
        near, far, speed = shared if p.together or j == 0 else stretch()
        delay = round(stagger / speed, 1) if p.together and j else 0.0
        line = _offset(_stretch(ends, near, far), by)
        walker = _walker(line, radius, round(speed, DECIMALS), delay)
        margin = ends.robot_radius + radius + p.keep_out
        keep = [(ends.start, margin), (ends.goal, margin)]
        legs = travelled_legs([tuple(q) for q in walker["waypoints"]], Motion.PINGPONG)
        if not path_ok(ctx, legs, wall_radius(ctx, radius), keep):
            return None
        walkers.append(walker)
    if not _room_to_pass(ctx, ends, band, lo, hi, p):
        return None
    return walkers


def oncoming_walkers(
    rng: np.random.Generator, ctx: MapContext, ends: Endpoints, p: WalkerParams
) -> list[dict[str, Any]] | None:
    """Walkers head-on along the route of ``ends`` (a route ``p.known_route`` of whose points lie
    in known free cells), keeping their gaps over the whole run; ``None`` if ``p.attempts``
    draws all fail."""
    cells = ctx.grid.world_to_cells(ends.path)
    if np.mean(ctx.grid.data[cells[:, 0], cells[:, 1]] == FREE) < p.known_route:
        return None
    for _ in range(p.attempts):
        walkers = _group(rng, ctx, ends, p)
        if walkers is not None:
            traffic = Traffic(ends.timeout, p.obstacle_gap)
            if traffic.add_all(walkers):
                return traffic.obstacles
    return None


@dataclass(frozen=True)
class OncomingParams:
    """The family's courses (corridors and buildings), corridors and walker groups; a corridor
    is shared by the lone walker and the pair of one index group."""

    corridor_course: CourseParams = field(
        default_factory=lambda: CourseParams(robot_radius=0.22, distance=(8.0, 40.0))
    )
    building_course: CourseParams = field(
        default_factory=lambda: CourseParams(
            robot_radius=0.22, distance=(12.0, 34.0), attempts=BUILDING_ATTEMPTS
        )
    )
    corridor: CorridorParams = field(default_factory=CorridorParams)
    alone: WalkerParams = ALONE
    pair: WalkerParams = PAIR
    crowd: WalkerParams = CROWD


def generate_oncoming(
    seed: int,
    count: int,
    buildings: Mapping[str, OccupancyGrid],
    params: OncomingParams | None = None,
) -> list[GeneratedScenario]:
    """``count`` oncoming scenarios (see the module docstring); ``buildings`` holds the grids of
    the :data:`BUILDINGS` maps by name (a run of two or fewer draws none)."""
    p = params or OncomingParams()
    corridors = DrawnMaps(seed, lambda rng, k: corridor(rng, k % 2 == 1, p.corridor))
    halls: dict[str, MapContext] = {}
    out: list[GeneratedScenario] = []
    for i in range(count):
        rng = np.random.default_rng([seed, 0, i])
        if i % 4 < 2:
            k = i // 4
            ctx, map_name, course, ref = corridors[k], f"corridor_{k:02d}", p.corridor_course, None
            group, walkers = ("alone", p.alone) if i % 4 == 0 else ("pair", p.pair)
        else:
            map_name = list(BUILDINGS)[i % 4 - 2]
            if map_name not in buildings:
                raise GenerationError(
                    f"oncoming: the {map_name} map ({BUILDINGS[map_name]}) is not given"
                )
            ctx = halls.setdefault(map_name, MapContext(buildings[map_name]))
            course, group, walkers, ref = p.building_course, "crowd", p.crowd, BUILDINGS[map_name]
        name = f"oncoming{i:03d}_{map_name}_{group}"
        place = partial(oncoming_walkers, p=walkers)
        family = ScenarioFamily.ONCOMING
        scenario = draw_scenario(rng, ctx, name, map_name, i, family, course, place)
        grid = None if ref else ctx.grid
        out.append(family_scenario(name, map_name, scenario, grid, ref))
    return out
