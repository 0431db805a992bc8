"""One run of the paper's experiment into a run folder, resumable.

A run folder holds::

    config.toml     the resolved configuration (every key): repeats the run exactly
    episodes.csv    a row per episode (see EPISODE_COLUMNS)
    evaluation.csv  a row per greedy evaluation episode (see EVALUATION_COLUMNS), every
                    ``run.eval_every`` learning episodes and after the last one; absent when
                    ``run.eval_every = 0``
    summary.json    first goal, success over the last 50 episodes, final sizes, timing, and
                    the greedy success rate of the final evaluation
    checkpoint.bin  the whole agent at the last episode boundary (Agent.to_bytes)
    reward.png      the paper's figure 3: a dot per episode and the 12-episode moving average
    groups.png      the paper's figure 4: where each GTSOM group wins, and the unit graph
    map.png         the occupancy grid with the walls and the last episodes' paths

Every file is written atomically (a temporary file in the same folder, then ``os.replace``),
so a kill at any moment leaves each file either as it was or complete (a power cut is another
matter: see ``atomic_write(durable=True)``). The checkpoint and
episodes.csv are written at every episode boundary (``checkpoint_every``); a resumed run
(``resume=True``) reloads the checkpoint and continues, and its episodes.csv equals that of
the same run never stopped.

Greedy evaluation (``gtsom_nav.evaluate``, C++ evaluation.hpp) runs on copies of the agent, so
it never changes the learning run: episodes.csv is the same with or without it. Each
evaluation covers every start pose of the maze ``run.eval_episodes_per_start`` times, with
epsilon 0 and no Q-updates; its noise comes from ``evaluation_seed(run seed, after_episode,
eval_episode)``. evaluation.csv is written with the checkpoint, and a resumed run drops the rows
of evaluations after its checkpoint before redoing them, so it equals an uninterrupted run's.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import os
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gtsom_nav._core import Agent, AgentParams, EvaluationParams, Maze, Outcome, evaluate
from gtsom_nav.config import Config

__all__ = [
    "EPISODE_COLUMNS",
    "EVALUATION_COLUMNS",
    "RunResult",
    "agent_params",
    "atomic_write",
    "config_fingerprint",
    "evaluation_csv",
    "load_maze",
    "read_episodes",
    "read_evaluation",
    "run_experiment",
    "summarize",
    "summarize_evaluation",
]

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

_OUTCOME_NAMES = {Outcome.goal: "goal", Outcome.collision: "collision", Outcome.timeout: "timeout"}

CONFIG_FILE = "config.toml"
EPISODES_FILE = "episodes.csv"
SUMMARY_FILE = "summary.json"
CHECKPOINT_FILE = "checkpoint.bin"
EVALUATION_FILE = "evaluation.csv"
#: Evaluations at the end of a run averaged by summary.json's greedy_success_last_3.
EVAL_AVERAGE_LAST = 3


def atomic_write(path: str | os.PathLike[str], data: str | bytes, *, durable: bool = False) -> None:
    """Write ``data`` to ``path`` atomically: a temporary file beside it, then a rename, so a
    killed process leaves the old file or the new one, never a part. ``durable`` also fsyncs
    the data before the rename (survives a power cut too; ~2 ms a call here)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, mode, **({} if mode == "wb" else {"encoding": "utf-8"})) as f:
            f.write(data)
            if durable:
                f.flush()
                os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def load_maze(spec: str) -> Maze:
    """A maze from a built-in name (``Maze.builtin_names()``), an ASCII file (``.txt``) or a
    ROS map_server YAML (``.yaml``/``.yml``). Raises ValueError naming the spec."""
    if spec in Maze.builtin_names():
        return Maze.builtin(spec)
    path = Path(spec)
    if path.suffix.lower() in (".yaml", ".yml"):
        return Maze.from_ros_map(str(path))
    if path.exists():
        return Maze.from_ascii(path.read_text(encoding="utf-8"), name=path.stem, source=str(path))
    raise ValueError(
        f"maze {spec!r}: not a built-in ({', '.join(Maze.builtin_names())}) nor an existing "
        "file (.txt ASCII maze or .yaml ROS map)"
    )


def agent_params(config: Config) -> AgentParams:
    """The AgentParams of a config: one section per level, and the run's seed."""
    return AgentParams(
        world=config.world,
        gtsom=config.gtsom,
        mapper=config.mapper,
        state_space=config.state_space,
        q_learning=config.q_learning,
        exploration=config.exploration,
        seed=config.run.seed,
    )


