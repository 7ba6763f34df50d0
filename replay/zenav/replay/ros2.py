"""ROS 2 bags as a replay's robot side: LaserScan, Odometry and tf, decoded by mcap-ros2-support.

The robot's pose comes from the bag's ``nav_msgs/msg/Odometry`` or, without one, from ``/tf``'s
``odom -> base_link``; it is taken as the map frame's (a replay has no localisation). The scan's
mount is the static ``base_link -> laser`` transform, chained through ``/tf_static``. Frame names
are compared without a leading slash, and ranges go through unchanged (``inf`` and ``nan`` are
"no return" for zenav as for ROS). Every odometry sample becomes an instant, as the lockstep sim
bridge publishes one: the clock (naming the newest scan at or before it), a ground truth (its
pose, no contact), the scan if a new one came, and the odometry, each as zenav's wire message.
Messages of other types are not decoded.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from zenav.messages import (
    Clock,
    GroundTruth,
    Header,
    LaserScan,
    Odometry,
    Pose2D,
    Twist,
    encode,
)
from zenav.messages.keys import RobotKeys
from zenav.replay.player import Instant, Recorded, ReplayError

SCAN, ODOM, TF = "sensor_msgs/msg/LaserScan", "nav_msgs/msg/Odometry", "tf2_msgs/msg/TFMessage"
BASE_FRAMES = ("base_link", "base_footprint")
"""The robot frames a bag's odometry and tf may use, in order of preference."""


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


def _transform(message: Any) -> Transform2D:
    t, r = message.transform.translation, message.transform.rotation
    return Transform2D(frame(message.header.frame_id), frame(message.child_frame_id), float(t.x),
                       float(t.y), yaw_of(r))  # fmt: skip


def mount_of(static: dict[str, Transform2D], base: str, laser: str) -> Transform2D:
    """The laser's pose in the base frame, chained from ``static`` (child -> its transform)."""
    chain: list[Transform2D] = []
    at = laser
    while at != base:
        step = static.get(at)
        if step is None or len(chain) > 32:
            raise ReplayError(f"no static transform from {base!r} to the scan's frame {laser!r} "
                              "in /tf_static; record it with the bag")  # fmt: skip
        chain.append(step)
        at = step.parent
    mount = Transform2D(base, base, 0.0, 0.0, 0.0)
    for step in reversed(chain):
        mount = mount.then(step)
    return mount


def read_ros2_bag(path: Path, robot: str = "robot") -> Recorded:
    """The robot side of the ROS 2 bag at ``path`` as a replay's instants (no map, no goal)."""
    scans: list[Any] = []
    odometry: list[Any] = []
    moving: list[tuple[int, Transform2D]] = []
    static: dict[str, Transform2D] = {}
    with path.open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        for schema, channel, _, decoded in reader.iter_decoded_messages(
            topics=_topics(path), log_time_order=True
        ):
            name = schema.name if schema is not None else ""
            if name == SCAN:
                scans.append(decoded)
            elif name == ODOM:
                odometry.append(decoded)
            elif name == TF:
                for t in decoded.transforms:
                    if channel.topic.endswith("tf_static"):
                        static[frame(t.child_frame_id)] = _transform(t)
                    else:
                        moving.append((stamp_ns(t.header.stamp), _transform(t)))
    if not scans:
        raise ReplayError(f"{path}: no {SCAN} in the bag; nothing to replay")
    poses = _poses(odometry, moving)
    if not poses:
        raise ReplayError(f"{path}: no {ODOM}, nor odom -> base_link on /tf; nothing to replay")
    base = poses[0][4]
    mount = {
        laser: mount_of(static, base, laser) for laser in {frame(s.header.frame_id) for s in scans}
    }
    return Recorded(robot, None, [], _instants(RobotKeys(robot), scans, poses, mount))


def _topics(path: Path) -> list[str]:
    """The bag's channels zenav decodes (others are never handed to the CDR decoder)."""
    with path.open("rb") as stream:
        summary = make_reader(stream).get_summary()
    if summary is None:
        raise ReplayError(f"{path}: the bag has no summary (cut short?); check it with zenav info")
    names = {sid: schema.name for sid, schema in summary.schemas.items()}
    return [
        c.topic for c in summary.channels.values() if names.get(c.schema_id) in (SCAN, ODOM, TF)
    ]


