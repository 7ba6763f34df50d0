"""An installed zenav: the wheel holds the shipped maps and scenarios and reads them from where it
is installed, whatever the working folder.

The wheel is built from a copy of this checkout with the venv's own build backend, then installed
into a fresh venv that has neither the checkout nor the editable install on its path. Its
dependencies come from this venv's site-packages through a ``.pth`` line (installing numba,
scipy and the rest again would prove nothing about zenav and take minutes); that folder holds no
zenav code, and the ``.pth`` files in it (the editable install's among them) are not processed.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
NOT_SOURCE = (".venv", ".git", "out", "build", "dist", "*.egg-info", "__pycache__", ".*_cache")


def run(*args: str | Path, cwd: Path | None = None) -> str:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    done = subprocess.run(
        [str(a) for a in args], capture_output=True, text=True, cwd=cwd, env=env, timeout=300
    )
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


def test_an_installed_wheel_ships_and_finds_its_maps_and_scenarios(tmp_path: Path) -> None:
    source = tmp_path / "source"  # setuptools builds in the tree: a copy keeps build/ out of it
    shutil.copytree(REPO, source, ignore=shutil.ignore_patterns(*NOT_SOURCE))
    pip = (sys.executable, "-m", "pip", "--disable-pip-version-check")
    run(*pip, "wheel", "--no-deps", "--no-build-isolation", "-q", source, "-w", tmp_path)
    (wheel,) = tmp_path.glob("zenav-*.whl")

    shipped = {
        f"zenav/{path.relative_to(REPO).as_posix()}"
        for folder in ("maps", "scenarios")
        for path in (REPO / folder).rglob("*")
        if path.suffix in (".yaml", ".pgm")
    }
    held = set(zipfile.ZipFile(wheel).namelist())
    assert len(shipped) > 200 and shipped <= held, sorted(shipped - held)[:5]

    venv = tmp_path / "venv"
    run(sys.executable, "-m", "venv", "--without-pip", venv)
    python = venv / "bin" / "python"
    site = Path(
        run(python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])").strip()
    )
    (site / "dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    run(*pip, "--python", python, "install", "--no-deps", "--no-index", "-q", wheel)

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    where = run(
        python,
        "-c",
        "import zenav.cli, zenav.shipped as s\n"
        "from zenav.experiments.paper import SCENARIOS\n"
        "from zenav.sim.scenario import load_scenario\n"
        "room = load_scenario(SCENARIOS / 'table4_room.yaml')\n"
        "print(zenav.cli.__file__, s.maps_folder(), s.scenarios_folder(), room.map_path,\n"
        "      room.load_map().width, sep='\\n')",
        cwd=elsewhere,
    ).split()
    installed = str(site / "zenav")
    assert all(line.startswith(installed) for line in where[:4]), where
    assert where[3] == f"{installed}/maps/room.yaml" and where[4] == "100"

    table = run(venv / "bin" / "zenav", "experiment", "table1", "--repeats", "1", cwd=elsewhere)
    assert "| improved A* (octile, key nodes, arcs) | 44.56 |" in table
