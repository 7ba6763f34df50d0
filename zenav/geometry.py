"""Planar geometry every part of zenav shares: angle wrapping."""

from __future__ import annotations

import math
from typing import Any, Protocol, overload

import numba
import numpy as np
import numpy.typing as npt


class _Wrap(Protocol):
    """The type of :data:`wrap_angle`: a float for a float, an array for an array."""

    @overload
    def __call__(self, angle: float, /) -> float: ...
    @overload
    def __call__(self, angle: npt.NDArray[np.float64], /) -> npt.NDArray[np.float64]: ...


def _wrap_angle(angle: Any) -> Any:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


wrap_angle: _Wrap = numba.njit(cache=True)(_wrap_angle)
"""``angle`` (rad; a float, or an array elementwise) wrapped to ``[-pi, pi)``.

Compiled, so that numba kernels and plain Python share it; ``%`` is floored in numba as in
Python and numpy, so every caller gets the same bits.
"""
