"""The CLI's side of the wire: send goals and cancels, follow a goal's status, list services.

Everything here waits with a wall-clock bound, so that ``zenav goal --wait`` ends with a typed
reason even when no service answers. A goal lives in local-apf's navigator: when local-apf's
liveliness token goes and comes back, the follower asks its status, and a local-apf that no
longer knows the goal (it was restarted) has lost it, which the follower reports rather than
waiting; a link that was cut and mended finds the goal still driven and follows on.
"""

from __future__ import annotations

import math
import queue
import time
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field

import zenoh

from zenav.messages import (
    CancelGoal,
    GroundTruth,
    Header,
    Health,
    MessageError,
    NavigationStatus,
    Odometry,
    Pose2D,
    Route,
    TrackedObstacles,
    decode,
    encode,
)
from zenav.messages.keys import ANY_HEALTH, RobotKeys
from zenav.services.transport import ZenohSettings, open_session

LOCAL = "local-apf"
"""The service that takes goals (its navigator owns the mission)."""
ALIVE, GONE = "alive", "gone"
"""The follower's inbox keys for local-apf's liveliness token coming back, and going."""
ASK_AGAIN_S = 0.5
"""How soon a follower asks a local-apf that joined and gave no status for it again."""


XY = tuple[float, float]


@dataclass
class Progress:
    """What a goal's follower has seen: the newest status, the distance driven and the trail
    according to the ground truth (simulator) or, without one, the odometry, the goal's routes
    and the obstacles tracked on the way."""

    status: NavigationStatus | None = None
    truth_m: float | None = None
    truth_origin_m: float = 0.0
    """The ground truth's distance when this goal's follower first heard it (it counts from
    the simulator's start, over every goal)."""
    odom_m: float = 0.0
    truth_stamp: int = -1
    truth_trail: list[XY] = field(default_factory=list)
    odom_trail: list[XY] = field(default_factory=list)
    routes: list[Route] = field(default_factory=list)
    tracks: dict[int, list[XY]] = field(default_factory=dict)
    lost: bool = False  # local-apf came back without the goal
    out_of_reach: bool = False  # local-apf's token is gone: stopped, or the link to it cut

    @property
    def path_length_m(self) -> float:
        """The distance driven for this goal."""
        return self.truth_m - self.truth_origin_m if self.truth_m is not None else self.odom_m

    @property
    def trail(self) -> list[XY]:
        return self.truth_trail or self.odom_trail


