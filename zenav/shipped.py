"""The maps and scenarios zenav ships, found as package data wherever zenav is installed.

``maps/`` and ``scenarios/`` are the packages ``zenav.maps`` and ``zenav.scenarios`` (see
pyproject.toml): an installed zenav reads them from its own folder, a checkout from the
repository, and neither depends on the working directory. Scenarios name their maps relative to
themselves (``../../maps/grid30.yaml``), which holds in both layouts.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path


def _folder(package: str) -> Path:
    folder = files(package)
    if not isinstance(folder, Path):  # a zip import: zenav installs from a wheel as files
        raise RuntimeError(f"{package} is not installed as files: reinstall zenav with pip")
    return folder


def maps_folder() -> Path:
    """The folder of the shipped maps (``grid30.yaml``, ``office.yaml``, ``generated/``...)."""
    return _folder("zenav.maps")


def scenarios_folder() -> Path:
    """The folder of the shipped scenarios (``paper/``, ``generated/``)."""
    return _folder("zenav.scenarios")
