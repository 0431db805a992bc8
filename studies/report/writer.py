"""Building the results report: run every method of every study over the same seeds as an
ordinary sweep (:func:`gtsom_nav.experiments.sweep.run_sweep`: one run folder per seed,
complete runs skipped, half-done ones resumed), then fill a markdown template with the
tables, the bars and the figures. Every number comes from the run folders, so a reader
who reruns it gets the same numbers: each run is a pure function of its config and seed.

The template is markdown with placeholders, each ``{{name}}`` or ``{{name ARG}}``:

``{{date}}``, ``{{work}}``, ``{{seeds}}``, ``{{success_window}}``, ``{{group_low}}``,
``{{group_high}}``
    today's date, the run folders' root, the seeds, the measures' constants;
``{{bars}}``
    the bars, each checked against the numbers (a line per bar);
``{{timing}}``
    the DQN runs' own times (from their summaries; the report's wall time is logged);
``{{typical}}``, ``{{typical KEY}}``
    the typical run (the seed of the median AUC, run again with its figures) of the first
    study's first method, or of its method KEY;
``{{studies}}``
    every study: its table, notes, figure, commands (and the reproduction's seeds).

The package's template (``template.md`` beside this module) has no prose about any one
result; docs/results.md is filled from studies/report/results.template.md by studies/run_report.py.
"""

from __future__ import annotations

import dataclasses
import json
import os
import shutil
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from gtsom_nav.analysis.stats import SUCCESS_WINDOW
from gtsom_nav.experiments.plan import parse_seeds
from gtsom_nav.experiments.run import run_experiment
from studies.report.markdown import check_template, default_template, write_markdown
from studies.report.measures import (
    Method,
    MethodSummary,
    Study,
    typical_seed,
)
from studies.report.running import run_study


def build_report(
    out: Path,
    work: Path,
    *,
    seeds: str,
    studies: Sequence[Study],
    workers: int | None = None,
    log: Callable[[str], None] = print,
    template: str | None = None,
    baseline_cache: Path | None = None,
    rerun_baselines: bool = False,
) -> dict[str, list[MethodSummary]]:
    """Run every study into ``work`` and write the report to ``out`` (a .md file, its figures
    in the folder of its stem beside it) from ``template`` (default: the package's). DQN runs
    are reused from ``baseline_cache`` unless ``rerun_baselines`` (:func:`run_study`)."""
    studies = list(studies)
    keys = [s.key for s in studies]
    if len(set(keys)) != len(keys):
        raise ValueError(f"study keys must be unique, got {keys}")
    for study in studies:
        mkeys = [m.key for m in study.methods]
        if len(set(mkeys)) != len(mkeys):
            raise ValueError(f"study {study.key!r}: method keys must be unique, got {mkeys}")
        for method in study.methods:  # a bad key fails here, before anything runs
            method.config(150)
    # A method's runs live in work/<method key>/<maze>, shared by every study that lists it
    # (the default is run once): the same key must mean the same configuration everywhere.
    seen: dict[str, Method] = {}
    for study in studies:
        for method in study.methods:
            other = seen.setdefault(method.key, method)
            if other != dataclasses.replace(method, label=other.label, note=other.note):
                raise ValueError(
                    f"method key {method.key!r} names two configurations: "
                    f"{other.preset} {list(other.overrides)} and "
                    f"{method.preset} {list(method.overrides)}"
                )
    started = time.perf_counter()
    text = default_template() if template is None else template
    typical_keys = check_template(text, studies)
    results = {
        s.key: run_study(
            s,
            work,
            seeds,
            workers=workers,
            log=log,
            baseline_cache=baseline_cache,
            rerun_baselines=rerun_baselines,
        )
        for s in studies
    }
    fig_dir = out.parent / out.stem
    fig_dir.mkdir(parents=True, exist_ok=True)
    figures = {}
    for study in studies:
        path = study_figure(study, results[study.key], fig_dir / f"{study.key}.png")
        figures[study.key] = f"![{study.title}]({fig_dir.name}/{path.name})"
    first = {s.method.key: s for s in results[studies[0].key]}
    typical = {
        key: typical_run(first[key], work, fig_dir, log) for key in dict.fromkeys(typical_keys)
    }
    write_markdown(
        out,
        studies,
        results,
        seeds=seeds,
        work=str(work),
        figures=figures,
        typical=typical,
        template=text,
        timing=timing_line(work, studies, seeds),
    )
    log(f"report: {time.perf_counter() - started:.1f} s of wall time on {os.cpu_count()} cores")
    return results


