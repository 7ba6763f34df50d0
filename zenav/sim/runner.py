"""One simulated navigation run: world, perception, navigator and local planner in one loop.

This composes the same pure modules the live services wrap (the local stack: scan frames,
tracker, navigator and local planner, :mod:`zenav.navigation.local_stack`), on simulated time
only, so a scenario and seed give the same run bit for bit. The only wall-clock reads are the
control-step timings, which are reported and never decide anything.

Each scan becomes one frame, from the odometry pose it was taken at, and that frame is what the
tracker, the navigator and the local planner see until the next scan (as a robot transforms a
scan at its stamp). The hybrid's local planner sees the costmap its route is planned on (the
map-aware obstacle model, :data:`APF_PLANNERS`). The two DWA hybrids run DWA as Nav2 does
(:data:`DWB_PLANNERS`): DWB's critics on the route up to a carrot ``DWB_PRUNE_DISTANCE`` ahead,
and Nav2's recovery when stalled. A* + DWA (the paper's "traditional hybrid", Table IV) follows
the cells of a traditional A* path, improved A* + DWA the hybrid's own route, so that it differs
from the hybrid in the local planner alone. SPL's reference length is the improved route for
every planner.

A run ends as ``collision`` on the navigator's own scan check (returns inside the footprint) or
on a true contact of any kind in the world, whichever comes first. ``collision_moving`` and
``collision_at_rest`` are the simulator's ground truth alone: the contact onsets with obstacle
discs, apart by whether the robot was moving (:data:`zenav.sim.world.AT_REST_SPEED`), counted
whether the navigator noticed them or not. A ``collision`` outcome with neither is a stop on the
scan check (a near miss) or a contact with a wall (``collision_kind``).
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import time
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from zenav.choices import Heuristic, SimMode
from zenav.choices import PlannerName as PlannerName
from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import OccupancyGrid
from zenav.local.apf import FieldTerms, PotentialFieldPlanner
from zenav.local.apf_params import ApfParams
from zenav.local.dwa import DwaParams, DwaPlanner
from zenav.local.dwb import DwbParams, DwbPlanner
from zenav.local.limits import MAX_SPEED, RobotLimits
from zenav.local.obstacle_model import ObstacleModel
from zenav.local.types import LocalPlanner
from zenav.mapio.errors import brief
from zenav.navigation.local_stack import LocalStack
from zenav.navigation.navigator import Navigator
from zenav.navigation.outcome import Outcome
from zenav.navigation.params import NavigatorParams
from zenav.navigation.recovery import RecoveryParams
from zenav.navigation.replanner import InProcessPlanner, RoutePlanner
from zenav.params import ParamError, field_names, replace_fields
from zenav.perception.tracking import truth_errors
from zenav.planning.global_planner import (
    MAX_LANDMARKS,
    TRADITIONAL,
    GlobalPlan,
    GlobalPlannerParams,
    plan_path,
)
from zenav.sim.scenario import Scenario, ScenarioError, is_finite_number
from zenav.sim.world import CollisionKind

DWB_PRUNE_DISTANCE = 2.0
"""The DWA hybrids track their route through a point this far ahead (m), the end of the plan as
Nav2's path handler prunes it (``prune_distance``); the hybrid targets the key nodes themselves
(the paper's Section III)."""

ASTAR_DWA_COST_WEIGHT = 2.0
"""A* + DWA's traditional A* plans on the costmap's costs, as Nav2's planners do (Smac's
``cost_travel_multiplier`` 2.0), unless the scenario sets a ``cost_weight``: on the binary grid
its route grazes the inflated band, which leaves DWB no room in clutter."""

DWA_PLANNERS = (PlannerName.DWA, PlannerName.ASTAR_DWA, PlannerName.IASTAR_DWA)
"""The planners whose local planner is a DWA."""
DWB_PLANNERS = (PlannerName.ASTAR_DWA, PlannerName.IASTAR_DWA)
"""The DWA hybrids, whose DWA is Nav2's DWB (:mod:`zenav.local.dwb`); the standalone ``dwa`` is
Fox et al.'s (:mod:`zenav.local.dwa`), as in the paper's simulations."""
ROUTED = (PlannerName.HYBRID, PlannerName.ASTAR_DWA, PlannerName.IASTAR_DWA)
"""The planners that follow a global route (the rest aim straight at the goal)."""

APF_PLANNERS = {
    PlannerName.APF: (FieldTerms.KHATIB, ObstacleModel.PAPER),
    PlannerName.IAPF: (FieldTerms.IAPF, ObstacleModel.PAPER),
    PlannerName.HYBRID: (FieldTerms.IAPF, ObstacleModel.MAP_AWARE),
}
"""What each potential-field planner drives: the field's terms and the obstacle model. The
hybrid's local planner sees the costmap its route is planned on; the baselines see the scan."""

GLOBAL_KEYS = {"heuristic", "cost_weight", "footprint_padding", "landmarks"}
"""Scenario ``planner:`` keys for the global planner; the rest go to the local planner."""


@dataclass(frozen=True)
class RunSettings:
    """What a run needs beyond the scenario: planner choice and global-planning margins.

    ``footprint_padding`` (m) is added to the robot radius for global planning only, like Nav2's
    footprint padding: key-node segments keep that much more clearance than the robot needs.
    """

    planner: PlannerName = PlannerName.HYBRID
    mode: SimMode | None = None  # None: the scenario's
    seed: int | None = None  # None: the scenario's
    footprint_padding: float = 0.1
    cost_weight: float = 0.0
    heuristic: Heuristic = Heuristic.OCTILE
    landmarks: int | Literal["auto"] = "auto"  # GlobalPlannerParams.landmarks
    record_trajectory: bool = True


@dataclass(frozen=True, eq=False)
class RunResult:
    """Everything measured in one run (times in simulated seconds unless named ``_ms``)."""

    scenario: str
    planner: PlannerName
    mode: SimMode
    outcome: Outcome
    time_s: float
    path_length_m: float
    cycles: int
    min_clearance_m: float
    collisions: int
    contact: CollisionKind | None  # what the first collision was with (None: no collision)
    plan_time_ms: float
    control_step_ms: npt.NDArray[np.float64]
    replans: int
    skips: int
    escalations: int
    velocity_error_median: float | None
    trajectory: npt.NDArray[np.float64]  # (n, 4): t, x, y, yaw
    global_path: npt.NDArray[np.float64]  # (n, 2): the route planned at the start (not replans)
    route_length_m: float  # the start-to-goal route's length, for every planner (nan: none)
    obstacle_tracks: npt.NDArray[np.float64]  # (n, k, 2): true centres per cycle (nan: absent)
    obstacle_radii: npt.NDArray[np.float64]  # (k,): the scenario's obstacles' radii
    min_obstacle_clearance_m: float | None = None  # true gap to obstacle discs (None: none met)
    collision_moving: int = 0  # contact onsets with obstacle discs while the robot moved
    collision_at_rest: int = 0  # ... while it was at rest: an obstacle ran into it
    reason: str = ""  # why no route could be followed (a no_path run; "" otherwise)

    @property
    def collision_kind(self) -> str | None:
        """What the run's first contact was with (:class:`~zenav.sim.world.CollisionKind`), or
        ``"scan"`` for a collision the navigator's own scan check called with no true contact
        (returns inside its footprint as it believed itself placed); None without one."""
        if self.contact is not None:
            return self.contact.value
        return "scan" if self.outcome is Outcome.COLLISION else None

    def summary(self, *, trajectory: bool = True) -> dict[str, Any]:
        """A JSON-ready summary; ``trajectory`` rows are ``[t, x, y, yaw]``."""
        steps = self.control_step_ms
        out: dict[str, Any] = {
            "scenario": self.scenario,
            "planner": self.planner.value,
            "mode": self.mode.value,
            "outcome": self.outcome.value,
            "time_s": self.time_s,
            "path_length_m": self.path_length_m,
            "cycles": self.cycles,
            "min_clearance_m": self.min_clearance_m,
            "collisions": self.collisions,
            "collision_kind": self.collision_kind,
            "min_obstacle_clearance_m": self.min_obstacle_clearance_m,
            "collision_moving": self.collision_moving,
            "collision_at_rest": self.collision_at_rest,
            "plan_time_ms": self.plan_time_ms,
            "control_step_ms_p50": float(np.percentile(steps, 50)) if steps.size else None,
            "control_step_ms_p99": float(np.percentile(steps, 99)) if steps.size else None,
            "replans": self.replans,
            "skips": self.skips,
            "escalations": self.escalations,
            "velocity_error_median": self.velocity_error_median,
            "route_length_m": self.route_length_m if math.isfinite(self.route_length_m) else None,
            "reason": self.reason,
        }
        if trajectory:
            out["trajectory"] = self.trajectory.tolist()
        return out


ROBOT_KEYS = field_names(RobotLimits())
"""The robot's own limits: a scenario states them under ``robot:``, never under ``planner:``."""


LocalParams = type[ApfParams] | type[DwaParams] | type[DwbParams]


def planner_keys(params_cls: LocalParams) -> set[str]:
    """The ``planner:`` keys of one local planner family: its parameters, less the robot's."""
    return field_names(params_cls()) - ROBOT_KEYS


def local_planner(
    name: PlannerName,
    scenario: Scenario,
    overrides: dict[str, Any],
    costmap: Costmap,
    mode: SimMode = SimMode.KINEMATIC,
) -> LocalPlanner:
    """The local planner for ``name``, with the scenario's robot and its overrides
    (:func:`local_params`)."""
    params = local_params(name, scenario, overrides, mode)
    if isinstance(params, DwbParams):
        return DwbPlanner(params)
    if isinstance(params, DwaParams):
        return DwaPlanner(params)
    terms, model = APF_PLANNERS[name]
    on_map = costmap if model is ObstacleModel.MAP_AWARE else None
    return PotentialFieldPlanner(terms, params, model, on_map)


def local_params(
    name: PlannerName,
    scenario: Scenario,
    overrides: dict[str, Any],
    mode: SimMode = SimMode.KINEMATIC,
    field: str = "planner",
) -> ApfParams | DwaParams | DwbParams:
    """The parameters of the local planner for ``name``: the scenario's robot, its control
    period, and ``overrides``, which ``field`` of ``scenario.source`` holds (a config file's
    ``local_apf.planner`` is checked up front this way).

    Overrides may name parameters of any local planner (a scenario serves them all); those of
    the other planner family are ignored, names of no planner are rejected, and so are the
    robot's limits (they belong under ``robot:``). In geometric mode the planner's
    ``max_speed`` is the point robot's ``step / dt``, the speed its velocity terms then see.
    """
    source = str(scenario.source)
    robot = scenario.robot
    if mode is SimMode.GEOMETRIC:
        speed = scenario.step / scenario.dt
        if speed > MAX_SPEED:
            raise ScenarioError(
                source,
                "step",
                f"{scenario.step:g} m a step of dt {scenario.dt:g} s is {speed:g} m/s in "
                f"geometric mode, over {MAX_SPEED:g} m/s",
                f"give a step of at most {MAX_SPEED * scenario.dt:g} m, or a longer dt",
            )
        robot = dataclasses.replace(robot, max_speed=speed)
    misplaced = sorted(set(overrides) & ROBOT_KEYS)
    if misplaced:
        raise ScenarioError(
            source, f"{field}.{misplaced[0]}", "a limit of the robot", f"set robot.{misplaced[0]}"
        )
    known = planner_keys(ApfParams) | planner_keys(DwaParams) | planner_keys(DwbParams)
    unknown = set(overrides) - known
    if unknown:
        first = sorted(unknown)[0]
        near = difflib.get_close_matches(first, known | GLOBAL_KEYS, n=1)
        raise ScenarioError(
            source,
            f"{field}.{first}",
            "not a parameter of any local planner",
            f"did you mean {near[0]}?" if near else f"use one of {sorted(known | GLOBAL_KEYS)}",
        )
    params_cls: LocalParams = ApfParams
    period: dict[str, float] = {"control_period": scenario.dt}
    if name in DWB_PLANNERS:
        params_cls, period = DwbParams, {}
    elif name in DWA_PLANNERS:
        params_cls, period = DwaParams, {"dt": scenario.dt}
    own = {key: value for key, value in overrides.items() if key in planner_keys(params_cls)}
    try:
        return replace_fields(params_cls(robot=robot), **{**period, **own})
    except ParamError as error:
        raise ScenarioError(source, f"{field}.{error.field}", error.problem) from None
    except (TypeError, ValueError) as error:
        raise ScenarioError(source, field, str(error)) from None


def _global_number(
    scenario: Scenario, overrides: dict[str, Any], key: str, default: float
) -> float:
    """The global-planning override ``key`` (popped from ``overrides``): a finite number >= 0."""
    value = overrides.pop(key, default)
    if not is_finite_number(value) or value < 0:
        raise ScenarioError(
            str(scenario.source),
            f"planner.{key}",
            f"must be a finite number >= 0, got {brief(value)}",
        )
    return float(value)


def _true_clearance_field(costmap: Costmap) -> npt.NDArray[np.float64]:
    """Distance (m) from each cell centre to the nearest occupied cell's edge, on the true map
    (the costmap's obstacle cells are the map's occupied ones: its clearance, less half a cell)."""
    return np.maximum(costmap.clearance - 0.5 * costmap.grid.resolution, 0.0)


@dataclass(frozen=True)
class RouteSetup:
    """A scenario's global planning: ``route`` is the improved A* route's parameters (SPL's
    reference for every planner), ``planner`` those of the route the run follows (the
    traditional A* on the costs for A* + DWA), ``padding`` the footprint padding (m) of the
    route's costmap and ``local`` the scenario's ``planner:`` keys left for the local planner."""

    route: GlobalPlannerParams
    planner: GlobalPlannerParams
    padding: float
    local: dict[str, Any]


def route_setup(scenario: Scenario, settings: RunSettings | None = None) -> RouteSetup:
    """The global planning of ``scenario`` under ``settings`` (its ``planner:`` keys win)."""
    settings = settings or RunSettings()
    overrides = dict(scenario.planner)
    padding = _global_number(scenario, overrides, "footprint_padding", settings.footprint_padding)
    heuristic = overrides.pop("heuristic", settings.heuristic)
    if heuristic not in tuple(Heuristic):
        raise ScenarioError(
            str(scenario.source),
            "planner.heuristic",
            f"unknown heuristic {brief(heuristic)}",
            f"use one of {', '.join(Heuristic)}",
        )
    landmarks = overrides.pop("landmarks", settings.landmarks)
    if landmarks != "auto" and (type(landmarks) is not int or not 0 <= landmarks <= MAX_LANDMARKS):
        raise ScenarioError(
            str(scenario.source),
            "planner.landmarks",
            f"must be a count from 0 to {MAX_LANDMARKS} or auto, got {brief(landmarks)}",
            "use auto (landmarks on maps of at least 1 M cells) or a count such as 16",
        )
    route = GlobalPlannerParams(
        heuristic=Heuristic(heuristic),
        cost_weight=_global_number(scenario, overrides, "cost_weight", settings.cost_weight),
        landmarks=landmarks,
    )
    planner = (
        dataclasses.replace(
            TRADITIONAL,
            cost_weight=route.cost_weight or ASTAR_DWA_COST_WEIGHT,
            landmarks=route.landmarks,
        )
        if settings.planner is PlannerName.ASTAR_DWA
        else route
    )
    return RouteSetup(route, planner, padding, overrides)


def route_costmap(grid: OccupancyGrid, robot_radius: float, padding: float) -> Costmap:
    """The costmap routes are planned on: the robot's radius plus ``padding`` inscribed, 0.5 m of
    inflation beyond it."""
    inscribed = robot_radius + padding
    return inflate(grid, InflationParams(robot_radius=inscribed, inflation_radius=inscribed + 0.5))


def navigator_for(
    name: PlannerName,
    scenario: Scenario,
    overrides: dict[str, Any],
    costmap: Costmap,
    route_planner: RoutePlanner,
    mode: SimMode = SimMode.KINEMATIC,
) -> Navigator:
    """The navigator of planner ``name`` on ``costmap`` for ``scenario``: its local planner
    (:func:`local_planner`), a global route when ``name`` follows one, through
    ``route_planner``."""
    dwb = name in DWB_PLANNERS
    return Navigator(
        costmap,
        local_planner(name, scenario, overrides, costmap, mode),
        NavigatorParams(
            use_global_plan=name in ROUTED,
            goal_tolerance=scenario.goal_tolerance,
            collision_radius=scenario.robot.radius,
            carrot_distance=DWB_PRUNE_DISTANCE if dwb else None,
            recovery=RecoveryParams() if dwb else None,
            lane_cost=None if dwb else NavigatorParams.lane_cost,  # Nav2 plans round no lanes
        ),
        route_planner,
    )


def hybrid_stack(scenario: Scenario) -> LocalStack:
    """The hybrid's LocalStack for ``scenario``, routes planned in this process: what the
    benchmarks time the services against."""
    setup = route_setup(scenario)
    costmap = route_costmap(scenario.load_map(), scenario.robot.radius, setup.padding)
    navigator = navigator_for(
        PlannerName.HYBRID, scenario, setup.local, costmap, InProcessPlanner(setup.planner)
    )
    return LocalStack(navigator, costmap)


def run(scenario: Scenario, settings: RunSettings | None = None) -> RunResult:
    """Run ``scenario`` to its outcome with the chosen planner."""
    settings = settings or RunSettings()
    if settings.seed is not None:
        scenario = dataclasses.replace(scenario, seed=settings.seed)
    mode = settings.mode or scenario.mode
    setup = route_setup(scenario, settings)
    grid = scenario.load_map()
    world = scenario.world(grid)
    radius = scenario.robot.radius
    costmap = route_costmap(grid, radius, setup.padding)
    navigator = navigator_for(
        settings.planner, scenario, setup.local, costmap, InProcessPlanner(setup.planner), mode
    )
    stack = LocalStack(navigator, costmap)
    clearance_field = _true_clearance_field(costmap)

    outcome = stack.start(world.time, world.pose, scenario.goal)
    first_plan = navigator.plan
    reference = (
        first_plan
        if first_plan is not None and setup.planner == setup.route
        else plan_path(costmap, (world.pose.x, world.pose.y), scenario.goal, setup.route)
    )
    step_ms: list[float] = []
    trajectory: list[tuple[float, float, float, float]] = []
    tracks: list[npt.NDArray[np.float64]] = []
    velocity_errors: list[npt.NDArray[np.float64]] = []
    min_clearance = np.inf
    while outcome is None:
        pose = world.odom_pose
        scan, fresh = world.scan()
        tick = time.perf_counter()
        if fresh:  # one frame, from the pose the scan was taken at
            stack.perceive(scan, pose)
        decision = stack.cycle(world.time, pose, world.twist)
        step_ms.append(1e3 * (time.perf_counter() - tick))

        truth = world.obstacle_snapshot()
        if settings.record_trajectory:
            trajectory.append((world.time, world.pose.x, world.pose.y, world.pose.yaw))
            centres = np.full((len(scenario.obstacles), 2), np.nan)  # nan: not there yet
            centres[truth.index] = truth.centres
            tracks.append(centres)
        if fresh and len(truth.radii) and stack.frame is not None:
            velocity_errors.append(
                truth_errors(stack.frame.tracks, truth.centres, truth.velocities)[1]
            )
        min_clearance = min(
            min_clearance, _clearance(world.pose, radius, grid, clearance_field, truth)
        )
        outcome = decision.outcome or navigator.check_timeout(world.time, scenario.timeout)
        if outcome is not None:
            break
        command = decision.command
        hits = world.step(
            command.direction if mode is SimMode.GEOMETRIC else command.cmd_vel, scenario.dt
        )
        if hits:  # the contact's own instant counts in the clearance too
            outcome = Outcome.COLLISION
            min_clearance = min(
                min_clearance,
                _clearance(world.pose, radius, grid, clearance_field, world.obstacle_snapshot()),
            )

    errors = np.concatenate(velocity_errors) if velocity_errors else np.empty(0)
    finite = errors[np.isfinite(errors)]
    obstacle_tracks = np.array(tracks).reshape(len(tracks), len(scenario.obstacles), 2)
    obstacle_contacts = [c for c in world.collisions if c.kind is CollisionKind.OBSTACLE]
    return RunResult(
        scenario=scenario.name,
        planner=settings.planner,
        mode=mode,
        outcome=outcome,
        time_s=world.time,
        path_length_m=world.distance_travelled,
        cycles=world.steps,
        min_clearance_m=float(min_clearance),
        collisions=len(world.collisions),
        contact=world.collisions[0].kind if world.collisions else None,
        plan_time_ms=first_plan.grid_plan.plan_time_ms if first_plan is not None else 0.0,
        control_step_ms=np.asarray(step_ms),
        replans=navigator.replans,
        skips=navigator.skips,
        escalations=navigator.escalations,
        velocity_error_median=float(np.median(finite)) if finite.size else None,
        trajectory=np.asarray(trajectory, dtype=np.float64).reshape(-1, 4),
        global_path=first_plan.path if first_plan is not None else np.empty((0, 2)),
        route_length_m=_route_length(reference),
        obstacle_tracks=obstacle_tracks,
        obstacle_radii=np.array([o.radius for o in scenario.obstacles], dtype=np.float64),
        min_obstacle_clearance_m=world.min_obstacle_clearance,
        collision_moving=sum(not c.at_rest for c in obstacle_contacts),
        collision_at_rest=sum(c.at_rest for c in obstacle_contacts),
        reason=navigator.reason if outcome is Outcome.NO_PATH else "",
    )


def _route_length(plan: GlobalPlan) -> float:
    """The planned route's length (m; nan without a route): the reference length of SPL, the
    improved route for every planner (the standalone baselines and A* + DWA get one planned
    for it alone)."""
    return plan.route.length_m if plan.ok and plan.route is not None else math.nan


def _clearance(
    pose: Any, radius: float, grid: OccupancyGrid, field_m: npt.NDArray[np.float64], truth: Any
) -> float:
    """The robot disc's true clearance to walls and moving obstacles (negative: overlap)."""
    row, col = grid.world_to_cell(pose.x, pose.y)
    wall = field_m[row, col] - radius if grid.contains((row, col)) else -radius
    if truth.radii.size == 0:
        return float(wall)
    gaps = np.hypot(truth.centres[:, 0] - pose.x, truth.centres[:, 1] - pose.y)
    return float(min(wall, (gaps - truth.radii - radius).min()))
