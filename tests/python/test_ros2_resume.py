"""Ctrl-C (SIGINT) stops the agent node over ROS 2 and leaves a run folder that resumes: the
episodes before the checkpoint stay as they were, and the resumed node runs to the end."""

from __future__ import annotations

import pytest

from conftest import small_config
from gtsom_nav.experiments.run import load_agent
from gtsom_nav.io.run_folder import read_episodes
from ros2_support import finish, gtsom_nav, new_domain, ros_env, rows, stop, wait_for

pytestmark = pytest.mark.slow

EXIT_INTERRUPTED = 130


def test_sigint_leaves_a_folder_that_resumes(tmp_path):
    config = small_config(8, "world.max_steps=40", "run.seed=3")
    config_file = tmp_path / "config.toml"
    config.save(config_file)
    out = tmp_path / "ros"
    env = ros_env(new_domain())
    sim_args = ["sim", "--ros", "--lockstep", "--config", str(config_file)]
    sim = gtsom_nav(sim_args, env, tmp_path / "sim.log")
    node = gtsom_nav(
        [
            "ros",
            "learn",
            "--config",
            str(config_file),
            "--out",
            str(out),
            "--ros-args",
            "-p",
            "use_sim_time:=true",
        ],
        env,
        tmp_path / "node.log",
    )
    try:
        wait_for(lambda: rows(out / "episodes.csv") >= 3, 120, "3 episodes", [node])
        assert stop(node) == EXIT_INTERRUPTED
    finally:
        stop(sim)
    before = read_episodes(out / "episodes.csv")
    assert 3 <= len(before) < 8
    # The checkpoint holds every episode that ended (one is written after each).
    assert len(load_agent(out).history) == len(before)
    sim = gtsom_nav(sim_args, env, tmp_path / "sim2.log")
    node = gtsom_nav(
        ["ros", "learn", "--resume", str(out), "--ros-args", "-p", "use_sim_time:=true"],
        env,
        tmp_path / "node2.log",
    )
    try:
        assert finish(node, timeout=180) == 0, (tmp_path / "node2.log").read_text()
    finally:
        stop(sim)
    after = read_episodes(out / "episodes.csv")
    assert len(after) == 8 and after[: len(before)] == before
    assert [r["episode"] for r in after] == list(range(1, 9))
    assert len(load_agent(out).history) == 8
