"""ROS 1 and ROS 2 bags as :class:`~gtsom_nav.io.scan_log.ScanLog`: :func:`read_bag` and
:func:`write_ros2_bag`, through the ``rosbags`` package (pure Python, no ROS install; the
``ros`` extra: ``pip install 'gtsom-nav[ros]'``), imported on first use.

Reading (docs/design.md, "Reading bags"):

- Scans: one ``sensor_msgs/LaserScan`` topic (``scan_topic``, or the only one in the bag).
  A scan's time is its header stamp (the bag's receive time when the stamp is zero). Rays
  run counter-clockwise from ``angle_min`` (a clockwise scan, ``angle_increment < 0``, is
  reversed). inf, NaN and readings outside [range_min, range_max] become NaN, "no return".
- Odometry: one ``nav_msgs/Odometry`` topic (``odom_topic``, or the only one), its
  ``pose.pose`` of ``child_frame_id`` in ``header.frame_id``; without one, the
  ``odom`` -> ``base_link`` transforms of /tf (REP 105). The pose at a scan's time is
  interpolated linearly (x, y; the heading along the shorter arc) between the two odometry
  messages around it; a scan at a message's own stamp takes that pose exactly. A scan before
  the first or after the last odometry message, or between two that are more than
  ``max_odom_gap`` seconds apart (0.5 s by default: a lost stretch), is an error naming the
  scan topic and message index, or dropped with ``skip_gaps=True`` (counted in ``notes``).
- Laser offset: the ``base_link`` -> laser-frame transform from /tf_static (the chain
  composed, planar: x, y, yaw; a tilted mount is an error). Without one the offset is zero
  and the log's ``notes`` say so.

Bad input is a ``ValueError`` naming the file, the topic and the message index: no scans,
ray count or geometry changing mid-log, stamps going backwards, a topic of an unexpected
type, a truncated or corrupt file.

Writing: :func:`write_ros2_bag` writes /scan, /odom, /tf (odom -> base) at every scan's stamp
and /tf_static (base -> laser) once, with the log's frame ids; reading it back gives the same
log bit for bit (the canonical numbers of ScanLog). The messages are built in
:mod:`gtsom_nav.io.ros_msgs`.
"""

from __future__ import annotations

import math
import os
import stat
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np

from gtsom_nav.io.ros_msgs import (
    LASER_SCAN,
    ODOMETRY,
    STORAGES,
    TF_MESSAGE,
    Ros2BagWriter,
    ros_messages,
    rosbags_modules,
    write_ros2_bag,
)
from gtsom_nav.io.scan_log import MAX_SCANS, ScanLog, ScanStream, yaw_from_quaternion

__all__ = [
    "LASER_SCAN",
    "ODOMETRY",
    "STORAGES",
    "TF_MESSAGE",
    "BagError",
    "Ros2BagWriter",
    "read_bag",
    "ros_messages",
    "rosbags_modules",
    "stream_bag",
    "write_ros2_bag",
]

#: The longest stretch between two odometry messages a scan may fall in, seconds.
MAX_ODOM_GAP = 0.5
#: The tilt of the laser's mount beyond which it is not a planar scanner, radians.
MAX_TILT = 0.05


def _stamp_ns(stamp: Any) -> int:
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def _frame(name: str) -> str:
    """A frame id without ROS 1's leading slash (tf2 ignores it too)."""
    return name.lstrip("/")


class BagError(ValueError):
    """A bag that cannot be read as a log: the message names the file, and where there is one,
    the topic and the message index."""


def _bag_files(path: Path) -> list[Path]:
    """The files rosbags opens for the bag at ``path``: the file itself, or a ROS 2 bag
    folder's metadata.yaml and its storage files."""
    if not path.is_dir():
        return [path]
    storage = sorted(p for p in path.iterdir() if p.suffix in (".mcap", ".db3"))
    return [path / "metadata.yaml", *storage]


