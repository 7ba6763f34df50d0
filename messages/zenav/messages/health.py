"""A service's health report: who it is, what it has received, rejected and published, and how
its loop keeps time. Services fill it; monitors and tests read it."""

from __future__ import annotations

import msgspec

from zenav.messages.common import Header, Message, NonNegFloat, NonNegInt, require_finite


class KeyCounters(msgspec.Struct, frozen=True, kw_only=True):
    """Messages on one key: received, rejected (failed decoding or validation, with the last
    reason) and published, and the time its handler took per message (median and 99th
    percentile, ms, over the latest ones; 0 for a key nothing is handled on), so that one input's
    work, e.g. a controller's cycle on odometry, reads apart from the service's other inputs."""

    received: NonNegInt = 0
    rejected: NonNegInt = 0
    published: NonNegInt = 0
    last_reject_reason: str = ""
    p50_ms: NonNegFloat = 0.0
    p99_ms: NonNegFloat = 0.0

    def __post_init__(self) -> None:
        require_finite(self, "p50_ms", "p99_ms")


class LoopTiming(msgspec.Struct, frozen=True, kw_only=True):
    """Time per cycle of a service's main loop: median and 99th percentile (ms), and the cycles
    that overran their deadline."""

    p50_ms: NonNegFloat = 0.0
    p99_ms: NonNegFloat = 0.0
    missed_deadlines: NonNegInt = 0

    def __post_init__(self) -> None:
        require_finite(self, "p50_ms", "p99_ms")


class Health(Message, frozen=True, kw_only=True):
    """Service ``service`` of robot ``robot`` (process ``pid``): versions, uptime (s), counters
    per key expression, loop timing and a state (e.g. "starting", "ok", "degraded")."""

    header: Header
    service: str
    robot: str
    pid: NonNegInt
    zenav_version: str
    zenoh_version: str
    uptime_s: NonNegFloat
    keys: dict[str, KeyCounters] = msgspec.field(default_factory=dict)
    loop: LoopTiming = LoopTiming()
    state: str = "ok"

    def __post_init__(self) -> None:
        require_finite(self, "uptime_s")
