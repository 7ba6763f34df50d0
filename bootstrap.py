#!/usr/bin/env python3
"""Set up zenav in ./.venv (if missing or stale) and run one job: demo, test or bench.

Needs only Python >= 3.11 with pip and venv. Usage::

    python3 bootstrap.py demo     # install, then run the main job
    python3 bootstrap.py test     # install, then lint, type-check and run the whole test suite
    python3 bootstrap.py bench    # install, run the benchmarks and write docs/benchmarks.md
    python3 bootstrap.py install  # install, and nothing else (a robot, a laptop)
    python3 bootstrap.py lock     # install pyproject.toml's dependencies, pin them: constraints.txt

Every job installs the exact versions of constraints.txt, so that a robot and a laptop run the
same zenav, Zenoh and numpy; ``lock`` writes that file from the venv after a dependency changes.
The install ends by warming numba's cache (every kernel compiled once, a second or so when it is
warm already; all of them anew when zenav's sources changed since, as numba would keep a
changed callee's old code inlined), so that a job's first plan or control cycle never waits for
a compiler.
"""

from __future__ import annotations

import glob
import hashlib
import os
import platform
import subprocess
import sys
import time
import venv
from datetime import UTC, datetime
from pathlib import Path

REPO = Path(__file__).resolve().parent
VENV = REPO / ".venv"
BIN = VENV / ("Scripts" if sys.platform == "win32" else "bin")
STAMP = VENV / ".zenav-installed"
CONSTRAINTS = REPO / "constraints.txt"
"""The lock: every installed distribution at its exact version (``python3 bootstrap.py lock``)."""
LOCK_HEADER = """# The exact versions zenav is tested with, on every machine (pip constraints).
# Written by `python3 bootstrap.py lock` from its venv (pip freeze); do not edit by hand.
# Install: pip install -c constraints.txt -e '.[dev]'
"""
BENCH_REPORT = Path("docs") / "benchmarks.md"
"""Where the bench job writes what its commands print (relative to the repository)."""
REPORT_INTRO = """# Benchmarks

Written by `python3 bootstrap.py bench`, which runs each command below and copies what it prints;
do not edit it by hand. Every figure comes from this one run, each baseline measured in the same
run: read the medians and ratios, for absolute times drift with the machine's load."""

DEMO = [
    ["zenav", "demo"],
]
TEST = [
    ["ruff", "check", "."],
    ["mypy"],
    ["pytest", "-q", "-n", "auto", "--dist", "loadfile"],
]
FAMILY_PLANNERS = ["--planner", "hybrid", "--planner", "astar-dwa", "--planner", "apf"]
BENCH = [
    ["python", "-m", "bench.messages_bench"],
    ["python", "-m", "bench.astar_bench", "grid"],
    ["python", "-m", "bench.astar_bench", "latency"],
    ["python", "-m", "bench.landmark_payoff"],
    ["python", "-m", "bench.astar_bench", "movingai"],
    ["zenav", "experiment", "table1"],
    ["python", "-m", "bench.nav_speed"],
    ["python", "-m", "bench.nav_seeds"],
    ["python", "-m", "bench.nav_yield"],
    ["python", "-m", "bench.nav_yield", "--kind", "standing"],
    [
        "zenav",
        "bench",
        "nav",
        "scenarios/generated/gen*.yaml",
        "--planner",
        "hybrid",
        "--planner",
        "astar-dwa",
        "--planner",
        "iastar-dwa",
        "--planner",
        "apf",
    ],
    *(  # the scenario families (scenarios/README.md), each beside its baselines
        ["zenav", "bench", "nav", f"scenarios/{family}/{family}*.yaml", *FAMILY_PLANNERS]
        for family in ("crossing", "forest", "oncoming")
    ),
    ["zenav", "bench", "latency"],
    ["zenav", "bench", "replay"],
    ["zenav", "bench", "fleet", "--min-robots", "16", "--max-robots", "40"],
    ["python", "-m", "bench.services_bench", "plan"],
    ["python", "-m", "bench.planner_start"],
    ["python", "-m", "bench.planner_start", "--cost-weight", "1"],
    ["python", "-m", "bench.services_bench", "lockstep"],
]
JOBS: dict[str, list[list[str]]] = {
    "demo": DEMO,
    "test": TEST,
    "bench": BENCH,
    "install": [],
    "lock": [],
}


def _install(locked: bool = True) -> None:
    """Create the venv and install zenav with its dev extras at the lock's versions (``locked``;
    else whatever pip resolves, for :func:`lock`), unless pyproject.toml and the lock are
    unchanged since the last install."""
    if sys.version_info < (3, 11):  # noqa: UP036 - this script runs on any python3
        sys.exit(f"zenav needs Python >= 3.11, this is {sys.version.split()[0]}")
    sources = [REPO / "pyproject.toml", *([CONSTRAINTS] if locked else [])]
    digest = hashlib.sha256(b"".join(p.read_bytes() for p in sources)).hexdigest()
    if STAMP.is_file() and STAMP.read_text() == digest:
        return
    if not (BIN / "python").exists():
        print(f"creating {VENV}", flush=True)
        venv.EnvBuilder(with_pip=True).create(VENV)
    pip = [str(BIN / "python"), "-m", "pip", "install", "--disable-pip-version-check", "-q"]
    constraints = ["-c", str(CONSTRAINTS)] if locked else []
    subprocess.run([*pip, *constraints, "-e", f"{REPO}[dev]"], check=True)
    STAMP.write_text(digest)


