"""Building the results report: run every method of every study over the same seeds as an
ordinary sweep (:func:`gtsom_nav.experiments.sweep.run_sweep`: one run folder per seed,
complete runs skipped, half-done ones resumed), then fill a markdown template with the
tables, the issue's bars and the figures. Every number comes from the run folders, so a reader
who reruns it gets the same numbers: each run is a pure function of its config and seed.

The template is markdown with placeholders, each ``{{name}}`` or ``{{name ARG}}``:

``{{date}}``, ``{{work}}``, ``{{seeds}}``, ``{{success_window}}``, ``{{group_low}}``,
``{{group_high}}``
    today's date, the run folders' root, the seeds, the measures' constants;
``{{bars}}``
    the issue's bars, each checked against the numbers (a line per bar);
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
import datetime as _dt
import json
import math
import os
import re
import shutil
import time
from collections.abc import Callable, Mapping, Sequence
from importlib import resources
from pathlib import Path

from gtsom_nav.analysis.stats import SUCCESS_WINDOW
from gtsom_nav.experiments.plan import parse_seeds
from studies.report.baseline_cache import restore_runs, store_runs
from studies.report.measures import (
    GROUP_RANGE,
    Method,
    MethodSummary,
    RunMeasures,
    Study,
    dqn_budget,
    measure_run,
    typical_seed,
)
from gtsom_nav.experiments.run import run_experiment
from gtsom_nav.experiments.sweep import run_sweep
from gtsom_nav.io.files import atomic_write

__all__ = [
    "bars",
    "build_report",
    "check_template",
    "default_template",
    "run_study",
    "write_markdown",
]


# ---- running --------------------------------------------------------------------------------


def run_study(
    study: Study,
    work: Path,
    seeds: str,
    *,
    workers: int | None = None,
    log: Callable[[str], None] = print,
    baseline_cache: Path | None = None,
    rerun_baselines: bool = False,
) -> list[MethodSummary]:
    """Run (or resume, or skip when complete) every method of a study; its summaries. DQN
    runs come from ``baseline_cache`` when it holds them
    (:mod:`~studies.report.baseline_cache`), unless ``rerun_baselines``; the
    runs made are stored there."""
    summaries: list[MethodSummary] = []
    for method in study.methods:
        seed_list = parse_seeds(method.seeds or seeds)
        for maze in study.mazes:
            out = work / method.key / maze
            episodes = study.episodes_on(maze)
            if method.kind == "dqn":
                steps = dqn_budget(method, study, maze, summaries)
                cache = None if baseline_cache is None else baseline_cache / method.key / maze
                runs = _run_dqn(
                    method, maze, seed_list, steps, out, workers, cache, rerun_baselines, log
                )
                done = MethodSummary(method, maze, runs, steps=steps)
                summaries.append(done)
                log(
                    f"{method.key}/{maze}: {steps} steps, first goal median "
                    f"{_fmt_episode(done.first_goal_median())}, success IQM {done.success()[0]:.2f}"
                )
                continue
            result = run_sweep(
                method.config(episodes),
                out,
                mazes=[maze],
                seeds=seed_list,
                workers=workers,
                figures=False,
            )
            runs = [measure_run(run.out_dir, run.seed) for run in result.runs]
            done = MethodSummary(method, maze, runs)
            summaries.append(done)
            log(
                f"{study.key}/{method.key}/{maze}: first goal median "
                f"{_fmt_episode(done.first_goal_median())}, success IQM {done.success()[0]:.2f}"
            )
    return summaries


def _run_dqn(
    method: Method,
    maze: str,
    seeds: list[int],
    steps: int,
    out: Path,
    workers: int | None,
    cache: Path | None,
    rerun: bool,
    log: Callable[[str], None],
) -> list[RunMeasures]:
    from gtsom_nav.experiments.baselines.dqn import dqn_run_dir, run_dqn_seeds

    every = method.dqn_eval_every_steps
    names = [dqn_run_dir(out, maze, s).name for s in seeds]
    if cache is not None and not rerun:
        expected = {"steps": steps, "eval_every_steps": every, "eval_every": 0 if every else 10}
        restored = restore_runs(cache, out, names, expected)
        if restored:
            log(f"{method.key}/{maze}: {len(restored)} of {len(seeds)} runs from {cache}")
    elif rerun:
        for name in names:  # run again: drop what an earlier report left in the work folder
            if (out / name).is_dir():
                shutil.rmtree(out / name)
    run_dqn_seeds(
        maze,
        seeds,
        steps,
        out,
        workers=workers or 2,
        eval_every=0 if every else 10,
        eval_every_steps=every,
    )
    if cache is not None:
        stored = store_runs(out, cache, names)
        if stored:
            log(f"{method.key}/{maze}: {len(stored)} runs stored in {cache}")
    return [measure_run(dqn_run_dir(out, maze, s), s) for s in seeds]


# ---- the markdown -----------------------------------------------------------------------------


def _fmt_episode(value: float) -> str:
    """An episode count, a median of them (a multiple of 0.5) or a bootstrap bound, which
    interpolates between order statistics: one decimal at most (30.5125 -> 30.5)."""
    return "never" if math.isinf(value) else f"{round(value, 1):g}"


def _fmt_interval(value: float, low: float, high: float, digits: int = 2) -> str:
    return f"{value:.{digits}f} [{low:.{digits}f}, {high:.{digits}f}]"


def _relative(summary: MethodSummary, reference: MethodSummary | None) -> str:
    """The median first goal against the reference's, as a signed percentage."""
    if reference is None or summary is reference or summary.method.kind == "dqn":
        return "n/a"  # DQN's episodes are not the agent's: compare steps (docs/baselines.md)
    mine, theirs = summary.first_goal_median(), reference.first_goal_median()
    if math.isinf(mine) or math.isinf(theirs):
        return "n/a"
    return f"{100.0 * (mine - theirs) / theirs:+.0f}%"


