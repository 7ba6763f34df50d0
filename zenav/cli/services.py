"""``zenav run|up|router|goal|cancel|status``: the services and the commands that talk to them.

Every command here opens a Zenoh session (peers on loopback, multicast off); the services code
is imported only when a command runs, so ``zenav --help`` stays free of Zenoh and numba.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from enum import IntEnum
from pathlib import Path
from typing import IO, TYPE_CHECKING, Annotated

import typer

from zenav.cli.common import EXIT_BAD_INPUT, EXIT_NO_PATH, fail

if TYPE_CHECKING:
    from zenav.messages import Health, Pose2D
    from zenav.services.client import Client, Progress
    from zenav.services.config import ServicesConfig
    from zenav.services.launch import Profile
    from zenav.services.supervisor import Supervisor
    from zenav.services.transport import Session, ZenohSettings

DEFAULT_ENDPOINT = "tcp/127.0.0.1:7448"
"""Where ``zenav up`` listens and the other commands connect (zenav.services.transport's)."""


class GoalExit(IntEnum):
    """``zenav goal --wait``'s exit codes, one per typed reason."""

    REACHED = 0
    BAD_INPUT = EXIT_BAD_INPUT
    NO_PATH = EXIT_NO_PATH
    STUCK = 4
    COLLISION = 5
    TIMEOUT = 6
    SENSOR_TIMEOUT = 7
    CANCELED = 8
    UNAVAILABLE = 9
    LOST = 10


ConfigOption = Annotated[
    Path | None, typer.Option("--config", help="services config YAML (sections per service)")
]
ScenarioOption = Annotated[
    Path | None, typer.Option("--scenario", help="a scenario: the simulated world, map and robot")
]
RobotOption = Annotated[
    str | None, typer.Option("--robot", help="robot namespace [default: robot]")
]
RecordOption = Annotated[
    Path | None, typer.Option("--record", help="record the robot's keys to this MCAP file")
]
ConnectOption = Annotated[
    str | None,
    typer.Option(
        "--connect",
        help=f"Zenoh endpoint to connect to [default: the --zenoh-config file's, "
        f"else {DEFAULT_ENDPOINT}]",
    ),
]
BackendOption = Annotated[
    str | None,
    typer.Option(help="robot bridge: sim | ros2-rmw-zenoh | ros2-zenoh-bridge [default: config]"),
]
RobotConnectOption = Annotated[
    str | None,
    typer.Option(help="the ROS 2 robot's Zenoh endpoint, e.g. rmw_zenoh's tcp/127.0.0.1:7447"),
]
ZenohConfigOption = Annotated[
    Path | None,
    typer.Option(
        "--zenoh-config", envvar="ZENAV_ZENOH_CONFIG",
        help="a Zenoh json5 config for the session (deploy/zenoh/, deploy/secure/)",
    ),
]  # fmt: skip
CredentialsOption = Annotated[
    Path | None,
    typer.Option(
        "--credentials", envvar="ZENAV_CREDENTIALS",
        help="a user:password file; the session logs in with its own name's line",
    ),
]  # fmt: skip


def services_config(path: Path | None, **overrides: object) -> ServicesConfig:
    """The config at ``path`` with the command line's overrides; a bad one is a one-line error."""
    from zenav.services.config import Backend, ConfigError, load_config
    from zenav.services.launch import with_overrides
    from zenav.sim.scenario import ScenarioError, load_scenario

    backend = overrides.get("backend")
    if backend is not None and backend not in set(Backend):
        fail(f"backend: unknown backend {backend!r}; use one of {', '.join(Backend)}")
    if backend is not None:
        overrides["backend"] = Backend(str(backend))
    try:
        config = with_overrides(load_config(path), **overrides)
        if config.scenario:
            load_scenario(config.scenario)  # a bad scenario is a one-line error, here
    except (ConfigError, ScenarioError) as error:
        fail(str(error))
    except ValueError as error:
        fail(f"{path or 'config'}: {error}; fix the value")
    return config


def client_settings(
    connect: str | None, zenoh_config: Path | None = None, credentials: Path | None = None
) -> ZenohSettings:
    """A CLI command's session: connecting to ``connect`` (None: the Zenoh config file's
    endpoints, else the default), from ``zenoh_config`` (its mode; without one, a peer),
    logging in as ``cli``; a bad file is a one-line error."""
    from zenav.services.transport import ZenohSettings

    settings = ZenohSettings(
        connect=[connect] if connect else None,
        config_file=str(zenoh_config) if zenoh_config else None,
        credentials=str(credentials) if credentials else None,
    )
    checked(settings, "cli")
    return settings


def checked(settings: ZenohSettings, identity: str) -> None:
    """Fail with one line if ``settings``' Zenoh config or credentials file is bad."""
    from zenav.services.transport import TransportConfigError, zenoh_config

    try:
        zenoh_config(settings, identity)
    except TransportConfigError as error:
        fail(str(error))


def opened(settings: ZenohSettings, code: int, identity: str = "cli") -> Session:
    """A session with ``settings``; one that cannot open is a one-line error, exit ``code``."""
    from zenav.services.transport import SessionError, open_session

    try:
        return open_session(settings, identity)
    except SessionError as error:
        fail(str(error), code)


def connected_to(settings: ZenohSettings) -> str:
    """Where a session with ``settings`` connects, for messages."""
    from zenav.services.transport import resolve

    return ", ".join(resolve(settings).connect or [])


def run(
    service: Annotated[str, typer.Argument(help="map | global-planner | local-apf | robot-bridge")],
    config_path: ConfigOption = None,
    scenario: ScenarioOption = None,
    robot: RobotOption = None,
    connect: Annotated[
        list[str] | None, typer.Option(help="Zenoh endpoint to connect to (again: another)")
    ] = None,
    listen: Annotated[str | None, typer.Option(help="Zenoh endpoint to listen on")] = None,
    speed: Annotated[float | None, typer.Option(help="simulated s per wall s (sim bridge)")] = None,
    lockstep: Annotated[bool, typer.Option(help="step the simulator on each cmd_vel")] = False,
    backend: BackendOption = None,
    robot_connect: RobotConnectOption = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
    fleet: Annotated[bool, typer.Option(help="map, global-planner: serve every robot")] = False,
) -> None:
    """Run one service in this process until Ctrl-C or SIGTERM."""
    from zenav.services.config import ConfigError
    from zenav.services.launch import Service, run_service
    from zenav.services.transport import SessionError, TransportConfigError
    from zenav.sim.scenario import ScenarioError

    try:
        chosen = Service(service)
    except ValueError:
        fail(f"service: unknown service {service!r}; use one of {', '.join(Service)}")
    config = services_config(
        config_path,
        scenario=scenario,
        robot_name=robot,
        connect=connect or None,
        listen=[listen] if listen else None,
        speed=speed,
        lockstep=lockstep or None,
        backend=backend,
        robot_connect=[robot_connect] if robot_connect else None,
        config_file=zenoh_config,
        credentials=credentials,
        fleet=fleet or None,
    )
    try:
        code = run_service(chosen, config)
    except (ConfigError, ScenarioError, TransportConfigError) as error:
        fail(str(error))
    except SessionError as error:  # a client whose router is not up yet: zenav up restarts it
        fail(str(error), 1)
    raise typer.Exit(code)


def up(
    profile: Annotated[str, typer.Option(help="all | laptop | robot")] = "all",
    scenario: ScenarioOption = None,
    config_path: ConfigOption = None,
    robot: RobotOption = None,
    speed: Annotated[float | None, typer.Option(help="simulated s per wall s")] = None,
    lockstep: Annotated[bool, typer.Option(help="step the simulator on each cmd_vel")] = False,
    listen: Annotated[
        str, typer.Option(help="Zenoh endpoint the services are reached at", show_default=True)
    ] = DEFAULT_ENDPOINT,
    record: RecordOption = None,
    backend: BackendOption = None,
    robot_connect: RobotConnectOption = None,
    connect: Annotated[
        str | None,
        typer.Option(help="another machine's router to connect to [default: the config's]"),
    ] = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
) -> None:
    """Start a profile's services as supervised processes; Ctrl-C stops them all."""
    from zenav.services.launch import Profile

    try:
        chosen = Profile(profile)
    except ValueError:
        fail(f"profile: unknown profile {profile!r}; use one of {', '.join(Profile)}")
    config = services_config(
        config_path,
        scenario=scenario,
        robot_name=robot,
        backend=backend,
        robot_connect=[robot_connect] if robot_connect else None,
        connect=[connect] if connect else None,
        config_file=zenoh_config,
        credentials=credentials,
    )

    def say(line: str) -> None:
        typer.echo(f"zenav up: {line}")

    robot_side = {"--backend": backend, "--robot-connect": robot_connect}
    launch = launched(chosen, config, config_path, listen, speed=speed, lockstep=lockstep, say=say,
                      robot_side=robot_side)  # fmt: skip
    with launch as (supervisor, session, where), recording(session, record, config.robot_name):
        typer.echo(f"zenav up: {chosen.value} profile, robot {config.robot_name!r}, {where}")
        supervisor.run()


@contextmanager
def launched(
    profile: Profile,
    config: ServicesConfig,
    config_path: Path | None,
    listen: str,
    *,
    speed: float | None,
    lockstep: bool,
    say: Callable[[str], None],
    output: IO[bytes] | None = None,
    robot_side: dict[str, str | None] | None = None,
) -> Iterator[tuple[Supervisor, Session, str]]:
    """A supervisor of ``profile``'s services (each a ``zenav run`` process), not yet started,
    with this machine's rendezvous open for the block, and where it is (for the status line).

    The rendezvous is a Zenoh router listening at ``listen``, connected to the config's
    ``zenoh.connect`` endpoints (another machine's router: see deploy/), and every service
    connects to it; with ``zenoh.mode: client`` (deploy/secure/) there is none, and the
    rendezvous and the services are all clients of the router at ``zenoh.connect``. ``say``
    prints the status lines, ``output`` takes the services' own (None: the terminal),
    ``robot_side`` holds the robot bridge's flags (``--backend``, ``--robot-connect``). The
    kernels are compiled first (:func:`~zenav.services.launch.warm_once`)."""
    import msgspec

    from zenav.services.launch import PROFILES, service_commands, warm_once
    from zenav.services.supervisor import Supervisor
    from zenav.services.transport import Mode, resolve

    if speed is not None and lockstep:
        fail("speed: --speed and --lockstep exclude each other; pick one")
    if speed is not None and not speed > 0.0:
        fail(f"speed: must be > 0, got {speed}; fix the value")
    flags = ["--robot", config.robot_name]
    zenoh = config.zenoh
    for flag, value in (
        ("--config", config_path),
        ("--scenario", config.scenario),
        ("--zenoh-config", zenoh.config_file),
        ("--credentials", zenoh.credentials),
        *(robot_side or {}).items(),
    ):
        if value is not None:
            flags += [flag, str(value)]
    if speed is not None:
        flags += ["--speed", repr(speed)]
    if lockstep:
        flags += ["--lockstep"]
    names = [s.value for s in PROFILES[profile]]
    if resolve(zenoh).mode is Mode.CLIENT:
        rendezvous, identity = zenoh, "cli"
        router = [arg for e in resolve(zenoh).connect or [] for arg in ("--connect", e)]
        commands = {name: ["run", name, *router, *flags] for name in names}
        where = f"clients of {connected_to(zenoh)}"
    else:
        rendezvous = msgspec.structs.replace(zenoh, mode=Mode.ROUTER, listen=[listen])
        identity = "router"
        commands = service_commands(names, listen, flags)
        uplink = connected_to(rendezvous)
        where = f"at {listen}" + (f", connected to {uplink}" if uplink else "")
    checked(rendezvous, identity)
    warm_once(names, say)
    session = opened(rendezvous, GoalExit.UNAVAILABLE, identity)
    try:
        yield Supervisor(commands, say, output), session, where
    finally:
        session.close()


@contextmanager
def recording(session: Session, path: Path | None, robot: str) -> Iterator[None]:
    """Record ``robot``'s keys from ``session`` to ``path`` for the block (None: nothing)."""
    if path is None:
        yield
        return
    from zenav.replay.recorder import Recorder
    from zenav.replay.recording import RecordingWriter

    try:
        writer = RecordingWriter(path, views=True)
    except OSError as error:
        fail(f"{path}: file: cannot write it ({error.strerror}); fix the path")
    recorder = Recorder(session, writer, robot)
    try:
        yield
    finally:
        recorder.close()


def router(
    listen: Annotated[
        str | None,
        typer.Option(
            help="endpoint to listen on [default: the --zenoh-config file's, else tcp/0.0.0.0:7447]"
        ),
    ] = None,
    connect: Annotated[
        str | None, typer.Option(help="another router to connect to (the other machine's)")
    ] = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
) -> None:
    """Run a Zenoh router (for a robot and a laptop on one network) until Ctrl-C."""
    import signal
    import threading

    from zenav.services.transport import Mode, ZenohSettings, resolve

    settings = ZenohSettings(
        mode=Mode.ROUTER,
        connect=[connect] if connect else None,
        listen=[listen] if listen else None,
        config_file=str(zenoh_config) if zenoh_config else None,
        credentials=str(credentials) if credentials else None,
    )
    checked(settings, "router")
    stop = threading.Event()
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda *_: stop.set())
    session = opened(settings, EXIT_BAD_INPUT, "router")
    endpoints = ", ".join(resolve(settings).listen or [])  # the file's, where it names them
    typer.echo(f"zenav router: listening at {endpoints}")
    try:
        stop.wait()
    finally:
        session.close()


