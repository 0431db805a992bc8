"""The files of a run folder: their names, the columns of its CSV files, and their rows.

A run folder (written by :func:`gtsom_nav.experiments.run.run_experiment`, and in the same
formats by the DQN baseline) holds::

    config.toml     the resolved configuration (every key): repeats the run exactly
    episodes.csv    a row per episode (see EPISODE_COLUMNS)
    evaluation.csv  a row per greedy evaluation episode (see EVALUATION_COLUMNS)
    summary.json    first goal, success over the last episodes, final sizes, timing
    checkpoint.bin  the whole agent at the last episode boundary (Agent.to_bytes)
    reward.png, groups.png, map.png   the run's figures (gtsom_nav.plots.run)
    gtsom-nav.json  the marker: this folder is gtsom-nav's, and of which kind (run, sweep, ...)

Every folder gtsom-nav writes (a run, a sweep, a demo, a baseline run) gets the marker first
(:func:`claim_folder`), and nothing is written into an existing folder that is neither empty
nor marked as one of that kind: a user's own ``episodes.csv`` or ``summary.json`` is never
overwritten.
"""

from __future__ import annotations

import contextlib
import json
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from gtsom_nav._core import Outcome
from gtsom_nav.io.files import atomic_write, csv_text, read_csv_rows

__all__ = [
    "CHECKPOINT_FILE",
    "CONFIG_FILE",
    "EPISODES_FILE",
    "EPISODE_COLUMNS",
    "EVALUATION_COLUMNS",
    "EVALUATION_FILE",
    "FOLDER_KINDS",
    "MARKER_FILE",
    "OUTCOME_NAMES",
    "SUMMARY_FILE",
    "claim_folder",
    "episode_lines",
    "episode_row",
    "episodes_csv",
    "evaluation_csv",
    "evaluation_row",
    "folder_kind",
    "read_episodes",
    "read_evaluation",
    "record_row",
    "release_folder",
]

CONFIG_FILE = "config.toml"
EPISODES_FILE = "episodes.csv"
SUMMARY_FILE = "summary.json"
CHECKPOINT_FILE = "checkpoint.bin"
EVALUATION_FILE = "evaluation.csv"
MARKER_FILE = "gtsom-nav.json"

#: The kinds of folder gtsom-nav writes, as the marker names them, and what writes each.
FOLDER_KINDS = {
    "run": "a run (gtsom-nav run)",
    "sweep": "a sweep (gtsom-nav sweep)",
    "demo": "a demo (gtsom-nav demo)",
    "dqn-run": "a DQN baseline run (gtsom-nav baseline dqn)",
    "dqn-seeds": "DQN baseline runs of several seeds (gtsom-nav baseline dqn --seeds)",
    "replay": "a replay of a laser log (gtsom-nav replay)",
}

#: The columns of episodes.csv. ``episode`` is 1-based, as in the paper's figure 3; ``start``
#: is the 0-based index into the maze's starts the episode began at (empty where none is
#: known: a live robot's episodes; files written before the column have none, and
#: :func:`read_episodes` gives None for them).
EPISODE_COLUMNS = (
    "episode",
    "total_reward",
    "steps",
    "outcome",
    "n_units",
    "n_groups",
    "n_states",
    "ate",
    "start",
)

#: The columns of evaluation.csv: a row per greedy evaluation episode. ``after_episode``: the
#: learning episodes finished when the evaluation ran (its index); ``eval_episode``: 0-based
#: within the evaluation; ``start_index``: which start pose of the maze; ``new_states``: states
#: the evaluation copy created (0 for methods without states); ``final_position_error``: the
#: localization's error at the last step, metres (0 where there is none); ``noise_seed``: the
#: seed of the world's noise in that episode.
EVALUATION_COLUMNS = (
    "after_episode",
    "eval_episode",
    "start_index",
    "total_reward",
    "steps",
    "outcome",
    "new_states",
    "final_position_error",
    "noise_seed",
)

#: An ended episode's outcome as the CSV files write it: the enum member's own name.
OUTCOME_NAMES = {o: o.name for o in (Outcome.goal, Outcome.collision, Outcome.timeout)}


def episode_row(
    episode: int,
    total_reward: float,
    steps: int,
    outcome: Any,
    ate: float,
    *,
    n_units: int = 0,
    n_groups: int = 0,
    n_states: int = 0,
    start: int | None = None,
) -> dict[str, Any]:
    """An episodes.csv row. ``episode`` is 1-based; ``outcome`` an :class:`Outcome`; the
    ATE is written exactly (``repr``), so that a resumed run's CSV equals an unbroken one's;
    ``start`` the index of the maze's start the episode began at (None: not known, written
    empty)."""
    return {
        "episode": episode,
        "total_reward": total_reward,
        "steps": steps,
        "outcome": OUTCOME_NAMES[outcome],
        "n_units": n_units,
        "n_groups": n_groups,
        "n_states": n_states,
        "ate": repr(float(ate)),
        "start": start,
    }


