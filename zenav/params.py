"""Parameter dataclasses: one error format for every ``*Params`` class, and nested classes by name.

Call the checks from ``__post_init__``: ``require_positive(self, "k_att", "k_rep")`` raises
``ParamError("FieldParams.k_att must be > 0, got -1")`` for the first field that fails.
NaN fails both checks. A parameter class may nest others (``ApfParams.field`` is a
``FieldParams``); their field names are unique across the nesting, so a flat mapping (a
scenario's ``planner:``) names each one: :func:`field_names`, :func:`replace_fields`.
"""

from __future__ import annotations

import dataclasses
import math
import operator
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TypeVar

if TYPE_CHECKING:
    from _typeshed import DataclassInstance

P = TypeVar("P", bound="DataclassInstance")


class ParamError(ValueError):
    """A parameter is out of range: ``field`` names it, ``problem`` says how (the message is
    ``"{params}.{field} {problem}"``)."""

    def __init__(self, params: str, field: str, problem: str) -> None:
        self.params = params
        self.field = field
        self.problem = problem
        super().__init__(f"{params}.{field} {problem}")

    def __reduce__(self) -> tuple[type[ParamError], tuple[str, str, str]]:
        """Pickled by its parts, so it crosses from a worker process intact."""
        return type(self), (self.params, self.field, self.problem)


def require_positive(params: object, *names: str) -> None:
    """Raise :class:`ParamError` unless every field ``names`` of ``params`` is > 0."""
    _require(params, names, "> 0", operator.gt)


def require_finite(params: object, *names: str) -> None:
    """Raise :class:`ParamError` unless every field ``names`` of ``params`` is a finite number
    (a gain: an infinite one makes the field, and the pose it drives, NaN)."""
    for name in names:
        value = getattr(params, name)
        if not math.isfinite(value):
            raise ParamError(type(params).__name__, name, f"must be finite, got {value}")


def require_non_negative(params: object, *names: str) -> None:
    """Raise :class:`ParamError` unless every field ``names`` of ``params`` is >= 0."""
    _require(params, names, ">= 0", operator.ge)


def _require(
    params: object, names: tuple[str, ...], bound: str, holds: Callable[[float, float], bool]
) -> None:
    for name in names:
        value = getattr(params, name)
        if not holds(value, 0.0):
            raise ParamError(type(params).__name__, name, f"must be {bound}, got {value}")


def _require_kind(params: object, name: str, value: Any) -> None:
    """Raise :class:`ParamError` unless ``value`` is of the kind of the field's current value: a
    bool for a bool; a whole number for a count; a number (never a bool, which Python counts as
    one, nor NaN) for a number."""
    current, owner = getattr(params, name), type(params).__name__
    if isinstance(current, bool):
        if not isinstance(value, bool):
            raise ParamError(owner, name, f"must be true or false, got {value!r}")
    elif isinstance(current, int | float) and (
        isinstance(value, bool) or not isinstance(value, int | float)
    ):
        raise ParamError(owner, name, f"must be a number, got {value!r}")
    elif _annotation(params, name) == "int" and not isinstance(value, int):
        raise ParamError(owner, name, f"must be a whole number, got {value!r}")
    elif isinstance(value, float) and math.isnan(value):
        raise ParamError(owner, name, f"must be a number, got {value!r}")


def _annotation(params: object, name: str) -> str:
    """The type the dataclass ``params`` declares field ``name`` of, as written."""
    declared = {f.name: f.type for f in dataclasses.fields(params)}  # type: ignore[arg-type]
    return str(declared[name])


def _nested(params: DataclassInstance) -> dict[str, DataclassInstance]:
    """The fields of ``params`` that are parameter dataclasses themselves, by name."""
    nested: dict[str, DataclassInstance] = {}
    for f in dataclasses.fields(params):
        value = getattr(params, f.name)
        if dataclasses.is_dataclass(value) and not isinstance(value, type):
            nested[f.name] = value
    return nested


def field_names(params: DataclassInstance) -> set[str]:
    """Every field name of ``params`` (a parameter dataclass), nested classes' fields in place of
    the nesting field."""
    names: set[str] = set()
    nested = _nested(params)
    for f in dataclasses.fields(params):
        names |= field_names(nested[f.name]) if f.name in nested else {f.name}
    return names


def replace_fields(params: P, **values: Any) -> P:
    """``params`` with the named fields replaced, wherever in the nesting each one is.

    Every class that gets a new value is rebuilt, so its checks run; a name no class has raises
    ``TypeError`` as a constructor would.
    """
    nested = _nested(params)
    own = {f.name for f in dataclasses.fields(params)} - set(nested)
    changes = {name: value for name, value in values.items() if name in own}
    for name, value in changes.items():
        _require_kind(params, name, value)
    rest = {name: value for name, value in values.items() if name not in own}
    for name, inner in nested.items():
        mine = {key: rest.pop(key) for key in field_names(inner) & set(rest)}
        if mine:
            changes[name] = replace_fields(inner, **mine)
    if rest:
        raise TypeError(f"{type(params).__name__} has no field {sorted(rest)[0]!r}")
    return dataclasses.replace(params, **changes) if changes else params
