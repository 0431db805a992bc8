"""The results report (studies.report, studies/run_report.py): measures, statistics,
the markdown."""

from __future__ import annotations

import csv
import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

import gtsom_nav as gn
from gtsom_nav import ConfigError
from studies import report as rp
from studies.report.baseline_cache import CACHED_FILES, GZIPPED


def runs(*firsts, groups=5, auc=-50.0):
    return [
        rp.RunMeasures(
            seed=i,
            first_goal=f,
            success=0.5,
            auc=auc + i,
            groups=groups,
            units=9,
            states=40,
            episodes=150,
            steps=4000 + i,
            greedy_final=None if i == 0 else 1.0,
        )
        for i, f in enumerate(firsts)
    ]


def test_first_goal_median_counts_never_as_latest():
    method = rp.Method("m", "m")
    # 5, 7, never -> 7; 5, never, never -> never.
    assert rp.MethodSummary(method, "cross", runs(5, 7, None)).first_goal_median() == 7
    assert math.isinf(rp.MethodSummary(method, "cross", runs(5, None, None)).first_goal_median())
    s = rp.MethodSummary(method, "cross", runs(3, 9, None, 4))
    assert s.first_goal_median() == 6.5 and s.never() == 1
    low, high = s.first_goal_ci()
    assert low <= 6.5 <= high and s.first_goal_ci() == (low, high)  # seeded: same interval


def test_episode_counts_print_with_one_decimal_at_most():
    from studies.report.tables import fmt_episode

    assert [fmt_episode(v) for v in (12.0, 18.5, 30.5125, 2.96, math.inf)] == [
        "12",
        "18.5",
        "30.5",
        "3",
        "never",
    ]


def test_group_range_and_typical_seed():
    s = rp.MethodSummary(rp.Method("m", "m"), "cross", runs(1, 2, 3, 4, groups=5))
    s.runs[0].groups, s.runs[1].groups = 3, 8
    assert s.groups_in_range() == 2 and s.groups_median() == 5
    # AUCs -50, -49, -48, -47: the lower middle is seed 1.
    assert rp.typical_seed(s) == 1
    # Seed 0 has no evaluation: no greedy column; with every run evaluated, the IQM.
    assert s.greedy() is None
    s.runs[0].greedy_final = 1.0
    assert s.greedy() == (1.0, 1.0, 1.0)


def test_bars_say_met_or_not_from_the_numbers():
    def summary(key, firsts, success, preset="default"):
        rs = runs(*firsts)
        for r in rs:
            r.success = success
        return rp.MethodSummary(rp.Method(key, key, preset=preset), "cross", rs)

    results = {
        "reproduce": [
            summary("default", [10, 20, 30], 0.9),
            summary("paper", [None] * 3, 0.0, "paper"),
        ],
        "open_problems": [
            summary("default", [10, 20, 30], 0.9),
            summary("fast", [5, 10, 12], 0.9),  # 10 <= 0.7 * 20, same success: met
            summary("slow", [10, 18, 30], 0.9),  # 18 > 14: not met
        ],
    }
    lines = rp.bars(results)
    assert len(lines) == 3  # the paper preset is not held to the bar
    assert lines[0].startswith("- default: median first goal 20") and lines[0].endswith("**met**")
    assert "fast: median first goal 10" in lines[1] and lines[1].endswith("**met**")
    assert "(-50%" in lines[1]
    assert lines[2].endswith("**not met**")


def test_dqn_budget_is_the_reference_median_unless_given():
    study = rp.Study("b", "B", "", (rp.Method("default", "d"),), reference="default")
    ref = rp.MethodSummary(rp.Method("default", "d"), "cross", runs(1, 2, 3))  # 4000-4002
    same = rp.Method("dqn", "dqn", kind="dqn")
    assert rp.dqn_budget(same, study, "cross", [ref]) == 4001
    assert (
        rp.dqn_budget(rp.Method("dqn", "dqn", kind="dqn", dqn_steps=99), study, "cross", []) == 99
    )
    with pytest.raises(ValueError, match="must come before it"):
        rp.dqn_budget(same, study, "cross", [])