def _check_regular(file: Path) -> None:
    """Refuse a bag file that is not a regular file: a FIFO blocks its reader forever, a link
    to /dev/zero reads without end. (A missing metadata.yaml is rosbags's to report.)"""
    try:
        mode = file.stat().st_mode  # follows links: what the reader would open
    except FileNotFoundError:
        return
    except OSError as e:
        raise BagError(f"{file}: cannot read it ({e.strerror or e})") from None
    if not stat.S_ISREG(mode):
        kind = (
            "a FIFO"
            if stat.S_ISFIFO(mode)
            else "a device"
            if stat.S_ISCHR(mode) or stat.S_ISBLK(mode)
            else "a socket"
            if stat.S_ISSOCK(mode)
            else "a folder"
            if stat.S_ISDIR(mode)
            else "not a regular file"
        )
        raise BagError(f"{file}: is {kind}, not a regular file; a bag must be one")


class _Bag:
    """An open bag whose every rosbags failure becomes a ValueError naming the file."""

    def __init__(self, path: Path):
        self.path = path
        rosbags = rosbags_modules()
        self.rosbags = rosbags
        store = rosbags.typesys.get_typestore(rosbags.typesys.Stores.ROS2_HUMBLE)
        if not path.exists():
            raise FileNotFoundError(2, "No such file or directory", str(path))
        for file in _bag_files(path):
            _check_regular(file)
        if path.suffix == ".mcap" or path.is_dir():
            from gtsom_nav.io.mcap_check import check_mcap_crcs

            for file in _bag_files(path):
                if file.suffix == ".mcap":
                    check_mcap_crcs(file)
        try:
            self.reader = rosbags.highlevel.AnyReader([path], default_typestore=store)
            self.reader.open()
        except Exception as e:  # rosbags raises many kinds on a damaged file
            raise self.error(f"not a readable ROS bag ({type(e).__name__}: {e})") from None

    def error(self, what: str) -> BagError:
        return BagError(f"{self.path}: {what}")

    def close(self) -> None:
        try:
            self.reader.close()
        except Exception:  # closing a damaged bag may fail again; the first error counts
            pass

    def topics(self) -> dict[str, str]:
        return {c.topic: c.msgtype for c in self.reader.connections}

    def messages(self, topic: str) -> Iterator[tuple[int, int, Any]]:
        """(index on the topic, bag time ns, message) of every message of ``topic``."""
        connections = [c for c in self.reader.connections if c.topic == topic]
        index = 0
        try:
            for connection, time_ns, raw in self.reader.messages(connections=connections):
                try:
                    message = self.reader.deserialize(raw, connection.msgtype)
                except Exception as e:
                    raise self.error(
                        f"{topic} message {index}: cannot decode it as {connection.msgtype} "
                        f"({type(e).__name__}: {e})"
                    ) from None
                yield index, int(time_ns), message
                index += 1
        except BagError:
            raise
        except Exception as e:  # truncated chunk, bad compression, damaged database...
            raise self.error(
                f"{topic} message {index}: the file is damaged or truncated "
                f"({type(e).__name__}: {e})"
            ) from None


#: The topic a bag's messages of a type are read from when it holds several (REP 105 names).
STANDARD_TOPICS = {LASER_SCAN: "/scan", ODOMETRY: "/odom"}


def _pick_topic(bag: _Bag, wanted: str | None, msgtype: str, option: str) -> str | None:
    """The topic of ``msgtype``: ``wanted`` (checked), else the only one, else the one of the
    standard name among several (``/scan``, ``/odom``: a bag of ``run --record`` has
    ``/ground_truth`` beside ``/odom``); None when there is none; ValueError when several
    could be it."""
    topics = bag.topics()
    if wanted is not None:
        if wanted not in topics:
            listed = ", ".join(f"{t} ({m})" for t, m in sorted(topics.items())) or "none"
            raise bag.error(f"no topic {wanted} ({option}); the bag's topics: {listed}")
        if topics[wanted] != msgtype:
            raise bag.error(f"topic {wanted} has type {topics[wanted]}, not {msgtype}")
        return wanted
    candidates = sorted(t for t, m in topics.items() if m == msgtype)
    standard = STANDARD_TOPICS.get(msgtype)
    if len(candidates) > 1 and standard in candidates:
        return standard
    if len(candidates) > 1:
        raise bag.error(
            f"{len(candidates)} {msgtype} topics ({', '.join(candidates)}): choose one with "
            f"{option}"
        )
    return candidates[0] if candidates else None


