"""Closed-loop runs in the real simulator: world, lidar, tracker, navigator and local planner.

Every map is built here and saved with :func:`zenav.mapio.save_map` next to its scenario YAML in
``tmp_path``, small enough that the whole module runs in seconds.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import pytest
import yaml
from helpers.worlds import walled_room

from zenav.costmap import InflationParams, inflate
from zenav.grid import FREE, OCCUPIED, OccupancyGrid
from zenav.local.apf import FieldTerms, PotentialFieldPlanner
from zenav.local.dwa import DwaPlanner
from zenav.local.dwb import DwbPlanner
from zenav.local.obstacle_model import ObstacleModel
from zenav.mapio import save_map
from zenav.navigation.outcome import Outcome
from zenav.sim.runner import (
    APF_PLANNERS,
    DWA_PLANNERS,
    DWB_PLANNERS,
    PlannerName,
    RunResult,
    RunSettings,
    local_planner,
    run,
)
from zenav.sim.scenario import ScenarioError, SimMode, load_scenario
from zenav.sim.world import CollisionKind

RES = 0.05


FIXTURES = Path(__file__).parent / "fixtures"
SAFETY_MARGIN = 0.05
"""What the hybrid keeps between its disc and walls or people (m): its field's safety margin."""


def box(data: npt.NDArray[np.int8], x0: float, y0: float, x1: float, y1: float) -> None:
    """Mark the map-frame rectangle [x0, x1] x [y0, y1] occupied (origin at (0, 0))."""
    data[round(y0 / RES) : round(y1 / RES), round(x0 / RES) : round(x1 / RES)] = OCCUPIED


def walled(width: float, height: float) -> npt.NDArray[np.int8]:
    """A free ``width`` x ``height`` m room with 0.1 m outer walls."""
    return walled_room(width, height, RES, wall=0.1)


def write_scenario(
    tmp_path: Path,
    name: str,
    data: npt.NDArray[np.int8],
    res: float,
    origin: tuple[float, float] = (0.0, 0.0),
    **fields: Any,
) -> Path:
    """Save the map and a scenario YAML using it; ``fields`` are the scenario's keys."""
    grid = OccupancyGrid(data, res, (origin[0], origin[1], 0.0))
    save_map(grid, tmp_path / f"{name}_map.yaml")
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump({"map": f"{name}_map.yaml", **fields}), encoding="utf-8")
    return path


def simulate(path: Path, planner: str = "hybrid", mode: SimMode | None = None) -> RunResult:
    return run(load_scenario(path), RunSettings(planner=PlannerName(planner), mode=mode))


def final_distance(result: RunResult, goal: tuple[float, float]) -> float:
    return math.dist(result.trajectory[-1, 1:3], goal)


@pytest.fixture
def office_room(tmp_path: Path) -> Path:
    """A 6 x 4 m room split by a wall with a 1 m door, a desk in the far half."""
    data = walled(6.0, 4.0)
    box(data, 2.9, 0.0, 3.1, 1.5)  # the partition below the door
    box(data, 2.9, 2.5, 3.1, 4.0)  # and above it
    box(data, 4.0, 1.2, 4.8, 2.0)  # a desk
    return write_scenario(
        tmp_path, "office_room", data, RES, start=[1.0, 1.0, 0.0], goal=[5.2, 3.0],
        timeout=60.0, seed=3, lidar={"noise_std": 0.01},
    )  # fmt: skip


@pytest.fixture
def crossing(tmp_path: Path) -> Path:
    """A 9 x 3 m corridor; a person paces across it at 0.4 m/s halfway along."""
    data = walled(9.0, 3.0)
    person = {
        "radius": 0.25,
        "speed": 0.4,
        "motion": "pingpong",
        "waypoints": [[4.5, 0.5], [4.5, 2.5]],
    }
    return write_scenario(
        tmp_path, "crossing", data, RES, start=[1.0, 1.5, 0.0], goal=[8.0, 1.5],
        obstacles=[person], timeout=60.0, seed=5,
    )  # fmt: skip


def test_same_scenario_and_seed_give_the_same_run(crossing: Path) -> None:
    first, second = simulate(crossing), simulate(crossing)
    assert first.outcome is second.outcome
    np.testing.assert_array_equal(first.trajectory, second.trajectory)
    np.testing.assert_array_equal(first.obstacle_tracks, second.obstacle_tracks)
    assert first.cycles == second.cycles


