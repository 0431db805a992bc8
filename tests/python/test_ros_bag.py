"""gtsom_nav.io.ros_bag: ROS 1 and ROS 2 bags (sqlite3, MCAP) into a ScanLog and back, and
every kind of bad input a clear ValueError naming the file, the topic and the message index."""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest
from rosbags.rosbag1 import Writer as Writer1
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer as Writer2
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from gtsom_nav.io.ros_bag import (
    LASER_SCAN,
    ODOMETRY,
    TF_MESSAGE,
    read_bag,
    ros_messages,
    rosbags_modules,
    write_ros2_bag,
)
from gtsom_nav.io.scan_log import ScanLog

T0 = 1_700_000_000_123_456_789
STEP = 100_000_000  # 10 Hz


def a_log(n=20, rays=31, *, nan=True, sensor_pose=(0.3, -0.1, 0.2), seed=0):
    rng = np.random.default_rng(seed)
    ranges = rng.uniform(0.05, 12.0, (n, rays))
    if nan:
        ranges[0, 3], ranges[2, 5] = np.inf, np.nan
    return ScanLog.from_arrays(
        "made",
        T0 + np.arange(n) * STEP,
        ranges,
        angle_min=-1.3,
        angle_increment=0.087,
        range_min=0.1,
        range_max=10.0,
        odometry=np.cumsum(rng.normal(0.0, 0.3, (n, 3)), axis=0),
        sensor_pose=sensor_pose,
        frames={"odom": "odom", "base": "base_footprint", "laser": "laser_front"},
    )


def same(a: ScanLog, b: ScanLog) -> None:
    for name in ("stamps_ns", "ranges", "odometry"):
        x, y = getattr(a, name), getattr(b, name)
        assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes(), name
    for name in ("angle_min", "angle_increment", "range_min", "range_max", "sensor_pose", "frames"):
        assert getattr(a, name) == getattr(b, name), name


class Bag:
    """A bag written message by message (ROS 1 or ROS 2), for the tests' own contents."""

    def __init__(self, path, *, ros1=False, storage="mcap"):
        self.ros1 = ros1
        if ros1:
            self.store = get_typestore(Stores.ROS1_NOETIC)
            self.store.register(
                get_types_from_msg("geometry_msgs/TransformStamped[] transforms", TF_MESSAGE)
            )
            self.writer = Writer1(path)
        else:
            self.store = get_typestore(Stores.ROS2_HUMBLE)
            plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
            self.writer = Writer2(path, version=9, storage_plugin=plugin)
        self.b = ros_messages(self.store)
        self.writer.open()
        self.connections = {}

    def write(self, topic, msgtype, stamp, msg):
        if topic not in self.connections:
            self.connections[topic] = self.writer.add_connection(
                topic, msgtype, typestore=self.store
            )
        ser = self.store.serialize_ros1 if self.ros1 else self.store.serialize_cdr
        self.writer.write(self.connections[topic], stamp, ser(msg, msgtype))

    def close(self):
        self.writer.close()


def fill(bag: Bag, log: ScanLog, *, odom=True, tf=False, static=True, skip=(), scan_edit=None):
    """The log's messages: /scan, /odom (or /tf odom -> base), /tf_static; ``skip``: scan
    indices whose odometry is left out; ``scan_edit(i, msg)`` may change a scan."""
    b, f = bag.b, log.frames
    if static:
        tf_static = b["tf"]([b["transform"](T0, f["base"], f["laser"], *log.sensor_pose)])
        bag.write("/tf_static", TF_MESSAGE, T0, tf_static)
    for i, stamp in enumerate(log.stamps_ns.tolist()):
        scan = b["scan"](stamp, f["laser"], log, log.ranges[i])
        if scan_edit is not None:
            scan = scan_edit(i, scan) or scan
        bag.write("/scan", LASER_SCAN, stamp, scan)
        if i in skip:
            continue
        pose = [float(v) for v in log.odometry[i]]
        if odom:
            bag.write("/odom", ODOMETRY, stamp, b["odometry"](stamp, f["odom"], f["base"], *pose))
        if tf:
            tfm = b["tf"]([b["transform"](stamp, f["odom"], f["base"], *pose)])
            bag.write("/tf", TF_MESSAGE, stamp, tfm)
    bag.close()


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_write_then_read_is_the_log_bit_for_bit(tmp_path, storage):
    log = a_log()
    assert np.isnan(log.ranges[0, 3]) and np.isnan(log.ranges[2, 5])
    assert np.isnan(log.ranges).sum() > 2  # the readings outside [0.1, 10] are NaN too
    write_ros2_bag(log, tmp_path / "bag", storage=storage)
    back = read_bag(tmp_path / "bag")
    same(log, back)
    assert back.notes == ()
    assert read_bag(tmp_path / "bag", scan_topic="/scan", odom_topic="/odom").source.endswith("bag")