def _scans(bag: _Bag, topic: str, *, with_ranges: bool = True) -> dict[str, Any]:
    """The scans of ``topic``: stamps, geometry, frame and (``with_ranges``) the (N, R)
    float32 ranges, counter-clockwise. Without them, memory is a few numbers per scan: the
    ranges are read again, a scan at a time, by :func:`_ranges_of`."""
    count = sum(c.msgcount for c in bag.reader.connections if c.topic == topic)
    if count > MAX_SCANS:  # from the bag's index: refused before a message is read
        raise bag.error(f"{topic}: {count} scans, more than the {MAX_SCANS} a log may hold")
    stamps: list[int] = []
    rows: list[np.ndarray] = []
    geometry: tuple[float, ...] | None = None
    frame = ""
    for i, time_ns, msg in bag.messages(topic):
        where = f"{topic} message {i}"
        if i >= MAX_SCANS:
            raise bag.error(f"{where}: more than the {MAX_SCANS} scans a log may hold")
        ranges = np.asarray(msg.ranges, dtype=np.float32)
        if ranges.size < 2:
            raise bag.error(f"{where}: {ranges.size} rays; a scan needs at least 2")
        g = (
            float(msg.angle_min),
            float(msg.angle_increment),
            float(msg.range_min),
            float(msg.range_max),
            ranges.size,
        )
        if geometry is None:
            geometry, frame = g, _frame(msg.header.frame_id)
            if not all(math.isfinite(v) for v in g) or g[1] == 0.0:
                raise bag.error(
                    f"{where}: angle_min, angle_increment and the range limits "
                    f"must be finite and angle_increment non-zero, got {g[:4]}"
                )
        elif g[4] != geometry[4]:
            raise bag.error(f"{where}: {g[4]} rays, but the scans before it have {geometry[4]}")
        elif g != geometry:
            raise bag.error(
                f"{where}: scan geometry (angle_min, angle_increment, range_min, range_max) "
                f"{g[:4]} differs from the first scan's {geometry[:4]}"
            )
        stamp = _stamp_ns(msg.header.stamp) or time_ns
        if stamps and stamp <= stamps[-1]:
            raise bag.error(
                f"{where}: header stamp {stamp} ns is not after the previous scan's "
                f"{stamps[-1]} ns (timestamps going backwards)"
            )
        stamps.append(stamp)
        if with_ranges:
            rows.append(ranges)
    if geometry is None:
        raise bag.error(f"{topic}: the topic holds no scans")
    angle_min, increment, range_min, range_max, n = geometry
    reverse = increment < 0.0
    if reverse:  # clockwise: reverse, so that rays run counter-clockwise
        angle_min, increment = angle_min + (n - 1) * increment, -increment
    out = {
        "stamps": np.array(stamps, dtype=np.int64),
        "angle_min": angle_min,
        "angle_increment": increment,
        "range_min": range_min,
        "range_max": range_max,
        "frame": frame,
        "reverse": reverse,
        "n_rays": int(n),
    }
    if with_ranges:
        ranges = np.vstack(rows)
        out["ranges"] = ranges[:, ::-1] if reverse else ranges
    return out


def _ranges_of(bag: _Bag, topic: str, reverse: bool) -> Iterator[np.ndarray]:
    """The float32 ranges of each scan of ``topic``, counter-clockwise (:func:`_scans` has
    checked them)."""
    for _, _, msg in bag.messages(topic):
        ranges = np.asarray(msg.ranges, dtype=np.float32)
        yield ranges[::-1] if reverse else ranges


def _planar(bag: _Bag, where: str, q: Any) -> float:
    try:
        yaw = yaw_from_quaternion(float(q.x), float(q.y), float(q.z), float(q.w))
    except ValueError as e:
        raise bag.error(f"{where}: {e}") from None
    tilt = 2.0 * math.asin(min(1.0, math.hypot(float(q.x), float(q.y))))
    if tilt > MAX_TILT:
        raise bag.error(
            f"{where}: the rotation tilts {tilt:.3f} rad out of the plane; "
            "only planar (x, y, yaw) poses are supported"
        )
    return yaw


