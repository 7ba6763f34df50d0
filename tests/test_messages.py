"""Every message type: exact round trips, numpy accessors, and each rejection with its reason."""

from __future__ import annotations

import math
from typing import Any

import msgspec
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from messages_samples import (
    HEADER,
    cmd_vels,
    grids,
    occupancy_grid,
    odometries,
    route,
    routes,
    samples,
    scan,
    scans,
    tracked,
)

from zenav.messages import (
    LaserScan,
    Message,
    MessageError,
    NavigationStatus,
    NavOutcome,
    NavState,
    OccupancyGrid,
    PlanResult,
    PlanStatus,
    Pose2D,
    decode,
    encode,
    pack_points,
)


def reencoded(msg: Message, **changes: Any) -> bytes:
    """``msg`` encoded with some fields replaced on the wire (bypassing construction checks)."""
    fields = msgspec.msgpack.decode(encode(msg))
    for path, value in changes.items():
        node = fields
        *parents, leaf = path.split("__")
        for parent in parents:
            node = node[parent]
        node[leaf] = value
    return msgspec.msgpack.encode(fields)


def rejected(data: bytes, cls: type[Message]) -> str:
    with pytest.raises(MessageError) as info:
        decode(data, cls)
    assert info.value.type_name == cls.__name__
    return info.value.reason


@pytest.mark.parametrize("msg", samples(), ids=lambda m: type(m).__name__)
def test_every_type_round_trips_exactly(msg: Message) -> None:
    data = encode(msg)
    back = decode(data, type(msg))
    assert back == msg
    assert encode(back) == data


@given(st.one_of(scans(), grids(), routes(), odometries, cmd_vels, tracked))
def test_arbitrary_valid_values_round_trip(msg: Message) -> None:
    assert decode(encode(msg), type(msg)) == msg


# ---------------------------------------------------------------------------- LaserScan


def test_scan_accessors_are_zero_copy_float32_views() -> None:
    msg = scan(720)
    ranges = msg.ranges_array()
    assert ranges.dtype == np.float32 and ranges.shape == (720,)
    assert not ranges.flags.writeable and not ranges.flags.owndata
    assert msg.intensities_array()[5] == 5.0
    assert msg.beams == 720
    angles = msg.angles()
    assert angles[0] == -math.pi and angles[-1] == pytest.approx(msg.angle_max)


def test_scan_from_ranges_sets_angle_max_from_the_beam_count() -> None:
    msg = LaserScan.from_ranges(
        [1.0, 2.0, 3.0],
        header=HEADER,
        angle_min=-0.5,
        angle_increment=0.5,
        range_min=0.0,
        range_max=5.0,
    )
    assert msg.angle_max == 0.5 and msg.intensities == b""
    assert msg.ranges == np.array([1, 2, 3], dtype="<f4").tobytes()


def test_scan_beam_count_tolerates_float32_angles_only() -> None:
    base = scan(720)
    as_float32 = {f: float(np.float32(getattr(base, f))) for f in ("angle_min", "angle_max")}
    as_float32["angle_increment"] = float(np.float32(base.angle_increment))
    assert decode(reencoded(base, **as_float32), LaserScan).beams == 720
    one_short = reencoded(base, angle_max=base.angle_max - base.angle_increment)
    assert "ranges holds 720 beams" in rejected(one_short, LaserScan)


@pytest.mark.parametrize(
    ("changes", "reason"),
    [
        ({"angle_min": math.nan}, "angle_min must be finite"),
        ({"angle_max": math.inf}, "angle_max must be finite"),
        ({"angle_increment": 0.0}, "angle_increment must not be 0"),
        ({"range_min": -0.1}, "Expected `float` >= 0.0 - at `$.range_min`"),
        ({"range_max": 0.01}, "range_max (0.01) must be > range_min (0.05)"),
        ({"range_max": math.inf}, "range_max must be finite"),
        ({"scan_time": math.nan}, "Expected `float` >= 0.0 - at `$.scan_time`"),
        ({"ranges": b"\x00\x00\x80"}, "ranges must be packed float32: 3 bytes"),
        ({"ranges": b""}, "ranges holds 0 beams"),
        ({"intensities": b"\x00" * 8}, "intensities must be empty or one float32 per beam"),
    ],
)
def test_scan_rejections(changes: dict[str, Any], reason: str) -> None:
    assert reason in rejected(reencoded(scan(720), **changes), LaserScan)


