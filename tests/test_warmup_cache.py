"""The warm-up drops zenav's cached kernels when any source changed since they were cached:
numba alone would keep a caller's machine code with the old version of a callee inlined."""

from __future__ import annotations

from pathlib import Path

import pytest

from zenav.sim.warmup import drop_stale_kernels, record_fingerprint


def package(root: Path) -> Path:
    """A package folder ``zenav`` with two modules and their cached kernels."""
    folder = root / "zenav"
    (folder / "local" / "__pycache__").mkdir(parents=True)
    (folder / "local" / "sweep.py").write_text("def callee(): return 1\n")
    (folder / "local" / "guard.py").write_text("def caller(): return callee()\n")
    cache(folder)
    return folder


def cache(folder: Path) -> list[Path]:
    """Cached kernels of both modules, as numba names them."""
    files = [folder / "local" / "__pycache__" / f"guard.caller-1.py311.{e}" for e in ("nbi", "nbc")]
    files.append(folder / "local" / "__pycache__" / "sweep.callee-1.py311.nbi")
    for path in files:
        path.write_bytes(b"kernel")
    return files


def test_a_cache_without_a_fingerprint_is_dropped_then_kept_until_a_source_changes(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    folder = package(tmp_path)
    assert drop_stale_kernels(folder) == 3  # warmed by an older zenav: not to be trusted
    files = cache(folder)
    record_fingerprint(folder)
    assert drop_stale_kernels(folder) == 0 and all(p.is_file() for p in files)
    (folder / "local" / "sweep.py").write_text("def callee(): return 2\n")  # the callee alone
    assert drop_stale_kernels(folder) == 3 and not any(p.exists() for p in files)
    assert drop_stale_kernels(folder) == 0  # no kernel left to drop


def test_under_numba_cache_dir_the_kernels_there_are_dropped(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    folder = package(tmp_path / "src")
    elsewhere = tmp_path / "cache"
    kernel = elsewhere / "src_zenav_local" / "guard.caller-1.py311.nbi"
    kernel.parent.mkdir(parents=True)
    kernel.write_bytes(b"kernel")
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(elsewhere))
    assert drop_stale_kernels(folder) == 1 and not kernel.exists()
    record_fingerprint(folder)
    assert (elsewhere / "__pycache__" / "zenav-kernels.sha256").is_file()
    assert drop_stale_kernels(folder) == 0