def test_hybrid_crosses_a_room_through_a_door(office_room: Path) -> None:
    result = simulate(office_room)
    assert result.outcome is Outcome.REACHED
    assert result.collisions == 0 and result.min_clearance_m >= SAFETY_MARGIN
    assert final_distance(result, (5.2, 3.0)) <= 0.25
    # Through the door (x = 3, y in [1.5, 2.5]), within 20 % of the straight line (4.65 m).
    x, y = result.trajectory[:, 1], result.trajectory[:, 2]
    crossing = int(np.argmax(x > 3.0))
    assert 1.5 < y[crossing] < 2.5
    assert result.path_length_m < 1.2 * math.dist((1.0, 1.0), (5.2, 3.0))


def test_every_planner_gets_the_same_route_length_for_spl(office_room: Path) -> None:
    # SPL's reference: the hybrid's own first route; for a standalone baseline, planned alike.
    hybrid, dwa = simulate(office_room), simulate(office_room, "dwa")
    assert hybrid.route_length_m == dwa.route_length_m
    assert hybrid.route_length_m == pytest.approx(
        float(np.sum(np.hypot(*np.diff(hybrid.global_path, axis=0).T))), rel=0.02
    )
    assert math.dist((1.0, 1.0), (5.2, 3.0)) < hybrid.route_length_m
    assert dwa.summary(trajectory=False)["route_length_m"] == dwa.route_length_m


def test_astar_dwa_tracks_traditional_astar_cells_iastar_dwa_the_hybrid_route(
    office_room: Path,
) -> None:
    # Table IV's traditional hybrid follows every cell of a Euclidean-heuristic A* path (steps of
    # one cell or one diagonal, no arcs); improved A* + DWA the hybrid's own smoothed route.
    hybrid = simulate(office_room)
    traditional, improved = simulate(office_room, "astar-dwa"), simulate(office_room, "iastar-dwa")

    def compass_share(path: npt.NDArray[np.float64]) -> float:
        """The share of the path's steps heading along one of the eight grid directions."""
        heading = np.arctan2(*np.diff(path, axis=0).T[::-1]) / (math.pi / 4)
        return float(np.mean(np.isclose(heading, np.round(heading), atol=1e-6)))

    assert compass_share(traditional.global_path) > 0.9
    assert compass_share(hybrid.global_path) < 0.3
    np.testing.assert_array_equal(improved.global_path, hybrid.global_path)
    route = float(np.sum(np.hypot(*np.diff(traditional.global_path, axis=0).T)))
    assert route > hybrid.route_length_m  # the cells' zigzag is longer than the arcs
    # SPL's reference is the improved route for all three: the traditional one is not "optimal".
    assert traditional.route_length_m == improved.route_length_m == hybrid.route_length_m
    assert traditional.outcome is Outcome.REACHED
    assert traditional.path_length_m > improved.path_length_m


def test_hybrid_enters_a_narrow_passage_at_an_angle_and_drives_its_middle(tmp_path: Path) -> None:
    # A 4 m passage 0.6 m wide; the robot (radius 0.18) enters it from below at about 35 degrees.
    # Summing Eq. 17's velocity term with the safety bands' repulsion, it bounced from band to band
    # (+-0.09 m) and timed out at the far end; steering on the bisector damps that.
    data = walled(8.0, 2.0)
    box(data, 2.0, 0.0, 6.0, 1.0)
    box(data, 2.0, 1.6, 6.0, 2.0)
    path = write_scenario(
        tmp_path, "passage", data, RES, start=[0.6, 0.4, 0.0], goal=[7.4, 0.4],
        robot={"radius": 0.18}, timeout=60.0, seed=2,
    )  # fmt: skip
    result = simulate(path)
    assert result.outcome is Outcome.REACHED and result.collisions == 0
    x, y = result.trajectory[:, 1], result.trajectory[:, 2]
    inside = (x > 2.2) & (x < 5.8)
    assert np.abs(y[inside] - 1.3).max() < 0.05
    assert result.path_length_m < 7.4  # start -> passage -> goal in straight lines: 7.3 m


