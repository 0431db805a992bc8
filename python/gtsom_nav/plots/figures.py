"""What every figure shares: matplotlib's Agg backend (no display needed), saving a figure
atomically as PNG, the maze's walls and goal on an axes."""

from __future__ import annotations

import io
import os
from typing import Any

from gtsom_nav.analysis.stats import CONFIDENCE, CURVE_PERIOD
from gtsom_nav.io.files import atomic_write

__all__ = ["OUTCOME_COLOURS", "draw_walls", "pyplot", "save_figure", "style_reward_axes"]

#: The colour of each episode outcome in every figure.
OUTCOME_COLOURS = {"goal": "#2a9d4b", "collision": "#d1495b", "timeout": "#8d99ae"}


def pyplot() -> Any:
    """``matplotlib.pyplot`` on the Agg backend (imported on first use)."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig: Any, path: str | os.PathLike[str]) -> None:
    """Write ``fig`` as a PNG at ``path`` atomically, and close it."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    pyplot().close(fig)
    atomic_write(path, buf.getvalue())


def draw_walls(ax: Any, maze: Any, **kw: Any) -> None:
    """The walls of ``maze`` (a :class:`gtsom_nav.Maze`) and its goal disc on ``ax``, framed
    to the maze's bounds, without ticks."""
    from matplotlib.patches import Circle

    style = {"color": "black", "lw": 1.5, **kw}
    for w in maze.walls:
        ax.plot([w.a[0], w.b[0]], [w.a[1], w.b[1]], **style)
    g = maze.goal
    ax.add_patch(Circle((g.x, g.y), g.radius, color=OUTCOME_COLOURS["goal"], alpha=0.35))
    ax.set_aspect("equal")
    b = maze.bounds
    pad = 0.2
    ax.set_xlim(b.min_x - pad, b.max_x + pad)
    ax.set_ylim(b.min_y - pad, b.max_y + pad)
    ax.set_xticks([])
    ax.set_yticks([])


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
