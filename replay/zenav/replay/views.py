"""Foxglove views of a robot's wire messages: what Foxglove's 3D panel shows of a zenav run.

:class:`Views` turns each zenav message into Foxglove's well-known schemas (foxglove-sdk's
protobuf messages, which encode themselves and carry their schemas), on ``/zenav/<robot>/...``
view topics beside the wire channels:

- ``map``: foxglove.Grid of the occupancy grid (frame ``map``);
- ``scan``: foxglove.LaserScan in the ``laser`` frame;
- ``tf``: foxglove.FrameTransforms ``map -> base_link`` (the pose: ground truth where the
  simulator gives one, else odometry) and ``base_link -> laser`` (the scan's mount): every frame
  chains up to ``map``;
- ``trail``: foxglove.PosesInFrame, the poses driven so far;
- ``route``: foxglove.SceneUpdate, the route's line and its key nodes;
- ``obstacles``: foxglove.SceneUpdate, each tracked obstacle's disc and velocity arrow.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import foxglove.messages as fx
import numpy as np

from zenav.messages import (
    GroundTruth,
    LaserScan,
    Message,
    OccupancyGrid,
    Odometry,
    Pose2D,
    Route,
    TrackedObstacle,
    TrackedObstacles,
    decode,
)
from zenav.messages.keys import RobotKeys, type_of

MAP, BASE, LASER = "map", "base_link", "laser"
TRAIL_POSES = 2000
"""Poses kept in the trail view (the newest)."""
TRAIL_PERIOD_NS = 500_000_000
"""The trail view is written at most this often (stamp time): each holds the whole trail."""
View = tuple[str, object]
"""A view topic and its Foxglove message."""


def _time(stamp: int) -> fx.Timestamp:
    return fx.Timestamp(sec=stamp // 1_000_000_000, nsec=stamp % 1_000_000_000)


def _pose(x: float, y: float, yaw: float, z: float = 0.0) -> fx.Pose:
    return fx.Pose(position=fx.Vector3(x=x, y=y, z=z), orientation=_yaw(yaw))


def _yaw(yaw: float) -> fx.Quaternion:
    return fx.Quaternion(x=0.0, y=0.0, z=math.sin(yaw / 2.0), w=math.cos(yaw / 2.0))


def _color(r: float, g: float, b: float, a: float = 1.0) -> fx.Color:
    return fx.Color(r=r, g=g, b=b, a=a)


class Views:
    """The views of robot ``robot``'s messages; :meth:`of` gives those of one message."""

    def __init__(self, robot: str = "robot") -> None:
        self.keys = RobotKeys(robot)
        self.prefix = f"/{self.keys.prefix}/view"
        self._trail: list[fx.Pose] = []
        self._trail_at: int | None = None
        self._truth = False  # a ground truth came: it, not the odometry, places the robot

    def topic(self, name: str) -> str:
        return f"{self.prefix}/{name}"

    def of(self, key: str, data: bytes) -> Iterator[View]:
        """The views of the wire message ``data`` received on ``key`` (none for most keys)."""
        try:
            message = decode(data, type_of(key))
        except ValueError:  # not a message of the layout: no view
            return
        yield from self._views(message)

    def _views(self, message: Message) -> Iterator[View]:
        if isinstance(message, OccupancyGrid):
            yield self.topic("map"), self._grid(message)
        elif isinstance(message, LaserScan):
            yield from self._scan(message)
        elif isinstance(message, GroundTruth):
            self._truth = True
            yield from self._robot(message.header.stamp, message.pose)
        elif isinstance(message, Odometry) and not self._truth:
            yield from self._robot(message.header.stamp, message.pose)
        elif isinstance(message, Route):
            yield self.topic("route"), self._route(message)
        elif isinstance(message, TrackedObstacles):
            yield self.topic("obstacles"), self._obstacles(message)

    def _grid(self, grid: OccupancyGrid) -> fx.Grid:
        cells = grid.data_array()
        shown = np.where(cells < 0, 50, cells).astype(np.uint8)  # unknown: grey, between
        occupancy = fx.PackedElementField(
            name="occupancy", offset=0, type=fx.PackedElementFieldNumericType.Uint8
        )
        return fx.Grid(
            timestamp=_time(grid.header.stamp), frame_id=MAP,
            pose=_pose(grid.origin.x, grid.origin.y, grid.origin.yaw), column_count=grid.width,
            cell_size=fx.Vector2(x=grid.resolution, y=grid.resolution), row_stride=grid.width,
            cell_stride=1, fields=[occupancy], data=shown.tobytes(),
        )  # fmt: skip

    def _scan(self, scan: LaserScan) -> Iterator[View]:
        mount = scan.mount
        ranges = scan.ranges_array()
        yield self.topic("scan"), fx.LaserScan(
            timestamp=_time(scan.header.stamp), frame_id=LASER, pose=_pose(0.0, 0.0, 0.0),
            start_angle=scan.angle_min, end_angle=scan.angle_max,
            ranges=[float(r) for r in ranges], intensities=[],
        )  # fmt: skip
        x, y, yaw = (mount.x, mount.y, mount.yaw) if mount is not None else (0.0, 0.0, 0.0)
        yield self.topic("tf"), self._transform(scan.header.stamp, BASE, LASER, x, y, yaw)

    def _robot(self, stamp: int, pose: Pose2D) -> Iterator[View]:
        yield self.topic("tf"), self._transform(stamp, MAP, BASE, pose.x, pose.y, pose.yaw)
        self._trail.append(_pose(pose.x, pose.y, pose.yaw))
        del self._trail[:-TRAIL_POSES]
        if self._trail_at is None or stamp - self._trail_at >= TRAIL_PERIOD_NS:
            self._trail_at = stamp
            trail = fx.PosesInFrame(timestamp=_time(stamp), frame_id=MAP, poses=list(self._trail))
            yield self.topic("trail"), trail

    @staticmethod
    def _transform(
        stamp: int, parent: str, child: str, x: float, y: float, yaw: float
    ) -> fx.FrameTransforms:
        return fx.FrameTransforms(transforms=[fx.FrameTransform(
            timestamp=_time(stamp), parent_frame_id=parent, child_frame_id=child,
            translation=fx.Vector3(x=x, y=y, z=0.0), rotation=_yaw(yaw),
        )])  # fmt: skip

    def _route(self, route: Route) -> fx.SceneUpdate:
        path = [fx.Point3(x=float(x), y=float(y), z=0.02) for x, y in route.path_array()]
        nodes = [
            fx.SpherePrimitive(
                pose=_pose(float(x), float(y), 0.0, 0.02),
                size=fx.Vector3(x=0.15, y=0.15, z=0.15),
                color=_color(0.12, 0.47, 0.71),
            )
            for x, y in route.key_nodes_array()
        ]
        line = fx.LinePrimitive(
            type=fx.LinePrimitiveLineType.LineStrip, pose=_pose(0.0, 0.0, 0.0), thickness=0.04,
            scale_invariant=False, points=path, color=_color(0.12, 0.47, 0.71),
        )  # fmt: skip
        entity = fx.SceneEntity(timestamp=_time(route.header.stamp), frame_id=MAP, id="route",
                                lines=[line], spheres=nodes)  # fmt: skip
        return fx.SceneUpdate(entities=[entity])

    def _obstacles(self, tracked: TrackedObstacles) -> fx.SceneUpdate:
        stamp = _time(tracked.header.stamp)
        return fx.SceneUpdate(entities=[self._obstacle(stamp, o) for o in tracked.obstacles])

    @staticmethod
    def _obstacle(stamp: fx.Timestamp, o: TrackedObstacle) -> fx.SceneEntity:
        """A tracked obstacle's disc, and its velocity as an arrow as long as its speed."""
        disc = fx.CylinderPrimitive(
            pose=_pose(o.x, o.y, 0.0, 0.1),
            size=fx.Vector3(x=2 * o.radius, y=2 * o.radius, z=0.2),
            bottom_scale=1.0,
            top_scale=1.0,
            color=_color(0.17, 0.63, 0.17, 0.6),
        )
        speed = math.hypot(o.vx, o.vy)
        arrow = fx.ArrowPrimitive(
            pose=_pose(o.x, o.y, math.atan2(o.vy, o.vx), 0.2),
            shaft_length=speed,
            shaft_diameter=0.04,
            head_length=0.12,
            head_diameter=0.1,
            color=_color(0.84, 0.15, 0.16),
        )
        return fx.SceneEntity(
            timestamp=stamp,
            frame_id=MAP,
            id=f"obstacle-{o.id}",
            lifetime=fx.Duration(sec=0, nsec=500_000_000),
            cylinders=[disc],
            arrows=[arrow] if speed > 0.0 else [],
        )
