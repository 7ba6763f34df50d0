"""A ROS 2 robot through the robot bridge: rmw_zenoh's and zenoh-bridge-ros2dds' Zenoh sides.

The robot is a process of its own (helpers.ros2_robot): the simulator's world on a Zenoh router
of its own, publishing CDR LaserScan, Odometry and tf exactly as rmw_zenoh or the DDS bridge
would, and driven by the twist it receives. zenav runs as ``zenav up --backend ... --robot-connect``
(or the robot bridge alone) on another endpoint. The bytes zenav sends are checked with
mcap-ros2-support's decoder, not with the library zenav encodes them with.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pytest
import xxhash
import zenoh
from helpers.ros2_robot import EPOCH_NS, HASHES, decoder, encoder, rmw_key
from helpers.zenoh_net import REPO, eventually, run_zenav, stop, zenav_process
from zenoh.ext import Int64, z_deserialize

from zenav.messages import CmdVel, Header, LaserScan, Twist, decode, encode
from zenav.messages.keys import RobotKeys
from zenav.services import ros2_types
from zenav.services.client import Client
from zenav.services.config import ConfigError, load_config
from zenav.services.ros2_keys import Entity, Qos, RmwZenoh, ZenohBridge
from zenav.services.transport import Mode, ZenohSettings, free_loopback_endpoint, open_session
from zenav.sim.scenario import load_scenario

STATIC = REPO / "scenarios" / "generated" / "gen002_room_00_static.yaml"
BACKENDS = {"rmw": "ros2-rmw-zenoh", "bridge": "ros2-zenoh-bridge"}
TWIST = "geometry_msgs/msg/Twist"
TWIST_STAMPED = "geometry_msgs/msg/TwistStamped"
SERVICES = 4


@contextmanager
def robot(flavour: str) -> Iterator[tuple[str, zenoh.Session, subprocess.Popen[bytes]]]:
    """The tests' ROS 2 robot on a free endpoint, with a session of the test's own joined to
    it, once the robot's tokens are seen there."""
    endpoint = free_loopback_endpoint()
    argv = [sys.executable, "-m", "helpers.ros2_robot", str(STATIC), endpoint, flavour]
    with tempfile.TemporaryFile() as log:
        process = subprocess.Popen(argv, cwd=REPO / "tests", stdout=log, stderr=subprocess.STDOUT)
        session = open_session(ZenohSettings(connect=[endpoint]))
        try:
            pattern = "@ros2_lv/**" if flavour == "rmw" else "@/*/@ros2_lv/**"
            assert eventually(lambda: bool(tokens(session, pattern)), 30.0), _read(log)
            yield endpoint, session, process
        finally:
            session.close()
            stop(process)
            process.output = _read(log)  # type: ignore[attr-defined]


def _read(log: Any) -> str:
    log.seek(0)
    return str(log.read().decode(errors="replace"))


def tokens(session: zenoh.Session, pattern: str) -> list[str]:
    """The liveliness tokens alive under ``pattern``."""
    return [str(r.ok.key_expr) for r in session.liveliness().get(pattern, timeout=2.0) if r.ok]


class Capture:
    """Every sample on a key of the robot's network: arrival (monotonic), payload, attachment."""

    def __init__(self, session: zenoh.Session, key: str) -> None:
        self.samples: list[tuple[float, bytes, bytes | None]] = []
        self._subscriber = session.declare_subscriber(key, self._on_sample)

    def _on_sample(self, sample: zenoh.Sample) -> None:
        attachment = sample.attachment.to_bytes() if sample.attachment is not None else None
        self.samples.append((time.monotonic(), sample.payload.to_bytes(), attachment))


def robot_config(path: Path) -> Path:
    """A real robot's services config for the scenario's robot: its map, footprint, limits and
    control period, no scenario."""
    spec = load_scenario(STATIC)
    r = spec.robot
    path.write_text(
        f"map: {{file: {spec.map_path}}}\n"
        f"robot: {{radius: {r.radius}, max_speed: {r.max_speed}, max_yaw_rate: {r.max_yaw_rate}, "
        f"max_accel: {r.max_accel}, max_yaw_accel: {r.max_yaw_accel}}}\n"
        f"local_apf: {{control_period_s: {spec.dt}}}\n"
    )
    return path


