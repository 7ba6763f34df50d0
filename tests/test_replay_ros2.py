"""ROS 2 bags into the pipeline: a bag written with mcap-ros2-support (inf and nan ranges, a laser
mounted off-centre and turned backwards, frames with a leading slash) read as a replay's robot
side, its scan points where the geometry puts them, then replayed through the services."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from helpers.ros2_bags import Ros2Bag, as_rosbag2
from helpers.zenoh_net import REPO, run_zenav
from rosbags.rosbag2 import StoragePlugin

from zenav.local.types import Pose2D
from zenav.messages import Clock, LaserScan, Odometry, decode
from zenav.perception.scan import LaserScan as Scan
from zenav.replay.compare import first_divergence, outputs
from zenav.replay.info import recording_info
from zenav.replay.robot_side import ReplayError
from zenav.replay.ros2 import read_ros2_bag

WALL_X = -3.0
"""A wall across the map at x = -3: the backward-facing laser sees it as the robot drives off."""
MOUNT = (0.2, 0.1, math.pi)
"""base_link -> laser: 0.2 m ahead of the centre, 0.1 m to its left, facing backwards."""
SCENARIO = REPO / "tests" / "fixtures" / "pacer_round_a_wall_end.yaml"  # the robot's parameters


def drive_away_bag(
    path: Path,
    *,
    refused: bool = False,
    mount_topic: str = "/tf_static",
    t0: int = 1_700_000_000 * 1_000_000_000,
    chunk_size: int = 1 << 20,
) -> None:
    """3 s of a robot driving along +x at 0.5 m/s from the origin, odometry at 20 Hz, a scan
    every other odometry, of the wall at x = -3 behind it, from stamp ``t0`` (ns); ``refused``:
    and an odometry sample and a scan that zenav's types refuse (a driver's uninitialised first
    ones); the laser's mount on ``mount_topic``; written in chunks of ``chunk_size`` bytes."""
    bag = Ros2Bag(path, chunk_size)
    if refused:
        bag.odometry(t0 - 2, math.nan, 0.0, 0.0, 0.0, 0.0)
        bag.scan(t0 - 1, "/laser", math.nan, 0.1, [1.0, 1.0])
    bag.static_tf(t0, "base_link", "base_scan_mount", 0.2, 0.0, 0.0, topic=mount_topic)
    bag.static_tf(t0, "/base_scan_mount", "laser", 0.0, 0.1, math.pi, topic=mount_topic)
    angle_min, increment, beams = -math.pi, 2 * math.pi / 360, 360
    for k in range(60):
        ns = t0 + k * 50_000_000
        x = 0.5 * k * 0.05
        bag.odometry(ns, x, 0.0, 0.0, 0.5, 0.0)
        if k % 2 == 0:
            sx, syaw = x + MOUNT[0], MOUNT[2]  # the wall is across x: the sensor's y is moot
            ranges = []
            for i in range(beams):
                c = math.cos(syaw + angle_min + i * increment)
                r = (WALL_X - sx) / c if c < -1e-3 else math.inf
                ranges.append(r if r < 12.0 else math.inf)
            ranges[7] = math.nan  # a reading the driver could not make
            bag.scan(ns, "/laser", angle_min, increment, ranges)
    bag.close()


def test_a_bags_scans_land_where_the_geometry_says(tmp_path: Path) -> None:
    bag = tmp_path / "drive.mcap"
    drive_away_bag(bag)
    recorded = read_ros2_bag(bag)
    assert len(recorded.instants) == 60 and recorded.map is None and recorded.goals == []
    checked = 0
    for instant in recorded.instants:
        kinds = dict(instant.messages)
        odom = decode(kinds["zenav/robot/odom"], Odometry)
        clock = decode(kinds["zenav/robot/clock"], Clock)
        assert clock.stamp == odom.header.stamp == instant.stamp
        if "zenav/robot/scan" not in kinds:
            continue
        wire = decode(kinds["zenav/robot/scan"], LaserScan)
        assert wire.mount is not None
        assert (wire.mount.x, wire.mount.y) == pytest.approx(MOUNT[:2])
        assert math.remainder(wire.mount.yaw - MOUNT[2], math.tau) == pytest.approx(0.0)
        ranges = wire.ranges_array()
        assert np.isinf(ranges).any() and np.isnan(ranges).any()
        scan = Scan(stamp=0.0, angle_min=wire.angle_min, angle_increment=wire.angle_increment,
                    range_min=wire.range_min, range_max=wire.range_max, ranges=ranges,
                    mount=(wire.mount.x, wire.mount.y, wire.mount.yaw))  # fmt: skip
        points = scan.points(Pose2D(odom.pose.x, odom.pose.y, odom.pose.yaw))
        assert len(points) > 50
        np.testing.assert_allclose(points[:, 0], WALL_X, atol=1e-4)  # float32 ranges
        checked += 1
    assert checked == 30


