"""studies/run_suite.py and studies/run_transfer.py: the suite's cells and verdicts computed by
hand, a tiny
suite run end to end (two seeds, one maze), and the studies' censoring."""

from __future__ import annotations

import importlib
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest

from studies import extensions as ext
from studies.presets import study_config
from studies.suite_figure import read_curves

ROOT = Path(__file__).resolve().parents[2]


def tool(name: str) -> ModuleType:
    """The study script of that name (studies/run_NAME.py)."""
    return importlib.import_module(f"studies.run_{'transfer' if name == 'studies' else name}")


def test_a_suite_cell_censors_never_at_the_budget_and_reports_the_medians():
    suite = tool("suite")
    rows = [
        {"first_goal": 10, "success": 0.5, "states": 100},
        {"first_goal": None, "success": 0.0, "states": 300},
        {"first_goal": 30, "success": 1.0, "states": 200},
    ]
    c = suite.cell(rows, budget=50)
    assert c["first"] == 30.0  # median of 10, 30, 51
    assert (c["reached"], c["n"]) == (2, 3)
    assert c["success"] == 0.5 and c["states"] == 200.0
    assert suite.show({**c, "first": 51.0}, 50).startswith("never")


def test_every_seed_of_a_maze_is_a_row_with_each_columns_run():
    suite = tool("suite")
    rows = {
        "default": [
            {"seed": 2, "first_goal": None, "success": 0.0, "states": 7},
            {"seed": 1, "first_goal": 4, "success": 0.5, "states": 9},
        ],
        "grid": [{"seed": 1, "first_goal": 12, "success": 1.0, "states": 3}],
    }
    lines = suite.seed_lines("cross", rows)
    assert lines[0] == "<details><summary>cross: every seed</summary>"
    assert "| seed | default | grid |" in lines
    assert "| 1 | 4 / 0.50 / 9 | 12 / 1.00 / 3 |" in lines
    assert "| 2 | never / 0.00 / 7 | - |" in lines  # a seed one column lacks
    assert lines.index("| 1 | 4 / 0.50 / 9 | 12 / 1.00 / 3 |") < lines.index(
        "| 2 | never / 0.00 / 7 | - |"
    )


def test_the_verdict_is_the_suites_bar():
    suite = tool("suite")
    grid = {"first": 100.0, "success": 0.90, "states": 1000.0}
    assert suite.verdict({"first": 100.0, "success": 0.88, "states": 5000.0}, grid, False) == "met"
    assert suite.verdict({"first": 101.0, "success": 1.0, "states": 10.0}, grid, False) == "not met"
    assert suite.verdict({"first": 50.0, "success": 0.87, "states": 10.0}, grid, False) == "not met"
    # Largest mazes: also 30% sooner, or 30% fewer states.
    assert suite.verdict({"first": 80.0, "success": 0.9, "states": 900.0}, grid, True) == "not met"
    assert suite.verdict({"first": 70.0, "success": 0.9, "states": 900.0}, grid, True) == "met"
    assert suite.verdict({"first": 90.0, "success": 0.9, "states": 700.0}, grid, True) == "met"


def test_a_tiny_suite_runs_and_writes_its_table(tmp_path, monkeypatch):
    suite = tool("suite")
    monkeypatch.setattr(suite, "EPISODES", {**suite.EPISODES, "corridor": 3})
    out = tmp_path / "suite.md"
    argv = ["suite.py", "--mazes", "corridor", "--seeds", "1-2", "--work", str(tmp_path / "w")]
    monkeypatch.setattr("sys.argv", [*argv, "--out", str(out), "--workers", "1"])
    assert suite.main() == 0
    text = out.read_text()
    assert "| corridor (3) |" in text and "(vs grid" in text
    assert "<details><summary>corridor: every seed</summary>" in text
    every = [line for line in text.splitlines() if line.startswith(("| 1 |", "| 2 |"))]
    assert len(every) == 2 and all(line.count(" / ") == 6 for line in every)  # 3 columns
    assert len(list((tmp_path / "w" / "corridor" / "grid_inherit" / "runs").iterdir())) == 2
    # the figure beside the table, from the runs' episodes: 2 seeds x 3 episodes per preset
    assert "(suite_curves.png)" in text and (tmp_path / "suite_curves.png").stat().st_size > 0
    curves = read_curves(tmp_path / "w" / "corridor" / "default")
    assert {k: v.shape for k, v in curves.items()} == {k: (2, 3) for k in curves}
    assert set(np.unique(curves["success"])) <= {0.0, 1.0} and (curves["states"] >= 1).all()
    with pytest.raises(SystemExit):
        monkeypatch.setattr("sys.argv", ["suite.py", "--mazes", "nowhere"])
        suite.main()


