"""A zenav service's runtime: one Zenoh session, typed inputs served on one thread, health.

Zenoh delivers samples and queries on its own threads; a :class:`Node` only queues their bytes
there, and decodes and handles them in order on the thread that calls :meth:`Node.run`, so a
service's state is never touched by two threads and its handlers see inputs in arrival order.
Every input is decoded with the message types' validation: a payload that fails is dropped,
counted against its key in the service's health and logged (rate-limited); it never reaches a
handler and never stops the service. A service declares a liveliness token once it runs (every
input declared), publishes its :class:`~zenav.messages.Health` on
``zenav/<robot>/health/<service>`` every ``health_period_s`` (and answers a query there at once),
and stops cleanly on SIGINT or SIGTERM.
"""

from __future__ import annotations

import heapq
import itertools
import os
import queue
import signal
import threading
import time
import traceback
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib.metadata import version
from typing import Any, Generic, TypeVar

import zenoh

from zenav.messages import (
    Header,
    Health,
    KeyCounters,
    LoopTiming,
    Message,
    MessageError,
    decode,
    encode,
)
from zenav.messages.keys import RobotKeys
from zenav.services.log import Log
from zenav.services.supervisor import SUPERVISOR_ENV
from zenav.services.transport import ZenohSettings, open_session

T = TypeVar("T", bound=Message)

PARENT_CHECK_S = 1.0
"""How often (wall time) a supervised service checks that its supervisor is still there."""
TIMINGS = 1000
"""Handler durations kept for the health's percentiles (of the loop, and of each key)."""
_VERSIONS = (version("zenav"), version("eclipse-zenoh"))


@dataclass
class _Counters:
    received: int = 0
    rejected: int = 0
    published: int = 0
    last_reject: str = ""
    timings: deque[float] = field(default_factory=lambda: deque(maxlen=TIMINGS))
    """The handler's durations (s) on this key, the newest ``TIMINGS``."""


def _percentiles(timings: deque[float]) -> tuple[float, float]:
    """(median, 99th percentile) of ``timings`` (s) in ms; zeros when there are none."""
    ordered = sorted(timings)

    def percentile(q: float) -> float:
        return 1e3 * ordered[min(int(q * len(ordered)), len(ordered) - 1)] if ordered else 0.0

    return percentile(0.5), percentile(0.99)


@dataclass
class _Input(Generic[T]):
    key: str
    type: type[T] | None  # None: an empty payload (a query without one)
    handler: Callable[[T | None], Any]
    query: bool = False
    deadline_s: float | None = None
    decoder: Callable[[bytes], Any] | None = None  # instead of zenav's codec (foreign payloads)


@dataclass(order=True)
class _Timer:
    due: float
    order: int
    period_s: float = field(compare=False)
    action: Callable[[], None] = field(compare=False)


class Publisher(Generic[T]):
    """A typed publisher on one key: :meth:`put` encodes and counts."""

    def __init__(self, node: Node, key: str, *, express: bool = False) -> None:
        self.key = key
        self._counters = node.counters(key)
        self._publisher = node.session.declare_publisher(
            key, congestion_control=zenoh.CongestionControl.BLOCK, express=express
        )

    def put(self, message: T) -> None:
        self._publisher.put(encode(message))
        self._counters.published += 1


