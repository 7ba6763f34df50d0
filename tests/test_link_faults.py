"""Network faults between the robot and the laptop, with real processes: the laptop's router
killed and started again mid-route, then the robot's link to it cut for 5 s just before the
goal, so the goal ends while the link is down. The robot keeps its controller and deadman on
board (deploy/'s robot profile), so it drives its route on; the sessions reconnect on their own;
the goal sent from the laptop's side ends ``reached``, and ``zenav goal --wait`` neither hangs
nor loses the end it could not hear.
"""

from __future__ import annotations

import json
import subprocess
import time

from helpers.link import link
from helpers.machines import DEPLOY, two_machines
from helpers.zenoh_net import REPO, eventually, zenav

from zenav.messages import GroundTruth, NavigationStatus, decode
from zenav.messages.keys import RobotKeys
from zenav.services.client import Client
from zenav.services.transport import ZenohSettings, free_loopback_endpoint
from zenav.sim.scenario import load_scenario

DEMO = load_scenario(REPO / "scenarios" / "demo" / "office_doorway.yaml")
KEYS = RobotKeys()
LOCAL = KEYS.health("local-apf")
CUT_S = 5.0
CUT_AT_M = 1.5
"""The link is cut this far (m, along the route) from the goal: the demo's robot covers it in
less than ``CUT_S``, so the goal ends while the link is down."""


def rejoined(router: str) -> bool:
    """Whether the laptop's side, through its router, sees the robot's local-apf again."""
    with Client.connect(ZenohSettings(connect=[router]), "robot") as laptop:
        return eventually(lambda: LOCAL in laptop.live_services(), 60.0)


def test_the_router_restarted_and_the_link_cut_for_5_s_the_goal_is_still_reached() -> None:
    router, relay = free_loopback_endpoint(), free_loopback_endpoint()
    with (
        link(relay, router) as cable,
        two_machines(router=router, robot_connect=relay) as net,
        Client.connect(ZenohSettings(connect=[net.robot]), "robot") as robot,
    ):
        speeds: list[float] = []
        statuses: list[tuple[float, NavigationStatus]] = []
        robot.session.declare_subscriber(
            KEYS.truth, lambda s: speeds.append(decode(s.payload.to_bytes(), GroundTruth).twist.v)
        )
        robot.session.declare_subscriber(KEYS.status, lambda s: statuses.append(
            (time.monotonic(), decode(s.payload.to_bytes(), NavigationStatus))))  # fmt: skip
        x, y = DEMO.goal
        waiting = subprocess.Popen(
            zenav("goal", str(x), str(y), "--tolerance", str(DEMO.goal_tolerance), "--wait",
                  "--json", "--timeout", "120", "--zenoh-config",
                  str(DEPLOY / "zenoh" / "laptop.json5"), "--connect", router),
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=REPO,
        )  # fmt: skip
        try:
            assert eventually(lambda: bool(speeds) and speeds[-1] > 0.3, 60.0), net.output()
            net.restart_router()
            assert rejoined(router), "the robot did not join the new router\n" + net.output()

            def near() -> bool:
                remaining = statuses[-1][1].distance_remaining_m if statuses else None
                return remaining is not None and remaining < CUT_AT_M

            assert eventually(near, 60.0), net.output()
            cable.cut(CUT_S)
            cut = time.monotonic()
            out, err = waiting.communicate(timeout=150)
            heard = time.monotonic()
        finally:
            if waiting.poll() is None:
                waiting.kill()
                waiting.wait()
    assert "Traceback" not in err, err
    summary = json.loads(out)
    assert (waiting.returncode, summary["outcome"]) == (0, "reached"), (summary, err)
    ended = next(t for t, s in statuses if s.state.terminal)
    assert cut < ended < cut + CUT_S, "the goal did not end while the link was down"
    assert cable.refused >= 1 and cable.accepted >= 2, (cable.refused, cable.accepted)
    print(
        f"reached in {summary['time_s']:.1f} s; the end came {ended - cut:.1f} s into the "
        f"{CUT_S:g} s cut, `zenav goal --wait` exited {heard - cut:.1f} s after it began"
    )  # docs/deploy.md


def test_a_wait_that_ends_with_local_apf_out_of_reach_says_so() -> None:
    """The robot may still be driving its route alone: the summary says why no end was heard."""
    from zenav.cli.goals import goal_summary
    from zenav.services.client import Progress

    summary = goal_summary(Progress(out_of_reach=True))
    assert summary["outcome"] == "timeout"
    assert summary["message"] == (
        "no final status before the wait timed out; local-apf was out of reach at the end "
        "(stopped, or the link to it cut)"
    )
