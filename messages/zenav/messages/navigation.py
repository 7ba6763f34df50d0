"""What the navigator reports: tracked obstacles and the state of the current goal."""

from __future__ import annotations

from enum import StrEnum

import msgspec

from zenav.messages.common import Header, Message, NonNegFloat, NonNegInt, require_finite


class TrackedObstacle(msgspec.Struct, frozen=True, kw_only=True):
    """A moving obstacle as tracked: centre ``x``, ``y`` (m), velocity ``vx``, ``vy`` (m/s) and
    ``radius`` (m); ``id`` names the same obstacle from scan to scan."""

    id: NonNegInt
    x: float
    y: float
    vx: float = 0.0
    vy: float = 0.0
    radius: NonNegFloat

    def __post_init__(self) -> None:
        require_finite(self, "x", "y", "vx", "vy", "radius")


class TrackedObstacles(Message, frozen=True, kw_only=True):
    """Every obstacle tracked at ``header.stamp``, in ``header.frame_id``."""

    header: Header
    obstacles: tuple[TrackedObstacle, ...] = ()


class NavState(StrEnum):
    """Where a goal stands, after Nav2's action states: the last three are terminal."""

    IDLE = "idle"
    PLANNING = "planning"
    ACTIVE = "active"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    CANCELED = "canceled"

    @property
    def terminal(self) -> bool:
        return self in (NavState.SUCCEEDED, NavState.FAILED, NavState.CANCELED)


class NavOutcome(StrEnum):
    """How a goal ended: :class:`zenav.navigation.outcome.Outcome` and the two endings only a
    service sees, ``SENSOR_TIMEOUT`` (scan or odometry stopped) and ``CANCELED``."""

    REACHED = "reached"
    COLLISION = "collision"
    TIMEOUT = "timeout"
    STUCK = "stuck"
    NO_PATH = "no_path"
    SENSOR_TIMEOUT = "sensor_timeout"
    CANCELED = "canceled"

    @property
    def state(self) -> NavState:
        """The terminal state this outcome puts a goal in."""
        if self is NavOutcome.REACHED:
            return NavState.SUCCEEDED
        if self is NavOutcome.CANCELED:
            return NavState.CANCELED
        return NavState.FAILED


class NavigationStatus(Message, frozen=True, kw_only=True):
    """The navigator's report on goal ``goal_id`` (empty while idle).

    ``outcome`` is set exactly when ``state`` is terminal, and agrees with it
    (``outcome.state == state``). ``distance_remaining_m`` is along the route (None without one),
    ``time_s`` is stamp time since the goal arrived, ``path_length_m`` the distance driven,
    ``replans`` the routes adopted after the first, ``route_id`` the one being followed.
    """

    header: Header
    goal_id: str = ""
    state: NavState
    outcome: NavOutcome | None = None
    distance_remaining_m: NonNegFloat | None = None
    time_s: NonNegFloat = 0.0
    path_length_m: NonNegFloat = 0.0
    replans: NonNegInt = 0
    route_id: NonNegInt = 0
    message: str = ""

    def __post_init__(self) -> None:
        require_finite(self, "time_s", "path_length_m")
        if self.distance_remaining_m is not None:
            require_finite(self, "distance_remaining_m")
        state, outcome = NavState(self.state), self.outcome
        if outcome is None:
            if state.terminal:
                raise ValueError(f"state {state.value} is terminal and needs an outcome")
        elif NavOutcome(outcome).state is not state:
            raise ValueError(f"outcome {outcome} does not end in state {state.value}")
