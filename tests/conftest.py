"""Shared fixtures: the third-party test data (never copied into the repo), per-test RNGs, and
the ``zenav sim`` runs the process tests compare their missions with, one ``zenav up`` for the
tests that need the services but not a robot at its start; hypothesis's profiles."""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable, Iterator
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from helpers.up import services
from helpers.zenoh_net import Running, run_zenav
from hypothesis import settings

from zenav.shipped import data_folder

REPO = Path(__file__).resolve().parents[1]
STATIC = REPO / "scenarios" / "generated" / "gen002_room_00_static.yaml"

# hypothesis: ``ci`` (the default) keeps its example counts with no deadline, for a property
# never depends on the machine's speed; HYPOTHESIS_PROFILE=thorough tries many more examples
settings.register_profile("ci", deadline=None, print_blob=True)
settings.register_profile("thorough", settings.get_profile("ci"), max_examples=2000)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture(scope="session")
def shared_data() -> Path:
    path = data_folder()
    if not (path / "SOURCES.md").is_file():
        pytest.fail(
            f"third-party test data not found at {path}: set ZENAV_DATA to the folder that holds "
            "SOURCES.md, maps/ and movingai/"
        )
    return path


@pytest.fixture
def rng(request: pytest.FixtureRequest) -> np.random.Generator:
    """A generator seeded from the test's own id: its samples do not depend on which tests ran
    before it, or in what order."""
    digest = hashlib.sha256(request.node.nodeid.encode()).digest()
    return np.random.default_rng(int.from_bytes(digest[:8], "little"))


@pytest.fixture(scope="session")
def zenav_sim() -> Callable[[Path], dict[str, Any]]:
    """``zenav sim SCENARIO --json``, run as a process once per scenario in the session: what it
    prints. A run is deterministic, so every test that compares a mission with it shares it."""

    @cache
    def sim(scenario: Path) -> dict[str, Any]:
        done = run_zenav("sim", str(scenario), "--json")
        assert done.returncode == 0, done.stdout + done.stderr
        result: dict[str, Any] = json.loads(done.stdout)
        return result

    return sim


@pytest.fixture(scope="session")
def static_lockstep() -> Iterator[tuple[str, Running]]:
    """``zenav up --lockstep`` on the static room: its endpoint and process, shared by the tests
    whose outcome is the same from wherever an earlier one left the robot (a goal in a wall, a
    mission under a flood of junk)."""
    with services(STATIC, "--lockstep") as running:
        yield running
