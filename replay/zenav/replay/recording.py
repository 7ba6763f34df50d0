"""zenav recordings: MCAP files of the wire bytes, one channel per key, each with its schema.

A recording stores every message exactly as it crossed the wire (msgpack, see
:mod:`zenav.messages.codec`), so a replay is lossless. Each channel's topic is the Zenoh key
(``zenav/robot/scan``), its message encoding ``msgpack`` and its schema the message type's
msgspec JSON Schema, inlined (no ``$ref``), named ``zenav.<Type>``. A message's log time is when
it was received (wall clock, ns) and its publish time its own header stamp (the robot's or the
simulation's clock), or the log time for a message without one. Chunks are zstd-compressed and
small, so a recorder killed mid-run loses little: everything up to its last complete chunk
still reads (:mod:`zenav.replay.info`).
"""

from __future__ import annotations

import json
from pathlib import Path
from types import TracebackType
from typing import IO, TYPE_CHECKING

from mcap.well_known import SchemaEncoding
from mcap.writer import CompressionType, Writer

from zenav.messages import Message, json_schema
from zenav.messages.keys import robot_of, type_of

if TYPE_CHECKING:
    from zenav.replay.views import Views

PROFILE = "zenav"
"""The MCAP profile of a zenav recording."""
MESSAGE_ENCODING = "msgpack"
SCHEMA_PREFIX = "zenav."
CHUNK_BYTES = 256 * 1024
"""Chunk size: at 20 Hz of 720-beam scans, a killed recorder loses about two seconds."""


def schema_name(message_type: type[Message]) -> str:
    """The schema name a recording gives ``message_type``: ``zenav.LaserScan``."""
    return f"{SCHEMA_PREFIX}{message_type.__name__}"


class RecordingWriter:
    """Writes a zenav recording to ``output``: :meth:`write` each message's wire bytes under its
    key, then :meth:`close` (or use it as a context manager). With ``views``, each message's
    Foxglove views are written beside it (:mod:`zenav.replay.views`)."""

    def __init__(
        self, output: str | Path | IO[bytes], *, library: str = "zenav", views: bool = False
    ) -> None:
        self._file: IO[bytes] | None = None
        if isinstance(output, str | Path):
            self._file = open(output, "wb")  # noqa: SIM115 (closed in close())
            output = self._file
        self._writer = Writer(output, chunk_size=CHUNK_BYTES, compression=CompressionType.ZSTD)
        self._writer.start(profile=PROFILE, library=library)
        self._schemas: dict[type[Message], int] = {}
        self._channels: dict[str, int] = {}
        self._sequence: dict[int, int] = {}
        self._views: Views | None = None
        self._view_channels: dict[str, int] = {}
        self._view_schemas: dict[str, int] = {}
        self.views = views
        self.messages = 0
        self.bytes = 0

    def channel(self, key: str, message_type: type[Message] | None = None) -> int:
        """The channel id of ``key`` (registered on first use), whose messages are
        ``message_type`` (default: the type the key layout gives it)."""
        known = self._channels.get(key)
        if known is not None:
            return known
        cls = message_type or type_of(key)
        schema = self._schemas.get(cls)
        if schema is None:
            data = json.dumps(json_schema(cls), sort_keys=True).encode()
            schema = self._writer.register_schema(schema_name(cls), SchemaEncoding.JSONSchema, data)
            self._schemas[cls] = schema
        channel = self._writer.register_channel(
            key, MESSAGE_ENCODING, schema, metadata={"robot": robot_of(key)}
        )
        self._channels[key] = channel
        return channel

    def write(
        self, key: str, data: bytes, log_time_ns: int, publish_time_ns: int | None = None
    ) -> None:
        """Store ``data``, the wire bytes received on ``key`` at ``log_time_ns``."""
        channel = self.channel(key)
        sequence = self._sequence.get(channel, 0)
        self._sequence[channel] = sequence + 1
        publish = log_time_ns if publish_time_ns is None else publish_time_ns
        self._writer.add_message(channel, log_time_ns, data, publish, sequence)
        self.messages += 1
        self.bytes += len(data)
        if self.views:
            self._write_views(key, data, log_time_ns, publish)

    def _write_views(self, key: str, data: bytes, log_time_ns: int, publish: int) -> None:
        if self._views is None:
            from zenav.replay.views import Views

            self._views = Views(robot_of(key))
        for topic, view in self._views.of(key, data):
            channel = self._view_channels.get(topic)
            if channel is None:
                schema = type(view).get_schema()  # type: ignore[attr-defined]
                sid = self._view_schemas.get(schema.name)
                if sid is None:
                    sid = self._writer.register_schema(schema.name, schema.encoding, schema.data)
                    self._view_schemas[schema.name] = sid
                channel = self._writer.register_channel(topic, schema.encoding, sid)
                self._view_channels[topic] = channel
            self._writer.add_message(channel, log_time_ns, view.encode(), publish)  # type: ignore[attr-defined]

    def close(self) -> None:
        """Write the summary and close the file (if this writer opened it)."""
        self._writer.finish()
        if self._file is not None:
            self._file.close()

    def __enter__(self) -> RecordingWriter:
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        self.close()
