"""MRPT rawlogs and simplemaps: the reader on MRPT's real logs (Debian's
mrpt-common, tools/install-deps.sh), both layouts through our writer, every refusal naming the
file and the entry, the simplemap -> occupancy grid -> ROS map path, and our mapper against
MRPT's ICP-SLAM on the SENA log (a looser bound than the benchmark's 0.30 m bar)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from gtsom_nav import GridMapper, GridMapperParams, Odometry, RangeScan, _core
from gtsom_nav.io.rawlog import (
    mrpt_icp_slam_trajectory,
    range_scans,
    read_rawlog,
    replay,
    simplemap_to_occupancy_grid,
    write_rawlog,
)
from gtsom_nav.io.ros_map import read_ros_map, write_ros_map
from gtsom_nav.io.scan_log import ScanLog

DATA = Path("/usr/share/mrpt/datasets")
SENA = DATA / "2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog"
INI = Path("/usr/share/mrpt/config_files/icp-slam/icp-slam_demo_classic.ini")


@pytest.fixture(scope="module")
def sena() -> ScanLog:
    return read_rawlog(SENA)


def test_the_sena_log_reads_as_mrpt_describes_it(sena):
    assert len(sena) == 225 and sena.n_rays == 361
    assert sena.range_max == 80.0 and sena.range_min == 0.0
    assert sena.angle_min == pytest.approx(-math.pi / 2, abs=1e-7)
    assert sena.angle_increment * 360 == pytest.approx(math.pi, abs=1e-6)
    assert sena.sensor_pose == pytest.approx((0.78, 0.0, 0.0), abs=1e-6)
    assert 0.05 < np.isnan(sena.ranges).mean() < 0.3  # no returns (ranges ~81.87, flagged)
    valid = sena.ranges[~np.isnan(sena.ranges)]
    assert valid.max() < 80.0
    # Stamps: January 2006, ~59 s, strictly increasing.
    assert 1136073600e9 < sena.stamps_ns[0] < 1138752000e9
    assert sena.stamps[-1] == pytest.approx(59.1, abs=0.1)
    assert tuple(sena.odometry[0]) == (0.0, 0.0, 0.0)  # the actions layout starts at the origin


def small_log(n: int = 6) -> ScanLog:
    rays = 9
    ranges = np.tile(np.linspace(1.0, 3.0, rays), (n, 1))
    ranges[:, 4] = np.nan
    odom = np.array([[0.1 * i, 0.02 * i, 0.05 * i] for i in range(n)])
    return ScanLog.from_arrays(
        "small",
        1_700_000_000_000_000_000 + 100_000_000 * np.arange(n),
        ranges,
        angle_min=-1.0,
        angle_increment=0.25,
        range_min=0.0,
        range_max=10.0,
        odometry=odom,
        sensor_pose=(0.2, -0.1, 0.3),
    )


@pytest.mark.parametrize("layout", ["actions", "observations"])
def test_both_layouts_read_back_what_was_written(tmp_path, layout):
    log = small_log()
    write_rawlog(log, tmp_path / "a.rawlog", layout=layout)
    back = read_rawlog(tmp_path / "a.rawlog")
    assert np.array_equal(back.stamps_ns, log.stamps_ns)
    assert np.array_equal(np.isnan(back.ranges), np.isnan(log.ranges))
    assert np.allclose(back.ranges, log.ranges, equal_nan=True)
    # MRPT centres the rays on the sensor's yaw: the layout's centre goes into the sensor pose.
    assert back.angle_min == pytest.approx(-1.0, abs=1e-6)
    assert back.sensor_pose[2] == pytest.approx(0.3, abs=1e-6)
    assert back.sensor_pose[:2] == pytest.approx((0.2, -0.1))
    assert np.allclose(back.odometry, log.odometry, atol=1e-9)


def scans_for(n: int, rays: int = 9, inc: float = 0.25) -> list[RangeScan]:
    return [
        RangeScan(np.linspace(1.0, 3.0, rays), -0.5 * inc * (rays - 1), inc, 10.0) for _ in range(n)
    ]


def write(tmp_path, scans, *, stamps=None, layout="actions", with_odometry=(), name="bad.rawlog"):
    n = len(scans)
    stamps = (
        [1_700_000_000_000_000_000 + 100_000_000 * i for i in range(n)]
        if stamps is None
        else stamps
    )
    odom = np.array([[0.1 * i, 0.0, 0.0] for i in range(n)])
    path = tmp_path / name
    _core.write_rawlog(str(path), layout, scans, stamps, odom, list(with_odometry))
    return path


def test_missing_file_is_file_not_found(tmp_path):
    with pytest.raises(FileNotFoundError, match=r"nothere\.rawlog"):
        read_rawlog(tmp_path / "nothere.rawlog")


def test_not_a_rawlog_is_refused_naming_the_file(tmp_path):
    p = tmp_path / "notes.rawlog"
    p.write_text("this is not a rawlog\n" * 20)
    with pytest.raises(ValueError, match=r"notes\.rawlog: not an MRPT rawlog \(entry 0"):
        read_rawlog(p)
    with pytest.raises(ValueError, match=r"empty\.rawlog: no 2D laser scan"):
        (tmp_path / "empty.rawlog").write_bytes(b"")
        read_rawlog(tmp_path / "empty.rawlog")


def test_a_truncated_gzip_rawlog_is_refused_naming_the_entry(tmp_path):
    data = SENA.read_bytes()  # a gzip stream: zlib sees it end early
    p = tmp_path / "cut.rawlog"
    p.write_bytes(data[: len(data) // 2])
    with pytest.raises(
        ValueError,
        match=r"cut\.rawlog: corrupt or truncated gzip data: entry \d+ \(uncompressed byte offset",
    ):
        read_rawlog(p)


def test_corrupt_gzip_data_is_refused_naming_the_entry(tmp_path):
    data = bytearray(SENA.read_bytes())  # MRPT's rawlogs are gzip streams
    assert data[:2] == b"\x1f\x8b"
    data[len(data) // 2] ^= 0xFF
    p = tmp_path / "flip.rawlog"
    p.write_bytes(bytes(data))
    with pytest.raises(
        ValueError, match=r"flip\.rawlog: corrupt or truncated gzip data: entry \d+ \(uncompressed"
    ):
        read_rawlog(p)


def test_a_truncated_plain_rawlog_is_refused_naming_the_entry(tmp_path):
    import gzip

    data = gzip.decompress(SENA.read_bytes())
    p = tmp_path / "plain.rawlog"
    p.write_bytes(data[: len(data) // 3])
    with pytest.raises(
        ValueError, match=r"plain\.rawlog: truncated or corrupt: entry \d+ \(byte offset \d+ of"
    ):
        read_rawlog(p)
    p.write_bytes(data)  # the whole stream, uncompressed, reads as the original
    assert len(read_rawlog(p)) == 225


def test_no_scans_is_refused(tmp_path):
    p = write(tmp_path, scans_for(3), with_odometry=[1, 1, 1])
    with pytest.raises(ValueError, match=r"bad\.rawlog: no scan with the label 'FRONT'"):
        read_rawlog(p, scan_label="FRONT")


def test_ray_count_changing_mid_log_is_refused_naming_the_entry(tmp_path):
    scans = scans_for(4)
    scans[2] = scans_for(1, rays=11)[0]
    p = write(tmp_path, scans)
    # Entries: scan 0 (0), action (1), scan 1 (2), action (3), scan 2 (4).
    with pytest.raises(
        ValueError,
        match=r"bad\.rawlog: entry 4: the scan has 11 rays; the first scan \(entry 0\) had 9",
    ):
        read_rawlog(p)


def test_aperture_changing_mid_log_is_refused_naming_the_entry(tmp_path):
    scans = scans_for(4)
    scans[3] = scans_for(1, inc=0.2)[0]
    with pytest.raises(ValueError, match=r"bad\.rawlog: entry 6: the scan's aperture .* differs"):
        read_rawlog(write(tmp_path, scans))


def test_timestamps_going_backwards_are_refused_naming_the_entry(tmp_path):
    stamps = [1_700_000_000_000_000_000 + 100_000_000 * i for i in range(4)]
    stamps[2] = stamps[0]
    with pytest.raises(
        ValueError,
        match=r"bad\.rawlog: entry 4: timestamp .* is not after the previous scan's \(entry 2\)",
    ):
        read_rawlog(write(tmp_path, scans_for(4), stamps=stamps))


@pytest.mark.parametrize("layout", ["actions", "observations"])
def test_odometry_missing_for_a_stretch_is_refused_naming_the_entry(tmp_path, layout):
    p = write(tmp_path, scans_for(5), layout=layout, with_odometry=[1, 1, 0, 0, 1])
    # actions: scan 0 (0), act (1), scan 1 (2), scan 2 (3); observations: odo (0), scan (1),
    # odo (2), scan 1 (3), scan 2 (4).
    entry = 3 if layout == "actions" else 4
    with pytest.raises(ValueError, match=rf"bad\.rawlog: entry {entry}: odometry missing"):
        read_rawlog(p)


def test_observations_layout_needs_odometry_before_the_first_scan(tmp_path):
    p = write(tmp_path, scans_for(3), layout="observations", with_odometry=[0, 1, 1])
    with pytest.raises(ValueError, match=r"bad\.rawlog: entry 0: a scan before any odometry"):
        read_rawlog(p)


def test_simplemap_to_occupancy_grid_to_ros_map(tmp_path):
    grid = simplemap_to_occupancy_grid(DATA / "malaga-cs-fac-building.simplemap.gz", 0.1)
    p = grid.probability
    assert (p > 0.5).sum() > 3000 and (p < 0.5).sum() > 50000  # 4221 and ~10^5 here
    write_ros_map(grid, tmp_path / "fac.yaml", starts=[(0.0, 0.0, 0.0)], goal=(1.0, 2.0))
    back = read_ros_map(tmp_path / "fac.yaml")
    q = back.probability
    assert q.shape == p.shape and back.origin == pytest.approx(grid.origin)
    assert np.array_equal(q > 0.5, p > 0.5) and np.array_equal(q < 0.5, p < 0.5)
    text = (tmp_path / "fac.yaml").read_text()
    assert "starts: [[0.0, 0.0, 0.0]]" in text and "goal: [1.0, 2.0]" in text
    with pytest.raises(ValueError, match=r"notes\.simplemap: not an MRPT simplemap"):
        (tmp_path / "notes.simplemap").write_text("nope")
        simplemap_to_occupancy_grid(tmp_path / "notes.simplemap")


def rms_difference(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.sqrt(np.mean((a[:, 0] - b[:, 0]) ** 2 + (a[:, 1] - b[:, 1]) ** 2)))


def test_our_mapper_follows_mrpt_icp_slam_on_the_sena_log(sena):
    ref = mrpt_icp_slam_trajectory(SENA, INI)["poses"]
    assert ref.shape == (225, 3)
    assert rms_difference(sena.odometry, ref) > 2.5  # odometry alone is far off (~3.2 m)
    ours = replay(sena, GridMapperParams.real_scanner())["poses"]
    assert rms_difference(ours, ref) <= 0.5


def test_replay_is_bit_for_bit_and_equals_calling_update_per_scan(sena):
    params = GridMapperParams.real_scanner()
    a = replay(sena, params)["poses"]
    b = replay(sena, params)["poses"]
    assert np.array_equal(a, b)
    # The Python path: GridMapper.update per scan with range_scans and the increments.
    m = GridMapper(params)
    scans = list(range_scans(sena))
    m.reset_episode(tuple(sena.odometry[0]), scans[0])
    poses = [tuple(m.pose)]
    for scan, inc in zip(scans[1:], sena.odometry_increments()[1:]):
        poses.append(tuple(m.update(scan, Odometry(*inc)).pose))
    assert np.array_equal(np.array(poses), a)


def test_corrupt_rawlogs_are_refused_never_a_crash(tmp_path):
    # Seeded corruptions of the SENA log (plain and gzip). Before the reader's forked dry run,
    # a corrupt ray count made MRPT's deserializer allocate gigabytes (the OOM killer ended
    # the process) or write through a null pointer (a segfault): corruption 72 here was one.
    import gzip
    import random

    plain = gzip.decompress(SENA.read_bytes())
    rng = random.Random(2)
    p = tmp_path / "fuzz.rawlog"
    refused = 0
    for _ in range(80):
        b = bytearray(plain)
        mode = rng.choice(["flip", "cut", "zero", "gz"])
        if mode == "flip":
            for _ in range(rng.randint(1, 8)):
                b[rng.randrange(len(b))] = rng.randrange(256)
        elif mode == "cut":
            b = b[: rng.randrange(len(b))]
        elif mode == "zero":
            i = rng.randrange(len(b))
            b[i : i + 64] = bytes(len(b[i : i + 64]))
        else:
            z = bytearray(gzip.compress(bytes(b)))
            z[rng.randrange(10, len(z))] ^= 1 + rng.randrange(255)
            b = z
        p.write_bytes(bytes(b))
        try:
            read_rawlog(p)
        except ValueError as e:
            assert str(e).startswith(f"{p}: ")  # names the file
            refused += 1
    assert refused > 40
