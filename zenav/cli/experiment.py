"""``zenav experiment``: rebuild the paper's tables on zenav's shipped maps."""

from pathlib import Path
from typing import Annotated

import typer

from zenav.cli.common import fail, open_map
from zenav.shipped import maps_folder

GRID30 = maps_folder() / "grid30.yaml"
"""The shipped grid of Table I, wherever zenav is installed."""

app = typer.Typer(help="Rebuild the paper's tables as markdown.", no_args_is_help=True)


@app.command()
def table1(
    map_path: Annotated[Path, typer.Option("--map", help="the 30 x 30 m, 1 m grid")] = GRID30,
    start: Annotated[tuple[float, float], typer.Option(help="start X Y, m")] = (1.5, 1.5),
    goal: Annotated[tuple[float, float], typer.Option(help="goal X Y, m")] = (28.5, 28.5),
    repeats: Annotated[int, typer.Option(min=1, help="runs per variant for the median time")] = 25,
) -> None:
    """Table I: traditional A* vs improved A* (path length, time, expansions, turning points)."""
    from zenav.costmap import InflationParams, inflate
    from zenav.experiments import table1 as table1_experiment

    grid = open_map(map_path)
    # The paper's grid is binary and its robot a point: cells are either free or obstacles.
    costmap = inflate(grid, InflationParams(robot_radius=0.0, inflation_radius=0.0))
    try:
        rows = table1_experiment.measure(costmap, start, goal, repeats)
    except ValueError as error:
        fail(f"{map_path}: {error}")
    typer.echo(table1_experiment.render(rows))


@app.command()
def paper(
    table: Annotated[
        list[str] | None, typer.Option(help="only these tables: I, II, III, fig10, IV")
    ] = None,
) -> None:
    """Tables I-IV (and Fig. 10) on the shipped scenarios, each claim marked holds or not."""
    from zenav.experiments.paper import TABLES

    names = table or list(TABLES)
    unknown = [name for name in names if name not in TABLES]
    if unknown:
        fail(f"--table: unknown table {unknown[0]!r}; use one of {', '.join(TABLES)}")
    for name in names:
        typer.echo(TABLES[name]() + "\n")
