"""DWB: its twists and trajectories, each critic on hand-made cases, and the planner's choice."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from helpers.observations import observe
from helpers.worlds import walled_room

from zenav.costmap import INSCRIBED
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.local.dwb import NO_LEGAL_TRAJECTORY, DwbParams, DwbPlanner
from zenav.local.dwb_critics import (
    CriticParams,
    Oscillation,
    base_obstacle,
    manhattan_field,
    map_grid,
    path_cells,
    tracked_obstacle,
)
from zenav.local.dwb_trajectories import (
    Trajectories,
    TrajectoryParams,
    simulate,
    twist_samples,
    velocity_samples,
)
from zenav.local.limits import RobotLimits
from zenav.local.local_costmap import LocalCostmapParams, rolling_costmap
from zenav.local.types import LocalPlanner
from zenav.mapio import save_map
from zenav.navigation.outcome import Outcome
from zenav.params import ParamError
from zenav.sim.runner import PlannerName, RunSettings, run
from zenav.sim.scenario import load_scenario

ROBOT = RobotLimits(radius=0.25, max_speed=0.8, max_yaw_rate=2.0)
COSTMAP = LocalCostmapParams(costmap_resolution=0.05, costmap_padding=0.01)
"""Nav2's own local costmap, whose 0.05 m cells make the hand-made cases below easy to count."""


def trajectories(*paths: list[tuple[float, float, float]], step: float = 0.1) -> Trajectories:
    """Hand-made trajectories from pose lists (each padded to the longest)."""
    longest = max(len(p) for p in paths)
    poses = np.zeros((len(paths), longest, 3))
    for s, path in enumerate(paths):
        poses[s, : len(path)] = path
    counts = np.array([len(p) for p in paths], dtype=np.int64)
    zeros = np.zeros(len(paths))
    return Trajectories(poses, counts, np.full(len(paths), step), zeros, zeros.copy())


def line(x0: float, x1: float, y: float = 0.0, yaw: float = 0.0, n: int = 11) -> list:
    return [(x, y, yaw) for x in np.linspace(x0, x1, n)]


def test_velocity_samples_span_the_reachable_range_and_add_zero() -> None:
    speeds = velocity_samples(0.0, 0.0, 0.8, 1.0, 1.0, 20)
    assert len(speeds) == 20 and speeds[0] == 0.0 and speeds[-1] == pytest.approx(0.8)
    rates = velocity_samples(0.0, -2.0, 2.0, 3.0, 1.0, 20)  # -2 ... 2 in 19 steps, and 0
    assert len(rates) == 21 and 0.0 in rates and rates == sorted(rates)
    # Within a short horizon only what the acceleration reaches: 0.5 -+ 1.0 * 0.1.
    assert velocity_samples(0.5, 0.0, 0.8, 1.0, 0.1, 3) == pytest.approx([0.4, 0.5, 0.6])
    assert velocity_samples(0.8, 0.0, 0.8, 1.0, 0.0, 5) == [0.8]  # nothing reachable but itself


def test_twist_samples_leave_standstill_out_speed_first() -> None:
    vx, vtheta = twist_samples(0.0, 0.0, ROBOT, TrajectoryParams())
    assert vx.size == 20 * 21 - 1
    assert not np.any((vx == 0.0) & (vtheta == 0.0))
    assert np.all(np.diff(vx) >= 0.0)  # DWB's order: speed outer, yaw rate inner
    assert vtheta[0] == pytest.approx(-2.0) and vtheta[19] == pytest.approx(2.0)


def test_the_horizon_keeps_nav2s_reach_and_room_to_brake() -> None:
    params = TrajectoryParams()
    assert params.horizon(RobotLimits(max_speed=0.26)) == pytest.approx(1.7)  # Nav2's own robot
    assert params.horizon(ROBOT) == pytest.approx(1.0)  # 1.25 x the 0.8 s it needs to stop
    assert params.horizon(RobotLimits(max_speed=0.8, max_accel=4.0)) == pytest.approx(0.5525)
    assert TrajectoryParams(sim_time=0.6).horizon(ROBOT) == 0.6


