"""Map files in and out: ROS map_server YAML + image, and Moving AI benchmark grids."""

from __future__ import annotations

from pathlib import Path

from zenav.grid import OccupancyGrid
from zenav.mapio.errors import MapError
from zenav.mapio.map_server import MapMetadata, MapMode, load_map_yaml, read_map_yaml, save_map
from zenav.mapio.movingai import Scenario, load_movingai_map, load_scenarios

__all__ = [
    "MapError",
    "MapMetadata",
    "MapMode",
    "Scenario",
    "load_map",
    "load_map_yaml",
    "load_movingai_map",
    "load_scenarios",
    "read_map_yaml",
    "save_map",
]


def load_map(path: str | Path) -> OccupancyGrid:
    """Load a map by suffix: ``.yaml``/``.yml`` is map_server, ``.map`` is Moving AI."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix in (".yaml", ".yml"):
        return load_map_yaml(path)
    if suffix == ".map":
        return load_movingai_map(path)
    raise MapError(
        path,
        "suffix",
        f"unknown map type {path.suffix!r}",
        "give a map_server .yaml or a Moving AI .map",
    )
