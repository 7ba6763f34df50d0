"""The services' config file: the shipped example, defaults, and errors that name file and field."""

from __future__ import annotations

import socket
from pathlib import Path

import pytest
from helpers.zenoh_net import REPO, run_zenav

from zenav.services.config import ConfigError, ServicesConfig, load_config

EXAMPLE = REPO / "deploy" / "services.example.yaml"


def test_the_example_config_states_every_default() -> None:
    assert load_config(EXAMPLE) == ServicesConfig()


def test_relative_paths_resolve_against_the_config_file(tmp_path: Path) -> None:
    (tmp_path / "setup.yaml").write_text("scenario: sc/demo.yaml\nmap: {file: m/office.yaml}\n")
    config = load_config(tmp_path / "setup.yaml")
    assert config.scenario == str(tmp_path / "sc" / "demo.yaml")
    assert config.map.file == str(tmp_path / "m" / "office.yaml")


@pytest.mark.parametrize(
    ("text", "field"),
    [
        ("local_apf: {scan_timeout: 0.5}\n", "local_apf"),  # a misspelt key
        ("robot_bridge: {deadman_s: soon}\n", "robot_bridge.deadman_s"),
        ("zenoh: {mode: mesh}\n", "zenoh.mode"),
        ("global_planner: {landmarks: -1}\n", "global_planner.landmarks"),
        ("robot_name: [1, 2]\n", "robot_name"),
    ],
)
def test_a_bad_value_names_the_file_and_the_field(tmp_path: Path, text: str, field: str) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as caught:
        load_config(path)
    assert str(caught.value).startswith(f"{path}: {field}")
    assert "fix" in str(caught.value)


