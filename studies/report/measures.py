"""What the report measures: its methods and studies, each run's measures and each method's
statistics over seeds.

A study is one table: methods x mazes, the same seeds for all. A method is a preset plus
``key=value`` overrides (what ``gtsom-nav run --preset P --set K=V`` takes), or the DQN
baseline.

Measures, per run: the first episode that reaches the goal (1-based; "never" counts as
worse than any episode); success over the last SUCCESS_WINDOW episodes; the area under the
reward curve (the mean episode reward over all episodes); the GTSOM's groups at the end. Per
method, over seeds: the median first goal with a 95% bootstrap interval of the median; the IQM
of success and of the AUC with 95% bootstrap intervals
(:func:`gtsom_nav.analysis.stats.stratified_bootstrap_ci`); the number of seeds ending with
GROUP_RANGE groups.
"""

from __future__ import annotations

import math
import shlex
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gtsom_nav.analysis.runs import summarize, summarize_evaluation
from gtsom_nav.analysis.stats import (
    SUCCESS_WINDOW,
    interquartile_mean,
    median,
    stratified_bootstrap_ci,
)
from gtsom_nav.config import Config
from gtsom_nav.io.run_folder import EPISODES_FILE, EVALUATION_FILE, read_episodes, read_evaluation
from studies.presets import preset_option, study_config

__all__ = [
    "GROUP_RANGE",
    "Method",
    "MethodSummary",
    "RunMeasures",
    "Study",
    "dqn_budget",
    "measure_run",
    "typical_seed",
]

#: The paper's kind of network: this many groups (figure 4 found 5).
GROUP_RANGE = (4, 7)


@dataclass(frozen=True)
class Method:
    """One configuration, run over every seed of its study."""

    key: str  #: folder name, unique within the report
    label: str  #: what the tables call it
    preset: str = "default"
    overrides: tuple[str, ...] = ()  #: "section.key=value", applied in order
    note: str = ""  #: one line for the table
    #: "agent" (the GTSOM agent of the preset) or "dqn" (gtsom_nav.experiments.baselines.run_dqn).
    kind: str = "agent"
    #: DQN only: environment steps per run; 0 = the median steps of the study's reference
    #: method over the same seeds (the same experience as the tabular agent had).
    dqn_steps: int = 0
    #: DQN only: greedy evaluation every this many environment steps (0: every 10 episodes).
    dqn_eval_every_steps: int = 0
    #: Seeds of this method, when not the study's (a costly method on fewer seeds).
    seeds: str | None = None

    def config(self, episodes: int) -> Config:
        config = study_config(self.preset)
        for item in self.overrides:
            key, _, value = item.partition("=")
            config.set(key, value)
        config.set("run.episodes", episodes)
        return config

    def command(self, maze: str, episodes: int, seeds: str, out: str, steps: int = 0) -> str:
        if self.kind == "dqn":
            parts = ["gtsom-nav", "baseline", "dqn", "--maze", maze, "--seeds", seeds]
            parts += ["--steps", str(steps or self.dqn_steps), "--workers", "2"]
            if self.dqn_eval_every_steps:
                parts += ["--eval-every", "0", "--eval-every-steps"]
                parts += [str(self.dqn_eval_every_steps)]
            return shlex.join([*parts, "--out", out])
        parts = ["gtsom-nav", "sweep", *preset_option(self.preset), "--maze", maze]
        parts += ["--episodes", str(episodes), "--seeds", seeds]
        for item in self.overrides:
            parts += ["--set", item]
        parts += ["--out", out]
        return shlex.join(parts)


@dataclass(frozen=True)
class Study:
    """One table of the report: methods x mazes, the same seeds for all."""

    key: str
    title: str
    intro: str
    methods: tuple[Method, ...]
    mazes: tuple[str, ...] = ("cross",)
    episodes: dict[str, int] = field(default_factory=lambda: {"cross": 150})
    #: Compare every method with this one (its key), for the "first goal vs ..." column.
    reference: str | None = None

    def episodes_on(self, maze: str) -> int:
        return self.episodes.get(maze, 150)


@dataclass
class RunMeasures:
    """What one run folder measured."""

    seed: int
    first_goal: int | None  #: 1-based episode, None: never
    success: float  #: over the last SUCCESS_WINDOW episodes
    auc: float  #: mean episode reward over all episodes
    groups: int  #: GTSOM groups after the last episode
    units: int
    states: int
    episodes: int
    steps: int  #: environment steps over the whole run
    #: Greedy success rate of the last evaluation (evaluation.csv), None without one.
    greedy_final: float | None
    rewards: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))


