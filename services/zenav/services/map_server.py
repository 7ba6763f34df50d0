"""The map service: one map_server map, answered on the map queryable and republished on change.

A service that starts late asks the queryable and gets the map at once; when the file changes on
disk (a new map saved over it), the map is read again and published on the same key, with a new
``map_id``. A file that no longer reads as a map keeps the old one served and is logged.
A map service shared by a fleet answers every robot's map queryable (``zenav/*/map``), and puts
a replaced map on the map key of each robot alive then (its services' liveliness tokens).
"""

from __future__ import annotations

from pathlib import Path

from zenav.grid import OccupancyGrid as Grid
from zenav.mapio import MapError, load_map
from zenav.messages import Header, OccupancyGrid
from zenav.messages.keys import ANY_HEALTH, ANY_MAP, RobotKeys, robot_of
from zenav.services.node import Node, Publisher

MAP_FRAME = "map"
WATCH_PERIOD_S = 1.0
"""How often (wall time) the map file is checked for a change."""


def map_message(grid: Grid, stamp: int = 0) -> OccupancyGrid:
    """The wire map of ``grid``."""
    return OccupancyGrid.from_grid(grid, header=Header(stamp=stamp, frame_id=MAP_FRAME))


class MapServer:
    """Serves the map at ``path``; see the module docstring."""

    def __init__(self, node: Node, path: Path, *, shared: bool = False) -> None:
        self.node = node
        self.path = path
        self.message = map_message(load_map(path))
        self._mtime = path.stat().st_mtime_ns
        self.shared = shared
        self._updates: dict[str, Publisher[OccupancyGrid]] = {}
        if not shared:
            self._updates[node.keys.map] = node.publisher(node.keys.map, OccupancyGrid)
        node.serve(ANY_MAP if shared else node.keys.map, None, lambda _: self.message)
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
            for key in self._map_keys():
                if key not in self._updates:
                    self._updates[key] = self.node.publisher(key, OccupancyGrid)
                self._updates[key].put(message)
            self.node.log.info("map_replaced", map_id=message.map_id)

    def _map_keys(self) -> list[str]:
        """Where a replaced map goes: this robot's map key, or shared, every live robot's."""
        if not self.shared:
            return [self.node.keys.map]
        live = self.node.session.liveliness().get(ANY_HEALTH, timeout=1.0)
        robots = {robot_of(str(reply.ok.key_expr)) for reply in live if reply.ok is not None}
        return [RobotKeys(robot).map for robot in sorted(robots)]
