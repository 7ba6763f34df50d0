"""Compile zenav's numba kernels before a service goes live: a short run of a shipped scenario.

numba compiles each kernel at its first call, or loads it from its on-disk cache. On a fresh
machine that takes seconds per process, and a live service whose first plan or control cycle
takes seconds misses its deadlines (the planner's answer times out, the robot's deadman stops
it). So each service runs :func:`warm_up` before it declares itself alive, and
``python -m zenav.sim.warmup`` (run by ``python3 bootstrap.py`` after the install) fills the cache.
"""

from __future__ import annotations

import dataclasses
import gc
import time
from pathlib import Path

from zenav.planning.grid_planner import load_kernels
from zenav.shipped import scenarios_folder
from zenav.sim.runner import RunSettings, run
from zenav.sim.scenario import load_scenario

WARM_UP_SCENARIO = Path("generated") / "gen003_room_00_dynamic.yaml"
"""A small room with a person walking in view: planning, lidar, tracking and the APF all run."""
WARM_UP_S = 3.0
"""Simulated seconds of it."""


def warm_up() -> float:
    """Make every planning kernel ready (:func:`load_kernels`: the planner service's too), then
    run the hybrid on the warm-up scenario for ``WARM_UP_S``; the wall seconds it took.

    What that leaves (numba's dispatchers, LLVM's modules, every import: some 130 000 objects)
    lives as long as the process, so it is frozen out of the garbage collector
    (:func:`gc.freeze`): no later collection scans it, nor the one at exit, which took a second
    or more per service (a dozen objects of the run's garbage stay with it)."""
    tick = time.perf_counter()
    load_kernels()
    scenario = load_scenario(scenarios_folder() / WARM_UP_SCENARIO)
    run(dataclasses.replace(scenario, timeout=WARM_UP_S), RunSettings(record_trajectory=False))
    gc.freeze()
    return time.perf_counter() - tick


if __name__ == "__main__":
    seconds = warm_up()
    how = "compiled" if load_kernels().compiled else "loaded from numba's cache"
    print(f"zenav: kernels ready in {seconds:.1f} s (the planner's {how})", flush=True)
