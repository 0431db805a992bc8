"""The input streams the GTSOM is judged on (and the reference GWR with it), in [0, 1]^dim.

Each generator takes an explicit seed and yields one input at a time, with the index of the
true cluster it came from, so that units per true cluster can be counted.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np


def prototypes(n: int, dim: int = 16, *, seed: int) -> np.ndarray:
    """``n`` prototypes uniform in [0, 1]^dim."""
    return np.random.default_rng(seed).random((n, dim))


def dwell(
    protos: np.ndarray, steps: int, *, dwell_steps: int = 50, sigma: float = 0.01, seed: int
) -> Iterator[tuple[np.ndarray, int]]:
    """Stay ``dwell_steps`` on one prototype (Gaussian noise ``sigma``), then jump to a random
    one (possibly the same); ``dwell_steps = 1`` switches every step."""
    rng = np.random.default_rng(seed)
    k = int(rng.integers(len(protos)))
    for i in range(steps):
        if i % dwell_steps == 0:
            k = int(rng.integers(len(protos)))
        x = protos[k] + rng.normal(0.0, sigma, protos.shape[1])
        yield np.clip(x, 0.0, 1.0), k


def fresh_samples(
    protos: np.ndarray, n_per: int = 20, *, sigma: float = 0.01, seed: int
) -> np.ndarray:
    """Samples of every prototype, for the quantization error."""
    rng = np.random.default_rng(seed)
    x = np.repeat(protos, n_per, axis=0) + rng.normal(
        0.0, sigma, (len(protos) * n_per, protos.shape[1])
    )
    return np.clip(x, 0.0, 1.0)


def blobs(
    n_blobs: int,
    samples: int,
    dim: int = 16,
    *,
    sigma: float = 0.01,
    separation: float = 0.5,
    seed: int,
) -> tuple[np.ndarray, np.ndarray]:
    """``samples`` points of ``n_blobs`` Gaussian blobs in random order, and their labels.
    Centres uniform in [0.1, 0.9]^dim, redrawn until every pair is ``separation`` apart."""
    rng = np.random.default_rng(seed)
    while True:
        centres = 0.1 + 0.8 * rng.random((n_blobs, dim))
        gaps = np.sqrt(((centres[:, None] - centres[None]) ** 2).sum(2))
        if gaps[np.triu_indices(n_blobs, 1)].min() >= separation:
            break
    labels = rng.integers(n_blobs, size=samples)
    x = centres[labels] + rng.normal(0.0, sigma, (samples, dim))
    return np.clip(x, 0.0, 1.0), labels


def half_moons(
    samples: int, dim: int = 16, *, noise: float = 0.02, seed: int
) -> tuple[np.ndarray, np.ndarray]:
    """Two interleaved half-moons (scikit-learn's shape: unit-radius arcs, the second shifted
    by (1, -0.5)) scaled as one into [0.1, 0.9], random order, and the labels. The two
    coordinates are repeated across the ``dim`` inputs (u, v, u, v, ...), each with its own
    Gaussian noise ``noise``: like the other streams, every input carries the signal, so the
    network's absolute granularity (a_T) meets the shape at the scale of the other streams."""
    rng = np.random.default_rng(seed)
    labels = rng.integers(2, size=samples)
    t = rng.random(samples) * np.pi
    u = np.where(labels == 0, np.cos(t), 1.0 - np.cos(t))
    v = np.where(labels == 0, np.sin(t), 0.5 - np.sin(t))
    scale = 0.8 / 3.0  # u spans [-1, 2]
    uv = np.stack([0.1 + (u + 1.0) * scale, 0.5 + (v - 0.25) * scale], axis=1)
    x = np.tile(uv, (1, dim // 2 + 1))[:, :dim] + rng.normal(0.0, noise, (samples, dim))
    return np.clip(x, 0.0, 1.0), labels
