"""zenav replay beyond the golden: without a scenario (a services config's robot), at a --rate,
with topics remapped, and across a sensor gap, which gives sensor_timeout as it would live."""

from __future__ import annotations

import bisect
import json
import math
from pathlib import Path
from typing import Any

from helpers.ros2_bags import Ros2Bag
from helpers.zenoh_net import REPO, run_zenav
from mcap.reader import make_reader

from zenav.messages import Clock, CmdVel, NavigationStatus, decode, encode
from zenav.replay.compare import outputs
from zenav.replay.recording import RecordingWriter

GOLDEN = REPO / "tests" / "golden"
MISSION, ANSWERS = GOLDEN / "pacer.mcap", GOLDEN / "pacer_answers.mcap"
SCENARIO = REPO / "tests" / "fixtures" / "pacer_round_a_wall_end.yaml"
GAP_S = (5.0, 6.5)
"""The scans left out of the mission for the gap test (the scan timeout is 0.5 s)."""


def replay(*args: str) -> tuple[int, dict[str, Any], str]:
    done = run_zenav("replay", *args, "--json")
    assert "Traceback" not in done.stderr, done.stderr
    return done.returncode, json.loads(done.stdout) if done.stdout.strip() else {}, done.stderr


def test_a_config_with_the_scenarios_robot_replays_the_golden_without_the_scenario(
    tmp_path: Path,
) -> None:
    config = tmp_path / "robot.yaml"
    config.write_text("robot: {radius: 0.15}\nlocal_apf: {control_period_s: 0.05}\n")
    code, result, _ = replay(str(MISSION), "--config", str(config), "--expect", str(ANSWERS))
    assert (code, result["golden"]) == (0, "identical")
    config.write_text("robot: {radius: 0.15, max_speed: 0.5}\n")  # another robot: other answers
    code, result, _ = replay(str(MISSION), "--config", str(config), "--expect", str(ANSWERS))
    assert code == 1 and "expected" in result["golden"]


def test_a_paced_replay_keeps_the_recorded_pace_and_is_answered(tmp_path: Path) -> None:
    out = tmp_path / "answers.mcap"
    code, result, _ = replay(str(MISSION), "--scenario", str(SCENARIO), "--rate", "8",
                             "--end", "4", "--record", str(out))  # fmt: skip
    assert code == 0
    assert result["wall_s"] >= result["recorded_s"] / 8
    commands = outputs(out)["zenav/robot/cmd_vel"]
    assert len(commands) > 20 and any(decode(c, CmdVel).twist.v > 0.1 for c in commands)
    code, _, stderr = replay(str(MISSION), "--rate", "8", "--expect", str(ANSWERS))
    assert code == 2 and "lockstep" in stderr


def test_a_bag_with_two_lasers_plays_the_one_remapped(tmp_path: Path) -> None:
    bag_path = tmp_path / "two_lasers.mcap"
    bag = Ros2Bag(bag_path)
    bag.static_tf(0, "base_link", "front", 0.2, 0.0, 0.0)
    bag.static_tf(0, "base_link", "rear", -0.2, 0.0, math.pi)
    for k in range(40):
        ns = 1_000_000_000 + k * 50_000_000
        bag.odometry(ns, 0.02 * k, 0.0, 0.0, 0.4, 0.0)
        bag.scan(ns, "front", -1.0, 0.01, [3.0] * 201, topic="/front/scan")
        bag.scan(ns, "rear", -1.0, 0.01, [1.0] * 201, topic="/rear/scan")
    bag.close()
    code, _, stderr = replay(str(bag_path), "--goal", "3", "0")
    assert code == 2 and "--remap /front/scan:scan" in stderr and "/rear/scan" in stderr
    code, _, stderr = replay(str(bag_path), "--goal", "3", "0", "--remap", "/side/scan:scan")
    assert code == 2 and "no sensor_msgs/msg/LaserScan topic '/side/scan'" in stderr
    code, _, stderr = replay(str(bag_path), "--goal", "3", "0", "--remap", "/front/scan:lidar")
    assert code == 2 and "TO one of scan, odom" in stderr
    out = tmp_path / "answers.mcap"
    code, result, _ = replay(str(bag_path), "--goal", "3", "0", "--remap", "/front/scan:scan",
                             "--record", str(out))  # fmt: skip
    assert code == 0 and result["answered"] >= 1
    with out.open("rb") as stream:
        topics = {channel.topic for _, channel, _ in make_reader(stream).iter_messages()}
    assert "zenav/robot/cmd_vel" in topics


def without_scans(source: Path, target: Path, gap: tuple[float, float]) -> None:
    """``source`` with the scans stamped within ``gap`` (s) left out, each clock naming the newest
    scan left at or before its stamp, as a lidar that stalls would leave them."""
    low, high = (round(t * 1e9) for t in gap)
    with source.open("rb") as stream:
        messages = list(make_reader(stream).iter_messages(log_time_order=True))
    kept = sorted(m.publish_time for _, c, m in messages
                  if c.topic.endswith("/scan") and not low <= m.publish_time < high)  # fmt: skip
    with RecordingWriter(target) as writer:
        for _, channel, message in messages:
            data, stamp = message.data, message.publish_time
            if channel.topic.startswith("/"):
                continue  # a Foxglove view recorded beside the keys: nothing the replay reads
            if channel.topic.endswith("/scan") and low <= stamp < high:
                continue
            if channel.topic.endswith("/clock"):
                before = kept[: bisect.bisect_right(kept, stamp)]
                data = encode(Clock(stamp=stamp, scan=before[-1] if before else None))
            writer.write(channel.topic, data, message.log_time, stamp)


def test_a_gap_in_the_scans_stops_the_robot_with_sensor_timeout_then_it_goes_on(
    tmp_path: Path,
) -> None:
    gapped, out = tmp_path / "gapped.mcap", tmp_path / "answers.mcap"
    without_scans(MISSION, gapped, GAP_S)
    code, result, _ = replay(str(gapped), "--scenario", str(SCENARIO), "--record", str(out))
    assert code == 0, result
    got = outputs(out)
    statuses = [decode(s, NavigationStatus) for s in got["zenav/robot/status"]]
    stale = [s.header.stamp / 1e9 for s in statuses if s.message.startswith("sensor_timeout")]
    last_scan = GAP_S[0] - 0.1  # scans come at 10 Hz; the scan timeout is 0.5 s
    assert stale and last_scan + 0.5 < min(stale) <= last_scan + 0.55
    commands = [decode(c, CmdVel) for c in got["zenav/robot/cmd_vel"]]
    during = [c for c in commands if min(stale) <= c.header.stamp / 1e9 < GAP_S[1]]
    after = [c for c in commands if c.header.stamp / 1e9 >= GAP_S[1] + 0.1]
    assert during and all((c.twist.v, c.twist.omega) == (0.0, 0.0) for c in during)
    assert any(c.twist.v > 0.1 for c in after)
    assert any(s.message == "" and s.header.stamp / 1e9 >= GAP_S[1] for s in statuses)
