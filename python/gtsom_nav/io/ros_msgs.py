"""The ROS messages of gtsom-nav, built with ``rosbags`` (the ``ros`` extra, imported on first
use) for bags or with rclpy's message classes for live topics: the message type names,
:func:`ros_messages` (builders for a ROS 1 or ROS 2 type store, or rclpy's:
:mod:`gtsom_nav.ros.messages`) and :class:`Ros2BagWriter` (a ROS 2 bag, MCAP or sqlite3,
written message by message). Used by :mod:`gtsom_nav.io.ros_bag` (logs), ``gtsom-nav run
--record``, ``gtsom-nav ros`` and ``gtsom-nav sim --ros``: one builder per message, so that a
recorded run and a live one carry the same messages."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from gtsom_nav.io.scan_log import ScanLog, quaternion_from_yaw

__all__ = [
    "LASER_SCAN",
    "MAX_STAMP_NS",
    "OCCUPANCY_GRID",
    "ODOMETRY",
    "POSE_STAMPED",
    "POSE_WITH_COVARIANCE_STAMPED",
    "STORAGES",
    "TF_MESSAGE",
    "Ros2BagWriter",
    "check_stamp",
    "ros_messages",
    "rosbags_modules",
    "write_ros2_bag",
]

LASER_SCAN = "sensor_msgs/msg/LaserScan"
ODOMETRY = "nav_msgs/msg/Odometry"
TF_MESSAGE = "tf2_msgs/msg/TFMessage"
OCCUPANCY_GRID = "nav_msgs/msg/OccupancyGrid"
POSE_STAMPED = "geometry_msgs/msg/PoseStamped"
POSE_WITH_COVARIANCE_STAMPED = "geometry_msgs/msg/PoseWithCovarianceStamped"
#: The storages :func:`write_ros2_bag` writes.
STORAGES = ("mcap", "sqlite3")
#: The latest stamp a ROS 2 message holds, ns: builtin_interfaces/Time has int32 seconds
#: (2038-01-19 03:14:07 UTC) and nanoseconds below 1e9.
MAX_STAMP_NS = (2**31 - 1) * 1_000_000_000 + 999_999_999


def check_stamp(stamp_ns: int, what: str) -> int:
    """``stamp_ns`` when a ROS 2 message can hold it (0 to :data:`MAX_STAMP_NS`), else
    ValueError naming ``what``."""
    if not 0 <= stamp_ns <= MAX_STAMP_NS:
        raise ValueError(
            f"{what}: stamp {stamp_ns} ns is outside what a ROS 2 message's stamp holds "
            "(builtin_interfaces/Time: int32 seconds from 1970 to 2038-01-19 03:14:07 UTC)"
        )
    return stamp_ns


def rosbags_modules() -> Any:
    """The ``rosbags`` package, or ImportError naming the extra that installs it."""
    try:
        import rosbags.highlevel
        import rosbags.rosbag1
        import rosbags.rosbag2
        import rosbags.typesys
    except ImportError as e:
        raise ImportError(
            "reading and writing ROS bags needs the rosbags package: pip install 'gtsom-nav[ros]'"
        ) from e
    return rosbags


def _same(values: np.ndarray) -> Any:
    return values


def ros_messages(typestore: Any, sequence: Any = _same) -> dict[str, Any]:
    """Builders of the messages a bag of ours holds, for ``typestore`` (ROS 1 or ROS 2; its
    ``types`` maps a type name to its class). ``sequence`` turns a numpy array into what the
    classes take for a variable-length array (rosbags: the array itself; rclpy: an
    ``array.array``)."""
    T = typestore.types
    ros1 = "seq" in getattr(T["std_msgs/msg/Header"], "__dataclass_fields__", {})
    Time = T["builtin_interfaces/msg/Time"]
    Vector3, Quaternion = T["geometry_msgs/msg/Vector3"], T["geometry_msgs/msg/Quaternion"]

    def header(stamp_ns: int, frame: str) -> Any:
        if not ros1:
            check_stamp(stamp_ns, f"a message in frame {frame!r}")
        stamp = Time(sec=stamp_ns // 1_000_000_000, nanosec=stamp_ns % 1_000_000_000)
        if ros1:
            return T["std_msgs/msg/Header"](seq=0, stamp=stamp, frame_id=frame)
        return T["std_msgs/msg/Header"](stamp=stamp, frame_id=frame)

    def quaternion(yaw: float) -> Any:
        x, y, z, w = quaternion_from_yaw(yaw)
        return Quaternion(x=x, y=y, z=z, w=w)

    def pose(x: float, y: float, yaw: float) -> Any:
        return T["geometry_msgs/msg/Pose"](
            position=T["geometry_msgs/msg/Point"](x=x, y=y, z=0.0), orientation=quaternion(yaw)
        )

    def transform(stamp_ns: int, parent: str, child: str, x: float, y: float, yaw: float) -> Any:
        return T["geometry_msgs/msg/TransformStamped"](
            header=header(stamp_ns, parent),
            child_frame_id=child,
            transform=T["geometry_msgs/msg/Transform"](
                translation=Vector3(x=x, y=y, z=0.0), rotation=quaternion(yaw)
            ),
        )

    def odometry(stamp_ns: int, parent: str, child: str, x: float, y: float, yaw: float) -> Any:
        zeros = np.zeros(36)
        twist = T["geometry_msgs/msg/Twist"](
            linear=Vector3(x=0.0, y=0.0, z=0.0), angular=Vector3(x=0.0, y=0.0, z=0.0)
        )
        return T[ODOMETRY](
            header=header(stamp_ns, parent),
            child_frame_id=child,
            pose=T["geometry_msgs/msg/PoseWithCovariance"](pose=pose(x, y, yaw), covariance=zeros),
            twist=T["geometry_msgs/msg/TwistWithCovariance"](twist=twist, covariance=zeros),
        )

    def scan(stamp_ns: int, frame: str, log: ScanLog, ranges: np.ndarray) -> Any:
        return T[LASER_SCAN](
            header=header(stamp_ns, frame),
            angle_min=log.angle_min,
            angle_max=log.angle_max,
            angle_increment=log.angle_increment,
            time_increment=0.0,
            scan_time=0.0,
            range_min=log.range_min,
            range_max=log.range_max,
            ranges=sequence(ranges.astype(np.float32)),  # NaN: no return (REP 117's invalid)
            intensities=sequence(np.zeros(0, dtype=np.float32)),
        )

    def range_scan(stamp_ns: int, frame: str, scan: Any) -> Any:
        """A RangeScan of the simulator's: a ray with no echo (it reads exactly range_max) is
        +inf (REP 117: nothing within range)."""
        values = np.asarray(scan.ranges, dtype=np.float64)
        values = np.where(values >= scan.range_max, np.inf, values).astype(np.float32)
        n = values.size
        return T[LASER_SCAN](
            header=header(stamp_ns, frame),
            angle_min=float(scan.angle_min),
            angle_max=float(scan.angle_min + (n - 1) * scan.angle_increment),
            angle_increment=float(scan.angle_increment),
            time_increment=0.0,
            scan_time=0.0,
            range_min=0.0,
            range_max=float(scan.range_max),
            ranges=sequence(values),
            intensities=sequence(np.zeros(0, dtype=np.float32)),
        )

    def pose_stamped(stamp_ns: int, frame: str, x: float, y: float, yaw: float) -> Any:
        return T[POSE_STAMPED](header=header(stamp_ns, frame), pose=pose(x, y, yaw))

    def pose_with_covariance(
        stamp_ns: int, frame: str, x: float, y: float, yaw: float, covariance: Any
    ) -> Any:
        """``covariance``: the 3x3 (x, y, yaw) covariance, placed into ROS's 6x6 (x, y, z,
        roll, pitch, yaw)."""
        c = np.asarray(covariance, dtype=np.float64).reshape(3, 3)
        full = np.zeros((6, 6))
        index = (0, 1, 5)
        for i in range(3):
            for j in range(3):
                full[index[i], index[j]] = c[i, j]
        return T[POSE_WITH_COVARIANCE_STAMPED](
            header=header(stamp_ns, frame),
            pose=T["geometry_msgs/msg/PoseWithCovariance"](
                pose=pose(x, y, yaw), covariance=full.ravel()
            ),
        )

    def occupancy_grid(stamp_ns: int, frame: str, grid: Any) -> Any:
        """A GridMapper's OccupancyGrid: 0-100, -1 unknown (probability exactly 0.5)."""
        p = np.asarray(grid.probability, dtype=np.float64).reshape(grid.height, grid.width)
        data = np.where(p == 0.5, -1, np.rint(100.0 * p)).astype(np.int8).ravel()
        info = T["nav_msgs/msg/MapMetaData"](
            map_load_time=header(stamp_ns, frame).stamp,
            resolution=float(grid.resolution),
            width=grid.width,
            height=grid.height,
            origin=pose(float(grid.origin_x), float(grid.origin_y), 0.0),
        )
        return T[OCCUPANCY_GRID](header=header(stamp_ns, frame), info=info, data=sequence(data))

    return {
        "header": header,
        "pose": pose,
        "transform": transform,
        "odometry": odometry,
        "scan": scan,
        "range_scan": range_scan,
        "pose_stamped": pose_stamped,
        "pose_with_covariance": pose_with_covariance,
        "occupancy_grid": occupancy_grid,
        "tf": lambda ts: T[TF_MESSAGE](transforms=list(ts)),
    }