def goal(
    x: Annotated[float, typer.Argument(help="goal x (m, map frame)")],
    y: Annotated[float, typer.Argument(help="goal y (m, map frame)")],
    yaw: Annotated[float, typer.Option(help="goal heading (rad)")] = 0.0,
    robot: Annotated[str, typer.Option(help="robot namespace")] = "robot",
    tolerance: Annotated[float, typer.Option(help="reached within this distance (m)")] = 0.25,
    wait: Annotated[bool, typer.Option(help="follow the goal to its end")] = False,
    timeout: Annotated[float, typer.Option(help="give up waiting after this long (s)")] = 300.0,
    as_json: Annotated[bool, typer.Option("--json", help="print the final status as JSON")] = False,
    connect: ConnectOption = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
) -> None:
    """Send a goal; with --wait, follow it and exit with its typed reason (0: reached)."""
    from zenav.messages import Pose2D
    from zenav.services.client import LOCAL, Client

    for name, value in (("x", x), ("y", y), ("yaw", yaw)):
        if not math.isfinite(value):
            fail(f"{name}: must be a finite number, got {value}; fix the value")
    if not tolerance > 0.0:
        fail(f"tolerance: must be > 0, got {tolerance}; fix the value")
    settings = client_settings(connect, zenoh_config, credentials)
    with Client(opened(settings, GoalExit.UNAVAILABLE), robot, owned=True) as client:
        if not client.wait_for(LOCAL, min(timeout, 10.0)):
            fail(f"no {LOCAL} service for robot {robot!r} at {connected_to(settings)}; start one "
                 "with zenav up", GoalExit.UNAVAILABLE)  # fmt: skip
        target = Pose2D(x, y, yaw)
        if not wait:
            goal_id = client.send_goal(target, tolerance)
            typer.echo(goal_id)
            return
        progress = follow_goal(client, target, tolerance, timeout, quiet=as_json)
    finish_goal(goal_summary(progress), as_json)


