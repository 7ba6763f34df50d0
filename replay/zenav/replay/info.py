"""What a recording holds: its channels, counts, rates and duration, and what is wrong with it.

:func:`recording_info` reads any MCAP file: a zenav recording (:mod:`zenav.replay.recording`) or
a ROS 2 bag; a rosbag2 folder (:mod:`zenav.replay.rosbag2`) and a CARMEN log too. It streams an
MCAP file record by record, so a file cut short (a recorder killed with SIGKILL, a copy
interrupted) is read up to its last complete chunk and the rest is reported as a problem, not an
error. It reports, per channel, stamps that go backwards (transforms left out: each frame has
its own clock), repeated messages
(same publish time and bytes) and gaps longer than a sensor's timeout, and channels zenav cannot
decode. A file that is not MCAP at all raises :class:`RecordingError`.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

from mcap.exceptions import McapError
from mcap.records import Channel, Header, Message, Schema
from mcap.stream_reader import StreamReader

from zenav.replay.recording import MESSAGE_ENCODING, PROFILE, SCHEMA_PREFIX

SENSOR_TYPES = ("sensor_msgs/msg/LaserScan", "nav_msgs/msg/Odometry")
"""The ROS 2 sensor types zenav replays: played by their header stamps, so checked on them."""
ROS2_TYPES = (*SENSOR_TYPES, "tf2_msgs/msg/TFMessage")
"""The ROS 2 message types zenav replays."""
GAP_S = {"scan": 0.5, "odom": 0.25}
"""A channel whose topic ends in one of these is a sensor: a gap longer than this (s, the
local-apf's default timeouts) is reported, for replay would then stop the robot."""
TRANSFORM_TYPES = ("tf2_msgs/msg/TFMessage", "foxglove.FrameTransforms")
"""Types whose messages carry several frames, each on its own clock: a transform stamped before
the last message's (a laser mount at the scan's stamp after the pose at the odometry's) is not
out of order, so their stamps' order is not checked."""
MAX_LISTED = 5
"""Problems of one kind listed per channel (the count says how many there were)."""


READ_ERRORS = (McapError, ValueError, EOFError, OSError, struct.error)
"""What the MCAP reader raises on a cut or corrupt file."""


class RecordingError(ValueError):
    """The file cannot be read as a recording; the message names it and why."""


@dataclass
class ChannelInfo:
    """One channel: its topic, type (schema name), message encoding and messages."""

    topic: str
    type: str
    encoding: str
    stamped: bool = True  # publish times are stamps (zenav); else 0 means "use the log time"
    header: bool = False  # a ROS 2 scan or odometry: its header stamp, which replay plays by
    ordered: bool = True  # one clock: a stamp before the last is a problem
    count: int = 0
    first_s: float | None = None
    last_s: float | None = None
    decodable: bool = True
    gap_s: float | None = None
    """A gap longer than this (s) is reported; None: by the topic's name (:data:`GAP_S`)."""
    backwards: int = 0
    duplicates: int = 0
    repeats: int = 0  # other messages at the stamp of the one before: replay plays one
    gaps: list[tuple[float, float]] = field(default_factory=list)
    _last_stamp: int | None = field(default=None, repr=False)
    _last_data: bytes | None = field(default=None, repr=False)

    @property
    def rate_hz(self) -> float | None:
        if self.count < 2 or self.first_s is None or self.last_s is None:
            return None
        span = self.last_s - self.first_s
        return (self.count - 1) / span if span > 0.0 else None

    def add(self, message: Message) -> None:
        """Count an MCAP message (a ROS 2 sensor's header stamp; else its publish time, or its
        log time for a bag without one)."""
        stamp = message.publish_time if self.stamped else message.publish_time or message.log_time
        if self.header:
            stamp = _cdr_header_stamp(message.data, stamp)
        self.add_stamped(stamp, message.data)

    def add_stamped(self, stamp: int, data: bytes) -> None:
        """Count a message of ``stamp`` (ns) holding ``data``."""
        seconds = stamp / 1e9
        if self._last_stamp is not None:
            if stamp < self._last_stamp and self.ordered:
                self.backwards += 1
            elif stamp == self._last_stamp and data == self._last_data:
                self.duplicates += 1
            elif stamp == self._last_stamp:
                self.repeats += 1
            limit = self.gap_s if self.gap_s is not None else _gap_limit(self.topic)
            if limit is not None and (stamp - self._last_stamp) / 1e9 > limit:
                self.gaps.append((self._last_stamp / 1e9, seconds))
        self.first_s = seconds if self.first_s is None else min(self.first_s, seconds)
        self.last_s = seconds if self.last_s is None else max(self.last_s, seconds)
        self._last_stamp, self._last_data = stamp, data
        self.count += 1

    def problems(self, origin_s: float = 0.0) -> list[str]:
        """What is wrong with this channel, times in s from ``origin_s`` (its first stamp)."""
        found = []
        if not self.decodable:
            found.append(f"{self.topic}: {self.type or 'no schema'} ({self.encoding}) is not a "
                         "type zenav decodes; it is skipped")  # fmt: skip
        if self.backwards:
            found.append(f"{self.topic}: {self.backwards} stamps go backwards")
        if self.duplicates:
            found.append(f"{self.topic}: {self.duplicates} duplicate messages")
        if self.repeats:
            found.append(f"{self.topic}: {self.repeats} messages repeat the stamp of the one "
                         "before (replay plays one a stamp)")  # fmt: skip
        for start, end in self.gaps[:MAX_LISTED]:
            found.append(
                f"{self.topic}: gap of {end - start:.3f} s after t = {start - origin_s:.3f} s"
            )
        if len(self.gaps) > MAX_LISTED:
            found.append(f"{self.topic}: {len(self.gaps) - MAX_LISTED} more gaps")
        return found

    def summary(self) -> dict[str, Any]:
        return {
            "topic": self.topic,
            "type": self.type,
            "encoding": self.encoding,
            "count": self.count,
            "rate_hz": self.rate_hz,
            "first_s": self.first_s,
            "last_s": self.last_s,
            "decodable": self.decodable,
            "backwards": self.backwards,
            "duplicates": self.duplicates,
            "repeats": self.repeats,
            "gaps": len(self.gaps),
        }


@dataclass
class RecordingInfo:
    """A whole file: its profile (``zenav``, ``ros2``...), channels and problems."""

    path: str
    profile: str
    channels: list[ChannelInfo]
    truncated: str | None = None  # why reading stopped early (None: read to its end)
    notes: list[str] = field(default_factory=list)

    @property
    def count(self) -> int:
        return sum(c.count for c in self.channels)

    @property
    def duration_s(self) -> float:
        """The longest channel's span (channels may run on different clocks: a simulation's
        stamps beside health on the wall clock)."""
        spans = [
            c.last_s - c.first_s
            for c in self.channels
            if c.first_s is not None and c.last_s is not None
        ]
        return max(spans, default=0.0)

    def problems(self) -> list[str]:
        found = [p for c in self.channels for p in c.problems(c.first_s or 0.0)] + self.notes
        if self.truncated is not None:
            found.insert(0, f"truncated: read {self.count} messages, up to the last complete "
                            f"chunk ({self.truncated})")  # fmt: skip
        return found

    def summary(self) -> dict[str, Any]:
        return {
            "path": self.path,
            "profile": self.profile,
            "messages": self.count,
            "duration_s": self.duration_s,
            "channels": [c.summary() for c in self.channels],
            "problems": self.problems(),
        }


def _cdr_header_stamp(data: bytes, default: int) -> int:
    """The header stamp (ns) a CDR message begins with (after its 4-byte encapsulation: the
    ``builtin_interfaces/Time`` of ``std_msgs/Header``); ``default`` if it is too short."""
    if len(data) < 12:
        return default
    order = "<" if data[1] & 1 else ">"  # CDR_LE is 0x0001
    seconds, nanoseconds = struct.unpack_from(f"{order}iI", data, 4)
    return seconds * 1_000_000_000 + nanoseconds


def _gap_limit(topic: str) -> float | None:
    name = topic.rstrip("/").rsplit("/", 1)[-1].lower()
    return GAP_S.get(name)


def _decodable(schema: Schema | None, channel: Channel) -> bool:
    name = schema.name if schema is not None else ""
    if channel.message_encoding == MESSAGE_ENCODING:
        return name.startswith(SCHEMA_PREFIX)
    if channel.message_encoding == "protobuf" and name.startswith("foxglove."):
        return True  # a view zenav writes for Foxglove (zenav.replay.views)
    return channel.message_encoding == "cdr" and name in ROS2_TYPES


def carmen_info(path: Path) -> RecordingInfo:
    """A CARMEN log's laser and ODOM lines as two channels (the lines skipped as a problem)."""
    from zenav.replay.carmen import read_carmen
    from zenav.replay.robot_side import ReplayError

    try:
        log = read_carmen(path)
    except ReplayError as error:
        raise RecordingError(str(error)) from None
    scans = ChannelInfo(log.laser, f"carmen/{log.laser}", "text", gap_s=GAP_S["scan"])
    for scan in log.scans:
        scans.add_stamped(scan.header.stamp, scan.ranges)
    odometry = ChannelInfo("ODOM", "carmen/ODOM", "text", gap_s=GAP_S["odom"])
    for pose in log.poses:
        odometry.add_stamped(pose.stamp, repr((pose.x, pose.y, pose.yaw)).encode())
    info = RecordingInfo(str(path), "carmen", [scans, odometry])
    info.notes += log.problems
    return info


def rosbag2_info(path: Path) -> RecordingInfo:
    """A rosbag2 folder's (or lone ``.db3`` file's) connections as channels, by log time."""
    from zenav.replay.robot_side import ReplayError
    from zenav.replay.rosbag2 import rosbag2_channels

    channels = []
    try:
        for topic, type_name, encoding, messages in rosbag2_channels(path):
            decodable = encoding == "cdr" and type_name in ROS2_TYPES
            channel = ChannelInfo(topic, type_name, encoding, stamped=False, decodable=decodable)
            for stamp, data in messages:
                channel.add_stamped(stamp, data)
            channels.append(channel)
    except ReplayError as error:
        raise RecordingError(str(error)) from None
    return RecordingInfo(str(path), "ros2", channels)


def recording_info(path: str | Path) -> RecordingInfo:
    """Read ``path`` through (see the module docstring); :class:`RecordingError` if it is not
    MCAP (nor a rosbag2 folder, nor a CARMEN log: :func:`~zenav.replay.carmen.is_carmen`)."""
    from zenav.replay.carmen import is_carmen
    from zenav.replay.robot_side import ReplayError
    from zenav.replay.rosbag2 import bag_file, is_rosbag2

    source = Path(path)
    if is_carmen(source):
        return carmen_info(source)
    try:
        source, missing = bag_file(source)
    except ReplayError as error:
        raise RecordingError(str(error)) from None
    if missing:
        info = recording_info(source)
        info.notes.append(missing)
        return info
    if is_rosbag2(source):
        return rosbag2_info(source)
    try:
        stream = source.open("rb")
    except OSError as error:
        raise RecordingError(
            f"{source}: file: cannot read it ({error.strerror}); fix the path"
        ) from None
    schemas: dict[int, Schema] = {}
    channels: dict[int, ChannelInfo] = {}
    with stream:
        header, records, truncated = readable_records(source, stream)
    for record in records:
        if isinstance(record, Schema):
            schemas[record.id] = record
        elif isinstance(record, Channel) and record.id not in channels:
            schema = schemas.get(record.schema_id)
            channels[record.id] = ChannelInfo(
                record.topic,
                schema.name if schema is not None else "",
                record.message_encoding,
                stamped=header.profile == PROFILE,
                header=record.message_encoding == "cdr"
                and schema is not None
                and schema.name in SENSOR_TYPES,
                ordered=schema is None or schema.name not in TRANSFORM_TYPES,
                decodable=_decodable(schema, record),
            )
        elif isinstance(record, Message) and record.channel_id in channels:
            channels[record.channel_id].add(record)
    topics = sorted(channels.values(), key=lambda c: c.topic)
    return RecordingInfo(str(source), header.profile, topics, truncated)


def readable_records(source: Path, stream: IO[bytes]) -> tuple[Header, list[Any], str | None]:
    """An MCAP stream's header and its records in file order, up to the first it cannot read,
    and why reading stopped there (None: at the end): a recorder killed mid-chunk, or a copy cut
    short, still gives what came before. :class:`RecordingError` if it is no MCAP file."""
    records = StreamReader(stream, validate_crcs=True).records
    try:
        first = next(records)
    except (*READ_ERRORS, StopIteration) as error:
        raise RecordingError(
            f"{source}: not an MCAP file ({str(error) or 'it ends before its first record'}); "
            "give a zenav recording or a ROS 2 bag"
        ) from None
    if not isinstance(first, Header):
        raise RecordingError(f"{source}: not an MCAP file (no header record); "
                             "give a zenav recording or a ROS 2 bag")  # fmt: skip
    read: list[Any] = []
    try:
        for record in records:
            read.append(record)
    except READ_ERRORS as error:
        return first, read, str(error) or type(error).__name__
    return first, read, None
