"""The global-planner service on a building's map (the Nav2 warehouse, 1.7 M cells): it answers a
plan sent right after the map at once, before its 16 landmarks are measured, and with them once
they are; in lockstep it answers ``preparing`` until they are in, as ``zenav sim`` plans with them.

The service runs as a process on a free loopback endpoint; the test's own session listens there,
puts the map on the map key and asks for plans. A plan made with landmarks expands far fewer
nodes than one made without (1464 jump points against 174 on this query), and one made without
is the in-process plan without them, bit for bit: the replies' expansion counts say which ran.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
import zenoh
from helpers.zenoh_net import eventually, zenav_process

from zenav.mapio import load_map
from zenav.messages import Header, PlanRequest, PlanResult, PlanStatus, Pose2D, decode, encode
from zenav.messages.keys import RobotKeys
from zenav.navigation.replanner import MapPlanner
from zenav.services.client import Client
from zenav.services.config import ServicesConfig
from zenav.services.map_server import map_message
from zenav.services.planner_server import BUILDING_LANDMARKS, planning_setup
from zenav.services.transport import ZenohSettings, free_loopback_endpoint, open_session
from zenav.sim.runner import route_costmap

KEYS = RobotKeys()
WAREHOUSE = Path("maps") / "nav2" / "warehouse.yaml"
START_SEARCH_M = 0.5
WAIT_S = 300.0
"""The bound on every wait: the service's start, the landmarks' build on a loaded machine."""


@pytest.fixture(scope="module")
def warehouse(shared_data: Path) -> tuple[bytes, PlanRequest, PlanResult]:
    """The warehouse's map message, a plan request across it (its first free cell to its last)
    and the service's reply made here without landmarks (its default configuration)."""
    grid = load_map(shared_data / WAREHOUSE)
    setup, radius = planning_setup(ServicesConfig(), None)
    costmap = route_costmap(grid, radius, setup.padding)
    free = np.argwhere(costmap.traversable)
    start = grid.cell_to_world(tuple(free[0]))
    goal = grid.cell_to_world(tuple(free[-1]))
    plain = MapPlanner(costmap, setup.planner, landmarks=False)
    assert plain.landmark_count == 16  # landmarks="auto" on 1 M cells and more
    request = PlanRequest(
        header=Header(stamp=0),
        request_id=1,
        start=Pose2D(float(start[0]), float(start[1])),
        goal=(float(goal[0]), float(goal[1])),
        start_search=START_SEARCH_M,
    )
    plan = plain.plan(costmap, start, goal, START_SEARCH_M)
    expected = PlanResult.from_plan(plan, header=Header(stamp=0, frame_id="map"), request_id=1)
    return encode(map_message(grid)), request, expected


@pytest.fixture
def planner_session(request: pytest.FixtureRequest) -> Iterator[tuple[Client, zenoh.Session]]:
    """``zenav run global-planner`` (``--lockstep`` if the test's parameter says so) connected to
    this session's free endpoint, alive: a client and the session."""
    endpoint = free_loopback_endpoint()
    session = open_session(ZenohSettings(connect=[], listen=[endpoint]))
    flags = ["--lockstep"] if request.param == "lockstep" else []
    try:
        with zenav_process(["run", "global-planner", "--connect", endpoint, *flags]) as planner:
            client = Client(session, KEYS.robot)
            assert client.wait_for("global-planner", WAIT_S), planner.output()
            yield client, session
    finally:
        session.close()


def _ask(
    session: zenoh.Session,
    request: PlanRequest,
    again: tuple[PlanStatus, ...] = (PlanStatus.NO_MAP,),
) -> PlanResult:
    """The service's answer to ``request`` (any of the statuses ``again`` asked again)."""
    answers: list[PlanResult] = []

    def answered() -> bool:
        replies = session.get(KEYS.plan, payload=encode(request), timeout=WAIT_S)
        results = [decode(r.ok.payload.to_bytes(), PlanResult) for r in replies if r.ok]
        answers.extend(r for r in results if r.status not in again)
        return bool(answers)

    assert eventually(answered, WAIT_S)
    return answers[0]


def _plan_of(result: PlanResult) -> tuple[bytes, bytes, float, int]:
    """What a reply's plan is, its times left out: the path, the key nodes, cost, expansions."""
    assert result.route is not None, result.message
    route = result.route
    return route.path, route.key_nodes, route.search.cost, route.search.expansions


def _state(client: Client) -> str:
    healths = client.health(KEYS.health("global-planner"), timeout_s=10.0)
    return healths[0].state if healths else "no answer"


def _answer_to_the_map(
    session: zenoh.Session, warehouse: tuple[bytes, PlanRequest, PlanResult]
) -> tuple[PlanResult, PlanResult]:
    """Put the map and ask for the plan at once: the service's first answer, and the plan made
    here without landmarks."""
    grid, request, without = warehouse
    session.put(KEYS.map, grid)
    return _ask(session, request), without


def _assert_with_landmarks(answer: PlanResult, without: PlanResult) -> None:
    """``answer`` was planned with landmarks: far fewer expansions, the same optimal cost."""
    (*_, cost, expansions), (*_, plain_cost, plain_expansions) = _plan_of(answer), _plan_of(without)
    assert expansions < plain_expansions
    assert cost == pytest.approx(plain_cost, abs=1e-9)


@pytest.mark.parametrize("planner_session", ["live"], indirect=True)
def test_a_plan_right_after_the_map_is_answered_before_the_landmarks(
    planner_session: tuple[Client, zenoh.Session],
    warehouse: tuple[bytes, PlanRequest, PlanResult],
) -> None:
    client, session = planner_session
    first, without = _answer_to_the_map(session, warehouse)
    assert _state(client) == BUILDING_LANDMARKS  # still measuring them
    assert _plan_of(first) == _plan_of(without)  # planned without landmarks, exactly
    assert eventually(lambda: _state(client) == "ok", WAIT_S)
    _assert_with_landmarks(_ask(session, warehouse[1]), without)


@pytest.mark.parametrize("planner_session", ["lockstep"], indirect=True)
def test_in_lockstep_a_plan_waits_for_the_landmarks(
    planner_session: tuple[Client, zenoh.Session],
    warehouse: tuple[bytes, PlanRequest, PlanResult],
) -> None:
    """``zenav sim`` plans with the landmarks; a lockstep run's plans must be its own, so until
    they are measured a plan is answered ``preparing`` (asked again), then with them."""
    client, session = planner_session
    first, without = _answer_to_the_map(session, warehouse)
    assert first.status is PlanStatus.PREPARING, first.message
    assert first.route is None
    answer = _ask(session, warehouse[1], again=(PlanStatus.NO_MAP, PlanStatus.PREPARING))
    _assert_with_landmarks(answer, without)
    assert _state(client) == "ok"