def follow_goal(
    client: Client, target: Pose2D, tolerance: float, timeout: float, *, quiet: bool
) -> Progress:
    """Send the goal and follow it to its end, with a progress bar of the distance remaining."""
    from rich.progress import BarColumn, TextColumn
    from rich.progress import Progress as Bar

    from zenav.messages import NavState

    bar = Bar(TextColumn("{task.description}"), BarColumn(), TextColumn("{task.fields[left]}"),
              disable=quiet, transient=False)  # fmt: skip
    task = bar.add_task("planning", total=1.0, left="")

    def show(progress: Progress) -> None:
        status = progress.status
        if status is None:
            return
        left = 0.0 if status.state is NavState.SUCCEEDED else status.distance_remaining_m
        total = max(bar.tasks[0].total or 1.0, left or 0.0, 1e-9)
        done = total - left if left is not None else 0.0
        bar.update(task, total=total, completed=done, description=status.state.value,
                   left=f"{left:.2f} m to go" if left is not None else "")  # fmt: skip

    with bar:
        return client.follow(lambda: client.send_goal(target, tolerance), show, timeout)


def goal_summary(progress: Progress) -> dict[str, object]:
    """The goal's end as ``zenav goal --wait --json`` prints it: ``outcome`` (a wait that timed
    out without a final status is ``timeout``, or ``sensor_timeout`` if the last status said so;
    a goal local-apf no longer knows after a restart is ``lost``), ``time_s``, ``path_length_m``,
    ``replans``, ``message`` and ``goal_id``."""
    status = progress.status
    ended = status is not None and status.state.terminal and status.outcome is not None
    message = status.message if status is not None else ""
    outcome = status.outcome.value if ended and status and status.outcome else "timeout"
    if progress.lost:
        outcome = "lost"
        message = "local-apf restarted during the goal and no longer has it; send it again"
    elif not ended:
        if message.startswith("sensor_timeout"):
            outcome = "sensor_timeout"
        message = "no final status before the wait timed out" + (
            f" (last: {message})" if message else ""
        )
    return {
        "outcome": outcome,
        "time_s": status.time_s if status is not None else None,
        "path_length_m": progress.path_length_m,
        "replans": status.replans if status is not None else 0,
        "message": message,
        "goal_id": status.goal_id if status is not None else None,
    }