def test_write_refuses_an_existing_path_and_an_unknown_storage(tmp_path):
    (tmp_path / "bag").mkdir()
    with pytest.raises(FileExistsError, match="bag"):
        write_ros2_bag(a_log(), tmp_path / "bag")
    with pytest.raises(ValueError, match="storage"):
        write_ros2_bag(a_log(), tmp_path / "other", storage="rosbag1")


def test_a_ros1_bag_reads_with_tf_odometry_and_a_chain_of_static_transforms(tmp_path):
    log = a_log(sensor_pose=(0.0, 0.0, 0.0))
    bag = Bag(tmp_path / "log.bag", ros1=True)
    b = bag.b
    # base_footprint -> mount (0.5, 0, 90 deg) -> laser_front (0.2, 0, 0): laser at (0.5, 0.2)
    links = [
        ("base_footprint", "mount", 0.5, 0.0, math.pi / 2),
        ("mount", "laser_front", 0.2, 0.0, 0.0),
    ]
    bag.write("/tf_static", TF_MESSAGE, T0, b["tf"]([b["transform"](T0, *link) for link in links]))
    fill(bag, log, odom=False, tf=True, static=False)
    back = read_bag(tmp_path / "log.bag", base_frame="base_footprint")
    for name in ("stamps_ns", "ranges", "odometry"):
        assert getattr(back, name).tobytes() == getattr(log, name).tobytes()
    assert back.sensor_pose == pytest.approx((0.5, 0.2, math.pi / 2), abs=1e-12)
    assert back.frames == log.frames


def test_without_tf_static_the_sensor_pose_is_zero_and_noted(tmp_path):
    log = a_log()
    bag = Bag(tmp_path / "b")
    fill(bag, log, static=False)
    back = read_bag(tmp_path / "b")
    assert back.sensor_pose == (0.0, 0.0, 0.0)
    assert len(back.notes) == 1 and "base_footprint -> laser_front" in back.notes[0]


def test_odometry_is_interpolated_between_messages(tmp_path):
    log = a_log(n=6, nan=False)
    bag = Bag(tmp_path / "b")
    b = bag.b
    # Odometry at 0 and 1 s only, heading across +-pi (the shorter arc); scans at 0.25 and 0.5 s.
    bag.write("/odom", ODOMETRY, T0, b["odometry"](T0, "odom", "base_link", 0.0, 0.0, 3.0))
    t1 = T0 + 1_000_000_000
    bag.write("/odom", ODOMETRY, t1, b["odometry"](t1, "odom", "base_link", 4.0, -2.0, -3.0))
    for k, frac in enumerate((0.25, 0.5)):
        t = T0 + int(frac * 1e9)
        bag.write("/scan", LASER_SCAN, t, b["scan"](t, "laser", log, log.ranges[k]))
    bag.close()
    back = read_bag(tmp_path / "b", max_odom_gap=2.0)
    turn = 2 * math.pi - 6.0  # from 3.0 to -3.0 counter-clockwise
    assert back.odometry[0] == pytest.approx([1.0, -0.5, 3.0 + 0.25 * turn], abs=1e-12)
    assert back.odometry[1, :2] == pytest.approx([2.0, -1.0], abs=1e-12)
    assert abs(back.odometry[1, 2]) == pytest.approx(math.pi, abs=1e-9)


def test_a_clockwise_scan_is_reversed(tmp_path):
    log = a_log(n=3, nan=False)
    bag = Bag(tmp_path / "b")

    def clockwise(i, msg):
        msg.ranges = msg.ranges[::-1].copy()
        msg.angle_min, msg.angle_max = msg.angle_max, msg.angle_min
        msg.angle_increment = -msg.angle_increment

    fill(bag, log, scan_edit=clockwise)
    back = read_bag(tmp_path / "b")
    assert back.ranges.tobytes() == log.ranges.tobytes()
    assert back.angle_increment == log.angle_increment
    assert back.angle_min == pytest.approx(log.angle_min, abs=1e-6)


def expect(tmp_path, match, **read):
    with pytest.raises(ValueError, match=match) as info:
        read_bag(tmp_path / "b", **read)
    assert str(tmp_path / "b") in str(info.value)
    return str(info.value)


def test_bad_input_ray_count_changing_and_stamps_backwards(tmp_path):
    log = a_log(nan=False)

    def fewer(i, msg):
        if i == 7:
            msg.ranges = msg.ranges[:-1].copy()

    fill(Bag(tmp_path / "b"), log, scan_edit=fewer)
    expect(tmp_path, r"/scan message 7: 30 rays, but the scans before it have 31")

    def back_in_time(i, msg):
        if i == 4:
            msg.header.stamp.sec -= 1

    (tmp_path / "c").mkdir()
    fill(Bag(tmp_path / "c" / "b"), log, scan_edit=back_in_time)
    with pytest.raises(ValueError, match=r"/scan message 4: header stamp .* backwards"):
        read_bag(tmp_path / "c" / "b")


