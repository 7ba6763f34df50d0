"""``zenav demo``, the README's main job, run as a user runs it: through the four services."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

from helpers.zenoh_net import REPO, run_zenav

from zenav.replay.info import recording_info

DEMO = REPO / "scenarios" / "demo" / "office_doorway.yaml"


def test_the_demo_reaches_its_goal_through_the_services_as_zenav_sim_does(
    tmp_path: Path, zenav_sim: Callable[[Path], dict[str, Any]]
) -> None:
    plot, log, record = tmp_path / "demo.png", tmp_path / "services.log", tmp_path / "demo.mcap"
    args = ["--plot", str(plot), "--log", str(log), "--record", str(record)]
    done = run_zenav("demo", "--lockstep", "--json", *args)
    assert done.returncode == 0, done.stdout + done.stderr
    summary = json.loads(done.stdout)
    sim = zenav_sim(DEMO)
    assert summary["outcome"] == sim["outcome"] == "reached"
    assert (summary["time_s"], summary["path_length_m"]) == (sim["time_s"], sim["path_length_m"])
    assert plot.read_bytes().startswith(b"\x89PNG")
    lines = log.read_text().splitlines()
    services = {json.loads(line)["service"] for line in lines if line.startswith("{")}
    assert services == {"map", "global-planner", "local-apf", "robot-bridge"}
    recorded = {c.topic: c.count for c in recording_info(record).channels}
    assert all(recorded[f"zenav/robot/{key}"] > 0 for key in ("scan", "cmd_vel", "route", "map"))
