"""One valid message of every type, and hypothesis strategies for arbitrary valid values."""

from __future__ import annotations

import itertools
import math

import numpy as np
from hypothesis import strategies as st

from zenav.messages import (
    Arc,
    CancelGoal,
    Clock,
    CmdVel,
    Goal,
    GridSearch,
    GroundTruth,
    Header,
    Health,
    KeyCounters,
    LaserScan,
    Line,
    LoopTiming,
    Message,
    NavigationStatus,
    NavOutcome,
    NavState,
    OccupancyGrid,
    Odometry,
    PlanRequest,
    PlanResult,
    PlanStatus,
    Pose2D,
    Route,
    Step,
    TrackedObstacle,
    TrackedObstacles,
    Twist,
    pack_points,
)

HEADER = Header(stamp=1_500_000_000, frame_id="map", seq=7)


def scan(beams: int = 720) -> LaserScan:
    ranges = np.linspace(0.2, 7.5, beams, dtype=np.float32)
    ranges[::50] = np.inf  # no return
    return LaserScan.from_ranges(
        ranges,
        header=Header(stamp=1_500_000_000, frame_id="base_scan", seq=3),
        angle_min=-math.pi,
        angle_increment=2.0 * math.pi / beams,
        range_min=0.05,
        range_max=8.0,
        scan_time=0.1,
        intensities=np.arange(beams, dtype=np.float32),
    )


def occupancy_grid(width: int = 40, height: int = 30) -> OccupancyGrid:
    rng = np.random.default_rng(0)
    cells = rng.choice(np.array([-1, 0, 0, 0, 50, 100], dtype=np.int8), size=(height, width))
    return OccupancyGrid.from_array(
        cells, header=HEADER, resolution=0.05, origin=Pose2D(-1.0, -2.0, 0.0)
    )


def route(points: int = 300) -> Route:
    """A route of a straight line, a quarter arc and a line, sampled at ``points`` points."""
    path = np.column_stack([np.linspace(0.0, 10.0, points), np.linspace(0.0, 5.0, points)])
    segments = (
        Line((0.0, 0.0), (4.0, 0.0)),
        Arc((4.0, 1.0), 1.0, (4.0, 0.0), (5.0, 1.0), -math.pi / 2, math.pi / 2),
        Line((5.0, 1.0), (5.0, 5.0)),
    )
    return Route(
        header=HEADER,
        goal_id="a3f1",
        route_id=2,
        map_id="office",
        start=(0.0, 0.0),
        goal=(5.0, 5.0),
        key_nodes=pack_points([[0.0, 0.0], [5.0, 0.0], [5.0, 5.0]]),
        path=pack_points(path),
        segments=segments,
        min_clearance_m=0.42,
        search=GridSearch(
            cost=10.2,
            length_m=10.2,
            expansions=1234,
            plan_time_ms=3.5,
            start_cell=(0, 0),
            goal_cell=(100, 100),
            cells=180,
        ),
    )


def samples() -> list[Message]:
    """A valid message of every type published on a key, nested types included."""
    pose, twist = Pose2D(1.0, 2.0, 0.5), Twist(0.4, -0.2)
    return [
        scan(),
        Odometry(header=HEADER, child_frame_id="base_link", pose=pose, twist=twist),
        CmdVel(header=HEADER, twist=twist),
        Clock(stamp=42),
        GroundTruth(header=HEADER, pose=pose, twist=twist, distance_m=3.25),
        Step(
            odometry=Odometry(header=HEADER, child_frame_id="base_link", pose=pose, twist=twist),
            truth=GroundTruth(header=HEADER, pose=pose, twist=twist, distance_m=3.25),
            scan=HEADER.stamp - 50_000_000,
        ),
        occupancy_grid(),
        Goal(header=HEADER, goal_id="a3f1", pose=pose, tolerance=0.25),
        CancelGoal(header=HEADER, goal_id="a3f1"),
        route(),
        PlanRequest(
            header=HEADER,
            request_id=9,
            goal_id="a3f1",
            start=pose,
            goal=(5.0, 5.0),
            tolerance=0.3,
            blockers=pack_points([[1.0, 1.5], [2.0, 2.5]]),
            replan=True,
        ),
        PlanResult(header=HEADER, request_id=9, status=PlanStatus.OK, route=route()),
        PlanResult(
            header=HEADER, request_id=10, status=PlanStatus.NO_VALID_PATH, message="walled in"
        ),
        TrackedObstacles(
            header=HEADER,
            obstacles=(TrackedObstacle(id=1, x=1.0, y=2.0, vx=0.5, vy=0.0, radius=0.3),),
        ),
        NavigationStatus(
            header=HEADER,
            goal_id="a3f1",
            state=NavState.ACTIVE,
            distance_remaining_m=4.5,
            time_s=12.5,
            path_length_m=6.0,
            replans=1,
            route_id=1,
        ),
        NavigationStatus(
            header=HEADER, goal_id="a3f1", state=NavState.FAILED, outcome=NavOutcome.STUCK
        ),
        Health(
            header=HEADER,
            service="planner",
            robot="robot",
            pid=1234,
            zenav_version="0.1.0",
            zenoh_version="1.10.2",
            uptime_s=12.0,
            keys={"zenav/robot/plan": KeyCounters(received=3, rejected=1, last_reject_reason="x")},
            loop=LoopTiming(p50_ms=1.5, p99_ms=4.0, missed_deadlines=2),
        ),
    ]


