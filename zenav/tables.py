"""Markdown tables: the one layout every zenav report and benchmark prints its tables in.

The experiments (:mod:`zenav.experiments`) and the benchmarks (``bench/``) each format their own
cells (units, digits, "∞" for a run that never got there); how the cells become a table, the
header row, the alignment row and the ``| a | b |`` rows, is stated once here, so that every
table reads and diffs alike.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

ALIGNMENTS = {"l": "---", "r": "---:"}
"""The alignment row's cell for each letter of ``align``: left (markdown's default) or right."""


def markdown_table(columns: Sequence[str], rows: Iterable[Sequence[str]], align: str) -> str:
    """The markdown table of ``columns`` (header cells) and ``rows`` (already formatted cells),
    its lines joined by newlines and no newline at the end.

    ``align`` holds one letter per column, ``l`` (``---``) or ``r`` (``---:``). Every row must
    have one cell per column.
    """
    if len(align) != len(columns) or set(align) - ALIGNMENTS.keys():
        raise ValueError(f"align needs one of 'l' or 'r' per column, got {align!r}")
    lines = [_line(columns), "|" + "|".join(ALIGNMENTS[a] for a in align) + "|"]
    for row in rows:
        if len(row) != len(columns):
            raise ValueError(f"a row has {len(row)} cells for {len(columns)} columns: {row!r}")
        lines.append(_line(row))
    return "\n".join(lines)


def _line(cells: Sequence[str]) -> str:
    return "| " + " | ".join(cells) + " |"
