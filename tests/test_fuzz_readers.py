"""Fuzzed input files: every reader turns a bad file into its one documented error, never a crash.

The seeds are real files: the committed maps/ and scenarios/, and the third-party maps and Moving
AI sets in ``$ZENAV_DATA``. Each mutant is a deterministic function of its seed file and number
(see ``helpers.mutations``). A reader either accepts a mutant or raises its documented error, one
line naming the file; the real CLI, given a sample of the rejected ones, prints that line alone on
stderr and exits 2.
"""

from __future__ import annotations

import re
import subprocess
import sys
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
import yaml
from helpers.mutations import dump, mutate_bytes, mutate_document
from hypothesis import given, settings
from hypothesis import strategies as st

from zenav.mapio import MapError, load_map, load_movingai_map, load_scenarios
from zenav.sim.scenario import ScenarioError, load_scenario

REPO = Path(__file__).resolve().parents[1]
ZENAV = str(Path(sys.executable).parent / "zenav")
MUTANTS = 24
"""Mutants per seed file."""

SCENARIO_SEEDS = [
    *sorted((REPO / "scenarios" / "paper").glob("*.yaml")),
    *sorted((REPO / "scenarios" / "generated").glob("gen*.yaml"))[::67],  # office and rooms
]
MAP_IMAGE_SUFFIXES = (".pgm", ".png", ".bmp")


def with_absolute(text: str, key: str, folder: Path) -> str:
    """``text`` with the file named by its top-level ``key:`` made absolute against ``folder``, so
    a mutant written elsewhere still names the real file."""
    match = re.search(rf"^{key}: *(.+)$", text, re.MULTILINE)
    assert match is not None, f"no '{key}:' line"
    target = Path(match.group(1).strip())
    return text.replace(match.group(0), f"{key}: {(folder / target).resolve()}")


def variants(text: str, count: int = MUTANTS) -> Iterator[bytes]:
    """Byte-level mutants of ``text`` and, alternately, YAML-level ones of its document."""
    doc = yaml.safe_load(text)
    for k in range(count):
        yield mutate_bytes(text.encode(), k) if k % 2 else dump(mutate_document(doc, k))


def header_variants(data: bytes, count: int = MUTANTS) -> Iterator[bytes]:
    """Byte-level mutants, every other one confined to the first 64 bytes (the format header,
    which flips in a large file seldom reach)."""
    for k in range(count):
        yield mutate_bytes(data, k) if k % 2 else mutate_bytes(data[:64], k) + data[64:]


def write_all(folder: Path, name: str, mutants: Iterator[bytes]) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for k, data in enumerate(mutants):
        path = folder / f"{k:03d}_{name}"
        path.write_bytes(data)
        paths.append(path)
    return paths


def rejections(
    load: Callable[[Path], object], error: type[ValueError], paths: list[Path]
) -> Iterator[tuple[Path, str]]:
    """Each file ``load`` rejects, with the message. It may raise nothing but ``error``, whose
    message is one line ``<file>: <field>: <problem>; <fix>`` (the file by path or name)."""
    for path in paths:
        try:
            load(path)
        except error as exc:
            message = str(exc)
            assert message.startswith((f"{path}: ", f"{path.name}: ")), message
            assert "\n" not in message and "; " in message, message
            yield path, message


def undecodable(path: Path, encoding: str) -> bool:
    try:
        path.read_bytes().decode(encoding)
    except UnicodeDecodeError:
        return True
    return False


def assert_fuzzed(paths: list[Path], bad: list[Path], encoding: str | None) -> None:
    """Every mutant that is not text is rejected, and the mutants are bad often enough to test
    (a flip in an image's pixels is a good image: a quarter of those suffices)."""
    if encoding is not None:
        not_text = [p for p in paths if undecodable(p, encoding)]
        assert not_text and set(not_text) <= set(bad)
    share = 3 if encoding is not None else 4
    assert len(bad) >= len(paths) // share, f"only {len(bad)} of {len(paths)} mutants rejected"


