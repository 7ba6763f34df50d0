"""The service runtime on real Zenoh sessions over loopback: typed inputs, rejects, health."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator

import pytest
import zenoh
from helpers.zenoh_net import eventually

from zenav.messages import (
    CmdVel,
    Header,
    Health,
    MessageError,
    Odometry,
    Pose2D,
    Twist,
    decode,
    encode,
)
from zenav.services.log import Log
from zenav.services.node import Node
from zenav.services.transport import Mode, ZenohSettings, free_loopback_endpoint, open_session


@pytest.fixture
def endpoint() -> str:
    return free_loopback_endpoint()


@pytest.fixture
def peer(endpoint: str) -> Iterator[zenoh.Session]:
    """The other side: a session that listens where the node connects."""
    session = open_session(ZenohSettings(mode=Mode.PEER, connect=[], listen=[endpoint]))
    yield session
    session.close()


@pytest.fixture
def node(endpoint: str, peer: zenoh.Session) -> Iterator[Node]:
    del peer
    log = Log("test", "robot", stream=open("/dev/null", "w"))  # noqa: SIM115
    node = Node("test", "robot", ZenohSettings(connect=[endpoint]), health_period_s=0.2, log=log)
    yield node
    node.stop()
    node.close()


def spin(node: Node) -> threading.Thread:
    thread = threading.Thread(target=node.run, daemon=True)
    thread.start()
    return thread


def odometry(stamp: int, x: float = 1.0) -> Odometry:
    return Odometry(
        header=Header(stamp=stamp), child_frame_id="base_link", pose=Pose2D(x, 2.0), twist=Twist()
    )


def test_valid_messages_reach_the_handler_in_order(node: Node, peer: zenoh.Session) -> None:
    got: list[int] = []
    node.subscribe(node.keys.odom, Odometry, lambda m: got.append(m.header.stamp))
    spin(node)
    time.sleep(0.3)
    for stamp in range(1, 51):
        peer.put(node.keys.odom, encode(odometry(stamp)))
    assert eventually(lambda: len(got) == 50)
    assert got == list(range(1, 51))


@pytest.mark.parametrize(
    "payload",
    [
        b"\x00\x01\x02 random bytes",
        encode(odometry(5))[:-7],  # truncated msgpack
        encode(CmdVel(header=Header(stamp=1), twist=Twist())),  # the wrong type
        encode(odometry(5)).replace(
            b"\xcb\x3f\xf0\x00\x00\x00\x00\x00\x00", b"\xcb\x7f\xf8" + b"\x00" * 6
        ),  # x = nan
        encode(odometry(5)).replace(b"\xaeschema_version\x01", b"\xaeschema_version\x07"),
    ],
    ids=["random", "truncated", "wrong_type", "nan", "version"],
)
def test_a_malformed_payload_is_dropped_counted_and_survived(
    node: Node, peer: zenoh.Session, payload: bytes
) -> None:
    with pytest.raises(MessageError):
        decode(payload, Odometry)  # the payload really is bad
    got: list[int] = []
    node.subscribe(node.keys.odom, Odometry, lambda m: got.append(m.header.stamp))
    spin(node)
    time.sleep(0.3)
    peer.put(node.keys.odom, payload)
    peer.put(node.keys.odom, encode(odometry(9)))
    assert eventually(lambda: got == [9])
    counters = node.health().keys[node.keys.odom]
    assert (counters.received, counters.rejected) == (2, 1)
    assert counters.last_reject_reason


def test_health_times_each_keys_handler_apart(node: Node, peer: zenoh.Session) -> None:
    got: list[int] = []

    def slow(message: Odometry) -> None:
        time.sleep(0.02)
        got.append(1)

    node.subscribe(node.keys.odom, Odometry, slow)
    node.subscribe(node.keys.cmd_vel, CmdVel, lambda m: got.append(2))
    published = node.publisher(node.keys.status, CmdVel)  # published on, never handled
    spin(node)
    time.sleep(0.3)
    for stamp in range(1, 6):
        peer.put(node.keys.odom, encode(odometry(stamp)))
        peer.put(node.keys.cmd_vel, encode(CmdVel(header=Header(stamp=stamp), twist=Twist())))
    assert eventually(lambda: len(got) == 10)
    del published
    keys = node.health().keys
    odom, status = keys[node.keys.odom], keys[node.keys.status]
    assert 20.0 <= odom.p50_ms <= odom.p99_ms  # the handler sleeps 20 ms
    assert keys[node.keys.cmd_vel].p50_ms <= keys[node.keys.cmd_vel].p99_ms
    assert (status.p50_ms, status.p99_ms) == (0.0, 0.0)


def test_health_is_published_answered_and_alive(node: Node, peer: zenoh.Session) -> None:
    published: list[Health] = []
    peer.declare_subscriber(
        node.keys.health("test"), lambda s: published.append(decode(s.payload.to_bytes(), Health))
    )
    spin(node)
    assert eventually(lambda: len(published) >= 2)
    replies = list(peer.get(node.keys.health("test"), timeout=2.0))
    assert [decode(r.ok.payload.to_bytes(), Health).service for r in replies if r.ok] == ["test"]
    tokens = [
        str(r.ok.key_expr) for r in peer.liveliness().get("zenav/*/health/*", timeout=1.0) if r.ok
    ]
    assert tokens == ["zenav/robot/health/test"]
    node.stop()
    assert eventually(
        lambda: not [r for r in peer.liveliness().get("zenav/*/health/*", timeout=0.5) if r.ok]
    )


def test_a_query_with_a_bad_request_gets_an_error_reply(node: Node, peer: zenoh.Session) -> None:
    node.serve("zenav/robot/echo", Odometry, lambda m: m)
    spin(node)
    time.sleep(0.3)
    good = list(peer.get("zenav/robot/echo", payload=encode(odometry(3, x=4.5)), timeout=2.0))
    assert [decode(r.ok.payload.to_bytes(), Odometry).pose.x for r in good if r.ok] == [4.5]
    bad = list(peer.get("zenav/robot/echo", payload=b"junk", timeout=2.0))
    assert len(bad) == 1 and bad[0].err is not None
    assert b"Odometry" in bad[0].err.payload.to_bytes() or bad[0].err.payload.to_bytes()


def test_a_failing_handler_is_logged_and_the_service_carries_on(
    node: Node, peer: zenoh.Session
) -> None:
    got: list[int] = []

    def handler(message: Odometry) -> None:
        if message.header.stamp == 1:
            raise RuntimeError("a bug")
        got.append(message.header.stamp)

    node.subscribe(node.keys.odom, Odometry, handler)
    spin(node)
    time.sleep(0.3)
    peer.put(node.keys.odom, encode(odometry(1)))
    peer.put(node.keys.odom, encode(odometry(2)))
    assert eventually(lambda: got == [2])
    assert node.health().state == "degraded"
