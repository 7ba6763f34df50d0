"""The global-planner service: improved A*, key nodes and tangent arcs on the map service's map.

It answers the plan queryable: a :class:`~zenav.messages.PlanRequest` (start, goal, the blockers
the robot has seen) gets a :class:`~zenav.messages.PlanResult`, planned by
:func:`~zenav.navigation.replanner.plan_route` on the costmap ``zenav sim`` plans on
(:func:`~zenav.sim.runner.route_costmap`) with the blockers added
(:func:`~zenav.navigation.replanner.costmap_with`): the very route the in-process planner makes.
What does not depend on the request is set up once per map, when it arrives: a
:class:`~zenav.navigation.replanner.MapPlanner` (padded grid, search arrays, JPS+ table), moved
to a request's blockers by a local update (``GridPlanner.with_costmap``), as ``zenav sim``'s
in-process planner does per run. The landmarks of ``GlobalPlannerParams.landmarks`` (seconds to
measure on a building's map) are measured on a worker thread meanwhile, its kernels releasing the
GIL, so plans are answered at once: without them (plain A* or JPS+, still exactly optimal) until
they are ready, with them after. A plan without them may take another of the equal-cost paths, so
in lockstep a plan waits for them: until they are ready it is answered ``preparing``, which
local-apf asks again without counting the wait against its ``plan_timeout_s`` (the planner is
alive, and the simulator's clock holds meanwhile), and the route is then ``zenav sim``'s, bit for
bit. Until they are ready the service's health state is ``building_landmarks``.
A request that cannot be planned gets its typed status and a message (``goal_outside_map``, ...,
``no_map`` before a map has come), never silence. The map comes from the map queryable at start
and from the map topic when it is replaced. A planner shared by a fleet answers every robot's plan
queryable (``zenav/*/plan``) on the one map of a shared map service, which it asks for on its
own namespace.
"""

from __future__ import annotations

import threading
import time

from zenav.costmap import Costmap
from zenav.messages import Header, OccupancyGrid, PlanRequest, PlanResult, PlanStatus
from zenav.messages.keys import ANY_PLAN
from zenav.navigation.replanner import MapPlanner, costmap_with
from zenav.planning.grid_planner import LandmarksCancelledError
from zenav.planning.landmarks import NO_LANDMARKS, Landmarks
from zenav.services.config import ServicesConfig
from zenav.services.node import Node
from zenav.sim.runner import RouteSetup, RunSettings, route_costmap, route_setup
from zenav.sim.scenario import Scenario

MAP_FRAME = "map"
MAP_RETRY_S = 1.0
"""How often (wall time) the map is asked for until it comes."""
LANDMARKS_CHECK_S = 0.1
"""How often (wall time) a landmark build is checked for, so the health says it is done."""
BUILDING_LANDMARKS = "building_landmarks"
"""The health state while the map's landmarks are being measured (plans answered without)."""
CANCEL_WAIT_S = 10.0
"""How long closing waits for a cancelled landmark build's thread (it stops before its next
Dijkstra search)."""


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


class LandmarkBuild:
    """The landmarks of ``planner``'s map, measured on a thread of their own; :attr:`done` once
    they are there (:attr:`landmarks`: none if the build failed, :attr:`error` says why)."""

    def __init__(self, planner: MapPlanner) -> None:
        self.planner = planner
        self.landmarks: Landmarks = NO_LANDMARKS
        self.error = ""
        self.seconds = 0.0
        self._cancel = threading.Event()
        self._done = threading.Event()
        self._thread = threading.Thread(target=self._run, name="landmarks", daemon=True)
        self._thread.start()

    def _run(self) -> None:
        tick = time.perf_counter()
        try:
            self.landmarks = self.planner.measure_landmarks(self._cancel.is_set)
        except LandmarksCancelledError:
            pass
        except Exception as error:  # the service plans on without them, and says why
            self.error = repr(error)
        self.seconds = time.perf_counter() - tick
        self._done.set()

    @property
    def done(self) -> bool:
        return self._done.is_set()

    def cancel(self, *, wait: bool) -> None:
        """Give the build up (at its next Dijkstra search); ``wait`` for its thread to end,
        bounded by :data:`CANCEL_WAIT_S`."""
        self._cancel.set()
        if wait:
            self._thread.join(CANCEL_WAIT_S)


class PlannerServer:
    """Plans routes on the latest map; see the module docstring."""

    def __init__(self, node: Node, config: ServicesConfig, scenario: Scenario | None) -> None:
        self.node = node
        self.setup, self.radius = planning_setup(config, scenario)
        self.costmap: Costmap | None = None
        self.planner: MapPlanner | None = None
        self.map_id = ""
        self.lockstep = config.robot_bridge.lockstep
        self.build: LandmarkBuild | None = None
        """The landmark build under way, if any."""
        node.subscribe(node.keys.map, OccupancyGrid, self._on_map)
        node.serve(ANY_PLAN if config.fleet else node.keys.plan, PlanRequest, self._plan)
        self._ask_map = node.querier(node.keys.map, OccupancyGrid, self._on_map)
        self._ask_map(None)
        node.every(MAP_RETRY_S, self._ask_for_map)
        node.every(LANDMARKS_CHECK_S, self._take_landmarks)
        node.on_close(lambda: self._cancel_build(wait=True))

    def _ask_for_map(self) -> None:
        if self.costmap is None:
            self._ask_map(None)

    def _on_map(self, message: OccupancyGrid) -> None:
        if message.map_id == self.map_id:
            return
        self._cancel_build(wait=False)  # the old map's: its thread ends at its next search
        self.costmap = route_costmap(message.to_grid(), self.radius, self.setup.padding)
        self.planner = MapPlanner(self.costmap, self.setup.planner, landmarks=False)
        self.map_id = message.map_id
        if self.planner.landmark_count > 0:
            self.build = LandmarkBuild(self.planner)
            self.node.state = BUILDING_LANDMARKS
        self.node.log.info(
            "map",
            map_id=message.map_id,
            landmarks=self.planner.landmark_count,
            setup_ms=round(self.planner.grid.setup_ms, 1),
        )

    def _take_landmarks(self) -> None:
        """Plan with the landmarks from now on if their build is done."""
        build, planner = self.build, self.planner
        if build is None or planner is None or not build.done:
            return
        self.build = None
        planner.use_landmarks(build.landmarks)
        if build.error:  # plans stay optimal without them, but not zenav sim's in lockstep
            self.node.state = "degraded"
            self.node.log.error("landmarks_failed", map_id=self.map_id, error=build.error)
            return
        self.node.state = "ok"
        self.node.log.info(
            "landmarks",
            map_id=self.map_id,
            landmarks=int(build.landmarks.shape[1]),
            build_s=round(build.seconds, 2),
            mb=round(build.landmarks.nbytes / 1e6, 1),
        )

    def _cancel_build(self, *, wait: bool) -> None:
        if self.build is not None:
            self.build.cancel(wait=wait)
            self.build = None
            self.node.state = "ok"

    def _plan(self, request: PlanRequest) -> PlanResult:
        header = Header(stamp=request.header.stamp, frame_id=MAP_FRAME)
        if self.costmap is None or self.planner is None:
            return PlanResult(
                header=header,
                request_id=request.request_id,
                status=PlanStatus.NO_MAP,
                message="the planner has no map yet: is the map service running?",
            )
        if self.lockstep and self.build is not None and not self.build.done:
            return PlanResult(
                header=header,
                request_id=request.request_id,
                status=PlanStatus.PREPARING,
                message="measuring the map's landmarks, which a lockstep plan uses: ask again",
            )
        self._take_landmarks()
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
