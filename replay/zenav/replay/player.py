"""Push a recording's robot side through the live pipeline and collect its answers.

A :class:`Player` plays the robot (and the map service) for the global-planner and local-apf
services: it answers the map queryable with the recorded map and publishes, instant by instant, the
recorded clock, ground truth, scan and odometry as the sim bridge does (in lockstep, the scan and
the instant's :class:`~zenav.messages.Step`, which is what local-apf takes there). The recorded goal
is sent once local-apf has the first instant. Each recorded message is sent once: the instants a
lockstep bridge publishes again while its clock holds are skipped. The recording is open loop: the
robot's recorded motion does not follow the new commands; what is compared is what the pipeline
decides.

Two timings (:class:`Timing`):

- lockstep: the services run on the recording's stamps alone, and each instant counts once
  local-apf has answered it (its cmd_vel stamped with it, or the goal's end). Local-apf answers
  every instant from that instant's own stamp and odometry, so up to ``WINDOW`` instants may be
  in flight at once and two replays of one file still give the same answers, bit for bit.
- rate: the services run live, and the instants go out at their recorded pace times ``rate``
  (as a robot would send them): what comes back depends on the machine, as on a robot.

Answers stamped after the goal's end (local-apf perceives the instants still in flight) are
not kept, so the answers are the same whatever the window.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import zenoh

from zenav.messages import CmdVel, NavigationStatus, NavState, decode
from zenav.messages.keys import RobotKeys
from zenav.replay.recorder import KeyListener, stamp_of
from zenav.replay.recording import RecordingWriter
from zenav.replay.robot_side import Instant, Recorded, ReplayError, lockstep_instants
from zenav.services.local_net import local_network
from zenav.services.robot_inputs import odometry_key

OUTPUTS = ("cmd_vel", "route", "status", "obstacles")
"""What the pipeline answers with."""
ANSWER_TIMEOUT_S = 10.0
"""Wall time an instant may take to be answered before the replay gives up."""
PLAN_TIMEOUT_S = 120.0
"""...and while local-apf says its goal is planning: in lockstep the first plan on a building's
map waits for the planner's landmarks, 12 s on a whole CARMEN log's map under load."""
SETTLE_S = 0.2
"""The answers are written once none has come for this long (wall time) after the barrier."""
WINDOW = 32
"""Lockstep: instants in flight at once (local-apf keeps the inputs of 100)."""


@dataclass(frozen=True)
class Timing:
    """How the instants go out: in ``lockstep`` (``rate`` None) or at ``rate`` times their
    recorded pace."""

    rate: float | None = None

    def service_flags(self) -> list[str]:
        """The ``zenav run`` flags of the services for this timing."""
        return ["--lockstep"] if self.rate is None else ["--speed", repr(self.rate)]


class AnswerLog(KeyListener):
    """What the pipeline answers on ``keys``, kept until the replay knows where the goal ended;
    each answer is also handed to ``heard`` (key, bytes), as it comes."""

    def __init__(
        self,
        session: zenoh.Session,
        robot: str,
        keys: Sequence[str],
        heard: Callable[[str, bytes], None],
    ) -> None:
        self.answers: list[tuple[str, bytes, int, int | None]] = []
        self._last = time.monotonic()
        self._heard = heard
        super().__init__(session, robot, keys)

    def take(self, key: str, data: bytes, arrived_ns: int) -> None:
        self.answers.append((key, data, arrived_ns, stamp_of(data)))
        self._last = time.monotonic()
        self._heard(key, data)

    def write(self, path: Path, until: int | None) -> None:
        """Write the answers stamped at or before ``until`` (None: all) to ``path``, once none
        has come for ``SETTLE_S``: Zenoh may hand the last samples over on another thread than
        the barrier's reply, a moment after it."""
        deadline = time.monotonic() + ANSWER_TIMEOUT_S
        while time.monotonic() - self._last < SETTLE_S and time.monotonic() < deadline:
            time.sleep(SETTLE_S / 4)
        self.close()
        with RecordingWriter(path) as writer:
            for key, data, arrived, stamp in self.answers:
                if until is None or stamp is None or stamp <= until:
                    writer.write(key, data, arrived, stamp)


