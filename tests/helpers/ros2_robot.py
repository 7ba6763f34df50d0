"""A ROS 2 robot for the tests: the simulator's world, on Zenoh as rmw_zenoh or a DDS bridge has it.

``python -m helpers.ros2_robot SCENARIO ENDPOINT FLAVOUR`` (from tests/) listens on ENDPOINT as
a Zenoh router, as rmw_zenoh's router or zenoh-bridge-ros2dds does, and plays a robot there in
real time: each step of the scenario's world it publishes ``/odom`` and ``/tf`` (odom ->
base_link), and ``/scan`` when the lidar ticks, and once a latched ``/tf_static`` mounting the
laser through a two-link chain. It drives the world with the newest twist on ``cmd_vel``.

FLAVOUR ``rmw`` follows rmw_zenoh (ROS 2 Jazzy): keys ``0/<topic>/<DDS type>/<RIHS01 hash>``,
every sample with its attachment, liveliness tokens for the node and each endpoint; its cmd_vel
subscription takes only the exact Twist key, and drops a sample without a valid attachment, as
rmw_zenoh's does. FLAVOUR ``bridge`` follows zenoh-bridge-ros2dds: keys are the topic names and
routes are announced by the bridge's tokens. Payloads are CDR from mcap-ros2-support, not from
the library zenav uses, and the names and type hashes are written out here from ROS 2's and
rmw_zenoh's documentation, not taken from zenav. Stamps are ROS time: a 2025 epoch plus the
world's time.
"""

from __future__ import annotations

import argparse
import math
import signal
import threading
import time
from typing import Any

import zenoh
from mcap_ros2._dynamic import generate_dynamic, serialize_dynamic
from zenoh.ext import CacheConfig, Int64, declare_advanced_publisher, z_deserialize, z_serialize

from helpers.ros2_bags import (
    LASER_SCAN,
    ODOMETRY,
    TF_MESSAGE,
    TWIST,
    TWIST_STAMPED,
    quaternion,
    stamp,
)
from zenav.local.types import Twist2D
from zenav.services.sim_robot import SimRobot
from zenav.sim.scenario import load_scenario

EPOCH_NS = 1_750_000_000 * 1_000_000_000
HASHES = {  # ROS 2 Jazzy's RIHS01 type hashes (as `ros2 topic info -v` prints them)
    "sensor_msgs/msg/LaserScan": "64c191398013af96509d518dac71d5164f9382553fce5c1f8cca5be7924bd828",
    "nav_msgs/msg/Odometry": "3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0",
    "tf2_msgs/msg/TFMessage": "e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087",
    "geometry_msgs/msg/Twist": "9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a",
    "geometry_msgs/msg/TwistStamped": (
        "5f0fcd4f81d5d06ad9b4c4c63e3ea51b82d6ae4d0558f1d475229b1121db6f64"
    ),
}
DEFINITIONS = {
    "sensor_msgs/msg/LaserScan": LASER_SCAN,
    "nav_msgs/msg/Odometry": ODOMETRY,
    "tf2_msgs/msg/TFMessage": TF_MESSAGE,
    "geometry_msgs/msg/Twist": TWIST,
    "geometry_msgs/msg/TwistStamped": TWIST_STAMPED,
}
MOUNT_CHAIN = (("base_link", "laser_plate", 0.1, 0.0, math.pi / 2),
               ("laser_plate", "laser", 0.0, 0.1, -math.pi / 2))  # fmt: skip
"""base_link -> laser_plate -> laser: a turn and two offsets that bring the laser back onto the
base's centre, where the simulated lidar is."""


def encoder(msgtype: str) -> Any:
    return serialize_dynamic(msgtype, DEFINITIONS[msgtype])[msgtype]


def decoder(msgtype: str) -> Any:
    return generate_dynamic(msgtype, DEFINITIONS[msgtype])[msgtype]


def dds_name(msgtype: str) -> str:
    package, kind, name = msgtype.split("/")
    return f"{package}::{kind}::dds_::{name}_"


