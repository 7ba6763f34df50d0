"""The Zenoh options and sessions that every networked ``zenav`` command shares.

A command's session is a peer on loopback with multicast off unless a Zenoh config file says
otherwise; a bad file, or a session that cannot open, is one line on stderr and a non-zero exit.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from zenav.cli.common import fail

if TYPE_CHECKING:
    from zenav.services.transport import Session, ZenohSettings

DEFAULT_ENDPOINT = "tcp/127.0.0.1:7448"
"""Where ``zenav up`` listens and the other commands connect (zenav.services.transport's)."""


ConnectOption = Annotated[
    str | None,
    typer.Option(
        "--connect",
        help=f"Zenoh endpoint to connect to [default: the --zenoh-config file's, "
        f"else {DEFAULT_ENDPOINT}]",
    ),
]
ZenohConfigOption = Annotated[
    Path | None,
    typer.Option(
        "--zenoh-config", envvar="ZENAV_ZENOH_CONFIG",
        help="a Zenoh json5 config for the session (deploy/zenoh/, deploy/secure/)",
    ),
]  # fmt: skip
CredentialsOption = Annotated[
    Path | None,
    typer.Option(
        "--credentials", envvar="ZENAV_CREDENTIALS",
        help="a user:password file; the session logs in with its own name's line",
    ),
]  # fmt: skip


def client_settings(
    connect: str | None, zenoh_config: Path | None = None, credentials: Path | None = None
) -> ZenohSettings:
    """A CLI command's session: connecting to ``connect`` (None: the Zenoh config file's
    endpoints, else the default), from ``zenoh_config`` (its mode; without one, a peer),
    logging in as ``cli``; a bad file is a one-line error."""
    from zenav.services.transport import ZenohSettings

    settings = ZenohSettings(
        connect=[connect] if connect else None,
        config_file=str(zenoh_config) if zenoh_config else None,
        credentials=str(credentials) if credentials else None,
    )
    checked(settings, "cli")
    return settings


def checked(settings: ZenohSettings, identity: str) -> None:
    """Fail with one line if ``settings``' Zenoh config or credentials file is bad."""
    from zenav.services.transport import TransportConfigError, zenoh_config

    try:
        zenoh_config(settings, identity)
    except TransportConfigError as error:
        fail(str(error))


def opened(settings: ZenohSettings, code: int, identity: str = "cli") -> Session:
    """A session with ``settings``; one that cannot open is a one-line error, exit ``code``."""
    from zenav.services.transport import SessionError, open_session

    try:
        return open_session(settings, identity)
    except SessionError as error:
        fail(str(error), code)


def connected_to(settings: ZenohSettings) -> str:
    """Where a session with ``settings`` connects, for messages."""
    from zenav.services.transport import resolve

    return ", ".join(resolve(settings).connect or [])
