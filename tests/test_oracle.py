"""The space-time oracle against cases with known answers, its paths checked against the true
obstacle motion and walls by an independent fine-grained replay, and its isolation from the
navigator (it is a benchmark's yardstick only)."""

from __future__ import annotations

import ast
import math
from pathlib import Path

import numpy as np
import numpy.typing as npt
import pytest
from helpers.worlds import walled_grid, walled_room

from zenav.experiments.oracle import (
    OracleParams,
    OracleResult,
    OracleStatus,
    earliest_arrival,
    scenario_oracle,
)
from zenav.experiments.spacetime import capsule_hits
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.params import ParamError
from zenav.sim.obstacles import Motion, MovingObstacle
from zenav.sim.runner import run
from zenav.sim.scenario import load_scenario
from zenav.sim.world import disc_hits_cells

RES = 0.05
RADIUS = 0.25
SPEED = 0.8
TOLERANCE = 0.25
ROOT = Path(__file__).resolve().parents[1]


def corridor(length: float = 9.0) -> OccupancyGrid:
    """A corridor whose free band is 0.6 m wide (y 0.2 to 0.8): the robot's 0.5 m disc keeps its
    centre within 5 cm of the axis, so every way through it is one line."""
    data = walled_room(length, 1.0, RES, wall=0.2)
    return OccupancyGrid(data, RES)


START, GOAL = (1.025, 0.525), (8.025, 0.525)  # lattice nodes on the corridor's axis
FREE_FLOW = (GOAL[0] - TOLERANCE - START[0]) / SPEED
"""The empty corridor's answer: the goal tolerance's edge, straight at the top speed."""


def solve(
    grid: OccupancyGrid,
    obstacles: tuple[MovingObstacle, ...] = (),
    horizon: float = 30.0,
    start: tuple[float, float] = START,
    goal: tuple[float, float] = GOAL,
    gap: float = 0.0,
) -> OracleResult:
    result = earliest_arrival(
        grid, RADIUS, SPEED, start, goal, TOLERANCE, obstacles, horizon, OracleParams(gap=gap)
    )
    if result.solved:
        assert_clear(result, grid, obstacles, start, goal, gap)
    return result


def assert_clear(
    result: OracleResult,
    grid: OccupancyGrid,
    obstacles: tuple[MovingObstacle, ...],
    start: tuple[float, float],
    goal: tuple[float, float],
    gap: float = 0.0,
) -> None:
    """Replay the path every millisecond against the true walls and obstacle states: no
    overlap (nor an obstacle nearer than ``gap``), never faster than the top speed, from the
    start at 0 to within the tolerance."""
    path = result.path
    assert tuple(path[0]) == (0.0, *start)
    assert path[-1, 0] == pytest.approx(result.arrival_time_s)
    assert math.dist(path[-1, 1:], goal) <= TOLERANCE + 1e-12
    step = np.diff(path, axis=0)
    assert np.all(step[:, 0] >= 0.0)
    assert np.all(np.hypot(step[:, 1], step[:, 2]) <= SPEED * step[:, 0] + 1e-9)
    occupied = grid.occupied()
    times = np.arange(0.0, result.arrival_time_s, 0.001)
    xs = np.interp(times, path[:, 0], path[:, 1])
    ys = np.interp(times, path[:, 0], path[:, 2])
    for t, x, y in zip(times, xs, ys, strict=True):
        assert not disc_hits_cells(occupied, grid, x, y, RADIUS)
        for ob in obstacles:
            if ob.present(t):
                (cx, cy), _ = ob.state(t)
                assert math.hypot(x - cx, y - cy) >= RADIUS + ob.radius + gap, (t, x, y)


def stationary_time(path: npt.NDArray[np.float64]) -> float:
    """Seconds the path spends standing still."""
    step = np.diff(path, axis=0)
    return float(step[np.hypot(step[:, 1], step[:, 2]) == 0.0, 0].sum())


def test_an_empty_corridor_takes_its_length_at_the_top_speed() -> None:
    result = solve(corridor())
    assert result.status is OracleStatus.SOLVED
    assert result.arrival_time_s == pytest.approx(FREE_FLOW, abs=1e-9)
    # Off the lattice: a first step onto it, under a lattice spacing.
    off = solve(corridor(), start=(1.0, 0.51))
    assert FREE_FLOW + 0.025 / SPEED - 1e-9 <= off.arrival_time_s <= FREE_FLOW + RES / SPEED
    # Already within the goal tolerance: there at once.
    assert solve(corridor(), start=(7.9, 0.525)).arrival_time_s == 0.0


def test_a_walker_in_the_doorway_forces_a_wait_of_known_length() -> None:
    # A walker (r 0.3) stands in the corridor at x 5 until 6 s, then leaves ahead of the robot at
    # 2 m/s, faster than it. The robot must be at x <= 5 - sqrt(0.55^2 - 0.075^2) at 6 s (its
    # centre is within 7.5 cm of the walker's line) and then drive to the tolerance's edge: no
    # way arrives before t_min; the lattice, the wait step and the grown disc cost a little more.
    walker = MovingObstacle(
        0.3, ((5.0, 0.525), (30.0, 0.525)), speed=2.0, motion=Motion.ONCE, start_time=6.0
    )
    t_min = 6.0 + (GOAL[0] - TOLERANCE - (5.0 - math.sqrt(0.55**2 - 0.075**2))) / SPEED
    result = solve(corridor(), (walker,))
    assert result.status is OracleStatus.SOLVED
    assert t_min <= result.arrival_time_s <= t_min + 0.25  # a delay of 1.71 s to 1.96 s
    assert stationary_time(result.path) >= 1.5  # most of it waiting behind the walker
    # Before the walker leaves the robot cannot be past it: a timeout under t_min is too soon.
    assert solve(corridor(), (walker,), horizon=t_min - 0.01).status is OracleStatus.UNREACHABLE


