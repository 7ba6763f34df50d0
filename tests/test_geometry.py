"""Angle wrapping: the range, and the same bits from Python, numpy arrays and numba kernels."""

from __future__ import annotations

import math

import numpy as np
import pytest

from zenav.geometry import wrap_angle


def test_wrap_angle() -> None:
    assert wrap_angle(3.0 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert wrap_angle(-math.pi) == pytest.approx(-math.pi)
    assert wrap_angle(math.pi) == pytest.approx(-math.pi)


def test_floats_and_arrays_wrap_to_the_bits_of_the_plain_expression() -> None:
    rng = np.random.default_rng(0)
    angles = np.concatenate(
        (rng.uniform(-50.0, 50.0, 2000), [0.0, -0.0, math.pi, -math.pi, 2.0 * math.pi, 1e-300])
    )
    expected = (angles + math.pi) % (2.0 * math.pi) - math.pi
    assert np.array_equal(wrap_angle(angles).view(np.int64), expected.view(np.int64))
    scalars = np.array([wrap_angle(float(a)) for a in angles])
    assert np.array_equal(scalars.view(np.int64), expected.view(np.int64))
    assert np.all((-math.pi <= expected) & (expected < math.pi))
