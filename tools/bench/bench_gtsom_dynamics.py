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
from gtsom_nav.analysis.streams import derive_seed, dwell, scenario

DIM = 16
#: derive_seed key of the late continuation of the settle stream (no scenario uses 99).
LATE_KEY = 99


def parse_params(pairs: list[str], base: str = "default") -> gn.GtsomParams:
    """GtsomParams from key=value pairs over the class defaults or GtsomParams.paper(), parsed
    as the config's gtsom.* keys are (the default and paper presets' networks are those)."""
    try:
        config = gn.Config.preset(base).apply(f"gtsom.{pair}" for pair in pairs)
    except gn.ConfigError as err:
        raise SystemExit(str(err)) from None
    return config.gtsom


def fed(params: gn.GtsomParams, *arrays: np.ndarray) -> gn.Gtsom:
    net = gn.Gtsom(DIM, params)
    for x in arrays:
        net.step_many(x)
    return net


def bar_dwell_settle_forget(params, seed: int) -> dict[str, object]:
    settle = scenario("settle", seed=seed)  # its first phase is the dwell stream
    net = fed(params, settle.phases[0].X)
    out: dict[str, object] = {
        "units_30k": net.n_units,
        "qe_30k": qe(net, settle.phases[0].fresh),
    }
    counts = []
    for chunk in np.array_split(settle.phases[1].X, 20):
        net.step_many(chunk)
        counts.append(net.n_units)
    # the unit count at the end against 100k steps earlier
    out["settle_change"] = abs(counts[-1] - counts[9]) / max(1, counts[9])
    # and later (not a bar; docs/design.md §2.3): the settle stream continued to 1M steps,
    # the change over the last 500k
    more, _ = dwell(settle.points, 770_000, seed=derive_seed(seed, LATE_KEY))
    net.step_many(more[:270_000])
    at_500k = net.n_units
    net.step_many(more[270_000:])
    out["change_500k_1m"] = abs(net.n_units - at_500k) / max(1, at_500k)
    out["units_1m"] = net.n_units
    drop = scenario("forget_drop", seed=seed)
    net = fed(params, *(p.X for p in drop.phases))
    out["left_dropped"] = units_near(net, drop.points[4:])
    swap = scenario("forget_swap", seed=seed)
    net = fed(params, *(p.X for p in swap.phases))
    out["left_a"] = units_near(net, swap.points[:4])
    out["qe_b"] = qe(net, swap.phases[1].fresh)
    out["units_b"] = net.n_units
    return out


def bar_structure(params, seed: int) -> dict[str, object]:
    net = fed(params, scenario("blobs", seed=seed).phases[0].X)
    net2 = fed(params, scenario("moons", seed=seed).phases[0].X)
    return {
        "blob_groups": len(net.groups()),
        "moon_groups": len(net2.groups()),
        "blob_units": net.n_units,
        "moon_units": net2.n_units,
    }


def bar_bounded(params, seed: int) -> dict[str, object]:
    return {"units_switching": fed(params, scenario("switch", seed=seed).phases[0].X).n_units}


def gwr_dwell(seed: int) -> dict[str, object]:
    phase = scenario("dwell", seed=seed).phases[0]
    g = Gwr(DIM, seed=seed)
    for x in phase.X:
        g.step(x)
    return {"gwr_units": g.n_units, "gwr_qe": g.quantization_error(phase.fresh)}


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
    # (bar, its per-seed test, the share of seeds that must pass)
    bars = [
        (
            "1 dwell: >= 5 units and QE <= 0.05",
            lambda r: r["units_30k"] >= 5 and r["qe_30k"] <= 0.05,
            1.0,
        ),
        (
            "2 settle: units change <= 5% over the last 100k",
            lambda r: r["settle_change"] <= 0.05,
            1.0,
        ),
        (
            "3 forget: no unit within 0.15 of the dropped prototype",
            lambda r: r["left_dropped"] == 0,
            1.0,
        ),
        (
            "3 forget: A -> B leaves no unit of A, QE on B <= 0.05",
            lambda r: r["left_a"] == 0 and r["qe_b"] <= 0.05,
            1.0,
        ),
        ("4 structure: exactly 5 blob groups", lambda r: r["blob_groups"] == 5, 0.8),
        ("4 structure: 2 half-moon groups", lambda r: r["moon_groups"] == 2, 1.0),
        (
            "5 bounded: 5-50 units after 500k switching",
            lambda r: 5 <= r["units_switching"] <= 50,
            1.0,
        ),
    ]
    for name, test, share in bars:
        passed = sum(bool(test(r)) for r in rows)
        ok = passed >= share * len(rows)
        need = "every seed" if share == 1.0 else f">= {share:.0%} of seeds"
        print(f"[{'PASS' if ok else 'FAIL'}] {name}: {passed}/{len(rows)} seeds (needs {need})")
    print(f"({time.perf_counter() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