finite = st.floats(allow_nan=False, allow_infinity=False)
non_negative = st.floats(min_value=0.0, allow_nan=False, allow_infinity=False)
stamps = st.integers(min_value=0, max_value=2**63 - 1)
text = st.text(max_size=20)
headers = st.builds(Header, stamp=stamps, frame_id=text, seq=st.integers(0, 2**32))
poses = st.builds(Pose2D, finite, finite, finite)
twists = st.builds(Twist, finite, finite)
points = st.lists(st.tuples(finite, finite), min_size=2, max_size=50)


@st.composite
def scans(draw: st.DrawFn) -> LaserScan:
    beams = draw(st.integers(1, 1500))
    ranges = draw(
        st.lists(
            st.floats(min_value=0.0, width=32) | st.just(math.inf) | st.just(math.nan),
            min_size=beams,
            max_size=beams,
        )
    )
    range_min = draw(st.floats(0.0, 10.0))
    increment = draw(st.floats(1e-4, 0.1) | st.floats(-0.1, -1e-4))
    return LaserScan.from_ranges(
        ranges,
        header=draw(headers),
        angle_min=draw(st.floats(-math.pi, math.pi)),
        angle_increment=increment,
        range_min=range_min,
        range_max=range_min + draw(st.floats(0.01, 100.0)),
        scan_time=draw(st.floats(0.0, 1.0)),
    )


@st.composite
def grids(draw: st.DrawFn) -> OccupancyGrid:
    width, height = draw(st.integers(1, 30)), draw(st.integers(1, 30))
    values = st.integers(0, 100) | st.just(-1)
    cells = draw(st.lists(values, min_size=width * height, max_size=width * height))
    return OccupancyGrid.from_array(
        np.array(cells, dtype=np.int8).reshape(height, width),
        header=draw(headers),
        resolution=draw(st.floats(1e-3, 10.0)),
        origin=draw(poses),
        map_id=draw(st.none() | text),
    )


@st.composite
def routes(draw: st.DrawFn) -> Route:
    corners = draw(points)
    return Route(
        header=draw(headers),
        goal_id=draw(text),
        route_id=draw(st.integers(0, 2**31)),
        start=corners[0],
        goal=corners[-1],
        key_nodes=pack_points(corners),
        path=pack_points(draw(points)),
        segments=tuple(Line(a, b) for a, b in itertools.pairwise(corners)),
        min_clearance_m=draw(non_negative | st.just(math.inf)),
        search=GridSearch(
            cost=draw(non_negative),
            length_m=draw(non_negative),
            expansions=draw(st.integers(0, 2**40)),
            plan_time_ms=draw(non_negative),
            start_cell=draw(st.tuples(st.integers(-(2**31), 2**31), st.integers(0, 2**31))),
            goal_cell=draw(st.tuples(st.integers(0, 2**31), st.integers(0, 2**31))),
            goal_adjusted=draw(st.booleans()),
            message=draw(text),
            cells=draw(st.integers(0, 2**31)),
        ),
    )


odometries = st.builds(Odometry, header=headers, child_frame_id=text, pose=poses, twist=twists)
cmd_vels = st.builds(CmdVel, header=headers, twist=twists)
obstacles = st.builds(
    TrackedObstacle,
    id=st.integers(0, 2**31),
    x=finite,
    y=finite,
    vx=finite,
    vy=finite,
    radius=non_negative,
)
tracked = st.builds(
    TrackedObstacles, header=headers, obstacles=st.lists(obstacles, max_size=10).map(tuple)
)
