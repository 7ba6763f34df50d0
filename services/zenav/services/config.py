"""The services' config file: one YAML document, a section per service, every default documented.

A simulated setup names a scenario and takes the map, the robot and the planner parameters from
it, exactly as ``zenav sim`` does; a real robot names a map and its limits instead. Unknown keys
and bad values are errors naming the file, the field and the fix.
"""

from __future__ import annotations

import difflib
import re
from enum import StrEnum
from pathlib import Path
from typing import Annotated, Literal

import msgspec

from zenav.choices import Heuristic
from zenav.services.transport import ZenohSettings


class ConfigError(ValueError):
    """A config file is unreadable or invalid; the message names the file, field and fix."""


class MapSection(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """``map:`` — the map service.

    - ``file``: a map_server YAML; default: the scenario's map.
    """

    file: str | None = None


Positive = Annotated[float, msgspec.Meta(gt=0.0)]
"""A length, time, speed or rate that must be > 0 (NaN is refused too)."""
NonNegative = Annotated[float, msgspec.Meta(ge=0.0)]
MAX_SIM_SPEED = 20.0
"""The fastest a simulated robot runs live (simulated s per wall s): beyond it the services fall
behind its clock, their commands come after the deadman, and the robot stands (50x ends stuck
on a 2-core machine; lockstep runs as fast as they answer)."""


class RobotSection(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """``robot:`` — the robot's footprint and limits; default: the scenario's robot, or these.

    - ``radius`` (m) 0.22, ``max_speed`` (m/s) 0.8, ``max_yaw_rate`` (rad/s) 2.0,
      ``max_accel`` (m/s^2) 1.0, ``max_yaw_accel`` (rad/s^2) 3.0.
    """

    radius: NonNegative = 0.22
    max_speed: Positive = 0.8
    max_yaw_rate: Positive = 2.0
    max_accel: Positive = 1.0
    max_yaw_accel: Positive = 3.0


class PlannerSection(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """``global_planner:`` — improved A* with key nodes and tangent arcs on the inflated map.

    - ``footprint_padding`` (m) 0.1: added to the robot radius for global planning only.
    - ``heuristic`` octile; ``cost_weight`` 0 (the paper's binary-grid A*).
    - ``landmarks`` auto: landmark lower bounds built once per map, when it arrives
      (``GlobalPlannerParams.landmarks``: 16 on maps of at least 1 M cells, none below); or a
      count (0: none).
    A scenario's ``planner:`` keys of the same names take precedence, as in ``zenav sim``.
    """

    footprint_padding: NonNegative | None = None
    heuristic: Heuristic | None = None
    cost_weight: NonNegative | None = None
    landmarks: Annotated[int, msgspec.Meta(ge=0)] | Literal["auto"] | None = None


class LocalSection(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """``local_apf:`` — the tracker, the navigator and the hybrid's potential-field planner.

    - ``scan_timeout_s`` 0.5 and ``odom_timeout_s`` 0.25: older inputs stop the robot and end
      the mission as ``sensor_timeout`` (stamp time in simulation, wall time on a robot).
    - ``plan_timeout_s`` 5.0: wall time to wait for the global planner's answer.
    - ``goal_timeout_s``: a mission not ended after this long (stamp time) is a ``timeout``;
      default: the scenario's ``timeout``, or 300. (Each goal carries its own tolerance.)
    - ``control_period_s``: the control cycle's period (stamp time), which the planner's
      acceleration limits assume; default: the scenario's ``dt``, or 0.05 (20 Hz). A cycle runs
      on the odometry nearest each period; the odometry between holds the last command.
    - ``planner``: local-planner parameters, as a scenario's ``planner:`` mapping; a scenario's
      keys of the same names take precedence, as in ``global_planner``.
    """

    scan_timeout_s: Positive = 0.5
    odom_timeout_s: Positive = 0.25
    plan_timeout_s: Positive = 5.0
    goal_timeout_s: Positive | None = None
    control_period_s: Positive | None = None
    planner: dict[str, object] = msgspec.field(default_factory=dict)


class Backend(StrEnum):
    """Robot bridge backends: the built-in simulator, or a ROS 2 robot over Zenoh."""

    SIM = "sim"
    RMW_ZENOH = "ros2-rmw-zenoh"
    ZENOH_BRIDGE = "ros2-zenoh-bridge"


class TwistType(StrEnum):
    """The message a ROS 2 robot takes on cmd_vel (Jazzy's controllers take the stamped one)."""

    TWIST = "Twist"
    TWIST_STAMPED = "TwistStamped"


ROS2_ROUTER = "tcp/127.0.0.1:7447"
"""Where rmw_zenoh's router (and zenoh-bridge-ros2dds) listens by default."""


class Ros2Topics(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """``robot_bridge.ros2.topics:`` — the robot's topics; a relative name is in the namespace.

    - ``scan`` ``scan`` (sensor_msgs/LaserScan), ``odom`` ``odom`` (nav_msgs/Odometry),
      ``cmd_vel`` ``cmd_vel`` (geometry_msgs/Twist or TwistStamped), ``tf`` ``/tf`` and
      ``tf_static`` ``/tf_static`` (tf2_msgs/TFMessage: the laser's mount on the base).
    """

    scan: str = "scan"
    odom: str = "odom"
    cmd_vel: str = "cmd_vel"
    tf: str = "/tf"
    tf_static: str = "/tf_static"


class Ros2Section(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """``robot_bridge.ros2:`` — a ROS 2 robot (backends ``ros2-rmw-zenoh``, ``ros2-zenoh-bridge``).

    - ``connect``: the robot's Zenoh endpoints (rmw_zenoh's router, or the bridge); default
      ``[ROS2_ROUTER]``.
    - ``domain_id`` 0: the ROS domain (rmw_zenoh puts it first in every key).
    - ``namespace`` ``/``: the robot's ROS namespace (rmw_zenoh), or the bridge's ``namespace``.
    - ``topics``: the topic names, see :class:`Ros2Topics`.
    - ``twist`` ``Twist``: or ``TwistStamped``, the message the robot takes on cmd_vel.
    - ``base_frame`` ``base_link``: the robot frame, when the odometry leaves it empty.
    """

    connect: list[str] = msgspec.field(default_factory=lambda: [ROS2_ROUTER])
    domain_id: Annotated[int, msgspec.Meta(ge=0, le=232)] = 0
    namespace: str = "/"
    topics: Ros2Topics = msgspec.field(default_factory=Ros2Topics)
    twist: TwistType = TwistType.TWIST
    base_frame: str = "base_link"


class BridgeSection(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """``robot_bridge:`` — the robot's side: the built-in simulator by default.

    - ``backend``: ``sim``, ``ros2-rmw-zenoh`` or ``ros2-zenoh-bridge``.
    - ``deadman_s`` 0.25: the robot stops when the newest cmd_vel is older than this (simulated
      time with ``sim``; wall time on a ROS 2 robot, which is sent a zero twist).
    - ``speed`` 1.0: simulated seconds per wall second (real time 1, at most
      :data:`MAX_SIM_SPEED`); ignored in lockstep.
    - ``lockstep``: step the simulator only once the local planner has answered each step.
    - ``ros2``: the ROS 2 robot, see :class:`Ros2Section`.
    """

    backend: Backend = Backend.SIM
    deadman_s: Positive = 0.25
    speed: Annotated[float, msgspec.Meta(gt=0.0, le=MAX_SIM_SPEED)] = 1.0
    lockstep: bool = False
    ros2: Ros2Section = msgspec.field(default_factory=Ros2Section)


class ServicesConfig(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """A whole config file; every section is optional.

    - ``robot_name``: the robot's namespace on the Zenoh network (``zenav/<robot_name>/...``).
    - ``scenario``: a scenario file (relative to the config file) for a simulated setup.
    - ``fleet``: false. True: the map and global-planner serve every robot on the network
      (``zenav/*/map``, ``zenav/*/plan``), each on its own keys, their health under
      ``robot_name``; the robots' own services ignore it.
    """

    robot_name: Annotated[str, msgspec.Meta(pattern=r"^[^/*$?#]+$")] = "robot"
    fleet: bool = False
    scenario: str | None = None
    zenoh: ZenohSettings = msgspec.field(default_factory=ZenohSettings)
    map: MapSection = msgspec.field(default_factory=MapSection)
    robot: RobotSection | None = None
    global_planner: PlannerSection = msgspec.field(default_factory=PlannerSection)
    local_apf: LocalSection = msgspec.field(default_factory=LocalSection)
    robot_bridge: BridgeSection = msgspec.field(default_factory=BridgeSection)


def load_config(path: str | Path | None) -> ServicesConfig:
    """The config at ``path`` (None: every default); relative paths in it resolve against its
    folder. Raises :class:`ConfigError` naming the file, the field and the fix."""
    if path is None:
        return ServicesConfig()
    source = Path(path)
    try:
        data = source.read_bytes()
    except OSError as error:
        raise ConfigError(
            f"{source}: file: cannot read it ({error.strerror}); fix the path"
        ) from None
    try:
        config = (
            msgspec.yaml.decode(data, type=ServicesConfig) if data.strip() else ServicesConfig()
        )
    except msgspec.ValidationError as error:
        raise ConfigError(f"{source}: {_field(str(error))}; fix the value") from None
    except msgspec.DecodeError as error:
        reason = " ".join(str(error).split())  # the parser's lines, as one
        raise ConfigError(f"{source}: yaml: not valid YAML ({reason}); fix the syntax") from None
    base = source.parent

    def beside(path: str | None) -> str | None:
        return str((base / path).resolve()) if path else None

    zenoh = msgspec.structs.replace(
        config.zenoh,
        config_file=beside(config.zenoh.config_file),
        credentials=beside(config.zenoh.credentials),
    )
    return msgspec.structs.replace(
        config,
        scenario=beside(config.scenario),
        map=MapSection(beside(config.map.file)),
        zenoh=zenoh,
    )


def _field(message: str) -> str:
    """msgspec's ``"Expected ..., got ... - at `$.a.b`"`` as ``"a.b: expected ..."``, and for an
    unknown key the nearest known one of its section (or the section's keys)."""
    problem, at, where = message.rpartition(" - at `$.")
    if not at:  # the document's own keys: msgspec names no path
        problem, where = message, "document"
    where = where.rstrip("`")
    found = f"{where}: {problem[:1].lower()}{problem[1:]}"
    unknown = re.fullmatch(r"Object contains unknown field `(.+)`", problem)
    section = _section(ServicesConfig, [] if where == "document" else where.split("."))
    if unknown is None or section is None:
        return found
    names = [f.encode_name for f in msgspec.structs.fields(section)]
    near = difflib.get_close_matches(unknown[1], names, n=1)
    return found + (f" (did you mean `{near[0]}`?)" if near else f" (its keys: {', '.join(names)})")


def _section(struct: type, path: list[str]) -> type | None:
    """The Struct type at ``path`` (keys) below ``struct``; None where the path leaves Structs."""
    for key in path:
        field = next((f for f in msgspec.structs.fields(struct) if f.encode_name == key), None)
        if field is None or not (
            isinstance(field.type, type) and issubclass(field.type, msgspec.Struct)
        ):
            return None
        struct = field.type
    return struct
