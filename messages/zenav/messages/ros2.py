"""ROS 2 messages as zenav's wire messages: stamps, headings, the laser mount, scans, odometry.

The inputs are decoded ROS 2 messages from any CDR library (mcap-ros2-support for bags, rosbags
for a live robot): only their fields are read, by ROS 2's names. Frame names are compared
without a leading slash; a scan's ranges go through unchanged (``inf`` and ``nan`` are "no
return" for zenav as for ROS), except negatives, which some drivers use for the same. Pure: no
I/O, no Zenoh.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from zenav.messages.common import Header, Pose2D, Twist
from zenav.messages.sensors import LaserScan, Odometry

MAX_CHAIN = 32
"""Longest chain of static transforms followed from the laser to the robot's base."""


class FrameError(LookupError):
    """No chain of static transforms joins two frames; the message names them."""


@dataclass(frozen=True)
class Transform2D:
    """A planar transform: ``child``'s pose in ``parent``'s frame."""

    parent: str
    child: str
    x: float
    y: float
    yaw: float

    def then(self, inner: Transform2D) -> Transform2D:
        """This transform followed by ``inner`` (``inner.parent`` is this one's child)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return Transform2D(self.parent, inner.child, self.x + c * inner.x - s * inner.y,
                           self.y + s * inner.x + c * inner.y, self.yaw + inner.yaw)  # fmt: skip


def frame(name: str) -> str:
    """A tf frame name without its leading slash (ROS 1 habit, still in many bags)."""
    return name.lstrip("/")


def stamp_ns(stamp: Any) -> int:
    """A builtin_interfaces/Time as integer nanoseconds."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def yaw_of(q: Any) -> float:
    """The heading of a quaternion (its rotation about z)."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def transform_of(message: Any) -> Transform2D:
    """A geometry_msgs/TransformStamped, projected on the plane."""
    t, r = message.transform.translation, message.transform.rotation
    return Transform2D(frame(message.header.frame_id), frame(message.child_frame_id), float(t.x),
                       float(t.y), yaw_of(r))  # fmt: skip


def mount_of(static: dict[str, Transform2D], base: str, laser: str) -> Transform2D:
    """The laser's pose in the base frame, chained from ``static`` (child -> its transform);
    :class:`FrameError` when the chain is broken."""
    chain: list[Transform2D] = []
    at = laser
    while at != base:
        step = static.get(at)
        if step is None or len(chain) > MAX_CHAIN:
            raise FrameError(f"no static transform from {base!r} to the scan's frame {laser!r} "
                             "on /tf_static")  # fmt: skip
        chain.append(step)
        at = step.parent
    mount = Transform2D(base, base, 0.0, 0.0, 0.0)
    for step in reversed(chain):
        mount = mount.then(step)
    return mount


def wire_scan(scan: Any, mount: Transform2D) -> LaserScan:
    """A sensor_msgs/LaserScan as zenav's, mounted at ``mount`` (the laser in the base frame)."""
    ranges = np.asarray(scan.ranges, dtype="<f4").copy()
    ranges[ranges < 0.0] = np.nan  # some drivers mark "no return" so; zenav refuses negatives
    return LaserScan(
        header=Header(stamp=stamp_ns(scan.header.stamp), frame_id=frame(scan.header.frame_id)),
        angle_min=float(scan.angle_min),
        angle_max=float(scan.angle_min) + float(scan.angle_increment) * (ranges.size - 1),
        angle_increment=float(scan.angle_increment),
        time_increment=max(float(scan.time_increment), 0.0),
        scan_time=max(float(scan.scan_time), 0.0),
        range_min=float(scan.range_min),
        range_max=float(scan.range_max),
        ranges=ranges.tobytes(),
        mount=Pose2D(mount.x, mount.y, mount.yaw),
    )


def wire_odometry(odometry: Any, base: str = "base_link") -> Odometry:
    """A nav_msgs/Odometry as zenav's: the planar pose and the forward and yaw rates
    (``base`` names the robot frame when the message leaves it empty)."""
    pose, twist = odometry.pose.pose, odometry.twist.twist
    return Odometry(
        header=Header(stamp=stamp_ns(odometry.header.stamp),
                      frame_id=frame(odometry.header.frame_id) or "odom"),
        child_frame_id=frame(odometry.child_frame_id) or base,
        pose=Pose2D(float(pose.position.x), float(pose.position.y), yaw_of(pose.orientation)),
        twist=Twist(float(twist.linear.x), float(twist.angular.z)),
    )  # fmt: skip