Pose = tuple[int, float, float, float, str, float, float]
"""stamp (ns), x, y, yaw, base frame, v, omega."""


def _poses(odometry: list[Any], moving: list[tuple[int, Transform2D]]) -> list[Pose]:
    """The robot's poses in stamp order, from Odometry, or else from /tf's odom -> base."""
    if odometry:
        found = [
            (stamp_ns(o.header.stamp), float(o.pose.pose.position.x), float(o.pose.pose.position.y),
             yaw_of(o.pose.pose.orientation), frame(o.child_frame_id) or BASE_FRAMES[0],
             float(o.twist.twist.linear.x), float(o.twist.twist.angular.z))
            for o in odometry
        ]  # fmt: skip
        return sorted(found)
    for base in BASE_FRAMES:
        steps = sorted((t, m) for t, m in moving if m.child == base)
        if steps:
            out: list[Pose] = []
            for k, (t, m) in enumerate(steps):
                v = omega = 0.0
                if k:
                    t0, m0 = steps[k - 1]
                    dt = (t - t0) / 1e9
                    if dt > 0.0:
                        v = math.hypot(m.x - m0.x, m.y - m0.y) / dt
                        omega = math.remainder(m.yaw - m0.yaw, math.tau) / dt
                out.append((t, m.x, m.y, m.yaw, base, v, omega))
            return out
    return []


def _instants(
    keys: RobotKeys, scans: list[Any], poses: list[Pose], mount: dict[str, Transform2D]
) -> list[Instant]:
    """One instant per pose: clock, truth, the scans that came since the last, odometry."""
    ordered = sorted(scans, key=lambda s: stamp_ns(s.header.stamp))
    instants, next_scan, newest, distance = [], 0, None, 0.0
    last: tuple[float, float] | None = None
    seen: set[int] = set()
    for t, x, y, yaw, base, v, omega in poses:
        if t in seen:
            continue  # a repeated odometry stamp: the same instant
        seen.add(t)
        header = Header(stamp=t, frame_id="odom")
        due = []
        while next_scan < len(ordered) and stamp_ns(ordered[next_scan].header.stamp) <= t:
            due.append(ordered[next_scan])
            next_scan += 1
        if due:
            newest = stamp_ns(due[-1].header.stamp)
        if last is not None:
            distance += math.hypot(x - last[0], y - last[1])
        last = (x, y)
        pose, twist = Pose2D(x, y, yaw), Twist(v, omega)
        messages = [
            (keys.clock, encode(Clock(stamp=t, scan=newest))),
            (
                keys.truth,
                encode(GroundTruth(header=header, pose=pose, twist=twist, distance_m=distance)),
            ),
        ]
        if due:
            messages.append((keys.scan, encode(_scan(due[-1], mount))))
        messages.append((keys.odom, encode(Odometry(header=header, child_frame_id=base,
                                                     pose=pose, twist=twist))))  # fmt: skip
        instants.append(Instant(t, messages))
    return instants


def _scan(scan: Any, mount: dict[str, Transform2D]) -> LaserScan:
    laser = frame(scan.header.frame_id)
    m = mount[laser]
    ranges = np.asarray(scan.ranges, dtype="<f4").copy()
    ranges[ranges < 0.0] = np.nan  # some drivers mark "no return" so; zenav refuses negatives
    return LaserScan(
        header=Header(stamp=stamp_ns(scan.header.stamp), frame_id=laser),
        angle_min=float(scan.angle_min),
        angle_max=float(scan.angle_min) + float(scan.angle_increment) * (ranges.size - 1),
        angle_increment=float(scan.angle_increment),
        time_increment=max(float(scan.time_increment), 0.0),
        scan_time=max(float(scan.scan_time), 0.0),
        range_min=float(scan.range_min),
        range_max=float(scan.range_max),
        ranges=ranges.tobytes(),
        mount=Pose2D(m.x, m.y, m.yaw),
    )