def test_bad_override_is_refused_before_anything_runs(tmp_path):
    bad = rp.Study("s", "S", "", (rp.Method("bad", "bad", overrides=("gtsom.no_such_key=1",)),))
    with pytest.raises(ConfigError, match="no_such_key"):
        rp.build_report(tmp_path / "r.md", tmp_path / "work", seeds="0", studies=[bad])
    assert not (tmp_path / "work").exists() and not (tmp_path / "r.md").exists()
    twice = rp.Study("s", "S", "", (rp.Method("a", "a"), rp.Method("a", "b")))
    with pytest.raises(ValueError, match="method keys must be unique"):
        rp.build_report(tmp_path / "r.md", tmp_path / "work", seeds="0", studies=[twice])
    one = rp.Study("s1", "S", "", (rp.Method("a", "a"),))
    other = rp.Study("s2", "S", "", (rp.Method("a", "a", overrides=("gtsom.a_T=0.8",)),))
    with pytest.raises(ValueError, match="method key 'a' names two configurations"):
        rp.build_report(tmp_path / "r.md", tmp_path / "work", seeds="0", studies=[one, other])
    assert not (tmp_path / "work").exists()


def _episodes(path: Path) -> list[dict[str, str]]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


@pytest.mark.slow
def test_report_numbers_come_from_the_run_folders_and_repeat(tmp_path):
    study = rp.Study(
        "reproduce",
        "tiny",
        "two methods, three seeds",
        (
            rp.Method("default", "default"),
            rp.Method("plain", "no inheritance", overrides=("state_space.inherit_values=false",)),
            rp.Method("dqn", "DQN", kind="dqn", dqn_steps=200, seeds="0"),
        ),
        episodes={"cross": 12},
    )
    out, work = tmp_path / "results.md", tmp_path / "work"
    logged: list[str] = []
    results = rp.build_report(out, work, seeds="0-2", studies=[study], log=logged.append)
    text = out.read_text(encoding="utf-8")
    assert (tmp_path / "results" / "reproduce.png").is_file()
    assert (tmp_path / "results" / "typical_default_groups.png").is_file()
    # The per-seed table of the first method, recomputed here from its episodes.csv files.
    for measured in results["reproduce"][0].runs:
        folder = work / "default" / "cross" / "runs"
        (run_dir,) = folder.glob(f"*seed={measured.seed:03d}")
        rows = _episodes(run_dir / "episodes.csv")
        first = next((int(r["episode"]) for r in rows if r["outcome"] == "goal"), None)
        auc = np.mean([float(r["total_reward"]) for r in rows])
        goals = [r["outcome"] == "goal" for r in rows]
        assert (measured.first_goal, measured.auc) == (first, pytest.approx(auc, abs=0))
        assert measured.success == sum(goals) / len(goals)  # 12 < 50: every episode
        cell = "never" if first is None else str(first)
        last = rows[-1]
        row = (
            f"| {measured.seed} | {cell} | {measured.success:.2f} | {auc:.1f} | "
            f"{last['n_units']} | {last['n_groups']} | {last['n_states']} |"
        )
        assert row in text
    assert "--set state_space.inherit_values=false" in text  # the commands are listed
    assert "gtsom-nav baseline dqn --maze cross --seeds 0 --steps 200" in text
    (dqn,) = results["reproduce"][2].runs
    assert dqn.steps <= 200 and dqn.greedy_final is not None  # the final evaluation
    # The default was evaluated after episode 10 (run.eval_every = 10): a greedy column.
    assert results["reproduce"][0].greedy() is not None
    # Again: complete runs are skipped and every number is the same.
    again = rp.build_report(out, work, seeds="0-2", studies=[study], log=logged.append)
    assert [[r.rewards.tolist() for r in s.runs] for s in again["reproduce"]] == [
        [r.rewards.tolist() for r in s.runs] for s in results["reproduce"]
    ]
    assert out.read_text(encoding="utf-8") == text


def test_docs_results_md_holds_the_templates_fixed_prose_verbatim():
    """The sections of studies/report/results.template.md without a placeholder (the faculty,
    the maze
    suite) are written by hand: docs/results.md must hold each as the template has it, so that
    studies/run_report.py regenerating it loses nothing, and the package's own template holds none
    of them (it has no prose about any one result)."""
    root = Path(__file__).resolve().parents[2]
    template = (root / "studies" / "report" / "results.template.md").read_text(encoding="utf-8")
    results = (root / "docs" / "results.md").read_text(encoding="utf-8")
    fixed = [s for s in template.split("\n## ")[1:] if "{{" not in s]
    assert len(fixed) >= 2  # the faculty and the maze suite
    for section in fixed:
        title = section.splitlines()[0]
        assert "\n## " + section.rstrip("\n") in results, f"docs/results.md: section {title!r}"
        assert title not in rp.default_template()


