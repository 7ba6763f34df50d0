"""Scenario YAML: loading, defaults, relative paths, validation messages, building a world."""

from __future__ import annotations

import math
import pickle
from pathlib import Path

import numpy as np
import pytest
import yaml
from helpers.worlds import walled_grid

from zenav.grid import OccupancyGrid
from zenav.local.types import Pose2D
from zenav.mapio import save_map
from zenav.sim.obstacles import Motion
from zenav.sim.scenario import Scenario, ScenarioError, SimMode, load_scenario

EXAMPLE = """
map: ../maps/office.yaml
start: [2.0, 3.0, 0.0]
goal: [35.0, 22.0]
goal_tolerance: 0.25
robot: {radius: 0.22, max_speed: 0.8, max_yaw_rate: 2.0, max_accel: 1.0, max_yaw_accel: 3.0}
lidar: {beams: 360, fov: 6.2832, range_max: 8.0, noise_std: 0.01, rate_hz: 10}
obstacles:
  - {radius: 0.3, speed: 0.5, waypoints: [[12, 17], [16, 17]], motion: pingpong, start_time: 0.0}
timeout: 120
seed: 1
"""


def office() -> OccupancyGrid:
    """A 40 x 25 m walled floor at 0.05 m."""
    return walled_grid(40.0, 25.0, 0.05)


@pytest.fixture
def tree(tmp_path: Path) -> Path:
    """``maps/office.yaml`` (a real map_server map) and ``scenarios/`` beside it."""
    (tmp_path / "maps").mkdir()
    (tmp_path / "scenarios").mkdir()
    save_map(office(), tmp_path / "maps" / "office.yaml")
    return tmp_path


def write(tree: Path, text: str, name: str = "dyn.yaml") -> Path:
    path = tree / "scenarios" / name
    path.write_text(text)
    return path


def edited(**changes: object) -> str:
    doc = yaml.safe_load(EXAMPLE) | changes
    return yaml.safe_dump({k: v for k, v in doc.items() if v is not None})


def test_example_loads_with_its_values(tree: Path) -> None:
    sc = load_scenario(write(tree, EXAMPLE))
    assert sc.name == "dyn"
    assert sc.map_path == (tree / "maps" / "office.yaml").resolve()
    assert sc.start == Pose2D(2.0, 3.0, 0.0) and sc.goal == (35.0, 22.0)
    assert sc.robot.max_speed == 0.8 and sc.lidar.noise_std == 0.01 and sc.lidar.beams == 360
    (ob,) = sc.obstacles
    assert ob.motion is Motion.PINGPONG and ob.waypoints == ((12.0, 17.0), (16.0, 17.0))
    assert (sc.timeout, sc.seed, sc.dt, sc.mode, sc.step) == (120, 1, 0.05, SimMode.KINEMATIC, 0.1)
    assert sc.planner == {}


def test_optional_keys_and_defaults(tree: Path) -> None:
    minimal = "map: ../maps/office.yaml\nstart: [2, 3]\ngoal: [5, 5]\n"
    sc = load_scenario(write(tree, minimal))
    assert sc.start.yaw == 0.0 and sc.goal_tolerance == 0.25 and sc.obstacles == ()
    assert sc.robot.radius == 0.22 and sc.lidar.range_max == 8.0 and sc.seed == 0
    assert sc.family is None
    full = edited(
        name="paper-fig10",
        dt=0.1,
        mode="geometric",
        step=0.05,
        odometry={"noise_std_xy": 0.01, "drift_per_m": 0.002},
        planner={"k_att": 3.0, "nested": {"radius": 3}},
        family="crossing",
    )
    sc = load_scenario(write(tree, full))
    assert sc.family == "crossing"
    assert (sc.name, sc.dt, sc.mode, sc.step) == ("paper-fig10", 0.1, SimMode.GEOMETRIC, 0.05)
    assert sc.odometry.noise_std_xy == 0.01 and sc.odometry.drift_per_m == 0.002
    assert sc.planner == {"k_att": 3.0, "nested": {"radius": 3}}