def tiny_suite(tmp_path, monkeypatch, name: str, presets: str, *extra: str):
    """studies/run_suite.py on the corridor, one seed, two episodes: (module, argv, the file)."""
    suite = tool("suite")
    monkeypatch.setattr(suite, "EPISODES", {**suite.EPISODES, "corridor": 2})
    argv = ["suite.py", "--mazes", "corridor", "--seeds", "1", "--work", str(tmp_path / "w")]
    run = [*argv, "--out", str(tmp_path / name), "--presets", presets, "--workers", "1"]
    monkeypatch.setattr("sys.argv", [*run, *extra])
    assert suite.main() == 0
    return suite, argv, (tmp_path / name).read_text()


def test_suite_presets_choose_the_columns_and_the_figure_follows_the_table(tmp_path, monkeypatch):
    suite, argv, text = tiny_suite(
        tmp_path, monkeypatch, "suite_frontier.md", "frontier,grid_inherit_frontier"
    )
    header = "| maze (episodes) | frontier | grid_inherit_frontier | bar: frontier |"
    assert header in text
    assert "(vs grid_inherit_frontier)" in text
    assert "--presets frontier,grid_inherit_frontier" in text  # the command that made it
    assert (tmp_path / "suite_frontier_curves.png").stat().st_size > 0
    assert not (tmp_path / "suite_curves.png").exists()  # suite.md's figure is left alone
    config = (tmp_path / "w" / "corridor" / "frontier" / "runs").iterdir().__next__()
    text = (config / "config.toml").read_text()
    assert "frontier_optimism = true" in text and 'inherit_scope = "same_unit_first"' in text
    for bad in ("default,nowhere", "default", "grid"):  # unknown; no grid; nothing judged
        monkeypatch.setattr("sys.argv", [*argv, "--presets", bad])
        with pytest.raises(SystemExit):
            suite.main()


def test_a_suite_on_tuning_seeds_says_so_and_names_its_probes(tmp_path, monkeypatch):
    suite, _, text = tiny_suite(tmp_path, monkeypatch, "tuning.md", "near_inherit,grid", "--tuning")
    assert "--presets near_inherit,grid --tuning`" in text  # the command that made it
    assert "**Tuning seeds**" in text and "Seeds nobody tuned on" not in text
    assert suite.PROBES["near_inherit"] in text and suite.PROBES["traces"] not in text
    run = next((tmp_path / "w" / "corridor" / "near_inherit" / "runs").iterdir())
    assert "inherit_radius = 0.45" in (run / "config.toml").read_text()
    _, _, text = tiny_suite(tmp_path, monkeypatch, "tuning.md", "near_inherit,grid")
    assert "Seeds nobody tuned on" in text  # the same runs, held-out wording


