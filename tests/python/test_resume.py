"""A run's persistence: episodes.csv appended a line per episode, a checkpoint every
``checkpoint_every`` episodes, and a resume from anywhere (SIGKILL at random points, a torn
last line) that ends with the files of the same run never stopped."""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import GROUND_TRUTH, small_config
from gtsom_nav import Config
from gtsom_nav.experiments.run import CHECKPOINT_EVERY, run_experiment
from gtsom_nav.io.run_folder import read_episodes

#: The summary's keys that time the session (wall clock, steps of this session): the only ones
#: a resumed run may differ in.
SESSION_KEYS = {"wall_time_s", "eval_wall_time_s", "steps_this_session", "steps_per_second"}


def same_run(a: Path, b: Path) -> None:
    """``a`` and ``b`` hold the same finished run: the same bytes of episodes.csv,
    evaluation.csv (when there is one), checkpoint.bin and config.toml, the same summary
    but for the session's timing."""
    for name in ("episodes.csv", "evaluation.csv", "checkpoint.bin", "config.toml"):
        if name == "evaluation.csv" and not (a / name).exists():
            assert not (b / name).exists()
            continue
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    sa, sb = (json.loads((d / "summary.json").read_text()) for d in (a, b))
    assert {k: v for k, v in sa.items() if k not in SESSION_KEYS} == {
        k: v for k, v in sb.items() if k not in SESSION_KEYS
    }


class Stop(Exception):
    pass


def stop_at(n: int):
    def progress(done, total, row):
        if done == n:
            raise Stop

    return progress


def test_episodes_are_appended_and_the_checkpoint_written_every_n(tmp_path):
    out = tmp_path / "run"
    seen = []

    def watch(done, total, row):
        csv, checkpoint = os.stat(out / "episodes.csv"), os.stat(out / "checkpoint.bin")
        lines = (out / "episodes.csv").read_text().count("\n")
        seen.append((done, csv.st_ino, lines, checkpoint.st_ino))

    run_experiment(
        small_config(12, GROUND_TRUTH), out, figures=False, checkpoint_every=5, progress=watch
    )
    # One episodes.csv, appended to (the same file: never replaced), a line per episode.
    assert len({ino for _, ino, _, _ in seen}) == 1
    assert [lines for _, _, lines, _ in seen] == [done + 1 for done, _, _, _ in seen]
    # The checkpoint is replaced (a new file) only after episodes 5, 10 and the last one.
    changed = [d for (d, *_, c), (_, *_, prev) in zip(seen[1:], seen) if c != prev]
    assert changed == [5, 10, 12]


def test_checkpoint_every_defaults_to_a_few_episodes():
    assert 1 < CHECKPOINT_EVERY <= 50


@pytest.mark.parametrize(("stop", "torn"), [(7, "8,-12"), (10, "11"), (3, ""), (10, "")])
def test_a_torn_last_line_is_dropped_and_its_episode_run_again(tmp_path, stop, torn):
    """A kill inside the write of episode stop+1's line leaves part of it (no newline)."""
    config = small_config(14, GROUND_TRUTH, "run.eval_every=4")
    run_experiment(config, tmp_path / "whole", figures=False, checkpoint_every=5)
    cut = tmp_path / "cut"
    with pytest.raises(Stop):
        run_experiment(config, cut, figures=False, checkpoint_every=5, progress=stop_at(stop))
    with open(cut / "episodes.csv", "a", encoding="utf-8") as f:
        f.write(torn)
    # The rows after the checkpoint (at 5 or 10) and the torn line are dropped, then redone.
    run_experiment(Config(), cut, resume=True, figures=False, checkpoint_every=5)
    same_run(tmp_path / "whole", cut)


def test_resumed_several_times_equals_a_run_never_stopped(tmp_path):
    config = small_config(20, GROUND_TRUTH, "run.eval_every=3")
    run_experiment(config, tmp_path / "whole", figures=False, checkpoint_every=4)
    cut = tmp_path / "cut"
    with pytest.raises(Stop):
        run_experiment(config, cut, figures=False, checkpoint_every=4, progress=stop_at(6))
    for stop in (7, 13, 14):  # stopped again during the replayed and the new episodes
        with pytest.raises(Stop):
            run_experiment(
                Config(),
                cut,
                resume=True,
                figures=False,
                checkpoint_every=4,
                progress=stop_at(stop),
            )
    run_experiment(Config(), cut, resume=True, figures=False, checkpoint_every=4)
    same_run(tmp_path / "whole", cut)


def kill_when(proc: subprocess.Popen, episodes: Path, lines: int, extra_s: float) -> None:
    """SIGKILL ``proc`` ``extra_s`` seconds after episodes.csv holds ``lines`` lines (or at
    once if it ends first)."""
    deadline = time.monotonic() + 120
    while proc.poll() is None and time.monotonic() < deadline:
        if episodes.exists() and episodes.read_bytes().count(b"\n") >= lines:
            break
        time.sleep(0.001)
    time.sleep(extra_s)
    proc.send_signal(signal.SIGKILL)
    proc.wait()


@pytest.mark.slow
def test_killed_at_random_points_and_resumed_equals_a_run_never_stopped(tmp_path):
    """`gtsom-nav run` SIGKILLed again and again at random points (a seeded draw: during the
    episodes before and after a checkpoint, in a write, during the figures), resumed each
    time, ends with the files of the run never stopped: episodes.csv, evaluation.csv and
    checkpoint.bin byte for byte, the summary but for its timing."""
    from gtsom_nav.cli import main

    args = ["--preset", "default", "--episodes", "40", "--seed", "5", "--quiet"]
    assert main(["run", *args, "--out", str(tmp_path / "whole")]) == 0
    rng = random.Random(15)
    cut = tmp_path / "cut"
    episodes = cut / "episodes.csv"
    command = [sys.executable, "-m", "gtsom_nav.cli", "run"]
    first = [*command, *args, "--out", str(cut)]
    kills = 0
    for round_ in range(6):
        argv = first if round_ == 0 else [*command, "--resume", str(cut), "--quiet"]
        proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        lines = rng.randint(1, 41)  # the header (after config.toml), then episodes 1-40
        kill_when(proc, episodes, lines, rng.uniform(0.0, 0.02))
        kills += proc.returncode == -signal.SIGKILL
    assert kills >= 3, "the runs ended before they were killed: nothing was tested"
    assert main(["run", "--resume", str(cut), "--quiet"]) == 0
    assert len(read_episodes(episodes)) == 40
    same_run(tmp_path / "whole", cut)