class Ros2BagWriter:
    """A ROS 2 bag being written (``storage`` "mcap" or "sqlite3"): ``add(topic, msgtype)``,
    then ``write(topic, stamp_ns, message)``; a context manager. Used by :func:`write_ros2_bag`
    and ``gtsom-nav run --record``."""

    def __init__(self, path: str | os.PathLike[str], storage: str = "mcap"):
        if storage not in STORAGES:
            raise ValueError(f"storage must be one of {', '.join(STORAGES)}, got {storage!r}")
        rosbags = rosbags_modules()
        from rosbags.rosbag2 import StoragePlugin, Writer

        self.path = Path(path)
        if os.path.lexists(self.path):
            raise FileExistsError(f"{self.path}: exists; a bag is written into a new folder")
        self.typestore = rosbags.typesys.get_typestore(rosbags.typesys.Stores.ROS2_HUMBLE)
        self.build = ros_messages(self.typestore)
        plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
        self.writer = Writer(self.path, version=9, storage_plugin=plugin)
        self.connections: dict[str, tuple[Any, str]] = {}

    def __enter__(self) -> Ros2BagWriter:
        self.writer.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.writer.close()

    def add(self, topic: str, msgtype: str) -> None:
        connection = self.writer.add_connection(topic, msgtype, typestore=self.typestore)
        self.connections[topic] = (connection, msgtype)

    def write(self, topic: str, stamp_ns: int, message: Any) -> None:
        connection, msgtype = self.connections[topic]
        self.writer.write(connection, stamp_ns, self.typestore.serialize_cdr(message, msgtype))


