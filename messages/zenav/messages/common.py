"""What every message shares: the schema version, the header, planar poses and velocities.

Ranges and counts are msgspec constraints (``Meta``), enforced when a message is decoded.
Finiteness is checked in ``__post_init__``, which runs on construction and on decoding alike:
``Meta(ge=...)`` rejects NaN (it fails every comparison) but lets ``inf`` through.
"""

from __future__ import annotations

import math
from typing import Annotated

import msgspec
from msgspec import Meta

SCHEMA_VERSION = 1
"""The wire schema's major version. Adding a field with a default is a minor change that older
decoders ignore and newer ones default; renaming, removing or retyping a field bumps this."""

NonNegInt = Annotated[int, Meta(ge=0)]
PositiveInt = Annotated[int, Meta(ge=1)]
NonNegFloat = Annotated[float, Meta(ge=0.0)]
PositiveFloat = Annotated[float, Meta(gt=0.0)]
XY = tuple[float, float]
"""A map-frame point ``(x, y)`` in metres."""


def require_finite(struct: object, *names: str) -> None:
    """Raise ``ValueError`` naming the first of the float fields ``names`` that is not finite."""
    for name in names:
        value = getattr(struct, name)
        if not math.isfinite(value):
            raise ValueError(f"{name} must be finite, got {value!r}")


def require_finite_xy(name: str, point: XY) -> None:
    """Raise ``ValueError`` unless both coordinates of ``point`` are finite."""
    if not (math.isfinite(point[0]) and math.isfinite(point[1])):
        raise ValueError(f"{name} must be finite, got {point!r}")


def to_nanoseconds(seconds: float) -> int:
    """A stamp (int ns) from a time in seconds, rounded to the nearest nanosecond."""
    return round(seconds * 1e9)


def to_seconds(stamp: int) -> float:
    """The time in seconds of a stamp (int ns)."""
    return stamp / 1e9


class Message(msgspec.Struct, frozen=True, kw_only=True):
    """Base of every message published on a key: carries the schema's major version.

    A message that lacks the field decodes as the current version; :func:`zenav.messages.decode`
    rejects any other major version with :class:`zenav.messages.SchemaVersionError`.
    """

    schema_version: PositiveInt = SCHEMA_VERSION


class Header(msgspec.Struct, frozen=True, kw_only=True):
    """When and in which frame a message holds: ``stamp`` in integer nanoseconds (simulated or
    sensor time, never the receiver's wall clock), ``seq`` counts messages per publisher."""

    stamp: NonNegInt
    frame_id: str = ""
    seq: NonNegInt = 0

    @property
    def seconds(self) -> float:
        return to_seconds(self.stamp)


class Pose2D(msgspec.Struct, frozen=True):
    """A planar pose: ``x``, ``y`` (m) and ``yaw`` (rad, counter-clockwise from +x), all finite."""

    x: float
    y: float
    yaw: float = 0.0

    def __post_init__(self) -> None:
        require_finite(self, "x", "y", "yaw")


class Twist(msgspec.Struct, frozen=True):
    """A planar velocity: forward speed ``v`` (m/s) and yaw rate ``omega`` (rad/s), finite."""

    v: float = 0.0
    omega: float = 0.0

    def __post_init__(self) -> None:
        require_finite(self, "v", "omega")
