"""Seed sweeps: every combination of mazes x grid values x seeds, one ordinary run folder each.

A sweep folder holds::

    sweep.json               what was asked (base config, mazes, grid, seeds), for the record
    runs/<run>/              one run folder per run (experiment.run_experiment): episodes.csv,
                             config.toml, summary.json, checkpoint.bin; `gtsom-nav run
                             --resume` and `gtsom-nav render --run` work on each
    sweep.csv                every episode of every run, with the run's maze, seed and grid
                             settings as columns
    sweep_summary.json/.csv  per variant: success over the last 50 episodes as the IQM with a
                             95% stratified bootstrap interval, medians of the first-goal
                             episode and the final reward; reward_auc (mean episode reward
                             over all episodes) as IQM + interval, median and mean; the median
                             first-goal episode over every run (a run that never reached the
                             goal counting as episodes + 1) with an interval; and, when every
                             run has an evaluation.csv, the greedy success of the final
                             evaluation and its mean over the last 3 evaluations, likewise
    learning_curves.png      per variant, the mean over seeds of the 12-episode moving average
                             of the reward, with a 95% bootstrap band across seeds
    first_goal.png           the distribution over seeds of the first episode reaching the goal
    final_performance.png    the IQM of success over the last 50 episodes, 95% intervals

A *variant* is one maze with one combination of grid values; its runs differ by seed only.
With several mazes, the summary also aggregates each grid combination over the mazes
(maze ``"all"``), bootstrapping seeds within each maze (stratified, as rliable does).

A run folder is named from its settings and seed (:func:`run_name`), so the same sweep started
again finds its runs: a complete one (summary.json and every configured episode in
episodes.csv) is skipped, a half-done one resumes from its checkpoint, and a folder holding a
different config is refused before anything runs.

From Python::

    from gtsom_nav import Config
    from gtsom_nav.sweep import run_sweep

    result = run_sweep(Config(), "sweeps/a_T", seeds="0-19", mazes=["cross"],
                       grid=[("gtsom.a_T", [0.8, 0.85, 0.9])], backend="local")
    result.summary  # the rows of sweep_summary.csv

The statistics are a few lines of seeded numpy (:func:`interquartile_mean`,
:func:`stratified_bootstrap_ci`, :func:`bootstrap_band`), after Agarwal et al., "Deep RL at
the edge of the statistical precipice" (NeurIPS 2021) and its rliable library.
"""

from __future__ import annotations

import argparse
import csv
import datetime as _dt
import hashlib
import io
import itertools
import json
import math
import re
import sys
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gtsom_nav.backends import BACKENDS, Backend, RunOutcome, RunTask, make_backend
from gtsom_nav.config import ALIASES, Config

__all__ = [
    "DEFAULT_SEEDS",
    "PlannedRun",
    "SweepError",
    "SweepResult",
    "add_sweep_parser",
    "bootstrap_band",
    "interquartile_mean",
    "parse_grid",
    "parse_seeds",
    "plan_sweep",
    "run_name",
    "run_status",
    "run_sweep",
    "stratified_bootstrap_ci",
    "summarize_sweep",
    "write_sweep_csv",
]

#: The seeds of a sweep when none are given.
DEFAULT_SEEDS = "0-19"
#: Episodes at the end of a run over which success is measured (as in summary.json).
SUCCESS_WINDOW = 50
#: The moving average of the learning curves, in episodes (the paper's figure 3).
CURVE_PERIOD = 12
#: Evaluations at the end of a run averaged by the greedy_success_last_N columns.
GREEDY_LAST = 3
#: Bootstrap resamples, confidence level and the generator's seed of every interval.
BOOTSTRAP_REPS = 2000
CONFIDENCE = 0.95
BOOTSTRAP_SEED = 0

RUNS_DIR = "runs"
SPEC_FILE = "sweep.json"
SWEEP_CSV = "sweep.csv"
SUMMARY_JSON = "sweep_summary.json"
SUMMARY_CSV = "sweep_summary.csv"

# Keys a sweep sets itself: a grid over them is a mistake with a better spelling.
_OWN_KEYS = {"run.seed": "--seeds", "run.maze": "--maze"}


class SweepError(ValueError):
    """A sweep's options or folder were refused before anything ran (the message names the
    option, key or folder), or runs failed."""


# ---- options ------------------------------------------------------------------------------

_SEED_PART = re.compile(r"^(\d+)(?:-(\d+))?$")


def parse_seeds(text: str) -> list[int]:
    """Seeds from ranges and lists: ``"0-19"``, ``"0,3,7"``, ``"0-4,10"`` (in that order;
    ranges inclusive). Raises SweepError naming ``--seeds`` for bad syntax, a reversed range or
    a seed given twice."""
    seeds: list[int] = []
    seen: set[int] = set()
    if not text.strip():
        raise SweepError("--seeds: empty; give ranges and lists such as 0-19, 0,3,7 or 0-4,10")
    for part in text.split(","):
        match = _SEED_PART.match(part.strip())
        if match is None:
            raise SweepError(
                f"--seeds: {part.strip()!r} in {text!r} is neither a seed nor a range LOW-HIGH "
                "(seeds are whole numbers >= 0: 0-19, 0,3,7, 0-4,10)"
            )
        low = int(match.group(1))
        high = int(match.group(2)) if match.group(2) is not None else low
        if high < low:
            raise SweepError(
                f"--seeds: range {part.strip()!r} runs backwards (LOW-HIGH, LOW <= HIGH)"
            )
        for seed in range(low, high + 1):
            if seed in seen:
                raise SweepError(f"--seeds: seed {seed} is given twice in {text!r}")
            seen.add(seed)
            seeds.append(seed)
    return seeds


