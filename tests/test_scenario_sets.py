"""A scenario set is taken by its files, its folder or its index alike, each scenario once."""

from collections.abc import Callable
from pathlib import Path

import pytest

from zenav.shipped import scenarios_folder
from zenav.sim.scenario import ScenarioError
from zenav.sim.scenario_sets import INDEX, indexed, scenario_files

FOREST = scenarios_folder() / "forest"


def test_a_folder_a_glob_and_an_index_name_the_same_set_in_the_index_order() -> None:
    listed = indexed(FOREST / INDEX)
    assert len(listed) == 36 and all(p.is_file() for p in listed)
    assert scenario_files([FOREST]) == listed
    assert scenario_files([FOREST / INDEX]) == listed
    globbed = sorted(FOREST.glob("*.yaml"))  # as a shell expands scenarios/forest/*.yaml
    assert [p.resolve() for p in scenario_files(globbed)] == sorted(p.resolve() for p in listed)


def test_files_keep_the_order_given_and_repeats_run_once() -> None:
    first, second = indexed(FOREST / INDEX)[:2]
    assert scenario_files([second, first, second, FOREST / ".." / "forest" / second.name]) == [
        second,
        first,
    ]


def test_a_folder_without_an_index_gives_its_yaml_files_sorted(tmp_path: Path) -> None:
    for name in ("b.yaml", "a.yaml", "notes.txt"):
        (tmp_path / name).write_text("{}\n")
    assert scenario_files([tmp_path]) == [tmp_path / "a.yaml", tmp_path / "b.yaml"]


@pytest.mark.parametrize(
    ("make", "field"),
    [
        (lambda d: d / "missing.yaml", "file"),
        (lambda d: d, "folder"),
        (lambda d: _written(d / INDEX, "scenarios: 3\n"), "scenarios"),
        (lambda d: _written(d / INDEX, "scenarios: [\n"), "file"),
    ],
    ids=["missing", "empty folder", "index without entries", "index not YAML"],
)
def test_a_path_that_names_no_scenario_is_an_error_naming_it(
    tmp_path: Path, make: Callable[[Path], Path], field: str
) -> None:
    path = make(tmp_path)
    with pytest.raises(ScenarioError) as raised:
        scenario_files([path])
    assert raised.value.source == str(path) and raised.value.field == field
    assert str(raised.value).startswith(f"{path}: {field}: ")


def _written(path: Path, text: str) -> Path:
    path.write_text(text)
    return path
