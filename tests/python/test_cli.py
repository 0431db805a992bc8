"""The gtsom-nav command line."""

from __future__ import annotations

import pytest

from gtsom_nav.cli import main


def test_demo_prints_what_the_network_learnt(capsys):
    assert main(["demo", "--stream", "corridor", "--steps", "3000", "--seed", "1"]) == 0
    out = capsys.readouterr().out
    assert "GTSOM demo: 3000 steps" in out
    assert "group 0:" in out


def test_demo_refuses_a_negative_step_count(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["demo", "--steps", "-5"])
    assert exc.value.code == 2
    assert "must be >= 0" in capsys.readouterr().err


# ---- a user's mistake: one line, exit status 2; a bug: a traceback and a plea ---------------

QUICK = ["--set", "mapper.mode=ground_truth", "--episodes", "2", "--quiet"]


def one_error_line(err: str, command: str) -> str:
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith(f"gtsom-nav {command}: error: "), err
    assert "Traceback" not in err
    return lines[0]


def write_pgm(path, width, height, body=b"\0" * 16):
    """A binary PGM whose header claims width x height pixels (the body may be short)."""
    path.write_bytes(b"P5\n%d %d\n255\n" % (width, height) + body)


def map_yaml(tmp_path, image):
    yaml = tmp_path / "map.yaml"
    yaml.write_text(
        f"image: {image}\nresolution: 0.05\norigin: [0, 0, 0]\nstarts: [[0.2, 0.2, 0]]\n"
        "goal: [0.5, 0.5]\n"
    )
    return yaml


def bad_inputs(tmp_path):
    """(argv, what the line must name) of mistakes a user makes, every subcommand."""
    folder = tmp_path / "a_folder"
    folder.mkdir()
    bad_toml = tmp_path / "bad.toml"
    bad_toml.write_text("[gtsom\nalpha = 0.5\n")
    not_utf8 = tmp_path / "latin1.toml"
    not_utf8.write_bytes(b"# caf\xe9\n")
    unknown_key = tmp_path / "unknown.toml"
    unknown_key.write_text("[gtsom]\nnonsense = 1\n")
    write_pgm(tmp_path / "huge.pgm", 100_000, 100_000)
    huge_map = map_yaml(tmp_path, "huge.pgm")
    damaged_run = tmp_path / "damaged_run"
    damaged_run.mkdir()
    (damaged_run / "episodes.csv").write_text("episode,steps\n1,x\n")
    file = tmp_path / "a_file"
    file.write_text("x")
    out = str(tmp_path / "out")
    return [
        (["run", "--config", str(tmp_path / "missing.toml"), "--out", out], "missing.toml"),
        (["run", "--config", str(folder), "--out", out], "a_folder"),
        (["run", "--config", str(bad_toml), "--out", out], "bad.toml"),
        (["run", "--config", str(not_utf8), "--out", out], "latin1.toml"),
        (["run", "--config", str(unknown_key), "--out", out], "gtsom.nonsense"),
        (["run", *QUICK, "--maze", str(folder), "--out", out], "a_folder"),
        (["run", *QUICK, "--maze", str(huge_map), "--out", out], "is larger than MAX_MAP_PIXELS"),
        (["run", *QUICK, "--maze", str(tmp_path / "no.yaml"), "--out", out], "no.yaml"),
        (["run", *QUICK, "--maze", "no_such_maze", "--out", out], "no_such_maze"),
        (["run", *QUICK, "--set", "run.episodes=99999999999999999999999"], "run.episodes"),
        (["run", *QUICK, "--set", "world.n_rays=1e3", "--out", out], "world.n_rays"),
        (["run", *QUICK, "--out", str(file)], "a_file"),
        (["run", "--resume", str(folder)], "not a run folder"),
        (["run", "--resume", str(file)], "a_file"),
        (["render", "--run", str(folder)], "a_folder"),
        (["render", "--maze", str(folder)], "a_folder"),
        (["sweep", *QUICK, "--seeds", "0", "--out", str(file)], "a_file"),
        (["sweep", *QUICK, "--seeds", "0", "--maze", str(folder), "--out", out], "a_folder"),
        (["sweep", *QUICK, "--seeds", "0", "--grid", "gtsom.nope=1,2", "--out", out], "gtsom.nope"),
        (["demo", "--stream", "dwell", "--steps", "100", "--out", str(file)], "a_file"),
        (["baseline", "dqn", "--steps-from", str(folder)], "a_folder"),
        (["baseline", "dqn", "--steps-from", str(damaged_run)], "episodes.csv"),
        (["baseline", "dqn", "--steps", "10", "--maze", str(folder), "--out", out], "a_folder"),
    ]


def test_every_subcommand_refuses_bad_input_in_one_line(tmp_path, capsys):
    for argv, needle in bad_inputs(tmp_path):
        try:
            status = main(argv)
        except SystemExit as e:  # argparse's own refusals: also status 2, usage + one line
            assert e.code == 2, argv
            assert needle in capsys.readouterr().err, argv
            continue
        assert status == 2, argv
        line = one_error_line(capsys.readouterr().err, argv[0])
        assert needle in line, (argv, line)


def test_a_pgm_claiming_a_huge_image_is_one_line(tmp_path, capsys):
    write_pgm(tmp_path / "huge.pgm", 100_000, 100_000)
    argv = ["run", *QUICK, "--maze", str(map_yaml(tmp_path, "huge.pgm"))]
    assert main([*argv, "--out", str(tmp_path / "out")]) == 2
    line = one_error_line(capsys.readouterr().err, "run")
    assert "huge.pgm" in line and "is larger than MAX_MAP_PIXELS" in line


def test_a_maze_that_is_a_folder_is_one_line(tmp_path, capsys):
    (tmp_path / "maze.txt").mkdir()
    (tmp_path / "maze.yaml").mkdir()
    for maze in ("maze.txt", "maze.yaml"):
        argv = ["run", *QUICK, "--maze", str(tmp_path / maze), "--out", str(tmp_path / "out")]
        assert main(argv) == 2
        assert maze in one_error_line(capsys.readouterr().err, "run")


def test_episodes_and_a_set_of_the_same_key_are_refused(tmp_path, capsys):
    argv = ["run", *QUICK, "--set", "run.episodes=99999999999999999999999"]
    assert main([*argv, "--out", str(tmp_path / "out")]) == 2
    line = one_error_line(capsys.readouterr().err, "run")
    assert "run.episodes" in line and "--episodes" in line
    assert not (tmp_path / "out").exists()


def test_a_bug_prints_its_traceback_and_asks_to_report_it(monkeypatch, capsys):
    from gtsom_nav.cli import commands

    def broken(args):
        raise TypeError("an internal mistake")

    monkeypatch.setattr(commands, "cmd_mazes", broken)
    assert main(["mazes"]) == 1
    err = capsys.readouterr().err
    assert "Traceback" in err and "TypeError: an internal mistake" in err
    assert "internal error" in err and "please report it" in err


def test_ctrl_c_is_status_130_without_a_traceback(monkeypatch, capsys):
    from gtsom_nav.cli import commands

    def interrupted(args):
        raise KeyboardInterrupt

    monkeypatch.setattr(commands, "cmd_mazes", interrupted)
    assert main(["mazes"]) == 130
    err = capsys.readouterr().err
    assert "interrupted" in err and "Traceback" not in err
