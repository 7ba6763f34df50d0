"""map_server loading/saving (Nav2 map_io semantics) and the maps shipped in maps/."""

from __future__ import annotations

import importlib.util
import itertools
import pickle
from pathlib import Path
from types import ModuleType

import numpy as np
import numpy.typing as npt
import pytest
import scipy.ndimage
from PIL import Image

from zenav.grid import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from zenav.mapio import MapError, load_map, read_map_yaml, save_map

REPO = Path(__file__).resolve().parents[1]
GOOD_YAML = "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
GOOD_YAML += "occupied_thresh: 0.65\nfree_thresh: 0.196\n"


def read_expected(path: Path) -> npt.NDArray[np.int8]:
    """An ``*.expected.txt`` grid: '#' comments, then one grid row per line, row 0 first."""
    rows = [line.split() for line in path.read_text().splitlines() if not line.startswith("#")]
    return np.array([[int(v) for v in row] for row in rows if row], dtype=np.int8)


def write_yaml(folder: Path, text: str, name: str = "map.yaml") -> Path:
    path = folder / name
    path.write_text(text)
    return path


def write_png(folder: Path, pixels: npt.NDArray[np.uint8], name: str = "map.png") -> Path:
    Image.fromarray(pixels).save(folder / name)
    return folder / name


# --- upstream test maps ---------------------------------------------------------------------


@pytest.mark.parametrize(
    ("folder", "yaml_name", "expected_name"),
    [
        ("nav2-tests", "testmap.yaml", "testmap.expected.txt"),
        ("map_server-tests", "testmap.yaml", "testmap.expected.txt"),
        ("map_server-tests", "testmap2.yaml", "testmap2.expected.txt"),
    ],
)
def test_expected_grids(shared_data: Path, folder: str, yaml_name: str, expected_name: str) -> None:
    maps = shared_data / "maps" / folder
    grid = load_map(maps / yaml_name)
    np.testing.assert_array_equal(grid.data, read_expected(maps / expected_name))
    assert grid.resolution == 0.1


def test_every_expected_grid_is_checked(shared_data: Path) -> None:
    found = {p.relative_to(shared_data / "maps") for p in shared_data.glob("maps/*/*.expected.txt")}
    assert {str(p) for p in found} == {
        "nav2-tests/testmap.expected.txt",
        "map_server-tests/testmap.expected.txt",
        "map_server-tests/testmap2.expected.txt",
    }


@pytest.mark.parametrize(
    ("folder", "image"),
    [
        ("nav2-tests", "testmap.png"),
        ("nav2-tests", "testmap.pgm"),
        ("nav2-tests", "testmap.bmp"),
        ("map_server-tests", "testmap.png"),
        ("map_server-tests", "testmap.bmp"),
    ],
)
def test_testmap_image_formats(shared_data: Path, tmp_path: Path, folder: str, image: str) -> None:
    source = shared_data / "maps" / folder / image
    yaml_text = (shared_data / "maps" / folder / "testmap.yaml").read_text()
    yaml_text = yaml_text.replace("testmap.png", str(source))  # an absolute image path
    grid = load_map(write_yaml(tmp_path, yaml_text))
    expected = read_expected(shared_data / "maps" / folder / "testmap.expected.txt")
    np.testing.assert_array_equal(grid.data, expected)
    assert grid.origin == (2.0, 3.0, 1.0)  # yaw is kept, not rejected


# folder/yaml: (width, height, resolution, origin)
REAL_MAPS = {
    "nav2/warehouse.yaml": (1006, 1674, 0.03, (-15.1, -25.0, 0.0)),
    "nav2/depot.yaml": (604, 307, 0.05, (0.0, 0.0, 0.0)),
    "nav2/tb3_sandbox.yaml": (384, 384, 0.05, (-10.0, -10.0, 0.0)),
    "turtlebot3/map.yaml": (384, 384, 0.05, (-10.0, -10.0, 0.0)),
    "willow/willow-2010-02-18-0.10.yaml": (566, 608, 0.1, (0.0, 0.0, 0.0)),
    "nav2-tests/TenByTen.yaml": (10, 10, 1.0, (0.0, 0.0, 0.0)),
    "nav2-tests/map_circular.yaml": (384, 384, 0.05, (-10.0, -10.0, 0.0)),
    "nav2-tests/smoothers_world.yaml": (300, 300, 0.05, (0.0, 0.0, 0.0)),
}


