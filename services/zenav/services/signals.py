"""Stopping on SIGINT and SIGTERM without a deadlock in the signal handler."""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable


def stop_on_signals(stop: Callable[[], None]) -> None:
    """Call ``stop`` (a ``threading.Event``'s ``set``, a service's ``stop``) on SIGINT and
    SIGTERM, from a thread of its own.

    Python runs a handler on the main thread between two bytecodes, which may be inside that
    thread's own ``Event.wait`` with the event's lock held; ``Event.set`` called right there
    waits for that lock forever (a Ctrl-C signalled twice, as ``timeout`` forwards it, hung
    ``zenav record`` so). A new thread takes the lock once the main thread lets go of it."""
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda *_: threading.Thread(target=stop, daemon=True).start())
