"""``zenav up``: a profile's services as supervised processes, restarted with backoff.

Each service runs as ``python -P -m zenav.cli run <service> ...`` in its own process (``-P``: the
installed zenav, never a ``zenav/`` folder in the working directory). A service that exits while
the supervisor is running (a crash, a kill) is started again after a backoff that doubles from
``BACKOFF_S`` up to ``BACKOFF_MAX_S`` and resets once the service has stayed up for ``STABLE_S``;
one that exits ``BAD_INPUT`` (its config, scenario or map is wrong, and would be again) is not:
the supervisor stops them all and returns that code. The supervisor prints one line per service
event, and on SIGINT or SIGTERM stops every service (SIGTERM, then SIGKILL after
``STOP_TIMEOUT_S``) and returns. A supervisor killed outright leaves no service behind: each one
stops when it sees its supervisor gone.
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import IO

from zenav.services.signals import stop_on_signals

SUPERVISOR_ENV = "ZENAV_SUPERVISOR_PID"
"""Set for each service to its supervisor's pid: a service whose supervisor is gone (killed
with SIGKILL, so it could not stop its services) stops itself (see ``Node``)."""
BACKOFF_S = 0.5
BACKOFF_MAX_S = 10.0
STABLE_S = 10.0
STOP_TIMEOUT_S = 5.0
POLL_S = 0.1
BAD_INPUT = 2
"""A service's exit code for input it cannot run on (zenav's exit code for bad input)."""


@dataclass
class _Child:
    name: str
    argv: list[str]
    process: subprocess.Popen[bytes] | None = None
    started: float = 0.0
    restart_at: float | None = None
    backoff: float = BACKOFF_S
    restarts: int = 0


class Supervisor:
    """Start, watch and stop services; ``say`` prints a status line. The services' own output
    goes to ``output`` (None: this process's)."""

    def __init__(
        self,
        commands: dict[str, list[str]],
        say: Callable[[str], None],
        output: IO[bytes] | None = None,
    ) -> None:
        self._children = [_Child(name, argv) for name, argv in commands.items()]
        self._say = say
        self._output = output
        self._stop = threading.Event()

    @property
    def names(self) -> Sequence[str]:
        return [c.name for c in self._children]

    def pid(self, name: str) -> int | None:
        """The running process id of ``name`` (None while it is down)."""
        for child in self._children:
            if child.name == name and child.process is not None and child.process.poll() is None:
                return child.process.pid
        return None

    def run(self, until: Callable[[], bool] | None = None) -> int:
        """Start every service and supervise them until SIGINT/SIGTERM, :meth:`stop`,
        ``until()`` or a service's exit on bad input; then stop them all. 0 on a clean stop,
        ``BAD_INPUT`` after such an exit."""
        if threading.current_thread() is threading.main_thread():
            stop_on_signals(self.stop)
        code = 0
        try:
            for child in self._children:
                self._start(child)
            while not self._stop.wait(POLL_S):
                code = self._watch()
                if code or (until is not None and until()):
                    break
        finally:
            self._stop_all()
        return code

    def stop(self) -> None:
        self._stop.set()

    def _start(self, child: _Child) -> None:
        # Their own process group: a terminal's Ctrl-C reaches the supervisor, which stops them.
        child.process = subprocess.Popen(
            [sys.executable, "-P", "-m", "zenav.cli", *child.argv],
            stdout=self._output,
            stderr=subprocess.STDOUT if self._output is not None else None,
            start_new_session=True,
            env={**os.environ, SUPERVISOR_ENV: str(os.getpid())},
        )
        child.started = time.monotonic()
        child.restart_at = None
        self._say(f"{child.name}: started (pid {child.process.pid})")

    def _watch(self) -> int:
        """Restart the services that exited; ``BAD_INPUT`` if one exited so (0: none did)."""
        now = time.monotonic()
        for child in self._children:
            if child.restart_at is not None:
                if now >= child.restart_at:
                    child.restarts += 1
                    self._start(child)
                continue
            assert child.process is not None
            code = child.process.poll()
            if code is None:
                if now - child.started >= STABLE_S:
                    child.backoff = BACKOFF_S
                continue
            if code == BAD_INPUT:
                self._say(f"{child.name}: exited on bad input (its error is above); stopping")
                return BAD_INPUT
            child.restart_at = now + child.backoff
            self._say(f"{child.name}: exited with code {code}; restarting in {child.backoff:g} s")
            child.backoff = min(2.0 * child.backoff, BACKOFF_MAX_S)
        return 0

    def _stop_all(self) -> None:
        running = [c for c in self._children if c.process is not None and c.process.poll() is None]
        for child in running:
            assert child.process is not None
            child.process.terminate()
        deadline = time.monotonic() + STOP_TIMEOUT_S
        for child in running:
            assert child.process is not None
            try:
                child.process.wait(max(deadline - time.monotonic(), 0.0))
            except subprocess.TimeoutExpired:
                child.process.kill()
                child.process.wait()
            self._say(f"{child.name}: stopped")
