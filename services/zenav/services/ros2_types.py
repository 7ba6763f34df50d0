"""The ROS 2 message types a robot bridge speaks, through rosbags' typestore (ROS 2 Jazzy).

rosbags ships ROS 2's message definitions, serializes and deserializes CDR (with its 4-byte
encapsulation header, as rmw_zenoh and DDS carry it) and computes each type's RIHS01 hash
(REP 2011), which rmw_zenoh puts in its keys: no CDR and no hash is written by hand here. Jazzy's
definitions and hashes are Rolling's too for the types used.
"""

from __future__ import annotations

from typing import Any

from rosbags.typesys import Stores, get_typestore

from zenav.messages import MessageError

LASER_SCAN = "sensor_msgs/msg/LaserScan"
ODOMETRY = "nav_msgs/msg/Odometry"
TF_MESSAGE = "tf2_msgs/msg/TFMessage"
TWIST = "geometry_msgs/msg/Twist"
TWIST_STAMPED = "geometry_msgs/msg/TwistStamped"

TYPESTORE = get_typestore(Stores.ROS2_JAZZY)


def type_hash(msgtype: str) -> str:
    """The type's hash as ROS 2 prints it: ``RIHS01_<64 hex digits>``."""
    return str(TYPESTORE.hash_rihs01(msgtype))


def dds_name(msgtype: str) -> str:
    """The type's DDS name, as rmw_zenoh writes it: ``geometry_msgs::msg::dds_::Twist_``."""
    package, kind, name = msgtype.split("/")
    return f"{package}::{kind}::dds_::{name}_"


def decode(data: bytes, msgtype: str) -> Any:
    """A CDR payload as the ROS 2 message; :class:`MessageError` when it is not one."""
    try:
        return TYPESTORE.deserialize_cdr(data, msgtype)
    except Exception as error:  # rosbags raises plain errors (struct, index, value) on bad CDR
        raise MessageError(msgtype, f"not a CDR {msgtype} ({error})") from None


def encode(message: Any, msgtype: str) -> bytes:
    """The ROS 2 message as a CDR payload (little-endian, with its encapsulation header)."""
    return bytes(TYPESTORE.serialize_cdr(message, msgtype))


def twist(v: float, omega: float, *, stamp_ns: int | None = None, frame_id: str = "") -> Any:
    """A geometry_msgs/Twist of forward speed ``v`` and yaw rate ``omega``; a TwistStamped
    when ``stamp_ns`` is given."""
    types = TYPESTORE.types
    vector = types["geometry_msgs/msg/Vector3"]
    body = types[TWIST](linear=vector(x=v, y=0.0, z=0.0), angular=vector(x=0.0, y=0.0, z=omega))
    if stamp_ns is None:
        return body
    time = types["builtin_interfaces/msg/Time"](
        sec=stamp_ns // 1_000_000_000, nanosec=stamp_ns % 1_000_000_000
    )
    header = types["std_msgs/msg/Header"](stamp=time, frame_id=frame_id)
    return types[TWIST_STAMPED](header=header, twist=body)
