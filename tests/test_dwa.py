"""DWA: closed-form trajectories, the dynamic window, collision rejection and goal seeking."""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers.observations import observe
from helpers.worlds import wall

from zenav.local.dwa import DwaParams, DwaPlanner, thin_points, unicycle_states
from zenav.local.limits import velocity_window
from zenav.local.types import LocalPlanner, Pose2D, TrackedObstacle, Twist2D
from zenav.sim.robot import integrate_unicycle


def dense_path(pose: tuple[float, float, float], command: Twist2D, duration: float) -> np.ndarray:
    times = np.linspace(0.0, duration, 2001)
    x, y, _ = unicycle_states(pose, np.array([command.v]), np.array([command.omega]), times)
    return np.column_stack((x[0], y[0]))


def test_is_a_local_planner() -> None:
    # At rest facing a goal 5 m ahead: it sets off straight at the one period's acceleration
    # (1.0 m/s^2 * 0.1 s).
    planner: LocalPlanner = DwaPlanner()
    planner.reset()
    command = planner.compute(observe(goal=(5.0, 0.0)))
    assert (command.cmd_vel, command.direction) == (Twist2D(0.1, 0.0), (1.0, 0.0))


def test_unicycle_states_by_hand() -> None:
    # v = 1, omega = pi/2 for 1 s from the origin: radius 2/pi, a quarter circle to (2/pi, 2/pi).
    x, y, yaw = unicycle_states((0, 0, 0), np.array([1.0]), np.array([np.pi / 2]), np.array([1.0]))
    assert (x[0, 0], y[0, 0], yaw[0, 0]) == pytest.approx((2 / np.pi, 2 / np.pi, np.pi / 2))
    # A straight line from (1, 2) heading +y at 0.5 m/s for 2 s ends at (1, 3).
    x, y, _ = unicycle_states((1, 2, np.pi / 2), np.array([0.5]), np.array([0.0]), np.array([2.0]))
    assert (x[0, 0], y[0, 0]) == pytest.approx((1.0, 3.0))


def test_thin_points_keeps_the_nearest_per_cell() -> None:
    points = np.array([[1.01, 0.01], [1.04, 0.04], [1.2, 0.0], [-1.0, -1.0]])
    kept = thin_points(points, np.zeros(2), 0.05)
    np.testing.assert_allclose(sorted(map(tuple, kept)), [(-1.0, -1.0), (1.01, 0.01), (1.2, 0.0)])


def test_samples_cover_the_dynamic_window() -> None:
    prm = DwaParams()
    v, omega = DwaPlanner(prm).samples(observe(goal=(10.0, 0.0), twist=Twist2D(0.3, 0.2)))
    # From (0.3, 0.2) within dt = 0.1: v in 0.3 -+ 1.0 * 0.1, omega in 0.2 -+ 3.0 * 0.1.
    assert (v.min(), v.max()) == pytest.approx((0.2, 0.4))
    assert (omega.min(), omega.max()) == pytest.approx((-0.1, 0.5))
    assert v.size == prm.v_samples * prm.omega_samples


def test_open_space_drives_toward_the_goal() -> None:
    planner = DwaPlanner()
    command = planner.compute(observe(goal=(3.0, 0.0), twist=Twist2D(0.3, 0.0)))
    assert command.cmd_vel.v == pytest.approx(0.4)  # the fastest reachable speed
    assert command.cmd_vel.omega == pytest.approx(0.0, abs=1e-9)
    assert command.direction == pytest.approx((1.0, 0.0))
    behind = planner.compute(observe(goal=(0.0, 3.0)))  # goal to the left, from rest
    # Turning left as fast as one period from rest allows (3.0 rad/s^2 * 0.1 s), creeping on.
    assert (behind.cmd_vel.v, behind.cmd_vel.omega) == pytest.approx((0.1, 0.3))


def test_reaches_an_open_space_goal() -> None:
    planner, pose, twist = DwaPlanner(), Pose2D(0.0, 0.0, 0.0), Twist2D()
    goal = (3.0, 2.0)
    for _ in range(200):
        command = planner.compute(observe(pose.x, pose.y, pose.yaw, goal=goal, twist=twist))
        if command.cmd_vel == Twist2D(0.0, 0.0):
            break
        twist = command.cmd_vel
        pose = integrate_unicycle(pose, twist, planner.params.dt)
    assert math.hypot(goal[0] - pose.x, goal[1] - pose.y) <= planner.params.goal_tolerance


def min_distance(path: np.ndarray, points: np.ndarray) -> float:
    return float(np.min(np.linalg.norm(path[:, None, :] - points[None, :, :], axis=2)))


def test_wall_ahead_picks_a_command_that_can_still_stop_before_it() -> None:
    prm = DwaParams()
    scan = wall(0.65, -1.0, 1.0, spacing=0.02)
    obs = observe(goal=(3.0, 0.3), scan=scan, twist=Twist2D(0.4, 0.3))
    command = DwaPlanner(prm).compute(obs)
    assert command.direction != (0.0, 0.0)
    # Fox et al.'s admissibility: braking at max_accel along the chosen arc stops the robot
    # (with its safety margin) before the wall.
    v = command.cmd_vel.v
    braking_time = v / prm.robot.max_accel
    path = dense_path((0.0, 0.0, 0.0), command.cmd_vel, braking_time)
    assert min_distance(path, scan) >= prm.body_radius - 1e-3
    # Heading into the wall is admissible (its contact, 0.38 m ahead, is beyond the 0.08 m
    # braking distance) but scores less clearance than turning toward the goal's side.
    assert command.cmd_vel.omega > 0.0


