"""gtsom-nav convert and replay of MRPT files, wired to the C++ side's functions by name
(gtsom_nav.io.rawlog.read_rawlog, simplemap_to_occupancy_grid, gtsom_nav.io.ros_map.
write_ros_map): stand-ins here, so that the wiring is tested whether or not the build has them."""

from __future__ import annotations

import sys
import types
from pathlib import Path

import numpy as np
import pytest

from gtsom_nav import OccupancyGrid
from gtsom_nav.cli import main
from gtsom_nav.experiments.replay import simulated_log
from gtsom_nav.io import ros_map
from gtsom_nav.io.ros_bag import read_bag


@pytest.fixture
def mrpt(monkeypatch):
    """Stand-ins of the rawlog reader and the ROS map writer; returns what they were called
    with."""
    calls = []
    log, _ = simulated_log("cross", 40, seed=4)

    def read_rawlog(path, *, scan_label=None):
        calls.append(("read_rawlog", str(path), scan_label))
        return log

    def simplemap_to_occupancy_grid(path, resolution=0.05):
        calls.append(("simplemap", str(path), resolution))
        return OccupancyGrid(np.full((4, 6), 0.5, np.float32), resolution, (0.0, 0.0))

    def write_ros_map(grid, yaml_path):
        calls.append(("write_ros_map", str(yaml_path), grid.width))
        yaml_path = Path(yaml_path)
        yaml_path.write_text("image: m.pgm\n")
        yaml_path.with_suffix(".pgm").write_bytes(b"P5\n")

    fake = types.ModuleType("gtsom_nav.io.rawlog")
    fake.read_rawlog = read_rawlog
    fake.simplemap_to_occupancy_grid = simplemap_to_occupancy_grid
    monkeypatch.setitem(sys.modules, "gtsom_nav.io.rawlog", fake)
    monkeypatch.setattr(ros_map, "write_ros_map", write_ros_map, raising=False)
    return log, calls


def test_rawlog_to_ros2_bag_reads_back_bit_for_bit(mrpt, tmp_path, capsys):
    log, calls = mrpt
    (tmp_path / "a.rawlog").write_bytes(b"")
    assert main(["convert", str(tmp_path / "a.rawlog"), str(tmp_path / "bag")]) == 0
    assert calls == [("read_rawlog", str(tmp_path / "a.rawlog"), None)]
    back = read_bag(tmp_path / "bag")
    for name in ("stamps_ns", "ranges", "odometry"):
        assert getattr(back, name).tobytes() == getattr(log, name).tobytes()
    assert (back.sensor_pose, back.frames) == (log.sensor_pose, log.frames)
    # replay reads the rawlog through the same function.
    assert (
        main(["replay", str(tmp_path / "a.rawlog"), "--out", str(tmp_path / "r"), "--no-figures"])
        == 0
    )
    assert len((tmp_path / "r" / "trajectory.tum").read_text().splitlines()) == len(log)
    # Options of bags are refused for a rawlog, not ignored.
    argv = ["convert", str(tmp_path / "a.rawlog"), str(tmp_path / "bag2"), "--skip-gaps"]
    assert main([*argv, "--scan-topic", "/scan"]) == 2
    err = capsys.readouterr().err
    assert "--scan-topic, --skip-gaps: options of ROS bags" in err and err.count("\n") == 1


def test_simplemap_to_ros_map_and_force(mrpt, tmp_path, capsys):
    _, calls = mrpt
    src = tmp_path / "m.simplemap.gz"
    src.write_bytes(b"")
    out = tmp_path / "m.yaml"
    assert main(["convert", str(src), str(out), "--resolution", "0.1"]) == 0
    assert calls == [("simplemap", str(src), 0.1), ("write_ros_map", str(out), 6)]
    assert "6 x 4 cells of 0.1 m" in capsys.readouterr().out
    out.unlink()  # the PGM beside it still there: refused as well
    assert main(["convert", str(src), str(out)]) == 2
    assert "m.pgm: exists; give --force" in capsys.readouterr().err
    assert main(["convert", str(src), str(out), "--force"]) == 0
    assert out.is_file()
