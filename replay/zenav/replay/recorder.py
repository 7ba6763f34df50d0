"""Record a robot's keys from a Zenoh session into a zenav recording.

A :class:`Recorder` subscribes to the robot's topics and health (or the key expressions given),
asks the map queryable (every ``MAP_RETRY_S`` until the map service answers) so the map is
in the file, and writes each sample's bytes, unchanged,
as it arrives (:class:`~zenav.replay.recording.RecordingWriter`): log time the wall clock at
arrival, publish time the message's own stamp. Samples on keys outside the zenav layout are
counted and skipped.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Sequence

import msgspec
import zenoh

from zenav.messages.keys import TOPICS, RobotKeys
from zenav.replay.recording import RecordingWriter

MAP_TIMEOUT_S = 2.0
MAP_RETRY_S = 1.0


class _Stamp(msgspec.Struct):
    stamp: int | None = None


class _Stamped(msgspec.Struct):
    """Any zenav message, read for its stamp alone (its header's, or its own for the clock)."""

    header: _Stamp | None = None
    stamp: int | None = None


_stamps = msgspec.msgpack.Decoder(_Stamped)


def stamp_of(data: bytes) -> int | None:
    """The stamp (ns) of the zenav message in ``data``; None if it has none or is no message."""
    try:
        read = _stamps.decode(data)
    except msgspec.DecodeError:
        return None
    if read.header is not None and isinstance(read.header.stamp, int):
        return read.header.stamp
    return read.stamp if isinstance(read.stamp, int) else None


def default_keys(robot: str) -> list[str]:
    """What ``zenav record`` takes by default: every topic of ``robot`` and its health."""
    keys = RobotKeys(robot)
    return [f"{keys.prefix}/{name}" for name in TOPICS] + [keys.any_health]


class Recorder:
    """Writes what ``session`` receives on ``keys`` (and ``robot``'s map) to ``writer``."""

    def __init__(
        self,
        session: zenoh.Session,
        writer: RecordingWriter,
        robot: str,
        keys: Sequence[str] | None = None,
    ) -> None:
        self.writer = writer
        self.skipped = 0
        self._lock = threading.Lock()
        self._closed = False
        self._subscribers = [
            session.declare_subscriber(key, self._take) for key in (keys or default_keys(robot))
        ]
        self._map_key = RobotKeys(robot).map
        self._has_map = threading.Event()
        if keys is None:
            self._subscribers.append(session.declare_subscriber(self._map_key, self._take_map))
            threading.Thread(target=self._ask_map, args=(session,), daemon=True).start()

    def _ask_map(self, session: zenoh.Session) -> None:
        while not self._has_map.is_set() and not self._closed:
            try:
                replies = list(session.get(self._map_key, timeout=MAP_TIMEOUT_S))
            except zenoh.ZError:  # the session closed meanwhile
                return
            for reply in replies:
                if reply.ok is not None:
                    self._take_map(reply.ok)
            self._has_map.wait(MAP_RETRY_S)

    def _take_map(self, sample: zenoh.Sample) -> None:
        self._has_map.set()
        self._take(sample)

    def _take(self, sample: zenoh.Sample) -> None:
        data = sample.payload.to_bytes()
        arrived = time.time_ns()
        with self._lock:
            if self._closed:
                return
            try:
                self.writer.write(str(sample.key_expr), data, arrived, stamp_of(data))
            except ValueError:  # a key outside the layout: no type to give its channel
                self.skipped += 1

    def close(self) -> None:
        """Stop subscribing and finish the file."""
        for subscriber in self._subscribers:
            subscriber.undeclare()
        with self._lock:
            self._closed = True
            self._has_map.set()
            self.writer.close()
