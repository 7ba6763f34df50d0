"""The one error type of map loading: a bad map file becomes a single readable line."""

from __future__ import annotations

from pathlib import Path


class MapError(ValueError):
    """A map or scenario file that cannot be used, with the file, the field and the fix.

    The message reads ``<file>: <field>: <problem>; <fix>`` so a user can act on it without a
    traceback; ``path`` and ``field`` are kept as attributes for tests and tooling.
    """

    def __init__(self, path: str | Path, field: str, problem: str, fix: str) -> None:
        self.path = Path(path)
        self.field, self.problem, self.fix = field, problem, fix
        super().__init__(f"{self.path.name}: {field}: {problem}; {fix}")

    def __reduce__(self) -> tuple[type[MapError], tuple[Path, str, str, str]]:
        """Pickled by its parts, so it crosses from a worker process intact."""
        return type(self), (self.path, self.field, self.problem, self.fix)


def brief(value: object, limit: int = 60) -> str:
    """``repr(value)`` cut to ``limit`` characters, so an error about it stays one readable line."""
    text = repr(value)
    return text if len(text) <= limit else f"{text[: limit - 3]}..."
