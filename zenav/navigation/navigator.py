"""The hybrid navigator (paper Section III): global route, key nodes as sub-goals, a local planner.

Per control cycle the navigator decides, from the observation alone (time from stamps only):

1. the outcome: ``COLLISION`` (``collision_points`` scan returns inside the footprint, or the
   centre in an occupied cell), ``REACHED`` (within ``goal_tolerance`` of the *final* goal, and
   only then);
2. replanning: when scan points that the static map does not explain (and that are not on a
   moving tracked obstacle) lie on the remaining route within ``block_lookahead`` for
   ``block_cycles`` cycles, or when the current key node has been hidden from the robot by the
   static map for ``sight_lost_s`` (the robot was pushed off its route; a deviation from the
   paper, whose sub-goals are fixed once planned), A* replans from the current pose on the
   costmap with those cells added. Hysteresis: at most one automatic replan per
   ``replan_min_interval_s``, and a new route is adopted only when the current one is blocked or
   the new one is shorter than the remaining route by ``route_margin``;
3. the sub-goal: key nodes in turn, skipping those inside an obstacle's influence (step 4). As
   the robot moves, a later key node (of the next ``lookahead_nodes``) that comes into sight is
   targeted directly: the key-node pruning of Section I, redone from the robot's actual position
   (a deviation from the paper, whose sub-goals change only when reached). A node is in sight when
   the segment to it is traversable on the costmap the route was planned on (the pruning's own
   test) and keeps the inscribed radius off the current blockers; near the robot the required
   clearance ramps down to ``collision_radius``, so a robot that has drifted into the inflated
   band can still see out of it;
4. escapes from local minima and oscillation, which the paper leaves open: on each stall reported
   by the :class:`~zenav.navigation.progress.ProgressMonitor`, the next rung of a fixed ladder,
   skip the sub-goal -> virtual sub-goal -> replan with the blocker added -> give up (``STUCK``),
   or, with a moving tracked obstacle within ``wait_radius``, wait and start the ladder over (the
   run may still time out). A stall with a moving tracked obstacle within ``yield_radius`` is the
   robot giving way, not a local minimum: it waits without climbing. A rung that does not apply (no
   sub-goal left to skip or the next one out of sight, no free virtual point, no global plan) is
   passed over. The ladder restarts after real progress: a key node reached, passed or seen ahead
   away from where the robot last stalled (a replan's first node lies at the robot), or the final
   goal ``escalation_reset`` closer than when the stall began;
5. the command: the local planner's, for an observation whose ``goal`` is the current sub-goal
   (or, with ``carrot_distance``, the route point that far ahead of the robot).

``use_global_plan=False`` runs the standalone baselines (APF, IAPF, DWA) through the same code:
the final goal is the only sub-goal and there is nothing to replan.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numba
import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap
from zenav.local.apf import explained_cells, unexplained_points
from zenav.local.types import (
    LocalCommand,
    LocalPlanner,
    Observation,
    Pose2D,
    TrackedObstacle,
    Twist2D,
)
from zenav.navigation.obstacle_memory import ObstacleMemory
from zenav.navigation.outcome import Event, Outcome
from zenav.navigation.params import NavigatorParams
from zenav.navigation.progress import ProgressMonitor
from zenav.navigation.replanner import InProcessPlanner, Replanner, RoutePlanner
from zenav.navigation.route import RouteFollower
from zenav.navigation.subgoals import (
    Point,
    SubGoalKind,
    SubGoalQueue,
)
from zenav.navigation.track_motion import TrackMotion, standing_blockers
from zenav.planning.geometry import segment_clear
from zenav.planning.global_planner import GlobalPlan

FloatArray = npt.NDArray[np.float64]
STOP = LocalCommand(Twist2D(0.0, 0.0), (0.0, 0.0))
_NONE = np.empty((0, 2))


@dataclass(frozen=True, eq=False)
class NavigatorStep:
    """One cycle's decision: the command to send, the outcome once final, what happened."""

    command: LocalCommand
    outcome: Outcome | None
    events: tuple[str, ...]
    subgoal: Point


