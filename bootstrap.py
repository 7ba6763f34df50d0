#!/usr/bin/env python3
"""Set up zenav in ./.venv (if missing or stale) and run one job: demo, test or bench.

Needs only Python >= 3.11 with pip and venv. Usage::

    python3 bootstrap.py demo     # install, then run the main job
    python3 bootstrap.py test     # install, then lint, type-check and run the whole test suite
    python3 bootstrap.py bench    # install, then run the benchmarks and print the results tables
"""

from __future__ import annotations

import glob
import hashlib
import subprocess
import sys
import venv
from pathlib import Path

REPO = Path(__file__).resolve().parent
VENV = REPO / ".venv"
BIN = VENV / ("Scripts" if sys.platform == "win32" else "bin")
STAMP = VENV / ".zenav-installed"

DEMO = [
    [
        "zenav",
        "plan",
        "maps/office.yaml",
        "--start",
        "3.0",
        "1.2",
        "--goal",
        "38.5",
        "28.5",
        "--plot",
        "out/plan.png",
    ],
    [
        "zenav",
        "sim",
        "scenarios/paper/table4_room.yaml",
        "--planner",
        "hybrid",
        "--plot",
        "out/room_run.png",
    ],
]
TEST = [
    ["ruff", "check", "."],
    ["mypy"],
    ["pytest", "-q"],
]
BENCH = [
    ["python", "-m", "bench.astar_bench", "grid"],
    ["python", "-m", "bench.astar_bench", "latency"],
    ["python", "-m", "bench.astar_bench", "movingai"],
    ["zenav", "experiment", "table1"],
    ["python", "-m", "bench.nav_speed"],
    ["python", "-m", "bench.nav_seeds"],
    ["python", "-m", "bench.nav_yield"],
    [
        "zenav",
        "bench",
        "nav",
        "scenarios/generated/gen*.yaml",
        "--planner",
        "hybrid",
        "--planner",
        "astar-dwa",
        "--planner",
        "iastar-dwa",
        "--planner",
        "apf",
    ],
]
JOBS = {"demo": DEMO, "test": TEST, "bench": BENCH}


def _install() -> None:
    """Create the venv and install zenav with its dev extras, unless pyproject.toml is unchanged."""
    if sys.version_info < (3, 11):  # noqa: UP036 - this script runs on any python3
        sys.exit(f"zenav needs Python >= 3.11, this is {sys.version.split()[0]}")
    digest = hashlib.sha256((REPO / "pyproject.toml").read_bytes()).hexdigest()
    if STAMP.is_file() and STAMP.read_text() == digest:
        return
    if not (BIN / "python").exists():
        print(f"creating {VENV}", flush=True)
        venv.EnvBuilder(with_pip=True).create(VENV)
    pip = [str(BIN / "python"), "-m", "pip", "install", "--disable-pip-version-check", "-q"]
    subprocess.run([*pip, "-e", f"{REPO}[dev]"], check=True)
    STAMP.write_text(digest)


def _expand(arg: str) -> list[str]:
    """A glob pattern becomes the sorted files it matches (the jobs run without a shell)."""
    return sorted(glob.glob(arg, root_dir=REPO)) if any(c in arg for c in "*?[") else [arg]


def main(argv: list[str]) -> int:
    if len(argv) != 1 or argv[0] not in JOBS:
        print(__doc__, file=sys.stderr)
        return 2
    _install()
    (REPO / "out").mkdir(exist_ok=True)
    for command in JOBS[argv[0]]:
        executable = str(BIN / command[0])
        print("$", " ".join(command), flush=True)
        args = [a for arg in command[1:] for a in _expand(arg)]
        code = subprocess.run([executable, *args], cwd=REPO).returncode
        if code != 0:
            return code
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
