"""The hybrid's sub-goal queue (paper Section III, steps 4-6): key nodes as successive targets.

Key nodes of the global route become the local planner's targets in turn. A sub-goal is done when
the robot reaches it (within ``reach_radius``) or has passed it: its projection on the incoming
route segment lies beyond the node while the robot is within ``pass_radius`` of it. A key node that
lies inside an obstacle's influence radius is deleted and the next one is targeted (step 4).
Passing and skipping need the next node to be ``visible`` from the robot (when the caller can
tell): a robot pushed past a node, or skipping it, must not aim at one behind a wall (a deviation
from the paper). The
final goal is never reached, passed or skipped here: the run stops there, and whether it has been
reached is the navigator's decision (goal tolerance), so the queue always ends at the final goal.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from enum import StrEnum

import numpy as np
import numpy.typing as npt

from zenav.local.types import TrackedObstacle
from zenav.navigation.outcome import Event
from zenav.params import require_non_negative, require_positive
from zenav.planning.geometry import polyline_gap

Point = tuple[float, float]


class SubGoalKind(StrEnum):
    KEY_NODE = "key_node"
    VIRTUAL = "virtual"
    FINAL = "final"


@dataclass(frozen=True)
class SubGoal:
    """A local target; ``anchor`` is where its incoming route segment starts (for "passed")."""

    point: Point
    anchor: Point
    kind: SubGoalKind


@dataclass(frozen=True)
class SubGoalParams:
    """Sub-goal rules (all metres).

    - ``reach_radius``: a key node or virtual sub-goal this close is reached.
    - ``pass_radius``: a key node counts as passed only while the robot is this close to it.
    - ``obstacle_influence``: a key node within this distance of a tracked moving obstacle's edge is
      skipped (the paper's influence radius r; its 30 m grid used r = 3 cells).
    - ``scan_clearance``: a key node within this distance of a new (unmapped) scan point is skipped.
    """

    reach_radius: float = 0.3
    pass_radius: float = 1.0
    obstacle_influence: float = 1.0
    scan_clearance: float = 0.5

    def __post_init__(self) -> None:
        require_positive(self, "reach_radius")
        if self.pass_radius < self.reach_radius:
            raise ValueError(f"pass_radius must be >= reach_radius, got {self.pass_radius}")
        require_non_negative(self, "obstacle_influence", "scan_clearance")


def _passed(position: Point, goal: SubGoal) -> bool:
    """Whether ``position`` projects beyond ``goal`` on its incoming segment ``anchor -> point``."""
    ax, ay = goal.anchor
    gx, gy = goal.point
    ux, uy = gx - ax, gy - ay
    length2 = ux * ux + uy * uy
    if length2 == 0.0:
        return False
    t = ((position[0] - ax) * ux + (position[1] - ay) * uy) / length2
    return t >= 1.0


class SubGoalQueue:
    """Successive sub-goals along a route whose first point is the start and last the final goal."""

    def __init__(self, route: npt.ArrayLike, params: SubGoalParams | None = None) -> None:
        self.params = params or SubGoalParams()
        points = [
            (float(x), float(y)) for x, y in np.asarray(route, dtype=np.float64).reshape(-1, 2)
        ]
        if not points:
            raise ValueError("a route needs at least the final goal")
        if len(points) == 1:
            points *= 2  # already at the goal: the start and the final goal coincide
        nodes, anchors = points[1:], points[:-1]
        kinds = [SubGoalKind.KEY_NODE] * (len(nodes) - 1) + [SubGoalKind.FINAL]
        self._goals = deque(SubGoal(p, a, k) for p, a, k in zip(nodes, anchors, kinds, strict=True))

    @property
    def current(self) -> SubGoal:
        return self._goals[0]

    @property
    def final(self) -> Point:
        return self._goals[-1].point

    @property
    def is_final(self) -> bool:
        return self.current.kind is SubGoalKind.FINAL

    def __len__(self) -> int:
        return len(self._goals)

    @property
    def next_point(self) -> Point | None:
        """The sub-goal after the current one (None at the final goal)."""
        return None if self.is_final else self._goals[1].point

    def skip(self) -> bool:
        """Drop the current sub-goal for the next one; the final goal is never dropped."""
        if self.is_final:
            return False
        self._goals.popleft()
        return True

    def look_ahead(self, visible: Callable[[Point], bool], max_nodes: int) -> int:
        """Drop key nodes while a later one (of the next ``max_nodes``) is ``visible``.

        The farthest visible node becomes the target, as the key-node pruning of Section I would
        have chosen from the robot's actual position. Virtual sub-goals are never dropped here.
        Returns the number of key nodes dropped.
        """
        if self.current.kind is not SubGoalKind.KEY_NODE:
            return 0
        for ahead in range(min(max_nodes, len(self._goals) - 1), 0, -1):
            if visible(self._goals[ahead].point):
                for _ in range(ahead):
                    self._goals.popleft()
                return ahead
        return 0

    def push_virtual(self, point: Point, anchor: Point) -> None:
        """Target a temporary point first (an escape from a local minimum)."""
        self._goals.appendleft(SubGoal(point, anchor, SubGoalKind.VIRTUAL))

    def update(
        self,
        position: Point,
        obstacles: Sequence[TrackedObstacle] = (),
        obstacle_points: npt.NDArray[np.float64] | None = None,
        visible: Callable[[Point], bool] | None = None,
    ) -> tuple[Event, ...]:
        """Advance past every sub-goal that is reached, passed, or inside an obstacle's influence.

        ``obstacle_points`` are scan points not explained by the static map (map frame, (n, 2));
        ``visible`` tells whether a point can be driven to in a straight line (None: always).
        """
        events: list[Event] = []
        while not self.is_final:
            event = self._verdict(position, obstacles, obstacle_points, visible)
            if event is None:
                break
            self._goals.popleft()
            events.append(event)
        return tuple(events)

    def _verdict(
        self,
        position: Point,
        obstacles: Sequence[TrackedObstacle],
        obstacle_points: npt.NDArray[np.float64] | None,
        visible: Callable[[Point], bool] | None,
    ) -> Event | None:
        goal = self.current
        distance = math.dist(position, goal.point)
        if distance <= self.params.reach_radius:
            if goal.kind is SubGoalKind.VIRTUAL:
                return Event.VIRTUAL_REACHED
            return Event.SUBGOAL_REACHED
        following = self._goals[1].point
        within_pass = distance <= self.params.pass_radius
        if goal.kind is SubGoalKind.KEY_NODE and within_pass and _passed(position, goal):
            return Event.SUBGOAL_PASSED if visible is None or visible(following) else None
        if not self.in_obstacle_influence(goal.point, obstacles, obstacle_points):
            return None
        if visible is None or visible(following):
            return Event.SUBGOAL_SKIPPED
        return None

    def in_obstacle_influence(
        self,
        point: Point,
        obstacles: Sequence[TrackedObstacle],
        obstacle_points: npt.NDArray[np.float64] | None,
    ) -> bool:
        """The paper's skip test: a tracked obstacle within r, or new scan points too close."""
        p = self.params
        for obstacle in obstacles:
            if math.dist(point, obstacle.position) - obstacle.radius <= p.obstacle_influence:
                return True
        if obstacle_points is None or len(obstacle_points) == 0:
            return False
        points = np.ascontiguousarray(obstacle_points, dtype=np.float64)
        return bool(polyline_gap(points, np.array([point], dtype=np.float64)) <= p.scan_clearance)