@pytest.mark.parametrize("storage", [StoragePlugin.SQLITE3, StoragePlugin.MCAP])
def test_a_rosbag2_folder_plays_as_its_mcap_bag(tmp_path: Path, storage: StoragePlugin) -> None:
    bag, folder = tmp_path / "drive.mcap", tmp_path / "drive"
    drive_away_bag(bag)
    as_rosbag2(bag, folder, storage)
    assert read_ros2_bag(folder).instants == read_ros2_bag(bag).instants
    if storage is StoragePlugin.SQLITE3:  # Humble's default: a lone .db3 file reads too
        (db3,) = folder.glob("*.db3")
        assert read_ros2_bag(db3).instants == read_ros2_bag(bag).instants
    info = run_zenav("info", str(folder), "--json")
    assert info.returncode == 0, info.stderr
    channels = {c["topic"]: c for c in json.loads(info.stdout)["channels"]}
    assert {t: (c["type"], c["count"], c["decodable"]) for t, c in channels.items()} == {
        "/odom": ("nav_msgs/msg/Odometry", 60, True),
        "/scan": ("sensor_msgs/msg/LaserScan", 30, True),
        "/tf_static": ("tf2_msgs/msg/TFMessage", 2, True),
    }


def test_a_bag_folder_a_recorder_left_without_its_metadata_reads_its_one_file(
    tmp_path: Path,
) -> None:
    bag, sqlite, mcap = tmp_path / "drive.mcap", tmp_path / "sqlite", tmp_path / "mcap"
    drive_away_bag(bag)
    as_rosbag2(bag, sqlite)
    (sqlite / "metadata.yaml").unlink()  # ros2 bag record writes it last
    mcap.mkdir()
    (mcap / "mcap_0.mcap").write_bytes(bag.read_bytes())
    for folder in (sqlite, mcap):
        recorded = read_ros2_bag(folder)
        assert recorded.instants == read_ros2_bag(bag).instants
        (played,) = (p.name for p in folder.iterdir())
        assert recorded.problems == [f"{folder}: no metadata.yaml (a recorder stopped hard?); "
                                     f"read {played}"]  # fmt: skip


def test_a_folder_that_is_no_bag_gets_a_clear_error(tmp_path: Path) -> None:
    (tmp_path / "a_0.db3").write_bytes(b"")
    (tmp_path / "a_1.db3").write_bytes(b"")
    for command in (["info", str(tmp_path)], ["replay", str(tmp_path), "--goal", "1", "1"]):
        done = run_zenav(*command)
        assert done.returncode != 0 and "Traceback" not in done.stderr
        assert (
            f"{tmp_path}: not a rosbag2 bag that zenav can read (no metadata.yaml; a_0.db3, "
            "a_1.db3); give one file, or rebuild it with ros2 bag reindex"
        ) in done.stderr
    (tmp_path / "metadata.yaml").write_text("not: a bag's\n")
    done = run_zenav("info", str(tmp_path))
    assert done.returncode != 0 and "Traceback" not in done.stderr
    assert f"{tmp_path}: not a rosbag2 bag that zenav can read (" in done.stderr


def test_messages_zenav_refuses_are_left_out_and_the_rest_plays(tmp_path: Path) -> None:
    good, bad = tmp_path / "good.mcap", tmp_path / "bad.mcap"
    drive_away_bag(good)
    drive_away_bag(bad, refused=True)
    recorded = read_ros2_bag(bad)
    assert recorded.instants == read_ros2_bag(good).instants
    assert recorded.problems == [
        "nav_msgs/msg/Odometry: 1 of 61 messages left out (x must be finite, got nan)",
        "sensor_msgs/msg/LaserScan: 1 of 31 messages left out (angle_min must be finite, got nan)",
    ]


def test_a_mount_published_on_tf_instead_is_taken_as_fixed(tmp_path: Path) -> None:
    on_static, on_tf = tmp_path / "static.mcap", tmp_path / "tf.mcap"
    drive_away_bag(on_static)
    drive_away_bag(on_tf, mount_topic="/tf")
    recorded = read_ros2_bag(on_tf)
    assert recorded.instants == read_ros2_bag(on_static).instants
    assert recorded.problems == ["tf2_msgs/msg/TFMessage: no base_link -> laser on /tf_static; "
                                 "its first transform on /tf is taken as fixed"]  # fmt: skip


