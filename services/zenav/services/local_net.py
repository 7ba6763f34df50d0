"""A private zenav network for benchmarks: a rendezvous on a free loopback port, services as
``zenav run`` processes, all of it gone when the block ends.

A benchmark measures services as they run for real: each in its own process, over Zenoh on
loopback, multicast off. :func:`local_network` listens on a free loopback endpoint (as ``zenav
up`` does), starts the services under a :class:`~zenav.services.supervisor.Supervisor` on a
thread of its own, waits (bounded) for every one's liveliness token and yields a
:class:`LocalNetwork`. On leaving the block, normally, on an error or on SIGINT/SIGTERM, every
service gets SIGTERM and, if still there after the supervisor's stop timeout, SIGKILL; nothing is
left behind. A service that exits during the block is an error (a benchmark of a crashed service
measures nothing), reported with the services' output. :func:`fleet_network` does the same for a
fleet: shared services once, under :data:`FLEET`, and each robot's own services in its namespace.
"""

from __future__ import annotations

import signal
import tempfile
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import AbstractContextManager, contextmanager, nullcontext
from dataclasses import dataclass, field
from types import FrameType
from typing import IO

import zenoh

from zenav.messages import Health
from zenav.messages.keys import ANY_HEALTH, RobotKeys
from zenav.services.client import Client
from zenav.services.launch import service_commands, warm_once
from zenav.services.supervisor import Supervisor
from zenav.services.transport import ZenohSettings, free_loopback_endpoint, open_session

START_TIMEOUT_S = 60.0
"""How long the services may take to come up (imports, numba's cache, the map)."""
FLEET = "fleet"
"""The namespace of a fleet's shared services' health (``zenav/fleet/health/map``...)."""


class NetworkError(RuntimeError):
    """The services did not come up, or one exited; the message holds their output."""


@dataclass
class LocalNetwork:
    """Running services: the ``endpoint`` they connect to, the caller's own ``session`` (it
    listens there), a :class:`Client` on it and the robot's ``keys``."""

    endpoint: str
    session: zenoh.Session
    keys: RobotKeys
    _log: IO[bytes]
    attached: object = None
    """What ``attach`` gave for the session (see :func:`local_network`), None without one."""
    _events: list[str] = field(default_factory=list)

    @property
    def client(self) -> Client:
        return Client(self.session, self.keys.robot)

    def output(self) -> str:
        """What the services and their supervisor printed so far."""
        self._log.flush()
        self._log.seek(0)
        return self._log.read().decode(errors="replace") + "\n".join(self._events)

    def check(self) -> None:
        """Raise :class:`NetworkError` if a service has exited since it started."""
        exited = [e for e in self._events if "exited" in e]
        if exited:
            raise NetworkError(f"{exited[0]}\n{self.output()}")

    def alive(self) -> list[str]:
        """The health keys of the network's live services."""
        return self.client.live_services(ANY_HEALTH)

    def health(
        self, service: str, timeout_s: float = 2.0, *, robot: str | None = None
    ) -> Health | None:
        """``service``'s health (of ``robot``, default the network's), asked for directly (None:
        no valid answer in time)."""
        keys = self.keys if robot is None else RobotKeys(robot)
        found = self.client.health(keys.health(service), timeout_s)
        return found[0] if found else None

    def received(self, service: str, *keys: str, robot: str | None = None) -> bool:
        """Whether ``service``'s health (of ``robot``, default the network's) shows a message
        received on each of ``keys`` (the map it needs, the odometry...)."""
        health = self.health(service, robot=robot)
        return health is not None and all(
            key in health.keys and health.keys[key].received > 0 for key in keys
        )

    def wait_until(self, what: str, check: Callable[[], bool], timeout_s: float) -> None:
        """Poll ``check()`` until it holds; :class:`NetworkError` naming ``what`` after
        ``timeout_s`` or when a service exits."""
        deadline = time.monotonic() + timeout_s
        while not check():
            self.check()
            if time.monotonic() >= deadline:
                raise NetworkError(f"{what}: not within {timeout_s:g} s\n{self.output()}")
            time.sleep(0.05)


