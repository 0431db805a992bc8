"""The building study's tool (studies/run_building.py): a row per seed read back from the
sweep's run folders, the fewest actions of the faculty's two starts, and a continued sweep that
gives the same table without claiming a wall time."""

from __future__ import annotations

import json

import pytest

import gtsom_nav as gn
from gtsom_nav.io.run_folder import read_episodes
from studies import run_building

pytestmark = pytest.mark.slow


def test_the_study_writes_a_row_per_seed_from_the_runs(tmp_path):
    sweep, out = tmp_path / "sweep", tmp_path / "faculty.md"
    argv = ["--seeds", "3,4", "--episodes", "2", "--workers", "1", "--sweep", str(sweep)]
    assert run_building.main([*argv, "--out", str(out)]) == 0
    text = out.read_text(encoding="utf-8")
    assert "start 0: 119, start 1: 109" in text  # the fewest actions (test_routes.py)
    assert "The sweep took" in text
    rows = [line for line in text.splitlines() if line.startswith(("| 3 ", "| 4 "))]
    assert len(rows) == 2
    for seed, line in zip((3, 4), rows):
        run = sweep / "runs" / f"faculty__seed={seed:03d}"
        summary = json.loads((run / "summary.json").read_text())
        episodes = read_episodes(run / "episodes.csv")
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert cells[0] == str(seed) and cells[1] == "2"
        first = summary["first_goal_episode"]
        assert cells[2] == ("never" if first is None else str(first))
        assert cells[4] == (
            f"{sum(e['outcome'] == 'collision' for e in episodes)}/"
            f"{sum(e['outcome'] == 'timeout' for e in episodes)}"
        )
        route = summary["route_ratio_last_50"]
        assert cells[6] == ("-" if route is None else f"{route:.2f}")
        assert cells[9] == str(summary["final_states"])
    # Again: every run is complete, so the same rows, and no wall time is claimed.
    again = tmp_path / "again.md"
    assert run_building.main([*argv, "--out", str(again)]) == 0
    second = again.read_text(encoding="utf-8")
    assert "The sweep took" not in second and "not given" in second
    # (steps/s is the run's own, from its summary.json: the rows are the same text)
    assert [r for r in second.splitlines() if r.startswith(("| 3 ", "| 4 "))] == rows


def row(seed: int, first_goal: int | None, route: float | None) -> dict[str, object]:
    return {
        "seed": seed,
        "episodes": 300,
        "first_goal": first_goal,
        "success": 0.9 if first_goal else 0.0,
        "collisions": 3,
        "timeouts": 2,
        "mean_steps": 140.4,
        "route": route,
        "units": 40,
        "groups": 5,
        "states": 900,
        "ate_median": 0.05,
        "ate_p95": None,
        "steps_per_second": 1200.0,
        "total_steps": 50_000,
    }


def test_the_table_gives_each_seeds_route_against_the_fewest_and_their_median():
    fewest = [run_building.maze_fewest_actions(run_building.load_maze("cross"), gn.WorldParams())]
    rows = [row(0, 12, 1.234), row(1, None, None), row(2, 30, 1.5), row(3, 8, 1.1)]
    text = run_building.markdown(rows, command="cmd", fewest=fewest[0], wall="(wall)")
    header = next(line for line in text.splitlines() if line.startswith("| seed "))
    cells = [c.strip() for c in header.strip("|").split("|")]
    assert cells[6] == "route / fewest, last 50 successes"
    assert text.count("| --- ") == len(cells)
    table = {
        line.split("|")[1].strip(): [c.strip() for c in line.strip("|").split("|")]
        for line in text.splitlines()
        if line.startswith("| ") and line[2].isdigit()
    }
    assert [table[s][6] for s in "0123"] == ["1.23", "-", "1.50", "1.10"]
    assert [table[s][9] for s in "0123"] == ["900"] * 4  # the columns after it moved along
    # The median over the seeds that give one: 1.1, 1.234, 1.5.
    assert "median route / fewest over the last 50 successes **1.23** (of the 3 seeds" in text
    none = run_building.markdown([row(0, None, None)], command="c", fewest=fewest[0], wall="")
    assert "route / fewest over the last 50 successes: - (no seed gives one)" in none
