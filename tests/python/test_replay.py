"""gtsom-nav replay (gtsom_nav.experiments.replay) and gtsom-nav convert (gtsom_nav.io.convert)
on logs recorded in the simulator, which also give the ground truth."""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest

from gtsom_nav import WorldParams
from gtsom_nav.cli import main
from gtsom_nav.cli.logs import ScanProgress
from gtsom_nav.experiments.replay import (
    mapper_params_for,
    reduce_scans,
    replay,
    simulated_log,
    tum_lines,
)
from gtsom_nav.io.ros_bag import read_bag, write_ros2_bag
from gtsom_nav.io.scan_log import ScanLog, yaw_from_quaternion

FILES = (
    "map.yaml",
    "map.pgm",
    "trajectory.tum",
    "situations.csv",
    "replay.json",
    "map.png",
    "groups.png",
)


@pytest.fixture(scope="module")
def sim():
    return simulated_log("cross", 120, seed=3)


def test_the_simulated_log_is_a_walk_with_noisy_odometry(sim):
    log, truth = sim
    assert len(log) == len(truth) >= 60
    assert log.n_rays == 16 and not log.needs_valid_flags
    assert np.ptp(truth[:, 0]) + np.ptp(truth[:, 1]) > 2.0  # it moves
    drift = np.hypot(*(log.odometry[:, :2] - truth[:, :2]).T)
    assert drift[0] == 0.0 and drift[-1] > 0.0
    exact, truth2 = simulated_log("cross", 120, seed=3, exact_odometry=True)
    assert np.allclose(exact.odometry[:, :2], truth2[:, :2])


def test_reduce_scans_sectors_min_range_clip_and_no_return():
    ranges = np.array([[1.0, 2.0, np.nan, np.nan, 9.0, 0.5, 3.0, 3.0]])
    log = ScanLog.from_arrays(
        "t",
        [1],
        ranges,
        angle_min=-1.0,
        angle_increment=0.25,
        range_min=0.1,
        range_max=10.0,
        odometry=[[0, 0, 0]],
    )
    # 4 sectors of 2 rays: min 1.0; no return -> 1; 9 clipped at 4 -> 1; min 0.5
    assert reduce_scans(log, 4, 4.0).tolist() == [[0.25, 1.0, 0.125, 0.75]]
    # More sectors than rays: empty sectors read 1 (ray i is in sector floor(i * 16 / 8)).
    r = reduce_scans(log, 16, 4.0)[0]
    assert r[0] == 0.25 and r[1] == 1.0 and r[2] == 0.5
    with pytest.raises(ValueError, match="sectors"):
        reduce_scans(log, 0)
    with pytest.raises(ValueError, match="clip"):
        reduce_scans(log, 4, -1.0)


def test_mapper_params_follow_the_scanner():
    log, _ = simulated_log(
        "cross", 5, seed=0, world=WorldParams(n_rays=181, fov=math.pi, range_max=20.0)
    )
    params = mapper_params_for(log, "icp_slam")
    assert params.initial_half_extent == 20.0 and params.mode.name == "icp_slam"
    with pytest.raises(ValueError, match="mapper"):
        mapper_params_for(log, "mcl")