@pytest.mark.parametrize("appear", [False, True])
def test_hybrid_drives_round_a_box_left_in_its_corridor(tmp_path: Path, appear: bool) -> None:
    # An unmapped 0.6 m box on the route, there from the start or appearing at 1 s. It is tracked
    # but stands, so the route is replanned round it and the local planner sees it as a static
    # obstacle; handed over as a track, its velocity terms kept the robot off the new route until
    # the timeout.
    box_ = {"radius": 0.3, "waypoints": [[4.5, 1.5]]}
    if appear:
        box_ |= {"start_time": 1.0, "appear": True}
    path = write_scenario(
        tmp_path, "box", walled(9.0, 3.0), RES, start=[1.0, 1.5, 0.0], goal=[8.0, 1.5],
        obstacles=[box_], timeout=60.0, seed=1,
    )  # fmt: skip
    result = simulate(path)
    assert result.outcome is Outcome.REACHED and result.collisions == 0
    assert result.replans == 1  # once round the box, never back through it
    # The global path is the route planned at the start, through the box it had not seen yet.
    assert tuple(result.global_path[0]) == pytest.approx((1.0, 1.5))
    assert np.abs(result.global_path[:, 1] - 1.5).max() < 0.01


def test_a_collision_ends_the_run_and_says_what_was_hit(tmp_path: Path) -> None:
    # A 1 m disc appears on the robot 1 s in: no robot gets 1.2 m away in time.
    drop = {"radius": 1.0, "waypoints": [[1.0, 1.5]], "appear": True, "start_time": 1.0}
    path = write_scenario(
        tmp_path, "drop", walled(9.0, 3.0), RES, start=[1.0, 1.5, 0.0], goal=[8.0, 1.5],
        obstacles=[drop], timeout=10.0,
    )  # fmt: skip
    result = simulate(path)
    assert result.outcome is Outcome.COLLISION and result.collisions == 1
    assert result.contact is CollisionKind.OBSTACLE
    assert result.summary()["collision_kind"] == "obstacle"
    assert result.time_s == pytest.approx(1.0, abs=0.06)
    # It landed on a robot under way: a contact while moving, the instant's overlap measured.
    assert (result.collision_moving, result.collision_at_rest) == (1, 0)
    assert result.min_clearance_m < 0.0
    gap = result.min_obstacle_clearance_m
    assert gap is not None and gap < 0.0
    clear = write_scenario(
        tmp_path, "clear", walled(9.0, 3.0), RES, start=[1.0, 1.5, 0.0], goal=[3.0, 1.5]
    )
    reached = simulate(clear)
    summary = reached.summary()
    assert summary["collision_kind"] is None
    # The navigator's scan check ending a run without a true contact says so.
    called = dataclasses.replace(reached, outcome=Outcome.COLLISION)
    assert called.summary()["collision_kind"] == "scan"
    assert summary["min_obstacle_clearance_m"] is None  # no obstacle to measure against
    assert summary["collision_moving"] == summary["collision_at_rest"] == 0


def test_a_contact_the_navigator_cannot_see_is_counted_and_ends_the_run(tmp_path: Path) -> None:
    # A lidar that looks ahead only (a 1 rad fan); a walker at 2 m/s catches the robot up from
    # behind. No scan return falls inside the footprint, so the navigator's own check never
    # fires: the simulator's contact does, and counts it (the robot was driving).
    lane = [[0.4, 1.5], [8.8, 1.5]]
    walker = {"radius": 0.25, "speed": 2.0, "motion": "once", "waypoints": lane}
    path = write_scenario(
        tmp_path, "overtaken", walled(9.0, 3.0), RES, start=[1.5, 1.5, 0.0], goal=[8.0, 1.5],
        obstacles=[walker], lidar={"fov": 1.0, "beams": 60}, timeout=30.0,
    )  # fmt: skip
    result = simulate(path)
    assert result.outcome is Outcome.COLLISION and result.contact is CollisionKind.OBSTACLE
    assert (result.collision_moving, result.collision_at_rest) == (1, 0)


def test_a_walker_running_into_a_robot_at_rest_is_a_contact_at_rest(tmp_path: Path) -> None:
    # A robot whose top speed, 5 mm/s, is under AT_REST_SPEED, looking ahead only: a walker at
    # 1 m/s walks into it from behind, unseen, so nothing tells it to flee faster than it can.
    lane = [[0.4, 1.5], [8.8, 1.5]]
    walker = {"radius": 0.25, "speed": 1.0, "motion": "once", "waypoints": lane}
    path = write_scenario(
        tmp_path, "run_into", walled(9.0, 3.0), RES, start=[1.5, 1.5, 0.0], goal=[8.0, 1.5],
        robot={"max_speed": 0.005}, obstacles=[walker], lidar={"fov": 1.0, "beams": 60},
        timeout=30.0,
    )  # fmt: skip
    result = simulate(path)
    assert result.outcome is Outcome.COLLISION
    assert (result.collision_moving, result.collision_at_rest) == (0, 1)
    assert result.summary()["collision_at_rest"] == 1


