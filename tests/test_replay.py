"""zenav replay in lockstep, as a user runs it: the committed golden, a replay against the live
run it was recorded from, a change of behaviour caught with a readable diff, and bad input.

The golden files are remade on purpose with ``python tests/golden/remake.py`` (see its
docstring)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import msgspec
from helpers.zenoh_net import REPO, run_zenav
from mcap.reader import make_reader

from zenav.messages import CmdVel, Route, Twist, decode, encode, pack_points
from zenav.replay.compare import first_divergence, outputs
from zenav.replay.recording import RecordingWriter
from zenav.replay.robot_side import read_recording

GOLDEN = REPO / "tests" / "golden"
MISSION, ANSWERS = GOLDEN / "pacer.mcap", GOLDEN / "pacer_answers.mcap"
SCENARIO = REPO / "tests" / "fixtures" / "pacer_round_a_wall_end.yaml"
SCAN = "zenav/robot/scan"


def replay(*args: str) -> tuple[int, dict[str, Any]]:
    done = run_zenav("replay", str(MISSION), "--scenario", str(SCENARIO), "--json", *args)
    assert "Traceback" not in done.stderr, done.stderr
    return done.returncode, json.loads(done.stdout) if done.stdout.strip() else {}


def test_the_committed_golden_replays_identically() -> None:
    code, result = replay("--expect", str(ANSWERS))
    assert (code, result["golden"], result["outcome"]) == (0, "identical", "reached")
    assert result["answered"] == result["instants"] - 1  # the last instant ends the goal


def test_a_goal_that_cannot_be_planned_ends_the_replay_with_its_typed_reason() -> None:
    code, result = replay("--goal", "1000", "1000")
    assert code == 3  # zenav goal's no_path exit
    assert (result["outcome"], result["message"]) == (
        "no_path",
        "goal_outside_map: goal is outside the map",
    )


def test_a_replay_answers_exactly_as_the_live_mission_it_was_recorded_from() -> None:
    code, result = replay("--expect", str(MISSION))  # its cmd_vel, route, status, obstacles
    assert (code, result["golden"]) == (0, "identical")


def test_a_changed_answer_fails_with_the_stamp_key_field_and_values(tmp_path: Path) -> None:
    tampered = tmp_path / "tampered.mcap"
    with RecordingWriter(tampered) as writer, ANSWERS.open("rb") as stream:
        changed = False
        for _, channel, message in make_reader(stream).iter_messages():
            data = message.data
            if channel.topic.endswith("/cmd_vel") and not changed:
                command = decode(data, CmdVel)
                if command.header.stamp == 1_000_000_000:  # the command at t = 1 s
                    twist = Twist(command.twist.v + 0.01, command.twist.omega)
                    data = encode(CmdVel(header=command.header, twist=twist))
                    changed = True
            writer.write(channel.topic, data, message.log_time, message.publish_time)
    assert changed
    code, result = replay("--expect", str(tampered))
    assert code == 1
    assert str(result["golden"]).startswith(
        "zenav/robot/cmd_vel message 20 (t = 1.000 s): twist.v:"
    )


def test_other_planner_parameters_diverge_from_the_golden(tmp_path: Path) -> None:
    scenario = tmp_path / "slower.yaml"
    text = SCENARIO.read_text().replace("map: room_07.yaml", f"map: {SCENARIO.parent}/room_07.yaml")
    scenario.write_text(text + "planner:\n  k_att: 1.0\n")
    done = run_zenav("replay", str(MISSION), "--scenario", str(scenario), "--expect", str(ANSWERS))
    assert done.returncode == 1, done.stdout + done.stderr
    assert "golden: zenav/robot/" in done.stdout and "expected" in done.stdout


def test_floats_and_packed_arrays_compare_within_the_tolerance_and_counts_exactly() -> None:
    got = outputs(ANSWERS)
    assert first_divergence(got, got) is None
    key = "zenav/robot/cmd_vel"
    first = decode(got[key][0], CmdVel)

    def nudged(dv: float) -> dict[str, list[bytes]]:
        twist = Twist(first.twist.v + dv, first.twist.omega)
        return {**got, key: [encode(CmdVel(header=first.header, twist=twist)), *got[key][1:]]}

    assert first_divergence(got, nudged(1e-12)) is None
    assert first_divergence(got, nudged(1e-6)) is not None
    route_key = "zenav/robot/route"
    route = decode(got[route_key][0], Route)
    path = route.path_array().copy()
    path[3, 1] += 1e-12
    same = msgspec.structs.replace(route, path=pack_points(path))
    assert first_divergence(got, {**got, route_key: [encode(same), *got[route_key][1:]]}) is None
    path[3, 1] += 1e-6
    moved = msgspec.structs.replace(route, path=pack_points(path))
    divergence = first_divergence(got, {**got, route_key: [encode(moved), *got[route_key][1:]]})
    assert divergence is not None and divergence.field == "path[7]"  # row 3, y
    fewer = {k: items[:-1] if k.endswith("/status") else items for k, items in got.items()}
    divergence = first_divergence(got, fewer)
    assert divergence is not None and divergence.field == "messages"


def test_a_recording_without_robot_side_or_map_gets_one_line(tmp_path: Path) -> None:
    empty = tmp_path / "answers_only.mcap"
    empty.write_bytes(ANSWERS.read_bytes())
    done = run_zenav("replay", str(empty), "--scenario", str(SCENARIO))
    assert done.returncode == 2 and "no robot-side messages" in done.stderr
    not_mcap = tmp_path / "text.mcap"
    not_mcap.write_text("hello\n")
    done = run_zenav("replay", str(not_mcap), "--scenario", str(SCENARIO))
    assert done.returncode == 2 and done.stderr.count("\n") == 1


def test_a_recording_cut_short_replays_up_to_its_cut_with_a_warning(tmp_path: Path) -> None:
    # A copy cut mid-record (not at a chunk's end): what came before the cut still replays.
    whole = MISSION.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(whole[: len(whole) // 2])
    done = run_zenav("replay", str(cut), "--scenario", str(SCENARIO), "--json")
    assert done.returncode == 0, done.stderr
    assert "zenav replay: warning: truncated: read " in done.stderr
    assert "its last instant is left out" in done.stderr
    result = json.loads(done.stdout)
    assert 0 < result["answered"] <= result["instants"]
    _, full = replay()
    assert result["instants"] < full["instants"]


def test_messages_of_one_topic_and_stamp_are_told_apart_from_exact_copies(tmp_path: Path) -> None:
    copied, restamped = tmp_path / "copied.mcap", tmp_path / "restamped.mcap"
    odometry: set[bytes] = set()  # distinct: an exact copy is no message lost
    with (
        RecordingWriter(copied) as copies,
        RecordingWriter(restamped) as zeroed,
        MISSION.open("rb") as stream,
    ):
        for _, channel, message in make_reader(stream).iter_messages():
            topic, data, at = channel.topic, message.data, message.log_time
            if topic.startswith("/"):  # the Foxglove views, which the replay does not read
                continue
            is_odometry = topic == "zenav/robot/odom"
            if is_odometry:
                odometry.add(data)
            copies.write(topic, data, at, message.publish_time)
            if is_odometry:  # the same message twice, as two recorders of one session keep it
                copies.write(topic, data, at, message.publish_time)
            zeroed.write(topic, data, at, 0 if is_odometry else message.publish_time)
    twice = read_recording(copied)
    assert twice.problems == [] and twice.instants == read_recording(MISSION).instants
    assert read_recording(restamped).problems == [
        f"zenav/robot/odom: {len(odometry) - 1} messages share their stamp with another of the "
        "topic and are left out (a replay runs on the stamps; check them)"
    ]


def test_start_and_end_keep_epoch_stamps_exact() -> None:
    from zenav.cli.recordings import _between
    from zenav.replay.robot_side import Instant

    first = 2**60 + 129  # about 36.5 years in ns; as a float, 2**60 + 256: past the first instant
    instants = [Instant(first + k * 50_000_000, [(SCAN, b"")]) for k in range(5)]
    assert _between(instants, 0.0, None, SCAN) == instants
    assert _between(instants, 0.05, 0.1, SCAN) == instants[1:3]
    assert _between(instants, 0.0, float("inf"), SCAN) == instants


def test_a_window_starts_at_its_first_scan() -> None:
    """An instant before it names a scan from before the window, which lockstep would wait for:
    ``--start 1.05`` on a log scanned every 0.1 s answered nothing."""
    from zenav.cli.recordings import _between
    from zenav.replay.robot_side import Instant

    instants = [Instant(k * 50_000_000, [(SCAN, b"")] if k % 2 == 0 else []) for k in range(40)]
    assert _between(instants, 1.05, None, SCAN)[0].stamp == 1_100_000_000
    assert _between(instants, 1.0, None, SCAN)[0].stamp == 1_000_000_000
    assert _between(instants, 1.85, 1.87, SCAN) == []  # no scan within: nothing to play


def test_no_output_may_overwrite_the_recording_or_its_golden(tmp_path: Path) -> None:
    """Each is refused before any work, and the files are left as they were."""
    mission, golden = tmp_path / "mission.mcap", tmp_path / "answers.mcap"
    mission.write_bytes(MISSION.read_bytes())
    golden.write_bytes(ANSWERS.read_bytes())
    cases = [
        (["--record", str(mission)], "record: ", "is the recording being replayed"),
        (["--record", str(golden), "--expect", str(golden)], "record: ", "is also --expect's"),
        (["--expect", str(mission), "--update-golden"], "expect: ", "is the recording being"),
        (["--record", str(tmp_path / "none" / "a.mcap")], "record: ", "does not exist"),
        (["--record", str(tmp_path)], "record: ", "is a folder"),
    ]
    for args, field, words in cases:
        done = run_zenav("replay", str(mission), "--scenario", str(SCENARIO), *args)
        assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
        assert done.stderr.startswith(f"zenav: {field}") and words in done.stderr, done.stderr
    assert mission.read_bytes() == MISSION.read_bytes()
    assert golden.read_bytes() == ANSWERS.read_bytes()


def test_a_remap_from_a_key_the_recording_lacks_is_one_line() -> None:
    done = run_zenav("replay", str(MISSION), "--scenario", str(SCENARIO),
                     "--remap", "zenav/r2/scan:scan")  # fmt: skip
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert done.stderr.startswith(f"zenav: remap: {MISSION} has no channel 'zenav/r2/scan'")
