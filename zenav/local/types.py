"""The local-planning interface: one observation in, one command out, for every local planner."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    import numpy as np
    import numpy.typing as npt

    from zenav.perception.scan_frame import ScanFrame


@dataclass(frozen=True)
class Pose2D:
    """A planar pose in the map frame: metres and radians."""

    x: float
    y: float
    yaw: float


@dataclass(frozen=True)
class Twist2D:
    """A differential-drive velocity command (cmd_vel): forward speed (m/s) and yaw rate (rad/s)."""

    v: float = 0.0
    omega: float = 0.0


@dataclass(frozen=True)
class TrackedObstacle:
    """A moving obstacle as perceived: map-frame centre (m), velocity (m/s) and radius (m);
    ``track_id`` names the same obstacle from scan to scan (None: not known), ``velocity_std``
    the standard deviation of the velocity estimate along its most uncertain axis (m/s; 0: not
    known), ``pace`` the fastest velocity it has shown lately (None: ``velocity``): one pacing a
    lane slows through rest to turn back, and walks on at its pace; ``lane_ahead`` how far
    along its pace it has been seen to go before (m): it is expected to turn back no sooner."""

    position: tuple[float, float]
    velocity: tuple[float, float]
    radius: float
    track_id: int | None = None
    velocity_std: float = 0.0
    pace: tuple[float, float] | None = None
    lane_ahead: float = 0.0


@dataclass(frozen=True, eq=False)
class Observation:
    """What a local planner sees at one control cycle.

    ``stamp`` is the message (or simulated) time in seconds, never the wall clock. ``scan`` is
    the latest scan's frame (:mod:`zenav.perception.scan_frame`): its returns, which of them
    the static map explains and which belong to tracked obstacles. ``obstacles`` are the tracked
    obstacles the planner avoids as moving ones (their returns are theirs, not the scan's).
    ``goal`` is the current target: a sub-goal, or the final goal when ``final_goal`` is true.
    ``path`` (route followers with a carrot only; None otherwise) is the route from the robot's
    vertex on to ``goal``, (n, 2) map-frame points.
    """

    stamp: float
    pose: Pose2D
    twist: Twist2D
    scan: ScanFrame
    goal: tuple[float, float]
    final_goal: bool = True
    obstacles: tuple[TrackedObstacle, ...] = field(default_factory=tuple)
    path: npt.NDArray[np.float64] | None = None

    @property
    def obstacle_ids(self) -> frozenset[int | None]:
        """The ids of ``obstacles``."""
        return frozenset(o.track_id for o in self.obstacles)


@dataclass(frozen=True)
class LocalCommand:
    """A local planner's output.

    ``cmd_vel`` drives a differential-drive robot; ``direction`` is the unit map-frame direction the
    planner wants to move in (zero when it has none), which the paper's fixed-step point robot uses.
    """

    cmd_vel: Twist2D
    direction: tuple[float, float] = (0.0, 0.0)


class LocalPlanner(Protocol):
    """Every local planner (the potential-field planners, DWA) implements this."""

    def reset(self) -> None:
        """Forget all state from a previous run."""

    def compute(self, obs: Observation) -> LocalCommand:
        """The command for this control cycle."""
        ...
