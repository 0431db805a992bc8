"""Peak memory of ``gtsom-nav replay`` against the length of the log it replays.

Writes generated bags (a straight walk, SICK-like scans of 361 rays, 40 Hz) of several lengths
and replays each with ``--mapper odometry --no-figures`` in a fresh process, reporting its peak
resident set (``ru_maxrss`` of the child). The replay streams a bag (gtsom_nav.io.ScanStream):
the peak grows by what a scan adds to the trajectory (its pose, winner, stamp: ~100 bytes), not
by its 361 rays (2.9 KB as float64), which the reader held before.

    python tools/bench/bench_replay_memory.py [--scans 2000 20000 80000] [--rays 361]
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from gtsom_nav.io.ros_bag import write_ros2_bag
from gtsom_nav.io.scan_log import ScanLog


def generated_log(n: int, rays: int, seed: int = 0) -> ScanLog:
    rng = np.random.default_rng(seed)
    odometry = np.zeros((n, 3))
    odometry[:, 0] = np.arange(n) * 0.01
    return ScanLog.from_arrays(
        f"generated:{n}x{rays}",
        1_700_000_000_000_000_000 + np.arange(n, dtype=np.int64) * 25_000_000,
        rng.uniform(0.5, 7.5, size=(n, rays)).astype(np.float32),
        angle_min=-np.pi / 2,
        angle_increment=np.pi / (rays - 1),
        range_min=0.0,
        range_max=8.0,
        odometry=odometry,
    )


def replay_peak(bag: Path, out: Path) -> tuple[float, float]:
    """(peak RSS MiB, seconds) of one replay of ``bag`` in a child process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    started = time.perf_counter()
    options = ["--mapper", "odometry", "--no-figures", "--quiet"]
    subprocess.run(
        [sys.executable, "-m", "gtsom_nav.cli", "replay", str(bag), "--out", str(out), *options],
        check=True,
        stdout=subprocess.DEVNULL,
    )
    wall = time.perf_counter() - started
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    # ru_maxrss of the children is the largest of any child so far: lengths go upwards.
    return max(peak, before) / 1024, wall


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scans", type=int, nargs="+", default=[2000, 20000, 80000])
    parser.add_argument("--rays", type=int, default=361)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        print(f"{'scans':>8} {'rays':>5} {'bag MiB':>8} {'peak RSS MiB':>13} {'s':>7}")
        for n in sorted(args.scans):
            bag = Path(tmp) / f"bag{n}"
            write_ros2_bag(generated_log(n, args.rays), bag)
            size = sum(p.stat().st_size for p in bag.iterdir()) / 2**20
            peak, wall = replay_peak(bag, Path(tmp) / f"replay{n}")
            print(f"{n:>8} {args.rays:>5} {size:>8.1f} {peak:>13.0f} {wall:>7.1f}")
            os.sync()


if __name__ == "__main__":
    main()