@pytest.mark.parametrize("name", REAL_MAPS)
def test_real_maps(shared_data: Path, name: str) -> None:
    width, height, resolution, origin = REAL_MAPS[name]
    grid = load_map(shared_data / "maps" / name)
    assert (grid.width, grid.height, grid.resolution, grid.origin) == (
        width,
        height,
        resolution,
        origin,
    )
    values = set(np.unique(grid.data).tolist())
    assert values <= {FREE, OCCUPIED, UNKNOWN}
    assert {FREE, OCCUPIED} <= values
    # depot's free_thresh 0.25 reads grey 205 as free (Nav2 does the same); the smoother world
    # has no unknown pixels at all
    has_unknown = name not in ("nav2/depot.yaml", "nav2-tests/smoothers_world.yaml")
    assert (UNKNOWN in values) == has_unknown


def test_willow_grey_levels_follow_thresholds(shared_data: Path) -> None:
    """Willow has 150 grey levels: check each class against the raw PGM pixel values."""
    base = shared_data / "maps" / "willow"
    grid = load_map(base / "willow-2010-02-18-0.10.yaml")
    pixels = np.asarray(Image.open(base / "willow-2010-02-18-0.10.pgm"))[::-1]
    assert len(np.unique(pixels)) == 150
    # occ = 1 - p/255 > 0.65 <=> p <= 89; occ < 0.196 <=> p >= 206
    np.testing.assert_array_equal(grid.data == OCCUPIED, pixels <= 89)
    np.testing.assert_array_equal(grid.data == FREE, pixels >= 206)


SPECTRUM_YAML = "image: {image}\nresolution: 1\norigin: [0, 0, 0]\nnegate: {negate}\n"
SPECTRUM_YAML += "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: {mode}\n"


def load_spectrum(shared_data: Path, tmp_path: Path, mode: str, negate: int = 0) -> list[int]:
    """Grey level v of spectrum.png lands at flat index v once the image is flipped."""
    image = shared_data / "maps" / "map_server-tests" / "spectrum.png"
    text = SPECTRUM_YAML.format(image=image, negate=negate, mode=mode)
    grid = load_map(write_yaml(tmp_path, text))
    assert grid.data.shape == (16, 16)
    return [int(v) for v in grid.data.ravel()]


def test_spectrum_trinary(shared_data: Path, tmp_path: Path) -> None:
    cells = load_spectrum(shared_data, tmp_path, "trinary")
    assert cells == [100] * 90 + [-1] * 116 + [0] * 50  # 0..89 / 90..205 / 206..255


def test_spectrum_trinary_negate(shared_data: Path, tmp_path: Path) -> None:
    cells = load_spectrum(shared_data, tmp_path, "trinary", negate=1)
    assert cells == [0] * 50 + [-1] * 116 + [100] * 90  # occ = v / 255


def test_spectrum_raw(shared_data: Path, tmp_path: Path) -> None:
    cells = load_spectrum(shared_data, tmp_path, "raw")
    assert cells == list(range(101)) + [-1] * 155


def test_spectrum_scale(shared_data: Path, tmp_path: Path) -> None:
    cells = load_spectrum(shared_data, tmp_path, "scale")
    assert cells[:90] == [100] * 90 and cells[206:] == [0] * 50
    # rint((1 - v/255 - 0.196) / 0.454 * 100), worked by hand
    assert (cells[90], cells[150], cells[205]) == (99, 48, 0)
    assert all(a >= b for a, b in itertools.pairwise(cells))


