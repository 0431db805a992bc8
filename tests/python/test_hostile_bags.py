"""Hostile bags and conversions: special files named as bags, damaged MCAP chunks, a full disk
under ``convert --force``, and logs too long to hold (the replay streams them). Each case
once hung, lost a file or read the whole log into memory."""

from __future__ import annotations

import errno
import os
import struct
import subprocess
import sys
import textwrap
import tracemalloc
import zlib
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rosbags")

from gtsom_nav.cli import main
from gtsom_nav.experiments.replay import replay, simulated_log
from gtsom_nav.io import ros_bag
from gtsom_nav.io.convert import convert
from gtsom_nav.io.mcap_check import McapChecksumError, check_mcap_crcs
from gtsom_nav.io.ros_bag import read_bag, stream_bag, write_ros2_bag
from gtsom_nav.io.scan_log import ScanLog


@pytest.fixture(scope="module")
def log():
    return simulated_log("cross", 40, seed=3)[0]


def long_log(n: int, rays: int, seed: int = 0) -> ScanLog:
    """``n`` scans of ``rays`` rays along a straight line (a generated long log)."""
    rng = np.random.default_rng(seed)
    odometry = np.zeros((n, 3))
    odometry[:, 0] = np.arange(n) * 0.01
    return ScanLog.from_arrays(
        f"generated:{n}x{rays}",
        1_700_000_000_000_000_000 + np.arange(n, dtype=np.int64) * 25_000_000,
        rng.uniform(0.5, 3.5, size=(n, rays)),
        angle_min=-np.pi / 2,
        angle_increment=np.pi / (rays - 1),
        range_min=0.0,
        range_max=4.0,
        odometry=odometry,
    )


def read_in_child(path: Path, timeout: float = 60) -> subprocess.CompletedProcess:
    code = f"""
        from gtsom_nav.io.logs import read_log
        try:
            read_log({str(path)!r})
        except ValueError as e:
            print("refused:", e)
    """
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)],
        capture_output=True,
        text=True,
        timeout=timeout,
    )


# ---- special files ----------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["x.mcap", "x.bag", "x.db3"])
def test_a_fifo_named_as_a_bag_is_refused_not_a_hang(tmp_path, name):
    # replay blocked forever on a FIFO.
    os.mkfifo(tmp_path / name)
    child = read_in_child(tmp_path / name)
    assert "refused:" in child.stdout and "a FIFO" in child.stdout, child.stdout + child.stderr


def test_a_bag_linked_to_dev_zero_is_refused_not_read_without_end(tmp_path):
    # x.bag -> /dev/zero read 13 GB in 30 s.
    (tmp_path / "x.bag").symlink_to("/dev/zero")
    child = read_in_child(tmp_path / "x.bag")
    assert "refused:" in child.stdout and "a device" in child.stdout, child.stdout + child.stderr


def test_a_bag_folder_whose_files_are_fifos_is_refused(tmp_path, log):
    bag = write_ros2_bag(log, tmp_path / "bag")
    mcap = next(bag.glob("*.mcap"))
    mcap.unlink()
    os.mkfifo(mcap)
    child = read_in_child(bag)
    assert "refused:" in child.stdout and str(mcap) in child.stdout, child.stdout + child.stderr


# ---- MCAP checksums ---------------------------------------------------------------------------


def records(data: bytes):
    """(offset, opcode, length) of every record of an MCAP file's bytes."""
    offset = 8
    while offset + 9 <= len(data) - 8:
        opcode, length = data[offset], struct.unpack_from("<Q", data, offset + 1)[0]
        yield offset, opcode, length
        offset += 9 + length


def with_chunk_crcs(path: Path) -> list[tuple[int, int]]:
    """Fill in the uncompressed_crc of every (uncompressed) chunk of the MCAP at ``path``, as
    other writers do (rosbags leaves 0); returns each chunk's records' (start, end)."""
    data = bytearray(path.read_bytes())
    spans = []
    for offset, opcode, _ in list(records(bytes(data))):
        if opcode != 0x06:
            continue
        body = offset + 9
        clen = struct.unpack_from("<I", data, body + 28)[0]
        assert data[body + 32 : body + 32 + clen] == b""  # uncompressed (rosbags' default)
        rlen = struct.unpack_from("<Q", data, body + 32 + clen)[0]
        start = body + 40 + clen
        struct.pack_into("<I", data, body + 24, zlib.crc32(data[start : start + rlen]))
        spans.append((start, start + rlen))
    path.write_bytes(bytes(data))
    return spans


