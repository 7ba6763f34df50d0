"""The key-expression layout: per-robot namespaces that never cross, wildcards that span them."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest
import zenoh
from messages_samples import samples

from zenav.messages import (
    CmdVel,
    Health,
    LaserScan,
    OccupancyGrid,
    PlanRequest,
    PlanResult,
)
from zenav.messages.keys import (
    ANY_HEALTH,
    ANY_MAP,
    ANY_PLAN,
    DEFAULT_ROBOT,
    QUERYABLES,
    TOPICS,
    RobotKeys,
    check_name,
    robot_of,
    type_of,
)

MESSAGES = Path(__file__).resolve().parents[1] / "messages" / "zenav" / "messages"


def concrete_keys(keys: RobotKeys) -> list[str]:
    return [keys.health("planner") if c.name == "health" else c.key for c in keys.channels()]


def test_the_layout() -> None:
    keys = RobotKeys()
    assert keys.robot == DEFAULT_ROBOT == "robot"
    assert [keys.scan, keys.odom, keys.cmd_vel, keys.goal, keys.cancel, keys.route] == [
        f"zenav/robot/{name}" for name in ("scan", "odom", "cmd_vel", "goal", "cancel", "route")
    ]
    assert [keys.status, keys.obstacles, keys.clock, keys.truth, keys.map, keys.plan] == [
        f"zenav/robot/{name}" for name in ("status", "obstacles", "clock", "truth", "map", "plan")
    ]
    assert keys.health("planner") == "zenav/robot/health/planner"
    assert keys.any_health == "zenav/robot/health/*"
    assert (ANY_PLAN, ANY_MAP, ANY_HEALTH) == ("zenav/*/plan", "zenav/*/map", "zenav/*/health/*")


def test_every_channel_has_an_attribute_and_a_type() -> None:
    keys = RobotKeys("a")
    channels = {c.name: c for c in keys.channels()}
    assert set(channels) == {*TOPICS, *QUERYABLES, "health"}
    for name in (*TOPICS, *QUERYABLES):
        assert getattr(keys, name) == channels[name].key
    assert channels["scan"].message_type is LaserScan and channels["scan"].kind == "topic"
    assert channels["map"].kind == "queryable" and channels["map"].request_type is None
    assert channels["map"].message_type is OccupancyGrid
    plan = channels["plan"]
    assert (plan.request_type, plan.message_type) == (PlanRequest, PlanResult)
    assert channels["health"].message_type is Health
    for key in concrete_keys(keys):
        assert type_of(key) is channels[key.split("/")[2]].message_type


def test_every_message_type_on_a_key_has_a_sample() -> None:
    on_keys = {c.message_type for c in RobotKeys().channels()} | {PlanRequest}
    assert on_keys == {type(msg) for msg in samples()}


@pytest.mark.parametrize("name", ["", "a/b", "*", "a*", "$x", "r#1", "what?", "**"])
def test_names_that_would_leave_their_namespace_are_refused(name: str) -> None:
    with pytest.raises(ValueError, match="robot name"):
        RobotKeys(name)
    with pytest.raises(ValueError, match="service name"):
        RobotKeys("a").health(name)


def test_robot_names_may_be_ordinary_chunks() -> None:
    for name in ("a", "tb3_0", "robot-7", "R2.D2"):
        assert check_name(name) == name
        assert zenoh.KeyExpr(RobotKeys(name).scan)


def test_the_robot_is_read_from_a_concrete_key() -> None:
    assert robot_of("zenav/a/plan") == "a"
    assert robot_of(RobotKeys("tb3_1").health("bridge")) == "tb3_1"
    assert robot_of(str(zenoh.KeyExpr("zenav/b/map"))) == "b"
    for key in ("zenav/*/plan", "other/a/plan", "zenav/a", "zenav//scan"):
        with pytest.raises(ValueError):
            robot_of(key)
    for key in ("zenav/a/nothing", "zenav/a/scan/extra", "zenav/a/health", "zenav/a/health/*"):
        with pytest.raises(ValueError):
            type_of(key)
    assert type_of("zenav/a/cmd_vel") is CmdVel


def test_robots_never_cross_but_the_wildcards_span_them() -> None:
    a, b = RobotKeys("a"), RobotKeys("b")
    a_keys = [zenoh.KeyExpr(k) for k in concrete_keys(a)] + [zenoh.KeyExpr(a.any_health)]
    b_keys = [zenoh.KeyExpr(k) for k in concrete_keys(b)] + [zenoh.KeyExpr(b.any_health)]
    for ka in a_keys:
        for kb in b_keys:
            assert not ka.intersects(kb), (ka, kb)
    for robot in (a, b):
        assert zenoh.KeyExpr(ANY_PLAN).intersects(zenoh.KeyExpr(robot.plan))
        assert zenoh.KeyExpr(ANY_MAP).intersects(zenoh.KeyExpr(robot.map))
        assert zenoh.KeyExpr(ANY_HEALTH).intersects(zenoh.KeyExpr(robot.health("planner")))
        assert not zenoh.KeyExpr(ANY_PLAN).intersects(zenoh.KeyExpr(robot.map))
    assert not zenoh.KeyExpr(a.any_health).intersects(zenoh.KeyExpr(a.scan))


def test_the_messages_package_never_imports_zenoh() -> None:
    for path in MESSAGES.rglob("*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                assert all(alias.name.split(".")[0] != "zenoh" for alias in node.names), path
            elif isinstance(node, ast.ImportFrom):
                assert (node.module or "").split(".")[0] != "zenoh", path


def test_importing_the_messages_loads_no_planner_and_no_zenoh() -> None:
    """Services that never plan stay light: the planner modules load only for conversions."""
    code = (
        "import sys, zenav.messages, zenav.messages.keys; heavy = ('numba', 'scipy', 'zenoh', "
        "'zenav.planning'); print(sorted(m for m in heavy if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
