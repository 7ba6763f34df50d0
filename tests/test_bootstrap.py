"""bootstrap.py: the bench job's report, which it writes with each command's output, stamped with
the commit, to docs/benchmarks.md (here on a fake job list in a scratch repository), and the lock
of exact versions every job installs."""

from __future__ import annotations

import re
import subprocess
import sys
from importlib.metadata import distributions
from pathlib import Path

import pytest

import bootstrap

BIN = Path(sys.executable).parent
TABLE = "| planner | median ms |\n|---|---:|\n| zenav | 1.0 |"
JOBS = [
    ["python", "-c", f"import sys; print({TABLE!r}); print('done', 5 * 10, '%', file=sys.stderr)"],
    ["python", "-c", "import sys; print(sys.argv[1:])", "maps/*.yaml"],
]


def _git(repo: Path, *args: str) -> str:
    done = subprocess.run(
        ["git", "-c", "user.name=zenav", "-c", "user.email=zenav@example.com", *args],
        cwd=repo,
        check=True,
        capture_output=True,
        text=True,
    )
    return done.stdout.strip()


@pytest.fixture
def repo(tmp_path: Path) -> Path:
    """A git repository with one commit holding two map files."""
    (tmp_path / "maps").mkdir()
    for name in ("b.yaml", "a.yaml"):
        (tmp_path / "maps" / name).write_text("resolution: 0.05\n")
    _git(tmp_path, "init", "-q")
    _git(tmp_path, "add", ".")
    _git(tmp_path, "commit", "-q", "-m", "Maps")
    return tmp_path


def test_the_report_holds_each_command_and_its_stdout_under_the_commit(
    repo: Path, capfd: pytest.CaptureFixture[str]
) -> None:
    assert bootstrap.run_bench(JOBS, repo, BIN) == 0
    report = (repo / bootstrap.BENCH_REPORT).read_text()
    commit = _git(repo, "rev-parse", "--short", "HEAD")
    assert report.startswith("# Benchmarks\n")
    assert f"- commit: `{commit}`, working tree clean\n" in report
    assert f"CPUs, Python {sys.version_info.major}.{sys.version_info.minor}." in report
    assert "- load average (1 min): " in report
    # Each command as written (the glob unexpanded), then its stdout as it printed it.
    assert f"## `{' '.join(JOBS[0])}`\n\n{TABLE}\n\n(" in report
    assert f"## `{' '.join(JOBS[1])}`\n\n['maps/a.yaml', 'maps/b.yaml']\n\n(" in report
    assert report.endswith(" s)\n")
    # The progress on stderr and the tables on stdout both reach the terminal; only the tables
    # reach the report.
    terminal = capfd.readouterr()
    assert "done 50 %" in terminal.err and "done 50 %" not in report
    assert TABLE in terminal.out


def test_a_changed_tree_is_stamped_and_the_report_itself_does_not_count(repo: Path) -> None:
    for _ in range(2):  # the second run finds the first one's report: no change to measure
        assert bootstrap.run_bench(JOBS[:1], repo, BIN) == 0
        report = (repo / bootstrap.BENCH_REPORT).read_text()
        assert "working tree clean" in report
    (repo / "maps" / "a.yaml").write_text("resolution: 0.1\n")
    assert bootstrap.run_bench(JOBS[:1], repo, BIN) == 0
    report = (repo / bootstrap.BENCH_REPORT).read_text()
    assert "with uncommitted changes" in report


def test_a_failing_command_stops_the_job_and_leaves_the_report_alone(repo: Path) -> None:
    report = repo / bootstrap.BENCH_REPORT
    report.parent.mkdir()
    report.write_text("the last good run\n")
    failing = ["python", "-c", "raise SystemExit(3)"]
    assert bootstrap.run_bench([JOBS[0], failing, JOBS[1]], repo, BIN) == 3
    assert report.read_text() == "the last good run\n"


def test_the_lock_pins_every_installed_distribution_at_the_version_installed() -> None:
    """constraints.txt is the venv the tests run in, to the version: what a robot and a laptop
    install with ``python3 bootstrap.py`` is what was tested (``python3 bootstrap.py lock``
    writes it again after a dependency changes)."""
    lines = bootstrap.CONSTRAINTS.read_text().splitlines()
    pins = dict(line.split("==") for line in lines if line and not line.startswith("#"))
    installed = {
        canonical(d.metadata["Name"]): d.version
        for d in distributions()
        if canonical(d.metadata["Name"]) not in ("zenav", "pip")
    }
    assert {canonical(name): version for name, version in pins.items()} == installed
    for name in ("eclipse-zenoh", "numpy", "msgspec", "numba"):
        assert canonical(name) in installed


def canonical(name: str) -> str:
    """A distribution's name as pip compares them (PEP 503)."""
    return re.sub(r"[-_.]+", "-", name).lower()