def parse_grid(text: str) -> tuple[str, list[str]]:
    """One ``--grid KEY=V1,V2,...`` option: the key as written and its value texts. The key
    and values are checked against a config by :func:`plan_sweep`."""
    key, sep, values = text.partition("=")
    key = key.strip()
    if not sep or not key:
        raise SweepError(f"--grid: expected KEY=V1,V2,... (e.g. gtsom.a_T=0.8,0.85), got {text!r}")
    items = [v.strip() for v in values.split(",")]
    if not values.strip() or any(not v for v in items):
        raise SweepError(f"--grid {key}: an empty value in {values!r}; give V1,V2,...")
    if len(set(items)) != len(items):
        raise SweepError(f"--grid {key}: a value is given twice in {values!r}")
    return key, items


def canonical_key(key: str) -> str:
    """``key`` with the paper's alias of its field replaced by the field's name
    (``gtsom.a_T`` -> ``gtsom.activity_threshold``)."""
    parts = key.split(".")
    if len(parts) >= 2:
        parts[1] = ALIASES.get(parts[0], {}).get(parts[1], parts[1])
    return ".".join(parts)


def _value_text(value: Any) -> str:
    """A config value as its canonical text (what config.toml would say, unquoted)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if hasattr(type(value), "__members__"):  # a bound enum
        return value.name
    if isinstance(value, float):
        return repr(value)
    return str(value)


# ---- the plan -----------------------------------------------------------------------------

_UNSAFE = re.compile(r"[^A-Za-z0-9._+-]")


def _short_hash(text: str) -> str:
    return hashlib.sha1(text.encode("utf-8")).hexdigest()[:6]


def _safe(text: str) -> str:
    """Text for a file name: letters, digits and ``._+-`` kept, anything else ``_``; a
    short hash of the original appended when something was replaced (so distinct texts stay
    distinct)."""
    cleaned = _UNSAFE.sub("_", text)
    return cleaned if cleaned == text else f"{cleaned}-{_short_hash(text)}"


def maze_label(maze: str) -> str:
    """A maze spec as a name part: a built-in's name, a file's stem and a hash of the spec."""
    from gtsom_nav._core import Maze

    if maze in Maze.builtin_names():
        return maze
    return f"{_UNSAFE.sub('_', Path(maze).stem)}-{_short_hash(maze)}"


def variant_name(maze: str, settings: Sequence[tuple[str, str]]) -> str:
    """The name of a variant: its maze and grid settings (``cross__gtsom.activity_threshold=0.85``),
    keys sorted so the order of ``--grid`` options does not matter; filesystem-safe."""
    parts = [maze_label(maze)]
    parts += [f"{_safe(k)}={_safe(v)}" for k, v in sorted(settings)]
    return "__".join(parts)


def run_name(maze: str, settings: Sequence[tuple[str, str]], seed: int) -> str:
    """The run folder's name: the variant's name and the seed (``cross__seed=007``). Stable:
    the same maze, settings and seed always give the same name."""
    return f"{variant_name(maze, settings)}__seed={seed:03d}"


@dataclass
class PlannedRun:
    """One run of a sweep: where it goes and its resolved config."""

    #: The run folder's name (:func:`run_name`).
    name: str
    #: The variant's name (:func:`variant_name`): runs that differ by seed only share it.
    variant: str
    #: The maze spec, as given.
    maze: str
    seed: int
    #: ``(canonical key, value text)`` of each grid key, in ``--grid`` order.
    settings: tuple[tuple[str, str], ...]
    #: Every parameter of the run (``run.maze`` and ``run.seed`` set).
    config: Config = field(repr=False)
    #: The run folder.
    out_dir: Path


def plan_sweep(
    config: Config,
    out_dir: str | Path,
    *,
    mazes: Sequence[str] | None = None,
    seeds: Iterable[int] = (0,),
    grid: Sequence[tuple[str, Sequence[Any]]] = (),
) -> list[PlannedRun]:
    """Every run of a sweep, in order (mazes, then grid combinations, then seeds), each with
    its config validated. Nothing runs and nothing is written.

    ``config`` is the base (its ``run.maze`` the maze when ``mazes`` is None), ``grid`` a list
    of ``(key, values)``: values of the key's type or texts parsed by it. Raises
    :class:`~gtsom_nav.config.ConfigError` naming a bad key or value, :class:`SweepError` for a
    repeated key, maze or seed, ValueError naming a maze that does not load.
    """
    from gtsom_nav.experiment import load_maze

    mazes = [config.run.maze] if mazes is None else list(mazes)
    if not mazes:
        raise SweepError("--maze: no maze given")
    for maze in mazes:
        if mazes.count(maze) > 1:
            raise SweepError(f"--maze: {maze!r} is given twice")
        load_maze(maze)  # ValueError naming the spec when it does not load
    seeds = list(seeds)
    if not seeds:
        raise SweepError("--seeds: no seed given")
    if len(set(seeds)) != len(seeds):
        raise SweepError("--seeds: a seed is given twice")

    # The grid: check each key and value once, on a probe, and keep the canonical texts.
    axes: list[tuple[str, list[Any]]] = []
    for key, values in grid:
        canonical = canonical_key(key)
        if canonical in _OWN_KEYS:
            raise SweepError(f"--grid {key}: the sweep sets it; use {_OWN_KEYS[canonical]}")
        if any(canonical == canonical_key(k) for k, _ in axes):
            raise SweepError(f"--grid {key}: the key is given twice")
        if not values:
            raise SweepError(f"--grid {key}: no values")
        probe = config.copy()
        for value in values:
            probe.set(key, value)  # ConfigError naming the key: unknown key or bad value
        axes.append((key, list(values)))
    names = [canonical_key(k) for k, _ in axes]

    root = Path(out_dir).resolve() / RUNS_DIR
    runs: list[PlannedRun] = []
    for maze in mazes:
        for combination in itertools.product(*(values for _, values in axes)):
            variant_config = config.copy()
            variant_config.set("run.maze", maze)
            for (key, _), value in zip(axes, combination):
                variant_config.set(key, value)
            settings = tuple((n, _value_text(variant_config.get(n))) for n in names)
            for seed in seeds:
                run_config = variant_config.copy().set("run.seed", seed).validate()
                name = run_name(maze, settings, seed)
                runs.append(
                    PlannedRun(
                        name=name,
                        variant=variant_name(maze, settings),
                        maze=maze,
                        seed=seed,
                        settings=settings,
                        config=run_config,
                        out_dir=root / name,
                    )
                )
    # Two grid values that parse to one value ("0.8" and "0.80") would share a folder.
    taken: dict[str, PlannedRun] = {}
    for run in runs:
        if run.name in taken:
            raise SweepError(
                f"--grid: two combinations give the same run ({run.name}): a value is given "
                "twice in different spellings"
            )
        taken[run.name] = run
    return runs


def _flat(config: Config) -> dict[str, Any]:
    def walk(prefix: str, table: dict[str, Any]) -> Iterable[tuple[str, Any]]:
        for k, v in table.items():
            if isinstance(v, dict):
                yield from walk(f"{prefix}{k}.", v)
            else:
                yield f"{prefix}{k}", v

    return dict(walk("", config.to_dict()))


def _episode_count(path: Path) -> int:
    with open(path, newline="", encoding="utf-8") as f:
        return sum(1 for _ in csv.DictReader(f))


def run_status(run: PlannedRun) -> str:
    """``"complete"`` (summary.json, and episodes.csv has every configured episode),
    ``"partial"`` (a run folder to resume from its checkpoint) or ``"new"``.

    Raises SweepError when the folder holds a run of another config (naming the keys that
    differ): a sweep never continues or counts someone else's run.
    """
    from gtsom_nav.experiment import CONFIG_FILE, EPISODES_FILE, SUMMARY_FILE

    config_path = run.out_dir / CONFIG_FILE
    if not config_path.is_file():
        return "new"
    held = Config.load(config_path)
    if held != run.config:
        mine, theirs = _flat(run.config), _flat(held)
        differ = [k for k in mine if mine.get(k) != theirs.get(k)]
        shown = ", ".join(f"{k} = {theirs.get(k)!r} (this sweep: {mine[k]!r})" for k in differ[:3])
        more = ", ..." if len(differ) > 3 else ""
        raise SweepError(
            f"{run.out_dir} holds a run of another config ({shown}{more}); "
            "give this sweep another --out, or remove that folder"
        )
    episodes = run.out_dir / EPISODES_FILE
    if (run.out_dir / SUMMARY_FILE).is_file() and episodes.is_file():
        if _episode_count(episodes) == run.config.run.episodes:
            return "complete"
    return "partial"


# ---- statistics ---------------------------------------------------------------------------


def interquartile_mean(values: Any, axis: int = -1) -> Any:
    """The interquartile mean: the mean of what remains after cutting ``floor(n/4)`` of the
    sorted values from each end (``scipy.stats.trim_mean(x, 0.25)``, rliable's IQM), along
    ``axis``."""
    x = np.sort(np.asarray(values, dtype=float), axis=axis)
    n = x.shape[axis]
    if n == 0:
        raise ValueError("interquartile_mean of no values")
    cut = int(0.25 * n)
    return np.mean(np.take(x, np.arange(cut, n - cut), axis=axis), axis=axis)


def stratified_bootstrap_ci(
    strata: Sequence[Sequence[float]],
    statistic: Callable[..., Any] = interquartile_mean,
    *,
    reps: int = BOOTSTRAP_REPS,
    confidence: float = CONFIDENCE,
    seed: int = BOOTSTRAP_SEED,
) -> tuple[float, float]:
    """A percentile bootstrap interval of ``statistic`` over the pooled strata, resampling
    with replacement within each stratum (runs within a task, as rliable does), so that every
    resample keeps each stratum's size. ``statistic(x, axis=-1)`` reduces the last axis.

    Deterministic: the resamples come from ``numpy.random.default_rng(seed)``.
    """
    if not strata or any(len(s) == 0 for s in strata):
        raise ValueError("stratified_bootstrap_ci needs at least one value in every stratum")
    if not 0 < confidence < 1:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}")
    rng = np.random.default_rng(seed)
    samples = []
    for stratum in strata:
        s = np.asarray(stratum, dtype=float)
        samples.append(s[rng.integers(0, len(s), size=(reps, len(s)))])
    stats = statistic(np.concatenate(samples, axis=1), axis=-1)
    tail = 100 * (1 - confidence) / 2
    low, high = np.percentile(stats, [tail, 100 - tail])
    return float(low), float(high)


def bootstrap_band(
    curves: Any,
    *,
    reps: int = BOOTSTRAP_REPS,
    confidence: float = CONFIDENCE,
    seed: int = BOOTSTRAP_SEED,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The mean curve over runs (rows of ``curves``, one per seed) and a pointwise percentile
    bootstrap band: seeds resampled with replacement, the same resample for every episode.
    Returns (mean, low, high)."""
    c = np.asarray(curves, dtype=float)
    if c.ndim != 2 or c.shape[0] == 0:
        raise ValueError(f"bootstrap_band needs a (runs, episodes) array, got shape {c.shape}")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, c.shape[0], size=(reps, c.shape[0]))
    means = c[idx].mean(axis=1)  # (reps, episodes)
    tail = 100 * (1 - confidence) / 2
    low, high = np.percentile(means, [tail, 100 - tail], axis=0)
    return c.mean(axis=0), low, high


