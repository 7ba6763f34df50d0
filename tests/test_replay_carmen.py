"""CARMEN logs of real robots into the pipeline: read, imported into a zenav recording, and
replayed in lockstep through the tracker and the local planner twice with identical answers.

The logs are third-party data (``$ZENAV_DATA/logs``, CC-BY 3.0; see its SOURCES.md)."""

from __future__ import annotations

import gzip
import json
import math
from pathlib import Path

import numpy as np
import pytest
from helpers.zenoh_net import REPO, run_zenav

from zenav.local.types import Pose2D
from zenav.messages import TrackedObstacles, decode
from zenav.replay.carmen import MAX_RANGE_M, is_carmen, read_carmen
from zenav.replay.compare import first_divergence, outputs
from zenav.replay.info import recording_info
from zenav.replay.robot_side import ReplayError
from zenav.shipped import data_folder

LOGS = data_folder() / "logs"
ACES = LOGS / "aces.clf.bz2"
SCENARIO = REPO / "tests" / "fixtures" / "pacer_round_a_wall_end.yaml"  # the robot's parameters
EXCERPT = ["--start", "100", "--end", "130", "--goal", "0.5", "-22"]
"""30 s of the ACES run, towards where the robot is 60 s later."""


def test_a_real_log_reads_as_its_lines_say() -> None:
    log = read_carmen(ACES)
    assert (len(log.scans), len(log.poses)) == (7374, 7375)  # as SOURCES.md counts them
    first = log.scans[0]
    assert first.angle_min == -math.pi / 2 and math.isclose(first.angle_increment, math.pi / 180)
    ranges = first.ranges_array()
    assert ranges.size == 180 and np.isinf(ranges).any()  # its readings above 40 m: no return
    assert np.nanmax(ranges[np.isfinite(ranges)]) < MAX_RANGE_M
    stamps = [p.stamp for p in log.poses]
    assert stamps == sorted(stamps)


def test_broken_and_unknown_lines_are_skipped(tmp_path: Path) -> None:
    path = tmp_path / "small.clf"
    path.write_text(
        "# a comment\nPARAM robot_frontlaser_offset 0.25 nohost 0\n"
        "ODOM 0 0 0 0 0 0 1.0 nohost 0\nODOM 0.1 0 0 0.1 0 0 1.1 nohost 0.1\n"
        "FLASER 4 1 2 3 4 0 0 0 0 0 0 1.05 nohost 0.05\n"
        "FLASER 4 1 2\nTRUEPOS 0 0 0 0 0 0 1.0 nohost 0\nODOM x y\n"
    )
    log = read_carmen(path)
    assert (len(log.scans), len(log.poses), log.skipped) == (1, 2, 1)
    assert log.scans[0].mount is not None and log.scans[0].mount.x == 0.25
    assert recording_info(path).problems()[-3:] == [
        "1 FLASER lines broken, the first at line 6: fewer fields than its kind has",
        "1 ODOM lines broken, the first at line 8: could not convert string to float: 'x'",
        "1 lines of other messages skipped",
    ]


def test_lines_no_time_or_pose_can_be_made_of_are_broken_not_fatal(tmp_path: Path) -> None:
    """Stamps past a float or a clock, poses that are not numbers and scans of under two
    readings: each line is counted broken and left out, as in ``zenav info``, replay and import."""
    path = tmp_path / "odd.clf"
    path.write_text(
        "ODOM 0 0 0 0 0 0 1.0 nohost 0\nODOM 0.1 0 0 0.1 0 0 1.1 nohost 0.1\n"
        "FLASER 4 1 2 3 4 0 0 0 0 0 0 1.05 nohost 0.05\n"
        "ODOM 1 2 3 4 5 6 inf nohost 1\nODOM 1 2 3 4 5 6 1e400 nohost 1\n"
        "ODOM nan 4.0 0.0 0.4 0.0 0.0 1.2 nohost 0\n"
        "FLASER 0 2 4 0 2 4 0 1.07 nohost 0.05\nFLASER 1 2.0 2 4 0 2 4 0 1.08 nohost 0.05\n"
    )
    log = read_carmen(path)
    assert (len(log.scans), len(log.poses)) == (1, 2)
    problems = recording_info(path).problems()
    odom = "3 ODOM lines broken, the first at line 4: stamp inf is not a time in seconds"
    laser = "2 FLASER lines broken, the first at line 7: a FLASER line of 0 readings (a scan has 2"
    assert odom in problems and f"{laser} or more)" in problems
    done = run_zenav("import", "carmen", str(path), str(tmp_path / "odd.mcap"))
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr


def test_the_laser_with_the_most_lines_plays(tmp_path: Path) -> None:
    """A stray ROBOTLASER1 line among FLASER ones used to take the laser's place."""
    path = tmp_path / "stray.clf"
    lines = ["ODOM 0 0 0 0 0 0 1.0 nohost 0\n", "ODOM 0.1 0 0 0.1 0 0 1.3 nohost 0.1\n"]
    lines += [f"FLASER 4 1 2 3 4 0 0 0 0 0 0 1.{k} nohost 0.05\n" for k in range(3)]
    lines += ["ROBOTLASER1 0 -1.57 3.14 0.0174 81.9 0.01 0 3 1 2 3 0 2 4 0 2 4 0 0.3 0.3 0.3 "
              "1.2 nohost 0\n"]  # fmt: skip
    path.write_text("".join(lines))
    log = read_carmen(path)
    assert (log.laser, len(log.scans), log.skipped) == ("FLASER", 3, 1)


