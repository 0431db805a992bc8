"""What a GTSOM network learnt, as plain values: its groups, its quantization error, how its
units sit on the true clusters of a stream, and a recorder of those measures while a stream
runs through it.

A network is any object with the interface of :class:`gtsom_nav.Gtsom` (``weights``,
``input_dim``, ``n_units``, ``ids``, ``groups()``, ``group_labels()``, ``step_many()``,
``steps``). Its input space is the first ``input_dim`` columns of ``weights`` (the x of
z = [x, y]; the rest is the temporal memory's y, docs/design.md §2).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

__all__ = [
    "CLUSTER_RADIUS",
    "NONE_CLUSTER",
    "RECORD_CHUNK",
    "Recording",
    "group_of_units",
    "input_weights",
    "quantization_error",
    "record",
    "units_near",
    "units_per_cluster",
]

#: A unit farther than this (input space) from every reference point of the true clusters
#: belongs to none of them. Samples of a prototype with noise 0.01 in 16 inputs sit ~0.04
#: from it; random prototypes in [0, 1]^16 are ~1.6 apart.
CLUSTER_RADIUS = 0.15

#: The name of the units that belong to no true cluster.
NONE_CLUSTER = "none"

#: Steps per step_many call of :func:`record` at most (a record after each chunk).
RECORD_CHUNK = 1000


def group_of_units(gtsom: Any) -> dict[int, int]:
    """Each unit's group (0-based) by unit id, of a :class:`gtsom_nav.Gtsom`."""
    return dict(zip(gtsom.ids.tolist(), gtsom.group_labels().tolist()))


def input_weights(net: Any) -> np.ndarray:
    """The units' weights in input space: (n_units, input_dim), in ``ids`` order."""
    return np.asarray(net.weights, dtype=float)[:, : net.input_dim]


