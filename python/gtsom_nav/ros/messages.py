"""Between ROS 2 messages and the agent's structs, without rclpy at import: rclpy's message
classes as a type store for the shared builders (:func:`gtsom_nav.io.ros_msgs.ros_messages`,
the ones ``run --record`` writes its bag with), and the readings of incoming messages.

Conventions: REP 103 (x forward, y left, yaw counter-clockwise; metres, radians, seconds) and
REP 105 (frames ``map``, ``odom``, ``base_link``; ``/odom`` is the robot's pose in ``odom``,
continuous within an episode). A LaserScan reads as the bag reader reads it (REP 117): NaN, a
negative range, -inf, or one outside [range_min, range_max] is no return (neither wall nor free
space); +inf is nothing within range (the simulator's "no echo", read as range_max).
"""

from __future__ import annotations

import array
import importlib
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from gtsom_nav.io.ros_msgs import ros_messages
from gtsom_nav.io.scan_log import quaternion_from_yaw, yaw_from_quaternion

__all__ = [
    "RclpyTypes",
    "ScanReading",
    "between",
    "builders",
    "compose",
    "read_scan",
    "stamp_ns",
    "yaw_of",
]

NS = 1_000_000_000


class RclpyTypes:
    """rclpy's message classes by ROS type name (``sensor_msgs/msg/LaserScan``), imported on
    first use: the ``types`` of a type store, as rosbags' type stores have them."""

    class _Types(dict):
        def __missing__(self, name: str) -> Any:
            package, kind, cls = name.split("/")
            value = getattr(importlib.import_module(f"{package}.{kind}"), cls)
            self[name] = value
            return value

    def __init__(self) -> None:
        self.types = RclpyTypes._Types()


def _array(values: np.ndarray) -> array.array:
    """A numpy array as the ``array.array`` rclpy's sequence fields hold."""
    return array.array(values.dtype.char, values.tobytes())


def builders() -> dict[str, Any]:
    """The message builders of :mod:`gtsom_nav.io.ros_msgs`, making rclpy messages."""
    return ros_messages(RclpyTypes(), sequence=_array)


def stamp_ns(stamp: Any) -> int:
    """A builtin_interfaces/Time as integer nanoseconds."""
    return int(stamp.sec) * NS + int(stamp.nanosec)


def yaw_of(q: Any) -> float:
    """The yaw of a quaternion message. When the quaternion is the one
    :func:`~gtsom_nav.io.scan_log.quaternion_from_yaw` makes of a yaw within a few ulps of its
    standard reading, that yaw, bit for bit (a yaw written by our builders reads back as
    itself); otherwise the standard reading."""
    x, y, z, w = float(q.x), float(q.y), float(q.z), float(q.w)
    yaw = yaw_from_quaternion(x, y, z, w)
    if x != 0.0 or y != 0.0:
        return yaw
    up = down = yaw
    for _ in range(8):
        for candidate in (up, down):
            if quaternion_from_yaw(candidate)[2:] == (z, w):
                return candidate
        up, down = math.nextafter(up, math.inf), math.nextafter(down, -math.inf)
    return yaw


def compose(a: tuple[float, float, float], b: tuple[float, float, float]) -> tuple:
    """The pose ``a`` followed by the increment ``b`` (in ``a``'s frame)."""
    c, s = math.cos(a[2]), math.sin(a[2])
    return (
        a[0] + c * b[0] - s * b[1],
        a[1] + s * b[0] + c * b[1],
        math.remainder(a[2] + b[2], 2 * math.pi),
    )


def between(a: tuple[float, float, float], b: tuple[float, float, float]) -> tuple:
    """The increment from pose ``a`` to pose ``b``, in ``a``'s frame (dx forward, dy left,
    dtheta): the odometry increment two /odom poses make."""
    c, s = math.cos(a[2]), math.sin(a[2])
    ex, ey = b[0] - a[0], b[1] - a[1]
    return (c * ex + s * ey, -s * ex + c * ey, math.remainder(b[2] - a[2], 2 * math.pi))


@dataclass
class ScanReading:
    """A LaserScan read for the agent: ranges (metres, counter-clockwise from angle_min),
    which rays returned, and how many did not."""

    ranges: np.ndarray  #: float64, an invalid ray 0
    valid: np.ndarray  #: bool per ray
    angle_min: float  #: radians, of the counter-clockwise order
    angle_increment: float  #: radians, > 0
    range_min: float  #: metres
    range_max: float  #: metres
    invalid: int  #: rays without a return


def read_scan(msg: Any) -> ScanReading:
    """A LaserScan message's rays in counter-clockwise order (a clockwise scan is reversed),
    each no return flagged (see the module docstring). ValueError for a scan the agent cannot
    use: fewer than 2 rays, non-finite or zero angle_increment, range limits not 0 <= min <
    max."""
    raw = (
        np.frombuffer(memoryview(msg.ranges).cast("B"), dtype=np.float32)
        if isinstance(msg.ranges, array.array)
        else np.asarray(msg.ranges, dtype=np.float32)
    )
    values = raw.astype(np.float64)
    n = values.size
    angle_min, increment = float(msg.angle_min), float(msg.angle_increment)
    rmin, rmax = float(msg.range_min), float(msg.range_max)
    if n < 2:
        raise ValueError(f"{n} rays; a scan needs at least 2")
    if not (math.isfinite(angle_min) and math.isfinite(increment)) or increment == 0.0:
        raise ValueError(
            f"angle_min {angle_min} and angle_increment {increment} must be finite and the "
            "increment non-zero"
        )
    if not (math.isfinite(rmin) and math.isfinite(rmax) and 0.0 <= rmin < rmax):
        raise ValueError(f"range limits [{rmin}, {rmax}] must be finite with 0 <= min < max")
    if increment < 0.0:  # clockwise: reverse, so that rays run counter-clockwise
        values = values[::-1].copy()
        angle_min, increment = angle_min + (n - 1) * increment, -increment
    no_echo = values == np.inf  # REP 117: nothing within range
    values[no_echo] = rmax
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(values) & (values >= rmin) & (values <= rmax)
    values[~valid] = 0.0
    return ScanReading(values, valid, angle_min, increment, rmin, rmax, int(n - valid.sum()))
