"""ROS 2 bags as a replay's robot side: LaserScan, Odometry and tf, decoded by mcap-ros2-support.

The robot's pose comes from the bag's ``nav_msgs/msg/Odometry`` or, without one, from ``/tf``'s
``odom -> base_link``; it is taken as the map frame's (a replay has no localisation). The scan's
mount is the static ``base_link -> laser`` transform, chained through ``/tf_static``. Frame names
are compared without a leading slash, and ranges go through unchanged (``inf`` and ``nan`` are
"no return" for zenav as for ROS). Every odometry sample becomes an instant, as the lockstep sim
bridge publishes one: the clock (naming the newest scan at or before it), a ground truth (its
pose, no contact), the scan if a new one came, and the odometry, each as zenav's wire message.
Messages of other types are not decoded. A bag with several scan or odometry topics needs a
remap naming the one to play (``{"/front/scan": "scan"}``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory

from zenav.messages import Header, LaserScan, Pose2D
from zenav.messages.keys import RobotKeys
from zenav.replay.robot_side import PoseSample, Recorded, ReplayError, robot_instants

SCAN, ODOM, TF = "sensor_msgs/msg/LaserScan", "nav_msgs/msg/Odometry", "tf2_msgs/msg/TFMessage"
PLAYED = {"scan": SCAN, "odom": ODOM}
"""What a remap may name, and the type its topic must have."""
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


def read_ros2_bag(
    path: Path, robot: str = "robot", remaps: Mapping[str, str] | None = None
) -> Recorded:
    """The robot side of the ROS 2 bag at ``path`` as a replay's instants (no map, no goal);
    ``remaps`` names the scan or odometry topic to play (``{"/front/scan": "scan"}``)."""
    scans: list[Any] = []
    odometry: list[Any] = []
    moving: list[tuple[int, Transform2D]] = []
    static: dict[str, Transform2D] = {}
    with path.open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        for schema, channel, _, decoded in reader.iter_decoded_messages(
            topics=_topics(path, remaps or {}), log_time_order=True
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
    base = poses[0].base
    mount = {
        laser: mount_of(static, base, laser) for laser in {frame(s.header.frame_id) for s in scans}
    }
    wire = [_scan(scan, mount) for scan in scans]
    return Recorded(robot, None, [], robot_instants(RobotKeys(robot), wire, poses))


def _topics(path: Path, remaps: Mapping[str, str]) -> list[str]:
    """The bag's channels zenav decodes (others are never handed to the CDR decoder): tf, and
    the one scan and odometry topic, the remapped one where several are."""
    with path.open("rb") as stream:
        summary = make_reader(stream).get_summary()
    if summary is None:
        raise ReplayError(f"{path}: the bag has no summary (cut short?); check it with zenav info")
    names = {sid: schema.name for sid, schema in summary.schemas.items()}
    typed = {c.topic: names.get(c.schema_id) for c in summary.channels.values()}
    chosen = [topic for topic, name in typed.items() if name == TF]
    for played, type_name in PLAYED.items():
        named = [topic for topic, target in remaps.items() if target == played]
        candidates = [topic for topic, name in typed.items() if name == type_name]
        for topic in named:
            if typed.get(topic) != type_name:
                found = ", ".join(candidates) or "none"
                raise ReplayError(
                    f"remap: {path} has no {type_name} topic {topic!r}; it has: {found}"
                )
        if not named and len(candidates) > 1:
            raise ReplayError(f"{path}: several {type_name} topics ({', '.join(candidates)}); "
                              f"pick one with --remap {candidates[0]}:{played}")  # fmt: skip
        chosen += named or candidates
    return chosen


def _poses(odometry: list[Any], moving: list[tuple[int, Transform2D]]) -> list[PoseSample]:
    """The robot's poses in stamp order, from Odometry, or else from /tf's odom -> base."""
    if odometry:
        return sorted(
            (PoseSample(stamp_ns(o.header.stamp), float(o.pose.pose.position.x),
                        float(o.pose.pose.position.y), yaw_of(o.pose.pose.orientation),
                        float(o.twist.twist.linear.x), float(o.twist.twist.angular.z),
                        frame(o.child_frame_id) or BASE_FRAMES[0])
             for o in odometry),
            key=lambda p: p.stamp,
        )  # fmt: skip
    for base in BASE_FRAMES:
        steps = sorted(((t, m) for t, m in moving if m.child == base), key=lambda s: s[0])
        out: list[PoseSample] = []
        for k, (t, m) in enumerate(steps):
            v = omega = 0.0
            if k and (dt := (t - steps[k - 1][0]) / 1e9) > 0.0:
                before = steps[k - 1][1]
                v = math.hypot(m.x - before.x, m.y - before.y) / dt
                omega = math.remainder(m.yaw - before.yaw, math.tau) / dt
            out.append(PoseSample(t, m.x, m.y, m.yaw, v, omega, base))
        if out:
            return out
    return []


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