@pytest.mark.parametrize("flavour", ["rmw", "bridge"])
def test_a_mission_through_a_ros2_robot_reaches_its_goal(flavour: str, tmp_path: Path) -> None:
    """zenav drives the robot to the scenario's goal; what it sent on cmd_vel is the ROS 2
    Twist, on the key (and, with rmw_zenoh, with the attachment) the robot's subscriber takes,
    from a publisher that ROS 2's graph lists; the scan zenav got was mounted by /tf_static.
    With rmw_zenoh the services run as on a real robot, from a config without a scenario."""
    spec = load_scenario(STATIC)
    with robot(flavour) as (robot_endpoint, robot_side, process):
        key = rmw_key(0, "cmd_vel", TWIST) if flavour == "rmw" else "cmd_vel"
        sent = Capture(robot_side, key)
        listen = free_loopback_endpoint()
        setup = (["--config", str(robot_config(tmp_path / "robot.yaml"))] if flavour == "rmw"
                 else ["--scenario", str(STATIC)])  # fmt: skip
        argv = ["up", *setup, "--listen", listen,
                "--backend", BACKENDS[flavour], "--robot-connect", robot_endpoint]  # fmt: skip
        with zenav_process(argv) as up:
            zenav_side = open_session(ZenohSettings(connect=[listen]))
            scans: list[LaserScan] = []
            zenav_side.declare_subscriber(
                RobotKeys().scan, lambda s: scans.append(decode(s.payload.to_bytes(), LaserScan))
            )
            with Client(zenav_side, "robot") as client:
                key = RobotKeys().any_health
                assert eventually(lambda: len(client.live_services(key)) == SERVICES, 60.0), (
                    up.output()
                )
            x, y = spec.goal
            done = run_zenav("goal", str(x), str(y), "--tolerance", str(spec.goal_tolerance),
                             "--wait", "--json", "--connect", listen)  # fmt: skip
            robot_zid = str(robot_side.info.routers_zid()[0])
            pattern = "@ros2_lv/**" if flavour == "rmw" else "@/*/@ros2_lv/**"
            zenav_tokens: list[str] = []

            def zenav_seen() -> bool:  # a liveliness query on a loaded machine may come back short
                zenav_tokens[:] = [
                    t for t in tokens(robot_side, pattern) if f"/{robot_zid}/" not in t
                ]
                return any("/MP/" in t for t in zenav_tokens)

            eventually(zenav_seen, 15.0, poll_s=0.5)
            zenav_side.close()
    assert done.returncode == 0, done.stdout + done.stderr + up.output()
    assert json.loads(done.stdout)["outcome"] == "reached"
    assert "rejected 0 cmd_vel samples" in process.output  # type: ignore[attr-defined]

    twists = [decoder(TWIST)(payload) for _, payload, _ in sent.samples]
    assert max(t.linear.x for t in twists) > 0.1
    assert (twists[-1].linear.x, twists[-1].angular.z) == (0.0, 0.0)  # stopped at the goal
    assert scans and all(s.header.frame_id == "laser" for s in scans)
    assert all(abs(s.mount.x) < 1e-9 and abs(s.mount.y) < 1e-9 and abs(s.mount.yaw) < 1e-9
               for s in scans if s.mount is not None)  # fmt: skip
    if flavour == "rmw":
        _check_rmw_zenoh(sent, zenav_tokens)
    else:
        cmd_vel = [t for t in zenav_tokens if "/@ros2_lv/MP/cmd_vel/" in t]
        assert len(cmd_vel) == 1 and "/geometry_msgs§msg§Twist/" in cmd_vel[0]
        kinds = {" ".join(t.split("/")[3:5]) for t in zenav_tokens}
        assert {"MS scan", "MS odom", "MS tf", "MS tf_static", "MP cmd_vel"} <= kinds


