"""The hybrid navigator (paper Section III): global route, key nodes as sub-goals, a local planner.

Per control cycle the navigator decides, from the observation alone (time from stamps only):

1. the outcome: ``COLLISION`` (a scan return inside the footprint, or the centre in an occupied
   cell), ``REACHED`` (within ``goal_tolerance`` of the *final* goal, and only then);
2. replanning: when scan points that the static map does not explain lie on the remaining route
   within ``block_lookahead`` for ``block_cycles`` cycles, A* replans from the current pose on the
   costmap with those cells added. Hysteresis: at most one automatic replan per
   ``replan_min_interval_s``, and a new route is adopted only when the current one is blocked or the
   new one is shorter than the remaining route by ``route_margin``;
3. the sub-goal: key nodes in turn, skipping those inside an obstacle's influence (step 4). As
   the robot moves, a later key node (of the next ``lookahead_nodes``) that comes into sight is
   targeted directly: the key-node pruning of Section I, redone from the robot's actual position
   (a deviation from the paper, whose sub-goals change only when reached). A node is in sight when
   the segment to it keeps ``collision_radius + sight_margin`` of clearance on the costmap the
   route was planned on and off the current blockers; the margin ramps up from zero over the
   segment's first ``sight_margin`` metres, so a robot that has drifted into the margin can still
   see out of it;
4. escapes from local minima and oscillation, which the paper leaves open: on each stall reported
   by the :class:`~zenav.navigation.progress.ProgressMonitor`, the next rung of a fixed ladder,
   skip the sub-goal -> virtual sub-goal -> replan with the blocker added -> give up (``STUCK``);
   a rung that does not apply (no sub-goal left to skip or the next one out of sight, no free
   virtual point, no global plan) is passed over. The ladder restarts after real progress: a key node reached or passed, or the
   final goal ``escalation_reset`` closer than when the stall began;
5. the command: the local planner's, for an observation whose ``goal`` is the current sub-goal.

``use_global_plan=False`` runs the standalone baselines (APF, IAPF, DWA) through the same code:
the final goal is the only sub-goal and there is nothing to replan.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numba
import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.local.types import (
    LocalCommand,
    LocalPlanner,
    Observation,
    Pose2D,
    TrackedObstacle,
    Twist2D,
)
from zenav.navigation.outcome import Event, Outcome
from zenav.navigation.progress import ProgressMonitor, ProgressParams
from zenav.navigation.subgoals import Point, SubGoalParams, SubGoalQueue
from zenav.planning.global_planner import GlobalPlan, GlobalPlannerParams, plan_path

FloatArray = npt.NDArray[np.float64]
STOP = LocalCommand(Twist2D(0.0, 0.0), (0.0, 0.0))


@dataclass(frozen=True)
class NavigatorParams:
    """Navigator parameters (lengths in m, times in s of stamp time).

    - ``use_global_plan``: the hybrid (True) or a standalone local planner (False).
    - ``goal_tolerance``: REACHED within this distance of the final goal (Nav2's xy tolerance).
    - ``collision_radius``: footprint radius for the collision check; None: the costmap's
      ``robot_radius``.
    - ``static_match_cells``: a scan point within this many cells of an occupied map cell is the
      map's; farther ones are new obstacles (blockers).
    - ``block_lookahead``: how far ahead along the remaining route blockers are looked for.
    - ``block_clearance``: a new scan point this close to the route blocks it.
    - ``block_cycles``: consecutive blocked cycles before a replan is asked for.
    - ``replan_min_interval_s``: minimum time between automatic replans (the first plan counts).
    - ``replan_period_s``: replan periodically (hysteresis applies); None: only when blocked.
    - ``route_margin``: an unblocked route is replaced only by one shorter by this much.
    - ``virtual_offset``: sideways spacing of the virtual sub-goal candidates.
    - ``virtual_candidates``: candidates tried on each side (at 1, 2, ... ``virtual_offset``).
    - ``escalation_reset``: final-goal progress since a stall that restarts the escape ladder.
    - ``lookahead_nodes``: how many key nodes ahead may come into sight (0: only reached/passed).
    - ``sight_margin``: clearance beyond ``collision_radius`` a sight line must keep.
    """

    use_global_plan: bool = True
    goal_tolerance: float = 0.25
    subgoals: SubGoalParams = field(default_factory=SubGoalParams)
    progress: ProgressParams = field(default_factory=ProgressParams)
    collision_radius: float | None = None
    static_match_cells: float = 1.5
    block_lookahead: float = 2.0
    block_clearance: float = 0.3
    block_cycles: int = 3
    replan_min_interval_s: float = 2.0
    replan_period_s: float | None = None
    route_margin: float = 0.5
    virtual_offset: float = 1.0
    virtual_candidates: int = 4
    escalation_reset: float = 1.0
    lookahead_nodes: int = 3
    sight_margin: float = 0.05

    def __post_init__(self) -> None:
        positive = ("goal_tolerance", "static_match_cells", "block_lookahead", "virtual_offset")
        for name in positive:
            if not getattr(self, name) > 0.0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")
        non_negative = (
            "block_clearance",
            "replan_min_interval_s",
            "route_margin",
            "escalation_reset",
            "sight_margin",
        )
        for name in non_negative:
            if getattr(self, name) < 0.0:
                raise ValueError(f"{name} must be >= 0, got {getattr(self, name)}")
        if self.collision_radius is not None and self.collision_radius < 0.0:
            raise ValueError(f"collision_radius must be >= 0, got {self.collision_radius}")
        if self.replan_period_s is not None and not self.replan_period_s > 0.0:
            raise ValueError(f"replan_period_s must be > 0, got {self.replan_period_s}")
        if self.block_cycles < 1 or self.virtual_candidates < 1:
            raise ValueError("block_cycles and virtual_candidates must be >= 1")
        if self.lookahead_nodes < 0:
            raise ValueError(f"lookahead_nodes must be >= 0, got {self.lookahead_nodes}")


@dataclass(frozen=True, eq=False)
class NavigatorStep:
    """One cycle's decision: the command to send, the outcome once final, what happened."""

    command: LocalCommand
    outcome: Outcome | None
    events: tuple[str, ...]
    subgoal: Point


def _polyline_arc(path: FloatArray) -> FloatArray:
    """Cumulative arc length (m) at each vertex of ``path``."""
    steps = np.hypot(*np.diff(path, axis=0).T) if len(path) > 1 else np.empty(0)
    return np.concatenate([[0.0], np.cumsum(steps)])


def _polyline_distances(points: FloatArray, path: FloatArray) -> FloatArray:
    """Distance (m) from each point to the polyline ``path`` (a single vertex is a point)."""
    if len(path) == 1:
        return np.hypot(points[:, 0] - path[0, 0], points[:, 1] - path[0, 1])
    a, b = path[:-1], path[1:]
    ab = b - a
    length2 = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-18)
    ap = points[:, None, :] - a[None, :, :]
    t = np.clip(np.einsum("mij,ij->mi", ap, ab) / length2, 0.0, 1.0)
    closest = a[None, :, :] + t[..., None] * ab[None, :, :]
    return np.min(np.hypot(*(points[:, None, :] - closest).transpose(2, 0, 1)), axis=1)