def test_colour_is_averaged_not_luma(tmp_path: Path) -> None:
    """Yellow averages to shade 2/3 (unknown); ITU luma would have called it free."""
    pixels = np.array([[[255, 255, 0], [0, 0, 255], [255, 255, 255]]], dtype=np.uint8)
    write_png(tmp_path, pixels)
    grid = load_map(write_yaml(tmp_path, GOOD_YAML.replace("map.pgm", "map.png")))
    assert grid.data.tolist() == [[UNKNOWN, OCCUPIED, FREE]]


@pytest.mark.parametrize(
    ("mode", "expected"),
    # transparent white, opaque black, opaque white, half-transparent white
    [("trinary", [-1, 100, 0, 0]), ("scale", [-1, 100, 0, -1]), ("raw", [-1, 0, -1, -1])],
)
def test_alpha(tmp_path: Path, mode: str, expected: list[int]) -> None:
    """Trinary averages alpha in as a 4th channel, scale makes non-opaque pixels unknown."""
    rgba = [[255, 255, 255, 0], [0, 0, 0, 255], [255, 255, 255, 255], [255, 255, 255, 200]]
    write_png(tmp_path, np.array([rgba], dtype=np.uint8))
    text = GOOD_YAML.replace("map.pgm", "map.png") + f"mode: {mode}\n"
    assert load_map(write_yaml(tmp_path, text)).data.tolist() == [expected]


def test_plain_pgm_with_comments(tmp_path: Path) -> None:
    (tmp_path / "map.pgm").write_text("P2\n# made by hand\n3 2\n# max\n255\n0 205 254\n254 0 0\n")
    grid = load_map(write_yaml(tmp_path, GOOD_YAML))
    assert grid.data.tolist() == [[FREE, OCCUPIED, OCCUPIED], [OCCUPIED, UNKNOWN, FREE]]


def test_extra_keys_and_bool_negate(tmp_path: Path) -> None:
    (tmp_path / "map.pgm").write_text("P2\n2 1\n255\n0 254\n")
    text = GOOD_YAML.replace("negate: 0", "negate: true") + "map_type: occupancy\n"
    assert load_map(write_yaml(tmp_path, text)).data.tolist() == [[FREE, OCCUPIED]]


# --- errors ---------------------------------------------------------------------------------


def assert_map_error(path: Path, field: str, *words: str) -> MapError:
    with pytest.raises(MapError) as info:
        load_map(path)
    message = str(info.value)
    assert message.startswith(f"{path.name}: {field}: "), message
    assert "\n" not in message and "; " in message
    for word in words:
        assert word in message, message
    return info.value


@pytest.mark.parametrize("name", ["invalid_image.yaml", "empty_room.yaml"])
def test_upstream_missing_images(shared_data: Path, name: str) -> None:
    folder = shared_data / "maps" / "nav2-tests"
    image = "invalid.png" if name == "invalid_image.yaml" else "empty.pgm"
    assert_map_error(folder / name, "image", f"'{image}' not found", str(folder), "relative")