def test_a_log_whose_laser_lines_are_all_broken_says_which_and_why(tmp_path: Path) -> None:
    # Every FLASER line says 180 readings and holds 170: none can be read, and the error says so.
    readings = " ".join(["1.0"] * 170)
    path = tmp_path / "short.clf"
    path.write_text(
        "ODOM 0 0 0 0 0 0 1.0 host 1.0\n"
        + "".join(f"FLASER 180 {readings} 0 0 0 0 0 0 {t} host {t}\n" for t in (1.1, 1.2))
    )
    with pytest.raises(ReplayError) as raised:
        read_carmen(path)
    assert str(raised.value) == (
        f"{path}: no readable laser (ROBOTLASER1, FLASER, RAWLASER1) lines (2 FLASER lines "
        "broken, the first at line 2: fewer fields than its kind has); is it a CARMEN log?"
    )
    done = run_zenav("import", "carmen", str(path), str(path))  # the log is never overwritten
    assert done.returncode == 2 and "it is the log itself" in done.stderr
    assert path.read_text().startswith("ODOM")


def test_a_real_log_replays_through_the_pipeline_the_same_twice(tmp_path: Path) -> None:
    recording = tmp_path / "aces.mcap"
    imported = run_zenav("import", "carmen", str(ACES), str(recording))
    assert imported.returncode == 0, imported.stderr
    answers = []
    for k, source in enumerate((ACES, recording)):  # the log itself, then its zenav recording
        out = tmp_path / f"answers{k}.mcap"
        done = run_zenav("replay", str(source), "--scenario", str(SCENARIO), *EXCERPT,
                         "--record", str(out), "--json")  # fmt: skip
        assert done.returncode == 0, done.stdout + done.stderr
        assert json.loads(done.stdout)["answered"] > 100
        answers.append(outputs(out))
    assert first_divergence(answers[0], answers[1]) is None
    tracks = {
        o.id
        for data in answers[0]["zenav/robot/obstacles"]
        for o in decode(data, TrackedObstacles).obstacles
    }
    print(f"aces, 100-130 s: {len(tracks)} tracks followed")  # reported in docs/replay.md
    assert tracks


def _compose(pose: tuple[float, float, float], mount: tuple[float, float, float]) -> list[float]:
    x, y, yaw = pose
    mx, my, myaw = mount
    c, s = math.cos(yaw), math.sin(yaw)
    return [x + c * mx - s * my, y + s * mx + c * my, yaw + myaw]


def test_a_robotlaser_line_lands_its_beams_where_its_laser_pose_says(tmp_path: Path) -> None:
    robot, mount = (2.0, 1.0, 0.5), (0.3, -0.1, 0.4)
    laser = _compose(robot, mount)
    ranges = [1.0, 2.0, 50.0, 1.5, -1.0]  # 50: beyond its 30 m maximum; -1: a bad reading
    poses = " ".join(f"{v:.9f}" for v in [*laser, *robot])
    path = tmp_path / "run.log.gz"  # not named .clf: known by its first line
    with gzip.open(path, "wt") as stream:
        stream.write(
            f"ODOM {robot[0]} {robot[1]} {robot[2]} 0 0 0 1.0 host 1.0\n"
            f"ROBOTLASER1 0 -1.0 2.0 0.5 30.0 0.01 0 5 {' '.join(map(str, ranges))} 2 10 20 "
            f"{poses} 0.1 0 0.5 0.3 0 1.05 host 1.05\n"
            f"FLASER 4 1 2 3 4 {' '.join(['0'] * 6)} 1.05 host 1.05\n"  # the same laser again
        )
    log = read_carmen(path)
    assert (log.laser, len(log.scans), log.skipped) == ("ROBOTLASER1", 1, 1)
    scan = log.scans[0].to_scan()
    assert scan.mount == pytest.approx(mount) and scan.range_max == 30.0
    got = scan.points(Pose2D(*robot))
    angles = laser[2] - 1.0 + 0.5 * np.array([0, 1, 3])
    want = np.column_stack([laser[0] + np.array([1.0, 2.0, 1.5]) * np.cos(angles),
                            laser[1] + np.array([1.0, 2.0, 1.5]) * np.sin(angles)])  # fmt: skip
    np.testing.assert_allclose(got, want, atol=1e-6)
    info = run_zenav("info", str(path), "--json")
    assert info.returncode == 0, info.stderr
    assert {c["topic"] for c in json.loads(info.stdout)["channels"]} == {"ROBOTLASER1", "ODOM"}


def test_a_rawlaser_line_is_the_front_laser_when_nothing_else_is(tmp_path: Path) -> None:
    path = tmp_path / "raw.clf"
    path.write_text(
        "PARAM robot_frontlaser_offset 0.2 host 0\nODOM 0 0 0 0 0 0 1.0 host 1.0\n"
        "RAWLASER1 0 -2.0 4.0 1.0 8.0 0.01 0 5 1 1 9 1 1 0 1.05 host 1.05\n"
    )
    log = read_carmen(path)
    scan = log.scans[0].to_scan()
    assert log.laser == "RAWLASER1" and scan.mount == (0.2, 0.0, 0.0)
    assert (scan.angle_min, scan.angle_increment) == (-2.0, 1.0)
    assert np.isinf(scan.ranges[2])  # at or beyond its 8 m maximum: no return


def test_a_file_that_names_no_carmen_message_is_no_log(tmp_path: Path) -> None:
    path = tmp_path / "notes.log"
    path.write_text("# a comment\nstarted the robot at 10:02\n")
    assert not is_carmen(path) and not is_carmen(REPO / "tests" / "golden" / "pacer.mcap")
    odometry_only = tmp_path / "odometry.clf"
    odometry_only.write_text("ODOM 0 0 0 0 0 0 1.0 host 1.0\n")
    with pytest.raises(ReplayError, match=r"no readable laser \(ROBOTLASER1, FLASER, RAWLASER1\)"):
        read_carmen(odometry_only)