def test_simulate_ramps_the_velocity_at_the_acceleration_limit() -> None:
    # From rest toward 0.5 m/s at 1 m/s^2: 10 steps of 0.1 s (0.05 m of travel at most each),
    # at 0.1, 0.2, 0.3, 0.4 and then 0.5 m/s: 0.01 + 0.02 + 0.03 + 0.04 + 6 * 0.05 = 0.40 m.
    out = simulate((0.0, 0.0, 0.0), (0.0, 0.0), np.array([0.5]), np.array([0.0]), ROBOT,
                   TrajectoryParams())  # fmt: skip
    assert out.counts[0] == 11 and out.step_time[0] == pytest.approx(0.1)
    np.testing.assert_allclose(out.poses[0, 10], (0.40, 0.0, 0.0), atol=1e-12)
    # Turning on the spot toward 1 rad/s at 3 rad/s^2, in steps of 0.025 rad at most.
    out = simulate((1.0, 2.0, 0.5), (0.0, 0.0), np.array([0.0]), np.array([1.0]), ROBOT,
                   TrajectoryParams())  # fmt: skip
    k = out.counts[0]
    assert k == 41
    rates = np.minimum(3.0 * 0.025 * np.arange(1, 41), 1.0)
    np.testing.assert_allclose(out.poses[0, :k, :2], np.tile((1.0, 2.0), (k, 1)))
    assert out.poses[0, k - 1, 2] == pytest.approx(0.5 + 0.025 * rates.sum())


def test_base_obstacle_scores_the_last_pose_and_rejects_the_inscribed() -> None:
    costmap = rolling_costmap(np.array([[1.0, 0.0]]), (0.0, 0.0), 0.25, COSTMAP)
    ending = trajectories(line(0.0, 0.5))  # ends 0.5 m from the return
    grazing = trajectories(line(0.0, 0.5, y=0.3) + line(0.5, 0.0, y=0.6)[1:])  # passes 0.3 m
    hitting = trajectories(line(0.0, 0.9))  # ends within the inscribed radius
    leaving = trajectories(line(0.0, -1.6))  # off the 3 m window
    row, col = costmap.grid.world_to_cell(0.5, 0.0)
    assert base_obstacle(ending, costmap)[0] == float(costmap.cost[row, col]) > 0.0
    row, col = costmap.grid.world_to_cell(0.0, 0.6)
    assert base_obstacle(grazing, costmap)[0] == float(costmap.cost[row, col])  # the last one
    assert base_obstacle(hitting, costmap)[0] == np.inf
    assert base_obstacle(leaving, costmap)[0] == np.inf


def test_local_costmap_inflates_the_returns_by_the_padded_radius() -> None:
    finer = rolling_costmap(np.array([[1.0, 0.0]]), (0.0, 0.0), 0.25, LocalCostmapParams())
    assert finer.cost.shape == (120, 120) and finer.params.robot_radius == pytest.approx(0.27)
    costmap = rolling_costmap(np.array([[1.0, 0.0], [9.0, 9.0]]), (0.0, 0.0), 0.25, COSTMAP)
    assert costmap.cost.shape == (60, 60) and costmap.grid.origin[:2] == (-1.5, -1.5)
    assert costmap.params.robot_radius == pytest.approx(0.26)  # Nav2's 0.01 m padding
    assert costmap.cost[costmap.grid.world_to_cell(0.8, 0.0)] == INSCRIBED
    assert costmap.cost[costmap.grid.world_to_cell(0.0, 1.4)] == 0  # beyond the inflation


def test_map_grid_critics_measure_manhattan_cells_to_the_route() -> None:
    costmap = rolling_costmap(np.empty((0, 2)), (0.0, 0.0), 0.25, COSTMAP)
    route = np.array([[0.0, 0.0], [1.0, 0.0]])
    cells = path_cells(route, costmap)
    assert (cells[0] == (30, 30)).all() and (cells[-1] == (30, 50)).all()
    path_field, goal_field = manhattan_field(cells, (60, 60)), manhattan_field(cells[-1:], (60, 60))
    end = trajectories([(0.0, 0.0, 0.0), (0.51, 0.31, 0.0)])
    assert map_grid(end, path_field, costmap, 0.0)[0] == 6.0  # 6 rows off the route
    assert map_grid(end, goal_field, costmap, 0.0)[0] == 10.0 + 6.0  # 10 columns, 6 rows
    # The align critics look 0.1 m ahead along the heading: pointing away costs 2 cells more.
    away = trajectories([(0.0, 0.0, 0.0), (0.51, 0.31, math.pi / 2)])
    assert map_grid(away, path_field, costmap, 0.1)[0] == 8.0
    assert (
        map_grid(trajectories([(0.0, 0.0, 0.0), (2.0, 0.0, 0.0)]), path_field, costmap, 0.0)[0]
        == np.inf
    )  # off the costmap


