"""Scenario files: one YAML document describing a simulated navigation run, loaded and validated.

Required keys: ``map`` (a map file, relative to the scenario file; or ``$ZENAV_DATA/...``, a
third-party map in :func:`zenav.shipped.data_folder`), ``start`` ([x, y] or [x, y, yaw]) and
``goal`` ([x, y]). Optional keys and defaults: ``name`` (file stem), ``goal_tolerance`` 0.25 m,
``robot`` / ``lidar`` / ``odometry`` (fields of :class:`RobotLimits`, :class:`LidarParams`,
:class:`OdometryParams`; the robot's default to :data:`SIMULATED_ROBOT`'s), ``obstacles`` []
(each ``radius`` and ``waypoints``, with ``speed``, ``motion``, ``start_time``, ``appear`` and
``pause`` as in :class:`MovingObstacle`), ``timeout`` 120 s, ``seed`` 0, ``dt`` 0.05 s, ``mode``
kinematic | geometric, ``step`` 0.1 m, ``planner`` {} (kept raw), ``family`` (the scenario family
that generated it: ``crossing``, ``forest``...; none by default). The robot at the start may
overlap neither an occupied cell nor an obstacle present at time 0, no still obstacle may cover
the goal, and no obstacle's leg may cross an occupied cell or leave the map (the simulator would
walk it through the wall; checked with the map, by :meth:`Scenario.world`). Every error is a
:class:`ScenarioError` naming the file, the field and the fix.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, TypeGuard

from zenav.choices import ScenarioKind
from zenav.choices import SimMode as SimMode
from zenav.grid import OccupancyGrid
from zenav.local.limits import RobotLimits
from zenav.local.types import Pose2D
from zenav.mapio.errors import brief
from zenav.mapio.yamlfile import YamlFileError, load_yaml_file
from zenav.params import ParamError
from zenav.planning.geometry import line_of_sight
from zenav.shipped import DATA_VARIABLE, data_folder_origin, data_path
from zenav.sim.lidar import LidarParams
from zenav.sim.obstacles import Motion, MovingObstacle
from zenav.sim.robot import SIMULATED_ROBOT, OdometryParams
from zenav.sim.world import World, disc_hits_cells

FIX_VALUE = "fix the value"
MIN_DT, MAX_DT = 0.001, 1.0
"""The simulation step's bounds (s): finer would take hours to run, coarser skips a lidar's
sweep and a controller's cycle."""
MAX_STEP = 1.0
"""The geometric point robot's largest step per cycle (m): the paper's is 0.1; one much larger
jumps walls, and DWA's samples of the speed it implies outgrow memory."""


class ScenarioError(ValueError):
    """A scenario file is unreadable or invalid; ``source`` and ``field`` say where."""

    def __init__(self, source: str, field: str, problem: str, fix: str = FIX_VALUE) -> None:
        self.source = source
        self.field, self.problem, self.fix = field, problem, fix
        super().__init__(f"{source}: {field}: {problem}; {fix}")

    def __reduce__(self) -> tuple[type[ScenarioError], tuple[str, str, str, str]]:
        """Pickled by its parts, so it crosses from a worker process intact."""
        return type(self), (self.source, self.field, self.problem, self.fix)


def _as_number(text: str) -> str:
    """How to write ``text``, a number YAML 1.1 read as text, so that it reads as a number."""
    mantissa, _, exponent = text.lower().partition("e")
    if exponent:
        mantissa = mantissa if "." in mantissa else f"{mantissa}.0"
        fixed = f"{mantissa}e{'' if exponent[:1] in '+-' else '+'}{exponent}"
        if fixed != text.lower():
            return f"write {fixed}: YAML reads an exponent only after a point and with a sign"
    return f"write {text} without quotes"


def _float_text(text: str) -> bool:
    """Whether ``text`` reads as a finite float (an exponent YAML 1.1 left as a string)."""
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


