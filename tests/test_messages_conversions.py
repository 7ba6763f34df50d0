"""Conversions between the wire and zenav's own types are exact: maps and plans survive
encoding bit for bit, and the wire enums cover the library's codes."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import msgspec
import numpy as np
import numpy.typing as npt
import pytest
from messages_samples import HEADER

from zenav.costmap import Costmap, InflationParams, inflate
from zenav.mapio import load_map
from zenav.messages import (
    Header,
    LaserScan,
    NavOutcome,
    OccupancyGrid,
    PlanResult,
    PlanStatus,
    Pose2D,
    Route,
    decode,
    encode,
)
from zenav.navigation.outcome import Outcome
from zenav.planning import astar
from zenav.planning.global_planner import (
    TRADITIONAL,
    GlobalPlan,
    GlobalPlannerParams,
    plan_path,
)

MAPS = Path(__file__).resolve().parents[1] / "maps"


@pytest.fixture(scope="module")
def office() -> Costmap:
    return inflate(load_map(MAPS / "office.yaml"), InflationParams())


def same_array(a: npt.NDArray[np.generic], b: npt.NDArray[np.generic]) -> bool:
    """Equal to the bit: dtype, shape and bytes."""
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def test_a_map_file_survives_the_wire_exactly(office: Costmap) -> None:
    grid = office.grid
    msg = decode(encode(OccupancyGrid.from_grid(grid, header=HEADER)), OccupancyGrid)
    assert (msg.width, msg.height) == (grid.width, grid.height)
    back = msg.to_grid()
    assert same_array(back.data, grid.data)
    assert back.resolution == grid.resolution and back.origin == grid.origin
    assert back.world_to_cell(12.34, 5.67) == grid.world_to_cell(12.34, 5.67)
    rebuilt = inflate(back, office.params)  # the shared read-only cells serve the costmap
    assert same_array(rebuilt.cost, office.cost)


def test_row_zero_is_the_bottom_row_on_both_sides() -> None:
    cells = np.zeros((3, 4), dtype=np.int8)
    cells[0, 3] = 100  # bottom row, right column: x in [3, 4), y in [0, 1) at resolution 1
    from zenav.grid import OccupancyGrid as Grid

    msg = OccupancyGrid.from_grid(Grid(cells, 1.0), header=HEADER)
    assert msg.data[3] == 100  # row-major from the origin
    assert msg.to_grid().occupied()[msg.to_grid().world_to_cell(3.5, 0.5)]


def assert_same_plan(back: GlobalPlan, plan: GlobalPlan) -> None:
    """Every field the navigator and the summaries read, to the bit."""
    for name in ("key_nodes", "path"):
        assert same_array(getattr(back, name), getattr(plan, name)), name
    assert back.start == plan.start and back.goal == plan.goal
    assert back.min_clearance_m == plan.min_clearance_m
    assert back.route == plan.route and back.status is plan.status and back.ok
    assert back.route is not None and plan.route is not None
    assert back.route.length_m == plan.route.length_m
    expected = dataclasses.replace(plan.grid_plan, cells=np.empty((0, 2), dtype=np.int64))
    for field in dataclasses.fields(expected):
        value, want = getattr(back.grid_plan, field.name), getattr(expected, field.name)
        if isinstance(want, np.ndarray):
            assert same_array(value, want), field.name
        else:
            assert value == want and type(value) is type(want), field.name
    summary, want_summary = back.summary(), plan.summary()
    assert want_summary.pop("cells") == len(plan.grid_plan.cells) and summary.pop("cells") == 0
    assert summary == want_summary


@pytest.mark.parametrize(
    ("start", "goal", "params"),
    [
        ((3.0, 1.2), (38.5, 28.5), None),
        ((3.013, 1.2071), (20.3, 15.55), None),
        ((3.0, 1.2), (38.5, 28.5), TRADITIONAL),
        ((3.0, 1.2), (20.3, 15.0), GlobalPlannerParams(goal_tolerance=1.0)),  # goal moved
    ],
)
def test_a_plan_survives_the_wire_bit_for_bit(
    office: Costmap,
    start: tuple[float, float],
    goal: tuple[float, float],
    params: GlobalPlannerParams | None,
) -> None:
    plan = plan_path(office, start, goal, params)
    assert plan.ok and plan.route is not None
    msg = Route.from_plan(plan, header=HEADER, goal_id="g1", route_id=3, map_id="office")
    back = decode(encode(msg), Route)
    assert back == msg and back.search.cells == len(plan.grid_plan.cells)
    assert_same_plan(back.to_plan(), plan)


def test_a_prepended_plan_keeps_its_extra_first_point(office: Costmap) -> None:
    """The navigator puts the robot's own position in front of a plan from a nearby cell."""
    plan = plan_path(office, (3.0, 1.2), (20.3, 15.55))
    here = np.array([[2.9, 1.15]])
    prepended = dataclasses.replace(
        plan,
        start=(2.9, 1.15),
        key_nodes=np.vstack((here, plan.key_nodes)),
        path=np.vstack((here, plan.path)),
    )
    msg = Route.from_plan(prepended, header=HEADER, goal_id="g1")
    assert_same_plan(decode(encode(msg), Route).to_plan(), prepended)