def test_bad_input_odometry_missing_for_a_stretch_or_outside_the_scans(tmp_path):
    log = a_log(nan=False)
    fill(Bag(tmp_path / "b"), log, skip=range(5, 13))
    message = expect(tmp_path, r"/scan message 5 .*/odom messages 4 and 5 .* 0\.900 s apart")
    assert "skip_gaps" in message
    back = read_bag(tmp_path / "b", skip_gaps=True)
    assert len(back) == 12 and back.stamps_ns.tolist() == [
        s for i, s in enumerate(log.stamps_ns.tolist()) if not 5 <= i < 13
    ]
    assert "8 of 20 scans on /scan skipped" in back.notes[-1]
    assert len(read_bag(tmp_path / "b", max_odom_gap=1.0)) == 20
    # The last scans after the odometry ends.
    (tmp_path / "c").mkdir()
    fill(Bag(tmp_path / "c" / "b"), log, skip=range(18, 20))
    with pytest.raises(ValueError, match=r"/scan message 18 .*no odometry on /odom around it"):
        read_bag(tmp_path / "c" / "b")


def test_bad_input_no_scans_and_unknown_or_ambiguous_topics(tmp_path):
    log = a_log(n=3)
    bag = Bag(tmp_path / "b")
    b = bag.b
    bag.write("/odom", ODOMETRY, T0, b["odometry"](T0, "odom", "base_link", 0.0, 0.0, 0.0))
    bag.close()
    expect(tmp_path, r"no sensor_msgs/msg/LaserScan topic \(no scans\); .*/odom \(nav_msgs")
    expect(tmp_path, r"no topic /lidar \(scan_topic\)", scan_topic="/lidar")
    expect(
        tmp_path, r"topic /odom has type nav_msgs/msg/Odometry, not sensor_msgs", scan_topic="/odom"
    )

    (tmp_path / "two").mkdir()
    bag = Bag(tmp_path / "two" / "b")
    for topic in ("/scan_front", "/scan_rear"):
        bag.write(topic, LASER_SCAN, T0, bag.b["scan"](T0, "laser", log, log.ranges[0]))
    bag.close()
    with pytest.raises(
        ValueError, match=r"2 sensor_msgs/msg/LaserScan topics \(/scan_front, /scan_rear\)"
    ):
        read_bag(tmp_path / "two" / "b")

    # A topic of a type the reader does not know: only its own types.
    (tmp_path / "custom").mkdir()
    bag = Bag(tmp_path / "custom" / "b")
    bag.store.register(get_types_from_msg("float32[] d", "my_msgs/msg/Lidar"))
    bag.write(
        "/scan",
        "my_msgs/msg/Lidar",
        T0,
        bag.store.types["my_msgs/msg/Lidar"](d=np.ones(3, np.float32)),
    )
    bag.close()
    with pytest.raises(
        ValueError, match=r"no sensor_msgs/msg/LaserScan topic .*/scan \(my_msgs/msg/Lidar\)"
    ):
        read_bag(tmp_path / "custom" / "b")
    with pytest.raises(ValueError, match=r"topic /scan has type my_msgs/msg/Lidar"):
        read_bag(tmp_path / "custom" / "b", scan_topic="/scan")


def test_bad_input_no_odometry_at_all(tmp_path):
    fill(Bag(tmp_path / "b"), a_log(n=3), odom=False, static=False)
    expect(tmp_path, r"no nav_msgs/msg/Odometry topic and no /tf")


def bag_of_kind(tmp_path, kind, log):
    """``log`` as a ROS 1 bag or a ROS 2 bag of that storage: (what read_bag takes, the file
    holding the messages)."""
    if kind == "ros1":
        path = tmp_path / "b.bag"
        fill(Bag(path, ros1=True), log)
        return path, path
    path = tmp_path / "b"
    write_ros2_bag(log, path, storage=kind)
    return path, next(p for p in path.iterdir() if p.suffix in (".mcap", ".db3"))