def test_mcap_chunk_crcs_are_checked_where_present(tmp_path, log):
    bag = write_ros2_bag(log, tmp_path / "bag")
    mcap = next(bag.glob("*.mcap"))
    assert check_mcap_crcs(mcap) == 0  # rosbags writes no CRC: nothing to check
    spans = with_chunk_crcs(mcap)
    assert spans and check_mcap_crcs(mcap) == len(spans)
    assert np.array_equal(read_bag(bag).ranges, log.ranges, equal_nan=True)
    start, end = spans[0]
    data = bytearray(mcap.read_bytes())
    data[(start + end) // 2] ^= 0x10  # one flipped bit in a message
    mcap.write_bytes(bytes(data))
    with pytest.raises(McapChecksumError, match="does not match its CRC-32") as e:
        read_bag(bag)
    assert str(mcap) in str(e.value)


# ---- convert --force on a full disk -----------------------------------------------------------


def test_convert_force_on_a_full_disk_keeps_the_old_out(tmp_path, log, monkeypatch):
    # The old OUT was deleted before the new one was written: on ENOSPC both were gone, and
    # the half-written OUT then blocked every retry.
    src = write_ros2_bag(log, tmp_path / "src")
    out = tmp_path / "out"
    convert(src, out)
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    real = ros_bag.Ros2BagWriter.write
    calls = {"n": 0}

    def full_disk(self, *args):
        calls["n"] += 1
        if calls["n"] > 20:
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(self, *args)

    monkeypatch.setattr(ros_bag.Ros2BagWriter, "write", full_disk)
    with pytest.raises(OSError, match="No space left"):
        convert(src, out, force=True)
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out", "src"]  # nothing left beside
    monkeypatch.setattr(ros_bag.Ros2BagWriter, "write", real)
    convert(src, out, force=True)  # the retry is not blocked
    assert np.array_equal(read_bag(out).ranges, log.ranges, equal_nan=True)


def test_convert_force_replaces_a_file_with_a_bag(tmp_path, log):
    src = write_ros2_bag(log, tmp_path / "src")
    (tmp_path / "out").write_text("old")
    convert(src, tmp_path / "out", force=True)
    assert (tmp_path / "out" / "metadata.yaml").is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out", "src"]


# ---- streamed replay --------------------------------------------------------------------------


def test_a_streamed_bag_replays_exactly_as_the_bag_read_whole(tmp_path, log):
    bag = write_ros2_bag(log, tmp_path / "bag")
    held = replay(read_bag(bag), tmp_path / "held", figures=False, seed=2)
    streamed = replay(stream_bag(bag), tmp_path / "streamed", figures=False, seed=2)
    assert np.array_equal(held.poses, streamed.poses)
    assert np.array_equal(held.winners, streamed.winners)
    for name in ("trajectory.tum", "situations.csv", "map.pgm"):
        assert (tmp_path / "held" / name).read_bytes() == (
            tmp_path / "streamed" / name
        ).read_bytes()


def test_a_bag_of_more_scans_than_a_log_may_hold_is_refused_from_its_index(
    tmp_path, log, monkeypatch
):
    bag = write_ros2_bag(log, tmp_path / "bag")
    monkeypatch.setattr(ros_bag, "MAX_SCANS", 10)
    with pytest.raises(ValueError, match=f"{len(log)} scans, more than the 10"):
        stream_bag(bag)


def replay_peak(tmp_path: Path, n: int, rays: int) -> int:
    bag = write_ros2_bag(long_log(n, rays), tmp_path / f"bag{n}")
    options = ["--no-figures", "--quiet", "--mapper", "odometry"]
    tracemalloc.start()
    try:
        status = main(["replay", str(bag), "--out", str(tmp_path / f"r{n}"), *options])
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert status == 0
    return peak


def test_replay_memory_grows_with_the_trajectory_not_with_the_log(tmp_path):
    # read_log held every scan (a bag of 10^6 scans: 696 MiB, replay 1,471 MiB). Streamed, a
    # scan more costs its pose, winner and stamp (~100 bytes), not its 2,048 rays (16 KiB as
    # float64): the peak over 1,200 scans less that over 300 stays far below 900 scans' rays.
    rays = 2048
    small, large = replay_peak(tmp_path, 300, rays), replay_peak(tmp_path, 1200, rays)
    rays_bytes = (1200 - 300) * rays * 8
    assert large - small < rays_bytes / 8, (small, large, rays_bytes)
