"""Nav2's recovery for a route-following controller: a progress checker, then the default
behavior tree's recovery actions in turn, each followed by a replan, a bounded number of times.

The controller has failed when the robot has stayed within ``required_movement_radius`` of
where it stood for ``movement_time_allowance`` (Nav2's SimpleProgressChecker), or when it has
found no legal command for ``failure_tolerance`` (the controller server's). The first failure
restarts the controller (the tree's FollowPath retry, after clearing the local costmap, which
zenav builds afresh from each scan anyway); the second starts the next action of the round
robin: clear the remembered obstacles, spin ``spin_dist`` on the spot, wait ``wait_duration``,
back up ``backup_dist``. Once the action ends (done, or aborted: a back-up that would hit
something, or one that overran ``time_allowance``), the navigator replans and the controller
starts afresh, with its one retry again. After ``number_of_retries`` actions a further failure
is final (``ESCALATE_STUCK``). Times are stamps, never the wall clock, so a run is
deterministic. Parameters: :class:`RecoveryParams`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from zenav.geometry import wrap_angle
from zenav.local.fields import FloatArray
from zenav.local.types import Pose2D, Twist2D
from zenav.navigation.outcome import Event
from zenav.params import ParamError, require_non_negative, require_positive


class Behavior(StrEnum):
    """The recovery actions, in the order of Nav2's round robin."""

    CLEAR = "clear"  # Nav2 clears its costmaps: the navigator forgets the remembered blockers
    SPIN = "spin"
    WAIT = "wait"
    BACKUP = "backup"


ROUND_ROBIN = tuple(Behavior)
_EVENTS = {
    Behavior.CLEAR: Event.RECOVERY_CLEAR,
    Behavior.SPIN: Event.RECOVERY_SPIN,
    Behavior.WAIT: Event.RECOVERY_WAIT,
    Behavior.BACKUP: Event.RECOVERY_BACKUP,
}


@dataclass(frozen=True)
class RecoveryParams:
    """Nav2's defaults (lengths in m, angles in rad, times in s of stamp time).

    - ``required_movement_radius``, ``movement_time_allowance``: the progress checker (0.5, 10).
    - ``failure_tolerance``: how long the controller may find no legal command (0.3).
    - ``spin_dist``: the spin's turn (1.57, counter-clockwise), at a yaw rate of
      ``sqrt(2 rotational_acc_lim remaining)`` held within ``min_rotational_vel`` and
      ``max_rotational_vel`` (0.4, 1.0, 3.2 rad/s^2).
    - ``wait_duration``: the wait (5).
    - ``backup_dist``, ``backup_speed``: the back-up (0.30 m at 0.15 m/s), aborted when, within
      ``simulate_ahead_time`` (2) of backing, the robot disc would come nearer to a scan return
      than ``backup_padding`` (0.03 m, against range noise) short of touching it.
    - ``time_allowance``: an action that takes longer is aborted (10).
    - ``number_of_retries``: recovery actions before a failure is final (6).
    """

    required_movement_radius: float = 0.5
    movement_time_allowance: float = 10.0
    failure_tolerance: float = 0.3
    spin_dist: float = 1.57
    max_rotational_vel: float = 1.0
    min_rotational_vel: float = 0.4
    rotational_acc_lim: float = 3.2
    wait_duration: float = 5.0
    backup_dist: float = 0.30
    backup_speed: float = 0.15
    backup_padding: float = 0.03
    simulate_ahead_time: float = 2.0
    time_allowance: float = 10.0
    number_of_retries: int = 6

    def __post_init__(self) -> None:
        require_positive(
            self, "required_movement_radius", "movement_time_allowance", "max_rotational_vel",
            "rotational_acc_lim", "backup_speed", "time_allowance",
        )  # fmt: skip
        require_non_negative(
            self, "failure_tolerance", "spin_dist", "min_rotational_vel", "wait_duration",
            "backup_dist", "backup_padding", "simulate_ahead_time",
        )  # fmt: skip
        if self.number_of_retries < 0:
            raise ParamError(
                type(self).__name__,
                "number_of_retries",
                f"must be >= 0, got {self.number_of_retries}",
            )


@dataclass
class _Running:
    """The action under way: which, since when, from where, and how far it has turned."""

    behavior: Behavior
    start: float
    pose: Pose2D
    yaw: float
    turned: float = 0.0


