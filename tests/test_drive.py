"""The drive's steering: the bisector of the field and Eq. 17's velocity term."""

from __future__ import annotations

import math

import numpy as np
import pytest

from zenav.local.drive import steering_direction


def test_steering_bisects_the_field_and_the_velocity_term() -> None:
    # The field less the term points along x, the term along y: 45 degrees, whatever the scale.
    for scale in (1.0, 100.0):
        heading = steering_direction((scale, 0.5), (0.0, 0.5))
        assert heading == pytest.approx((math.sqrt(0.5), math.sqrt(0.5)))
    # Without a velocity term (or with nothing but it) the heading is the field's direction.
    assert steering_direction((3.0, 4.0), (0.0, 0.0)) == pytest.approx((0.6, 0.8))
    assert steering_direction((0.0, 2.0), (0.0, 2.0)) == pytest.approx((0.0, 1.0))
    # Exactly against the field less the term, the field's own direction is kept.
    assert steering_direction((-1.0, 0.0), (1.0, 0.0)) == pytest.approx((-1.0, 0.0))


def test_steering_never_points_against_the_potentials_descent() -> None:
    rng = np.random.default_rng(4)
    totals, terms = rng.normal(size=(500, 2)) * 10.0, rng.normal(size=(500, 2))
    for field, term in zip(totals, terms, strict=True):
        heading = steering_direction((field[0], field[1]), (term[0], term[1]))
        assert math.hypot(*heading) == pytest.approx(1.0)
        assert float(np.dot(heading, field - term)) >= 0.0