def test_a_map_in_the_data_folder_is_named_through_zenav_data(
    tree: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """``$ZENAV_DATA/...`` (or ``${ZENAV_DATA}/...``) names a map in the data folder, wherever the
    scenario is; a data folder without it is an error that names the variable."""
    data = tree / "data"
    (data / "maps").mkdir(parents=True)
    save_map(office(), data / "maps" / "floor.yaml")
    monkeypatch.setenv("ZENAV_DATA", str(data))
    for prefix in ("$ZENAV_DATA", "${ZENAV_DATA}"):
        sc = load_scenario(write(tree, edited(map=f"{prefix}/maps/floor.yaml")))
        assert sc.map_path == (data / "maps" / "floor.yaml").resolve()
    monkeypatch.setenv("ZENAV_DATA", str(tree / "elsewhere"))
    path = write(tree, edited(map="$ZENAV_DATA/maps/floor.yaml"))
    with pytest.raises(ScenarioError) as err:
        load_scenario(path)
    assert err.value.field == "map" and f"$ZENAV_DATA is {tree / 'elsewhere'}" in str(err.value)
    assert err.value.fix.startswith("set ZENAV_DATA to the third-party data folder")
    monkeypatch.delenv("ZENAV_DATA")
    with pytest.raises(ScenarioError, match=r"\$ZENAV_DATA is not set, so it is /"):
        load_scenario(path)


def test_error_names_file_field_and_fix(tree: Path) -> None:
    path = write(tree, edited(robot={"max_speed": -1}))
    with pytest.raises(ScenarioError) as err:
        load_scenario(path)
    assert str(err.value) == f"{path}: robot.max_speed: must be > 0, got -1; fix the value"
    assert (err.value.source, err.value.field) == (str(path), "robot.max_speed")
    assert isinstance(err.value, ValueError)
    # It crosses from a worker process (zenav bench nav --jobs) intact.
    copy = pickle.loads(pickle.dumps(err.value))
    assert (type(copy), str(copy), copy.field) == (ScenarioError, str(err.value), err.value.field)


@pytest.mark.parametrize(
    ("changes", "field", "words"),
    [
        ({"map": "../maps/nowhere.yaml"}, "map", "file not found"),
        ({"map": None}, "map", "missing"),
        ({"start": [1.0]}, "start", "[x, y] or [x, y, yaw]"),
        ({"goal": ["a", 2]}, "goal[0]", "finite number"),
        ({"goal_tolerance": 0}, "goal_tolerance", "> 0"),
        ({"timeout": True}, "timeout", "finite number"),
        ({"timeout": "1e12"}, "timeout", "write 1.0e+12: YAML reads an exponent"),
        ({"timeout": "1.0e10"}, "timeout", "write 1.0e+10: YAML reads an exponent"),
        ({"timeout": "2.5e-3"}, "timeout", "write 2.5e-3 without quotes"),
        ({"dt": 0.000001}, "dt", "must be 0.001 to 1"),
        ({"lidar": {"beams": 100000000}}, "lidar.beams", "must be 1 to 16384"),
        ({"seed": 1.5}, "seed", "integer"),
        ({"mode": "teleport"}, "mode", "kinematic, geometric"),
        ({"speed": 1}, "speed", "unknown key"),
        ({"robot": {"wheels": 2}}, "robot.wheels", "unknown key"),
        ({"lidar": {"beams": 360.5}}, "lidar.beams", "integer"),
        ({"lidar": {"range_min": 9.0}}, "lidar.range_max", "> range_min"),
        ({"lidar": {"fov": 7.0}}, "lidar.fov", "(0, 2*pi]"),
        ({"odometry": {"noise_std_yaw": -0.1}}, "odometry.noise_std_yaw", ">= 0"),
        ({"obstacles": {"radius": 1}}, "obstacles", "list"),
        ({"obstacles": [{"waypoints": [[1, 1]]}]}, "obstacles[0].radius", "missing"),
        (
            {"obstacles": [{"radius": 0.3, "waypoints": [[1, 1], [1, 1]]}]},
            "obstacles[0].waypoints[1]",
            "must differ",
        ),
        (
            {"obstacles": [{"radius": 0.3, "waypoints": [[1, 1, 1]]}]},
            "obstacles[0].waypoints[0]",
            "[x, y]",
        ),
        (
            {"obstacles": [{"radius": 0.3, "waypoints": [[1, 1]], "motion": "zigzag"}]},
            "obstacles[0].motion",
            "loop, pingpong, once",
        ),
        (
            {"obstacles": [{"radius": 0.3, "waypoints": [[1, 1]], "appear": "yes"}]},
            "obstacles[0].appear",
            "true or false",
        ),
        (
            {"obstacles": [{"radius": -0.3, "waypoints": [[1, 1]]}]},
            "obstacles[0].radius",
            "> 0",
        ),
        (
            {"obstacles": [{"radius": 0.3, "waypoints": [[1, 1], [2, 1]], "pause": -1}]},
            "obstacles[0].pause",
            ">= 0",
        ),
        ({"map": "$ZENAV_DATA/maps/nowhere.yaml"}, "map", "set ZENAV_DATA to"),
        ({"planner": [1, 2]}, "planner", "mapping"),
        ({"family": 3}, "family", "family name"),
        ({"timeout": 10**400}, "timeout", "finite number"),
        ({"timeout": 0.001}, "timeout", "shorter than one step (dt 0.05 s)"),
        ({"planner": {"k_v": "1e300"}}, "planner.k_v", "write 1.0e+300: YAML reads an exponent"),
        ({"map": "../maps/\x00.yaml"}, "map", "not a usable path"),
        ({"map": "x" * 300}, "map", "not a usable path"),
    ],
)
def test_validation_errors(tree: Path, changes: dict[str, object], field: str, words: str) -> None:
    path = write(tree, edited(**changes))
    with pytest.raises(ScenarioError) as err:
        load_scenario(path)
    assert err.value.field == field
    assert words in str(err.value)
    assert str(err.value).startswith(f"{path}: {field}: ")


def test_unreadable_and_malformed_files(tree: Path) -> None:
    absent = tree / "scenarios" / "absent.yaml"
    with pytest.raises(ScenarioError, match=rf"^{absent}: file: not found \({absent}\)"):
        load_scenario(absent)
    with pytest.raises(ScenarioError, match=r": yaml: syntax error at line 2, column 1: "):
        load_scenario(write(tree, "start: [1, 2\n"))
    with pytest.raises(ScenarioError, match="document: must be a mapping"):
        load_scenario(write(tree, "- 1\n- 2\n"))
    twice = "map: ../maps/office.yaml\nstart: [2, 3]\ngoal: [5, 5]\ngoal: [6, 6]\n"
    with pytest.raises(
        ScenarioError, match=r": yaml: error at line 4, column 1: the key 'goal' is "
    ):
        load_scenario(write(tree, twice))  # PyYAML alone would take the second goal silently
    latin1 = write(tree, "name: caf\xe9\n")
    latin1.write_bytes("name: café\n".encode("latin-1"))
    with pytest.raises(ScenarioError, match=r": file: is not UTF-8 text \(byte 0xe9 at offset 9\)"):
        load_scenario(latin1)


def test_load_map_reads_the_map_server_file(tree: Path) -> None:
    sc = load_scenario(write(tree, EXAMPLE))
    grid = sc.load_map()
    assert (grid.height, grid.width, grid.resolution) == (500, 800, 0.05)
    np.testing.assert_array_equal(grid.data, office().data)


def test_world_from_scenario_is_deterministic(tree: Path) -> None:
    sc = load_scenario(write(tree, EXAMPLE))
    traces = []
    for _ in range(2):
        world = sc.world(office())
        scans = [world.scan()[0].ranges]
        for _ in range(40):
            world.step((1.0, 1.0), sc.dt)
            scan, new = world.scan()
            if new:
                scans.append(scan.ranges)
        traces.append(np.array(scans))
    np.testing.assert_array_equal(traces[0], traces[1])
    assert world.pose.x == pytest.approx(2.0 + 40 * 0.1 / math.sqrt(2.0))


@pytest.mark.parametrize(
    ("start", "goal", "field", "words"),
    [
        ([0.1, 3.0], [35.0, 22.0], "start", "overlaps an occupied cell"),
        ([-1.0, 3.0], [35.0, 22.0], "start", "outside the map"),
        ([2.0, 3.0], [35.0, 26.0], "goal", "outside the map"),
    ],
)
def test_world_rejects_bad_start_and_goal(
    tree: Path, start: list[float], goal: list[float], field: str, words: str
) -> None:
    sc: Scenario = load_scenario(write(tree, edited(start=start, goal=goal)))
    with pytest.raises(ScenarioError) as err:
        sc.world(office())
    assert err.value.field == field and words in str(err.value)


def test_a_map_yaml_given_as_a_scenario_says_so(tree: Path) -> None:
    with pytest.raises(ScenarioError) as err:
        load_scenario(tree / "maps" / "office.yaml")
    assert err.value.field == "document" and "a map_server map, not a scenario" in str(err.value)
    assert "write a scenario that names it (map: office.yaml" in str(err.value)


def test_world_rejects_a_start_whose_disc_reaches_past_the_map_edge(tree: Path) -> None:
    """On a map whose edge cells are free, a start 0.05 m from the edge leaves most of a
    0.22 m robot off the map; one radius in is the nearest it may be."""
    open_floor = OccupancyGrid(np.zeros((100, 200), dtype=np.int8), 0.05)
    alone = {"obstacles": None}  # the example's walker paces beyond this 10 x 5 m floor
    edge = load_scenario(write(tree, edited(start=[2.0, 0.05, 0.0], goal=[8.0, 2.5], **alone)))
    with pytest.raises(ScenarioError) as err:
        edge.world(open_floor)
    assert err.value.field == "start" and "reaches past the map's edge" in str(err.value)
    assert "at least 0.22 m inside" in str(err.value)
    inside = edited(start=[2.0, 0.22, 0.0], goal=[8.0, 2.5], **alone)
    load_scenario(write(tree, inside)).world(open_floor)


@pytest.mark.parametrize(
    ("obstacle", "rejected"),
    [
        ({"radius": 0.3, "speed": 0.5, "waypoints": [[2.4, 3.0], [6, 3]]}, True),
        ({"radius": 0.3, "speed": 0.5, "waypoints": [[2.6, 3.0], [6, 3]]}, False),  # 0.08 m off
        (
            {
                "radius": 0.3,
                "speed": 0.5,
                "waypoints": [[2.4, 3.0], [6, 3]],
                "start_time": 2.0,
                "appear": True,
            },
            False,  # not there yet at time 0
        ),
    ],
    ids=["overlapping", "beside", "appearing later"],
)
def test_world_rejects_an_obstacle_on_the_start(
    tree: Path, obstacle: dict[str, object], rejected: bool
) -> None:
    sc = load_scenario(write(tree, edited(obstacles=[obstacle])))
    if not rejected:
        sc.world(office())
        return
    with pytest.raises(ScenarioError) as err:
        sc.world(office())
    assert err.value.field == "obstacles[0]"
    assert (
        "at time 0 its disc (radius 0.3 m) at (2.4, 3) overlaps the robot at the start by 0.12 m"
        in (err.value.problem)
    )
    assert "appear: true" in err.value.fix


def test_world_rejects_a_still_obstacle_on_the_goal(tree: Path) -> None:
    still = {"radius": 0.5, "waypoints": [[35.0, 22.2]]}
    sc = load_scenario(write(tree, edited(obstacles=[still])))
    with pytest.raises(ScenarioError) as err:
        sc.world(office())
    assert err.value.field == "obstacles[0]" and "stands still on the goal" in err.value.problem
    passing = {"radius": 0.5, "speed": 0.5, "waypoints": [[35.0, 22.2], [30.0, 22.2]]}
    load_scenario(write(tree, edited(obstacles=[passing]))).world(office())  # it moves off


@pytest.mark.parametrize(
    ("waypoints", "motion"),
    [([[12, 17], [45, 17]], "pingpong"), ([[12, 17], [16, 17], [16, 24.99]], "loop")],
    ids=["out_of_the_map", "closing_leg_through_the_wall"],
)
def test_world_rejects_an_obstacle_that_would_walk_through_walls(
    tree: Path, waypoints: list[list[float]], motion: str
) -> None:
    """The simulator moves obstacles along their legs whatever the map holds: a leg across the
    outer wall (or a loop's closing one, from the last waypoint back to the first) is refused."""
    walker = [{"radius": 0.3, "speed": 0.5, "waypoints": waypoints, "motion": motion}]
    sc = load_scenario(write(tree, edited(obstacles=walker)))
    with pytest.raises(ScenarioError) as err:
        sc.world(office())
    assert err.value.field == "obstacles[0].waypoints" and "would walk through walls" in str(
        err.value
    )
    assert "add waypoints that lead round them" in str(err.value)
