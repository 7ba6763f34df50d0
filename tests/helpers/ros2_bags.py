"""ROS 2 bags for the tests, written with mcap-ros2-support: LaserScan, Odometry and tf (and
rewritten as rosbag2 folders with rosbags).

The message definitions are ROS 2's own (sensor_msgs, nav_msgs, tf2_msgs, geometry_msgs' Twist
and what they use), in the concatenated form rosbag2 stores them in; the tests' ROS 2 robot
(helpers.ros2_robot) encodes and decodes with them too.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from mcap.reader import make_reader
from mcap_ros2.writer import Writer
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as Rosbag2Writer

from zenav.services.ros2_types import TYPESTORE

SEP = "\n" + "=" * 80 + "\n"
TIME = "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec"
HEADER = "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id"
VECTOR3 = "MSG: geometry_msgs/Vector3\nfloat64 x\nfloat64 y\nfloat64 z"
QUATERNION = "MSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1"
LASER_SCAN = SEP.join([
    "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\n"
    "float32 time_increment\nfloat32 scan_time\nfloat32 range_min\nfloat32 range_max\n"
    "float32[] ranges\nfloat32[] intensities",
    HEADER, TIME,
])  # fmt: skip
ODOMETRY = SEP.join([
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
    "geometry_msgs/TwistWithCovariance twist",
    HEADER, TIME,
    "MSG: geometry_msgs/PoseWithCovariance\ngeometry_msgs/Pose pose\nfloat64[36] covariance",
    "MSG: geometry_msgs/Pose\ngeometry_msgs/Point position\ngeometry_msgs/Quaternion orientation",
    "MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z",
    QUATERNION,
    "MSG: geometry_msgs/TwistWithCovariance\ngeometry_msgs/Twist twist\nfloat64[36] covariance",
    "MSG: geometry_msgs/Twist\ngeometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular",
    VECTOR3,
])  # fmt: skip
TWIST = SEP.join(["geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular", VECTOR3])
TWIST_STAMPED = SEP.join([
    "std_msgs/Header header\ngeometry_msgs/Twist twist",
    HEADER, TIME,
    "MSG: geometry_msgs/Twist\ngeometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular",
    VECTOR3,
])  # fmt: skip
TF_MESSAGE = SEP.join([
    "geometry_msgs/TransformStamped[] transforms",
    "MSG: geometry_msgs/TransformStamped\nstd_msgs/Header header\nstring child_frame_id\n"
    "geometry_msgs/Transform transform",
    HEADER, TIME,
    "MSG: geometry_msgs/Transform\ngeometry_msgs/Vector3 translation\n"
    "geometry_msgs/Quaternion rotation",
    VECTOR3, QUATERNION,
])  # fmt: skip


def stamp(ns: int) -> dict[str, int]:
    return {"sec": ns // 1_000_000_000, "nanosec": ns % 1_000_000_000}


def quaternion(yaw: float) -> dict[str, float]:
    return {"x": 0.0, "y": 0.0, "z": math.sin(yaw / 2.0), "w": math.cos(yaw / 2.0)}


class Ros2Bag:
    """A ROS 2 bag being written at ``path`` in chunks of ``chunk_size`` bytes (a recorder's
    default: 1 MiB); :meth:`close` when done."""

    def __init__(self, path: Path, chunk_size: int = 1 << 20) -> None:
        self._file = path.open("wb")
        self.writer = Writer(self._file, chunk_size=chunk_size)
        self.scan_schema = self.writer.register_msgdef("sensor_msgs/msg/LaserScan", LASER_SCAN)
        self.odom_schema = self.writer.register_msgdef("nav_msgs/msg/Odometry", ODOMETRY)
        self.tf_schema = self.writer.register_msgdef("tf2_msgs/msg/TFMessage", TF_MESSAGE)

    def static_tf(
        self, ns: int, parent: str, child: str, x: float, y: float, yaw: float, *,
        topic: str = "/tf_static",
    ) -> None:  # fmt: skip
        """A transform on ``/tf_static`` (or on ``topic``, as some robots publish theirs)."""
        transform = {
            "header": {"stamp": stamp(ns), "frame_id": parent},
            "child_frame_id": child,
            "transform": {"translation": {"x": x, "y": y, "z": 0.1}, "rotation": quaternion(yaw)},
        }
        self.writer.write_message(topic, self.tf_schema, {"transforms": [transform]}, ns, ns)

    def odometry(
        self, ns: int, x: float, y: float, yaw: float, v: float, omega: float,
        logged: int | None = None,
    ) -> None:  # fmt: skip
        """An odometry sample stamped ``ns``, logged at ``logged`` (default: the same)."""
        message = {
            "header": {"stamp": stamp(ns), "frame_id": "odom"},
            "child_frame_id": "base_link",
            "pose": {"pose": {"position": {"x": x, "y": y, "z": 0.0},
                              "orientation": quaternion(yaw)}, "covariance": [0.0] * 36},
            "twist": {"twist": {"linear": {"x": v, "y": 0.0, "z": 0.0},
                                "angular": {"x": 0.0, "y": 0.0, "z": omega}},
                      "covariance": [0.0] * 36},
        }  # fmt: skip
        at = ns if logged is None else logged
        self.writer.write_message("/odom", self.odom_schema, message, at, at)

    def scan(
        self,
        ns: int,
        frame: str,
        angle_min: float,
        increment: float,
        ranges: Sequence[float],
        topic: str = "/scan",
    ) -> None:
        message = {
            "header": {"stamp": stamp(ns), "frame_id": frame},
            "angle_min": angle_min,
            "angle_max": angle_min + increment * (len(ranges) - 1),
            "angle_increment": increment,
            "time_increment": 0.0,
            "scan_time": 0.1,
            "range_min": 0.05,
            "range_max": 12.0,
            "ranges": list(ranges),
            "intensities": [],
        }
        self.writer.write_message(topic, self.scan_schema, message, ns, ns)

    def close(self) -> None:
        self.writer.finish()
        self._file.close()


def as_rosbag2(bag: Path, folder: Path, storage: StoragePlugin = StoragePlugin.SQLITE3) -> None:
    """The MCAP bag at ``bag`` written again as the rosbag2 folder ``folder`` in ``storage``
    (as ``ros2 bag record`` leaves one), message for message, the CDR bytes unchanged."""
    with bag.open("rb") as stream, Rosbag2Writer(folder, version=8, storage_plugin=storage) as out:
        connections: dict[str, Any] = {}
        for schema, channel, message in make_reader(stream).iter_messages(log_time_order=True):
            if channel.topic not in connections:
                assert schema is not None
                connections[channel.topic] = out.add_connection(
                    channel.topic, schema.name, typestore=TYPESTORE
                )
            out.write(connections[channel.topic], message.log_time, message.data)
