"""gtsom-nav run --record EPISODES (gtsom_nav.experiments.record): the chosen episodes as a
ROS 2 bag, read back with rosbags and checked against episodes.csv and the agent's trace."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from rosbags.highlevel import AnyReader

from conftest import small_config
from gtsom_nav.cli import main
from gtsom_nav.experiments.record import parse_episodes, recorded
from gtsom_nav.experiments.run import record_row, run_experiment
from gtsom_nav.io.ros_bag import read_bag
from gtsom_nav.io.run_folder import read_episodes
from gtsom_nav.io.scan_log import yaw_from_quaternion

RECORD = [2, 4, 5]


def test_parse_episodes():
    assert parse_episodes("1,5,100-110", 110) == [1, 5, *range(100, 111)]
    assert parse_episodes(" 3 , 1-3 ", 5) == [1, 2, 3]
    for spec, message in (
        ("", "not an episode"),
        ("a", "not an episode"),
        ("1,,2", "not an"),
        ("3-1", "runs upwards"),
        ("0", "numbered from 1"),
        ("5,111", "episode 111 is beyond the run's 110"),
    ):
        with pytest.raises(ValueError, match=message):
            parse_episodes(spec, 110)
    assert recorded([1, 2, 3, 5, 7, 8]) == "1-3, 5, 7-8"


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("record")
    config = small_config(6)
    plain = run_experiment(config, root / "plain", figures=False)
    rec = run_experiment(config, root / "rec", figures=False, record=RECORD)
    return plain, rec


def messages(folder):
    out = {}
    with AnyReader([folder]) as reader:
        for connection, stamp, raw in reader.messages():
            msg = reader.deserialize(raw, connection.msgtype)
            out.setdefault(connection.topic, []).append((stamp, msg))
    return out


def test_recording_changes_nothing_in_the_run(runs):
    plain, rec = runs
    for name in ("episodes.csv", "checkpoint.bin", "config.toml"):
        assert (plain.out_dir / name).read_bytes() == (rec.out_dir / name).read_bytes(), name
    assert not (plain.out_dir / "record").exists()


def test_the_bag_matches_episodes_csv_and_the_trace(runs):
    _, rec = runs
    rows = read_episodes(rec.out_dir / "episodes.csv")
    got = messages(rec.out_dir / "record")
    n = sum(rows[e - 1]["steps"] + 1 for e in RECORD)  # the start and each step
    for topic in (
        "/scan",
        "/odom",
        "/tf",
        "/ground_truth",
        "/gtsom_nav/pose",
        "/gtsom_nav/winner",
        "/gtsom_nav/group",
    ):
        assert len(got[topic]) == n, topic
    assert len(got["/map"]) == len(RECORD) and len(got["/tf_static"]) == 1
    stamps = [s for s, _ in got["/scan"]]
    assert stamps == sorted(set(stamps))
    trace = rec.agent.trace()
    keep = np.isin(trace["episode"], [e - 1 for e in RECORD])
    truth = np.array(
        [(m.pose.pose.position.x, m.pose.pose.position.y) for _, m in got["/ground_truth"]]
    )
    assert np.array_equal(truth, np.c_[trace["true_x"][keep], trace["true_y"][keep]])
    est = [(stamp, m.pose) for stamp, m in got["/gtsom_nav/pose"]]  # with covariance
    assert np.array_equal([m.pose.position.x for _, m in est], trace["est_x"][keep])
    heading = [
        yaw_from_quaternion(*(getattr(m.pose.orientation, k) for k in "xyzw")) for _, m in est
    ]
    # The covariance: ROS's 6x6 (x, y, z, roll, pitch, yaw), the mapper's 3x3 at x, y, yaw.
    cov = np.array([m.covariance for _, m in est]).reshape(-1, 6, 6)
    assert (cov[:, 2, :] == 0).all() and (cov[:, [0, 5], [0, 5]] >= 0).all()
    assert (cov[:, 0, 0] > 0).any()  # zero at each start (the pose is told), then grows
    assert np.allclose(
        np.remainder(np.array(heading) - trace["est_theta"][keep] + math.pi, 2 * math.pi) - math.pi,
        0,
        atol=1e-12,
    )
    assert [m.data for _, m in got["/gtsom_nav/winner"]] == trace["winner"][keep].tolist()
    assert all(m.data >= 1 for _, m in got["/gtsom_nav/group"])
    # Each recorded episode's end: its episodes.csv row, as the live node publishes it.
    ends = got["/gtsom_nav/episode"]
    got_rows = [json.loads(m.data) for _, m in ends]
    assert got_rows == [record_row(rec.agent.history[e - 1]) for e in RECORD]
    # (the row's ate is its episodes.csv text, as the live node's JSON has it)
    assert [{**r, "ate": float(r["ate"])} for r in got_rows] == [rows[e - 1] for e in RECORD]
    assert [s for s, _ in ends] == [s for s, _ in got["/map"]]
    # Each episode's odometry starts at its true start pose.
    starts = np.flatnonzero(trace["action"][keep] == -1)
    assert len(starts) == len(RECORD)
    odom = got["/odom"]
    for k in starts:
        p = odom[k][1].pose.pose.position
        assert (p.x, p.y) == (truth[k, 0], truth[k, 1])
    # The scans: no echo is +inf (REP 117); the rest within the range.
    ranges = np.array([m.ranges for _, m in got["/scan"]])
    assert np.isinf(ranges).any() and np.isfinite(ranges).any()
    finite = ranges[np.isfinite(ranges)]
    assert finite.min() >= 0 and finite.max() < got["/scan"][0][1].range_max
    grid = got["/map"][-1][1]
    assert grid.info.width * grid.info.height == len(grid.data)
    assert set(np.unique(grid.data)) <= set(range(-1, 101)) and (grid.data > 50).any()
    # Our own reader takes the bag as a log.
    log = read_bag(rec.out_dir / "record")
    assert len(log) == n and np.isnan(log.ranges).sum() == np.isinf(ranges).sum()


def test_cli_record_refuses_bad_specs_before_running(tmp_path, capsys):
    out = tmp_path / "run"
    for spec in ("7", "0", "2-x"):
        assert main(["run", "--episodes", "6", "--record", spec, "--out", str(out), "--quiet"]) == 2
        err = capsys.readouterr().err
        assert err.startswith("gtsom-nav run: error: --record") and err.count("\n") == 1
        assert not out.exists()
    assert main(["run", "--resume", str(out), "--record", "1"]) == 2
    assert "not with --resume" in capsys.readouterr().err


def test_cli_record_without_rosbags_says_which_extra_before_running(tmp_path, capsys, monkeypatch):
    import sys

    for name in [m for m in sys.modules if m == "rosbags" or m.startswith("rosbags.")]:
        monkeypatch.setitem(sys.modules, name, None)
    monkeypatch.setitem(sys.modules, "rosbags", None)
    out = tmp_path / "run"
    assert main(["run", "--episodes", "2", "--record", "1", "--out", str(out), "--quiet"]) == 2
    assert "pip install 'gtsom-nav[ros]'" in capsys.readouterr().err
    assert not out.exists()
