"""The report's figure of a study (:mod:`studies.report` draws one per study)."""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gtsom_nav.analysis.stats import BOOTSTRAP_SEED, CURVE_PERIOD, bootstrap_band, moving_average
from gtsom_nav.plots.figures import pyplot, save_figure, style_reward_axes

__all__ = ["MethodRuns", "StudyPanel", "study_figure"]


@dataclass(frozen=True)
class MethodRuns:
    """One method's runs on one maze, a run per seed."""

    label: str
    #: Each run's episode rewards.
    rewards: Sequence[np.ndarray]
    #: Each run's first episode reaching the goal, ``inf`` for never.
    first_goals: Sequence[float]
    #: The median drawn as a bar (``inf``: none drawn).
    first_goal_median: float


@dataclass(frozen=True)
class StudyPanel:
    """A column of the figure: one maze, its episodes per run, every method on it."""

    maze: str
    episodes: int
    methods: Sequence[MethodRuns]


def study_figure(panels: Sequence[StudyPanel], path: str | os.PathLike[str]) -> Path:
    """A column per maze: every method's learning curve (the mean over seeds of the
    12-episode moving average of the reward, with a 95% bootstrap band) above its first-goal
    episodes per seed. Returns the path written."""
    plt = pyplot()
    mazes = list(panels)
    fig, axes = plt.subplots(
        2,
        len(mazes),
        figsize=(7.0 * len(mazes), 7.5),
        dpi=100,
        squeeze=False,
        gridspec_kw={"height_ratios": [1.3, 1.0]},
    )
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for col, panel in enumerate(panels):
        ax_curve, ax_first = axes[0][col], axes[1][col]
        on_maze = panel.methods
        episodes = panel.episodes
        for i, s in enumerate(on_maze):
            colour = colours[i % len(colours)]
            # At most the study's episodes: DQN runs have thousands, the agents 150.
            length = min(episodes, *(len(r) for r in s.rewards))
            curves = np.array([moving_average(r, CURVE_PERIOD)[:length] for r in s.rewards])
            mean, low, high = bootstrap_band(curves)
            x = np.arange(1, length + 1)
            ax_curve.plot(x, mean, color=colour, lw=1.5, label=s.label)
            ax_curve.fill_between(x, low, high, color=colour, alpha=0.15, lw=0)
            firsts = np.array(s.first_goals)
            reached = firsts[np.isfinite(firsts)]
            jitter = np.random.default_rng(BOOTSTRAP_SEED).uniform(-0.18, 0.18, len(firsts))
            y = i + jitter
            ax_first.scatter(reached, y[np.isfinite(firsts)], s=12, color=colour, zorder=3)
            never = ~np.isfinite(firsts)
            ax_first.scatter(
                np.full(never.sum(), episodes * 1.05),
                y[never],
                marker="x",
                s=18,
                color=colour,
                zorder=3,
            )
            median = s.first_goal_median
            if math.isfinite(median):
                ax_first.plot([median] * 2, [i - 0.32, i + 0.32], color="black", lw=2)
        style_reward_axes(ax_curve, panel.maze)
        ax_first.axvline(episodes * 1.025, color="grey", lw=0.8, ls=":")
        latest = max((f for m in on_maze for f in m.first_goals if math.isfinite(f)), default=1)
        if latest > 3 * episodes:  # DQN's thousands of episodes next to the agents' 150
            ax_first.set_xscale("log")
        ax_first.set_yticks(range(len(on_maze)))
        ax_first.set_yticklabels([s.label for s in on_maze], fontsize=7)
        ax_first.set_ylim(len(on_maze) - 0.5, -0.5)
        ax_first.set_xlabel("first episode reaching the goal, per seed (bar: median; x: never)")
        ax_first.grid(alpha=0.3, axis="x")
    fig.tight_layout()
    save_figure(fig, path)
    return Path(path)
