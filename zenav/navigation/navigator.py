"""The hybrid navigator (paper Section III): global route, key nodes as sub-goals, a local planner.

Per control cycle the navigator decides, from the observation alone (time from stamps only):

1. the outcome: ``COLLISION`` (``collision_points`` scan returns inside the footprint, or the
   centre in an occupied cell: :mod:`~zenav.navigation.footprint`), ``REACHED`` (within
   ``goal_tolerance`` of the *final* goal, and only then);
2. what the scan shows: its points that the static map does not explain are blockers; the tracked
   obstacles that move (:mod:`~zenav.navigation.track_motion`) go to the local planner, the
   blockers on them pass, and the rest stand, remembered while out of view
   (:mod:`~zenav.navigation.obstacle_memory`);
3. the route (hybrid only): progress along it, whether it is blocked ahead or its sub-goal hidden
   (:mod:`~zenav.navigation.route`), and when either lasts, a replan from the current pose round
   the standing blockers, adopted with hysteresis (:mod:`~zenav.navigation.replanner`);
4. the sub-goal: key nodes in turn, skipping those inside an obstacle's influence
   (:mod:`~zenav.navigation.subgoals`). As the robot moves, a later key node (of the next
   ``lookahead_nodes``) that comes into sight is targeted directly: the key-node pruning of
   Section I, redone from the robot's actual position (a deviation from the paper, whose sub-goals
   change only when reached);
5. escapes from local minima and oscillation, which the paper leaves open: on each stall, the next
   rung of the escape ladder, or ``STUCK`` when none is left (:mod:`~zenav.navigation.escape`);
   with ``recovery``, Nav2's recovery actions and a replan instead
   (:mod:`~zenav.navigation.recovery`);
6. the command: the local planner's, for an observation whose ``goal`` is the current sub-goal
   (or, with ``carrot_distance``, the route point that far ahead of the robot, and the route up
   to it), or a recovery action's.

``use_global_plan=False`` runs the standalone baselines (APF, IAPF, DWA) through the same code:
the final goal is the only sub-goal and there is nothing to replan. What depends on one scan
alone (which tracks move, the standing blockers, the obstacle memory) is computed once, when the
scan's frame is handed over (:meth:`Navigator.observe`); every cycle until the next one uses it.
"""

from __future__ import annotations

import dataclasses
import math
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap
from zenav.local.types import (
    LocalCommand,
    LocalPlanner,
    Observation,
    Pose2D,
    TrackedObstacle,
    Twist2D,
)
from zenav.navigation.escape import EscapeLadder, Rung
from zenav.navigation.footprint import FootprintContact
from zenav.navigation.lanes import Lane, lanes_crossed, walked_lane
from zenav.navigation.obstacle_memory import ObstacleMemory
from zenav.navigation.outcome import Event, Outcome
from zenav.navigation.params import NavigatorParams
from zenav.navigation.recovery import Recovery
from zenav.navigation.replanner import InProcessPlanner, Replanner, RoutePlanner
from zenav.navigation.route import RouteFollower
from zenav.navigation.subgoals import Point, SubGoalKind, SubGoalQueue
from zenav.navigation.track_motion import TrackMotion
from zenav.perception.scan_frame import ScanFrame
from zenav.planning.global_planner import GlobalPlan

FloatArray = npt.NDArray[np.float64]
STOP = LocalCommand(Twist2D(0.0, 0.0), (0.0, 0.0))
_NO_POINTS = np.empty((0, 2))
_PROGRESS = (Event.SUBGOAL_REACHED, Event.SUBGOAL_PASSED, Event.SUBGOAL_LOOKAHEAD)


@dataclass(frozen=True, eq=False)
class NavigatorStep:
    """One cycle's decision: the command to send, the outcome once final, what happened."""

    command: LocalCommand
    outcome: Outcome | None
    events: tuple[str, ...]
    subgoal: Point