def config_fingerprint(config: Config) -> str:
    """SHA-256 of the resolved config's TOML: stored in every checkpoint and checked on
    resume, so that a checkpoint is never continued under another configuration."""
    return hashlib.sha256(config.to_toml(comments=False).encode("utf-8")).hexdigest()


def _record_row(record: Any) -> dict[str, Any]:
    return {
        "episode": record.episode + 1,
        "total_reward": record.total_reward,
        "steps": record.steps,
        "outcome": _OUTCOME_NAMES[record.outcome],
        "n_units": record.n_units,
        "n_groups": record.n_groups,
        "n_states": record.n_states,
        "ate": repr(float(record.ate)),  # exact: the CSV of a resumed run must equal
    }


def _raw_rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def _episodes_csv(rows: list[dict[str, Any]]) -> str:
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=EPISODE_COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return out.getvalue()


def _evaluation_row(after_episode: int, e: Any) -> dict[str, Any]:
    return {
        "after_episode": after_episode,
        "eval_episode": e.eval_episode,
        "start_index": e.start_index,
        "total_reward": e.total_reward,
        "steps": e.steps,
        "outcome": _OUTCOME_NAMES[e.outcome],
        "new_states": e.new_states,
        "final_position_error": repr(float(e.final_position_error)),
        "noise_seed": e.noise_seed,
    }


def evaluation_csv(rows: list[dict[str, Any]]) -> str:
    """The text of an evaluation.csv holding ``rows`` (dicts of EVALUATION_COLUMNS)."""
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=EVALUATION_COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return out.getvalue()


