"""A route asked of the planner service (:class:`RemoteTicket`) fed the planner's real replies:
``preparing`` (the planner setting up its map) is no answer yet and starts the wait anew, so a
planner that answers is never timed out however long its setup takes; the answer that follows
is the route's."""

from __future__ import annotations

import time

import numpy as np

from zenav.costmap import inflate
from zenav.grid import OccupancyGrid
from zenav.messages import Header, PlanResult, PlanStatus, encode
from zenav.navigation.replanner import RouteQuery
from zenav.planning.astar import PlanStatus as SearchStatus
from zenav.services.remote_planner import RemoteTicket

TIMEOUT_S = 5.0


def _query() -> RouteQuery:
    costmap = inflate(OccupancyGrid(np.zeros((20, 20), dtype=np.int8), 0.1))
    return RouteQuery(0.0, (0.5, 0.5), (1.5, 1.5), np.empty((0, 2)), costmap, 0.5, costmap)


def _reply(status: PlanStatus, message: str) -> bytes:
    return encode(PlanResult(header=Header(stamp=0), request_id=0, status=status, message=message))


def test_preparing_is_no_answer_and_restarts_the_wait() -> None:
    ticket = RemoteTicket(_query(), TIMEOUT_S)
    time.sleep(0.05)
    before = ticket.remaining_s
    ticket.take(_reply(PlanStatus.PREPARING, "measuring the map's landmarks"))
    assert ticket.result() is None
    assert not ticket.answered
    assert before < ticket.remaining_s <= TIMEOUT_S
    ticket.take(_reply(PlanStatus.GOAL_OCCUPIED, "the goal is in a wall"))
    plan = ticket.result()
    assert plan is not None
    assert plan.grid_plan.status is SearchStatus.GOAL_OCCUPIED
    assert plan.grid_plan.message == "the goal is in a wall"


def test_silence_past_the_wait_is_a_failed_plan_that_says_so() -> None:
    ticket = RemoteTicket(_query(), 0.0)
    plan = ticket.result()
    assert plan is not None
    assert plan.grid_plan.status is SearchStatus.NO_VALID_PATH
    assert "did not answer within 0 s" in plan.grid_plan.message
