"""Zenoh sessions as zenav opens them: loopback peers, no multicast, endpoints from config or env.

Every zenav service and command is a Zenoh peer by default. ``zenav up`` is a router listening
on one well-known endpoint (``DEFAULT_ENDPOINT``), connected to another machine's router where
the config says so; each service and CLI command connects to it and also listens on an
ephemeral loopback port, so that gossip scouting (through the connected router, never
multicast) meshes the peers directly and a service that restarts rejoins. A Zenoh config file
(``deploy/zenoh/``, ``deploy/secure/``) adds what zenav's settings do not say: TLS, logins,
access control, another mode or other endpoints. Shared memory is off: on loopback it was not
measured to help messages of a few kilobytes (``zenav bench latency``), and it ties processes
to one host's segments.
"""

from __future__ import annotations

import json
import os
import re
import socket
from enum import StrEnum
from pathlib import Path

import msgspec
import zenoh

Session = zenoh.Session
"""A Zenoh session (for type hints where zenoh itself is not imported)."""

DEFAULT_ENDPOINT = "tcp/127.0.0.1:7448"
"""Where ``zenav up`` listens and every other command connects, unless told otherwise (7447 is
left to a Zenoh router, such as the one rmw_zenoh uses)."""

ROUTER_ENDPOINT = "tcp/0.0.0.0:7447"
"""Where a router listens unless told otherwise: every interface, Zenoh's port."""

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

    - ``mode``: ``peer``, ``client`` (through a router only) or ``router``; null: the config
      file's, else ``peer``.
    - ``connect``: endpoints to connect to; default ``[DEFAULT_ENDPOINT]``.
    - ``listen``: endpoints to listen on; default ``[LOOPBACK_EPHEMERAL]`` for a peer.
    - ``multicast``: multicast scouting (off: peers find each other only through ``connect``).
    - ``shared_memory``: Zenoh's shared-memory transport (off, see the module docstring).
    - ``config_file``: a full Zenoh json5 config to start from (TLS, authentication, access
      control; ``deploy/zenoh/``, ``deploy/secure/``). ``multicast`` and ``shared_memory`` are
      applied on top of it; ``mode``, ``connect`` and ``listen``, when null, are the file's, if
      it names them.
    - ``credentials``: a ``user:password`` file, one line a user (Zenoh's usrpwd dictionary): the
      session logs in with the line of its own name (the service's, ``cli`` for the commands,
      ``router`` for a router); a router also checks the users that connect to it against it.
    """

    mode: Mode | None = None
    connect: list[str] | None = None
    listen: list[str] | None = None
    multicast: bool = False
    shared_memory: bool = False
    config_file: str | None = None
    credentials: str | None = None


def _first(*choices: list[str] | None, last: list[str]) -> list[str]:
    """The first of ``choices`` given (an empty list is given: no endpoint), else ``last``."""
    for choice in choices:
        if choice is not None:
            return choice
    return last


def _env_endpoints(name: str) -> list[str] | None:
    value = os.environ.get(name, "").strip()
    return [e.strip() for e in value.split(",") if e.strip()] if value else None


def resolve(settings: ZenohSettings, *, environment: bool = True) -> ZenohSettings:
    """``settings`` with the mode and the endpoints filled in: the environment's endpoints
    (unless ``environment`` is off: a session to another network than zenav's), else the
    settings' own, else those its config file names, else zenav's defaults."""
    base = _read_config(settings.config_file) if settings.config_file else None
    named = json.loads(base.get_json("mode")) if base else None  # null: the file names none
    mode = settings.mode or (Mode(named) if named else Mode.PEER)
    connect = _first(
        _env_endpoints(CONNECT_ENV) if environment else None,
        settings.connect,
        _file_endpoints(base, "connect"),
        last=[] if mode is Mode.ROUTER else [DEFAULT_ENDPOINT],
    )
    listen = _first(
        _env_endpoints(LISTEN_ENV) if environment else None,
        settings.listen,
        _file_endpoints(base, "listen"),
        last=[ROUTER_ENDPOINT] if mode is Mode.ROUTER else [LOOPBACK_EPHEMERAL],
    )
    if mode is Mode.CLIENT:
        listen = []
    return msgspec.structs.replace(settings, mode=mode, connect=connect, listen=listen)


def _file_endpoints(base: zenoh.Config | None, kind: str) -> list[str] | None:
    """The ``connect`` or ``listen`` endpoints a config file names (None: it names none, and
    Zenoh's own defaults are not zenav's)."""
    if base is None:
        return None
    endpoints = json.loads(base.get_json(f"{kind}/endpoints"))
    default = json.loads(zenoh.Config().get_json(f"{kind}/endpoints"))
    return endpoints if isinstance(endpoints, list) and endpoints != default else None


def zenoh_config(
    settings: ZenohSettings, identity: str = "cli", *, environment: bool = True
) -> zenoh.Config:
    """The Zenoh config for ``settings`` (resolved with :func:`resolve`), for a session named
    ``identity`` (its user in ``settings.credentials``). A bad file raises
    :class:`TransportConfigError` naming it."""
    settings = resolve(settings, environment=environment)
    mode = settings.mode or Mode.PEER  # resolved: never None
    config = _read_config(settings.config_file) if settings.config_file else zenoh.Config()
    values: dict[str, object] = {
        "mode": mode.value,
        "connect/endpoints": settings.connect,
        "listen/endpoints": settings.listen,
        "scouting/multicast/enabled": settings.multicast,
        "transport/shared_memory/enabled": settings.shared_memory,
    }
    if settings.credentials:
        values["transport/auth/usrpwd"] = {
            "user": identity,
            "password": _password(settings.credentials, identity),
            "dictionary_file": settings.credentials if mode is Mode.ROUTER else None,
        }
    for key, value in values.items():
        try:
            config.insert_json5(key, json.dumps(value))
        except zenoh.ZError:  # only an endpoint (--connect, --listen, the environment) can fail
            given = ", ".join(map(str, value)) if isinstance(value, list) else str(value)
            raise TransportConfigError(
                f"{key.split('/')[0]} endpoint {given}: not <protocol>/<address>; write one "
                "such as tcp/127.0.0.1:7447"
            ) from None
    return config


class TransportConfigError(ValueError):
    """A Zenoh config or credentials file is unreadable or invalid; the message names it."""


FILE_KEYS = (
    *(f"transport/link/tls/{name}" for name in (
        "root_ca_certificate", "listen_private_key", "listen_certificate",
        "connect_private_key", "connect_certificate",
    )),
    "transport/auth/usrpwd/dictionary_file",
)  # fmt: skip
"""The keys of a Zenoh config that name files: relative, they resolve against its folder."""


def key_expression_problem(key: str) -> str | None:
    """Why ``key`` is no Zenoh key expression (None: it is one)."""
    try:
        zenoh.KeyExpr(key)
    except zenoh.ZError as error:
        return zenoh_reason(error)
    return None


def zenoh_reason(error: Exception) -> str:
    """Zenoh's error text on one line, without the Rust source path it ends with."""
    return " ".join(re.split(r"\s+at /", str(error))[0].split())


def _read_config(path: str) -> zenoh.Config:
    """The Zenoh config file at ``path``, the files it names resolved against its folder (as a
    zenav config's are), so that it works from any working directory."""
    try:
        config = zenoh.Config.from_file(path)
        for key in FILE_KEYS:
            named = json.loads(config.get_json(key))
            if isinstance(named, str) and not Path(named).is_absolute():
                config.insert_json5(key, json.dumps(str(Path(path).parent.resolve() / named)))
    except Exception as error:  # zenoh raises its own ZError for a missing or invalid file
        reason = zenoh_reason(error)
        raise TransportConfigError(
            f"{path}: zenoh config: {reason}; fix the file (keys: Zenoh's DEFAULT_CONFIG.json5)"
        ) from None
    return config


def _password(path: str, user: str) -> str:
    """``user``'s password in the ``user:password`` file at ``path``."""
    try:
        lines = Path(path).read_text().splitlines()
    except OSError as error:
        raise TransportConfigError(
            f"{path}: credentials: cannot read it ({error.strerror}); fix the path"
        ) from None
    for line in lines:
        name, sep, password = line.strip().partition(":")
        if sep and name == user:
            return password
    raise TransportConfigError(
        f"{path}: credentials: no line for user {user!r}; add one (deploy/secure/make-certs.sh)"
    )


def free_loopback_endpoint() -> str:
    """A loopback TCP endpoint on a port nobody listens on now (for a private ``zenav up``)."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{probe.getsockname()[1]}"


class SessionError(RuntimeError):
    """A session did not open: a client's router is unreachable, or refused it (its certificate
    or its password)."""


def open_session(
    settings: ZenohSettings, identity: str = "cli", *, environment: bool = True
) -> zenoh.Session:
    """Open a Zenoh session with ``settings``, as ``identity`` (see :func:`zenoh_config`);
    :class:`SessionError` if it cannot."""
    config = zenoh_config(settings, identity, environment=environment)
    try:
        return zenoh.open(config)
    except zenoh.ZError as error:
        resolved = resolve(settings, environment=environment)
        reason = zenoh_reason(error)
        if "Address already in use" in reason:
            where = ", ".join(resolved.listen or [])
            raise SessionError(
                f"{where}: cannot listen there as {identity!r}: the address is in use (another "
                "zenav up or router?); stop that one, or pick another endpoint with --listen"
            ) from None
        where = ", ".join(resolved.connect or resolved.listen or [])
        if "invalid port" in reason:
            raise SessionError(
                f"{where}: not an endpoint Zenoh can open ({reason}); give a port from 1 to "
                "65535, e.g. tcp/127.0.0.1:7447"
            ) from None
        raise SessionError(
            f"{where}: cannot open a Zenoh session as {identity!r} ({reason}); check that the "
            "router is up, and the certificate and credentials it expects"
        ) from None
