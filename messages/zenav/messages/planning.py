"""Goals, plan requests and routes: the global planner's side of the wire.

A :class:`Route` carries a :class:`zenav.planning.global_planner.GlobalPlan` losslessly (float64
bytes, exact segments), except the grid search's cell path: the navigator follows ``path`` and
``key_nodes``, never the cells, so only their count travels. The planner modules are imported
lazily, by the conversions, so that services which never plan stay light (no numba, no scipy).
"""

from __future__ import annotations

import itertools
import math
from enum import StrEnum
from typing import TYPE_CHECKING, Annotated

import msgspec
import numpy as np
import numpy.typing as npt
from msgspec import Meta

from zenav.messages.common import (
    XY,
    Header,
    Message,
    NonNegFloat,
    NonNegInt,
    Pose2D,
    PositiveFloat,
    require_finite,
    require_finite_xy,
)
from zenav.messages.packing import check_points, pack_points, points_view

if TYPE_CHECKING:
    from zenav.planning.global_planner import GlobalPlan

GoalId = Annotated[str, Meta(min_length=1)]


class PlanStatus(StrEnum):
    """A plan's outcome: :class:`zenav.planning.astar.PlanStatus` (Nav2's ComputePathToPose
    codes) and three the planner service adds: ``NO_MAP`` (it holds no map yet), ``PREPARING``
    (it holds the map but is still setting it up: ask again) and ``INVALID_REQUEST`` (the request
    cannot be planned as sent, e.g. in another frame)."""

    OK = "ok"
    START_OUTSIDE_MAP = "start_outside_map"
    GOAL_OUTSIDE_MAP = "goal_outside_map"
    START_OCCUPIED = "start_occupied"
    GOAL_OCCUPIED = "goal_occupied"
    NO_VALID_PATH = "no_valid_path"
    NO_MAP = "no_map"
    PREPARING = "preparing"
    INVALID_REQUEST = "invalid_request"


class Goal(Message, frozen=True, kw_only=True):
    """A navigation goal. ``goal_id`` is the sender's (e.g. ``uuid.uuid4().hex``) and names every
    status and route that answers it; the planner may ignore ``pose.yaw``. ``tolerance`` in m."""

    header: Header
    goal_id: GoalId
    pose: Pose2D
    tolerance: PositiveFloat

    def __post_init__(self) -> None:
        require_finite(self, "tolerance")


class CancelGoal(Message, frozen=True, kw_only=True):
    """Cancel the goal ``goal_id``; the empty id cancels whatever goal is active."""

    header: Header
    goal_id: str = ""


class Line(msgspec.Struct, frozen=True, tag="line"):
    """A straight piece of a route from ``start`` to ``end`` (m)."""

    start: XY
    end: XY

    def __post_init__(self) -> None:
        require_finite_xy("start", self.start)
        require_finite_xy("end", self.end)

    @property
    def length(self) -> float:
        return math.dist(self.start, self.end)


class Arc(msgspec.Struct, frozen=True, tag="arc"):
    """A tangent arc of ``radius`` (m) about ``center`` from ``start`` (at ``start_angle``, rad)
    to ``end``, sweeping ``sweep`` rad (counter-clockwise positive)."""

    center: XY
    radius: PositiveFloat
    start: XY
    end: XY
    start_angle: float
    sweep: float

    def __post_init__(self) -> None:
        for name in ("center", "start", "end"):
            require_finite_xy(name, getattr(self, name))
        require_finite(self, "radius", "start_angle", "sweep")

    @property
    def length(self) -> float:
        return self.radius * abs(self.sweep)


Segment = Line | Arc