# --- the mutants ---------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def scenario_mutants(tmp_path_factory: pytest.TempPathFactory) -> list[Path]:
    folder = tmp_path_factory.mktemp("scenarios")
    return [
        path
        for seed in SCENARIO_SEEDS
        for path in write_all(
            folder, seed.name, variants(with_absolute(seed.read_text(), "map", seed.parent))
        )
    ]


def map_yaml_seeds(shared_data: Path) -> list[Path]:
    committed = [*sorted((REPO / "maps").glob("*.yaml")), REPO / "maps/generated/room_00.yaml"]
    third_party = sorted(shared_data.glob("maps/*/*.yaml"))
    return committed + [p for p in third_party if "warehouse" not in p.name]  # 1.7 Mpx: slow


@pytest.fixture(scope="module")
def map_yaml_mutants(tmp_path_factory: pytest.TempPathFactory, shared_data: Path) -> list[Path]:
    folder = tmp_path_factory.mktemp("map_yaml")
    return [
        path
        for seed in map_yaml_seeds(shared_data)
        for path in write_all(
            folder,
            f"{seed.parent.name}_{seed.name}",
            variants(with_absolute(seed.read_text(), "image", seed.parent), MUTANTS // 2),
        )
    ]


@pytest.fixture(scope="module")
def image_mutants(tmp_path_factory: pytest.TempPathFactory, shared_data: Path) -> list[Path]:
    """Map YAMLs, each naming one mutant of a real map image (trinary, scale and raw modes)."""
    images = [REPO / "maps/grid30.pgm", REPO / "maps/room.pgm", REPO / "maps/generated/room_00.pgm"]
    images += sorted(
        p
        for p in shared_data.glob("maps/*/*")
        if p.suffix in MAP_IMAGE_SUFFIXES and p.stat().st_size < 100_000  # a few ms to load
    )
    folder = tmp_path_factory.mktemp("images")
    yamls = []
    for seed in images:
        name = f"{seed.parent.name}_{seed.name}"
        for k, image in enumerate(write_all(folder, name, header_variants(seed.read_bytes()))):
            path = image.with_suffix(".yaml")
            mode = ("trinary", "scale", "raw")[k % 3]
            path.write_text(
                f"image: {image.name}\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                f"occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: {mode}\n"
            )
            yamls.append(path)
    return yamls


MOVINGAI_SEEDS = ("arena", "den312d", "Berlin_1_256")


def movingai_mutants(folder: Path, shared_data: Path, kind: str, suffix: str) -> list[Path]:
    """Mutants of the Moving AI seed files in ``$ZENAV_DATA/movingai/<kind>``."""
    return [
        path
        for name in MOVINGAI_SEEDS
        for path in write_all(
            folder,
            f"{name}{suffix}",
            header_variants((shared_data / "movingai" / kind / f"{name}{suffix}").read_bytes()),
        )
    ]


@pytest.fixture(scope="module")
def movingai_map_mutants(tmp_path_factory: pytest.TempPathFactory, shared_data: Path) -> list[Path]:
    return movingai_mutants(tmp_path_factory.mktemp("movingai"), shared_data, "maps", ".map")


@pytest.fixture(scope="module")
def movingai_scen_mutants(
    tmp_path_factory: pytest.TempPathFactory, shared_data: Path
) -> list[Path]:
    return movingai_mutants(tmp_path_factory.mktemp("movingai"), shared_data, "scen", ".map.scen")


# --- the library ---------------------------------------------------------------------------------


READERS: dict[str, tuple[str, Callable[[Path], object], type[ValueError], str | None]] = {
    "scenario": ("scenario_mutants", load_scenario, ScenarioError, "utf-8"),
    "map_yaml": ("map_yaml_mutants", load_map, MapError, "utf-8"),
    "map_image": ("image_mutants", load_map, MapError, None),
    "movingai_map": ("movingai_map_mutants", load_movingai_map, MapError, "ascii"),
    "movingai_scen": ("movingai_scen_mutants", load_scenarios, MapError, "ascii"),
}
"""Each reader: its mutants (a fixture), the reader, its one error type and its text encoding
(None: a binary image)."""


@pytest.mark.parametrize("reader", READERS)
def test_a_reader_raises_only_its_documented_error(
    reader: str, request: pytest.FixtureRequest
) -> None:
    fixture, load, error, encoding = READERS[reader]
    mutants: list[Path] = request.getfixturevalue(fixture)
    bad = [path for path, _ in rejections(load, error, mutants)]
    assert_fuzzed(mutants, bad, encoding)


YAML_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=20),
    lambda inner: (
        st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=4)
    ),
    max_leaves=8,
)
"""Any value a YAML document can hold (integers unbounded, floats non-finite too)."""


