"""Running a study: every method over the study's seeds and mazes as an ordinary sweep (one run
folder per seed, complete runs skipped, half-done ones resumed), the DQN runs through their
cache, and the measures of every run folder."""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path

from gtsom_nav.experiments.plan import parse_seeds
from gtsom_nav.experiments.sweep import run_sweep
from studies.progress import sweep_progress
from studies.report.baseline_cache import restore_runs, store_runs
from studies.report.measures import (
    Method,
    MethodSummary,
    RunMeasures,
    Study,
    dqn_budget,
    measure_run,
)
from studies.report.tables import fmt_episode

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
                runs = run_dqn(
                    method, maze, seed_list, steps, out, workers, cache, rerun_baselines, log
                )
                done = MethodSummary(method, maze, runs, steps=steps)
                summaries.append(done)
                log(
                    f"{method.key}/{maze}: {steps} steps, first goal median "
                    f"{fmt_episode(done.first_goal_median())}, success IQM {done.success()[0]:.2f}"
                )
                continue
            result = run_sweep(
                method.config(episodes),
                out,
                mazes=[maze],
                seeds=seed_list,
                workers=workers,
                figures=False,
                progress=sweep_progress(f"{study.key}/{method.key}/{maze}"),
            )
            runs = [measure_run(run.out_dir, run.seed) for run in result.runs]
            done = MethodSummary(method, maze, runs)
            summaries.append(done)
            log(
                f"{study.key}/{method.key}/{maze}: first goal median "
                f"{fmt_episode(done.first_goal_median())}, success IQM {done.success()[0]:.2f}"
            )
    return summaries


def run_dqn(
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
