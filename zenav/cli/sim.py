"""``zenav sim``: one scenario in the built-in simulator, with the paper's planners."""

from __future__ import annotations

import functools
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, cast

import typer

from zenav.choices import PlannerName, SimMode
from zenav.cli.common import check_plot, echo_json, fail

if TYPE_CHECKING:
    from zenav.replay.recorder import Recorder
    from zenav.sim.scenario import Scenario

EXIT_NOT_REACHED = 1


def sim(
    scenario_path: Annotated[Path, typer.Argument(metavar="SCENARIO.yaml")],
    planner: Annotated[PlannerName, typer.Option(help="local/global planner")] = PlannerName.HYBRID,
    mode: Annotated[
        SimMode | None, typer.Option(help="kinematic robot or the paper's fixed-step point robot")
    ] = None,
    seed: Annotated[int | None, typer.Option(min=0, help="override the scenario's seed")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    plot: Annotated[Path | None, typer.Option(help="write a PNG plot here")] = None,
    record: Annotated[
        Path | None,
        typer.Option(help="also record the run, through the services in lockstep, to this MCAP"),
    ] = None,
) -> None:
    """Simulate one scenario to its outcome: reached, collision, timeout, stuck or no_path.

    Exits 0 when the goal is reached, 1 for any other outcome, 2 for a bad scenario file.
    """
    from zenav.mapio import MapError
    from zenav.navigation.outcome import Outcome
    from zenav.sim.runner import RunSettings, run
    from zenav.sim.scenario import ScenarioError, load_scenario

    check_plot("--plot", plot)
    if record is not None and (planner is not PlannerName.HYBRID or seed is not None or mode):
        fail("record: the services run the scenario as it is with the hybrid; drop --planner, "
             "--seed and --mode, or --record")  # fmt: skip
    try:
        scenario = load_scenario(scenario_path)
        result = run(scenario, RunSettings(planner=planner, mode=mode, seed=seed))
    except (ScenarioError, MapError) as error:  # the scenario file, or the map it names
        fail(str(error))
    if record is not None:
        _record_through_services(scenario_path, scenario, record)
    if plot is not None:
        from zenav.plotting import plot_run

        plot_run(scenario.load_map(), result, plot)
    summary = result.summary(trajectory=as_json)
    if as_json:
        echo_json(summary)
    else:
        gap, step = summary["min_obstacle_clearance_m"], summary["control_step_ms_p50"]
        typer.echo(
            f"{summary['outcome']}: {summary['time_s']:.2f} s, {summary['path_length_m']:.2f} m, "
            f"{summary['cycles']} cycles, min clearance {summary['min_clearance_m']:.3f} m "
            f"(to obstacles {'none' if gap is None else f'{gap:.3f} m'}), "
            f"{summary['collisions']} collisions ({summary['collision_moving']} with an obstacle "
            f"while moving, {summary['collision_at_rest']} at rest), {summary['replans']} "
            f"replans, "
            + ("no control cycle" if step is None else f"control step p50 {step:.3f} ms")
            + (f"; {result.reason}" if result.reason else "")
        )
    if result.outcome is not Outcome.REACHED:
        raise typer.Exit(EXIT_NOT_REACHED)


def _record_through_services(path: Path, scenario: Scenario, record: Path) -> None:
    """Record the same run through the four services in lockstep, which drive exactly
    ``zenav sim``'s trajectory (tests/test_services.py), so the file holds the wire messages."""
    from zenav.cli.goals import follow_goal
    from zenav.cli.services import recorded_to_end, recording
    from zenav.messages import Pose2D
    from zenav.services.launch import PROFILES, Profile
    from zenav.services.local_net import NetworkError, local_network

    names = [service.value for service in PROFILES[Profile.ALL]]
    flags = ["--scenario", str(path.resolve()), "--lockstep"]
    x, y = scenario.goal
    record_from = functools.partial(recording, path=record, robot="robot")
    try:
        with local_network(names, flags, attach=record_from) as net:  # recording from the start
            budget = scenario.timeout + 60.0
            progress = follow_goal(
                net.client, Pose2D(x, y), scenario.goal_tolerance, budget, quiet=True
            )
            recorded_to_end(cast("Recorder | None", net.attached), progress, net.keys)
    except NetworkError as error:
        fail(f"record: {str(error).splitlines()[0]}")
