"""Replanning: a route from the robot's pose round the blockers, adopted with hysteresis.

Every plan, the first one included, goes through a :class:`RoutePlanner`; in process that is
:class:`InProcessPlanner`, the global planner pipeline (:func:`plan_path`) on a :class:`MapPlanner`
set up once per run, as the planner service sets one up per map. A replan plans on the static
costmap with the blockers' cells set occupied and re-inflated round them. A robot that has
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
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple, Protocol

import numpy as np
import numpy.typing as npt

from zenav.costmap import INSCRIBED, Costmap, with_obstacles
from zenav.navigation.lanes import Lane, lane_points, lanes_crossed
from zenav.navigation.outcome import Event
from zenav.navigation.params import NavigatorParams
from zenav.navigation.route import RouteFollower, polyline_arc
from zenav.navigation.subgoals import Point
from zenav.planning.astar import PlanStatus
from zenav.planning.global_planner import GlobalPlan, GlobalPlannerParams, map_planner, plan_path
from zenav.planning.grid_planner import GridPlanner, measure_landmarks
from zenav.planning.landmarks import Landmarks

FloatArray = npt.NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class RouteQuery:
    """One route the navigator asks for at ``stamp``: from ``start`` to ``goal`` round
    ``blockers``.

    ``costmap`` is ``static`` (the static costmap) with the blockers' cells added
    (:func:`costmap_with`): a planner in this process plans on it, a remote one is sent the
    blockers and rebuilds it from its own copy of the static map. A start inside the inflated band
    is moved to the nearest traversable cell within ``start_search`` (:func:`plan_route`).
    """

    stamp: float
    start: Point
    goal: Point
    blockers: FloatArray
    costmap: Costmap
    start_search: float
    static: Costmap


class PlanTicket(Protocol):
    """A route asked for: :meth:`result` is None until the answer has come."""

    def result(self) -> GlobalPlan | None: ...


class RoutePlanner(Protocol):
    """Plans the navigator's routes, at once (in process) or later (a planner service): a
    failure comes back as a plan with a failed status and its message, never raised."""

    def request(self, query: RouteQuery) -> PlanTicket: ...


@dataclass(frozen=True, eq=False)
class Answered:
    """A ticket whose plan is already there."""

    plan: GlobalPlan

    def result(self) -> GlobalPlan:
        return self.plan


class MapPlanner:
    """The global planner set up once on a static ``costmap`` with ``params``, as the planner
    service holds it per map and the in-process planner per run: its
    :func:`~zenav.planning.global_planner.map_planner` (JPS+ table, landmarks), moved to a
    query's blockers by ``GridPlanner.with_costmap``. With ``landmarks=False`` it plans without
    them (the same cost, possibly another of the equal-cost paths) until they are handed over
    (:meth:`measure_landmarks`, on any thread; :meth:`use_landmarks`, between plans)."""

    def __init__(
        self, costmap: Costmap, params: GlobalPlannerParams, *, landmarks: bool = True
    ) -> None:
        self.costmap = costmap
        self.params = params
        self.grid = map_planner(costmap, params, landmarks=landmarks)
        self.landmark_count = params.landmark_count(costmap.cost.size)
        """How many landmarks ``params`` asks for on this map."""

    def measure_landmarks(self, cancelled: Callable[[], bool] | None = None) -> Landmarks:
        """This map's landmarks, measured on search arrays of their own: safe on another thread
        while this planner plans (:func:`~zenav.planning.grid_planner.measure_landmarks`)."""
        weight = self.params.cost_weight
        return measure_landmarks(self.costmap, self.landmark_count, weight, cancelled)

    def use_landmarks(self, landmarks: Landmarks) -> None:
        """Plan with ``landmarks`` (:meth:`measure_landmarks`) from the next plan on."""
        self.grid.use_landmarks(landmarks)

    def plan(self, costmap: Costmap, start: Point, goal: Point, start_search: float) -> GlobalPlan:
        """:func:`plan_route` on ``costmap``: this map, or it with blockers added."""
        grid = self.grid if costmap is self.costmap else self.grid.with_costmap(costmap)
        return plan_route(costmap, start, goal, self.params, start_search, grid)


class InProcessPlanner:
    """The :class:`RoutePlanner` that plans in this process with ``params``: a
    :class:`MapPlanner` on the queries' static costmap, set up at the first of them."""

    def __init__(self, params: GlobalPlannerParams | None = None) -> None:
        self.params = params or GlobalPlannerParams()
        self._map: MapPlanner | None = None

    def request(self, query: RouteQuery) -> Answered:
        if self._map is None or self._map.costmap is not query.static:
            self._map = MapPlanner(query.static, self.params)
        return Answered(self._map.plan(query.costmap, query.start, query.goal, query.start_search))


