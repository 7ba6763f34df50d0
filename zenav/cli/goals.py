"""``zenav goal|cancel|status``: the commands that talk to a running robot's services.

The services code is imported only when a command runs, so ``zenav --help`` stays free of Zenoh.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager
from enum import IntEnum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from zenav.cli.common import EXIT_BAD_INPUT, EXIT_NO_PATH, echo_json, fail, robot_name
from zenav.cli.session import (
    ConnectOption,
    CredentialsOption,
    ZenohConfigOption,
    client_settings,
    connected_to,
    opened,
)

if TYPE_CHECKING:
    from zenav.messages import Health, Pose2D
    from zenav.services.client import Client, Progress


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


def goal(
    x: Annotated[float, typer.Argument(help="goal x (m, map frame)")],
    y: Annotated[float, typer.Argument(help="goal y (m, map frame)")],
    yaw: Annotated[float, typer.Option(help="goal heading (rad)")] = 0.0,
    robot: Annotated[str, typer.Option(help="robot namespace", callback=robot_name)] = "robot",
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

    for name, value in (("x", x), ("y", y), ("yaw", yaw)):
        if not math.isfinite(value):
            fail(f"{name}: must be a finite number, got {value}; fix the value")
    if not tolerance > 0.0:
        fail(f"tolerance: must be > 0, got {tolerance}; fix the value")
    if not timeout > 0.0:
        fail(f"timeout: must be > 0 s, got {timeout}; fix the value")
    with robot_client(robot, min(timeout, 10.0), connect, zenoh_config, credentials) as client:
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
        if progress.out_of_reach:
            bar.update(task, description="local-apf out of reach (the robot drives on alone)")
            return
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
        if progress.out_of_reach:
            message += "; local-apf was out of reach at the end (stopped, or the link to it cut)"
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
        echo_json(summary)
    else:
        typer.echo(
            f"{outcome}: {summary['time_s'] or 0.0:.2f} s, {summary['path_length_m']:.2f} m, "
            f"{summary['replans']} replans" + (f" ({message})" if message else "")
        )
    raise typer.Exit(int(GoalExit[outcome.upper()]))


@contextmanager
def robot_client(
    robot: str,
    wait_s: float,
    connect: str | None,
    zenoh_config: Path | None,
    credentials: Path | None,
) -> Iterator[Client]:
    """A client of ``robot``'s services once its local-apf is live (within ``wait_s``); none
    live is a one-line error naming where it looked, exit ``UNAVAILABLE``."""
    from zenav.services.client import LOCAL, Client

    settings = client_settings(connect, zenoh_config, credentials)
    with Client(opened(settings, GoalExit.UNAVAILABLE), robot, owned=True) as client:
        if not client.wait_for(LOCAL, wait_s):
            others = live_robots(client)
            fix = (
                f"live: {', '.join(others)}; pick one with --robot"
                if others
                else ("start one with zenav up")
            )
            where = connected_to(settings)
            fail(f"no {LOCAL} service for robot {robot!r} at {where}; {fix}", GoalExit.UNAVAILABLE)
        yield client


def live_robots(client: Client) -> list[str]:
    """The robots with a service live on ``client``'s network, by name."""
    from zenav.messages.keys import ANY_HEALTH

    client.discover(ANY_HEALTH)
    return sorted({h.robot for h in client.health(ANY_HEALTH)})


def cancel(
    robot: Annotated[str, typer.Option(help="robot namespace", callback=robot_name)] = "robot",
    connect: ConnectOption = None,
    zenoh_config: ZenohConfigOption = None,
    credentials: CredentialsOption = None,
) -> None:
    """Cancel the robot's goal: it stops, and the goal's status says canceled."""
    with robot_client(robot, 10.0, connect, zenoh_config, credentials) as client:
        client.cancel()
    typer.echo(f"zenav: cancel sent to robot {robot!r}")


def status(
    robot: Annotated[str | None, typer.Option(help="only this robot", callback=robot_name)] = None,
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
        others = live_robots(client) if robot and not healths else []
        robots = sorted({h.robot for h in healths})
        goals = {}
        for name in robots:
            client.keys = RobotKeys(name)
            goals[name] = client.status()
    differ = version_warnings(healths)
    warnings = differ + duplicate_warnings(healths)
    if as_json:
        echo_json({
            "services": [msgspec.to_builtins(h) for h in healths],
            "goals": {r: msgspec.to_builtins(g) if g else None for r, g in goals.items()},
            "versions_differ": bool(differ),
            "warnings": warnings,
        })  # fmt: skip
        return
    if not healths:
        where = connected_to(settings)
        if others:
            typer.echo(f"zenav status: no robot {robot!r} at {where}; live: {', '.join(others)}")
        else:
            typer.echo(f"zenav status: no services at {where}")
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


def duplicate_warnings(healths: list[Health]) -> list[str]:
    """One line per service that runs more than once for one robot: two local-apf services both
    take its goals and command it, two bridges both drive it."""
    pids: dict[tuple[str, str], list[int]] = {}
    for h in healths:
        pids.setdefault((h.robot, h.service), []).append(h.pid)
    return [
        f"robot {robot!r} runs {len(found)} {service} services (pids "
        f"{', '.join(map(str, sorted(found)))}): each acts on the robot alone; stop all but one"
        for (robot, service), found in sorted(pids.items())
        if len(found) > 1
    ]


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
