"""Which tracked obstacles are moving: the local planner avoids those as moving obstacles, and their
scan points never block the route.

A track moves when it is faster than ``moving_speed`` now, displaced that fast on average over
``moving_window`` (the centre fitted to a box seen from a moving robot wanders with the part in
view, and its filtered speed with it) and entering space seen free: its returns lie where a scan of
the last ``moving_window`` saw through. A track seen moving stays so, by id, for
``moving_memory`` (an obstacle turning back slows down through 0), and for ``lane_memory`` once
it has walked ``pause_walk`` (a walker that pauses walks on), and carries its
``pace``, the fastest velocity it showed over the ``moving_memory`` up to when it was last seen
moving (a paused walker keeps the pace it walked at), and how far along it the track has been
within the last ``lane_memory``: one pacing a lane turns back where it did before. A track born
within ``rebirth_gap`` of where a moving track lost within ``moving_memory`` would be, keeping
its velocity, is that track again (one hidden behind another, or lost and found by the tracker):
it is moving at once, with the lost one's pace and way. A standing one is a static obstacle: its
scan points stay blockers,
which the route is replanned round; a moving one's (the frame's returns that belong to it) pass.
Parameters: :class:`~zenav.navigation.params.NavigatorParams`.
"""

from __future__ import annotations

import dataclasses
import math
from collections import deque
from collections.abc import Callable

import numpy as np
import numpy.typing as npt

from zenav.local.types import TrackedObstacle
from zenav.navigation.params import NavigatorParams
from zenav.perception.scan_frame import Beams, ScanFrame

FloatArray = npt.NDArray[np.float64]
TRAIL_STEP = 0.2
"""A moving track's way is remembered a place every this long (s)."""
SeeThrough = Callable[[Beams, FloatArray], npt.NDArray[np.bool_]]
"""Which of the points a scan's beams passed beyond (:meth:`ObstacleMemory.seen_through`)."""


