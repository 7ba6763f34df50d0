"""Lanes that walkers pace (zenav.navigation.lanes) and the replan that goes round them: a route
that crosses a lane is replaced by one round it when the detour costs less than ``lane_cost`` per
lane crossed, and kept when it costs more or when no way round exists."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
import pytest
from helpers.worlds import walled_room

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.local.types import TrackedObstacle
from zenav.navigation import InProcessPlanner, NavigatorParams
from zenav.navigation.lanes import CROSS_STEP, Lane, lane_points, lanes_crossed, walked_lane
from zenav.navigation.outcome import Event
from zenav.navigation.replanner import Replanner
from zenav.navigation.route import RouteFollower
from zenav.planning.geometry import polyline_gap

RES = 0.05
START, GOAL = (5.0, 1.0), (5.0, 9.0)
LANE = Lane((1.0, 5.0), (6.5, 5.0), 0.3)  # across the straight route, open at its east end


def room(wall_to_wall: bool = False) -> Costmap:
    """A 10 m room; with ``wall_to_wall``, a wall at y = 5 that leaves only a gap at x 1-2 m."""
    data = walled_room(10.0, 10.0, RES)
    if wall_to_wall:
        data[100, 40:] = OCCUPIED
    params = InflationParams(robot_radius=0.22, inflation_radius=0.32)
    return inflate(OccupancyGrid(data, RES), params)


def walker(position: tuple[float, float]) -> TrackedObstacle:
    return TrackedObstacle(position, (0.4, 0.0), 0.3, track_id=3, pace=(0.4, 0.0))


@pytest.mark.parametrize(
    ("xs", "paced"),
    [
        ([3.0, 4.0, 5.0, 6.0], False),  # walking on
        ([4.0, 6.0, 5.0, 3.0], False),  # turned at one end: the other is not known
        ([3.0, 6.0, 5.0, 2.0, 3.0], True),  # turned at both
        ([3.0, 6.0, 5.9, 6.0, 5.8, 2.0, 4.0], True),  # a jitter is no turn
        ([2.0, 6.0, 5.9, 6.0, 5.8, 6.0, 5.9], False),
    ],
)
def test_a_walker_paces_a_lane_once_its_trail_has_turned_back_at_both_ends(
    xs: list[float], paced: bool
) -> None:
    trail = [(x, 5.0 + 0.01 * (-1) ** k) for k, x in enumerate(xs[:-1])]
    lane = walked_lane(walker((xs[-1], 5.0)), trail, turn=0.3)
    assert lane is not None and lane.radius == 0.3 and lane.paced is paced
    assert lane.start == pytest.approx((min(xs), 5.0)) and lane.end == pytest.approx((max(xs), 5.0))
    standing = TrackedObstacle((1.0, 1.0), (0.0, 0.0), 0.3, track_id=4)
    assert walked_lane(standing, trail, turn=0.3) is None


def test_a_lanes_points_fill_its_band_and_no_more() -> None:
    points = lane_points([LANE], RES)
    stretch = np.array([LANE.start, LANE.end])
    assert polyline_gap(points, stretch) == 0.0
    inside = np.array([(3.0, 5.25), (0.75, 4.8), (6.75, 5.2)])
    gaps = np.min(np.hypot(*(inside[:, None, :] - points[None]).transpose(2, 0, 1)), axis=1)
    assert np.all(gaps <= RES)  # the band is filled, to its ends and beyond by the radius
    assert points[:, 1].min() >= 5.0 - 0.3 - 1e-9 and points[:, 1].max() <= 5.0 + 0.3 + 1e-9
    assert points[:, 0].min() >= 0.7 - 1e-9 and points[:, 0].max() <= 6.8 + 1e-9
    assert lane_points([], RES).shape == (0, 2)
    longer = lane_points([LANE], RES, beyond=0.5)  # past the ends, not beside them
    assert longer[:, 0].min() == pytest.approx(0.2) and longer[:, 0].max() >= 7.3 - 1e-9
    assert longer[:, 1].max() <= 5.0 + 0.3 + 1e-9


def test_a_path_crosses_the_lanes_whose_band_it_enters() -> None:
    across = np.array([START, GOAL])
    beyond = np.array([(7.1, 1.0), (7.1, 9.0)])  # 0.6 m beyond the lane's end: clear
    graze = np.array([(6.9, 1.0), (6.9, 9.0)])  # within the walker and the robot of it
    other = Lane((8.0, 2.0), (8.0, 3.0), 0.3)
    assert lanes_crossed(across, [LANE, other], clearance=0.22) == 1
    assert lanes_crossed(beyond, [LANE], clearance=0.22) == 0
    assert lanes_crossed(graze, [LANE], clearance=0.22) == 1
    assert lanes_crossed(np.empty((0, 2)), [LANE], clearance=0.22) == 0
    assert lanes_crossed(across, [LANE._replace(paced=False)], clearance=0.22) == 0
    along = np.array([(0.5, 5.1), (7.0, 5.1)])  # down the lane, as a walker met head-on
    assert lanes_crossed(along, [LANE], clearance=0.22) == 0


def replan_across(
    costmap: Costmap,
    lane_cost: float | None,
    lanes: tuple[Lane, ...] = (LANE,),
    *,
    abandon: bool = False,
    round_only: bool = False,
) -> tuple[Event, npt.NDArray[np.float64]]:
    """Follow the first route from START to GOAL, replan at once with ``lanes`` known, and return
    what came of it and the route followed after it."""
    params = NavigatorParams(lane_cost=lane_cost, replan_min_interval_s=0.0)
    replanner = Replanner(InProcessPlanner(), costmap, GOAL, params, stamp=0.0)
    replanner.request(0.0, costmap, START, np.empty((0, 2)))
    first = replanner.first()
    assert first is not None
    route = RouteFollower(first, costmap, params, 0.22)
    none = np.empty((0, 2))
    replanner.replan(1.0, START, none, abandon=abandon, lanes=lanes, round_only=round_only)
    came = replanner.collect(START, route)
    assert came is not None
    path = came.plan.path if came.plan is not None else first.path
    return came.event, path


def test_a_replan_goes_round_a_lane_when_the_detour_costs_less_than_crossing_it() -> None:
    costmap = room()
    event, path = replan_across(costmap, lane_cost=4.0)
    assert event is Event.REPLAN  # the lane closes the current route: it is replaced
    assert lanes_crossed(path, [LANE], clearance=0.22) == 0
    assert path[:, 0].max() > LANE.end[0] + LANE.radius  # round its open end


@pytest.mark.parametrize("lane_cost", [None, 0.5])
def test_a_replan_crosses_a_lane_that_costs_more_to_go_round(lane_cost: float | None) -> None:
    event, path = replan_across(room(), lane_cost=lane_cost)
    assert event is Event.REPLAN_REJECTED  # the straight route stays
    assert lanes_crossed(path, [LANE], clearance=0.22) == 1


def test_a_replan_crosses_a_lane_it_cannot_go_round() -> None:
    # The wall closes the room at y = 5 but for x 1-2 m, and the lane runs along the gap.
    costmap = room(wall_to_wall=True)
    gap_lane = Lane((0.5, 5.0), (3.0, 5.0), 0.3)
    event, path = replan_across(costmap, lane_cost=100.0, lanes=(gap_lane,))
    assert event is Event.REPLAN_REJECTED
    assert lanes_crossed(path, [gap_lane], clearance=0.22) == 1


def test_a_replan_for_lanes_alone_replaces_the_route_only_by_one_round_them() -> None:
    # Asked because the route crosses a lane, a replan that would cross it anyway changes
    # nothing, even where the current route is to be abandoned; one round it does.
    event, _ = replan_across(room(), lane_cost=0.5, abandon=True, round_only=True)
    assert event is Event.REPLAN_REJECTED
    event, path = replan_across(room(), lane_cost=4.0, abandon=True, round_only=True)
    assert event is Event.REPLAN and lanes_crossed(path, [LANE], clearance=0.22) == 0


def test_a_route_round_a_lane_keeps_off_a_stretch_another_walker_walked() -> None:
    # Round the paced lane's open east end lies a stretch another walker has walked (not yet
    # seen to turn at both ends): no way round, so the route crosses the lane.
    walked = Lane((6.6, 5.0), (9.5, 5.0), 0.3, paced=False)
    event, path = replan_across(room(), lane_cost=100.0, lanes=(LANE, walked))
    assert event is Event.REPLAN_REJECTED
    assert lanes_crossed(path, [LANE], clearance=0.22) == 1


def _crossed_by_sampling(path: np.ndarray, lanes: list[Lane], clearance: float) -> int:
    """lanes_crossed's rule on the whole route sampled CROSS_STEP apart, in plain numpy."""
    step = np.diff(path, axis=0)
    counts = np.maximum(1, np.ceil(np.hypot(*step.T) / CROSS_STEP)).astype(int)
    points = [path[:1]] + [p + np.arange(1, n + 1)[:, None] / n * s
                           for p, s, n in zip(path[:-1], step, counts, strict=True)]  # fmt: skip
    samples = np.vstack(points)
    count = 0
    for lane in (lane for lane in lanes if lane.paced):
        a, b = np.asarray(lane.start), np.asarray(lane.end)
        length = float(np.hypot(*(b - a)))
        u = (b - a) / length if length > 0.0 else np.array([1.0, 0.0])
        along, across = (samples - a) @ u, (samples - a) @ np.array([-u[1], u[0]])
        inside = np.hypot(along - np.clip(along, 0.0, length), across) < lane.radius + clearance
        count += bool(inside.any()) and np.ptp(along[inside]) <= np.ptp(across[inside])
    return count


def test_the_crossing_check_agrees_with_sampling_the_whole_route() -> None:
    rng = np.random.default_rng(7)
    for _ in range(2000):
        scale = rng.choice([0.1, 2.0, 20.0])  # short wiggles to long corridors
        path = np.cumsum(rng.normal(0.0, scale, (int(rng.integers(1, 12)), 2)), axis=0)
        lanes = [Lane(tuple(rng.uniform(-5, 5, 2)), tuple(rng.uniform(-5, 5, 2)),
                      float(rng.uniform(0.1, 0.4)), bool(rng.random() < 0.8))
                 for _ in range(int(rng.integers(1, 4)))]  # fmt: skip
        assert lanes_crossed(path, lanes, 0.22) == _crossed_by_sampling(path, lanes, 0.22)