def record_row(record: Any) -> dict[str, Any]:
    """The episodes.csv row of an EpisodeRecord (episodes numbered from 1). Its start is the
    record's ``start_index``, or None (written empty) for an episode begun on an observation
    from outside (``start_index`` -1: a live robot's, or a ROS bag's replayed through the node),
    which began at no start of the maze that the agent knows."""
    return episode_row(
        record.episode + 1,
        record.total_reward,
        record.steps,
        record.outcome,
        record.ate,
        n_units=record.n_units,
        n_groups=record.n_groups,
        n_states=record.n_states,
        start=record.start_index if record.start_index >= 0 else None,
    )


def evaluation_row(
    after_episode: int,
    eval_episode: int,
    start_index: int,
    total_reward: float,
    steps: int,
    outcome: Any,
    final_position_error: float,
    noise_seed: int,
    *,
    new_states: int = 0,
) -> dict[str, Any]:
    """An evaluation.csv row (``outcome`` an :class:`Outcome`; the error written exactly)."""
    return {
        "after_episode": after_episode,
        "eval_episode": eval_episode,
        "start_index": start_index,
        "total_reward": total_reward,
        "steps": steps,
        "outcome": OUTCOME_NAMES[outcome],
        "new_states": new_states,
        "final_position_error": repr(float(final_position_error)),
        "noise_seed": noise_seed,
    }


def episodes_csv(rows: Sequence[dict[str, Any]]) -> str:
    """The text of an episodes.csv holding ``rows`` (dicts of EPISODE_COLUMNS)."""
    return csv_text(EPISODE_COLUMNS, rows)


def episode_lines(rows: Sequence[dict[str, Any]]) -> str:
    """The lines of ``rows`` to append to an episodes.csv (its text without the header)."""
    return csv_text(EPISODE_COLUMNS, rows, header=False)


def evaluation_csv(rows: Sequence[dict[str, Any]]) -> str:
    """The text of an evaluation.csv holding ``rows`` (dicts of EVALUATION_COLUMNS)."""
    return csv_text(EVALUATION_COLUMNS, rows)


def _damaged(path: str | os.PathLike[str], what: str, e: Exception) -> ValueError:
    why = f"no column {e}" if isinstance(e, KeyError) else str(e)
    return ValueError(f"{os.fspath(path)}: not a readable {what} ({why})")


def _start(cell: str | None) -> int | None:
    """An episodes.csv ``start`` cell: None when empty or when the file has no such column."""
    if cell is None or cell == "":
        return None
    if int(cell) < 0:
        raise ValueError(f"start {cell} is not a start index (>= 0, or empty)")
    return int(cell)


