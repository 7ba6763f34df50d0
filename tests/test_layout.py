"""The package layout: every source folder ships, and the pure library never imports Zenoh."""

from __future__ import annotations

import ast
import tomllib
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]


def _setuptools() -> dict[str, Any]:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]


DATA_PACKAGES = {"zenav.maps": ROOT / "maps", "zenav.scenarios": ROOT / "scenarios"}
"""The shipped maps and scenarios: data packages outside the source roots."""


def _package_dirs() -> dict[str, Path]:
    """Every folder holding Python modules under a source root, by its package name, and the
    data packages."""
    found: dict[str, Path] = dict(DATA_PACKAGES)
    for root in {ROOT, ROOT / "messages", ROOT / "services", ROOT / "replay"}:
        for module in (root / "zenav").rglob("*.py"):
            folder = module.parent
            found[".".join(folder.relative_to(root).parts)] = folder
    return found


def test_every_package_is_listed_for_setuptools() -> None:
    listed = set(_setuptools()["packages"])
    assert set(_package_dirs()) == listed


def test_the_parts_map_to_their_folders() -> None:
    mapping = _setuptools()["package-dir"]
    for name, folder in _package_dirs().items():
        if name in mapping:
            assert ROOT / mapping[name] == folder


def test_every_shipped_map_and_scenario_is_package_data() -> None:
    """A map or scenario added to maps/ or scenarios/ ships in the wheel."""
    globs = _setuptools()["package-data"]
    for name, folder in DATA_PACKAGES.items():
        assert (folder / "__init__.py").is_file(), name
        files = {p for p in folder.rglob("*") if p.suffix in (".yaml", ".pgm")}
        shipped = {p for pattern in globs[name] for p in folder.glob(pattern)}
        assert files and files == shipped, sorted(files ^ shipped)


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module.split(".")[0])
    return names


def test_the_library_never_imports_zenoh() -> None:
    """zenav/ is pure: Zenoh is imported below services/ (and replay/) only."""
    offenders = [p for p in (ROOT / "zenav").rglob("*.py") if "zenoh" in _imports(p)]
    assert offenders == []