def _check_rmw_zenoh(sent: Capture, zenav_tokens: list[str]) -> None:
    """zenav is a ROS 2 node with a cmd_vel publisher, and every sample carries rmw_zenoh's
    attachment: consecutive sequence numbers, and the gid rmw_zenoh derives from the token."""
    assert sum(t.endswith("/0/0/NN/%/%/zenav_robot_bridge") for t in zenav_tokens) == 1
    publisher = [t for t in zenav_tokens if "/MP/" in t]
    assert len(publisher) == 1
    assert publisher[0].endswith(
        f"/MP/%/%/zenav_robot_bridge/%cmd_vel/geometry_msgs::msg::dds_::Twist_/"
        f"RIHS01_{HASHES[TWIST]}/::,10:,:,:,,"
    )
    subscribed = {t.split("/")[9] for t in zenav_tokens if "/MS/" in t}
    assert subscribed == {"%scan", "%odom", "%tf", "%tf_static"}
    gid = xxhash.xxh3_128_intdigest(publisher[0].encode()).to_bytes(16, "little")
    attachments = [a for _, _, a in sent.samples]
    assert all(a is not None and len(a) == 8 + 8 + 1 + 16 for a in attachments)
    read = [z_deserialize(tuple[Int64, Int64, bytes], zenoh.ZBytes(a)) for a in attachments]
    assert [s for s, _, _ in read] == list(range(read[0][0], read[0][0] + len(read)))
    assert all(g == gid for _, _, g in read)
    assert all(abs(stamp - time.time_ns()) < 600e9 for _, stamp, _ in read)  # system time, ns


def test_a_stale_command_stops_the_robot_with_a_zero_twist(tmp_path: Path) -> None:
    """Through a namespaced bridge, to a robot taking TwistStamped: zenav's cmd_vel goes out
    stamped as it came, and when nothing renews it the robot gets zero after the deadman time;
    a malformed scan from the robot is dropped and counted."""
    config = tmp_path / "robot.yaml"
    config.write_text("robot_bridge:\n  backend: ros2-zenoh-bridge\n  deadman_s: 0.25\n"
                      "  ros2: {namespace: /tb4, twist: TwistStamped}\n")  # fmt: skip
    robot_endpoint, zenav_endpoint = free_loopback_endpoint(), free_loopback_endpoint()
    robot_side = open_session(ZenohSettings(mode=Mode.ROUTER, connect=[], listen=[robot_endpoint]))
    zenav_side = open_session(ZenohSettings(connect=[], listen=[zenav_endpoint]))
    sent = Capture(robot_side, "tb4/cmd_vel")
    argv = ["run", "robot-bridge", "--config", str(config), "--connect", zenav_endpoint,
            "--robot-connect", robot_endpoint]  # fmt: skip
    keys = RobotKeys()
    try:
        with zenav_process(argv) as bridge, Client(zenav_side, "robot") as client:
            health = keys.health("robot-bridge")
            assert eventually(lambda: client.live_services(keys.any_health) == [health], 60.0)
            route = "@/*/@ros2_lv/MP/tb4§cmd_vel/geometry_msgs§msg§TwistStamped/**"
            assert eventually(lambda: bool(tokens(robot_side, route)), 10.0), bridge.output()
            command = CmdVel(header=Header(stamp=EPOCH_NS + 123), twist=Twist(0.3, 0.1))
            zenav_side.put(keys.cmd_vel, encode(command))
            assert eventually(lambda: len(sent.samples) >= 2, 10.0), bridge.output()
            robot_side.put("tb4/scan", b"\x00\x01\x00\x00 not a LaserScan")

            def rejected() -> bool:
                found = client.health(health, 2.0)
                return bool(found) and any(
                    "tb4/scan" in key and c.rejected >= 1 for key, c in found[0].keys.items()
                )

            assert eventually(rejected, 10.0), bridge.output()
            assert bridge.alive()
    finally:
        zenav_side.close()
        robot_side.close()
    (moved_at, moving, _), (stopped_at, stopped, _) = sent.samples[:2]
    first, zero = decoder(TWIST_STAMPED)(moving), decoder(TWIST_STAMPED)(stopped)
    assert (first.twist.linear.x, first.twist.angular.z) == (0.3, 0.1)
    assert first.header.stamp.sec * 10**9 + first.header.stamp.nanosec == EPOCH_NS + 123
    assert first.header.frame_id == "base_link"
    assert (zero.twist.linear.x, zero.twist.angular.z) == (0.0, 0.0)
    # sent 0.25 to 0.30 s after the command (the deadman, checked five times per period); seen
    # here give or take the two samples' transport times
    assert 0.2 <= stopped_at - moved_at < 2.0


