"""The input streams the GTSOM is judged on (and the reference GWR of tools/reference/gwr.py
with it), in [0, 1]^dim, as whole arrays: ``X`` (T, dim) and the index of the true cluster
each row came from, ``labels`` (T,), so that a network can take them with
``Gtsom.step_many(X)`` and units per true cluster can be counted.

Every function takes an explicit seed; the same arguments give the same arrays bit for bit.

The primitives (:func:`prototypes`, :func:`dwell`, :func:`fresh_samples`, :func:`blobs`,
:func:`half_moons`) build one stream each; :func:`scenario` composes them into the named
streams of ``gtsom-nav demo`` (:data:`SCENARIOS`): each a list of phases (a stream, and the
fresh samples its quantization error is measured on) and the true clusters.

Pure numpy: imports nothing of gtsom_nav.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from gtsom_nav.analysis.constants import STREAMS

__all__ = [
    "DIM",
    "LENGTHS",
    "SCENARIOS",
    "STREAMS",
    "Phase",
    "Scenario",
    "arc_points",
    "blobs",
    "centres_of_blobs",
    "derive_seed",
    "dwell",
    "fresh_samples",
    "half_moons",
    "phase_ends",
    "phase_lengths",
    "prototypes",
    "scenario",
    "scenarios_of",
]

#: The input dimension of every stream here (the robot's 16 range readings).
DIM = 16


def prototypes(n: int, dim: int = DIM, *, seed: int) -> np.ndarray:
    """``n`` prototypes uniform in [0, 1]^dim, shape (n, dim)."""
    return np.random.default_rng(seed).random((n, dim))


def dwell(
    protos: np.ndarray, steps: int, *, dwell_steps: int = 50, sigma: float = 0.01, seed: int
) -> tuple[np.ndarray, np.ndarray]:
    """Stay ``dwell_steps`` on one prototype (Gaussian noise ``sigma``), then jump to a random
    one (possibly the same); ``dwell_steps = 1`` switches every step. Returns ``X``
    (steps, dim) clipped to [0, 1] and the prototype index of each row (steps,)."""
    if dwell_steps < 1:
        raise ValueError(f"dwell_steps must be >= 1, got {dwell_steps}")
    rng = np.random.default_rng(seed)
    n_dwells = -(-steps // dwell_steps)  # ceil
    labels = np.repeat(rng.integers(len(protos), size=n_dwells), dwell_steps)[:steps]
    x = protos[labels] + rng.normal(0.0, sigma, (steps, protos.shape[1]))
    return np.clip(x, 0.0, 1.0), labels


def fresh_samples(
    protos: np.ndarray, n_per: int = 20, *, sigma: float = 0.01, seed: int
) -> np.ndarray:
    """``n_per`` samples of every prototype (prototype by prototype), for the quantization
    error: shape (len(protos) * n_per, dim), clipped to [0, 1]."""
    rng = np.random.default_rng(seed)
    x = np.repeat(protos, n_per, axis=0) + rng.normal(
        0.0, sigma, (len(protos) * n_per, protos.shape[1])
    )
    return np.clip(x, 0.0, 1.0)


def blob_centres(
    n_blobs: int, dim: int = DIM, *, separation: float = 0.5, rng: np.random.Generator
) -> np.ndarray:
    """Centres uniform in [0.1, 0.9]^dim, redrawn until every pair is ``separation`` apart."""
    while True:
        centres = 0.1 + 0.8 * rng.random((n_blobs, dim))
        gaps = np.sqrt(((centres[:, None] - centres[None]) ** 2).sum(2))
        if n_blobs < 2 or gaps[np.triu_indices(n_blobs, 1)].min() >= separation:
            return centres


def blobs(
    n_blobs: int,
    samples: int,
    dim: int = DIM,
    *,
    sigma: float = 0.01,
    separation: float = 0.5,
    seed: int,
) -> tuple[np.ndarray, np.ndarray]:
    """``samples`` points of ``n_blobs`` Gaussian blobs in random order, and their labels.
    Centres uniform in [0.1, 0.9]^dim, redrawn until every pair is ``separation`` apart
    (:func:`blob_centres`: the same seed gives the same centres)."""
    rng = np.random.default_rng(seed)
    centres = blob_centres(n_blobs, dim, separation=separation, rng=rng)
    labels = rng.integers(n_blobs, size=samples)
    x = centres[labels] + rng.normal(0.0, sigma, (samples, dim))
    return np.clip(x, 0.0, 1.0), labels


def centres_of_blobs(
    n_blobs: int, dim: int = DIM, *, separation: float = 0.5, seed: int
) -> np.ndarray:
    """The centres :func:`blobs` draws for the same ``n_blobs``, ``dim``, ``separation`` and
    ``seed``."""
    return blob_centres(n_blobs, dim, separation=separation, rng=np.random.default_rng(seed))


def moon_coordinates(labels: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The (u, v) of the half-moons at arc parameter ``t`` in [0, pi], scaled into
    [0.1, 0.9]: (len, 2)."""
    u = np.where(labels == 0, np.cos(t), 1.0 - np.cos(t))
    v = np.where(labels == 0, np.sin(t), 0.5 - np.sin(t))
    scale = 0.8 / 3.0  # u spans [-1, 2]
    return np.stack([0.1 + (u + 1.0) * scale, 0.5 + (v - 0.25) * scale], axis=1)