def rmw_key(domain: int, topic: str, msgtype: str) -> str:
    return f"{domain}/{topic.strip('/')}/{dds_name(msgtype)}/RIHS01_{HASHES[msgtype]}"


class Robot:
    """The robot's Zenoh side; see the module docstring."""

    def __init__(self, args: argparse.Namespace) -> None:
        self.rmw = args.flavour == "rmw"
        self.twist_type = f"geometry_msgs/msg/{args.twist}"
        self.namespace = args.namespace.strip("/")
        config = zenoh.Config()
        for key, value in (
            ("mode", '"router"'),
            ("listen/endpoints", f'["{args.endpoint}"]'),
            ("connect/endpoints", "[]"),
            ("scouting/multicast/enabled", "false"),
        ):
            config.insert_json5(key, value)  # fmt: skip
        self.session = zenoh.open(config)
        self.zid = str(self.session.info.zid())
        self.tokens: list[Any] = []
        self.sequence: dict[str, int] = {}
        self.gids: dict[str, bytes] = {}
        self.command = (0.0, 0.0)
        self.rejected = 0
        self.lock = threading.Lock()
        if self.rmw:
            self._token(f"@ros2_lv/0/{self.zid}/0/0/NN/%/%/turtlebot")
        self.publishers = {
            topic: self._publisher(topic, msgtype, entity)
            for entity, (topic, msgtype) in enumerate(
                [("scan", "sensor_msgs/msg/LaserScan"), ("odom", "nav_msgs/msg/Odometry"),
                 ("tf", "tf2_msgs/msg/TFMessage")], start=1)
        }  # fmt: skip
        self.gids["tf_static"] = (4).to_bytes(16, "little")
        self.static = declare_advanced_publisher(
            self.session, self._key("tf_static", "tf2_msgs/msg/TFMessage"),
            cache=CacheConfig(max_samples=1), publisher_detection=True,
        )  # fmt: skip
        self._announce("MP", 4, "tf_static", "tf2_msgs/msg/TFMessage", ":1:,1:,:,:,,")
        self.decode_twist = decoder(self.twist_type)
        self.encoders = {t: encoder(t) for t in DEFINITIONS}
        self.subscriber = self.session.declare_subscriber(
            self._key("cmd_vel", self.twist_type), self._on_cmd_vel
        )
        self._announce("MS", 5, "cmd_vel", self.twist_type, "::,10:,:,:,,")

    def _key(self, topic: str, msgtype: str) -> str:
        if self.rmw:
            return rmw_key(0, f"{self.namespace}/{topic}", msgtype)
        return f"{self.namespace}/{topic}".strip("/")

    def _token(self, key: str) -> None:
        self.tokens.append(self.session.liveliness().declare_token(key))

    def _announce(self, kind: str, entity: int, topic: str, msgtype: str, qos: str) -> None:
        if self.rmw:
            name = f"%{self.namespace}%{topic}" if self.namespace else f"%{topic}"
            self._token(f"@ros2_lv/0/{self.zid}/0/{entity}/{kind}/%/%/turtlebot/{name}/"
                        f"{dds_name(msgtype)}/RIHS01_{HASHES[msgtype]}/{qos}")  # fmt: skip
        else:
            key = self._key(topic, msgtype).replace("/", "§")
            self._token(f"@/{self.zid}/@ros2_lv/{kind}/{key}/{msgtype.replace('/', '§')}/:1:0:0,10")

    def _publisher(self, topic: str, msgtype: str, entity: int) -> Any:
        self._announce("MP", entity, topic, msgtype, "::,10:,:,:,,")
        self.gids[topic] = entity.to_bytes(16, "little")  # unique in the robot's graph
        return self.session.declare_publisher(self._key(topic, msgtype))

    def _on_cmd_vel(self, sample: zenoh.Sample) -> None:
        if self.rmw:
            try:
                attachment = sample.attachment
                assert attachment is not None
                _, _, gid = z_deserialize(tuple[Int64, Int64, bytes], attachment)
                assert len(gid) == 16
            except Exception:
                self.rejected += 1  # rmw_zenoh drops a sample without its attachment
                return
        message = self.decode_twist(sample.payload.to_bytes())
        twist = message.twist if hasattr(message, "twist") else message
        with self.lock:
            self.command = (float(twist.linear.x), float(twist.angular.z))

    def put(self, topic: str, msgtype: str, message: dict[str, Any], publisher: Any) -> None:
        payload = bytes(self.encoders[msgtype](message))
        if not self.rmw:
            publisher.put(payload)
            return
        sequence = self.sequence[topic] = self.sequence.get(topic, 0) + 1
        attachment = z_serialize((Int64(sequence), Int64(time.time_ns()), self.gids[topic]))
        publisher.put(payload, attachment=attachment)

    def latch_mount(self) -> None:
        transforms = [
            {"header": {"stamp": stamp(EPOCH_NS), "frame_id": parent}, "child_frame_id": child,
             "transform": {"translation": {"x": x, "y": y, "z": 0.2}, "rotation": quaternion(yaw)}}
            for parent, child, x, y, yaw in MOUNT_CHAIN
        ]  # fmt: skip
        self.put("tf_static", "tf2_msgs/msg/TFMessage", {"transforms": transforms}, self.static)

    def close(self) -> None:
        for token in self.tokens:
            token.undeclare()
        self.session.close()


