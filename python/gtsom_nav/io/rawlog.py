"""MRPT rawlogs and simplemaps (docs/design.md, "Real scans").

:func:`read_rawlog` reads the 2D laser scans of an MRPT rawlog through MRPT's own ``CRawlog``
(C++, ``_core.read_rawlog_arrays``) into a :class:`~gtsom_nav.io.scan_log.ScanLog`. Both rawlog
layouts are read, walking the entries by type (a log may start with a sensory frame):

``actions``
    sensory frames with ``CActionCollection`` entries between them. The odometry pose at a
    scan is the composition, from (0, 0, 0), of every ``CActionRobotMovement2D`` increment
    (its ``poseChange`` mean, as MRPT's ICP-SLAM takes it) before the scan.
``observations``
    bare observations: the odometry pose at a scan is that of the latest
    ``CObservationOdometry`` before it.

Each scan's timestamp (MRPT's ``TTimeStamp``, 100 ns ticks) becomes integer nanoseconds since
the Unix epoch; rays are put in the ROS order (counter-clockwise from ``angle_min =
-aperture/2``, ``angle_increment = aperture/(n-1)``; a left-to-right scan is reversed); a ray
whose MRPT validity flag is cleared, or that is not finite or beyond ``maxRange``, is NaN (a
no return); the laser's ``sensorPose`` (x, y, yaw) is the log's ``sensor_pose``; ``range_min``
is 0 (MRPT scans have none).

Refused, with a ``ValueError`` naming the file and the rawlog entry index: a file that is not
a rawlog, or is truncated or corrupt (with the byte offset); an entry that is not a sensory
frame, action collection or observation; no 2D scans (or none with ``scan_label``); scans of
several sensors and no ``scan_label``; the ray count, aperture, scan direction, maxRange or
sensor pose changing mid-log; a scan without a timestamp, or not after the previous one
(timestamps going backwards, or equal); odometry missing for a stretch: a scan with no
odometry entry since the previous scan (in the observations layout, also a scan before the
first ``CObservationOdometry``). There is no option to skip such a stretch: a replay through
it would integrate no motion and build a silently wrong map. A missing file raises
``FileNotFoundError``.

:func:`simplemap_to_occupancy_grid` inserts the (pose, scan) pairs of an MRPT simplemap into
MRPT's occupancy grid (with the grid's ray-spacing work-around) and returns an
``OccupancyGrid``; :func:`gtsom_nav.io.ros_map.write_ros_map` writes it as a ROS map.

:func:`replay` runs a ScanLog through a fresh ``GridMapper`` in C++ (``_core.replay_scans``),
exactly as calling ``GridMapper.update`` per scan with :func:`range_scans` and
``ScanLog.odometry_increments()`` does, and returns its trajectory and time per scan.
"""

from __future__ import annotations

import errno
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from gtsom_nav import _core
from gtsom_nav._core import GridMapperParams, OccupancyGrid, RangeScan
from gtsom_nav.io.scan_log import ScanLog

__all__ = [
    "mrpt_icp_slam_trajectory",
    "range_scans",
    "read_rawlog",
    "replay",
    "simplemap_to_occupancy_grid",
    "write_rawlog",
]


def _existing(path: str | os.PathLike[str]) -> str:
    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(errno.ENOENT, "no such file", str(path))
    return str(p)


def read_rawlog(path: str | os.PathLike[str], *, scan_label: str | None = None) -> ScanLog:
    """The 2D laser scans of the MRPT rawlog at ``path`` (plain or gzip) as a ScanLog (module
    docstring: layouts, conventions, refusals). ``scan_label`` selects one sensor's scans
    (MRPT's ``sensorLabel``); None takes the only one the log has."""
    src = _existing(path)
    a = _core.read_rawlog_arrays(src, scan_label or "")
    return ScanLog.from_arrays(
        src,
        a["stamps_ns"],
        a["ranges"],
        angle_min=a["angle_min"],
        angle_increment=a["angle_increment"],
        range_min=0.0,
        range_max=a["range_max"],
        odometry=a["odometry"],
        sensor_pose=a["sensor_pose"],
    )


def simplemap_to_occupancy_grid(
    path: str | os.PathLike[str], resolution: float = 0.05
) -> OccupancyGrid:
    """The MRPT simplemap at ``path`` (``.simplemap`` or ``.simplemap.gz``: pose + scan pairs)
    inserted into MRPT's occupancy grid at ``resolution`` metres per cell: each scan at its
    pose, no returns inserting nothing, the grid's aperture/(n-1) ray-spacing work-around
    applied. Cells never observed are 0.5."""
    return _core.simplemap_to_occupancy_grid(_existing(path), float(resolution))


def mrpt_icp_slam_trajectory(
    path: str | os.PathLike[str], ini_path: str | os.PathLike[str], *, scan_label: str | None = None
) -> dict[str, npt.NDArray[np.float64]]:
    """MRPT's own ICP-SLAM (``CMetricMapBuilderICP``) over the rawlog at ``path``, configured
    from the icp-slam ini file ``ini_path`` as MRPT's icp-slam application does: ``poses``
    (N, 3), the builder's estimate after each scan :func:`read_rawlog` keeps, and ``seconds``
    (N,), its time per scan."""
    return _core.mrpt_icp_slam_trajectory(_existing(path), _existing(ini_path), scan_label or "")


def range_scans(log: ScanLog) -> Iterator[RangeScan]:
    """Each scan of ``log`` as a RangeScan for ``GridMapper.update``
    (:meth:`ScanLog.range_scan`)."""
    return (log.range_scan(i) for i in range(len(log)))


def replay(log: ScanLog, params: GridMapperParams | None = None) -> dict[str, Any]:
    """``log`` through a fresh ``GridMapper(params)`` (default parameters when None), in C++:
    ``reset_episode`` at the first odometry pose with scan 0, then one ``update`` per scan with
    its odometry increment. Returns ``poses`` (N, 3), the estimate after each scan, and
    ``seconds`` (N,), each step's time."""
    start = tuple(float(v) for v in log.odometry[0])
    return _core.replay_scans(
        params if params is not None else GridMapperParams(),
        log.ranges,
        log.angle_min,
        log.angle_increment,
        log.range_max,
        log.odometry_increments(),
        sensor_pose=list(log.sensor_pose),
        start=list(start),
    )


def write_rawlog(
    log: ScanLog, path: str | os.PathLike[str], *, layout: str = "actions", label: str = "LASER"
) -> None:
    """Write ``log`` as an MRPT rawlog that :func:`read_rawlog` reads back: the ``actions``
    layout (a sensory frame per scan, the odometry increments as CActionRobotMovement2D
    between them) or the ``observations`` layout (a CObservationOdometry with the absolute
    pose before each scan). Stamps are kept to MRPT's 100 ns resolution."""
    _core.write_rawlog(
        os.fspath(path),
        layout,
        list(range_scans(log)),
        [int(t) for t in log.stamps_ns],
        log.odometry,
        label=label,
    )