class Player:
    """Plays ``recorded`` into the pipeline on ``session`` with ``timing``; :meth:`run` returns
    at the goal's end or the recording's. :attr:`answers` holds what the pipeline answered (one
    subscription a key serves both: one Python thread's wake-up a sample, not two)."""

    def __init__(self, session: zenoh.Session, recorded: Recorded, timing: Timing) -> None:
        self.session = session
        self.recorded = recorded
        self.timing = timing
        self.keys = RobotKeys(recorded.robot)
        self.instants = (
            recorded.instants if timing.rate is not None
            else lockstep_instants(self.keys, recorded.instants)
        )  # fmt: skip
        self.answered = 0
        self.ended: int | None = None  # the stamp of the goal's end
        self._planning = False  # whether the goal's latest status says planning
        self._lock = threading.Condition()
        self._commands: set[int] = set()
        self._declared: list[object] = []
        self._publishers: dict[str, zenoh.Publisher] = {}
        if recorded.map is not None:
            grid = recorded.map
            self._declared.append(session.declare_queryable(
                self.keys.map, lambda query: query.reply(self.keys.map, grid)
            ))  # fmt: skip
            session.put(self.keys.map, grid)  # as a map service does: no wait for a retry
        outputs = sorted(f"{self.keys.prefix}/{name}" for name in OUTPUTS)
        self.answers = AnswerLog(session, recorded.robot, outputs, self._heard)

    def _heard(self, key: str, data: bytes) -> None:
        if key == self.keys.cmd_vel:
            stamp = decode(data, CmdVel).header.stamp
            with self._lock:
                self._commands.add(stamp)
                self._lock.notify_all()
        elif key == self.keys.status:
            status = decode(data, NavigationStatus)
            with self._lock:
                self._planning = status.state is NavState.PLANNING
                if status.state.terminal:
                    self.ended = status.header.stamp if self.ended is None else self.ended
                    self._lock.notify_all()

    def _send(self, instant: Instant) -> None:
        for key, data in instant.messages:
            publisher = self._publishers.get(key)
            if publisher is None:  # blocking: a busy pipeline slows the replay, loses nothing
                publisher = self.session.declare_publisher(
                    key, congestion_control=zenoh.CongestionControl.BLOCK
                )
                self._publishers[key] = publisher
            publisher.put(data)

    def run(self, ready: Callable[[], bool], progress: Callable[[int, int], None]) -> int:
        """Play every instant; ``ready()`` says when local-apf has taken the first (the goal
        follows it), ``progress(done, total)`` is called per instant. The instants answered
        (lockstep) or sent (rate) before the goal's end."""
        instants = self.instants
        if not self.recorded.goals:
            raise ReplayError("the recording holds no goal; give one with --goal X Y")
        self._send(instants[0])
        _wait(ready, "local-apf did not take the first instant")
        self.session.put(self.keys.goal, self.recorded.goals[0])
        try:
            if self.timing.rate is None:
                self._lockstep(instants, progress)
            else:
                self._paced(instants, self.timing.rate, progress)
        finally:
            self._barrier()
            for declared in [*self._declared, *self._publishers.values()]:
                declared.undeclare()  # type: ignore[attr-defined]
        return self.answered

    def _lockstep(self, instants: list[Instant], progress: Callable[[int, int], None]) -> None:
        """Keep up to ``WINDOW`` instants in flight (one until the goal has started on the
        first), counting each once answered."""
        sent = 1
        while self.answered < len(instants):
            window = WINDOW if self.answered else 1
            while sent < len(instants) and sent - self.answered < window:
                self._send(instants[sent])
                sent += 1
            if not self._answer(instants[self.answered].stamp):
                return
            self.answered += 1
            progress(self.answered, len(instants))

    def _paced(
        self, instants: list[Instant], rate: float, progress: Callable[[int, int], None]
    ) -> None:
        """Send each instant at its recorded time after the first, divided by ``rate``."""
        started, first = time.perf_counter(), instants[0].stamp
        for k, instant in enumerate(instants):
            if k:
                delay = started + (instant.stamp - first) / 1e9 / rate - time.perf_counter()
                if delay > 0.0:
                    time.sleep(delay)
                self._send(instant)
            with self._lock:
                if self.ended is not None:
                    return
            self.answered = k + 1
            progress(k + 1, len(instants))

    def _answer(self, stamp: int) -> bool:
        """Wait for local-apf's answer to ``stamp``: True for a command, False at the goal's end."""
        started = time.monotonic()
        with self._lock:
            while not self._lock.wait_for(
                lambda: stamp in self._commands or (self.ended is not None and self.ended <= stamp),
                ANSWER_TIMEOUT_S,
            ):
                if not self._planning or time.monotonic() - started >= PLAN_TIMEOUT_S:
                    waited = PLAN_TIMEOUT_S if self._planning else ANSWER_TIMEOUT_S
                    raise ReplayError(
                        f"local-apf did not answer the instant at {stamp / 1e9:.3f} s within "
                        f"{waited:g} s{' (planning)' if self._planning else ''}; replay less of "
                        "the file (--start, --end) or on a smaller map (--map)"
                    )
            return stamp in self._commands

    def _barrier(self) -> None:
        """Wait until local-apf has taken everything sent: it answers a status query after the
        inputs queued before it, and its answers travel ahead of the reply."""
        for _ in self.session.get(self.keys.status, timeout=ANSWER_TIMEOUT_S):
            pass


