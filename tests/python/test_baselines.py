"""The DQN baseline (gtsom_nav.experiments.baselines): reproducible, same files and protocol
as GTSOM runs."""

from __future__ import annotations

import builtins

import numpy as np
import pytest

import gtsom_nav
from conftest import GROUND_TRUTH, small_config
from gtsom_nav.analysis.route_lengths import learning_route_ratio
from gtsom_nav.cli import main
from gtsom_nav.envs.maze import MazeEnv
from gtsom_nav.experiments.baselines import dqn_hyperparams, require_sb3, run_dqn, steps_of_run
from gtsom_nav.experiments.run import run_experiment
from gtsom_nav.io.run_folder import (
    EPISODE_COLUMNS,
    EVALUATION_COLUMNS,
    read_episodes,
    read_evaluation,
)


@pytest.mark.slow
def test_a_seeded_dqn_run_is_reproducible_bit_for_bit(tmp_path):
    kwargs = {"config": small_config(None, "world.max_steps=60"), "eval_every": 4}
    a = run_dqn("cross", 1, 300, tmp_path / "a", **kwargs)
    run_dqn("cross", 1, 300, tmp_path / "b", **kwargs)  # same seed: same files
    for name in ("episodes.csv", "evaluation.csv"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    assert (tmp_path / "a" / "episodes.csv").read_text().splitlines()[0] == ",".join(
        EPISODE_COLUMNS
    )
    assert (tmp_path / "a" / "evaluation.csv").read_text().splitlines()[0] == ",".join(
        EVALUATION_COLUMNS
    )
    rows = read_episodes(tmp_path / "a" / "episodes.csv")
    assert a["episodes"] == len(rows) >= 2
    assert sum(r["steps"] for r in rows) <= 300
    assert all(r["n_units"] == r["n_groups"] == r["n_states"] == 0 for r in rows)
    evals = read_evaluation(tmp_path / "a" / "evaluation.csv")
    # Every 4 episodes, then after the last one; each covers the 3 starts of the cross.
    expected = sorted({*range(4, len(rows) + 1, 4), len(rows)})
    assert sorted({r["after_episode"] for r in evals}) == expected
    assert [r["start_index"] for r in evals] == [0, 1, 2] * len(expected)
    assert [r["noise_seed"] for r in evals[:3]] == [
        gtsom_nav.evaluation_seed(1, expected[0], j) for j in range(3)
    ]
    assert (tmp_path / "a" / "summary.json").is_file()
    assert a["method"] == "dqn" and a["greedy_success_final"] is not None
    # The start each training episode's reset drew, and the routes against the fewest actions.
    assert {r["start"] for r in rows} <= {0, 1, 2}
    assert a["fewest_actions"] == [15, 15, 14]
    assert (a["route_ratio_last_50"], a["route_ratio_last_50_n"]) == learning_route_ratio(
        rows, [15, 15, 14]
    )
    assert "greedy_route_ratio_final" in a
    # Another seed, another run.
    run_dqn("cross", 2, 100, tmp_path / "c", **kwargs)
    assert (
        read_episodes(tmp_path / "c" / "episodes.csv")
        != rows[: len(read_episodes(tmp_path / "c" / "episodes.csv"))]
    )


def test_evaluation_does_not_change_dqn_training(tmp_path):
    run_dqn(
        "corridor",
        0,
        250,
        tmp_path / "eval",
        config=small_config(None, "world.max_steps=60"),
        eval_every=1,
    )
    run_dqn(
        "corridor",
        0,
        250,
        tmp_path / "final",
        config=small_config(None, "world.max_steps=60"),
        eval_every=0,
    )
    assert (tmp_path / "eval" / "episodes.csv").read_bytes() == (
        tmp_path / "final" / "episodes.csv"
    ).read_bytes()
    assert (
        len({r["after_episode"] for r in read_evaluation(tmp_path / "final" / "evaluation.csv")})
        == 1
    )


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"steps": -5}, "steps must be an integer >= 1"),
        ({"steps": 0}, "steps must be an integer >= 1"),
        ({"steps": 2.5}, "steps must be an integer"),
        ({"maze": "no_such_maze"}, "maze 'no_such_maze'"),
        ({"seed": -1}, "seed must be"),
        ({"eval_every": -1}, "eval_every must be"),
        ({"eval_episodes_per_start": 0}, "eval_episodes_per_start must be"),
        ({"eval_every": 2, "eval_every_steps": 100}, "not both"),
        ({"observation": "pixels"}, "observation must be one of"),
        ({"pose_source": "gps"}, "pose_source must be one of"),
    ],
)
def test_bad_arguments_are_refused_naming_them(tmp_path, kwargs, message):
    args = {"maze": "cross", "seed": 0, "steps": 10, "out_dir": tmp_path / "run", **kwargs}
    with pytest.raises(ValueError, match=message):
        run_dqn(**args)
    assert not (tmp_path / "run").exists()


