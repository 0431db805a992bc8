"""One type for every recorded laser log: :class:`ScanLog`, what the readers of MRPT rawlogs and
of ROS 1 / ROS 2 bags return and what ``gtsom-nav replay`` and the converters take.

A log is N laser scans of one sensor, each with its timestamp and the robot's odometry pose
at that time, plus the sensor's fixed pose on the robot:

``stamps_ns``
    (N,) int64, nanoseconds since the Unix epoch (ROS's ``builtin_interfaces/Time``),
    strictly increasing.
``ranges``
    (N, R) float64, metres, R >= 2 rays. Ray i points at ``angle_min + i * angle_increment``
    in the sensor frame, counter-clockwise (the ROS LaserScan convention). ``NaN`` is "no
    return": the readers turn every invalid reading into NaN (inf, NaN, below ``range_min``,
    above ``range_max``, MRPT's validity flag cleared). A no return is neither a wall nor
    free space: the mapper inserts nothing along that ray. Every other value lies in
    [range_min, range_max].
``odometry``
    (N, 3) float64: the odometry pose (x, y in metres, theta in radians in (-pi, pi]) of the
    robot's base frame in the odometry frame (REP 105's ``odom`` -> ``base_link``) at each
    scan's time. Absolute, not increments: :meth:`ScanLog.odometry_increments` gives those.
``sensor_pose``
    (x, y, yaw) of the laser in the robot's base frame, metres and radians (MRPT's
    ``sensorPose``; ROS's ``base_link`` -> laser transform from /tf_static).

Canonical numbers. Every number of a ScanLog is exactly representable in the ROS messages a
converter writes, so that a log read from a rawlog and the same log read back from the ROS 2
bag written from it are equal bit for bit (and so are the trajectories computed from them):
ranges and the scan geometry are float32 values (LaserScan's fields are float32; MRPT stores
ranges as float too); headings are multiples of 2^-40 rad (:func:`canonical_yaw`), which the
yaw -> quaternion -> yaw round trip of a ROS message gives back exactly once canonicalised
again; timestamps are integer nanoseconds. :meth:`ScanLog.from_arrays` canonicalises; the
constructor checks.

Every problem raises ``ValueError`` naming the log's source, the field and, where there is
one, the scan index.

:meth:`ScanLog.range_scan` is the one place a scan of a log becomes the core's
:class:`~gtsom_nav.RangeScan` (NaN rays as ``valid=False``, the sensor pose as ``sensor_pose=``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import numpy.typing as npt

__all__ = [
    "YAW_QUANTUM",
    "ScanLog",
    "ScanStream",
    "canonical_yaw",
    "quaternion_from_yaw",
    "yaw_from_quaternion",
]

#: At most this many rays per scan (Velodyne-class 2D slices have a few thousand).
MAX_RAYS = 1 << 16
#: The resolution of every heading in a ScanLog, radians (:func:`canonical_yaw`).
YAW_QUANTUM = 2.0**-40
#: At most this many scans per log (about 14 hours at 40 Hz).
MAX_SCANS = 1 << 21


def quaternion_from_yaw(yaw: float) -> tuple[float, float, float, float]:
    """The unit quaternion (x, y, z, w) of a rotation by ``yaw`` radians about +z."""
    half = 0.5 * yaw
    return (0.0, 0.0, math.sin(half), math.cos(half))


#: How far a quaternion's squared norm may be from 1 (tf2's tolerance for a transform: it
#: refuses one beyond it as denormalized). A zero quaternion is no rotation at all: it read as
#: yaw 0.
QUATERNION_NORM_TOLERANCE = 0.01


def yaw_from_quaternion(x: float, y: float, z: float, w: float) -> float:
    """The rotation about +z of a quaternion (x, y, z, w), in (-pi, pi] (the standard ZYX
    reading: the yaw of a quaternion that also tilts is its heading). ValueError for a
    quaternion that is not finite or not of unit norm (x² + y² + z² + w² off 1 by more than
    :data:`QUATERNION_NORM_TOLERANCE`, as tf2 refuses it): the zero quaternion, for one."""
    norm2 = x * x + y * y + z * z + w * w
    if not math.isfinite(norm2) or abs(norm2 - 1.0) > QUATERNION_NORM_TOLERANCE:
        raise ValueError(
            f"the quaternion ({x!r}, {y!r}, {z!r}, {w!r}) is not a rotation: its squared norm "
            f"is {norm2!r}, not 1 (within {QUATERNION_NORM_TOLERANCE})"
        )
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return math.pi if yaw == -math.pi else yaw


def canonical_yaw(yaw: float) -> float:
    """``yaw`` wrapped to (-pi, pi] and rounded to a multiple of :data:`YAW_QUANTUM`
    (2^-40 rad, about 1e-12 rad). The round trip through a quaternion
    (:func:`quaternion_from_yaw`, :func:`yaw_from_quaternion`) is off by at most a few 1e-16
    rad, far less than half a quantum, so a canonical yaw written into a ROS message and read
    back is canonicalised to itself, bit for bit."""
    if not math.isfinite(yaw):
        raise ValueError(f"yaw must be finite, got {yaw}")
    value = math.remainder(yaw, 2.0 * math.pi)
    value = round(value / YAW_QUANTUM) * YAW_QUANTUM
    # The grid points nearest +-pi lie at least 5.7e-13 rad inside: far enough that a round trip
    # cannot wrap them to the other side.
    if value > math.pi:
        value -= YAW_QUANTUM
    elif value <= -math.pi:
        value += YAW_QUANTUM
    return value


def _float32(value: float) -> float:
    return float(np.float32(value))


@dataclass(frozen=True, eq=False)
class ScanLog:
    """N laser scans with their times and odometry poses (the module docstring defines every
    field and its units). Build one with :meth:`from_arrays`; the constructor only checks."""

    source: str  #: where the log was read from (a path), used in error messages
    stamps_ns: npt.NDArray[np.int64]  #: (N,) nanoseconds since the Unix epoch
    ranges: npt.NDArray[np.float64]  #: (N, R) metres, NaN = no return
    angle_min: float  #: angle of ray 0 in the sensor frame, radians (float32 value)
    angle_increment: float  #: angle between consecutive rays, radians, > 0 (float32 value)
    range_min: float  #: shortest valid range, metres, >= 0 (float32 value)
    range_max: float  #: longest valid range, metres, > range_min (float32 value)
    odometry: npt.NDArray[np.float64]  #: (N, 3) odom-frame pose (x m, y m, theta rad)
    sensor_pose: tuple[float, float, float] = (0.0, 0.0, 0.0)  #: laser in base frame (m, m, rad)
    frames: dict[str, str] = field(
        default_factory=lambda: {"odom": "odom", "base": "base_link", "laser": "laser"}
    )  #: the ROS frame ids (REP 105): the odometry, robot base and laser frames
    #: what a reader assumed or dropped (e.g. no /tf_static transform: sensor pose taken as
    #: zero; scans skipped in odometry gaps), one sentence each
    notes: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        self._check()
        for array in (self.stamps_ns, self.ranges, self.odometry):
            array.setflags(write=False)

    # --- construction -------------------------------------------------------------------
    @classmethod
    def from_arrays(
        cls,
        source: str,
        stamps_ns: Any,
        ranges: Any,
        *,
        angle_min: float,
        angle_increment: float,
        range_min: float,
        range_max: float,
        odometry: Any,
        sensor_pose: tuple[float, float, float] = (0.0, 0.0, 0.0),
        frames: dict[str, str] | None = None,
        notes: tuple[str, ...] = (),
    ) -> ScanLog:
        """A log from raw arrays, canonicalised (module docstring): ranges rounded to float32,
        non-finite ones and those outside [range_min, range_max] made NaN; headings through
        :func:`canonical_yaw`; the scan geometry rounded to float32."""
        source = str(source)
        stamps = np.asarray(stamps_ns)
        if stamps.dtype.kind not in "iu":
            raise ValueError(
                f"{source}: stamps_ns must be integers (nanoseconds), got {stamps.dtype}"
            )
        stamps = stamps.astype(np.int64)
        rmin, rmax = _float32(range_min), _float32(range_max)
        values = np.array(ranges, dtype=np.float64)
        if values.ndim == 2:
            values = values.astype(np.float32).astype(np.float64)
            with np.errstate(invalid="ignore"):
                invalid = ~np.isfinite(values) | (values < rmin) | (values > rmax)
            values[invalid] = np.nan
        odom = np.array(odometry, dtype=np.float64)
        if odom.ndim == 2 and odom.shape[1:] == (3,) and np.isfinite(odom).all():
            odom[:, 2] = [canonical_yaw(t) for t in odom[:, 2]]
        sx, sy, syaw = (float(v) for v in sensor_pose)
        return cls(
            source=source,
            stamps_ns=stamps,
            ranges=values,
            angle_min=_float32(angle_min),
            angle_increment=_float32(angle_increment),
            range_min=rmin,
            range_max=rmax,
            odometry=odom,
            sensor_pose=(sx, sy, canonical_yaw(syaw) if math.isfinite(syaw) else syaw),
            frames=dict(frames)
            if frames is not None
            else {"odom": "odom", "base": "base_link", "laser": "laser"},
            notes=tuple(notes),
        )

    def _check(self) -> None:
        def fail(what: str) -> None:
            raise ValueError(f"{self.source}: {what}")

        stamps, ranges, odom = self.stamps_ns, self.ranges, self.odometry
        if not isinstance(stamps, np.ndarray) or stamps.dtype != np.int64 or stamps.ndim != 1:
            fail("stamps_ns must be a 1-D int64 array")
        n = stamps.shape[0]
        if n == 0:
            fail("the log holds no scans")
        if n > MAX_SCANS:
            fail(f"{n} scans, more than the {MAX_SCANS} a log may hold")
        steps = np.diff(stamps)
        if (steps <= 0).any():
            i = int(np.argmax(steps <= 0)) + 1
            fail(
                f"scan {i}: timestamp {stamps[i]} ns is not after scan {i - 1}'s {stamps[i - 1]} ns"
            )
        if not isinstance(ranges, np.ndarray) or ranges.dtype != np.float64 or ranges.ndim != 2:
            fail("ranges must be a 2-D float64 array (scans x rays)")
        if ranges.shape[0] != n:
            fail(f"ranges has {ranges.shape[0]} scans, stamps_ns {n}")
        if not 2 <= ranges.shape[1] <= MAX_RAYS:
            fail(f"{ranges.shape[1]} rays per scan, outside [2, {MAX_RAYS}]")
        for name in ("angle_min", "angle_increment", "range_min", "range_max"):
            value = getattr(self, name)
            if not isinstance(value, float) or not math.isfinite(value):
                fail(f"{name} must be a finite float, got {value!r}")
            if _float32(value) != value:
                fail(
                    f"{name} {value!r} is not a float32 value (build logs with ScanLog.from_arrays)"
                )
        if not self.angle_increment > 0.0:
            fail(
                f"angle_increment must be > 0 (rays counter-clockwise), got {self.angle_increment}"
            )
        if self.angle_increment * (ranges.shape[1] - 1) > 2.0 * math.pi + 1e-6:
            fail(f"{ranges.shape[1]} rays of {self.angle_increment} rad span more than a full turn")
        if not 0.0 <= self.range_min < self.range_max:
            fail(f"need 0 <= range_min < range_max, got {self.range_min} and {self.range_max}")
        valid = ranges[~np.isnan(ranges)]
        if valid.size and (
            not np.isfinite(valid).all()
            or valid.min() < self.range_min
            or valid.max() > self.range_max
        ):
            i = int(np.argmax(((ranges < self.range_min) | (ranges > self.range_max)).any(axis=1)))
            fail(
                f"scan {i}: a range outside [range_min, range_max] that is not NaN"
                " (build logs with ScanLog.from_arrays)"
            )
        if not isinstance(odom, np.ndarray) or odom.dtype != np.float64 or odom.shape != (n, 3):
            fail(f"odometry must be a float64 array of shape ({n}, 3)")
        bad = ~np.isfinite(odom).all(axis=1)
        if bad.any():
            fail(f"scan {int(np.argmax(bad))}: odometry pose is not finite")
        far = (np.abs(odom[:, :2]) > 1.0e5).any(axis=1)
        if far.any():
            fail(f"scan {int(np.argmax(far))}: odometry position beyond 1e5 m")
        for i, theta in enumerate(odom[:, 2]):
            if canonical_yaw(float(theta)) != theta:
                fail(
                    f"scan {i}: odometry heading {theta!r} is not canonical"
                    " (build logs with ScanLog.from_arrays)"
                )
        if len(self.sensor_pose) != 3 or not all(math.isfinite(v) for v in self.sensor_pose):
            fail(f"sensor_pose must be three finite numbers, got {self.sensor_pose!r}")
        if canonical_yaw(self.sensor_pose[2]) != self.sensor_pose[2]:
            fail(f"sensor_pose yaw {self.sensor_pose[2]!r} is not canonical")
        if not all(isinstance(note, str) for note in self.notes):
            fail(f"notes must be strings, got {self.notes!r}")
        if set(self.frames) != {"odom", "base", "laser"} or not all(
            isinstance(v, str) and v for v in self.frames.values()
        ):
            fail(
                "frames must name 'odom', 'base' and 'laser' with non-empty strings,"
                f" got {self.frames!r}"
            )

    # --- reading ------------------------------------------------------------------------
    def __len__(self) -> int:
        return int(self.stamps_ns.shape[0])

    @property
    def n_rays(self) -> int:
        """Rays per scan."""
        return int(self.ranges.shape[1])

    @property
    def stamps(self) -> npt.NDArray[np.float64]:
        """(N,) seconds since the first scan."""
        return (self.stamps_ns - self.stamps_ns[0]).astype(np.float64) * 1e-9

    @property
    def angle_max(self) -> float:
        """The angle of the last ray, radians (LaserScan's ``angle_max``; a float32 value)."""
        return _float32(self.angle_min + (self.n_rays - 1) * self.angle_increment)

    @property
    def needs_valid_flags(self) -> bool:
        """Whether some ray is a no return (NaN), which only ``RangeScan(valid=...)`` conveys."""
        return bool(np.isnan(self.ranges).any())

    def range_scan(self, i: int) -> Any:
        """Scan ``i`` as the core's :class:`~gtsom_nav.RangeScan`, as ``GridMapper.update``
        takes it: every NaN (no return) flagged ``valid=False`` with range 0 (ignored; a scan
        without one has no flags, exactly as the simulator's), the scan geometry, and the
        laser's pose on the robot as ``sensor_pose``."""
        if not -len(self) <= i < len(self):
            raise IndexError(f"{self.source}: scan {i} out of range (the log has {len(self)})")
        return _range_scan(self, self.ranges[i])

    def ranges_blocks(self, block: int = 1024) -> Any:
        """(k, n_rays) blocks of :attr:`ranges`, in order (the interface of
        :class:`ScanStream`, which reads them as it goes)."""
        for start in range(0, len(self), block):
            yield self.ranges[start : start + block]

    def range_scan_of(self, ranges: np.ndarray) -> Any:
        """One row of ranges as the core's RangeScan (as :meth:`range_scan`)."""
        return _range_scan(self, ranges)

    def odometry_increments(self) -> npt.NDArray[np.float64]:
        """(N, 3): the odometry motion since the previous scan, in the robot frame of the
        previous pose (dx forward, dy left, metres; dtheta radians), as ``GridMapper.update``
        takes it. Row 0 is zero."""
        odom = self.odometry
        out = np.zeros_like(odom)
        if len(self) > 1:
            d = odom[1:, :2] - odom[:-1, :2]
            c, s = np.cos(odom[:-1, 2]), np.sin(odom[:-1, 2])
            out[1:, 0] = c * d[:, 0] + s * d[:, 1]
            out[1:, 1] = -s * d[:, 0] + c * d[:, 1]
            out[1:, 2] = np.remainder(odom[1:, 2] - odom[:-1, 2] + np.pi, 2.0 * np.pi) - np.pi
        return out

    def __repr__(self) -> str:
        span = self.stamps[-1]
        return (
            f"ScanLog({self.source!r}: {len(self)} scans of {self.n_rays} rays over {span:.1f} s, "
            f"range {self.range_min:g}-{self.range_max:g} m)"
        )


def _canonical_ranges(block: np.ndarray, range_min: float, range_max: float) -> np.ndarray:
    """Rows of ranges as :meth:`ScanLog.from_arrays` canonicalises them (float32 values;
    non-finite and out-of-range readings NaN), float64."""
    values = np.asarray(block, dtype=np.float64).astype(np.float32).astype(np.float64)
    with np.errstate(invalid="ignore"):
        invalid = ~np.isfinite(values) | (values < range_min) | (values > range_max)
    values[invalid] = np.nan
    return values


class ScanStream:
    """A laser log whose ranges are read when needed, a block of scans at a time, instead of
    held (a bag of 10^6 scans of 361 rays is 2.9 GB of float64 ranges): what a replay needs
    to keep memory bounded by the map and the trajectory, not by the log. It has every field
    and method of :class:`ScanLog` but ``ranges`` (the stamps and the odometry, 32 bytes a
    scan, are held), and :meth:`ranges_blocks` instead. The numbers are those ScanLog holds
    for the same log (the same canonicalisation), checked as ScanLog checks them: the scan
    geometry, the stamps and the odometry when built, each block's rays as it is read.

    ``rows`` is a callable returning a fresh iterator over the scans' raw ranges (one array of
    ``n_rays`` per scan, in order): called once per pass over the log."""

    def __init__(
        self,
        source: str,
        stamps_ns: Any,
        rows: Any,
        *,
        n_rays: int,
        angle_min: float,
        angle_increment: float,
        range_min: float,
        range_max: float,
        odometry: Any,
        sensor_pose: tuple[float, float, float] = (0.0, 0.0, 0.0),
        frames: dict[str, str] | None = None,
        notes: tuple[str, ...] = (),
    ):
        stamps = np.asarray(stamps_ns)
        odom = np.asarray(odometry, dtype=np.float64)
        n = int(stamps.shape[0]) if stamps.ndim == 1 else 0
        # The checks of ScanLog on the per-scan arrays, with two NaN rays standing for each
        # scan's (16 bytes a scan); the ray count's own checks here; the rays themselves are
        # canonicalised block by block as they are read.
        if not 2 <= int(n_rays) <= MAX_RAYS:
            raise ValueError(f"{source}: {n_rays} rays per scan, outside [2, {MAX_RAYS}]")
        if _float32(angle_increment) * (int(n_rays) - 1) > 2.0 * math.pi + 1e-6:
            raise ValueError(
                f"{source}: {n_rays} rays of {angle_increment} rad span more than a full turn"
            )
        head = ScanLog.from_arrays(
            source,
            stamps,
            np.full((n, 2), np.nan),
            angle_min=angle_min,
            angle_increment=angle_increment,
            range_min=range_min,
            range_max=range_max,
            odometry=odom,
            sensor_pose=sensor_pose,
            frames=frames,
            notes=notes,
        )
        self._head = head
        self._rows = rows
        self.source = head.source
        self.stamps_ns = head.stamps_ns
        self.odometry = head.odometry
        self.angle_min = head.angle_min
        self.angle_increment = head.angle_increment
        self.range_min = head.range_min
        self.range_max = head.range_max
        self.sensor_pose = head.sensor_pose
        self.frames = head.frames
        self.notes = head.notes
        self.n_rays = int(n_rays)

    def __len__(self) -> int:
        return int(self.stamps_ns.shape[0])

    @property
    def stamps(self) -> npt.NDArray[np.float64]:
        """(N,) seconds since the first scan."""
        return self._head.stamps

    @property
    def angle_max(self) -> float:
        return self._head.angle_max

    def odometry_increments(self) -> npt.NDArray[np.float64]:
        """As :meth:`ScanLog.odometry_increments`."""
        return self._head.odometry_increments()

    def ranges_blocks(self, block: int = 1024) -> Any:
        """(k, n_rays) float64 blocks of the ranges, in order, ``block`` scans each (the last
        fewer), canonical as ScanLog's. ValueError naming the scan when the source gives a
        scan of another ray count, or more or fewer scans than the log has."""
        buffer: list[np.ndarray] = []
        done = 0
        for raw in self._rows():
            row = np.asarray(raw)
            if row.shape != (self.n_rays,):
                raise ValueError(
                    f"{self.source}: scan {done + len(buffer)}: {row.size} rays, expected "
                    f"{self.n_rays}"
                )
            buffer.append(row)
            if len(buffer) == block:
                yield _canonical_ranges(np.vstack(buffer), self.range_min, self.range_max)
                done += len(buffer)
                buffer = []
        if buffer:
            yield _canonical_ranges(np.vstack(buffer), self.range_min, self.range_max)
            done += len(buffer)
        if done != len(self):
            raise ValueError(f"{self.source}: {done} scans read, the log has {len(self)}")

    def range_scan_of(self, ranges: np.ndarray) -> Any:
        """One canonical row of ranges as the core's RangeScan (:meth:`ScanLog.range_scan`)."""
        return _range_scan(self, ranges)

    def __repr__(self) -> str:
        return (
            f"ScanStream({self.source!r}: {len(self)} scans of {self.n_rays} rays over "
            f"{self.stamps[-1]:.1f} s, range {self.range_min:g}-{self.range_max:g} m)"
        )


def _range_scan(log: Any, ranges: np.ndarray) -> Any:
    from gtsom_nav._core import Pose2D, RangeScan

    invalid = np.isnan(ranges)
    return RangeScan(
        np.where(invalid, 0.0, ranges),
        log.angle_min,
        log.angle_increment,
        log.range_max,
        valid=~invalid if invalid.any() else None,
        sensor_pose=Pose2D(*log.sensor_pose),
    )
