"""ROS map_server maps (YAML + PGM/PNG/BMP image), read and written with Nav2's map_io semantics.

Loading follows nav2_map_server ``loadMapYaml`` / ``loadMapFromFile``: a pixel's shade is the mean
of its R, G, B channels (plus alpha in trinary mode), ``occ = 1 - shade`` (``shade`` if
``negate``), and the image is flipped so grid row 0 is the bottom image row. Saving follows
``map_saver`` in trinary mode: free 254, occupied 0, unknown 205, ``negate: 0``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt
import yaml
from PIL import Image

from zenav.grid import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from zenav.mapio.errors import MapError, brief
from zenav.mapio.yamlfile import YamlFileError, load_yaml_file

FREE_PIXEL = 254
OCCUPIED_PIXEL = 0
UNKNOWN_PIXEL = 205
"""map_saver's trinary grey levels."""

_PILLOW_FORMATS = {"pgm": "PPM", "png": "PNG", "bmp": "BMP"}
SAVE_FORMATS = tuple(_PILLOW_FORMATS)
_REQUIRED = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh")
_KEYS_FIX = "a map YAML needs " + ", ".join(_REQUIRED) + " (and optionally mode)"
_SIXTEEN_BIT_MODES = ("I", "I;16", "I;16B", "I;16L", "I;16N")
_IMAGE_ERRORS = (OSError, ValueError, SyntaxError, Image.DecompressionBombError)

FloatArray = npt.NDArray[np.float64]


class MapMode(StrEnum):
    """How grey levels become occupancy values (Nav2 ``mode``)."""

    TRINARY = "trinary"
    SCALE = "scale"
    RAW = "raw"


@dataclass(frozen=True)
class MapMetadata:
    """The checked contents of a map YAML; ``image`` is resolved against the YAML's folder."""

    image: Path
    resolution: float
    origin: tuple[float, float, float]
    negate: bool
    occupied_thresh: float
    free_thresh: float
    mode: MapMode = MapMode.TRINARY


# --- YAML -------------------------------------------------------------------------------------


def _load_yaml_document(path: Path) -> dict[str, Any]:
    try:
        doc = load_yaml_file(path)
    except YamlFileError as exc:
        raise MapError(path, exc.field, exc.problem, exc.fix) from None
    if not isinstance(doc, dict):
        raise MapError(
            path, "yaml", f"expected a mapping of keys, got {type(doc).__name__}", _KEYS_FIX
        )
    return doc


def _number(path: Path, key: str, value: object, example: str = "0.05") -> float:
    """A finite float from a YAML scalar (numbers, or strings that parse as one, like yaml-cpp)."""
    if not isinstance(value, bool) and isinstance(value, int | float | str):
        try:
            number = float(value)
        except (ValueError, OverflowError):  # not a number, or an integer no float can hold
            number = math.nan
        if math.isfinite(number):
            return number
    raise MapError(
        path, key, f"expected a number, got {brief(value)}", f"write e.g. '{key}: {example}'"
    )


def _image_path(path: Path, value: object) -> Path:
    if not isinstance(value, str) or not value.strip():
        raise MapError(
            path,
            "image",
            f"expected a file name, got {brief(value)}",
            "write e.g. 'image: map.pgm'",
        )
    image = Path(value)
    return image if image.is_absolute() else path.parent / image


def _origin(path: Path, value: object) -> tuple[float, float, float]:
    if not isinstance(value, list) or len(value) != 3:
        raise MapError(
            path,
            "origin",
            f"expected [x, y, yaw], got {brief(value)}",
            "write e.g. 'origin: [0, 0, 0]'",
        )
    x, y, yaw = (_number(path, "origin", v, "[0.0, 0.0, 0.0]") for v in value)
    return x, y, yaw


def _negate(path: Path, value: object) -> bool:
    if isinstance(value, bool) or value in (0, 1):
        return bool(value)
    raise MapError(path, "negate", f"expected 0 or 1, got {brief(value)}", "write 'negate: 0'")


def _mode(path: Path, value: object) -> MapMode:
    choices = [m.value for m in MapMode]
    if value not in choices:
        raise MapError(
            path,
            "mode",
            f"unknown mode {brief(value)}",
            f"use one of {', '.join(choices)} (default trinary)",
        )
    return MapMode(str(value))


def _check_thresholds(path: Path, occupied_thresh: float, free_thresh: float) -> None:
    for key, value in (("occupied_thresh", occupied_thresh), ("free_thresh", free_thresh)):
        if not 0.0 <= value <= 1.0:
            raise MapError(path, key, f"{value} is outside [0, 1]", "use a fraction like 0.65")
    if free_thresh >= occupied_thresh:
        raise MapError(
            path,
            "free_thresh",
            f"{free_thresh} is not below occupied_thresh {occupied_thresh}",
            "free_thresh must be smaller (typical: 0.196 and 0.65)",
        )


