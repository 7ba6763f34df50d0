"""Push a recording's robot side through the live pipeline, in lockstep, and collect its answers.

A :class:`Player` plays the robot (and the map service) for the global-planner and local-apf
services: it answers the map queryable with the recorded map and publishes, instant by instant,
the recorded clock, ground truth, scan and odometry of the robot, as the lockstep sim bridge
does, then waits until local-apf has answered that instant (its cmd_vel stamped with it, or the
goal's end) before the next. The recorded goal is sent once the first instant is in. Each
recorded message is sent once: the instants a lockstep bridge publishes again while its clock
holds are skipped. The pipeline then runs on the recording's stamps alone, so two replays of one
file give the same answers, bit for bit. The recording is open loop: the robot's recorded motion
does not follow the new commands; what is compared is what the pipeline decides.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import zenoh

from zenav.messages import CmdVel, NavigationStatus, decode
from zenav.messages.keys import RobotKeys
from zenav.replay.recorder import Recorder
from zenav.replay.recording import RecordingWriter
from zenav.replay.robot_side import Recorded, ReplayError
from zenav.services.local_net import local_network

OUTPUTS = ("cmd_vel", "route", "status", "obstacles")
"""What the pipeline answers with."""
ANSWER_TIMEOUT_S = 10.0
"""Wall time an instant may take to be answered before the replay gives up."""


class Player:
    """Plays ``recorded`` into the pipeline on ``session``; :meth:`run` returns at the goal's end
    or the recording's."""

    def __init__(self, session: zenoh.Session, recorded: Recorded) -> None:
        self.session = session
        self.recorded = recorded
        self.keys = RobotKeys(recorded.robot)
        self.answered = 0
        self._lock = threading.Condition()
        self._commands: set[int] = set()
        self._ended: int | None = None
        self._declared: list[object] = []
        if recorded.map is not None:
            grid = recorded.map
            self._declared.append(session.declare_queryable(
                self.keys.map, lambda query: query.reply(self.keys.map, grid)
            ))  # fmt: skip
        self._declared.append(session.declare_subscriber(self.keys.cmd_vel, self._on_cmd_vel))
        self._declared.append(session.declare_subscriber(self.keys.status, self._on_status))

    def _on_cmd_vel(self, sample: zenoh.Sample) -> None:
        stamp = decode(sample.payload.to_bytes(), CmdVel).header.stamp
        with self._lock:
            self._commands.add(stamp)
            self._lock.notify_all()

    def _on_status(self, sample: zenoh.Sample) -> None:
        status = decode(sample.payload.to_bytes(), NavigationStatus)
        if status.state.terminal:
            with self._lock:
                self._ended = status.header.stamp
                self._lock.notify_all()

    def run(self, ready: Callable[[], bool], progress: Callable[[int, int], None]) -> int:
        """Play every instant; ``ready()`` says when local-apf has taken the first (the goal
        follows it), ``progress(done, total)`` is called per instant. The instants answered."""
        instants = self.recorded.instants
        for k, instant in enumerate(instants):
            for key, data in instant.messages:
                self.session.put(key, data)
            if k == 0:
                _wait(ready, "local-apf did not take the first instant")
                for goal in self.recorded.goals[:1]:
                    self.session.put(self.keys.goal, goal)
                if not self.recorded.goals:
                    raise ReplayError("the recording holds no goal; give one with --goal X Y")
            if not self._answer(instant.stamp):
                break
            self.answered += 1
            progress(k + 1, len(instants))
        for declared in self._declared:
            declared.undeclare()  # type: ignore[attr-defined]
        return self.answered

    def _answer(self, stamp: int) -> bool:
        """Wait for local-apf's answer to ``stamp``: True for a command, False at the goal's end."""
        with self._lock:
            answered = self._lock.wait_for(
                lambda: stamp in self._commands or self._ended is not None, ANSWER_TIMEOUT_S
            )
            if not answered:
                raise ReplayError(f"local-apf did not answer the instant at {stamp / 1e9:.3f} s "
                                  f"within {ANSWER_TIMEOUT_S:g} s")  # fmt: skip
            return stamp in self._commands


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
    recorded: Recorded, scenario: Path, answers: Path, progress: Callable[[int, int], None]
) -> ReplayRun:
    """Start a global-planner and a local-apf in lockstep on ``scenario`` (its robot and planner
    parameters), play ``recorded`` into them and write their answers to ``answers``. Raises
    :class:`ReplayError`, or the services' :class:`~zenav.services.local_net.NetworkError`."""
    flags = ["--scenario", str(scenario.resolve()), "--lockstep"]
    robot = recorded.robot
    with local_network(["global-planner", "local-apf"], flags, robot=robot) as net:
        keys = net.keys
        outputs = sorted(f"{keys.prefix}/{name}" for name in OUTPUTS)
        recorder = Recorder(net.session, RecordingWriter(answers), robot, outputs)
        started = time.perf_counter()
        answered = Player(net.session, recorded).run(
            lambda: (
                net.received("local-apf", keys.map, keys.odom)
                and net.received("global-planner", keys.map)
            ),
            progress,
        )
        wall_s = time.perf_counter() - started
        time.sleep(0.2)  # the last answers reach the recorder
        recorder.close()
    span_s = (recorded.instants[-1].stamp - recorded.instants[0].stamp) / 1e9
    return ReplayRun(len(recorded.instants), answered, span_s, wall_s)