def test_a_pacer_driving_the_robot_round_a_wall_end_does_not_press_it_into_the_wall() -> None:
    # Generated scenario 79: evading a pacer, the robot turned round the end of a thin wall and
    # grazed it (the evasion check bounds walls per map cell); the collision guard holds every
    # command's braking arc off the scan points.
    result = simulate(FIXTURES / "pacer_round_a_wall_end.yaml")
    assert result.contact is not CollisionKind.WALL
    assert result.outcome is Outcome.REACHED


def test_a_box_hidden_behind_another_stays_in_the_route_checks() -> None:
    # Generated scenario 54: two boxes block the gap the route takes, the nearer hiding part of
    # the farther. The centre fitted to the half-hidden box wandered, its track read as moving,
    # its returns left the route checks and the memory of it was wiped: the route flipped back
    # through it 40 times and the run timed out. No beam passes through a standing box, so its
    # track stands, and the route goes round both, in time. It still hesitates between the two
    # sides of the boxes before it commits (22 replans; the run's open problem in
    # docs/navigator.md), far from the 40 replans and the timeout of a box forgotten.
    result = simulate(FIXTURES / "box_hidden_behind_a_box.yaml")
    assert result.outcome is Outcome.REACHED and result.collisions == 0
    assert result.replans < 30 and result.time_s < 0.75 * 90.0


def test_hybrid_gets_past_a_person_crossing_its_corridor(crossing: Path) -> None:
    result = simulate(crossing)
    assert result.outcome is Outcome.REACHED
    assert result.collisions == 0 and result.min_clearance_m >= SAFETY_MARGIN
    # The tracker followed the person: its velocity error stays well below its 0.4 m/s speed.
    assert result.velocity_error_median is not None
    assert result.velocity_error_median < 0.1


def test_a_u_trap_holds_the_standalone_fields_and_they_end_stuck_never_falsely_reached(
    tmp_path: Path,
) -> None:
    # A U open toward the start with the goal behind its bottom: the field's local minimum. The
    # ladder's virtual sub-goal does not lead either field out, so each run ends STUCK short of
    # the U's bottom (x 4.5), untouched and well before the timeout.
    data = walled(8.0, 6.0)
    box(data, 4.5, 1.5, 4.7, 4.5)  # the bottom of the U
    box(data, 3.0, 1.5, 4.7, 1.7)  # its arms, toward the start
    box(data, 3.0, 4.3, 4.7, 4.5)
    goal = (6.5, 3.0)
    path = write_scenario(
        tmp_path, "u_trap", data, RES, start=[1.5, 3.0, 0.0], goal=list(goal), timeout=90.0
    )
    for planner in ("apf", "iapf"):
        result = simulate(path, planner)
        assert result.outcome is Outcome.STUCK, planner
        assert result.escalations == 2, planner  # the virtual sub-goal, then giving up
        assert result.collisions == 0 and result.time_s < 60.0, planner
        assert result.trajectory[-1, 1] < 4.5 and final_distance(result, goal) > 0.25, planner


# The north-east corner of zenav's 30 x 30 m grid of 1 m cells (maps/grid30), x 15..30, y 14..30,
# as blocks (x0, x1, y0, y1) in metres: the paper's "complex obstacle" neighbourhood.
GRID30_CORNER = (
    (17, 22, 28, 30), (20, 22, 16, 27), (23, 28, 24, 26), (15, 18, 16, 23), (15, 17, 24, 26),
    (24, 30, 19, 21), (26, 29, 14, 16),
)  # fmt: skip


def test_goal_beside_obstacles_apf_fails_iapf_reaches(tmp_path: Path) -> None:
    # The goal is 1.2 m from one block and about 2.5 m from two more, all inside the paper's 3 m
    # influence radius; the start sees it in a straight line (Table II, second row).
    data = np.full((16, 15), FREE, dtype=np.int8)
    for x0, x1, y0, y1 in GRID30_CORNER:
        data[y0 - 14 : y1 - 14, x0 - 15 : x1 - 15] = OCCUPIED
    goal = (24.5, 27.2)
    path = write_scenario(
        tmp_path, "complex", data, 1.0, (15.0, 14.0), start=[28.5, 29.0, -2.7187],
        goal=list(goal), robot={"radius": 0.3}, timeout=60.0,
    )  # fmt: skip
    for mode in (SimMode.GEOMETRIC, SimMode.KINEMATIC):
        apf, iapf = simulate(path, "apf", mode), simulate(path, "iapf", mode)
        assert apf.outcome is not Outcome.REACHED, mode
        assert final_distance(apf, goal) > 0.25, mode
        assert iapf.outcome is Outcome.REACHED, mode
        assert iapf.collisions == 0, mode


