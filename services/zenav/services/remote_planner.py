"""The navigator's route planner over Zenoh: each route it asks for is a query to the planner.

A :class:`RemotePlanner` is the :class:`~zenav.navigation.replanner.RoutePlanner` the local-apf
service hands its navigator. Each :class:`~zenav.navigation.replanner.RouteQuery` becomes a
:class:`~zenav.messages.PlanRequest` (the blockers packed, the costmap left behind: the planner
rebuilds it from the same map), and the :class:`~zenav.messages.PlanResult` becomes the very
:class:`~zenav.planning.global_planner.GlobalPlan` an in-process planner would have made. In
lockstep the request waits for its answer, so the run is the simulator's; live, it does not, and
the navigator drives on meanwhile. A query that ends with no reply at all (the planner not yet
reachable, or restarting) or with ``no_map`` (the planner still waiting for the map service) is
asked again every ``RETRY_S``; no answer within ``timeout_s`` is a failed plan that says so. A
``preparing`` answer (the planner setting up its map) is asked again too, and starts the
``timeout_s`` anew: a planner that answers is alive, however long its setup takes.
"""

from __future__ import annotations

import itertools
import threading
import time
from collections.abc import Callable

import numpy as np
import zenoh

from zenav.messages import (
    Header,
    MessageError,
    PlanRequest,
    PlanResult,
    PlanStatus,
    Pose2D,
    decode,
    encode,
    pack_points,
    to_nanoseconds,
)
from zenav.navigation.replanner import RouteQuery
from zenav.planning.astar import GridPlan
from zenav.planning.astar import PlanStatus as SearchStatus
from zenav.planning.global_planner import GlobalPlan

_EMPTY = np.empty((0, 2))
RETRY_S = 0.05
"""Wall time between the queries of a request no planner has answered yet."""
DEADLINE_SLACK_S = 0.05
"""An error reply this close to a request's deadline is the query's own timeout."""


def failed_plan(query: RouteQuery, status: PlanStatus, message: str) -> GlobalPlan:
    """A plan that did not come, or came back failed: its status (the search's own where it has
    one, else ``no_valid_path``) and the reason."""
    known = {s.value for s in SearchStatus}
    search = SearchStatus(status.value) if status.value in known else SearchStatus.NO_VALID_PATH
    reason = message if status.value in known else f"{status.value}: {message}"
    grid_plan = GridPlan(
        status=search,
        cells=np.empty((0, 2), dtype=np.int64),
        cost=0.0,
        length_m=0.0,
        expansions=0,
        plan_time_ms=0.0,
        start=(0, 0),
        goal=(0, 0),
        message=reason,
    )
    return GlobalPlan(grid_plan, query.start, query.goal, _EMPTY, None, _EMPTY, 0.0)


class RemoteTicket:
    """A route asked of the planner service; :meth:`result` once it has come (or timed out)."""

    def __init__(self, query: RouteQuery, timeout_s: float) -> None:
        self.query = query
        self._deadline = time.monotonic() + timeout_s
        self._timeout_s = timeout_s
        self._plan: GlobalPlan | None = None
        self._no_map = False  # the planner answered that it has no map yet
        self._lock = threading.Lock()

    def take(self, payload: bytes) -> None:
        """The planner's reply (on a Zenoh thread, or the caller's)."""
        try:
            result = decode(payload, PlanResult)
        except MessageError as error:
            plan = failed_plan(self.query, PlanStatus.INVALID_REQUEST, error.reason)
        else:
            if result.status is PlanStatus.PREPARING:
                self._deadline = time.monotonic() + self._timeout_s  # alive: wait on, ask again
                return
            if result.status is PlanStatus.NO_MAP and self.remaining_s > DEADLINE_SLACK_S:
                self._no_map = True  # the planner is still starting: ask again
                return
            if result.route is not None:
                plan = result.route.to_plan()
            else:
                plan = failed_plan(self.query, result.status, result.message)
        with self._lock:
            if self._plan is None:
                self._plan = plan

    @property
    def answered(self) -> bool:
        with self._lock:
            return self._plan is not None

    @property
    def remaining_s(self) -> float:
        return self._deadline - time.monotonic()

    def refuse(self, reason: str) -> None:
        """An error reply: the request itself was refused. Zenoh's own error at the query's
        deadline is no refusal but the planner's silence, which :meth:`result` reports."""
        if self.remaining_s <= DEADLINE_SLACK_S:
            return
        with self._lock:
            if self._plan is None:
                self._plan = failed_plan(self.query, PlanStatus.INVALID_REQUEST, reason)

    def result(self) -> GlobalPlan | None:
        with self._lock:
            if self._plan is None and time.monotonic() >= self._deadline:
                said = "had no map" if self._no_map else "did not answer"
                message = f"the global planner {said} within {self._timeout_s:g} s"
                status = PlanStatus.NO_MAP if self._no_map else PlanStatus.NO_VALID_PATH
                self._plan = failed_plan(self.query, status, message)
            return self._plan


class RemotePlanner:
    """Routes from the planner service on ``key``; ``wait`` for each answer (lockstep) or not.

    ``goal_id`` names the goal each request is for (copied into its route)."""

    def __init__(
        self,
        session: zenoh.Session,
        key: str,
        *,
        wait: bool,
        timeout_s: float,
        goal_id: Callable[[], str] = str,
    ) -> None:
        self.session = session
        self.key = key
        self.wait = wait
        self.timeout_s = timeout_s
        self.goal_id = goal_id
        self._ids = itertools.count()

    def request(self, query: RouteQuery) -> RemoteTicket:
        message = PlanRequest(
            header=Header(stamp=to_nanoseconds(query.stamp), frame_id="map"),
            request_id=next(self._ids),
            goal_id=self.goal_id(),
            start=Pose2D(query.start[0], query.start[1]),
            goal=query.goal,
            blockers=pack_points(query.blockers),
            replan=len(query.blockers) > 0,
            start_search=query.start_search,
        )
        ticket = RemoteTicket(query, self.timeout_s)

        def on_reply(reply: zenoh.Reply) -> None:
            if reply.ok is not None:
                ticket.take(reply.ok.payload.to_bytes())
            elif reply.err is not None:
                ticket.refuse(reply.err.payload.to_bytes().decode(errors="replace"))

        payload = encode(message)
        if self.wait:
            while not ticket.answered and ticket.remaining_s > 0.0:
                budget = ticket.remaining_s
                for reply in self.session.get(self.key, payload=payload, timeout=budget):
                    on_reply(reply)
                if not ticket.answered:
                    time.sleep(RETRY_S)
            return ticket

        def ask() -> None:
            if not ticket.answered and ticket.remaining_s > 0.0:
                handler = zenoh.handlers.Callback(on_reply, retry)
                self.session.get(self.key, handler, payload=payload, timeout=ticket.remaining_s)

        def retry() -> None:  # the query has ended: ask again if nothing came
            if not ticket.answered:
                threading.Timer(RETRY_S, ask).start()

        ask()
        return ticket
