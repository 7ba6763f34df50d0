"""Build zenav's shipped maps and write them as map_server YAML + PGM into this folder.

Run ``python maps/generate.py`` (or ``python maps/generate.py OUT_DIR``) after changing a layout;
the test suite checks that the committed files are exactly what this script writes. Layouts are
hand-placed rectangles in metres (no randomness), so the output is deterministic.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import numpy.typing as npt

from zenav.grid import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from zenav.mapio import save_map

Point = tuple[float, float]
Rect = tuple[float, float, float, float]
"""``(x0, y0, x1, y1)`` in map-frame metres with x0 < x1 and y0 < y1."""

START_GOAL: dict[str, tuple[Point, Point]] = {
    # Paper Fig. 1 / Table I: corner to corner across a blocked diagonal.
    "grid30": ((1.5, 1.5), (28.5, 28.5)),
    # Paper Table IV: from just inside the doorway to behind the table.
    "room": ((2.25, 0.35), (2.6, 3.8)),
    # From a south-west office to the far corner of the north-east lab.
    "office": ((3.0, 1.2), (38.5, 28.5)),
}
"""Intended map-frame start and goal ``(x, y)`` of each map (also in maps/README.md)."""


class Canvas:
    """An int8 occupancy array painted with rectangles in metres, snapped to the cell grid."""

    def __init__(self, size: Point, resolution: float, origin: Point, value: int) -> None:
        shape = (round(size[1] / resolution), round(size[0] / resolution))
        self.data: npt.NDArray[np.int8] = np.full(shape, value, dtype=np.int8)
        self.resolution = resolution
        self.origin = origin

    def fill(self, rects: list[Rect], value: int) -> None:
        for x0, y0, x1, y1 in rects:
            c0, c1 = (round((x - self.origin[0]) / self.resolution) for x in (x0, x1))
            r0, r1 = (round((y - self.origin[1]) / self.resolution) for y in (y0, y1))
            self.data[max(r0, 0) : r1, max(c0, 0) : c1] = value

    def grid(self) -> OccupancyGrid:
        return OccupancyGrid(self.data.copy(), self.resolution, (*self.origin, 0.0))


def build_grid30() -> OccupancyGrid:
    """30 x 30 m at 1 m: a field of block obstacles in the spirit of the paper's Fig. 1.

    The map edge bounds the field. The diagonal from (1.5, 1.5) to (28.5, 28.5) is cut by
    several blocks, so the A* path has to turn a few times.
    """
    canvas = Canvas((30, 30), 1.0, (0.0, 0.0), FREE)
    blocks: list[Rect] = [
        (4, 3, 6, 12),
        (8, 6, 18, 8),
        (20, 2, 22, 9),
        (25, 5, 27, 12),
        (0, 14, 7, 16),
        (10, 10, 12, 21),
        (14, 11, 24, 13),
        (15, 16, 18, 23),
        (20, 16, 22, 27),
        (24, 19, 30, 21),
        (5, 20, 8, 27),
        (11, 24, 17, 26),
        (23, 24, 28, 26),
        (1, 9, 3, 11),
        (13, 2, 16, 4),
        (26, 14, 29, 16),
        (1, 24, 3, 28),
        (17, 28, 22, 30),
    ]
    canvas.fill(blocks, OCCUPIED)
    return canvas.grid()


def build_room() -> OccupancyGrid:
    """A 4.5 x 4.5 m room at 0.05 m, like a Gmapping map of the paper's Table IV test room.

    The interior is x, y in [0, 4.5]; 0.1 m walls; unknown outside them; one 0.9 m doorway in
    the south wall; a table, a shelf and boxes inside.
    """
    canvas = Canvas((5.0, 5.0), 0.05, (-0.25, -0.25), UNKNOWN)
    canvas.fill([(-0.1, -0.1, 4.6, 4.6)], OCCUPIED)
    canvas.fill([(0.0, 0.0, 4.5, 4.5), (1.8, -0.25, 2.7, 0.0)], FREE)  # interior, doorway
    furniture: list[Rect] = [
        (1.6, 2.0, 2.8, 2.8),  # table
        (0.2, 4.1, 2.0, 4.5),  # shelf on the north wall
        (0.0, 2.6, 0.45, 3.6),  # cabinet on the west wall
        (3.2, 0.4, 3.7, 0.9),  # boxes
        (0.5, 1.0, 1.0, 1.5),
        (3.6, 2.0, 4.1, 2.5),
    ]
    canvas.fill(furniture, OCCUPIED)
    return canvas.grid()


OFFICE_WALLS: list[Rect] = [
    # corridor walls: east-west corridor y in [13.5, 16.5], north-south corridor x in [18.5, 21.5]
    (0, 13.45, 18.55, 13.55),
    (21.45, 13.45, 40, 13.55),
    (0, 16.45, 18.55, 16.55),
    (21.45, 16.45, 40, 16.55),
    (18.45, 0, 18.55, 13.5),
    (21.45, 0, 21.55, 13.5),
    (18.45, 16.5, 18.55, 30),
    (21.45, 16.5, 21.55, 30),
    # room partitions, south wing
    (5.95, 0, 6.05, 13.5),
    (12.45, 0, 12.55, 13.5),
    (27.95, 0, 28.05, 13.5),
    (33.95, 0, 34.05, 13.5),
    (28, 6.45, 34, 6.55),
    # room partitions, north wing
    (4.95, 16.5, 5.05, 30),
    (11.45, 16.5, 11.55, 30),
    (0, 22.95, 5, 23.05),
    (29.95, 16.5, 30.05, 30),
]
OFFICE_DOORS: list[Rect] = [
    # 1.0 m doors onto the east-west corridor (south side, then north side)
    (2.5, 13.4, 3.5, 13.6),
    (8.5, 13.4, 9.5, 13.6),
    (15.0, 13.4, 16.0, 13.6),
    (24.0, 13.4, 25.0, 13.6),
    (30.5, 13.4, 31.5, 13.6),
    (36.5, 13.4, 37.5, 13.6),
    (2.0, 16.4, 3.0, 16.6),
    (7.5, 16.4, 8.5, 16.6),
    (15.0, 16.4, 16.0, 16.6),
    (25.0, 16.4, 26.2, 16.6),
    (34.0, 16.4, 36.0, 16.6),  # double door into the lab
    # doors onto the north-south corridor and between rooms
    (18.4, 5.0, 18.6, 6.0),
    (21.4, 3.0, 21.6, 4.0),
    (18.4, 24.0, 18.6, 25.0),
    (21.4, 27.0, 21.6, 28.0),
    (2.0, 22.9, 3.0, 23.1),
    (30.5, 6.4, 31.5, 6.6),
    (29.9, 27.5, 30.1, 28.5),
]
OFFICE_CLUTTER: list[Rect] = [
    # desks (1.6 x 0.8 m) in the south-west offices
    *[(x, y, x + 1.6, y + 0.8) for x in (1.0, 3.6) for y in (2.0, 5.0, 8.0, 10.5)],
    *[(x, y, x + 1.6, y + 0.8) for x in (7.2, 10.0) for y in (2.0, 5.5, 9.5)],
    *[(x, y, x + 0.8, y + 1.6) for x in (14.0, 16.5) for y in (1.5, 5.0, 8.5)],
    # south-east: workshop benches, a store room with shelves, a kitchen counter
    (22.5, 1.0, 27.0, 1.8),
    (22.5, 6.0, 24.0, 10.0),
    (25.5, 6.0, 27.0, 10.0),
    *[(x, 0.3, x + 0.5, 5.5) for x in (29.0, 31.0)],
    (33.0, 0.3, 33.7, 5.5),
    (28.5, 9.0, 32.0, 10.0),
    (35.0, 0.2, 39.8, 1.0),
    (37.0, 5.0, 38.5, 9.0),
    # north wing: small offices, a meeting room and the conference table
    (0.5, 18.0, 2.3, 18.8),
    (3.0, 20.5, 4.6, 21.3),
    (0.4, 25.5, 2.0, 26.3),
    (2.5, 27.8, 4.1, 28.6),
    *[(x, y, x + 1.6, y + 0.8) for x in (6.0, 9.0) for y in (18.5, 22.0, 25.5)],
    (13.0, 19.5, 17.0, 22.5),
    (12.0, 28.8, 18.0, 29.8),
    (23.5, 20.5, 28.0, 26.0),
    # pillars (0.4 m): corridor crossing, east-west corridor and the lab
    (19.8, 14.8, 20.2, 15.2),
    *[(x, 14.8, x + 0.4, 15.2) for x in (9.8, 29.8)],
    *[(x, y, x + 0.4, y + 0.4) for x in (32.8, 35.8, 38.0) for y in (19.8, 23.3, 26.3)],
    # corridor furniture against the walls: a printer and a cabinet
    (6.5, 15.9, 7.5, 16.45),
    (26.5, 13.55, 28.5, 14.1),
]


def build_office() -> OccupancyGrid:
    """A 40 x 30 m office floor at 0.05 m (820 x 620 cells with a 0.5 m unknown margin).

    Outer walls, a crossing pair of 3 m corridors, rooms with doors of at least 0.9 m, desks,
    benches, shelves and pillars; every free cell is reachable from every other.
    """
    canvas = Canvas((41.0, 31.0), 0.05, (-0.5, -0.5), UNKNOWN)
    canvas.fill([(-0.2, -0.2, 40.2, 30.2)], OCCUPIED)
    canvas.fill([(0.0, 0.0, 40.0, 30.0)], FREE)
    canvas.fill(OFFICE_WALLS, OCCUPIED)
    canvas.fill(OFFICE_DOORS, FREE)
    canvas.fill(OFFICE_CLUTTER, OCCUPIED)
    return canvas.grid()


BUILDERS = {"grid30": build_grid30, "room": build_room, "office": build_office}


def generate(out_dir: Path) -> list[Path]:
    """Write every map as ``<name>.yaml`` + ``<name>.pgm`` into ``out_dir``; return the paths."""
    out_dir.mkdir(parents=True, exist_ok=True)
    written: list[Path] = []
    for name, build in BUILDERS.items():
        yaml_path = out_dir / f"{name}.yaml"
        written += [yaml_path, save_map(build(), yaml_path)]
    return written


if __name__ == "__main__":
    target = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent
    for path in generate(target):
        print(path)
