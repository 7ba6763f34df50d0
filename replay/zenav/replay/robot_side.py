"""A replay's robot side: the instants a robot publishes, from a recording, a bag or a log.

Each :class:`Instant` holds what the lockstep sim bridge publishes at one stamp, as wire bytes:
the clock (naming the newest scan), the ground truth, the scan if a new one came, and the
odometry. :func:`read_recording` takes them from a zenav recording (each recorded message once);
:func:`robot_instants` builds them from decoded scans and odometry (ROS 2 bags, CARMEN logs);
:func:`scans_map` maps a recording without a map from its own scans. A remap
(:func:`parse_remaps`) plays a recorded topic as one of the robot side's. In lockstep an instant
goes out as the lockstep bridge sends it to local-apf (:func:`lockstep_instants`: the scan and
one :class:`~zenav.messages.Step`). Pure: no Zenoh.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from mcap.records import Channel, Message

from zenav.local.types import Pose2D
from zenav.messages import (
    Clock,
    GroundTruth,
    Header,
    LaserScan,
    MessageError,
    OccupancyGrid,
    Odometry,
    Step,
    Twist,
    decode,
    encode,
)
from zenav.messages import Pose2D as WirePose
from zenav.messages.keys import RobotKeys
from zenav.perception.scan_map import scan_map
from zenav.replay.info import readable_records

ROBOT_SIDE = ("clock", "truth", "scan", "odom")
"""What the robot publishes at each instant, in the order the lockstep bridge does."""


class ReplayError(RuntimeError):
    """The recording cannot be replayed, or the pipeline did not answer; the message says why."""


@dataclass
class Instant:
    """One recorded instant: its stamp (ns) and the robot-side messages (key, bytes) of it."""

    stamp: int
    messages: list[tuple[str, bytes]] = field(default_factory=list)


@dataclass
class Recorded:
    """What a replay needs from a zenav recording of robot ``robot``."""

    robot: str
    map: bytes | None
    goals: list[bytes]
    instants: list[Instant]
    problems: list[str] = field(default_factory=list)
    """What of the source does not play, and why (messages zenav's types refuse, lines skipped)."""


MAP_MARGIN_M = 10.0
MAP_RESOLUTION = 0.05


def scans_map(recorded: Recorded) -> bytes:
    """The map of a recording without one, from its own scans at its odometry's poses
    (:func:`~zenav.perception.scan_map.scan_map`, ``MAP_MARGIN_M`` of unknown round what they
    saw): walls mapped, so that the tracker follows what moves."""
    keys = RobotKeys(recorded.robot)
    scans = []
    for instant in recorded.instants:
        messages = dict(instant.messages)
        if keys.scan in messages and keys.odom in messages:
            pose = decode(messages[keys.odom], Odometry).pose
            scan = decode(messages[keys.scan], LaserScan).to_scan()
            scans.append((Pose2D(pose.x, pose.y, pose.yaw), scan))
    grid = scan_map(scans, MAP_RESOLUTION, MAP_MARGIN_M)
    return encode(OccupancyGrid.from_grid(grid, header=Header(stamp=0, frame_id="map")))


def parse_remaps(texts: Sequence[str], names: Sequence[str]) -> dict[str, str]:
    """``FROM:TO`` pairs as {recorded topic: the name of ``names`` it plays as}; a
    :class:`ReplayError` naming the fix for a malformed pair or an unknown ``TO``."""
    remaps: dict[str, str] = {}
    for text in texts:
        source, colon, target = text.rpartition(":")
        if not colon or not source or target not in names:
            raise ReplayError(f"remap: {text!r} is not FROM:TO with TO one of {', '.join(names)}; "
                              "e.g. --remap /front/scan:scan")  # fmt: skip
        remaps[source] = target
    return remaps


def read_recording(
    path: Path, robot: str = "robot", remaps: Mapping[str, str] | None = None
) -> Recorded:
    """The map, goals and robot-side instants of ``path``, each message once, in stamp order;
    ``remaps`` plays a recorded key as a robot-side name (``{"zenav/r2/scan": "scan"}``)."""
    keys = RobotKeys(robot)
    remaps = dict(remaps or {})
    wanted = {f"{keys.prefix}/{name}": name for name in ROBOT_SIDE if name not in remaps.values()}
    wanted.update(remaps)
    instants: dict[int, Instant] = {}
    seen: dict[tuple[str, int], set[bytes]] = {}  # every distinct message of a topic and stamp
    lost: dict[str, int] = {}  # the distinct ones left out, for the first one taken
    recorded_map, goals = None, []
    with path.open("rb") as stream:
        _, records, truncated = readable_records(path, stream)
    topics = {r.id: r.topic for r in records if isinstance(r, Channel)}
    missing = sorted(set(remaps) - set(topics.values()))
    if missing:
        raise ReplayError(f"remap: {path} has no channel {missing[0]!r}; its channels: "
                          f"{', '.join(sorted(set(topics.values())))}")  # fmt: skip
    messages = [r for r in records if isinstance(r, Message) and r.channel_id in topics]
    messages.sort(key=lambda message: message.log_time)  # stable: file order within a stamp
    for message in messages:
        topic = topics[message.channel_id]
        if topic == keys.map:
            recorded_map = recorded_map or message.data
        elif topic == keys.goal:
            goals.append(message.data)
        elif topic in wanted and (topic, message.publish_time) in seen:
            taken = seen[topic, message.publish_time]
            if message.data not in taken:
                taken.add(message.data)
                lost[topic] = lost.get(topic, 0) + 1
        elif topic in wanted:
            seen[topic, message.publish_time] = {message.data}
            instant = instants.setdefault(message.publish_time, Instant(message.publish_time))
            instant.messages.append((f"{keys.prefix}/{wanted[topic]}", message.data))
    order = {f"{keys.prefix}/{name}": k for k, name in enumerate(ROBOT_SIDE)}
    for instant in instants.values():
        instant.messages.sort(key=lambda item: order[item[0]])
    if not instants:
        raise ReplayError(
            f"{path}: no robot-side messages of robot {robot!r} ({', '.join(ROBOT_SIDE)})"
        )
    played = [instants[t] for t in sorted(instants)]
    problems = [
        f"{topic}: {count} messages share their stamp with another of the topic and are left "
        "out (a replay runs on the stamps; check them)"
        for topic, count in sorted(lost.items())
    ]
    if truncated is not None:  # the cut may have split the last instant: lockstep would wait
        played = played[:-1] or played
        problems.append(f"truncated: read {len(messages)} messages, up to the last complete "
                        f"record ({truncated}); its last instant is left out")  # fmt: skip
    return Recorded(robot, recorded_map, goals, played, problems)


def lockstep_instants(keys: RobotKeys, instants: Sequence[Instant]) -> list[Instant]:
    """``instants`` as a lockstep robot side sends them to local-apf: the scan, then the clock,
    ground truth and odometry as one :class:`~zenav.messages.Step` (naming the clock's scan, or
    without a clock the newest scan so far); an instant without odometry is its scan alone."""
    lockstep: list[Instant] = []
    newest: int | None = None
    for instant in instants:
        messages = dict(instant.messages)
        sent = []
        if keys.scan in messages:
            try:
                newest = decode(messages[keys.scan], LaserScan).header.stamp
            except MessageError as error:  # a key of another type remapped onto scan
                raise ReplayError(f"the instant at {instant.stamp / 1e9:.3f} s: {error}") from None
            sent.append((keys.scan, messages[keys.scan]))
        if keys.odom in messages:
            try:
                step = _step(keys, messages, newest)
            except MessageError as error:
                raise ReplayError(f"the instant at {instant.stamp / 1e9:.3f} s: {error}") from None
            sent.append((keys.step, encode(step)))
        lockstep.append(Instant(instant.stamp, sent))
    return lockstep


def _step(keys: RobotKeys, messages: Mapping[str, bytes], newest: int | None) -> Step:
    clock = decode(messages[keys.clock], Clock) if keys.clock in messages else None
    truth = decode(messages[keys.truth], GroundTruth) if keys.truth in messages else None
    return Step(odometry=decode(messages[keys.odom], Odometry), truth=truth,
                scan=clock.scan if clock is not None else newest)  # fmt: skip


@dataclass(frozen=True)
class PoseSample:
    """One odometry sample: stamp (ns), the pose in the odometry frame, the robot frame's name
    and the velocity."""

    stamp: int
    x: float
    y: float
    yaw: float
    v: float = 0.0
    omega: float = 0.0
    base: str = "base_link"


def robot_instants(
    keys: RobotKeys,
    scans: list[LaserScan],
    poses: list[PoseSample],
    problems: list[str] | None = None,
) -> list[Instant]:
    """One instant per odometry sample (a repeated stamp once), in stamp order: the clock, a
    ground truth of the odometry pose (no contact), the newest scan that came since the last
    instant, and the odometry. Samples left out for a repeated stamp, and scans left out for a
    newer one before the same instant (a laser faster than the odometry), are told in
    ``problems``."""
    stamps = {p.stamp for p in poses}
    if problems is not None and len(stamps) < len(poses):
        hint = f"every one is stamped {min(stamps)}" if len(stamps) == 1 else "check the stamps"
        problems.append(
            f"odometry: {len(poses) - len(stamps)} of {len(poses)} samples repeat an earlier "
            f"one's stamp and are left out, leaving {len(stamps)} ({hint}: a replay runs on the "
            "header stamps)"
        )
    ordered = sorted(scans, key=lambda scan: scan.header.stamp)
    instants: list[Instant] = []
    next_scan, newest, distance, passed = 0, None, 0.0, 0
    last: PoseSample | None = None
    for sample in sorted(poses, key=lambda p: p.stamp):
        if last is not None and sample.stamp == last.stamp:
            continue
        t = sample.stamp
        due = []
        while next_scan < len(ordered) and ordered[next_scan].header.stamp <= t:
            due.append(ordered[next_scan])
            next_scan += 1
        if due:
            newest = due[-1].header.stamp
            passed += len(due) - 1
        if last is not None:
            distance += math.hypot(sample.x - last.x, sample.y - last.y)
        last = sample
        header = Header(stamp=t, frame_id="odom")
        pose, twist = WirePose(sample.x, sample.y, sample.yaw), Twist(sample.v, sample.omega)
        truth = GroundTruth(header=header, pose=pose, twist=twist, distance_m=distance)
        messages = [(keys.clock, encode(Clock(stamp=t, scan=newest))), (keys.truth, encode(truth))]
        if due:
            messages.append((keys.scan, encode(due[-1])))
        odom = Odometry(header=header, child_frame_id=sample.base, pose=pose, twist=twist)
        messages.append((keys.odom, encode(odom)))
        instants.append(Instant(t, messages))
    if problems is not None and passed:
        problems.append(
            f"scan: {passed} of {len(scans)} scans are left out, each followed by a newer one "
            "before the next odometry (local-apf takes the newest scan at each instant: a laser "
            "faster than the odometry, or stamps that repeat)"
        )
    return instants
