"""``zenav record`` and ``zenav info``: write a robot's keys to MCAP, and inspect a recording.

``zenav info`` reads zenav recordings and ROS 2 bags alike; both commands import MCAP and Zenoh
only when they run.
"""

from __future__ import annotations

import math
import threading
import time
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from zenav.cli.common import EXIT_NO_PATH, check_point, echo_json, fail, robot_name
from zenav.cli.session import ConnectOption, CredentialsOption, ZenohConfigOption

if TYPE_CHECKING:
    from zenav.replay.robot_side import Instant, Recorded

GOAL_TOLERANCE_M = 0.25
"""A --goal's tolerance without a scenario (a scenario's default too)."""
QUIET_S = 5.0
"""``zenav view`` warns when nothing has come this long (s) after it starts."""
SOURCE_HELP = "a zenav recording, a ROS 2 bag (MCAP, or a rosbag2 folder) or a CARMEN log"


def record(
    output: Annotated[Path, typer.Argument(metavar="OUT.mcap", help="the recording to write")],
    robot: Annotated[str, typer.Option(help="robot namespace", callback=robot_name)] = "robot",
    keys: Annotated[
        list[str] | None, typer.Option("--keys", help="key expressions [default: all topics]")
    ] = None,
    seconds: Annotated[
        float | None, typer.Option(help="stop after this long (wall s) [default: at Ctrl-C]")
    ] = None,
    connect: ConnectOption = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
    views: Annotated[
        bool, typer.Option(help="write Foxglove views beside the wire channels")
    ] = True,
) -> None:
    """Record the robot's keys, wire bytes unchanged, until Ctrl-C (or --seconds)."""
    from rich.live import Live
    from rich.text import Text

    from zenav.cli.session import client_settings, connected_to, opened
    from zenav.replay.recorder import Recorder
    from zenav.replay.recording import RecordingWriter
    from zenav.services.signals import stop_on_signals

    if seconds is not None and not seconds > 0.0:
        fail(f"seconds: must be > 0, got {seconds}; fix the value")
    for key in keys or []:
        _check_key_expression(key)
    try:
        writer = RecordingWriter(output, views=views)
    except OSError as error:
        fail(f"{output}: file: cannot write it ({error.strerror}); fix the path")
    stop = threading.Event()
    stop_on_signals(stop.set)
    settings = client_settings(connect, zenoh_config, credentials)
    session = opened(settings, 1)
    recorder = Recorder(session, writer, robot, keys)
    started = time.monotonic()
    typer.echo(f"zenav record: recording robot {robot!r} from {connected_to(settings)} to {output}")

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
    if not writer.messages:
        typer.echo(f"zenav record: warning: nothing came from {connected_to(settings)}; is "
                   f"zenav up running there, for robot {robot!r}?", err=True)  # fmt: skip


def _check_key_expression(key: str) -> None:
    """Fail with one line unless ``key`` is a Zenoh key expression."""
    from zenav.services.transport import key_expression_problem

    problem = key_expression_problem(key)
    if problem is not None:
        fail(f"keys: {key!r} is no Zenoh key expression ({problem}); "
             "e.g. zenav/robot/** or zenav/robot/scan")  # fmt: skip


