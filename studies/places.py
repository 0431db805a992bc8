"""How many GTSOM units, and states, one place holds: the measure behind the suite's state
counts (docs/results.md, "The maze suite, change and transfer").

A place is a fixed (x, y, heading) cell of the estimated pose, the cells the `grid` preset's
states are (docs/design.md §4). Over a recorded trace (``Agent.trace()``), each visited cell
counts the distinct winners and the distinct states seen in it. A network whose units were
situations (corridor, junction, wall ahead) would have about one winner per place; one whose
units split the scans of one place (position within the cell, heading within the bin) has
several, and its unit-times-place states outnumber the grid's by that factor.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np


def place_cells(
    x: Any, y: Any, theta: Any, *, cell_size: float = 0.40, heading_bins: int = 4
) -> np.ndarray:
    """Per observation, its (i, j, heading bin) cell as one int64 row: cells of ``cell_size``
    metres from the origin, bin k centred on heading k * 2 pi / heading_bins (the grid
    preset's cells, StateSpaceParams with origin 0)."""
    if not (math.isfinite(cell_size) and cell_size > 0.0):
        raise ValueError(f"cell_size must be finite and > 0 (metres), got {cell_size!r}")
    if isinstance(heading_bins, bool) or not isinstance(heading_bins, int) or heading_bins < 1:
        raise ValueError(f"heading_bins must be an int >= 1, got {heading_bins!r}")
    xs, ys, ts = (np.asarray(v, dtype=float) for v in (x, y, theta))
    if not (xs.shape == ys.shape == ts.shape) or xs.ndim != 1:
        raise ValueError(
            f"x, y and theta must be 1-D and of one length, got shapes "
            f"{xs.shape}, {ys.shape}, {ts.shape}"
        )
    if not (np.isfinite(xs).all() and np.isfinite(ys).all() and np.isfinite(ts).all()):
        raise ValueError("x, y and theta must be finite")
    width = 2.0 * math.pi / heading_bins
    bins = np.floor(np.mod(ts + 0.5 * width, 2.0 * math.pi) / width).astype(np.int64)
    bins = np.minimum(bins, heading_bins - 1)  # mod can round up to exactly 2 pi
    i = np.floor(xs / cell_size).astype(np.int64)
    j = np.floor(ys / cell_size).astype(np.int64)
    return np.stack([i, j, bins], axis=1)


def place_aliasing(
    trace: dict[str, Any], *, cell_size: float = 0.40, heading_bins: int = 4
) -> dict[str, float]:
    """Distinct winners and distinct states per visited place, over the rows of a trace
    (``Agent.trace()``: its ``est_x``, ``est_y``, ``est_theta``, ``winner`` and ``state``
    columns). Returns the number of places, the mean and median winners per place, and the
    mean states per place."""
    missing = [k for k in ("est_x", "est_y", "est_theta", "winner", "state") if k not in trace]
    if missing:
        raise ValueError(f"trace: missing column(s) {', '.join(missing)}")
    cells = place_cells(
        trace["est_x"],
        trace["est_y"],
        trace["est_theta"],
        cell_size=cell_size,
        heading_bins=heading_bins,
    )
    winners = np.asarray(trace["winner"], dtype=np.int64)
    states = np.asarray(trace["state"], dtype=np.int64)
    if winners.shape != (len(cells),) or states.shape != (len(cells),):
        raise ValueError("trace: winner and state must have one value per row")
    if len(cells) == 0:
        raise ValueError("trace: no rows")
    _, place = np.unique(cells, axis=0, return_inverse=True)
    place = place.reshape(-1)

    def distinct_per_place(values: np.ndarray) -> np.ndarray:
        pairs = np.unique(np.stack([place, values], axis=1), axis=0)
        return np.bincount(pairs[:, 0])

    per_place = distinct_per_place(winners)
    return {
        "places": float(len(per_place)),
        "winners_mean": float(per_place.mean()),
        "winners_median": float(np.median(per_place)),
        "states_mean": float(distinct_per_place(states).mean()),
    }
