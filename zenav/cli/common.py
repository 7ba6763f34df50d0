"""What every ``zenav`` command shares: loading maps and failing with one clear line."""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, NoReturn

import typer

if TYPE_CHECKING:
    from zenav.grid import OccupancyGrid

EXIT_BAD_INPUT = 2
EXIT_NO_PATH = 3


def fail(message: str, code: int = EXIT_BAD_INPUT) -> NoReturn:
    """Print ``zenav: message`` on stderr and exit with ``code``."""
    typer.echo(f"zenav: {message}", err=True)
    raise typer.Exit(code)


def strict_json(value: object) -> object:
    """``value`` with every non-finite float as ``None``: ``Infinity`` and ``NaN`` are not JSON,
    and strict readers (``jq``, ``JSON.parse``) refuse them."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {key: strict_json(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [strict_json(item) for item in value]
    return value


def echo_json(value: object) -> None:
    """Print ``value`` as one line of standard JSON (non-finite floats as ``null``)."""
    typer.echo(json.dumps(strict_json(value), allow_nan=False))


def robot_name(value: str | None) -> str | None:
    """A ``--robot`` value, checked as one key chunk before any work (a typer callback)."""
    if value is not None:
        from zenav.messages.keys import check_name

        try:
            check_name(value)
        except ValueError as error:
            fail(f"robot: {error}; give a name such as robot or r2")
    return value


def check_point(option: str, point: tuple[float, ...]) -> None:
    """Fail with one line unless every coordinate of ``point`` (given as ``option``) is finite."""
    if not all(math.isfinite(value) for value in point):
        shown = ", ".join(f"{value:g}" for value in point)
        fail(f"{option}: ({shown}) is not a point; give finite numbers (m)")


def check_plot(option: str, path: Path | None) -> None:
    """Fail with one line before any work when ``path``'s suffix names no image format that
    matplotlib writes (the plot would fail only at the end of the run)."""
    if path is None:
        return
    from matplotlib.figure import Figure

    formats = Figure().canvas.get_supported_filetypes()
    if path.suffix.lower().lstrip(".") not in formats:
        fail(f"{option}: {path}: not an image name matplotlib writes; end it in .png, .svg or .pdf")


def open_map(path: Path) -> OccupancyGrid:
    """Load a map_server YAML or Moving AI ``.map``, turning a bad file into one line and exit 2."""
    from zenav.mapio import MapError, load_map

    try:
        grid = load_map(path)
    except MapError as error:
        fail(str(error))
    if grid.origin[2] != 0.0:
        typer.echo(
            f"zenav: warning: {path}: origin: its yaw {grid.origin[2]:g} is ignored, as Nav2's "
            "map_server and costmaps ignore it: the map is read unrotated",
            err=True,
        )
    return grid


def say_if_compiled() -> None:
    """Make the planning kernels ready before a plan is timed; if numba had to compile them (a
    first run, or changed sources), say so on stderr with the time it took."""
    from zenav.planning.grid_planner import load_kernels

    load = load_kernels()
    if load.compiled:
        typer.echo(
            f"zenav: compiled the planning kernels in {load.seconds:.1f} s (cached for later runs; "
            "python3 bootstrap.py does this at install)",
            err=True,
        )


@contextmanager
def progress_bar(
    description: str, total: int, *, disable: bool = False
) -> Iterator[Callable[[object], None]]:
    """A transient bar of ``total`` steps on stderr, so that stdout holds a command's tables
    alone (none when stderr is no terminal); yields the callback that advances it by one (it
    takes and ignores a batch's result)."""
    from rich.console import Console
    from rich.progress import Progress

    console = Console(stderr=True)
    with Progress(
        console=console, transient=True, disable=disable or not console.is_terminal
    ) as bar:
        task = bar.add_task(description, total=total)
        yield lambda _: bar.advance(task)