def test_a_route_is_cut_where_it_leaves_the_costmap() -> None:
    costmap = rolling_costmap(np.empty((0, 2)), (0.0, 0.0), 0.25, COSTMAP)
    cells = path_cells(np.array([[0.0, 0.0], [3.0, 0.0], [0.0, 0.1]]), costmap)
    assert cells[:, 1].max() == 59 and (cells[:, 0] == 30).all()  # the way back is not kept
    assert path_cells(np.array([[5.0, 5.0], [6.0, 5.0]]), costmap).shape == (0, 2)


def test_oscillation_forbids_turning_back_until_the_robot_has_moved() -> None:
    critic = Oscillation(CriticParams())
    both = trajectories(line(0, 0.1), line(0, 0.1))
    both.vtheta[:] = (-1.0, 1.0)
    critic.debrief((0.0, 0.0, 0.0), 0.0, 1.0)
    np.testing.assert_array_equal(critic.score(both), [0.0, 0.0])
    critic.debrief((0.0, 0.0, 0.1), 0.0, -1.0)  # turning back on the spot: a flip
    np.testing.assert_array_equal(critic.score(both), [0.0, np.inf])
    critic.debrief((0.0, 0.0, 0.15), 0.0, -1.0)  # turned only 0.05 rad since
    np.testing.assert_array_equal(critic.score(both), [0.0, np.inf])
    critic.debrief((0.06, 0.0, 0.2), 0.0, -1.0)  # moved 0.06 m > 0.05 m: forgotten
    np.testing.assert_array_equal(critic.score(both), [0.0, 0.0])
    critic.debrief((0.06, 0.0, 0.2), 0.3, 1.0)  # driving on: the yaw rate's sign is not watched
    critic.debrief((0.06, 0.0, 0.2), 0.3, -1.0)
    np.testing.assert_array_equal(critic.score(both), [0.0, 0.0])


def test_tracked_obstacle_rejects_meeting_its_prediction() -> None:
    costmap = rolling_costmap(np.empty((0, 2)), (0.0, 0.0), 0.25, COSTMAP)
    # A 0.2 m walker at (1, 1) heading down at 1 m/s crosses y = 0 at t = 1 s.
    centres, velocities, radii = np.array([[1.0, 1.0]]), np.array([[0.0, -1.0]]), np.array([0.2])
    meets = trajectories(line(0.0, 1.0))  # at (1, 0) at t = 1 s
    early = trajectories(line(0.0, 1.0, n=5))  # at (1, 0) at t = 0.4 s, 0.4 m ahead of it
    assert tracked_obstacle(meets, centres, velocities, radii, 0.28, costmap)[0] == np.inf
    clear = tracked_obstacle(early, centres, velocities, radii, 0.28, costmap)[0]
    assert clear == pytest.approx(252 * math.exp(-3.0 * (0.4 - 0.26)), abs=1.0)  # legal, a cost


def test_is_a_local_planner_that_follows_the_route() -> None:
    planner: LocalPlanner = DwbPlanner(DwbParams(robot=ROBOT))
    planner.reset()
    ahead = np.array([[0.0, 0.0], [2.0, 0.0]])
    command = planner.compute(observe(goal=(2.0, 0.0), path=ahead, final_goal=False))
    assert (command.cmd_vel.v, command.cmd_vel.omega) == (pytest.approx(0.8), 0.0)
    assert command.direction == (1.0, 0.0)
    # The route bends left: so does the command.
    left = np.array([[0.0, 0.0], [0.5, 0.0], [0.5, 1.5]])
    command = planner.compute(observe(goal=(0.5, 1.5), path=left, final_goal=False))
    assert command.cmd_vel.omega > 0.0


