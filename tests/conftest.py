"""Shared fixtures: the location of the third-party test data (never copied into the repo)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def shared_data_dir() -> Path:
    """``$ZENAV_DATA``, or ``../shared/data`` beside the repository."""
    return Path(os.environ.get("ZENAV_DATA", REPO.parent / "shared" / "data")).resolve()


@pytest.fixture(scope="session")
def shared_data() -> Path:
    path = shared_data_dir()
    if not (path / "SOURCES.md").is_file():
        pytest.fail(
            f"third-party test data not found at {path}: set ZENAV_DATA to the folder that holds "
            "SOURCES.md, maps/ and movingai/"
        )
    return path
