"""zenav record and zenav info, as a user runs them: a mission through the services recorded,
a recorder killed mid-file, real ROS 2 bags, and files that are not recordings."""

from __future__ import annotations

import itertools
import json
import signal
import time
from functools import partial
from pathlib import Path

import numpy as np
import pytest
from helpers.up import goal, services
from helpers.zenoh_net import Running, eventually, run_zenav, zenav_process
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory as ProtobufDecoders
from test_services import STATIC

from zenav.messages import GroundTruth, decode
from zenav.messages.keys import type_of
from zenav.replay.info import recording_info
from zenav.replay.recording import MESSAGE_ENCODING, RecordingWriter
from zenav.shipped import data_folder

FIXTURES = data_folder() / "mcap-fixtures"


def test_a_mission_is_recorded_losslessly_and_a_killed_recorder_leaves_a_readable_file(
    tmp_path: Path,
) -> None:
    clean, killed = tmp_path / "clean.mcap", tmp_path / "killed.mcap"
    with (
        services(STATIC, "--lockstep") as (endpoint, _),
        zenav_process(["record", str(clean), "--connect", endpoint]) as first,
        zenav_process(["record", str(killed), "--connect", endpoint]) as second,
    ):
        for recorder in (first, second):
            assert eventually(partial(_says, recorder, "recording robot"), 30.0)
        time.sleep(1.0)  # their subscriptions reach the services
        done = goal(endpoint, STATIC)
        time.sleep(1.0)  # the last messages reach the recorders
        second.process.send_signal(signal.SIGKILL)
    assert done.returncode == 0, done.stdout
    result = json.loads(done.stdout)
    assert "zenav record: " in first.output() and "messages" in first.output()

    reader = make_reader(clean.open("rb"))
    summary = reader.get_summary()
    assert summary is not None and reader.get_header().profile == "zenav"
    wire = [c for c in summary.channels.values() if c.topic.startswith("zenav/")]  # not views
    for channel in wire:
        schema = summary.schemas[channel.schema_id]
        assert channel.message_encoding == MESSAGE_ENCODING and schema.encoding == "jsonschema"
        assert b"$ref" not in schema.data and json.loads(schema.data)["title"]
    truths = []
    for _, channel, message in reader.iter_messages(topics=[c.topic for c in wire]):
        decoded = decode(message.data, type_of(channel.topic))  # every message is a valid one
        if isinstance(decoded, GroundTruth):
            truths.append(decoded)
            assert message.publish_time == decoded.header.stamp
    assert max(t.distance_m for t in truths) == result["path_length_m"]

    shown = run_zenav("info", str(clean), "--json")
    assert shown.returncode == 0, shown.stderr
    channels = {c["topic"]: c for c in json.loads(shown.stdout)["channels"]}
    for name in ("scan", "odom", "cmd_vel", "status", "route", "map", "goal"):
        assert channels[f"zenav/robot/{name}"]["count"] > 0, name
    assert all({"topic", "type", "encoding", "count"} <= set(c) for c in channels.values())

    _views_chain_up_to_the_map(clean)

    after_kill = run_zenav("info", str(killed))
    assert after_kill.returncode == 0, after_kill.stderr
    assert "truncated" in after_kill.stderr and "Traceback" not in after_kill.stderr
    assert 0 < recording_info(killed).count <= recording_info(clean).count


def _views_chain_up_to_the_map(path: Path) -> None:
    """Every Foxglove view has a foxglove.* schema, and every frame they use reaches ``map``."""
    views = [c for c in recording_info(path).channels if c.topic.startswith("/zenav/robot/view/")]
    assert {c.topic.rsplit("/", 1)[-1] for c in views} == {
        "map",
        "scan",
        "tf",
        "trail",
        "route",
        "obstacles",
    }
    assert all(c.type.startswith("foxglove.") and c.encoding == "protobuf" for c in views)
    parents: dict[str, str] = {}
    frames: set[str] = set()
    reader = make_reader(path.open("rb"), decoder_factories=[ProtobufDecoders()])
    for _, channel, _, view in reader.iter_decoded_messages(topics=[c.topic for c in views]):
        if channel.topic.endswith("/tf"):
            for t in view.transforms:
                parents[t.child_frame_id] = t.parent_frame_id
        elif channel.topic.endswith(("/scan", "/map", "/trail")):
            frames.add(view.frame_id)
    assert parents == {"base_link": "map", "laser": "base_link"}
    for name in frames | set(parents):
        seen = {name}
        while name != "map":
            name = parents[name]
            assert name not in seen
            seen.add(name)


def _says(process: Running, text: str) -> bool:
    return text in process.output()


