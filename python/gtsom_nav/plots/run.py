"""The run's figures, drawn with matplotlib's Agg backend (no display needed).

- :func:`reward_figure`: the paper's figure 3, a dot per episode (coloured by outcome) and the
  12-episode moving average (CURVE_PERIOD).
- :func:`groups_figure`: the paper's figure 4, one panel per GTSOM group showing where in the
  maze its units win, and the unit graph projected to 2-D (principal components of the
  weights), coloured by group.
- :func:`map_figure`: the occupancy grid the mapper built, the true walls, and the true and
  estimated paths of the last episodes.

They draw on a plain Figure (no pyplot) with fixed margins rather than ``tight_layout`` (which
lays every text out once more: a third of the drawing time), one line collection per set of
lines, and the group panels on one axes (ticks and spines are most of an axes' cost).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

import numpy as np

from gtsom_nav.analysis.gtsom import group_of_units
from gtsom_nav.analysis.stats import CURVE_PERIOD, moving_average
from gtsom_nav.plots.figures import (
    OUTCOME_COLOURS,
    colormap,
    draw_grid,
    draw_walls,
    new_figure,
    save_figure,
)

__all__ = ["groups_figure", "map_figure", "reward_figure"]


def reward_figure(
    rows: Sequence[dict[str, Any]], path: str | os.PathLike[str], period: int = CURVE_PERIOD
) -> None:
    """Figure 3 of the paper from episodes.csv rows."""
    episodes = [r["episode"] for r in rows]
    rewards = [r["total_reward"] for r in rows]
    fig = new_figure((7.5, 4.0), 110)
    fig.subplots_adjust(left=0.1, right=0.98, bottom=0.12, top=0.92)
    ax = fig.add_subplot()
    for outcome, colour in OUTCOME_COLOURS.items():
        xs = [e for e, r in zip(episodes, rows) if r["outcome"] == outcome]
        ys = [t for t, r in zip(rewards, rows) if r["outcome"] == outcome]
        if xs:
            ax.scatter(xs, ys, s=12, color=colour, label=outcome, zorder=3)
    if rows:
        ax.plot(
            episodes,
            moving_average(rewards, period),
            color="black",
            lw=1.6,
            label=f"{period}-episode moving average",
        )
    ax.set_xlabel("episode")
    ax.set_ylabel("total reward")
    ax.set_title("Reward per episode (the paper's figure 3)")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    save_figure(fig, path)


def groups_figure(agent: Any, path: str | os.PathLike[str], last_episodes: int = 30) -> None:
    """Figure 4 of the paper: where each group of the final network wins (over the trace of
    the last ``last_episodes`` episodes, true positions, arrows for the heading) and the
    unit graph projected onto the first two principal components of the weights.

    The group panels are copies of the maze side by side on one axes (an axes apiece, with
    its ticks, cost more than the rest of the figure), the unit graph an inset axes."""
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Circle

    gtsom = agent.gtsom
    groups = gtsom.groups()
    label = group_of_units(gtsom)
    trace = agent.trace()
    maze = agent.maze
    n_groups = max(1, len(groups))
    cols = min(4, n_groups) + 1
    rows_n = int(np.ceil((n_groups + 1) / cols))
    fig = new_figure((3.0 * cols, 3.0 * rows_n), 100)
    top = 1.0 - 0.45 / (3.0 * rows_n)  # room for the suptitle
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=top)
    ax = fig.add_subplot()
    ax.set_axis_off()
    cmap = colormap("tab10" if n_groups <= 10 else "tab20")
    if len(trace["episode"]):
        keep = trace["episode"] >= trace["episode"].max() - last_episodes + 1
        winners = trace["winner"][keep]
        gx, gy, gt = trace["true_x"][keep], trace["true_y"][keep], trace["true_theta"][keep]
        wins = np.array([label.get(int(w), -1) for w in winners])
    else:
        wins = np.array([], dtype=int)
        gx = gy = gt = np.array([])
    # A square cell per panel: the maze (padded) centred below a line for the title.
    b, pad = maze.bounds, 0.2
    mw, mh = b.max_x - b.min_x + 2 * pad, b.max_y - b.min_y + 2 * pad
    cell = max(mw, mh) * 1.15
    title = 0.1 * cell

    def corner(k: int) -> tuple[float, float]:
        """The lower-left corner of panel k's cell."""
        r, c = divmod(k, cols)
        return c * cell, (rows_n - 1 - r) * cell

    def shift(k: int) -> tuple[float, float]:
        """What moves the maze's coordinates into panel k."""
        x0, y0 = corner(k)
        return (
            x0 + (cell - mw) / 2 + pad - b.min_x,
            y0 + (cell - title - mh) / 2 + pad - b.min_y,
        )

    walls = [(tuple(w.a), tuple(w.b)) for w in maze.walls]
    segments = []
    goal = maze.goal
    for g in range(n_groups):
        dx, dy = shift(g)
        segments += [[(a[0] + dx, a[1] + dy), (e[0] + dx, e[1] + dy)] for a, e in walls]
        ax.add_patch(
            Circle(
                (goal.x + dx, goal.y + dy), goal.radius, color=OUTCOME_COLOURS["goal"], alpha=0.35
            )
        )
        sel = wins == g
        if sel.any():
            ax.quiver(
                gx[sel] + dx,
                gy[sel] + dy,
                np.cos(gt[sel]),
                np.sin(gt[sel]),
                color=cmap(g % 20),
                angles="xy",
                scale_units="xy",
                scale=18 / mw,  # an arrow 1/18 of the maze's width long
                units="xy",
                width=0.012 * mw,
                alpha=0.6,
            )
        size = len(groups[g]) if g < len(groups) else 0
        x0, y0 = corner(g)
        ax.text(
            x0 + cell / 2,
            y0 + cell - title / 2,
            f"group {g + 1}: {size} units, {int(sel.sum())} wins",
            ha="center",
            va="center",
            fontsize=8,
        )
    ax.add_collection(LineCollection(segments, colors="black", linewidths=1.0))
    ax.set_xlim(0, cols * cell)
    ax.set_ylim(0, rows_n * cell)
    ax.set_aspect("equal")
    x0, y0 = corner(n_groups)
    inset = ax.inset_axes(
        (x0 + 0.05 * cell, y0 + 0.03 * cell, 0.9 * cell, cell - title - 0.06 * cell),
        transform=ax.transData,
    )
    w = gtsom.weights
    if len(w) >= 2:
        centred = w - w.mean(axis=0)
        _, _, vt = np.linalg.svd(centred, full_matrices=False)
        xy = centred @ vt[:2].T
        index = {int(i): k for k, i in enumerate(gtsom.ids.tolist())}
        edges = [xy[[index[a], index[e]]] for a, e in gtsom.edges.tolist()]
        inset.add_collection(LineCollection(edges, colors="#bbbbbb", linewidths=0.6, zorder=1))
        labels = gtsom.group_labels()
        inset.scatter(xy[:, 0], xy[:, 1], c=[cmap(int(k) % 20) for k in labels], s=18, zorder=2)
    inset.set_title("unit graph (PCA of weights)", fontsize=8)
    inset.set_xticks([])
    inset.set_yticks([])
    fig.suptitle(f"GTSOM groups: {len(groups)} (the paper's figure 4 found 5)", fontsize=10)
    save_figure(fig, path)


