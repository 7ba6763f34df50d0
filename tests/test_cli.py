"""The ``zenav`` command line, run as a real subprocess on real map files."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

ZENAV = str(Path(sys.executable).parent / "zenav")
OFFICE = str(REPO / "maps" / "office.yaml")


def zenav(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([ZENAV, *args], capture_output=True, text=True, timeout=300, cwd=REPO)


def test_plan_json_has_every_documented_key(tmp_path: Path) -> None:
    plot = tmp_path / "plan.png"
    done = zenav(
        "plan",
        OFFICE,
        "--start",
        "3.0",
        "1.2",
        "--goal",
        "38.5",
        "28.5",
        "--json",
        "--plot",
        str(plot),
    )
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout)
    keys = {
        "status",
        "cost",
        "length_m",
        "expansions",
        "plan_time_ms",
        "cells",
        "key_nodes",
        "turning_points",
        "max_curvature",
        "min_clearance_m",
        "path",
        "segments",
    }
    assert keys <= result.keys()
    assert result["status"] == "ok" and result["turning_points"] == 0
    assert result["path"][0] == [3.0, 1.2] and result["path"][-1] == [38.5, 28.5]
    assert result["length_m"] <= result["cost"]
    assert result["min_clearance_m"] >= 0.22
    assert plot.stat().st_size > 10_000 and plot.read_bytes()[:4] == b"\x89PNG"


def test_plan_says_when_it_compiled_the_kernels_and_not_otherwise(tmp_path: Path) -> None:
    import os

    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "numba")}  # an empty cache
    args = [ZENAV, "plan", OFFICE, "--start", "3.0", "1.2", "--goal", "38.5", "28.5", "--json"]
    runs = [
        subprocess.run(args, capture_output=True, text=True, timeout=600, cwd=REPO, env=env)
        for _ in range(2)
    ]
    assert [r.returncode for r in runs] == [0, 0]
    assert "zenav: compiled the planning kernels in" in runs[0].stderr
    assert runs[1].stderr == ""  # the same cache, now warm
    first, warm = (json.loads(r.stdout) for r in runs)
    assert first["path"] == warm["path"]


def test_plan_bad_requests_exit_2_with_the_option_named() -> None:
    outside = zenav("plan", OFFICE, "--start", "-3", "1", "--goal", "38.5", "28.5")
    assert outside.returncode == 2
    assert "--start" in outside.stderr and "outside the map" in outside.stderr
    in_wall = zenav("plan", OFFICE, "--start", "3.0", "1.2", "--goal", "0", "0")
    assert in_wall.returncode == 2 and "--goal" in in_wall.stderr
    assert "Traceback" not in outside.stderr + in_wall.stderr


def test_plan_goal_tolerance_moves_the_goal_and_says_so() -> None:
    done = zenav(
        "plan",
        OFFICE,
        "--start",
        "3.0",
        "1.2",
        "--goal",
        "0.2",
        "0.2",
        "--goal-tolerance",
        "0.5",
        "--json",
    )
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout)["goal_adjusted"] is True


def test_plan_no_path_exits_3(tmp_path: Path) -> None:
    walled = tmp_path / "walled.map"
    walled.write_text("type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n")
    done = zenav("plan", str(walled), "--start", "0", "1", "--goal", "4", "1")
    # Cells are (row, col) = (y, x): the wall column 2 separates x 0 from x 4.
    assert (done.returncode, done.stderr) == (
        3,
        f"zenav: {walled}: --goal: no path from (0, 1) to (4, 1), cells (1, 0) to (1, 4) (row, "
        "column); pick a goal the start connects to, or lower --robot-radius\n",
    )


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--start", "nan", "1", "--goal", "30", "25"], "--start: (nan, 1) is not a point"),
        (["--start", "2", "2", "--goal", "1e309", "1"], "--goal: (inf, 1) is not a point"),
        (
            ["--start", "2", "2", "--goal", "30", "25", "--plot", "plan.txt"],
            "--plot: plan.txt: not an image name matplotlib writes; end it in .png",
        ),
    ],
)
def test_plan_refuses_a_point_that_is_none_and_a_plot_it_cannot_write(
    args: list[str], message: str
) -> None:
    done = zenav("plan", str(OFFICE), *args)
    assert done.returncode == 2 and done.stderr.startswith(f"zenav: {message}"), done.stderr
    assert "Traceback" not in done.stderr


@pytest.mark.parametrize(
    ("name", "field"),
    [("invalid_image.yaml", "image"), ("empty_room.yaml", "image")],
)
def test_plan_bad_map_file_names_file_and_field(shared_data: Path, name: str, field: str) -> None:
    done = zenav(
        "plan",
        str(shared_data / "maps" / "nav2-tests" / name),
        "--start",
        "0",
        "0",
        "--goal",
        "1",
        "1",
    )
    assert done.returncode == 2
    line = done.stderr.strip()
    assert "\n" not in line and name in line and f"{field}:" in line


def test_bench_movingai_matches_every_optimal_length(shared_data: Path) -> None:
    base = shared_data / "movingai"
    done = zenav(
        "bench",
        "movingai",
        str(base / "maps" / "arena.map"),
        str(base / "scen" / "arena.map.scen"),
        "--json",
    )
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert report["scenarios"] == 160 and report["mismatches"] == 0
    assert report["algorithm"] == "jps"  # auto, as for zenav plan
    assert set(report["median_ms_by_class"]) <= {"short", "medium", "long"}


def test_bench_movingai_takes_the_search_to_run(shared_data: Path) -> None:
    base = shared_data / "movingai"
    files = (str(base / "maps" / "arena.map"), str(base / "scen" / "arena.map.scen"))
    done = zenav("bench", "movingai", *files, "--algorithm", "astar", "--limit", "20", "--json")
    assert done.returncode == 0, done.stderr
    report = json.loads(done.stdout)
    assert (report["algorithm"], report["scenarios"], report["mismatches"]) == ("astar", 20, 0)
    bad = zenav("bench", "movingai", *files, "--algorithm", "dijkstra")
    assert bad.returncode == 2 and "--algorithm" in bad.stderr and "Traceback" not in bad.stderr


def test_bench_movingai_refuses_a_scenario_file_with_no_scenarios(
    shared_data: Path, tmp_path: Path
) -> None:
    empty = tmp_path / "arena.map.scen"
    empty.write_text("version 1\n")
    arena = shared_data / "movingai" / "maps" / "arena.map"
    done = zenav("bench", "movingai", str(arena), str(empty))
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert done.stderr.startswith(f"zenav: {empty}: no scenarios") and "nan" not in done.stdout


def test_experiment_table1_prints_the_table_and_verdicts() -> None:
    done = zenav("experiment", "table1", "--repeats", "3")
    assert done.returncode == 0, done.stderr
    assert "| improved A* (octile, key nodes, arcs) |" in done.stdout
    assert "Eq. 3 as printed is the improvement: does not hold" in done.stdout
    assert "Turning points eliminated: holds" in done.stdout


def test_sim_json_reports_a_typed_outcome() -> None:
    done = zenav("sim", "scenarios/paper/table4_room.yaml", "--planner", "hybrid", "--json")
    result = json.loads(done.stdout)
    keys = {
        "outcome",
        "time_s",
        "path_length_m",
        "cycles",
        "min_clearance_m",
        "collisions",
        "plan_time_ms",
        "control_step_ms_p50",
        "control_step_ms_p99",
        "replans",
        "trajectory",
        "min_obstacle_clearance_m",
        "collision_moving",
        "collision_at_rest",
    }
    assert keys <= result.keys()
    assert result["outcome"] == "reached" and done.returncode == 0
    assert result["collisions"] == 0 and result["min_clearance_m"] >= 0.05  # the safety margin
    assert result["min_obstacle_clearance_m"] is None  # the room has no obstacles
    assert result["collision_moving"] == result["collision_at_rest"] == 0
    assert result["trajectory"][0][1:3] == [2.25, 0.35]


def test_sim_bad_scenario_names_file_and_field(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        f"map: {OFFICE}\nstart: [3.0, 1.2]\ngoal: [38.5, 28.5]\nrobot: {{max_speed: -1}}\n"
    )
    done = zenav("sim", str(bad))
    assert done.returncode == 2
    assert "bad.yaml" in done.stderr and "robot.max_speed" in done.stderr
    assert "Traceback" not in done.stderr


def test_a_goal_the_start_cannot_reach_is_no_path_with_its_reason(tmp_path: Path) -> None:
    # The office's corner outside its walls is free but walled off from the start.
    scenario = tmp_path / "walled_off.yaml"
    scenario.write_text(f"map: {OFFICE}\nstart: [3.0, 1.2]\ngoal: [-0.45, -0.45]\n")
    done = zenav("sim", str(scenario))
    assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
    assert done.stdout.startswith("no_path: 0.00 s")
    assert "no control cycle; no_valid_path" in done.stdout
    # Standard JSON, as jq reads it: the clearance of a run that never moved is null, not inf.
    result = json.loads(
        zenav("sim", str(scenario), "--json").stdout, parse_constant=lambda name: name
    )
    assert result["reason"].startswith("no_valid_path: no path from")
    assert result["min_clearance_m"] is None
    table = zenav("bench", "nav", str(scenario), "--no-oracle", "--jobs", "1")
    assert table.returncode == 0 and "| hybrid | all | 1 | 0.0 % |" in table.stdout, table.stderr


def test_bench_nav_reports_a_bad_map_from_its_worker_processes(tmp_path: Path) -> None:
    # The map's error is raised in a worker process and must reach the command whole.
    (tmp_path / "broken.pgm").write_bytes(b"P5\n")
    (tmp_path / "broken.yaml").write_text(
        "image: broken.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
    )
    runs = []
    for name in ("a.yaml", "b.yaml"):
        runs.append(tmp_path / name)
        runs[-1].write_text("map: broken.yaml\nstart: [1.0, 1.0]\ngoal: [2.0, 2.0]\n")
    done = zenav("bench", "nav", *map(str, runs), "--jobs", "2")
    assert done.returncode == 2
    assert done.stderr == (
        "zenav: broken.yaml: image: file 'broken.pgm' is not a readable image (Reached EOF while "
        "reading header); point it at a PGM, PNG or BMP map image\n"
    )


@pytest.mark.parametrize("args", [["--help"], ["plan", "--help"], ["sim", "--help"]])
def test_help_loads_no_numerical_module(args: list[str]) -> None:
    # Help is printed from the command definitions alone: numba, scipy and the simulator
    # are imported only by the command that runs.
    code = (
        "import sys\n"
        "from zenav.cli import app\n"
        f"try:\n    app({args!r}, prog_name='zenav')\nexcept SystemExit:\n    pass\n"
        "heavy = ('numba', 'scipy', 'zenav.sim', 'zenav.planning', 'zenav.navigation')\n"
        "print(sorted(m for m in sys.modules if m.startswith(heavy)))\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO)
    assert done.returncode == 0, done.stderr
    assert "Usage: zenav" in done.stdout
    assert done.stdout.strip().endswith("[]"), done.stdout[-300:]


def test_scenarios_generate_refuses_a_file_for_its_folder(tmp_path: Path) -> None:
    taken = tmp_path / "afile"
    taken.write_text("")
    done = zenav("scenarios", "generate", "--count", "2", "--out", str(taken))
    assert (done.returncode, done.stderr) == (
        2,
        f"zenav: --out: {taken}: a file, not a folder; give a folder for the set\n",
    )


def test_a_map_origin_yaw_is_ignored_with_a_warning(tmp_path: Path) -> None:
    # Nav2's map_server and costmaps ignore the yaw too; zenav says so instead of keeping quiet.
    (tmp_path / "office.pgm").write_bytes((REPO / "maps" / "office.pgm").read_bytes())
    text = (REPO / "maps" / "office.yaml").read_text()
    (tmp_path / "office.yaml").write_text(text.replace("[-0.5, -0.5, 0.0]", "[-0.5, -0.5, 0.5]"))
    done = zenav(
        "plan", str(tmp_path / "office.yaml"), "--start", "3", "1.2", "--goal", "38.5", "28.5"
    )
    assert done.returncode == 0 and done.stdout.startswith("ok: length 55.636 m")
    assert "origin: its yaw 0.5 is ignored, as Nav2's map_server and costmaps ignore it" in (
        done.stderr
    )


@pytest.mark.parametrize(
    ("extra", "planner", "words"),
    [
        ("planner: {v_samples: 1.5}\n", "dwa", "v_samples: must be a whole number, got 1.5"),
        ("planner: {k_att: .inf}\n", "hybrid", "planner.k_att: must be finite, got inf"),
        ("planner: {landmarks: 1000000}\n", "hybrid", "landmarks: must be a count from 0 to 64"),
        ("mode: geometric\nstep: 1.0\n", "hybrid", "step: 1 m a step of dt 0.05 s is 20 m/s"),
    ],
    ids=["count", "infinite gain", "landmarks", "geometric speed"],
)
def test_a_planner_value_out_of_its_kind_is_one_line(
    tmp_path: Path, extra: str, planner: str, words: str
) -> None:
    scenario = tmp_path / "odd.yaml"
    scenario.write_text(f"map: {OFFICE}\nstart: [3.0, 1.2]\ngoal: [8.0, 3.0]\n{extra}")
    done = zenav("sim", str(scenario), "--planner", planner)
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert "odd.yaml" in done.stderr and words in done.stderr, done.stderr