def test_scan_allows_inf_nan_and_negative_zero_but_no_negative_range() -> None:
    ranges = np.full(720, 1.0, dtype=np.float32)
    ranges[[1, 2, 3, 4]] = [np.inf, np.nan, -0.0, -np.nan]
    data = reencoded(scan(720), ranges=ranges.tobytes())
    assert np.array_equal(decode(data, LaserScan).ranges_array(), ranges, equal_nan=True)
    for bad in (-1e-3, -np.inf):
        ranges[700] = bad
        reason = rejected(reencoded(scan(720), ranges=ranges.tobytes()), LaserScan)
        assert f"ranges must not be negative: beam 700 is {np.float32(bad)}" in reason


# ---------------------------------------------------------------------------- OccupancyGrid


def test_grid_accessor_is_a_row_major_view() -> None:
    msg = occupancy_grid(width=40, height=30)
    cells = msg.data_array()
    assert cells.shape == (30, 40) and cells.dtype == np.int8 and not cells.flags.writeable
    assert cells.tobytes() == msg.data
    assert len(msg.map_id) == 16


def test_grid_map_id_follows_the_content() -> None:
    a, b = occupancy_grid(), occupancy_grid()
    assert a.map_id == b.map_id
    cells = a.data_array().copy()
    cells[0, 0] = 100 if cells[0, 0] != 100 else 0
    moved = OccupancyGrid.from_array(cells, header=HEADER, resolution=0.05, origin=a.origin)
    assert moved.map_id != a.map_id
    shifted = OccupancyGrid.from_array(
        a.data_array(), header=HEADER, resolution=0.05, origin=Pose2D(0.0, 0.0)
    )
    assert shifted.map_id != a.map_id


@pytest.mark.parametrize(
    ("changes", "reason"),
    [
        ({"resolution": 0.0}, "Expected `float` > 0.0 - at `$.resolution`"),
        ({"resolution": math.inf}, "resolution must be finite"),
        ({"width": 0}, "Expected `int` >= 1 - at `$.width`"),
        ({"data": b"\x00" * 10}, "data holds 10 cells but width * height is 40 * 30"),
        ({"data": b"\x00" * 1199 + b"\x65"}, "cell values must be -1 (unknown) or 0..100, got 101"),
        ({"data": b"\xfe" + b"\x00" * 1199}, "cell values must be -1 (unknown) or 0..100, got -2"),
        ({"origin__x": math.nan}, "x must be finite, got nan - at `$.origin`"),
    ],
)
def test_grid_rejections(changes: dict[str, Any], reason: str) -> None:
    assert reason in rejected(reencoded(occupancy_grid(), **changes), OccupancyGrid)


# ---------------------------------------------------------------------------- Route and plans


def test_route_accessors_and_length() -> None:
    msg = route(300)
    path = msg.path_array()
    assert path.shape == (300, 2) and path.dtype == np.float64 and not path.flags.writeable
    assert msg.key_nodes_array().tolist() == [[0.0, 0.0], [5.0, 0.0], [5.0, 5.0]]
    assert msg.length_m == pytest.approx(4.0 + math.pi / 2 + 4.0)