class Client:
    """Robot ``robot``'s keys seen from a Zenoh ``session``: the CLI's, or a caller's own
    (``owned``: closed with the client)."""

    def __init__(self, session: zenoh.Session, robot: str, *, owned: bool = False) -> None:
        self.keys = RobotKeys(robot)
        self.session = session
        self._owned = owned

    @classmethod
    def connect(cls, settings: ZenohSettings, robot: str) -> Client:
        """A client on a session of its own, opened with ``settings`` (closed with the client)."""
        return cls(open_session(settings), robot, owned=True)

    def close(self) -> None:
        if self._owned:
            self.session.close()

    def __enter__(self) -> Client:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()

    def live_services(self, key: str = ANY_HEALTH) -> list[str]:
        """The health keys of the services alive now (their liveliness tokens)."""
        return sorted(
            str(reply.ok.key_expr)
            for reply in self.session.liveliness().get(key, timeout=1.0)
            if reply.ok is not None
        )

    def discover(
        self, key: str = ANY_HEALTH, timeout_s: float = 3.0, settle_s: float = 0.3
    ) -> list[str]:
        """The live services under ``key`` once this new session has found them: their list
        once it has stopped growing for ``settle_s`` (a fresh session learns its peers over a
        few hundred milliseconds), or whatever is known after ``timeout_s``."""
        deadline = time.monotonic() + timeout_s
        found = self.live_services(key)
        steady_since = time.monotonic()
        while time.monotonic() < deadline:
            time.sleep(0.1)
            now = self.live_services(key)
            if now != found:
                found, steady_since = now, time.monotonic()
            elif found and time.monotonic() - steady_since >= settle_s:
                break
        return found

    def wait_for(self, service: str, timeout_s: float) -> bool:
        """Whether ``service`` of this robot is alive within ``timeout_s``."""
        key = self.keys.health(service)
        deadline = time.monotonic() + timeout_s
        while True:
            if self.live_services(key):
                return True
            if time.monotonic() >= deadline:
                return False
            time.sleep(0.1)

    def health(self, key: str = ANY_HEALTH, timeout_s: float = 2.0) -> list[Health]:
        """Every live service's health, asked for directly."""
        found: list[Health] = []
        replies = self.session.get(
            key, timeout=timeout_s, consolidation=zenoh.ConsolidationMode.NONE
        )
        for reply in replies:
            if reply.ok is None:
                continue
            try:
                found.append(decode(reply.ok.payload.to_bytes(), Health))
            except MessageError:
                continue
        return sorted(found, key=lambda h: (h.robot, h.service))

    def status(self, timeout_s: float = 2.0) -> NavigationStatus | None:
        """The navigator's current status, asked for directly (None: no answer)."""
        for reply in self.session.get(self.keys.status, timeout=timeout_s):
            if reply.ok is not None:
                try:
                    return decode(reply.ok.payload.to_bytes(), NavigationStatus)
                except MessageError:
                    return None
        return None

    def cancel(self, goal_id: str = "") -> None:
        self.session.put(
            self.keys.cancel, encode(CancelGoal(header=Header(stamp=0), goal_id=goal_id))
        )

    def send_goal(self, goal: Pose2D, tolerance: float) -> str:
        """Put a goal; its id."""
        from zenav.messages import Goal

        goal_id = uuid.uuid4().hex
        message = Goal(header=Header(stamp=0), goal_id=goal_id, pose=goal, tolerance=tolerance)
        self.session.put(self.keys.goal, encode(message))
        return goal_id

    def follow(
        self,
        start: Callable[[], str],
        on_progress: Callable[[Progress], None],
        timeout_s: float,
    ) -> Progress:
        """Subscribe to status, truth and odometry, then ``start()`` (which sends the goal and
        returns its id), and follow that goal until a terminal status or ``timeout_s``.

        When local-apf joins again (restarted, or its link back after a cut), its status is
        asked for, every ``ASK_AGAIN_S`` until it answers: another goal's means it lost this
        one; this goal's counts as if published, so an end reached while the link was down
        still ends the wait."""
        inbox: queue.SimpleQueue[tuple[str, bytes]] = queue.SimpleQueue()

        def queue_on(key: str) -> Callable[[zenoh.Sample], None]:
            return lambda sample: inbox.put((key, sample.payload.to_bytes()))

        def on_token(sample: zenoh.Sample) -> None:
            inbox.put((ALIVE if sample.kind == zenoh.SampleKind.PUT else GONE, b""))

        keys = self.keys
        subscribers = [
            self.session.declare_subscriber(key, queue_on(key))
            for key in (keys.status, keys.truth, keys.odom, keys.route, keys.obstacles)
        ]
        subscribers.append(
            self.session.liveliness().declare_subscriber(keys.health(LOCAL), on_token)
        )
        progress = Progress()
        try:
            goal_id = start()
            deadline = time.monotonic() + timeout_s
            again: float | None = None  # when to ask a local-apf that joined for its status again
            while time.monotonic() < deadline:
                try:
                    key, payload = inbox.get(timeout=0.1)
                except queue.Empty:
                    if again is not None and time.monotonic() >= again:
                        again = None
                        inbox.put((ALIVE, b""))
                    continue
                if key == GONE:  # the robot drives its route alone meanwhile; the wait goes on
                    progress.out_of_reach = True
                    on_progress(progress)
                    continue
                if key == ALIVE:  # local-apf (re)joined: restarted, or its link came back
                    progress.out_of_reach = False
                    status = self.status()
                    if status is None:  # just joined: the answer may find no route back yet
                        again = time.monotonic() + ASK_AGAIN_S
                        continue
                    if status.goal_id != goal_id:
                        progress.lost = True
                        return progress
                    key, payload = keys.status, encode(status)  # its end may have been missed
                if self._update(progress, key, payload, goal_id):
                    on_progress(progress)
                    status = progress.status
                    if status is not None and status.state.terminal:
                        self._settle(progress, inbox)
                        return progress
        finally:
            for subscriber in subscribers:
                subscriber.undeclare()
        return progress

    def _update(self, progress: Progress, key: str, payload: bytes, goal_id: str) -> bool:
        """Fold one message into ``progress``; whether it was this goal's new status."""
        try:
            if key == self.keys.status:
                status = decode(payload, NavigationStatus)
                if status.goal_id != goal_id:
                    return False
                progress.status = status
                return True
            if key == self.keys.truth:
                truth = decode(payload, GroundTruth)
                if truth.header.stamp > progress.truth_stamp:
                    if progress.truth_m is None:
                        progress.truth_origin_m = truth.distance_m
                    progress.truth_m, progress.truth_stamp = truth.distance_m, truth.header.stamp
                    progress.truth_trail.append((truth.pose.x, truth.pose.y))
            elif key == self.keys.route:
                route = decode(payload, Route)
                if route.goal_id == goal_id:
                    progress.routes.append(route)
            elif key == self.keys.obstacles:
                for seen in decode(payload, TrackedObstacles).obstacles:
                    progress.tracks.setdefault(seen.id, []).append((seen.x, seen.y))
            else:
                odom = decode(payload, Odometry)
                if progress.odom_trail:
                    x, y = progress.odom_trail[-1]
                    progress.odom_m += math.hypot(odom.pose.x - x, odom.pose.y - y)
                progress.odom_trail.append((odom.pose.x, odom.pose.y))
        except MessageError:
            pass
        return False

    def _settle(self, progress: Progress, inbox: queue.SimpleQueue[tuple[str, bytes]]) -> None:
        """After the terminal status, wait briefly for the ground truth of its instant (another
        publisher's, so it may arrive just after)."""
        assert progress.status is not None
        end = progress.status.header.stamp
        deadline = time.monotonic() + 0.5
        while progress.truth_stamp < end and progress.truth_m is not None:
            remaining = deadline - time.monotonic()
            if remaining <= 0.0:
                return
            try:
                key, payload = inbox.get(timeout=remaining)
            except queue.Empty:
                return
            if key == self.keys.truth:
                self._update(progress, key, payload, "")