def lock(bin_dir: Path = BIN, path: Path = CONSTRAINTS) -> None:
    """Write every distribution installed in the venv at ``bin_dir``, but zenav itself and pip,
    at its exact version to ``path``."""
    frozen = subprocess.run(
        [str(bin_dir / "python"), "-m", "pip", "freeze", "--all", "--exclude-editable",
         "--exclude", "pip", "--disable-pip-version-check"],
        capture_output=True, text=True, check=True,
    ).stdout  # fmt: skip
    pins = sorted((line for line in frozen.splitlines() if "==" in line), key=str.lower)
    path.write_text(LOCK_HEADER + "".join(f"{pin}\n" for pin in pins))
    print(f"wrote {path}: {len(pins)} pinned", flush=True)


def _warm() -> None:
    """Compile zenav's numba kernels into numba's on-disk cache (or load them, when it is warm)."""
    subprocess.run([str(BIN / "python"), "-m", "zenav.sim.warmup"], check=True)


def _expand(arg: str, repo: Path) -> list[str]:
    """A glob pattern becomes the sorted files it matches, as in a shell (the jobs run without
    one); one that matches nothing stays as it is, for the command to name the missing file."""
    return sorted(glob.glob(arg, root_dir=repo)) or [arg]


def _run(command: list[str], repo: Path, bin_dir: Path, capture: bool = False) -> tuple[int, str]:
    """Run one job command from ``bin_dir`` in ``repo``: (exit code, its stdout if ``capture``).

    A captured stdout is echoed line by line as it comes; stderr (progress bars) goes straight
    to the terminal either way.
    """
    print("$", " ".join(command), flush=True)
    argv = [str(bin_dir / command[0]), *(a for arg in command[1:] for a in _expand(arg, repo))]
    if not capture:
        return subprocess.run(argv, cwd=repo).returncode, ""
    lines = []
    with subprocess.Popen(argv, cwd=repo, stdout=subprocess.PIPE, text=True) as process:
        assert process.stdout is not None
        for line in process.stdout:
            sys.stdout.write(line)
            sys.stdout.flush()
            lines.append(line)
    return process.returncode, "".join(lines)


def _git(repo: Path, *args: str) -> str | None:
    """``git args`` in ``repo``, its stdout stripped; None outside a checkout or without git."""
    try:
        done = subprocess.run(["git", *args], cwd=repo, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    return done.stdout.strip()


def _provenance(repo: Path, bin_dir: Path) -> list[str]:
    """The report's header lines: the commit (and whether the tree differs from it; the report
    itself does not count), the date, the machine and the venv's Python."""
    commit = _git(repo, "rev-parse", "--short", "HEAD")
    changes = _git(repo, "status", "--porcelain", "--", ".", f":(exclude){BENCH_REPORT}")
    if commit is None:
        source = "not a git checkout"
    else:
        source = f"`{commit}`, " + ("with uncommitted changes" if changes else "working tree clean")
    python = subprocess.run(
        [str(bin_dir / "python"), "-c", "import platform; print(platform.python_version())"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    return [
        f"- commit: {source}",
        f"- date: {datetime.now(UTC):%Y-%m-%d %H:%M} UTC",
        f"- machine: {platform.system()} {platform.machine()}, {os.cpu_count()} CPUs, "
        f"Python {python}",
    ]


def _load() -> str:
    """The machine's 1-minute load average: the times are only as steady as the machine was."""
    return f"{os.getloadavg()[0]:.1f}" if hasattr(os, "getloadavg") else "unknown"


def run_job(commands: list[list[str]], repo: Path = REPO, bin_dir: Path = BIN) -> int:
    """Run ``commands`` in turn; the first that fails stops the job with its exit code."""
    for command in commands:
        code, _ = _run(command, repo, bin_dir)
        if code != 0:
            return code
    return 0


def run_bench(commands: list[list[str]], repo: Path = REPO, bin_dir: Path = BIN) -> int:
    """Run ``commands`` as :func:`run_job` does and write what each printed, with the commit,
    date and machine, to ``repo / BENCH_REPORT``; if one fails, the report is left as it was."""
    header = _provenance(repo, bin_dir)  # the tree the benchmarks measure, before they run
    load = _load()
    sections = []
    began = time.monotonic()
    for command in commands:
        t0 = time.monotonic()
        code, output = _run(command, repo, bin_dir, capture=True)
        if code != 0:
            print(f"{BENCH_REPORT} not written: {' '.join(command)} exited {code}", file=sys.stderr)
            return code
        seconds = time.monotonic() - t0
        sections.append(f"## `{' '.join(command)}`\n\n{output.strip()}\n\n({seconds:.0f} s)")
    header.append(f"- load average (1 min): {load} at the start, {_load()} at the end")
    header.append(f"- duration: {(time.monotonic() - began) / 60.0:.0f} min")
    report = repo / BENCH_REPORT
    report.parent.mkdir(exist_ok=True)
    report.write_text("\n\n".join([REPORT_INTRO, "\n".join(header), *sections]) + "\n")
    print(f"wrote {report}", flush=True)
    return 0


def main(argv: list[str]) -> int:
    if len(argv) != 1 or argv[0] not in JOBS:
        print(__doc__, file=sys.stderr)
        return 2
    if argv[0] == "lock":
        _install(locked=False)
        lock()
        return 0
    _install()
    _warm()
    (REPO / "out").mkdir(exist_ok=True)
    if argv[0] == "bench":
        return run_bench(BENCH)
    return run_job(JOBS[argv[0]])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