class Recovery:
    """One run's progress checker and recovery actions; ``collision_radius`` is the robot disc
    the back-up keeps off scan returns."""

    def __init__(self, params: RecoveryParams, collision_radius: float) -> None:
        self.params = params
        self.collision_radius = collision_radius
        self.reset(0.0)

    def reset(self, stamp: float) -> None:
        """A new run at ``stamp``: no failure yet, the round robin at its start."""
        self.retries = 0
        self._next = 0
        self._retried = False  # the controller has had its one restart since the last action
        self._running: _Running | None = None
        self._restart(stamp)

    def _restart(self, stamp: float) -> None:
        """The controller starts afresh: a new progress baseline, a new failure tolerance."""
        self._baseline: tuple[float, float, float] | None = None  # stamp, x, y
        self._last_legal = stamp

    @property
    def active(self) -> bool:
        """Whether a recovery action is under way."""
        return self._running is not None

    def update(
        self, stamp: float, pose: Pose2D, legal: bool, points: FloatArray
    ) -> tuple[Twist2D | None, list[Event]]:
        """One cycle: the command of the action under way (None: the controller drives), and
        what happened. ``legal`` says whether the controller's last command was a legal one;
        ``points`` are the scan returns. A failure (``NO_PROGRESS``, ``CONTROLLER_FAILED``)
        restarts the controller, ``RECOVERY_DONE`` asks the navigator to replan as well,
        ``ESCALATE_STUCK`` to give up."""
        if self._running is None:
            failure = self._failure(stamp, pose, legal)
            if failure is None:
                return None, []
            if not self._retried:
                self._retried = True
                self._restart(stamp)
                return None, [failure]
            if self.retries >= self.params.number_of_retries:
                return None, [failure, Event.ESCALATE_STUCK]
            self.retries += 1
            self._retried = False
            behavior = ROUND_ROBIN[self._next]
            self._next = (self._next + 1) % len(ROUND_ROBIN)
            self._running = _Running(behavior, stamp, pose, pose.yaw)
            events = [failure, _EVENTS[behavior]]
        else:
            events = []
        command = self._act(stamp, pose, points)
        if command is None:
            self._running = None
            self._restart(stamp)
            events.append(Event.RECOVERY_DONE)
        return command, events

    def _failure(self, stamp: float, pose: Pose2D, legal: bool) -> Event | None:
        """``NO_PROGRESS`` or ``CONTROLLER_FAILED`` when the controller has failed, else None."""
        p = self.params
        if legal:
            self._last_legal = stamp
        elif stamp - self._last_legal > p.failure_tolerance:
            return Event.CONTROLLER_FAILED
        base, radius = self._baseline, p.required_movement_radius
        if base is None or math.hypot(pose.x - base[1], pose.y - base[2]) > radius:
            self._baseline = (stamp, pose.x, pose.y)
            return None
        return Event.NO_PROGRESS if stamp - base[0] > p.movement_time_allowance else None

    def _act(self, stamp: float, pose: Pose2D, points: FloatArray) -> Twist2D | None:
        """The running action's command this cycle; None once it has ended."""
        run, p = self._running, self.params
        assert run is not None
        if stamp - run.start > p.time_allowance:
            return None
        if run.behavior is Behavior.SPIN:
            run.turned += abs(wrap_angle(pose.yaw - run.yaw))
            run.yaw = pose.yaw
            remaining = p.spin_dist - run.turned
            if remaining <= 0.0:
                return None
            rate = math.sqrt(2.0 * p.rotational_acc_lim * remaining)
            return Twist2D(0.0, min(max(rate, p.min_rotational_vel), p.max_rotational_vel))
        if run.behavior is Behavior.WAIT:
            return Twist2D() if stamp - run.start < p.wait_duration else None
        if run.behavior is Behavior.BACKUP:
            travelled = math.hypot(pose.x - run.pose.x, pose.y - run.pose.y)
            remaining = p.backup_dist - travelled
            if remaining <= 0.0 or not self._backing_clear(pose, remaining, points):
                return None
            return Twist2D(-p.backup_speed, 0.0)
        return None  # CLEAR: done at once

    def _backing_clear(self, pose: Pose2D, remaining: float, points: FloatArray) -> bool:
        """Whether the disc can back ``remaining`` (at most ``simulate_ahead_time`` of backing),
        checked a centimetre at a time, without coming nearer to a scan return than it is and
        within ``backup_padding`` of touching it: a robot pressed against a wall may back away."""
        reach = min(remaining, self.params.backup_speed * self.params.simulate_ahead_time)
        if not len(points) or reach <= 0.0:
            return True
        steps = np.linspace(0.0, reach, max(2, math.ceil(reach / 0.01) + 1))
        centres = np.column_stack(
            (pose.x - steps * math.cos(pose.yaw), pose.y - steps * math.sin(pose.yaw))
        )
        offsets = points[None, :, :] - centres[:, None, :]
        gaps = np.min(np.hypot(offsets[..., 0], offsets[..., 1]), axis=1)
        closest = float(gaps[1:].min())
        return closest >= self.collision_radius + self.params.backup_padding or closest >= gaps[0]