def read_evaluation(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The rows of an evaluation.csv, typed (ints, floats, outcome names)."""
    ints = ("after_episode", "eval_episode", "start_index", "steps", "new_states", "noise_seed")
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    typed = []
    for row in rows:
        t: dict[str, Any] = {k: int(row[k]) for k in ints}
        t["total_reward"] = float(row["total_reward"])
        t["final_position_error"] = float(row["final_position_error"])
        t["outcome"] = row["outcome"]
        typed.append({k: t[k] for k in EVALUATION_COLUMNS})
    return typed


def summarize_evaluation(
    rows: list[dict[str, Any]], *, last: int = EVAL_AVERAGE_LAST
) -> dict[str, Any]:
    """From evaluation.csv rows: the greedy success rate (goal fraction) of the final
    evaluation, its mean over the last ``last`` evaluations, the final evaluation's mean reward,
    and the first evaluation whose every episode reached the goal (its after_episode, or None).
    Every value is None without rows."""
    by_eval: dict[int, list[dict[str, Any]]] = {}
    for r in rows:
        by_eval.setdefault(r["after_episode"], []).append(r)
    rates = {k: sum(r["outcome"] == "goal" for r in v) / len(v) for k, v in by_eval.items()}
    order = sorted(by_eval)
    if not order:
        return {
            "evaluations": 0,
            "greedy_success_final": None,
            f"greedy_success_last_{last}": None,
            "greedy_reward_final": None,
            "greedy_first_all_goal_after": None,
        }
    final = by_eval[order[-1]]
    return {
        "evaluations": len(order),
        "greedy_success_final": rates[order[-1]],
        f"greedy_success_last_{last}": sum(rates[k] for k in order[-last:]) / len(order[-last:]),
        "greedy_reward_final": sum(r["total_reward"] for r in final) / len(final),
        "greedy_first_all_goal_after": next((k for k in order if rates[k] == 1.0), None),
    }


def read_episodes(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """The rows of an episodes.csv, typed (ints, floats, outcome names)."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    typed = []
    for row in rows:
        typed.append(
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
        )
    return typed


def summarize(rows: list[dict[str, Any]], *, window: int = 50) -> dict[str, Any]:
    """first_goal_episode (1-based, or None), success over the last ``window`` episodes, the
    final sizes, and the mean ATE, from episodes.csv rows."""
    first_goal = next((r["episode"] for r in rows if r["outcome"] == "goal"), None)
    last = rows[-window:]
    success = sum(r["outcome"] == "goal" for r in last) / len(last) if last else math.nan
    final = rows[-1] if rows else {}
    return {
        "episodes": len(rows),
        "first_goal_episode": first_goal,
        f"success_rate_last_{window}": success,
        "goals": sum(r["outcome"] == "goal" for r in rows),
        "collisions": sum(r["outcome"] == "collision" for r in rows),
        "timeouts": sum(r["outcome"] == "timeout" for r in rows),
        "final_units": final.get("n_units"),
        "final_groups": final.get("n_groups"),
        "final_states": final.get("n_states"),
        "mean_ate": sum(r["ate"] for r in rows) / len(rows) if rows else math.nan,
    }


@dataclass
class RunResult:
    """What run_experiment produced."""

    out_dir: Path
    rows: list[dict[str, Any]]
    summary: dict[str, Any]
    agent: Agent


Progress = Callable[[int, int, dict[str, Any]], None]


def run_experiment(
    config: Config,
    out_dir: str | os.PathLike[str],
    *,
    maze: str = "cross",
    resume: bool = False,
    progress: Progress | None = None,
    figures: bool = True,
    checkpoint_every: int = 1,
) -> RunResult:
    """Run ``config.run.episodes`` episodes of the agent on ``maze`` into ``out_dir``.

    With ``resume``, ``out_dir`` must hold a run: its config.toml is the config (the
    ``config`` argument is ignored) and its checkpoint the starting point. ``progress`` is
    called after each episode with (episodes done, episodes in all, the episode's row).
    """
    out = Path(out_dir)
    if checkpoint_every < 1:
        raise ValueError(f"checkpoint_every must be >= 1, got {checkpoint_every}")
    if resume:
        config_path = out / CONFIG_FILE
        if not config_path.is_file():
            raise FileNotFoundError(f"{out}: no {CONFIG_FILE}: not a run folder to resume")
        config = Config.load(config_path)
        maze = config.run.maze
        checkpoint = out / CHECKPOINT_FILE
        built = load_maze(maze)
        if checkpoint.is_file():
            agent = Agent.from_bytes(
                built, agent_params(config), checkpoint.read_bytes(), config_fingerprint(config)
            )
        else:  # stopped before the first episode ended
            agent = Agent(built, agent_params(config))
    else:
        if (out / CONFIG_FILE).exists():
            raise FileExistsError(
                f"{out} already holds a run ({CONFIG_FILE}); resume it or choose another --out"
            )
        config = config.copy()
        config.set("run.maze", maze)
        config.validate()
        agent = Agent(load_maze(maze), agent_params(config))
        out.mkdir(parents=True, exist_ok=True)
        config.save(out / CONFIG_FILE)

    total = config.run.episodes
    eval_every = config.run.eval_every
    eval_params = EvaluationParams(episodes_per_start=config.run.eval_episodes_per_start)
    fingerprint = config_fingerprint(config)
    agent.recording = figures
    rows = [_record_row(r) for r in agent.history]
    # Evaluations after the checkpoint's episodes are redone (deterministically) below.
    eval_path = out / EVALUATION_FILE
    eval_rows = [
        r
        for r in (_raw_rows(eval_path) if resume and eval_path.is_file() else [])
        if int(r["after_episode"]) <= len(rows)
    ]
    started = time.perf_counter()
    eval_wall = 0.0
    steps_before = agent.total_steps
    while len(rows) < total:
        record = agent.run_episode()
        rows.append(_record_row(record))
        done = len(rows)
        if eval_every > 0 and (done % eval_every == 0 or done == total):
            eval_started = time.perf_counter()
            eval_params.index = done
            eval_rows += [_evaluation_row(done, e) for e in evaluate(agent, eval_params)]
            eval_wall += time.perf_counter() - eval_started
        if done % checkpoint_every == 0 or done == total:
            # evaluation.csv before the checkpoint: it may run ahead of the checkpoint (a resume
            # drops those rows and redoes them), never behind (evaluations of past agents
            # cannot be redone). Then the checkpoint: episodes.csv never runs ahead of it.
            if eval_every > 0:
                atomic_write(eval_path, evaluation_csv(eval_rows))
            atomic_write(out / CHECKPOINT_FILE, agent.to_bytes(fingerprint))
            atomic_write(out / EPISODES_FILE, _episodes_csv(rows))
        if progress is not None:
            progress(done, total, rows[-1])
    wall = time.perf_counter() - started
    typed = read_episodes(out / EPISODES_FILE)
    summary = summarize(typed)
    if eval_every > 0:
        summary.update(summarize_evaluation(read_evaluation(eval_path)))
        summary["eval_wall_time_s"] = eval_wall
    steps = agent.total_steps - steps_before
    summary.update(
        {
            "maze": maze,
            "seed": config.run.seed,
            "wall_time_s": wall,
            "steps_this_session": steps,
            "steps_per_second": steps / wall if wall > 0 else None,
            "total_steps": agent.total_steps,
        }
    )
    atomic_write(out / SUMMARY_FILE, json.dumps(summary, indent=2) + "\n")
    if figures:
        from gtsom_nav import plots

        plots.reward_figure(typed, out / "reward.png")
        plots.groups_figure(agent, out / "groups.png")
        plots.map_figure(agent, out / "map.png")
    return RunResult(out, typed, summary, agent)
