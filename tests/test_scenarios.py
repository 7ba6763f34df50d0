"""The shipped scenario files: paper experiments and the seeded generated benchmark set."""

from __future__ import annotations

import itertools
import math
import shutil
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import scipy.ndimage
import yaml
from typer.testing import CliRunner

from zenav.choices import ScenarioKind
from zenav.cli.scenarios import app
from zenav.costmap import InflationParams, inflate
from zenav.grid import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from zenav.mapio import load_map
from zenav.planning.geometry import segment_free
from zenav.planning.global_planner import plan_path
from zenav.sim.generate import (
    GenerationError,
    ScenarioParams,
    generate_scenarios,
    random_room,
)
from zenav.sim.obstacles import MovingObstacle
from zenav.sim.placement import GAP_STEP, travelled_legs
from zenav.sim.scenario import Scenario, load_scenario
from zenav.sim.world import disc_hits_cells

REPO = Path(__file__).resolve().parents[1]
PAPER = REPO / "scenarios" / "paper"
GENERATED = REPO / "scenarios" / "generated"
PAPER_FILES = sorted(PAPER.glob("*.yaml"))
PLANNING_MARGIN = ScenarioParams().planning_margin
Point = tuple[float, float]
PAPER_GAINS = {"k_att": 3.0, "k_v": 3.0, "r": 3.0, "k_rep": 5.0}
"""The dynamic test's gains; its step, 0.1, is the scenario's own (asserted beside them)."""


@cache
def grid_of(path: Path) -> OccupancyGrid:
    return load_map(path)


@cache
def index() -> dict[str, Any]:
    data: dict[str, Any] = yaml.safe_load((GENERATED / "index.yaml").read_text())
    return data


def generated_files() -> list[Path]:
    entries = index()["scenarios"]
    assert isinstance(entries, list)
    return [GENERATED / entry["file"] for entry in entries]


def disc_free(grid: OccupancyGrid, xy: tuple[float, float], radius: float) -> bool:
    xmin, xmax, ymin, ymax = grid.extent
    inside = xmin <= xy[0] < xmax and ymin <= xy[1] < ymax
    return inside and not disc_hits_cells(grid.occupied(), grid, xy[0], xy[1], radius)


def assert_start_goal_free(scenario: Scenario) -> OccupancyGrid:
    grid = grid_of(scenario.map_path)
    start = (scenario.start.x, scenario.start.y)
    assert disc_free(grid, start, scenario.robot.radius), f"{scenario.name}: start blocked"
    assert disc_free(grid, scenario.goal, scenario.robot.radius), f"{scenario.name}: goal blocked"
    return grid


def assert_plannable(scenario: Scenario, grid: OccupancyGrid | None = None) -> float:
    """A* with key nodes succeeds for the robot radius plus the planning margin, on the
    scenario's map or on ``grid``; the route length."""
    grid = grid or grid_of(scenario.map_path)
    radius = scenario.robot.radius + PLANNING_MARGIN
    costmap = inflate(grid, InflationParams(robot_radius=radius, inflation_radius=radius))
    plan = plan_path(costmap, (scenario.start.x, scenario.start.y), scenario.goal)
    assert plan.ok and plan.route is not None, (
        f"{scenario.name}: {plan.status} {plan.grid_plan.message}"
    )
    return plan.route.length_m


def obstacle_samples(obstacle: MovingObstacle, spacing: float) -> list[tuple[float, float]]:
    points = []
    for a, b in travelled_legs(list(obstacle.waypoints), obstacle.motion):
        n = max(2, math.ceil(math.dist(a, b) / spacing) + 1)
        points += [tuple(p) for p in np.linspace(a, b, n)]
    return points


def assert_obstacles_valid(scenario: Scenario, keep_out: float) -> None:
    """Every obstacle path is in free space, never nearer start/goal than the keep-out, and slower
    than the robot."""
    grid = grid_of(scenario.map_path)
    start = (scenario.start.x, scenario.start.y)
    for i, obstacle in enumerate(scenario.obstacles):
        assert obstacle.speed <= scenario.robot.max_speed
        margin = scenario.robot.radius + obstacle.radius + keep_out
        for p in obstacle_samples(obstacle, grid.resolution):
            assert disc_free(grid, p, obstacle.radius), f"{scenario.name}[{i}] hits a wall at {p}"
            assert math.dist(p, start) >= margin and math.dist(p, scenario.goal) >= margin


# --- paper scenarios ---------------------------------------------------------------------------


