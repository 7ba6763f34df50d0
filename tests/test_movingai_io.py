"""Moving AI .map/.scen loading: the five shipped benchmark maps and malformed files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from zenav.grid import FREE, OCCUPIED
from zenav.mapio import MapError, Scenario, load_map, load_movingai_map, load_scenarios

# name: (width, height, scenario count), from SOURCES.md
BENCHMARKS = {
    "arena": (49, 49, 160),
    "den312d": (65, 81, 320),
    "Berlin_1_256": (256, 256, 910),
    "random512-10-0": (512, 512, 1670),
    "maze512-1-0": (512, 512, 11960),
}


@pytest.mark.parametrize("name", BENCHMARKS)
def test_benchmark_map_and_scenarios(shared_data: Path, name: str) -> None:
    width, height, count = BENCHMARKS[name]
    grid = load_map(shared_data / "movingai" / "maps" / f"{name}.map")
    assert (grid.width, grid.height) == (width, height)
    assert grid.resolution == 1.0 and grid.origin == (-0.5, -0.5, 0.0)
    assert grid.cell_to_world((3, 7)) == (7.0, 3.0)
    assert set(np.unique(grid.data)) == {FREE, OCCUPIED}

    scenarios = load_scenarios(shared_data / "movingai" / "scen" / f"{name}.map.scen")
    assert len(scenarios) == count
    assert all((s.width, s.height) == (width, height) for s in scenarios)
    starts = np.array([s.start_cell for s in scenarios])
    goals = np.array([s.goal_cell for s in scenarios])
    # every scenario endpoint must be passable when addressed as data[y, x]
    assert (grid.data[starts[:, 0], starts[:, 1]] == FREE).all()
    assert (grid.data[goals[:, 0], goals[:, 1]] == FREE).all()


def test_scenario_fields(shared_data: Path) -> None:
    first = load_scenarios(shared_data / "movingai" / "scen" / "den312d.map.scen")[0]
    assert first == Scenario(0, "maps/dao/den312d.map", 65, 81, (10, 11), (13, 12), 3.41421)
    assert first.start_cell == (11, 10) and first.goal_cell == (12, 13)


def write(tmp_path: Path, name: str, text: str, newline: str = "\n") -> Path:
    path = tmp_path / name
    path.write_bytes(text.replace("\n", newline).encode("latin-1"))
    return path


MAP = "type octile\nheight 3\nwidth 4\nmap\n.@..\n..T.\nGSWO\n"


@pytest.mark.parametrize("newline", ["\n", "\r\n"])
def test_tiny_map_no_flip(tmp_path: Path, newline: str) -> None:
    grid = load_movingai_map(write(tmp_path, "tiny.map", MAP, newline))
    expected = [[0, 100, 0, 0], [0, 0, 100, 0], [0, 0, 100, 100]]
    np.testing.assert_array_equal(grid.data, np.array(expected, dtype=np.int8))


@pytest.mark.parametrize(
    ("text", "field", "words"),
    [
        (MAP.replace("..T.", "..X."), "line 6", "'X'"),
        (MAP.replace("..T.", "..T"), "line 6", "width 4"),
        (MAP.replace("GSWO\n", ""), "map", "2 grid rows"),
        (MAP + "....\n", "map", "4 grid rows"),
        (MAP.replace("type octile", "type tile"), "type", "octile"),
        (MAP.replace("height 3", "height three"), "height", "positive integer"),
        (MAP.replace("width 4\n", ""), "width", "positive integer"),
        (MAP.replace("width 4", "width " + "4" * 5000), "width", "positive integer"),
        (MAP.replace("map\n", "grid\n"), "header line 4", "'grid'"),
        ("type octile\nheight 1\nwidth 1\n", "map", "no 'map' line"),
        (MAP.replace("..T.", "..\xe9."), "file", "non-ASCII"),
    ],
)
def test_bad_map(tmp_path: Path, text: str, field: str, words: str) -> None:
    path = write(tmp_path, "bad.map", text)
    with pytest.raises(MapError) as info:
        load_movingai_map(path)
    assert str(info.value).startswith(f"bad.map: {field}: ")
    assert words in str(info.value)
    assert info.value.field == field


def test_missing_map(tmp_path: Path) -> None:
    with pytest.raises(MapError, match=r"^nothing\.map: file: not found"):
        load_map(tmp_path / "nothing.map")


SCEN = "version 1\n0\ta.map\t4\t3\t0\t0\t3\t0\t3.5\n\n"


def test_scenarios_accept_version_1_0(tmp_path: Path) -> None:
    scenarios = load_scenarios(write(tmp_path, "a.scen", SCEN.replace("1\n", "1.0\n", 1)))
    assert scenarios == [Scenario(0, "a.map", 4, 3, (0, 0), (3, 0), 3.5)]


@pytest.mark.parametrize(
    ("text", "field", "words"),
    [
        (SCEN.replace("version 1", "version 2"), "line 1", "version 1"),
        (SCEN.replace("version 1", "0\ta.map"), "line 1", "version 1"),
        ("", "line 1", "version 1"),
        (SCEN.replace("\t3.5", ""), "line 2", "got 8"),
        (SCEN.replace("3.5", "long"), "line 2", "long"),
        (SCEN.replace("\t4\t", "\tfour\t"), "line 2", "four"),
        (SCEN.replace("\t0\t0\t3", "\t-1\t0\t3"), "line 2", "start (-1, 0) is outside the 4x3"),
        (SCEN.replace("\t3\t0\t3.5", "\t3\t3\t3.5"), "line 2", "goal (3, 3) is outside the 4x3"),
    ],
)
def test_bad_scenarios(tmp_path: Path, text: str, field: str, words: str) -> None:
    with pytest.raises(MapError) as info:
        load_scenarios(write(tmp_path, "bad.scen", text))
    assert str(info.value).startswith(f"bad.scen: {field}: ")
    assert words in str(info.value)