def test_the_cli_reports_a_bad_config_in_one_line(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_bytes(b"local_apf: {plan_timeout_s: [}\n")
    done = run_zenav("run", "map", "--config", str(path))
    assert done.returncode == 2
    assert done.stderr.strip().count("\n") == 0 and str(path) in done.stderr
    assert "Traceback" not in done.stderr + done.stdout


@pytest.mark.parametrize(
    ("args", "kind"),
    [
        (["status", "--connect", "garbage"], "connect"),
        (["goal", "1", "2", "--connect", "garbage"], "connect"),
        (["up", "--listen", "garbage"], "listen"),
    ],
)
def test_an_endpoint_zenoh_cannot_parse_is_one_line_naming_it(args: list[str], kind: str) -> None:
    done = run_zenav(*args)
    assert done.returncode == 2, done.stdout + done.stderr
    assert done.stderr == (
        f"zenav: {kind} endpoint garbage: not <protocol>/<address>; write one such as "
        "tcp/127.0.0.1:7447\n"
    )


@pytest.mark.parametrize(
    ("text", "service", "message"),
    [
        (
            "robot_nme: robot\n",
            "map",
            "document: object contains unknown field `robot_nme` (did you mean `robot_name`?)",
        ),
        (
            "local_apf: {zzz: 1}\n",
            "map",
            "local_apf: object contains unknown field `zzz` (its keys: scan_timeout_s,",
        ),
        ("map: {file: nosuch.yaml}\n", "map", "bad.yaml: map.file: no such file, /"),
        ("scenario: nosuch.yaml\n", "map", "bad.yaml: scenario: no such file, /"),
        ("robot: {radius: -1}\n", "local-apf", "bad.yaml: robot.radius: expected `float` >= 0.0"),
        (
            "robot_bridge: {speed: .nan}\n",
            "robot-bridge",
            "bad.yaml: robot_bridge.speed: expected `float` > 0.0",
        ),
        (
            "local_apf: {scan_timeout_s: -1}\n",
            "local-apf",
            "bad.yaml: local_apf.scan_timeout_s: expected `float` > 0.0",
        ),
        ('robot_name: "a/b"\n', "map", "bad.yaml: robot_name: expected `str` matching regex"),
        (
            "local_apf: {planner: {k_atr: 1}}\n",
            "local-apf",
            "bad.yaml: local_apf.planner.k_atr: not a parameter of any local planner; did you mean "
            "k_att?",
        ),
        (
            "local_apf: {planner: {guard_margin: -1}}\n",
            "map",
            "bad.yaml: local_apf.planner.guard_margin: must be >= 0, got -1; fix the value",
        ),
    ],
    ids=[
        "top-level typo",
        "section's key unknown",
        "missing map",
        "missing scenario",
        "negative radius",
        "nan speed",
        "negative timeout",
        "robot name",
        "planner typo",
        "planner value",
    ],
)
def test_a_bad_config_stops_zenav_run_with_one_line(
    tmp_path: Path, text: str, service: str, message: str
) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    done = run_zenav("run", service, "--config", str(path))
    assert done.returncode == 2, done.stdout + done.stderr
    assert "Traceback" not in done.stdout + done.stderr
    last = done.stderr.splitlines()[-1]  # after the service's structured log lines, if any
    assert last.startswith("zenav: ") and message in last


@pytest.mark.parametrize("where", ["config", "scenario"])
def test_zenav_up_checks_the_local_planner_keys_before_it_starts_a_service(
    tmp_path: Path, where: str
) -> None:
    scenario = tmp_path / "scenario.yaml"
    text = (REPO / "scenarios" / "demo" / "office_doorway.yaml").read_text()
    map_file = REPO / "maps" / "office.yaml"
    lines = [f"map: {map_file}" if line.startswith("map:") else line for line in text.splitlines()]
    config = tmp_path / "bad.yaml"
    config.write_text("local_apf: {planner: {k_atr: 1}}\n" if where == "config" else "")
    if where == "scenario":
        lines += ["planner:", "  k_atr: 1"]
    scenario.write_text("\n".join(lines) + "\n")
    done = run_zenav("up", "--scenario", str(scenario), "--config", str(config))
    assert done.returncode == 2, done.stdout + done.stderr
    named = config if where == "config" else scenario
    field = "local_apf.planner" if where == "config" else "planner"
    assert done.stderr.startswith(f"zenav: {named}: {field}.k_atr: not a parameter")
    assert "started" not in done.stdout


@pytest.mark.parametrize("command", ["router", "up"])
def test_an_endpoint_already_listened_on_says_so_and_how_to_pick_another(command: str) -> None:
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        endpoint = f"tcp/127.0.0.1:{taken.getsockname()[1]}"
        done = run_zenav(command, "--listen", endpoint)
    assert done.returncode == 2, done.stdout + done.stderr
    assert done.stderr.splitlines()[-1] == (
        f"zenav: {endpoint}: cannot listen there as 'router': the address is in use (another "
        "zenav up or router?); stop that one, or pick another endpoint with --listen"
    )


@pytest.mark.parametrize(
    ("args", "line"),
    [
        (["goal", "--robot", "a/b", "1", "1"], "robot: robot name 'a/b' must not contain /"),
        (["status", "--robot", "*"], "robot: robot name '*' must not contain *"),
        (["record", "x.mcap", "--robot", ""], "robot: robot name must not be empty"),
        (["record", "x.mcap", "--keys", "a//b"], "keys: 'a//b' is no Zenoh key expression"),
        (["goal", "--timeout", "nan", "1", "1"], "timeout: must be > 0 s, got nan"),
        (["run", "robot-bridge", "--speed", "-3"], "speed: must be > 0 and at most 20, got -3.0"),
        (["demo", "--speed", "0"], "speed: must be > 0 and at most 20, got 0.0"),
        (["up", "--speed", "inf"], "speed: must be > 0 and at most 20, got inf"),
        (
            ["replay", str(REPO / "tests" / "golden" / "pacer.mcap"), "--goal", "nan", "0"],
            "goal: (nan, 0) is not a point",
        ),
    ],
    ids=[
        "goal robot",
        "status robot",
        "record robot",
        "record keys",
        "goal timeout",
        "run speed",
        "demo speed",
        "up speed",
        "replay goal",
    ],
)
def test_a_bad_option_is_one_line_before_any_work(args: list[str], line: str) -> None:
    done = run_zenav(*args)
    assert done.returncode == 2, done.stdout + done.stderr
    assert done.stderr.startswith(f"zenav: {line}") and done.stderr.count("\n") == 1


@pytest.mark.parametrize("argv", [["up"], ["run", "robot-bridge"]], ids=["up", "run"])
def test_robot_connect_without_a_ros2_backend_is_refused(argv: list[str]) -> None:
    """The simulator has no endpoint: --robot-connect with it would be silently ignored."""
    done = run_zenav(*argv, "--robot-connect", "tcp/127.0.0.1:7447")
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert done.stderr.startswith("zenav: robot-connect: the simulator (backend sim) has no")
    assert "--backend ros2-rmw-zenoh" in done.stderr and "started" not in done.stdout