@numba.njit(cache=True)
def _collision(
    data: npt.NDArray[np.int8],
    origin: tuple[float, float, float],
    lethal: int,
    points: FloatArray,
    x: float,
    y: float,
    radius: float,
    min_points: int,
) -> bool:
    """Whether ``(x, y)`` lies off the grid ``data`` (``origin = (x0, y0, resolution)``) or in a
    cell at or above ``lethal``, or at least ``min_points`` points lie within ``radius`` of it."""
    x0, y0, res = origin
    row, col = math.floor((y - y0) / res), math.floor((x - x0) / res)
    if not (0 <= row < data.shape[0] and 0 <= col < data.shape[1]) or data[row, col] >= lethal:
        return True
    count = 0
    for i in range(points.shape[0]):
        if (points[i, 0] - x) ** 2 + (points[i, 1] - y) ** 2 < radius * radius:
            count += 1
    return count >= min_points


def _nearby(position: Point, obstacles: Sequence[TrackedObstacle], radius: float) -> bool:
    """Whether one of ``obstacles`` comes within ``radius`` of ``position`` (surface distance)."""
    return any(math.dist(position, o.position) - o.radius <= radius for o in obstacles)


class Navigator:
    """The per-cycle decision logic of a navigation run; see the module docstring.

    Every plan, the first one and each replan, goes through ``route_planner`` (default: the
    global planner pipeline in process, :class:`InProcessPlanner`).

    Counters (cumulative over a run): ``replans`` (routes adopted after the first), ``skips``
    (sub-goals dropped, for obstacles or as an escape), ``virtual_subgoals``, ``escalations``
    (stalls handled, including the final give-up).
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
        tolerance = self.params.static_match_cells * costmap.grid.resolution
        self._explained = explained_cells(costmap, tolerance)
        self._scan_key: object = None
        self._scan_cache = (np.empty((0, 2)), np.empty((0, 2)))
        self._standing_key: tuple[object, object] = (None, None)
        self._standing_cache = _NONE
        self._moving_key: object = None
        self._moving_cache: tuple[TrackedObstacle, ...] = ()
        self._reset_run(0.0, (0.0, 0.0))

    # ----------------------------------------------------------------- run lifecycle

    def _reset_run(self, stamp: float, goal: Point) -> None:
        self.replans = self.skips = self.virtual_subgoals = self.escalations = 0
        resolution = self.costmap.grid.resolution
        self._memory = ObstacleMemory(resolution, self.params.blocker_memory_s)
        self._motion = TrackMotion(self.params, resolution, self._memory.seen_through)
        self._memory_key: object = None
        self.goal = goal
        self._queue: SubGoalQueue | None = None
        self._outcome: Outcome | None = None
        self._start_stamp = stamp
        self._route: RouteFollower | None = None
        self._replanner = Replanner(self.route_planner, self.costmap, goal, self.params, stamp)
        self._level = 0
        self._stall_goal_distance = math.inf
        self._stall_position: Point = (math.inf, math.inf)  # where the last stall was
        self._last_command = STOP
        self._monitor = ProgressMonitor(self.params.progress)

    def start(self, stamp: float, pose: Pose2D, goal: Point) -> Outcome | None:
        """Begin a run to ``goal``: plan globally (hybrid); ``NO_PATH`` when no route exists.

        A route that A* had to end elsewhere (``GlobalPlannerParams.goal_tolerance``) farther than
        ``goal_tolerance`` from the goal cannot reach it either: also ``NO_PATH``. The standalone
        baselines do not plan; they only refuse a goal outside the free map.
        """
        self._reset_run(stamp, (float(goal[0]), float(goal[1])))
        self.local_planner.reset()
        start = (pose.x, pose.y)
        if self.params.use_global_plan:
            plan = self._replanner.plan_from(self.costmap, start)
            if plan is None:
                return self._end(Outcome.NO_PATH)
            self._adopt(stamp, plan, self.costmap)
        else:
            if not self.costmap.free_at(np.array([self.goal]))[0]:
                return self._end(Outcome.NO_PATH)
            self._queue = SubGoalQueue([start, self.goal], self.params.subgoals)
        return None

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

    def step(
        self,
        stamp: float,
        pose: Pose2D,
        twist: Twist2D | None = None,
        scan_points: npt.ArrayLike | None = None,
        obstacles: Sequence[TrackedObstacle] = (),
        scan_clear: npt.ArrayLike | None = None,
    ) -> NavigatorStep:
        """One cycle: ``scan_points`` are the map-frame lidar hits, ``obstacles`` tracked and
        ``scan_clear`` the ends of the scan's beams that met nothing (at the range limit, see
        :meth:`LaserScan.clear_points`; None: none), space seen free.

        Until the next scan, callers pass the same ``scan_points`` and ``obstacles`` objects
        again (unchanged): what depends on them alone is computed once.
        """
        if self._queue is None and self._outcome is None:
            raise RuntimeError("Navigator.step() before start()")
        if self._outcome is not None:
            return NavigatorStep(STOP, self._outcome, (), self.subgoal)
        position = (pose.x, pose.y)
        points, blockers = self._scan(scan_points)
        if self._collided(position, points):
            return self._finish(Outcome.COLLISION, [Event.COLLISION])
        if math.dist(position, self.goal) <= self.params.goal_tolerance:
            return self._finish(Outcome.REACHED, [Event.REACHED])

        events: list[Event] = []
        self._motion.record_scan(stamp, position, points, scan_clear)
        moving = self._moving(obstacles, stamp, blockers)
        if self._route is not None:
            standing = self._standing(blockers, moving)
            remembered = self._remember(stamp, standing, moving)
            events += self._follow_route(stamp, position, remembered)
        events += self._update_subgoals(stamp, position, obstacles, blockers)
        events += self._watch_progress(stamp, position, points, blockers, obstacles, moving)
        if self._outcome is not None:
            return NavigatorStep(STOP, self._outcome, tuple(events), self.subgoal)

        goal, final = self._local_goal()
        obs = Observation(
            stamp=stamp,
            pose=pose,
            twist=twist or Twist2D(),
            scan_points=points,
            goal=goal,
            final_goal=final,
            obstacles=moving,
        )
        self._last_command = self.local_planner.compute(obs)
        return NavigatorStep(self._last_command, None, tuple(events), obs.goal)

    def _local_goal(self) -> tuple[Point, bool]:
        """The local planner's target and whether it is the final goal: the sub-goal, or with
        ``carrot_distance`` the route point that far ahead (a virtual sub-goal comes first)."""
        assert self._queue is not None
        current = self._queue.current
        carrot = self.params.carrot_distance
        if carrot is None or self._route is None or current.kind is SubGoalKind.VIRTUAL:
            return current.point, self._queue.is_final
        ahead = self._route.point_ahead(carrot)
        return (self.goal, True) if ahead is None else (ahead, False)

    def _finish(self, outcome: Outcome, events: list[Event]) -> NavigatorStep:
        self._end(outcome)
        return NavigatorStep(STOP, outcome, tuple(events), self.subgoal)

    def _collided(self, position: Point, points: FloatArray) -> bool:
        """``collision_points`` scan returns inside the footprint, or the centre in an occupied
        cell or off the map. One stray return (range noise) is no contact, as in Nav2's
        collision monitor (``min_points``)."""
        grid = self.costmap.grid
        return bool(
            _collision(
                grid.data, (grid.origin[0], grid.origin[1], grid.resolution),
                self.costmap.params.lethal_threshold, points, position[0], position[1],
                self.collision_radius, self.params.collision_points,
            )
        )  # fmt: skip

    def _scan(self, scan_points: npt.ArrayLike | None) -> tuple[FloatArray, FloatArray]:
        """The scan as an (n, 2) array and its points the static map does not explain (new
        obstacles, "blockers"). Computed once per scan: until the next one, callers pass the
        same array again."""
        if scan_points is None:
            return np.empty((0, 2)), np.empty((0, 2))
        if scan_points is not self._scan_key:
            points = np.asarray(scan_points, dtype=np.float64).reshape(-1, 2)
            self._scan_key = scan_points
            self._scan_cache = (points, unexplained_points(points, self._explained, self.costmap))
        return self._scan_cache

    def _standing(self, blockers: FloatArray, moving: tuple[TrackedObstacle, ...]) -> FloatArray:
        """The blockers that are not on a ``moving`` tracked obstacle (:func:`standing_blockers`).
        Computed once per scan and set of tracks."""
        if blockers is self._standing_key[0] and moving is self._standing_key[1]:
            return self._standing_cache  # the same scan and tracks as last cycle
        self._standing_key = (blockers, moving)
        self._standing_cache = standing_blockers(blockers, moving, self.params.block_clearance)
        return self._standing_cache

    def _remember(
        self, stamp: float, standing: FloatArray, moving: tuple[TrackedObstacle, ...]
    ) -> FloatArray:
        """The standing blockers with those the obstacle memory keeps out of view (see
        :mod:`zenav.navigation.obstacle_memory`), as the latest scan sees them; along a ``moving``
        track's trail (from where it was ``moving_window`` ago, or first seen, to where it is),
        within its radius plus ``block_clearance``, nothing is kept. Once per scan."""
        if standing is not self._memory_key:
            self._memory_key = standing
            trails = self._motion.trails(moving)
            self._memory.update(stamp, self._motion.latest, standing, trails)
        return self._memory.points

    def _moving(
        self, obstacles: Sequence[TrackedObstacle], stamp: float, blockers: FloatArray
    ) -> tuple[TrackedObstacle, ...]:
        """The moving tracked obstacles, the ones the local planner is handed
        (:meth:`TrackMotion.moving`). Computed once per set of tracks."""
        if obstacles is self._moving_key:
            return self._moving_cache
        self._moving_key = obstacles
        self._moving_cache = self._motion.moving(obstacles, stamp, blockers)
        return self._moving_cache

    # ----------------------------------------------------------------- sub-goals and stalls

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
            self._monitor.reset(stamp)
        self.skips += events.count(Event.SUBGOAL_SKIPPED)
        progress = (Event.SUBGOAL_REACHED, Event.SUBGOAL_PASSED, Event.SUBGOAL_LOOKAHEAD)
        if any(event in progress for event in events) and (
            math.dist(position, self._stall_position) > self.params.progress.min_progress
        ):
            self._level = 0
        return events

    def _visibility(self, position: Point, blockers: FloatArray) -> Callable[[Point], bool] | None:
        """The sight test from ``position`` on the route's costmap (None without a route)."""
        route = self._route
        if route is None:
            return None
        return lambda point: route.in_sight(position, point, blockers)

    def _watch_progress(
        self,
        stamp: float,
        position: Point,
        points: FloatArray,
        blockers: FloatArray,
        obstacles: Sequence[TrackedObstacle],
        moving: tuple[TrackedObstacle, ...],
    ) -> list[Event]:
        goal_distance = math.dist(position, self.goal)
        if self._level and goal_distance < self._stall_goal_distance - self.params.escalation_reset:
            self._level = 0
        status = self._monitor.update(
            stamp,
            math.dist(position, self.subgoal),
            goal_distance,
            self._last_command.cmd_vel.omega,
            self._last_command.direction,
            position,
        )
        if not status.stalled:
            return []
        if self._level == 0:
            self._stall_goal_distance = goal_distance
        self._stall_position = position
        events = [Event.NO_PROGRESS if status.no_progress else Event.OSCILLATION]
        events += self._escalate(stamp, position, points, blockers, obstacles, moving)
        self.escalations += 1
        self._monitor.reset(stamp)
        return events

    def _escalate(
        self,
        stamp: float,
        position: Point,
        points: FloatArray,
        blockers: FloatArray,
        obstacles: Sequence[TrackedObstacle],
        moving: tuple[TrackedObstacle, ...],
    ) -> list[Event]:
        """Climb the escape ladder to the next rung that applies (none while giving way to a
        ``moving`` obstacle, see :meth:`_moving`)."""
        if _nearby(position, moving, self.params.yield_radius):
            self._level = 0
            return [Event.WAITING]
        rungs: tuple[Callable[[], list[Event]], ...] = (
            lambda: self._escape_skip(position, blockers),
            lambda: self._escape_virtual(position, points, blockers, obstacles),
            lambda: self._escape_replan(stamp, position, blockers),
        )
        while self._level < len(rungs):
            self._level += 1
            events = rungs[self._level - 1]()
            if events:
                return events
        if _nearby(position, moving, self.params.wait_radius):
            self._level = 0  # the way may clear: start the ladder over (the timeout still counts)
            return [Event.WAITING]
        self._end(Outcome.STUCK)
        return [Event.ESCALATE_STUCK]

    def _escape_skip(self, position: Point, blockers: FloatArray) -> list[Event]:
        """Skip the sub-goal, if the next one is in sight (with a route) or there is one at all."""
        assert self._queue is not None
        following = self._queue.next_point
        visible = self._visibility(position, blockers)
        if following is None or (visible is not None and not visible(following)):
            return []
        self._queue.skip()
        self.skips += 1
        return [Event.ESCALATE_SKIP]

    def _escape_virtual(
        self,
        position: Point,
        points: FloatArray,
        blockers: FloatArray,
        obstacles: Sequence[TrackedObstacle],
    ) -> list[Event]:
        point = self._virtual_point(position, points, blockers, obstacles)
        if point is None:
            return []
        assert self._queue is not None
        self._queue.push_virtual(point, position)
        self.virtual_subgoals += 1
        return [Event.ESCALATE_VIRTUAL]

    def _escape_replan(self, stamp: float, position: Point, blockers: FloatArray) -> list[Event]:
        if self._route is None:
            return []
        return [Event.ESCALATE_REPLAN, self._replan(stamp, position, blockers, abandon=True)]

    def _virtual_point(
        self,
        position: Point,
        points: FloatArray,
        blockers: FloatArray,
        obstacles: Sequence[TrackedObstacle],
    ) -> Point | None:
        """A free point sideways of the blocker, reachable in a straight line, toward the target.

        The blocker is the nearest scan point ahead (towards the target). Candidates lie level with
        it, backed off by ``virtual_offset`` (behind the robot if it is closer than that), at 1, 2,
        ... ``virtual_offset`` to either side. The nearest ring holding a candidate that sees the
        target wins (so the detour clears the obstacle); failing that, the nearest valid ring. In a
        ring, the candidate nearer the target wins.
        """
        assert self._queue is not None
        p = self.params
        here = np.asarray(position)
        target = np.asarray(self._queue.current.point)
        ahead = target - here
        norm = float(np.hypot(*ahead))
        if norm == 0.0:
            return None
        forward = ahead / norm
        side = np.array([-forward[1], forward[0]])
        depth = min(norm, p.virtual_offset)
        if len(points):
            rel = points - here
            front = rel @ forward > 0.0
            if front.any():
                depth = float(np.min(np.hypot(*rel[front].T))) - p.virtual_offset
        base = here + depth * forward

        def nearest(candidates: list[FloatArray]) -> Point:
            best = min(candidates, key=lambda c: float(np.hypot(*(target - c))))
            return float(best[0]), float(best[1])

        fallback: Point | None = None
        for k in range(1, p.virtual_candidates + 1):
            ring = [base + sign * k * p.virtual_offset * side for sign in (1.0, -1.0)]
            valid = [c for c in ring if self._virtual_ok(here, c, points, blockers, obstacles)]
            seeing = [c for c in valid if self._line_clear(c, target, points)]
            if seeing:
                return nearest(seeing)
            if valid and fallback is None:
                fallback = nearest(valid)
        return fallback

    def _virtual_ok(
        self,
        here: FloatArray,
        candidate: FloatArray,
        points: FloatArray,
        blockers: FloatArray,
        obstacles: Sequence[TrackedObstacle],
    ) -> bool:
        """A free candidate, outside every obstacle's influence, in a straight line from here."""
        assert self._queue is not None
        point = (float(candidate[0]), float(candidate[1]))
        if not self.costmap.free_at(candidate[None])[0]:
            return False
        if self._queue.in_obstacle_influence(point, obstacles, blockers):
            return False
        return self._line_clear(here, candidate, points)

    def _line_clear(self, a: FloatArray, b: FloatArray, points: FloatArray) -> bool:
        """No obstacle cell on the segment (sampled at a quarter cell, see :func:`segment_clear`)
        and no scan point within the footprint of it."""
        return segment_clear(
            self.costmap, (float(a[0]), float(a[1])), (float(b[0]), float(b[1])), spacing=0.25,
            points=points, gap=self.collision_radius,
        )  # fmt: skip

    # ----------------------------------------------------------------- the global route

    def _adopt(self, stamp: float, plan: GlobalPlan, costmap: Costmap) -> None:
        """Follow ``plan`` (planned on ``costmap``) from its start, its key nodes as sub-goals."""
        self._route = RouteFollower(plan, costmap, self.params, self.collision_radius)
        self._queue = SubGoalQueue(plan.key_nodes, self.params.subgoals)
        self._monitor.reset(stamp)

    def _follow_route(self, stamp: float, position: Point, blockers: FloatArray) -> list[Event]:
        """Track progress along the route; replan round ``blockers`` when it stays blocked, when
        the sub-goal has been out of sight for ``sight_lost_s`` (or periodically)."""
        assert self._route is not None and self._queue is not None
        route = self._route
        events = route.follow(stamp, position, blockers, self._queue.current)
        lost = Event.SUBGOAL_HIDDEN in events
        if self._replanner.due(stamp, route.blocked or lost):
            events.append(self._replan(stamp, position, blockers, abandon=lost))
        return events

    def _replan(
        self, stamp: float, position: Point, blockers: FloatArray, *, abandon: bool
    ) -> Event:
        """Plan round ``blockers``; follow the new route if it replaces the current one (always
        when the current one is to be ``abandon``-ed)."""
        assert self._route is not None
        replan = self._replanner.replan(stamp, position, blockers, self._route, abandon=abandon)
        if replan.plan is not None:
            self._adopt(stamp, replan.plan, replan.costmap)
            self.replans += 1
        return replan.event
