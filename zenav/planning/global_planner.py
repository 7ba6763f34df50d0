"""The global planner pipeline of the paper's Section I: A*, key nodes, tangent-arc smoothing.

This is the one code path behind ``zenav plan``, the experiments and the planner service: it
composes the pure modules and adds nothing but bookkeeping.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from zenav.costmap import INSCRIBED, Costmap
from zenav.params import ParamError, require_non_negative, require_positive
from zenav.planning.astar import Algorithm, GridPlan, Heuristic, PlanStatus
from zenav.planning.geometry import segment_free
from zenav.planning.grid_planner import GridPlanner, with_setup
from zenav.planning.keynodes import key_nodes
from zenav.planning.smoothing import SmoothPath, polyline_path, smooth_path


@dataclass(frozen=True)
class GlobalPlannerParams:
    """Global planner parameters.

    ``cost_weight`` 0 is the paper's binary-grid A*; above 0 the inflation cost is added to each
    step so paths keep clear of walls. ``algorithm`` "jps" (jump-point search, binary grids
    only) finds a path of the same optimal cost with far fewer expansions; "auto" uses it where
    it applies (``cost_weight`` 0 and the octile heuristic) and A* elsewhere. ``prune`` keeps only
    key nodes; ``smooth`` fillets every
    remaining turn (Eq. 4-8). ``sample_spacing`` (m, default: the map resolution) is the spacing
    of the resampled polyline handed to controllers. ``landmarks`` is how many landmark lower
    bounds a planner held per map builds (:func:`map_planner`; measured at ``cost_weight``):
    "auto" builds :data:`AUTO_LANDMARKS` on maps of at least :data:`AUTO_LANDMARK_CELLS` cells
    and none on smaller ones. A one-off plan (no planner held) builds none.
    """

    heuristic: Heuristic = Heuristic.OCTILE
    cost_weight: float = 0.0
    algorithm: Algorithm | Literal["auto"] = "auto"
    prune: bool = True
    smooth: bool = True
    goal_tolerance: float | None = None
    min_turn_radius: float = 0.0
    sample_spacing: float | None = None
    landmarks: int | Literal["auto"] = "auto"

    def __post_init__(self) -> None:
        require_non_negative(self, "cost_weight", "min_turn_radius")
        if self.landmarks != "auto":
            if isinstance(self.landmarks, bool) or not isinstance(self.landmarks, int):
                raise ParamError(
                    type(self).__name__,
                    "landmarks",
                    f'must be "auto" or a count >= 0, got {self.landmarks!r}',
                )
            if not 0 <= self.landmarks <= MAX_LANDMARKS:
                raise ParamError(
                    type(self).__name__,
                    "landmarks",
                    f"must be 0 to {MAX_LANDMARKS}, got {self.landmarks} (each holds 4 bytes a "
                    "cell and takes seconds to build on a building's map)",
                )
        if self.goal_tolerance is not None:
            require_non_negative(self, "goal_tolerance")
        if self.sample_spacing is not None:
            require_positive(self, "sample_spacing")
        if self.algorithm == "jps" and self.cost_weight != 0.0:
            raise ValueError("jump-point search needs a binary grid: cost_weight must be 0")

    @property
    def search(self) -> Algorithm:
        """The grid search that runs: "auto" resolved to "jps" or "astar"."""
        if self.algorithm != "auto":
            return self.algorithm
        binary_octile = self.cost_weight == 0.0 and self.heuristic is Heuristic.OCTILE
        return "jps" if binary_octile else "astar"

    def landmark_count(self, cells: int) -> int:
        """The landmarks a planner held for a map of ``cells`` cells builds."""
        if self.landmarks != "auto":
            return self.landmarks
        return AUTO_LANDMARKS if cells >= AUTO_LANDMARK_CELLS else 0


MAX_LANDMARKS = 64
"""The most landmarks a planner builds: 64 on the 1.7 M-cell Nav2 warehouse hold 0.4 GiB."""
AUTO_LANDMARKS = 16
"""Landmarks of ``landmarks="auto"`` on a large map. On the 1000 x 1000 random grid (20 %
blocked) they cut JPS+'s long queries from 74 000 expanded jump points to 24 000 with 8
landmarks and 13 000 with 16: 1.4x and 0.76x pyastar2d's time in the same run. 16 cost 3.7 s to
build there, 5.8 s on the Nav2 warehouse (a machine at load 3; four to eight times that at load
8), and 4 bytes per cell each (8 measured at a cost weight): ``python -m bench.landmark_payoff``.
"""
AUTO_LANDMARK_CELLS = 1_000_000
"""The map size from which ``landmarks="auto"`` builds landmarks. At 1 M cells and more (the
random grid, the Nav2 warehouse's 1.7 M) they cut the binary long queries 4x on the random grid
(where the target needs them) and the cost-aware ones 2.6-15x on both, for seconds of building
once per map. Below (every committed map, office's 0.51 M cells, Willow Garage's 0.34 M), JPS+'s
long queries take under 0.5 ms without landmarks and gain nothing measurable: not worth a build
of 0.04-1.3 s at every start of a run. Cost-aware plans there gain on some maps and not on
others: ask for a count (``python -m bench.landmark_payoff``, docs/global-planner.md)."""


TRADITIONAL = GlobalPlannerParams(
    heuristic=Heuristic.EUCLIDEAN, algorithm="astar", prune=False, smooth=False
)
"""The paper's "traditional" A* (Table I, and Table IV's traditional hybrid): the Euclidean
heuristic of Eq. 2 and every grid cell of the path, with neither key nodes nor arcs."""


@dataclass(frozen=True, eq=False)
class GlobalPlan:
    """A planned route: the grid search result, its key nodes and the (smoothed) path."""

    grid_plan: GridPlan
    start: tuple[float, float]
    goal: tuple[float, float]
    key_nodes: npt.NDArray[np.float64]
    route: SmoothPath | None
    path: npt.NDArray[np.float64]
    min_clearance_m: float

    @property
    def status(self) -> PlanStatus:
        return self.grid_plan.status

    @property
    def ok(self) -> bool:
        return self.grid_plan.ok

    def summary(self) -> dict[str, Any]:
        """A JSON-ready summary (``inf`` curvature, a sharp corner, is reported as ``None``)."""
        gp, route = self.grid_plan, self.route
        curvature = (
            None if route is None or not np.isfinite(route.max_curvature) else route.max_curvature
        )
        return {
            "status": gp.status.value,
            "message": gp.message,
            "cost": gp.cost if gp.ok else None,
            "length_m": route.length_m if route is not None else None,
            "grid_length_m": gp.length_m if gp.ok else None,
            "expansions": gp.expansions,
            "plan_time_ms": gp.plan_time_ms,
            "goal_adjusted": gp.goal_adjusted,
            "cells": len(gp.cells),
            "key_nodes": self.key_nodes.tolist(),
            "turning_points": route.turning_points if route is not None else None,
            "max_curvature": curvature,
            "min_clearance_m": self.min_clearance_m if gp.ok else None,
            "path": self.path.tolist(),
            "segments": [segment.to_dict() for segment in route.segments] if route else [],
        }


def map_planner(
    costmap: Costmap, params: GlobalPlannerParams, *, landmarks: bool = True
) -> GridPlanner:
    """The :class:`GridPlanner` held for ``costmap`` under ``params``: by the planner service per
    map, and by the navigator's in-process planner per run, so both plan alike. Its JPS+ table and
    its landmarks (``params.landmarks``, measured at ``params.cost_weight``) are built here, once:
    their time is in its ``setup_ms``, never in a plan's ``plan_time_ms``. ``landmarks=False``
    leaves them to the caller (:func:`~zenav.planning.grid_planner.measure_landmarks`, on another
    thread): until it hands them over, the planner plans without them."""
    planner = GridPlanner(costmap, landmark_cost_weight=params.cost_weight)
    planner.build_jump_table()
    if landmarks:
        planner.build_landmarks(params.landmark_count(costmap.cost.size))
    return planner


def plan_path(
    costmap: Costmap,
    start: tuple[float, float],
    goal: tuple[float, float],
    params: GlobalPlannerParams | None = None,
    planner: GridPlanner | None = None,
) -> GlobalPlan:
    """Plan from ``start`` to ``goal`` (map-frame metres); failures come back typed, not raised.

    ``planner`` is ``costmap``'s :class:`GridPlanner`, for a caller that plans on one map again
    and again (set up once, JPS+); without it the search is set up for this plan alone (JPS
    scanning online), its setup counted in ``plan_time_ms``.
    """
    params = params or GlobalPlannerParams()
    grid = costmap.grid
    if planner is not None and planner.costmap is not costmap:
        raise ValueError("plan_path: the planner was set up for another costmap")
    search = planner or GridPlanner(costmap)
    grid_plan = search.plan(
        grid.world_to_cell(*start),
        grid.world_to_cell(*goal),
        heuristic=params.heuristic,
        cost_weight=params.cost_weight,
        goal_tolerance=params.goal_tolerance,
        algorithm=params.search,
        precomputed=planner is not None,
    )
    if planner is None:
        grid_plan = with_setup(grid_plan, search.setup_ms)
    empty = np.empty((0, 2))
    if not grid_plan.ok:
        return GlobalPlan(grid_plan, start, goal, empty, None, empty, 0.0)

    cells = _key_nodes(costmap, grid_plan.cells) if params.prune else grid_plan.cells
    end = goal if not grid_plan.goal_adjusted else grid.cell_to_world(grid_plan.goal)
    points = _attach_endpoints(costmap, grid.cells_to_world(cells), start, end)
    if params.smooth:
        route = smooth_path(points, costmap, min_turn_radius=params.min_turn_radius)
    else:
        route = polyline_path(points)
    path = route.sample(params.sample_spacing or grid.resolution)
    clearance = float(np.min(costmap.clearance_at(path)))
    return GlobalPlan(grid_plan, start, end, points, route, path, clearance)


def _key_nodes(costmap: Costmap, cells: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
    """The key nodes of the grid path ``cells``, sight tested on the traversable cells of the
    path's bounding box alone: a segment between two of its cells never leaves the box, and a
    large map need not be read whole."""
    low, high = cells.min(axis=0), cells.max(axis=0) + 1
    window = costmap.cost[low[0] : high[0], low[1] : high[1]] < INSCRIBED
    return key_nodes(cells - low, window) + low


def _attach_endpoints(
    costmap: Costmap,
    centres: npt.NDArray[np.float64],
    start: tuple[float, float],
    goal: tuple[float, float],
) -> npt.NDArray[np.float64]:
    """Run the key-node polyline from the exact start to the exact goal, not cell centres.

    Line of sight was proven between cell centres; where the off-centre endpoint loses it to the
    next key node, the endpoint's own cell centre stays in as a via point (inside one free cell).
    """
    points = [np.asarray(start, dtype=np.float64)]
    if len(centres) > 1 and not segment_free(costmap, start, centres[1]):
        points.append(centres[0])
    points.extend(centres[1:-1])
    if len(centres) > 1 and not segment_free(costmap, centres[-2], goal):
        points.append(centres[-1])
    points.append(np.asarray(goal, dtype=np.float64))
    return np.array(points)