@pytest.mark.parametrize(
    ("seed", "key", "load", "error"),
    [
        (REPO / "scenarios/paper/fig10a_dynamic.yaml", "map", load_scenario, ScenarioError),
        (REPO / "maps/room.yaml", "image", load_map, MapError),
    ],
    ids=["scenario", "map"],
)
def test_any_value_in_any_field_is_read_or_rejected_cleanly(
    tmp_path_factory: pytest.TempPathFactory,
    seed: Path,
    key: str,
    load: Callable[[Path], object],
    error: type[ValueError],
) -> None:
    doc = yaml.safe_load(with_absolute(seed.read_text(), key, seed.parent))
    slots = [(field, None) for field in doc] + [
        (field, inner) for field, value in doc.items() if isinstance(value, dict) for inner in value
    ]
    path = tmp_path_factory.mktemp("any_value") / seed.name

    @settings(max_examples=60, derandomize=True, deadline=None, database=None)
    @given(slot=st.sampled_from(slots), value=YAML_VALUES)
    def read(slot: tuple[str, str | None], value: object) -> None:
        mutant = yaml.safe_load(yaml.safe_dump(doc))
        field, inner = slot
        if inner is None:
            mutant[field] = value
        else:
            mutant[field][inner] = value
        path.write_bytes(dump(mutant))
        list(rejections(load, error, [path]))

    read()


# --- the command line ----------------------------------------------------------------------------


def first_rejections(
    load: Callable[[Path], object], error: type[ValueError], paths: list[Path]
) -> list[tuple[Path, str]]:
    """The first rejected mutant that is not text and the first that is (each with its message)."""
    picked: dict[bool, tuple[Path, str]] = {}
    for path, message in rejections(load, error, paths):
        picked.setdefault(undecodable(path, "utf-8"), (path, message))
        if len(picked) == 2:
            break
    return list(picked.values())


def test_the_cli_prints_the_readers_line_alone_and_exits_2(
    scenario_mutants: list[Path],
    map_yaml_mutants: list[Path],
    image_mutants: list[Path],
    movingai_map_mutants: list[Path],
    movingai_scen_mutants: list[Path],
    shared_data: Path,
    tmp_path: Path,
) -> None:
    scenarios = first_rejections(load_scenario, ScenarioError, scenario_mutants)
    (map_yaml, map_message), *_ = first_rejections(load_map, MapError, map_yaml_mutants)
    (image, image_message), *_ = first_rejections(load_map, MapError, image_mutants)
    (grid, grid_message), *_ = first_rejections(load_movingai_map, MapError, movingai_map_mutants)
    (scen, scen_message), *_ = first_rejections(load_scenarios, MapError, movingai_scen_mutants)
    on_bad_map = tmp_path / "on_bad_map.yaml"  # a good scenario naming a bad map
    on_bad_map.write_text(f"map: {image}\nstart: [1.0, 1.0]\ngoal: [2.0, 2.0]\n")
    arena = shared_data / "movingai"
    route = ["--start", "0", "0", "--goal", "1", "1"]
    cases = [
        *((["sim", str(path)], message) for path, message in scenarios),
        (["sim", str(on_bad_map)], image_message),
        (["plan", str(map_yaml), *route], map_message),
        (["plan", str(image), *route], image_message),
        (["bench", "movingai", str(grid), str(arena / "scen/arena.map.scen")], grid_message),
        (["bench", "movingai", str(arena / "maps/arena.map"), str(scen)], scen_message),
    ]
    runs = [
        subprocess.Popen([ZENAV, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        for args, _ in cases
    ]
    for run, (args, message) in zip(runs, cases, strict=True):
        _, stderr = run.communicate(timeout=300)
        assert (run.returncode, stderr) == (2, f"zenav: {message}\n"), args
