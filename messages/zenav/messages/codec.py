"""Encoding and decoding: msgpack on the wire, one exception for every bad message.

    payload = encode(scan)
    scan = decode(payload, LaserScan)   # MessageError (a ValueError) if it is not a valid one

Decoders are made once per type and reused (msgspec's encoders and decoders are thread-safe).
Unknown fields are ignored, so a message from a newer minor version decodes; a message of
another major schema version fails with :class:`SchemaVersionError`, which names it, even when
its fields no longer fit.
"""

from __future__ import annotations

import functools
from typing import Any, TypeVar

import msgspec
import numpy as np

from zenav.messages.common import SCHEMA_VERSION, Message

M = TypeVar("M", bound=Message)
Buffer = bytes | bytearray | memoryview


def _numpy_scalar(obj: object) -> object:
    """numpy scalars encode as the Python numbers they hold (msgspec takes Python's own only)."""
    if isinstance(obj, np.generic):
        return obj.item()
    raise TypeError(f"cannot encode objects of type {type(obj).__name__}")


_encoder = msgspec.msgpack.Encoder(enc_hook=_numpy_scalar)


class MessageError(ValueError):
    """A payload that is not a valid message of ``type_name``: ``reason`` says why."""

    def __init__(self, type_name: str, reason: str) -> None:
        super().__init__(f"invalid {type_name}: {reason}")
        self.type_name = type_name
        self.reason = reason


class SchemaVersionError(MessageError):
    """A message of a schema major ``version`` this zenav does not speak."""

    def __init__(self, type_name: str, version: int) -> None:
        super().__init__(
            type_name,
            f"schema version {version} is not supported (this zenav speaks {SCHEMA_VERSION}); "
            "upgrade the side that speaks the older version",
        )
        self.version = version


class _Versioned(msgspec.Struct):
    """Any message, read for its version alone."""

    schema_version: int | None = None


_version_decoder = msgspec.msgpack.Decoder(_Versioned)


def encode(msg: Message) -> bytes:
    """The msgpack encoding of ``msg``."""
    return _encoder.encode(msg)


@functools.cache
def _decoder(cls: type[M]) -> msgspec.msgpack.Decoder[M]:
    return msgspec.msgpack.Decoder(cls)


def decode(data: Buffer, cls: type[M]) -> M:
    """The message of type ``cls`` in ``data``; :class:`MessageError` for anything else
    (malformed or truncated msgpack, wrong types, out-of-range or inconsistent values) and its
    subclass :class:`SchemaVersionError` for a message of another major version."""
    try:
        msg = _decoder(cls).decode(data)
    except msgspec.DecodeError as exc:
        version = _version_of(data)
        if version is not None and version != SCHEMA_VERSION:
            raise SchemaVersionError(cls.__name__, version) from None
        raise MessageError(cls.__name__, str(exc)) from None
    if msg.schema_version != SCHEMA_VERSION:
        raise SchemaVersionError(cls.__name__, msg.schema_version)
    return msg


def _version_of(data: Buffer) -> int | None:
    """The integer ``schema_version`` of a msgpack map, or None if ``data`` has none."""
    try:
        return _version_decoder.decode(data).schema_version
    except msgspec.DecodeError:
        return None


def json_schema(cls: type[Message]) -> dict[str, Any]:
    """The JSON Schema (2020-12) of ``cls`` with every ``$ref`` resolved in place, for consumers
    that take one self-contained schema per channel (such as MCAP). Packed arrays show as
    base64 strings, as msgspec's JSON encoding gives them."""
    schema = msgspec.json.schema(cls)
    defs = schema.pop("$defs", {})

    def inline(node: Any) -> Any:
        if isinstance(node, dict):
            ref = node.get("$ref")
            if ref is not None:
                return inline(defs[ref.rsplit("/", 1)[-1]])
            return {key: inline(value) for key, value in node.items()}
        if isinstance(node, list):
            return [inline(value) for value in node]
        return node

    resolved: dict[str, Any] = inline(schema)
    return resolved
