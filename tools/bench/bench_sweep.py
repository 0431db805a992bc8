"""A sweep of 20 seeds on 2 cores (local backend) against the same 20 runs one after another.

    python tools/bench/bench_sweep.py [--seeds 20] [--workers 2] [--repeat 3] [--set K=V ...]

Both sides run the default experiment (``gtsom-nav run`` with no options: cross maze, 150
episodes) for seeds 0..N-1 with the same checkpointing, without per-run figures. The sequential
side calls ``run_experiment`` in this process (the C++ module already loaded); the sweep side
is ``run_sweep`` end to end: starting the worker processes, the runs, sweep.csv and the
summary (not the sweep figures, timed apart).

The two sides alternate ``--repeat`` times. Each pair gives a ratio (sweep / one after another,
measured back to back, so other load on a shared machine weighs on both alike); the median
ratio is the result. The bar: at most 0.6 on 2 cores. The load average is printed
before and after, and the two sides' episodes.csv files are checked to be identical.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from gtsom_nav.config import Config
from gtsom_nav.experiments.backends import LocalBackend, available_cpus
from gtsom_nav.experiments.run import run_experiment
from gtsom_nav.experiments.sweep import SweepResult, run_sweep, write_sweep_figures
from gtsom_nav.io.run_folder import EPISODES_FILE


def run_one_after_another(config: Config, seeds: list[int], root: Path) -> float:
    """Wall time of the runs in this process, one after another."""
    started = time.perf_counter()
    for seed in seeds:
        run_experiment(
            config.copy().set("run.seed", seed),
            root / f"seed-{seed}",
            maze=config.run.maze,
            figures=False,
        )
    return time.perf_counter() - started


def run_as_sweep(
    config: Config, seeds: list[int], root: Path, workers: int
) -> tuple[float, SweepResult]:
    """Wall time of the same runs as one sweep on a local pool, and its result."""
    started = time.perf_counter()
    result = run_sweep(config, root, seeds=seeds, backend=LocalBackend(workers), figures=False)
    return time.perf_counter() - started, result


def _load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=20, help="seeds 0..N-1 (20)")
    parser.add_argument("--workers", type=int, default=2, help="sweep worker processes (2)")
    parser.add_argument("--repeat", type=int, default=3, help="pairs of timings (3)")
    parser.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="config overrides for both sides",
    )
    args = parser.parse_args()

    config = Config().apply(args.overrides)
    seeds = list(range(args.seeds))
    overrides = "".join(f", {o}" for o in args.overrides)
    print(
        f"{args.seeds} runs of the default experiment ({config.run.maze}, "
        f"{config.run.episodes} episodes{overrides}); "
        f"sweep on {args.workers} workers; this process may use {available_cpus()} cores"
    )
    print(f"load average before: {_load()}")
    sequential_times: list[float] = []
    sweep_times: list[float] = []
    scratch = Path(tempfile.mkdtemp(prefix="bench_sweep."))
    try:
        for i in range(args.repeat):
            seq_root, sweep_root = scratch / f"seq-{i}", scratch / f"sweep-{i}"
            sequential_times.append(run_one_after_another(config, seeds, seq_root))
            wall, result = run_as_sweep(config, seeds, sweep_root, args.workers)
            sweep_times.append(wall)
            for run in result.runs:  # the same runs, bit for bit
                alone = (seq_root / f"seed-{run.seed}" / EPISODES_FILE).read_bytes()
                if alone != (run.out_dir / EPISODES_FILE).read_bytes():
                    print(f"MISMATCH: seed {run.seed} differs between the two sides")
                    return 1
            print(
                f"  pair {i + 1}: one after another {sequential_times[-1]:6.2f} s, "
                f"sweep {sweep_times[-1]:6.2f} s, ratio {wall / sequential_times[-1]:.2f}"
            )
        started = time.perf_counter()
        write_sweep_figures(result.runs, result.summary, scratch / f"sweep-{args.repeat - 1}")
        figures_s = time.perf_counter() - started
    finally:
        shutil.rmtree(scratch, ignore_errors=True)

    ratios = sorted(w / s for w, s in zip(sweep_times, sequential_times))
    ratio = float(np.median(ratios))
    seq, swp = float(np.median(sequential_times)), float(np.median(sweep_times))
    print(f"one after another: {seq:.2f} s median ({seq / args.seeds:.3f} s per run)")
    print(f"sweep, local backend, {args.workers} workers: {swp:.2f} s median")
    print(
        f"ratio sweep / one after another: {ratio:.2f}x, the median of "
        f"[{', '.join(f'{r:.2f}' for r in ratios)}] (bar: <= 0.6x): "
        f"{'PASS' if ratio <= 0.6 else 'FAIL'}"
    )
    print(f"sweep figures, not in the ratio: {figures_s:.2f} s")
    print(f"load average after: {_load()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
