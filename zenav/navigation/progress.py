"""Stall detection for the local planner: no progress over a time window, or an oscillating heading.

The paper's potential field has local minima and oscillates near obstacles (Section II) but does
not detect either; zenav must, so it can escape instead of reporting success. Everything here is
driven by observation stamps (seconds), never by the wall clock.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from zenav.geometry import wrap_angle
from zenav.params import require_non_negative, require_positive


@dataclass(frozen=True)
class ProgressParams:
    """Stall-detector parameters.

    - ``window_s`` (s): no progress is declared when neither the distance to the current target nor
      the distance to the final goal has improved by ``min_progress`` (m) for this long (as Nav2's
      progress checker, but measured towards the targets instead of as raw displacement).
    - ``oscillation_window_s`` (s): heading oscillation is declared when, within this window, the
      sign of the yaw-rate command or of the commanded direction's heading change flips more than
      ``max_sign_changes`` times *and* the distances have not improved by ``min_progress`` over the
      same window (a zig-zag that still advances down a corridor is not a stall).
    - ``min_yaw_rate`` (rad/s) and ``min_heading_change`` (rad): dead bands below which a yaw rate
      or a heading change has no sign (so a robot driving straight does not "oscillate" on noise).
    - ``still_window_s`` (s): no progress is also declared when the robot has not left a disc of
      radius ``min_progress`` for this long, however often its target changed (as Nav2's progress
      checker): target changes restart the distance window, and a robot whose replans keep
      handing it a new target at its own position would otherwise never stall.
    """

    window_s: float = 6.0
    min_progress: float = 0.3
    oscillation_window_s: float = 4.0
    max_sign_changes: int = 8
    min_yaw_rate: float = 0.1
    min_heading_change: float = 0.05
    still_window_s: float = 15.0

    def __post_init__(self) -> None:
        require_positive(self, "window_s", "min_progress", "oscillation_window_s", "still_window_s")
        if self.max_sign_changes < 1:
            raise ValueError(f"max_sign_changes must be >= 1, got {self.max_sign_changes}")
        require_non_negative(self, "min_yaw_rate", "min_heading_change")


@dataclass(frozen=True)
class ProgressStatus:
    """The stall verdict of one update."""

    no_progress: bool
    oscillating: bool

    @property
    def stalled(self) -> bool:
        return self.no_progress or self.oscillating


def _sign(value: float, dead_band: float) -> int:
    return 0 if abs(value) <= dead_band else (1 if value > 0.0 else -1)


class _SignFlips:
    """Stamps of sign changes of one signal (zero signs, inside the dead band, are ignored)."""

    def __init__(self) -> None:
        self._last = 0
        self._flips: deque[float] = deque()

    def add(self, stamp: float, sign: int) -> None:
        if sign == 0:
            return
        if self._last != 0 and sign != self._last:
            self._flips.append(stamp)
        self._last = sign

    def count(self, since: float) -> int:
        while self._flips and self._flips[0] < since:
            self._flips.popleft()
        return len(self._flips)


class ProgressMonitor:
    """Watches the distances to the current target and final goal, and the commanded turning.

    Call :meth:`update` once per control cycle; call :meth:`reset` whenever the target changes on
    purpose (a sub-goal advance, an escape) so the new target gets a full window. The standing
    still test is not reset: only the robot's own displacement restarts it.
    """

    def __init__(self, params: ProgressParams | None = None) -> None:
        self.params = params or ProgressParams()
        self._window_start: float | None = None
        self._baseline: tuple[float, float] | None = None
        self._last_improvement = 0.0
        self._heading: float | None = None
        self._yaw_flips = _SignFlips()
        self._heading_flips = _SignFlips()
        self._anchor: tuple[float, float, float] | None = None  # stamp, x, y: where it stands

    def reset(self, stamp: float | None = None) -> None:
        """Forget the history; the window restarts at ``stamp`` (or at the next update)."""
        self._window_start = stamp
        self._baseline = None
        self._last_improvement = stamp if stamp is not None else 0.0
        self._heading = None
        self._yaw_flips = _SignFlips()
        self._heading_flips = _SignFlips()

    def update(
        self,
        stamp: float,
        target_distance: float,
        goal_distance: float,
        yaw_rate: float = 0.0,
        direction: tuple[float, float] = (0.0, 0.0),
        position: tuple[float, float] | None = None,
    ) -> ProgressStatus:
        """Record one cycle: distances (m), the yaw-rate command (rad/s), commanded direction and
        the robot's position (m; None: no standing still test)."""
        p = self.params
        if self._window_start is None:
            self.reset(stamp)
        still = position is not None and self._standing_still(stamp, position)
        if self._improved(target_distance, goal_distance):
            self._last_improvement = stamp
        self._yaw_flips.add(stamp, _sign(yaw_rate, p.min_yaw_rate))
        self._record_heading(stamp, direction)

        stale = stamp - self._last_improvement
        flips = max(
            self._yaw_flips.count(stamp - p.oscillation_window_s),
            self._heading_flips.count(stamp - p.oscillation_window_s),
        )
        return ProgressStatus(
            no_progress=stale >= p.window_s or still,
            oscillating=flips > p.max_sign_changes and stale >= p.oscillation_window_s,
        )

    def _standing_still(self, stamp: float, position: tuple[float, float]) -> bool:
        """Whether the robot has stayed within ``min_progress`` of where it stood for
        ``still_window_s``; each verdict starts a new window, so stalls repeat at that period."""
        anchor = self._anchor
        if anchor is None or math.dist(position, anchor[1:]) > self.params.min_progress:
            self._anchor = (stamp, *position)
            return False
        if stamp - anchor[0] < self.params.still_window_s:
            return False
        self._anchor = (stamp, *position)
        return True

    def _improved(self, target_distance: float, goal_distance: float) -> bool:
        """Ratchet: an improvement is ``min_progress`` better than the best seen at the last one."""
        if self._baseline is None:
            self._baseline = (target_distance, goal_distance)
            return False
        best_target, best_goal = self._baseline
        step = self.params.min_progress
        improved_target = target_distance <= best_target - step
        improved_goal = goal_distance <= best_goal - step
        self._baseline = (
            target_distance if improved_target else best_target,
            goal_distance if improved_goal else best_goal,
        )
        return improved_target or improved_goal

    def _record_heading(self, stamp: float, direction: tuple[float, float]) -> None:
        dx, dy = direction
        if dx == 0.0 and dy == 0.0:
            return
        heading = math.atan2(dy, dx)
        if self._heading is not None:
            change = wrap_angle(heading - self._heading)
            self._heading_flips.add(stamp, _sign(change, self.params.min_heading_change))
        self._heading = heading