def test_what_cannot_be_reached_is_unreachable() -> None:
    blocked = walled_room(9.0, 1.0, RES, wall=0.2)
    blocked[:, round(4.0 / RES) : round(4.2 / RES)] = OCCUPIED  # a wall across
    assert solve(OccupancyGrid(blocked, RES)).status is OracleStatus.UNREACHABLE
    parked = MovingObstacle(0.3, ((5.0, 0.525),))  # never leaves
    assert solve(corridor(), (parked,)).status is OracleStatus.UNREACHABLE
    on_start = MovingObstacle(0.3, ((1.2, 0.525),))
    assert solve(corridor(), (on_start,)).status is OracleStatus.UNREACHABLE


def test_an_obstacle_that_appears_is_absent_until_it_does() -> None:
    # A box appears at x 4.5 and stays: the robot passes x 5.05 at 5.0 s, so a box that appears
    # at 6 s is too late to matter, one that appears at 4 s (robot at x <= 4.2) bars the way.
    def box(at: float) -> MovingObstacle:
        return MovingObstacle(0.3, ((4.5, 0.525),), start_time=at, appear=True)

    assert solve(corridor(), (box(6.0),)).arrival_time_s == pytest.approx(FREE_FLOW)
    assert solve(corridor(), (box(4.0),)).status is OracleStatus.UNREACHABLE


def test_a_pacer_across_an_open_room_is_threaded_clear_of_it() -> None:
    grid = walled_grid(9.0, 3.0, RES, wall=0.1)
    pacers = (
        MovingObstacle(0.3, ((3.0, 0.4), (3.0, 2.6)), speed=0.7, motion=Motion.PINGPONG),
        MovingObstacle(0.25, ((5.0, 2.6), (5.0, 0.4)), speed=0.5, motion=Motion.PINGPONG),
        MovingObstacle(0.2, ((6.5, 0.4), (6.5, 2.6)), speed=0.4, motion=Motion.LOOP),
    )
    start, goal = (1.0, 1.5), (8.0, 1.5)
    result = solve(grid, pacers, start=start, goal=goal)
    assert result.status is OracleStatus.SOLVED
    assert result.arrival_time_s >= (7.0 - TOLERANCE) / SPEED
    kept = solve(grid, pacers, start=start, goal=goal, gap=0.25)  # replayed 0.25 m off them
    assert kept.status is OracleStatus.SOLVED
    assert kept.arrival_time_s >= result.arrival_time_s


def test_the_oracle_is_never_slower_than_the_hybrid(tmp_path: Path) -> None:
    scenario = load_scenario(ROOT / "scenarios" / "generated" / "gen003_room_00_dynamic.yaml")
    oracle = scenario_oracle(scenario)
    hybrid = run(scenario)
    assert oracle.solved and hybrid.outcome == "reached"
    assert oracle.arrival_time_s <= hybrid.time_s


def test_capsule_hits_is_the_disc_check_swept() -> None:
    grid = walled_grid(2.0, 2.0, 0.1, wall=0.1)
    occupied = grid.occupied()
    rng = np.random.default_rng(0)
    for x, y in rng.uniform(0.0, 2.0, size=(200, 2)):
        disc = disc_hits_cells(occupied, grid, x, y, 0.3)
        assert capsule_hits(occupied, 0.1, 0.0, 0.0, x, y, x, y, 0.3) == disc
    data = np.zeros((20, 20), dtype=np.int8)
    data[10, 10] = OCCUPIED  # the square [1.0, 1.1]^2
    lone = OccupancyGrid(data, 0.1).occupied()
    # Past its corner (1.1, 1.1) diagonally, nearest to it mid-segment at 0.1 m.
    foot = 1.1 + 0.1 / math.sqrt(2.0)
    a, b = foot - 0.35, foot + 0.35
    assert not capsule_hits(lone, 0.1, 0.0, 0.0, a, b, b, a, 0.099)
    assert capsule_hits(lone, 0.1, 0.0, 0.0, a, b, b, a, 0.101)
    # Straight through it, its ends and its corners all farther than the radius.
    assert capsule_hits(lone, 0.1, 0.0, 0.0, 0.8, 1.05, 1.3, 1.05, 0.01)
    assert not capsule_hits(lone, 0.1, 0.0, 0.0, 0.8, 1.15, 1.3, 1.15, 0.01)


def test_the_oracle_rejects_a_bad_discretisation() -> None:
    with pytest.raises(ParamError, match=r"OracleParams\.wait must be > 0"):
        OracleParams(wait=0.0)
    with pytest.raises(ParamError, match=r"OracleParams\.gap must be >= 0"):
        OracleParams(gap=-0.1)


def test_nothing_that_navigates_imports_the_oracle() -> None:
    # It knows the future: a navigator that used it would be cheating.
    roots = [ROOT / "zenav" / part for part in ("navigation", "local", "planning", "perception")]
    roots.append(ROOT / "services")
    for path in (p for root in roots for p in root.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            names = []
            if isinstance(node, ast.Import):
                names = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module, *(f"{node.module}.{a.name}" for a in node.names)]
            assert not any(n.startswith("zenav.experiments") for n in names), path
