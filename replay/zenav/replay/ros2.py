"""ROS 2 bags as a replay's robot side: LaserScan, Odometry and tf, decoded by mcap-ros2-support
from a bare MCAP file, or by rosbags from a rosbag2 folder (:mod:`zenav.replay.rosbag2`).

The robot's pose comes from the bag's ``nav_msgs/msg/Odometry`` or, without one, from ``/tf``'s
``odom -> base_link``; it is taken as the map frame's (a replay has no localisation). The scan's
mount is the static ``base_link -> laser`` transform, chained through ``/tf_static`` (or, for a
bag without it, each link's first ``/tf`` transform, taken as fixed). Frame names
are compared without a leading slash, and ranges go through unchanged (``inf`` and ``nan`` are
"no return" for zenav as for ROS). Every odometry sample becomes an instant, as the lockstep sim
bridge publishes one: the clock (naming the newest scan at or before it), a ground truth (its
pose, no contact), the scan if a new one came, and the odometry, each as zenav's wire message.
Messages of other types are not decoded; one that zenav's wire types refuse is left out and
named in the recording's problems. A bag with several scan or odometry topics needs a remap
naming the one to play (``{"/front/scan": "scan"}``).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any, TypeVar

from mcap.reader import make_reader
from mcap.records import Channel, Message, Schema
from mcap_ros2.decoder import DecoderFactory

from zenav.messages import Odometry
from zenav.messages.keys import RobotKeys
from zenav.messages.ros2 import (
    FrameError,
    Transform2D,
    frame,
    mount_of,
    stamp_ns,
    transform_of,
    wire_odometry,
    wire_scan,
)
from zenav.replay.info import READ_ERRORS, readable_records
from zenav.replay.robot_side import PoseSample, Recorded, ReplayError, robot_instants
from zenav.replay.rosbag2 import bag_file, is_rosbag2, rosbag2_messages

SCAN, ODOM, TF = "sensor_msgs/msg/LaserScan", "nav_msgs/msg/Odometry", "tf2_msgs/msg/TFMessage"
BASE_FRAMES = ("base_link", "base_footprint")
"""The robot frames a bag's odometry and tf may use, in order of preference."""
PLAYED = {"scan": SCAN, "odom": ODOM}
"""What a remap may name, and the type its topic must have."""
T = TypeVar("T")


def read_ros2_bag(
    path: Path, robot: str = "robot", remaps: Mapping[str, str] | None = None
) -> Recorded:
    """The robot side of the ROS 2 bag at ``path`` as a replay's instants (no map, no goal);
    ``remaps`` names the scan or odometry topic to play (``{"/front/scan": "scan"}``)."""
    scans: list[Any] = []
    odometry: list[Any] = []
    moving: list[tuple[int, Transform2D]] = []
    static: dict[str, Transform2D] = {}
    problems: list[str] = []
    refused_tf = 0
    path, missing = bag_file(path)
    if missing:
        problems.append(missing)
    for name, topic, decoded in _decoded(path, remaps or {}, problems):
        if name == SCAN:
            scans.append(decoded)
        elif name == ODOM:
            odometry.append(decoded)
        elif name == TF:
            for t in decoded.transforms:
                step = transform_of(t)
                if not all(map(math.isfinite, (step.x, step.y, step.yaw))):
                    refused_tf += 1
                elif topic.endswith("tf_static"):
                    static[step.child] = step
                else:
                    moving.append((stamp_ns(t.header.stamp), step))
    if refused_tf:
        problems.append(f"{TF}: {refused_tf} transforms not finite, left out")
    if not scans:
        raise ReplayError(f"{path}: no {SCAN} in the bag; nothing to replay")
    poses = _poses(_converted(wire_odometry, odometry, ODOM, problems), moving)
    if not poses:
        raise ReplayError(f"{path}: no {ODOM} zenav takes, nor odom -> base_link on /tf; "
                          "nothing to replay")  # fmt: skip
    base = poses[0].base
    lasers = {frame(s.header.frame_id) for s in scans}
    mount = {laser: _mount(static, moving, base, laser, problems) for laser in sorted(lasers)}
    wire = _converted(
        lambda scan: wire_scan(scan, mount[frame(scan.header.frame_id)]), scans, SCAN, problems
    )
    instants = robot_instants(RobotKeys(robot), wire, poses, problems)
    return Recorded(robot, None, [], instants, problems)


def _mount(
    static: dict[str, Transform2D],
    moving: list[tuple[int, Transform2D]],
    base: str,
    laser: str,
    problems: list[str],
) -> Transform2D:
    """The laser's pose in the base frame, from ``/tf_static``; a bag whose static transforms
    were published on ``/tf`` instead (or missed by a late recorder, but repeated there) takes
    each link's first ``/tf`` transform as fixed, with a problem saying so."""
    try:
        return mount_of(static, base, laser)
    except FrameError as error:
        first: dict[str, Transform2D] = {}
        for _, step in moving:
            first.setdefault(step.child, step)
        try:
            mount = mount_of(first | static, base, laser)
        except FrameError:
            raise ReplayError(f"{error}; record it with the bag") from None
        problems.append(f"{TF}: no {base} -> {laser} on /tf_static; its first transform on /tf "
                        "is taken as fixed")  # fmt: skip
        return mount


