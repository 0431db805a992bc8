"""The maze suite's figure (studies/run_suite.py): per maze, every preset's success curve,
states and
groups over the episodes, from the sweep folders' episodes.csv."""

from __future__ import annotations

import csv
import os
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from gtsom_nav.analysis.stats import bootstrap_band, moving_average
from gtsom_nav.io.run_folder import EPISODES_FILE
from gtsom_nav.plots.figures import pyplot, save_figure

__all__ = ["SUCCESS_PERIOD", "read_curves", "suite_figure"]

#: Episodes of the success curves' trailing moving average.
SUCCESS_PERIOD = 25


def read_curves(folder: str | os.PathLike[str]) -> dict[str, np.ndarray]:
    """A sweep folder's runs as (runs, episodes) arrays: ``success`` (1 for a goal), ``states``
    and ``groups`` at each episode's end, rows in run-folder order. Runs shorter than the
    longest are cut to the shortest (a half-done sweep)."""
    runs = sorted(p for p in (Path(folder) / "runs").iterdir() if p.is_dir())
    if not runs:
        raise ValueError(f"{folder}: no runs")
    per_run: list[dict[str, list[float]]] = []
    for run in runs:
        with open(run / EPISODES_FILE, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        per_run.append(
            {
                "success": [float(r["outcome"] == "goal") for r in rows],
                "states": [float(r["n_states"]) for r in rows],
                "groups": [float(r["n_groups"]) for r in rows],
            }
        )
    n = min(len(r["success"]) for r in per_run)
    return {k: np.array([r[k][:n] for r in per_run]) for k in ("success", "states", "groups")}


def suite_figure(
    curves: Mapping[str, Mapping[str, Mapping[str, np.ndarray]]],
    path: str | os.PathLike[str],
    *,
    groups_of: Sequence[str] = ("default", "shared"),
) -> Path:
    """A column per maze (``curves[maze][preset]`` from :func:`read_curves`): the mean over
    seeds of the success moving average (SUCCESS_PERIOD episodes) with a 95% bootstrap band;
    the median number of states (log scale); the median number of groups for the presets in
    ``groups_of`` (a grid's states ignore its network). Returns the path written."""
    plt = pyplot()
    mazes = list(curves)
    fig, axes = plt.subplots(
        3, len(mazes), figsize=(3.4 * len(mazes), 8.0), dpi=90, squeeze=False, sharex="col"
    )
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for col, maze in enumerate(mazes):
        ax_s, ax_n, ax_g = (axes[row][col] for row in range(3))
        for i, (preset, c) in enumerate(curves[maze].items()):
            colour = colours[i % len(colours)]
            smooth = np.array([moving_average(r, SUCCESS_PERIOD) for r in c["success"]])
            mean, low, high = bootstrap_band(smooth)
            x = np.arange(1, smooth.shape[1] + 1)
            ax_s.plot(x, mean, color=colour, label=preset, lw=1.4)
            ax_s.fill_between(x, low, high, color=colour, alpha=0.15, lw=0)
            ax_n.plot(x, np.median(c["states"], axis=0), color=colour, lw=1.4)
            if preset in groups_of:
                ax_g.plot(x, np.median(c["groups"], axis=0), color=colour, lw=1.4)
        seeds = max(len(c["success"]) for c in curves[maze].values())
        ax_s.set_title(f"{maze} ({seeds} seeds)", fontsize=10)
        ax_s.set_ylim(-0.02, 1.02)
        ax_n.set_yscale("log")
        ax_g.set_xlabel("episode")
        if col == 0:
            ax_s.set_ylabel(f"success, mean of the\n{SUCCESS_PERIOD}-episode average")
            ax_n.set_ylabel("states (median)")
            ax_g.set_ylabel("groups (median)")
            ax_s.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    save_figure(fig, path)
    return Path(path)
