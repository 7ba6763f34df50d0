"""When a control cycle is due: on the odometry nearest each control period.

Odometry may come faster than the controller runs (50 Hz odometry, 20 Hz control is common).
A :class:`ControlRate` picks, from the odometry stamps as they come, the one nearer each due
time than the next will be (judged by the last interval), so the cycles keep the period on
average and the planner's acceleration limits, which assume that period, hold. Stamps in ns.
"""

from __future__ import annotations


class ControlRate:
    """Cycles every ``period_ns`` of stamp time, the first on the first odometry."""

    def __init__(self, period_ns: int) -> None:
        self.period_ns = period_ns
        self._due: int | None = None
        self._last: int | None = None

    def due(self, stamp: int) -> bool:
        """Whether the odometry at ``stamp`` gets a cycle (call once per odometry, in order)."""
        half_interval = (stamp - self._last) // 2 if self._last is not None else 0
        self._last = stamp
        if self._due is not None and stamp + half_interval < self._due:
            return False
        following = (self._due if self._due is not None else stamp) + self.period_ns
        self._due = following if following > stamp else stamp + self.period_ns
        return True
