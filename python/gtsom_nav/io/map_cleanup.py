"""Cleaning a real building's map before it becomes a maze: numpy only, on the bool
image of the navigable pixels (rows top to bottom), as :func:`~gtsom_nav.io.ros_map.
maze_from_ros_map` uses it.

A map built from real laser scans has thin spikes of free space: where a ray went through a
glass door or a window, the grid marks one pixel-wide line of free cells beyond the wall, out
into space nobody saw (unknown), or into free "rooms" that exist only because of rays through
glass. Two steps handle them:

:func:`open_free`
    a morphological opening of the navigable pixels with a disc of ``radius`` pixels (erosion,
    then dilation, by the same disc): a pixel stays navigable only when some disc of that
    radius fits inside the navigable pixels and covers it. With the robot's radius this keeps
    every place the robot's body can be, and closes the spikes it could never enter (a spike
    narrower than the disc's diameter vanishes whole). Cost: one pass over the image per pixel
    of the disc (9 for a radius of 1.5 pixels, ~0.03 s on a 1000 x 1000 map).
:func:`reachable`
    the connected components (4-connected: two pixels touching at a corner leave no way
    through for a disc) of the navigable pixels that hold a seed (the starts): islands left
    by the opening, and free space behind walls, are dropped, so the maze has no walls the
    robot can never see. Runs of pixels per row joined by a union-find: ~0.1 s at 10^5 runs.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

__all__ = ["disc_offsets", "open_free", "reachable"]


def disc_offsets(radius: float) -> list[tuple[int, int]]:
    """The (row, column) offsets of a disc of ``radius`` pixels: every (dr, dc) with
    dr² + dc² <= radius²; ``[(0, 0)]`` for a radius below 1."""
    k = int(np.floor(radius))
    r2 = radius * radius + 1e-9
    return [
        (dr, dc) for dr in range(-k, k + 1) for dc in range(-k, k + 1) if dr * dr + dc * dc <= r2
    ]


def _shifted(a: np.ndarray, dr: int, dc: int, fill: bool) -> np.ndarray:
    """``out[r, c] = a[r + dr, c + dc]``, ``fill`` outside the image."""
    h, w = a.shape
    out = np.full_like(a, fill)
    src_r = slice(max(dr, 0), h + min(dr, 0))
    dst_r = slice(max(-dr, 0), h + min(-dr, 0))
    src_c = slice(max(dc, 0), w + min(dc, 0))
    dst_c = slice(max(-dc, 0), w + min(-dc, 0))
    out[dst_r, dst_c] = a[src_r, src_c]
    return out


def open_free(navigable: np.ndarray, radius: float) -> np.ndarray:
    """The morphological opening of the bool image ``navigable`` by a disc of ``radius``
    pixels (module docstring). Outside the image counts as not navigable."""
    offsets = disc_offsets(radius)
    if offsets == [(0, 0)]:
        return navigable.copy()
    eroded = np.ones_like(navigable)
    for dr, dc in offsets:
        eroded &= _shifted(navigable, dr, dc, False)
    opened = np.zeros_like(navigable)
    for dr, dc in offsets:
        opened |= _shifted(eroded, -dr, -dc, False)
    return opened


def reachable(navigable: np.ndarray, seeds: Sequence[tuple[int, int]]) -> np.ndarray:
    """The pixels of ``navigable`` 4-connected to one of ``seeds`` ((row, column) pairs);
    seeds outside the image or on a pixel that is not navigable reach nothing."""
    h, w = navigable.shape
    padded = np.zeros((h, w + 2), dtype=np.int8)
    padded[:, 1:-1] = navigable
    edges = np.diff(padded, axis=1)
    run_row, run_start = np.nonzero(edges == 1)  # row-major: rows ascending, then columns
    _, run_end = np.nonzero(edges == -1)  # exclusive; paired with the starts, row by row
    n = len(run_row)
    out = np.zeros_like(navigable)
    if n == 0:
        return out
    first = np.searchsorted(run_row, np.arange(h + 1))  # runs of row r: first[r]..first[r+1]
    # Pairs of overlapping runs in consecutive rows: for run j in row r + 1, the runs of row
    # r with start < end_j and end > start_j, a contiguous range of that row's runs.
    lo_all = np.empty(n, dtype=np.int64)
    hi_all = np.empty(n, dtype=np.int64)
    for r in range(1, h):
        a0, a1, b0, b1 = first[r - 1], first[r], first[r], first[r + 1]
        if a0 == a1 or b0 == b1:
            lo_all[b0:b1] = hi_all[b0:b1] = 0
            continue
        lo_all[b0:b1] = a0 + np.searchsorted(run_end[a0:a1], run_start[b0:b1], side="right")
        hi_all[b0:b1] = a0 + np.searchsorted(run_start[a0:a1], run_end[b0:b1], side="left")
    lo_all[first[0] : first[1]] = hi_all[first[0] : first[1]] = 0
    parent = list(range(n))

    def find(i: int) -> int:
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for j, lo, hi in zip(range(n), lo_all.tolist(), hi_all.tolist()):
        for i in range(lo, hi):
            ri, rj = find(i), find(j)
            if ri != rj:
                parent[max(ri, rj)] = min(ri, rj)
    roots = set()
    for row, col in seeds:
        if not (0 <= row < h and 0 <= col < w) or not navigable[row, col]:
            continue
        a0, a1 = first[row], first[row + 1]
        k = a0 + int(np.searchsorted(run_start[a0:a1], col, side="right")) - 1
        roots.add(find(k))
    if not roots:
        return out
    keep = np.array([find(i) in roots for i in range(n)], dtype=bool)
    for row, c0, c1 in zip(
        run_row[keep].tolist(), run_start[keep].tolist(), run_end[keep].tolist()
    ):
        out[row, c0:c1] = True
    return out
