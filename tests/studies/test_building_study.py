"""The building study's tool (studies/run_building.py): a row per seed read back from the
sweep's run folders, the fewest actions of the faculty's two starts, and a continued sweep that
gives the same table without claiming a wall time."""

from __future__ import annotations

import json

import pytest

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
        assert cells[8] == str(summary["final_states"])
    # Again: every run is complete, so the same rows, and no wall time is claimed.
    again = tmp_path / "again.md"
    assert run_building.main([*argv, "--out", str(again)]) == 0
    second = again.read_text(encoding="utf-8")
    assert "The sweep took" not in second and "not given" in second
    # (steps/s is the run's own, from its summary.json: the rows are the same text)
    assert [r for r in second.splitlines() if r.startswith(("| 3 ", "| 4 "))] == rows
