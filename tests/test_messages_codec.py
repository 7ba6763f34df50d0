"""The codec: one error type for any bad payload, schema versions, forward compatibility, and
self-contained JSON schemas."""

from __future__ import annotations

import contextlib
import json
from typing import Any

import msgspec
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from messages_samples import HEADER, samples, scan

from zenav.messages import (
    SCHEMA_VERSION,
    CmdVel,
    Header,
    LaserScan,
    Message,
    MessageError,
    Odometry,
    SchemaVersionError,
    Twist,
    decode,
    encode,
    json_schema,
)

TYPES = sorted({type(msg) for msg in samples()}, key=lambda cls: cls.__name__)
ENCODED = [(type(msg), encode(msg)) for msg in samples()]


def test_the_version_travels_in_every_message() -> None:
    for cls, data in ENCODED:
        assert msgspec.msgpack.decode(data)["schema_version"] == SCHEMA_VERSION, cls


@pytest.mark.parametrize("version", [0, 2, 3])
def test_another_major_version_is_refused_by_name(version: int) -> None:
    fields = msgspec.msgpack.decode(encode(scan()))
    fields["schema_version"] = version
    with pytest.raises(SchemaVersionError) as info:
        decode(msgspec.msgpack.encode(fields), LaserScan)
    assert info.value.version == version
    assert info.value.reason == (
        f"schema version {version} is not supported (this zenav speaks {SCHEMA_VERSION}); "
        "upgrade the side that speaks the older version"
    )
    assert isinstance(info.value, MessageError)


def test_the_version_is_named_even_when_the_fields_no_longer_fit() -> None:
    """A future major version may retype fields: the version, not the field, is the reason."""
    data = msgspec.msgpack.encode({"schema_version": 3, "header": "2031-01-01", "twist": [1]})
    with pytest.raises(SchemaVersionError, match="schema version 3 is not supported"):
        decode(data, CmdVel)


def test_other_errors_are_not_version_errors() -> None:
    fields = msgspec.msgpack.decode(encode(scan()))
    fields["angle_increment"] = "fast"
    with pytest.raises(MessageError) as info:
        decode(msgspec.msgpack.encode(fields), LaserScan)
    assert not isinstance(info.value, SchemaVersionError)
    assert info.value.reason == "Expected `float`, got `str` - at `$.angle_increment`"
    assert str(info.value) == f"invalid LaserScan: {info.value.reason}"


def test_a_message_without_a_version_is_read_as_the_current_one() -> None:
    fields = msgspec.msgpack.decode(encode(scan()))
    del fields["schema_version"]
    assert decode(msgspec.msgpack.encode(fields), LaserScan) == scan()


class OlderCmdVel(Message, frozen=True, kw_only=True):
    """CmdVel as an older minor version of the schema knew it."""

    header: Header
    twist: Twist


class NewerCmdVel(OlderCmdVel, frozen=True, kw_only=True):
    """A minor addition: a new field with a default."""

    priority: int = 0
    source: str = "teleop"


def test_minor_additions_stay_decodable_both_ways() -> None:
    newer = NewerCmdVel(header=HEADER, twist=Twist(0.5, 0.1), priority=3)
    older = decode(encode(newer), OlderCmdVel)
    assert (older.header, older.twist) == (newer.header, newer.twist)
    assert decode(encode(newer), CmdVel).twist == Twist(0.5, 0.1)
    assert decode(encode(older), NewerCmdVel).priority == 0


@pytest.mark.parametrize(
    ("data", "reason"),
    [
        (b"", "Input data was truncated"),
        (b"\xc1", "invalid opcode"),
        (b"\x93\x01\x02\x03", "Expected `object`, got `array`"),
        (b"\x80", "Object missing required field `header`"),
        (encode(scan())[:-7], "Input data was truncated"),
        (encode(scan()) + b"\x00", "trailing characters"),
    ],
)
def test_malformed_payloads(data: bytes, reason: str) -> None:
    with pytest.raises(MessageError) as info:
        decode(data, LaserScan)
    assert reason in info.value.reason