def view(
    robot: Annotated[str, typer.Option(help="robot namespace", callback=robot_name)] = "robot",
    host: Annotated[str, typer.Option(help="where the WebSocket server listens")] = "127.0.0.1",
    port: Annotated[int, typer.Option(min=0, max=65535, help="its port (0: any free one)")] = 8765,
    connect: ConnectOption = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
) -> None:
    """Serve the robot's keys live as Foxglove views (map, scan, tf, trail, route, obstacles)."""
    from zenav.cli.session import client_settings, connected_to, opened
    from zenav.replay.live_view import LiveView
    from zenav.services.signals import stop_on_signals

    stop = threading.Event()
    stop_on_signals(stop.set)
    settings = client_settings(connect, zenoh_config, credentials)
    session = opened(settings, 1)
    try:
        live = LiveView(session, robot, host=host, port=port)
    except RuntimeError as error:  # the port is taken, or the host is not this machine's
        session.close()
        fail(f"port: cannot serve at {host}:{port} ({error}); pick another with --port")
    typer.echo(f"zenav view: robot {robot!r} from {connected_to(settings)} at "
               f"ws://{host}:{live.port}: open it in Foxglove (Open connection, Foxglove "
               "WebSocket)")  # fmt: skip
    try:
        if not stop.wait(QUIET_S) and not live.messages:
            typer.echo(f"zenav view: warning: nothing from {connected_to(settings)} in "
                       f"{QUIET_S:g} s; is zenav up running there, for robot {robot!r}?",
                       err=True)  # fmt: skip
        stop.wait()
    finally:
        live.close()
        session.close()


