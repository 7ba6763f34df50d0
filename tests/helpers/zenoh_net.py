"""Real Zenoh networks for the tests: free loopback endpoints, bounded waits, processes that stop.

Every helper here waits with a deadline and cleans up what it started, so a failing test fails
with a message instead of hanging, and leaves no process behind.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import IO

REPO = Path(__file__).resolve().parents[2]


def eventually(check: Callable[[], bool], timeout_s: float = 10.0, poll_s: float = 0.05) -> bool:
    """Whether ``check()`` holds within ``timeout_s``."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if check():
            return True
        time.sleep(poll_s)
    return check()


def zenav(*args: str) -> list[str]:
    """The argv of a ``zenav`` command run by this interpreter."""
    return [sys.executable, "-m", "zenav.cli", *args]


def run_zenav(*args: str, timeout_s: float = 120.0) -> subprocess.CompletedProcess[str]:
    """Run a ``zenav`` command to its end; its output."""
    return subprocess.run(zenav(*args), capture_output=True, text=True, timeout=timeout_s, cwd=REPO)


class Running:
    """A ``zenav`` process started by :func:`zenav_process`; its output so far in :meth:`output`."""

    def __init__(self, process: subprocess.Popen[bytes], log: IO[bytes]) -> None:
        self.process = process
        self._log = log
        self._final: str | None = None

    def output(self) -> str:
        """Everything printed so far (after the ``with`` block: all of it, to the end)."""
        if self._final is not None:
            return self._final
        self._log.flush()
        self._log.seek(0)
        return self._log.read().decode(errors="replace")

    def finish(self) -> None:
        self._final = self.output()

    def alive(self) -> bool:
        return self.process.poll() is None


@contextmanager
def zenav_process(args: Sequence[str], *, stop_timeout_s: float = 15.0) -> Iterator[Running]:
    """A ``zenav`` command running in the background for the ``with`` block; SIGINT, then SIGKILL
    after ``stop_timeout_s``, when it ends. Its output goes to a temporary file (a pipe nobody
    reads would fill and stall it)."""
    with tempfile.TemporaryFile() as log:
        process = subprocess.Popen(zenav(*args), stdout=log, stderr=subprocess.STDOUT, cwd=REPO)
        running = Running(process, log)
        try:
            yield running
        finally:
            stop(process, stop_timeout_s)
            running.finish()


def stop(process: subprocess.Popen[bytes], timeout_s: float = 15.0) -> int:
    """SIGINT ``process``, SIGKILL it if it has not ended after ``timeout_s``; its exit code."""
    if process.poll() is None:
        process.send_signal(signal.SIGINT)
        try:
            process.wait(timeout_s)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
    return process.returncode


def tcp_links(pids: Iterable[int]) -> set[tuple[int, int, int]]:
    """The established TCP connections of processes ``pids``, from Linux's /proc: (pid, local
    port, remote port) each, to tell which process is linked to which (on loopback, a port
    names one socket)."""
    owner = {}
    for pid in pids:
        for fd in Path(f"/proc/{pid}/fd").glob("*"):
            try:
                target = os.readlink(fd)
            except OSError:
                continue  # closed meanwhile
            if target.startswith("socket:["):
                owner[target[8:-1]] = pid
    links = set()
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        for line in Path(table).read_text().splitlines()[1:]:
            fields = line.split()
            local, remote, state, inode = fields[1], fields[2], fields[3], fields[9]
            if state == "01" and inode in owner:  # 01: ESTABLISHED
                ports = (int(local.split(":")[1], 16), int(remote.split(":")[1], 16))
                links.add((owner[inode], *ports))
    return links
