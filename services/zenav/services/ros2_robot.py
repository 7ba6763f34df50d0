"""The robot-bridge service on a ROS 2 robot: its topics over Zenoh as the robot's zenav keys.

A second Zenoh session joins the robot's network (rmw_zenoh's router, or zenoh-bridge-ros2dds),
apart from zenav's. From it, the robot's ``sensor_msgs/LaserScan`` and ``nav_msgs/Odometry``
become zenav's scan and odometry, the scan mounted on the base by the chain of transforms on
``/tf_static`` (and ``/tf``); zenav's cmd_vel goes back as ``geometry_msgs/Twist`` or
``TwistStamped``. A robot must not drive on a command nobody renews: when the newest cmd_vel is
older than ``deadman_s`` (wall time), the bridge sends the robot a zero twist. Every ROS 2 payload
is decoded with validation; a malformed one is dropped, counted and logged like any input.

With rmw_zenoh the bridge is a ROS 2 node (``zenav_robot_bridge``): it declares the liveliness
tokens of its node, its cmd_vel publisher and its subscriptions, so ``ros2 node list`` and
``ros2 topic info`` on the robot show it, and each cmd_vel carries rmw_zenoh's attachment. With
zenoh-bridge-ros2dds it announces its routes as another bridge would. See
:mod:`zenav.services.ros2_keys` for both.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from zenoh.ext import HistoryConfig, declare_advanced_subscriber

from zenav.messages import CmdVel, LaserScan, Odometry
from zenav.messages.ros2 import (
    FrameError,
    Transform2D,
    frame,
    mount_of,
    transform_of,
    wire_odometry,
    wire_scan,
)
from zenav.services import ros2_types as ros2
from zenav.services.config import Backend, BridgeSection, TwistType
from zenav.services.node import Node
from zenav.services.ros2_keys import Entity, Qos, RmwZenoh, ZenohBridge
from zenav.services.transport import ZenohSettings, open_session

DEADMAN_CHECKS = 5
"""The deadman is checked this many times per ``deadman_s``: the robot is sent zero within
``deadman_s * (1 + 1 / DEADMAN_CHECKS)`` of the last command."""
STATIC = Qos(transient_local=True, depth=1)
"""/tf_static's QoS (latched: a late subscriber gets the transforms)."""


