"""episodes.csv's ``start`` column: the start each learning episode began at (the world's
draw, EpisodeRecord.start_index), empty for a live robot's episode, and files written before
the column still read (start None, no learnt route ratio)."""

from __future__ import annotations

import json

import pytest

import gtsom_nav as gn
from conftest import GROUND_TRUTH, small_config
from gtsom_nav.analysis.route_lengths import learning_route_ratio
from gtsom_nav.experiments.run import run_experiment
from gtsom_nav.experiments.sweep import SWEEP_CSV, run_sweep, summarize_sweep, write_sweep_csv
from gtsom_nav.io.files import csv_text, read_csv_rows
from gtsom_nav.io.run_folder import (
    EPISODE_COLUMNS,
    EPISODES_FILE,
    episode_row,
    episodes_csv,
    read_episodes,
    record_row,
)
from gtsom_nav.ros.session import LiveRun

OLD_COLUMNS = [c for c in EPISODE_COLUMNS if c != "start"]


def test_a_runs_rows_name_the_start_the_world_drew(tmp_path):
    result = run_experiment(small_config(9, GROUND_TRUTH, "run.seed=2"), tmp_path / "run")
    rows = read_episodes(tmp_path / "run" / EPISODES_FILE)
    history = result.agent.history
    assert [r["start"] for r in rows] == [h.start_index for h in history]
    assert all(0 <= r["start"] < 3 for r in rows)  # the cross's three starts
    assert len({r["start"] for r in rows}) > 1
    assert record_row(history[0])["start"] == history[0].start_index
    # An episode asked to begin at a start records it.
    result.agent.begin_episode(1)
    while result.agent.in_episode:
        result.agent.step()
    assert result.agent.history[-1].start_index == 1


def test_an_old_episodes_file_without_the_column_reads_with_no_start(tmp_path):
    rows = [
        episode_row(1, 90.0, 11, gn.Outcome.goal, 0.0, start=0),
        episode_row(2, -100.0, 4, gn.Outcome.collision, 0.0, start=2),
    ]
    old = tmp_path / "old.csv"
    old.write_text(csv_text(OLD_COLUMNS, [{c: r[c] for c in OLD_COLUMNS} for r in rows]))
    typed = read_episodes(old)
    assert [r["start"] for r in typed] == [None, None]
    assert [r["steps"] for r in typed] == [11, 4]
    assert learning_route_ratio(typed, [10, 15, 14]) == (None, 0)
    new = tmp_path / "new.csv"
    new.write_text(episodes_csv(rows))
    assert [r["start"] for r in read_episodes(new)] == [0, 2]
    assert learning_route_ratio(read_episodes(new), [10, 15, 14]) == (1.1, 1)
    # None is written as an empty cell, and read back as None.
    unknown = tmp_path / "unknown.csv"
    unknown.write_text(episodes_csv([episode_row(1, 90.0, 11, gn.Outcome.goal, 0.0)]))
    assert unknown.read_text().splitlines()[1].endswith(",")
    assert read_episodes(unknown)[0]["start"] is None


@pytest.mark.parametrize("cell", ["x", "-1", "1.5"])
def test_a_damaged_start_cell_is_refused_naming_the_file(tmp_path, cell):
    path = tmp_path / "episodes.csv"
    path.write_text(",".join(EPISODE_COLUMNS) + "\n" + f"1,90.0,11,goal,0,0,0,0.0,{cell}\n")
    with pytest.raises(ValueError, match=r"episodes\.csv: not a readable episodes\.csv"):
        read_episodes(path)


def test_a_live_robots_episode_has_an_empty_start_and_no_route_ratio(tmp_path):
    # The live node's session (no rclpy needed): the episode begins on an observation made
    # elsewhere, here a world of the same maze, as a robot's scan and start pose.
    run = LiveRun.learn(small_config(2, GROUND_TRUTH, "world.max_steps=20"), tmp_path / "run")
    try:
        agent = run.agent
        world = gn.World(agent.maze, agent.params.world, seed=5)
        first = world.reset_at(2)
        agent.begin_episode(first.scan, first.true_pose)
        while agent.in_episode:
            s = world.step(gn.Action(agent.choose_action()))
            agent.observe(s.scan, s.odometry, s.reward, s.outcome, s.episode_step, s.true_pose)
        assert agent.history[-1].start_index == -1
        row = run.episode_ended()
        assert row["start"] is None
    finally:
        run.close()
    lines = (tmp_path / "run" / EPISODES_FILE).read_text().splitlines()
    assert lines[0] == ",".join(EPISODE_COLUMNS) and lines[1].endswith(",")
    assert read_episodes(tmp_path / "run" / EPISODES_FILE)[0]["start"] is None
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["route_ratio_last_50"] is None and summary["route_ratio_last_50_n"] == 0


def test_a_sweep_of_run_folders_from_before_the_start_column_still_reads(tmp_path):
    # A run folder written before episodes.csv had its start column (and summary.json its
    # learnt route): sweep.csv gives it an empty start, and the summary no learnt route.
    result = run_sweep(
        small_config(3, GROUND_TRUTH), tmp_path, mazes=["corridor"], seeds="0-1", figures=False
    )
    for run in result.runs:
        rows = read_csv_rows(run.out_dir / EPISODES_FILE)
        (run.out_dir / EPISODES_FILE).write_text(
            csv_text(OLD_COLUMNS, [{c: r[c] for c in OLD_COLUMNS} for r in rows])
        )
        path = run.out_dir / "summary.json"
        summary = json.loads(path.read_text())
        del summary["route_ratio_last_50"], summary["route_ratio_last_50_n"]
        path.write_text(json.dumps(summary))
    write_sweep_csv(result.runs, tmp_path)
    swept = read_csv_rows(tmp_path / SWEEP_CSV)
    assert len(swept) == 6 and {r["start"] for r in swept} == {""}
    (row,) = summarize_sweep(result.runs)
    assert "route_ratio_median" not in row and row["runs"] == 2
