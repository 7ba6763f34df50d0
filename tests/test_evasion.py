"""The evasion check's choice among its primitives: the static slack, and two-step escapes."""

from __future__ import annotations

import numpy as np
import pytest

from zenav.local.evasion import EvasionLimits, EvasionScales, best_primitive, choose_primitive


@pytest.mark.parametrize(("dip", "chosen"), [(0.01, 1), (0.05, 0)])
def test_an_evasion_may_dip_into_the_static_band_by_the_slack(dip: float, chosen: int) -> None:
    """Row 0 (stand still) loses the gap at once; row 1 never does but dips ``dip`` into the
    conservative static band: taken within the 0.02 m slack, not beyond it."""
    targets = np.array([[0.0, 0.0], [0.5, 0.0]])
    contact, moving = np.array([0.1, np.inf]), np.array([-0.1, 0.3])
    still = np.array([0.05, -dip])
    scales = EvasionScales(
        horizon=3.0, gap=0.25, margin=0.05, max_speed=0.5, max_yaw_rate=1.5, slack=0.02
    )
    assert best_primitive(targets, contact, moving, still, 0.0, scales) == chosen


def test_facing_a_wall_with_an_obstacle_behind_the_robot_turns_on_the_spot_first() -> None:
    """A wall 0.13 m ahead, an obstacle coming up from behind along the robot's line: driving on
    or turning while driving meets the wall, backing off meets the obstacle, turning on the spot
    and staying is run into. Every primitive loses the gap, so two-step ones are predicted: the
    way that keeps it longest turns on the spot first and then drives off turning. With a pivot
    row or without one (the two steps then compose it), the robot turns on the spot."""
    wall = np.column_stack((np.full(401, 0.35), np.linspace(-2.0, 2.0, 401)))
    stay, pivot = [0.0, 1.5, 0.0], [0.0, 1.5, 0.8]
    others = [[-0.5, 0.0, -0.5], [0.4, 1.5, 0.4]]
    limits = EvasionLimits(
        max_accel=1.0,
        max_yaw_accel=3.0,
        horizon=3.0,
        step=0.1,
        robot_radius=0.22,
        turn=1.0,
        near=1.5,
        keep=0.25,
        lead=0.5,
        rest_keep=0.25,
    )
    velocity = np.array([[0.5, 0.0]])
    chaser = (
        np.array([[-1.5, 0.0]]),
        velocity,
        np.array([0.3]),
        np.zeros(1),
        velocity,
        np.zeros(1),
    )
    statics = (wall, np.full((1, 1), np.inf), (0.0, 0.0, 1.0))
    scales = EvasionScales(
        horizon=3.0, gap=0.25, margin=0.05, max_speed=0.8, max_yaw_rate=1.5, slack=0.02
    )
    still = (0.0, 0.0, 0.0, 0.0, 0.0)
    for fan in (
        np.array([[0.0, 0.0, 0.0], stay, pivot, *others]),
        np.array([[0.0, 0.0, 0.0], stay, *others]),
    ):
        chosen = choose_primitive(
            still, (0.0, 0.0), fan, tuple(limits), chaser, statics, tuple(scales)
        )
        assert tuple(fan[chosen, :2]) == (0.0, 1.5)
