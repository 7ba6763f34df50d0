"""Moving AI Lab benchmark files: octile ``.map`` grids and ``.scen`` scenario lists.

Format: https://movingai.com/benchmarks/formats.html. A ``.map`` loads with resolution 1.0 and
origin (-0.5, -0.5, 0), so that the centre of cell ``(x, y)`` is the map point ``(x, y)`` and
scenario coordinates need no conversion. There is *no* map_server flip: file row ``y``, column
``x`` is ``data[y, x]``, so the scenario point ``(x, y)`` is the grid cell ``(row, col) = (y, x)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from zenav.grid import FREE, OCCUPIED, OccupancyGrid
from zenav.mapio.errors import MapError, brief

PASSABLE = ".GS"
"""Terrain characters a unit may stand on."""
BLOCKED = "@OTW"
"""Out of bounds, trees and water: never passable in the octile benchmark."""

_FORMAT_FIX = "see https://movingai.com/benchmarks/formats.html"
_SCENARIO_FIELDS = 9


def _cell_lookup() -> npt.NDArray[np.int16]:
    """Byte -> cell value table; -2 marks a character the format does not allow."""
    table = np.full(256, -2, dtype=np.int16)
    table[[ord(c) for c in PASSABLE]] = FREE
    table[[ord(c) for c in BLOCKED]] = OCCUPIED
    return table


_LOOKUP = _cell_lookup()


@dataclass(frozen=True)
class Scenario:
    """One ``.scen`` line: a start/goal pair in file coordinates ``(x, y)`` with its oracle length.

    ``optimal_length`` assumes 8-connected moves, diagonals of sqrt(2) and no corner cutting.
    """

    bucket: int
    map_name: str
    width: int
    height: int
    start: tuple[int, int]
    goal: tuple[int, int]
    optimal_length: float

    @property
    def start_cell(self) -> tuple[int, int]:
        """The start as a grid cell ``(row, col) = (y, x)``."""
        return self.start[1], self.start[0]

    @property
    def goal_cell(self) -> tuple[int, int]:
        """The goal as a grid cell ``(row, col) = (y, x)``."""
        return self.goal[1], self.goal[0]


def _read_lines(path: Path) -> list[str]:
    """The file's lines without line endings (LF or CRLF), or a MapError if unreadable."""
    try:
        text = path.read_bytes().decode("ascii")
    except FileNotFoundError:
        raise MapError(path, "file", f"not found ({path.resolve()})", "check the path") from None
    except OSError as exc:
        raise MapError(path, "file", f"cannot be read ({exc.strerror})", "check it") from None
    except UnicodeDecodeError as exc:
        raise MapError(
            path, "file", f"non-ASCII byte at offset {exc.start}", "this is not a Moving AI file"
        ) from None
    return [line.rstrip("\r") for line in text.split("\n")]


def _parse_header(path: Path, lines: list[str]) -> tuple[int, int, int]:
    """``(height, width, index of the first grid row)`` from the ``type/height/width/map`` lines."""
    header: dict[str, str] = {}
    for number, line in enumerate(lines):
        words = line.split()
        if words == ["map"]:
            break
        if not words:
            continue
        if len(words) != 2:
            raise MapError(
                path,
                f"header line {number + 1}",
                f"expected 'key value' or 'map', got {brief(line)}",
                f"the header is 'type octile', 'height H', 'width W', 'map'; {_FORMAT_FIX}",
            )
        header[words[0]] = words[1]
    else:
        raise MapError(path, "map", "no 'map' line ends the header", f"add it; {_FORMAT_FIX}")
    if header.get("type") != "octile":
        raise MapError(
            path, "type", f"expected 'octile', got {brief(header.get('type'))}", "use an octile map"
        )
    height = _positive_int(path, header, "height")
    width = _positive_int(path, header, "width")
    return height, width, number + 1


def _positive_int(path: Path, header: dict[str, str], key: str) -> int:
    value = header.get(key)
    # at most nine digits: no map is a billion cells across, and int() refuses 4300 digits
    if value is None or not value.isdigit() or len(value) > 9 or int(value) == 0:
        raise MapError(
            path,
            key,
            f"expected a positive integer, got {brief(value)}",
            f"fix the header; {_FORMAT_FIX}",
        )
    return int(value)


def load_movingai_map(path: str | Path) -> OccupancyGrid:
    """Load an octile ``.map`` as an OccupancyGrid (FREE/OCCUPIED, ``data[y, x]``, no flip)."""
    path = Path(path)
    lines = _read_lines(path)
    height, width, first = _parse_header(path, lines)
    rows = lines[first:]
    while rows and not rows[-1].strip():
        rows.pop()
    if len(rows) != height:
        raise MapError(
            path,
            "map",
            f"header says height {height} but {len(rows)} grid rows follow",
            "fix height",
        )
    for y, row in enumerate(rows):
        if len(row) != width:
            raise MapError(
                path,
                f"line {first + y + 1}",
                f"grid row {y} has {len(row)} characters, the header says width {width}",
                "fix the row or the width",
            )
    raw = np.frombuffer("".join(rows).encode("ascii"), dtype=np.uint8).reshape(height, width)
    values = _LOOKUP[raw]
    bad = np.argwhere(values < 0)
    if bad.size:
        y, x = (int(v) for v in bad[0])
        raise MapError(
            path,
            f"line {first + y + 1}",
            f"character {chr(raw[y, x])!r} at x={x} is not a terrain type",
            f"use one of {PASSABLE!r} (passable) or {BLOCKED!r} (blocked)",
        )
    return OccupancyGrid(values.astype(np.int8), resolution=1.0, origin=(-0.5, -0.5, 0.0))


def _parse_version(path: Path, line: str) -> None:
    words = line.split()
    try:
        ok = len(words) == 2 and words[0] == "version" and float(words[1]) == 1.0
    except ValueError:
        ok = False
    if not ok:
        raise MapError(
            path,
            "line 1",
            f"expected 'version 1', got {brief(line)}",
            "only version 1 is supported",
        )


def _parse_scenario(path: Path, number: int, line: str) -> Scenario:
    fields = line.split("\t")
    if len(fields) != _SCENARIO_FIELDS:
        raise MapError(
            path,
            f"line {number}",
            f"expected {_SCENARIO_FIELDS} tab-separated fields, got {len(fields)}",
            "bucket, map, width, height, start x, start y, goal x, goal y, optimal length",
        )
    try:
        bucket, width, height, sx, sy, gx, gy = (int(fields[i]) for i in (0, 2, 3, 4, 5, 6, 7))
        optimal_length = float(fields[8])
    except ValueError as exc:
        raise MapError(path, f"line {number}", brief(str(exc)), "fix the number") from None
    for name, (x, y) in (("start", (sx, sy)), ("goal", (gx, gy))):
        if not (0 <= x < width and 0 <= y < height):
            raise MapError(
                path,
                f"line {number}",
                f"{name} ({x}, {y}) is outside the {width}x{height} map the line names",
                "fix the coordinates or the map size",
            )
    return Scenario(bucket, fields[1], width, height, (sx, sy), (gx, gy), optimal_length)


def load_scenarios(path: str | Path) -> list[Scenario]:
    """All scenarios of a ``.scen`` file (``version 1``), in file order; blank lines are skipped."""
    path = Path(path)
    lines = _read_lines(path)
    _parse_version(path, lines[0])
    return [
        _parse_scenario(path, number, line)
        for number, line in enumerate(lines[1:], start=2)
        if line.strip()
    ]
