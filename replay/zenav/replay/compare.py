"""Compare a replay's answers with a golden recording: the first divergence, readably.

Each output key's messages are compared in order, decoded as their types: integers, strings and
enums exactly, floats within ``FLOAT_TOLERANCE`` (absolute), packed arrays (bytes of a multiple
of 8) element by element as float64 within the same tolerance. The first difference is reported
with its stamp, key, field path, the expected value and the one got; a key with fewer or more
messages is one too. Log times (when a message arrived) and wall-clock timings are never
compared.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import msgspec
import numpy as np
from mcap.reader import make_reader

from zenav.messages import decode
from zenav.messages.keys import type_of

WALL_TIMINGS = frozenset({"plan_time_ms", "setup_ms", "search_ms", "extract_ms"})
"""Fields that measure the wall clock (how long a search took), never compared: they differ
from run to run while every decision stays the same."""
FLOAT_TOLERANCE = 1e-9
"""Absolute tolerance of every float field (m, s, rad...): replays are bit for bit, so any
real change of behaviour is far above it."""


@dataclass(frozen=True)
class Divergence:
    """Where a replay first differs from its golden."""

    key: str
    index: int
    stamp_s: float | None
    field: str
    expected: Any
    got: Any

    def __str__(self) -> str:
        when = f"t = {self.stamp_s:.3f} s" if self.stamp_s is not None else "no stamp"
        return (f"{self.key} message {self.index} ({when}): {self.field}: "
                f"expected {self.expected!r}, got {self.got!r}")  # fmt: skip


def outputs(path: Path, keys: set[str] | None = None) -> dict[str, list[bytes]]:
    """The messages of ``path`` per key (only ``keys``, if given), in the order written; a
    message repeated unchanged right after itself counts once (a live pipeline answers an
    instant again when a held clock publishes it again)."""
    found: dict[str, list[bytes]] = {}
    with path.open("rb") as stream:
        for _, channel, message in make_reader(stream).iter_messages(log_time_order=False):
            if keys is None or channel.topic in keys:
                messages = found.setdefault(channel.topic, [])
                if not messages or messages[-1] != message.data:
                    messages.append(message.data)
    return found


def first_divergence(
    expected: dict[str, list[bytes]], got: dict[str, list[bytes]]
) -> Divergence | None:
    """The first difference between two recordings' messages (None: they agree)."""
    for key in sorted(set(expected) | set(got)):
        want, have = expected.get(key, []), got.get(key, [])
        cls = type_of(key)
        for index, (a, b) in enumerate(zip(want, have, strict=False)):
            if a == b:
                continue
            old, new = decode(a, cls), decode(b, cls)
            difference = _differ(old, new, "")
            if difference is not None:
                path, before, after = difference
                return Divergence(key, index, _stamp(old), path, before, after)
        if len(want) != len(have):
            index = min(len(want), len(have))
            return Divergence(key, index, None, "messages", len(want), len(have))
    return None


def _stamp(message: msgspec.Struct) -> float | None:
    header = getattr(message, "header", None)
    stamp = getattr(header, "stamp", getattr(message, "stamp", None))
    return stamp / 1e9 if isinstance(stamp, int) else None


def _differ(a: Any, b: Any, path: str) -> tuple[str, Any, Any] | None:
    """The first field (its path) where ``a`` and ``b`` differ beyond the tolerance."""
    if isinstance(a, msgspec.Struct) and type(a) is type(b):
        for name in a.__struct_fields__:
            if name in WALL_TIMINGS:
                continue
            found = _differ(getattr(a, name), getattr(b, name), f"{path}.{name}" if path else name)
            if found is not None:
                return found
        return None
    if isinstance(a, tuple | list) and isinstance(b, tuple | list):
        if len(a) != len(b):
            return f"{path} (length)", len(a), len(b)
        for k, (x, y) in enumerate(zip(a, b, strict=True)):
            found = _differ(x, y, f"{path}[{k}]")
            if found is not None:
                return found
        return None
    if isinstance(a, dict) and isinstance(b, dict):
        return _differ(sorted(a.items()), sorted(b.items()), path)
    if isinstance(a, float) and isinstance(b, float):
        close = math.isclose(a, b, rel_tol=0.0, abs_tol=FLOAT_TOLERANCE)
        return None if close else (path, a, b)
    if isinstance(a, bytes) and isinstance(b, bytes) and len(a) % 8 == 0 == len(b) % 8:
        x, y = np.frombuffer(a, dtype="<f8"), np.frombuffer(b, dtype="<f8")
        if x.shape != y.shape:
            return f"{path} (length)", x.size, y.size
        far = np.flatnonzero(~np.isclose(x, y, rtol=0.0, atol=FLOAT_TOLERANCE, equal_nan=True))
        return None if not far.size else (f"{path}[{far[0]}]", float(x[far[0]]), float(y[far[0]]))
    return None if a == b else (path, a, b)
