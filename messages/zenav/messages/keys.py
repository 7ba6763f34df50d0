"""The key-expression layout: one namespace per robot, so robots share a Zenoh network.

    zenav/<robot>/scan  odom  cmd_vel  goal  cancel  route  status  obstacles  clock  truth  step
    zenav/<robot>/health/<service>
    zenav/<robot>/map   (queryable: replies OccupancyGrid)
    zenav/<robot>/plan  (queryable: PlanRequest in, PlanResult out)

A service shared by several robots declares the wildcard forms (:data:`ANY_PLAN`,
:data:`ANY_MAP`, :data:`ANY_HEALTH`) and reads the robot from each key with :func:`robot_of`.
Names are single key chunks: a robot or service name holding ``/``, ``*``, ``$``, ``#`` or
``?`` (or empty) could reach into another robot's keys, so it is refused.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from zenav.messages.common import Message
from zenav.messages.health import Health
from zenav.messages.maps import OccupancyGrid
from zenav.messages.navigation import NavigationStatus, TrackedObstacles
from zenav.messages.planning import CancelGoal, Goal, PlanRequest, PlanResult, Route
from zenav.messages.sensors import Clock, CmdVel, GroundTruth, LaserScan, Odometry, Step

PREFIX = "zenav"
DEFAULT_ROBOT = "robot"
HEALTH = "health"
FORBIDDEN = "/*$#?"
"""Characters no robot or service name may hold: Zenoh's separator, wildcards and reserved."""

TOPICS: dict[str, type[Message]] = {
    "scan": LaserScan,
    "odom": Odometry,
    "cmd_vel": CmdVel,
    "goal": Goal,
    "cancel": CancelGoal,
    "route": Route,
    "status": NavigationStatus,
    "obstacles": TrackedObstacles,
    "clock": Clock,
    "truth": GroundTruth,
    "step": Step,
}
"""Each topic of a robot's namespace and the message published on it."""

QUERYABLES: dict[str, tuple[type[Message] | None, type[Message]]] = {
    "map": (None, OccupancyGrid),
    "plan": (PlanRequest, PlanResult),
}
"""Each queryable: the query's payload (None: an empty query) and the reply."""


def check_name(name: str, what: str = "robot") -> str:
    """``name`` if it is a valid robot (or service) name: one non-empty key chunk, no wildcard."""
    if not name:
        raise ValueError(f"{what} name must not be empty")
    bad = sorted(set(name) & set(FORBIDDEN))
    if bad:
        raise ValueError(f"{what} name {name!r} must not contain {' '.join(bad)}")
    return name


@dataclass(frozen=True)
class Channel:
    """One key of a robot's namespace: its ``name``, key expression, the message on it (for a
    queryable, the reply) and, for a queryable, the query payload (None when empty)."""

    name: str
    key: str
    message_type: type[Message]
    kind: Literal["topic", "queryable"] = "topic"
    request_type: type[Message] | None = None


class _Key:
    """The key ``zenav/<robot>/<attribute name>`` of a :class:`RobotKeys`, as an attribute."""

    def __set_name__(self, owner: type, name: str) -> None:
        self.name = name

    def __get__(self, keys: RobotKeys, owner: type | None = None) -> str:
        return f"{keys.prefix}/{self.name}"


@dataclass(frozen=True)
class RobotKeys:
    """Every key expression of robot ``robot``: ``RobotKeys("a").scan == "zenav/a/scan"``."""

    robot: str = DEFAULT_ROBOT

    scan = _Key()
    odom = _Key()
    cmd_vel = _Key()
    goal = _Key()
    cancel = _Key()
    route = _Key()
    status = _Key()
    obstacles = _Key()
    clock = _Key()
    truth = _Key()
    step = _Key()
    map = _Key()
    plan = _Key()

    def __post_init__(self) -> None:
        check_name(self.robot, "robot")

    @property
    def prefix(self) -> str:
        return f"{PREFIX}/{self.robot}"

    def health(self, service: str) -> str:
        """The health key of ``service`` (``zenav/<robot>/health/<service>``)."""
        return f"{self.prefix}/{HEALTH}/{check_name(service, 'service')}"

    @property
    def any_health(self) -> str:
        """Every service's health key of this robot (``zenav/<robot>/health/*``)."""
        return f"{self.prefix}/{HEALTH}/*"

    def channels(self) -> tuple[Channel, ...]:
        """Every key and its message type, the health channel as :attr:`any_health`; for a
        recorder, a bridge or a fuzzer that walks the whole namespace."""
        topics = [Channel(name, f"{self.prefix}/{name}", cls) for name, cls in TOPICS.items()]
        queryables = [
            Channel(name, f"{self.prefix}/{name}", reply, "queryable", request)
            for name, (request, reply) in QUERYABLES.items()
        ]
        return (*topics, Channel(HEALTH, self.any_health, Health), *queryables)


def any_robot(name: str) -> str:
    """The key expression of ``name`` for every robot: ``zenav/*/<name>``."""
    return f"{PREFIX}/*/{name}"


ANY_MAP = any_robot("map")
ANY_PLAN = any_robot("plan")
ANY_HEALTH = any_robot(f"{HEALTH}/*")


def _split(key: str) -> tuple[str, list[str]]:
    parts = str(key).split("/")
    if len(parts) < 3 or parts[0] != PREFIX:
        raise ValueError(f"{key!r} is not a zenav key ({PREFIX}/<robot>/...)")
    return check_name(parts[1], "robot"), parts[2:]


def robot_of(key: str) -> str:
    """The robot a concrete key belongs to: ``robot_of("zenav/a/plan") == "a"``."""
    return _split(key)[0]


def type_of(key: str) -> type[Message]:
    """The message published on a concrete key (a queryable's reply for ``map`` and ``plan``)."""
    _, rest = _split(key)
    if len(rest) == 2 and rest[0] == HEALTH:
        check_name(rest[1], "service")
        return Health
    if len(rest) == 1 and rest[0] in TOPICS:
        return TOPICS[rest[0]]
    if len(rest) == 1 and rest[0] in QUERYABLES:
        return QUERYABLES[rest[0]][1]
    raise ValueError(f"{key!r} is no key of the zenav layout")
