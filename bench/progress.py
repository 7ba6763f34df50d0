"""A progress bar for the benchmarks' batches, on stderr: stdout holds the markdown tables alone."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

from rich.console import Console
from rich.progress import Progress


@contextmanager
def progress_bar(description: str, total: int) -> Iterator[Callable[[object], None]]:
    """A transient bar of ``total`` steps; yields the callback that advances it by one (it takes
    and ignores a batch's result, as ``map_jobs``'s ``progress`` passes one)."""
    with Progress(console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task(description, total=total)
        yield lambda _: bar.advance(task)
