"""The map service: one map_server map, answered on the map queryable and republished on change.

A service that starts late asks the queryable and gets the map at once; when the file changes on
disk (a new map saved over it), the map is read again and published on the same key, with a new
``map_id``. A file that no longer reads as a map keeps the old one served and is logged.
"""

from __future__ import annotations

from pathlib import Path

from zenav.grid import OccupancyGrid as Grid
from zenav.mapio import MapError, load_map
from zenav.messages import Header, OccupancyGrid
from zenav.services.node import Node

MAP_FRAME = "map"
WATCH_PERIOD_S = 1.0
"""How often (wall time) the map file is checked for a change."""


def map_message(grid: Grid, stamp: int = 0) -> OccupancyGrid:
    """The wire map of ``grid``."""
    return OccupancyGrid.from_grid(grid, header=Header(stamp=stamp, frame_id=MAP_FRAME))


class MapServer:
    """Serves the map at ``path``; see the module docstring."""

    def __init__(self, node: Node, path: Path) -> None:
        self.node = node
        self.path = path
        self.message = map_message(load_map(path))
        self._mtime = path.stat().st_mtime_ns
        self._updates = node.publisher(node.keys.map, OccupancyGrid)
        node.serve(node.keys.map, None, lambda _: self.message)
        node.every(WATCH_PERIOD_S, self._watch)
        node.log.info("map", file=str(path), map_id=self.message.map_id)

    def _watch(self) -> None:
        try:
            mtime = self.path.stat().st_mtime_ns
        except OSError as error:
            self.node.log.limited("warning", "map_unreadable", error=str(error))
            return
        if mtime == self._mtime:
            return
        self._mtime = mtime
        try:
            message = map_message(load_map(self.path))
        except MapError as error:
            self.node.log.limited("warning", "map_unreadable", error=str(error))
            return
        if message.map_id != self.message.map_id:
            self.message = message
            self._updates.put(message)
            self.node.log.info("map_replaced", map_id=message.map_id)
