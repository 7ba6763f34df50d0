"""The robot's limits: their checks, and the velocities reachable within one control period."""

from __future__ import annotations

import pytest

from zenav.local.limits import RobotLimits, velocity_window
from zenav.params import ParamError


def test_invalid_robot_limits_name_the_field() -> None:
    with pytest.raises(ParamError, match=r"^RobotLimits\.max_speed must be > 0, got -1$") as err:
        RobotLimits(max_speed=-1)
    assert (err.value.field, err.value.problem) == ("max_speed", "must be > 0, got -1")


def test_velocity_window() -> None:
    assert velocity_window(0.3, 0.0, 0.5, 1.0, 0.1) == pytest.approx((0.2, 0.4))
    assert velocity_window(0.45, 0.0, 0.5, 1.0, 0.1) == pytest.approx((0.35, 0.5))
    assert velocity_window(1.0, 0.0, 0.5, 1.0, 0.1) == (0.5, 0.5)  # beyond the limit
    assert velocity_window(-1.0, 0.0, 0.5, 1.0, 0.1) == (0.0, 0.0)