@numba.njit(cache=True)
def _sight_clear(
    clearance: FloatArray,
    x0: float,
    y0: float,
    res: float,
    a: tuple[float, float],
    b: tuple[float, float],
    radius: float,
    margin: float,
) -> bool:
    """Whether a disc of ``radius`` moving along ``a -> b`` keeps ``min(margin, s)`` off every
    obstacle cell, ``s`` the distance from ``a``; outside the map is blocked.

    Conservative: half-cell samples, each at most half a cell diagonal from its cell centre, whose
    :attr:`Costmap.clearance` is measured to obstacle cell centres (another half diagonal).
    """
    dx, dy = b[0] - a[0], b[1] - a[1]
    length = math.sqrt(dx * dx + dy * dy)
    count = max(int(math.ceil(length / (0.5 * res))), 1)
    for i in range(count + 1):
        t = i / count
        row = int(math.floor((a[1] + t * dy - y0) / res))
        col = int(math.floor((a[0] + t * dx - x0) / res))
        if not (0 <= row < clearance.shape[0] and 0 <= col < clearance.shape[1]):
            return False
        if clearance[row, col] < radius + math.sqrt(2.0) * res + min(margin, t * length):
            return False
    return True


class Navigator:
    """The per-cycle decision logic of a navigation run; see the module docstring.

    Counters (cumulative over a run): ``replans`` (routes adopted after the first), ``skips``
    (sub-goals dropped, for obstacles or as an escape), ``virtual_subgoals``, ``escalations``
    (stalls handled, including the final give-up).
    """

    def __init__(
        self,
        costmap: Costmap,
        local_planner: LocalPlanner,
        params: NavigatorParams | None = None,
        global_params: GlobalPlannerParams | None = None,
    ) -> None:
        self.costmap = costmap
        self.local_planner = local_planner
        self.params = params or NavigatorParams()
        self.global_params = global_params or GlobalPlannerParams()
        radius = self.params.collision_radius
        self.collision_radius = costmap.params.robot_radius if radius is None else radius
        # Lethal cells only: where the robot centre may go at all (virtual sub-goal line of sight).
        lethal_only = InflationParams(
            robot_radius=0.0,
            inflation_radius=0.0,
            allow_unknown=costmap.params.allow_unknown,
            lethal_threshold=costmap.params.lethal_threshold,
        )
        self._lethal = inflate(costmap.grid, lethal_only)
        self._reset_run(0.0, (0.0, 0.0))

    # ----------------------------------------------------------------- run lifecycle

    def _reset_run(self, stamp: float, goal: Point) -> None:
        self.replans = self.skips = self.virtual_subgoals = self.escalations = 0
        self.goal = goal
        self.plan: GlobalPlan | None = None
        self._route_costmap = self.costmap
        self._queue: SubGoalQueue | None = None
        self._outcome: Outcome | None = None
        self._start_stamp = self._last_replan = stamp
        self._path = np.empty((0, 2))
        self._arc = np.empty(0)
        self._path_index = 0
        self._blocked_cycles = 0
        self._level = 0
        self._stall_goal_distance = math.inf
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
            plan = self._plan_from(self.costmap, start)
            if plan is None:
                return self._end(Outcome.NO_PATH)
            self._adopt(stamp, plan, self.costmap)
        else:
            if not self.costmap.free_at(np.array([self.goal]))[0]:
                return self._end(Outcome.NO_PATH)
            self._queue = SubGoalQueue([start, self.goal], self.params.subgoals)
        return None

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
    ) -> NavigatorStep:
        """One cycle: ``scan_points`` are the map-frame lidar hits, ``obstacles`` tracked."""
        if self._queue is None and self._outcome is None:
            raise RuntimeError("Navigator.step() before start()")
        if self._outcome is not None:
            return NavigatorStep(STOP, self._outcome, (), self.subgoal)
        position = (pose.x, pose.y)
        points = (
            np.empty((0, 2))
            if scan_points is None
            else np.asarray(scan_points, float).reshape(-1, 2)
        )
        if self._collided(position, points):
            return self._finish(Outcome.COLLISION, [Event.COLLISION])
        if math.dist(position, self.goal) <= self.params.goal_tolerance:
            return self._finish(Outcome.REACHED, [Event.REACHED])

        blockers = self._unmapped(points)
        events: list[Event] = []
        if self.plan is not None:
            events += self._follow_route(stamp, position, blockers)
        events += self._update_subgoals(stamp, position, obstacles, blockers)
        events += self._watch_progress(stamp, position, points, blockers, obstacles)
        if self._outcome is not None:
            return NavigatorStep(STOP, self._outcome, tuple(events), self.subgoal)

        assert self._queue is not None
        obs = Observation(
            stamp=stamp,
            pose=pose,
            twist=twist or Twist2D(),
            scan_points=points,
            goal=self._queue.current.point,
            final_goal=self._queue.is_final,
            obstacles=tuple(obstacles),
        )
        self._last_command = self.local_planner.compute(obs)
        return NavigatorStep(self._last_command, None, tuple(events), obs.goal)

    def _finish(self, outcome: Outcome, events: list[Event]) -> NavigatorStep:
        self._end(outcome)
        return NavigatorStep(STOP, outcome, tuple(events), self.subgoal)

    def _collided(self, position: Point, points: FloatArray) -> bool:
        """A scan return inside the footprint, or the centre in an occupied cell or off the map."""
        grid = self.costmap.grid
        cell = grid.world_to_cell(*position)
        if not grid.contains(cell) or grid.data[cell] >= self.costmap.params.lethal_threshold:
            return True
        if len(points) == 0:
            return False
        return bool(
            np.min(np.hypot(points[:, 0] - position[0], points[:, 1] - position[1]))
            < self.collision_radius
        )

    def _unmapped(self, points: FloatArray) -> FloatArray:
        """Scan points the static map does not explain: new obstacles."""
        if len(points) == 0:
            return points
        tolerance = self.params.static_match_cells * self.costmap.grid.resolution
        return points[self.costmap.clearance_at(points) > tolerance]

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
        if any(event in progress for event in events):
            self._level = 0
        return events

    def _visibility(
        self, position: Point, blockers: FloatArray
    ) -> Callable[[Point], bool] | None:
        """The sight test from ``position`` on the route's costmap (None without a route)."""
        if self.plan is None:
            return None
        return lambda point: self.in_sight(position, point, blockers)

    def in_sight(self, a: Point, b: Point, blockers: FloatArray) -> bool:
        """Whether the straight line ``a -> b`` keeps the sight clearance on the costmap the route
        was planned on and keeps ``collision_radius + sight_margin`` off every blocker."""
        costmap = self._route_costmap
        grid = costmap.grid
        clear = _sight_clear(
            costmap.clearance, grid.origin[0], grid.origin[1], grid.resolution, a, b,
            self.collision_radius, self.params.sight_margin,
        )  # fmt: skip
        if not clear or len(blockers) == 0:
            return bool(clear)
        gap = _polyline_distances(blockers, np.array([a, b]))
        return bool(np.min(gap) >= self.collision_radius + self.params.sight_margin)

    def _watch_progress(
        self,
        stamp: float,
        position: Point,
        points: FloatArray,
        blockers: FloatArray,
        obstacles: Sequence[TrackedObstacle],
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
        )
        if not status.stalled:
            return []
        if self._level == 0:
            self._stall_goal_distance = goal_distance
        events = [Event.NO_PROGRESS if status.no_progress else Event.OSCILLATION]
        events += self._escalate(stamp, position, points, blockers, obstacles)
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
    ) -> list[Event]:
        """Climb the escape ladder to the next rung that applies."""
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
        if self.plan is None:
            return []
        return [Event.ESCALATE_REPLAN, self._replan(stamp, position, blockers, blocked=True)]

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
        """No occupied cell on the segment and no scan point within the footprint of it.

        Sampled at a quarter cell, not exact: the robot may touch a wall, which an exact check
        would count as a hit at the segment's start.
        """
        count = max(int(np.ceil(np.hypot(*(b - a)) / (0.25 * self.costmap.grid.resolution))), 1)
        samples = a + np.linspace(0.0, 1.0, count + 1)[1:, None] * (b - a)
        if not self._lethal.free_at(samples).all():
            return False
        segment = np.vstack([a, b])
        return len(points) == 0 or bool(
            np.min(_polyline_distances(points, segment)) >= self.collision_radius
        )

    # ----------------------------------------------------------------- the global route

    def _adopt(self, stamp: float, plan: GlobalPlan, costmap: Costmap) -> None:
        self.plan = plan
        self._route_costmap = costmap
        self._path = plan.path if len(plan.path) else plan.key_nodes
        self._arc = _polyline_arc(self._path)
        self._path_index = 0
        self._blocked_cycles = 0
        self._queue = SubGoalQueue(plan.key_nodes, self.params.subgoals)
        self._monitor.reset(stamp)

    def _follow_route(self, stamp: float, position: Point, blockers: FloatArray) -> list[Event]:
        """Track progress along the route; replan when it stays blocked (or periodically)."""
        p = self.params
        self._advance_along_route(position)
        blocked = self._route_ahead_blocked(blockers)
        self._blocked_cycles = self._blocked_cycles + 1 if blocked else 0
        events: list[Event] = []
        if self._blocked_cycles == p.block_cycles:
            events.append(Event.PATH_BLOCKED)
        due = self._blocked_cycles >= p.block_cycles or (
            p.replan_period_s is not None and stamp - self._last_replan >= p.replan_period_s
        )
        if due and stamp - self._last_replan >= p.replan_min_interval_s:
            events.append(self._replan(stamp, position, blockers, blocked=False))
        return events

    def _advance_along_route(self, position: Point) -> None:
        """Move the route index forward to the nearest path vertex within the next stretch."""
        start = self._path_index
        reach = self._arc[start] + self.params.block_lookahead + self.params.subgoals.pass_radius
        stop = max(int(np.searchsorted(self._arc, reach, side="right")), start + 1)
        window = self._path[start:stop]
        gaps = np.hypot(window[:, 0] - position[0], window[:, 1] - position[1])
        self._path_index = start + int(np.argmin(gaps))

    def _route_ahead_blocked(self, blockers: FloatArray) -> bool:
        if len(blockers) == 0:
            return False
        start = self._path_index
        stop = int(
            np.searchsorted(self._arc, self._arc[start] + self.params.block_lookahead, side="right")
        )
        ahead = self._path[start : max(stop, start + 1)]
        return bool(np.min(_polyline_distances(blockers, ahead)) <= self.params.block_clearance)

    def _remaining_length(self, position: Point) -> float:
        index = self._path_index
        return math.dist(position, self._path[index]) + float(self._arc[-1] - self._arc[index])

    def _replan(self, stamp: float, position: Point, blockers: FloatArray, blocked: bool) -> Event:
        """Plan from ``position`` around ``blockers``; adopt the route if the hysteresis allows."""
        self._last_replan = stamp
        costmap = self._costmap_with(blockers, position)
        plan = self._plan_from(costmap, position)
        if plan is None:
            return Event.REPLAN_FAILED
        new_length = float(_polyline_arc(plan.path)[-1])
        shorter = new_length < self._remaining_length(position) - self.params.route_margin
        if not (blocked or shorter or self._remaining_route_blocked(costmap)):
            return Event.REPLAN_REJECTED
        self._adopt(stamp, plan, costmap)
        self.replans += 1
        return Event.REPLAN

    def _plan_from(self, costmap: Costmap, position: Point) -> GlobalPlan | None:
        """A route from ``position`` that ends within ``goal_tolerance`` of the goal, or None."""
        plan = plan_path(costmap, position, self.goal, self.global_params)
        if not plan.ok or math.dist(plan.goal, self.goal) > self.params.goal_tolerance:
            return None
        return plan

    def _costmap_with(self, blockers: FloatArray, position: Point) -> Costmap:
        """The static costmap with the blockers' cells set occupied and re-inflated.

        Blockers within the robot's inscribed radius (plus a cell) are left out, or the robot's own
        cell would be inscribed and A* would refuse to start.
        """
        grid = self.costmap.grid
        keep = np.hypot(blockers[:, 0] - position[0], blockers[:, 1] - position[1]) > (
            self.costmap.params.robot_radius + grid.resolution
        )
        cells = grid.world_to_cells(blockers[keep])
        inside = (
            (cells[:, 0] >= 0)
            & (cells[:, 0] < grid.height)
            & (cells[:, 1] >= 0)
            & (cells[:, 1] < grid.width)
        )
        if not inside.any():
            return self.costmap
        data = grid.data.copy()
        data[cells[inside, 0], cells[inside, 1]] = OCCUPIED
        return inflate(OccupancyGrid(data, grid.resolution, grid.origin), self.costmap.params)

    def _remaining_route_blocked(self, costmap: Costmap) -> bool:
        """Whether blockers close part of the remaining route that the static map leaves open."""
        if costmap is self.costmap:
            return False
        remaining = self._path[self._path_index :]
        return bool(np.any(self.costmap.free_at(remaining) & ~costmap.free_at(remaining)))