class Navigator:
    """The per-cycle decision logic of a navigation run; see the module docstring.

    Every plan, the first one and each replan, goes through ``route_planner`` (default: the global
    planner pipeline in process, :class:`InProcessPlanner`). Counters (over a run, counts of its
    events): ``replans`` (routes adopted after the first), ``skips`` (sub-goals dropped, for
    obstacles or as an escape), ``virtual_subgoals``, ``escalations`` (stalls handled, including
    the final give-up).
    """

    def __init__(
        self,
        costmap: Costmap,
        local_planner: LocalPlanner,
        params: NavigatorParams | None = None,
        route_planner: RoutePlanner | None = None,
    ) -> None:
        self.costmap = costmap
        self.local_planner = local_planner
        self.params = params or NavigatorParams()
        self.route_planner = route_planner if route_planner is not None else InProcessPlanner()
        radius = self.params.collision_radius
        self.collision_radius = costmap.params.robot_radius if radius is None else radius
        points = self.params.collision_points
        self._contact = FootprintContact(costmap, self.collision_radius, points)
        self._reset_run(0.0, (0.0, 0.0))
        self._started = False

    # ----------------------------------------------------------------- run lifecycle

    def _reset_run(self, stamp: float, goal: Point) -> None:
        resolution = self.costmap.grid.resolution
        self.goal = goal
        self._outcome: Outcome | None = None
        self._start_stamp = stamp
        self._events: Counter[Event] = Counter()
        self._last_command = STOP
        self._queue: SubGoalQueue | None = None
        self._route: RouteFollower | None = None
        self._replanner = Replanner(self.route_planner, self.costmap, goal, self.params, stamp)
        self._memory = ObstacleMemory(resolution, self.params.blocker_memory_s)
        self._motion = TrackMotion(self.params, resolution, self._memory.seen_through)
        self._frame = ScanFrame.empty()
        self._moving: tuple[TrackedObstacle, ...] = ()
        self._lanes: tuple[Lane, ...] | None = ()  # None: not yet found for this frame
        self._ladder = EscapeLadder(self.params, self.costmap, self.collision_radius)
        recovery = self.params.recovery
        self._recovery = None if recovery is None else Recovery(recovery, self.collision_radius)
        if self._recovery is not None:
            self._recovery.reset(stamp)
        self._controller_ok = True  # the local planner's last command was a legal one

    def start(
        self, stamp: float, pose: Pose2D, goal: Point, tolerance: float | None = None
    ) -> Outcome | None:
        """Begin a run to ``goal`` (reached within ``tolerance``; None: ``goal_tolerance``): plan
        globally (hybrid); ``NO_PATH`` when no route exists.

        A route that A* had to end elsewhere (``GlobalPlannerParams.goal_tolerance``) farther than
        ``goal_tolerance`` from the goal cannot reach it either: also ``NO_PATH``. The standalone
        baselines do not plan; they only refuse a goal outside the free map.
        """
        if tolerance is not None:
            self.params = dataclasses.replace(self.params, goal_tolerance=tolerance)
        self._reset_run(stamp, (float(goal[0]), float(goal[1])))
        self._started = True
        self.local_planner.reset()
        start = (pose.x, pose.y)
        if self.params.use_global_plan:
            self._replanner.request(stamp, self.costmap, start, _NO_POINTS)
            return self._first_route(stamp)
        else:
            if not self.costmap.free_at(np.array([self.goal]))[0]:
                return self._end(Outcome.NO_PATH)
            self._queue = SubGoalQueue([start, self.goal], self.params.subgoals)
        return None

    def _first_route(self, stamp: float) -> Outcome | None:
        """Follow the first route once it has come; ``NO_PATH`` if it cannot be followed."""
        plan = self._replanner.first()
        if plan is not None:
            self._adopt(stamp, plan, self.costmap)
        elif not self._replanner.pending:
            return self._end(Outcome.NO_PATH)
        return None

    def poll(self, stamp: float) -> None:
        """Follow the first route if it has come meanwhile (between cycles, e.g. while the
        robot's clock holds)."""
        if self.planning:
            self._first_route(stamp)

    @property
    def planning(self) -> bool:
        """Whether the run waits for its first route (a planner that answers later)."""
        return self._outcome is None and self._queue is None

    @property
    def reason(self) -> str:
        """Why the run's last plan could not be followed ("" if it could)."""
        return self._replanner.reason

    def remaining_m(self, pose: Pose2D) -> float | None:
        """How far the goal is from ``pose``: along the route, or straight without one (None
        before a run)."""
        if not self._started:
            return None
        position = (pose.x, pose.y)
        if self._route is not None:
            return self._route.remaining_length(position)
        return math.dist(position, self.goal)

    @property
    def plan(self) -> GlobalPlan | None:
        """The route being followed (None for the standalone baselines)."""
        return None if self._route is None else self._route.plan

    @property
    def outcome(self) -> Outcome | None:
        return self._outcome

    @property
    def subgoal(self) -> Point:
        return self.goal if self._queue is None else self._queue.current.point

    @property
    def replans(self) -> int:
        return self._events[Event.REPLAN]

    @property
    def skips(self) -> int:
        return self._events[Event.SUBGOAL_SKIPPED] + self._events[Event.ESCALATE_SKIP]

    @property
    def virtual_subgoals(self) -> int:
        return self._events[Event.ESCALATE_VIRTUAL]

    @property
    def escalations(self) -> int:
        stalls = (Event.NO_PROGRESS, Event.OSCILLATION, Event.CONTROLLER_FAILED)
        return sum(self._events[event] for event in stalls)

    def check_timeout(self, stamp: float, limit_s: float) -> Outcome | None:
        """End the run as ``TIMEOUT`` once ``limit_s`` of stamp time has passed since :meth:`start`.

        The limit is the caller's (simulated time); returns the run's outcome, if it has one.
        """
        if self._outcome is None and stamp - self._start_stamp >= limit_s:
            self._end(Outcome.TIMEOUT)
        return self._outcome

    def _end(self, outcome: Outcome) -> Outcome:
        self._outcome = outcome
        return outcome

    # ----------------------------------------------------------------- the control cycle

    def observe(self, frame: ScanFrame) -> None:
        """Take a new scan's frame (tracks attached, :meth:`ScanFrame.with_tracks`), once per
        scan: which tracks move, what stands and what the obstacle memory keeps are decided
        here, and every cycle until the next frame uses them."""
        self._frame = frame
        self._motion.record_scan(frame)
        self._moving = self._motion.moving(frame)
        self._lanes = None
        standing = frame.off_tracks({o.track_id for o in self._moving})
        motion = self._motion
        self._memory.update(frame.stamp, motion.latest, standing, motion.trails(self._moving))

    def step(self, stamp: float, pose: Pose2D, twist: Twist2D | None = None) -> NavigatorStep:
        """One control cycle at ``pose``, moving at ``twist``, on the latest frame."""
        if not self._started:
            raise RuntimeError("Navigator.step() before start()")
        if self.planning:
            self._first_route(stamp)
        if self._outcome is not None or self._queue is None:
            return NavigatorStep(STOP, self._outcome, (), self.subgoal)
        position = (pose.x, pose.y)
        frame, moving = self._frame, self._moving
        points, blockers = frame.points, frame.unmapped
        if self._contact.touches(position, points):
            return self._finish(Outcome.COLLISION, [Event.COLLISION])
        if math.dist(position, self.goal) <= self.params.goal_tolerance:
            return self._finish(Outcome.REACHED, [Event.REACHED])

        events: list[Event] = []
        if self._route is not None:
            events += self._follow_route(stamp, position, self._memory.points)
        events += self._update_subgoals(stamp, position, frame.tracks, blockers)
        action = None
        if self._recovery is None:
            events += self._watch_progress(stamp, position, points, blockers, frame.tracks, moving)
        else:
            action, recovered = self._recover(stamp, pose, points)
            events += recovered
        self._events.update(events)
        if self._outcome is not None:
            return NavigatorStep(STOP, self._outcome, tuple(events), self.subgoal)
        if action is not None:
            self._last_command = LocalCommand(action)
            return NavigatorStep(self._last_command, None, tuple(events), self.subgoal)

        self._controller_ok = True
        if self._replanner.pending and self._route is not None and self._route.blocked:
            self._last_command = STOP  # the route is blocked: stand until the new one comes
            return NavigatorStep(STOP, None, tuple(events), self.subgoal)
        goal, final, path = self._local_goal()
        obs = Observation(
            stamp=stamp,
            pose=pose,
            twist=twist or Twist2D(),
            scan=frame,
            goal=goal,
            final_goal=final,
            obstacles=moving,
            path=path,
        )
        self._last_command = self.local_planner.compute(obs)
        self._controller_ok = self._last_command.direction != (0.0, 0.0)
        return NavigatorStep(self._last_command, None, tuple(events), obs.goal)

    def _finish(self, outcome: Outcome, events: list[Event]) -> NavigatorStep:
        self._end(outcome)
        return NavigatorStep(STOP, outcome, tuple(events), self.subgoal)

    def _local_goal(self) -> tuple[Point, bool, FloatArray | None]:
        """The local planner's target, whether it is the final goal, and the route up to it: the
        sub-goal (no route), or with ``carrot_distance`` the route point that far ahead and the
        route from the robot's vertex to it (a virtual sub-goal comes first)."""
        assert self._queue is not None
        current = self._queue.current
        carrot = self.params.carrot_distance
        if carrot is None or self._route is None or current.kind is SubGoalKind.VIRTUAL:
            return current.point, self._queue.is_final, None
        ahead = self._route.point_ahead(carrot)
        stretch = self._route.stretch_ahead(carrot)
        return (self.goal, True, stretch) if ahead is None else (ahead, False, stretch)

    # ----------------------------------------------------------------- route and sub-goals

    def _follow_route(self, stamp: float, position: Point, blockers: FloatArray) -> list[Event]:
        """Track progress along the route; replan round ``blockers`` when it stays blocked, when
        the sub-goal has been out of sight for ``sight_lost_s`` (or periodically)."""
        assert self._route is not None and self._queue is not None
        events = [] if (came := self._collect(stamp, position)) is None else [came]
        route = self._route
        events += route.follow(stamp, position, blockers, self._queue.current)
        lost = Event.SUBGOAL_HIDDEN in events
        needed = route.blocked or lost
        crossing = not needed and self._crosses_lanes(stamp)
        if self._replanner.due(stamp, needed or crossing):
            events.append(
                self._replan(stamp, position, blockers, abandon=lost, round_only=crossing)
            )
        return events

    def _crosses_lanes(self, stamp: float) -> bool:
        """Whether the rest of the route crosses a lane and has not been replanned round the
        lanes for ``lane_replan_s``."""
        assert self._route is not None
        p, replanner = self.params, self._replanner
        if p.lane_cost is None or stamp - replanner.last_lane_replan < p.lane_replan_s:
            return False
        radius = self.costmap.params.robot_radius
        return lanes_crossed(self._route.remaining, self.lanes, radius) > 0

    @property
    def lanes(self) -> tuple[Lane, ...]:
        """The stretches the moving tracks of the latest frame have walked (found when first
        needed: a replan, or a route to check against them)."""
        if self._lanes is None:
            turn = self.params.lane_turn
            walked = (walked_lane(o, self._motion.trail(o.track_id), turn) for o in self._moving)
            self._lanes = tuple(lane for lane in walked if lane is not None)
        return self._lanes

    def _replan(
        self,
        stamp: float,
        position: Point,
        blockers: FloatArray,
        *,
        abandon: bool,
        round_only: bool = False,
    ) -> Event:
        """Ask for a route round ``blockers``, to replace the current one if it is better (or
        whatever it is, when the current one is to be ``abandon``-ed; with ``round_only``, only
        a route round the lanes); what came of it at once, or ``REPLAN_PENDING`` until the
        planner answers."""
        lanes = self.lanes
        replanner = self._replanner
        replanner.replan(
            stamp, position, blockers, abandon=abandon, lanes=lanes, round_only=round_only
        )
        came = self._collect(stamp, position)
        return Event.REPLAN_PENDING if came is None else came

    def _collect(self, stamp: float, position: Point) -> Event | None:
        """Follow a replanned route that has come back, if it replaces the current one."""
        assert self._route is not None
        replan = self._replanner.collect(position, self._route)
        if replan is None:
            return None
        if replan.plan is not None:
            self._adopt(stamp, replan.plan, replan.costmap)
        return replan.event

    def _adopt(self, stamp: float, plan: GlobalPlan, costmap: Costmap) -> None:
        """Follow ``plan`` (planned on ``costmap``) from its start, its key nodes as sub-goals."""
        self._route = RouteFollower(plan, costmap, self.params, self.collision_radius)
        self._queue = SubGoalQueue(plan.key_nodes, self.params.subgoals)
        self._ladder.target_changed(stamp)

    def _update_subgoals(
        self,
        stamp: float,
        position: Point,
        obstacles: Sequence[TrackedObstacle],
        blockers: FloatArray,
    ) -> list[Event]:
        assert self._queue is not None
        visible = self._visibility(position, blockers)
        events = list(self._queue.update(position, obstacles, blockers, visible))
        if visible is not None and self._queue.look_ahead(visible, self.params.lookahead_nodes):
            events.append(Event.SUBGOAL_LOOKAHEAD)
            events += self._queue.update(position, obstacles, blockers, visible)
        if events:
            self._ladder.target_changed(stamp)
        if any(event in _PROGRESS for event in events):
            self._ladder.progressed(position)
        return events

    def _visibility(self, position: Point, blockers: FloatArray) -> Callable[[Point], bool] | None:
        """The sight test from ``position`` on the route's costmap (None without a route)."""
        route = self._route
        if route is None:
            return None
        return lambda point: route.in_sight(position, point, blockers)

    # ----------------------------------------------------------------- stalls

    def _watch_progress(
        self,
        stamp: float,
        position: Point,
        points: FloatArray,
        blockers: FloatArray,
        obstacles: Sequence[TrackedObstacle],
        moving: tuple[TrackedObstacle, ...],
    ) -> list[Event]:
        """The stall watch; on a stall, the escape ladder's next rung, ``STUCK`` with none left."""
        assert self._queue is not None
        queue, ladder = self._queue, self._ladder
        rungs: tuple[Rung, ...] = (
            lambda: ladder.skip_subgoal(queue, self._visibility(position, blockers)),
            lambda: ladder.add_virtual_subgoal(queue, position, points, blockers, obstacles),
            lambda: self._replan_rung(stamp, position, blockers),
        )
        goal_distance = math.dist(position, self.goal)
        events = ladder.watch(
            stamp, position, queue.current.point, goal_distance, self._last_command, moving, rungs
        )
        if Event.ESCALATE_STUCK in events:
            self._end(Outcome.STUCK)
        return events

    def _recover(
        self, stamp: float, pose: Pose2D, points: FloatArray
    ) -> tuple[Twist2D | None, list[Event]]:
        """Nav2's recovery: the running action's command (None: the local planner drives), and
        its events; once an action ends, a replan (after forgetting the remembered blockers, for
        the clearing one); ``STUCK`` once the retries are spent."""
        assert self._recovery is not None
        command, events = self._recovery.update(stamp, pose, self._controller_ok, points)
        if Event.ESCALATE_STUCK in events:
            self._end(Outcome.STUCK)
            return command, events
        if events:  # the controller starts afresh
            self._controller_ok = True
            self.local_planner.reset()
        if Event.RECOVERY_DONE in events:
            if Event.RECOVERY_CLEAR in events:
                self._memory.clear()
            events += self._replan_rung(stamp, (pose.x, pose.y), self._memory.points)
        return command, events

    def _replan_rung(self, stamp: float, position: Point, blockers: FloatArray) -> list[Event]:
        """The ladder's third rung: replan round ``blockers`` and take whatever route comes."""
        if self._route is None:
            return []
        if self._replanner.pending:  # the route asked for replaces the current one, whatever it is
            self._replanner.abandon_current()
            return [Event.ESCALATE_REPLAN, Event.REPLAN_PENDING]
        return [Event.ESCALATE_REPLAN, self._replan(stamp, position, blockers, abandon=True)]