def test_a_bag_without_odometry_or_the_lasers_transform_is_refused(tmp_path: Path) -> None:
    bag = Ros2Bag(tmp_path / "no_tf.mcap")
    bag.odometry(0, 0.0, 0.0, 0.0, 0.0, 0.0)
    bag.scan(0, "laser", 0.0, 0.1, [1.0, 2.0])
    bag.close()
    with pytest.raises(ReplayError, match="no static transform from 'base_link'"):
        read_ros2_bag(tmp_path / "no_tf.mcap")


def test_a_bag_replays_through_the_pipeline_the_same_twice(tmp_path: Path) -> None:
    bag = tmp_path / "drive.mcap"
    drive_away_bag(bag)
    answers = []
    for run in range(2):
        out = tmp_path / f"answers{run}.mcap"
        done = run_zenav("replay", str(bag), "--scenario", str(SCENARIO), "--goal", "4", "0",
                         "--record", str(out), "--json")  # fmt: skip
        assert done.returncode == 0, done.stdout + done.stderr
        result = json.loads(done.stdout)
        assert result["answered"] >= 1 and result["messages"]["zenav/robot/cmd_vel"] >= 1
        answers.append(outputs(out))
    assert first_divergence(answers[0], answers[1]) is None


@pytest.mark.parametrize("t0", [1_700_000_003_767_123_457, 1_700_000_003_817_123_457])
def test_a_goal_the_bag_reaches_ends_the_replay_at_its_epoch_stamp(tmp_path: Path, t0: int) -> None:
    # A bag's stamps are nanoseconds since 1970, which float seconds do not carry exactly (these
    # come back 1 ns early or 127 ns late, instant by instant): the goal's end must still be
    # matched to its instant, not waited for until a timeout. The two starts, 50 ms apart, put
    # each kind of instant at the end.
    bag = tmp_path / "drive.mcap"
    drive_away_bag(bag, t0=t0)  # a driver's clock, not a round second
    done = run_zenav("replay", str(bag), "--scenario", str(SCENARIO), "--goal", "1.2", "0",
                     "--json")  # fmt: skip
    assert done.returncode == 0, done.stdout + done.stderr
    result = json.loads(done.stdout)
    assert 1 <= result["answered"] < result["instants"] == 60  # it ended before the bag did


def test_a_bag_whose_stamps_are_all_zero_warns_that_it_plays_as_one_instant(
    tmp_path: Path,
) -> None:
    path = tmp_path / "unstamped.mcap"
    bag = Ros2Bag(path)  # a driver that never set its header stamps, logged as they came
    bag.static_tf(0, "base_link", "laser", 0.0, 0.0, 0.0)
    for k in range(10):
        bag.odometry(0, 0.05 * k, 0.0, 0.0, 0.5, 0.0, logged=k * 50_000_000)
        bag.scan(0, "laser", -math.pi / 2, math.pi / 2, [2.0, 2.0, 2.0])
    bag.close()
    recorded = read_ros2_bag(path)
    assert len(recorded.instants) == 1
    assert recorded.problems == [
        "odometry: 9 of 10 samples repeat an earlier one's stamp and are left out, leaving 1 "
        "(every one is stamped 0: a replay runs on the header stamps)",
        "scan: 9 of 10 scans are left out, each followed by a newer one before the next "
        "odometry (local-apf takes the newest scan at each instant: a laser faster than the "
        "odometry, or stamps that repeat)",
    ]
    # zenav info checks the header stamps replay plays by, not the (clean) log times.
    problems = recording_info(path).problems()
    assert "/odom: 9 messages repeat the stamp of the one before (replay plays one a stamp)" in (
        problems
    )


def test_a_bag_cut_short_plays_up_to_its_cut(tmp_path: Path) -> None:
    """Its summary is lost with its end: it is read record by record, as ``zenav info`` reads
    it, the instants before the cut those of the whole bag."""
    whole, cut = tmp_path / "whole.mcap", tmp_path / "cut.mcap"
    drive_away_bag(whole, chunk_size=16_384)  # several chunks: a cut keeps the first ones
    cut.write_bytes(whole.read_bytes()[: whole.stat().st_size * 2 // 3])
    full, short = read_ros2_bag(whole), read_ros2_bag(cut)
    assert 0 < len(short.instants) < len(full.instants)
    assert short.instants == full.instants[: len(short.instants)]
    assert any("cut short, read up to its last complete record" in p for p in short.problems)