def _moving_average(values: Sequence[float], period: int = CURVE_PERIOD) -> np.ndarray:
    from gtsom_nav.plots import moving_average

    return moving_average(values, period)


# ---- results ------------------------------------------------------------------------------


def _read_raw_episodes(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def _setting_columns(runs: Sequence[PlannedRun]) -> list[str]:
    return [k for k, _ in runs[0].settings] if runs else []


def write_sweep_csv(runs: Sequence[PlannedRun], out_dir: str | Path) -> Path:
    """sweep.csv: every episode of every run, in plan order, with columns run, variant, maze,
    seed, the grid keys, then episodes.csv's columns (copied as text, exactly). Written
    atomically. Returns its path."""
    from gtsom_nav.experiment import EPISODE_COLUMNS, EPISODES_FILE, atomic_write

    settings = _setting_columns(runs)
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["run", "variant", "maze", "seed", *settings, *EPISODE_COLUMNS])
    for run in runs:
        values = [v for _, v in run.settings]
        for row in _read_raw_episodes(run.out_dir / EPISODES_FILE):
            writer.writerow(
                [run.name, run.variant, run.maze, run.seed, *values]
                + [row[c] for c in EPISODE_COLUMNS]
            )
    path = Path(out_dir) / SWEEP_CSV
    atomic_write(path, out.getvalue())
    return path