@pytest.mark.parametrize(
    ("changes", "reason"),
    [
        ({"key_nodes": b"\x00" * 24}, "key_nodes must be packed float64 (x, y) pairs: 24 bytes"),
        ({"path": b"\x00" * 16}, "path must hold at least 2 points, got 1"),
        ({"path": np.array([[0, 0], [np.nan, 1]]).tobytes()}, "path must be finite"),
        ({"segments": []}, "segments must not be empty"),
        ({"start": [0.0, math.inf]}, "start must be finite"),
        ({"min_clearance_m": -1.0}, "Expected `float` >= 0.0 - at `$.min_clearance_m`"),
        ({"search__cost": math.inf}, "cost must be finite, got inf - at `$.search`"),
        ({"search__start_cell": [1]}, "Expected `array` of length 2, got 1"),
    ],
)
def test_route_rejections(changes: dict[str, Any], reason: str) -> None:
    assert reason in rejected(reencoded(route(), **changes), type(route()))


def test_route_segments_must_chain_exactly() -> None:
    fields = msgspec.msgpack.decode(encode(route()))
    fields["segments"][2]["start"] = [5.0, 1.0 + 1e-12]
    reason = rejected(msgspec.msgpack.encode(fields), type(route()))
    assert "segment 2 starts at (5.0, 1.000000000001), not where segment 1 ends" in reason
    fields["segments"][1]["type"] = "spline"
    assert "Invalid value 'spline' - at `$.segments[1].type`" in rejected(
        msgspec.msgpack.encode(fields), type(route())
    )
    fields["segments"][1] = {"type": "arc", "center": [4.0, 1.0], "radius": -1.0}
    assert "Expected `float` > 0.0" in rejected(msgspec.msgpack.encode(fields), type(route()))


def test_plan_result_has_a_route_exactly_when_ok() -> None:
    ok = PlanResult(header=HEADER, request_id=1, status=PlanStatus.OK, route=route())
    reason = rejected(reencoded(ok, route=None), PlanResult)
    assert "status ok must come with a route exactly when it is ok" in reason
    reason = rejected(reencoded(ok, status="no_valid_path"), PlanResult)
    assert "status no_valid_path must come with a route" in reason
    assert "Invalid enum value 'lost'" in rejected(reencoded(ok, status="lost"), PlanResult)


# ---------------------------------------------------------------------------- NavigationStatus


@pytest.mark.parametrize(
    ("state", "outcome"),
    [
        (NavState.SUCCEEDED, NavOutcome.REACHED),
        (NavState.CANCELED, NavOutcome.CANCELED),
        (NavState.FAILED, NavOutcome.SENSOR_TIMEOUT),
        (NavState.FAILED, NavOutcome.COLLISION),
        (NavState.IDLE, None),
        (NavState.PLANNING, None),
    ],
)
def test_status_states_and_outcomes_that_agree(state: NavState, outcome: NavOutcome) -> None:
    msg = NavigationStatus(header=HEADER, state=state, outcome=outcome)
    assert decode(encode(msg), NavigationStatus) == msg
    assert outcome is None or outcome.state is state


@pytest.mark.parametrize(
    ("state", "outcome", "reason"),
    [
        ("active", "reached", "outcome reached does not end in state active"),
        ("failed", "reached", "outcome reached does not end in state failed"),
        ("succeeded", None, "state succeeded is terminal and needs an outcome"),
        ("canceled", "stuck", "outcome stuck does not end in state canceled"),
        ("driving", None, "Invalid enum value 'driving' - at `$.state`"),
    ],
)
def test_status_rejections(state: str, outcome: str | None, reason: str) -> None:
    base = NavigationStatus(header=HEADER, state=NavState.ACTIVE)
    data = reencoded(base, state=state, outcome=outcome)
    assert reason in rejected(data, NavigationStatus)


def test_status_distances_must_be_finite() -> None:
    base = NavigationStatus(header=HEADER, state=NavState.ACTIVE)
    data = reencoded(base, distance_remaining_m=math.inf)
    assert "distance_remaining_m must be finite" in rejected(data, NavigationStatus)
    assert "Expected `float` >= 0.0" in rejected(reencoded(base, time_s=-1.0), NavigationStatus)


