"""Potential-field forces against hand-computed values and against the potentials' gradients."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from zenav.local import fields

K_ATT, K_REP, K_V, R, P = 3.0, 5.0, 3.0, 3.0, 2.0  # the paper's dynamic-test parameters


def numerical_gradient(
    f: Callable[[np.ndarray], float], x: np.ndarray, h: float = 1e-6
) -> np.ndarray:
    """Central differences of a scalar function of a 2-vector."""
    grad = np.zeros(2)
    for i in range(2):
        e = np.zeros(2)
        e[i] = h
        grad[i] = (f(x + e) - f(x - e)) / (2.0 * h)
    return grad


# --- hand-computed values -------------------------------------------------------------------


def test_khatib_attraction_by_hand() -> None:
    # x = (1, 2), goal = (4, 6): goal - x = (3, 4), rho_g = 5.
    # p = 2: F = k_att (goal - x) = 3 * (3, 4) = (9, 12); U = 1/2 * 3 * 25 = 37.5.
    np.testing.assert_allclose(fields.attractive_force((1, 2), (4, 6), K_ATT), [9.0, 12.0])
    assert fields.attractive_potential((1, 2), (4, 6), K_ATT) == pytest.approx(37.5)
    # p = 3: |F| = 3/2 * 3 * 5^2 = 112.5 along (0.6, 0.8) = (67.5, 90).
    np.testing.assert_allclose(fields.attractive_force((1, 2), (4, 6), K_ATT, 3.0), [67.5, 90.0])
    np.testing.assert_allclose(fields.attractive_force((4, 6), (4, 6), K_ATT), [0.0, 0.0])


def test_khatib_repulsion_by_hand() -> None:
    # Obstacle at (1, 0), robot at the origin: rho = 1, obstacle -> robot = (-1, 0).
    # |F| = k_rep (1/rho - 1/r) / rho^2 = 5 * (1 - 1/3) / 1 = 10/3.
    force = fields.khatib_repulsive_force((0, 0), [[1, 0]], K_REP, R)
    np.testing.assert_allclose(force, [-10.0 / 3.0, 0.0])
    # U = 1/2 * 5 * (2/3)^2 = 10/9.
    assert fields.khatib_repulsive_potential((0, 0), [[1, 0]], K_REP, R) == pytest.approx(10 / 9)
    # Robot radius 0.5 is subtracted: rho = 0.5, |F| = 5 * (2 - 1/3) / 0.25 = 100/3.
    force = fields.khatib_repulsive_force((0, 0), [[1, 0]], K_REP, R, radius=0.5)
    np.testing.assert_allclose(force, [-100.0 / 3.0, 0.0])
    # A second obstacle at (0, 2): rho = 2, |F| = 5 * (1/2 - 1/3) / 4 = 5/24 along (0, -1) (Eq. 12).
    force = fields.khatib_repulsive_force((0, 0), [[1, 0], [0, 2]], K_REP, R)
    np.testing.assert_allclose(force, [-10.0 / 3.0, -5.0 / 24.0])
    # Beyond the influence radius (rho = 4 > 3) there is no force.
    np.testing.assert_allclose(fields.khatib_repulsive_force((0, 0), [[4, 0]], K_REP, R), [0, 0])


def test_improved_repulsion_components_by_hand() -> None:
    # Robot at the origin, obstacle at (0, -1): rho = 1, obstacle -> robot = (0, 1).
    # Goal at (2, 0): rho_g = 2, robot -> goal = (1, 0). k_rep = 5, r = 3, p = 2.
    rep1, rep2 = fields.improved_repulsive_components((0, 0), [[0, -1]], (2, 0), K_REP, R, P)
    # Eq. 15: F_rep1 = k_rep (1/rho - 1/r) rho_g^p / rho^2 = 5 * (2/3) * 4 / 1 = 40/3, along (0, 1).
    np.testing.assert_allclose(rep1, [[0.0, 40.0 / 3.0]])
    # Eq. 16: F_rep2 = p/2 k_rep (1/rho - 1/r)^2 rho_g^(p-1) = 1 * 5 * 4/9 * 2 = 40/9, along (1, 0).
    np.testing.assert_allclose(rep2, [[40.0 / 9.0, 0.0]])
    total = fields.improved_repulsive_force((0, 0), [[0, -1]], (2, 0), K_REP, R, P)
    np.testing.assert_allclose(total, [40.0 / 9.0, 40.0 / 3.0])  # Eq. 14


def test_improved_repulsion_divides_by_rho_squared() -> None:
    # Eq. 15 is read with rho^2: obstacle at (0, -2), rho = 2, goal (2, 0), rho_g = 2:
    # F_rep1 = 5 * (1/2 - 1/3) * 4 / 4 = 5/6 (it would be 5/3 with rho instead of rho^2).
    rep1, _ = fields.improved_repulsive_components((0, 0), [[0, -2]], (2, 0), K_REP, R, P)
    np.testing.assert_allclose(rep1, [[0.0, 5.0 / 6.0]])


def test_improved_repulsion_vanishes_beyond_r_and_at_the_goal() -> None:
    rep1, rep2 = fields.improved_repulsive_components((0, 0), [[0, -3.5]], (2, 0), K_REP, R, P)
    np.testing.assert_allclose(rep1, 0.0)
    np.testing.assert_allclose(rep2, 0.0)
    # Goal 1 mm away, obstacle at rho = 1: F_rep1 = 5 * 2/3 * 1e-6 = 3.3e-6,
    # F_rep2 = 5 * 4/9 * 1e-3 = 2.2e-3, while Khatib's repulsion stays 10/3.
    rep1, rep2 = fields.improved_repulsive_components((0, 0), [[0, -1]], (1e-3, 0), K_REP, R, P)
    np.testing.assert_allclose(rep1, [[0.0, 5.0 * (2.0 / 3.0) * 1e-6]])
    np.testing.assert_allclose(rep2, [[5.0 * (4.0 / 9.0) * 1e-3, 0.0]])
    magnitudes = [
        np.linalg.norm(fields.improved_repulsive_force((0, 0), [[0, -1]], (d, 0), K_REP, R, P))
        for d in (1.0, 0.1, 0.01, 0.0)
    ]
    assert magnitudes == sorted(magnitudes, reverse=True)
    assert magnitudes[-1] == 0.0


def test_velocity_attraction_by_hand() -> None:
    # v = (0.5, 0), static goal: F = k_v (v_goal - v) = 3 * (-0.5, 0) = (-1.5, 0) for p = 2.
    np.testing.assert_allclose(fields.velocity_attractive_force((0.5, 0), (0, 0), K_V), [-1.5, 0])
    # U = 1/2 * 3 * 0.5^2 = 0.375 (Eq. 17's velocity term).
    assert fields.velocity_attractive_potential((0.5, 0), (0, 0), K_V) == pytest.approx(0.375)


def test_velocity_repulsion_only_while_approaching() -> None:
    robot, obstacle, radius = (0.0, 0.0), [[2.0, 0.0]], 0.5  # rho = 2 - 0.5 = 1.5 <= r
    # Robot at (1, 0) m/s, obstacle at (-1, 0) m/s: v - v_obs = (2, 0), toward the obstacle,
    # so F = -k_rep e = -5 * (1, 0) (Eq. 25).
    force = fields.velocity_repulsive_force(robot, (1, 0), obstacle, [[-1, 0]], K_REP, R, radius)
    np.testing.assert_allclose(force, [-5.0, 0.0])
    # A standing robot and an obstacle coming at it: v - v_obs = (1, 0), also approaching.
    force = fields.velocity_repulsive_force(robot, (0, 0), obstacle, [[-1, 0]], K_REP, R, radius)
    np.testing.assert_allclose(force, [-5.0, 0.0])
    # The obstacle pulls away faster than the robot follows: v - v_obs = (-1, 0), no term.
    force = fields.velocity_repulsive_force(robot, (1, 0), obstacle, [[2, 0]], K_REP, R, radius)
    np.testing.assert_allclose(force, [0.0, 0.0])
    # Passing sideways (relative velocity perpendicular to the line of sight): not approaching.
    force = fields.velocity_repulsive_force(robot, (0, 1), obstacle, [[0, 0]], K_REP, R, radius)
    np.testing.assert_allclose(force, [0.0, 0.0])
    # Approaching but outside the influence radius (rho = 4.5 > 3): no term.
    force = fields.velocity_repulsive_force(robot, (1, 0), [[5, 0]], [[-1, 0]], K_REP, R, radius)
    np.testing.assert_allclose(force, [0.0, 0.0])


def test_no_obstacles_means_no_repulsion() -> None:
    empty = np.empty((0, 2))
    np.testing.assert_allclose(fields.khatib_repulsive_force((0, 0), empty, K_REP, R), [0, 0])
    np.testing.assert_allclose(
        fields.improved_repulsive_force((0, 0), empty, (1, 1), K_REP, R, P), [0, 0]
    )
    np.testing.assert_allclose(
        fields.velocity_repulsive_force((0, 0), (1, 0), empty, empty, K_REP, R), [0, 0]
    )


# --- forces are minus the gradients of their potentials --------------------------------------

OBSTACLES = np.array([[1.0, 0.5], [-0.5, 1.5], [0.3, -1.2], [2.5, 2.5]])
GOAL = np.array([3.0, -1.0])


def sample_positions(rng: np.random.Generator, n: int = 20) -> list[np.ndarray]:
    """Robot positions whose distance to every obstacle is >= 0.2 (away from the rho clamp)."""
    out: list[np.ndarray] = []
    while len(out) < n:
        x = rng.uniform(-2.0, 3.0, size=2)
        if np.min(np.linalg.norm(OBSTACLES - x, axis=1)) >= 0.2:
            out.append(x)
    return out


@pytest.mark.parametrize("p", [1.0, 2.0, 3.0])
def test_attraction_is_minus_gradient(p: float, rng: np.random.Generator) -> None:
    for x in sample_positions(rng):
        grad = numerical_gradient(lambda y: fields.attractive_potential(y, GOAL, K_ATT, p), x)
        np.testing.assert_allclose(fields.attractive_force(x, GOAL, K_ATT, p), -grad, rtol=1e-5)


@pytest.mark.parametrize("radius", [0.0, 0.1])
def test_khatib_repulsion_is_minus_gradient(radius: float, rng: np.random.Generator) -> None:
    def potential(y: np.ndarray) -> float:
        return fields.khatib_repulsive_potential(y, OBSTACLES, K_REP, R, radius)

    for x in sample_positions(rng):
        force = fields.khatib_repulsive_force(x, OBSTACLES, K_REP, R, radius)
        np.testing.assert_allclose(force, -numerical_gradient(potential, x), rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("p", [1.0, 2.0, 3.0])
def test_improved_repulsion_is_minus_gradient(p: float, rng: np.random.Generator) -> None:
    def potential(y: np.ndarray) -> float:
        return fields.improved_repulsive_potential(y, OBSTACLES, GOAL, K_REP, R, p, 0.1)

    for x in sample_positions(rng):
        force = fields.improved_repulsive_force(x, OBSTACLES, GOAL, K_REP, R, p, 0.1)
        np.testing.assert_allclose(force, -numerical_gradient(potential, x), rtol=1e-5, atol=1e-5)


def test_velocity_attraction_is_minus_velocity_gradient(rng: np.random.Generator) -> None:
    goal_velocity = np.array([0.2, -0.1])
    for v in rng.uniform(-1.0, 1.0, size=(20, 2)):
        grad = numerical_gradient(
            lambda u: fields.velocity_attractive_potential(u, goal_velocity, K_V, 2.5), v
        )
        force = fields.velocity_attractive_force(v, goal_velocity, K_V, 2.5)
        np.testing.assert_allclose(force, -grad, rtol=1e-5, atol=1e-8)


def test_velocity_repulsion_is_minus_velocity_gradient(rng: np.random.Generator) -> None:
    positions = np.array([[1.0, 0.0], [0.0, 1.5], [-1.0, -1.0]])
    velocities = np.array([[-0.5, 0.0], [0.3, -0.4], [0.0, 0.2]])
    checked = 0
    for v in rng.uniform(-1.0, 1.0, size=(30, 2)):
        relative = v - velocities
        toward = positions
        if np.min(np.abs(np.sum(relative * toward, axis=1))) < 1e-3:
            continue  # too close to the approach/recede switch for central differences
        grad = numerical_gradient(
            lambda u: fields.velocity_repulsive_potential(
                (0, 0), u, positions, velocities, K_REP, R, 0.2
            ),
            v,
        )
        force = fields.velocity_repulsive_force((0, 0), v, positions, velocities, K_REP, R, 0.2)
        np.testing.assert_allclose(force, -grad, rtol=1e-5, atol=1e-8)
        checked += 1
    assert checked >= 20


# --- Choset's goal-distance saturation d* ------------------------------------------------------


def test_attraction_is_conic_beyond_d_star() -> None:
    # Goal 10 m away along +x, d* = 2: |F| = k_att * d* = 6 (Khatib's would be 30).
    np.testing.assert_allclose(fields.attractive_force((0, 0), (10, 0), K_ATT, 2.0, 2.0), [6, 0])
    np.testing.assert_allclose(fields.attractive_force((0, 0), (1, 0), K_ATT, 2.0, 2.0), [3, 0])
    # The potential continues linearly with the slope it has at d*: U(10) = 6 + 6 * 8.
    assert fields.attractive_potential((0, 0), (10, 0), K_ATT, 2.0, 2.0) == pytest.approx(54.0)
    near = fields.attractive_potential((0, 0), (2.0 - 1e-9, 0), K_ATT, 2.0, 2.0)
    assert near == pytest.approx(fields.attractive_potential((0, 0), (2.0, 0), K_ATT, 2.0, 2.0))


def test_saturated_repulsion_is_the_field_of_a_goal_d_star_ahead() -> None:
    # Goal 10 m away, d* = 2: both components equal those for a goal 2 m ahead on the same line.
    far = fields.improved_repulsive_components((0, 0), [[0, -1]], (10, 0), K_REP, R, P, d_star=2)
    carrot = fields.improved_repulsive_components((0, 0), [[0, -1]], (2, 0), K_REP, R, P)
    np.testing.assert_allclose(far[0], carrot[0])
    np.testing.assert_allclose(far[1], carrot[1])
    # Unsaturated, the factor rho_g^2 = 100 multiplies F_rep1 by 25 over the 2 m case.
    paper = fields.improved_repulsive_components((0, 0), [[0, -1]], (10, 0), K_REP, R, P)
    np.testing.assert_allclose(paper[0], 25.0 * carrot[0])


@pytest.mark.parametrize("p", [1.0, 2.0])
def test_saturated_forces_are_minus_gradients_within_d_star(
    p: float, rng: np.random.Generator
) -> None:
    d_star = 10.0  # every sampled position is within d* of GOAL
    for x in sample_positions(rng, 10):

        def potential(y: np.ndarray) -> float:
            return fields.improved_repulsive_potential(
                y, OBSTACLES, GOAL, K_REP, R, p, 0.1, d_star=d_star
            ) + fields.attractive_potential(y, GOAL, K_ATT, p, d_star)

        force = fields.improved_repulsive_force(
            x, OBSTACLES, GOAL, K_REP, R, p, 0.1, d_star=d_star
        ) + fields.attractive_force(x, GOAL, K_ATT, p, d_star)
        np.testing.assert_allclose(force, -numerical_gradient(potential, x), rtol=1e-5, atol=1e-5)