@dataclass
class _RunData:
    run: PlannedRun
    rewards: np.ndarray
    goals: np.ndarray  # 1.0 where the episode reached the goal
    #: Greedy success rate of each evaluation in evaluation.csv, in order; None without one.
    greedy: np.ndarray | None = None

    @property
    def reward_auc(self) -> float:
        """Mean episode reward over every episode (the area under the reward curve)."""
        return float(self.rewards.mean())

    @property
    def greedy_final(self) -> float:
        assert self.greedy is not None
        return float(self.greedy[-1])

    @property
    def greedy_last(self) -> float:
        assert self.greedy is not None
        return float(self.greedy[-GREEDY_LAST:].mean())

    @property
    def first_goal(self) -> int | None:
        hits = np.flatnonzero(self.goals)
        return int(hits[0]) + 1 if hits.size else None

    @property
    def success(self) -> float:
        return float(self.goals[-SUCCESS_WINDOW:].mean())

    @property
    def first_goal_or_never(self) -> float:
        """The first episode reaching the goal, or episodes + 1 for a run that never did (a
        censored value: it keeps such runs in a median over every run)."""
        first = self.first_goal
        return float(first if first is not None else len(self.rewards) + 1)


def _load_run_data(runs: Sequence[PlannedRun]) -> list[_RunData]:
    from gtsom_nav.experiment import (
        EPISODES_FILE,
        EVALUATION_FILE,
        read_episodes,
        read_evaluation,
    )

    data = []
    for run in runs:
        rows = read_episodes(run.out_dir / EPISODES_FILE)
        greedy = None
        if (run.out_dir / EVALUATION_FILE).is_file():
            by_eval: dict[int, list[bool]] = {}
            for r in read_evaluation(run.out_dir / EVALUATION_FILE):
                by_eval.setdefault(r["after_episode"], []).append(r["outcome"] == "goal")
            if by_eval:
                greedy = np.array([np.mean(by_eval[k]) for k in sorted(by_eval)], dtype=float)
        data.append(
            _RunData(
                run,
                np.array([r["total_reward"] for r in rows], dtype=float),
                np.array([r["outcome"] == "goal" for r in rows], dtype=float),
                greedy,
            )
        )
    return data


def _group(data: Sequence[_RunData], key: Callable[[_RunData], Any]) -> dict[Any, list[_RunData]]:
    groups: dict[Any, list[_RunData]] = {}
    for d in data:
        groups.setdefault(key(d), []).append(d)
    return groups


def _median_or_none(values: Sequence[float]) -> float | None:
    return float(np.median(values)) if len(values) else None


def _iqm_columns(
    name: str, strata: list[list[_RunData]], measure: Callable[[_RunData], float]
) -> dict[str, float]:
    """``name``_iqm, _ci_low, _ci_high (stratified bootstrap), _median, _mean of a per-run
    measure over the runs of every stratum."""
    values = [[measure(d) for d in stratum] for stratum in strata]
    pooled = [v for stratum in values for v in stratum]
    low, high = stratified_bootstrap_ci(values)
    return {
        f"{name}_iqm": float(interquartile_mean(pooled)),
        f"{name}_ci_low": low,
        f"{name}_ci_high": high,
        f"{name}_median": float(np.median(pooled)),
        f"{name}_mean": float(np.mean(pooled)),
    }


