"""Folders gtsom-nav writes: the marker, what --out refuses, what --resume refuses. Every
refusal leaves the folder's files as they were."""

from __future__ import annotations

import json
import os
import stat

import pytest

from conftest import GROUND_TRUTH, small_config
from gtsom_nav.cli import main
from gtsom_nav.config import Config
from gtsom_nav.experiments.run import CheckpointError, load_agent, run_experiment
from gtsom_nav.experiments.sweep import run_sweep
from gtsom_nav.io.run_folder import (
    CHECKPOINT_FILE,
    EPISODES_FILE,
    MARKER_FILE,
    claim_folder,
    folder_kind,
    read_episodes,
)

QUICK = ["--set", GROUND_TRUTH, "--episodes", "2", "--quiet"]


def one_error_line(err: str, command: str) -> str:
    """The single line a refused command prints (no traceback)."""
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith(f"gtsom-nav {command}: error: "), err
    return lines[0]


def users_folder(tmp_path):
    """A folder of the user's own files, named like a run's."""
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / EPISODES_FILE).write_text("my own data\n")
    (folder / "summary.json").write_text('{"mine": true}\n')
    return folder


def snapshot(folder):
    return {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}


# ---- --out: never over someone else's files -----------------------------------------------


def test_run_out_refuses_a_folder_of_the_users_files(tmp_path, capsys):
    folder = users_folder(tmp_path)
    before = snapshot(folder)
    assert main(["run", *QUICK, "--out", str(folder)]) == 2
    line = one_error_line(capsys.readouterr().err, "run")
    assert str(folder) in line and "not a gtsom-nav folder" in line
    assert snapshot(folder) == before  # nothing written, nothing overwritten


def test_run_out_takes_a_new_an_empty_or_a_marker_only_folder_and_marks_it(tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    marked = claim_folder(tmp_path / "marked", "run")  # as a run killed before its config
    for out in (tmp_path / "new" / "run", empty, marked):
        assert main(["run", *QUICK, "--out", str(out)]) == 0
        assert folder_kind(out) == "run"
        assert len(read_episodes(out / EPISODES_FILE)) == 2


def test_run_out_refuses_a_folder_of_another_kind(tmp_path, capsys):
    sweep = claim_folder(tmp_path / "sweep", "sweep")
    assert main(["run", *QUICK, "--out", str(sweep)]) == 2
    assert "sweep" in one_error_line(capsys.readouterr().err, "run")
    assert not (sweep / EPISODES_FILE).exists()


def test_a_damaged_marker_is_refused_naming_it(tmp_path):
    folder = tmp_path / "run"
    folder.mkdir()
    (folder / MARKER_FILE).write_text("{not json")
    with pytest.raises(ValueError, match=MARKER_FILE):
        claim_folder(folder, "run")


def test_sweep_out_refuses_a_folder_of_the_users_files(tmp_path, capsys):
    folder = users_folder(tmp_path)
    before = snapshot(folder)
    argv = ["sweep", "--seeds", "0", "--episodes", "2", "--set", GROUND_TRUTH, "--quiet"]
    assert main([*argv, "--no-figures", "--out", str(folder)]) == 2
    assert "not a gtsom-nav folder" in one_error_line(capsys.readouterr().err, "sweep")
    assert snapshot(folder) == before
    assert not (folder / "runs").exists()


class NoWork:
    """A backend that must not be asked to run anything."""

    def run(self, tasks):
        assert not tasks
        return iter(())


def test_a_sweep_folder_from_before_the_marker_is_continued(tmp_path):
    config = small_config(2, GROUND_TRUTH)
    first = run_sweep(config, tmp_path / "sweep", seeds=[0], figures=False, workers=1)
    (first.out_dir / MARKER_FILE).unlink()  # as written by an older gtsom-nav
    again = run_sweep(config, tmp_path / "sweep", seeds=[0], figures=False, backend=NoWork())
    assert again.skipped == [r.name for r in first.runs]
    assert folder_kind(again.out_dir) == "sweep"


def test_demo_out_refuses_a_folder_of_the_users_files(tmp_path, capsys):
    folder = users_folder(tmp_path)
    (folder / "dwell.csv").write_text("my own dwell data\n")
    before = snapshot(folder)
    argv = ["demo", "--stream", "dwell", "--steps", "300", "--out", str(folder)]
    assert main(argv) == 2
    assert "not a gtsom-nav folder" in one_error_line(capsys.readouterr().err, "demo")
    assert snapshot(folder) == before


def test_demo_reruns_into_its_own_folder(tmp_path, capsys):
    out = tmp_path / "demo"
    argv = ["demo", "--stream", "dwell", "--steps", "300", "--out", str(out)]
    assert main(argv) == 0
    first = (out / "dwell.csv").read_bytes()
    assert main(argv) == 0  # same command, same folder: its own files rewritten, the same
    assert (out / "dwell.csv").read_bytes() == first
    assert folder_kind(out) == "demo"


def test_dqn_refuses_a_folder_of_the_users_files_before_training(tmp_path):
    from gtsom_nav.experiments.baselines import run_dqn

    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "evaluation.csv").write_text("my own data\n")
    with pytest.raises(FileExistsError, match="not a gtsom-nav folder"):
        run_dqn("cross", 0, 50, folder)
    assert (folder / "evaluation.csv").read_text() == "my own data\n"
    assert sorted(p.name for p in folder.iterdir()) == ["evaluation.csv"]


