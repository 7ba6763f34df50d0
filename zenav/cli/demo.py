"""``zenav demo``: zenav's main job, through its services.

It starts ``zenav up`` on the office map with the simulator (four processes, peers on a private
loopback port, no router and no robot), sends the scenario's goal, out of an office through its
doorway and past a person walking across the corridor, exactly as ``zenav goal --wait`` does,
shows its progress, then prints a summary and plots what the services saw.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, cast

import numpy as np
import typer

from zenav.cli.common import check_plot, fail
from zenav.cli.goals import GoalExit, finish_goal, follow_goal, goal_summary
from zenav.cli.services import RecordOption, check_speed, recorded_to_end, recording
from zenav.shipped import scenarios_folder

if TYPE_CHECKING:
    from zenav.grid import OccupancyGrid
    from zenav.replay.recorder import Recorder
    from zenav.services.client import Progress

DEMO_SCENARIO = Path("demo") / "office_doorway.yaml"
"""The demo's scenario, in the shipped scenarios folder."""
START_TIMEOUT_S = 90.0
"""Wall time the four services get to start (a first run compiles the numba kernels)."""


def demo(
    speed: Annotated[
        float, typer.Option(help="simulated seconds per wall second (1: real time)")
    ] = 4.0,
    lockstep: Annotated[
        bool, typer.Option(help="step the simulator on each cmd_vel instead (deterministic)")
    ] = False,
    plot: Annotated[Path, typer.Option(help="write the mission's plot here")] = Path(
        "out/demo.png"
    ),
    log: Annotated[Path, typer.Option(help="write the services' log lines here")] = Path(
        "out/demo-services.log"
    ),
    as_json: Annotated[bool, typer.Option("--json", help="print the summary as JSON")] = False,
    record: RecordOption = None,
) -> None:
    """Run the demo mission through the four services; exit with the goal's typed reason."""
    from zenav.messages import Pose2D
    from zenav.services.launch import PROFILES, Profile
    from zenav.services.local_net import NetworkError, local_network
    from zenav.sim.scenario import load_scenario

    check_plot("--plot", plot)
    if not lockstep:
        check_speed(speed, lockstep)
    scenario_path = scenarios_folder() / DEMO_SCENARIO
    scenario = load_scenario(scenario_path)
    names = [service.value for service in PROFILES[Profile.ALL]]
    pace_flags = ["--lockstep"] if lockstep else ["--speed", repr(speed)]
    flags = ["--scenario", str(scenario_path), *pace_flags]
    log.parent.mkdir(parents=True, exist_ok=True)

    def say(line: str) -> None:
        if not as_json:
            typer.echo(f"zenav demo: {line}")

    pace = "lockstep" if lockstep else f"{speed:g}x real time"
    say(f"{scenario.name}: {', '.join(names)}, {pace}; their log: {log}")
    x, y = scenario.goal
    wall_budget = scenario.timeout / (1.0 if lockstep else speed) + 60.0
    try:
        record_from = functools.partial(recording, path=record, robot="robot")
        with (
            log.open("w+b") as output,
            local_network(names, flags, start_timeout_s=START_TIMEOUT_S, output=output, say=say,
                          attach=record_from) as net,  # recording from the start
        ):  # fmt: skip
            say(f"goal ({x:g}, {y:g}) from ({scenario.start.x:g}, {scenario.start.y:g})")
            progress = follow_goal(net.client, Pose2D(x, y), scenario.goal_tolerance,
                                   wall_budget, quiet=as_json)  # fmt: skip
            recorded_to_end(cast("Recorder | None", net.attached), progress, net.keys)
    except NetworkError as error:
        fail(f"{str(error).splitlines()[0]}; see {log}", GoalExit.UNAVAILABLE)
    summary = goal_summary(progress)
    _plot(scenario.load_map(), progress, summary, plot, scenario.name)
    say(f"plot: {plot}")
    finish_goal(summary, as_json)


def _plot(
    grid: OccupancyGrid, progress: Progress, summary: dict[str, object], path: Path, name: str
) -> None:
    """The map, the goal's first route, the trail driven and the obstacles tracked."""
    from zenav.plotting import plot_mission

    first = progress.routes[0] if progress.routes else None
    none = np.empty((0, 2))
    plot_mission(
        grid,
        first.path_array() if first else none,
        first.key_nodes_array() if first else none,
        np.asarray(progress.trail, dtype=float).reshape(-1, 2),
        [np.asarray(track) for track in progress.tracks.values() if len(track) > 1],
        path,
        label=f"hybrid via services: {summary['outcome']}, {progress.path_length_m:.2f} m",
        title=f"zenav demo: {name}",
    )
