"""Validation of parameter dataclasses: one error message format for every ``*Params`` class.

Call from ``__post_init__``: ``require_positive(self, "k_att", "k_rep")`` raises
``ValueError("ApfParams.k_att must be > 0, got -1")`` for the first field that fails.
NaN fails both checks.
"""

from __future__ import annotations

import operator
from collections.abc import Callable


def require_positive(params: object, *names: str) -> None:
    """Raise ``ValueError`` unless every field ``names`` of ``params`` is > 0."""
    _require(params, names, "> 0", operator.gt)


def require_non_negative(params: object, *names: str) -> None:
    """Raise ``ValueError`` unless every field ``names`` of ``params`` is >= 0."""
    _require(params, names, ">= 0", operator.ge)


def _require(
    params: object, names: tuple[str, ...], bound: str, holds: Callable[[float, float], bool]
) -> None:
    for name in names:
        value = getattr(params, name)
        if not holds(value, 0.0):
            raise ValueError(f"{type(params).__name__}.{name} must be {bound}, got {value}")
