"""The global-planner service: improved A*, key nodes and tangent arcs on the map service's map.

It answers the plan queryable: a :class:`~zenav.messages.PlanRequest` (start, goal, the blockers
the robot has seen) gets a :class:`~zenav.messages.PlanResult`, planned by
:func:`~zenav.navigation.replanner.plan_route` on the costmap ``zenav sim`` plans on
(:func:`~zenav.sim.runner.route_costmap`) with the blockers added
(:func:`~zenav.navigation.replanner.costmap_with`): the very route the in-process planner makes.
What does not depend on the request is set up once per map, when it arrives and before any plan
is answered: a :class:`~zenav.navigation.replanner.MapPlanner` (padded grid, search arrays, JPS+
table, the landmarks of ``GlobalPlannerParams.landmarks``), moved to a request's blockers by a
local update (``GridPlanner.with_costmap``), as ``zenav sim``'s in-process planner does per run.
A request that cannot be planned gets its typed status and a message (``goal_outside_map``, ...,
``no_map`` before a map has come), never silence. The map comes from the map queryable at start
and from the map topic when it is replaced. A planner shared by a fleet answers every robot's plan
queryable (``zenav/*/plan``) on the one map of a shared map service, which it asks for on its
own namespace.
"""

from __future__ import annotations

from zenav.costmap import Costmap
from zenav.messages import Header, OccupancyGrid, PlanRequest, PlanResult, PlanStatus
from zenav.messages.keys import ANY_PLAN
from zenav.navigation.replanner import MapPlanner, costmap_with
from zenav.services.config import ServicesConfig
from zenav.services.node import Node
from zenav.sim.runner import RouteSetup, RunSettings, route_costmap, route_setup
from zenav.sim.scenario import Scenario

MAP_FRAME = "map"
MAP_RETRY_S = 1.0
"""How often (wall time) the map is asked for until it comes."""


def planning_setup(config: ServicesConfig, scenario: Scenario | None) -> tuple[RouteSetup, float]:
    """The route's planner parameters and footprint padding, and the robot's radius: the
    scenario's, with the config's ``global_planner`` section as the defaults its keys override."""
    section = config.global_planner
    defaults = RunSettings()
    settings = RunSettings(
        footprint_padding=(
            defaults.footprint_padding
            if section.footprint_padding is None
            else section.footprint_padding
        ),
        cost_weight=defaults.cost_weight if section.cost_weight is None else section.cost_weight,
        heuristic=defaults.heuristic if section.heuristic is None else section.heuristic,
        landmarks=defaults.landmarks if section.landmarks is None else section.landmarks,
    )
    if scenario is not None:
        return route_setup(scenario, settings), scenario.robot.radius
    robot = config.robot
    radius = robot.radius if robot is not None else 0.22
    from zenav.planning.global_planner import GlobalPlannerParams

    params = GlobalPlannerParams(
        heuristic=settings.heuristic, cost_weight=settings.cost_weight, landmarks=settings.landmarks
    )
    return RouteSetup(params, params, settings.footprint_padding, {}), radius


class PlannerServer:
    """Plans routes on the latest map; see the module docstring."""

    def __init__(self, node: Node, config: ServicesConfig, scenario: Scenario | None) -> None:
        self.node = node
        self.setup, self.radius = planning_setup(config, scenario)
        self.costmap: Costmap | None = None
        self.planner: MapPlanner | None = None
        self.map_id = ""
        node.subscribe(node.keys.map, OccupancyGrid, self._on_map)
        node.serve(ANY_PLAN if config.fleet else node.keys.plan, PlanRequest, self._plan)
        self._ask_map = node.querier(node.keys.map, OccupancyGrid, self._on_map)
        self._ask_map(None)
        node.every(MAP_RETRY_S, self._ask_for_map)

    def _ask_for_map(self) -> None:
        if self.costmap is None:
            self._ask_map(None)

    def _on_map(self, message: OccupancyGrid) -> None:
        if message.map_id == self.map_id:
            return
        self.costmap = route_costmap(message.to_grid(), self.radius, self.setup.padding)
        self.planner = MapPlanner(self.costmap, self.setup.planner)
        self.map_id = message.map_id
        grid = self.planner.grid
        self.node.log.info(
            "map",
            map_id=message.map_id,
            landmarks=int(grid.landmarks.shape[1]),
            setup_ms=round(grid.setup_ms, 1),
        )

    def _plan(self, request: PlanRequest) -> PlanResult:
        header = Header(stamp=request.header.stamp, frame_id=MAP_FRAME)
        if self.costmap is None or self.planner is None:
            return PlanResult(
                header=header,
                request_id=request.request_id,
                status=PlanStatus.NO_MAP,
                message="the planner has no map yet: is the map service running?",
            )
        start = (request.start.x, request.start.y)
        blockers = request.blockers_array()
        costmap = costmap_with(self.costmap, blockers, start) if len(blockers) else self.costmap
        plan = self.planner.plan(costmap, start, request.goal, request.start_search)
        return PlanResult.from_plan(
            plan,
            header=header,
            request_id=request.request_id,
            goal_id=request.goal_id,
            map_id=self.map_id,
        )