class GridSearch(msgspec.Struct, frozen=True, kw_only=True):
    """What the grid search reported (:class:`zenav.planning.astar.GridPlan`): its cost and
    length (m), expansions, time (ms, and its setup, search and extraction parts), start and goal
    cells ``(row, col)``, whether the goal was moved to a free cell, and how many cells its path
    had (the cells stay with the planner).
    """

    cost: NonNegFloat
    length_m: NonNegFloat
    expansions: NonNegInt
    plan_time_ms: NonNegFloat
    start_cell: tuple[int, int]
    goal_cell: tuple[int, int]
    goal_adjusted: bool = False
    message: str = ""
    cells: NonNegInt = 0
    setup_ms: NonNegFloat = 0.0
    search_ms: NonNegFloat = 0.0
    extract_ms: NonNegFloat = 0.0

    def __post_init__(self) -> None:
        require_finite(
            self, "cost", "length_m", "plan_time_ms", "setup_ms", "search_ms", "extract_ms"
        )


class Route(Message, frozen=True, kw_only=True):
    """A planned route to goal ``goal_id`` on map ``map_id``, in ``header.frame_id``.

    ``key_nodes`` (the key-node polyline, start and goal included) and ``path`` (the smoothed
    route resampled for the controllers) are packed float64 ``(x, y)`` pairs, at least two each.
    ``segments`` are the smoothed route's lines and arcs, each starting exactly where the one
    before it ends. ``route_id`` counts the routes adopted for one goal (0 is the first).
    """

    header: Header
    goal_id: str
    route_id: NonNegInt = 0
    map_id: str = ""
    start: XY
    goal: XY
    key_nodes: bytes
    path: bytes
    segments: tuple[Segment, ...]
    min_clearance_m: NonNegFloat
    search: GridSearch

    def __post_init__(self) -> None:
        require_finite_xy("start", self.start)
        require_finite_xy("goal", self.goal)
        check_points("key_nodes", self.key_nodes, min_rows=2)
        check_points("path", self.path, min_rows=2)
        if not self.segments:
            raise ValueError("segments must not be empty")
        for i, (before, after) in enumerate(itertools.pairwise(self.segments), start=1):
            if after.start != before.end:
                raise ValueError(
                    f"segment {i} starts at {after.start}, not where segment {i - 1} ends "
                    f"({before.end})"
                )

    @property
    def length_m(self) -> float:
        """The route's length (m): the sum of its segments' (``SmoothPath.length_m``)."""
        return float(sum(segment.length for segment in self.segments))

    def key_nodes_array(self) -> npt.NDArray[np.float64]:
        """The key nodes as a read-only ``(n, 2)`` float64 view (no copy)."""
        return points_view(self.key_nodes)

    def path_array(self) -> npt.NDArray[np.float64]:
        """The resampled path as a read-only ``(n, 2)`` float64 view (no copy)."""
        return points_view(self.path)

    @classmethod
    def from_plan(
        cls,
        plan: GlobalPlan,
        *,
        header: Header,
        goal_id: str,
        route_id: int = 0,
        map_id: str = "",
    ) -> Route:
        """The route of a successful plan (``ValueError`` for a failed one)."""
        if not plan.ok or plan.route is None:
            raise ValueError(f"only a successful plan is a route, got {plan.status.value}")
        gp = plan.grid_plan
        return cls(
            header=header,
            goal_id=goal_id,
            route_id=route_id,
            map_id=map_id,
            start=(float(plan.start[0]), float(plan.start[1])),
            goal=(float(plan.goal[0]), float(plan.goal[1])),
            key_nodes=pack_points(plan.key_nodes),
            path=pack_points(plan.path),
            segments=tuple(
                msgspec.convert(segment.to_dict(), Segment) for segment in plan.route.segments
            ),
            min_clearance_m=plan.min_clearance_m,
            search=GridSearch(
                cost=gp.cost,
                length_m=gp.length_m,
                expansions=gp.expansions,
                plan_time_ms=gp.plan_time_ms,
                start_cell=(int(gp.start[0]), int(gp.start[1])),
                goal_cell=(int(gp.goal[0]), int(gp.goal[1])),
                goal_adjusted=gp.goal_adjusted,
                message=gp.message,
                cells=len(gp.cells),
                setup_ms=gp.setup_ms,
                search_ms=gp.search_ms,
                extract_ms=gp.extract_ms,
            ),
        )

    def to_plan(self) -> GlobalPlan:
        """The :class:`GlobalPlan` this route carries: every field as the planner made it
        (arrays read-only), except ``grid_plan.cells``, which is empty."""
        from zenav.planning.astar import GridPlan
        from zenav.planning.astar import PlanStatus as SearchStatus
        from zenav.planning.global_planner import GlobalPlan
        from zenav.planning.smoothing import ArcSegment, LineSegment, SmoothPath

        search = self.search
        grid_plan = GridPlan(
            status=SearchStatus.OK,
            cells=np.empty((0, 2), dtype=np.int64),
            cost=search.cost,
            length_m=search.length_m,
            expansions=search.expansions,
            plan_time_ms=search.plan_time_ms,
            start=search.start_cell,
            goal=search.goal_cell,
            goal_adjusted=search.goal_adjusted,
            message=search.message,
            setup_ms=search.setup_ms,
            search_ms=search.search_ms,
            extract_ms=search.extract_ms,
        )
        kinds = {Line: LineSegment, Arc: ArcSegment}
        segments = tuple(kinds[type(s)](**msgspec.structs.asdict(s)) for s in self.segments)
        return GlobalPlan(
            grid_plan=grid_plan,
            start=self.start,
            goal=self.goal,
            key_nodes=self.key_nodes_array(),
            route=SmoothPath(segments),
            path=self.path_array(),
            min_clearance_m=self.min_clearance_m,
        )


