"""The statistics of sweeps and reports, and the constants every summary shares.

A few lines of seeded numpy (:func:`interquartile_mean`, :func:`stratified_bootstrap_ci`,
:func:`bootstrap_band`), after Agarwal et al., "Deep RL at the edge of the statistical
precipice" (NeurIPS 2021) and its rliable library.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

# Re-exported: they were defined here before analysis.constants.
from gtsom_nav.analysis.constants import (
    BOOTSTRAP_REPS,
    BOOTSTRAP_SEED,
    CONFIDENCE,
    CURVE_PERIOD,
    EVAL_AVERAGE_LAST,
    SUCCESS_WINDOW,
)

__all__ = [
    "BOOTSTRAP_REPS",
    "BOOTSTRAP_SEED",
    "CONFIDENCE",
    "CURVE_PERIOD",
    "EVAL_AVERAGE_LAST",
    "SUCCESS_WINDOW",
    "bootstrap_band",
    "censored",
    "interquartile_mean",
    "median",
    "median_with_ci",
    "moving_average",
    "stratified_bootstrap_ci",
]


def interquartile_mean(values: Any, axis: int = -1) -> Any:
    """The interquartile mean: the mean of what remains after cutting ``floor(n/4)`` of the
    sorted values from each end (``scipy.stats.trim_mean(x, 0.25)``, rliable's IQM), along
    ``axis``."""
    x = np.sort(np.asarray(values, dtype=float), axis=axis)
    n = x.shape[axis]
    if n == 0:
        raise ValueError("interquartile_mean of no values")
    cut = int(0.25 * n)
    return np.mean(np.take(x, np.arange(cut, n - cut), axis=axis), axis=axis)


def median(x: Any, axis: int = -1) -> Any:
    """The median along ``axis`` (a statistic for :func:`stratified_bootstrap_ci`)."""
    return np.median(x, axis=axis)


def censored(values: Sequence[float | None], never: float) -> list[float]:
    """``values`` with None (it never happened: no goal within the budget) counted as ``never``
    (the budget + 1), so that a median over seeds ranks a seed that never got there last."""
    return [never if v is None else float(v) for v in values]


def median_with_ci(strata: Sequence[Sequence[float]]) -> tuple[float, float, float]:
    """The median of every value of ``strata`` pooled, and its 95% stratified percentile
    bootstrap interval (:func:`stratified_bootstrap_ci`): (median, low, high). The first-goal
    summaries of the sweeps, the suite and the studies (with :func:`censored`)."""
    low, high = stratified_bootstrap_ci(strata, median)
    return float(np.median(np.concatenate([np.asarray(s, dtype=float) for s in strata]))), low, high


def stratified_bootstrap_ci(
    strata: Sequence[Sequence[float]],
    statistic: Callable[..., Any] = interquartile_mean,
    *,
    reps: int = BOOTSTRAP_REPS,
    confidence: float = CONFIDENCE,
    seed: int = BOOTSTRAP_SEED,
) -> tuple[float, float]:
    """A percentile bootstrap interval of ``statistic`` over the pooled strata, resampling
    with replacement within each stratum (runs within a task, as rliable does), so that every
    resample keeps each stratum's size. ``statistic(x, axis=-1)`` reduces the last axis.

    Deterministic: the resamples come from ``numpy.random.default_rng(seed)``.
    """
    if not strata or any(len(s) == 0 for s in strata):
        raise ValueError("stratified_bootstrap_ci needs at least one value in every stratum")
    if not 0 < confidence < 1:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}")
    rng = np.random.default_rng(seed)
    samples = []
    for stratum in strata:
        s = np.asarray(stratum, dtype=float)
        samples.append(s[rng.integers(0, len(s), size=(reps, len(s)))])
    stats = statistic(np.concatenate(samples, axis=1), axis=-1)
    tail = 100 * (1 - confidence) / 2
    low, high = np.percentile(stats, [tail, 100 - tail])
    return float(low), float(high)


def bootstrap_band(
    curves: Any,
    *,
    reps: int = BOOTSTRAP_REPS,
    confidence: float = CONFIDENCE,
    seed: int = BOOTSTRAP_SEED,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The mean curve over runs (rows of ``curves``, one per seed) and a pointwise percentile
    bootstrap band: seeds resampled with replacement, the same resample for every episode.
    Returns (mean, low, high)."""
    c = np.asarray(curves, dtype=float)
    if c.ndim != 2 or c.shape[0] == 0:
        raise ValueError(f"bootstrap_band needs a (runs, episodes) array, got shape {c.shape}")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, c.shape[0], size=(reps, c.shape[0]))
    means = c[idx].mean(axis=1)  # (reps, episodes)
    tail = 100 * (1 - confidence) / 2
    low, high = np.percentile(means, [tail, 100 - tail], axis=0)
    return c.mean(axis=0), low, high


def moving_average(values: Sequence[float] | np.ndarray, period: int = CURVE_PERIOD) -> np.ndarray:
    """Trailing moving average; the first period-1 points average what exists so far."""
    v = np.asarray(values, dtype=float)
    if period < 1:
        raise ValueError(f"period must be >= 1, got {period}")
    c = np.cumsum(np.r_[0.0, v])
    n = np.arange(1, len(v) + 1)
    lo = np.maximum(0, n - period)
    return (c[n] - c[lo]) / (n - lo)