def test_replay_writes_the_run_folder(sim, tmp_path):
    log, truth = sim
    result = replay(log, tmp_path / "r")
    for name in FILES:
        assert (tmp_path / "r" / name).is_file(), name
    # TUM: one line per scan, 8 numbers, the stamp in seconds with 9 decimals, the mapper's poses.
    lines = (tmp_path / "r" / "trajectory.tum").read_text().splitlines()
    assert len(lines) == len(log)
    for line, ns, pose in zip(lines, log.stamps_ns.tolist(), result.poses):
        t, x, y, z, qx, qy, qz, qw = line.split()
        assert t == f"{ns // 10**9}.{ns % 10**9:09d}"
        assert (float(x), float(y), float(z)) == (pose[0], pose[1], 0.0)
        yaw = yaw_from_quaternion(float(qx), float(qy), float(qz), float(qw))
        assert math.remainder(yaw - pose[2], 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
    # situations.csv: a row per scan; winners are units the network held; groups of the end.
    rows = list(csv.DictReader((tmp_path / "r" / "situations.csv").read_text().splitlines()))
    assert len(rows) == len(log)
    assert [int(r["winner"]) for r in rows] == result.winners.tolist()
    groups = result.gtsom.groups()
    for r in rows:
        g = int(r["group"])
        if g > 0:
            assert int(r["winner"]) in groups[g - 1]
    alive = set(result.gtsom.ids.tolist())
    assert {int(r["winner"]) for r in rows if int(r["group"]) > 0} <= alive
    assert float(rows[-1]["time_s"]) == pytest.approx(log.stamps[-1])
    # scan_to_map corrects the odometry's drift: far nearer the truth than odometry alone.
    err = np.hypot(*(result.poses[:, :2] - truth[:, :2]).T)
    drift = np.hypot(*(log.odometry[:, :2] - truth[:, :2]).T)
    assert np.sqrt((err**2).mean()) < 0.5 * np.sqrt((drift**2).mean())


def test_with_exact_odometry_the_trajectory_stays_on_the_truth(tmp_path):
    log, truth = simulated_log("cross", 80, seed=5, exact_odometry=True)
    result = replay(log, tmp_path / "r", mapper="odometry", figures=False)
    assert np.abs(result.poses[:, :2] - truth[:, :2]).max() < 1e-6
    result = replay(log, tmp_path / "s", mapper="scan_to_map", figures=False)
    assert np.hypot(*(result.poses[:, :2] - truth[:, :2]).T).max() < 0.15


def test_same_log_same_seed_same_files_bit_for_bit(sim, tmp_path):
    log, _ = sim
    replay(log, tmp_path / "a", seed=2)
    replay(log, tmp_path / "b", seed=2)
    for name in FILES:
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name


def test_replay_refuses_a_foreign_folder(sim, tmp_path):
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("mine")
    with pytest.raises(FileExistsError, match="not a gtsom-nav folder"):
        replay(sim[0], tmp_path / "mine")


def test_no_return_rays_are_flagged_not_walls(tmp_path):
    """A NaN (no return) becomes valid=False on its ray only; a scan without one carries no
    flags (the simulator's path); the replay inserts nothing along the flagged ray."""
    log, _ = simulated_log("cross", 10, seed=0)
    ranges = log.ranges.copy()
    ranges[3, 2] = np.nan
    holed = ScanLog.from_arrays(
        "holed",
        log.stamps_ns,
        ranges,
        angle_min=log.angle_min,
        angle_increment=log.angle_increment,
        range_min=0.0,
        range_max=log.range_max,
        odometry=log.odometry,
    )
    assert holed.range_scan(2).valid.all()  # no flags: every ray a return
    flags = holed.range_scan(3).valid
    assert flags.tolist() == [i != 2 for i in range(16)]
    assert replay(holed, tmp_path / "r").out_dir.is_dir()


def test_cli_replay_of_a_bag_and_its_errors(sim, tmp_path, capsys):
    log, _ = sim
    write_ros2_bag(log, tmp_path / "bag")
    out = tmp_path / "run"
    assert (
        main(
            [
                "replay",
                str(tmp_path / "bag"),
                "--out",
                str(out),
                "--mapper",
                "odometry",
                "--sectors",
                "8",
                "--no-figures",
            ]
        )
        == 0
    )
    said = capsys.readouterr()
    assert f"{len(log)} scans of 16 rays" in said.out
    # Not a terminal: plain progress lines, a tenth of the log each, no carriage return.
    assert "\r" not in said.err and said.err.splitlines()[-1] == f"scan {len(log)}/{len(log)}"
    assert len(said.err.splitlines()) == 10
    assert len((out / "trajectory.tum").read_text().splitlines()) == len(log)
    assert main(["replay", str(tmp_path / "bag"), "--out", str(out)]) == 2
    assert "already holds a replay" in capsys.readouterr().err
    (tmp_path / "x.txt").write_text("")
    assert main(["replay", str(tmp_path / "x.txt")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("gtsom-nav replay: error:") and err.count("\n") == 1
    assert main(["replay", str(tmp_path / "none.bag")]) == 2
    assert "none.bag: No such file" in capsys.readouterr().err


def test_cli_convert_bag_to_bag_is_exact_and_refuses_what_it_cannot(sim, tmp_path, capsys):
    log, _ = sim
    write_ros2_bag(log, tmp_path / "in", storage="sqlite3")
    assert main(["convert", str(tmp_path / "in"), str(tmp_path / "out")]) == 0
    back = read_bag(tmp_path / "out")
    for name in ("stamps_ns", "ranges", "odometry"):
        assert getattr(back, name).tobytes() == getattr(log, name).tobytes()
    assert next((tmp_path / "out").glob("*.mcap"))
    capsys.readouterr()
    # An existing OUT without --force; with it, a bag folder is replaced.
    assert main(["convert", str(tmp_path / "in"), str(tmp_path / "out")]) == 2
    assert "exists; give --force" in capsys.readouterr().err
    assert (
        main(
            [
                "convert",
                str(tmp_path / "in"),
                str(tmp_path / "out"),
                "--force",
                "--storage",
                "sqlite3",
            ]
        )
        == 0
    )
    assert next((tmp_path / "out").glob("*.db3"))
    # --force never removes a folder that is not a bag.
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "thesis.tex").write_text("")
    assert main(["convert", str(tmp_path / "in"), str(tmp_path / "mine"), "--force"]) == 2
    assert "not a ROS 2 bag" in capsys.readouterr().err
    assert (tmp_path / "mine" / "thesis.tex").exists()
    for src, out, message in (
        (tmp_path / "a.txt", tmp_path / "o", "not a format gtsom-nav converts"),
        (tmp_path / "in", tmp_path / "o.bag", "give OUT without a suffix"),
        (tmp_path / "m.simplemap.gz", tmp_path / "o.png", "give OUT as MAP.yaml"),
    ):
        (tmp_path / "a.txt").write_text("")
        (tmp_path / "m.simplemap.gz").write_bytes(b"")
        assert main(["convert", str(src), str(out)]) == 2
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err


def test_tum_lines_are_exact_seconds():
    text = tum_lines(np.array([1_000_000_000_000_000_001]), np.array([[1.5, -2.0, 0.0]]))
    assert text == "1000000000.000000001 1.5 -2.0 0.0 0.0 0.0 0.0 1.0\n"


def test_a_broken_rawlog_or_simplemap_is_a_one_line_error_and_leaves_nothing(tmp_path, capsys):
    (tmp_path / "a.rawlog").write_bytes(b"")
    (tmp_path / "m.simplemap.gz").write_bytes(b"not a simplemap")
    assert main(["convert", str(tmp_path / "a.rawlog"), str(tmp_path / "bag")]) == 2
    assert main(["convert", str(tmp_path / "m.simplemap.gz"), str(tmp_path / "m.yaml")]) == 2
    assert main(["replay", str(tmp_path / "a.rawlog"), "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 3, err
    assert "a.rawlog" in err[0] and "m.simplemap.gz" in err[1] and "a.rawlog" in err[2]
    assert not (tmp_path / "bag").exists() and not (tmp_path / "r").exists()
    assert not (tmp_path / "m.yaml").exists() and not (tmp_path / "m.pgm").exists()


def test_the_progress_bar_draws_scans_on_a_terminal_and_plain_lines_in_a_log():
    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    stream = Terminal()
    bar = ScanProgress(stream, width=10)
    for done in range(1, 6):
        bar(done, 5)
    text = stream.getvalue()
    assert text.startswith("\rscan [##........] 1/5") and text.endswith(
        "scan [##########] 5/5\x1b[K\n"
    )
    log = io.StringIO()
    bar = ScanProgress(log, width=10)
    for done in range(1, 6):
        bar(done, 5)
    assert "\r" not in log.getvalue()
    assert log.getvalue().splitlines() == [f"scan {i}/5" for i in range(1, 6)]


def test_cli_replay_takes_gtsom_and_mapper_keys(sim, tmp_path, capsys):
    log, _ = sim
    write_ros2_bag(log, tmp_path / "bag")
    argv = ["replay", str(tmp_path / "bag"), "--no-figures", "--out"]
    assert (
        main(
            [*argv, str(tmp_path / "a"), "--set", "gtsom.tau=0.1", "--set", "mapper.resolution=0.1"]
        )
        == 0
    )
    settings = json.loads((tmp_path / "a" / "replay.json").read_text())
    assert settings["gtsom_params"]["tau"] == 0.1
    assert settings["mapper_params"]["resolution"] == 0.1
    assert settings["mapper_params"]["mode"] == "scan_to_map"
    assert settings["units"] > 2  # faster habituation grows the network on a short log
    for key, message in (
        ("run.seed=1", "gtsom.* and mapper.* keys only"),
        ("mapper.mode=odometry", "--mapper"),
        ("mapper.resolution=-1", "mapper.resolution"),
    ):
        assert main([*argv, str(tmp_path / "b"), "--set", key]) == 2
        assert message in capsys.readouterr().err