def test_never_collides_with_a_wall_in_closed_loop() -> None:
    prm = DwaParams()
    planner, pose, twist = DwaPlanner(prm), Pose2D(0.0, 0.0, 0.0), Twist2D(0.5, 0.0)
    scan = wall(1.2, -1.0, 1.0, spacing=0.02)
    for _ in range(100):
        obs = observe(pose.x, pose.y, pose.yaw, goal=(3.0, 0.0), scan=scan, twist=twist)
        command = planner.compute(obs)
        twist = command.cmd_vel
        pose = integrate_unicycle(pose, twist, prm.dt)
        assert np.min(np.hypot(scan[:, 0] - pose.x, scan[:, 1] - pose.y)) >= prm.robot.radius


def test_avoids_the_predicted_position_of_a_moving_obstacle() -> None:
    # A person crossing from (1, -1) at 0.8 m/s in +y meets the straight-on robot near (0.6, 0).
    prm = DwaParams(sim_time=1.5)  # the crossing happens 1.25 s ahead
    times = np.linspace(0.0, prm.sim_time, 301)
    person_path = np.column_stack((np.full(times.size, 1.0), -1.0 + 0.8 * times))

    def gap(command: Twist2D) -> float:
        """Closest approach of robot and person surfaces, at equal times."""
        path = dense_path((0.0, 0.0, 0.0), command, prm.sim_time)
        path = path[np.linspace(0, path.shape[0] - 1, times.size).astype(int)]
        return float(np.min(np.linalg.norm(path - person_path, axis=1))) - 0.25

    moving = TrackedObstacle(position=(1.0, -1.0), velocity=(0.0, 0.8), radius=0.25)
    command = DwaPlanner(prm).compute(
        observe(goal=(4.0, 0.0), twist=Twist2D(0.5), obstacles=(moving,))
    )
    assert gap(command.cmd_vel) >= prm.robot.radius - 1e-3

    # Taken for a static obstacle, the person would be driven into.
    frozen = TrackedObstacle(position=(1.0, -1.0), velocity=(0.0, 0.0), radius=0.25)
    naive = DwaPlanner(prm).compute(
        observe(goal=(4.0, 0.0), twist=Twist2D(0.5), obstacles=(frozen,))
    )
    assert gap(naive.cmd_vel) < prm.robot.radius


def test_brakes_when_nothing_is_admissible() -> None:
    angles = np.linspace(-np.pi, np.pi, 360, endpoint=False)
    cage = 0.15 * np.column_stack((np.cos(angles), np.sin(angles)))  # inside the robot radius
    command = DwaPlanner().compute(observe(goal=(5.0, 0.0), scan=cage, twist=Twist2D(0.3, 0.0)))
    assert command.direction == (0.0, 0.0)
    assert command.cmd_vel.v == pytest.approx(0.2)  # 0.3 - max_accel * dt


def test_zero_command_at_the_goal() -> None:
    command = DwaPlanner().compute(observe(goal=(0.05, 0.0), twist=Twist2D(0.2, 0.1)))
    assert command.cmd_vel == Twist2D(0.0, 0.0)
    assert command.direction == (0.0, 0.0)


def test_commands_never_exceed_the_limits() -> None:
    prm = DwaParams()
    planner = DwaPlanner(prm)
    rng = np.random.default_rng(11)
    for _ in range(100):
        twist = Twist2D(float(rng.uniform(-0.3, 0.9)), float(rng.uniform(-2.5, 2.5)))
        scan = rng.uniform(-2.0, 2.0, size=(rng.integers(0, 100), 2))
        gx, gy = rng.uniform(-3.0, 3.0, size=2)
        obs = observe(goal=(float(gx), float(gy)), scan=scan, twist=twist)
        command = planner.compute(obs).cmd_vel
        assert prm.min_speed <= command.v <= prm.robot.max_speed
        assert abs(command.omega) <= prm.robot.max_yaw_rate
        if math.hypot(gx, gy) <= prm.goal_tolerance:  # only at the goal may it stop at once
            assert command == Twist2D(0.0, 0.0)
            continue
        v_lo, v_hi = velocity_window(
            twist.v, prm.min_speed, prm.robot.max_speed, prm.robot.max_accel, prm.dt
        )
        w_lo, w_hi = velocity_window(
            twist.omega,
            -prm.robot.max_yaw_rate,
            prm.robot.max_yaw_rate,
            prm.robot.max_yaw_accel,
            prm.dt,
        )
        assert v_lo - 1e-12 <= command.v <= v_hi + 1e-12
        assert w_lo - 1e-12 <= command.omega <= w_hi + 1e-12


def test_params_are_validated() -> None:
    with pytest.raises(ValueError, match="sim_time"):
        DwaParams(sim_time=0.0)
    with pytest.raises(ValueError, match="min_speed"):
        DwaParams(min_speed=1.0)