def test_the_report_of_docs_results_md_is_well_formed():
    """studies/run_report.py's studies build their configs, and
    studies/report/results.template.md names only
    placeholders build_report fills (the typical runs of methods the first study has)."""
    from studies import run_report as tool

    studies = tool.default_studies()
    for study in studies:
        for method in study.methods:
            method.config(study.episodes_on(study.mazes[0]))
    # The ablation's "paper's network" row is exactly the paper's reading of the network.
    paper_network = gn.Config.preset("default").apply(f"gtsom.{k}" for k in tool.PAPER_NETWORK)
    assert paper_network.gtsom == gn.GtsomParams.paper()
    template = tool.TEMPLATE.read_text(encoding="utf-8")
    assert rp.check_template(template, studies) == ["default", "paper"]
    assert rp.check_template(rp.default_template(), studies) == ["default"]
    with pytest.raises(ValueError, match="unknown placeholder"):
        rp.check_template("{{nope}}", studies)
    with pytest.raises(ValueError, match="has no method 'grid'"):
        rp.check_template("{{typical grid}}", studies)


def test_dqn_runs_come_from_the_baseline_cache_unless_rerun(tmp_path):
    """A report stores its DQN runs in the cache; a report from scratch (a new work folder)
    reuses them instead of running DQN (the same numbers, no new run); a changed budget misses
    the cache; --rerun-baselines runs them again and refreshes the cache."""
    dqn = rp.Method("dqn", "DQN", kind="dqn", dqn_steps=120, seeds="0")
    study = rp.Study(
        "reproduce", "tiny", "DQN", (rp.Method("default", "default"), dqn), episodes={"cross": 4}
    )
    cache = tmp_path / "cache"
    logs: list[str] = []

    def build(work: str, method: rp.Method = dqn, **kwargs: object):
        s = dataclasses.replace(study, methods=(study.methods[0], method))
        return rp.build_report(
            tmp_path / f"{work}.md",
            tmp_path / work,
            seeds="0",
            studies=[s],
            log=logs.append,
            baseline_cache=cache,
            **kwargs,
        )

    first = build("w1")
    cached = cache / "dqn" / "cross" / "dqn__cross__seed=000"
    assert sorted(p.name for p in cached.iterdir()) == sorted(
        f"{f}.gz" if f in GZIPPED else f for f in CACHED_FILES
    )
    summary = (cached / "summary.json").read_bytes()

    logs.clear()
    second = build("w2")  # from scratch: a new work folder
    assert any("1 of 1 runs from" in line for line in logs), logs
    run = tmp_path / "w2" / "dqn" / "cross" / "dqn__cross__seed=000"
    assert (run / "summary.json").read_bytes() == summary  # copied, not run again
    for name in CACHED_FILES:  # restored byte for byte
        first_run = tmp_path / "w1" / "dqn" / "cross" / "dqn__cross__seed=000"
        assert (run / name).read_bytes() == (first_run / name).read_bytes(), name
    assert [r.rewards.tolist() for r in second["reproduce"][1].runs] == [
        r.rewards.tolist() for r in first["reproduce"][1].runs
    ]
    assert "The DQN runs are kept in a cache" in (tmp_path / "w2.md").read_text()

    logs.clear()
    build("w3", dataclasses.replace(dqn, dqn_steps=130))  # another budget: a miss
    assert not any("runs from" in line for line in logs), logs
    assert json.loads((cached / "summary.json").read_text())["steps"] == 130  # refreshed

    logs.clear()
    before = json.loads((run / "summary.json").read_text())["wall_time_s"]
    build("w2", rerun_baselines=True)  # the same work folder, run again
    assert not any("runs from" in line for line in logs), logs
    again = json.loads((run / "summary.json").read_text())
    assert again["wall_time_s"] != before  # a new run, not the copy left in w2
    assert json.loads((cached / "summary.json").read_text()) == again  # the cache refreshed
