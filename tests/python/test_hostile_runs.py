"""Hostile runs: two processes into one folder, a recording killed or out of space, resume
flags, leftovers of a killed sweep, a closed pipe. Each case once lost a run or a recording,
or was accepted silently."""

from __future__ import annotations

import contextlib
import errno
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import GROUND_TRUTH, small_config
from gtsom_nav.cli import EXIT_BROKEN_PIPE, main
from gtsom_nav.experiments.record import parse_episodes
from gtsom_nav.experiments.run import run_experiment
from gtsom_nav.experiments.sweep import run_sweep

CLI = [sys.executable, "-m", "gtsom_nav.cli"]


def files_of(folder: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(folder)): p.read_bytes()
        for p in sorted(folder.rglob("*"))
        if p.is_file() and p.suffix != ".png"
    }


@contextlib.contextmanager
def held(folder: Path, kind: str, kill: bool = False, reuse: bool = False):
    """A child process that claims ``folder`` (as a run or sweep writing into it would) and
    holds it until the block ends (``kill``: SIGKILL, else its stdin closes)."""
    code = (
        "import sys; from gtsom_nav.io.run_folder import claim_folder; "
        f"claim_folder(sys.argv[1], {kind!r}, reuse={reuse}); print('held', flush=True); "
        "sys.stdin.read()"
    )
    child = subprocess.Popen(
        [sys.executable, "-c", code, str(folder)],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        text=True,
    )
    with child:
        assert child.stdout is not None and child.stdout.readline().strip() == "held"
        try:
            yield child
        finally:
            if kill:
                child.kill()
            child.stdin.close()
            child.wait()


# ---- two writers, one folder ------------------------------------------------------------------


def test_a_second_run_into_a_folder_in_use_is_refused_at_once(tmp_path):
    # Both runs exited 0 and the folder held the second's config and episodes.
    out = tmp_path / "run"
    with held(out, "run", kill=True):
        with pytest.raises(FileExistsError, match="another gtsom-nav process"):
            run_experiment(small_config(2, GROUND_TRUTH), out, figures=False)
        assert not (out / "config.toml").exists()
    # The lock dies with its process, however it ended: the folder is free again.
    run_experiment(small_config(2, GROUND_TRUTH), out, figures=False)
    assert (out / "checkpoint.bin").is_file()


def test_a_second_sweep_into_a_folder_in_use_is_refused_before_any_run(tmp_path):
    # Two sweeps at once each failed half their runs.
    out = tmp_path / "sweep"
    with held(out, "sweep"):
        with pytest.raises(FileExistsError, match="another gtsom-nav process"):
            run_sweep(small_config(2, GROUND_TRUTH), out, seeds="0-1", figures=False)
        assert not (out / "runs").exists()


def test_a_resume_of_a_run_in_use_is_refused(tmp_path):
    out = tmp_path / "run"
    run_experiment(small_config(2, GROUND_TRUTH), out, figures=False)
    before = files_of(out)
    with held(out, "run", kill=True, reuse=True):
        with pytest.raises(FileExistsError, match="another gtsom-nav process"):
            run_experiment(small_config(None), out, resume=True, figures=False, episodes=4)
    assert files_of(out) == before


def test_leftovers_of_a_killed_sweep_are_removed_when_it_is_run_again(tmp_path):
    # A kill inside an atomic write leaves its temporary file; it stayed for good.
    out = tmp_path / "sweep"
    config = small_config(2, GROUND_TRUTH)
    run_sweep(config, out, seeds="0", figures=False)
    run = next((out / "runs").iterdir())
    for folder, name in ((out, ".sweep.csv.k1ll3d.tmp"), (run, ".summary.json.x9y8z7.tmp")):
        (folder / name).write_text("half")
    (run / "summary.json").unlink()  # the kill came before the run's summary: it resumes
    run_sweep(config, out, seeds="0", figures=False)
    assert not [p for p in out.rglob("*.tmp")]


# ---- resume and its flags ---------------------------------------------------------------------


def test_resume_with_more_episodes_equals_one_run_of_that_length(tmp_path):
    # --resume r1 --episodes 60 said "30 episodes" and changed nothing.
    settings = (GROUND_TRUTH, "run.eval_every=4", "run.eval_episodes_per_start=1")
    run_experiment(small_config(6, *settings), tmp_path / "short", figures=False)
    run_experiment(small_config(None), tmp_path / "short", resume=True, figures=False, episodes=10)
    run_experiment(small_config(10, *settings), tmp_path / "long", figures=False)
    for name in ("episodes.csv", "evaluation.csv", "checkpoint.bin", "config.toml"):
        assert (tmp_path / "short" / name).read_bytes() == (tmp_path / "long" / name).read_bytes()


def test_a_resume_killed_while_extending_still_loads_its_checkpoint(tmp_path):
    out = tmp_path / "run"
    run_experiment(small_config(4, GROUND_TRUTH), out, figures=False)
    # The kill came after config.toml took the new count, before the checkpoint did.
    from gtsom_nav import Config
    from gtsom_nav.io.files import atomic_write

    atomic_write(out / "episodes-before.json", '{"episodes": 4}\n')
    config = Config.load(out / "config.toml")
    config.set("run.episodes", 7)
    config.save(out / "config.toml")
    run_experiment(small_config(None), out, resume=True, figures=False)
    run_experiment(small_config(7, GROUND_TRUTH), tmp_path / "once", figures=False)
    assert (out / "checkpoint.bin").read_bytes() == (
        tmp_path / "once" / "checkpoint.bin"
    ).read_bytes()
    assert not (out / "episodes-before.json").exists()