def test_every_paper_experiment_has_its_file() -> None:
    names = {path.stem for path in PAPER_FILES}
    assert names == {
        "table2_static",
        "table3_static",
        "complex_obstacle",
        "fig10a_dynamic",
        "fig10b_dynamic",
        "table4_room",
    }


@pytest.mark.parametrize("path", PAPER_FILES, ids=lambda p: p.stem)
def test_paper_scenario_is_valid_and_plannable(path: Path) -> None:
    scenario = load_scenario(path)
    assert scenario.name == path.stem
    assert_start_goal_free(scenario)
    assert_plannable(scenario)
    assert_obstacles_valid(scenario, keep_out=0.3)


def test_static_tables_share_the_documented_grid30_route() -> None:
    table2, table3 = (load_scenario(PAPER / f"{n}_static.yaml") for n in ("table2", "table3"))
    for scenario in (table2, table3):
        assert scenario.map_path == REPO / "maps" / "grid30.yaml"
        assert (scenario.start.x, scenario.start.y, scenario.goal) == (1.5, 1.5, (28.5, 28.5))
        assert (scenario.robot.radius, scenario.lidar.beams, scenario.lidar.range_max) == (
            0.3,
            360,
            8.0,
        )
        assert scenario.obstacles == () and scenario.planner == {}
    assert assert_plannable(table2) > 40.0  # several turns around the blocks, not the 38 m diagonal


def test_complex_obstacle_goal_sits_inside_the_influence_radius() -> None:
    """The goal is 1.0-1.5 m from a block with further blocks inside r = 3 m, and the start sees
    it across open space."""
    scenario = load_scenario(PAPER / "complex_obstacle.yaml")
    grid = grid_of(scenario.map_path)
    blocks, _ = scipy.ndimage.label(grid.occupied())
    cells = np.argwhere(blocks > 0)
    gap = np.abs(grid.cells_to_world(cells) - np.asarray(scenario.goal)) - 0.5 * grid.resolution
    distance = np.hypot(*np.maximum(gap, 0.0).T)  # goal to each occupied cell square
    assert 1.0 <= distance.min() <= 1.5
    near = {int(blocks[r, c]) for (r, c), d in zip(cells, distance, strict=True) if d < 3.0}
    assert len(near) >= 3
    costmap = inflate(grid, InflationParams(robot_radius=scenario.robot.radius))
    assert segment_free(costmap, (scenario.start.x, scenario.start.y), scenario.goal)


def test_dynamic_tests_use_the_paper_parameters() -> None:
    fig10a, fig10b = (load_scenario(PAPER / f"fig10{c}_dynamic.yaml") for c in "ab")
    for scenario in (fig10a, fig10b):
        assert scenario.planner == PAPER_GAINS and scenario.step == 0.1
        assert scenario.obstacles and all(ob.speed > 0 for ob in scenario.obstacles)
    traveller = fig10a.obstacles[0]
    assert traveller.appear and traveller.start_time > 0.0
    assert traveller.waypoints == ((12.5, 15.5), (16.5, 15.5))  # (12, 17) -> (16, 17), moved
    assert {y for _, y in fig10b.obstacles[0].waypoints} == {3.0, 17.0}


def _crosses(a: Point, b: Point, c: Point, d: Point) -> bool:
    """Whether segments a-b and c-d intersect (proper or touching)."""

    def side(p: Point, q: Point, r: Point) -> float:
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])

    d1, d2, d3, d4 = side(c, d, a), side(c, d, b), side(a, b, c), side(a, b, d)
    return d1 * d2 <= 0.0 and d3 * d4 <= 0.0


def test_dynamic_obstacles_cross_the_route() -> None:
    """Each fig10 obstacle's path intersects the robot's A* route."""
    for name in ("fig10a_dynamic", "fig10b_dynamic"):
        scenario = load_scenario(PAPER / f"{name}.yaml")
        grid = grid_of(scenario.map_path)
        costmap = inflate(grid, InflationParams(robot_radius=scenario.robot.radius))
        route = plan_path(costmap, (scenario.start.x, scenario.start.y), scenario.goal).path
        legs = [(tuple(a), tuple(b)) for a, b in itertools.pairwise(route.tolist())]
        for obstacle in scenario.obstacles:
            moves = travelled_legs(list(obstacle.waypoints), obstacle.motion)
            assert any(_crosses(*leg, *move) for leg in legs for move in moves), name


def test_room_scenario_is_turtlebot_like() -> None:
    scenario = load_scenario(PAPER / "table4_room.yaml")
    assert 0.15 <= scenario.robot.radius <= 0.18
    assert (scenario.lidar.beams, scenario.lidar.range_max, scenario.lidar.noise_std) == (
        360,
        3.5,
        0.01,
    )
    assert (scenario.start.x, scenario.start.y, scenario.goal) == (2.25, 0.35, (2.6, 3.8))


