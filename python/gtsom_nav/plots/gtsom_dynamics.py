"""The GTSOM's behaviour over a stream, from recorded measures (a
:class:`gtsom_nav.analysis.gtsom.Recording` per stream; nothing here runs a network):

- :func:`dynamics_figure`: one stream, four panels over the steps: units, quantization
  error on fresh samples, units per true cluster (stacked; the units on no cluster in grey),
  and groups (connected components), with the stream's phase changes as dashed lines.
- :func:`overview_figure`: every stream at once, a row each, the same four panels (no
  legends: the stream's own figure names its clusters).
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from gtsom_nav.analysis.gtsom import Recording
from gtsom_nav.plots.figures import pyplot, save_figure

__all__ = ["PANELS", "dynamics_figure", "overview_figure"]

#: The panels of every row, in order.
PANELS = ("units", "quantization error", "units per true cluster", "groups")

#: The ticks of the quantization-error axis (log scale).
QE_TICKS = (0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0)

#: The colour of the units that sit on no true cluster.
NONE_COLOUR = "#bbbbbb"


def steps_formatter() -> Any:
    """Tick labels of a step axis: 30k, 1.5M."""
    from matplotlib.ticker import FuncFormatter

    def label(x: float, _: Any) -> str:
        if abs(x) >= 1e6:
            return f"{x / 1e6:g}M"
        return f"{x / 1e3:g}k" if abs(x) >= 1e3 else f"{x:g}"

    return FuncFormatter(label)


def draw_row(
    axes: Sequence[Any],
    rec: Recording,
    phase_steps: Sequence[int] = (),
    *,
    legend: bool = True,
    fontsize: float = 8,
) -> None:
    """The four panels of :data:`PANELS` for ``rec`` on ``axes`` (four axes), with a dashed
    line at each step of ``phase_steps`` (where a new phase of the stream starts)."""
    plt = pyplot()
    from matplotlib.ticker import FixedLocator, FuncFormatter, MaxNLocator, NullFormatter

    steps = np.asarray(rec.step, dtype=float)
    ax_units, ax_qe, ax_clusters, ax_groups = axes
    ax_units.plot(steps, rec.n_units, color="black", lw=1.3)
    ax_units.set_ylabel("units", fontsize=fontsize)
    ax_qe.plot(steps, rec.qe, color="#1d3557", lw=1.3)
    ax_qe.set_ylabel("QE (input space, log)", fontsize=fontsize)
    qe = np.asarray(rec.qe, dtype=float)
    finite = qe[np.isfinite(qe)]
    if len(finite) and finite.min() > 0:
        # Log, on a common range: from ~1 (the first units) down to the noise floor.
        ax_qe.set_yscale("log")
        ax_qe.set_ylim(min(0.01, 0.8 * finite.min()), max(1.0, 1.25 * finite.max()))
        ax_qe.yaxis.set_major_locator(FixedLocator(QE_TICKS))
        ax_qe.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        ax_qe.yaxis.set_minor_formatter(NullFormatter())
    else:
        ax_qe.set_ylim(bottom=0)
    counts = np.asarray(rec.per_cluster, dtype=float).reshape(len(steps), -1)
    cmap = plt.get_cmap("tab10")
    colours = [cmap(i % 10) for i in range(len(rec.clusters))] + [NONE_COLOUR]
    names = [*rec.clusters, "none"]
    if len(steps):
        ax_clusters.stackplot(steps, counts.T, labels=names, colors=colours, lw=0)
    ax_clusters.set_ylabel("units per cluster", fontsize=fontsize)
    if legend:
        ax_clusters.legend(
            loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=fontsize - 1, frameon=False
        )
    ax_groups.step(steps, rec.n_groups, where="post", color="#2a9d4b", lw=1.3)
    ax_groups.set_ylabel("groups", fontsize=fontsize)
    for ax in axes:
        for s in phase_steps:
            ax.axvline(s, color="#555555", ls="--", lw=0.8)
        ax.xaxis.set_major_formatter(steps_formatter())
        ax.tick_params(labelsize=fontsize - 1)
        ax.grid(alpha=0.3)
        if len(steps):
            ax.set_xlim(0, steps[-1])
    for ax in (ax_units, ax_clusters, ax_groups):
        ax.set_ylim(bottom=0)
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))


def dynamics_figure(
    rec: Recording,
    path: str | os.PathLike[str],
    *,
    title: str,
    phase_steps: Sequence[int] = (),
) -> None:
    """One stream's figure (2 x 2 panels: :data:`PANELS`) as a PNG at ``path``."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(10.0, 6.4), dpi=100, sharex=True)
    flat = axes.ravel()
    draw_row(flat, rec, phase_steps)
    for ax, name in zip(flat, PANELS):
        ax.set_title(name, fontsize=9)
    flat[2].set_title("units per true cluster (grey: on none)", fontsize=9)
    for ax in axes[1]:
        ax.set_xlabel("step", fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    save_figure(fig, path)


def overview_figure(
    recordings: Mapping[str, Recording],
    path: str | os.PathLike[str],
    *,
    titles: Mapping[str, str] | None = None,
    phase_steps: Mapping[str, Sequence[int]] | None = None,
    title: str = "GTSOM on every stream",
) -> None:
    """Every stream's panels (:data:`PANELS`), a row per entry of ``recordings`` (labelled
    by ``titles``, default the keys), as a PNG at ``path``."""
    plt = pyplot()
    n = max(1, len(recordings))
    fig, axes = plt.subplots(n, 4, figsize=(15.0, 2.3 * n + 0.6), dpi=90, squeeze=False)
    for row, (name, rec) in zip(axes, recordings.items()):
        draw_row(row, rec, (phase_steps or {}).get(name, ()), legend=False, fontsize=7)
        row[0].annotate(
            (titles or {}).get(name, name),
            xy=(0, 0.5),
            xytext=(-0.42, 0.5),
            xycoords="axes fraction",
            textcoords="axes fraction",
            rotation=90,
            ha="center",
            va="center",
            fontsize=8,
            fontweight="bold",
        )
    for ax, name in zip(axes[0], PANELS):
        ax.set_title(name, fontsize=9)
    axes[0][2].set_title("units per true cluster (colours: clusters; grey: none)", fontsize=9)
    for ax in axes[-1]:
        ax.set_xlabel("step", fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 1.0 - 0.35 / fig.get_figheight()))
    save_figure(fig, path)
