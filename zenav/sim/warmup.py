"""Compile zenav's numba kernels before a service goes live: a short run of a shipped scenario.

numba compiles each kernel at its first call, or loads it from its on-disk cache. On a fresh
machine that takes seconds per process, and a live service whose first plan or control cycle
takes seconds misses its deadlines (the planner's answer times out, the robot's deadman stops
it). So each service runs :func:`warm_up` before it declares itself alive, and
``python -m zenav.sim.warmup`` (run by ``python3 bootstrap.py`` after the install) fills the cache.

numba invalidates a cached kernel when its own file changes, not when a kernel it calls in
another file does: the cached machine code keeps the old callee inlined. So the command first
compares a fingerprint of zenav's sources with the one it warmed the cache from, and when they
differ (an update, a local change) it drops zenav's cached kernels before compiling them anew.
"""

from __future__ import annotations

import dataclasses
import gc
import hashlib
import os
import time
from pathlib import Path

import numpy as np

from zenav.navigation.lanes import Lane, lanes_crossed
from zenav.planning.grid_planner import load_kernels
from zenav.shipped import scenarios_folder
from zenav.sim.runner import RunSettings, run
from zenav.sim.scenario import load_scenario

WARM_UP_SCENARIO = Path("generated") / "gen003_room_00_dynamic.yaml"
"""A small room with a person walking in view: planning, lidar, tracking and the APF all run."""
WARM_UP_S = 3.0
"""Simulated seconds of it."""
PACED_LANE = Lane((0.5, -1.0), (0.5, 1.0), 0.2)
PACKAGE = Path(__file__).resolve().parents[1]
"""zenav's core package folder: the kernels' sources, and numba's cache beside them."""
STAMP = "zenav-kernels.sha256"
"""The fingerprint of the sources the cache was warmed from, in the cache's folder."""


def warm_up() -> float:
    """Make every planning kernel ready (:func:`load_kernels`: the planner service's too), then
    run the hybrid on the warm-up scenario for ``WARM_UP_S`` and check a route against a paced
    lane (which the run meets only once a walker has turned back twice); the wall seconds it
    took.

    What that leaves (numba's dispatchers, LLVM's modules, every import: some 130 000 objects)
    lives as long as the process, so it is frozen out of the garbage collector
    (:func:`gc.freeze`): no later collection scans it, nor the one at exit, which took a second
    or more per service (a dozen objects of the run's garbage stay with it)."""
    tick = time.perf_counter()
    load_kernels()
    scenario = load_scenario(scenarios_folder() / WARM_UP_SCENARIO)
    run(dataclasses.replace(scenario, timeout=WARM_UP_S), RunSettings(record_trajectory=False))
    lanes_crossed(np.array([[0.0, 0.0], [1.0, 0.0]]), [PACED_LANE], 0.2)  # a walker's second turn
    gc.freeze()
    return time.perf_counter() - tick


def source_fingerprint(package: Path = PACKAGE) -> str:
    """A hash of every Python source under ``package``, by relative path and content."""
    digest = hashlib.sha256()
    for path in sorted(package.rglob("*.py")):
        digest.update(path.relative_to(package).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def cache_folder(package: Path = PACKAGE) -> Path:
    """Where numba caches zenav's kernels: beside the sources, or under ``NUMBA_CACHE_DIR``."""
    override = os.environ.get("NUMBA_CACHE_DIR")
    return Path(override) if override else package


def _stamp(package: Path) -> Path:
    """The file holding the fingerprint the cache was warmed from."""
    return cache_folder(package) / "__pycache__" / STAMP


def drop_stale_kernels(package: Path = PACKAGE) -> int:
    """Delete zenav's cached kernels if the sources changed since the cache was warmed; the
    number of files deleted. The new fingerprint is written once they are compiled again."""
    folder, stamp = cache_folder(package), _stamp(package)
    if stamp.is_file() and stamp.read_text().strip() == source_fingerprint(package):
        return 0
    stale = [p for ext in ("*.nbi", "*.nbc") for p in folder.rglob(ext) if "zenav" in str(p)]
    for path in stale:
        path.unlink()
    return len(stale)


def record_fingerprint(package: Path = PACKAGE) -> None:
    """Note that the cache now holds the kernels of the sources as they are."""
    stamp = _stamp(package)
    stamp.parent.mkdir(parents=True, exist_ok=True)
    stamp.write_text(source_fingerprint(package) + "\n")


if __name__ == "__main__":
    dropped = drop_stale_kernels()
    if dropped:
        print(f"zenav: sources changed since the kernels were cached: {dropped} files dropped")
    seconds = warm_up()
    record_fingerprint()
    how = "compiled" if load_kernels().compiled else "loaded from numba's cache"
    print(f"zenav: kernels ready in {seconds:.1f} s (the planner's {how})", flush=True)