def _greedy_final(run_dir: Path) -> float | None:
    path = run_dir / EVALUATION_FILE
    if not path.is_file():
        return None
    summary = summarize_evaluation(read_evaluation(path))
    return summary["greedy_success_final"]


def measure_run(run_dir: Path, seed: int) -> RunMeasures:
    """The measures of the run folder ``run_dir`` (its episodes.csv, and its evaluation.csv
    when there is one)."""
    rows = read_episodes(run_dir / EPISODES_FILE)
    if not rows:
        raise ValueError(f"{run_dir / EPISODES_FILE}: no episodes")
    summary = summarize(rows)
    return RunMeasures(
        seed=seed,
        first_goal=summary["first_goal_episode"],
        success=summary[f"success_rate_last_{SUCCESS_WINDOW}"],
        auc=float(np.mean([r["total_reward"] for r in rows])),
        groups=rows[-1]["n_groups"],
        units=rows[-1]["n_units"],
        states=rows[-1]["n_states"],
        episodes=len(rows),
        steps=sum(r["steps"] for r in rows),
        greedy_final=_greedy_final(run_dir),
        rewards=np.array([r["total_reward"] for r in rows], dtype=float),
    )


@dataclass
class MethodSummary:
    """A method on one maze, over its seeds."""

    method: Method
    maze: str
    runs: list[RunMeasures]
    steps: int = 0  #: DQN: environment steps per run

    @property
    def first_goals(self) -> list[float]:
        """First-goal episodes, inf for never."""
        return [math.inf if r.first_goal is None else float(r.first_goal) for r in self.runs]

    def _censored(self) -> list[float]:
        # As the sweep summary does: never = episodes + 1, later than any episode, so that a
        # median over every run (and its bootstrap) stays finite; shown as "never".
        return [min(f, self.runs[0].episodes + 1.0) for f in self.first_goals]

    def _shown(self, value: float) -> float:
        return math.inf if value > self.runs[0].episodes else value

    def first_goal_median(self) -> float:
        """Median over every seed; inf (never) when most seeds never reached the goal."""
        return self._shown(float(np.median(self._censored())))

    def first_goal_ci(self) -> tuple[float, float]:
        """95% stratified bootstrap interval of that median (the sweep's statistic)."""
        low, high = stratified_bootstrap_ci([self._censored()], statistic=median)
        return self._shown(low), self._shown(high)

    def never(self) -> int:
        return sum(r.first_goal is None for r in self.runs)

    def iqm_ci(self, values: Sequence[float]) -> tuple[float, float, float]:
        low, high = stratified_bootstrap_ci([list(values)])
        return float(interquartile_mean(values)), low, high

    def success(self) -> tuple[float, float, float]:
        return self.iqm_ci([r.success for r in self.runs])

    def success_median(self) -> float:
        return float(np.median([r.success for r in self.runs]))

    def auc(self) -> tuple[float, float, float]:
        return self.iqm_ci([r.auc for r in self.runs])

    def greedy(self) -> tuple[float, float, float] | None:
        """IQM [CI] of the final greedy success, when every run was evaluated."""
        values = [r.greedy_final for r in self.runs]
        if any(v is None for v in values):
            return None
        return self.iqm_ci([float(v) for v in values if v is not None])

    def groups_in_range(self) -> int:
        lo, hi = GROUP_RANGE
        return sum(lo <= r.groups <= hi for r in self.runs)

    def groups_median(self) -> float:
        return float(np.median([r.groups for r in self.runs]))


def dqn_budget(method: Method, study: Study, maze: str, done: Sequence[MethodSummary]) -> int:
    """A DQN method's steps per run: its own, or the median over seeds of the reference's."""
    if method.dqn_steps:
        return method.dqn_steps
    reference = [s for s in done if s.method.key == study.reference and s.maze == maze]
    if not reference:
        raise ValueError(
            f"study {study.key!r}: DQN method {method.key!r} takes its steps from the "
            f"reference {study.reference!r}, which must come before it"
        )
    return int(np.median([r.steps for r in reference[0].runs]))


def typical_seed(summary: MethodSummary) -> int:
    """The seed whose AUC is the median one (the lower middle for an even count)."""
    order = sorted(summary.runs, key=lambda r: (r.auc, r.seed))
    return order[(len(order) - 1) // 2].seed
