"""A rolling-window local costmap from one scan: Nav2's local costmap (an obstacle layer marking
the scan's returns, then its inflation layer), as DWB's critics read it.

The window is ``width`` square, centred on the robot and snapped to the ``resolution`` lattice
(Nav2's ``rolling_window``). Each scan's returns are marked afresh: with a 360-degree lidar that
is what the obstacle layer's ray-trace clearing leaves of the previous marks, but for those
hidden behind nearer obstacles. The inflation is :func:`zenav.costmap.inflate`, Nav2's
semantics: ``LETHAL`` on a return's cell, ``INSCRIBED`` within the robot's radius of one, then
``252 exp(-cost_scaling_factor (d - radius))`` out to ``inflation_radius``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.local.fields import FloatArray
from zenav.params import require_non_negative, require_positive


@dataclass(frozen=True)
class LocalCostmapParams:
    """The local costmap (m): Nav2's, but finer.

    - ``costmap_width``: the side of the square window centred on the robot (Nav2's 3 m: DWB
      rejects a trajectory that leaves it, and the fastest reaches 0.8 m).
    - ``costmap_resolution``: its cell size. Nav2's 0.05 m puts a return and the robot at their
      cells' centres, up to half a cell's diagonal (0.035 m) off each: in clutter that leaves the
      robot 0.05-0.1 m a side, the inscribed test then both stops it clear of an obstacle and
      lets it touch one. 0.025 m halves that.
    - ``inflation_radius``: inflation reaches this far from a return (Nav2's local 0.55 m).
    - ``cost_scaling_factor``: the decay of the inflated cost (Nav2's local 3.0).
    - ``costmap_padding``: added to the robot's radius for the inscribed cells (Nav2's
      ``footprint_padding``, 0.01 m, made 0.02 m to cover the half diagonal of a cell).
    """

    costmap_width: float = 3.0
    costmap_resolution: float = 0.025
    inflation_radius: float = 0.55
    cost_scaling_factor: float = 3.0
    costmap_padding: float = 0.02

    def __post_init__(self) -> None:
        require_positive(
            self, "costmap_width", "costmap_resolution", "inflation_radius", "cost_scaling_factor"
        )
        require_non_negative(self, "costmap_padding")


def rolling_costmap(
    points: FloatArray, centre: tuple[float, float], radius: float, params: LocalCostmapParams
) -> Costmap:
    """The window round ``centre`` with ``points`` ((n, 2), map frame) marked and inflated for a
    robot of ``radius`` (padded by ``costmap_padding``); returns outside it are dropped."""
    res = params.costmap_resolution
    cells = max(1, math.ceil(params.costmap_width / res))
    x0 = math.floor(centre[0] / res - 0.5 * cells) * res
    y0 = math.floor(centre[1] / res - 0.5 * cells) * res
    data = np.zeros((cells, cells), dtype=np.int8)
    if len(points):
        rows = np.floor((points[:, 1] - y0) / res).astype(np.int64)
        cols = np.floor((points[:, 0] - x0) / res).astype(np.int64)
        inside = (rows >= 0) & (rows < cells) & (cols >= 0) & (cols < cells)
        data[rows[inside], cols[inside]] = OCCUPIED
    inflation = InflationParams(
        robot_radius=radius + params.costmap_padding,
        inflation_radius=params.inflation_radius,
        cost_scaling_factor=params.cost_scaling_factor,
    )
    return inflate(OccupancyGrid(data, res, (x0, y0, 0.0)), inflation)