class Node:
    """One service process: its Zenoh session, inputs, timers, health and lifecycle."""

    def __init__(
        self,
        service: str,
        robot: str,
        settings: ZenohSettings,
        *,
        health_period_s: float = 1.0,
        log: Log | None = None,
    ) -> None:
        self.service = service
        self.robot = robot
        self.keys = RobotKeys(robot)
        self.log = log or Log(service, robot)
        self.session = open_session(settings, service)
        self._inbox: queue.SimpleQueue[tuple[int, str, bytes, zenoh.Query | None] | None] = (
            queue.SimpleQueue()
        )
        self._inputs: list[_Input[Any]] = []
        self._declared: list[Any] = []
        self._closers: list[Callable[[], None]] = []
        self._counters: dict[str, _Counters] = {}
        self._timers: list[_Timer] = []
        self._order = itertools.count()
        self._timings: deque[float] = deque(maxlen=TIMINGS)
        self._missed = 0
        self._errors = 0
        self._started = time.monotonic()
        self._stop = threading.Event()
        self._closing = threading.Lock()
        self.state = "ok"
        self.stamp_ns = 0
        """The newest message stamp the service has acted on (health reports carry it)."""
        self._health_key = health_key = self.keys.health(service)
        self._health = Publisher[Health](self, health_key)
        self.serve(health_key, None, lambda _: self.health())
        self.every(health_period_s, lambda: self._health.put(self.health()))
        supervisor = os.environ.get(SUPERVISOR_ENV)
        if supervisor:
            self.every(PARENT_CHECK_S, lambda: self._check_supervisor(int(supervisor)))

    # ----------------------------------------------------------------- declaring

    def counters(self, key: str) -> _Counters:
        """The counters of ``key`` (created on first use)."""
        counters = self._counters.get(key)
        if counters is None:
            counters = self._counters[key] = _Counters()
        return counters

    def subscribe(
        self,
        key: str,
        message_type: type[T],
        handler: Callable[[T], Any],
        *,
        deadline_s: float | None = None,
    ) -> None:
        """Call ``handler`` with each valid ``message_type`` sample on ``key`` (a key expression);
        a handler that takes longer than ``deadline_s`` counts as a missed deadline."""
        self._declared.append(
            self.session.declare_subscriber(
                key, self._enqueue(self._add(key, message_type, handler, False, deadline_s))
            )
        )

    def serve(
        self,
        key: str,
        request_type: type[T] | None,
        handler: Callable[[Any], Message],
    ) -> None:
        """Answer queries on ``key`` whose payload is a valid ``request_type`` (None: any
        payload, the handler gets None) with the message ``handler`` returns; an invalid request
        gets an error reply naming the reason."""
        index = self._add(key, request_type, handler, True, None)
        self._declared.append(self.session.declare_queryable(key, self._enqueue(index)))

    def publisher(self, key: str, message_type: type[T], *, express: bool = False) -> Publisher[T]:
        """A typed publisher on ``key``."""
        del message_type  # the type parameter documents what the key carries
        return Publisher[T](self, key, express=express)

    def querier(
        self, key: str, reply_type: type[T], handler: Callable[[T], Any], *, timeout_s: float = 2.0
    ) -> Callable[[Message | None], None]:
        """A function that queries ``key`` (with a message as payload, or none) without waiting;
        each valid reply of ``reply_type`` reaches ``handler`` on the service's thread, counted
        and validated as a subscription's samples are."""
        index = self._add(key, reply_type, handler, False, None)
        enqueue = self._enqueue(index)

        def on_reply(reply: zenoh.Reply) -> None:
            if reply.ok is not None:
                enqueue(reply.ok)

        def ask(payload: Message | None = None) -> None:
            data = None if payload is None else encode(payload)
            self.session.get(key, on_reply, payload=data, timeout=timeout_s)

        return ask

    def listener(
        self, key: str, decoder: Callable[[bytes], Any], handler: Callable[[Any], Any]
    ) -> Callable[[zenoh.Sample], None]:
        """A sample callback for a declaration of the caller's own (on another session, an
        advanced subscriber...): each payload, decoded by ``decoder`` (which raises
        :class:`MessageError` on bad input), reaches ``handler`` on the service's thread,
        counted against ``key`` as a subscription's samples are."""
        return self._enqueue(self._add(key, None, handler, False, None, decoder))

    def on_close(self, action: Callable[[], None]) -> None:
        """Run ``action`` when the node closes, before its own session (the caller's
        declarations and sessions), the latest first."""
        self._closers.append(action)

    def every(self, period_s: float, action: Callable[[], None]) -> None:
        """Run ``action`` on the service's thread every ``period_s`` of wall-clock time (health,
        staleness checks: never a planning decision)."""
        timer = _Timer(time.monotonic() + period_s, next(self._order), period_s, action)
        heapq.heappush(self._timers, timer)

    def _add(
        self,
        key: str,
        message_type: type[Any] | None,
        handler: Callable[[Any], Any],
        query: bool,
        deadline_s: float | None,
        decoder: Callable[[bytes], Any] | None = None,
    ) -> int:
        self._inputs.append(_Input(key, message_type, handler, query, deadline_s, decoder))
        return len(self._inputs) - 1

    def _enqueue(self, index: int) -> Callable[[Any], None]:
        """The callback that queues input ``index``'s samples (or queries): on a Zenoh thread,
        holding the GIL the service's thread waits for, so it does no more than it must."""
        put, spec = self._inbox.put, self._inputs[index]
        exact = None if "*" in spec.key else spec.key  # the key of every sample, if no wildcard

        def on_query(query: zenoh.Query) -> None:
            payload = query.payload.to_bytes() if query.payload is not None else b""
            put((index, exact or str(query.key_expr), payload, query))

        def on_sample(sample: zenoh.Sample) -> None:
            put((index, exact or str(sample.key_expr), sample.payload.to_bytes(), None))

        return on_query if spec.query else on_sample

    # ----------------------------------------------------------------- running

    def run(self) -> int:
        """Serve inputs and timers until :meth:`stop`, SIGINT or SIGTERM; 0 on a clean stop."""
        if threading.current_thread() is threading.main_thread():
            for signum in (signal.SIGINT, signal.SIGTERM):
                signal.signal(signum, lambda *_: self.stop())
        # Alive only now: every input is declared, so what a peer sends on seeing it arrives.
        self._declared.append(self.session.liveliness().declare_token(self._health_key))
        self.log.info("started", pid=os.getpid())
        try:
            while not self._stop.is_set():
                self._run_timers()
                wait = self._timers[0].due - time.monotonic() if self._timers else None
                try:
                    item = self._inbox.get(timeout=max(wait, 0.0) if wait is not None else None)
                except queue.Empty:
                    continue
                if item is not None:
                    self._dispatch(*item)
        finally:
            self.close()
        return 0

    def spin_once(self, timeout_s: float) -> bool:
        """Handle one queued input, waiting up to ``timeout_s``; whether there was one (for
        services that wait on an answer inside a handler, e.g. lockstep replanning)."""
        try:
            item = self._inbox.get(timeout=timeout_s)
        except queue.Empty:
            return False
        if item is None:
            return False
        self._dispatch(*item)
        return True

    def _check_supervisor(self, pid: int) -> None:
        """Stop when the supervisor that started this service is gone (this process was
        handed to another parent)."""
        if os.getppid() != pid:
            self.log.warning("supervisor_gone", supervisor=pid)
            self.stop()

    def stop(self) -> None:
        """Ask :meth:`run` to return (safe from any thread and from a signal handler)."""
        self._stop.set()
        self._inbox.put(None)

    @property
    def stopping(self) -> bool:
        return self._stop.is_set()

    def close(self) -> None:
        """Undeclare everything and close the session (the liveliness token goes with it);
        safe to call more than once and from another thread than :meth:`run`'s."""
        with self._closing:
            if self.session.is_closed():
                return
            self._close()

    def _close(self) -> None:
        self.state = "stopped"
        for action in reversed(self._closers):
            action()
        self._closers.clear()
        for entity in reversed(self._declared):
            entity.undeclare()
        self._declared.clear()
        self.session.close()
        self.log.info("stopped")

    def _run_timers(self) -> None:
        now = time.monotonic()
        while self._timers and self._timers[0].due <= now:
            timer = heapq.heappop(self._timers)
            self._guarded("timer", timer.action)
            timer.due = max(timer.due + timer.period_s, now)
            heapq.heappush(self._timers, timer)

    def _dispatch(self, index: int, key: str, payload: bytes, query: zenoh.Query | None) -> None:
        try:
            self._handle(self._inputs[index], key, payload, query)
        finally:
            if query is not None:
                query.drop()  # the final reply: the querier need not wait for its timeout

    def _handle(
        self, spec: _Input[Any], key: str, payload: bytes, query: zenoh.Query | None
    ) -> None:
        counters = self.counters(spec.key)
        counters.received += 1
        try:
            if spec.decoder is not None:
                message = spec.decoder(payload)
            else:
                message = None if spec.type is None else decode(payload, spec.type)
        except MessageError as error:
            counters.rejected += 1
            counters.last_reject = error.reason
            self.log.limited("warning", "rejected", per=spec.key, key=key, reason=error.reason)
            if query is not None:
                query.reply_err(error.reason.encode())
            return
        tick = time.perf_counter()
        answer = self._guarded(spec.key, lambda: spec.handler(message))
        if query is not None:
            if answer is None:
                query.reply_err(b"the service failed to answer; see its log")
            else:
                # Its own key, so replies to a wildcard query stay apart; a queryable shared by
                # robots (``zenav/*/plan``) answers on the key asked, the robot's own.
                query.reply(key if "*" in spec.key else spec.key, encode(answer))
                counters.published += 1
        elapsed = time.perf_counter() - tick
        self._timings.append(elapsed)
        counters.timings.append(elapsed)
        if spec.deadline_s is not None and elapsed > spec.deadline_s:
            self._missed += 1

    def _guarded(self, where: str, action: Callable[[], Any]) -> Any:
        """``action()``; an exception is a bug in the service: logged with its traceback and
        counted, and the service carries on with its next input."""
        try:
            return action()
        except Exception as error:
            self._errors += 1
            self.log.limited(
                "error", "handler_failed", where, where=where, error=repr(error),
                traceback=traceback.format_exc(),
            )  # fmt: skip
            return None

    # ----------------------------------------------------------------- health

    def health(self) -> Health:
        """The service's health now."""
        p50, p99 = _percentiles(self._timings)
        keys = {}
        for key, c in sorted(self._counters.items()):
            key_p50, key_p99 = _percentiles(c.timings)
            keys[key] = KeyCounters(
                received=c.received,
                rejected=c.rejected,
                published=c.published,
                last_reject_reason=c.last_reject,
                p50_ms=key_p50,
                p99_ms=key_p99,
            )
        return Health(
            header=Header(stamp=self.stamp_ns),
            service=self.service,
            robot=self.robot,
            pid=os.getpid(),
            zenav_version=_VERSIONS[0],
            zenoh_version=_VERSIONS[1],
            uptime_s=time.monotonic() - self._started,
            state=self.state if not self._errors else "degraded",
            keys=keys,
            loop=LoopTiming(p50_ms=p50, p99_ms=p99, missed_deadlines=self._missed),
        )
