"""Baselines on the same task: stable-baselines3 DQN on ``gtsom_nav/Maze-v0`` (docs/baselines.md).

Needs the ``baselines`` extra (``pip install 'gtsom-nav[baselines]'``: stable-baselines3 and a
pinned CPU torch). From Python::

    from gtsom_nav.experiments.baselines import run_dqn
    summary = run_dqn("cross", seed=0, steps=120_000, out_dir="runs/dqn-cross-0")

or ``gtsom-nav baseline dqn --maze cross --seed 0 --steps 120000 --out DIR`` (``--seeds 0-4``
for several, ``--steps-from RUN_DIR`` for the steps a GTSOM run took).

A DQN run folder holds the files of a GTSOM run folder, in the same formats:

    episodes.csv    a row per finished training episode, EPISODE_COLUMNS; n_units, n_groups
                    and n_states are 0 (DQN has none); ate is the mapper's trajectory error
                    with ``pose_source="mapper"``, else 0; start the start the world drew
    evaluation.csv  greedy evaluations, EVALUATION_COLUMNS; new_states is 0,
                    final_position_error the mapper's (0 without a mapper)
    summary.json    summarize() + summarize_evaluation() + summarize_routes() as for GTSOM
                    runs, plus the settings, the hyperparameters and timing
    gtsom-nav.json  the marker (kind dqn-run; the folder of several seeds: dqn-seeds)

Protocol, the GTSOM agent's own (experiments/run.py, evaluation.hpp):
- the world is the config's ``[world]`` (default preset: the same task, step cap and noise);
- observation: ranges + pose (``"ranges_pose"``, default): ranges alone are aliased (the cross
  looks the same in several arms), while the GTSOM agent has the mapper's pose; the pose comes
  from a GridMapper with the config's ``[mapper]`` (default: scan_to_map, the agent's default)
  fed with the same scans and odometry, or from ground truth (an advantage, say so);
- greedy evaluation every ``eval_every`` training episodes (or, with ``eval_every_steps``, at
  the first episode end after every that many steps), and after training: every start pose in
  turn, ``eval_episodes_per_start`` rounds, ``model.predict(deterministic=True)`` (argmax of
  the Q-network; no exploration draw), on a separate environment whose world noise is reseeded
  from ``evaluation_seed(seed, after_episode, eval_episode)`` and whose mapper is a copy of the
  training mapper (the map learnt so far), as the GTSOM evaluation copies the whole agent;
- evaluation never touches the training environment or the model's generators, so training
  is the same with or without it.

Determinism: ``seed`` seeds SB3 (Python, numpy, torch, the action space) and the training
environment's first reset; torch runs on one CPU thread with deterministic algorithms. The
same seed gives the same episodes.csv and evaluation.csv bit for bit on one machine and build.
One thread per run, so runs of a seed sweep go in parallel (:func:`run_dqn_seeds`).
"""

from __future__ import annotations

import json
import math
import os
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from gtsom_nav._core import GridMapper, evaluation_seed
from gtsom_nav.analysis.route_lengths import fewest_lengths, summarize_routes
from gtsom_nav.analysis.runs import summarize, summarize_evaluation
from gtsom_nav.analysis.stats import SUCCESS_WINDOW, interquartile_mean, stratified_bootstrap_ci
from gtsom_nav.config import Config
from gtsom_nav.envs.maze import MazeEnv, check_observation
from gtsom_nav.experiments.backends import process_pool_map
from gtsom_nav.io.files import atomic_write
from gtsom_nav.io.mazes import load_maze
from gtsom_nav.io.run_folder import (
    EPISODES_FILE,
    EVALUATION_FILE,
    SUMMARY_FILE,
    claim_folder,
    episode_row,
    episodes_csv,
    evaluation_csv,
    evaluation_row,
    read_episodes,
    read_evaluation,
)

__all__ = [
    "DQN_HYPERPARAMS",
    "ZOO_STEPS",
    "dqn_hyperparams",
    "dqn_run_dir",
    "require_sb3",
    "run_dqn",
    "run_dqn_seeds",
    "seed_table",
    "steps_of_run",
]

#: DQN hyperparameters: rl-baselines3-zoo's tuned MountainCar-v0 entry (hyperparams/dqn.yml),
#: chosen untuned for our task: a small discrete-action task whose reward is mostly a per-step
#: cost until a goal is found, like ours. The zoo trains it for ZOO_STEPS steps.
DQN_HYPERPARAMS: dict[str, Any] = {
    "learning_rate": 4e-3,
    "batch_size": 128,
    "buffer_size": 10_000,
    "learning_starts": 1_000,
    "gamma": 0.98,
    "target_update_interval": 5_000,
    "train_freq": 16,
    "gradient_steps": 8,
    "exploration_fraction": 0.2,
    "exploration_final_eps": 0.07,
    "policy_kwargs": {"net_arch": [256, 256]},
}
#: The zoo's budget for those hyperparameters (n_timesteps), environment steps.
ZOO_STEPS = 120_000
#: The keys whose values count environment steps: scaled by steps / ZOO_STEPS for other budgets.
_STEP_KEYS = ("learning_starts", "target_update_interval")

