"""Remake the golden replay files: ``python tests/golden/remake.py [--answers-only]``.

``pacer.mcap`` is a lockstep mission through the four services on
``tests/fixtures/pacer_round_a_wall_end.yaml`` (``zenav up --lockstep --record`` and ``zenav goal
--wait``): the robot side the replay test plays. ``pacer_answers.mcap`` is what global-planner and
local-apf answer when it is replayed (``zenav replay ... --update-golden``). Remake the answers
when a change of planner behaviour is meant (``--answers-only``), the mission when the
simulator or the messages change; commit both with the change that explains them.
"""

from __future__ import annotations

import signal
import subprocess
import sys
from pathlib import Path

from zenav.services.client import Client
from zenav.services.transport import ZenohSettings, free_loopback_endpoint
from zenav.sim.scenario import load_scenario

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
SCENARIO = REPO / "tests" / "fixtures" / "pacer_round_a_wall_end.yaml"
MISSION = HERE / "pacer.mcap"
ANSWERS = HERE / "pacer_answers.mcap"
SERVICES = ("map", "global-planner", "local-apf", "robot-bridge")


def zenav(*args: str) -> list[str]:
    return [sys.executable, "-m", "zenav.cli", *args]


def record_mission() -> None:
    """Run the scenario's mission through ``zenav up --lockstep --record`` into MISSION."""
    endpoint = free_loopback_endpoint()
    spec = load_scenario(SCENARIO)
    argv = ["up", "--scenario", str(SCENARIO), "--lockstep", "--listen", endpoint]
    up = subprocess.Popen(zenav(*argv, "--record", str(MISSION)), cwd=REPO)
    try:
        with Client.connect(ZenohSettings(connect=[endpoint]), "robot") as client:
            if not all(client.wait_for(name, 90.0) for name in SERVICES):
                raise SystemExit("remake: the services did not come up")
        x, y = spec.goal
        goal = ["goal", str(x), str(y), "--tolerance", str(spec.goal_tolerance), "--wait"]
        subprocess.run(zenav(*goal, "--connect", endpoint), check=True, cwd=REPO, timeout=300)
    finally:
        up.send_signal(signal.SIGINT)
        up.wait(30)


def main() -> None:
    if "--answers-only" not in sys.argv:
        record_mission()
    replay = ["replay", str(MISSION), "--scenario", str(SCENARIO), "--expect", str(ANSWERS)]
    subprocess.run(zenav(*replay, "--update-golden"), check=True, cwd=REPO)


if __name__ == "__main__":
    main()
