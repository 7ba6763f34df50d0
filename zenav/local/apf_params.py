"""The potential-field planner's parameters: the paper's names and dynamic-test defaults (Section
II: gains 3 and 5, radius 3), with the robot, the obstacle model, the drive, the evasion check,
giving way and passing beside each in a class of its own.

Force units are arbitrary (only directions and ratios matter); lengths in m, times in s, angles
in rad. Field names are unique across the classes, so a scenario's flat ``planner:`` mapping
names each one (:func:`zenav.params.replace_fields`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from zenav.local.limits import RobotLimits
from zenav.params import ParamError, require_finite, require_non_negative, require_positive


@dataclass(frozen=True)
class FieldParams:
    """The field (paper Section II, Eq. 9-25).

    - ``k_att``: attraction gain.
    - ``k_rep``: repulsive gain.
    - ``k_v``: velocity gain of the dynamic attraction (Eq. 17).
    - ``r``: influence ("detection") radius; the paper's obstacle model gives it to every obstacle.
    - ``p``: goal-distance exponent (Eq. 13, 17); at least 1, which keeps forces finite at the goal.
    - ``d_star``: goal-distance saturation (Choset): the attraction is conic beyond it, and the
      goal factor of Eq. 13-16 stops growing (:mod:`zenav.local.fields`).
    """

    k_att: float = 3.0
    k_rep: float = 5.0
    k_v: float = 3.0
    r: float = 3.0
    p: float = 2.0
    d_star: float = 2.0

    def __post_init__(self) -> None:
        require_positive(self, "k_att", "k_rep", "r", "d_star")
        require_non_negative(self, "k_v")
        require_finite(self, "k_att", "k_rep", "k_v")
        if self.p < 1.0:
            raise ParamError(
                type(self).__name__, "p", f"must be >= 1 (finite forces at the goal), got {self.p}"
            )


@dataclass(frozen=True)
class ObstacleModelParams:
    """What the field sees (:mod:`zenav.local.obstacle_model`).

    - ``safety_margin``: subtracted from every obstacle distance, with the robot's radius: the
      clearance the field keeps.
    - ``rho_min``: clamp on the surface distance rho.
    - ``cluster_gap``: consecutive points (by bearing) farther apart start a new obstacle.
    - ``bearing_bin``: the nearest point is kept per bin of this bearing width.
    - ``local_min_window``: bearing window of a local range minimum (one per wall facing the robot).
    - ``map_influence``: map-aware model: influence radius of the obstacles the map explains.
    - ``obstacle_band``: map-aware model: influence radius of other obstacles at rest.
    - ``time_headway``: map-aware model: that influence grows by the closing speed times this.
    - ``prediction_horizon``: map-aware model: the lanes of tracked obstacles reach this far.
    """

    safety_margin: float = 0.05
    rho_min: float = 0.01
    cluster_gap: float = 0.3
    bearing_bin: float = math.radians(1.0)
    local_min_window: float = math.radians(30.0)
    map_influence: float = 0.05
    obstacle_band: float = 0.3
    time_headway: float = 1.0
    prediction_horizon: float = 4.0

    def __post_init__(self) -> None:
        require_positive(self, "rho_min", "cluster_gap", "bearing_bin", "local_min_window")
        require_non_negative(
            self,
            "safety_margin",
            "map_influence",
            "obstacle_band",
            "time_headway",
            "prediction_horizon",
        )


@dataclass(frozen=True)
class DriveParams:
    """The control mode: the differential-drive command that follows the field
    (:mod:`zenav.local.drive`), and the collision guard's gaps (:mod:`zenav.local.guard`).

    - ``goal_tolerance``: the command is zero within this distance of the goal.
    - ``k_heading``: yaw-rate gain on the heading error (1/s).
    - ``control_period``: the acceleration limits apply over this period.
    - ``slowdown_radius``: full speed beyond this distance from the final goal.
    - ``corner_speed``: the speed the robot brakes to as it reaches a sub-goal, a turn (m/s).
    - ``reverse_speed``: the top backward speed when the repulsion pushes it back (m/s).
    - ``start_alignment``: at the start, it turns on the spot until the heading error is below.
    - ``guard_margin``: the collision guard keeps this gap to every scan point.
    - ``guard_track_margin``: and, while the robot moves, this one to every tracked obstacle's
      predicted place...
    - ``guard_margin_growth``: ...growing by this much (m/s) per second of prediction...
    - ``guard_velocity_sigmas``: ...and by this many of the track's velocity standard deviations...
    - ``guard_restart``: ...and by this share of how much slower a track is now than its pace: a
      walker paused, or slowing to turn back, may resume its pace any way, at once...
    - ``guard_rest_horizon``: ...unless a track keeping its velocity would run into the robot
      at rest within this long (s; 0: never): then the robot may step out of its way under the
      constant-velocity prediction alone, rather than stand and be hit.
    - ``guard_turn_accel``: and a walking track's place may lie off its line by up to this
      lateral acceleration (m/s^2; 0: not at all): ``a tau^2 / 2`` at ``tau`` s of prediction,
      at most twice its walk (a walker turning toward the robot, outside a constant-velocity
      prediction). Off by default: at 1 m/s^2 the committed set's dynamic runs fall from 97 to
      90 reached (docs/local-planner.md, blind corners).
    - ``guard_occlusion_speed``: and while it moves, off a walker of ``guard_occlusion_radius``
      that may stand unseen in each scan shadow of the static map and walk straight at it at
      this speed (m/s; 0: none; :mod:`zenav.local.blind_corners`), so that it slows where it
      passes a blind corner; 1.0 covers the families' fastest walkers. Off by default: it
      costs the committed set a standing and a dynamic run (the same page).
    - ``guard_occlusion_radius``: that walker's radius (m), the smallest person.
    - ``guard_occlusion_creep``: but never slower than this for them (m/s): a robot that stops
      within about a period, so that it comes round a corner it could not see round at rest.
    """

    goal_tolerance: float = 0.1
    k_heading: float = 1.5
    control_period: float = 0.1
    slowdown_radius: float = 1.0
    corner_speed: float = 0.3
    reverse_speed: float = 0.5
    start_alignment: float = 0.3
    guard_margin: float = 0.01
    guard_track_margin: float = 0.02
    guard_margin_growth: float = 0.05
    guard_velocity_sigmas: float = 0.0
    guard_restart: float = 1.0
    guard_rest_horizon: float = 2.0
    guard_turn_accel: float = 0.0
    guard_occlusion_speed: float = 0.0
    guard_occlusion_radius: float = 0.2
    guard_occlusion_creep: float = 0.1

    def __post_init__(self) -> None:
        require_positive(
            self, "goal_tolerance", "k_heading", "control_period", "slowdown_radius", "corner_speed"
        )
        require_non_negative(
            self,
            "reverse_speed",
            "start_alignment",
            "guard_margin",
            "guard_track_margin",
            "guard_margin_growth",
            "guard_velocity_sigmas",
            "guard_restart",
            "guard_rest_horizon",
            "guard_turn_accel",
            "guard_occlusion_speed",
            "guard_occlusion_creep",
        )
        require_positive(self, "guard_occlusion_radius")


@dataclass(frozen=True)
class EvasionParams:
    """The evasion check against tracked obstacles (:mod:`zenav.local.evasion`).

    - ``evasion_gap``: the smallest predicted gap to them a command must keep.
    - ``rest_gap``: and once the robot stands, in the prediction (one may pass it nearer).
    - ``evasion_horizon``: how far ahead that gap is predicted.
    - ``evasion_turn``: an evasion primitive turns this long, then drives straight.
    - ``evasion_lead``: when no primitive keeps the gap, the first step of a two-step one lasts
      this long.
    - ``near_horizon``: primitives must not meet static obstacles this soon.
    - ``evasion_slack``: but may dip this far into the conservative static band.
    """

    evasion_gap: float = 0.25
    rest_gap: float = 0.1
    evasion_horizon: float = 3.0
    evasion_turn: float = 1.0
    evasion_lead: float = 0.5
    near_horizon: float = 1.5
    evasion_slack: float = 0.02

    def __post_init__(self) -> None:
        require_positive(
            self,
            "evasion_gap",
            "rest_gap",
            "evasion_horizon",
            "evasion_turn",
            "evasion_lead",
            "near_horizon",
        )
        require_non_negative(self, "evasion_slack")


@dataclass(frozen=True)
class GiveWayParams:
    """Giving way to tracked obstacles crossing the robot's course, map-aware model only
    (:mod:`zenav.local.give_way`).

    - ``yield_shares``: the shares of the course's speed a crossing is tried at, falling; empty:
      never give way.
    - ``yield_gap``: the predicted gap to tracked obstacles that a crossing keeps.
    - ``yield_stops``: how far along the course (m) the robot may come to rest to wait, falling
      (0: as soon as it can).
    - ``wait_gap``: the predicted gap to tracked obstacles that waiting keeps, and a crossing
      begun where it cannot wait.
    - ``yield_angle``: only to ones crossing the heading at least this steeply.
    - ``yield_hold``: once giving way fails, the field steers round for this long (doubling).
    """

    yield_shares: tuple[float, ...] = (1.0, 0.75, 0.5, 0.25)
    yield_gap: float = 0.25
    yield_stops: tuple[float, ...] = (1.0, 0.5, 0.0)
    wait_gap: float = 0.1
    yield_angle: float = math.radians(45.0)
    yield_hold: float = 2.0

    def __post_init__(self) -> None:
        require_positive(self, "yield_gap", "wait_gap", "yield_hold")
        require_non_negative(self, "yield_angle")
        stops = self.yield_stops
        if any(x < 0.0 for x in stops) or list(stops) != sorted(stops, reverse=True):
            raise ParamError(
                type(self).__name__, "yield_stops", f"must fall, from >= 0, got {stops}"
            )
        shares = self.yield_shares
        if any(not 0.0 < x <= 1.0 for x in shares) or list(shares) != sorted(shares, reverse=True):
            raise ParamError(
                type(self).__name__,
                "yield_shares",
                f"must fall from at most 1 to above 0, got {shares}",
            )


@dataclass(frozen=True)
class PassParams:
    """Passing beside walkers met head-on, map-aware model only (:mod:`zenav.local.pass_beside`).

    - ``pass_angle``: walkers pacing within this of the course line, either way, are met head-on
      or followed; 0: never pass beside.
    - ``pass_gap``: the gap to their width that the side keeps (surface to surface).
    - ``pass_reach``: only walkers at most this far ahead along the line count.
    - ``pass_lookahead``: the side is steered to at least this far ahead.
    - ``pass_check``: a side has room if the robot keeps off the static map over this far ahead.
    """

    pass_angle: float = math.radians(35.0)
    pass_gap: float = 0.15
    pass_reach: float = 8.0
    pass_lookahead: float = 0.6
    pass_check: float = 2.0

    def __post_init__(self) -> None:
        require_positive(self, "pass_gap", "pass_reach", "pass_lookahead")
        require_non_negative(self, "pass_check")
        require_finite(self, "pass_reach", "pass_lookahead", "pass_check")
        if not 0.0 <= self.pass_angle < math.pi / 2.0:
            raise ParamError(
                type(self).__name__, "pass_angle", f"must be in [0, pi/2), got {self.pass_angle}"
            )


@dataclass(frozen=True)
class ApfParams:
    """Every parameter of :class:`~zenav.local.apf.PotentialFieldPlanner`, by concern.

    - ``robot``: the robot's radius and limits.
    - ``field``: the field's gains and radii (:class:`FieldParams`).
    - ``obstacles``: the obstacle model (:class:`ObstacleModelParams`).
    - ``drive``: the control mode (:class:`DriveParams`).
    - ``evasion``: the evasion check (:class:`EvasionParams`).
    - ``give_way``: giving way (:class:`GiveWayParams`).
    - ``passing``: passing beside (:class:`PassParams`).
    """

    robot: RobotLimits = dataclasses.field(default_factory=RobotLimits)
    field: FieldParams = dataclasses.field(default_factory=FieldParams)
    obstacles: ObstacleModelParams = dataclasses.field(default_factory=ObstacleModelParams)
    drive: DriveParams = dataclasses.field(default_factory=DriveParams)
    evasion: EvasionParams = dataclasses.field(default_factory=EvasionParams)
    give_way: GiveWayParams = dataclasses.field(default_factory=GiveWayParams)
    passing: PassParams = dataclasses.field(default_factory=PassParams)

    @property
    def body_radius(self) -> float:
        """The radius subtracted from obstacle distances: robot radius plus safety margin."""
        return self.robot.radius + self.obstacles.safety_margin
