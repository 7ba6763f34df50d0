"""``zenav scenarios``: write the seeded benchmark scenario set and its random-room maps."""

import os
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from zenav.choices import ScenarioFamily
from zenav.cli.common import fail, open_map
from zenav.shipped import DATA_VARIABLE, data_folder_origin, data_path, maps_folder

if TYPE_CHECKING:
    from zenav.grid import OccupancyGrid
    from zenav.sim.generate import GeneratedScenario

OFFICE = maps_folder() / "office.yaml"
"""The shipped office map, wherever zenav is installed."""

app = typer.Typer(help="Benchmark scenario sets.", no_args_is_help=True)


@app.callback()
def scenarios() -> None:
    """Benchmark scenario sets (keeps ``generate`` a subcommand)."""


def _relative(target: Path, start: Path) -> str:
    """``target`` relative to the folder ``start``, POSIX-style (symlinks are not resolved)."""
    return Path(os.path.relpath(os.path.abspath(target), os.path.abspath(start))).as_posix()


def _dump(data: Any, path: Path, flow: bool | None = None) -> None:
    """YAML in the given key order; ``flow=None`` writes lists of numbers inline."""
    import yaml

    path.write_text(yaml.safe_dump(data, sort_keys=False, default_flow_style=flow), "utf-8")


def write_set(
    items: "list[GeneratedScenario]", seed: int, out: Path, maps_out: Path, office_map: Path
) -> list[Path]:
    """Write the maps the set draws (rooms, corridors), scenario YAMLs and the index; return the
    written files. A scenario names its map relative to itself, or as ``map_ref`` has it."""
    from zenav.mapio import save_map
    from zenav.sim.scenario_sets import INDEX

    out.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    map_files: dict[str, Path] = {"office": office_map}
    for item in items:
        if item.grid is not None and item.map_name not in map_files:
            maps_out.mkdir(parents=True, exist_ok=True)
            yaml_path = maps_out / f"{item.map_name}.yaml"
            written += [yaml_path, save_map(item.grid, yaml_path)]
            map_files[item.map_name] = yaml_path
    entries = []
    for item in items:
        map_path = item.map_ref or _relative(map_files[item.map_name], out)
        path = out / f"{item.name}.yaml"
        _dump(item.with_map(map_path), path)
        written.append(path)
        obstacles = len(item.scenario.get("obstacles", []))
        entries.append(
            {"file": path.name, "map": map_path, "kind": str(item.kind), "obstacles": obstacles}
        )
    index = out / INDEX
    _dump({"seed": seed, "count": len(items), "scenarios": entries}, index, flow=False)
    return [*written, index]


def load_buildings(family: ScenarioFamily) -> "dict[str, OccupancyGrid]":
    """The building maps ``family`` draws on, read from the data folder (exit 2 if missing)."""
    from zenav.sim.families import building_maps

    grids = {}
    for name, ref in building_maps(family).items():
        path = data_path(ref)
        if path is None or not path.is_file():
            fail(
                f"{ref}: file: not found ({data_folder_origin()}); set {DATA_VARIABLE} to the "
                "third-party data folder (the one holding SOURCES.md)"
            )
        grids[name] = open_map(path)
    return grids


@app.command()
def generate(
    family: Annotated[
        ScenarioFamily | None,
        typer.Option(help="a scenario family instead of the generated benchmark set"),
    ] = None,
    count: Annotated[
        int | None,
        typer.Option(min=1, help="number of scenarios [default: 200, or the family's set size]"),
    ] = None,
    seed: Annotated[int, typer.Option(min=0, help="seed of the whole set")] = 0,
    out: Annotated[
        Path | None,
        typer.Option(help="folder for the scenario YAMLs [default: scenarios/generated or FAMILY]"),
    ] = None,
    maps_out: Annotated[
        Path | None,
        typer.Option(
            help="folder for the drawn maps [default: OUT/maps with --out, else maps/generated"
            " or FAMILY]"
        ),
    ] = None,
    office_map: Annotated[Path, typer.Option(help="the office map (generated set)")] = OFFICE,
) -> None:
    """Generate half office, half random-room scenarios: half with moving obstacles, a quarter
    with standing unmapped ones, a quarter with none; or, with --family, a family's set
    (scenarios/README.md describes each)."""
    from zenav.sim.generate import GenerationError, generate_scenarios

    folder = "generated" if family is None else str(family)
    if maps_out is None:  # a set written elsewhere keeps its maps beside it, not over the repo's
        maps_out = Path("maps") / folder if out is None else out / "maps"
    out = out or Path("scenarios") / folder
    for option, path in (("--out", out), ("--maps-out", maps_out)):
        if path.exists() and not path.is_dir():
            fail(f"{option}: {path}: a file, not a folder; give a folder for the set")
    if family is not None and office_map != OFFICE:
        fail(f"office-map: {office_map}: only the generated set (no --family) uses it; drop it")
    try:
        if family is None:
            items = generate_scenarios(seed, count or 200, open_map(office_map))
        else:
            from zenav.sim.families import COMMITTED_COUNT, generate_family

            buildings = load_buildings(family)
            items = generate_family(family, seed, count or COMMITTED_COUNT[family], buildings)
    except GenerationError as error:
        where = f"{office_map}: " if family is None else ""
        fail(f"{where}{error}")
    written = write_set(items, seed, out, maps_out, office_map)
    kinds = ", ".join(
        f"{sum(item.kind == kind for item in items)} {kind}"
        for kind in dict.fromkeys(item.kind for item in items)
    )
    drawn = len({item.map_name for item in items if item.grid is not None})
    named = sorted({item.map_name for item in items if item.grid is None})
    size_kb = sum(path.stat().st_size for path in written) / 1024
    typer.echo(
        f"{len(items)} {folder} scenarios ({kinds}) on {drawn} drawn maps"
        f"{''.join(f' and {name}' for name in named)}: "
        f"{len(written)} files, {size_kb:.0f} KB, index {written[-1]}"
    )