def test_ros2_bags_list_every_channel_and_skip_the_ones_zenav_does_not_decode() -> None:
    talker = FIXTURES / "talker_talker.mcap"
    shown = run_zenav("info", str(talker), "--json")
    assert shown.returncode == 0, shown.stderr
    report = json.loads(shown.stdout)
    channels = {c["topic"]: c for c in report["channels"]}
    assert report["profile"] == "ros2" and report["messages"] == 20
    assert channels["/topic"]["type"] == "std_msgs/msg/String" and channels["/topic"]["count"] == 10
    assert channels["/parameter_events"]["count"] == 0  # declared, never written
    assert not any(c["decodable"] for c in channels.values())
    assert any("/topic" in p and "skipped" in p for p in report["problems"])


def test_a_rosbag2_folder_in_mcap_storage_reads_as_its_file(tmp_path: Path) -> None:
    """The talker fixture as ``ros2 bag record`` left it: its folder lists its 20 messages
    (rosbags' reader yielded none of them)."""
    folder = tmp_path / "talker"
    folder.mkdir()
    (folder / "talker.mcap").write_bytes((FIXTURES / "talker_talker.mcap").read_bytes())
    (folder / "metadata.yaml").write_bytes((FIXTURES / "talker_metadata.yaml").read_bytes())
    report = recording_info(folder).summary()
    assert report["messages"] == 20
    assert {c["topic"]: c["count"] for c in report["channels"]}["/topic"] == 10


def test_out_of_order_duplicate_and_late_messages_are_reported(tmp_path: Path) -> None:
    path = tmp_path / "odd.mcap"
    with RecordingWriter(path) as writer:
        for stamp_s in (0.0, 0.05, 0.05, 0.04, 1.0):  # a duplicate, a step back, a gap
            ns = round(stamp_s * 1e9)
            writer.write("zenav/robot/odom", b"same" if stamp_s == 0.05 else b"x", ns, ns)
    problems = recording_info(path).problems()
    assert "zenav/robot/odom: 1 stamps go backwards" in problems
    assert "zenav/robot/odom: 1 duplicate messages" in problems
    assert "zenav/robot/odom: gap of 0.960 s after t = 0.040 s" in problems


def test_transforms_of_frames_on_their_own_clocks_are_not_out_of_order() -> None:
    """The golden's ``tf`` view puts the laser's mount at each scan's stamp after the pose at
    the newer odometry's; that is no problem, but odometry going backwards would be."""
    golden = Path(__file__).parent / "golden" / "pacer.mcap"
    with golden.open("rb") as stream:
        stamps = [m.publish_time for _, c, m in make_reader(stream).iter_messages()
                  if c.topic.endswith("view/tf")]  # fmt: skip
    assert any(later < earlier for earlier, later in itertools.pairwise(stamps))
    assert not any("backwards" in problem for problem in recording_info(golden).problems())


@pytest.mark.parametrize("content", [b"", b"not an mcap file\n", b"\x89MCAP0\r\n" + b"\x00" * 3])
def test_a_file_that_is_not_a_recording_gets_one_line_and_exit_2(
    tmp_path: Path, content: bytes
) -> None:
    path = tmp_path / "bad.mcap"
    path.write_bytes(content)
    shown = run_zenav("info", str(path))
    assert shown.returncode == 2
    assert shown.stderr.count("\n") == 1 and str(path) in shown.stderr
    assert "Traceback" not in shown.stderr


def test_a_recording_cut_anywhere_reads_up_to_the_cut(
    tmp_path: Path, rng: np.random.Generator
) -> None:
    whole = tmp_path / "whole.mcap"
    with RecordingWriter(whole) as writer:
        for k in range(2000):
            writer.write("zenav/robot/odom", rng.bytes(200), k * 50_000_000, k * 50_000_000)
    data = whole.read_bytes()
    counts = []
    for cut in sorted(int(c) for c in rng.integers(10, len(data), 40)):
        part = tmp_path / "part.mcap"
        part.write_bytes(data[:cut])
        found = recording_info(part)
        assert found.truncated is not None and found.problems()[0].startswith("truncated")
        counts.append(found.count)
    assert counts == sorted(counts) and counts[-1] > 0  # the more of the file, the more read


def test_zenav_sim_records_the_run_it_prints(tmp_path: Path) -> None:
    path = tmp_path / "sim.mcap"
    done = run_zenav("sim", str(STATIC), "--record", str(path), "--json")
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    truths = [
        decode(message.data, GroundTruth)
        for _, _, message in make_reader(path.open("rb")).iter_messages(
            topics=["zenav/robot/truth"]
        )
    ]
    final = max(truths, key=lambda t: t.header.stamp)
    assert final.header.stamp == round(summary["time_s"] * 1e9)
    assert final.distance_m == summary["path_length_m"]
    # Recorded from before the services start: the first scan's tracks too, which local-apf
    # publishes once, while the clock holds at zero for the goal.
    tracked = make_reader(path.open("rb")).iter_messages(topics=["zenav/robot/obstacles"])
    assert min(message.publish_time for _, _, message in tracked) == 0
    refused = run_zenav("sim", str(STATIC), "--record", str(path), "--planner", "apf")
    assert refused.returncode == 2 and "record:" in refused.stderr