def timing_line(work: Path, studies: Sequence[Study], seeds: str) -> str:
    """The DQN runs' own times, from their summaries (stable: a report reuses the runs from
    the cache). The report's own wall time varies from machine to machine and is logged
    instead, so that a rebuilt report is the same text."""
    from gtsom_nav.experiments.baselines.dqn import dqn_run_dir

    parts = []
    for study in studies:
        for method in study.methods:
            if method.kind != "dqn":
                continue
            for maze in study.mazes:
                walls = []
                for seed in parse_seeds(method.seeds or seeds):
                    path = dqn_run_dir(work / method.key / maze, maze, seed) / "summary.json"
                    if path.is_file():
                        walls.append(float(json.loads(path.read_text())["wall_time_s"]))
                if walls:
                    parts.append(
                        f"{method.label} on {maze}: {len(walls)} runs of one core each, "
                        f"{sum(walls) / 60:.1f} min of wall time in all (median "
                        f"{sorted(walls)[len(walls) // 2]:.0f} s a run, as their summaries "
                        "recorded it)"
                    )
    if not parts:
        return ""
    return (
        "The DQN runs are kept in a cache (docs/results/baseline_runs) and reused unless "
        "`--rerun-baselines`; when they ran: " + "; ".join(parts) + "."
    )


def study_figure(study: Study, summaries: Sequence[MethodSummary], path: Path) -> Path:
    """The study's figure (:func:`studies.report.figure.study_figure`) from its summaries."""
    from studies.report.figure import MethodRuns, StudyPanel, study_figure

    panels = [
        StudyPanel(
            maze=maze,
            episodes=study.episodes_on(maze),
            methods=[
                MethodRuns(
                    label=s.method.label.replace("`", ""),
                    rewards=[r.rewards for r in s.runs],
                    first_goals=s.first_goals,
                    first_goal_median=s.first_goal_median(),
                )
                for s in summaries
                if s.maze == maze
            ],
        )
        for maze in study.mazes
    ]
    return study_figure(panels, path)


def typical_run(
    summary: MethodSummary, work: Path, fig_dir: Path, log: Callable[[str], None]
) -> list[str]:
    """Run the typical seed of a method again with its figures: the report's lines showing
    its reward curve and groups (the template says what they show, next to the paper's)."""
    seed = typical_seed(summary)
    config = summary.method.config(summary.runs[0].episodes)
    config.set("run.seed", seed)
    run_dir = work / "typical" / summary.method.key / summary.maze
    if run_dir.exists():  # ours, and cheap to redo: a run is a function of config and seed
        shutil.rmtree(run_dir)
    result = run_experiment(config, run_dir, maze=summary.maze, figures=True)
    key = summary.method.key
    for name in ("reward.png", "groups.png"):
        (fig_dir / f"typical_{key}_{name}").write_bytes((run_dir / name).read_bytes())
    log(f"typical run: seed {seed} -> {run_dir}")
    s = result.summary
    return [
        f"## The typical run: {summary.method.label}, seed {seed}",
        "",
        f"The seed with the median AUC among its {len(summary.runs)} seeds in the first table "
        f"(`gtsom-nav run --preset {summary.method.preset} --seed {seed}`): first goal "
        + ("never" if s["first_goal_episode"] is None else f"at episode {s['first_goal_episode']}")
        + f", success over the last {SUCCESS_WINDOW} episodes "
        f"{s[f'success_rate_last_{SUCCESS_WINDOW}']:.0%}, {s['final_units']} units in "
        f"{s['final_groups']} groups.",
        "",
        f"![reward]({fig_dir.name}/typical_{key}_reward.png)",
        "",
        f"![groups]({fig_dir.name}/typical_{key}_groups.png)",
    ]
