"""Structured logs: one JSON object per line on stderr, rate-limited per event.

A service that receives a thousand malformed payloads a second must not write a thousand lines:
each event (e.g. ``rejected`` on one key) is written at most once per ``interval_s``, and the next
line it writes says how many were suppressed in between. Wall-clock time here only paces the log;
it never decides anything a planner does.
"""

from __future__ import annotations

import sys
import time
from typing import Any, TextIO

import msgspec

_encoder = msgspec.json.Encoder()


class Log:
    """A service's logger: ``info``/``warning``/``error`` write ``{"ts", "level", "service",
    "robot", "event", ...fields}``; ``limited`` is the rate-limited form."""

    def __init__(
        self,
        service: str,
        robot: str,
        *,
        interval_s: float = 5.0,
        stream: TextIO | None = None,
    ) -> None:
        self.service = service
        self.robot = robot
        self.interval_s = interval_s
        self._stream = stream
        self._last: dict[str, float] = {}
        self._suppressed: dict[str, int] = {}

    def _write(self, level: str, event: str, fields: dict[str, Any]) -> None:
        record = {
            "ts": round(time.time(), 6),
            "level": level,
            "service": self.service,
            "robot": self.robot,
            "event": event,
            **fields,
        }
        stream = self._stream or sys.stderr
        stream.write(_encoder.encode(record).decode() + "\n")
        stream.flush()

    def info(self, event: str, **fields: Any) -> None:
        self._write("info", event, fields)

    def warning(self, event: str, **fields: Any) -> None:
        self._write("warning", event, fields)

    def error(self, event: str, **fields: Any) -> None:
        self._write("error", event, fields)

    def limited(self, level: str, event: str, per: str = "", **fields: Any) -> bool:
        """Write ``event`` unless one for the same ``per`` (e.g. a key) was written within
        ``interval_s``; whether it was written."""
        name = f"{event}\0{per}"
        now = time.monotonic()
        last = self._last.get(name)
        if last is not None and now - last < self.interval_s:
            self._suppressed[name] = self._suppressed.get(name, 0) + 1
            return False
        self._last[name] = now
        suppressed = self._suppressed.pop(name, 0)
        if suppressed:
            fields["suppressed"] = suppressed
        self._write(level, event, fields)
        return True
