"""``zenav scenarios``: write the seeded benchmark scenario set and its random-room maps."""

import os
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from zenav.cli.common import fail, open_map
from zenav.shipped import maps_folder

if TYPE_CHECKING:
    from zenav.sim.generate import GeneratedScenario

INDEX = "index.yaml"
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
    """Write room maps, scenario YAMLs and the index; return the written files."""
    from zenav.mapio import save_map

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
        map_path = _relative(map_files[item.map_name], out)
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


@app.command()
def generate(
    count: Annotated[int, typer.Option(min=1, help="number of scenarios")] = 200,
    seed: Annotated[int, typer.Option(min=0, help="seed of the whole set")] = 0,
    out: Annotated[Path, typer.Option(help="folder for the scenario YAMLs")] = Path(
        "scenarios/generated"
    ),
    maps_out: Annotated[Path, typer.Option(help="folder for the random-room maps")] = Path(
        "maps/generated"
    ),
    office_map: Annotated[Path, typer.Option(help="the office map")] = OFFICE,
) -> None:
    """Generate half office, half random-room scenarios: half with moving obstacles, a quarter
    with standing unmapped ones, a quarter with none."""
    from zenav.sim.generate import GenerationError, generate_scenarios

    office = open_map(office_map)
    try:
        items = generate_scenarios(seed, count, office)
    except GenerationError as error:
        fail(str(error))
    written = write_set(items, seed, out, maps_out, office_map)
    kinds = ", ".join(
        f"{sum(item.kind == kind for item in items)} {kind}"
        for kind in dict.fromkeys(item.kind for item in items)
    )
    rooms = len({item.map_name for item in items if item.grid is not None})
    size_kb = sum(path.stat().st_size for path in written) / 1024
    typer.echo(
        f"{len(items)} scenarios ({kinds}) on the office and {rooms} random rooms: "
        f"{len(written)} files, {size_kb:.0f} KB, index {out / INDEX}"
    )
