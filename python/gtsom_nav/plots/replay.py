"""The figures of ``gtsom-nav replay`` (a recorded log, no maze walls to draw): the grid the
mapper built with the trajectories on it, and the paper's figure 4 on the log, drawn like
:func:`gtsom_nav.plots.run.groups_figure` (a panel per group, its winning poses as arrows in
the group's colour) but on the occupancy grid instead of the maze's walls."""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from gtsom_nav.plots.figures import colormap, draw_grid, new_figure, save_figure

__all__ = ["replay_groups_figure", "replay_map_figure"]

#: At most this many group panels (the groups with the most wins); the rest are counted.
MAX_PANELS = 12


def _frame(ax: Any, poses: np.ndarray, pad: float = 2.0) -> None:
    """Zoom on the trajectory (the grid may be far larger than what was seen)."""
    lo, hi = poses[:, :2].min(axis=0) - pad, poses[:, :2].max(axis=0) + pad
    half = 0.5 * max(hi - lo)
    mid = 0.5 * (lo + hi)
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)


def replay_map_figure(
    grid: Any, poses: np.ndarray, odometry: np.ndarray, path: str | os.PathLike[str]
) -> None:
    """The occupancy grid, the mapper's trajectory (solid) and the raw odometry's (dashed)."""
    fig = new_figure((6.0, 6.0), 110)
    fig.subplots_adjust(left=0.03, right=0.97, bottom=0.03, top=0.94)
    ax = fig.add_subplot()
    draw_grid(ax, grid)
    ax.plot(odometry[:, 0], odometry[:, 1], "--", color="#8d99ae", lw=1.0, label="odometry")
    ax.plot(poses[:, 0], poses[:, 1], "-", color="#d1495b", lw=1.4, label="mapper")
    ax.plot(poses[:1, 0], poses[:1, 1], "o", color="#2a9d4b", ms=5, label="start")
    _frame(ax, np.vstack([poses, odometry]))
    ax.legend(loc="upper right", fontsize=7)
    ax.set_title(f"Occupancy grid ({grid.resolution:.2f} m cells) and trajectory", fontsize=9)
    save_figure(fig, path)


def replay_groups_figure(
    grid: Any, poses: np.ndarray, groups: np.ndarray, gtsom: Any, path: str | os.PathLike[str]
) -> None:
    """Figure 4 on a log: for each group of the final network (1-based ``groups`` per scan,
    0 = the winner was pruned), a panel with the map and the poses where its units won, as
    arrows for the heading."""
    ids, counts = np.unique(groups[groups > 0], return_counts=True)
    order = ids[np.argsort(-counts, kind="stable")][:MAX_PANELS]
    n = max(1, len(order))
    cols = min(4, n)
    rows = int(np.ceil(n / cols))
    fig = new_figure((max(3.0 * cols, 5.0), 3.2 * rows), 100)
    fig.subplots_adjust(
        left=0.01, right=0.99, bottom=0.01, top=1.0 - 0.5 / (3.2 * rows), wspace=0.03, hspace=0.12
    )
    n_groups = len(gtsom.groups())
    cmap = colormap("tab10" if n_groups <= 10 else "tab20")
    span = float(np.ptp(poses[:, :2], axis=0).max()) + 4.0
    sizes = {g + 1: len(units) for g, units in enumerate(gtsom.groups())}
    for k in range(n):
        ax = fig.add_subplot(rows, cols, k + 1)
        draw_grid(ax, grid)
        ax.plot(poses[:, 0], poses[:, 1], "-", color="#cccccc", lw=0.6)
        if k < len(order):
            g = int(order[k])
            sel = groups == g
            ax.quiver(
                poses[sel, 0],
                poses[sel, 1],
                np.cos(poses[sel, 2]),
                np.sin(poses[sel, 2]),
                color=cmap((g - 1) % 20),
                angles="xy",
                scale_units="xy",
                scale=25 / span,
                units="xy",
                width=0.008 * span,
                alpha=0.8,
            )
            ax.set_title(f"group {g}: {sizes.get(g, 0)} units, {int(sel.sum())} wins", fontsize=8)
        _frame(ax, poses)
    fig.suptitle(
        f"GTSOM groups on the log: {n_groups} (the paper's figure 4)"
        + (f", the {len(order)} with most wins" if len(ids) > len(order) else ""),
        fontsize=10,
    )
    save_figure(fig, path)