def test_cli_refuses_bad_baseline_options(tmp_path, capsys):
    assert (
        main(
            ["baseline", "dqn", "--maze", "nowhere", "--steps", "10", "--out", str(tmp_path / "x")]
        )
        == 2
    )
    assert "maze 'nowhere'" in capsys.readouterr().err
    assert main(["baseline", "dqn", "--out", str(tmp_path / "x")]) == 2
    assert "--steps" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["baseline", "dqn", "--steps", "-3"])
    assert "argument --steps: must be >=" in capsys.readouterr().err


def test_an_existing_run_folder_is_not_overwritten(tmp_path):
    run_dqn(
        "corridor",
        0,
        50,
        tmp_path / "run",
        config=small_config(None, "world.max_steps=60"),
        eval_every=0,
    )
    with pytest.raises(FileExistsError, match="already holds a run"):
        run_dqn(
            "corridor", 0, 50, tmp_path / "run", config=small_config(None, "world.max_steps=60")
        )


def test_missing_stable_baselines3_says_which_extra_to_install(monkeypatch):
    real_import = builtins.__import__

    def no_sb3(name, *args, **kwargs):
        if name.split(".")[0] == "stable_baselines3":
            raise ImportError("No module named 'stable_baselines3'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_sb3)
    with pytest.raises(ImportError, match=r"pip install 'gtsom-nav\[baselines\]'"):
        require_sb3()


def test_steps_of_a_gtsom_run_folder_and_scaled_hyperparameters(tmp_path):
    config = small_config(3, GROUND_TRUTH)
    result = run_experiment(config, tmp_path / "run", figures=False)
    assert steps_of_run(tmp_path / "run") == result.summary["total_steps"]
    with pytest.raises(FileNotFoundError, match="not a run folder"):
        steps_of_run(tmp_path / "nothing")
    assert dqn_hyperparams(120_000)["target_update_interval"] == 5_000
    short = dqn_hyperparams(4_800)
    assert (short["learning_starts"], short["target_update_interval"]) == (40, 200)
    assert short["learning_rate"] == dqn_hyperparams(120_000)["learning_rate"]


def test_env_ranges_pose_and_start_index():
    env = MazeEnv("cross", observation="ranges_pose", pose_source="ground_truth")
    assert env.observation_space.shape == (20,)
    obs, _ = env.reset(seed=3, options={"start_index": 2})
    assert env.observation_space.contains(obs)
    start, b = env.maze.starts[2], env.maze.bounds  # the south arm, facing north
    half = max(b.max_x - b.min_x, b.max_y - b.min_y) / 2
    cx, cy = (b.min_x + b.max_x) / 2, (b.min_y + b.max_y) / 2
    assert obs[16:] == pytest.approx(
        [(start.x - cx) / half, (start.y - cy) / half, np.cos(start.theta), np.sin(start.theta)],
        abs=1e-5,
    )
    again, _ = env.reset(seed=3, options={"start_index": 2})
    assert np.array_equal(obs, again)
    other, _ = env.reset(seed=4, options={"start_index": 2})
    assert not np.array_equal(obs[:16], other[:16])  # other noise
    with pytest.raises(ValueError, match="start_index"):
        env.reset(options={"start_index": 3})
    mapped = MazeEnv("cross", observation="ranges_pose")
    obs, _ = mapped.reset(seed=0)
    for _ in range(3):
        obs, *_ = mapped.step(2)
    assert mapped.observation_space.contains(obs)
    assert mapped.mapper is not None and mapped.mapper.steps == 3
    with pytest.raises(ValueError, match="observation must be one of"):
        MazeEnv("cross", observation="image")


def test_stable_baselines3_check_env_accepts_ranges_pose():
    from stable_baselines3.common.env_checker import check_env

    check_env(MazeEnv("cross", observation="ranges_pose"), warn=True)
