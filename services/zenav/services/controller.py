"""The local-apf service: the tracker and the navigator with the hybrid's potential field.

It runs the :class:`~zenav.navigation.local_stack.LocalStack` that ``zenav sim`` runs, on
messages. Each scan becomes one frame, from the odometry pose at its stamp (interpolated between
the samples either side, exact when one has the scan's stamp). Every odometry message of a goal
is answered by a cmd_vel stamped with its stamp: a control cycle's on the odometry nearest each
control period (every one in simulation, where odometry comes once a period), else the last
cycle's command, held. A robot without a simulated world runs on the config's robot and control
period (:func:`robot_scenario`). Routes come from the global-planner service
(:class:`~zenav.services.remote_planner.RemotePlanner`). It publishes the goal's
:class:`~zenav.messages.NavigationStatus` (and answers it on query), the adopted routes and the
tracked obstacles; a contact the robot reports (the ground truth's count) ends the goal as a
collision, as in ``zenav sim``.

In lockstep the robot side sends each instant as one :class:`~zenav.messages.Step` (odometry, ground
truth and the newest scan's stamp) beside its scan, and the instant is answered once both have come
(:mod:`~zenav.services.robot_inputs`), whatever order the keys deliver them in, and from its own
stamp and odometry alone, so a replay may keep several instants in flight and get the same answers.
The last instant of a goal gets no command: the simulator then holds, as ``zenav sim`` ends its
loop.

When the scan or the odometry is older than its timeout (at each instant by its stamp in
lockstep, else by the wall clock), it commands zero and reports ``sensor_timeout`` until they
come back. Odometry stamped more than ``CLOCK_JUMP_S`` before the newest is a robot whose clock
started again (its simulator or driver restarted, a log played again): the goal ends
``sensor_timeout`` saying so, and the inputs, the tracks and the navigator start afresh on the
new clock, ready for the next goal.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass
from pathlib import Path

import msgspec

from zenav.choices import PlannerName
from zenav.local.limits import RobotLimits
from zenav.local.types import Pose2D, Twist2D
from zenav.messages import (
    CancelGoal,
    Clock,
    CmdVel,
    Goal,
    GroundTruth,
    Header,
    LaserScan,
    NavigationStatus,
    NavOutcome,
    NavState,
    OccupancyGrid,
    Odometry,
    Route,
    Step,
    TrackedObstacle,
    TrackedObstacles,
    Twist,
    to_seconds,
)
from zenav.navigation.control_rate import ControlRate
from zenav.navigation.local_stack import LocalStack
from zenav.navigation.outcome import Outcome
from zenav.perception.scan_frame import ScanFrame
from zenav.planning.global_planner import GlobalPlan
from zenav.services.config import RobotSection, ServicesConfig
from zenav.services.node import Node
from zenav.services.planner_server import planning_setup
from zenav.services.remote_planner import RemotePlanner
from zenav.services.robot_inputs import Instants, OdometryHistory, PendingScans, pose_of
from zenav.sim.runner import route_costmap
from zenav.sim.scenario import Scenario

MAP_RETRY_S = 1.0
STATUS_PERIOD_S = 0.2
"""A goal's status is published at least this often in stamp time, and at every change."""
STALE_CHECK_S = 0.05
CLOCK_JUMP_S = 1.0
"""Odometry this much older (s) than the newest is a clock started again, not a late message."""
STOP = Twist(0.0, 0.0)
ROBOT_CONTROL_PERIOD_S = 0.05
ROBOT_GOAL_TIMEOUT_S = 300.0


def robot_scenario(config: ServicesConfig) -> Scenario:
    """What local-apf runs on without a scenario (a real robot, a replay): the config's
    ``robot:`` and control period, a goal timeout of ``ROBOT_GOAL_TIMEOUT_S``; no world, for
    the map comes from the map service."""
    robot = msgspec.structs.asdict(config.robot or RobotSection())
    return Scenario(
        source=Path("local_apf"),
        name=config.robot_name,
        map_path=Path(config.map.file or "."),
        start=Pose2D(0.0, 0.0, 0.0),
        goal=(0.0, 0.0),
        robot=RobotLimits(**robot),
        timeout=ROBOT_GOAL_TIMEOUT_S,
        dt=config.local_apf.control_period_s or ROBOT_CONTROL_PERIOD_S,
    )


