"""The escape ladder: what a stalled robot tries, rung by rung, before it gives up.

The paper leaves local minima and oscillation open. On each stall the
:class:`~zenav.navigation.progress.ProgressMonitor` reports, the ladder climbs to the next rung that
applies: skip the sub-goal -> virtual sub-goal -> replan with the blockers added -> give up
(``STUCK``), or, with a moving tracked obstacle within ``wait_radius``, wait and start the ladder
over (the run may still time out). A stall with a moving tracked obstacle within ``yield_radius``
is the robot giving way, not a local minimum: it waits without climbing (a skipped sub-goal or a
virtual one would only send it round the obstacle, or into its way). A rung that does not apply
(no sub-goal left to skip or the next one out of sight, no free virtual point, no global plan) is
passed over. The ladder restarts after real progress: a key node reached, passed or seen ahead
away from where the robot last stalled (a replan's first node lies at the robot), or the final
goal ``escalation_reset`` closer than when the stall began. Parameters:
:class:`~zenav.navigation.params.NavigatorParams`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
import numpy.typing as npt

from zenav.costmap import Costmap
from zenav.local.types import LocalCommand, TrackedObstacle
from zenav.navigation.outcome import Event
from zenav.navigation.params import NavigatorParams
from zenav.navigation.progress import ProgressMonitor
from zenav.navigation.subgoals import Point, SubGoalQueue
from zenav.planning.geometry import segment_clear

FloatArray = npt.NDArray[np.float64]
Rung = Callable[[], list[Event]]
"""One rung of the ladder: tries its escape, returns its events, or none if it does not apply."""


class EscapeLadder:
    """One run's escape ladder: the stall detector, the rung reached and where the last stall
    began. ``costmap`` (the static one) and ``collision_radius`` place the virtual sub-goal."""

    def __init__(self, params: NavigatorParams, costmap: Costmap, collision_radius: float) -> None:
        self.params = params
        self.costmap = costmap
        self.collision_radius = collision_radius
        self._monitor = ProgressMonitor(params.progress)
        self._level = 0
        self._stall_goal_distance = math.inf
        self._stall_position: Point = (math.inf, math.inf)

    def target_changed(self, stamp: float) -> None:
        """The target changed on purpose (a sub-goal advance, a new route): a full window."""
        self._monitor.reset(stamp)

    def progressed(self, position: Point) -> None:
        """A key node was reached, passed or seen ahead: start the ladder over, unless the robot
        is still where it last stalled."""
        if math.dist(position, self._stall_position) > self.params.progress.min_progress:
            self._level = 0

    def watch(
        self,
        stamp: float,
        position: Point,
        subgoal: Point,
        goal_distance: float,
        command: LocalCommand,
        moving: tuple[TrackedObstacle, ...],
        rungs: Sequence[Rung],
    ) -> list[Event]:
        """One cycle of the stall watch (``command``: the last one sent); on a stall, the stall's
        event and those of the rung climbed to, ``ESCALATE_STUCK`` when none is left."""
        if self._level and goal_distance < self._stall_goal_distance - self.params.escalation_reset:
            self._level = 0
        status = self._monitor.update(
            stamp,
            math.dist(position, subgoal),
            goal_distance,
            command.cmd_vel.omega,
            command.direction,
            position,
        )
        if not status.stalled:
            return []
        if self._level == 0:
            self._stall_goal_distance = goal_distance
        self._stall_position = position
        events = [Event.NO_PROGRESS if status.no_progress else Event.OSCILLATION]
        events += self._climb(position, moving, rungs)
        self._monitor.reset(stamp)
        return events

    def skip_subgoal(
        self, queue: SubGoalQueue, visible: Callable[[Point], bool] | None
    ) -> list[Event]:
        """The first rung: skip the sub-goal, if the next one is ``visible`` (None: no sight
        test, without a route) or there is one at all."""
        following = queue.next_point
        if following is None or (visible is not None and not visible(following)):
            return []
        queue.skip()
        return [Event.ESCALATE_SKIP]

    def add_virtual_subgoal(
        self,
        queue: SubGoalQueue,
        position: Point,
        points: FloatArray,
        blockers: FloatArray,
        obstacles: Sequence[TrackedObstacle],
    ) -> list[Event]:
        """The second rung: target a free point beside the blocker first, one outside every
        obstacle's influence (of ``obstacles`` and ``blockers``) and in a straight line from the
        robot (:meth:`_virtual_point`)."""
        here = np.asarray(position)

        def usable(candidate: FloatArray) -> bool:
            point = (float(candidate[0]), float(candidate[1]))
            if not self.costmap.free_at(candidate[None])[0]:
                return False
            if queue.in_obstacle_influence(point, obstacles, blockers):
                return False
            return self._line_clear(here, candidate, points)

        point = self._virtual_point(here, np.asarray(queue.current.point), points, usable)
        if point is None:
            return []
        queue.push_virtual(point, position)
        return [Event.ESCALATE_VIRTUAL]

    def _climb(
        self, position: Point, moving: tuple[TrackedObstacle, ...], rungs: Sequence[Rung]
    ) -> list[Event]:
        """Climb to the next rung that applies (none while giving way to a ``moving`` one)."""
        if _nearby(position, moving, self.params.yield_radius):
            self._level = 0
            return [Event.WAITING]
        while self._level < len(rungs):
            self._level += 1
            events = rungs[self._level - 1]()
            if events:
                return events
        if _nearby(position, moving, self.params.wait_radius):
            self._level = 0  # the way may clear: start the ladder over (the timeout still counts)
            return [Event.WAITING]
        return [Event.ESCALATE_STUCK]

    def _virtual_point(
        self,
        here: FloatArray,
        target: FloatArray,
        points: FloatArray,
        usable: Callable[[FloatArray], bool],
    ) -> Point | None:
        """A ``usable`` point sideways of the blocker, toward the ``target`` sub-goal.

        The blocker is the nearest scan point ahead (towards the target). Candidates lie level with
        it, backed off by ``virtual_offset`` (behind the robot if it is closer than that), at 1, 2,
        ... ``virtual_offset`` to either side. The nearest ring holding a candidate that sees the
        target wins (so the detour clears the obstacle); failing that, the nearest valid ring. In a
        ring, the candidate nearer the target wins.
        """
        p = self.params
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
            valid = [c for c in ring if usable(c)]
            seeing = [c for c in valid if self._line_clear(c, target, points)]
            if seeing:
                return nearest(seeing)
            if valid and fallback is None:
                fallback = nearest(valid)
        return fallback

    def _line_clear(self, a: FloatArray, b: FloatArray, points: FloatArray) -> bool:
        """No obstacle cell on the segment (sampled at a quarter cell, :func:`segment_clear`) and
        no scan point within the footprint of it."""
        return segment_clear(
            self.costmap, (float(a[0]), float(a[1])), (float(b[0]), float(b[1])), spacing=0.25,
            points=points, gap=self.collision_radius,
        )  # fmt: skip


def _nearby(position: Point, obstacles: Sequence[TrackedObstacle], radius: float) -> bool:
    """Whether one of ``obstacles`` comes within ``radius`` of ``position`` (surface distance)."""
    return any(math.dist(position, o.position) - o.radius <= radius for o in obstacles)