def read_episodes(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The rows of an episodes.csv, typed (ints, floats, outcome names; ``start`` an int, or
    None where the row gives none or the file predates the column). ValueError naming the file
    when a row or column is damaged."""
    try:
        return [
            {
                "episode": int(row["episode"]),
                "total_reward": float(row["total_reward"]),
                "steps": int(row["steps"]),
                "outcome": row["outcome"],
                "n_units": int(row["n_units"]),
                "n_groups": int(row["n_groups"]),
                "n_states": int(row["n_states"]),
                "ate": float(row["ate"]),
                "start": _start(row.get("start")),
            }
            for row in read_csv_rows(path)
        ]
    except (KeyError, TypeError, ValueError) as e:  # a missing column or cell, a bad number
        raise _damaged(path, EPISODES_FILE, e) from None


def read_evaluation(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The rows of an evaluation.csv, typed (ints, floats, outcome names). ValueError naming
    the file when a row or column is damaged."""
    ints = ("after_episode", "eval_episode", "start_index", "steps", "new_states", "noise_seed")
    typed = []
    try:
        for row in read_csv_rows(path):
            t: dict[str, Any] = {k: int(row[k]) for k in ints}
            t["total_reward"] = float(row["total_reward"])
            t["final_position_error"] = float(row["final_position_error"])
            t["outcome"] = row["outcome"]
            typed.append({k: t[k] for k in EVALUATION_COLUMNS})
    except (KeyError, TypeError, ValueError) as e:
        raise _damaged(path, EVALUATION_FILE, e) from None
    return typed


# ---- the folder marker ---------------------------------------------------------------------


def _is_leftover(name: str) -> bool:
    """A temporary file of :func:`~gtsom_nav.io.files.atomic_write` left by a killed process."""
    return name.startswith(".") and name.endswith(".tmp")


def folder_kind(path: str | os.PathLike[str]) -> str | None:
    """The kind of gtsom-nav folder ``path`` is (a key of :data:`FOLDER_KINDS`), from its
    marker; None without a marker. ValueError naming the marker when it cannot be read."""
    marker = Path(path) / MARKER_FILE
    if not os.path.lexists(marker):
        return None
    try:
        data = json.loads(marker.read_bytes().decode("utf-8"))
    except (OSError, ValueError) as e:
        raise ValueError(f"{marker}: cannot read this folder marker: {e}") from None
    kind = data.get("kind") if isinstance(data, dict) else None
    if kind not in FOLDER_KINDS:
        raise ValueError(f"{marker}: not a gtsom-nav folder marker (kind {kind!r})")
    return str(kind)


def claim_folder(
    path: str | os.PathLike[str],
    kind: str,
    *,
    reuse: bool = False,
    legacy: Callable[[Path], bool] | None = None,
) -> Path:
    """Make ``path`` a folder of ``kind`` to write into, marked as such, or refuse it.

    Accepted: a path that does not exist (created), an empty folder, or a folder whose marker
    names ``kind`` and that holds nothing else (with ``reuse``: whatever else it holds, as a
    sweep folder being continued). An unmarked folder that ``legacy(path)`` accepts (one
    written before the marker existed) is marked and accepted. Anything else raises
    FileExistsError naming the folder and what it holds: gtsom-nav never writes into a folder
    it did not create.

    The claim is exclusive: the folder is locked (``flock``) for this process until
    :func:`release_folder` or the process ends, and a second process claiming it meanwhile is
    refused at once (FileExistsError), so that two runs or sweeps never write into one
    folder together. With the lock taken, the temporary files a killed process's atomic
    writes left (``.NAME.*.tmp``) are deleted.
    """
    if kind not in FOLDER_KINDS:
        raise ValueError(f"unknown folder kind {kind!r}; known: {', '.join(FOLDER_KINDS)}")
    folder = Path(path)
    if os.path.lexists(folder) and not folder.is_dir():
        raise FileExistsError(f"{folder}: exists and is not a folder")
    created = not os.path.lexists(folder)
    folder.mkdir(parents=True, exist_ok=True)
    fresh_lock = _lock(folder)
    try:
        _claim_locked(folder, kind, reuse, legacy)
    except BaseException:
        if fresh_lock:
            release_folder(folder)
        if created:
            with contextlib.suppress(OSError):
                folder.rmdir()
        raise
    _remove_leftovers(folder)
    return folder


#: The folders this process holds (claim_folder): resolved path -> the open descriptor of the
#: folder, locked with flock. The lock lasts until release_folder or the process's end (the
#: kernel drops it then, however the process ended: a killed run leaves no stale lock).
_HELD: dict[Path, int] = {}


def _lock(folder: Path) -> bool:
    """Take ``folder``'s exclusive lock for this process, or refuse at once (FileExistsError)
    when another process holds it. True when taken now, False when this process held it
    already."""
    key = folder.resolve()
    if key in _HELD:
        return False
    try:
        import fcntl
    except ImportError:  # not POSIX: no lock (the marker's checks remain)
        return False
    fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        raise FileExistsError(
            f"{folder}: another gtsom-nav process is writing into this folder now (it holds "
            "the folder's lock); wait for it to end, or choose another folder"
        ) from None
    except OSError:
        os.close(fd)  # a file system without flock: no lock
        return False
    _HELD[key] = fd
    return True


def release_folder(path: str | os.PathLike[str]) -> None:
    """Give up the lock :func:`claim_folder` took on ``path`` (nothing if not held)."""
    fd = _HELD.pop(Path(path).resolve(), None)
    if fd is not None:
        os.close(fd)


def _remove_leftovers(folder: Path) -> None:
    """Delete the temporary files a killed process's atomic writes left in ``folder`` (this
    process holds its lock: no other writer's file is in flight)."""
    for p in folder.iterdir():
        if _is_leftover(p.name) and p.is_file() and not p.is_symlink():
            with contextlib.suppress(OSError):
                p.unlink()


def _claim_locked(
    folder: Path, kind: str, reuse: bool, legacy: Callable[[Path], bool] | None
) -> None:
    held = (
        sorted(
            p.name for p in folder.iterdir() if p.name != MARKER_FILE and not _is_leftover(p.name)
        )
        if folder.is_dir()
        else []
    )
    marked = folder_kind(folder) if folder.is_dir() else None
    if marked is not None and marked != kind:
        raise FileExistsError(
            f"{folder} is {FOLDER_KINDS[marked]} folder, not {FOLDER_KINDS[kind]} folder: "
            "choose another folder"
        )
    if marked is None and held and not (legacy is not None and legacy(folder)):
        shown = ", ".join(held[:4]) + (", ..." if len(held) > 4 else "")
        raise FileExistsError(
            f"{folder} is not empty ({shown}) and not a gtsom-nav folder (no {MARKER_FILE}): "
            "gtsom-nav writes only into a new or empty folder, never over files it did not "
            "write; choose another folder"
        )
    if marked is not None and held and not reuse:
        shown = ", ".join(held[:4]) + (", ..." if len(held) > 4 else "")
        raise FileExistsError(
            f"{folder} already holds {FOLDER_KINDS[kind]} ({shown}); choose another folder"
        )
    if marked is None:
        marker = {"kind": kind, "written_by": "gtsom-nav", "format": 1}
        atomic_write(folder / MARKER_FILE, json.dumps(marker, indent=2) + "\n")
