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

import dataclasses
import math
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numba
import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap, with_obstacles
from zenav.local.obstacle_model import explained_cells, unexplained_points
from zenav.local.types import (
    LocalCommand,
    LocalPlanner,
    Observation,
    Pose2D,
    TrackedObstacle,
    Twist2D,
)
from zenav.navigation.obstacle_memory import Beams, ObstacleMemory
from zenav.navigation.outcome import Event, Outcome
from zenav.navigation.progress import ProgressMonitor, ProgressParams
from zenav.navigation.subgoals import (
    Point,
    SubGoalKind,
    SubGoalParams,
    SubGoalQueue,
    polyline_gap,
)
from zenav.params import require_non_negative, require_positive
from zenav.planning.astar import PlanStatus
from zenav.planning.global_planner import GlobalPlan, GlobalPlannerParams, plan_path

FloatArray = npt.NDArray[np.float64]
STOP = LocalCommand(Twist2D(0.0, 0.0), (0.0, 0.0))
_NONE = np.empty((0, 2))


@dataclass(frozen=True)
class NavigatorParams:
    """Navigator parameters (lengths in m, times in s of stamp time).

    - ``use_global_plan``: the hybrid (True) or a standalone local planner (False).
    - ``goal_tolerance``: REACHED within this distance of the final goal (Nav2's xy tolerance).
    - ``collision_radius``: footprint radius for the collision check; None: the costmap's
      ``robot_radius``.
    - ``collision_points``: scan returns inside the footprint that make a collision.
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
    - ``moving_speed``: a tracked obstacle faster than this (m/s) is moving: its scan points
      never block the route (it moves on) and the local planner avoids it as a moving obstacle.
      A slower one is static to both: the route is replanned around it, and the local planner
      sees its scan points, not a track (whose velocity terms and evasion check would keep the
      robot off the replanned route).
    - ``moving_memory``: a track that was moving this recently (s) still is (it may be turning
      back, slowing down through 0), for the local planner and the rules below alike.
    - ``moving_window``: a track is moving only if it is also displaced at ``moving_speed`` on
      average over this long (s; since it was born, while younger): the centre fitted to a box
      seen from a moving robot wanders with the part in view, and its filtered speed with it.
    - ``blocker_memory_s``: route checks and replans see the standing blockers of this long ago
      (s) too, until a scan sees through them (:mod:`zenav.navigation.obstacle_memory`): a box
      hidden behind another is not forgotten, so the route does not flip back through it.
    - ``free_space_share``: a track is moving only if this share of its returns lie where a scan
      of the last ``moving_window`` saw free space (a beam passed beyond them): the centre
      fitted to a standing box wanders as the robot moves round it or another hides part of it,
      but its returns never enter space seen free.
    - ``carrot_distance``: None, the local planner targets the sub-goal (the paper's hybrid);
      otherwise the route point this far ahead of the robot (path tracking, as for A* + DWA).
    - ``start_search``: how far a replan looks for a free start when the robot is in the band.
    - ``sight_lost_s``: a key node hidden by the static map this long triggers a replan.
    - ``wait_radius``: with a moving tracked obstacle this close, the ladder's last rung waits
      (starts the ladder over) instead of giving up: the way may clear.
    - ``yield_radius``: with a moving tracked obstacle this close (m, to its edge), a stall is
      the robot giving way: it waits without climbing the ladder (a skipped sub-goal or a
      virtual one would only send it round the obstacle, or into its way).
    """

    use_global_plan: bool = True
    goal_tolerance: float = 0.25
    subgoals: SubGoalParams = field(default_factory=SubGoalParams)
    progress: ProgressParams = field(default_factory=ProgressParams)
    collision_radius: float | None = None
    collision_points: int = 3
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
    moving_speed: float = 0.1
    moving_memory: float = 2.0
    moving_window: float = 1.0
    blocker_memory_s: float = 20.0
    free_space_share: float = 0.25
    carrot_distance: float | None = None
    start_search: float = 0.5
    sight_lost_s: float = 1.0
    wait_radius: float = 3.0
    yield_radius: float = 1.0

    def __post_init__(self) -> None:
        require_positive(
            self, "goal_tolerance", "static_match_cells", "block_lookahead", "virtual_offset"
        )
        require_non_negative(
            self, "block_clearance", "replan_min_interval_s", "route_margin", "escalation_reset",
            "moving_speed", "moving_memory", "moving_window", "blocker_memory_s", "start_search",
            "sight_lost_s", "wait_radius", "yield_radius",
        )  # fmt: skip
        if not 0.0 <= self.free_space_share <= 1.0:
            raise ValueError(f"free_space_share must be in [0, 1], got {self.free_space_share}")
        if self.collision_radius is not None and self.collision_radius < 0.0:
            raise ValueError(f"collision_radius must be >= 0, got {self.collision_radius}")
        if self.carrot_distance is not None and not self.carrot_distance > 0.0:
            raise ValueError(f"carrot_distance must be > 0, got {self.carrot_distance}")
        if self.replan_period_s is not None and not self.replan_period_s > 0.0:
            raise ValueError(f"replan_period_s must be > 0, got {self.replan_period_s}")
        if self.block_cycles < 1 or self.virtual_candidates < 1 or self.collision_points < 1:
            raise ValueError("block_cycles, virtual_candidates and collision_points must be >= 1")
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


