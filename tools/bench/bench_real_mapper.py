"""Our mapper on real robot logs against MRPT's own ICP-SLAM, in one run.

For each log (MRPT's SENA loop, the one the parameters were tuned on, and the held-out
``localization_demo.rawlog``, both from Debian's mrpt-common): the trajectory of MRPT's
``CMetricMapBuilderICP`` configured from MRPT's shipped ``icp-slam_demo_classic.ini`` (the
reference), then for odometry alone and each of our mappers (``GridMapper`` over the same
scans and odometry increments, ``gtsom_nav.io.rawlog.replay``): the RMS and final position
difference from the reference over the whole trajectory, and the mean time per scan (ours:
``GridMapper.update``; MRPT's: ``processActionObservation``), milliseconds. The trajectories
share the frame: both start at the first odometry pose (0, 0, 0). No alignment is applied.

Time per scan depends on the machine and its load (two cores shared here): check ``uptime``.
Usage: python tools/bench/bench_real_mapper.py [--datasets DIR] [--ini FILE]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from gtsom_nav import GridMapperParams
from gtsom_nav.io.rawlog import mrpt_icp_slam_trajectory, read_rawlog, replay

DATASETS = Path("/usr/share/mrpt/datasets")
INI = Path("/usr/share/mrpt/config_files/icp-slam/icp-slam_demo_classic.ini")
LOGS = {
    "SENA (tuned on)": "2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog",
    "localization_demo (held out)": "localization_demo.rawlog",
}


def mappers() -> dict[str, GridMapperParams]:
    real = GridMapperParams.real_scanner()
    out = {
        "scan_to_map, defaults": GridMapperParams(),
        "scan_to_map, real_scanner": real,
    }
    for mode in ("icp_slam", "odometry"):
        p = GridMapperParams.real_scanner()
        p.mode = mode
        out[f"{mode}, real_scanner"] = p
    return out


def difference(poses: np.ndarray, ref: np.ndarray) -> tuple[float, float]:
    d = np.hypot(poses[:, 0] - ref[:, 0], poses[:, 1] - ref[:, 1])
    return float(np.sqrt(np.mean(d**2))), float(d[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--datasets", type=Path, default=DATASETS)
    ap.add_argument("--ini", type=Path, default=INI)
    args = ap.parse_args()
    for title, name in LOGS.items():
        log = read_rawlog(args.datasets / name)
        ref = mrpt_icp_slam_trajectory(log.source, args.ini)
        path = float(np.sum(np.hypot(*np.diff(ref["poses"][:, :2], axis=0).T)))
        print(f"\n{title}: {log!r}, reference path {path:.1f} m")
        print(f"  {'trajectory':34s} {'RMS diff m':>10s} {'final m':>8s} {'ms/scan':>8s}")
        rms, final = difference(log.odometry, ref["poses"])
        print(f"  {'odometry alone':34s} {rms:10.3f} {final:8.3f} {'':>8s}")
        for label, params in mappers().items():
            ours = replay(log, params)
            rms, final = difference(ours["poses"], ref["poses"])
            ms = 1e3 * float(np.mean(ours["seconds"]))
            print(f"  {'ours: ' + label:34s} {rms:10.3f} {final:8.3f} {ms:8.2f}")
        ms = 1e3 * float(np.mean(ref["seconds"]))
        print(f"  {'MRPT icp-slam (the reference)':34s} {0.0:10.3f} {0.0:8.3f} {ms:8.2f}")


if __name__ == "__main__":
    main()