@pytest.mark.parametrize(
    "flags, named",
    [
        (["--seed", "2"], "--seed"),
        (["--seed", "0"], "--seed"),
        (["--maze", "t_maze"], "--maze"),
        (["--set", "gtsom.a_T=0.8"], "--set"),
        (["--preset", "default"], "--preset"),
        (["--out", "elsewhere"], "--out"),
        (["--episodes", "2"], "holds 4 episodes already"),
        (["--record", "1"], "--record"),
    ],
)
def test_resume_refuses_the_flags_it_cannot_honour_and_changes_nothing(
    tmp_path, capsys, flags, named
):
    out = tmp_path / "run"
    run_experiment(small_config(4, GROUND_TRUTH), out, figures=False)
    before = files_of(out)
    assert main(["run", "--resume", str(out), "--quiet", *flags]) == 2
    assert named in capsys.readouterr().err
    assert files_of(out) == before


# ---- recordings -------------------------------------------------------------------------------


def bag_messages(folder: Path) -> list[tuple[str, int, bytes]]:
    from rosbags.highlevel import AnyReader

    with AnyReader([folder]) as reader:
        return [(c.topic, t, bytes(raw)) for c, t, raw in reader.messages()]


@pytest.fixture(scope="module")
def whole_recording(tmp_path_factory):
    pytest.importorskip("rosbags")
    out = tmp_path_factory.mktemp("whole") / "run"
    run_experiment(small_config(12, GROUND_TRUTH), out, figures=False, record=range(1, 13))
    return bag_messages(out / "record")


def test_a_recording_killed_mid_run_is_recorded_whole_on_resume(tmp_path, whole_recording):
    # SIGKILL after 11 of 60 episodes left record.mcap at 0 bytes; --resume finished the
    # episodes, recorded nothing and said nothing.
    out = tmp_path / "run"
    options = ["--quiet", "--set", GROUND_TRUTH]
    child = subprocess.Popen(
        [*CLI, "run", "--episodes", "12", "--record", "1-12", "--out", str(out), *options],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    episodes = out / "episodes.csv"
    while child.poll() is None:
        if episodes.is_file() and len(episodes.read_text().splitlines()) >= 5:
            break
        time.sleep(0.01)
    child.send_signal(signal.SIGKILL)
    child.wait()
    run_experiment(small_config(None), out, resume=True, figures=False)
    assert bag_messages(out / "record") == whole_recording
    assert not (out / ".record.partial").exists()


def test_a_recording_out_of_space_names_the_file_and_resumes_whole(
    tmp_path, monkeypatch, whole_recording
):
    # ENOSPC said "[Errno 28] No space left on device" naming no file, and the resumed bag
    # was unreadable after space was freed.
    from gtsom_nav.io import ros_msgs

    real = ros_msgs.Ros2BagWriter.write
    calls = {"n": 0}

    def full_disk(self, *args):
        calls["n"] += 1
        if calls["n"] > 300:
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(self, *args)

    out = tmp_path / "run"
    monkeypatch.setattr(ros_msgs.Ros2BagWriter, "write", full_disk)
    with pytest.raises(OSError) as e:
        run_experiment(small_config(12, GROUND_TRUTH), out, figures=False, record=range(1, 13))
    assert e.value.errno == errno.ENOSPC and e.value.filename.endswith("record.mcap")
    monkeypatch.setattr(ros_msgs.Ros2BagWriter, "write", real)
    run_experiment(small_config(None), out, resume=True, figures=False)
    assert bag_messages(out / "record") == whole_recording


@pytest.mark.parametrize(
    "spec",
    ["\u0663", "1,\u0663", "\u0967-2", "\uff13"],  # Arabic-Indic, Devanagari, full width
)
def test_record_takes_ascii_digits_only(spec):
    # "--record ٣" (an Arabic-Indic three) was accepted as episode 3.
    with pytest.raises(ValueError, match="is not an episode or a range"):
        parse_episodes(spec, 10)


def test_episode_counts_take_ascii_digits_only(capsys):
    with pytest.raises(SystemExit):
        main(["run", "--episodes", "٣"])
    assert "not a whole number" in capsys.readouterr().err


# ---- a closed pipe ----------------------------------------------------------------------------


def test_a_closed_stdout_pipe_ends_the_command_quietly():
    # `gtsom-nav mazes | head -2` ended with "error: [Errno 32] Broken pipe" and exit 2.
    read, write = os.pipe()
    os.close(read)  # the reader is gone before a byte is written
    try:
        done = subprocess.run([*CLI, "mazes"], stdout=write, stderr=subprocess.PIPE, text=True)
    finally:
        os.close(write)
    assert done.returncode == EXIT_BROKEN_PIPE
    assert done.stderr == ""