@given(st.binary(max_size=200), st.sampled_from(TYPES))
def test_random_bytes_raise_only_message_error(data: bytes, cls: type[Message]) -> None:
    with contextlib.suppress(MessageError):
        decode(data, cls)


@settings(max_examples=300)
@given(st.sampled_from(ENCODED), st.data())
def test_corrupted_messages_raise_only_message_error(
    encoded: tuple[type[Message], bytes], data: st.DataObject
) -> None:
    """Flipped bytes and cuts anywhere in a valid message: decoded or rejected, never raised."""
    cls, payload = encoded
    corrupted = bytearray(payload)
    for _ in range(data.draw(st.integers(1, 4))):
        i = data.draw(st.integers(0, len(corrupted) - 1))
        corrupted[i] = data.draw(st.integers(0, 255))
    cut = data.draw(st.integers(0, len(corrupted)))
    with contextlib.suppress(MessageError):
        decode(bytes(corrupted[:cut]), cls)


def test_decode_accepts_any_buffer() -> None:
    data = encode(scan())
    assert decode(memoryview(data), LaserScan) == decode(bytearray(data), LaserScan) == scan()


def test_the_wrong_type_is_an_error_not_a_crash() -> None:
    with pytest.raises(MessageError, match="invalid Odometry: Object missing required field"):
        decode(encode(CmdVel(header=HEADER, twist=Twist())), Odometry)


def _refs(node: Any) -> list[str]:
    if isinstance(node, dict):
        return [node["$ref"]] if "$ref" in node else [r for v in node.values() for r in _refs(v)]
    if isinstance(node, list):
        return [r for v in node for r in _refs(v)]
    return []


@pytest.mark.parametrize("cls", TYPES, ids=lambda cls: cls.__name__)
def test_json_schemas_are_self_contained(cls: type[Message]) -> None:
    schema = json_schema(cls)
    assert _refs(schema) == [] and "$defs" not in schema
    assert schema["title"] == cls.__name__ and schema["type"] == "object"
    assert "schema_version" in schema["properties"]
    json.dumps(schema)


def test_json_schema_inlines_nested_types_with_their_constraints() -> None:
    schema = json_schema(Odometry)
    header = schema["properties"]["header"]
    assert header["title"] == "Header"
    assert header["properties"]["stamp"] == {"type": "integer", "minimum": 0}
    scan_schema = json_schema(LaserScan)["properties"]
    assert scan_schema["ranges"] == {"type": "string", "contentEncoding": "base64"}


def test_numpy_scalars_encode_as_the_numbers_they_hold() -> None:
    stamp: Any = np.int64(7)  # as a numpy computation hands them over, past the type hints
    omega: Any = np.float32(0.25)
    msg = CmdVel(header=Header(stamp=stamp), twist=Twist(np.float64(0.5), omega))
    assert decode(encode(msg), CmdVel) == CmdVel(header=Header(stamp=7), twist=Twist(0.5, 0.25))
    with pytest.raises(TypeError, match="cannot encode objects of type object"):
        encode(CmdVel(header=Header(stamp=object()), twist=Twist()))  # type: ignore[arg-type]


wire_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(-(2**63), 2**64 - 1)
    | st.floats()
    | st.text(max_size=8)
    | st.binary(max_size=40),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner),
    max_leaves=8,
)


@settings(max_examples=400)
@given(st.sampled_from(ENCODED), st.data(), wire_values)
def test_any_value_in_any_field_raises_only_message_error(
    encoded: tuple[type[Message], bytes], data: st.DataObject, value: Any
) -> None:
    """One field (at any depth) replaced by an arbitrary msgpack value."""
    cls, payload = encoded
    fields = msgspec.msgpack.decode(payload)
    node = fields
    while True:
        key = data.draw(st.sampled_from(sorted(node)))
        if not isinstance(node[key], dict) or not node[key] or data.draw(st.booleans()):
            break
        node = node[key]
    node[key] = value
    with contextlib.suppress(MessageError):
        decode(msgspec.msgpack.encode(fields), cls)
