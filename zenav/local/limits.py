"""What the robot can do: its footprint and velocity limits, and the velocities it can reach next.

One :class:`RobotLimits` serves the local planners, the collision guard and the simulator, so a
robot's limits are stated once (a scenario's ``robot:``).
"""

from __future__ import annotations

from dataclasses import dataclass

from zenav.params import ParamError, require_non_negative, require_positive

MAX_SPEED = 10.0
"""The fastest ``max_speed`` taken (m/s), well above any indoor robot's: DWA's trajectory
samples grow with it, and at 1000 m/s they would take hundreds of GiB."""


@dataclass(frozen=True)
class RobotLimits:
    """A circular differential-drive robot (lengths in m, times in s).

    - ``radius``: the footprint's radius.
    - ``max_speed``: the top forward speed (m/s); the simulator allows the same backward.
    - ``max_yaw_rate``: the top yaw rate either way (rad/s).
    - ``max_accel``: the top linear acceleration and deceleration (m/s^2).
    - ``max_yaw_accel``: the top yaw acceleration (rad/s^2).

    The defaults are a small indoor robot; a scenario's robot is
    :data:`zenav.sim.robot.SIMULATED_ROBOT` unless its ``robot:`` says otherwise.
    """

    radius: float = 0.22
    max_speed: float = 0.5
    max_yaw_rate: float = 1.5
    max_accel: float = 1.0
    max_yaw_accel: float = 3.0

    def __post_init__(self) -> None:
        require_non_negative(self, "radius")
        require_positive(self, "max_speed", "max_yaw_rate", "max_accel", "max_yaw_accel")
        if self.max_speed > MAX_SPEED:
            problem = f"must be at most {MAX_SPEED:g} m/s, got {self.max_speed}"
            raise ParamError(type(self).__name__, "max_speed", problem)


def velocity_window(
    current: float, low: float, high: float, accel: float, dt: float
) -> tuple[float, float]:
    """The reachable range ``[current -+ accel dt]`` within ``[low, high]`` (Fox et al.'s window).

    A current value outside the limits yields the single nearest limit, so a command drawn from the
    window never exceeds them.
    """
    lo, hi = max(low, current - accel * dt), min(high, current + accel * dt)
    if lo > hi:
        lo = hi = min(max(current, low), high)
    return lo, hi