class Ros2Robot:
    """The bridge between a ROS 2 robot and the robot's keys; see the module docstring."""

    def __init__(self, node: Node, settings: BridgeSection) -> None:
        self.node = node
        self.settings = settings
        config = settings.ros2
        # a peer listening on loopback as rmw_zenoh's sessions do, so the robot's peers can
        # reach it directly once the router's gossip has told them where it is
        self.session = open_session(ZenohSettings(connect=config.connect), environment=False)
        node.on_close(self.session.close)
        self._rmw = RmwZenoh(config.domain_id, config.namespace)
        self._bridge = ZenohBridge(config.namespace)
        self._uses_rmw = settings.backend is Backend.RMW_ZENOH
        self._zid = str(self.session.info.zid())
        self._entities = 0
        self._static: dict[str, Transform2D] = {}
        self._base = config.base_frame
        self._stamp = 0  # the newest odometry's stamp (ns): a deadman stop answers it
        self._commanded_at = 0.0
        self._moving = False
        self._sequence = 1
        self._scan = node.publisher(node.keys.scan, LaserScan)
        self._odom = node.publisher(node.keys.odom, Odometry)
        topics = config.topics
        self._input(topics.scan, ros2.LASER_SCAN, self._on_scan)
        self._input(topics.odom, ros2.ODOMETRY, self._on_odom)
        self._input(topics.tf, ros2.TF_MESSAGE, self._on_tf)
        self._input(topics.tf_static, ros2.TF_MESSAGE, self._on_tf, STATIC)
        self._twist_type = (
            ros2.TWIST_STAMPED if config.twist is TwistType.TWIST_STAMPED else ros2.TWIST
        )
        key = self._key(topics.cmd_vel, self._twist_type)
        token = self._announce(Entity.PUBLISHER, topics.cmd_vel, self._twist_type, Qos())
        self._gid = RmwZenoh.gid(token)
        self._cmd_vel = self.session.declare_publisher(key)
        self._cmd_vel_sent = node.counters(key)
        node.on_close(self._cmd_vel.undeclare)
        node.subscribe(node.keys.cmd_vel, CmdVel, self._on_cmd_vel)
        node.every(settings.deadman_s / DEADMAN_CHECKS, self._check_deadman)

    # ----------------------------------------------------------------- the robot's network

    def _key(self, topic: str, msgtype: str, *, any_hash: bool = False) -> str:
        if self._uses_rmw:
            return self._rmw.data_key(topic, msgtype, any_hash=any_hash)
        return self._bridge.data_key(topic)

    def _announce(self, kind: Entity, topic: str, msgtype: str, qos: Qos) -> str:
        """Declare the liveliness token of one of the bridge's endpoints (with rmw_zenoh, the
        node's own first); its key."""
        if self._uses_rmw:
            if self._entities == 0:
                self._token(self._rmw.token(self._zid, 0, Entity.NODE))
            self._entities += 1
            key = self._rmw.token(self._zid, self._entities, kind, topic, msgtype, qos)
        else:
            key = self._bridge.token(self._zid, kind, topic, msgtype, qos)
        self._token(key)
        return key

    def _token(self, key: str) -> None:
        token = self.session.liveliness().declare_token(key)
        self.node.on_close(token.undeclare)

    def _input(
        self, topic: str, msgtype: str, handler: Callable[[Any], None], qos: Qos | None = None
    ) -> None:
        """Subscribe to ``topic``; a latched one (``qos`` transient-local) also fetches what its
        publishers hold, now and from publishers that come later."""
        key = self._key(topic, msgtype, any_hash=True)
        callback = self.node.listener(key, lambda data: ros2.decode(data, msgtype), handler)
        subscriber: Any
        if qos is not None and qos.transient_local:
            history = HistoryConfig(detect_late_publishers=True)
            subscriber = declare_advanced_subscriber(self.session, key, callback, history=history)
        else:
            subscriber = self.session.declare_subscriber(key, callback)
        self.node.on_close(subscriber.undeclare)
        self._announce(Entity.SUBSCRIPTION, topic, msgtype, qos or Qos())

    # ----------------------------------------------------------------- robot -> zenav

    def _on_odom(self, message: Any) -> None:
        odom = wire_odometry(message, self._base)
        self._base = odom.child_frame_id
        self._stamp = odom.header.stamp
        self.node.stamp_ns = max(self.node.stamp_ns, self._stamp)
        self._odom.put(odom)

    def _on_tf(self, message: Any) -> None:
        """Keep every transform that does not move the base (those mount the sensors)."""
        for transform in message.transforms:
            if frame(transform.child_frame_id) != self._base:
                step = transform_of(transform)
                self._static[step.child] = step

    def _on_scan(self, message: Any) -> None:
        laser = frame(message.header.frame_id)
        try:
            mount = mount_of(self._static, self._base, laser)
        except FrameError as error:
            self.node.log.limited("warning", "scan_unmounted", reason=str(error))
            return
        self._scan.put(wire_scan(message, mount))

    # ----------------------------------------------------------------- zenav -> robot

    def _on_cmd_vel(self, command: CmdVel) -> None:
        self._send(command.twist.v, command.twist.omega, command.header.stamp)
        self._commanded_at = time.monotonic()
        self._moving = command.twist.v != 0.0 or command.twist.omega != 0.0

    def _check_deadman(self) -> None:
        """Send zero once when the robot was told to move and nobody renewed the command."""
        if self._moving and time.monotonic() - self._commanded_at > self.settings.deadman_s:
            self._moving = False
            self._send(0.0, 0.0, self._stamp)
            self.node.log.warning("deadman_stop", after_s=self.settings.deadman_s)

    def _send(self, v: float, omega: float, stamp_ns: int) -> None:
        stamped = self._twist_type == ros2.TWIST_STAMPED
        message = ros2.twist(v, omega, stamp_ns=stamp_ns if stamped else None,
                             frame_id=self._base)  # fmt: skip
        payload = ros2.encode(message, self._twist_type)
        if self._uses_rmw:
            attachment = RmwZenoh.attachment(self._sequence, time.time_ns(), self._gid)
            self._cmd_vel.put(payload, attachment=attachment)
        else:
            self._cmd_vel.put(payload)
        self._sequence += 1
        self._cmd_vel_sent.published += 1