def plan_route(
    costmap: Costmap,
    start: Point,
    goal: Point,
    params: GlobalPlannerParams,
    start_search: float,
    planner: GridPlanner | None = None,
) -> GlobalPlan:
    """The global planner's route from ``start`` to ``goal`` on ``costmap`` (with ``planner``,
    its :class:`GridPlanner`, if the caller holds one); a start in the inflated band (A*'s
    ``START_OCCUPIED``) plans from the nearest traversable cell within ``start_search`` instead,
    the route starting with the step out to it."""
    plan = plan_path(costmap, start, goal, params, planner)
    if plan.status is PlanStatus.START_OCCUPIED:
        free = _nearest_free(costmap, start, start_search)
        if free is not None:
            plan = _prepend(plan_path(costmap, free, goal, params, planner), start)
    return plan


class Replan(NamedTuple):
    """A replan's result: what happened and, when the route is to be replaced, the new plan and
    the costmap it was planned on."""

    event: Event
    plan: GlobalPlan | None
    costmap: Costmap


@dataclass(frozen=True, eq=False)
class _Pending:
    """A route asked for. With ``lanes``, the query it was asked by (``start``, ``blockers``),
    so that a route round the lanes can be asked for when it crosses them; ``direct``, once
    that is asked, the route that crosses them (with its costmap) and how many it crosses;
    ``round_only``: a route that does not go round them is not to replace the current one."""

    ticket: PlanTicket
    costmap: Costmap
    abandon: bool
    lanes: tuple[Lane, ...] = ()
    start: Point = (0.0, 0.0)
    blockers: FloatArray = dataclasses.field(default_factory=lambda: np.empty((0, 2)))
    direct: tuple[GlobalPlan, Costmap, int] | None = None
    round_only: bool = False


