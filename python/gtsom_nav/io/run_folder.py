"""The files of a run folder: their names, the columns of its CSV files, and their rows.

A run folder (written by :func:`gtsom_nav.experiments.run.run_experiment`, and in the same
formats by the DQN baseline) holds::

    config.toml     the resolved configuration (every key): repeats the run exactly
    episodes.csv    a row per episode (see EPISODE_COLUMNS)
    evaluation.csv  a row per greedy evaluation episode (see EVALUATION_COLUMNS)
    summary.json    first goal, success over the last episodes, final sizes, timing
    checkpoint.bin  the whole agent at the last episode boundary (Agent.to_bytes)
    reward.png, groups.png, map.png   the run's figures (gtsom_nav.plots.run)
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

from gtsom_nav._core import Outcome
from gtsom_nav.io.files import csv_text, read_csv_rows

__all__ = [
    "CHECKPOINT_FILE",
    "CONFIG_FILE",
    "EPISODES_FILE",
    "EPISODE_COLUMNS",
    "EVALUATION_COLUMNS",
    "EVALUATION_FILE",
    "OUTCOME_NAMES",
    "SUMMARY_FILE",
    "episode_row",
    "episodes_csv",
    "evaluation_csv",
    "evaluation_row",
    "read_episodes",
    "read_evaluation",
]

CONFIG_FILE = "config.toml"
EPISODES_FILE = "episodes.csv"
SUMMARY_FILE = "summary.json"
CHECKPOINT_FILE = "checkpoint.bin"
EVALUATION_FILE = "evaluation.csv"

#: The columns of episodes.csv. ``episode`` is 1-based, as in the paper's figure 3.
EPISODE_COLUMNS = (
    "episode",
    "total_reward",
    "steps",
    "outcome",
    "n_units",
    "n_groups",
    "n_states",
    "ate",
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
) -> dict[str, Any]:
    """An episodes.csv row. ``episode`` is 1-based; ``outcome`` an :class:`Outcome`; the
    ATE is written exactly (``repr``), so that a resumed run's CSV equals an unbroken one's."""
    return {
        "episode": episode,
        "total_reward": total_reward,
        "steps": steps,
        "outcome": OUTCOME_NAMES[outcome],
        "n_units": n_units,
        "n_groups": n_groups,
        "n_states": n_states,
        "ate": repr(float(ate)),
    }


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


def evaluation_csv(rows: Sequence[dict[str, Any]]) -> str:
    """The text of an evaluation.csv holding ``rows`` (dicts of EVALUATION_COLUMNS)."""
    return csv_text(EVALUATION_COLUMNS, rows)


def read_episodes(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The rows of an episodes.csv, typed (ints, floats, outcome names)."""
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
        }
        for row in read_csv_rows(path)
    ]


def read_evaluation(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The rows of an evaluation.csv, typed (ints, floats, outcome names)."""
    ints = ("after_episode", "eval_episode", "start_index", "steps", "new_states", "noise_seed")
    typed = []
    for row in read_csv_rows(path):
        t: dict[str, Any] = {k: int(row[k]) for k in ints}
        t["total_reward"] = float(row["total_reward"])
        t["final_position_error"] = float(row["final_position_error"])
        t["outcome"] = row["outcome"]
        typed.append({k: t[k] for k in EVALUATION_COLUMNS})
    return typed