@dataclass(frozen=True, eq=False)
class Scenario:
    """A validated scenario. ``source`` is the YAML file; ``map_path`` is already resolved."""

    source: Path
    name: str
    map_path: Path
    start: Pose2D
    goal: tuple[float, float]
    goal_tolerance: float = 0.25
    robot: RobotLimits = SIMULATED_ROBOT
    lidar: LidarParams = field(default_factory=LidarParams)
    obstacles: tuple[MovingObstacle, ...] = ()
    timeout: float = 120.0
    seed: int = 0
    dt: float = 0.05
    mode: SimMode = SimMode.KINEMATIC
    step: float = 0.1
    odometry: OdometryParams = field(default_factory=OdometryParams)
    planner: dict[str, Any] = field(default_factory=dict)
    family: str | None = None

    @property
    def kind(self) -> ScenarioKind:
        """Dynamic with a moving obstacle, standing with only still ones, else static."""
        if any(o.moving for o in self.obstacles):
            return ScenarioKind.DYNAMIC
        return ScenarioKind.STANDING if self.obstacles else ScenarioKind.STATIC

    def load_map(self) -> OccupancyGrid:
        """The scenario's map, read with :func:`zenav.mapio.load_map`."""
        from zenav.mapio import load_map

        grid: OccupancyGrid = load_map(self.map_path)
        return grid

    def world(self, grid: OccupancyGrid | None = None) -> World:
        """A fresh :class:`World` at the start pose (``grid`` defaults to :meth:`load_map`).

        Raises :class:`ScenarioError` when the start or goal is outside the map, the robot
        disc at the start reaches past the map's edge or overlaps an occupied cell or an obstacle
        present at time 0, or a still obstacle covers the goal.
        """
        grid = self.load_map() if grid is None else grid
        self._check_on_map(grid)
        self._check_obstacles()
        return World(
            grid,
            self.robot,
            self.lidar,
            self.obstacles,
            self.start,
            self.seed,
            odometry=self.odometry,
            step=self.step,
        )

    def _check_on_map(self, grid: OccupancyGrid) -> None:
        src = str(self.source)
        xmin, xmax, ymin, ymax = grid.extent
        bounds = f"the map spans x [{xmin:g}, {xmax:g}), y [{ymin:g}, {ymax:g})"
        for key, (x, y) in (("start", (self.start.x, self.start.y)), ("goal", self.goal)):
            if not (xmin <= x < xmax and ymin <= y < ymax):
                raise ScenarioError(src, key, f"({x:g}, {y:g}) is outside the map: {bounds}")
        if disc_hits_cells(grid.occupied(), grid, self.start.x, self.start.y, self.robot.radius):
            raise ScenarioError(
                src,
                "start",
                f"the robot disc (radius {self.robot.radius:g} m) at ({self.start.x:g}, "
                f"{self.start.y:g}) overlaps an occupied cell of {self.map_path.name}",
                "move the start into free space",
            )
        r = self.robot.radius
        if not grid.holds_disc(self.start.x, self.start.y, r):
            raise ScenarioError(
                src,
                "start",
                f"the robot disc (radius {r:g} m) at ({self.start.x:g}, {self.start.y:g}) "
                f"reaches past the map's edge: {bounds}",
                f"move the start at least {r:g} m inside the map",
            )
        free = ~grid.occupied()
        for i, obstacle in enumerate(self.obstacles):
            for a, b in obstacle.legs:
                if not line_of_sight(free, grid.world_to_cell(*a), grid.world_to_cell(*b)):
                    raise ScenarioError(
                        src,
                        f"obstacles[{i}].waypoints",
                        f"the leg from ({a[0]:g}, {a[1]:g}) to ({b[0]:g}, {b[1]:g}) crosses an "
                        f"occupied cell of {self.map_path.name} or leaves the map: the obstacle "
                        "would walk through walls",
                        "add waypoints that lead round them",
                    )

    def _check_obstacles(self) -> None:
        """A run whose robot starts inside an obstacle ends in a contact it had no part in, and
        one whose goal a still obstacle covers (one waypoint, or no speed) cannot end at all."""
        x, y, r = self.start.x, self.start.y, self.robot.radius
        for i, obstacle in enumerate(self.obstacles):
            (ox, oy), _ = obstacle.state(0.0)
            gap = math.hypot(ox - x, oy - y) - r - obstacle.radius
            if obstacle.present(0.0) and gap < 0.0:
                raise ScenarioError(
                    str(self.source),
                    f"obstacles[{i}]",
                    f"at time 0 its disc (radius {obstacle.radius:g} m) at ({ox:g}, {oy:g}) "
                    f"overlaps the robot at the start by {-gap:.3g} m",
                    "move its waypoints off the start, or give it a start_time with appear: true",
                )
            still = len(obstacle.waypoints) == 1 or obstacle.speed == 0.0
            on_goal = math.hypot(ox - self.goal[0], oy - self.goal[1]) < obstacle.radius
            if still and on_goal:
                raise ScenarioError(
                    str(self.source),
                    f"obstacles[{i}]",
                    f"it stands still on the goal ({self.goal[0]:g}, {self.goal[1]:g}): no run "
                    "can reach it",
                    "move the goal or the obstacle",
                )


