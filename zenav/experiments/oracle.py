"""The space-time oracle: the earliest a robot that knows every obstacle's future could reach its
goal, the yardstick of ``zenav bench nav`` (a benchmark's limit, never used by a navigator).

The model is optimistic on purpose: a holonomic disc of the scenario's radius that moves at its
top speed from the first instant (no acceleration, no turning), may wait anywhere clear, and
sees the true map (the uninflated occupancy) and every obstacle's exact trajectory
(:meth:`MovingObstacle.state`, an appearing one absent before it appears). The goal is reachable
when the disc can come within the goal tolerance before the scenario's timeout without ever
overlapping a wall square or an obstacle disc (grown by ``gap``: a path that only avoids contact
passes walkers by millimetres, nearer than any navigator that keeps a margin would).

A time-expanded A* (:func:`zenav.experiments.spacetime.spacetime_astar`) searches (x, y, t):
positions on a lattice of ``resolution`` spacing with 16 moves, waits of ``wait`` seconds, the
heuristic the walls-only time to the goal. Every check is exact within the discretisation,
whose errors are bounded:

- a lattice path is at most 2.7 % longer than the straight line, and a start off the lattice
  first moves to a lattice node beside it (under ``resolution`` m);
- a wait lasts a whole ``wait`` step, and within one ``wait``-long time bucket a node's earliest
  arrival stands for its later ones (about one ``wait`` per wait of the answer);
- the obstacles are sampled every ``sample_period`` and move linearly in between; a turn's cut
  corner is made up by growing each disc by ``speed * sample_period / 2`` (3.5 mm at 0.7 m/s),
  so a path the oracle calls clear is clear of the true discs.

So the oracle's time is a little above the continuous optimum of its model, and its model far
kinder than a real robot's: a navigator's time over the oracle's is its price for knowing less.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np
import numpy.typing as npt
from scipy import ndimage

from zenav.choices import SimMode
from zenav.experiments.spacetime import (
    MOVES,
    UNDECIDED,
    capsule_hits,
    mark_reach,
    motion_hits,
    spacetime_astar,
    time_to_goal,
)
from zenav.grid import OccupancyGrid
from zenav.params import require_non_negative, require_positive
from zenav.planning.open_list import FOUND, NO_PATH
from zenav.sim.obstacles import MovingObstacle
from zenav.sim.scenario import Scenario


@dataclass(frozen=True)
class OracleParams:
    """The oracle's discretisation: ``resolution`` (m) the lattice spacing, ``wait`` (s) the
    wait step and time bucket, ``sample_period`` (s) the obstacles' sampling, ``max_states``
    the search's budget (past it the answer is undecided); and ``gap`` (m), the least gap it
    keeps to moving obstacles: 0 asks only for no contact, and its paths then brush walkers."""

    resolution: float = 0.05
    wait: float = 0.1
    sample_period: float = 0.01
    max_states: int = 6_000_000
    gap: float = 0.0

    def __post_init__(self) -> None:
        require_positive(self, "resolution", "wait", "sample_period", "max_states")
        require_non_negative(self, "gap")


class OracleStatus(StrEnum):
    SOLVED = "solved"
    """The goal is reachable without contact: ``arrival_time_s`` is the earliest arrival."""
    UNREACHABLE = "unreachable"
    """No contact-free way reaches the goal before the timeout."""
    UNDECIDED = "undecided"
    """The search used up ``max_states`` first."""


@dataclass(frozen=True, eq=False)
class OracleResult:
    """The oracle's answer: ``path`` rows ``[t, x, y]`` (s, m) from the start to the goal
    (empty unless solved), ``expansions`` the states expanded, ``states`` those opened."""

    status: OracleStatus
    arrival_time_s: float
    path: npt.NDArray[np.float64] = field(default_factory=lambda: np.empty((0, 3)))
    expansions: int = 0
    states: int = 0

    @property
    def solved(self) -> bool:
        return self.status is OracleStatus.SOLVED


def scenario_oracle(scenario: Scenario, params: OracleParams | None = None) -> OracleResult:
    """:func:`earliest_arrival` for ``scenario``: its map, robot, obstacles and timeout (in
    geometric mode the point robot's speed, ``step / dt``)."""
    speed = scenario.robot.max_speed
    if scenario.mode is SimMode.GEOMETRIC:
        speed = scenario.step / scenario.dt
    return earliest_arrival(
        scenario.load_map(),
        scenario.robot.radius,
        speed,
        (scenario.start.x, scenario.start.y),
        scenario.goal,
        scenario.goal_tolerance,
        scenario.obstacles,
        scenario.timeout,
        params,
    )


def earliest_arrival(
    grid: OccupancyGrid,
    radius: float,
    speed: float,
    start: tuple[float, float],
    goal: tuple[float, float],
    tolerance: float,
    obstacles: tuple[MovingObstacle, ...],
    horizon: float,
    params: OracleParams | None = None,
) -> OracleResult:
    """The earliest time (s) a disc of ``radius`` at ``speed`` (m/s) leaving ``start`` at time 0
    comes within ``tolerance`` of ``goal`` by ``horizon`` without contact (module docstring)."""
    params = params or OracleParams()
    occupied = grid.occupied()
    res, ox, oy = grid.resolution, grid.origin[0], grid.origin[1]
    sx, sy = start
    h = params.resolution
    longest = h * math.sqrt(5.0)  # the longest move
    samples = _sampled(obstacles, horizon + params.wait + 2.0 * longest / speed, params)
    centres, present, obstacle_speed = samples
    reach = (
        radius
        + params.gap
        + np.array([o.radius for o in obstacles])
        + obstacle_speed * (params.sample_period / 2.0)
    )
    tau = params.sample_period
    traffic = (centres, present, reach, obstacle_speed, tau)
    if capsule_hits(occupied, res, ox, oy, sx, sy, sx, sy, radius) or motion_hits(
        sx, sy, 0.0, sx, sy, 0.0, traffic
    ):
        return OracleResult(OracleStatus.UNREACHABLE, math.nan)
    if math.dist(start, goal) <= tolerance:
        return OracleResult(OracleStatus.SOLVED, 0.0, np.array([[0.0, sx, sy]]))

    rows = math.floor(grid.height * res / h + 1e-9)
    cols = math.floor(grid.width * res / h + 1e-9)
    n = rows * cols
    xs = ox + (np.arange(cols) + 0.5) * h
    ys = oy + (np.arange(rows) + 0.5) * h
    lower_bound = _wall_distance_bound(grid, occupied, xs, ys)
    in_goal = np.hypot(*np.meshgrid(xs - goal[0], ys - goal[1])).ravel() <= tolerance
    goals = np.flatnonzero(in_goal)  # one in a wall has no free move out: no use as a seed
    memo = np.zeros((n, 16), dtype=np.uint8)
    lattice = (rows, cols, h, lower_bound, occupied, res, ox, oy, radius, memo)
    to_goal = time_to_goal(goals, lattice, speed, horizon)
    links, link_lengths = _start_links(start, occupied, grid, radius, cols, rows, xs, ys)
    start_bound = min(
        (length / speed + to_goal[i] for i, length in zip(links, link_lengths, strict=True)),
        default=math.inf,
    )
    if not start_bound <= horizon:
        return OracleResult(OracleStatus.UNREACHABLE, math.nan)
    # Safe: no move or wait from the node ever comes within reach of a (sampled) obstacle.
    near = mark_reach(rows, cols, h, ox, oy, centres, reach + longest + obstacle_speed * tau / 2)
    safe = ~near.reshape(rows, cols)
    beside = np.pad(safe, 2, constant_values=True)  # off the lattice is no neighbour
    interior = safe.copy()
    for dcol, drow in MOVES:
        interior &= beside[2 + drow : 2 + drow + rows, 2 + dcol : 2 + dcol + cols]
    outcome, last, expansions, g, parent, node_of = spacetime_astar(
        links, link_lengths, sx, sy, lattice, np.append(to_goal, start_bound), in_goal,
        np.append(safe.ravel(), False), np.append(interior.ravel(), False), traffic, speed,
        params.wait, horizon, params.max_states,
    )  # fmt: skip
    if outcome != FOUND:
        status = {NO_PATH: OracleStatus.UNREACHABLE, UNDECIDED: OracleStatus.UNDECIDED}[outcome]
        return OracleResult(status, math.nan, expansions=expansions, states=len(g))
    chain = [last]
    while parent[chain[-1]] >= 0:
        chain.append(int(parent[chain[-1]]))
    chain.reverse()
    path = np.array(
        [(g[s], *(_xy(node_of[s], cols, xs, ys) if node_of[s] < n else start)) for s in chain]
    )
    return OracleResult(OracleStatus.SOLVED, float(g[last]), path, expansions, len(g))


def _xy(
    node: int, cols: int, xs: npt.NDArray[np.float64], ys: npt.NDArray[np.float64]
) -> tuple[float, float]:
    """Lattice ``node``'s map-frame position."""
    return float(xs[node % cols]), float(ys[node // cols])


def _sampled(
    obstacles: tuple[MovingObstacle, ...], span: float, params: OracleParams
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.bool_], npt.NDArray[np.float64]]:
    """Each obstacle's centre and presence every ``sample_period`` over ``[0, span]``, and its
    top speed (0 for a still one): (k, m, 2), (k, m), (k,)."""
    times = np.arange(math.ceil(span / params.sample_period) + 2) * params.sample_period
    centres = np.array([[o.state(float(t))[0] for t in times] for o in obstacles])
    present = np.array([[o.present(float(t)) for t in times] for o in obstacles], dtype=np.bool_)
    speeds = np.array([o.speed if o.moving else 0.0 for o in obstacles], dtype=np.float64)
    return centres.reshape(len(obstacles), times.size, 2), present.reshape(-1, times.size), speeds


def _wall_distance_bound(
    grid: OccupancyGrid,
    occupied: npt.NDArray[np.bool_],
    xs: npt.NDArray[np.float64],
    ys: npt.NDArray[np.float64],
) -> npt.NDArray[np.float64]:
    """A lower bound (m) on each lattice node's distance to the occupied squares: the distance
    transform at its map cell, less a cell's diagonal (the node and the nearest square's point
    are each within half a diagonal of their cells' centres)."""
    if not occupied.any():
        return np.full(xs.size * ys.size, np.inf)
    cells = np.asarray(ndimage.distance_transform_edt(~occupied), dtype=np.float64)
    cols = np.minimum(((xs - grid.origin[0]) / grid.resolution).astype(np.int64), grid.width - 1)
    rows = np.minimum(((ys - grid.origin[1]) / grid.resolution).astype(np.int64), grid.height - 1)
    bound = cells[np.ix_(rows, cols)] * grid.resolution - math.sqrt(2.0) * grid.resolution
    return np.asarray(bound.ravel(), dtype=np.float64)


def _start_links(
    start: tuple[float, float],
    occupied: npt.NDArray[np.bool_],
    grid: OccupancyGrid,
    radius: float,
    cols: int,
    rows: int,
    xs: npt.NDArray[np.float64],
    ys: npt.NDArray[np.float64],
) -> tuple[npt.NDArray[np.int64], npt.NDArray[np.float64]]:
    """The lattice nodes around the start (up to 4) that the disc reaches straight, walls
    clear, and their distances (m)."""
    res, ox, oy = grid.resolution, grid.origin[0], grid.origin[1]
    spacing = float(xs[1] - xs[0]) if xs.size > 1 else float(ys[1] - ys[0])
    col = (start[0] - xs[0]) / spacing
    row = (start[1] - ys[0]) / spacing
    links: dict[int, float] = {}
    for r in range(max(math.floor(row), 0), min(math.ceil(row), rows - 1) + 1):
        for c in range(max(math.floor(col), 0), min(math.ceil(col), cols - 1) + 1):
            x, y = float(xs[c]), float(ys[r])
            if not capsule_hits(occupied, res, ox, oy, start[0], start[1], x, y, radius):
                links[r * cols + c] = math.dist(start, (x, y))
    return np.array(list(links), dtype=np.int64), np.array(list(links.values()))
