"""zenav's wire contract: the typed msgspec messages its services exchange over Zenoh.

    from zenav.messages import LaserScan, Header, decode, encode
    from zenav.messages.keys import RobotKeys

    keys = RobotKeys("robot")
    payload = encode(LaserScan.from_ranges(r, header=Header(stamp=t), ...))
    scan = decode(payload, LaserScan)          # MessageError if it is not a valid scan

Every message is a frozen msgspec Struct, encoded as a msgpack map; arrays travel as packed
little-endian bytes with zero-copy numpy accessors. Pure msgspec and numpy: no Zenoh here.
"""

from zenav.messages.codec import MessageError, SchemaVersionError, decode, encode, json_schema
from zenav.messages.common import (
    SCHEMA_VERSION,
    XY,
    Header,
    Message,
    Pose2D,
    Twist,
    to_nanoseconds,
    to_seconds,
)
from zenav.messages.health import Health, KeyCounters, LoopTiming
from zenav.messages.maps import OccupancyGrid, map_digest
from zenav.messages.navigation import (
    NavigationStatus,
    NavOutcome,
    NavState,
    TrackedObstacle,
    TrackedObstacles,
)
from zenav.messages.packing import pack_points, points_view
from zenav.messages.planning import (
    Arc,
    CancelGoal,
    Goal,
    GridSearch,
    Line,
    PlanRequest,
    PlanResult,
    PlanStatus,
    Route,
    Segment,
)
from zenav.messages.sensors import (
    SCAN_COUNT_TOL,
    Clock,
    CmdVel,
    GroundTruth,
    LaserScan,
    Odometry,
    Step,
)

__all__ = [
    "SCAN_COUNT_TOL",
    "SCHEMA_VERSION",
    "XY",
    "Arc",
    "CancelGoal",
    "Clock",
    "CmdVel",
    "Goal",
    "GridSearch",
    "GroundTruth",
    "Header",
    "Health",
    "KeyCounters",
    "LaserScan",
    "Line",
    "LoopTiming",
    "Message",
    "MessageError",
    "NavOutcome",
    "NavState",
    "NavigationStatus",
    "OccupancyGrid",
    "Odometry",
    "PlanRequest",
    "PlanResult",
    "PlanStatus",
    "Pose2D",
    "Route",
    "SchemaVersionError",
    "Segment",
    "Step",
    "TrackedObstacle",
    "TrackedObstacles",
    "Twist",
    "decode",
    "encode",
    "json_schema",
    "map_digest",
    "pack_points",
    "points_view",
    "to_nanoseconds",
    "to_seconds",
]
