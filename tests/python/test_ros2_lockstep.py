"""Over real DDS on loopback: the agent node driving the simulator in lockstep writes the
episodes.csv of `gtsom-nav run` with the same config and seed, byte for byte; a checkpoint
trained on the cross reaches the goal through ROS 2 in at least 9 of 10 greedy episodes."""

from __future__ import annotations

import pytest
from ros2_support import finish, gtsom_nav, new_domain, ros_env, stop

from conftest import small_config
from gtsom_nav.experiments.run import run_experiment
from gtsom_nav.io.run_folder import read_episodes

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


def test_lockstep_run_over_ros2_equals_the_run_in_one_process(tmp_path):
    # The default config (scan-to-map localization, range and odometry noise), 12 episodes:
    # first goals and collisions, a few hundred steps.
    config = small_config(12, "world.max_steps=60", "run.seed=5")
    config_file = tmp_path / "config.toml"
    config.save(config_file)
    reference = run_experiment(config, tmp_path / "in_process", figures=False)
    sim, node = sim_and_node(
        tmp_path, config_file, ["learn", "--config", str(config_file), "--out", str(tmp_path / "ros")]
    )
    try:
        assert finish(node, timeout=240) == 0, (tmp_path / "node.log").read_text()
    finally:
        stop(sim)
    expected = (reference.out_dir / "episodes.csv").read_bytes()
    got = (tmp_path / "ros" / "episodes.csv").read_bytes()
    assert got == expected
    assert len(read_episodes(tmp_path / "ros" / "episodes.csv")) == 12
    assert (tmp_path / "ros" / "config.toml").read_bytes() == (
        reference.out_dir / "config.toml"
    ).read_bytes()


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