def test_type_hashes_and_names_are_ros2_jazzys() -> None:
    for msgtype, digest in HASHES.items():
        assert ros2_types.type_hash(msgtype) == f"RIHS01_{digest}"
    assert ros2_types.dds_name(TWIST) == "geometry_msgs::msg::dds_::Twist_"
    assert RmwZenoh(3, "/tb4").data_key("cmd_vel", TWIST) == rmw_key(3, "tb4/cmd_vel", TWIST)
    assert ZenohBridge("/tb4").data_key("/tf") == "tb4/tf"  # the bridge prefixes absolute names


def test_tokens_and_attachments_are_rmw_zenohs() -> None:
    """A publisher's token as rmw_zenoh writes one (as in ``ros2 topic list``'s graph), and an
    attachment of i64 sequence, i64 timestamp and a 16-byte sequence."""
    token = RmwZenoh(0, "/").token("6eeb7dddf6026d46786c8f11706568af", 11, Entity.PUBLISHER,
                                   "/chatter", "std_msgs/msg/String", Qos(depth=7))  # fmt: skip
    assert token == (
        "@ros2_lv/0/6eeb7dddf6026d46786c8f11706568af/0/11/MP/%/%/zenav_robot_bridge/%chatter/"
        "std_msgs::msg::dds_::String_/RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259"
        "e948f6b1a18/::,7:,:,:,,"
    )
    assert RmwZenoh.qos_key(Qos(transient_local=True, depth=1)) == ":1:,1:,:,:,,"
    gid = RmwZenoh.gid(token)
    data = RmwZenoh.attachment(7, 1_750_000_000_000_000_000, gid)
    assert data == (7).to_bytes(8, "little") + (1_750_000_000 * 10**9).to_bytes(8, "little") + (
        b"\x10" + gid
    )
    assert RmwZenoh.read_attachment(data) == (7, 1_750_000_000 * 10**9, gid)
    with pytest.raises(ValueError, match="attachment"):
        RmwZenoh.read_attachment(data[:20])


def test_twist_stamped_bytes_decode_with_another_cdr_library() -> None:
    message = ros2_types.twist(0.4, -0.2, stamp_ns=EPOCH_NS + 5, frame_id="base_footprint")
    data = ros2_types.encode(message, TWIST_STAMPED)
    decoded = decoder(TWIST_STAMPED)(data)
    assert (decoded.twist.linear.x, decoded.twist.angular.z) == (0.4, -0.2)
    assert decoded.header.frame_id == "base_footprint" and decoded.header.stamp.nanosec == 5
    twist = {"linear": {"x": 0.4, "y": 0.0, "z": 0.0}, "angular": {"x": 0.0, "y": 0.0, "z": -0.2}}
    assert ros2_types.encode(ros2_types.twist(0.4, -0.2), TWIST) == bytes(encoder(TWIST)(twist))


def test_a_bad_backend_or_twist_names_the_field(tmp_path: Path) -> None:
    done = run_zenav("up", "--scenario", str(STATIC), "--backend", "warp")
    assert done.returncode == 2 and "backend: unknown backend 'warp'" in done.stderr + done.stdout
    bad = tmp_path / "bad.yaml"
    bad.write_text("robot_bridge: {ros2: {twist: Wrench}}\n")
    with pytest.raises(ConfigError, match=r"robot_bridge\.ros2\.twist"):
        load_config(bad)
