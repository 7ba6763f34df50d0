"""``zenav record`` and ``zenav info``: write a robot's keys to MCAP, and inspect a recording.

``zenav info`` reads zenav recordings and ROS 2 bags alike; both commands import MCAP and Zenoh
only when they run.
"""

from __future__ import annotations

import json
import signal
import threading
import time
from pathlib import Path
from typing import Annotated

import typer

from zenav.cli.common import fail
from zenav.cli.services import DEFAULT_ENDPOINT


def record(
    output: Annotated[Path, typer.Argument(metavar="OUT.mcap", help="the recording to write")],
    robot: Annotated[str, typer.Option(help="robot namespace")] = "robot",
    keys: Annotated[
        list[str] | None, typer.Option("--keys", help="key expressions [default: all topics]")
    ] = None,
    seconds: Annotated[
        float | None, typer.Option(help="stop after this long (wall s) [default: at Ctrl-C]")
    ] = None,
    connect: Annotated[str, typer.Option(help="Zenoh endpoint to connect to")] = DEFAULT_ENDPOINT,
) -> None:
    """Record the robot's keys, wire bytes unchanged, until Ctrl-C (or --seconds)."""
    from rich.live import Live
    from rich.text import Text

    from zenav.cli.services import client_settings
    from zenav.replay.recorder import Recorder
    from zenav.replay.recording import RecordingWriter
    from zenav.services.transport import open_session

    if seconds is not None and not seconds > 0.0:
        fail(f"seconds: must be > 0, got {seconds}; fix the value")
    try:
        writer = RecordingWriter(output)
    except OSError as error:
        fail(f"{output}: file: cannot write it ({error.strerror}); fix the path")
    stop = threading.Event()
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda *_: stop.set())
    session = open_session(client_settings(connect))
    recorder = Recorder(session, writer, robot, keys)
    started = time.monotonic()
    typer.echo(f"zenav record: recording robot {robot!r} from {connect} to {output}")

    def line() -> Text:
        return Text(f"zenav record: {output}: {writer.messages} messages, "
                    f"{writer.bytes / 1e6:.2f} MB, {time.monotonic() - started:.0f} s")  # fmt: skip

    try:
        with Live(line(), refresh_per_second=4, transient=True) as live:
            while not stop.wait(0.25):
                live.update(line())
                if seconds is not None and time.monotonic() - started >= seconds:
                    break
    finally:
        recorder.close()
        session.close()
    skipped = f", {recorder.skipped} outside the zenav layout skipped" if recorder.skipped else ""
    typer.echo(f"zenav record: {output}: {writer.messages} messages, "
               f"{writer.bytes / 1e6:.2f} MB{skipped}")  # fmt: skip


def info(
    path: Annotated[Path, typer.Argument(metavar="FILE", help="a zenav recording or ROS 2 bag")],
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """List a recording's channels (topic, type, encoding, count, rate) and its problems."""
    from zenav.replay.info import RecordingError, recording_info

    try:
        found = recording_info(path)
    except RecordingError as error:
        fail(str(error))
    if as_json:
        typer.echo(json.dumps(found.summary()))
    else:
        typer.echo(f"{path}: {found.profile or 'no'} profile, {found.count} messages, "
                   f"{found.duration_s:.3f} s")  # fmt: skip
        width = max((len(c.topic) for c in found.channels), default=5)
        for c in found.channels:
            rate = f"{c.rate_hz:.1f} Hz" if c.rate_hz is not None else "-"
            typer.echo(f"  {c.topic:<{width}}  {c.type}  {c.encoding}  {c.count}  {rate}")
        for problem in found.problems():
            typer.echo(f"zenav info: warning: {problem}", err=True)