@numba.njit(cache=True)
def _off_discs(points: FloatArray, centres: FloatArray, reach: FloatArray) -> FloatArray:
    """The points (n, 2) farther than ``reach[k]`` from every centre ``k``, in order."""
    keep = np.ones(points.shape[0], dtype=np.bool_)
    for k in range(centres.shape[0]):
        for i in range(points.shape[0]):
            gap = math.hypot(points[i, 0] - centres[k, 0], points[i, 1] - centres[k, 1])
            keep[i] = keep[i] and gap > reach[k]
    out = np.empty((int(keep.sum()), 2))
    n = 0
    for i in range(points.shape[0]):
        if keep[i]:
            out[n, 0], out[n, 1] = points[i, 0], points[i, 1]
            n += 1
    return out


@numba.njit(cache=True)
def _nearest_vertex(path: FloatArray, start: int, stop: int, x: float, y: float) -> int:
    best, index = np.inf, start
    for i in range(start, stop):
        d = (path[i, 0] - x) ** 2 + (path[i, 1] - y) ** 2
        if d < best:
            best, index = d, i
    return index


@numba.njit(cache=True)
def _sight_clear(
    clearance: FloatArray,
    x0: float,
    y0: float,
    res: float,
    a: tuple[float, float],
    b: tuple[float, float],
    radius: float,
    full: float,
) -> bool:
    """Whether every half-cell sample of ``a -> b``, at ``s`` metres from ``a``, lies in a cell
    of clearance (:attr:`Costmap.clearance`) above ``min(full, radius + s)``; outside the map is
    blocked. With ``full`` the costmap's inscribed radius this is its traversability (the key-node
    test), relaxed near ``a`` down to ``radius`` so a robot inside the band can see out of it."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length = math.sqrt(dx * dx + dy * dy)
    count = max(math.ceil(length / (0.5 * res)), 1)
    for i in range(count + 1):
        t = i / count
        row = math.floor((a[1] + t * dy - y0) / res)
        col = math.floor((a[0] + t * dx - x0) / res)
        if not (0 <= row < clearance.shape[0] and 0 <= col < clearance.shape[1]):
            return False
        if clearance[row, col] <= min(full, radius + t * length):
            return False
    return True


@numba.njit(cache=True)
def _in_sight(
    clearance: FloatArray,
    origin: tuple[float, float, float],
    a: tuple[float, float],
    b: tuple[float, float],
    radius: float,
    full: float,
    blockers: FloatArray,
) -> bool:
    """:func:`_sight_clear` on the grid at ``origin = (x0, y0, resolution)``, with no blocker
    nearer than ``full`` to the segment ``a -> b``."""
    x0, y0, res = origin
    if not _sight_clear(clearance, x0, y0, res, a, b, radius, full):
        return False
    if blockers.shape[0] == 0:
        return True
    return polyline_gap(blockers, np.array([[a[0], a[1]], [b[0], b[1]]])) >= full


def _nearby(position: Point, obstacles: Sequence[TrackedObstacle], radius: float) -> bool:
    """Whether one of ``obstacles`` comes within ``radius`` of ``position`` (surface distance)."""
    return any(math.dist(position, o.position) - o.radius <= radius for o in obstacles)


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
        self._last_fast: dict[int, float] = {}  # track id -> last stamp it was faster than moving
        self._seen: dict[int, deque[tuple[float, float, float]]] = {}  # id -> (stamp, x, y)
        self._recent_scans: deque[tuple[float, Beams]] = deque()
        self._beams = Beams((0.0, 0.0), np.empty((0, 2)))  # the latest scan's
        resolution = self.costmap.grid.resolution
        self._memory = ObstacleMemory(resolution, self.params.blocker_memory_s)
        self._memory_key: object = None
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
        self._hidden_since: float | None = None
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
        self._record_scan(stamp, position, points, scan_clear)
        moving = self._moving(obstacles, stamp, blockers)
        if self.plan is not None:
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
        if carrot is None or self.plan is None or current.kind is SubGoalKind.VIRTUAL:
            return current.point, self._queue.is_final
        along = self._arc[self._path_index] + carrot
        if along >= self._arc[-1]:
            return self.goal, True
        x = float(np.interp(along, self._arc, self._path[:, 0]))
        return (x, float(np.interp(along, self._arc, self._path[:, 1]))), False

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
        """The blockers that are not on a ``moving`` tracked obstacle (:meth:`_moving`): those
        pass, and the local planner avoids them; the route is replanned only around what stays.
        Computed once per scan and set of tracks."""
        if blockers is self._standing_key[0] and moving is self._standing_key[1]:
            return self._standing_cache  # the same scan and tracks as last cycle
        self._standing_key = (blockers, moving)
        self._standing_cache = blockers
        if len(blockers) == 0 or not moving:
            return blockers
        centres = np.array([o.position for o in moving], dtype=np.float64)
        reach = np.array([o.radius for o in moving]) + self.params.block_clearance
        self._standing_cache = _off_discs(blockers, centres, reach)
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
            ends = np.array([o.position for o in moving], dtype=np.float64).reshape(-1, 2)
            starts = np.array(
                [
                    self._seen[o.track_id][0][1:] if o.track_id in self._seen else o.position
                    for o in moving
                ],
                dtype=np.float64,
            ).reshape(-1, 2)
            reach = np.array([o.radius for o in moving]) + self.params.block_clearance
            self._memory.update(stamp, self._beams, standing, (starts, ends, reach))
        return self._memory.points

    def _moving(
        self, obstacles: Sequence[TrackedObstacle], stamp: float, blockers: FloatArray
    ) -> tuple[TrackedObstacle, ...]:
        """The moving tracked obstacles, the ones the local planner is handed: faster than
        ``moving_speed`` now, displaced that fast over ``moving_window`` (:meth:`_displaced`)
        and entering space seen free (:meth:`_entering_free_space`), or, by track id, so within
        the last ``moving_memory`` seconds (an obstacle turning back slows down through 0). A
        standing one is a static obstacle (its scan points), which the route is replanned
        around. Computed once per set of tracks."""
        if obstacles is self._moving_key:
            return self._moving_cache
        self._moving_key = obstacles
        p, last = self.params, self._last_fast
        displaced = [self._displaced(o, stamp) for o in obstacles]  # every sighting recorded
        fast = [
            math.hypot(*o.velocity) > p.moving_speed
            and shifted
            and self._entering_free_space(o, stamp, blockers)
            for o, shifted in zip(obstacles, displaced, strict=True)
        ]
        for o, now in zip(obstacles, fast, strict=True):
            if now and o.track_id is not None:
                last[o.track_id] = stamp
        for track in [i for i, t in last.items() if stamp - t > p.moving_memory]:
            del last[track]
        live = {o.track_id for o in obstacles}
        for track in [i for i in self._seen if i not in live]:
            del self._seen[track]
        self._moving_cache = tuple(
            o for o, now in zip(obstacles, fast, strict=True) if now or o.track_id in last
        )
        return self._moving_cache

    def _record_scan(
        self, stamp: float, position: Point, points: FloatArray, clear: npt.ArrayLike | None
    ) -> None:
        """Take a new scan's beams (from the position it was taken at): its returns for the
        obstacle memory, which only a return from beyond clears (as Nav2's obstacle layer by
        default: a beam that met nothing may have grazed past a box), and, kept for
        ``moving_window``, its returns and beams that met nothing for the free-space test."""
        scans = self._recent_scans
        if points is not self._beams.scan:
            self._beams = Beams(position, points)
            ends = np.empty((0, 2)) if clear is None else np.asarray(clear, dtype=np.float64)
            every = Beams(position, points, ends.reshape(-1, 2)) if len(ends) else self._beams
            if len(points) or len(ends):
                scans.append((stamp, every))
        while scans and stamp - scans[0][0] > self.params.moving_window:
            scans.popleft()

    def _entering_free_space(
        self, obstacle: TrackedObstacle, stamp: float, blockers: FloatArray
    ) -> bool:
        """Whether ``free_space_share`` (and at least two) of the track's returns (the blockers
        within its radius plus ``block_clearance``), each taken a cell deeper toward the track's
        centre, lie where an earlier scan of the last ``moving_window`` saw through (a beam passed
        beyond): the inside of a moving obstacle is space seen free a moment ago, while no beam
        has passed through a standing one, however its fitted centre wanders as the robot moves
        round it or another hides part of it. Without returns (a track coasting out of view) there
        is no evidence: no (one seen moving stays so for ``moving_memory``). A beam sees through
        by returning from beyond, or by meeting nothing within range. One going straight away is
        not seen to move (its face recedes into its own inside): to the route it stands, the
        local planner sees its returns, and the obstacle memory forgets its trail as scans see
        through it."""
        x, y = obstacle.position
        res = self.costmap.grid.resolution
        offset = blockers - (x, y)
        distance = np.hypot(offset[:, 0], offset[:, 1])
        own = distance <= obstacle.radius + self.params.block_clearance
        if not own.any():
            return False
        depth = np.minimum(res, 0.5 * distance[own])[:, None]  # toward the centre
        inside = blockers[own] - depth * offset[own] / np.maximum(distance[own], 1e-9)[:, None]
        free = np.zeros(len(inside), dtype=np.bool_)
        memory, need = self._memory, max(2, math.ceil(self.params.free_space_share * len(inside)))
        for when, beams in self._recent_scans:  # oldest first: the farthest it has moved
            if when < stamp:
                free |= beams.seen_through(
                    inside, memory.bearing_tolerance, memory.see_through, memory.lateral
                )
                if free.sum() >= need:
                    return True
        return False

    def _displaced(self, obstacle: TrackedObstacle, stamp: float) -> bool:
        """Whether the track has moved at ``moving_speed`` on average since ``moving_window``
        seconds ago (since it was first seen, while younger; a track without id: yes)."""
        if obstacle.track_id is None:
            return True
        seen = self._seen.setdefault(obstacle.track_id, deque())
        seen.append((stamp, *obstacle.position))
        while len(seen) > 2 and stamp - seen[1][0] >= self.params.moving_window:
            seen.popleft()  # the oldest kept is the newest at least the window old
        t0, x0, y0 = seen[0]
        if stamp <= t0:
            return True  # first seen now: the filtered speed is all there is
        distance = math.hypot(obstacle.position[0] - x0, obstacle.position[1] - y0)
        return distance > self.params.moving_speed * (stamp - t0)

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
        if self.plan is None:
            return None
        return lambda point: self.in_sight(position, point, blockers)

    def in_sight(self, a: Point, b: Point, blockers: FloatArray) -> bool:
        """Whether the straight line ``a -> b`` keeps the sight clearance on the costmap the route
        was planned on (see :func:`_sight_clear`) and keeps its inscribed radius off every
        blocker."""
        costmap = self._route_costmap
        grid = costmap.grid
        return bool(
            _in_sight(
                costmap.clearance, (grid.origin[0], grid.origin[1], grid.resolution), a, b,
                self.collision_radius, costmap.params.robot_radius, blockers,
            )
        )  # fmt: skip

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
        if not (self.costmap.clearance_at(samples) > 0.0).all():  # no obstacle cell on it
            return False
        return polyline_gap(points, np.vstack([a, b])) >= self.collision_radius

    # ----------------------------------------------------------------- the global route

    def _adopt(self, stamp: float, plan: GlobalPlan, costmap: Costmap) -> None:
        self.plan = plan
        self._route_costmap = costmap
        self._path = plan.path if len(plan.path) else plan.key_nodes
        self._arc = _polyline_arc(self._path)
        self._path_index = 0
        self._blocked_cycles = 0
        self._hidden_since = None
        self._queue = SubGoalQueue(plan.key_nodes, self.params.subgoals)
        self._monitor.reset(stamp)

    def _follow_route(self, stamp: float, position: Point, blockers: FloatArray) -> list[Event]:
        """Track progress along the route; replan when it stays blocked, when the sub-goal has
        been out of sight for ``sight_lost_s`` (or periodically)."""
        p = self.params
        self._advance_along_route(position)
        blocked = self._route_ahead_blocked(blockers)
        self._blocked_cycles = self._blocked_cycles + 1 if blocked else 0
        events: list[Event] = []
        if self._blocked_cycles == p.block_cycles:
            events.append(Event.PATH_BLOCKED)
        lost = self._sight_lost(stamp, position)
        if lost:
            events.append(Event.SUBGOAL_HIDDEN)
        due = self._blocked_cycles >= p.block_cycles or (
            p.replan_period_s is not None and stamp - self._last_replan >= p.replan_period_s
        )
        if (due or lost) and stamp - self._last_replan >= p.replan_min_interval_s:
            events.append(self._replan(stamp, position, blockers, blocked=lost))
        return events

    def _sight_lost(self, stamp: float, position: Point) -> bool:
        """Whether the current key node or final goal has been hidden from the robot by the
        static map (no straight way to it) for ``sight_lost_s``: the robot was pushed off its
        route (by an obstacle, or past a node), and only a new route leads on."""
        assert self._queue is not None
        current = self._queue.current
        if current.kind is SubGoalKind.VIRTUAL or self.in_sight(position, current.point, _NONE):
            self._hidden_since = None
            return False
        if self._hidden_since is None:
            self._hidden_since = stamp
        return stamp - self._hidden_since >= self.params.sight_lost_s

    def _advance_along_route(self, position: Point) -> None:
        """Move the route index forward to the nearest path vertex within the next stretch."""
        start = self._path_index
        reach = self._arc[start] + self.params.block_lookahead + self.params.subgoals.pass_radius
        stop = max(int(self._arc.searchsorted(reach, side="right")), start + 1)
        self._path_index = _nearest_vertex(self._path, start, stop, position[0], position[1])

    def _route_ahead_blocked(self, blockers: FloatArray) -> bool:
        if len(blockers) == 0:
            return False
        start = self._path_index
        reach = self._arc[start] + self.params.block_lookahead
        stop = int(self._arc.searchsorted(reach, side="right"))
        ahead = self._path[start : max(stop, start + 1)]
        return polyline_gap(blockers, ahead) <= self.params.block_clearance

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
        """A route from ``position`` that ends within ``goal_tolerance`` of the goal, or None.

        A robot that has drifted into the inflated band (A*'s ``START_OCCUPIED``) plans from
        the nearest traversable cell within ``start_search`` instead, and the route starts with
        the step out to it (as Nav2 planners do for a start in the inflation).
        """
        plan = plan_path(costmap, position, self.goal, self.global_params)
        if plan.status is PlanStatus.START_OCCUPIED:
            free = _nearest_free(costmap, position, self.params.start_search)
            if free is not None:
                plan = _prepend(plan_path(costmap, free, self.goal, self.global_params), position)
        if not plan.ok or math.dist(plan.goal, self.goal) > self.params.goal_tolerance:
            return None
        return plan

    def _costmap_with(self, blockers: FloatArray, position: Point) -> Costmap:
        """The static costmap with the blockers' cells set occupied and re-inflated around them.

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
        return with_obstacles(self.costmap, cells[inside])

    def _remaining_route_blocked(self, costmap: Costmap) -> bool:
        """Whether blockers close part of the remaining route that the static map leaves open."""
        if costmap is self.costmap:
            return False
        remaining = self._path[self._path_index :]
        return bool(np.any(self.costmap.free_at(remaining) & ~costmap.free_at(remaining)))
