"""One run of the paper's experiment into a run folder, resumable.

A run folder holds::

    config.toml     the resolved configuration (every key): repeats the run exactly
    episodes.csv    a row per episode (see EPISODE_COLUMNS)
    summary.json    first goal, success over the last 50 episodes, final sizes, timing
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

from gtsom_nav._core import Agent, AgentParams, Maze, Outcome
from gtsom_nav.config import Config

__all__ = [
    "EPISODE_COLUMNS",
    "RunResult",
    "agent_params",
    "atomic_write",
    "config_fingerprint",
    "load_maze",
    "read_episodes",
    "run_experiment",
    "summarize",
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

_OUTCOME_NAMES = {Outcome.GOAL: "goal", Outcome.COLLISION: "collision", Outcome.TIMEOUT: "timeout"}

CONFIG_FILE = "config.toml"
EPISODES_FILE = "episodes.csv"
SUMMARY_FILE = "summary.json"
CHECKPOINT_FILE = "checkpoint.bin"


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


def _episodes_csv(rows: list[dict[str, Any]]) -> str:
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=EPISODE_COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return out.getvalue()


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
    fingerprint = config_fingerprint(config)
    agent.recording = figures
    rows = [_record_row(r) for r in agent.history]
    started = time.perf_counter()
    steps_before = agent.total_steps
    while len(rows) < total:
        record = agent.run_episode()
        rows.append(_record_row(record))
        done = len(rows)
        if done % checkpoint_every == 0 or done == total:
            # Checkpoint first: episodes.csv never runs ahead of what a resume can redo.
            atomic_write(out / CHECKPOINT_FILE, agent.to_bytes(fingerprint))
            atomic_write(out / EPISODES_FILE, _episodes_csv(rows))
        if progress is not None:
            progress(done, total, rows[-1])
    wall = time.perf_counter() - started
    typed = read_episodes(out / EPISODES_FILE)
    summary = summarize(typed)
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