def _odometry_topic(bag: _Bag, topic: str) -> tuple[np.ndarray, np.ndarray, str, str]:
    """(stamps ns, poses (x, y, yaw), odom frame, base frame) of an Odometry topic."""
    stamps: list[int] = []
    poses: list[tuple[float, float, float]] = []
    frames = ("odom", "base_link")
    for i, time_ns, msg in bag.messages(topic):
        where = f"{topic} message {i}"
        stamp = _stamp_ns(msg.header.stamp) or time_ns
        if stamps and stamp < stamps[-1]:
            raise bag.error(
                f"{where}: header stamp {stamp} ns is before the previous "
                f"message's {stamps[-1]} ns (timestamps going backwards)"
            )
        p = msg.pose.pose
        pose = (float(p.position.x), float(p.position.y), _planar(bag, where, p.orientation))
        if not all(math.isfinite(v) for v in pose):
            raise bag.error(f"{where}: the pose is not finite")
        if not stamps:
            frames = (
                _frame(msg.header.frame_id) or "odom",
                _frame(msg.child_frame_id) or "base_link",
            )
        stamps.append(stamp)
        poses.append(pose)
    if not stamps:
        raise bag.error(f"{topic}: the odometry topic holds no messages")
    return np.array(stamps, dtype=np.int64), np.array(poses), frames[0], frames[1]


def _transforms(bag: _Bag, topic: str) -> Iterator[tuple[int, int, Any]]:
    """(message index, stamp ns, TransformStamped) of every transform on a TFMessage topic."""
    for i, time_ns, msg in bag.messages(topic):
        for t in msg.transforms:
            yield i, _stamp_ns(t.header.stamp) or time_ns, t