class Replanner:
    """One run's planning to ``goal`` on the static ``costmap``, through ``planner``; the first
    plan counts from ``stamp``. One route is asked for at a time: while it is pending, no replan
    is due."""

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
        self._pending: _Pending | None = None
        self.last_lane_replan = -math.inf
        """When a replan last considered lanes."""
        self.reason = ""
        """Why the last plan that came back cannot be followed (its status and message)."""

    @property
    def pending(self) -> bool:
        """Whether a route has been asked for and has not come back yet."""
        return self._pending is not None

    def request(
        self,
        stamp: float,
        costmap: Costmap,
        position: Point,
        blockers: FloatArray,
        *,
        abandon: bool = True,
        lanes: tuple[Lane, ...] = (),
        round_only: bool = False,
    ) -> None:
        """Ask for a route from ``position`` on ``costmap`` (the static one with ``blockers``);
        with ``lanes``, round them as well should it cross them (:meth:`collect`)."""
        start_search = self.params.start_search
        query = RouteQuery(
            stamp, position, self.goal, blockers, costmap, start_search, self.costmap
        )
        ticket = self.planner.request(query)
        self._pending = _Pending(
            ticket, costmap, abandon, lanes, position, blockers, round_only=round_only
        )

    def usable(self, plan: GlobalPlan) -> bool:
        """Whether ``plan`` is a route to the goal: planned, and ending within
        ``goal_tolerance`` of it (A* may end elsewhere, ``GlobalPlannerParams.goal_tolerance``)."""
        why = self._unusable(plan)
        if why:
            self.reason = why
        return not why

    def _unusable(self, plan: GlobalPlan) -> str:
        """Why ``plan`` is no route to the goal ("": it is one)."""
        if not plan.ok:
            return f"{plan.status.value}: {plan.grid_plan.message}".rstrip(": ")
        gap = math.dist(plan.goal, self.goal)
        if gap > self.params.goal_tolerance:
            return f"the route ends {gap:.2f} m from the goal"
        return ""

    def first(self) -> GlobalPlan | None:
        """The first plan once it has come back and can be followed (None: pending, or
        unusable: see :attr:`pending` and :attr:`reason`)."""
        pending = self._pending
        plan = None if pending is None else pending.ticket.result()
        if plan is None:
            return None
        self._pending = None
        return plan if self.usable(plan) else None

    def due(self, stamp: float, needed: bool) -> bool:
        """Whether to replan now: ``needed`` (the route blocked, or its sub-goal hidden) or
        periodically (``replan_period_s``), and not within ``replan_min_interval_s`` of the
        last plan, nor while one is pending."""
        p = self.params
        periodic = p.replan_period_s is not None and stamp - self._last_replan >= p.replan_period_s
        recent = stamp - self._last_replan < p.replan_min_interval_s
        return (needed or periodic) and not recent and self._pending is None

    def replan(
        self,
        stamp: float,
        position: Point,
        blockers: FloatArray,
        *,
        abandon: bool,
        lanes: tuple[Lane, ...] = (),
        round_only: bool = False,
    ) -> None:
        """Ask for a route from ``position`` round ``blockers`` (and round ``lanes`` where that
        costs less than crossing them); it is to replace the current route if ``abandon`` (the
        current route leads nowhere), if blockers (or the lanes it went round) close the rest of
        the current route or if it is shorter than that rest by ``route_margin`` (see
        :meth:`collect`); with ``round_only``, only if it goes round lanes (and the minimum
        interval to the next replan does not start)."""
        if not round_only:
            self._last_replan = stamp
        if lanes:
            self.last_lane_replan = stamp
        costmap = costmap_with(self.costmap, blockers, position)
        self.request(
            stamp, costmap, position, blockers, abandon=abandon, lanes=lanes, round_only=round_only
        )

    def abandon_current(self) -> None:
        """The pending route, when it comes, replaces the current one whatever it is."""
        if self._pending is not None:
            self._pending = dataclasses.replace(self._pending, abandon=True)

    def collect(self, position: Point, route: RouteFollower) -> Replan | None:
        """The pending replan's result, once it has come (None: nothing pending, or not yet)."""
        pending = self._pending
        plan = None if pending is None else pending.ticket.result()
        if pending is None or plan is None:
            return None
        self._pending = None
        costmap = pending.costmap
        if pending.direct is not None:
            plan, costmap = self._cheaper(plan, costmap, pending.direct)
        elif self.usable(plan) and (crossed := self._crossed(plan, pending.lanes)):
            self._round_lanes(pending, plan, crossed)
            return self.collect(position, route)
        if pending.round_only and (pending.direct is None or plan is pending.direct[0]):
            return Replan(Event.REPLAN_REJECTED, None, costmap)
        if not self.usable(plan):
            return Replan(Event.REPLAN_FAILED, None, costmap)
        new_length = float(polyline_arc(plan.path)[-1])
        shorter = new_length < route.remaining_length(position) - self.params.route_margin
        if not (pending.abandon or shorter or self._closed(route.remaining, costmap)):
            return Replan(Event.REPLAN_REJECTED, None, costmap)
        return Replan(Event.REPLAN, plan, costmap)

    def _crossed(self, plan: GlobalPlan, lanes: tuple[Lane, ...]) -> int:
        """How many of ``lanes`` the route crosses (0 with ``lane_cost`` None)."""
        if self.params.lane_cost is None or not lanes:
            return 0
        return lanes_crossed(plan.path, lanes, self.costmap.params.robot_radius)

    def _round_lanes(self, pending: _Pending, direct: GlobalPlan, crossed: int) -> None:
        """Ask, as ``pending`` asked, for a route with its lanes' bands as blockers too."""
        resolution, beyond = self.costmap.grid.resolution, self.params.lane_margin
        lanes = lane_points(pending.lanes, resolution, beyond)
        blockers = np.vstack((pending.blockers, lanes))
        costmap = costmap_with(self.costmap, blockers, pending.start)
        stamp = self.last_lane_replan
        self.request(stamp, costmap, pending.start, blockers, abandon=pending.abandon)
        assert self._pending is not None
        self._pending = dataclasses.replace(
            self._pending, direct=(direct, pending.costmap, crossed), round_only=pending.round_only
        )

    def _cheaper(
        self, round_plan: GlobalPlan, costmap: Costmap, direct: tuple[GlobalPlan, Costmap, int]
    ) -> tuple[GlobalPlan, Costmap]:
        """The route round the lanes (planned on ``costmap``) unless it fails or is longer
        than the one ``direct`` crosses them by by more than ``lane_cost`` per lane crossed."""
        plan, direct_costmap, crossed = direct
        assert self.params.lane_cost is not None
        if not self._unusable(round_plan):
            detour = float(polyline_arc(round_plan.path)[-1] - polyline_arc(plan.path)[-1])
            if detour <= self.params.lane_cost * crossed:
                return round_plan, costmap
        return plan, direct_costmap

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
    window = costmap.cost[r0 : row + k + 1, c0 : col + k + 1] < INSCRIBED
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