def _converted(
    convert: Callable[[Any], T], messages: list[Any], type_name: str, problems: list[str]
) -> list[T]:
    """Each of ``messages`` as zenav's wire message; one that its types refuse (a pose not
    finite, a scan's ``range_max`` under its ``range_min``...) is left out and counted in
    ``problems``, with the first one's reason, so that the rest of the bag still plays."""
    kept, refused, reason = [], 0, ""
    for message in messages:
        try:
            kept.append(convert(message))
        except ValueError as error:
            refused, reason = refused + 1, reason or str(error)
    if refused:
        problems.append(f"{type_name}: {refused} of {len(messages)} messages left out ({reason})")
    return kept


def _decoded(
    path: Path, remaps: Mapping[str, str], problems: list[str]
) -> Iterator[tuple[str, str, Any]]:
    """``(type name, topic, message)`` of the bag's played topics in log-time order: a bare MCAP
    file through mcap-ros2-support, a rosbag2 folder or ``.db3`` file through rosbags; a bag cut
    short up to its cut, told in ``problems``."""
    choose = functools.partial(_topics, remaps=remaps)
    if is_rosbag2(path):
        for name, topic, _, message in rosbag2_messages(path, choose):
            yield name, topic, message
        return
    with path.open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        try:
            summary = reader.get_summary()
        except READ_ERRORS:  # its end is cut off: the footer is garbage
            summary = None
        if summary is None:  # a streamed bag, or one cut short: read it record by record
            yield from _streamed(path, choose, problems)
            return
        names = {sid: schema.name for sid, schema in summary.schemas.items()}
        typed = {c.topic: names.get(c.schema_id) for c in summary.channels.values()}
        topics = choose(path, typed)
        for schema, channel, _, decoded in reader.iter_decoded_messages(
            topics=topics, log_time_order=True
        ):
            yield (schema.name if schema is not None else ""), channel.topic, decoded


def _streamed(
    path: Path, choose: Callable[[Path, dict[str, str | None]], list[str]], problems: list[str]
) -> Iterator[tuple[str, str, Any]]:
    """:func:`_decoded` for a bag without a summary (written streaming, or cut short): its
    records in file order up to the last it can read, as ``zenav info`` reads them."""
    with path.open("rb") as stream:
        _, records, truncated = readable_records(path, stream)
    if truncated is not None:
        problems.append(f"{path}: cut short, read up to its last complete record ({truncated})")
    schemas = {r.id: r for r in records if isinstance(r, Schema)}
    channels = {r.id: r for r in records if isinstance(r, Channel)}
    typed = {
        c.topic: schemas[c.schema_id].name if c.schema_id in schemas else None
        for c in channels.values()
    }
    topics = set(choose(path, typed))
    played = [r for r in records if isinstance(r, Message) and r.channel_id in channels
              and channels[r.channel_id].topic in topics]  # fmt: skip
    factory, decoders = DecoderFactory(), {}
    for message in sorted(played, key=lambda m: m.log_time):
        channel = channels[message.channel_id]
        schema = schemas.get(channel.schema_id)
        if channel.id not in decoders:
            decoders[channel.id] = factory.decoder_for(channel.message_encoding, schema)
        decode = decoders[channel.id]
        if schema is not None and decode is not None:
            yield schema.name, channel.topic, decode(message.data)


def _topics(path: Path, typed: Mapping[str, str | None], remaps: Mapping[str, str]) -> list[str]:
    """The bag's topics (``typed``: topic -> type name) zenav decodes (others are never handed
    to the CDR decoder): tf, and the one scan and odometry topic, the remapped one where several
    are."""
    chosen = [topic for topic, name in typed.items() if name == TF]
    for played, type_name in PLAYED.items():
        named = [topic for topic, target in remaps.items() if target == played]
        candidates = [topic for topic, name in typed.items() if name == type_name]
        for topic in named:
            if typed.get(topic) != type_name:
                found = ", ".join(candidates) or "none"
                raise ReplayError(
                    f"remap: {path} has no {type_name} topic {topic!r}; it has: {found}"
                )
        if not named and len(candidates) > 1:
            raise ReplayError(f"{path}: several {type_name} topics ({', '.join(candidates)}); "
                              f"pick one with --remap {candidates[0]}:{played}")  # fmt: skip
        chosen += named or candidates
    return chosen


def _poses(odometry: list[Odometry], moving: list[tuple[int, Transform2D]]) -> list[PoseSample]:
    """The robot's poses in stamp order, from Odometry, or else from /tf's odom -> base."""
    if odometry:
        return sorted(
            (PoseSample(o.header.stamp, o.pose.x, o.pose.y, o.pose.yaw, o.twist.v, o.twist.omega,
                        o.child_frame_id) for o in odometry),
            key=lambda p: p.stamp,
        )  # fmt: skip
    for base in BASE_FRAMES:
        steps = sorted(((t, m) for t, m in moving if m.child == base), key=lambda s: s[0])
        out: list[PoseSample] = []
        for k, (t, m) in enumerate(steps):
            v = omega = 0.0
            if k and (dt := (t - steps[k - 1][0]) / 1e9) > 0.0:
                before = steps[k - 1][1]
                v = math.hypot(m.x - before.x, m.y - before.y) / dt
                omega = math.remainder(m.yaw - before.yaw, math.tau) / dt
            out.append(PoseSample(t, m.x, m.y, m.yaw, v, omega, base))
        if out:
            return out
    return []