def tracked_obstacles(stamp_ns: int, frame: ScanFrame) -> TrackedObstacles:
    """The tracks of the frame of the scan at ``stamp_ns``, as local-apf publishes them."""
    return TrackedObstacles(
        header=Header(stamp=stamp_ns, frame_id="map"),
        obstacles=tuple(
            TrackedObstacle(
                id=t.track_id or 0, x=t.position[0], y=t.position[1],
                vx=t.velocity[0], vy=t.velocity[1], radius=t.radius,
            )
            for t in frame.tracks
        ),
    )  # fmt: skip


@dataclass
class _Mission:
    """One goal being driven to."""

    goal: Goal
    start_ns: int
    start_collisions: int
    rate: ControlRate
    state: NavState = NavState.PLANNING
    route_id: int = -1
    plan: GlobalPlan | None = None
    path_length_m: float = 0.0
    last_cycle: int = -1  # the stamp (ns) of the last odometry answered
    pose: tuple[float, float] | None = None  # where the last odometry answered was
    last_command: Twist = STOP
    stale: str = ""
    last_status: float = -math.inf


class Controller:
    """The local-apf service; see the module docstring."""

    def __init__(self, node: Node, config: ServicesConfig, scenario: Scenario | None) -> None:
        self.node = node
        self.config = config.local_apf
        self.setup, _ = planning_setup(config, scenario)
        if scenario is None:
            scenario = robot_scenario(config)
        elif self.config.control_period_s is not None:
            scenario = dataclasses.replace(scenario, dt=self.config.control_period_s)
        self.scenario = scenario
        self.period_ns = round(scenario.dt * 1e9)
        self.goal_timeout_s = self.config.goal_timeout_s or scenario.timeout
        self._lockstep = config.robot_bridge.lockstep
        self._speed = config.robot_bridge.speed
        self.planner = RemotePlanner(
            node.session,
            node.keys.plan,
            wait=config.robot_bridge.lockstep,
            timeout_s=self.config.plan_timeout_s,
            goal_id=lambda: self.mission.goal.goal_id if self.mission else "",
        )
        self.stack: LocalStack | None = None
        self.map_id = ""
        self._map: OccupancyGrid | None = None
        self.mission: _Mission | None = None
        self.status = NavigationStatus(header=Header(stamp=0), state=NavState.IDLE)
        self._scans = PendingScans()
        self._instants = Instants()  # lockstep
        self._odom = OdometryHistory()
        self._current: Odometry | None = None  # the odometry of the newest instant answered
        self._previous: Odometry | None = None  # and of the one before it
        self._clock: int | None = None
        self._collisions = 0
        self._seen_wall = {"scan": -math.inf, "odom": -math.inf}
        self._waiting: float | None = None  # the wall deadline of a goal waiting to start
        self._tracked: tuple[int, ScanFrame] | None = None  # (the scan's stamp, its frame):
        # its tracks are published once the cmd_vel is out
        keys = node.keys
        self._cmd = node.publisher(keys.cmd_vel, CmdVel)
        self._status = node.publisher(keys.status, NavigationStatus)
        self._routes = node.publisher(keys.route, Route)
        self._obstacles = node.publisher(keys.obstacles, TrackedObstacles)
        node.subscribe(keys.map, OccupancyGrid, self._on_map)
        node.subscribe(keys.scan, LaserScan, self._on_scan)
        if self._lockstep:  # one message an instant beside the scan: the step
            node.subscribe(keys.step, Step, self._on_step, deadline_s=scenario.dt)
        else:
            node.subscribe(keys.clock, Clock, self._on_clock)
            node.subscribe(keys.truth, GroundTruth, self._contact)
            node.subscribe(keys.odom, Odometry, self._on_odom, deadline_s=scenario.dt)
        node.subscribe(keys.goal, Goal, self._on_goal)
        node.subscribe(keys.cancel, CancelGoal, self._on_cancel)
        node.serve(keys.status, None, lambda _: self.status)
        self._ask_map = node.querier(keys.map, OccupancyGrid, self._on_map)
        self._ask_map(None)
        node.every(MAP_RETRY_S, lambda: self._ask_map(None) if self.stack is None else None)
        if not self._lockstep:
            node.every(STALE_CHECK_S, self._check_stale)
        node.every(STALE_CHECK_S, self._begin)

    # ----------------------------------------------------------------- inputs

    def _on_map(self, message: OccupancyGrid) -> None:
        if message.map_id == self.map_id:
            return
        costmap = route_costmap(message.to_grid(), self.scenario.robot.radius, self.setup.padding)
        from zenav.sim.runner import navigator_for

        overrides = {**self.config.planner, **self.setup.local}  # the scenario's keys win
        navigator = navigator_for(
            PlannerName.HYBRID, self.scenario, overrides, costmap, self.planner
        )
        self.stack = LocalStack(navigator, costmap)
        self.map_id, self._map = message.map_id, message
        self._scans.perceived = -1
        self.node.log.info("map", map_id=message.map_id)
        self._begin()

    def _on_clock(self, clock: Clock) -> None:
        self._clock = clock.stamp

    def _on_step(self, step: Step) -> None:
        self._restart_if_jumped(step.stamp)
        self._instants.add(step)
        self._on_odom(step.odometry)

    def _restart_if_jumped(self, stamp: int) -> None:
        """Start afresh if ``stamp`` is more than ``CLOCK_JUMP_S`` before the newest odometry:
        the robot's clock started again, and every input kept is of the old one."""
        samples = self._odom.samples
        if not samples or stamp >= samples[-1][0] - round(CLOCK_JUMP_S * 1e9):
            return
        newest = samples[-1][0]
        message = (
            f"the robot's clock went back from {newest / 1e9:.2f} s to {stamp / 1e9:.2f} s (its "
            "simulator or driver started again); send the goal again"
        )
        self.node.log.limited("warning", "clock_jumped_back", reason=message)
        mission = self.mission
        if mission is not None and not mission.state.terminal:
            self._end(stamp, NavOutcome.SENSOR_TIMEOUT, f"sensor_timeout: {message}")
        self._scans, self._instants, self._odom = PendingScans(), Instants(), OdometryHistory()
        self._current = self._previous = self._clock = None
        self._tracked = None
        if self._map is not None:  # the tracks and the navigator, built again on the same map
            self.map_id = ""
            self._on_map(self._map)

    def _contact(self, truth: GroundTruth) -> None:
        """A new contact the robot reports ends the goal as a collision."""
        self._collisions = truth.collisions
        mission = self.mission
        if mission is None or mission.state.terminal:
            return
        if truth.collisions > mission.start_collisions:
            self._end(truth.header.stamp, NavOutcome.COLLISION, "the robot touched an obstacle")

    def _on_scan(self, scan: LaserScan) -> None:
        if self._scans.add(scan):  # one of an old clock is not fresh
            self._seen_wall["scan"] = time.monotonic()
        if self._lockstep:
            self._advance()

    def _on_odom(self, odom: Odometry) -> None:
        stamp = odom.header.stamp
        self._restart_if_jumped(stamp)
        mission = self.mission
        if mission is not None and not mission.state.terminal and stamp == mission.last_cycle:
            self._seen_wall["odom"] = time.monotonic()
            if self.stack is not None and mission.state is NavState.PLANNING:
                self.stack.navigator.poll(to_seconds(stamp))  # the clock holds: has it come?
                self._progress(stamp)
            self._command(stamp, mission.last_command)  # asked again: the same answer
            return
        if not self._odom.add(odom):
            return
        self._seen_wall["odom"] = time.monotonic()
        if self._lockstep:
            self._advance()
        else:
            self._instant(odom)

    def _advance(self) -> None:
        """Lockstep: answer the instants whose step and scan (the one the step names) have both
        come, in stamp order."""
        for odom, truth in self._instants.complete(self._odom, self._scans):
            if truth is not None:
                self._contact(truth)
            self._instant(odom)

    def _instant(self, odom: Odometry) -> None:
        """One instant's odometry: perceive the scans it reaches, start a waiting goal, run the
        goal's cycle."""
        stamp = odom.header.stamp
        self._previous, self._current = self._current, odom
        self._perceive(stamp)
        self._begin()
        if self._lockstep:
            self._check_stale()
        mission = self.mission
        if (
            mission is not None
            and not mission.state.terminal
            and self._waiting is None
            and stamp > mission.last_cycle
        ):
            self._drive(odom)
        if self._tracked is not None:
            self._obstacles.put(tracked_obstacles(*self._tracked))
            self._tracked = None

    def _on_goal(self, goal: Goal) -> None:
        if self.mission is not None and not self.mission.state.terminal:
            self._end(self._now(), NavOutcome.CANCELED, f"preempted by goal {goal.goal_id}")
        self.mission = _Mission(goal, self._now(), self._collisions, ControlRate(self.period_ns))
        self._waiting = time.monotonic() + self.config.plan_timeout_s
        self._publish_status(self._now(), None, "waiting for the map and odometry")
        self._begin()

    def _begin(self) -> None:
        """Start the goal that waits for the map and odometry, once both have come; after
        ``plan_timeout_s`` of waiting it fails, saying what is missing."""
        mission = self.mission
        if self._waiting is None or mission is None:
            return
        if self.stack is None or self._current is None:
            if time.monotonic() >= self._waiting:
                self._waiting = None
                missing = "map" if self.stack is None else "odometry"
                self._end(self._now(), NavOutcome.NO_PATH, f"no {missing} came")
            return
        self._waiting = None
        goal = mission.goal
        odom = self._current
        start = odom.header.stamp
        rate = ControlRate(self.period_ns)
        self.mission = _Mission(
            goal, start, self._collisions, rate, pose=(odom.pose.x, odom.pose.y)
        )
        pose, at = pose_of(odom), to_seconds(start)
        outcome = self.stack.start(at, pose, (goal.pose.x, goal.pose.y), goal.tolerance)
        self.node.log.info("goal", goal_id=goal.goal_id, x=goal.pose.x, y=goal.pose.y)
        if outcome is not None:
            self._end(start, NavOutcome(outcome.value), self.stack.navigator.reason)
            return
        self._progress(start)
        self._drive(odom)  # the goal's first cycle is on the instant it started at

    def _on_cancel(self, cancel: CancelGoal) -> None:
        mission = self.mission
        if mission is None or mission.state.terminal:
            return
        if cancel.goal_id and cancel.goal_id != mission.goal.goal_id:
            return
        self._end(self._now(), NavOutcome.CANCELED, "canceled")
        self._command(mission.last_cycle if mission.last_cycle >= 0 else 0, STOP)

    # ----------------------------------------------------------------- the cycle

    def _perceive(self, until: int) -> None:
        """Take the newest scan that odometry has reached (older ones it passed are dropped)."""
        stack = self.stack
        scan = self._scans.take(until) if stack is not None else None
        if stack is None or scan is None:
            return
        pose = self._odom.pose_at(scan.header.stamp)
        if pose is None:
            return
        self._tracked = scan.header.stamp, stack.perceive(scan.to_scan(), pose)

    def _drive(self, odom: Odometry) -> None:
        """One odometry message of the goal: the path driven, then a control cycle if one is due
        (this odometry is nearer its time than the next will be), else the held command."""
        mission = self.mission
        assert mission is not None and mission.pose is not None
        stamp = odom.header.stamp
        x, y = mission.pose
        mission.path_length_m += math.hypot(odom.pose.x - x, odom.pose.y - y)
        mission.pose = (odom.pose.x, odom.pose.y)
        if not mission.rate.due(stamp):
            mission.last_cycle = stamp
            self._command(stamp, STOP if mission.stale else mission.last_command)
            return
        self._cycle(odom)

    def _cycle(self, odom: Odometry) -> None:
        mission, stack = self.mission, self.stack
        assert mission is not None and stack is not None
        stamp_ns = odom.header.stamp
        stamp = to_seconds(stamp_ns)
        mission.last_cycle = stamp_ns
        if mission.stale:
            mission.last_command = STOP
            self._progress(stamp_ns)
            self._command(stamp_ns, STOP)
            return
        navigator = stack.navigator
        decision = stack.cycle(stamp, pose_of(odom), Twist2D(odom.twist.v, odom.twist.omega))
        outcome = decision.outcome or navigator.check_timeout(stamp, self.goal_timeout_s)
        if outcome is not None:
            reason = navigator.reason if outcome is Outcome.NO_PATH else outcome.value
            self._end(stamp_ns, NavOutcome(outcome.value), reason)
            mission.last_command = STOP
            if not self._lockstep:  # in lockstep the simulator holds: no step follows the end
                self._command(stamp_ns, STOP)
            return
        command = decision.command.cmd_vel
        mission.last_command = Twist(command.v, command.omega)
        self._command(stamp_ns, mission.last_command)  # first: the robot waits for nothing else
        self._progress(stamp_ns)

    def _command(self, stamp_ns: int, twist: Twist) -> None:
        self._cmd.put(CmdVel(header=Header(stamp=stamp_ns, frame_id="base_link"), twist=twist))

    # ----------------------------------------------------------------- status

    def _progress(self, stamp_ns: int) -> None:
        """Publish the goal's status if it changed, or every ``STATUS_PERIOD_S``; the route
        if a new one was adopted (stamped ``stamp_ns``, the instant's own)."""
        mission, stack = self.mission, self.stack
        assert mission is not None and stack is not None
        navigator = stack.navigator
        state = NavState.PLANNING if navigator.planning else NavState.ACTIVE
        plan = navigator.plan
        if plan is not None and plan is not mission.plan:
            mission.plan, mission.route_id = plan, mission.route_id + 1
            self._routes.put(
                Route.from_plan(
                    plan,
                    header=Header(stamp=stamp_ns, frame_id="map"),
                    goal_id=mission.goal.goal_id,
                    route_id=mission.route_id,
                    map_id=self.map_id,
                )
            )
        changed = state is not mission.state
        mission.state = state
        if changed or to_seconds(stamp_ns) - mission.last_status >= STATUS_PERIOD_S:
            self._publish_status(stamp_ns, None, mission.stale)

    def _end(self, stamp_ns: int, outcome: NavOutcome, message: str) -> None:
        mission = self.mission
        assert mission is not None
        mission.state = outcome.state
        self._publish_status(stamp_ns, outcome, message)
        self.node.log.info("goal_ended", goal_id=mission.goal.goal_id, outcome=outcome.value,
                           message=message)  # fmt: skip

    def _publish_status(self, stamp_ns: int, outcome: NavOutcome | None, message: str) -> None:
        """The goal's status at ``stamp_ns``: stamped with it exactly (a bag's epoch stamps do
        not round-trip through float seconds, and a replay matches the goal's end by it)."""
        mission, stack, stamp = self.mission, self.stack, to_seconds(stamp_ns)
        assert mission is not None
        remaining = None
        if stack is not None and self._current is not None:
            remaining = stack.navigator.remaining_m(pose_of(self._current))
        replans = stack.navigator.replans if stack is not None else 0
        self.status = NavigationStatus(
            header=Header(stamp=stamp_ns, frame_id="map"),
            goal_id=mission.goal.goal_id,
            state=mission.state,
            outcome=outcome,
            distance_remaining_m=remaining,
            time_s=max((stamp_ns - mission.start_ns) / 1e9, 0.0),  # of ints: no float noise
            path_length_m=mission.path_length_m,
            replans=replans,
            route_id=max(mission.route_id, 0),
            message=message,
        )
        mission.last_status = stamp
        self._status.put(self.status)

    # ----------------------------------------------------------------- time and staleness

    def _now(self) -> int:
        """The present (ns): in lockstep the newest instant answered; live the simulation clock,
        else the newest odometry."""
        if self._clock is not None and not self._lockstep:
            return self._clock
        return self._current.header.stamp if self._current is not None else 0

    def _check_stale(self) -> None:
        """Zero and ``sensor_timeout`` while the scan or the odometry is too old; back to the
        goal when both are fresh again. Lockstep checks at each instant, live on a timer."""
        mission = self.mission
        if mission is None or mission.state.terminal or mission.last_cycle < 0:
            return  # a goal not yet driven is waiting for its inputs, which its status says
        limits = {"scan": self.config.scan_timeout_s, "odom": self.config.odom_timeout_s}
        ages = self._ages()
        stale = [f"{name} is {age:.2f} s old" for name, age in ages.items() if age > limits[name]]
        reason = "sensor_timeout: " + ", ".join(stale) if stale else ""
        if reason == mission.stale:
            return
        mission.stale = reason
        if reason:
            self._command(mission.last_cycle if mission.last_cycle >= 0 else 0, STOP)
            self.node.log.limited("warning", "sensor_timeout", reason=reason)
        self._publish_status(self._now(), None, reason)

    def _ages(self) -> dict[str, float]:
        """How old the newest scan and odometry are (s of stamp time): in lockstep at the
        instant, the scan perceived and the odometry before it (a gap in either is stale, as it
        was live); else by the wall time since they came, times the simulation's speed (1 on a
        robot)."""
        if self._lockstep:
            now = self._current.header.stamp if self._current is not None else 0
            before = self._previous.header.stamp if self._previous is not None else now
            return {"scan": (now - self._scans.perceived) / 1e9, "odom": (now - before) / 1e9}
        wall = time.monotonic()
        return {name: (wall - seen) * self._speed for name, seen in self._seen_wall.items()}