def info(
    path: Annotated[Path, typer.Argument(metavar="FILE", help=SOURCE_HELP)],
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """List a recording's channels (topic, type, encoding, count, rate) and its problems."""
    from zenav.replay.info import RecordingError, recording_info

    try:
        found = recording_info(path)
    except RecordingError as error:
        fail(str(error))
    if as_json:
        echo_json(found.summary())
    else:
        typer.echo(f"{path}: {found.profile or 'no'} profile, {found.count} messages, "
                   f"{found.duration_s:.3f} s")  # fmt: skip
        width = max((len(c.topic) for c in found.channels), default=5)
        for c in found.channels:
            rate = f"{c.rate_hz:.1f} Hz" if c.rate_hz is not None else "-"
            typer.echo(f"  {c.topic:<{width}}  {c.type}  {c.encoding}  {c.count}  {rate}")
        for problem in found.problems():
            typer.echo(f"zenav info: warning: {problem}", err=True)


def _same_file(a: Path, b: Path) -> bool:
    """Whether ``a`` and ``b`` name one file (through links and relative paths)."""
    return a.resolve() == b.resolve()


def _check_writable(option: str, path: Path) -> None:
    """Fail with one line unless a file can be written at ``path`` (before any replay)."""
    if path.is_dir():
        fail(f"{option}: {path} is a folder; name a file in it, e.g. {path / 'answers.mcap'}")
    if not path.parent.is_dir():
        fail(f"{option}: {path}: the folder {path.parent} does not exist; create it first")


def _check_outputs(
    recording: Path, record_to: Path | None, expect: Path | None, update_golden: bool
) -> None:
    """Fail with one line before any work when an output would overwrite the recording being
    replayed or the golden it is compared with, or cannot be written."""
    if record_to is not None:
        _check_writable("record", record_to)
        if _same_file(record_to, recording):
            fail(f"record: {record_to} is the recording being replayed; write the answers "
                 "to another file")  # fmt: skip
        if expect is not None and not update_golden and _same_file(record_to, expect):
            fail(f"record: {record_to} is also --expect's golden: the answers would replace it "
                 "before the comparison; write them to another file")  # fmt: skip
    if expect is not None and update_golden:
        _check_writable("expect", expect)
        if _same_file(expect, recording):
            fail(f"expect: {expect} is the recording being replayed; --update-golden would "
                 "replace it with the answers; name another golden file")  # fmt: skip


def replay(
    path: Annotated[Path, typer.Argument(metavar="FILE", help=SOURCE_HELP)],
    scenario: Annotated[
        Path | None,
        typer.Option(help="run with this scenario's robot and planner parameters"),
    ] = None,
    config: Annotated[
        Path | None,
        typer.Option(help="a services config (robot:, local_apf:, global_planner:)"),
    ] = None,
    robot: Annotated[
        str, typer.Option(help="the recorded robot's namespace", callback=robot_name)
    ] = "robot",
    rate: Annotated[
        float | None,
        typer.Option(help="send at R times the recorded pace, the services live"),
    ] = None,
    lockstep: Annotated[
        bool, typer.Option("--lockstep", help="each instant once the last is answered (default)")
    ] = False,
    remap: Annotated[
        list[str] | None,
        typer.Option(metavar="FROM:TO", help="play recorded topic FROM as scan, odom..."),
    ] = None,
    map_path: Annotated[
        Path | None, typer.Option("--map", help="a map_server YAML [default: the recorded map]")
    ] = None,
    goal: Annotated[
        tuple[float, float] | None,
        typer.Option(metavar="X Y", help="the goal (m) [default: the recorded goal]"),
    ] = None,
    start: Annotated[float, typer.Option(min=0.0, help="skip the first S seconds")] = 0.0,
    end: Annotated[
        float | None, typer.Option(min=0.0, help="stop E seconds into the recording")
    ] = None,
    record_to: Annotated[
        Path | None, typer.Option("--record", help="write the pipeline's answers here (MCAP)")
    ] = None,
    expect: Annotated[
        Path | None, typer.Option(help="compare the answers with this golden recording")
    ] = None,
    update_golden: Annotated[
        bool, typer.Option(help="write the answers to --expect's file instead of comparing")
    ] = False,
    as_json: Annotated[bool, typer.Option("--json", help="print the result as JSON")] = False,
) -> None:
    """Replay a recording through global-planner and local-apf, in lockstep or at a --rate.

    Exits 1 when the answers differ from --expect's golden, 2 on bad input, 3 when the goal
    could not be planned (no_path; without --expect).
    """
    import tempfile

    from rich.progress import Progress

    from zenav.messages.keys import RobotKeys
    from zenav.replay.compare import first_divergence, outputs
    from zenav.replay.info import READ_ERRORS
    from zenav.replay.player import OUTPUTS, Timing, replay_through_services
    from zenav.replay.robot_side import ReplayError, scans_map
    from zenav.services.local_net import NetworkError
    from zenav.sim.scenario import ScenarioError, load_scenario

    if goal is not None:
        check_point("goal", goal)
    if math.isnan(start) or (end is not None and math.isnan(end)):
        fail("start: --start and --end must be numbers of seconds; fix the value")
    if update_golden and expect is None:
        fail("update-golden: name the golden file with --expect FILE")
    if rate is not None and not rate > 0.0:
        fail(f"rate: must be > 0, got {rate}; e.g. --rate 1 for the recorded pace")
    if rate is not None and lockstep:
        fail("rate: --rate and --lockstep exclude each other; pick one")
    if rate is not None and expect is not None:
        fail("rate: a paced replay depends on the machine; compare with --expect in lockstep")
    if config is not None:
        _check_config(config)
    _check_outputs(path, record_to, expect, update_golden)
    try:
        tolerance = load_scenario(scenario).goal_tolerance if scenario else GOAL_TOLERANCE_M
        recorded = _robot_side(path, robot, remap or [])
    except ScenarioError as error:
        fail(str(error))
    except OSError as error:
        fail(f"{path}: file: cannot read it ({error.strerror}); fix the path")
    except ReplayError as error:
        fail(str(error))
    except READ_ERRORS as error:
        reason = str(error) or f"{type(error).__name__}: nothing readable"  # an empty file says ""
        fail(f"{path}: not a readable recording ({reason}); check it with zenav info")
    for problem in recorded.problems:
        typer.echo(f"zenav replay: warning: {problem}", err=True)
    recorded.instants = _between(recorded.instants, start, end, RobotKeys(robot).scan)
    if not recorded.instants:
        until = "the end" if end is None else f"{end:g} s"
        fail(f"start: nothing recorded between {start:g} s and {until}; widen --start/--end")
    if goal is not None:
        recorded.goals = [_goal_bytes(goal, tolerance)]
    if not recorded.goals:
        fail(f"{path}: goal: the recording holds no goal; give one with --goal X Y")
    if map_path is not None:
        recorded.map = _map_bytes(map_path)
    if recorded.map is None:
        recorded.map = scans_map(recorded)
        if not as_json:
            typer.echo(f"zenav replay: {path} holds no map: mapped from its own scans and "
                       "odometry (--map MAP.yaml gives one)")  # fmt: skip
    answer_keys = {f"{RobotKeys(robot).prefix}/{name}" for name in OUTPUTS}
    with tempfile.TemporaryDirectory() as scratch:
        answers = record_to or Path(scratch) / "answers.mcap"
        try:
            with Progress(disable=as_json, transient=True) as bar:
                task = bar.add_task("replay", total=len(recorded.instants))

                def show(done: int, _total: int) -> None:
                    bar.update(task, completed=done)

                run = replay_through_services(recorded, answers, show, scenario=scenario,
                                              config=config, timing=Timing(rate))  # fmt: skip
        except (NetworkError, ReplayError) as error:
            fail(str(error).splitlines()[0])
        result: dict[str, object] = {
            "instants": run.instants,
            "answered": run.answered,
            "recorded_s": run.recorded_s,
            "wall_s": run.wall_s,
            "speedup": run.speedup,
        }
        got = outputs(answers, answer_keys)
        result["messages"] = {key: len(items) for key, items in sorted(got.items())}
        ended = _goal_end(got.get(f"{RobotKeys(robot).prefix}/status", []))
        result["outcome"], result["message"] = ended
        # a goal that could not be planned is the run's answer, unless a golden judges it
        exit_code = EXIT_NO_PATH if ended[0] == "no_path" and expect is None else 0
        if expect is not None and update_golden:
            expect.write_bytes(answers.read_bytes())
            result["golden"] = f"updated {expect}"
        elif expect is not None:
            try:
                divergence = first_divergence(outputs(expect, answer_keys), got)
            except (*READ_ERRORS, FileNotFoundError) as error:
                fail(f"{expect}: not a readable golden ({error}); write one with --update-golden")
            result["golden"] = "identical" if divergence is None else str(divergence)
            exit_code = 0 if divergence is None else 1
    if as_json:
        echo_json(result)
    else:
        typer.echo(
            f"zenav replay: {path}: {run.answered} of {run.instants} instants answered, "
            f"{run.recorded_s:.2f} s recorded in {run.wall_s:.2f} s"
        )
        if ended[0] is not None:
            typer.echo(f"zenav replay: the goal ended {ended[0]}: {ended[1]}")
        if "golden" in result:
            typer.echo(f"zenav replay: golden: {result['golden']}")
    raise typer.Exit(exit_code)


def _goal_end(statuses: list[bytes]) -> tuple[str | None, str]:
    """The outcome and message of the newest status that ended the goal (None: it went on to
    the recording's end)."""
    from zenav.messages import NavigationStatus, decode

    for data in reversed(statuses):
        status = decode(data, NavigationStatus)
        if status.outcome is not None:
            return status.outcome.value, status.message
    return None, ""


def _map_bytes(path: Path) -> bytes:
    """The wire bytes of the map_server map at ``path`` (a bad file is a one-line error)."""
    from zenav.mapio import MapError, load_map
    from zenav.messages import encode
    from zenav.services.map_server import map_message

    try:
        return encode(map_message(load_map(path)))
    except MapError as error:
        fail(str(error))


def _between(
    instants: list[Instant], start: float, end: float | None, scan_key: str
) -> list[Instant]:
    """The instants from ``start`` to ``end`` seconds after the first, from the first that holds
    a scan (on ``scan_key``) on: one before it names a scan the cut left out, which lockstep
    would wait for."""
    if not instants:
        return instants
    first = instants[0].stamp
    low, high = _after(first, start), _after(first, end) if end is not None else math.inf
    window = [i for i in instants if low <= i.stamp <= high]
    if low == first:
        return window
    scanned = next((n for n, i in enumerate(window) if any(k == scan_key for k, _ in i.messages)),
                   len(window))  # fmt: skip
    return window[scanned:]


def _after(stamp: int, seconds: float) -> int | float:
    """The stamp (ns) ``seconds`` after ``stamp``: an exact integer (an epoch stamp as a float
    is off by up to 128 ns), or inf beyond any."""
    ns = seconds * 1e9
    return stamp + round(ns) if math.isfinite(ns) else math.inf


def _robot_side(path: Path, robot: str, remap: list[str]) -> Recorded:
    """The robot side of a CARMEN log, a ROS 2 bag (a rosbag2 folder, or by its MCAP profile) or
    a zenav recording, with the ``FROM:TO`` remaps (none for a CARMEN log: it has one laser)."""
    from mcap.reader import make_reader

    from zenav.replay.carmen import carmen_robot_side, is_carmen
    from zenav.replay.robot_side import ROBOT_SIDE, ReplayError, parse_remaps, read_recording

    if is_carmen(path):
        if remap:
            raise ReplayError(f"remap: {path} is a CARMEN log: its laser and ODOM lines play as "
                              "they are; leave --remap out")  # fmt: skip
        return carmen_robot_side(path, robot)
    from zenav.replay.ros2 import PLAYED, read_ros2_bag
    from zenav.replay.rosbag2 import is_rosbag2

    if not is_rosbag2(path):
        with path.open("rb") as stream:
            if make_reader(stream).get_header().profile != "ros2":
                return read_recording(path, robot, parse_remaps(remap, ROBOT_SIDE))
    return read_ros2_bag(path, robot, parse_remaps(remap, list(PLAYED)))


def _check_config(path: Path) -> None:
    """A bad services config is a one-line error here, before any service starts."""
    from zenav.services.config import ConfigError, load_config

    try:
        load_config(path)
    except ConfigError as error:
        fail(str(error))


def _goal_bytes(goal: tuple[float, float], tolerance: float) -> bytes:
    from zenav.messages import Goal, Header, Pose2D, encode

    x, y = goal
    return encode(Goal(header=Header(stamp=0), goal_id="replay", pose=Pose2D(x, y),
                       tolerance=tolerance))  # fmt: skip


import_app = typer.Typer(help="Convert other logs into zenav recordings.", no_args_is_help=True)


@import_app.command("carmen")
def import_carmen(
    log: Annotated[
        Path, typer.Argument(metavar="LOG", help="a CARMEN log: .clf or .log, or .bz2, .gz of one")
    ],
    output: Annotated[Path, typer.Argument(metavar="OUT.mcap", help="the recording to write")],
    robot: Annotated[str, typer.Option(help="robot namespace", callback=robot_name)] = "robot",
) -> None:
    """Write a CARMEN log's laser scans and ODOM odometry as a zenav recording."""
    from zenav.replay.carmen import carmen_robot_side
    from zenav.replay.recording import RecordingWriter
    from zenav.replay.robot_side import ReplayError

    if _same_file(output, log):
        fail(f"{output}: OUT.mcap: it is the log itself; name a new file for the recording")
    try:
        recorded = carmen_robot_side(log, robot)
    except ReplayError as error:
        fail(str(error))
    for problem in recorded.problems:  # what replay would warn of, said where it is written
        typer.echo(f"zenav import carmen: warning: {problem}", err=True)
    try:
        writer = RecordingWriter(output, views=True)
    except OSError as error:
        fail(f"{output}: file: cannot write it ({error.strerror}); fix the path")
    with writer:
        for instant in recorded.instants:
            for key, data in instant.messages:
                writer.write(key, data, instant.stamp, instant.stamp)
    typer.echo(f"zenav import carmen: {output}: {len(recorded.instants)} instants, "
               f"{writer.messages} messages")  # fmt: skip