_MISSING = (
    "the DQN baseline needs stable-baselines3 and torch, which are not installed: "
    "pip install 'gtsom-nav[baselines]' (torch pinned to the CPU build, see docs/notes.md §9.7)"
)


def require_sb3() -> tuple[Any, Any]:
    """``(stable_baselines3, torch)``, or ImportError saying which extra to install."""
    try:
        import stable_baselines3
        import torch
    except ImportError as e:
        raise ImportError(f"{_MISSING} ({e})") from e
    return stable_baselines3, torch


def dqn_hyperparams(steps: int, overrides: dict[str, Any] | None = None) -> dict[str, Any]:
    """DQN_HYPERPARAMS for a budget of ``steps``: the step-count schedule (learning_starts,
    target_update_interval) scaled by ``steps / ZOO_STEPS`` (at least 1), so a short budget is
    not spent before learning starts or the target network first moves; exploration_fraction
    is a fraction of the budget already. Then ``overrides``."""
    hp = {k: (dict(v) if isinstance(v, dict) else v) for k, v in DQN_HYPERPARAMS.items()}
    for key in _STEP_KEYS:
        hp[key] = max(1, round(DQN_HYPERPARAMS[key] * steps / ZOO_STEPS))
    hp.update(overrides or {})
    return hp


def steps_of_run(run_dir: str | os.PathLike[str]) -> int:
    """Environment steps of a finished run folder (the sum of episodes.csv's steps): the
    budget "as many steps as this GTSOM run". FileNotFoundError naming the folder."""
    path = Path(run_dir) / EPISODES_FILE
    if not path.is_file():
        raise FileNotFoundError(f"{run_dir}: no {EPISODES_FILE}: not a run folder")
    return sum(r["steps"] for r in read_episodes(path))


class _Recorder(gym.Wrapper):
    """Records every finished training episode as an episodes.csv row, and calls
    ``on_episode_end(episodes done, steps done)`` before the environment is reset."""

    def __init__(self, env: MazeEnv, on_episode_end: Callable[[int, int], None]):
        super().__init__(env)
        self.rows: list[dict[str, Any]] = []
        self.steps = 0
        self._reward = 0.0
        self._length = 0
        self._on_episode_end = on_episode_end

    def reset(self, **kwargs: Any) -> Any:
        self._reward, self._length = 0.0, 0
        return self.env.reset(**kwargs)

    def step(self, action: Any) -> Any:
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._reward += float(reward)
        self._length += 1
        self.steps += 1
        if terminated or truncated:
            base: MazeEnv = self.env.unwrapped  # type: ignore[assignment]
            ate = 0.0
            if base.mapper is not None:
                stats = base.mapper.episode_records
                ate = float(stats[-1].ate) if stats else 0.0
            n, outcome = len(self.rows) + 1, info["outcome"]
            # start: the one this episode's reset drew (the next reset has not run yet).
            start = base.world.start_index
            self.rows.append(episode_row(n, self._reward, self._length, outcome, ate, start=start))
            self._on_episode_end(len(self.rows), self.steps)
        return obs, reward, terminated, truncated, info


def _greedy_evaluation(
    predict: Callable[[np.ndarray], int],
    eval_env: MazeEnv,
    train_env: MazeEnv,
    *,
    seed: int,
    after_episode: int,
    episodes_per_start: int,
) -> list[dict[str, Any]]:
    """evaluation.csv rows of one evaluation (the protocol of the module docstring)."""
    snapshot = train_env.mapper.to_bytes() if train_env.mapper is not None else None
    rows = []
    n_starts = len(eval_env.maze.starts)
    for round_ in range(episodes_per_start):
        for start in range(n_starts):
            j = round_ * n_starts + start
            noise_seed = evaluation_seed(seed, after_episode, j)
            if snapshot is not None:
                eval_env.mapper = GridMapper.from_bytes(snapshot)
            obs, _ = eval_env.reset(seed=noise_seed, options={"start_index": start})
            total, steps, done, info = 0.0, 0, False, {}
            while not done:
                obs, reward, terminated, truncated, info = eval_env.step(predict(obs))
                total += reward
                steps += 1
                done = terminated or truncated
            error = 0.0
            if eval_env.mapper is not None:
                stats = eval_env.mapper.episode_records
                error = float(stats[-1].final_position_error) if stats else 0.0
            rows.append(
                evaluation_row(
                    after_episode, j, start, total, steps, info["outcome"], error, noise_seed
                )
            )
    return rows


