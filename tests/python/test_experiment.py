"""Runs into run folders: files, determinism, kill-and-resume, the command line."""

from __future__ import annotations

import signal
import subprocess
import sys
import time

import pytest

import gtsom_nav
from conftest import small_config
from gtsom_nav import Config
from gtsom_nav.analysis.runs import summarize
from gtsom_nav.cli import main
from gtsom_nav.experiments.run import agent_params, config_fingerprint, run_experiment
from gtsom_nav.io.mazes import load_maze
from gtsom_nav.io.run_folder import EPISODE_COLUMNS, read_episodes


def test_a_run_writes_its_folder(tmp_path):
    result = run_experiment(small_config(12, "run.seed=3"), tmp_path / "run")
    out = tmp_path / "run"
    for name in (
        "config.toml",
        "episodes.csv",
        "summary.json",
        "checkpoint.bin",
        "reward.png",
        "groups.png",
        "map.png",
    ):
        assert (out / name).is_file(), name
    for png in ("reward.png", "groups.png", "map.png"):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    rows = read_episodes(out / "episodes.csv")
    assert len(rows) == 12
    assert (out / "episodes.csv").read_text().splitlines()[0] == ",".join(EPISODE_COLUMNS)
    assert [r["episode"] for r in rows] == list(range(1, 13))
    assert {r["outcome"] for r in rows} <= {"goal", "collision", "timeout"}
    # The resolved config loads back equal and names the maze.
    saved = Config.load(out / "config.toml")
    assert saved.run.maze == "cross" and saved.run.episodes == 12
    assert config_fingerprint(saved) == config_fingerprint(result_config(result))
    s = result.summary
    assert s["episodes"] == 12 and s["maze"] == "cross" and s["seed"] == 3
    assert s["final_units"] == rows[-1]["n_units"]
    assert s["steps_per_second"] > 0
    assert s["total_steps"] == sum(r["steps"] for r in rows)


def result_config(result) -> Config:
    return Config.load(result.out_dir / "config.toml")


def test_summary_by_hand():
    rows = [
        {
            "episode": 1,
            "outcome": "collision",
            "n_units": 2,
            "n_groups": 1,
            "n_states": 3,
            "ate": 0.1,
            "total_reward": -101.0,
            "steps": 2,
        },
        {
            "episode": 2,
            "outcome": "goal",
            "n_units": 3,
            "n_groups": 1,
            "n_states": 4,
            "ate": 0.3,
            "total_reward": 90.0,
            "steps": 11,
        },
        {
            "episode": 3,
            "outcome": "timeout",
            "n_units": 4,
            "n_groups": 2,
            "n_states": 5,
            "ate": 0.2,
            "total_reward": -300.0,
            "steps": 300,
        },
    ]
    s = summarize(rows, window=2)
    assert s["first_goal_episode"] == 2
    assert s["success_rate_last_2"] == 0.5
    assert (s["goals"], s["collisions"], s["timeouts"]) == (1, 1, 1)
    assert s["final_units"] == 4 and s["final_groups"] == 2 and s["final_states"] == 5
    assert s["mean_ate"] == pytest.approx(0.2)


def test_same_seed_twice_gives_identical_episodes(tmp_path):
    run_experiment(small_config(12, "run.seed=3"), tmp_path / "a", figures=False)
    run_experiment(small_config(12, "run.seed=3"), tmp_path / "b", figures=False)
    run_experiment(small_config(12, "run.seed=4"), tmp_path / "c", figures=False)
    a = (tmp_path / "a" / "episodes.csv").read_bytes()
    assert a == (tmp_path / "b" / "episodes.csv").read_bytes()
    assert a != (tmp_path / "c" / "episodes.csv").read_bytes()


class Stop(Exception):
    pass


def test_interrupted_and_resumed_equals_uninterrupted(tmp_path):
    run_experiment(small_config(12, "run.seed=3"), tmp_path / "whole", figures=False)

    def stop_after_five(done, total, row):
        if done == 5:
            raise Stop

    with pytest.raises(Stop):
        run_experiment(
            small_config(12, "run.seed=3"),
            tmp_path / "cut",
            figures=False,
            progress=stop_after_five,
        )
    assert len(read_episodes(tmp_path / "cut" / "episodes.csv")) == 5
    run_experiment(Config(), tmp_path / "cut", resume=True, figures=False)
    assert (tmp_path / "cut" / "episodes.csv").read_bytes() == (
        tmp_path / "whole" / "episodes.csv"
    ).read_bytes()


