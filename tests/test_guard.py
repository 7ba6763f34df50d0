"""The collision guard: what it lets through, and how it slows what it does not."""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers.worlds import wall

from zenav.local.guard import PASS, GuardLimits, TrackedDiscs, guard, shortfall
from zenav.local.limits import RobotLimits
from zenav.local.sweep import braking_travel, sweep_gap
from zenav.local.types import Twist2D

RADIUS, MARGIN, TRACK_MARGIN, ACCEL, YAW_ACCEL, PERIOD = 0.2, 0.02, 0.05, 1.0, 3.0, 0.1
ROBOT = RobotLimits(radius=RADIUS, max_accel=ACCEL, max_yaw_accel=YAW_ACCEL)
LIMITS = GuardLimits(ROBOT, MARGIN, TRACK_MARGIN, 0.1, 0.0, 1.0, PERIOD)
ORIGIN = (0.0, 0.0, 0.0)
NO_TRACKS = (np.empty((0, 2)), np.empty((0, 2)), np.empty(0), np.empty(0), np.empty((0, 2)))


def standing(centres: list[list[float]], radii: list[float]) -> TrackedDiscs:
    """Tracked discs at rest, their velocities known exactly."""
    k = len(radii)
    return np.array(centres), np.zeros((k, 2)), np.array(radii), np.zeros(k), np.zeros((k, 2))


def wall_at(x: float) -> np.ndarray:
    """Points on the line x = ``x``, 1 cm apart, from y = -2 to 2."""
    return wall(x, -2.0, 2.0, spacing=0.01)


def test_a_clear_command_passes_unchanged() -> None:
    command = Twist2D(0.5, 0.3)
    assert guard(command, Twist2D(0.5, 0.3), wall_at(3.0), NO_TRACKS, ORIGIN, LIMITS) == command


def test_toward_a_wall_it_slows_to_a_speed_that_stops_in_time() -> None:
    points = wall_at(0.5)  # 0.17 m of gap from x = 0.13: 0.5 m/s needs 0.175 m
    out = guard(Twist2D(0.5, 0.0), Twist2D(0.5, 0.0), points, NO_TRACKS, (0.13, 0.0, 0.0), LIMITS)
    travel = braking_travel(out.v, PERIOD, ACCEL)
    assert 0.0 <= out.v < 0.5
    sizes = np.zeros(len(points))
    assert sweep_gap(points, sizes, (0.13, 0.0, 0.0), (out.v, 0.0), travel, RADIUS)[1] >= MARGIN


def test_nearer_than_the_margin_it_may_slide_along_but_not_come_nearer() -> None:
    points = wall_at(0.21)  # 1 cm of gap, facing along the wall
    along = Twist2D(0.3, 0.0)
    assert guard(along, along, points, NO_TRACKS, (0.0, 0.0, math.pi / 2), LIMITS) == along
    into = guard(Twist2D(0.3, -0.3), along, points, NO_TRACKS, (0.0, 0.0, math.pi / 2), LIMITS)
    assert (into.v, into.omega) == pytest.approx((0.2, 0.3))  # slowed, turned away
    travel = braking_travel(into.v, PERIOD, ACCEL)
    pose, sizes = (0.0, 0.0, math.pi / 2), np.zeros(len(points))
    now, smallest = sweep_gap(points, sizes, pose, (into.v, into.omega), travel, RADIUS)
    assert smallest >= now - 1e-9


def test_turning_on_the_spot_and_an_empty_scan_pass() -> None:
    spin = Twist2D(0.0, 1.0)
    assert guard(spin, Twist2D(), wall_at(0.2), NO_TRACKS, ORIGIN, LIMITS) == spin
    drive = Twist2D(0.5, 0.0)
    assert guard(drive, drive, np.empty((0, 2)), NO_TRACKS, ORIGIN, LIMITS) == drive


def test_at_speed_against_a_wall_it_brakes_as_hard_as_allowed() -> None:
    """0.5 m/s, 0.1 m from a wall: nothing is clear; the slowest speed in reach keeps most gap."""
    out = guard(Twist2D(0.5, 0.0), Twist2D(0.5, 0.0), wall_at(0.3), NO_TRACKS, ORIGIN, LIMITS)
    assert out.v == pytest.approx(0.4)


def test_a_disc_counts_from_its_surface() -> None:
    """A tracked obstacle of radius 0.3 centred 1 m ahead: 0.5 m of gap, 0.2 m after 0.3 m."""
    now, smallest = sweep_gap(
        np.array([[1.0, 0.0]]), np.array([0.3]), ORIGIN, (0.5, 0.0), 0.3, RADIUS
    )
    assert (now, smallest) == pytest.approx((0.5, 0.2))


def test_it_brakes_for_a_tracked_obstacle_it_would_run_into() -> None:
    """The planner takes tracked obstacles out of the scan; the guard still holds them off.
    0.24 m of gap: braking from 0.5 m/s drives 0.15 m in 0.5 s, while the margin grows to
    0.05 + 0.1 x 0.5 m (and half a sampling step): a little slower passes."""
    tracks = standing([[0.74, 0.0]], [0.3])
    out = guard(Twist2D(0.5, 0.0), Twist2D(0.5, 0.0), np.empty((0, 2)), tracks, ORIGIN, LIMITS)
    assert 0.4 < out.v < 0.5 and out.omega == 0.0
    assert shortfall(out, np.empty((0, 2)), tracks, ORIGIN, LIMITS) <= PASS
    far = standing([[3.0, 0.0]], [0.3])
    drive = Twist2D(0.5, 0.0)
    assert guard(drive, drive, np.empty((0, 2)), far, ORIGIN, LIMITS) == drive


def test_when_nothing_passes_it_brakes_along_its_arc_as_hard_as_it_can() -> None:
    """At 0.5 m/s on an arc, a disc 0.3 m ahead coming at 0.6 m/s: no command in reach keeps out
    of its predicted place while the robot moves, and the guard sends the braking
    continuation, slower by max_accel x period on the same arc, not a turn."""
    tracks: TrackedDiscs = (
        np.array([[0.8, 0.0]]),
        np.array([[-0.6, 0.0]]),
        np.array([0.3]),
        np.zeros(1),
        np.array([[-0.6, 0.0]]),
    )
    out = guard(Twist2D(0.5, 0.8), Twist2D(0.5, 0.5), np.empty((0, 2)), tracks, ORIGIN, LIMITS)
    assert (out.v, out.omega) == pytest.approx((0.4, 0.4))
    assert shortfall(out, np.empty((0, 2)), tracks, ORIGIN, LIMITS) > PASS