def finish_goal(summary: dict[str, object], as_json: bool) -> None:
    """Print the goal's end and exit with its typed reason."""
    outcome, message = str(summary["outcome"]), summary["message"]
    if as_json:
        typer.echo(json.dumps(summary))
    else:
        typer.echo(
            f"{outcome}: {summary['time_s'] or 0.0:.2f} s, {summary['path_length_m']:.2f} m, "
            f"{summary['replans']} replans" + (f" ({message})" if message else "")
        )
    raise typer.Exit(int(GoalExit[outcome.upper()]))


def cancel(
    robot: Annotated[str, typer.Option(help="robot namespace")] = "robot",
    connect: ConnectOption = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
) -> None:
    """Cancel the robot's goal: it stops, and the goal's status says canceled."""
    from zenav.services.client import LOCAL, Client

    settings = client_settings(connect, zenoh_config, credentials)
    with Client(opened(settings, GoalExit.UNAVAILABLE), robot, owned=True) as client:
        if not client.wait_for(LOCAL, 10.0):
            fail(f"no {LOCAL} service for robot {robot!r} at {connected_to(settings)}; start one "
                 "with zenav up", GoalExit.UNAVAILABLE)  # fmt: skip
        client.cancel()
    typer.echo(f"zenav: cancel sent to robot {robot!r}")


