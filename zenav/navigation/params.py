"""The navigator's parameters: one frozen dataclass, validated when made, read by the cycle and by
each of its pieces (track motion, route, replanner, escape ladder)."""

from __future__ import annotations

from dataclasses import dataclass, field

from zenav.navigation.progress import ProgressParams
from zenav.navigation.recovery import RecoveryParams
from zenav.navigation.subgoals import SubGoalParams
from zenav.params import require_non_negative, require_positive


@dataclass(frozen=True)
class NavigatorParams:
    """Navigator parameters (lengths in m, times in s of stamp time).

    - ``use_global_plan``: the hybrid (True) or a standalone local planner (False).
    - ``goal_tolerance``: REACHED within this distance of the final goal (Nav2's xy tolerance).
    - ``collision_radius``: footprint radius for the collision check; None: the costmap's
      ``robot_radius``.
    - ``collision_points``: scan returns inside the footprint that make a collision.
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
    - ``moving_memory``: a moving track's pace is the fastest velocity it showed over this long
      (s) up to when it was last faster than ``moving_speed``: a walker slowing through 0 to
      turn back, or pausing, walks on at the pace it walked at.
    - ``lane_memory``: how long (s) a moving track's way is remembered: one pacing a lane is
      expected to go as far along it as it has gone within this long before turning back. A
      track that was moving within ``moving_memory`` still is, for the local planner and the
      rules below alike (it may be turning back); one that was within ``lane_memory`` still is
      if it walked ``pause_walk`` since (paused, it may walk on at once: the collision guard's
      restart margin needs its pace).
    - ``pause_walk``: how far (m) a track must have walked within ``lane_memory`` to stay moving
      while it stands: a walker has, a box whose fitted centre drifted for a moment has not.
    - ``rebirth_gap``: a track born within this distance (m) of where a moving track lost within
      ``moving_memory`` would be at its last velocity is that track again (hidden behind
      another walker, or lost by the tracker and born again): moving at once, with its pace.
    - ``moving_window``: a track is moving only if it is also displaced at ``moving_speed`` on
      average over this long (s; since it was born, while younger): the centre fitted to a box
      seen from a moving robot wanders with the part in view, and its filtered speed with it.
    - ``lane_cost``: a replan whose route crosses lanes that walkers pace asks for one round
      them too, and takes it unless it is longer by more than this (m) per lane crossed
      (:mod:`~zenav.navigation.lanes`); None: lanes are not planned round.
    - ``lane_turn``: a moving track paces a lane once its trail has turned back at both ends,
      each time by this much (m) from the farthest it had gone.
    - ``lane_margin``: a route round a lane keeps this far (m) more off its ends than off
      its sides: the walker turns back where it did give or take its step.
    - ``lane_replan_s``: a route that crosses a lane is replanned (round the lanes, hysteresis
      applying) at most this often (s).
    - ``blocker_memory_s``: route checks and replans see the standing blockers of this long ago
      (s) too, until a scan sees through them (:mod:`zenav.navigation.obstacle_memory`): a box
      hidden behind another is not forgotten, so the route does not flip back through it.
    - ``free_space_share``: a track is moving only if this share of its returns lie where a scan
      of the last ``moving_window`` saw free space (a beam passed beyond them): the centre
      fitted to a standing box wanders as the robot moves round it or another hides part of it,
      but its returns never enter space seen free.
    - ``carrot_distance``: None, the local planner targets the sub-goal (the paper's hybrid);
      otherwise the route point this far ahead of the robot, and sees the route up to it
      (path tracking, as Nav2's path handler prunes the plan for A* + DWA).
    - ``recovery``: None, stalls climb the escape ladder (:mod:`~zenav.navigation.escape`);
      otherwise Nav2's progress checker and recovery actions handle them
      (:mod:`~zenav.navigation.recovery`).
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
    lane_memory: float = 30.0
    pause_walk: float = 1.0
    rebirth_gap: float = 0.5
    moving_window: float = 1.0
    lane_cost: float | None = 4.0
    lane_turn: float = 0.3
    lane_margin: float = 0.5
    lane_replan_s: float = 4.0
    blocker_memory_s: float = 20.0
    free_space_share: float = 0.25
    carrot_distance: float | None = None
    recovery: RecoveryParams | None = None
    start_search: float = 0.5
    sight_lost_s: float = 1.0
    wait_radius: float = 3.0
    yield_radius: float = 1.0

    def __post_init__(self) -> None:
        require_positive(self, "goal_tolerance", "block_lookahead", "virtual_offset")
        require_non_negative(
            self, "block_clearance", "replan_min_interval_s", "route_margin", "escalation_reset",
            "moving_speed", "moving_memory", "lane_memory", "pause_walk", "rebirth_gap",
            "moving_window", "lane_turn", "lane_margin", "lane_replan_s",
            "blocker_memory_s",
            "start_search", "sight_lost_s", "wait_radius", "yield_radius",
        )  # fmt: skip
        if not 0.0 <= self.free_space_share <= 1.0:
            raise ValueError(f"free_space_share must be in [0, 1], got {self.free_space_share}")
        if self.collision_radius is not None and self.collision_radius < 0.0:
            raise ValueError(f"collision_radius must be >= 0, got {self.collision_radius}")
        if self.carrot_distance is not None and not self.carrot_distance > 0.0:
            raise ValueError(f"carrot_distance must be > 0, got {self.carrot_distance}")
        if self.lane_cost is not None and self.lane_cost < 0.0:
            raise ValueError(f"lane_cost must be >= 0, got {self.lane_cost}")
        if self.replan_period_s is not None and not self.replan_period_s > 0.0:
            raise ValueError(f"replan_period_s must be > 0, got {self.replan_period_s}")
        if self.block_cycles < 1 or self.virtual_candidates < 1 or self.collision_points < 1:
            raise ValueError("block_cycles, virtual_candidates and collision_points must be >= 1")
        if self.lookahead_nodes < 0:
            raise ValueError(f"lookahead_nodes must be >= 0, got {self.lookahead_nodes}")