@pytest.mark.parametrize("kind", ["mcap", "sqlite3", "ros1"])
def test_bad_input_truncated_or_corrupt_files(tmp_path, kind):
    log = a_log(n=40)
    path, target = bag_of_kind(tmp_path, kind, log)
    data = target.read_bytes()
    for cut in (len(data) // 2, 40):
        target.write_bytes(data[:cut])
        with pytest.raises(ValueError, match=str(path)):
            read_bag(path)
    target.write_bytes(bytes(len(data)))  # zeros
    with pytest.raises(ValueError, match=str(path)):
        read_bag(path)


def test_a_missing_file_is_an_os_error_and_garbage_a_value_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        read_bag(tmp_path / "none.bag")
    (tmp_path / "junk.bag").write_bytes(b"#ROSBAG V2.0\n" + b"\xff" * 100)
    with pytest.raises(ValueError, match=r"junk\.bag: not a readable ROS bag"):
        read_bag(tmp_path / "junk.bag")


def test_without_rosbags_the_error_names_the_extra(monkeypatch):
    for name in [m for m in sys.modules if m == "rosbags" or m.startswith("rosbags.")]:
        monkeypatch.setitem(sys.modules, name, None)
    with pytest.raises(ImportError, match=r"gtsom-nav\[ros\]"):
        rosbags_modules()


@pytest.mark.parametrize("kind", ["mcap", "sqlite3", "ros1"])
def test_flipped_bytes_give_a_log_or_a_value_error_never_another_exception(tmp_path, kind):
    log = a_log(n=15, rays=20, nan=False)
    path, target = bag_of_kind(tmp_path, kind, log)
    data = target.read_bytes()
    rng = np.random.default_rng(7)
    refused = 0
    for _ in range(40):
        damaged = bytearray(data)
        for at in rng.integers(len(data), size=3):
            damaged[at] = int(rng.integers(256))
        target.write_bytes(bytes(damaged))
        try:
            assert isinstance(read_bag(path), ScanLog)
        except ValueError as e:
            assert str(path) in str(e)
            refused += 1
    assert refused > 0


def test_cli_convert_a_ros1_bag_into_a_ros2_bag_exactly(tmp_path, capsys):
    from gtsom_nav.cli import main

    log = a_log()
    fill(Bag(tmp_path / "in.bag", ros1=True), log)
    assert main(["convert", str(tmp_path / "in.bag"), str(tmp_path / "out")]) == 0
    assert "a ROS 2 bag (mcap) of 20 scans of 31 rays" in capsys.readouterr().out
    same(read_bag(tmp_path / "in.bag"), read_bag(tmp_path / "out"))
    a, b = read_bag(tmp_path / "in.bag"), read_bag(tmp_path / "out")
    assert a.sensor_pose == log.sensor_pose and b.ranges.tobytes() == log.ranges.tobytes()


def test_a_gap_in_tf_odometry_names_the_tf_messages_around_it(tmp_path):
    log = a_log(nan=False)
    bag = Bag(tmp_path / "b")
    b, f = bag.b, log.frames
    for i, stamp in enumerate(log.stamps_ns.tolist()):
        bag.write("/scan", LASER_SCAN, stamp, b["scan"](stamp, f["laser"], log, log.ranges[i]))
        other = b["tf"]([b["transform"](stamp, "map", f["odom"], 1.0, 2.0, 0.5)])
        bag.write("/tf", TF_MESSAGE, stamp, other)  # /tf message 2i: not odometry
        if not 5 <= i < 13:
            pose = [float(v) for v in log.odometry[i]]
            bag.write(
                "/tf",
                TF_MESSAGE,
                stamp,
                b["tf"]([b["transform"](stamp, f["odom"], f["base"], *pose)]),
            )
    bag.close()
    expect(
        tmp_path,
        r"/scan message 5 .*/tf \(odom -> base_footprint\) messages 9 and 19 around",
        base_frame="base_footprint",
    )
    back = read_bag(tmp_path / "b", base_frame="base_footprint", skip_gaps=True)
    assert (
        len(back) == 12
        and back.odometry.tobytes()
        == log.odometry[[i for i in range(20) if not 5 <= i < 13]].tobytes()
    )


def test_invalid_returns_in_a_bag_become_nan(tmp_path):
    log = a_log(n=4, nan=False)
    bad = {0: np.inf, 1: -np.inf, 2: 0.01, 3: 11.0, 4: np.nan}  # range is [0.1, 10]

    def spoil(i, msg):
        if i == 2:
            msg.ranges = msg.ranges.copy()
            for ray, value in bad.items():
                msg.ranges[ray] = value

    fill(Bag(tmp_path / "b"), log, scan_edit=spoil)
    back = read_bag(tmp_path / "b")
    assert np.isnan(back.ranges[2, :5]).all()
    keep = np.ones(log.ranges.shape, bool)
    keep[2, :5] = False
    assert np.array_equal(back.ranges[keep], log.ranges[keep], equal_nan=True)
    assert back.needs_valid_flags


def test_a_scan_topic_without_messages_is_no_scans(tmp_path):
    bag = Bag(tmp_path / "b")
    bag.writer.add_connection("/scan", LASER_SCAN, typestore=bag.store)
    bag.write("/odom", ODOMETRY, T0, bag.b["odometry"](T0, "odom", "base_link", 0.0, 0.0, 0.0))
    bag.close()
    expect(tmp_path, r"/scan: the topic holds no scans")