def _raise_interrupt(signum: int, frame: FrameType | None) -> None:
    del frame
    raise KeyboardInterrupt(f"signal {signum}")


@contextmanager
def local_network(
    services: Sequence[str],
    flags: Sequence[str],
    *,
    robot: str = "robot",
    start_timeout_s: float = START_TIMEOUT_S,
    output: IO[bytes] | None = None,
    say: Callable[[str], None] | None = None,
    attach: Callable[[zenoh.Session], AbstractContextManager[object]] | None = None,
) -> Iterator[LocalNetwork]:
    """``services`` (names of ``zenav run``) with ``flags`` (``--scenario F``, ``--config F``,
    ``--lockstep``...) on a private endpoint, alive, for the block; see the module docstring.
    The services' output goes to ``output`` (a readable file; default a temporary one), the
    supervisor's lines also to ``say``. ``attach`` is entered on the session before the
    services start, and left after they stop (a recorder: it misses none of their messages);
    what it gives is the network's ``attached``."""
    units = [(name, robot, name, flags) for name in services]
    with _network(units, RobotKeys(robot), start_timeout_s, output, say, attach) as net:
        yield net


@contextmanager
def fleet_network(
    shared: Sequence[str],
    robots: Sequence[str],
    per_robot: Sequence[str],
    flags: Sequence[str],
    *,
    start_timeout_s: float = START_TIMEOUT_S,
    output: IO[bytes] | None = None,
    say: Callable[[str], None] | None = None,
) -> Iterator[LocalNetwork]:
    """``shared`` services once with ``--fleet`` (their health under :data:`FLEET`, the
    network's ``keys``) and ``per_robot`` services once for each of ``robots``, all with
    ``flags``; as :func:`local_network` otherwise."""
    units: list[tuple[str, str, str, Sequence[str]]]
    units = [(name, FLEET, name, [*flags, "--fleet"]) for name in shared]
    units += [(f"{robot}/{name}", robot, name, flags) for robot in robots for name in per_robot]
    with _network(units, RobotKeys(FLEET), start_timeout_s, output, say) as net:
        yield net


@contextmanager
def _network(
    units: Sequence[tuple[str, str, str, Sequence[str]]],
    keys: RobotKeys,
    start_timeout_s: float,
    output: IO[bytes] | None,
    say: Callable[[str], None] | None,
    attach: Callable[[zenoh.Session], AbstractContextManager[object]] | None = None,
) -> Iterator[LocalNetwork]:
    """The (label, robot, service, flags) ``units`` as ``zenav run`` processes under one
    supervisor; the body of :func:`local_network` and :func:`fleet_network`."""
    endpoint = free_loopback_endpoint()
    commands = {
        label: service_commands([name], endpoint, ["--robot", robot, *flags])[name]
        for label, robot, name, flags in units
    }
    warm_once([name for _, _, name, _ in units], say or (lambda line: None))
    previous = None
    if threading.current_thread() is threading.main_thread():
        previous = signal.signal(signal.SIGTERM, _raise_interrupt)  # SIGTERM unwinds as Ctrl-C
    session = open_session(ZenohSettings(connect=[], listen=[endpoint]))
    try:
        with (
            output or tempfile.TemporaryFile() as log,
            attach(session) if attach is not None else nullcontext() as attached,
        ):
            net = LocalNetwork(endpoint, session, keys, log, attached)

            def event(line: str) -> None:
                net._events.append(line)
                if say is not None:
                    say(line)

            supervisor = Supervisor(commands, event, log)
            thread = threading.Thread(target=supervisor.run, name="supervisor", daemon=True)
            thread.start()
            try:
                wanted = sorted(RobotKeys(robot).health(name) for _, robot, name, _ in units)
                net.wait_until(
                    f"services {', '.join(commands)} alive",
                    lambda: net.alive() == wanted,
                    start_timeout_s,
                )
                yield net
                net.check()
            finally:
                supervisor.stop()
                while thread.is_alive():  # SIGTERM, then SIGKILL after the stop timeout
                    try:
                        thread.join()
                    except KeyboardInterrupt:
                        continue  # interrupted again: the services are being stopped already
    finally:
        session.close()
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