# --- generated set -----------------------------------------------------------------------------


def test_index_lists_every_generated_file() -> None:
    listed = {path.name for path in generated_files()}
    on_disk = {path.name for path in GENERATED.glob("*.yaml")} - {"index.yaml"}
    assert listed == on_disk
    assert index()["count"] == len(listed) >= 200


def test_generated_set_is_half_dynamic_a_quarter_standing_half_office() -> None:
    entries = index()["scenarios"]
    assert isinstance(entries, list)
    kinds = [entry["kind"] for entry in entries]
    office = [entry["map"].endswith("/office.yaml") for entry in entries]
    assert kinds.count("dynamic") == len(entries) // 2 and sum(office) == len(entries) // 2
    assert kinds.count("standing") == kinds.count("static") == len(entries) // 4
    assert [entry["obstacles"] > 0 for entry in entries] == [k != "static" for k in kinds]
    rooms = {entry["map"] for entry in entries} - {"../../maps/office.yaml"}
    assert 1 < len(rooms) <= 40


def test_every_generated_scenario_is_valid() -> None:
    p = ScenarioParams()
    for path in generated_files():
        scenario = load_scenario(path)
        assert_start_goal_free(scenario)
        start = (scenario.start.x, scenario.start.y)
        assert math.dist(start, scenario.goal) >= p.min_distance
        assert scenario.name.endswith(f"_{scenario.kind}")
        assert len(scenario.obstacles) <= 3
        for obstacle in scenario.obstacles:
            if scenario.kind is ScenarioKind.DYNAMIC:
                assert p.obstacle_radius[0] <= obstacle.radius <= p.obstacle_radius[1]
                assert p.obstacle_speed[0] <= obstacle.speed <= p.obstacle_speed[1]
            else:
                assert p.standing_radius[0] <= obstacle.radius <= p.standing_radius[1]
                assert not obstacle.moving
        assert_obstacles_valid(scenario, keep_out=p.keep_out)


def test_standing_obstacles_appear_out_of_reach_and_leave_the_goal_reachable() -> None:
    """An appearing one appears before the robot, at top speed, can come within the keep-out of
    it; A* still joins start and goal round all of them (every 4th standing scenario)."""
    keep_out = ScenarioParams().keep_out
    standing = [s for s in map(load_scenario, generated_files()) if s.kind == "standing"]
    assert any(o.appear for s in standing for o in s.obstacles)
    for scenario in standing:
        start = (scenario.start.x, scenario.start.y)
        for obstacle in scenario.obstacles:
            spot, margin = obstacle.waypoints[0], scenario.robot.radius + obstacle.radius
            if obstacle.appear:
                reach = scenario.robot.max_speed * obstacle.start_time
                assert math.dist(spot, start) - reach >= margin + keep_out, scenario.name
    for scenario in standing[::4]:
        grid = grid_of(scenario.map_path)
        rows, cols = np.indices(grid.data.shape)
        xs = grid.origin[0] + (cols + 0.5) * grid.resolution
        ys = grid.origin[1] + (rows + 0.5) * grid.resolution
        data = grid.data.copy()
        for obstacle in scenario.obstacles:
            (cx, cy), r = obstacle.waypoints[0], obstacle.radius
            data[np.hypot(xs - cx, ys - cy) <= r + grid.resolution] = OCCUPIED
        assert_plannable(scenario, OccupancyGrid(data, grid.resolution, grid.origin))


def test_generated_obstacles_pass_each_other_never_through() -> None:
    """Over the whole run (sampled between the generator's own check instants) no two moving
    obstacles overlap."""
    for path in generated_files():
        scenario = load_scenario(path)
        times = np.arange(0.5 * GAP_STEP, scenario.timeout, GAP_STEP)
        for a, b in itertools.combinations(scenario.obstacles, 2):
            closest = min(math.dist(a.state(t)[0], b.state(t)[0]) for t in times)
            assert closest >= a.radius + b.radius, scenario.name


def test_generated_scenarios_are_plannable() -> None:
    """A* connects start and goal (every 10th scenario: planning all 200 takes too long here)."""
    for path in generated_files()[::10]:
        assert_plannable(load_scenario(path))


def test_generated_rooms_are_connected_maps() -> None:
    for path in sorted((REPO / "maps" / "generated").glob("room_*.yaml")):
        grid = grid_of(path)
        assert (grid.width, grid.height, grid.resolution) == (200, 200, 0.05)
        _, regions = scipy.ndimage.label(grid.data == FREE)  # 4-connected
        assert regions == 1, path.name