def test_a_plan_result_carries_success_and_failure(office: Costmap) -> None:
    plan = plan_path(office, (3.0, 1.2), (38.5, 28.5))
    ok = PlanResult.from_plan(plan, header=HEADER, request_id=4, goal_id="g1", route_id=1)
    back = decode(encode(ok), PlanResult)
    assert back.status is PlanStatus.OK and back.route is not None
    assert back.route.goal_id == "g1" and back.route.route_id == 1
    assert_same_plan(back.route.to_plan(), plan)

    failed = plan_path(office, (3.0, 1.2), (-5.0, 1.0))
    assert failed.status is astar.PlanStatus.GOAL_OUTSIDE_MAP
    answer = decode(encode(PlanResult.from_plan(failed, header=HEADER, request_id=5)), PlanResult)
    assert answer.status is PlanStatus.GOAL_OUTSIDE_MAP and answer.route is None
    assert answer.message == failed.grid_plan.message != ""
    with pytest.raises(ValueError, match="only a successful plan is a route"):
        Route.from_plan(failed, header=HEADER, goal_id="g1")


def test_the_wire_enums_cover_the_library_codes() -> None:
    assert {s.value for s in astar.PlanStatus} <= {s.value for s in PlanStatus}
    assert {o.value for o in Outcome} <= {o.value for o in NavOutcome}
    assert {"sensor_timeout", "canceled"} <= {o.value for o in NavOutcome}


def test_a_wire_scan_becomes_the_perception_scan_with_its_mount() -> None:
    from zenav.local.types import Pose2D as RobotPose

    wire = LaserScan.from_ranges(
        np.array([1.0, np.inf, 2.0], dtype=np.float32), header=Header(stamp=1_500_000_000),
        angle_min=-0.5, angle_increment=0.5, range_min=0.1, range_max=10.0,
    )  # fmt: skip
    mounted = msgspec.structs.replace(wire, mount=Pose2D(0.2, 0.0, math.pi))
    scan, turned = wire.to_scan(), mounted.to_scan()
    assert (scan.stamp, scan.mount, turned.mount) == (1.5, (0.0, 0.0, 0.0), (0.2, 0.0, math.pi))
    np.testing.assert_array_equal(scan.ranges, wire.ranges_array())
    ahead = turned.points(RobotPose(0.0, 0.0, 0.0))  # the sensor faces backwards, 0.2 m ahead
    np.testing.assert_allclose(ahead[:, 0], [0.2 - math.cos(0.5), 0.2 - 2 * math.cos(0.5)])