# ---- --resume: never silently from episode 0 -----------------------------------------------


@pytest.fixture
def three_episodes(tmp_path):
    """A run folder of 3 episodes (of 6), checkpointed after each."""
    out = tmp_path / "run"

    def stop_after_three(done, total, row):
        if done == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_experiment(small_config(6, GROUND_TRUTH), out, figures=False, progress=stop_after_three)
    assert len(read_episodes(out / EPISODES_FILE)) == 3
    return out


def refused_resume(out, capsys, *needles):
    before = (out / EPISODES_FILE).read_bytes()
    assert main(["run", "--resume", str(out), "--quiet"]) == 2
    line = one_error_line(capsys.readouterr().err, "run")
    for needle in needles:
        assert needle in line, line
    assert (out / EPISODES_FILE).read_bytes() == before  # the episodes are kept
    return line


def test_resume_refuses_a_missing_checkpoint_when_episodes_were_written(three_episodes, capsys):
    (three_episodes / CHECKPOINT_FILE).unlink()
    refused_resume(three_episodes, capsys, f"no {CHECKPOINT_FILE}", "3 episode(s)")


def test_resume_refuses_a_checkpoint_that_is_a_symlink_loop(three_episodes, capsys):
    checkpoint = three_episodes / CHECKPOINT_FILE
    checkpoint.unlink()
    os.symlink(checkpoint.name, checkpoint)  # points at itself
    refused_resume(three_episodes, capsys, str(checkpoint), "cannot read")


def test_resume_refuses_a_checkpoint_that_is_a_folder(three_episodes, capsys):
    checkpoint = three_episodes / CHECKPOINT_FILE
    checkpoint.unlink()
    checkpoint.mkdir()
    refused_resume(three_episodes, capsys, str(checkpoint), "is a folder")
    assert checkpoint.is_dir()


def test_resume_refuses_a_damaged_checkpoint_naming_it(three_episodes, capsys):
    checkpoint = three_episodes / CHECKPOINT_FILE
    data = bytearray(checkpoint.read_bytes())
    data[len(data) // 2] ^= 0x01  # one flipped bit
    checkpoint.write_bytes(bytes(data))
    refused_resume(three_episodes, capsys, str(checkpoint), "checkpoint corrupt")
    with pytest.raises(CheckpointError):
        load_agent(three_episodes)


def test_resume_refuses_an_episodes_file_that_is_a_folder(three_episodes, capsys):
    (three_episodes / "summary.json").mkdir()
    assert main(["run", "--resume", str(three_episodes), "--quiet"]) == 2
    assert "summary.json" in one_error_line(capsys.readouterr().err, "run")
    assert len(read_episodes(three_episodes / EPISODES_FILE)) == 3


def test_resume_without_checkpoint_or_episodes_starts_the_run(tmp_path):
    # A run stopped before its first episode ended: config.toml (and the marker) only.
    out = claim_folder(tmp_path / "run", "run")
    small_config(2, GROUND_TRUTH).save(out / "config.toml")
    assert main(["run", "--resume", str(out), "--quiet"]) == 0
    assert len(read_episodes(out / EPISODES_FILE)) == 2


def test_a_run_folder_from_before_the_marker_resumes_and_is_marked(three_episodes):
    (three_episodes / MARKER_FILE).unlink()
    result = run_experiment(Config(), three_episodes, resume=True, figures=False)
    assert len(result.rows) == 6
    assert json.loads((three_episodes / MARKER_FILE).read_text())["kind"] == "run"


def test_files_written_atomically_get_the_umask_s_mode_not_mkstemp_s(tmp_path, monkeypatch):
    # mkstemp makes 0600 files; a run folder shared on a cluster must read like any file.
    import gtsom_nav.io.files as files

    files.atomic_write(tmp_path / "a.txt", "x")
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE((tmp_path / "a.txt").stat().st_mode) == 0o666 & ~umask
    monkeypatch.setattr(files, "_UMASK", 0o027)
    files.atomic_write(tmp_path / "b.bin", b"y")
    assert stat.S_IMODE((tmp_path / "b.bin").stat().st_mode) == 0o640
