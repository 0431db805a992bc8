"""The report's cache of DQN run folders: the DQN baselines are the report's long runs (a
120k-step run takes minutes of a core; twenty of them more than the rest of the report), so
their finished run folders are kept in a folder under version control (studies/run_report.py's
``--baseline-cache``, docs/results/baseline_runs) and reused by every later report unless
``--rerun-baselines`` is given.

Layout: ``<cache>/<method key>/<maze>/dqn__<maze>__seed=NNN/`` holding the run's
:data:`CACHED_FILES` as :func:`~gtsom_nav.experiments.baselines.dqn.run_dqn` wrote them, the
CSVs gzipped (:data:`GZIPPED`: a 120k-step run's episodes.csv is ~270 KB, ~75 KB gzipped;
restored byte for byte). A cached run is reused only when its summary.json says it was run
with the budget and the evaluation schedule asked for now (a DQN budget taken from the
default's median steps changes whenever the default does: the cache then misses and the runs
are redone).
"""

from __future__ import annotations

import gzip
import json
import shutil
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from gtsom_nav.io.run_folder import EPISODES_FILE, EVALUATION_FILE, SUMMARY_FILE, claim_folder

__all__ = ["CACHED_FILES", "GZIPPED", "restore_runs", "store_runs"]

#: The files of a DQN run folder the cache keeps (the marker makes the copy a run folder).
CACHED_FILES = ("gtsom-nav.json", EPISODES_FILE, EVALUATION_FILE, SUMMARY_FILE)
#: The files kept gzipped in the cache, as ``<name>.gz``.
GZIPPED = (EPISODES_FILE, EVALUATION_FILE)


def _cached_name(name: str) -> str:
    return f"{name}.gz" if name in GZIPPED else name


def _read_cached(folder: Path, name: str) -> bytes:
    data = (folder / _cached_name(name)).read_bytes()
    return gzip.decompress(data) if name in GZIPPED else data


def _write_cached(folder: Path, name: str, data: bytes) -> None:
    if name in GZIPPED:  # mtime 0: the same run gives the same bytes (no churn in git)
        data = gzip.compress(data, compresslevel=9, mtime=0)
    (folder / _cached_name(name)).write_bytes(data)


def _complete(folder: Path) -> bool:
    return all((folder / _cached_name(f)).is_file() for f in CACHED_FILES)


def _matches(summary_path: Path, expected: Mapping[str, Any]) -> bool:
    try:
        summary = json.loads(summary_path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    return isinstance(summary, dict) and all(summary.get(k) == v for k, v in expected.items())


def restore_runs(
    cache: Path, out: Path, folders: Sequence[str], expected: Mapping[str, Any]
) -> list[str]:
    """Copy each of ``folders`` (run folder names) from ``cache`` into ``out`` where the cache
    holds it complete and its summary matches ``expected`` and ``out`` does not hold it yet.
    Returns the names restored. ``out`` is claimed as a DQN seed sweep's folder first."""
    restored: list[str] = []
    for name in folders:
        source, target = cache / name, out / name
        if (target / SUMMARY_FILE).is_file():
            continue
        if not _complete(source) or not _matches(source / SUMMARY_FILE, expected):
            continue
        if not restored:
            claim_folder(out, "dqn-seeds", reuse=True)
        if target.exists():
            shutil.rmtree(target)  # a half-done run of ours (claimed above): redone by copy
        target.mkdir(parents=True)
        for f in (*[f for f in CACHED_FILES if f != SUMMARY_FILE], SUMMARY_FILE):
            (target / f).write_bytes(_read_cached(source, f))  # the summary last: complete
        restored.append(name)
    return restored


def store_runs(out: Path, cache: Path, folders: Sequence[str]) -> list[str]:
    """Copy each finished run folder of ``folders`` from ``out`` into ``cache`` (replacing a
    stale copy; the summary is copied last, so an interrupted store leaves no complete-looking
    copy). Returns the names stored."""
    stored: list[str] = []
    for name in folders:
        source, target = out / name, cache / name
        if not all((source / f).is_file() for f in CACHED_FILES):
            continue
        if _complete(target) and all(
            _read_cached(target, f) == (source / f).read_bytes() for f in CACHED_FILES
        ):
            continue
        if target.exists():
            shutil.rmtree(target)
        target.mkdir(parents=True)
        for f in (*[f for f in CACHED_FILES if f != SUMMARY_FILE], SUMMARY_FILE):
            _write_cached(target, f, (source / f).read_bytes())
        stored.append(name)
    return stored