TOP_KEYS = (
    "name", "map", "start", "goal", "goal_tolerance", "robot", "lidar", "obstacles", "timeout",
    "seed", "dt", "mode", "step", "odometry", "planner", "family",
)  # fmt: skip
POINT_SHAPES = {2: "[x, y]", 3: "[x, y, yaw]"}
OBSTACLE_KEYS = ("radius", "speed", "waypoints", "motion", "start_time", "appear", "pause")


def is_finite_number(value: object) -> TypeGuard[float | int]:
    """A YAML number (not a bool) that is finite and within a float's range (YAML integers are
    unbounded)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        return False
    try:
        return math.isfinite(value)
    except OverflowError:
        return False


class _Reader:
    """Typed field readers that raise :class:`ScenarioError` for one source file."""

    def __init__(self, source: str) -> None:
        self.source = source

    def error(self, key: str, problem: str, fix: str = FIX_VALUE) -> ScenarioError:
        return ScenarioError(self.source, key, problem, fix)

    def mapping(self, value: object, key: str) -> dict[str, Any]:
        if not isinstance(value, dict) or not all(isinstance(k, str) for k in value):
            raise self.error(key, f"must be a mapping of names to values, got {brief(value)}")
        return value

    def planner(self, value: object) -> dict[str, Any]:
        """The ``planner:`` mapping, a number YAML read as text refused with the fix (the
        planners check the rest)."""
        mapping = self.mapping(value, "planner")
        for name, item in mapping.items():
            if isinstance(item, str) and _float_text(item):
                self.number(item, f"planner.{name}")
        return dict(mapping)

    def known_keys(self, data: dict[str, Any], key: str, known: tuple[str, ...]) -> None:
        for name in data:
            if name not in known:
                where = f"{key}.{name}" if key else name
                raise self.error(
                    where, "unknown key", f"remove it or use one of: {', '.join(known)}"
                )

    def number(self, value: object, key: str) -> float | int:
        if not is_finite_number(value):
            if isinstance(value, str) and _float_text(value):  # YAML 1.1 reads 1e12 as text
                raise self.error(key, f"{value!r} is text, not a number", _as_number(value))
            raise self.error(key, f"must be a finite number, got {brief(value)}")
        return value

    def integer(self, value: object, key: str) -> int:
        number = self.number(value, key)
        if number != int(number):
            raise self.error(key, f"must be an integer, got {brief(value)}")
        return int(number)

    def positive(self, value: object, key: str) -> float | int:
        number = self.number(value, key)
        if number <= 0:
            raise self.error(key, f"must be > 0, got {brief(value)}")
        return number

    def within(self, value: object, key: str, low: float, high: float) -> float | int:
        number = self.number(value, key)
        if not low <= number <= high:
            raise self.error(key, f"must be {low:g} to {high:g}, got {brief(value)}")
        return number

    def point(self, value: object, key: str, sizes: tuple[int, ...] = (2,)) -> tuple[float, ...]:
        shape = " or ".join(POINT_SHAPES[n] for n in sizes)
        if not isinstance(value, list | tuple) or len(value) not in sizes:
            raise self.error(key, f"must be a list {shape}, got {brief(value)}")
        return tuple(float(self.number(v, f"{key}[{i}]")) for i, v in enumerate(value))

    def params(self, cls: type[Any], value: object, key: str, defaults: Any = None) -> Any:
        """A parameter dataclass built from a mapping (on ``defaults``, an instance, if given);
        its own range checks become errors here."""
        data = self.mapping(value, key)
        names = tuple(f.name for f in fields(cls))
        self.known_keys(data, key, names)
        kwargs: dict[str, Any] = {}
        for name, v in data.items():
            read = self.integer if name == "beams" else self.number
            kwargs[name] = read(v, f"{key}.{name}")
        if defaults is not None:
            kwargs = {f.name: getattr(defaults, f.name) for f in fields(cls)} | kwargs
        return self.build(cls, kwargs, key)

    def build(self, cls: type[Any], kwargs: dict[str, Any], key: str) -> Any:
        """``cls(**kwargs)``, its range errors (a :class:`ParamError`, or a ``"name: problem"``
        ValueError) reported as field ``key.name``."""
        try:
            return cls(**kwargs)
        except ParamError as exc:
            raise self.error(f"{key}.{exc.field}", exc.problem) from None
        except ValueError as exc:
            name, _, problem = str(exc).partition(": ")
            raise self.error(f"{key}.{name}", problem) from None

    def obstacle(self, value: object, key: str) -> MovingObstacle:
        data = self.mapping(value, key)
        self.known_keys(data, key, OBSTACLE_KEYS)
        if "radius" not in data or "waypoints" not in data:
            missing = "radius" if "radius" not in data else "waypoints"
            raise self.error(f"{key}.{missing}", "missing", f"add {missing}")
        raw_points = data["waypoints"]
        if not isinstance(raw_points, list) or not raw_points:
            raise self.error(
                f"{key}.waypoints", f"must be a non-empty list of [x, y], got {brief(raw_points)}"
            )
        points = tuple(self.point(p, f"{key}.waypoints[{i}]") for i, p in enumerate(raw_points))
        motion = data.get("motion", str(Motion.LOOP))
        if motion not in tuple(Motion):
            raise self.error(
                f"{key}.motion", f"must be one of {', '.join(Motion)}, got {brief(motion)}"
            )
        appear = data.get("appear", False)
        if not isinstance(appear, bool):
            raise self.error(f"{key}.appear", f"must be true or false, got {brief(appear)}")
        kwargs = {
            "radius": self.number(data["radius"], f"{key}.radius"),
            "waypoints": tuple((p[0], p[1]) for p in points),
            "speed": self.number(data.get("speed", 0.0), f"{key}.speed"),
            "motion": Motion(motion),
            "start_time": self.number(data.get("start_time", 0.0), f"{key}.start_time"),
            "appear": appear,
            "pause": self.number(data.get("pause", 0.0), f"{key}.pause"),
        }
        obstacle: MovingObstacle = self.build(MovingObstacle, kwargs, key)
        return obstacle


def parse_scenario(data: object, source: str | Path, base_dir: str | Path) -> Scenario:
    """Validate a parsed YAML document; relative paths resolve against ``base_dir``."""
    src = str(source)
    r = _Reader(src)
    doc = r.mapping(data, "document")
    if "image" in doc and "start" not in doc:
        raise r.error(
            "document", "a map_server map, not a scenario",
            f"write a scenario that names it (map: {Path(src).name}, start: [x, y], goal: [x, y])",
        )  # fmt: skip
    r.known_keys(doc, "", TOP_KEYS)
    for key in ("map", "start", "goal"):
        if key not in doc:
            raise r.error(key, "missing", f"add a '{key}:' entry")
    map_value = doc["map"]
    if not isinstance(map_value, str) or not map_value:
        raise r.error("map", f"must be a path to a map file, got {brief(map_value)}")
    in_data = data_path(map_value)
    try:
        map_path = (in_data or Path(base_dir) / map_value).resolve()
        found = map_path.is_file()
    except (OSError, ValueError) as exc:  # a NUL byte, or a name too long for the file system
        raise r.error("map", f"not a usable path ({exc})", "fix the path") from None
    if not found and in_data is not None:
        raise r.error(
            "map",
            f"file not found: {map_path} ({data_folder_origin()})",
            f"set {DATA_VARIABLE} to the third-party data folder (the one holding SOURCES.md)",
        )
    if not found:
        raise r.error("map", f"file not found: {map_path}", "fix the path (relative to this file)")
    start = r.point(doc["start"], "start", sizes=(2, 3))
    goal = r.point(doc["goal"], "goal")
    name = doc.get("name", Path(src).stem)
    if not isinstance(name, str):
        raise r.error("name", f"must be a string, got {brief(name)}")
    raw_obstacles = doc.get("obstacles") or []
    if not isinstance(raw_obstacles, list):
        raise r.error("obstacles", f"must be a list of mappings, got {brief(raw_obstacles)}")
    mode = doc.get("mode", str(SimMode.KINEMATIC))
    if mode not in tuple(SimMode):
        raise r.error("mode", f"must be one of {', '.join(SimMode)}, got {brief(mode)}")
    family = doc.get("family")
    if family is not None and (not isinstance(family, str) or not family):
        raise r.error("family", f"must be a family name, got {brief(family)}")
    seed = r.integer(doc.get("seed", 0), "seed")
    if seed < 0:
        raise r.error("seed", f"must be >= 0, got {seed}")
    dt = r.within(doc.get("dt", 0.05), "dt", MIN_DT, MAX_DT)
    step = r.within(doc.get("step", 0.1), "step", 1e-3, MAX_STEP)
    timeout = r.positive(doc.get("timeout", 120.0), "timeout")
    if timeout < dt:  # the run ends at its first step's time, dt
        raise r.error(
            "timeout",
            f"{timeout:g} s is shorter than one step (dt {dt:g} s)",
            f"give at least {dt:g}",
        )
    return Scenario(
        source=Path(src),
        name=name,
        map_path=map_path,
        start=Pose2D(start[0], start[1], start[2] if len(start) == 3 else 0.0),
        goal=(goal[0], goal[1]),
        goal_tolerance=r.positive(doc.get("goal_tolerance", 0.25), "goal_tolerance"),
        robot=r.params(RobotLimits, doc.get("robot") or {}, "robot", SIMULATED_ROBOT),
        lidar=r.params(LidarParams, doc.get("lidar") or {}, "lidar"),
        obstacles=tuple(r.obstacle(o, f"obstacles[{i}]") for i, o in enumerate(raw_obstacles)),
        timeout=timeout,
        seed=seed,
        dt=dt,
        mode=SimMode(mode),
        step=step,
        odometry=r.params(OdometryParams, doc.get("odometry") or {}, "odometry"),
        planner=r.planner(doc.get("planner") or {}),
        family=family,
    )


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate the scenario YAML at ``path``."""
    try:
        data = load_yaml_file(Path(path))
    except YamlFileError as exc:
        raise ScenarioError(str(path), exc.field, exc.problem, exc.fix) from None
    return parse_scenario(data, str(path), Path(path).parent)