def write_ros2_bag(log: ScanLog, path: str | os.PathLike[str], *, storage: str = "mcap") -> Path:
    """Write ``log`` as a ROS 2 bag folder at ``path`` (which must not exist): /scan
    (LaserScan), /odom (Odometry) and /tf (odom -> base) at every scan's stamp, and /tf_static
    (base -> laser, once, at the first stamp), with the frame ids of ``log.frames``. NaN rays
    are written as NaN. Returns the folder."""
    odom, base, laser = log.frames["odom"], log.frames["base"], log.frames["laser"]
    # Every stamp before anything is written: no half-written bag is left behind.
    stamps = log.stamps_ns
    if len(stamps) and (int(stamps.min()) < 0 or int(stamps.max()) > MAX_STAMP_NS):
        bad = int(np.flatnonzero((stamps < 0) | (stamps > MAX_STAMP_NS))[0])
        check_stamp(int(stamps[bad]), f"{path}: scan {bad} of {log.source}")
    with Ros2BagWriter(path, storage) as bag:
        b = bag.build
        for topic, msgtype in (
            ("/scan", LASER_SCAN),
            ("/odom", ODOMETRY),
            ("/tf", TF_MESSAGE),
            ("/tf_static", TF_MESSAGE),
        ):
            bag.add(topic, msgtype)
        first = int(log.stamps_ns[0])
        bag.write(
            "/tf_static", first, b["tf"]([b["transform"](first, base, laser, *log.sensor_pose)])
        )
        for i, stamp in enumerate(log.stamps_ns.tolist()):
            x, y, yaw = (float(v) for v in log.odometry[i])
            bag.write("/scan", stamp, b["scan"](stamp, laser, log, log.ranges[i]))
            bag.write("/odom", stamp, b["odometry"](stamp, odom, base, x, y, yaw))
            bag.write("/tf", stamp, b["tf"]([b["transform"](stamp, odom, base, x, y, yaw)]))
    return Path(path)