class TrackMotion:
    """One run's motion verdicts: the tracks' sightings, the recent scans and who moved when.

    ``resolution`` is the map's cell size (m); ``seen_through`` decides which points a scan saw
    through, as the obstacle memory does.
    """

    def __init__(
        self, params: NavigatorParams, resolution: float, seen_through: SeeThrough
    ) -> None:
        self.params = params
        self._resolution = resolution
        self._seen_through = seen_through
        self._last_fast: dict[int, float] = {}  # track id -> last stamp it was faster than moving
        self._seen: dict[int, deque[tuple[float, float, float]]] = {}  # id -> (stamp, x, y)
        self._paces: dict[int, deque[tuple[float, float, float]]] = {}  # id -> (stamp, vx, vy)
        self._trails: dict[int, deque[tuple[float, float, float]]] = {}  # id -> (stamp, x, y)
        self._sighted: dict[int, tuple[TrackedObstacle, float]] = {}  # moving id -> (it, stamp)
        self._lost: dict[int, tuple[TrackedObstacle, float]] = {}  # as seen last, not seen since
        self._recent_scans: deque[tuple[float, Beams]] = deque()
        self.latest = Beams((0.0, 0.0), np.empty((0, 2)))
        """The latest scan's returns as beams, for the obstacle memory."""

    def record_scan(self, frame: ScanFrame) -> None:
        """Take a new scan: its returns for the obstacle memory, which only a return from beyond
        clears (as Nav2's obstacle layer by default: a beam that met nothing may have grazed past
        a box), and, kept for ``moving_window``, all its beams for the free-space test."""
        scans = self._recent_scans
        self.latest = frame.returns
        if len(frame.points) or len(frame.clear):
            scans.append((frame.stamp, frame.beams))
        while scans and frame.stamp - scans[0][0] > self.params.moving_window:
            scans.popleft()

    def moving(self, frame: ScanFrame) -> tuple[TrackedObstacle, ...]:
        """The moving ones of the frame's tracks: faster than ``moving_speed`` now, displaced
        that fast over ``moving_window`` (:meth:`_displaced`) and entering space seen free
        (:meth:`_entering_free_space`), or, by track id, so a moment ago
        (:meth:`_still_moving`). Call once per frame, after :meth:`record_scan`: each call
        records a sighting of every track."""
        p, last, obstacles, stamp = self.params, self._last_fast, frame.tracks, frame.stamp
        self._rebirths(obstacles, stamp)
        displaced = [self._displaced(o, stamp) for o in obstacles]  # every sighting recorded
        fast = [
            math.hypot(*o.velocity) > p.moving_speed
            and shifted
            and self._entering_free_space(o, stamp, frame.track_points(i))
            for i, (o, shifted) in enumerate(zip(obstacles, displaced, strict=True))
        ]
        for o, now in zip(obstacles, fast, strict=True):
            if now and o.track_id is not None:
                last[o.track_id] = stamp
        for track in [i for i, t in last.items() if stamp - t > p.lane_memory]:
            del last[track]
        live = {o.track_id for o in obstacles}
        for track in [i for i in self._seen if i not in live]:
            del self._seen[track]
        for track in [i for i in self._paces if i not in last]:
            del self._paces[track]
        for track in [i for i in self._trails if i not in live and i not in self._lost]:
            del self._trails[track]
        moving = [
            o for o, now in zip(obstacles, fast, strict=True) if now or self._still_moving(o, stamp)
        ]
        self._sighted = {o.track_id: (o, stamp) for o in moving if o.track_id is not None}
        return tuple(self._paced(o, stamp) for o in moving)

    def _rebirths(self, obstacles: tuple[TrackedObstacle, ...], stamp: float) -> None:
        """Carry a moving track lost within ``moving_memory`` over to a track born within
        ``rebirth_gap`` of where it would be now at its last velocity (the nearest such): its
        last fast stamp, pace and way, so that it is moving, and paced, from its first
        sighting again."""
        live = {o.track_id for o in obstacles}
        self._lost.update((i, seen) for i, seen in self._sighted.items() if i not in live)
        memory = self.params.moving_memory
        for track in [i for i, (_, seen_at) in self._lost.items() if stamp - seen_at > memory]:
            del self._lost[track]
        born = [o for o in obstacles if o.track_id is not None and o.track_id not in self._seen]
        for obstacle in born:
            best, nearest = None, self.params.rebirth_gap
            for track, (sighting, seen_at) in self._lost.items():
                ahead = stamp - seen_at
                x = sighting.position[0] + sighting.velocity[0] * ahead
                y = sighting.position[1] + sighting.velocity[1] * ahead
                gap = math.hypot(obstacle.position[0] - x, obstacle.position[1] - y)
                if gap <= nearest:
                    best, nearest = track, gap
            if best is None or obstacle.track_id is None:
                continue
            del self._lost[best]
            if best in self._last_fast:
                self._last_fast[obstacle.track_id] = self._last_fast[best]
            if best in self._paces:
                self._paces[obstacle.track_id] = self._paces.pop(best)
            if best in self._trails:
                self._trails[obstacle.track_id] = self._trails.pop(best)

    def _still_moving(self, obstacle: TrackedObstacle, stamp: float) -> bool:
        """Whether a track not fast now still counts as moving: it was fast within the last
        ``moving_memory`` (turning back, slowing through 0), or within ``lane_memory`` and has
        walked ``pause_walk`` since (a walker that paused; a box whose fitted centre drifted
        for a moment has not)."""
        track = obstacle.track_id
        last = self._last_fast.get(track) if track is not None else None
        if track is None or last is None:
            return False
        if stamp - last <= self.params.moving_memory:
            return True
        x, y = obstacle.position
        trail = self._trails.get(track, ())
        walked = max((math.hypot(px - x, py - y) for _, px, py in trail), default=0.0)
        return walked >= self.params.pause_walk

    def _paced(self, obstacle: TrackedObstacle, stamp: float) -> TrackedObstacle:
        """``obstacle`` with its ``pace``, the fastest velocity its track showed over the
        ``moving_memory`` seconds up to when it was last faster than ``moving_speed`` (so a
        paused walker keeps the pace it walked at, and the collision guard its restart margin),
        and ``lane_ahead``, how far along the pace the track has been over the last
        ``lane_memory`` (a track without id: its velocity, and 0)."""
        if obstacle.track_id is None:
            return obstacle
        paces = self._paces.setdefault(obstacle.track_id, deque())
        paces.append((stamp, *obstacle.velocity))
        last_fast = self._last_fast.get(obstacle.track_id, stamp)
        while last_fast - paces[0][0] > self.params.moving_memory:
            paces.popleft()
        _, vx, vy = max(paces, key=lambda p: math.hypot(p[1], p[2]))
        trail = self._trails.setdefault(obstacle.track_id, deque())
        x, y = obstacle.position
        if not trail or stamp - trail[-1][0] >= TRAIL_STEP:
            trail.append((stamp, x, y))
        while stamp - trail[0][0] > self.params.lane_memory:
            trail.popleft()
        speed = math.hypot(vx, vy)
        ahead = 0.0
        if speed > 0.0:
            ahead = max(((px - x) * vx + (py - y) * vy) / speed for _, px, py in trail)
        return dataclasses.replace(obstacle, pace=(vx, vy), lane_ahead=max(ahead, 0.0))

    def trail(self, track_id: int | None) -> list[tuple[float, float]]:
        """The places a moving track has been, ``TRAIL_STEP`` apart over the last
        ``lane_memory`` (none for a track without id)."""
        if track_id is None:
            return []
        return [(x, y) for _, x, y in self._trails.get(track_id, ())]

    def trails(
        self, moving: tuple[TrackedObstacle, ...]
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``(starts, ends, reach)`` of the ``moving`` tracks' trails, for the obstacle memory to
        clear: from where each was ``moving_window`` ago (or first seen) to where it is, within
        its radius plus ``block_clearance``."""
        ends = np.array([o.position for o in moving], dtype=np.float64).reshape(-1, 2)
        starts = np.array(
            [
                self._seen[o.track_id][0][1:] if o.track_id in self._seen else o.position
                for o in moving
            ],
            dtype=np.float64,
        ).reshape(-1, 2)
        reach = np.array([o.radius for o in moving]) + self.params.block_clearance
        return starts, ends, reach

    def _entering_free_space(
        self, obstacle: TrackedObstacle, stamp: float, returns: FloatArray
    ) -> bool:
        """Whether ``free_space_share`` (and at least two) of the track's ``returns``, each taken a
        cell deeper toward the track's centre, lie where an earlier scan of the last
        ``moving_window`` saw through (a beam passed beyond): the inside of a moving
        obstacle is space seen free a moment ago, while no beam has passed through a
        standing one, however its fitted centre wanders as the robot moves round it or
        another hides part of it. Without returns (a track coasting out of view) there is no
        evidence: no (one seen moving stays so for ``moving_memory``). A beam sees through
        by returning from beyond, or by meeting nothing within range. One going straight
        away is not seen to move (its face recedes into its own inside): to the route it
        stands, the local planner sees its returns, and the obstacle memory forgets its
        trail as scans see through it."""
        if not len(returns):
            return False
        x, y = obstacle.position
        offset = returns - (x, y)
        distance = np.hypot(offset[:, 0], offset[:, 1])
        depth = np.minimum(self._resolution, 0.5 * distance)[:, None]  # toward the centre
        inside = returns - depth * offset / np.maximum(distance, 1e-9)[:, None]
        free = np.zeros(len(inside), dtype=np.bool_)
        need = max(2, math.ceil(self.params.free_space_share * len(inside)))
        for when, beams in self._recent_scans:  # oldest first: the farthest it has moved
            if when < stamp:
                free |= self._seen_through(beams, inside)
                if free.sum() >= need:
                    return True
        return False

    def _displaced(self, obstacle: TrackedObstacle, stamp: float) -> bool:
        """Whether the track has moved at ``moving_speed`` on average since ``moving_window``
        seconds ago (since it was first seen, while younger; a track without id: yes)."""
        if obstacle.track_id is None:
            return True
        seen = self._seen.setdefault(obstacle.track_id, deque())
        seen.append((stamp, *obstacle.position))
        while len(seen) > 2 and stamp - seen[1][0] >= self.params.moving_window:
            seen.popleft()  # the oldest kept is the newest at least the window old
        t0, x0, y0 = seen[0]
        if stamp <= t0:
            return True  # first seen now: the filtered speed is all there is
        distance = math.hypot(obstacle.position[0] - x0, obstacle.position[1] - y0)
        return distance > self.params.moving_speed * (stamp - t0)
