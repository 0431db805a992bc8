"""gtsom-nav convert and replay of MRPT's own files (Debian's mrpt-common data): the SENA
rawlog into ROS 2 bags that read back bit for bit and give the mapper the same trajectory bit
for bit, and the faculty simplemap into a ROS map."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gtsom_nav import GridMapperParams
from gtsom_nav.cli import main
from gtsom_nav.io.rawlog import read_rawlog, replay
from gtsom_nav.io.ros_bag import read_bag
from gtsom_nav.io.ros_map import read_ros_map

DATA = Path("/usr/share/mrpt/datasets")
SENA = DATA / "2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog"
FACULTY = DATA / "malaga-cs-fac-building.simplemap.gz"


@pytest.fixture(scope="module")
def sena():
    return read_rawlog(SENA)


def _same_log(a, b) -> None:
    for name in ("stamps_ns", "ranges", "odometry"):
        assert getattr(a, name).tobytes() == getattr(b, name).tobytes(), name
    geometry = ("angle_min", "angle_increment", "range_min", "range_max", "sensor_pose")
    assert [getattr(a, g) for g in geometry] == [getattr(b, g) for g in geometry]


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_the_sena_rawlog_and_its_ros2_bag_give_one_trajectory_bit_for_bit(sena, storage, tmp_path):
    bag = tmp_path / "sena"
    assert main(["convert", str(SENA), str(bag), "--storage", storage]) == 0
    back = read_bag(bag)
    _same_log(back, sena)
    assert np.isnan(sena.ranges).any()  # the log's no returns survive the round trip as NaN
    params = GridMapperParams.real_scanner()
    ours, theirs = replay(sena, params)["poses"], replay(back, params)["poses"]
    assert ours.tobytes() == theirs.tobytes()


def test_replay_reads_the_rawlog_and_its_bag_alike(sena, tmp_path):
    bag = tmp_path / "sena"
    assert main(["convert", str(SENA), str(bag)]) == 0
    for src, out in ((SENA, tmp_path / "r1"), (bag, tmp_path / "r2")):
        assert main(["replay", str(src), "--out", str(out), "--no-figures", "--quiet"]) == 0
    one, two = ((tmp_path / r / "trajectory.tum").read_text() for r in ("r1", "r2"))
    assert one == two and len(one.splitlines()) == len(sena)


def test_convert_refuses_what_it_cannot_do(tmp_path, capsys):
    bag = tmp_path / "bag"
    assert main(["convert", str(SENA), str(bag)]) == 0
    capsys.readouterr()
    assert main(["convert", str(SENA), str(bag)]) == 2  # an existing OUT
    assert "give --force" in capsys.readouterr().err
    assert main(["convert", str(SENA), str(bag), "--force"]) == 0
    argv = ["convert", str(SENA), str(tmp_path / "bag2"), "--skip-gaps"]
    assert main([*argv, "--scan-topic", "/scan"]) == 2  # options of bags, for a rawlog
    err = capsys.readouterr().err
    assert "--scan-topic, --skip-gaps: options of ROS bags" in err and err.count("\n") == 1
    assert main(["convert", str(tmp_path / "x.txt"), str(tmp_path / "y")]) == 2
    assert "not a format gtsom-nav converts" in capsys.readouterr().err


def test_the_faculty_simplemap_becomes_a_ros_map(tmp_path, capsys):
    out = tmp_path / "faculty.yaml"
    assert main(["convert", str(FACULTY), str(out), "--resolution", "0.1"]) == 0
    assert "cells of 0.1 m" in capsys.readouterr().out
    grid = read_ros_map(out)
    assert grid.resolution == pytest.approx(0.1)
    probability = np.asarray(grid.probability)
    occupied, free = (probability > 0.65).sum(), (probability < 0.196).sum()
    assert occupied > 2000 and free > 10 * occupied  # a building: thousands of wall cells
    out.unlink()  # the image beside it is still there: refused as well
    assert main(["convert", str(FACULTY), str(out)]) == 2
    assert "exists; give --force" in capsys.readouterr().err
    assert main(["convert", str(FACULTY), str(out), "--force"]) == 0
