"""Does the GTSOM behave like a growing network? The streams of gtsom_nav.analysis.streams,
each over 10 seeds, every seed printed, for a GtsomParams given as key=value pairs on top of
the class defaults (``--base paper``: on GtsomParams.paper()), with the plain GWR of
tools/reference/gwr.py as the yardstick.

    .venv/bin/python tools/bench/bench_gtsom_dynamics.py [--seeds 10] [--first-seed 0]
        [--base default|paper] [--gwr] [key=value ...]

Inputs live in [0, 1]^16 and go through the public API (Gtsom.step_many) with the temporal
memory as configured. QE = mean input-space distance of fresh samples to their winner.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "reference"))

from gwr import Gwr

import gtsom_nav as gn
from gtsom_nav.analysis.gtsom import quantization_error as qe
from gtsom_nav.analysis.gtsom import units_near
from gtsom_nav.analysis.streams import blobs, dwell, fresh_samples, half_moons, prototypes

DIM = 16


def parse_params(pairs: list[str], base: str = "default") -> gn.GtsomParams:
    p = gn.GtsomParams.paper() if base == "paper" else gn.GtsomParams()
    for pair in pairs:
        key, _, text = pair.partition("=")
        if not hasattr(p, key):
            raise SystemExit(f"unknown GtsomParams field {key!r}")
        old = getattr(p, key)
        if isinstance(old, bool):
            value: object = text.lower() in ("1", "true", "yes")
        elif isinstance(old, int) and not hasattr(type(old), "__members__"):
            value = int(text)
        elif isinstance(old, float):
            value = float(text)
        else:  # an enum, by member name
            members = type(old).__members__
            match = [m for n, m in members.items() if n.lower() == text.lower()]
            if not match:
                raise SystemExit(f"{key}: expected one of {', '.join(members)}, got {text!r}")
            value = match[0]
        setattr(p, key, value)
    p.validate()
    return p


def stream(protos: np.ndarray, steps: int, seed: int, dwell_steps: int = 50) -> np.ndarray:
    return dwell(protos, steps, seed=seed, dwell_steps=dwell_steps)[0]


def bar_dwell_settle_forget(params, seed: int) -> dict[str, object]:
    protos = prototypes(5, DIM, seed=seed)
    net = gn.Gtsom(DIM, params)
    net.step_many(stream(protos, 30_000, seed + 100))
    out: dict[str, object] = {
        "units_30k": net.n_units,
        "qe_30k": qe(net, fresh_samples(protos, seed=seed + 200)),
    }
    counts = []
    rest = stream(protos, 200_000, seed + 300)
    for chunk in np.array_split(rest, 20):
        net.step_many(chunk)
        counts.append(net.n_units)
    # the unit count at the end against 100k steps earlier
    out["settle_change"] = abs(counts[-1] - counts[9]) / max(1, counts[9])
    # forget: from a fresh 30k on all 5, 200k on the first 4
    net = gn.Gtsom(DIM, params)
    net.step_many(stream(protos, 30_000, seed + 100))
    net.step_many(stream(protos[:4], 200_000, seed + 400))
    out["left_dropped"] = units_near(net, protos[4:])
    # A (4) for 50k, then a disjoint B (4) for 100k
    a, b = prototypes(4, DIM, seed=seed + 500), prototypes(4, DIM, seed=seed + 600)
    net = gn.Gtsom(DIM, params)
    net.step_many(stream(a, 50_000, seed + 700))
    net.step_many(stream(b, 100_000, seed + 800))
    out["left_a"] = units_near(net, a)
    out["qe_b"] = qe(net, fresh_samples(b, seed=seed + 900))
    out["units_b"] = net.n_units
    return out


def bar_structure(params, seed: int) -> dict[str, object]:
    x, _ = blobs(5, 40_000, DIM, seed=seed)
    net = gn.Gtsom(DIM, params)
    net.step_many(x)
    moons, _ = half_moons(40_000, DIM, seed=seed)
    net2 = gn.Gtsom(DIM, params)
    net2.step_many(moons)
    return {
        "blob_groups": len(net.groups()),
        "moon_groups": len(net2.groups()),
        "blob_units": net.n_units,
        "moon_units": net2.n_units,
    }


def bar_bounded(params, seed: int) -> dict[str, object]:
    protos = prototypes(5, DIM, seed=seed)
    net = gn.Gtsom(DIM, params)
    for _ in range(5):
        net.step_many(stream(protos, 100_000, seed + 1000 + _, dwell_steps=1))
    return {"units_switching": net.n_units}


def gwr_dwell(seed: int) -> dict[str, object]:
    protos = prototypes(5, DIM, seed=seed)
    g = Gwr(DIM, seed=seed)
    for x in stream(protos, 30_000, seed + 100):
        g.step(x)
    return {
        "gwr_units": g.n_units,
        "gwr_qe": g.quantization_error(fresh_samples(protos, seed=seed + 200)),
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--first-seed", type=int, default=0, help="seeds first..first+seeds-1")
    ap.add_argument("--base", choices=("default", "paper"), default="default")
    ap.add_argument("--gwr", action="store_true", help="also run the numpy GWR (slow)")
    ap.add_argument("params", nargs="*", help="GtsomParams fields as key=value")
    args = ap.parse_args(argv)
    params = parse_params(args.params, args.base)
    print(f"GtsomParams: {args.base}", " ".join(args.params))
    rows = []
    t0 = time.perf_counter()
    for seed in range(args.first_seed, args.first_seed + args.seeds):
        row = {"seed": seed}
        row.update(bar_dwell_settle_forget(params, seed))
        row.update(bar_structure(params, seed))
        row.update(bar_bounded(params, seed))
        if args.gwr:
            row.update(gwr_dwell(seed))
        rows.append(row)
        print(
            "  ".join(
                f"{k}={v:.3f}" if isinstance(v, float) else f"{k}={v}" for k, v in row.items()
            ),
            flush=True,
        )
    bars = [
        (
            "1 dwell: >= 5 units and QE <= 0.05, every seed",
            all(r["units_30k"] >= 5 and r["qe_30k"] <= 0.05 for r in rows),
        ),
        (
            "2 settle: units change <= 5% over the last 100k steps, every seed",
            all(r["settle_change"] <= 0.05 for r in rows),
        ),
        (
            "3 forget: no unit within 0.15 of the dropped prototype, every seed",
            all(r["left_dropped"] == 0 for r in rows),
        ),
        (
            "3 forget: A -> B leaves no unit of A and QE on B <= 0.05, every seed",
            all(r["left_a"] == 0 and r["qe_b"] <= 0.05 for r in rows),
        ),
        (
            "4 structure: exactly 5 blob groups in >= 80% of seeds",
            sum(r["blob_groups"] == 5 for r in rows) >= 0.8 * len(rows),
        ),
        ("4 structure: 2 half-moon groups in every seed", all(r["moon_groups"] == 2 for r in rows)),
        (
            "5 bounded: 5-50 units after 500k switching steps, every seed",
            all(5 <= r["units_switching"] <= 50 for r in rows),
        ),
    ]
    for name, ok in bars:
        print(f"[{'PASS' if ok else 'FAIL'}] {name}")
    print(f"({time.perf_counter() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