# ---------------------------------------------------------------------------- construction


def test_construction_checks_finiteness_and_consistency_at_the_sender() -> None:
    with pytest.raises(ValueError, match="yaw must be finite, got nan"):
        Pose2D(0.0, 0.0, math.nan)
    with pytest.raises(ValueError, match="needs an outcome"):
        NavigationStatus(header=HEADER, state=NavState.SUCCEEDED)
    with pytest.raises(ValueError, match=r"data must be 2D \(height, width\), got shape \(4,\)"):
        OccupancyGrid.from_array(np.zeros(4), header=HEADER, resolution=1.0, origin=Pose2D(0, 0))
    with pytest.raises(ValueError, match=r"points must have shape \(n, 2\), got \(3, 3\)"):
        pack_points(np.zeros((3, 3)))


# ---------------------------------------------------------------------------- the small types

SAMPLES = {type(msg).__name__: msg for msg in samples()}


@pytest.mark.parametrize(
    ("name", "changes", "reason"),
    [
        ("CmdVel", {"header__stamp": -1}, "Expected `int` >= 0 - at `$.header.stamp`"),
        ("CmdVel", {"header__seq": 1.5}, "Expected `int`, got `float` - at `$.header.seq`"),
        ("CmdVel", {"twist__omega": math.nan}, "omega must be finite, got nan - at `$.twist`"),
        ("Odometry", {"pose__yaw": math.inf}, "yaw must be finite, got inf - at `$.pose`"),
        (
            "Odometry",
            {"child_frame_id": None},
            "Expected `str`, got `None` - at `$.child_frame_id`",
        ),
        ("Clock", {"stamp": -5}, "Expected `int` >= 0 - at `$.stamp`"),
        ("GroundTruth", {"distance_m": math.inf}, "distance_m must be finite"),
        ("Step", {"truth__header__stamp": 5}, "truth.header.stamp (5) must equal the odometry's"),
        ("Step", {"scan": 2_000_000_000}, "must not be after the odometry's stamp"),
        ("Step", {"odometry__pose__x": math.nan}, "x must be finite, got nan - at `$.odometry"),
        ("Goal", {"goal_id": ""}, "Expected `str` of length >= 1 - at `$.goal_id`"),
        ("Goal", {"tolerance": 0.0}, "Expected `float` > 0.0 - at `$.tolerance`"),
        ("Goal", {"tolerance": math.inf}, "tolerance must be finite"),
        ("PlanRequest", {"blockers": b"\x00" * 8}, "blockers must be packed float64"),
        ("PlanRequest", {"goal": [math.nan, 0.0]}, "goal must be finite"),
        ("PlanRequest", {"request_id": -1}, "Expected `int` >= 0 - at `$.request_id`"),
        ("TrackedObstacles", {"obstacles": [{"id": 1, "x": 0, "y": 0, "radius": -1}]}, ">= 0.0"),
        (
            "TrackedObstacles",
            {"obstacles": [{"id": 1, "x": math.nan, "y": 0, "radius": 1}]},
            "x must be finite, got nan - at `$.obstacles[0]`",
        ),
        ("Health", {"pid": -1}, "Expected `int` >= 0 - at `$.pid`"),
        ("Health", {"uptime_s": math.inf}, "uptime_s must be finite"),
        ("Health", {"loop__p99_ms": math.nan}, "Expected `float` >= 0.0 - at `$.loop.p99_ms`"),
        (
            "Health",
            {"keys": {"zenav/robot/scan": {"rejected": -1}}},
            "Expected `int` >= 0 - at `$.keys[...].rejected`",
        ),
    ],
)
def test_small_type_rejections(name: str, changes: dict[str, Any], reason: str) -> None:
    msg = SAMPLES[name]
    assert reason in rejected(reencoded(msg, **changes), type(msg))
