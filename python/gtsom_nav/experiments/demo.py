"""A GTSOM demo on a sensor-like stream: a simulated robot's 16 range readings as it drives
through a cross-shaped junction and back, with noise. Prints what the network learnt."""

from __future__ import annotations

import numpy as np

from gtsom_nav._core import Gtsom, GtsomParams
from gtsom_nav.analysis.gtsom import group_of_units


def corridor_stream(steps: int, seed: int, n_rays: int = 16) -> tuple[np.ndarray, np.ndarray]:
    """Normalised range readings of a robot shuttling along a 1 m wide corridor that crosses
    another one at its middle. Returns (readings (steps, n_rays) in [0, 1], phase labels)."""
    rng = np.random.default_rng(seed)
    angles = 2 * np.pi * np.arange(n_rays) / n_rays
    half_width, arm, range_max = 0.5, 4.0, 4.0
    xs, labels = [], []
    pos, heading = -3.5, 1.0
    for _ in range(steps):
        pos += 0.25 * heading
        if abs(pos) > 3.5:
            heading = -heading
            pos = float(np.clip(pos, -3.5, 3.5))
        at_junction = abs(pos) < half_width
        c, s = np.cos(angles) * heading, np.sin(angles)
        with np.errstate(divide="ignore"):
            along = np.where(c > 0, (arm - pos * heading) / np.abs(c), np.inf)
            back = np.where(c < 0, (arm + pos * heading) / np.abs(c), np.inf)
            side_limit = arm if at_junction else half_width
            side = np.where(s != 0, side_limit / np.abs(s), np.inf)
        r = np.minimum(np.minimum(along, back), side)
        r = np.clip(r + rng.normal(0.0, 0.02, n_rays), 0.0, range_max) / range_max
        xs.append(r)
        if at_junction:
            labels.append("junction")
        else:  # the paper's groups 1 and 3: the nearer end wall behind or ahead
            labels.append("wall ahead" if pos * heading > 0 else "wall behind")
    return np.asarray(xs), np.asarray(labels)


def main(steps: int = 20000, seed: int = 0) -> Gtsom:
    xs, labels = corridor_stream(steps, seed)
    net = Gtsom(xs.shape[1], GtsomParams())
    winners = net.step_many(xs)
    print(f"GTSOM demo: {steps} steps of 16 normalised range readings (seed {seed})")
    print(f"  {net!r}")
    print(f"  max quantisation error seen: {net.max_distance_seen:.3f}")
    groups = net.groups()
    label_of = group_of_units(net)
    tail = slice(steps // 2, None)  # after the network has settled
    print(f"  {len(groups)} group(s); where each wins over the last {steps - steps // 2} steps:")
    for g, members in enumerate(groups):
        wins = np.array([label_of.get(int(w), -1) == g for w in winners[tail]])
        if not wins.any():
            print(f"    group {g}: {len(members)} unit(s), no wins")
            continue
        names, counts = np.unique(labels[tail][wins], return_counts=True)
        share = ", ".join(f"{n} {c / wins.sum():.0%}" for n, c in zip(names, counts))
        print(f"    group {g}: {len(members)} unit(s), {wins.sum()} wins: {share}")
    return net


if __name__ == "__main__":
    main()
