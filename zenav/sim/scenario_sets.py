"""Scenario sets: a folder of scenario YAMLs and the ``index.yaml`` that lists them in order.

``zenav scenarios generate`` writes a set; ``zenav bench nav`` takes its files, its folder or its
index alike (:func:`scenario_files`), so that ``scenarios/forest``, ``scenarios/forest/*.yaml``
and ``scenarios/forest/index.yaml`` each run the set once, in the index's order.
"""

from __future__ import annotations

from pathlib import Path

import yaml

from zenav.sim.scenario import ScenarioError

INDEX = "index.yaml"


def indexed(index: Path) -> list[Path]:
    """The scenario files a set's ``index`` lists, in its order (each entry's ``file``, relative
    to the index's folder)."""
    try:
        data = yaml.safe_load(index.read_text("utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as error:
        problem = f"unreadable ({error})"
        raise ScenarioError(str(index), "file", problem, "give a set's index") from error
    entries = data.get("scenarios") if isinstance(data, dict) else None
    if not isinstance(entries, list) or not all(
        isinstance(e, dict) and isinstance(e.get("file"), str) for e in entries
    ):
        raise ScenarioError(
            str(index), "scenarios", "not a list of entries with a file",
            "write it with `zenav scenarios generate`, or give the scenario files",
        )  # fmt: skip
    return [index.parent / entry["file"] for entry in entries]


def scenario_files(paths: list[Path]) -> list[Path]:
    """The scenarios ``paths`` name, each once, in the order given: a scenario file as it is, a
    set's index or folder as the scenarios its index lists (a folder without an index: its YAML
    files, sorted). Raises :class:`ScenarioError` for a path that is missing or names none."""
    files: dict[Path, Path] = {}
    for path in paths:
        if path.is_dir():
            index = path / INDEX
            found = indexed(index) if index.is_file() else sorted(path.glob("*.yaml"))
            if not found:
                raise ScenarioError(
                    str(path), "folder", "holds no scenario YAML", "give a scenario set's folder"
                )
        elif path.is_file():
            found = indexed(path) if path.name == INDEX else [path]
        else:
            raise ScenarioError(
                str(path), "file", "not found", "give scenario YAML files or a set's folder"
            )
        for file in found:
            files.setdefault(file.resolve(), file)
    return list(files.values())
