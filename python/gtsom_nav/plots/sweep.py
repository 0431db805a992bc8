"""A sweep's figures (:func:`gtsom_nav.experiments.sweep.run_sweep` draws them):

- ``learning_curves.png``: per variant, the mean over seeds of the 12-episode moving average
  of the reward, with a 95% bootstrap band across seeds (a panel per maze);
- ``first_goal.png``: the distribution over seeds of the first episode reaching the goal;
- ``final_performance.png``: the IQM of success over the last 50 episodes, 95% intervals.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from gtsom_nav.analysis.stats import (
    BOOTSTRAP_SEED,
    CONFIDENCE,
    SUCCESS_WINDOW,
    bootstrap_band,
    moving_average,
)
from gtsom_nav.plots.figures import pyplot, save_figure, style_reward_axes

__all__ = ["VariantRuns", "sweep_figures"]


@dataclass(frozen=True)
class VariantRuns:
    """The runs of one variant (a maze and a combination of grid values), one per seed."""

    maze: str
    #: ``(key, value text)`` of each grid key.
    settings: tuple[tuple[str, str], ...]
    #: Each run's episode rewards.
    rewards: Sequence[np.ndarray]
    #: Each run's first episode reaching the goal (1-based), None for never.
    first_goals: Sequence[int | None]

    def label(self, *, with_maze: bool) -> str:
        parts = [self.maze] if with_maze else []
        parts += [f"{k.split('.')[-1]}={v}" for k, v in self.settings]
        return " ".join(parts) or self.maze


def sweep_figures(
    variants: Sequence[VariantRuns], rows: Sequence[dict[str, Any]], out_dir: str | os.PathLike[str]
) -> list[Path]:
    """learning_curves.png, first_goal.png and final_performance.png into ``out_dir``, from
    each variant's runs and the sweep's summary rows (``sweep_summary.csv``: the IQM of success
    with its interval, per variant and, with several mazes, per grid combination (maze
    ``"all"``)). Returns the paths written."""
    plt = pyplot()
    out_dir = Path(out_dir)
    mazes = list(dict.fromkeys(v.maze for v in variants))
    several_mazes = len(mazes) > 1
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    written = []
    setting_keys = [k for k, _ in variants[0].settings] if variants else []

    # Learning curves: a panel per maze, a line and band per variant.
    fig, axes = plt.subplots(1, len(mazes), figsize=(6.5 * len(mazes), 4.2), dpi=110, squeeze=False)
    for ax, maze in zip(axes[0], mazes):
        on_maze = [v for v in variants if v.maze == maze]
        for i, variant in enumerate(on_maze):
            length = min(len(r) for r in variant.rewards)
            curves = np.array([moving_average(r)[:length] for r in variant.rewards])
            mean, low, high = bootstrap_band(curves)
            x = np.arange(1, length + 1)
            colour = colours[i % len(colours)]
            label = f"{variant.label(with_maze=False)} (n={len(variant.rewards)})"
            ax.plot(x, mean, color=colour, lw=1.6, label=label)
            ax.fill_between(x, low, high, color=colour, alpha=0.2, lw=0)
        style_reward_axes(ax, maze)
    fig.tight_layout()
    written.append(out_dir / "learning_curves.png")
    save_figure(fig, written[-1])

    # First-goal episodes: a dot per seed (runs that never reached it at the right, as x).
    fig, ax = plt.subplots(figsize=(7.5, max(3.0, 0.5 * len(variants) + 1.6)), dpi=110)
    jitter = np.random.default_rng(BOOTSTRAP_SEED)
    longest = max(len(r) for v in variants for r in v.rewards)
    for i, variant in enumerate(variants):
        reached = [f for f in variant.first_goals if f is not None]
        never = sum(f is None for f in variant.first_goals)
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
    if any(f is None for v in variants for f in v.first_goals):
        ax.axvline(longest * 1.02, color="grey", lw=0.8, ls=":")
        ax.text(longest * 1.04, -0.45, "never", ha="center", va="top", fontsize=7)
    ax.set_yticks(range(len(variants)))
    ax.set_yticklabels(
        [v.label(with_maze=several_mazes) for v in variants],
        fontsize=8,
    )
    ax.set_xlabel("first episode reaching the goal (bar: median; x at the right: never)")
    ax.set_title("First goal per seed", fontsize=10)
    ax.set_ylim(len(variants) - 0.5, -0.5)  # top to bottom, as in final_performance.png
    ax.grid(alpha=0.3, axis="x")
    fig.tight_layout()
    written.append(out_dir / "first_goal.png")
    save_figure(fig, written[-1])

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
                + [f"{k.split('.')[-1]}={row[k]}" for k in setting_keys]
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
    save_figure(fig, written[-1])
    return written
