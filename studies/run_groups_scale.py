"""What sets the scale of the GTSOM's groups: well-separated Gaussian clusters in 2-D, sampled
i.i.d., through the library's network with its defaults.

For each seed: the network's units, how many lie nearest each cluster's centre, its groups,
and the clusters that hold a single unit. A cluster of one unit is always linked to another
cluster: every sample of it has its second-nearest unit in another cluster, so the edge to that
unit is refreshed at every visit and never ages out; a cluster of two or more units keeps its
winner-second edges inside. The groups are then the clusters, less those of a single unit
(docs/design.md, "Groups").

Usage: .venv/bin/python -m studies.run_groups_scale [--seeds 0-9] [--sigma 0.03] [--steps 60000]
"""

from __future__ import annotations

import argparse

import numpy as np

import gtsom_nav as gn
from gtsom_nav.analysis.streams import blobs, centres_of_blobs
from gtsom_nav.experiments.plan import parse_seeds

#: The clusters: five, centres at least SEPARATION apart in [0.1, 0.9]^2.
CLUSTERS = 5
SEPARATION = 0.3


def measure(seed: int, sigma: float, steps: int) -> dict[str, object]:
    """One network over ``steps`` i.i.d. samples of the clusters: units per cluster, groups."""
    x, _ = blobs(CLUSTERS, steps, 2, sigma=sigma, separation=SEPARATION, seed=seed)
    net = gn.Gtsom(2, gn.GtsomParams())
    net.step_many(x)
    weights = np.asarray(net.weights)[:, :2]
    centres = centres_of_blobs(CLUSTERS, 2, separation=SEPARATION, seed=seed)
    nearest = np.sqrt(((weights[:, None] - centres[None]) ** 2).sum(2)).argmin(1)
    per_cluster = np.bincount(nearest, minlength=CLUSTERS).tolist()
    return {
        "seed": seed,
        "units": net.n_units,
        "per_cluster": per_cluster,
        "groups": len(net.groups()),
        "single": sum(n == 1 for n in per_cluster),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="0-9")
    ap.add_argument("--sigma", type=float, default=0.03)
    ap.add_argument("--steps", type=int, default=60_000)
    args = ap.parse_args(argv)
    print(
        f"{CLUSTERS} clusters in 2-D, sigma {args.sigma}, centres >= {SEPARATION} apart, "
        f"{args.steps} i.i.d. samples, the library's GtsomParams()"
    )
    print("| seed | units | units per cluster | groups | clusters of one unit | clusters - those |")
    print("| --- | --- | --- | --- | --- | --- |")
    for seed in parse_seeds(args.seeds):
        r = measure(seed, args.sigma, args.steps)
        print(
            f"| {r['seed']} | {r['units']} | {r['per_cluster']} | {r['groups']} | "
            f"{r['single']} | {CLUSTERS - int(r['single'])} |",  # type: ignore[call-overload]
            flush=True,
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