def test_planner_keys_of_another_planner_are_ignored_unknown_ones_rejected(
    office_room: Path, tmp_path: Path
) -> None:
    doc = yaml.safe_load(office_room.read_text(encoding="utf-8"))
    doc["planner"] = {"r": 1.0, "k_att": 3.0, "beta": 0.2, "footprint_padding": 0.1}
    shared = tmp_path / "shared.yaml"
    shared.write_text(yaml.safe_dump(doc), encoding="utf-8")
    assert simulate(shared, "hybrid").outcome is Outcome.REACHED
    # DWA ignores the APF keys (r, k_att): its run is the one without them, bit for bit.
    dwa = simulate(shared, "astar-dwa")
    doc["planner"] = {"beta": 0.2, "footprint_padding": 0.1}
    shared.write_text(yaml.safe_dump(doc), encoding="utf-8")
    assert dwa.outcome is Outcome.REACHED
    np.testing.assert_array_equal(dwa.trajectory, simulate(shared, "astar-dwa").trajectory)
    doc["planner"] = {"no_such_gain": 1.0}
    shared.write_text(yaml.safe_dump(doc), encoding="utf-8")
    with pytest.raises(ScenarioError, match=r"planner\.no_such_gain"):
        simulate(shared)
    for key, value in (
        ("heuristic", "bogus"),
        ("footprint_padding", "wide"),
        ("cost_weight", -1),
        ("landmarks", "many"),
    ):
        doc["planner"] = {key: value}
        shared.write_text(yaml.safe_dump(doc), encoding="utf-8")
        with pytest.raises(ScenarioError, match=rf"^{shared}: planner\.{key}: .*{value}"):
            simulate(shared)


def test_each_planner_name_builds_the_planner_it_names(office_room: Path) -> None:
    scenario = load_scenario(office_room)
    costmap = inflate(scenario.load_map(), InflationParams(robot_radius=scenario.robot.radius))
    assert APF_PLANNERS[PlannerName.IAPF] == (FieldTerms.IAPF, ObstacleModel.PAPER)
    assert APF_PLANNERS[PlannerName.HYBRID] == (FieldTerms.IAPF, ObstacleModel.MAP_AWARE)
    for name, (terms, model) in APF_PLANNERS.items():
        planner = local_planner(name, scenario, {}, costmap)
        assert isinstance(planner, PotentialFieldPlanner)
        assert (planner.terms, planner.model) == (terms, model)
        assert planner.params.robot == scenario.robot
    for name in DWA_PLANNERS:
        planner = local_planner(name, scenario, {}, costmap)
        assert isinstance(planner, DwbPlanner if name in DWB_PLANNERS else DwaPlanner)
        assert planner.params.robot == scenario.robot
    assert set(DWB_PLANNERS) == {PlannerName.ASTAR_DWA, PlannerName.IASTAR_DWA}


@pytest.mark.parametrize(
    ("planner", "message"),
    [
        ({"k_rep": 0.0}, r": planner\.k_rep: must be > 0, got 0\.0; fix the value$"),
        ({"max_speed": 0.3}, r": planner\.max_speed: a limit of the robot; set robot\.max_speed$"),
        (
            {"step": 0.1},
            r": planner\.step: not a parameter of any local planner; did you mean "
            r"sim_step\?$",
        ),
        ({"qqq": 0.1}, r": planner\.qqq: not a parameter of any local planner; use one of"),
    ],
)
def test_planner_errors_name_the_field_and_the_fix(
    office_room: Path, tmp_path: Path, planner: dict[str, float], message: str
) -> None:
    doc = yaml.safe_load(office_room.read_text(encoding="utf-8"))
    doc["planner"] = planner
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(doc), encoding="utf-8")
    with pytest.raises(ScenarioError, match=message) as err:
        simulate(path)
    assert err.value.source == str(path)