@pytest.mark.parametrize(
    ("old", "new", "field", "words"),
    [
        ("resolution: 0.05", "", "resolution", "missing"),
        ("image: map.pgm", "", "image", "missing"),
        ("resolution: 0.05", "resolution: abc", "resolution", "'abc'"),
        ("resolution: 0.05", "resolution: -1", "resolution", "not positive"),
        ("resolution: 0.05", "resolution: .nan", "resolution", "nan"),
        ("resolution: 0.05", f"resolution: {10**400}", "resolution", "expected a number"),
        ("origin: [0, 0, 0]", "origin: [0, 0]", "origin", "[x, y, yaw]"),
        ("origin: [0, 0, 0]", "origin: [a, 0, 0]", "origin", "'a'"),
        ("negate: 0", "negate: 2", "negate", "0 or 1"),
        ("occupied_thresh: 0.65", "occupied_thresh: 1.5", "occupied_thresh", "[0, 1]"),
        ("free_thresh: 0.196", "free_thresh: -0.1", "free_thresh", "[0, 1]"),
        ("free_thresh: 0.196", "free_thresh: 0.7", "free_thresh", "occupied_thresh 0.65"),
        ("negate: 0", "negate: 0\nmode: fancy", "mode", "'fancy'"),
        ("negate: 0", "negate: 0\nmode: [1]", "mode", "trinary"),
        ("image: map.pgm", "image: 42", "image", "42"),
        ("image: map.pgm", "image: [", "yaml", "syntax error at line"),
        (GOOD_YAML, "- just\n- a list\n", "yaml", "list"),
        ("image: map.pgm", "image: " + "x" * 300, "image", "not found"),
        ("image: map.pgm", "image: ..", "image", "is a folder, not an image file"),
        (GOOD_YAML, "a: " + "[" * 5000 + "]" * 5000, "yaml", "nested too deeply"),
        (GOOD_YAML, "a: " + "9" * 5000, "yaml", "too many digits"),
        (GOOD_YAML, "a: b\n\x00", "yaml", "character #x0000 at offset 5 is not allowed"),
    ],
)
def test_bad_yaml(tmp_path: Path, old: str, new: str, field: str, words: str) -> None:
    (tmp_path / "map.pgm").write_text("P2\n1 1\n255\n0\n")
    text = GOOD_YAML.replace(old, new)
    assert text != GOOD_YAML
    error = assert_map_error(write_yaml(tmp_path, text), field, words)
    assert error.field == field


def test_missing_yaml(tmp_path: Path) -> None:
    assert_map_error(tmp_path / "absent.yaml", "file", "not found", str(tmp_path))


def test_yaml_that_is_not_utf8(tmp_path: Path) -> None:
    path = tmp_path / "map.yaml"
    path.write_bytes(GOOD_YAML.replace("map.pgm", "carte_\xe9.pgm").encode("latin-1"))
    assert_map_error(path, "file", "not UTF-8 text (byte 0xe9 at offset 13)", "save it as UTF-8")


def test_map_errors_cross_processes_intact(tmp_path: Path) -> None:
    error = assert_map_error(tmp_path / "absent.yaml", "file", "not found")
    copy = pickle.loads(pickle.dumps(error))
    assert (type(copy), str(copy), copy.path, copy.field) == (
        MapError,
        str(error),
        error.path,
        error.field,
    )


