"""Over real DDS on loopback: the agent node driving the simulator in lockstep writes the
episodes.csv of `gtsom-nav run` with the same config and seed, byte for byte; a checkpoint
trained on the cross reaches the goal through ROS 2 in at least 9 of 10 greedy episodes."""

from __future__ import annotations

import pytest

from conftest import GROUND_TRUTH, small_config
from gtsom_nav.experiments.run import run_experiment
from gtsom_nav.io.run_folder import read_episodes
from ros2_support import finish, gtsom_nav, new_domain, ros_env, stop

pytestmark = pytest.mark.slow


def sim_and_node(tmp_path, config_file, node_args, *, seed_args=()):
    env = ros_env(new_domain())
    sim = gtsom_nav(
        ["sim", "--ros", "--lockstep", "--config", str(config_file), *seed_args],
        env,
        tmp_path / "sim.log",
    )
    node = gtsom_nav(
        ["ros", *node_args, "--ros-args", "-p", "use_sim_time:=true"], env, tmp_path / "node.log"
    )
    return sim, node


def without_starts(text: str) -> str:
    """An episodes.csv's text with every row's start cell (the last column) empty."""
    header, *rows = text.splitlines()
    assert header.endswith(",start")
    return "\n".join([header, *(r[: r.rindex(",") + 1] for r in rows)]) + "\n"


def lockstep_run(tmp_path, config):
    """``config`` run in one process and over ROS 2 (the simulator in lockstep driven by
    the node); their episodes.csv files."""
    config_file = tmp_path / "config.toml"
    config.save(config_file)
    reference = run_experiment(config, tmp_path / "in_process", figures=False)
    sim, node = sim_and_node(
        tmp_path,
        config_file,
        ["learn", "--config", str(config_file), "--out", str(tmp_path / "ros")],
    )
    try:
        assert finish(node, timeout=240) == 0, (tmp_path / "node.log").read_text()
    finally:
        stop(sim)
    assert (tmp_path / "ros" / "config.toml").read_bytes() == (
        reference.out_dir / "config.toml"
    ).read_bytes()
    return reference.out_dir / "episodes.csv", tmp_path / "ros" / "episodes.csv"


def test_lockstep_run_over_ros2_equals_the_run_in_one_process(tmp_path):
    # Localization from the ground truth: what the wire rounds (float32 ranges, poses as
    # quaternions) cannot reach the map's error figures. 30 episodes, range and odometry
    # noise on: first goals and collisions, ~1000 steps.
    config = small_config(30, GROUND_TRUTH, "world.max_steps=80", "run.seed=5")
    expected, got = lockstep_run(tmp_path, config)
    # Byte for byte but the start column: the node's episodes begin on what the robot
    # observes, at no start it knows, so its start cells are empty.
    assert got.read_text() == without_starts(expected.read_text())
    rows = read_episodes(got)
    assert len(rows) == 30 and {r["outcome"] for r in rows} >= {"goal", "collision"}


def test_lockstep_run_with_scan_matching_equals_the_run_but_for_rounding(tmp_path):
    # The default config (scan-to-map ICP): a LaserScan carries float32 ranges and /odom
    # poses, not the world's float64 ranges and increments, so the mapper's estimate (and the
    # trajectory error, ate) differs in the last digits; every other column is the same.
    config = small_config(12, "world.max_steps=60", "run.seed=5")
    expected, got = lockstep_run(tmp_path, config)
    a, b = read_episodes(expected), read_episodes(got)
    assert len(a) == len(b) == 12
    for x, y in zip(a, b):
        assert y["start"] is None and x["start"] is not None
        assert {k: v for k, v in x.items() if k not in ("ate", "start")} == {
            k: v for k, v in y.items() if k not in ("ate", "start")
        }
        assert y["ate"] == pytest.approx(x["ate"], abs=1e-6)


def test_a_checkpoint_trained_on_the_cross_reaches_the_goal_through_ros2(tmp_path):
    config = small_config(150, "run.eval_every=0")
    trained = run_experiment(config, tmp_path / "trained", figures=False)
    config_file = tmp_path / "trained" / "config.toml"
    sim, node = sim_and_node(
        tmp_path,
        config_file,
        ["act", str(trained.out_dir), "--episodes", "10", "--out", str(tmp_path / "act")],
        seed_args=("--set", "run.seed=77"),
    )
    try:
        assert finish(node, timeout=240) == 0, (tmp_path / "node.log").read_text()
    finally:
        stop(sim)
    rows = read_episodes(tmp_path / "act" / "episodes.csv")
    assert len(rows) == 10
    assert sum(r["outcome"] == "goal" for r in rows) >= 9, rows
