"""The ``zenav`` command line: plan routes, run benchmarks and rebuild the paper's experiments."""

import typer

from zenav.cli import bench, experiment, plan, scenarios, sim

app = typer.Typer(
    name="zenav",
    help="zenav: indoor navigation with improved A*, tangent-arc smoothing and potential fields.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
app.command(name="plan")(plan.plan)
app.command(name="sim")(sim.sim)
app.add_typer(bench.app, name="bench")
app.add_typer(experiment.app, name="experiment")
app.add_typer(scenarios.app, name="scenarios")