def _check_args(
    maze: str, seed: int, steps: int, eval_every: int, eval_every_steps: int, per_start: int
) -> None:
    load_maze(maze)  # ValueError naming the spec when it does not load
    for name, value, low in [
        ("seed", seed, 0),
        ("steps", steps, 1),
        ("eval_every", eval_every, 0),
        ("eval_every_steps", eval_every_steps, 0),
        ("eval_episodes_per_start", per_start, 1),
    ]:
        if not isinstance(value, (int, np.integer)) or isinstance(value, bool) or value < low:
            raise ValueError(f"{name} must be an integer >= {low}, got {value!r}")
    if eval_every and eval_every_steps:
        raise ValueError("give eval_every (episodes) or eval_every_steps, not both")


def run_dqn(
    maze: str,
    seed: int,
    steps: int,
    out_dir: str | os.PathLike[str],
    *,
    config: Config | None = None,
    observation: str = "ranges_pose",
    pose_source: str = "mapper",
    eval_every: int = 10,
    eval_every_steps: int = 0,
    eval_episodes_per_start: int = 1,
    hyperparams: dict[str, Any] | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> dict[str, Any]:
    """Train SB3 DQN for ``steps`` environment steps on ``maze`` with ``seed`` into
    ``out_dir`` (episodes.csv, evaluation.csv, summary.json; see the module docstring), and
    return the summary. ``config`` gives ``[world]`` and ``[mapper]`` (default: the default
    preset, the GTSOM agent's). ``eval_every`` training episodes between greedy evaluations
    (0 = only the final one), or ``eval_every_steps`` environment steps instead.
    ``progress(steps done, steps)`` is called as each training episode ends.

    Raises ValueError naming a bad argument, FileExistsError when ``out_dir`` holds a run or
    is a folder gtsom-nav did not write (:func:`~gtsom_nav.io.run_folder.claim_folder`),
    ImportError when stable-baselines3 is missing.
    """
    _check_args(maze, seed, steps, eval_every, eval_every_steps, eval_episodes_per_start)
    check_observation(observation, pose_source)
    out = Path(out_dir)
    if (out / EPISODES_FILE).exists() or (out / SUMMARY_FILE).exists():
        raise FileExistsError(f"{out} already holds a run; choose another out_dir")
    sb3, torch = require_sb3()
    config = (config or Config.preset("default")).copy().validate()
    built = load_maze(maze)
    hp = dqn_hyperparams(steps, hyperparams)
    claim_folder(out, "dqn-run")  # before training: new, empty or marker-only

    def make_env() -> MazeEnv:
        return MazeEnv(
            built,
            params=config.world,
            observation=observation,
            pose_source=pose_source,
            mapper_params=config.mapper,
        )

    torch.set_num_threads(1)
    torch.use_deterministic_algorithms(True)
    train_env, eval_env = make_env(), make_env()
    eval_rows: list[dict[str, Any]] = []
    model_box: list[Any] = []
    next_eval_step = [eval_every_steps]
    eval_wall = [0.0]

    def predict(obs: np.ndarray) -> int:
        action, _ = model_box[0].predict(obs, deterministic=True)
        return int(action)

    def evaluate_now(done: int) -> None:
        started = time.perf_counter()
        eval_rows.extend(
            _greedy_evaluation(
                predict,
                eval_env,
                train_env,
                seed=seed,
                after_episode=done,
                episodes_per_start=eval_episodes_per_start,
            )
        )
        eval_wall[0] += time.perf_counter() - started

    def on_episode_end(done: int, steps_done: int) -> None:
        if progress is not None:
            progress(min(steps_done, steps), steps)
        if eval_every and done % eval_every == 0:
            evaluate_now(done)
        elif eval_every_steps and steps_done >= next_eval_step[0]:
            while next_eval_step[0] <= steps_done:
                next_eval_step[0] += eval_every_steps
            evaluate_now(done)

    recorder = _Recorder(train_env, on_episode_end)
    model = sb3.DQN("MlpPolicy", recorder, seed=seed, device="cpu", verbose=0, **hp)
    model_box.append(model)
    started = time.perf_counter()
    model.learn(total_timesteps=steps)
    if progress is not None:
        progress(steps, steps)
    episodes = len(recorder.rows)
    if not eval_rows or eval_rows[-1]["after_episode"] != episodes:
        evaluate_now(episodes)  # the final evaluation, after training
    wall = time.perf_counter() - started

    out.mkdir(parents=True, exist_ok=True)
    atomic_write(out / EVALUATION_FILE, evaluation_csv(eval_rows))
    atomic_write(out / EPISODES_FILE, episodes_csv(recorder.rows))
    rows = read_episodes(out / EPISODES_FILE)
    summary: dict[str, Any] = (
        summarize(rows) if rows else {"episodes": 0, "first_goal_episode": None}
    )
    # The area under the reward curve: mean episode reward over every training episode.
    summary["reward_auc"] = float(np.mean([r["total_reward"] for r in rows])) if rows else None
    eval_typed = read_evaluation(out / EVALUATION_FILE)
    summary.update(summarize_evaluation(eval_typed))
    # The routes against the fewest actions, as a GTSOM run's summary gives them.
    summary.update(summarize_routes(eval_typed, fewest_lengths(built, config.world), episodes=rows))
    summary.update(
        {
            "method": "dqn",
            "maze": maze,
            "seed": seed,
            "steps": steps,
            "observation": observation,
            "pose_source": pose_source if observation == "ranges_pose" else None,
            "eval_every": eval_every,
            "eval_every_steps": eval_every_steps,
            "eval_episodes_per_start": eval_episodes_per_start,
            "hyperparameters": hp,
            "stable_baselines3": sb3.__version__,
            "torch": torch.__version__,
            "wall_time_s": wall,
            "eval_wall_time_s": eval_wall[0],
            "train_wall_time_s": wall - eval_wall[0],
            "wall_time_per_100k_steps_s": (wall - eval_wall[0]) * 100_000 / steps,
        }
    )
    atomic_write(out / SUMMARY_FILE, json.dumps(summary, indent=2) + "\n")
    return summary


def _run_dqn_task(kwargs: dict[str, Any]) -> dict[str, Any]:
    return run_dqn(**kwargs)


def dqn_run_dir(root: str | os.PathLike[str], maze: str, seed: int) -> Path:
    """The run folder of ``seed`` in a seed sweep of :func:`run_dqn_seeds` into ``root``."""
    return Path(root) / f"dqn__{Path(maze).stem}__seed={seed:03d}"


def run_dqn_seeds(
    maze: str,
    seeds: Sequence[int],
    steps: int,
    out_dir: str | os.PathLike[str],
    *,
    workers: int = 1,
    on_run: Callable[[int, int, dict[str, Any]], None] | None = None,
    **kwargs: Any,
) -> list[dict[str, Any]]:
    """run_dqn for every seed into ``out_dir/dqn__<maze>__seed=NNN/`` (a seed whose folder
    holds a summary.json is read back, not rerun), ``workers`` at once in spawned processes
    (each run uses one torch thread). Returns the summaries in seed order. ``on_run(runs
    done, runs to do, summary)`` is called as each run to do finishes; a ``progress``
    keyword (steps, as :func:`run_dqn`) is honoured with one worker only."""
    if workers < 1:
        raise ValueError(f"workers must be >= 1, got {workers}")
    root = claim_folder(
        out_dir,
        "dqn-seeds",
        reuse=True,
        legacy=lambda p: all(c.is_dir() and c.name.startswith("dqn__") for c in p.iterdir()),
    )
    tasks, summaries = [], {}
    for seed in seeds:
        folder = dqn_run_dir(root, maze, seed)
        if (folder / SUMMARY_FILE).is_file():
            summaries[seed] = json.loads((folder / SUMMARY_FILE).read_text())
        else:
            tasks.append(
                {"maze": maze, "seed": seed, "steps": steps, "out_dir": str(folder), **kwargs}
            )
    progress = kwargs.pop("progress", None)
    for task in tasks:
        task.pop("progress", None)
    if workers == 1 or len(tasks) <= 1:
        for done, task in enumerate(tasks, 1):
            summaries[task["seed"]] = run_dqn(**task, progress=progress)
            if on_run is not None:
                on_run(done, len(tasks), summaries[task["seed"]])
    else:
        for done, (i, summary) in enumerate(
            process_pool_map(_run_dqn_task, tasks, workers=workers), 1
        ):
            summaries[tasks[i]["seed"]] = summary
            if on_run is not None:
                on_run(done, len(tasks), summary)
    return [summaries[s] for s in seeds]


def seed_table(summaries: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """IQM with a 95% bootstrap interval over seeds of success over the last SUCCESS_WINDOW
    training episodes, the final greedy success and reward_auc, as in sweep_summary; the
    median first goal episode over the seeds that reached it."""
    out: dict[str, Any] = {"runs": len(summaries)}
    for key in (f"success_rate_last_{SUCCESS_WINDOW}", "greedy_success_final", "reward_auc"):
        values = [
            float(v) for s in summaries if (v := s.get(key)) is not None and not math.isnan(v)
        ]
        if values:
            low, high = stratified_bootstrap_ci([values])
            out[f"{key}_iqm"] = float(interquartile_mean(values))
            out[f"{key}_ci"] = [low, high]
    firsts = [s["first_goal_episode"] for s in summaries if s.get("first_goal_episode")]
    out["first_goal_median"] = float(np.median(firsts)) if firsts else None
    out["runs_reaching_goal"] = len(firsts)
    return out
