"""``zenav sim``: one scenario in the built-in simulator, with the paper's planners."""

import json
from pathlib import Path
from typing import Annotated

import typer

from zenav.choices import PlannerName, SimMode
from zenav.cli.common import fail

EXIT_NOT_REACHED = 1


def sim(
    scenario_path: Annotated[Path, typer.Argument(metavar="SCENARIO.yaml")],
    planner: Annotated[PlannerName, typer.Option(help="local/global planner")] = PlannerName.HYBRID,
    mode: Annotated[
        SimMode | None, typer.Option(help="kinematic robot or the paper's fixed-step point robot")
    ] = None,
    seed: Annotated[int | None, typer.Option(help="override the scenario's seed")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    plot: Annotated[Path | None, typer.Option(help="write a PNG plot here")] = None,
) -> None:
    """Simulate one scenario to its outcome: reached, collision, timeout, stuck or no_path.

    Exits 0 when the goal is reached, 1 for any other outcome, 2 for a bad scenario file.
    """
    from zenav.mapio import MapError
    from zenav.navigation.outcome import Outcome
    from zenav.sim.runner import RunSettings, run
    from zenav.sim.scenario import ScenarioError, load_scenario

    try:
        scenario = load_scenario(scenario_path)
        result = run(scenario, RunSettings(planner=planner, mode=mode, seed=seed))
    except (ScenarioError, MapError) as error:  # the scenario file, or the map it names
        fail(str(error))
    if plot is not None:
        from zenav.plotting import plot_run

        plot_run(scenario.load_map(), result, plot)
    summary = result.summary(trajectory=as_json)
    if as_json:
        typer.echo(json.dumps(summary))
    else:
        typer.echo(
            f"{summary['outcome']}: {summary['time_s']:.2f} s, {summary['path_length_m']:.2f} m, "
            f"{summary['cycles']} cycles, min clearance {summary['min_clearance_m']:.3f} m, "
            f"{summary['collisions']} collisions, {summary['replans']} replans, control step "
            f"p50 {summary['control_step_ms_p50']:.3f} ms"
        )
    if result.outcome is not Outcome.REACHED:
        raise typer.Exit(EXIT_NOT_REACHED)