def _fmt_ci(interval: tuple[float, float]) -> str:
    return f"[{_fmt_episode(interval[0])}, {_fmt_episode(interval[1])}]"


def _overlaps(a: tuple[float, float, float], b: tuple[float, float, float]) -> bool:
    return a[1] <= b[2] and b[1] <= a[2]


def bars(
    results: dict[str, list[MethodSummary]], open_problems_reference: str = "default"
) -> list[str]:
    """The issue's bars, each checked against the measured numbers (a line per bar); the open
    problems' methods against the method keyed ``open_problems_reference`` (the study's
    reference)."""
    lines = []
    reproduce = results.get("reproduce", [])
    lo, hi = GROUP_RANGE
    for s in reproduce:
        if s.method.preset != "default" or s.maze != "cross":
            continue
        first, success, groups = s.first_goal_median(), s.success_median(), s.groups_in_range()
        ok = first <= 60 and success >= 0.8 and groups > len(s.runs) / 2
        lines.append(
            f"- {s.method.label}: median first goal {_fmt_episode(first)} (bar: at most 60), "
            f"median success over the last {SUCCESS_WINDOW} episodes {success:.2f} (bar: at "
            f"least 0.80), {lo}-{hi} groups in {groups} of {len(s.runs)} seeds (bar: most): "
            + ("**met**" if ok else "**not met**")
        )
    open_problems = results.get("open_problems", [])
    reference = {s.maze: s for s in open_problems if s.method.key == open_problems_reference}
    for s in open_problems:
        ref = reference.get(s.maze)
        if s.maze != "cross" or ref is None or s is ref:
            continue
        first, theirs = s.first_goal_median(), ref.first_goal_median()
        sooner = math.isfinite(first) and first <= 0.7 * theirs
        kept = _overlaps(s.success(), ref.success()) or s.success()[0] >= ref.success()[0]
        lines.append(
            f"- {s.method.label}: median first goal {_fmt_episode(first)} "
            f"{_fmt_ci(s.first_goal_ci())} against the {ref.method.label}'s "
            f"{_fmt_episode(theirs)} "
            f"{_fmt_ci(ref.first_goal_ci())} ({_relative(s, ref)}; bar: at least 30% "
            f"sooner), success IQM {s.success()[0]:.2f} against {ref.success()[0]:.2f} "
            "(bar: not hurt, intervals overlapping): "
            + ("**met**" if sooner and kept else "**not met**")
        )
    return lines


