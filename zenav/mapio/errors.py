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
        self.field = field
        super().__init__(f"{self.path.name}: {field}: {problem}; {fix}")
