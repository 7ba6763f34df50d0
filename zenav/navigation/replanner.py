"""Replanning: a route from the robot's pose round the blockers, adopted with hysteresis.

Every plan, the first one included, goes through a :class:`RoutePlanner`; in process that is
:class:`InProcessPlanner`, the global planner pipeline (:func:`plan_path`). A replan plans on the
static costmap with the blockers' cells set occupied and re-inflated round them. A robot that has
drifted into the inflated band (A*'s ``START_OCCUPIED``) plans from the nearest traversable cell
within ``start_search`` instead, and the route starts with the step out to it (as Nav2 planners
do for a start in the inflation); a route that ends farther than ``goal_tolerance`` from the goal
does not count. Hysteresis: at most one automatic replan per ``replan_min_interval_s`` (the first
plan counts), and a new route replaces the current one only when that is abandoned (its sub-goal
hidden, or an escape), closed by blockers where the static map leaves it open, or longer than the
new one by ``route_margin``. Parameters: :class:`~zenav.navigation.params.NavigatorParams`.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from typing import NamedTuple, Protocol

import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap, with_obstacles
from zenav.navigation.outcome import Event
from zenav.navigation.params import NavigatorParams
from zenav.navigation.route import RouteFollower, polyline_arc
from zenav.navigation.subgoals import Point
from zenav.planning.astar import PlanStatus
from zenav.planning.global_planner import GlobalPlan, GlobalPlannerParams, plan_path

FloatArray = npt.NDArray[np.float64]


class RoutePlanner(Protocol):
    """Plans a route from ``start`` to ``goal`` (map-frame metres) on ``costmap``; failures come
    back typed in the plan's status, never raised."""

    def plan(self, costmap: Costmap, start: Point, goal: Point) -> GlobalPlan: ...


@dataclass(frozen=True)
class InProcessPlanner:
    """The :class:`RoutePlanner` that runs :func:`plan_path` in this process, with ``params``."""

    params: GlobalPlannerParams = field(default_factory=GlobalPlannerParams)

    def plan(self, costmap: Costmap, start: Point, goal: Point) -> GlobalPlan:
        return plan_path(costmap, start, goal, self.params)


class Replan(NamedTuple):
    """A replan's result: what happened and, when the route is to be replaced, the new plan and
    the costmap it was planned on."""

    event: Event
    plan: GlobalPlan | None
    costmap: Costmap


class Replanner:
    """One run's planning to ``goal`` on the static ``costmap``, through ``planner``; the first
    plan counts from ``stamp``."""

    def __init__(
        self,
        planner: RoutePlanner,
        costmap: Costmap,
        goal: Point,
        params: NavigatorParams,
        stamp: float,
    ) -> None:
        self.planner = planner
        self.costmap = costmap
        self.goal = goal
        self.params = params
        self._last_replan = stamp

    def plan_from(self, costmap: Costmap, position: Point) -> GlobalPlan | None:
        """A route on ``costmap`` from ``position`` that ends within ``goal_tolerance`` of the
        goal, stepping out of the inflated band first; None if there is none."""
        plan = self.planner.plan(costmap, position, self.goal)
        if plan.status is PlanStatus.START_OCCUPIED:
            free = _nearest_free(costmap, position, self.params.start_search)
            if free is not None:
                plan = _prepend(self.planner.plan(costmap, free, self.goal), position)
        if not plan.ok or math.dist(plan.goal, self.goal) > self.params.goal_tolerance:
            return None
        return plan

    def due(self, stamp: float, needed: bool) -> bool:
        """Whether to replan now: ``needed`` (the route blocked, or its sub-goal hidden) or
        periodically (``replan_period_s``), and not within ``replan_min_interval_s`` of the
        last plan."""
        p = self.params
        periodic = p.replan_period_s is not None and stamp - self._last_replan >= p.replan_period_s
        return (needed or periodic) and stamp - self._last_replan >= p.replan_min_interval_s

    def replan(
        self,
        stamp: float,
        position: Point,
        blockers: FloatArray,
        route: RouteFollower,
        *,
        abandon: bool,
    ) -> Replan:
        """Plan from ``position`` round ``blockers``; the new route is to replace ``route`` if
        ``abandon`` (the current route leads nowhere), if blockers close the rest of ``route``
        or if it is shorter than the rest by ``route_margin``."""
        self._last_replan = stamp
        costmap = costmap_with(self.costmap, blockers, position)
        plan = self.plan_from(costmap, position)
        if plan is None:
            return Replan(Event.REPLAN_FAILED, None, costmap)
        new_length = float(polyline_arc(plan.path)[-1])
        shorter = new_length < route.remaining_length(position) - self.params.route_margin
        if not (abandon or shorter or self._closed(route.remaining, costmap)):
            return Replan(Event.REPLAN_REJECTED, None, costmap)
        return Replan(Event.REPLAN, plan, costmap)

    def _closed(self, path: FloatArray, costmap: Costmap) -> bool:
        """Whether blockers (in ``costmap``) close part of ``path`` that the static map leaves
        open."""
        if costmap is self.costmap:
            return False
        return bool(np.any(self.costmap.free_at(path) & ~costmap.free_at(path)))


def costmap_with(costmap: Costmap, blockers: FloatArray, position: Point) -> Costmap:
    """``costmap`` with the blockers' cells set occupied and re-inflated around them.

    Blockers within the robot's inscribed radius (plus a cell) of ``position`` are left out, or
    the robot's own cell would be inscribed and A* would refuse to start.
    """
    grid = costmap.grid
    keep = np.hypot(blockers[:, 0] - position[0], blockers[:, 1] - position[1]) > (
        costmap.params.robot_radius + grid.resolution
    )
    cells = grid.world_to_cells(blockers[keep])
    inside = (
        (cells[:, 0] >= 0)
        & (cells[:, 0] < grid.height)
        & (cells[:, 1] >= 0)
        & (cells[:, 1] < grid.width)
    )
    if not inside.any():
        return costmap
    return with_obstacles(costmap, cells[inside])


def _nearest_free(costmap: Costmap, position: Point, radius: float) -> Point | None:
    """The centre of the traversable cell nearest to ``position`` within ``radius``, or None."""
    grid = costmap.grid
    row, col = grid.world_to_cell(*position)
    k = max(math.ceil(radius / grid.resolution), 1)
    r0, c0 = max(row - k, 0), max(col - k, 0)
    window = costmap.traversable[r0 : row + k + 1, c0 : col + k + 1]
    rows, cols = np.nonzero(window)
    if rows.size == 0:
        return None
    centres = grid.cells_to_world(np.column_stack((rows + r0, cols + c0)))
    gaps = np.hypot(centres[:, 0] - position[0], centres[:, 1] - position[1])
    best = int(np.argmin(gaps))
    if gaps[best] > radius:
        return None
    return float(centres[best, 0]), float(centres[best, 1])


def _prepend(plan: GlobalPlan, position: Point) -> GlobalPlan:
    """``plan`` (from a point near ``position``) with ``position`` put in front of its route."""
    if not plan.ok:
        return plan
    here = np.array([position])
    return dataclasses.replace(
        plan,
        start=position,
        key_nodes=np.vstack((here, plan.key_nodes)),
        path=np.vstack((here, plan.path)),
    )