class PlanRequest(Message, frozen=True, kw_only=True):
    """Ask the planner for a route from ``start`` to ``goal`` (m) within ``tolerance`` (m) of it.

    ``blockers`` are packed float64 ``(x, y)`` obstacle points the robot has seen that the map
    does not show; the planner adds them to its costmap. ``replan`` marks a request for a goal
    already being driven to. ``goal_id`` (if any) is copied into the route. A start inside the
    inflated band plans from the nearest traversable cell within ``start_search`` (m).
    """

    header: Header
    request_id: NonNegInt
    goal_id: str = ""
    start: Pose2D
    goal: XY
    tolerance: NonNegFloat = 0.0
    blockers: bytes = b""
    replan: bool = False
    start_search: NonNegFloat = 0.5

    def __post_init__(self) -> None:
        require_finite_xy("goal", self.goal)
        require_finite(self, "tolerance", "start_search")
        check_points("blockers", self.blockers)

    def blockers_array(self) -> npt.NDArray[np.float64]:
        """The blockers as a read-only ``(n, 2)`` float64 view (no copy)."""
        return points_view(self.blockers)


class PlanResult(Message, frozen=True, kw_only=True):
    """The planner's answer to request ``request_id``: a route exactly when ``status`` is OK,
    and otherwise a human-readable ``message`` saying why not."""

    header: Header
    request_id: NonNegInt
    status: PlanStatus
    message: str = ""
    route: Route | None = None

    def __post_init__(self) -> None:
        if (self.route is not None) != (self.status == PlanStatus.OK):
            raise ValueError(
                f"status {self.status.value} must come with a route exactly when it is ok"
            )

    @classmethod
    def from_plan(
        cls,
        plan: GlobalPlan,
        *,
        header: Header,
        request_id: int,
        goal_id: str = "",
        route_id: int = 0,
        map_id: str = "",
    ) -> PlanResult:
        """The answer that carries ``plan``: its status and message, and its route if ok."""
        route = None
        if plan.ok:
            route = Route.from_plan(
                plan, header=header, goal_id=goal_id, route_id=route_id, map_id=map_id
            )
        return cls(
            header=header,
            request_id=request_id,
            status=PlanStatus(plan.status.value),
            message=plan.grid_plan.message,
            route=route,
        )
