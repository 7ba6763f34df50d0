"""Seeded mutations of real input files, for the fuzz tests of every file reader.

Each mutant is a pure function of its seed file and a seed number: byte flips, truncations,
non-UTF-8 bytes, NULs, and (for YAML) a field dropped, an unknown key added or a value replaced
by one of the wrong type, a huge, negative or non-finite number.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from typing import Any

import numpy as np
import yaml

Mutation = Callable[[bytes, np.random.Generator], bytes]

NON_UTF8 = (b"\xff", b"\xfe\xfe", b"\xc3\x28", b"\x80", b"\xe9", b"\xed\xa0\x80", b"\xf8\x88")
"""Bytes no UTF-8 (or ASCII) decoder accepts: stray continuation, overlong, surrogate, latin-1."""

BAD_VALUES: tuple[Any, ...] = (
    None, True, False, "", "text", "\x00", "1e999", "nan", [], {}, [1, 2, 3], [[1, 2], [3]],
    {"a": 1}, 0, -1, -0.0, 0.5, -1e308, 1e308, 2**63, -(2**63), 10**400, float("nan"),
    float("inf"), float("-inf"), "x" * 300, "../" * 40 + "map.yaml", [None] * 3,
)  # fmt: skip
"""Values of the wrong type or out of every range, and numbers no float can hold."""


def _position(data: bytes, rng: np.random.Generator) -> int:
    return int(rng.integers(0, len(data) + 1))


def flip_bytes(data: bytes, rng: np.random.Generator) -> bytes:
    """One to eight bytes XORed with a random non-zero value."""
    out = bytearray(data)
    for _ in range(int(rng.integers(1, 9)) if out else 0):
        out[int(rng.integers(0, len(out)))] ^= int(rng.integers(1, 256))
    return bytes(out)


def truncate(data: bytes, rng: np.random.Generator) -> bytes:
    """The file cut short anywhere, from empty to one byte short."""
    return data[: int(rng.integers(0, max(len(data), 1)))]


def insert_non_utf8(data: bytes, rng: np.random.Generator) -> bytes:
    """A byte sequence that is not UTF-8, inserted anywhere."""
    at, bad = _position(data, rng), NON_UTF8[int(rng.integers(0, len(NON_UTF8)))]
    return data[:at] + bad + data[at:]


def insert_nul(data: bytes, rng: np.random.Generator) -> bytes:
    at = _position(data, rng)
    return data[:at] + b"\x00" + data[at:]


def cut_span(data: bytes, rng: np.random.Generator) -> bytes:
    """A span of up to 64 bytes removed (a line or a field lost)."""
    at = _position(data, rng)
    return data[:at] + data[at + int(rng.integers(1, 65)) :]


def repeat_span(data: bytes, rng: np.random.Generator) -> bytes:
    """A span of up to 64 bytes written twice."""
    at = _position(data, rng)
    span = data[at : at + int(rng.integers(1, 65))]
    return data[:at] + span + data[at:]


BYTE_MUTATIONS: tuple[Mutation, ...] = (
    flip_bytes, truncate, insert_non_utf8, insert_nul, cut_span, repeat_span,
)  # fmt: skip


def mutate_bytes(data: bytes, seed: int) -> bytes:
    """Mutant ``seed`` of ``data``: one to three byte-level mutations; at least one is non-UTF-8
    for every sixth seed, so each run holds files no text reader may decode."""
    rng = np.random.default_rng(seed)
    out = data
    for _ in range(int(rng.integers(1, 4))):
        out = BYTE_MUTATIONS[int(rng.integers(0, len(BYTE_MUTATIONS)))](out, rng)
    if seed % 6 == 0:
        out = insert_non_utf8(out, rng)
    return out


def _slots(node: Any, path: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    """Every key path into a parsed YAML document (mapping keys and list indices)."""
    found: list[tuple[Any, ...]] = [path] if path else []
    items = (
        node.items()
        if isinstance(node, dict)
        else enumerate(node)
        if isinstance(node, list)
        else ()
    )
    for key, child in items:
        found += _slots(child, (*path, key))
    return found


def mutate_document(doc: Any, seed: int) -> Any:
    """Mutant ``seed`` of a parsed YAML document: a value made wrong, a key dropped or an unknown
    key added, one to three times."""
    rng = np.random.default_rng(seed)
    out = copy.deepcopy(doc)
    for _ in range(int(rng.integers(1, 4))):
        slots = _slots(out)
        if not slots:
            return BAD_VALUES[int(rng.integers(0, len(BAD_VALUES)))]
        *parents, key = slots[int(rng.integers(0, len(slots)))]
        holder = out
        for parent in parents:
            holder = holder[parent]
        action = int(rng.integers(0, 4))
        if action == 0 and isinstance(holder, dict):
            del holder[key]
        elif action == 1 and isinstance(holder, dict):
            holder[f"unknown_{seed}"] = 1
        else:
            holder[key] = copy.deepcopy(BAD_VALUES[int(rng.integers(0, len(BAD_VALUES)))])
    return out


def dump(doc: Any) -> bytes:
    """A document as YAML bytes (non-finite floats and huge integers included)."""
    return yaml.safe_dump(doc, sort_keys=False, allow_unicode=False).encode("utf-8")