@pytest.mark.slow
def test_killed_run_resumes_to_the_same_episodes(tmp_path):
    """SIGKILL a `gtsom-nav run` once it has checkpointed, resume it, compare."""
    args = ["--preset", "default", "--episodes", "40", "--seed", "5", "--quiet"]
    assert main(["run", *args, "--out", str(tmp_path / "whole")]) == 0
    cut = tmp_path / "cut"
    proc = subprocess.Popen(
        [sys.executable, "-m", "gtsom_nav.cli", "run", *args, "--out", str(cut)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + 120
        while not (cut / "checkpoint.bin").exists() and proc.poll() is None:
            if time.monotonic() > deadline:
                raise AssertionError("the run never wrote a checkpoint")
            time.sleep(0.005)
        proc.send_signal(signal.SIGKILL)
    finally:
        proc.wait()
    done = len(read_episodes(cut / "episodes.csv")) if (cut / "episodes.csv").exists() else 0
    assert done < 40, "the run finished before it was killed"
    assert main(["run", "--resume", str(cut), "--quiet"]) == 0
    for name in ("episodes.csv", "evaluation.csv", "checkpoint.bin"):
        assert (cut / name).read_bytes() == (tmp_path / "whole" / name).read_bytes(), name


def test_checkpoint_is_refused_under_another_config(tmp_path):
    run_experiment(small_config(3, "run.seed=3"), tmp_path / "run", figures=False)
    config = Config.load(tmp_path / "run" / "config.toml")
    other = config.copy().set("gtsom.a_T", 0.8)
    data = (tmp_path / "run" / "checkpoint.bin").read_bytes()
    with pytest.raises(RuntimeError, match="another configuration"):
        gtsom_nav.Agent.from_bytes(
            load_maze("cross"), agent_params(other), data, config_fingerprint(other)
        )
    with pytest.raises(RuntimeError, match="checkpoint"):
        gtsom_nav.Agent.from_bytes(
            load_maze("cross"),
            agent_params(config),
            data[: len(data) // 2],
            config_fingerprint(config),
        )


def test_agent_checkpoint_continues_bit_for_bit():
    params = agent_params(small_config(12, "run.seed=3"))
    maze = load_maze("cross")
    a = gtsom_nav.Agent(maze, params)
    a.run(6)
    b = gtsom_nav.Agent.from_bytes(maze, params, a.to_bytes("t"), "t")
    assert [r.to_dict() for r in b.history] == [r.to_dict() for r in a.history]
    ra, rb = a.run(6), b.run(6)
    assert [r.to_dict() for r in ra] == [r.to_dict() for r in rb]
    assert a.to_bytes() == b.to_bytes()
    a.begin_episode()
    with pytest.raises(RuntimeError, match="between episodes"):
        a.to_bytes()


def test_an_existing_run_folder_is_not_overwritten(tmp_path):
    run_experiment(small_config(2, "run.seed=3"), tmp_path / "run", figures=False)
    with pytest.raises(FileExistsError, match="already holds a run"):
        run_experiment(small_config(2, "run.seed=3"), tmp_path / "run", figures=False)


def test_cli_run_prints_a_summary(tmp_path, capsys):
    out = tmp_path / "run"
    assert main(["run", "--episodes", "4", "--seed", "1", "--out", str(out), "--quiet"]) == 0
    text = capsys.readouterr().out
    assert f"{out}: 4 episodes on cross (seed 1)" in text
    assert len(read_episodes(out / "episodes.csv")) == 4


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--set", "gtsom.a_T=2"], "gtsom.a_T"),
        (["--set", "gtsom.nonsense=1"], "gtsom.nonsense"),
        (["--set", "world.n_rays=abc"], "world.n_rays"),
        (["--maze", "no_such_maze"], "no_such_maze"),
        (["--preset", "no_such_preset"], "no_such_preset"),
    ],
)
def test_cli_run_refuses_bad_input_naming_it(tmp_path, capsys, argv, message):
    out = tmp_path / "run"
    assert main(["run", *argv, "--episodes", "2", "--out", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert message in err
    assert not (out / "episodes.csv").exists()


def test_cli_resume_of_a_folder_without_a_run(tmp_path, capsys):
    assert main(["run", "--resume", str(tmp_path), "--quiet"]) == 2
    assert "not a run folder" in capsys.readouterr().err


def test_cli_mazes_lists_the_builtins(capsys):
    assert main(["mazes"]) == 0
    out = capsys.readouterr().out
    for name in gtsom_nav.Maze.builtin_names():
        assert name in out


def test_cli_render_writes_a_gif(tmp_path):
    run = tmp_path / "run"
    assert main(["run", "--episodes", "2", "--out", str(run), "--quiet"]) == 0
    gif = tmp_path / "episode.gif"
    assert main(["render", "--run", str(run), "--out", str(gif)]) == 0
    from PIL import Image

    with Image.open(gif) as im:
        assert im.format == "GIF" and im.n_frames >= 2
    # Rendering does not change the run.
    assert len(read_episodes(run / "episodes.csv")) == 2


def test_load_maze_refuses_what_it_cannot_read(tmp_path):
    with pytest.raises(ValueError, match="not a built-in"):
        load_maze(str(tmp_path / "missing.txt"))
    ascii_maze = tmp_path / "m.txt"
    ascii_maze.write_text("#####\n#S.G#\n#####\n")
    assert load_maze(str(ascii_maze)).name == "m"
