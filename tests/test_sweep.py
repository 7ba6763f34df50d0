"""Disc sweeps against closed-form cases and dense simulation: free distance, contact distance,
swept gap, and the straight-line contact the first two share."""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers.worlds import scan_gap

from zenav.local.dwa import unicycle_states
from zenav.local.sweep import braking_travel, contact_distance, free_distance_ahead

RADIUS = 0.2
ORIGIN = (0.0, 0.0, 0.0)
NONE, NO_RADII = np.empty((0, 2)), np.empty(0)


# --- free distance (the APF's drive) ------------------------------------------------------------


def test_free_distance_along_an_arc() -> None:
    # A wall segment ahead-left, clear of the straight line for a disc of radius 0.27.
    points = np.column_stack((np.full(41, 0.3), np.linspace(0.35, 0.7, 41)))
    assert free_distance_ahead(points, 0.0, 0.0, 0.0, 0.27, NONE, NO_RADII) == math.inf
    # Turning left on a 0.53 m radius the disc meets it about 0.3 m along the arc (the centre
    # passes x = 0.3 at y = 0.09, 0.26 m from the wall's end); turning right it never does.
    left = free_distance_ahead(points, 0.0, 0.0, 0.0, 0.27, NONE, NO_RADII, 1.0 / 0.53, 1.0)
    assert 0.2 <= left <= 0.32
    right = free_distance_ahead(points, 0.0, 0.0, 0.0, 0.27, NONE, NO_RADII, -1.0 / 0.53, 1.0)
    assert right == 1.0
    # A disc already touching a point is not stopped by it while moving away.
    behind = np.array([[-0.2, 0.0]])
    assert free_distance_ahead(behind, 0.0, 0.0, 0.0, 0.27, NONE, NO_RADII, 0.5, 1.0) == 1.0


def test_straight_on_the_free_distance_is_dwas_contact_distance() -> None:
    """The same points ahead, behind, beside and inside the disc: one line contact, bit for bit."""
    rng = np.random.default_rng(5)
    points = rng.uniform(-1.5, 1.5, size=(400, 2))
    for radius in (0.1, 0.27, 0.6):
        dwa = contact_distance(np.array([0.4]), np.array([0.0]), math.inf, points, radius)[0]
        for i in range(points.shape[0]):
            one = points[i : i + 1]
            alone = contact_distance(np.array([0.4]), np.array([0.0]), math.inf, one, radius)[0]
            assert free_distance_ahead(one, 0.0, 0.0, 0.0, radius, NONE, NO_RADII) == alone
        assert free_distance_ahead(points, 0.0, 0.0, 0.0, radius, NONE, NO_RADII) == dwa


# --- contact distance (DWA's dist) ------------------------------------------------------------


def test_contact_distance_matches_dense_simulation() -> None:
    rng = np.random.default_rng(3)
    v = rng.uniform(-0.5, 0.5, 60)
    omega = rng.uniform(-3.0, 3.0, 60)
    omega[:5], v[5:8] = 0.0, 0.0  # straight lines and turns in place
    v[8], omega[8] = 0.1, 5.0  # more than a full turn within the length
    points = rng.uniform(-2.0, 2.0, size=(40, 2))
    points = points[np.hypot(points[:, 0], points[:, 1]) > 0.3]  # none inside the disc at start
    radius, length = 0.25, 1.2
    exact = contact_distance(v, omega, length, points, radius)
    # Dense walk along each curvature at unit speed: arc length = time.
    arc = np.linspace(0.0, length, 3001)
    unit = np.where(v < 0.0, -1.0, 1.0)
    curvature = np.where(v != 0.0, omega / np.where(v != 0.0, np.abs(v), 1.0), 0.0)
    x, y, _ = unicycle_states((0, 0, 0), unit, curvature, arc)
    gap = np.min(
        np.hypot(
            x[:, :, None] - points[None, None, :, 0], y[:, :, None] - points[None, None, :, 1]
        ),
        axis=2,
    )
    for k in range(v.size):
        touching = np.flatnonzero(gap[k] < radius)
        if v[k] == 0.0 and omega[k] != 0.0:
            assert exact[k] == np.inf  # a turn in place touches nothing
        elif touching.size == 0:
            assert exact[k] == np.inf
        else:
            assert exact[k] == pytest.approx(arc[touching[0]], abs=2e-3)


def test_contact_distance_ignores_what_the_robot_moves_away_from() -> None:
    inside = np.array([[0.1, 0.0]])  # within the 0.25 m disc, straight ahead
    assert contact_distance(np.array([0.5]), np.array([0.0]), 1.0, inside, 0.25)[0] == 0.0
    assert contact_distance(np.array([-0.5]), np.array([0.0]), 1.0, inside, 0.25)[0] == np.inf
    turning = contact_distance(np.array([-0.5]), np.array([0.5]), 1.0, inside, 0.25)
    assert turning[0] == np.inf


# --- swept gap (the collision guard) ------------------------------------------------------------


def test_straight_toward_a_point_loses_the_travel() -> None:
    points = np.array([[1.0, 0.0]])
    now, smallest = scan_gap(points, ORIGIN, (0.5, 0.0), 0.3, RADIUS)
    assert now == pytest.approx(0.8)
    assert smallest == pytest.approx(0.5)


def test_backward_moves_away_from_a_point_ahead() -> None:
    points = np.array([[1.0, 0.0]])
    now, smallest = scan_gap(points, ORIGIN, (-0.5, 0.0), 0.3, RADIUS)
    assert smallest == pytest.approx(now)


def test_an_arc_keeps_its_distance_to_its_centre() -> None:
    """Curvature 2 turns about (0, 0.5): a point there stays 0.5 m from the robot centre."""
    now, smallest = scan_gap(np.array([[0.0, 0.5]]), ORIGIN, (0.5, 1.0), 1.0, RADIUS)
    assert now == pytest.approx(0.3)
    assert smallest == pytest.approx(0.3, abs=1e-9)


def test_an_arc_swings_into_a_point_beside_it() -> None:
    """Turning left at radius 0.5 from (0, 0) reaches (0.5, 0.5) after a quarter circle."""
    now, smallest = scan_gap(np.array([[0.5, 0.5]]), ORIGIN, (0.5, 1.0), math.pi / 4, RADIUS)
    assert now == pytest.approx(math.hypot(0.5, 0.5) - RADIUS)
    assert smallest == pytest.approx(-RADIUS, abs=0.02)


def test_braking_travel() -> None:
    assert braking_travel(0.5, 0.1, 1.0) == pytest.approx(0.05 + 0.125)
    assert braking_travel(-0.5, 0.1, 1.0) == pytest.approx(0.05 + 0.125)