def _tf_odometry(
    bag: _Bag, topic: str, odom_frame: str, base_frame: str
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(stamps ns, poses, the /tf message index of each) of the odom -> base transforms."""
    stamps: list[int] = []
    poses: list[tuple[float, float, float]] = []
    indices: list[int] = []
    for i, stamp, t in _transforms(bag, topic):
        if _frame(t.header.frame_id) != odom_frame or _frame(t.child_frame_id) != base_frame:
            continue
        where = f"{topic} message {i}"
        if stamps and stamp < stamps[-1]:
            raise bag.error(
                f"{where}: {odom_frame} -> {base_frame} stamp {stamp} ns is before "
                f"the previous one's {stamps[-1]} ns (timestamps going backwards)"
            )
        tr = t.transform
        stamps.append(stamp)
        indices.append(i)
        poses.append(
            (float(tr.translation.x), float(tr.translation.y), _planar(bag, where, tr.rotation))
        )
    if not stamps:
        raise bag.error(
            f"{topic}: no {odom_frame} -> {base_frame} transform (and no "
            "nav_msgs/Odometry topic): no odometry to read"
        )
    return np.array(stamps, dtype=np.int64), np.array(poses), np.array(indices)


def _sensor_pose(bag: _Bag, topic: str | None, base: str, laser: str) -> tuple[tuple, str | None]:
    """The laser's (x, y, yaw) on the robot from the static transforms, and a note when there
    is none."""
    if laser == base:
        return (0.0, 0.0, 0.0), None
    parent: dict[str, tuple[str, Any, str]] = {}
    if topic is not None:
        for i, _, t in _transforms(bag, topic):
            parent[_frame(t.child_frame_id)] = (
                _frame(t.header.frame_id),
                t.transform,
                f"{topic} message {i}",
            )
    chain: list[tuple[Any, str]] = []
    frame = laser
    while frame != base and frame in parent and len(chain) <= len(parent):
        up, transform, where = parent[frame]
        chain.append((transform, where))
        frame = up
    if frame != base:
        return (0.0, 0.0, 0.0), (
            f"no static transform {base} -> {laser} (/tf_static): the laser's pose on the robot "
            "is taken as (0, 0, 0)"
        )
    x = y = yaw = 0.0
    for transform, where in reversed(chain):  # base first: pose = pose (+) link
        lx, ly = float(transform.translation.x), float(transform.translation.y)
        lyaw = _planar(bag, where, transform.rotation)
        c, s = math.cos(yaw), math.sin(yaw)
        x, y, yaw = x + c * lx - s * ly, y + s * lx + c * ly, yaw + lyaw
    return (x, y, math.remainder(yaw, 2.0 * math.pi)), None


def _interpolate(
    bag: _Bag,
    scans: dict[str, Any],
    scan_topic: str,
    odom_stamps: np.ndarray,
    odom_poses: np.ndarray,
    odom_topic: str,
    odom_index: np.ndarray,
    max_gap_ns: int,
    skip_gaps: bool,
) -> tuple[np.ndarray, np.ndarray]:
    """The odometry pose at every scan's stamp (module docstring), and which scans keep."""
    out = np.empty((len(scans["stamps"]), 3))
    keep = np.ones(len(scans["stamps"]), dtype=bool)
    for k, t in enumerate(scans["stamps"].tolist()):
        j = int(np.searchsorted(odom_stamps, t, side="right")) - 1  # last message at or before t
        if j >= 0 and odom_stamps[j] == t:
            out[k] = odom_poses[j]
            continue
        problem = None
        if j < 0 or j + 1 >= len(odom_stamps):
            problem = (
                f"no odometry on {odom_topic} around it (odometry from "
                f"{odom_stamps[0]} to {odom_stamps[-1]} ns)"
            )
        elif odom_stamps[j + 1] - odom_stamps[j] > max_gap_ns:
            gap = (odom_stamps[j + 1] - odom_stamps[j]) * 1e-9
            problem = (
                f"{odom_topic} messages {odom_index[j]} and {odom_index[j + 1]} around it are "
                f"{gap:.3f} s apart, "
                f"more than max_odom_gap = {max_gap_ns * 1e-9:g} s (odometry missing)"
            )
        if problem is not None:
            if skip_gaps:
                keep[k] = False
                continue
            raise bag.error(
                f"{scan_topic} message {k} (stamp {t} ns): {problem}; "
                "skip such scans with skip_gaps=True (--skip-gaps)"
            )
        a, b = odom_poses[j], odom_poses[j + 1]
        w = (t - odom_stamps[j]) / (odom_stamps[j + 1] - odom_stamps[j])
        dyaw = math.remainder(b[2] - a[2], 2.0 * math.pi)
        out[k] = (
            a[0] + w * (b[0] - a[0]),
            a[1] + w * (b[1] - a[1]),
            math.remainder(a[2] + w * dyaw, 2.0 * math.pi),
        )
    return out, keep


def read_bag(
    path: str | os.PathLike[str],
    *,
    scan_topic: str | None = None,
    odom_topic: str | None = None,
    tf_topic: str = "/tf",
    tf_static_topic: str = "/tf_static",
    odom_frame: str = "odom",
    base_frame: str = "base_link",
    max_odom_gap: float = MAX_ODOM_GAP,
    skip_gaps: bool = False,
) -> ScanLog:
    """A ROS 1 bag (``.bag``) or ROS 2 bag (a folder, sqlite3 or MCAP) as a ScanLog (the module
    docstring gives the conventions). ``scan_topic`` and ``odom_topic`` default to the only
    LaserScan and Odometry topics; without an Odometry topic the ``odom_frame`` ->
    ``base_frame`` transforms on ``tf_topic`` are the odometry (with one, its own frame ids
    are used). ``max_odom_gap``: seconds; ``skip_gaps``: drop the scans without odometry
    instead of raising."""
    options: dict[str, Any] = dict(
        scan_topic=scan_topic,
        odom_topic=odom_topic,
        tf_topic=tf_topic,
        tf_static_topic=tf_static_topic,
        odom_frame=odom_frame,
        base_frame=base_frame,
        max_odom_gap=max_odom_gap,
        skip_gaps=skip_gaps,
    )
    parts, scans = _read_parts(Path(path), with_ranges=True, **options)
    return ScanLog.from_arrays(
        str(path), parts.pop("stamps_ns"), scans["ranges"][parts.pop("keep")], **parts
    )


def stream_bag(path: str | os.PathLike[str], **options: Any) -> ScanStream:
    """The bag at ``path`` as a :class:`~gtsom_nav.io.scan_log.ScanStream`: what
    :func:`read_bag` reads (same options, same checks, same numbers), but the ranges are not
    held: :meth:`ScanStream.ranges_blocks` reads them again from the bag, a block of scans at
    a time. Memory: the stamps and odometry (32 bytes a scan), not the scans."""
    bag_path = Path(path)
    parts, scans = _read_parts(bag_path, with_ranges=False, **options)
    keep = parts.pop("keep")
    topic, reverse = scans["topic"], scans["reverse"]

    def rows() -> Iterator[np.ndarray]:
        bag = _Bag(bag_path)
        try:
            for k, ranges in enumerate(_ranges_of(bag, topic, reverse)):
                if k >= keep.size:
                    raise bag.error(f"{topic}: the bag changed while it was read")
                if keep[k]:
                    yield ranges
        finally:
            bag.close()

    return ScanStream(str(path), parts.pop("stamps_ns"), rows, n_rays=scans["n_rays"], **parts)


def _read_parts(
    path: Path,
    *,
    with_ranges: bool,
    scan_topic: str | None = None,
    odom_topic: str | None = None,
    tf_topic: str = "/tf",
    tf_static_topic: str = "/tf_static",
    odom_frame: str = "odom",
    base_frame: str = "base_link",
    max_odom_gap: float = MAX_ODOM_GAP,
    skip_gaps: bool = False,
) -> tuple[dict[str, Any], dict[str, Any]]:
    """Everything :func:`read_bag` reads but the ranges (unless ``with_ranges``): the
    ScanLog.from_arrays keywords plus ``stamps_ns`` and ``keep`` (which scans have odometry),
    and the scans' dict (:func:`_scans`, with ``topic``)."""
    if not max_odom_gap > 0.0:
        raise ValueError(f"max_odom_gap must be > 0 seconds, got {max_odom_gap}")
    bag = _Bag(path)
    try:
        topic = _pick_topic(bag, scan_topic, LASER_SCAN, "scan_topic")
        if topic is None:
            listed = ", ".join(f"{t} ({m})" for t, m in sorted(bag.topics().items())) or "none"
            raise bag.error(f"no {LASER_SCAN} topic (no scans); the bag's topics: {listed}")
        odom = _pick_topic(bag, odom_topic, ODOMETRY, "odom_topic")
        topics = bag.topics()
        for name in (tf_topic, tf_static_topic):
            if name in topics and topics[name] != TF_MESSAGE:
                raise bag.error(f"topic {name} has type {topics[name]}, not {TF_MESSAGE}")
        scans = _scans(bag, topic, with_ranges=with_ranges)
        scans["topic"] = topic
        if odom is not None:
            odom_stamps, odom_poses, odom_frame, base_frame = _odometry_topic(bag, odom)
            odom_index = np.arange(len(odom_stamps))
            source = odom
        elif tf_topic in topics:
            odom_stamps, odom_poses, odom_index = _tf_odometry(
                bag, tf_topic, odom_frame, base_frame
            )
            source = f"{tf_topic} ({odom_frame} -> {base_frame})"
        else:
            raise bag.error(f"no {ODOMETRY} topic and no {tf_topic}: no odometry to read")
        static = tf_static_topic if tf_static_topic in topics else None
        laser = scans["frame"] or "laser"
        sensor_pose, note = _sensor_pose(bag, static, base_frame, laser)
        poses, keep = _interpolate(
            bag,
            scans,
            topic,
            odom_stamps,
            odom_poses,
            source,
            odom_index,
            round(max_odom_gap * 1e9),
            skip_gaps,
        )
    finally:
        bag.close()
    notes = [note] if note else []
    if not keep.all():
        notes.append(
            f"{int((~keep).sum())} of {keep.size} scans on {topic} skipped: no "
            f"odometry around them (skip_gaps)"
        )
        if not keep.any():
            raise bag.error(f"{topic}: every scan falls outside the odometry ({source})")
    parts = {
        "stamps_ns": scans["stamps"][keep],
        "keep": keep,
        "angle_min": scans["angle_min"],
        "angle_increment": scans["angle_increment"],
        "range_min": scans["range_min"],
        "range_max": scans["range_max"],
        "odometry": poses[keep],
        "sensor_pose": sensor_pose,
        "frames": {"odom": odom_frame, "base": base_frame, "laser": laser},
        "notes": tuple(notes),
    }
    return parts, scans


# ---- writing ---------------------------------------------------------------------------------