def _summary_row(
    maze: str,
    settings: tuple[tuple[str, str], ...],
    members: list[_RunData],
    strata: list[list[_RunData]],
    variant: str,
) -> dict[str, Any]:
    successes = [d.success for d in members]
    firsts = [d.first_goal for d in members]
    reached = [f for f in firsts if f is not None]
    low, high = stratified_bootstrap_ci([[d.success for d in stratum] for stratum in strata])
    final_avg = [float(_moving_average(d.rewards)[-1]) for d in members]
    extra = _iqm_columns("reward_auc", strata, lambda d: d.reward_auc)
    censored = [d.first_goal_or_never for d in members]
    fg_low, fg_high = stratified_bootstrap_ci(
        [[d.first_goal_or_never for d in stratum] for stratum in strata], median
    )
    if all(d.greedy is not None for d in members):
        extra.update(_iqm_columns("greedy_success_final", strata, lambda d: d.greedy_final))
        extra.update(
            _iqm_columns(f"greedy_success_last_{GREEDY_LAST}", strata, lambda d: d.greedy_last)
        )
    return {
        "variant": variant,
        "maze": maze,
        **{k: v for k, v in settings},
        "runs": len(members),
        "seeds": " ".join(str(d.run.seed) for d in members),
        f"success_last_{SUCCESS_WINDOW}_iqm": float(interquartile_mean(successes)),
        f"success_last_{SUCCESS_WINDOW}_ci_low": low,
        f"success_last_{SUCCESS_WINDOW}_ci_high": high,
        f"success_last_{SUCCESS_WINDOW}_median": float(np.median(successes)),
        f"success_last_{SUCCESS_WINDOW}_mean": float(np.mean(successes)),
        "first_goal_median": _median_or_none(reached),
        "runs_reaching_goal": len(reached),
        f"final_reward_avg{CURVE_PERIOD}_median": float(np.median(final_avg)),
        "first_goal_median_all": float(np.median(censored)),
        "first_goal_all_ci_low": fg_low,
        "first_goal_all_ci_high": fg_high,
        **extra,
    }


def median(x: Any, axis: int = -1) -> Any:
    """The median along ``axis`` (a statistic for :func:`stratified_bootstrap_ci`)."""
    return np.median(x, axis=axis)


def summarize_sweep(runs: Sequence[PlannedRun]) -> list[dict[str, Any]]:
    """One row per variant (maze and grid values) over its seeds, then, with several mazes,
    one row per grid combination over every maze (``maze = "all"``, seeds resampled within
    each maze). Success is over the last :data:`SUCCESS_WINDOW` episodes; intervals are
    :data:`CONFIDENCE` stratified bootstrap intervals of the IQM. ``first_goal_median`` is
    over the runs that reached the goal (``runs_reaching_goal`` of them), None if none did.
    """
    data = _load_run_data(runs)
    rows = []
    for variant, members in _group(data, lambda d: d.run.variant).items():
        run = members[0].run
        rows.append(_summary_row(run.maze, run.settings, members, [members], variant))
    mazes = list(dict.fromkeys(r.maze for r in runs))
    if len(mazes) > 1:
        for settings, members in _group(data, lambda d: d.run.settings).items():
            strata = list(_group(members, lambda d: d.run.maze).values())
            label = "__".join(["all", *(f"{k}={v}" for k, v in sorted(settings))])
            rows.append(_summary_row("all", settings, members, strata, label))
    return rows


