"""What every figure shares: matplotlib's Agg backend (no display needed), a Figure without
pyplot, saving a figure atomically as PNG, the maze's walls and goal on an axes.

:func:`new_figure` makes a ``matplotlib.figure.Figure`` on an Agg canvas: no pyplot (whose
import costs ~0.1 s more than the Figure's, and which keeps a registry of open figures to
close). :func:`preload` imports what drawing a figure needs, to be called on a thread while
something else runs with the GIL released (a run's episodes).
"""

from __future__ import annotations

import io
import os
import sys
import threading
from collections.abc import Callable, Sequence
from typing import Any

from gtsom_nav.analysis.constants import CONFIDENCE, CURVE_PERIOD
from gtsom_nav.io.files import atomic_write

__all__ = [
    "OUTCOME_COLOURS",
    "colormap",
    "draw_figures",
    "draw_grid",
    "draw_walls",
    "new_figure",
    "preload",
    "pyplot",
    "save_figure",
    "style_reward_axes",
]

#: The colour of each episode outcome in every figure.
OUTCOME_COLOURS = {"goal": "#2a9d4b", "collision": "#d1495b", "timeout": "#8d99ae"}


def pyplot() -> Any:
    """``matplotlib.pyplot`` on the Agg backend (imported on first use)."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def new_figure(figsize: tuple[float, float], dpi: float) -> Any:
    """A ``matplotlib.figure.Figure`` of ``figsize`` inches at ``dpi`` on an Agg canvas, not
    known to pyplot (nothing to close)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, dpi=dpi)
    FigureCanvasAgg(fig)
    return fig


def colormap(name: str) -> Any:
    """The matplotlib colormap ``name`` (without pyplot)."""
    import matplotlib

    return matplotlib.colormaps[name]


def preload() -> None:
    """Import what :func:`new_figure`, :func:`draw_walls` and a PNG save need, and load the
    default font: the first figure then draws at once. Safe on another thread."""
    import matplotlib.backends.backend_agg
    import matplotlib.collections
    import matplotlib.figure
    import matplotlib.patches
    import matplotlib.quiver  # noqa: F401
    from matplotlib import font_manager

    font_manager.get_font(font_manager.findfont(font_manager.FontProperties()))
    import PIL.PngImagePlugin  # noqa: F401  (savefig's PNG writer)


def save_figure(fig: Any, path: str | os.PathLike[str]) -> None:
    """Write ``fig`` as a PNG at ``path`` atomically, and close it (a pyplot figure)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    if "matplotlib.pyplot" in sys.modules:  # a pyplot figure: drop it from pyplot's registry
        sys.modules["matplotlib.pyplot"].close(fig)
    atomic_write(path, buf.getvalue())


#: A figure to draw: a function and its arguments; it writes its file (save_figure: atomically).
FigureJob = tuple[Callable[..., None], tuple[Any, ...]]


def _cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def draw_figures(jobs: Sequence[FigureJob]) -> None:
    """Draw each figure ``f(*args)``, several at once where the machine allows.

    matplotlib draws under the GIL, so threads would take turns: instead, on a POSIX machine
    with more than one core and no other thread running (a fork copies only the calling
    thread; with others alive it could copy a held lock), every figure but the first is drawn
    in a forked child while this process draws the first. The children inherit everything
    already imported and drawn once (the fonts), so a fork costs a few milliseconds. A child
    that fails is drawn again here, so that its error is raised with its own traceback; a
    figure's file is written atomically, so a failed child leaves none of it. Same figures,
    same bytes, forked or not (a test)."""
    jobs = list(jobs)
    forked: list[tuple[int, FigureJob]] = []
    if len(jobs) > 1 and hasattr(os, "fork") and _cores() > 1 and threading.active_count() == 1:
        for job in jobs[1:]:
            sys.stdout.flush()
            sys.stderr.flush()
            pid = os.fork()
            if pid == 0:  # the child: draw, and leave without running the parent's exit code
                code = 1
                try:
                    job[0](*job[1])
                    code = 0
                finally:
                    os._exit(code)
            forked.append((pid, job))
        jobs = jobs[:1]
    failed: list[FigureJob] = []
    try:
        for f, args in jobs:
            f(*args)
    finally:
        for pid, job in forked:
            _, status = os.waitpid(pid, 0)
            if os.waitstatus_to_exitcode(status) != 0:
                failed.append(job)
    for f, args in failed:
        f(*args)


def draw_grid(ax: Any, grid: Any) -> tuple[float, float, float, float]:
    """An occupancy grid (:class:`gtsom_nav.OccupancyGrid`) on ``ax`` in grey (black:
    occupied, white: free), in world coordinates, without ticks. Returns its extent (x_min,
    x_max, y_min, y_max), metres."""
    import numpy as np

    prob = np.asarray(grid.probability, dtype=float).reshape(grid.height, grid.width)
    extent = (
        grid.origin_x,
        grid.origin_x + grid.width * grid.resolution,
        grid.origin_y,
        grid.origin_y + grid.height * grid.resolution,
    )
    ax.imshow(
        1.0 - prob,
        origin="lower",
        extent=extent,
        cmap="gray",
        vmin=0,
        vmax=1,
        interpolation="nearest",
    )
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    return extent


def draw_walls(ax: Any, maze: Any, **kw: Any) -> None:
    """The walls of ``maze`` (a :class:`gtsom_nav.Maze`, one line collection) and its goal
    disc on ``ax``, framed to the maze's bounds, without ticks. ``kw``: line style (color,
    lw, alpha)."""
    from matplotlib.collections import LineCollection
    from matplotlib.patches import Circle

    style = {"color": "black", "lw": 1.5, **kw}
    segments = [[tuple(w.a), tuple(w.b)] for w in maze.walls]
    ax.add_collection(
        LineCollection(
            segments,
            colors=style.pop("color"),
            linewidths=style.pop("lw"),
            **style,
        )
    )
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