def test_without_a_route_it_heads_for_the_goal() -> None:
    command = DwbPlanner(DwbParams(robot=ROBOT)).compute(observe(goal=(0.0, 1.0)))
    assert command.cmd_vel.omega > 0.0


def test_a_wall_ahead_turns_it_aside() -> None:
    wall = np.column_stack((np.full(41, 0.6), np.linspace(-1.0, 1.0, 41)))
    planner = DwbPlanner(DwbParams(robot=ROBOT))
    obs = observe(goal=(2.0, 0.0), path=np.array([[0.0, 0.0], [2.0, 0.0]]), scan=wall)
    evaluation = planner.evaluate(obs)
    legal = np.isfinite(evaluation.total)
    assert legal.any() and not legal.all()
    straight = (evaluation.trajectories.vtheta == 0.0) & (evaluation.trajectories.vx > 0.4)
    assert not legal[straight].any()  # 0.8 m of travel would meet the wall
    assert evaluation.best == int(np.argmin(evaluation.total))


def test_boxed_in_no_trajectory_is_legal() -> None:
    angles = np.linspace(0.0, 2.0 * math.pi, 72, endpoint=False)
    cage = 0.2 * np.column_stack((np.cos(angles), np.sin(angles)))
    command = DwbPlanner(DwbParams(robot=ROBOT)).compute(observe(goal=(2.0, 0.0), scan=cage))
    assert command == NO_LEGAL_TRAJECTORY


def test_the_same_observation_gives_the_same_command() -> None:
    wall = np.column_stack((np.full(41, 0.9), np.linspace(-1.0, 1.0, 41)))
    obs = observe(goal=(2.0, 0.5), path=np.array([[0.0, 0.0], [2.0, 0.5]]), scan=wall)
    first = DwbPlanner(DwbParams(robot=ROBOT)).compute(obs)
    assert DwbPlanner(DwbParams(robot=ROBOT)).compute(obs) == first


def test_parameters_are_checked() -> None:
    with pytest.raises(ParamError, match="sim_time"):
        TrajectoryParams(sim_time=0.0)
    with pytest.raises(ParamError, match="vx_samples"):
        TrajectoryParams(vx_samples=0)
    with pytest.raises(ParamError, match="path_dist_scale"):
        CriticParams(path_dist_scale=-1.0)
    with pytest.raises(ParamError, match="costmap_padding"):
        LocalCostmapParams(costmap_padding=-0.1)


def forest(tmp_path: Path, seed: int) -> Path:
    """An 8 x 4 m BARN-like field: cylinders of 0.05-0.2 m placed at random until no more fit
    0.6 m from the others (so the gaps are 0.6-1 m), a 0.25 m robot crossing it."""
    rng, res = np.random.default_rng(seed), 0.05
    cylinders: list[tuple[float, float, float]] = []
    for _ in range(3000):
        x, y, r = rng.uniform(1.5, 6.5), rng.uniform(0.85, 3.15), rng.uniform(0.05, 0.2)
        if all(math.dist((x, y), c[:2]) - r - c[2] >= 0.6 for c in cylinders):
            cylinders.append((x, y, r))
    data = walled_room(8.0, 4.0, res, wall=res)
    rows, cols = np.mgrid[0 : data.shape[0], 0 : data.shape[1]]
    for x, y, r in cylinders:
        data[((cols + 0.5) * res - x) ** 2 + ((rows + 0.5) * res - y) ** 2 <= r * r] = OCCUPIED
    save_map(OccupancyGrid(data, res), tmp_path / "forest.yaml")
    scenario = {"map": "forest.yaml", "start": [0.7, 2.0, 0.0], "goal": [7.3, 2.0],
                "robot": {"radius": 0.25}, "timeout": 40.0}  # fmt: skip
    path = tmp_path / "forest_scenario.yaml"
    path.write_text(yaml.safe_dump(scenario), encoding="utf-8")
    return path


def test_astar_dwa_crosses_a_forest(tmp_path: Path) -> None:
    result = run(
        load_scenario(forest(tmp_path, seed=0)), RunSettings(planner=PlannerName.ASTAR_DWA)
    )
    assert result.outcome is Outcome.REACHED and result.collisions == 0
    assert result.min_clearance_m > 0.0