def test_every_suite_variant_is_its_preset_with_its_overrides():
    suite = tool("suite")
    for name, (base, overrides) in suite.VARIANTS.items():
        config = study_config(base).apply(overrides)
        for assignment in overrides:  # each takes effect, and none is a no-op on its preset
            key = assignment.split("=")[0]
            assert config.get(key) == study_config(base).override(assignment).get(key)
            assert config.get(key) != study_config(base).get(key), (name, key)
    # the grids of the working preset are the grids without the default's bonus and margin
    base, overrides = suite.VARIANTS["working_grid_inherit"]
    working_grid = study_config(base).apply(overrides)
    assert working_grid.get("exploration.frontier_bonus") == 0.0
    assert working_grid.get("q_learning.random_action_margin") == 0.0
    assert working_grid.get("state_space.kind").name == "grid"
    assert working_grid.get("state_space.inherit_values")
    working = study_config("working")
    assert all(
        working_grid.get(k) == working.get(k)
        for k in working.keys()
        if not k.startswith("state_space.") and k != "run.maze"
    )


def test_places_tool_measures_every_seed_and_refuses_a_grid(tmp_path, monkeypatch):
    places = tool("places")
    monkeypatch.setattr(places, "EPISODES", {**places.EPISODES, "corridor": 3})
    out = tmp_path / "places.md"
    argv = ["places.py", "--mazes", "corridor", "--seeds", "1-2", "--presets", "default"]
    monkeypatch.setattr("sys.argv", [*argv, "--out", str(out), "--workers", "1"])
    assert places.main() == 0
    row = next(line for line in out.read_text().splitlines() if line.startswith("| corridor"))
    assert row.count("; ") == 1 and "1: " in row and "2: " in row  # both seeds, each reported
    # one run measured again equals its row: the runs are pure functions of config and seed
    again = places.measure(("corridor", "default", 1))
    assert f"1: {again['places']:g} / {again['winners_mean']:.1f} /" in row
    assert again["winners_mean"] >= 1.0 and again["states_mean"] >= 1.0
    for bad in ("grid", "nowhere"):
        monkeypatch.setattr("sys.argv", [*argv[:-1], bad, "--out", str(out)])
        with pytest.raises(SystemExit):
            places.main()


def test_the_studies_count_never_as_the_budget_plus_one():
    studies = tool("studies")
    assert studies.cell(None, "x", 100) == "never" and studies.cell(7, "x", 100) == "7"
    assert studies.show(101.0, 100) == "never" and studies.show(7.5, 100) == "7.50"
    rows = [{"seed": 1, "x": None}, {"seed": 2, "x": 4}, {"seed": 3, "x": None}]
    assert studies.summary(rows, "x", 10).startswith("never [")  # the median is censored
    assert studies.summary(rows, "x", 10).endswith("never in 2")
    # a measurement (not an episode count) has no budget: None is "not measured", left out
    rows = [{"seed": 1, "states": None}, {"seed": 2, "states": 400}, {"seed": 3, "states": 500}]
    assert studies.summary(rows, "states", 10) == "450 [400, 500] (2 of 3)"
    assert studies.cell(None, "states", 10) == "-" and studies.cell(401, "states", 10) == "401"


def test_every_study_variant_applies_to_the_default_and_changes_what_it_names():
    studies = tool("studies")
    variants = {
        **studies.VARIANTS,
        **studies.GOAL_VARIANTS,
        **studies.GOAL_NEW_PLACE_VARIANTS,
        **studies.DOOR_VARIANTS,
        **studies.LONG_VARIANTS,
    }
    for name, (base, overrides) in variants.items():
        config = study_config(base).apply(overrides)
        for assignment in overrides:
            key = assignment.split("=")[0]
            assert config.get(key) != study_config(base).get(key), (name, key)
    # the agents named after a preset are that preset, and the suite's columns of the same
    # name the same agents
    suite = tool("suite")
    for name in ("default", "working"):
        assert studies.VARIANTS[name] == (name, [])
        assert suite.VARIANTS[name] == (name, [])
    assert studies.VARIANTS["working + shared"] == ("working", ext.SHARED)
    assert suite.VARIANTS["shared"] == ("shared", [])
    shared = study_config("shared")
    by_hand = study_config("working").apply(ext.SHARED)
    assert all(shared.get(k) == by_hand.get(k) for k in shared.keys())