def distances(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Euclidean distances between the rows of ``a`` (n, d) and of ``b`` (m, d): (n, m)."""
    return np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(axis=2))


def quantization_error(net: Any, samples: np.ndarray) -> float:
    """The mean input-space distance of the rows of ``samples`` (n, input_dim) to their
    nearest unit; NaN for a network without units or no samples."""
    w = input_weights(net)
    x = np.asarray(samples, dtype=float).reshape(-1, w.shape[1])
    if len(w) == 0 or len(x) == 0:
        return math.nan
    return float(distances(x, w).min(axis=1).mean())


def units_near(net: Any, points: np.ndarray, radius: float = CLUSTER_RADIUS) -> int:
    """How many units lie within ``radius`` (strictly) of at least one row of ``points``,
    in input space."""
    w = input_weights(net)
    p = np.asarray(points, dtype=float).reshape(-1, w.shape[1])
    if len(w) == 0 or len(p) == 0:
        return 0
    return int((distances(w, p).min(axis=1) < radius).sum())


def units_per_cluster(
    net: Any,
    points: np.ndarray,
    labels: Sequence[int] | np.ndarray | None = None,
    *,
    n_clusters: int | None = None,
    radius: float = CLUSTER_RADIUS,
) -> tuple[list[int], int]:
    """How many units sit on each true cluster, and on none.

    Each unit's input part goes to the cluster of its nearest reference point (``points``
    (P, input_dim); ``labels`` (P,) the cluster of each, default: point i is cluster i), or
    to none when that point is ``radius`` or farther. Returns (counts per cluster, of length
    ``n_clusters``, default ``max(labels) + 1``; the number of units on none)."""
    w = input_weights(net)
    p = np.asarray(points, dtype=float).reshape(-1, w.shape[1])
    lab = np.arange(len(p)) if labels is None else np.asarray(labels, dtype=np.int64)
    if len(lab) != len(p):
        raise ValueError(f"{len(p)} points but {len(lab)} labels")
    n = int(lab.max()) + 1 if n_clusters is None else n_clusters
    if len(w) == 0:
        return [0] * n, 0
    if len(p) == 0:
        return [0] * n, len(w)
    d = distances(w, p)
    nearest = d.argmin(axis=1)
    close = d[np.arange(len(w)), nearest] < radius
    counts = np.bincount(lab[nearest[close]], minlength=n)
    if len(counts) > n:
        raise ValueError(f"a label is >= n_clusters = {n}")
    return counts.tolist(), int((~close).sum())


@dataclass
class Recording:
    """The measures of a network over a stream, one entry per record (after each chunk):
    ``step`` (the network's step count), ``n_units``, ``qe`` (on the fresh samples),
    ``n_groups``, and ``per_cluster`` (units on each of ``clusters``, then on none)."""

    clusters: list[str]
    step: list[int] = field(default_factory=list)
    n_units: list[int] = field(default_factory=list)
    qe: list[float] = field(default_factory=list)
    n_groups: list[int] = field(default_factory=list)
    per_cluster: list[list[int]] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.step)

    def extend(self, other: Recording) -> Recording:
        """Append ``other``'s records (the same clusters) to this one; returns self."""
        if other.clusters != self.clusters:
            raise ValueError(f"clusters differ: {self.clusters} and {other.clusters}")
        self.step += other.step
        self.n_units += other.n_units
        self.qe += other.qe
        self.n_groups += other.n_groups
        self.per_cluster += other.per_cluster
        return self

    def columns(self) -> list[str]:
        """The CSV columns of :meth:`rows`: step, n_units, qe, n_groups, then
        ``units_<cluster>`` for each cluster and ``units_none``."""
        names = [*self.clusters, NONE_CLUSTER]
        return ["step", "n_units", "qe", "n_groups", *(f"units_{c}" for c in names)]

    def rows(self) -> list[dict[str, Any]]:
        """One dict per record, keyed by :meth:`columns`; the QE written exactly (repr)."""
        cols = self.columns()[4:]
        return [
            {
                "step": s,
                "n_units": u,
                "qe": repr(float(q)),
                "n_groups": g,
                **dict(zip(cols, counts)),
            }
            for s, u, q, g, counts in zip(
                self.step, self.n_units, self.qe, self.n_groups, self.per_cluster
            )
        ]

    def last(self) -> dict[str, Any]:
        """The last record as a dict (step, n_units, qe, n_groups, per_cluster by name)."""
        if not self.step:
            raise ValueError("an empty recording")
        return {
            "step": self.step[-1],
            "n_units": self.n_units[-1],
            "qe": self.qe[-1],
            "n_groups": self.n_groups[-1],
            "per_cluster": dict(zip([*self.clusters, NONE_CLUSTER], self.per_cluster[-1])),
        }


def record(
    net: Any,
    X: np.ndarray,
    *,
    fresh: np.ndarray,
    points: np.ndarray,
    point_labels: Sequence[int] | np.ndarray | None = None,
    clusters: Sequence[str] | None = None,
    chunk: int = RECORD_CHUNK,
    radius: float = CLUSTER_RADIUS,
) -> Recording:
    """Run the rows of ``X`` (T, input_dim) through ``net`` with ``step_many``, ``chunk``
    rows at a time (the last chunk may be shorter), and record after each chunk: the step
    count, the units, the quantization error on ``fresh``, the groups and the units per true
    cluster (:func:`units_per_cluster` with ``points``, ``point_labels``, ``radius``).

    ``clusters`` names the clusters (default ``c0``, ``c1``, ...). Call it again on the same
    network for the next phase of a stream and :meth:`Recording.extend` the first."""
    if chunk < 1:
        raise ValueError(f"chunk must be >= 1, got {chunk}")
    labels = None if point_labels is None else np.asarray(point_labels, dtype=np.int64)
    n = (len(points) if labels is None else int(labels.max()) + 1) if clusters is None else None
    names = list(clusters) if clusters is not None else [f"c{i}" for i in range(n or 0)]
    rec = Recording(names)
    x = np.asarray(X, dtype=float)
    for start in range(0, len(x), chunk):
        net.step_many(x[start : start + chunk])
        counts, none = units_per_cluster(net, points, labels, n_clusters=len(names), radius=radius)
        rec.step.append(int(net.steps))
        rec.n_units.append(int(net.n_units))
        rec.qe.append(quantization_error(net, fresh))
        rec.n_groups.append(len(net.groups()))
        rec.per_cluster.append([*counts, none])
    return rec
