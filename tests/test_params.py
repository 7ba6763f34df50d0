"""The shared validation of parameter dataclasses."""

from __future__ import annotations

import math
import pickle
from collections.abc import Callable
from dataclasses import dataclass

import pytest

from zenav.costmap import InflationParams
from zenav.params import ParamError, require_non_negative, require_positive
from zenav.perception.tracking import TrackerParams
from zenav.planning.global_planner import GlobalPlannerParams


@dataclass(frozen=True)
class DemoParams:
    gain: float = 1.0
    margin: float = 0.0

    def __post_init__(self) -> None:
        require_positive(self, "gain")
        require_non_negative(self, "margin")


def test_messages_name_the_class_field_bound_and_value() -> None:
    with pytest.raises(ValueError, match=r"^DemoParams\.gain must be > 0, got -1$"):
        DemoParams(gain=-1)
    with pytest.raises(ValueError, match=r"^DemoParams\.gain must be > 0, got 0$"):
        DemoParams(gain=0)
    with pytest.raises(ValueError, match=r"^DemoParams\.margin must be >= 0, got -0.5$"):
        DemoParams(margin=-0.5)
    assert DemoParams(gain=1e-9, margin=0.0).margin == 0.0


def test_nan_fails_both_checks() -> None:
    with pytest.raises(ValueError, match="gain"):
        DemoParams(gain=math.nan)
    with pytest.raises(ValueError, match="margin"):
        DemoParams(margin=math.nan)


@pytest.mark.parametrize(
    ("build", "message"),
    [
        (lambda: TrackerParams(accel_std=0.0), "TrackerParams.accel_std must be > 0, got 0.0"),
        (
            lambda: InflationParams(inflation_radius=-1.0),
            "InflationParams.inflation_radius must be >= 0, got -1.0",
        ),
        (
            lambda: GlobalPlannerParams(min_turn_radius=-0.1),
            "GlobalPlannerParams.min_turn_radius must be >= 0, got -0.1",
        ),
        (
            lambda: GlobalPlannerParams(goal_tolerance=-1.0),
            "GlobalPlannerParams.goal_tolerance must be >= 0, got -1.0",
        ),
        (
            lambda: GlobalPlannerParams(sample_spacing=0.0),
            "GlobalPlannerParams.sample_spacing must be > 0, got 0.0",
        ),
    ],
)
def test_params_classes_use_it(build: Callable[[], object], message: str) -> None:
    with pytest.raises(ValueError) as error:
        build()
    assert str(error.value) == message


def test_a_param_error_crosses_a_process_boundary_whole() -> None:
    """``zenav bench nav`` raises it in a worker: unpickling must not need other arguments."""
    error = pickle.loads(pickle.dumps(ParamError("DwaParams", "v_samples", "must be > 0, got 0")))
    parts = (error.params, error.field, error.problem)
    assert parts == ("DwaParams", "v_samples", "must be > 0, got 0")
    assert str(error) == "DwaParams.v_samples must be > 0, got 0"
