"""Robot kinematics against closed-form motion; the geometric point robot; the odometry model."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from zenav.local.types import Pose2D, Twist2D
from zenav.sim.robot import (
    SIMULATED_ROBOT,
    OdometryParams,
    RobotState,
    integrate_unicycle,
    limit_command,
    odometry_update,
    step_geometric,
    step_kinematic,
)

PARAMS = SIMULATED_ROBOT


def drive(state: RobotState, command: Twist2D, dt: float, n: int) -> list[RobotState]:
    states = [state]
    for _ in range(n):
        states.append(step_kinematic(states[-1], command, PARAMS, dt))
    return states


def test_straight_line_at_cruise_speed() -> None:
    cmd = Twist2D(0.5, 0.0)
    states = drive(RobotState(Pose2D(1.0, 2.0, math.pi / 6), cmd), cmd, 0.05, 40)
    end = states[-1].pose
    assert end.x == pytest.approx(1.0 + 1.0 * math.cos(math.pi / 6), abs=1e-12)
    assert end.y == pytest.approx(2.0 + 1.0 * math.sin(math.pi / 6), abs=1e-12)
    assert end.yaw == pytest.approx(math.pi / 6, abs=1e-15)


def test_constant_curvature_traces_the_exact_circle() -> None:
    n, dt, v = 100, 0.05, 0.5
    omega = 2.0 * math.pi / (n * dt)
    r = v / omega
    cmd = Twist2D(v, omega)
    states = drive(RobotState(Pose2D(0.0, 0.0, 0.0), cmd), cmd, dt, n)
    for k, s in enumerate(states):
        phase = omega * k * dt
        assert s.pose.x == pytest.approx(r * math.sin(phase), abs=1e-9)
        assert s.pose.y == pytest.approx(r * (1.0 - math.cos(phase)), abs=1e-9)
        assert math.hypot(s.pose.x, s.pose.y - r) == pytest.approx(r, abs=1e-12)
    assert (states[-1].pose.x, states[-1].pose.y) == pytest.approx((0.0, 0.0), abs=1e-9)


def test_arc_integration_does_not_depend_on_dt() -> None:
    pose, twist = Pose2D(0.3, -0.2, 1.0), Twist2D(0.7, -1.3)
    one = integrate_unicycle(pose, twist, 1.0)
    many = pose
    for _ in range(64):
        many = integrate_unicycle(many, twist, 1.0 / 64)
    assert (many.x, many.y, many.yaw) == pytest.approx((one.x, one.y, one.yaw), abs=1e-12)


def test_acceleration_limits_ramp_speed_and_yaw_rate() -> None:
    dt = 0.1
    states = drive(RobotState(Pose2D(0.0, 0.0, 0.0)), Twist2D(0.8, 0.0), dt, 12)
    speeds = [s.twist.v for s in states[1:]]
    assert speeds == pytest.approx([min(0.1 * k, 0.8) for k in range(1, 13)], abs=1e-12)
    assert states[-1].pose.x == pytest.approx(sum(speeds) * dt, abs=1e-12)

    turns = drive(RobotState(Pose2D(0.0, 0.0, 0.0)), Twist2D(0.0, 2.0), dt, 8)
    rates = [s.twist.omega for s in turns[1:]]
    assert rates == pytest.approx([min(0.3 * k, 2.0) for k in range(1, 9)], abs=1e-12)
    assert turns[-1].pose.yaw == pytest.approx(sum(rates) * dt, abs=1e-12)


def test_speed_limits_clamp_both_directions() -> None:
    fast = Twist2D(PARAMS.max_speed, PARAMS.max_yaw_rate)
    assert limit_command(Twist2D(5.0, 9.0), fast, PARAMS, 0.05) == fast
    slow = Twist2D(-PARAMS.max_speed, -PARAMS.max_yaw_rate)
    assert limit_command(Twist2D(-5.0, -9.0), slow, PARAMS, 0.05) == slow


def test_geometric_step_moves_exactly_step_along_the_direction() -> None:
    state = RobotState(Pose2D(1.0, 1.0, 0.0))
    moved = step_geometric(state, (3.0, 4.0), 0.1, 0.05)
    assert (moved.pose.x, moved.pose.y) == pytest.approx((1.06, 1.08), abs=1e-15)
    assert moved.pose.yaw == pytest.approx(math.atan2(4.0, 3.0))
    assert moved.twist.v == pytest.approx(2.0)
    for _ in range(9):
        moved = step_geometric(moved, (3.0, 4.0), 0.1, 0.05)
    assert math.hypot(moved.pose.x - 1.0, moved.pose.y - 1.0) == pytest.approx(1.0, abs=1e-12)
    still = step_geometric(moved, (0.0, 0.0), 0.1, 0.05)
    assert still.pose == moved.pose
    assert still.twist == Twist2D()


def odometry_run(params: OdometryParams, seed: int, n: int = 20) -> tuple[Pose2D, Pose2D]:
    """Drive 1 m straight along +x in ``n`` steps; return (true, odometry) end poses."""
    rng = np.random.default_rng(seed)
    true = odom = Pose2D(0.0, 0.0, 0.0)
    for k in range(1, n + 1):
        after = Pose2D(k / n, 0.0, 0.0)
        odom = odometry_update(odom, true, after, params, rng)
        true = after
    return true, odom


def test_odometry_without_noise_is_the_truth_along_a_curve() -> None:
    rng = np.random.default_rng(0)
    cmd = Twist2D(0.6, 0.9)
    states = drive(RobotState(Pose2D(0.5, 0.5, 0.3), cmd), cmd, 0.05, 80)
    odom = states[0].pose
    for before, after in itertools.pairwise(states):
        odom = odometry_update(odom, before.pose, after.pose, OdometryParams(), rng)
    end = states[-1].pose
    assert (odom.x, odom.y, odom.yaw) == pytest.approx((end.x, end.y, end.yaw), abs=1e-12)


def test_odometry_drift_turns_heading_per_metre() -> None:
    _, odom = odometry_run(OdometryParams(drift_per_m=0.1), seed=0)
    assert odom.yaw == pytest.approx(0.1, abs=1e-12)
    assert math.hypot(odom.x, odom.y) < 1.0  # a curved path of length 1 m


def test_odometry_noise_grows_as_a_random_walk_in_distance() -> None:
    sigma = 0.05
    errors = [odometry_run(OdometryParams(noise_std_xy=sigma), seed=s)[1].y for s in range(400)]
    # 20 steps of 0.05 m, each with lateral std sigma * sqrt(0.05): total std sigma * sqrt(1 m).
    assert np.std(errors) == pytest.approx(sigma, rel=0.15)
    assert abs(np.mean(errors)) < 4 * sigma / math.sqrt(400)