def map_figure(agent: Any, path: str | os.PathLike[str], last_episodes: int = 3) -> None:
    """The occupancy grid, the true walls, and the true (solid) and estimated (dashed) paths
    of the last ``last_episodes`` episodes."""
    fig = new_figure((5.5, 5.5), 110)
    fig.subplots_adjust(left=0.03, right=0.97, bottom=0.03, top=0.94)
    ax = fig.add_subplot()
    grid = agent.mapper.occupancy_grid()
    draw_grid(ax, grid)
    draw_walls(ax, agent.maze, color="#e76f51", lw=0.8, alpha=0.8)
    trace = agent.trace()
    if len(trace["episode"]):
        last = trace["episode"].max()
        for k, e in enumerate(range(last - last_episodes + 1, last + 1)):
            sel = trace["episode"] == e
            if not sel.any():
                continue
            colour = colormap("viridis")(k / max(1, last_episodes - 1))
            ax.plot(
                trace["true_x"][sel],
                trace["true_y"][sel],
                "-",
                color=colour,
                lw=1.4,
                label=f"episode {e + 1} (true)",
            )
            ax.plot(trace["est_x"][sel], trace["est_y"][sel], "--", color=colour, lw=1.0)
        ax.legend(loc="upper right", fontsize=7)
    ax.set_title(f"Occupancy grid ({grid.resolution:.2f} m cells), walls, paths", fontsize=9)
    save_figure(fig, path)
