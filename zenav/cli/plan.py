"""``zenav plan``: one global plan on a map, as text, JSON or a Fig. 3 style plot."""

from pathlib import Path
from typing import Annotated

import typer

from zenav.choices import Heuristic
from zenav.cli.common import (
    EXIT_NO_PATH,
    check_plot,
    check_point,
    echo_json,
    fail,
    open_map,
    say_if_compiled,
)

BAD_REQUEST = {  # keyed by zenav.planning.astar.PlanStatus values
    "start_outside_map": (
        "--start",
        "is outside the map {extent}",
        "pick a point inside it",
    ),
    "goal_outside_map": (
        "--goal",
        "is outside the map {extent}",
        "pick a point inside it",
    ),
    "start_occupied": (
        "--start",
        "is in an obstacle or within --robot-radius of one",
        "move it into free space or lower --robot-radius",
    ),
    "goal_occupied": (
        "--goal",
        "is in an obstacle or within --robot-radius of one",
        "move it, lower --robot-radius or allow --goal-tolerance",
    ),
}
"""What to tell the user for each bad request: the option, the problem and the fix."""


def plan(
    map_path: Annotated[
        Path, typer.Argument(metavar="MAP", help="map_server YAML or Moving AI .map")
    ],
    start: Annotated[tuple[float, float], typer.Option(help="start X Y (m; cells for .map)")],
    goal: Annotated[tuple[float, float], typer.Option(help="goal X Y (m; cells for .map)")],
    heuristic: Annotated[Heuristic, typer.Option(help="A* heuristic")] = Heuristic.OCTILE,
    cost_weight: Annotated[
        float, typer.Option(min=0.0, help="weight of the inflation cost per step (0: binary grid)")
    ] = 0.0,
    algorithm: Annotated[
        str,
        typer.Option(
            help="grid search: astar, jps (jump points: same optimal cost, binary grid only), "
            "or auto (jps where it applies)"
        ),
    ] = "auto",
    prune: Annotated[bool, typer.Option(help="keep only key nodes")] = True,
    smooth: Annotated[bool, typer.Option(help="tangent-arc smoothing of every turn")] = True,
    robot_radius: Annotated[
        float | None, typer.Option(min=0.0, help="inscribed radius, m [0.22; 0 for .map]")
    ] = None,
    inflation_radius: Annotated[
        float | None, typer.Option(min=0.0, help="inflation radius, m [0.55; 0 for .map]")
    ] = None,
    cost_scaling_factor: Annotated[float, typer.Option(min=0.0, help="inflation decay")] = 10.0,
    unknown_lethal: Annotated[bool, typer.Option(help="treat unknown cells as obstacles")] = False,
    goal_tolerance: Annotated[
        float | None, typer.Option(min=0.0, help="use the nearest free cell within this distance")
    ] = None,
    min_turn_radius: Annotated[float, typer.Option(min=0.0, help="smallest arc radius, m")] = 0.0,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
    plot: Annotated[Path | None, typer.Option(help="write a PNG plot here")] = None,
) -> None:
    """Plan a global path: A*, key nodes, then angle-bisector tangent-arc smoothing."""
    from zenav.costmap import InflationParams, inflate
    from zenav.planning.global_planner import GlobalPlannerParams, plan_path

    check_point("--start", start)
    check_point("--goal", goal)
    check_plot("--plot", plot)
    grid = open_map(map_path)
    # Moving AI maps are benchmarks for a point agent: no footprint unless one is asked for.
    point_agent = map_path.suffix == ".map"
    inflation = InflationParams(
        robot_radius=robot_radius if robot_radius is not None else (0.0 if point_agent else 0.22),
        inflation_radius=(
            inflation_radius if inflation_radius is not None else (0.0 if point_agent else 0.55)
        ),
        cost_scaling_factor=cost_scaling_factor,
        allow_unknown=not unknown_lethal,
    )
    if algorithm not in ("auto", "astar", "jps"):
        fail(f"--algorithm: unknown search {algorithm!r}; use auto, astar or jps")
    if algorithm == "jps" and cost_weight != 0.0:
        fail(f"--algorithm: jps needs a binary grid but --cost-weight is {cost_weight:g}")
    params = GlobalPlannerParams(
        heuristic=heuristic,
        cost_weight=cost_weight,
        algorithm=algorithm,  # type: ignore[arg-type]  # checked above
        prune=prune,
        smooth=smooth,
        goal_tolerance=goal_tolerance,
        min_turn_radius=min_turn_radius,
    )
    costmap = inflate(grid, inflation)
    say_if_compiled()
    result = plan_path(costmap, start, goal, params)

    if plot is not None and result.ok:
        from zenav.plotting import plot_global_plan

        plot_global_plan(costmap, result, plot, title=map_path.name)
    summary = result.summary()
    if as_json:
        echo_json(summary)
    elif result.ok:
        typer.echo(
            f"{result.status.value}: length {summary['length_m']:.3f} m, "
            f"cost {summary['cost']:.3f}, "
            f"{summary['expansions']} expansions in {summary['plan_time_ms']:.2f} ms, "
            f"{len(result.key_nodes)} key nodes, {summary['turning_points']} turning points, "
            f"min clearance {summary['min_clearance_m']:.3f} m"
            + (
                f"; goal moved to {result.goal[0]:.2f}, {result.goal[1]:.2f}"
                if result.grid_plan.goal_adjusted
                else ""
            )
            + (f"; plot: {plot}" if plot is not None else "")
        )
    if not result.ok:
        request = BAD_REQUEST.get(result.status)
        if request is None:  # no_valid_path: the goal lies in another free region
            grid_plan = result.grid_plan
            fail(
                f"{map_path}: --goal: no path from ({start[0]:g}, {start[1]:g}) to ({goal[0]:g}, "
                f"{goal[1]:g}), cells {grid_plan.start} to {grid_plan.goal} (row, column); pick a "
                "goal the start connects to, or lower --robot-radius",
                EXIT_NO_PATH,
            )
        option, problem, fix = request
        x, y = start if option == "--start" else goal
        xmin, xmax, ymin, ymax = grid.extent
        extent = f"(x in [{xmin:g}, {xmax:g}), y in [{ymin:g}, {ymax:g}))"
        fail(f"{map_path}: {option}: ({x:g}, {y:g}) {problem.format(extent=extent)}; {fix}")
