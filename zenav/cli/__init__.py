"""The ``zenav`` command line: plan routes, run benchmarks and rebuild the paper's experiments."""

import typer

from zenav.cli import bench, demo, experiment, goals, plan, recordings, scenarios, services, sim

app = typer.Typer(
    name="zenav",
    help="zenav: indoor navigation with improved A*, tangent-arc smoothing and potential fields.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
app.command(name="demo")(demo.demo)
app.command(name="plan")(plan.plan)
app.command(name="sim")(sim.sim)
app.command(name="run")(services.run)
app.command(name="up")(services.up)
app.command(name="router")(services.router)
app.command(name="goal")(goals.goal)
app.command(name="cancel")(goals.cancel)
app.command(name="status")(goals.status)
app.command(name="record")(recordings.record)
app.command(name="info")(recordings.info)
app.command(name="view")(recordings.view)
app.command(name="replay")(recordings.replay)
app.add_typer(recordings.import_app, name="import")
app.add_typer(bench.app, name="bench")
app.add_typer(experiment.app, name="experiment")
app.add_typer(scenarios.app, name="scenarios")