def status(
    robot: Annotated[str | None, typer.Option(help="only this robot")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    connect: ConnectOption = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
) -> None:
    """List the live services and robots, their health and each robot's current goal."""
    import msgspec

    from zenav.messages.keys import ANY_HEALTH, RobotKeys
    from zenav.services.client import Client

    settings = client_settings(connect, zenoh_config, credentials)
    with Client(opened(settings, 1), robot or "robot", owned=True) as client:
        key = RobotKeys(robot).any_health if robot else ANY_HEALTH
        client.discover(key)
        healths = client.health(key)
        robots = sorted({h.robot for h in healths})
        goals = {}
        for name in robots:
            client.keys = RobotKeys(name)
            goals[name] = client.status()
    warnings = version_warnings(healths)
    if as_json:
        typer.echo(json.dumps({
            "services": [msgspec.to_builtins(h) for h in healths],
            "goals": {r: msgspec.to_builtins(g) if g else None for r, g in goals.items()},
            "versions_differ": bool(warnings),
            "warnings": warnings,
        }))  # fmt: skip
        return
    if not healths:
        typer.echo(f"zenav status: no services at {connected_to(settings)}")
        raise typer.Exit(1)
    for h in healths:
        rejected = sum(k.rejected for k in h.keys.values())
        typer.echo(
            f"{h.robot}/{h.service}: {h.state}, pid {h.pid}, up {h.uptime_s:.0f} s, "
            f"step p50 {h.loop.p50_ms:.3f} ms p99 {h.loop.p99_ms:.3f} ms, {rejected} rejected, "
            f"zenav {h.zenav_version} zenoh {h.zenoh_version}"
        )
    for name, current in goals.items():
        if current is not None and current.goal_id:
            typer.echo(f"{name}: goal {current.goal_id} {current.state.value}"
                       + (f" ({current.outcome.value})" if current.outcome else ""))  # fmt: skip
    for warning in warnings:
        typer.echo(f"zenav status: warning: {warning}", err=True)


def version_warnings(healths: list[Health]) -> list[str]:
    """One line per robot whose services report different zenav or Zenoh versions, naming
    which run which: the machines of one robot should install the same lock."""
    by_robot: dict[str, dict[str, list[str]]] = {}
    for h in healths:
        version = f"zenav {h.zenav_version} zenoh {h.zenoh_version}"
        by_robot.setdefault(h.robot, {}).setdefault(version, []).append(h.service)
    return [
        f"robot {robot!r} runs different versions: "
        + "; ".join(f"{v} ({', '.join(sorted(names))})" for v, names in sorted(versions.items()))
        + "; install constraints.txt on every machine (python3 bootstrap.py)"
        for robot, versions in sorted(by_robot.items())
        if len(versions) > 1
    ]
