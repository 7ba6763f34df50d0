"""Listen to a robot's keys on a Zenoh session: record them, or hand them to a live view.

A :class:`KeyListener` subscribes to the robot's topics and health (or the key expressions
given) and asks the map queryable every ``MAP_RETRY_S`` until the map service answers, so the map
is heard too; samples on keys outside the zenav layout are counted and skipped. A
:class:`Recorder` writes each sample's bytes, unchanged, as it arrives
(:class:`~zenav.replay.recording.RecordingWriter`): log time the wall clock at arrival, publish
time the message's own stamp.
"""

from __future__ import annotations

import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence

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


UNRECORDED = ("step",)
"""Topics left out by default: the lockstep step repeats the clock, ground truth and odometry
recorded beside it."""


def default_keys(robot: str) -> list[str]:
    """What ``zenav record`` takes by default: every topic of ``robot`` (but ``UNRECORDED``) and
    its health."""
    keys = RobotKeys(robot)
    topics = [f"{keys.prefix}/{name}" for name in TOPICS if name not in UNRECORDED]
    return [*topics, keys.any_health]


class KeyListener(ABC):
    """Hands what ``session`` receives on ``keys`` (and ``robot``'s map, asked for until the map
    service answers, when ``keys`` is the default) to :meth:`take`, one message at a time."""

    def __init__(self, session: zenoh.Session, robot: str, keys: Sequence[str] | None) -> None:
        self.skipped = 0
        self._lock = threading.Lock()
        self._closed = False
        self._subscribers = [
            session.declare_subscriber(key, self._on) for key in (keys or default_keys(robot))
        ]
        self._map_key = RobotKeys(robot).map
        self._has_map = threading.Event()
        if keys is None:
            self._subscribers.append(session.declare_subscriber(self._map_key, self._take_map))
            threading.Thread(target=self._ask_map, args=(session,), daemon=True).start()

    @abstractmethod
    def take(self, key: str, data: bytes, arrived_ns: int) -> None:
        """Use one message (under the listener's lock; a ValueError counts it as skipped)."""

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
        self._on(sample)

    def _on(self, sample: zenoh.Sample) -> None:
        data = sample.payload.to_bytes()
        arrived = time.time_ns()
        with self._lock:
            if self._closed:
                return
            try:
                self.take(str(sample.key_expr), data, arrived)
            except ValueError:  # a key outside the layout: no type for it
                self.skipped += 1

    def close(self) -> None:
        """Stop listening; :meth:`take` is not called again."""
        for subscriber in self._subscribers:
            subscriber.undeclare()
        with self._lock:
            self._closed = True
            self._has_map.set()


class Recorder(KeyListener):
    """Writes what the listener hears to ``writer``, wire bytes unchanged."""

    def __init__(
        self,
        session: zenoh.Session,
        writer: RecordingWriter,
        robot: str,
        keys: Sequence[str] | None = None,
    ) -> None:
        self.writer = writer
        self._newest: dict[str, int] = {}
        self._written = threading.Condition()
        super().__init__(session, robot, keys)

    def take(self, key: str, data: bytes, arrived_ns: int) -> None:
        stamp = stamp_of(data)
        self.writer.write(key, data, arrived_ns, stamp)
        if stamp is not None:
            with self._written:
                self._newest[key] = max(stamp, self._newest.get(key, stamp))
                self._written.notify_all()

    def wait_written(self, stamps: Mapping[str, int], timeout_s: float) -> bool:
        """Wait (at most ``timeout_s``) until a message stamped ``stamps[key]`` or later has been
        written on each key: a subscriber of the same session may hear a message a moment after
        another did, so a run's last messages are waited for before the file is closed."""

        def written() -> bool:
            return all(self._newest.get(key, -1) >= stamp for key, stamp in stamps.items())

        with self._written:
            return self._written.wait_for(written, timeout_s)

    def close(self) -> None:
        """Stop listening and finish the file."""
        super().close()
        self.writer.close()
