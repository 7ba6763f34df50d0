"""``zenav view`` as Foxglove sees it: a real WebSocket client speaking Foxglove's protocol
connects, finds the view channels advertised with their schemas, subscribes to the scan and
receives one, while services run on loopback."""

from __future__ import annotations

import asyncio
import json
import socket
import struct

import websockets
from helpers.up import services
from helpers.zenoh_net import eventually, zenav_process
from test_services import STATIC
from websockets.typing import Subprotocol

from zenav.services.transport import ZenohSettings, free_loopback_endpoint, open_session

SUBPROTOCOL = "foxglove.sdk.v1"
MESSAGE_DATA = 0x01
"""The opcode of a binary message holding one logged message."""


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


async def first_scan(port: int) -> tuple[dict[str, str], int, bytes]:
    """Connect, wait for the scan and tf views to be advertised, subscribe, return the advertised
    schemas by topic and the first message's subscription id and payload."""
    url = f"ws://127.0.0.1:{port}"
    async with websockets.connect(url, subprotocols=[Subprotocol(SUBPROTOCOL)]) as ws:
        assert ws.subprotocol == SUBPROTOCOL
        schemas: dict[str, str] = {}
        ids: dict[str, int] = {}
        wanted = {"/zenav/robot/view/scan", "/zenav/robot/view/tf"}  # created one after the other
        while not wanted <= set(ids):
            message = json.loads(await asyncio.wait_for(ws.recv(), 10.0))
            for channel in message.get("channels", []) if message["op"] == "advertise" else []:
                schemas[channel["topic"]] = channel["schemaName"]
                ids[channel["topic"]] = channel["id"]
        subscribe = {"id": 7, "channelId": ids["/zenav/robot/view/scan"]}
        await ws.send(json.dumps({"op": "subscribe", "subscriptions": [subscribe]}))
        while True:
            frame = await asyncio.wait_for(ws.recv(), 10.0)
            if isinstance(frame, bytes) and frame[0] == MESSAGE_DATA:
                _, subscription, _ = struct.unpack_from("<BIQ", frame)
                return schemas, subscription, frame[13:]


def test_a_foxglove_client_subscribes_and_receives_a_scan() -> None:
    port = free_port()
    with (
        services(STATIC, "--lockstep") as (endpoint, _),  # the held instant repeats its scan
        zenav_process(["view", "--port", str(port), "--connect", endpoint]) as view,
    ):
        assert eventually(lambda: "open it in Foxglove" in view.output(), 30.0), view.output()
        schemas, subscription, payload = asyncio.run(first_scan(port))
    assert schemas["/zenav/robot/view/scan"] == "foxglove.LaserScan"
    assert schemas["/zenav/robot/view/tf"] == "foxglove.FrameTransforms"
    assert subscription == 7 and len(payload) > 360 * 4  # hundreds of ranges, encoded


def test_a_view_that_hears_nothing_says_so() -> None:
    """A network with no robot on it: after 5 s (QUIET_S) ``zenav view`` warns, naming where it
    listens and the robot, and stops cleanly on Ctrl-C."""
    endpoint = free_loopback_endpoint()
    empty = open_session(ZenohSettings(connect=[], listen=[endpoint]))
    try:
        argv = ["view", "--port", str(free_port()), "--connect", endpoint, "--robot", "r9"]
        with zenav_process(argv) as view:
            assert eventually(lambda: "warning: nothing from" in view.output(), 30.0), view.output()
        assert "for robot 'r9'" in view.output() and "Traceback" not in view.output()
        assert view.process.returncode == 0
    finally:
        empty.close()
