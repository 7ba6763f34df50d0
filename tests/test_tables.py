"""The markdown table layout every report and benchmark shares."""

from __future__ import annotations

import pytest

from zenav.tables import markdown_table


def test_a_table_is_its_header_its_alignment_row_and_its_rows() -> None:
    table = markdown_table(
        ("planner", "median ms", "note"), [("zenav", "1.0", "fast"), ("jps", "0.5", "")], "lrl"
    )
    assert table == (
        "| planner | median ms | note |\n|---|---:|---|\n| zenav | 1.0 | fast |\n| jps | 0.5 |  |"
    )


def test_a_table_without_rows_is_its_header() -> None:
    assert markdown_table(("run", "total (s)"), [], "rr") == "| run | total (s) |\n|---:|---:|"
    assert markdown_table(("n",), iter([("1",), ("2",)]), "r") == "| n |\n|---:|\n| 1 |\n| 2 |"


@pytest.mark.parametrize("align", ["l", "lrr", "lc"])
def test_the_alignment_names_each_column_left_or_right(align: str) -> None:
    with pytest.raises(ValueError, match="align"):
        markdown_table(("a", "b"), [], align)


def test_every_row_has_one_cell_per_column() -> None:
    with pytest.raises(ValueError, match="1 cells for 2 columns"):
        markdown_table(("a", "b"), [("x",)], "ll")