def _study_table(study: Study, summaries: list[MethodSummary]) -> list[str]:
    multi = len(study.mazes) > 1
    head = ["method"] + (["maze"] if multi else [])
    head += [
        "first goal, median [95% CI]",
        *(["vs " + study.reference] if study.reference else []),
        "never",
        f"success last {SUCCESS_WINDOW}: median / IQM [95% CI]",
        "AUC (mean reward): IQM [95% CI]",
        "greedy success, final eval: IQM [95% CI]",
        f"groups {GROUP_RANGE[0]}-{GROUP_RANGE[1]} (median)",
    ]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    reference = {s.maze: s for s in summaries if s.method.key == study.reference}
    for s in summaries:
        low, high = s.first_goal_ci()
        n = len(s.runs)
        cells = [s.method.label] + ([s.maze] if multi else [])
        cells += [
            f"{_fmt_episode(s.first_goal_median())} [{_fmt_episode(low)}, {_fmt_episode(high)}]",
            *([_relative(s, reference.get(s.maze))] if study.reference else []),
            f"{s.never()}/{n}",
            f"{s.success_median():.2f} / " + _fmt_interval(*s.success()),
            _fmt_interval(*s.auc(), digits=1),
            "n/a" if (greedy := s.greedy()) is None else _fmt_interval(*greedy),
            "n/a"
            if s.method.kind == "dqn"
            else f"{s.groups_in_range()}/{n} ({s.groups_median():g})",
        ]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def _seed_table(summary: MethodSummary) -> list[str]:
    lines = [
        "| seed | first goal | success last 50 | AUC | units | groups | states |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in summary.runs:
        first = "never" if r.first_goal is None else str(r.first_goal)
        lines.append(
            f"| {r.seed} | {first} | {r.success:.2f} | {r.auc:.1f} | {r.units} | {r.groups} "
            f"| {r.states} |"
        )
    return lines


#: The mark before each block of a study's commands (tests/python/test_doc_blocks.py).
REPORT_COMMANDS_MARK = "<!-- skip: report-commands -->"


def _commands(study: Study, seeds: str, work: str, summaries: Sequence[MethodSummary]) -> list[str]:
    steps = {(s.method.key, s.maze): s.steps for s in summaries}
    # Long jobs (20 seeds each): the docs' code-block test skips blocks marked so.
    lines = [REPORT_COMMANDS_MARK, "```sh"]
    for method in study.methods:
        for maze in study.mazes:
            out = f"{work}/{method.key}/{maze}"
            lines.append(
                method.command(
                    maze,
                    study.episodes_on(maze),
                    method.seeds or seeds,
                    out,
                    steps.get((method.key, maze), 0),
                )
            )
    lines.append("```")
    return lines


#: A placeholder of a report template: ``{{name}}`` or ``{{name ARG}}``.
_PLACEHOLDER = re.compile(r"\{\{\s*(\w+)(?:\s+(\S+?))?\s*\}\}")
_NAMES = (
    "date",
    "work",
    "seeds",
    "success_window",
    "group_low",
    "group_high",
    "bars",
    "timing",
)
_BLOCKS = ("typical", "studies")


def default_template() -> str:
    """The package's report template (``template.md``): the measures, the bars, the typical
    run of the first method, every study; no prose about any one result."""
    return resources.files(__package__).joinpath("template.md").read_text("utf-8")


def check_template(template: str, studies: Sequence[Study]) -> list[str]:
    """The method keys of the template's ``{{typical ...}}`` placeholders, in order (the first
    study's first method for a bare ``{{typical}}``). Raises ValueError naming an unknown
    placeholder or a method the first study does not have, before anything runs."""
    keys = []
    first = {m.key for m in studies[0].methods} if studies else set()
    for match in _PLACEHOLDER.finditer(template):
        name, arg = match.group(1), match.group(2)
        if name not in (*_NAMES, *_BLOCKS) or (arg is not None and name != "typical"):
            raise ValueError(
                f"report template: unknown placeholder {match.group(0)!r}; known: "
                + ", ".join(f"{{{{{n}}}}}" for n in (*_NAMES, *_BLOCKS))
                + ", {{typical KEY}}"
            )
        if name == "typical":
            if not studies or not studies[0].methods:
                raise ValueError("report template: {{typical}} needs a study with a method")
            key = arg if arg is not None else studies[0].methods[0].key
            if key not in first:
                raise ValueError(
                    f"report template: {match.group(0)}: the first study ({studies[0].key!r}) "
                    f"has no method {key!r}; it has {', '.join(sorted(first))}"
                )
            keys.append(key)
    return keys


def _study_lines(
    study: Study,
    summaries: list[MethodSummary],
    *,
    seeds: str,
    work: str,
    figure: str | None,
) -> list[str]:
    lines = [f"## {study.title}", "", study.intro, ""]
    lines += _study_table(study, summaries)
    notes = [f"- {m.label}: {m.note}" for m in study.methods if m.note]
    if notes:
        lines += ["", *notes]
    if figure is not None:
        lines += ["", figure]
    lines += [
        "",
        "Commands (the report runs these):",
        "",
        *_commands(study, seeds, work, summaries),
    ]
    if study.key == "reproduce":
        lines += ["", "Every seed of the default:", "", *_seed_table(summaries[0])]
    return lines


def _reference(studies: Sequence[Study], key: str) -> str:
    """The reference method of the study keyed ``key`` ("default" when there is none)."""
    return next((s.reference for s in studies if s.key == key and s.reference), "default")


def write_markdown(
    path: Path,
    studies: Sequence[Study],
    results: dict[str, list[MethodSummary]],
    *,
    seeds: str,
    work: str,
    figures: dict[str, str],
    typical: Mapping[str, Sequence[str]] | None = None,
    template: str | None = None,
    timing: str = "",
) -> None:
    """The report from the studies' summaries: ``template`` (default
    :func:`default_template`) with its placeholders filled. ``figures`` is each study's figure
    line by study key, ``typical`` each typical run's lines by method key."""
    text = default_template() if template is None else template
    typical = dict(typical or {})
    values = {
        "date": _dt.date.today().isoformat(),
        "work": work,
        "seeds": seeds,
        "success_window": str(SUCCESS_WINDOW),
        "group_low": str(GROUP_RANGE[0]),
        "group_high": str(GROUP_RANGE[1]),
        "bars": "\n".join(bars(results, _reference(studies, "open_problems"))),
        "timing": timing,
        "studies": "\n\n".join(
            "\n".join(
                _study_lines(
                    study,
                    results[study.key],
                    seeds=seeds,
                    work=work,
                    figure=figures.get(study.key),
                )
            )
            for study in studies
        ),
    }

    def fill(match: re.Match[str]) -> str:
        name, arg = match.group(1), match.group(2)
        if name == "typical":
            key = arg if arg is not None else studies[0].methods[0].key
            return "\n".join(typical[key])
        return values[name]

    check_template(text, studies)  # unknown placeholders: ValueError naming them
    atomic_write(path, _PLACEHOLDER.sub(fill, text))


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
        path = _study_figure(study, results[study.key], fig_dir / f"{study.key}.png")
        figures[study.key] = f"![{study.title}]({fig_dir.name}/{path.name})"
    first = {s.method.key: s for s in results[studies[0].key]}
    typical = {
        key: _typical_run(first[key], work, fig_dir, log) for key in dict.fromkeys(typical_keys)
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
        timing=_timing_line(work, studies, seeds),
    )
    log(f"report: {time.perf_counter() - started:.1f} s of wall time on {os.cpu_count()} cores")
    return results


def _timing_line(work: Path, studies: Sequence[Study], seeds: str) -> str:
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


def _study_figure(study: Study, summaries: Sequence[MethodSummary], path: Path) -> Path:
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


def _typical_run(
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