def _wait(check: Callable[[], bool], what: str, timeout_s: float = ANSWER_TIMEOUT_S) -> None:
    deadline = time.monotonic() + timeout_s
    while not check():
        if time.monotonic() >= deadline:
            raise ReplayError(f"{what} within {timeout_s:g} s")
        time.sleep(0.05)


@dataclass(frozen=True)
class ReplayRun:
    """What a replay did: the instants played and answered, and in how much wall time."""

    instants: int
    answered: int
    recorded_s: float
    wall_s: float

    @property
    def speedup(self) -> float | None:
        """Recorded seconds per wall second of the instants (start-up not counted)."""
        return self.recorded_s / self.wall_s if self.wall_s > 0.0 else None


def replay_through_services(
    recorded: Recorded,
    answers: Path,
    progress: Callable[[int, int], None],
    *,
    scenario: Path | None = None,
    config: Path | None = None,
    timing: Timing = Timing(),
) -> ReplayRun:
    """Start a global-planner and a local-apf with ``timing`` (on ``scenario``'s robot and
    planner parameters, and ``config``'s services config, where given), play ``recorded`` into
    them and write their answers to ``answers``. Raises :class:`ReplayError`, or the services'
    :class:`~zenav.services.local_net.NetworkError`."""
    flags = timing.service_flags()
    for flag, path in (("--scenario", scenario), ("--config", config)):
        if path is not None:
            flags += [flag, str(path.resolve())]
    robot = recorded.robot
    with local_network(["global-planner", "local-apf"], flags, robot=robot) as net:
        keys = net.keys
        player = Player(net.session, recorded, timing)
        started = time.perf_counter()
        answered = player.run(
            lambda: (
                net.received("local-apf", keys.map, odometry_key(keys, timing.rate is None))
                and net.received("global-planner", keys.map)
            ),
            progress,
        )
        wall_s = time.perf_counter() - started
        player.answers.write(answers, player.ended)
    played = recorded.instants[: max(answered, 1)]
    span_s = (played[-1].stamp - played[0].stamp) / 1e9
    return ReplayRun(len(recorded.instants), answered, span_s, wall_s)