def read_map_yaml(path: str | Path) -> MapMetadata:
    """Parse and check a map_server YAML (unknown extra keys are ignored, as Nav2 does)."""
    path = Path(path)
    doc = _load_yaml_document(path)
    for key in _REQUIRED:
        if key not in doc:
            raise MapError(path, key, "missing", _KEYS_FIX)
    resolution = _number(path, "resolution", doc["resolution"])
    if resolution <= 0.0:
        raise MapError(
            path, "resolution", f"{resolution} is not positive", "give metres per pixel, e.g. 0.05"
        )
    occupied_thresh = _number(path, "occupied_thresh", doc["occupied_thresh"], "0.65")
    free_thresh = _number(path, "free_thresh", doc["free_thresh"], "0.196")
    _check_thresholds(path, occupied_thresh, free_thresh)
    return MapMetadata(
        image=_image_path(path, doc["image"]),
        resolution=resolution,
        origin=_origin(path, doc["origin"]),
        negate=_negate(path, doc["negate"]),
        occupied_thresh=occupied_thresh,
        free_thresh=free_thresh,
        mode=_mode(path, doc.get("mode", MapMode.TRINARY.value)),
    )


# --- image ------------------------------------------------------------------------------------


def _has_alpha(image: Image.Image) -> bool:
    return "A" in image.getbands() or "transparency" in image.info


def _image_channels(image: Image.Image) -> tuple[FloatArray, FloatArray | None]:
    """``(mean of R, G, B in [0, 1], alpha in [0, 1] or None)`` for any Pillow image mode."""
    if image.mode in _SIXTEEN_BIT_MODES:
        return np.asarray(image, dtype=np.float64) / 65535.0, None
    if image.mode == "L":
        return np.asarray(image, dtype=np.float64) / 255.0, None
    if image.mode == "LA":
        pixels = np.asarray(image, dtype=np.float64) / 255.0
        return pixels[..., 0], pixels[..., 1]
    if _has_alpha(image):
        pixels = np.asarray(image.convert("RGBA"), dtype=np.float64) / 255.0
        return pixels[..., :3].mean(axis=2), pixels[..., 3]
    pixels = np.asarray(image.convert("RGB"), dtype=np.float64) / 255.0
    return pixels.mean(axis=2), None


def _read_image(yaml_path: Path, image_path: Path) -> tuple[FloatArray, FloatArray | None]:
    try:
        found, folder = image_path.is_file(), image_path.is_dir()
    except OSError:  # a name too long for the file system, say
        found = folder = False
    if not found:
        what = "is a folder, not an image file" if folder else "not found"
        raise MapError(
            yaml_path,
            "image",
            f"file '{image_path.name}' {what} (looked in {image_path.parent.absolute()})",
            "fix the path, relative to the YAML file",
        )
    try:
        with Image.open(image_path) as image:
            image.load()
            return _image_channels(image)
    except _IMAGE_ERRORS as exc:
        raise MapError(
            yaml_path,
            "image",
            f"file '{image_path.name}' is not a readable image ({exc})",
            "point it at a PGM, PNG or BMP map image",
        ) from None


def occupancy_from_pixels(
    colour: FloatArray, alpha: FloatArray | None, meta: MapMetadata
) -> npt.NDArray[np.int8]:
    """Occupancy values in image row order from pixel shades, per Nav2 ``loadMapFromFile``.

    ``colour`` is the mean of R, G, B in [0, 1]; ``alpha`` is 1 for opaque (None: no alpha).
    Trinary averages alpha in as a fourth channel; scale marks non-opaque pixels unknown; raw
    uses ``round(255 * shade)`` when it lies in 0..100.
    """
    shade = colour
    if meta.mode is MapMode.TRINARY and alpha is not None:
        shade = (3.0 * colour + alpha) / 4.0
    if meta.mode is MapMode.RAW:
        value = np.floor(shade * 255.0 + 0.5)
        return np.where((value >= FREE) & (value <= OCCUPIED), value, UNKNOWN).astype(np.int8)
    occ = shade if meta.negate else 1.0 - shade
    occupied = meta.occupied_thresh < occ
    free = occ < meta.free_thresh
    if meta.mode is MapMode.TRINARY:
        between = np.full(occ.shape, float(UNKNOWN))
    else:
        span = meta.occupied_thresh - meta.free_thresh
        between = np.rint((occ - meta.free_thresh) / span * 100.0)
    cells = np.where(occupied, OCCUPIED, np.where(free, FREE, between))
    if meta.mode is MapMode.SCALE and alpha is not None:
        cells = np.where(alpha != 1.0, UNKNOWN, cells)
    return cells.astype(np.int8)


