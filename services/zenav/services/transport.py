"""Zenoh sessions as zenav opens them: loopback peers, no multicast, endpoints from config or env.

Every zenav process is a Zenoh peer by default. ``zenav up`` listens on one well-known endpoint
(``DEFAULT_ENDPOINT``); each service and CLI command connects to it and also listens on an
ephemeral loopback port, so that gossip scouting (through the connected peer, never multicast)
meshes the peers directly and a service that restarts rejoins without a router. Shared memory is
off: on loopback it was not measured to help messages of a few kilobytes (``zenav bench
latency``), and it ties processes to one host's segments.
"""

from __future__ import annotations

import json
import os
import socket
from enum import StrEnum

import msgspec
import zenoh

Session = zenoh.Session
"""A Zenoh session (for type hints where zenoh itself is not imported)."""

DEFAULT_ENDPOINT = "tcp/127.0.0.1:7448"
"""Where ``zenav up`` listens and every other command connects, unless told otherwise (7447 is
left to a Zenoh router, such as the one rmw_zenoh uses)."""

LOOPBACK_EPHEMERAL = "tcp/127.0.0.1:0"
"""A peer's own listening endpoint: loopback, on a port the OS picks."""

CONNECT_ENV = "ZENAV_CONNECT"
"""Environment variable with comma-separated endpoints to connect to (overrides the config)."""
LISTEN_ENV = "ZENAV_LISTEN"
"""Environment variable with comma-separated endpoints to listen on (overrides the config)."""


class Mode(StrEnum):
    """Zenoh session modes zenav uses."""

    PEER = "peer"
    CLIENT = "client"
    ROUTER = "router"


class ZenohSettings(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """The ``zenoh:`` section of a zenav config.

    - ``mode``: ``peer`` (default), ``client`` (through a router only) or ``router``.
    - ``connect``: endpoints to connect to; default ``[DEFAULT_ENDPOINT]``.
    - ``listen``: endpoints to listen on; default ``[LOOPBACK_EPHEMERAL]`` for a peer.
    - ``multicast``: multicast scouting (off: peers find each other only through ``connect``).
    - ``shared_memory``: Zenoh's shared-memory transport (off, see the module docstring).
    - ``config_file``: a full Zenoh json5 config to start from (TLS, access control, ...); the
      settings above are applied on top of it.
    """

    mode: Mode = Mode.PEER
    connect: list[str] | None = None
    listen: list[str] | None = None
    multicast: bool = False
    shared_memory: bool = False
    config_file: str | None = None


def _env_endpoints(name: str) -> list[str] | None:
    value = os.environ.get(name, "").strip()
    return [e.strip() for e in value.split(",") if e.strip()] if value else None


def resolve(settings: ZenohSettings, *, environment: bool = True) -> ZenohSettings:
    """``settings`` with the environment's endpoints applied (unless ``environment`` is off:
    a session to another network than zenav's) and the defaults filled in."""
    connect = (environment and _env_endpoints(CONNECT_ENV)) or settings.connect
    listen = (environment and _env_endpoints(LISTEN_ENV)) or settings.listen
    if connect is None:
        connect = [] if settings.mode is Mode.ROUTER else [DEFAULT_ENDPOINT]
    if listen is None:
        listen = [DEFAULT_ENDPOINT] if settings.mode is Mode.ROUTER else [LOOPBACK_EPHEMERAL]
    if settings.mode is Mode.CLIENT:
        listen = []
    return msgspec.structs.replace(settings, connect=connect, listen=listen)


def zenoh_config(settings: ZenohSettings, *, environment: bool = True) -> zenoh.Config:
    """The Zenoh config for ``settings`` (resolved with :func:`resolve`)."""
    settings = resolve(settings, environment=environment)
    config = (
        zenoh.Config.from_file(settings.config_file) if settings.config_file else zenoh.Config()
    )
    values = {
        "mode": settings.mode.value,
        "connect/endpoints": settings.connect,
        "listen/endpoints": settings.listen,
        "scouting/multicast/enabled": settings.multicast,
        "scouting/gossip/enabled": True,
        "transport/shared_memory/enabled": settings.shared_memory,
    }
    for key, value in values.items():
        config.insert_json5(key, json.dumps(value))
    return config


def free_loopback_endpoint() -> str:
    """A loopback TCP endpoint on a port nobody listens on now (for a private ``zenav up``)."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{probe.getsockname()[1]}"


def open_session(settings: ZenohSettings, *, environment: bool = True) -> zenoh.Session:
    """Open a Zenoh session with ``settings`` (``environment``: see :func:`resolve`)."""
    return zenoh.open(zenoh_config(settings, environment=environment))