def spread(uv: np.ndarray, dim: int) -> np.ndarray:
    """(u, v) repeated across ``dim`` inputs: u, v, u, v, ..."""
    return np.tile(uv, (1, dim // 2 + 1))[:, :dim]


def half_moons(
    samples: int, dim: int = DIM, *, noise: float = 0.02, seed: int
) -> tuple[np.ndarray, np.ndarray]:
    """Two interleaved half-moons (scikit-learn's shape: unit-radius arcs, the second shifted
    by (1, -0.5)) scaled as one into [0.1, 0.9], random order, and the labels. The two
    coordinates are repeated across the ``dim`` inputs (u, v, u, v, ...), each with its own
    Gaussian noise ``noise``: like the other streams, every input carries the signal, so the
    network's absolute granularity (a_T) meets the shape at the scale of the other streams."""
    rng = np.random.default_rng(seed)
    labels = rng.integers(2, size=samples)
    t = rng.random(samples) * np.pi
    x = spread(moon_coordinates(labels, t), dim) + rng.normal(0.0, noise, (samples, dim))
    return np.clip(x, 0.0, 1.0), labels


def arc_points(per_moon: int = 200, dim: int = DIM) -> tuple[np.ndarray, np.ndarray]:
    """Noise-free points evenly along each half-moon (as :func:`half_moons` places them), and
    their moon: the true clusters of the half-moon stream, for units per cluster."""
    t = np.tile(np.linspace(0.0, np.pi, per_moon), 2)
    labels = np.repeat(np.arange(2), per_moon)
    return spread(moon_coordinates(labels, t), dim), labels


def derive_seed(seed: int, *keys: int) -> int:
    """A seed for one part of a scenario: ``seed`` and the part's ``keys`` through numpy's
    SeedSequence (different keys give independent streams; no offset arithmetic that makes
    seed 100's prototypes seed 0's noise)."""
    return int(np.random.SeedSequence([seed, *keys]).generate_state(1, np.uint64)[0])


@dataclass
class Phase:
    """One stretch of a scenario: the inputs, their true clusters (indices into the
    scenario's ``clusters``), and the fresh samples the quantization error is measured on
    while it runs (the clusters present in it)."""

    name: str
    X: np.ndarray
    labels: np.ndarray
    fresh: np.ndarray


@dataclass
class Scenario:
    """A named stream of phases fed to one network. ``points`` (P, dim) and
    ``point_labels`` (P,) are the true clusters' reference points (the prototypes, the blob
    centres, points along the moons); ``clusters`` their names."""

    name: str
    description: str
    phases: list[Phase]
    points: np.ndarray
    point_labels: np.ndarray
    clusters: list[str]

    @property
    def steps(self) -> int:
        return sum(len(p.X) for p in self.phases)


#: Every scenario, in the order the demo runs them.
SCENARIOS: tuple[str, ...] = tuple(s for group in STREAMS.values() for s in group)

#: Each scenario's phase lengths at scale 1 (the lengths the GTSOM is judged at).
LENGTHS: dict[str, tuple[int, ...]] = {
    "dwell": (30_000,),
    "settle": (30_000, 200_000),
    "forget_drop": (30_000, 200_000),
    "forget_swap": (50_000, 100_000),
    "switch": (500_000,),
    "blobs": (40_000,),
    "moons": (40_000,),
}

# Keys of derive_seed: one per part, fixed (so adding a scenario changes no other).
_PROTOS, _DWELL, _MORE, _FRESH, _SET_A, _SET_B, _STREAM_A, _STREAM_B = range(8)
_DROPPED, _SWITCH, _BLOBS, _MOONS, _FRESH_B = range(8, 13)


def scenarios_of(stream: str) -> tuple[str, ...]:
    """The scenarios ``gtsom-nav demo --stream`` runs for ``stream`` (``all``: every one)."""
    if stream == "all":
        return SCENARIOS
    if stream not in STREAMS:
        raise ValueError(f"unknown stream {stream!r}; expected one of {', '.join(STREAMS)}, all")
    return STREAMS[stream]


def phase_lengths(name: str, *, scale: float = 1.0, steps: int | None = None) -> list[int]:
    """The phase lengths of scenario ``name``: the judged lengths times ``scale``, or
    resized so that they add up to ``steps``; every phase keeps at least one step."""
    base = LENGTHS[name]
    factor = steps / sum(base) if steps is not None else scale
    if factor <= 0:
        raise ValueError(f"the scale must be > 0, got {factor}")
    return [max(1, round(n * factor)) for n in base]


def scenario(name: str, *, seed: int, scale: float = 1.0, steps: int | None = None) -> Scenario:
    """Scenario ``name`` (one of :data:`SCENARIOS`) for ``seed``, its phases
    :func:`phase_lengths` long:

    - ``dwell``: 5 prototypes, 50 steps on one (noise 0.01), then a jump.
    - ``settle``: the dwell stream (the same first phase), continued.
    - ``forget_drop``: the dwell stream, then only the first 4 prototypes.
    - ``forget_swap``: a set A of 4 prototypes, then a disjoint set B of 4.
    - ``switch``: 5 prototypes, a switch every step.
    - ``blobs``: 5 Gaussian blobs (noise 0.01, centres 0.5 apart), random order.
    - ``moons``: two interleaved half-moons (noise 0.02), random order.
    """
    if name not in LENGTHS:
        raise ValueError(f"unknown scenario {name!r}; expected one of {', '.join(SCENARIOS)}")
    n = phase_lengths(name, scale=scale, steps=steps)
    protos = prototypes(5, DIM, seed=derive_seed(seed, _PROTOS))
    fresh = fresh_samples(protos, seed=derive_seed(seed, _FRESH))
    names5 = [f"p{i}" for i in range(5)]
    labels5 = np.arange(5)
    if name in ("dwell", "settle", "forget_drop"):
        x, k = dwell(protos, n[0], seed=derive_seed(seed, _DWELL))
        first = Phase("5 prototypes", x, k, fresh)
        if name == "dwell":
            return Scenario(
                name, "dwell: 5 prototypes, 50 steps each", [first], protos, labels5, names5
            )
        if name == "settle":
            x, k = dwell(protos, n[1], seed=derive_seed(seed, _MORE))
            return Scenario(
                name,
                "settle: the dwell stream continued",
                [first, Phase("continued", x, k, fresh)],
                protos,
                labels5,
                names5,
            )
        x, k = dwell(protos[:4], n[1], seed=derive_seed(seed, _DROPPED))
        return Scenario(
            name,
            "forget: 5 prototypes, then p4 dropped",
            [first, Phase("p4 dropped", x, k, fresh[: 4 * (len(fresh) // 5)])],
            protos,
            labels5,
            names5,
        )
    if name == "forget_swap":
        a = prototypes(4, DIM, seed=derive_seed(seed, _SET_A))
        b = prototypes(4, DIM, seed=derive_seed(seed, _SET_B))
        xa, ka = dwell(a, n[0], seed=derive_seed(seed, _STREAM_A))
        xb, kb = dwell(b, n[1], seed=derive_seed(seed, _STREAM_B))
        return Scenario(
            name,
            "forget: set A of 4 prototypes, then a disjoint set B",
            [
                Phase("set A", xa, ka, fresh_samples(a, seed=derive_seed(seed, _FRESH))),
                Phase("set B", xb, kb + 4, fresh_samples(b, seed=derive_seed(seed, _FRESH_B))),
            ],
            np.concatenate([a, b]),
            np.arange(8),
            [f"A{i}" for i in range(4)] + [f"B{i}" for i in range(4)],
        )
    if name == "switch":
        x, k = dwell(protos, n[0], dwell_steps=1, seed=derive_seed(seed, _SWITCH))
        return Scenario(
            name,
            "switch: 5 prototypes, a switch every step",
            [Phase("switching", x, k, fresh)],
            protos,
            labels5,
            names5,
        )
    if name == "blobs":
        blob_seed = derive_seed(seed, _BLOBS)
        x, k = blobs(5, n[0], DIM, seed=blob_seed)
        centres = centres_of_blobs(5, DIM, seed=blob_seed)
        return Scenario(
            name,
            "structure: 5 Gaussian blobs",
            [Phase("blobs", x, k, fresh_samples(centres, seed=derive_seed(seed, _FRESH)))],
            centres,
            labels5,
            [f"b{i}" for i in range(5)],
        )
    x, k = half_moons(n[0], DIM, seed=derive_seed(seed, _MOONS))
    fresh_moons, _ = half_moons(200, DIM, seed=derive_seed(seed, _FRESH))
    points, point_labels = arc_points()
    return Scenario(
        name,
        "structure: two interleaved half-moons",
        [Phase("moons", x, k, fresh_moons)],
        points,
        point_labels,
        ["moon0", "moon1"],
    )


def phase_ends(s: Scenario) -> Sequence[int]:
    """The step count at the end of each phase of ``s``."""
    return np.cumsum([len(p.X) for p in s.phases]).tolist()