def odometry(ns: int, pose: Any, twist: Any) -> dict[str, Any]:
    return {
        "header": {"stamp": stamp(ns), "frame_id": "odom"},
        "child_frame_id": "base_link",
        "pose": {"pose": {"position": {"x": pose.x, "y": pose.y, "z": 0.0},
                          "orientation": quaternion(pose.yaw)}, "covariance": [0.0] * 36},
        "twist": {"twist": {"linear": {"x": twist.v, "y": 0.0, "z": 0.0},
                            "angular": {"x": 0.0, "y": 0.0, "z": twist.omega}},
                  "covariance": [0.0] * 36},
    }  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scenario")
    parser.add_argument("endpoint")
    parser.add_argument("flavour", choices=["rmw", "bridge"])
    parser.add_argument("--twist", choices=["Twist", "TwistStamped"], default="Twist")
    parser.add_argument("--namespace", default="")
    args = parser.parse_args()
    stop = threading.Event()
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    robot = Robot(args)
    world = SimRobot(load_scenario(args.scenario))
    robot.latch_mount()
    print(f"robot {robot.zid} at {args.endpoint}", flush=True)
    due = time.monotonic()
    while not stop.is_set():
        sensing = world.sense()
        ns = EPOCH_NS + world.time_ns
        odom = sensing.odometry
        robot.put("odom", "nav_msgs/msg/Odometry", odometry(ns, odom.pose, odom.twist),
                  robot.publishers["odom"])  # fmt: skip
        tf = {"header": {"stamp": stamp(ns), "frame_id": "odom"}, "child_frame_id": "base_link",
              "transform": {"translation": {"x": odom.pose.x, "y": odom.pose.y, "z": 0.0},
                            "rotation": quaternion(odom.pose.yaw)}}  # fmt: skip
        robot.put("tf", "tf2_msgs/msg/TFMessage", {"transforms": [tf]}, robot.publishers["tf"])
        if sensing.scan is not None:
            scan = sensing.scan
            message = {
                "header": {"stamp": stamp(EPOCH_NS + scan.header.stamp), "frame_id": "laser"},
                "angle_min": scan.angle_min, "angle_max": scan.angle_max,
                "angle_increment": scan.angle_increment, "time_increment": 0.0,
                "scan_time": 0.1, "range_min": scan.range_min, "range_max": scan.range_max,
                "ranges": scan.ranges_array().tolist(), "intensities": [],
            }  # fmt: skip
            robot.put("scan", "sensor_msgs/msg/LaserScan", message, robot.publishers["scan"])
        due += world.dt
        stop.wait(max(due - time.monotonic(), 0.0))
        with robot.lock:
            v, omega = robot.command
        world.drive(Twist2D(v, omega))
    print(f"rejected {robot.rejected} cmd_vel samples", flush=True)
    robot.close()


if __name__ == "__main__":
    main()