def load_map_yaml(path: str | Path) -> OccupancyGrid:
    """Load a map_server YAML and its image as an OccupancyGrid (row 0 = bottom image row)."""
    path = Path(path)
    meta = read_map_yaml(path)
    colour, alpha = _read_image(path, meta.image)
    cells = occupancy_from_pixels(colour, alpha, meta)
    return OccupancyGrid(np.ascontiguousarray(cells[::-1]), meta.resolution, meta.origin)


# --- saving -----------------------------------------------------------------------------------


def _check_save_thresholds(path: Path, occupied_thresh: float, free_thresh: float) -> None:
    """Thresholds must read 254/205/0 back as free/unknown/occupied, or the map would change."""
    _check_thresholds(path, occupied_thresh, free_thresh)
    unknown_occ = 1.0 - UNKNOWN_PIXEL / 255.0
    if not (1.0 - FREE_PIXEL / 255.0) < free_thresh <= unknown_occ:
        raise MapError(
            path,
            "free_thresh",
            f"{free_thresh} would not read grey {UNKNOWN_PIXEL} as unknown and "
            f"{FREE_PIXEL} as free",
            f"use a value in (0.004, {unknown_occ:.4f}], e.g. 0.196",
        )
    if not unknown_occ <= occupied_thresh < 1.0:
        raise MapError(
            path,
            "occupied_thresh",
            f"{occupied_thresh} would not read grey {UNKNOWN_PIXEL} as unknown and "
            f"{OCCUPIED_PIXEL} as occupied",
            "use a value in [0.197, 1), e.g. 0.65",
        )


def _trinary_pixels(
    data: npt.NDArray[np.int8], occupied_thresh: float, free_thresh: float
) -> npt.NDArray[np.uint8]:
    """map_saver trinary grey levels in image row order (in-between values become unknown)."""
    free_int = int(np.rint(free_thresh * 100.0))
    occupied_int = int(np.rint(occupied_thresh * 100.0))
    valid = (data >= FREE) & (data <= OCCUPIED)
    pixels = np.full(data.shape, UNKNOWN_PIXEL, dtype=np.uint8)
    pixels[valid & (data <= free_int)] = FREE_PIXEL
    pixels[valid & (data >= occupied_int)] = OCCUPIED_PIXEL
    return np.ascontiguousarray(pixels[::-1])


def save_map(
    grid: OccupancyGrid,
    yaml_path: str | Path,
    *,
    image_format: str = "pgm",
    occupied_thresh: float = 0.65,
    free_thresh: float = 0.196,
) -> Path:
    """Write ``grid`` as map_saver trinary files: ``<name>.yaml`` and ``<name>.<image_format>``.

    A grid of FREE/OCCUPIED/UNKNOWN loads back identical; other values collapse as in map_saver
    (``<= rint(100 * free_thresh)`` free, ``>= rint(100 * occupied_thresh)`` occupied, else
    unknown). Returns the image path.
    """
    yaml_path = Path(yaml_path)
    if image_format not in SAVE_FORMATS:
        raise MapError(
            yaml_path, "image_format", f"{image_format!r} unsupported", f"use {SAVE_FORMATS}"
        )
    _check_save_thresholds(yaml_path, occupied_thresh, free_thresh)
    if not all(math.isfinite(v) for v in grid.origin):
        raise MapError(yaml_path, "origin", f"{grid.origin} is not finite", "fix the grid origin")
    image_path = yaml_path.with_suffix(f".{image_format}")
    metadata = {
        "image": image_path.name,
        "mode": MapMode.TRINARY.value,
        "resolution": float(grid.resolution),
        "origin": [float(v) for v in grid.origin],
        "negate": 0,
        "occupied_thresh": float(occupied_thresh),
        "free_thresh": float(free_thresh),
    }
    pixels = _trinary_pixels(grid.data, occupied_thresh, free_thresh)
    try:
        Image.fromarray(pixels).save(image_path, format=_PILLOW_FORMATS[image_format])
        yaml_path.write_text(
            yaml.safe_dump(metadata, sort_keys=False, default_flow_style=None), encoding="utf-8"
        )
    except OSError as exc:
        raise MapError(
            yaml_path, "file", f"cannot be written ({exc})", "check the folder"
        ) from None
    return image_path