@pytest.mark.parametrize(
    "content",
    [b"\x00\x01junk bytes, not a picture\xff" * 4, b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR"],
    ids=["junk", "truncated-png"],
)
def test_image_that_is_not_an_image(tmp_path: Path, content: bytes) -> None:
    (tmp_path / "map.pgm").write_bytes(content)
    assert_map_error(write_yaml(tmp_path, GOOD_YAML), "image", "'map.pgm'", "not a readable image")


def test_unknown_suffix(tmp_path: Path) -> None:
    assert_map_error(tmp_path / "map.pgm", "suffix", "'.pgm'")


# --- saving ---------------------------------------------------------------------------------


def assert_same_grid(a: OccupancyGrid, b: OccupancyGrid) -> None:
    np.testing.assert_array_equal(a.data, b.data)
    assert (a.resolution, a.origin) == (b.resolution, b.origin)


@pytest.mark.parametrize("image_format", ["pgm", "png", "bmp"])
def test_save_round_trip(tmp_path: Path, image_format: str) -> None:
    rng = np.random.default_rng(7)
    data = rng.choice(np.array([FREE, OCCUPIED, UNKNOWN], dtype=np.int8), size=(23, 31))
    grid = OccupancyGrid(data, resolution=0.05, origin=(-10.25, 3.5, 0.25))
    image = save_map(grid, tmp_path / "saved.yaml", image_format=image_format)
    assert image == tmp_path / f"saved.{image_format}"
    assert_same_grid(load_map(tmp_path / "saved.yaml"), grid)
    meta = read_map_yaml(tmp_path / "saved.yaml")
    assert (meta.negate, meta.occupied_thresh, meta.free_thresh) == (False, 0.65, 0.196)
    assert set(np.unique(np.asarray(Image.open(image))).tolist()) == {0, 205, 254}


def test_save_round_trip_real_map(shared_data: Path, tmp_path: Path) -> None:
    grid = load_map(shared_data / "maps" / "turtlebot3" / "map.yaml")
    save_map(grid, tmp_path / "copy.yaml")
    assert_same_grid(load_map(tmp_path / "copy.yaml"), grid)
    text = (tmp_path / "copy.yaml").read_text()
    assert text.startswith("image: copy.pgm\nmode: trinary\nresolution: 0.05\n")


def test_save_collapses_probabilities_like_map_saver(tmp_path: Path) -> None:
    grid = OccupancyGrid(np.array([[0, 20, 21, 64, 65, 100, -1]], dtype=np.int8), 1.0)
    save_map(grid, tmp_path / "p.yaml")
    assert load_map(tmp_path / "p.yaml").data.tolist() == [[0, 0, -1, -1, 100, 100, -1]]


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"free_thresh": 0.25}, "free_thresh"),  # would read 205 as free
        ({"occupied_thresh": 1.0}, "occupied_thresh"),  # would not read 0 as occupied
        ({"free_thresh": 0.7}, "free_thresh"),
        ({"image_format": "jpg"}, "image_format"),
    ],
)
def test_save_rejects_lossy_settings(tmp_path: Path, kwargs: dict[str, object], field: str) -> None:
    grid = OccupancyGrid(np.zeros((2, 2), dtype=np.int8), 1.0)
    with pytest.raises(MapError, match=rf"^m\.yaml: {field}: "):
        save_map(grid, tmp_path / "m.yaml", **kwargs)  # type: ignore[arg-type]


def test_save_into_missing_folder(tmp_path: Path) -> None:
    grid = OccupancyGrid(np.zeros((2, 2), dtype=np.int8), 1.0)
    with pytest.raises(MapError, match=r"^m\.yaml: file: cannot be written"):
        save_map(grid, tmp_path / "no" / "such" / "m.yaml")


# --- shipped maps ---------------------------------------------------------------------------


def import_generator() -> ModuleType:
    spec = importlib.util.spec_from_file_location(
        "zenav_maps_generate", REPO / "maps" / "generate.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_generator_reproduces_committed_maps(tmp_path: Path) -> None:
    written = import_generator().generate(tmp_path)
    assert written, "the generator wrote nothing"
    for path in written:
        committed = REPO / "maps" / path.name
        assert committed.is_file(), f"{path.name} is not committed; run python maps/generate.py"
        assert path.read_bytes() == committed.read_bytes(), f"maps/{path.name} is stale"


# name: (width, height, resolution, origin)
SHIPPED = {
    "grid30": (30, 30, 1.0, (0.0, 0.0, 0.0)),
    "room": (100, 100, 0.05, (-0.25, -0.25, 0.0)),
    "office": (820, 620, 0.05, (-0.5, -0.5, 0.0)),
}


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_map_free_space_is_connected(name: str) -> None:
    width, height, resolution, origin = SHIPPED[name]
    grid = load_map(REPO / "maps" / f"{name}.yaml")
    assert (grid.width, grid.height, grid.resolution, grid.origin) == (
        width,
        height,
        resolution,
        origin,
    )
    _, regions = scipy.ndimage.label(grid.data == FREE)  # 4-connected
    assert regions == 1


@pytest.mark.parametrize("name", ["grid30", "room", "office"])
def test_shipped_start_and_goal(name: str) -> None:
    """The documented start and goal are free, and the straight line between them is blocked."""
    generator = import_generator()
    grid = load_map(REPO / "maps" / f"{name}.yaml")
    start, goal = generator.START_GOAL[name]
    line = np.linspace(start, goal, 400)
    cells = grid.world_to_cells(line)
    values = grid.data[cells[:, 0], cells[:, 1]]
    assert values[0] == FREE and values[-1] == FREE
    assert (values == OCCUPIED).any()
