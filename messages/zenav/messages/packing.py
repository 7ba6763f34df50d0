"""Arrays on the wire: packed little-endian bytes, read back as zero-copy numpy views.

A msgpack ``bin`` of packed values costs one memcpy to encode and decode, where a list of floats
costs a Python object per element. Views are read-only (they share the message's ``bytes``).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

FLOAT32 = np.dtype("<f4")
FLOAT64 = np.dtype("<f8")
INT8 = np.dtype("i1")

_POINT_BYTES = 2 * FLOAT64.itemsize


def pack(values: npt.ArrayLike, dtype: np.dtype) -> bytes:
    """``values`` as C-ordered bytes of ``dtype`` (converted if needed, never reinterpreted)."""
    return np.ascontiguousarray(values, dtype=dtype).tobytes()


def pack_points(points: npt.ArrayLike) -> bytes:
    """An ``(n, 2)`` array of map-frame ``(x, y)`` as packed float64 pairs."""
    array = np.asarray(points, dtype=np.float64)
    if array.size == 0:
        return b""
    if array.ndim != 2 or array.shape[1] != 2:
        raise ValueError(f"points must have shape (n, 2), got {array.shape}")
    return pack(array, FLOAT64)


def points_view(data: bytes) -> npt.NDArray[np.float64]:
    """Packed float64 pairs as a read-only ``(n, 2)`` array (no copy)."""
    return np.frombuffer(data, dtype=FLOAT64).reshape(-1, 2)


def check_points(name: str, data: bytes, min_rows: int = 0) -> None:
    """Raise ``ValueError`` unless ``data`` is at least ``min_rows`` finite float64 pairs."""
    if len(data) % _POINT_BYTES:
        raise ValueError(
            f"{name} must be packed float64 (x, y) pairs: {len(data)} bytes is not a multiple "
            f"of {_POINT_BYTES}"
        )
    rows = len(data) // _POINT_BYTES
    if rows < min_rows:
        raise ValueError(f"{name} must hold at least {min_rows} points, got {rows}")
    if rows and not np.isfinite(np.frombuffer(data, dtype=FLOAT64)).all():
        raise ValueError(f"{name} must be finite")
