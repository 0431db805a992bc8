"""Replaying a recorded laser log through the mapper and the GTSOM (``gtsom-nav replay``).

:func:`replay` runs a :class:`~gtsom_nav.GridMapper` (``scan_to_map``, ``icp_slam`` or
``odometry``) over every scan of a :class:`~gtsom_nav.io.scan_log.ScanLog` with the log's
odometry increments, and a :class:`~gtsom_nav.Gtsom` over the scans reduced by
:func:`reduce_scans`, and writes into a run folder (marked ``replay``)::

    map.yaml, map.pgm   the grid as a ROS map_server map (GridMapper.save_ros_map)
    trajectory.tum      the mapper's pose at every scan, TUM format (evo_traj tum ...):
                        ``timestamp x y z qx qy qz qw``, seconds with 9 decimals, z = 0
    situations.csv      per scan: time_s, x, y, theta (the mapper's pose), winner (the GTSOM
                        unit), group (the winner's group in the final network, 1-based; 0 when
                        the unit was pruned before the end)
    replay.json         the log, the settings, the network's size, the log's notes
    map.png             the grid with the mapper's and the odometry's trajectories
    groups.png          the paper's figure 4 on the log: a panel per group, its winning poses
                        drawn on the map

The GTSOM input (:func:`reduce_scans`): the scan's aperture is cut into ``sectors`` equal
angular sectors (ray i of R is in sector floor(i * sectors / R)); a sector reads its shortest
valid range, clipped at ``clip`` metres and divided by ``clip``, so in [0, 1]; a sector with
no valid return (every ray NaN, or no ray) reads 1, like a sector that sees nothing closer
than ``clip``. It is the C++ reduction (``gtsom_nav._core.reduce_scans``, scan_reduction.hpp)
that the agent feeds its network with (``[gtsom_input]``, GtsomInputParams): one definition.
Same log and seed: the same files, bit for bit (no timing is written).
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from gtsom_nav._core import (
    GridMapper,
    GridMapperParams,
    Gtsom,
    GtsomParams,
    LocalizationMode,
    Maze,
    Odometry,
    Pose2D,
    World,
    WorldParams,
)
from gtsom_nav._core import reduce_scans as _reduce_scans
from gtsom_nav.analysis.constants import REPLAY_CLIP as CLIP
from gtsom_nav.analysis.constants import REPLAY_MAPPERS as MAPPERS
from gtsom_nav.analysis.constants import REPLAY_SECTORS as SECTORS
from gtsom_nav.analysis.gtsom import group_of_units
from gtsom_nav.io.files import atomic_write, atomic_write_chunks, csv_text
from gtsom_nav.io.run_folder import claim_folder, release_folder
from gtsom_nav.io.scan_log import ScanLog, ScanStream, quaternion_from_yaw

__all__ = [
    "MAPPERS",
    "SITUATION_COLUMNS",
    "ReplayResult",
    "mapper_params_for",
    "reduce_scans",
    "replay",
    "simulated_log",
    "tum_lines",
    "tum_stamp",
]

#: The columns of situations.csv.
SITUATION_COLUMNS = ("scan", "time_s", "x", "y", "theta", "winner", "group")

Progress = Callable[[int, int], None]


def reduce_scans(log: ScanLog, sectors: int = SECTORS, clip: float = CLIP) -> np.ndarray:
    """(N, sectors) GTSOM inputs in [0, 1], one row per scan (module docstring)."""
    if not 1 <= sectors <= 4096:
        raise ValueError(f"sectors must be in [1, 4096], got {sectors}")
    if not (math.isfinite(clip) and clip > 0.0):
        raise ValueError(f"clip must be a distance > 0 metres, got {clip}")
    return _reduce_scans(np.asarray(log.ranges, dtype=np.float64), sectors, float(clip))


#: Scans with at least this many rays take GridMapperParams.real_scanner() (mapper_params_for).
DENSE_SCAN_RAYS = 90


def mapper_params_for(log: ScanLog | ScanStream, mode: str = "scan_to_map") -> GridMapperParams:
    """GridMapperParams for ``log``'s scanner: for a dense scanner (at least
    :data:`DENSE_SCAN_RAYS` rays, as a SICK's 181 or 361) :meth:`GridMapperParams.real_scanner`
    (a real robot's odometry noise and MRPT's ICP settings for its SICK logs: on MRPT's SENA
    loop 0.137 m RMS from MRPT's ICP-SLAM, where the defaults give 0.53 m), for a sparse one
    the defaults (made for the simulator's 16 rays, where real_scanner's wide ICP thresholds
    slide along corridors); then the mode, and a first grid as large as the scanner sees (its
    range_max, within [5, 40] m half-extent)."""
    if mode not in MAPPERS:
        raise ValueError(f"mapper must be one of {', '.join(MAPPERS)}, got {mode!r}")
    dense = log.n_rays >= DENSE_SCAN_RAYS
    params = GridMapperParams.real_scanner() if dense else GridMapperParams()
    params.mode = getattr(LocalizationMode, mode)
    params.initial_half_extent = float(min(max(log.range_max, 5.0), 40.0))
    return params


def _plain(value: Any) -> Any:
    """A parameter's value as JSON writes it (enums by name)."""
    return (
        value if isinstance(value, (bool, int, float, str)) else str(getattr(value, "name", value))
    )


def tum_stamp(ns: int) -> str:
    """Integer nanoseconds as seconds with 9 decimals, exactly: ``-4500000000`` is
    ``-4.500000000`` (the sign and the magnitude apart: divmod of a negative stamp floors,
    which wrote -5.500000000)."""
    sec, frac = divmod(abs(ns), 1_000_000_000)
    return f"{'-' if ns < 0 else ''}{sec}.{frac:09d}"


def tum_lines(stamps_ns: np.ndarray, poses: np.ndarray) -> str:
    """TUM trajectory text: ``timestamp x y z qx qy qz qw`` per pose, the stamp in seconds
    with 9 decimals (exact from the integer nanoseconds), z = 0."""
    lines = []
    for ns, (x, y, theta) in zip(stamps_ns.tolist(), poses.tolist()):
        qx, qy, qz, qw = quaternion_from_yaw(theta)
        lines.append(f"{tum_stamp(int(ns))} {x!r} {y!r} 0.0 {qx!r} {qy!r} {qz!r} {qw!r}\n")
    return "".join(lines)


@dataclass
class ReplayResult:
    """What :func:`replay` computed and where it wrote it."""

    out_dir: Path
    poses: np.ndarray  #: (N, 3) the mapper's pose at each scan
    winners: np.ndarray  #: (N,) the GTSOM winner at each scan
    groups: np.ndarray  #: (N,) the winner's group in the final network, 1-based (0: pruned)
    gtsom: Any  #: the final network
    mapper: Any  #: the mapper


def replay(
    log: ScanLog | ScanStream,
    out_dir: str | os.PathLike[str],
    *,
    mapper: str = "scan_to_map",
    sectors: int = SECTORS,
    clip: float = CLIP,
    gtsom_params: GtsomParams | None = None,
    mapper_overrides: dict[str, Any] | None = None,
    seed: int = 0,
    figures: bool = True,
    progress: Progress | None = None,
) -> ReplayResult:
    """Run the mapper and the GTSOM over ``log`` into ``out_dir`` (module docstring).
    ``gtsom_params``: the network's (default ``GtsomParams()``); ``mapper_overrides``: fields
    of GridMapperParams set over :func:`mapper_params_for`'s; ``progress(done, total)`` is
    called after each scan."""
    params = mapper_params_for(log, mapper)
    for name, value in (mapper_overrides or {}).items():
        if name == "mode":
            raise ValueError("mapper.mode: choose the mapper with mapper= (--mapper)")
        setattr(params, name, value)
    params.validate()
    gtsom_params = gtsom_params if gtsom_params is not None else GtsomParams()
    if not 1 <= sectors <= 4096:
        raise ValueError(f"sectors must be in [1, 4096], got {sectors}")
    if not (math.isfinite(clip) and clip > 0.0):
        raise ValueError(f"clip must be a distance > 0 metres, got {clip}")
    if isinstance(log, ScanLog):  # held: any refusal of a scan before the folder
        for i in range(len(log)):
            log.range_scan(i)
    out = claim_folder(out_dir, "replay")
    try:
        return _replay(
            log, out, mapper, params, gtsom_params, sectors, clip, seed, figures, progress
        )
    finally:
        release_folder(out)


#: Scans a replay reads, maps and feeds the network at a time, at most; and the bytes of
#: float64 ranges such a block may hold (fewer scans of a dense scanner): the ranges in
#: memory at once (a few copies of a block, ~10 MiB), whatever the log's length.
REPLAY_BLOCK = 1024
REPLAY_BLOCK_BYTES = 2 << 20


def _replay(
    log: ScanLog | ScanStream,
    out: Path,
    mapper: str,
    params: GridMapperParams,
    gtsom_params: GtsomParams,
    sectors: int,
    clip: float,
    seed: int,
    figures: bool,
    progress: Progress | None,
) -> ReplayResult:
    grid_mapper = GridMapper(params, seed=seed)
    increments = log.odometry_increments()
    total = len(log)
    poses = np.empty((total, 3))
    winners = np.empty(total, dtype=np.int64)
    net = Gtsom(sectors, gtsom_params)
    i = 0
    scans_per_block = max(1, min(REPLAY_BLOCK, REPLAY_BLOCK_BYTES // (8 * log.n_rays)))
    for block in log.ranges_blocks(scans_per_block):
        k = block.shape[0]
        inputs = _reduce_scans(np.ascontiguousarray(block, dtype=np.float64), sectors, float(clip))
        winners[i : i + k] = np.asarray(net.step_many(inputs), dtype=np.int64)
        for row in block:
            scan = log.range_scan_of(row)
            if i == 0:
                grid_mapper.reset_episode(Pose2D(*log.odometry[0]), scan)
            else:
                grid_mapper.update(scan, Odometry(*increments[i]))
            poses[i] = tuple(grid_mapper.pose)
            i += 1
            if progress is not None:
                progress(i, total)
    label = group_of_units(net)
    groups = np.array([label.get(int(w), -1) + 1 for w in winners], dtype=np.int64)

    grid_mapper.save_ros_map(out / "map.yaml")
    stamps_ns = log.stamps_ns
    atomic_write_chunks(
        out / "trajectory.tum",
        (
            tum_lines(stamps_ns[a : a + REPLAY_BLOCK], poses[a : a + REPLAY_BLOCK])
            for a in range(0, total, REPLAY_BLOCK)
        ),
    )
    times = log.stamps

    def situation_rows(a: int) -> str:
        rows = [
            {
                "scan": j,
                "time_s": f"{times[j]:.9f}",
                "x": repr(float(poses[j, 0])),
                "y": repr(float(poses[j, 1])),
                "theta": repr(float(poses[j, 2])),
                "winner": int(winners[j]),
                "group": int(groups[j]),
            }
            for j in range(a, min(a + REPLAY_BLOCK, total))
        ]
        return csv_text(SITUATION_COLUMNS, rows, header=a == 0)

    atomic_write_chunks(
        out / "situations.csv", (situation_rows(a) for a in range(0, total, REPLAY_BLOCK))
    )
    summary = {
        "log": log.source,
        "scans": total,
        "rays": log.n_rays,
        "range_max": log.range_max,
        "sensor_pose": list(log.sensor_pose),
        "frames": log.frames,
        "notes": list(log.notes),
        "mapper": mapper,
        "seed": seed,
        "reduction": {"sectors": sectors, "clip_m": clip},
        "mapper_params": {k: _plain(v) for k, v in params.to_dict().items()},
        "gtsom_params": {k: _plain(v) for k, v in gtsom_params.to_dict().items()},
        "units": net.n_units,
        "groups": len(net.groups()),
        "path_length_m": float(np.hypot(*np.diff(poses[:, :2], axis=0).T).sum()),
    }
    atomic_write(out / "replay.json", json.dumps(summary, indent=2) + "\n")
    if figures:
        from gtsom_nav.plots.figures import draw_figures
        from gtsom_nav.plots.replay import replay_groups_figure, replay_map_figure

        grid = grid_mapper.occupancy_grid()
        draw_figures(
            [
                (replay_groups_figure, (grid, poses, groups, net, out / "groups.png")),
                (replay_map_figure, (grid, poses, log.odometry, out / "map.png")),
            ]
        )
    return ReplayResult(out, poses, winners, groups, net, grid_mapper)


def simulated_log(
    maze: str = "cross",
    steps: int = 200,
    *,
    seed: int = 0,
    world: WorldParams | None = None,
    exact_odometry: bool = False,
    period_ns: int = 1_000_000_000,
    start_ns: int = 1_700_000_000_000_000_000,
) -> tuple[ScanLog, np.ndarray]:
    """A log recorded in the simulator, and the true poses (N, 3): the robot walks the maze
    (forward while the way ahead is clear, else a turn drawn from ``seed``), a scan every
    ``period_ns``. The odometry is the world's noisy odometry (``exact_odometry``: the true
    motion), composed from the true start pose. For tests and trying replay without data."""
    params = world.copy() if world is not None else WorldParams()
    params.max_steps = steps + 1
    sim = World(Maze.builtin(maze), params, seed=seed)
    step = sim.reset_at(0)
    rng = np.random.default_rng(seed)
    scan = step.scan
    ahead = np.abs(np.remainder(scan.angles() + np.pi, 2 * np.pi) - np.pi) < 0.45
    ranges, truth, odom = [step.ranges], [tuple(step.true_pose)], [tuple(step.true_pose)]
    for _ in range(steps - 1):
        clear = step.ranges[ahead].min() > params.forward_step + 2.5 * params.robot_radius
        action = 2 if clear and rng.random() < 0.85 else int(rng.integers(0, 2))
        if action == 2 and not clear:
            action = 0
        step = sim.step(action)
        if step.terminated or step.truncated:
            break
        ranges.append(step.ranges)
        truth.append(tuple(step.true_pose))
        x, y, t = odom[-1]
        if exact_odometry:
            odom.append(truth[-1])
        else:
            dx, dy, dt = tuple(step.odometry)
            odom.append(
                (
                    x + math.cos(t) * dx - math.sin(t) * dy,
                    y + math.sin(t) * dx + math.cos(t) * dy,
                    t + dt,
                )
            )
    log = ScanLog.from_arrays(
        f"simulated:{maze}:seed={seed}",
        start_ns + np.arange(len(ranges), dtype=np.int64) * period_ns,
        np.array(ranges),
        angle_min=scan.angle_min,
        angle_increment=scan.angle_increment,
        range_min=0.0,
        range_max=scan.range_max,
        odometry=np.array(odom),
    )
    return log, np.array(truth)