def test_regenerating_reproduces_the_committed_files(tmp_path: Path) -> None:
    """The CLI with the committed seed rewrites the first scenarios and rooms byte for byte."""
    maps = tmp_path / "maps"
    maps.mkdir()
    for suffix in ("yaml", "pgm"):
        shutil.copy(REPO / "maps" / f"office.{suffix}", maps)
    out, maps_out = tmp_path / "scenarios" / "generated", maps / "generated"
    args = ["generate", "--count", "8", "--seed", str(index()["seed"])]
    args += [
        "--out",
        str(out),
        "--maps-out",
        str(maps_out),
        "--office-map",
        str(maps / "office.yaml"),
    ]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    fresh = sorted(out.glob("gen*.yaml"))
    assert [p.name for p in fresh] == [p.name for p in generated_files()[:8]]
    for path in [*fresh, *sorted(maps_out.iterdir())]:
        committed = (GENERATED if path.parent == out else REPO / "maps" / "generated") / path.name
        assert path.read_bytes() == committed.read_bytes(), path.name


def test_a_set_written_elsewhere_keeps_its_maps_beside_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """``--out`` without ``--maps-out`` draws the rooms into ``OUT/maps``, never over the
    committed ``maps/generated`` of the folder it is run from; the scenarios name them there."""
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "fresh"
    args = ["generate", "--count", "4", "--seed", "8", "--out", str(out)]
    result = CliRunner().invoke(app, [*args, "--office-map", str(REPO / "maps" / "office.yaml")])
    assert result.exit_code == 0, result.output
    assert not (tmp_path / "maps").exists()
    drawn = sorted(p.name for p in (out / "maps").glob("room_*.yaml"))
    assert drawn
    rooms = [p for p in sorted(out.glob("gen*.yaml")) if "room" in p.name]
    assert rooms and all(yaml.safe_load(p.read_text())["map"].startswith("maps/") for p in rooms)


# --- generator ---------------------------------------------------------------------------------


def test_random_room_is_deterministic_walled_and_connected() -> None:
    room = random_room(np.random.default_rng(7))
    again = random_room(np.random.default_rng(7))
    other = random_room(np.random.default_rng(8))
    assert np.array_equal(room.data, again.data) and not np.array_equal(room.data, other.data)
    assert (room.data[[0, -1], :] == OCCUPIED).all() and (room.data[:, [0, -1]] == OCCUPIED).all()
    _, regions = scipy.ndimage.label(room.data == FREE)
    assert regions == 1
    clutter = np.count_nonzero(room.data[2:-2, 2:-2] == OCCUPIED) / room.data[2:-2, 2:-2].size
    assert 0.03 < clutter < 0.5
    passage = inflate(room, InflationParams(robot_radius=0.4, inflation_radius=0.4)).traversable
    _, passable = scipy.ndimage.label(passage)
    assert passable == 1


def test_generator_matches_the_committed_prefix_and_mixes_kinds() -> None:
    """In-process generation of 4 scenarios equals the first 4 of the committed 200-scenario set."""
    office = grid_of(REPO / "maps" / "office.yaml")
    items = generate_scenarios(int(index()["seed"]), 4, office)
    for item, path in zip(items, generated_files(), strict=False):
        committed = yaml.safe_load(path.read_text())
        assert item.with_map(committed["map"]) == committed
        assert list(committed)[:4] == ["name", "map", "start", "goal"]
    assert [(s.map_name == "office", s.kind) for s in items] == [
        (True, "static"),
        (True, "dynamic"),
        (False, "static"),
        (False, "dynamic"),
    ]
    assert items[2].grid is items[3].grid is not None and items[0].grid is None


def test_generator_fails_typed_on_a_map_too_small() -> None:
    data = np.full((60, 60), FREE, dtype=np.int8)  # 3 x 3 m: no start/goal pair 5 m apart
    with pytest.raises(GenerationError, match="no start and goal 5 m or more apart"):
        generate_scenarios(0, 1, OccupancyGrid(data, 0.05, (0.0, 0.0, 0.0)))


def test_generator_fails_typed_on_a_map_without_free_space() -> None:
    data = np.full((200, 200), UNKNOWN, dtype=np.int8)  # 10 x 10 m, all unknown
    with pytest.raises(GenerationError, match="give a map with more free space"):
        generate_scenarios(0, 1, OccupancyGrid(data, 0.05, (0.0, 0.0, 0.0)))
