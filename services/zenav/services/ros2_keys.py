"""How ROS 2 topics appear on Zenoh: rmw_zenoh's key expressions, and zenoh-bridge-ros2dds'.

- **rmw_zenoh** (ROS 2's Zenoh middleware, Jazzy and Rolling): a topic's data is on
  ``<domain_id>/<topic>/<DDS type name>/RIHS01_<type hash>``; each sample carries an attachment of
  its sequence number, source timestamp (ns) and its publisher's 16-byte gid, serialized in
  Zenoh's own format; every node, publisher and subscription declares a liveliness token
  ``@ros2_lv/<domain_id>/<session id>/<node id>/<entity id>/<NN|MP|MS>/<enclave>/<namespace>/
  <node>[/<topic>/<type>/<type hash>/<QoS>]`` (``/`` in names written ``%``), which is what
  ``ros2 topic list`` and ``ros2 node list`` read. The gid is the XXH3-128 hash of that token.
- **zenoh-bridge-ros2dds** (a robot that stays on DDS): a topic's data is on its name without the
  leading slash, after the bridge's namespace; the bridge announces its routes with tokens
  ``@/<session id>/@ros2_lv/<MP|MS>/<key>/<type>/<QoS>`` (``/`` written ``§``), which other
  bridges read to create the matching DDS readers and writers.

Both carry CDR payloads. Pure: names and bytes only, no session.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum

import xxhash
from zenoh import ZBytes
from zenoh.ext import Int64, z_deserialize, z_serialize

from zenav.services.ros2_types import dds_name, type_hash

GID_BYTES = 16
NODE_NAME = "zenav_robot_bridge"
"""The ROS 2 node name zenav's robot bridge appears under."""


class Entity(StrEnum):
    """The kinds of ROS 2 graph entities zenav declares."""

    NODE = "NN"
    PUBLISHER = "MP"
    SUBSCRIPTION = "MS"


@dataclass(frozen=True)
class Qos:
    """The QoS of one of zenav's ROS 2 endpoints (always keep-last)."""

    reliable: bool = True
    transient_local: bool = False
    depth: int = 10


def resolve(namespace: str, topic: str) -> str:
    """A topic's full ROS 2 name: a relative name (``scan``) in ``namespace``, an absolute one
    (``/tf``) as it is."""
    if topic.startswith("/"):
        return topic
    return f"{namespace.rstrip('/')}/{topic}" if namespace.strip("/") else f"/{topic}"


class RmwZenoh:
    """rmw_zenoh's names in ROS domain ``domain_id`` for a node in ``namespace``."""

    ADMIN_SPACE = "@ros2_lv"
    DEFAULT_DEPTH = 42  # rmw_zenoh's default history depth, left out of a token's QoS

    def __init__(self, domain_id: int = 0, namespace: str = "/") -> None:
        self.domain_id = domain_id
        self.namespace = "/" + namespace.strip("/")

    def topic(self, name: str) -> str:
        return resolve(self.namespace, name)

    def data_key(self, topic: str, msgtype: str, *, any_hash: bool = False) -> str:
        """The key of ``topic``'s samples; ``any_hash`` matches every type hash (a robot of
        another distro, whose definitions are the same, still reaches zenav)."""
        digest = "*" if any_hash else type_hash(msgtype)
        return f"{self.domain_id}/{self.topic(topic).strip('/')}/{dds_name(msgtype)}/{digest}"

    def token(self, zid: str, entity_id: int, kind: Entity, topic: str = "",
              msgtype: str = "", qos: Qos | None = None) -> str:  # fmt: skip
        """The liveliness token of one of zenav's entities (node id 0; ``entity_id`` unique in
        the session, the node's own being 0)."""
        parts = [self.ADMIN_SPACE, str(self.domain_id), zid, "0", str(entity_id), kind.value,
                 _mangle("/"), _mangle(self.namespace), NODE_NAME]  # fmt: skip
        if kind is not Entity.NODE:
            parts += [_mangle(self.topic(topic)), dds_name(msgtype), type_hash(msgtype),
                      self.qos_key(qos or Qos())]  # fmt: skip
        return "/".join(parts)

    @classmethod
    def qos_key(cls, qos: Qos) -> str:
        """rmw_zenoh's compact QoS: reliability, durability, history and depth, deadline,
        lifespan and liveliness, each empty when it is rmw_zenoh's default."""
        reliability = "" if qos.reliable else "2"  # rmw_qos_reliability_policy_e
        durability = "1" if qos.transient_local else ""  # rmw_qos_durability_policy_e
        depth = "" if qos.depth == cls.DEFAULT_DEPTH else str(qos.depth)
        return f"{reliability}:{durability}:,{depth}:,:,:,,"

    @staticmethod
    def gid(token: str) -> bytes:
        """An entity's gid as rmw_zenoh derives it: XXH3-128 of its token, low half first."""
        return xxhash.xxh3_128_intdigest(token.encode()).to_bytes(GID_BYTES, "little")

    @staticmethod
    def attachment(sequence: int, source_timestamp_ns: int, gid: bytes) -> bytes:
        """A sample's attachment: sequence number, source timestamp (ns), publisher gid."""
        return z_serialize((Int64(sequence), Int64(source_timestamp_ns), gid)).to_bytes()

    @staticmethod
    def read_attachment(data: bytes) -> tuple[int, int, bytes]:
        """(sequence number, source timestamp ns, gid) of an attachment; ValueError if not one."""
        try:
            sequence, stamp, gid = z_deserialize(tuple[Int64, Int64, bytes], ZBytes(data))
        except Exception as error:  # zenoh raises its ZDeserializeError on short input
            raise ValueError(f"not an rmw_zenoh attachment ({error})") from None
        if len(gid) != GID_BYTES:
            raise ValueError(f"not an rmw_zenoh attachment (a {len(gid)}-byte gid)")
        return int(sequence), int(stamp), bytes(gid)


class ZenohBridge:
    """zenoh-bridge-ros2dds' names for a bridge of ROS namespace ``namespace``."""

    def __init__(self, namespace: str = "/") -> None:
        self.namespace = "/" + namespace.strip("/")

    def data_key(self, topic: str) -> str:
        """The key of ``topic`` (a full ROS name, or relative to the root) through the bridge."""
        name = resolve("/", topic).strip("/")
        prefix = self.namespace.strip("/")
        return f"{prefix}/{name}" if prefix else name

    def token(self, zid: str, kind: Entity, topic: str, msgtype: str, qos: Qos) -> str:
        """A bridge's route token for ``topic``, as another bridge reads it."""
        key = self.data_key(topic).replace("/", "§")
        return f"@/{zid}/@ros2_lv/{kind.value}/{key}/{msgtype.replace('/', '§')}/" + (
            self.qos_key(qos, msgtype)
        )

    @staticmethod
    def qos_key(qos: Qos, msgtype: str) -> str:
        """The bridge's QoS: keyless (ROS topics are), DDS reliability, durability and history
        kinds, and the user data ROS 2 (Iron on) writes, its type hash."""
        reliability = 1 if qos.reliable else 0  # DDS: BEST_EFFORT 0, RELIABLE 1
        durability = 1 if qos.transient_local else 0  # DDS: VOLATILE 0, TRANSIENT_LOCAL 1
        return f":{reliability}:{durability}:0,{qos.depth}:typehash={type_hash(msgtype)};"


def _mangle(name: str) -> str:
    return name.replace("/", "%")