def _write_summary(rows: list[dict[str, Any]], runs: Sequence[PlannedRun], out_dir: Path) -> None:
    from gtsom_nav.experiment import atomic_write

    document = {
        "success_window": SUCCESS_WINDOW,
        "curve_period": CURVE_PERIOD,
        "statistic": "interquartile mean (25% trimmed mean) over runs",
        "interval": f"{CONFIDENCE:.0%} percentile stratified bootstrap, {BOOTSTRAP_REPS} "
        f"resamples, numpy default_rng({BOOTSTRAP_SEED})",
        "runs": len(runs),
        "variants": rows,
    }
    atomic_write(out_dir / SUMMARY_JSON, json.dumps(document, indent=2) + "\n")
    out = io.StringIO()
    columns = list(dict.fromkeys(k for row in rows for k in row))
    writer = csv.DictWriter(out, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow(
            {
                k: ("" if v is None else repr(v) if isinstance(v, float) else v)
                for k, v in row.items()
            }
        )
    atomic_write(out_dir / SUMMARY_CSV, out.getvalue())


# ---- figures ------------------------------------------------------------------------------


def _variant_label(run: PlannedRun, *, with_maze: bool) -> str:
    parts = [run.maze] if with_maze else []
    parts += [f"{k.split('.')[-1]}={v}" for k, v in run.settings]
    return " ".join(parts) or run.maze


def _save_figure(fig: Any, path: Path) -> None:
    from gtsom_nav.plots import _save

    _save(fig, path)


def style_reward_axes(ax: Any, maze: str) -> None:
    """Title, labels, grid and legend of a learning-curve panel (sweep and report figures)."""
    ax.set_title(
        f"{maze}: {CURVE_PERIOD}-episode moving average of the reward, mean over seeds, "
        f"{CONFIDENCE:.0%} bootstrap band",
        fontsize=9,
    )
    ax.set_xlabel("episode")
    ax.set_ylabel("total reward")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")


def sweep_figures(
    runs: Sequence[PlannedRun], rows: list[dict[str, Any]], out_dir: Path
) -> list[Path]:
    """learning_curves.png, first_goal.png and final_performance.png into ``out_dir``."""
    from gtsom_nav.plots import _pyplot

    plt = _pyplot()
    data = _load_run_data(runs)
    by_variant = _group(data, lambda d: d.run.variant)
    mazes = list(dict.fromkeys(r.maze for r in runs))
    several_mazes = len(mazes) > 1
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    written = []

    # Learning curves: a panel per maze, a line and band per variant.
    fig, axes = plt.subplots(1, len(mazes), figsize=(6.5 * len(mazes), 4.2), dpi=110, squeeze=False)
    for ax, maze in zip(axes[0], mazes):
        variants = [v for v, ms in by_variant.items() if ms[0].run.maze == maze]
        for i, variant in enumerate(variants):
            members = by_variant[variant]
            length = min(len(d.rewards) for d in members)
            curves = np.array([_moving_average(d.rewards)[:length] for d in members])
            mean, low, high = bootstrap_band(curves)
            x = np.arange(1, length + 1)
            colour = colours[i % len(colours)]
            label = f"{_variant_label(members[0].run, with_maze=False)} (n={len(members)})"
            ax.plot(x, mean, color=colour, lw=1.6, label=label)
            ax.fill_between(x, low, high, color=colour, alpha=0.2, lw=0)
        style_reward_axes(ax, maze)
    fig.tight_layout()
    written.append(out_dir / "learning_curves.png")
    _save_figure(fig, written[-1])

    # First-goal episodes: a dot per seed (runs that never reached it at the right, as x).
    variants = list(by_variant)
    fig, ax = plt.subplots(figsize=(7.5, max(3.0, 0.5 * len(variants) + 1.6)), dpi=110)
    jitter = np.random.default_rng(BOOTSTRAP_SEED)
    longest = max(len(d.rewards) for d in data)
    for i, variant in enumerate(variants):
        members = by_variant[variant]
        reached = [d.first_goal for d in members if d.first_goal is not None]
        never = sum(d.first_goal is None for d in members)
        y = i + jitter.uniform(-0.15, 0.15, len(reached))
        ax.scatter(reached, y, s=14, color=colours[0], zorder=3)
        if reached:
            ax.plot([np.median(reached)] * 2, [i - 0.3, i + 0.3], color="black", lw=2)
        if never:
            ax.scatter(
                [longest * 1.04] * never,
                i + jitter.uniform(-0.15, 0.15, never),
                marker="x",
                s=18,
                color="#d1495b",
                zorder=3,
            )
    if any(d.first_goal is None for d in data):
        ax.axvline(longest * 1.02, color="grey", lw=0.8, ls=":")
        ax.text(longest * 1.04, -0.45, "never", ha="center", va="top", fontsize=7)
    ax.set_yticks(range(len(variants)))
    ax.set_yticklabels(
        [_variant_label(by_variant[v][0].run, with_maze=several_mazes) for v in variants],
        fontsize=8,
    )
    ax.set_xlabel("first episode reaching the goal (bar: median; x at the right: never)")
    ax.set_title("First goal per seed", fontsize=10)
    ax.set_ylim(len(variants) - 0.5, -0.5)  # top to bottom, as in final_performance.png
    ax.grid(alpha=0.3, axis="x")
    fig.tight_layout()
    written.append(out_dir / "first_goal.png")
    _save_figure(fig, written[-1])

    # Final performance: IQM of success over the last episodes with its interval.
    fig, ax = plt.subplots(figsize=(7.5, max(3.0, 0.5 * len(rows) + 1.6)), dpi=110)
    key = f"success_last_{SUCCESS_WINDOW}"
    for i, row in enumerate(rows):
        iqm, low, high = row[f"{key}_iqm"], row[f"{key}_ci_low"], row[f"{key}_ci_high"]
        colour = "black" if row["maze"] == "all" else colours[0]
        ax.errorbar([iqm], [i], xerr=[[iqm - low], [high - iqm]], fmt="o", color=colour, capsize=3)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels(
        [
            " ".join(
                [row["maze"]] * (several_mazes or row["maze"] == "all")
                + [f"{k.split('.')[-1]}={row[k]}" for k in _setting_columns(runs)]
            )
            or row["maze"]
            for row in rows
        ],
        fontsize=8,
    )
    ax.set_xlim(-0.02, 1.02)
    ax.set_xlabel(
        f"success over the last {SUCCESS_WINDOW} episodes: IQM over seeds, "
        f"{CONFIDENCE:.0%} stratified bootstrap interval"
    )
    ax.set_title("Final performance", fontsize=10)
    ax.invert_yaxis()
    ax.grid(alpha=0.3, axis="x")
    fig.tight_layout()
    written.append(out_dir / "final_performance.png")
    _save_figure(fig, written[-1])
    return written


# ---- running ------------------------------------------------------------------------------


@dataclass
class SweepResult:
    """What run_sweep did."""

    out_dir: Path
    runs: list[PlannedRun]
    #: Names of the runs started from scratch, resumed from a checkpoint, skipped as complete.
    started: list[str]
    resumed: list[str]
    skipped: list[str]
    #: sweep_summary rows (see :func:`summarize_sweep`).
    summary: list[dict[str, Any]]
    #: The figures written (empty with ``figures=False``).
    figures: list[Path]


SweepProgress = Callable[[RunOutcome, int, int], None]


def run_sweep(
    config: Config,
    out_dir: str | Path,
    *,
    mazes: Sequence[str] | None = None,
    seeds: Iterable[int] | str = DEFAULT_SEEDS,
    grid: Sequence[tuple[str, Sequence[Any]]] = (),
    backend: str | Backend = "local",
    workers: int | None = None,
    address: str | None = None,
    figures: bool = True,
    run_figures: bool = False,
    checkpoint_every: int = 1,
    progress: SweepProgress | None = None,
    on_plan: Callable[[list[PlannedRun], dict[str, str]], None] | None = None,
) -> SweepResult:
    """Run every combination of ``mazes`` x ``grid`` values x ``seeds`` into ``out_dir``.

    Everything is checked before anything runs (keys, values, mazes, seeds, folders holding
    another config). Complete runs are skipped, half-done ones resumed. ``backend`` is a name
    (``"local"``, ``"ray"``, with ``workers`` and Ray's ``address``) or a :class:`Backend`
    (used and left open). ``progress(outcome, done, to_do)`` is called as each run finishes;
    ``on_plan(runs, status by name)`` once, before the first run starts. ``run_figures`` draws
    each run's own figures as ``gtsom-nav run`` does (off: they cost more than a short run);
    ``checkpoint_every`` is run_experiment's (episodes between checkpoints).
    Raises SweepError naming the failed runs when any failed; the others are kept.
    """
    from gtsom_nav.experiment import atomic_write

    if isinstance(seeds, str):
        seeds = parse_seeds(seeds)
    if isinstance(backend, str) and backend not in BACKENDS:
        raise SweepError(f"--backend: unknown backend {backend!r}; known: {', '.join(BACKENDS)}")
    if isinstance(backend, str) and backend == "local" and address is not None:
        raise SweepError("--address: for the ray backend only (--backend ray)")
    if workers is not None and workers < 1:
        raise SweepError(f"--workers: must be >= 1, got {workers}")
    if checkpoint_every < 1:
        raise SweepError(f"--checkpoint-every: must be >= 1, got {checkpoint_every}")
    out = Path(out_dir).resolve()
    runs = plan_sweep(config, out, mazes=mazes, seeds=seeds, grid=grid)
    status = {run.name: run_status(run) for run in runs}
    if on_plan is not None:
        on_plan(runs, status)

    spec = {
        "base_config": config.to_toml(comments=False),
        "mazes": list(dict.fromkeys(r.maze for r in runs)),
        "grid": [[k, [str(v) for v in values]] for k, values in grid],
        "seeds": list(dict.fromkeys(r.seed for r in runs)),
        "runs": [r.name for r in runs],
    }
    atomic_write(out / SPEC_FILE, json.dumps(spec, indent=2) + "\n")

    tasks = [
        RunTask(
            run.name,
            run.config,
            str(run.out_dir),
            resume=status[run.name] == "partial",
            figures=run_figures,
            checkpoint_every=checkpoint_every,
        )
        for run in runs
        if status[run.name] != "complete"
    ]
    failures: list[RunOutcome] = []
    if tasks:
        owned = isinstance(backend, str)
        pool = make_backend(backend, workers=workers, address=address) if owned else backend
        try:
            for done, outcome in enumerate(pool.run(tasks), start=1):
                if not outcome.ok:
                    failures.append(outcome)
                if progress is not None:
                    progress(outcome, done, len(tasks))
        finally:
            if owned:
                pool.close()
    if failures:
        listed = "; ".join(f"{f.name}: {f.error}" for f in failures[:3])
        listed += f"; and {len(failures) - 3} more" if len(failures) > 3 else ""
        raise SweepError(
            f"{len(failures)} of {len(tasks)} runs failed ({listed}); the other runs are kept: "
            "run the same sweep again to retry the failed ones"
        )

    write_sweep_csv(runs, out)
    rows = summarize_sweep(runs)
    _write_summary(rows, runs, out)
    drawn = sweep_figures(runs, rows, out) if figures else []
    return SweepResult(
        out_dir=out,
        runs=runs,
        started=[t.name for t in tasks if not t.resume],
        resumed=[t.name for t in tasks if t.resume],
        skipped=[r.name for r in runs if status[r.name] == "complete"],
        summary=rows,
        figures=drawn,
    )


# ---- the command line ---------------------------------------------------------------------


def add_sweep_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Add ``gtsom-nav sweep`` to the command's subparsers; returns its parser."""
    from gtsom_nav.cli import _positive_int, add_config_arguments

    # "resolve": --maze (many here) and --seed (an alias of --seeds) replace run's options.
    parser = subparsers.add_parser(
        "sweep",
        help="many runs: mazes x grid values x seeds, on local cores or a Ray cluster",
        description="Every combination of mazes x --grid values x seeds is one run folder "
        "(runs/<settings>__seed=NNN/) in the sweep folder, which gets sweep.csv, "
        "sweep_summary.json/.csv and figures (learning_curves.png, first_goal.png, "
        "final_performance.png). Run the same command again to continue an interrupted sweep: "
        "complete runs are skipped, half-done ones resume from their checkpoint.",
        conflict_handler="resolve",
    )
    add_config_arguments(parser)
    parser.add_argument(
        "--maze",
        dest="mazes",
        action="extend",
        nargs="+",
        metavar="NAME|PATH",
        help="one or more mazes (default: the config's run.maze)",
    )
    parser.add_argument(
        "--seeds",
        "--seed",
        dest="seeds",
        default=DEFAULT_SEEDS,
        metavar="SEEDS",
        help=f"ranges and lists: 0-19, 0,3,7, 0-4,10 (default {DEFAULT_SEEDS})",
    )
    parser.add_argument(
        "--grid",
        action="append",
        default=[],
        metavar="KEY=V1,V2",
        help="a key and its values to sweep, e.g. gtsom.a_T=0.8,0.85; repeat for a product",
    )
    parser.add_argument(
        "--backend",
        choices=list(BACKENDS),
        default="local",
        help="local: a process pool on this machine (default); "
        "ray: Ray tasks (pip install 'gtsom-nav[ray]')",
    )
    parser.add_argument(
        "--address",
        metavar="ADDR",
        help="a Ray cluster to join (auto, HOST:6379); default: a local Ray instance",
    )
    parser.add_argument(
        "--workers",
        type=_positive_int,
        metavar="N",
        help="runs at once (default: every core; Ray: the cluster's CPUs)",
    )
    parser.add_argument(
        "--out",
        metavar="DIR",
        help="the sweep folder (default sweeps/<date-time>/); give an existing one to continue it",
    )
    parser.add_argument(
        "--run-figures",
        action="store_true",
        help="also draw each run's reward.png, groups.png, map.png",
    )
    parser.add_argument(
        "--checkpoint-every",
        type=_positive_int,
        default=1,
        metavar="N",
        help="episodes between a run's checkpoints (1: a kill loses at most one episode; "
        "more: less disk traffic)",
    )
    parser.add_argument("--no-figures", action="store_true", help="no sweep figures")
    parser.add_argument("--quiet", action="store_true", help="no line per run")
    parser.set_defaults(func=cmd_sweep)
    return parser


def _base_config(args: argparse.Namespace) -> Config:
    from gtsom_nav.cli import config_from_args

    # config_from_args reads one --maze and --seed; the sweep sets those per run itself.
    return config_from_args(argparse.Namespace(**{**vars(args), "maze": None, "seed": None}))


def cmd_sweep(args: argparse.Namespace) -> int:
    """``gtsom-nav sweep``: parse, check everything, run, report."""
    seeds = parse_seeds(args.seeds)
    grid = [parse_grid(g) for g in args.grid]
    if args.backend == "local" and args.address is not None:
        raise SweepError("--address: for the ray backend only (--backend ray)")
    config = _base_config(args)
    out = args.out or str(Path("sweeps") / _dt.datetime.now().strftime("%Y%m%d-%H%M%S"))
    err = sys.stderr

    def on_plan(runs: list[PlannedRun], status: dict[str, str]) -> None:
        counts = {s: sum(v == s for v in status.values()) for s in ("complete", "partial", "new")}
        print(
            f"sweep: {len(runs)} runs into {Path(out).resolve()}: {counts['new']} new, "
            f"{counts['partial']} to resume, {counts['complete']} complete (skipped); "
            f"backend {args.backend}",
            file=err,
        )

    def progress(outcome: RunOutcome, done: int, total: int) -> None:
        if outcome.ok:
            s = outcome.summary or {}
            first = s.get("first_goal_episode")
            print(
                f"[{done}/{total}] {outcome.name}: success(last 50) "
                f"{s.get('success_rate_last_50', math.nan):.0%}, first goal "
                f"{first if first is not None else 'never'} ({outcome.wall_time_s:.1f} s)",
                file=err,
            )
        else:
            print(f"[{done}/{total}] {outcome.name}: FAILED: {outcome.error}", file=err)

    try:
        result = run_sweep(
            config,
            out,
            mazes=args.mazes,
            seeds=seeds,
            grid=grid,
            backend=args.backend,
            workers=args.workers,
            address=args.address,
            figures=not args.no_figures,
            run_figures=args.run_figures,
            checkpoint_every=args.checkpoint_every,
            progress=None if args.quiet else progress,
            on_plan=None if args.quiet else on_plan,
        )
    except KeyboardInterrupt:
        print(
            f"\ngtsom-nav sweep: interrupted; run the same command with --out {out} to "
            "continue (complete runs are skipped, half-done ones resume)",
            file=err,
        )
        return 130
    key = f"success_last_{SUCCESS_WINDOW}"
    for row in result.summary:
        first = row["first_goal_median"]
        print(
            f"{row['variant']}: {row['runs']} runs, success(last {SUCCESS_WINDOW}) IQM "
            f"{row[f'{key}_iqm']:.2f} [{row[f'{key}_ci_low']:.2f}, {row[f'{key}_ci_high']:.2f}], "
            f"first goal median {first if first is not None else 'never'}"
        )
    print(
        f"{result.out_dir}: {SWEEP_CSV}, {SUMMARY_JSON}, {SUMMARY_CSV}"
        + (", " + ", ".join(p.name for p in result.figures) if result.figures else "")
    )
    return 0
