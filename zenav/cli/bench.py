"""``zenav bench``: planner benchmarks on third-party data, the services' latency, and a fleet."""

import dataclasses
import os
from pathlib import Path
from typing import Annotated

import typer

from zenav.choices import PlannerName
from zenav.cli.common import EXIT_NO_PATH, echo_json, fail, progress_bar, say_if_compiled

app = typer.Typer(
    help="Benchmarks on third-party data, and the services' latency and fleet over Zenoh.",
    no_args_is_help=True,
)


@app.command()
def movingai(
    map_path: Annotated[Path, typer.Argument(metavar="MAP.map", help="Moving AI octile map")],
    scen_path: Annotated[Path, typer.Argument(metavar="SCEN.scen", help="its scenario file")],
    limit: Annotated[int | None, typer.Option(min=1, help="run only the first N scenarios")] = None,
    algorithm: Annotated[
        str,
        typer.Option(
            help="grid search: astar, jps (JPS+ on the map), or auto (as zenav plan: jps)"
        ),
    ] = "auto",
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """Plan every scenario and compare each cost with the scenario's optimal length."""
    from zenav.planning.global_planner import GlobalPlannerParams
    from zenav.planning.movingai_bench import run_movingai

    if algorithm not in ("auto", "astar", "jps"):
        fail(f"--algorithm: unknown search {algorithm!r}; use auto, astar or jps")
    search = GlobalPlannerParams(algorithm=algorithm).search  # type: ignore[arg-type]  # checked
    say_if_compiled()
    try:
        report = run_movingai(map_path, scen_path, limit=limit, algorithm=search)
    except ValueError as error:  # MapError, or a scenario file for another map
        fail(str(error))
    if report.total == 0:
        fail(f"{scen_path}: no scenarios after its 'version 1' line; a .scen file lists one "
             "a line (bucket, map, size, start, goal, optimal length)")  # fmt: skip
    if as_json:
        summary = {
            "map": report.map_name,
            "algorithm": report.algorithm,
            "scenarios": report.checked,
            "total": report.total,
            "mismatches": len(report.mismatches),
            "mismatched": [dataclasses.asdict(m) for m in report.mismatches],
            "max_error": report.max_error,
            "median_ms": report.median_ms,
            "median_ms_by_class": report.median_ms_by_class,
            "expansions_per_s": report.expansions_per_s,
        }
        echo_json(summary)
    else:
        typer.echo(
            f"{report.map_name} ({report.algorithm}): {report.checked}/{report.total} scenarios, "
            f"{len(report.mismatches)} mismatches (max error {report.max_error:.2e}), "
            f"median {report.median_ms:.3f} ms, {report.expansions_per_s:,.0f} expansions/s"
        )
        for m in report.mismatches:
            typer.echo(f"  #{m.index} {m.start} -> {m.goal}: expected {m.expected}, got {m.got}")
    if report.mismatches:
        raise typer.Exit(EXIT_NO_PATH)


@app.command()
def nav(
    scenarios: Annotated[
        list[Path],
        typer.Argument(
            metavar="SCENARIO...", help="scenario YAML files, or a set's folder or index.yaml"
        ),
    ],
    planner: Annotated[
        list[PlannerName] | None, typer.Option(help="planner to run (repeat for several)")
    ] = None,
    oracle: Annotated[
        bool,
        typer.Option(
            help="compare with the space-time oracle on the scenarios with moving obstacles"
        ),
    ] = True,
    oracle_gap: Annotated[
        float,
        typer.Option(
            min=0.0,
            max=1.0,
            help="the gap (m) the oracle keeps to moving obstacles (0: only no contact)",
        ),
    ] = 0.0,
    jobs: Annotated[int, typer.Option(min=1, help="worker processes")] = os.cpu_count() or 1,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """Run a batch of scenarios and tabulate outcome rates, median time, length and clearance,
    contacts and clearance to obstacles, and the time against the space-time oracle; with
    several planners, the first against each other on the scenarios both reached."""
    from zenav.choices import ScenarioKind
    from zenav.experiments.navbench import (
        paired,
        render,
        render_obstacles,
        render_paired,
        run_batch,
        tabulate,
    )
    from zenav.experiments.oracle_bench import against_oracle, render_oracle, run_oracles
    from zenav.mapio import MapError
    from zenav.sim.scenario import ScenarioError, load_scenario
    from zenav.sim.scenario_sets import scenario_files

    planners = planner or [PlannerName.HYBRID]
    try:
        scenarios = scenario_files(scenarios)
        moving = [p for p in scenarios if load_scenario(p).kind is ScenarioKind.DYNAMIC]
        asked = moving if oracle else []
        total = len(scenarios) * len(planners) + len(asked)
        with progress_bar("simulating", total, disable=as_json) as tick:
            rows = run_batch(scenarios, planners, jobs=jobs, progress=tick)
            answers = run_oracles(asked, jobs=jobs, gap=oracle_gap, progress=tick)
    except (ScenarioError, MapError) as error:  # a scenario file, or the map it names
        fail(str(error))
    table = tabulate(rows)
    pairs = paired(rows, planners[0].value) if len(set(planners)) > 1 else []
    limits = against_oracle(rows, answers) if answers else []
    if as_json:
        out = {
            "table": table,
            "paired": pairs,
            "against_oracle": limits,
            "runs": [r.__dict__ for r in rows],
            "oracle": [a.__dict__ for a in answers],
        }
        echo_json(out)
        return
    typer.echo(render(table))
    if any(r["obstacle_runs"] for r in table):
        typer.echo("\n" + render_obstacles(table))
    if limits:
        typer.echo("\n" + render_oracle(limits))
    if pairs:
        typer.echo("\n" + render_paired(pairs))


@app.command()
def latency(
    beams: Annotated[int, typer.Option(min=1, help="lidar beams per scan")] = 720,
    rate: Annotated[float, typer.Option(min=1.0, help="scans and odometry per second (Hz)")] = 20.0,
    seconds: Annotated[
        float, typer.Option(min=0.5, help="measured wall seconds (>= 1000 frames: a clean step)")
    ] = 50.0,
    scenario: Annotated[
        Path | None, typer.Option(help="scenario [default: the demo, office_doorway]")
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """scan -> cmd_vel across processes over loopback (map, global-planner and local-apf as
    ``zenav run`` processes, this one the robot), against the same frames in-process."""
    from zenav.services.latency import as_builtins, measure, render
    from zenav.services.local_net import NetworkError

    if scenario is not None and not scenario.is_file():
        fail(f"{scenario}: file: not found; give an existing scenario YAML file")
    try:
        report = measure(scenario, beams=beams, rate_hz=rate, seconds=seconds)
    except NetworkError as error:
        fail(f"services: {error}")
    if as_json:
        echo_json(as_builtins(report))
    else:
        typer.echo(render(report))


@app.command()
def replay(
    minutes: Annotated[float, typer.Option(min=0.1, help="length of the recording")] = 10.0,
    repeats: Annotated[
        int, typer.Option(min=1, help="replays (each with its baseline); medians reported")
    ] = 3,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """Lockstep replay of a long recording (50 Hz odometry, 10 Hz scans) through global-planner
    and local-apf processes: recorded seconds per wall second, against in-process (medians of
    ``--repeats`` runs: the machine's speed moves minute to minute)."""
    from zenav.replay.robot_side import ReplayError
    from zenav.replay.throughput import as_builtins, measure, render
    from zenav.services.local_net import NetworkError

    try:
        total = round(minutes * 3000) * repeats
        with progress_bar("replaying", total, disable=as_json) as tick:
            report = measure(minutes, lambda done, total: tick(done), repeats)
    except (NetworkError, ReplayError) as error:
        fail(f"services: {str(error).splitlines()[0]}")
    if as_json:
        echo_json(as_builtins(report))
    else:
        typer.echo(render(report))


@app.command()
def fleet(
    min_robots: Annotated[int, typer.Option(min=1, help="the first fleet tried")] = 1,
    max_robots: Annotated[int, typer.Option(min=1, help="the largest fleet tried")] = 8,
    seconds: Annotated[float, typer.Option(min=1.0, help="measured wall seconds per fleet")] = 15.0,
    scenario: Annotated[
        Path | None, typer.Option(help="scenario [default: the demo, office_doorway]")
    ] = None,
    as_json: Annotated[bool, typer.Option("--json", help="print one JSON object")] = False,
) -> None:
    """N robots (each its own robot-bridge and local-apf) sharing one map and one global-planner,
    N = 1, 2, ...: the largest N whose control holds its rate with under 1 % missed deadlines."""
    from zenav.services.fleet import as_builtins, measure, render
    from zenav.services.local_net import NetworkError

    if scenario is not None and not scenario.is_file():
        fail(f"{scenario}: file: not found; give an existing scenario YAML file")
    if min_robots > max_robots:
        fail(f"--min-robots: {min_robots} is over --max-robots {max_robots}; lower it")
    say = (lambda line: None) if as_json else (lambda line: typer.echo(line, err=True))
    try:
        report = measure(
            scenario, min_robots=min_robots, max_robots=max_robots, seconds=seconds, say=say
        )
    except NetworkError as error:
        fail(f"services: {str(error).splitlines()[0]}")
    if as_json:
        echo_json(as_builtins(report))
    else:
        typer.echo(render(report))
