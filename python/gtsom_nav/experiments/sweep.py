"""Seed sweeps: every combination of mazes x grid values x seeds, one ordinary run folder each.

A sweep folder holds::

    gtsom-nav.json           the marker: a sweep folder (gtsom_nav.io.run_folder.claim_folder)
    sweep.json               what was asked (base config, mazes, grid, seeds), for the record
    runs/<run>/              one run folder per run (experiments.run.run_experiment): episodes.csv,
                             config.toml, summary.json, checkpoint.bin; `gtsom-nav run
                             --resume` and `gtsom-nav render --run` work on each
    sweep.csv                every episode of every run, with the run's maze, seed and grid
                             settings as columns
    sweep_summary.json/.csv  per variant: success over the last 50 episodes as the IQM with a
                             95% stratified bootstrap interval, medians of the first-goal
                             episode and the final reward; reward_auc (mean episode reward
                             over all episodes) as IQM + interval, median and mean; the median
                             first-goal episode over every run (a run that never reached the
                             goal counting as episodes + 1) with an interval; and, when every
                             run has an evaluation.csv, the greedy success of the final
                             evaluation and its mean over the last 3 evaluations, likewise;
                             the median greedy route ratio (summary.json's
                             greedy_route_ratio_final: steps / fewest actions) over the runs
                             that give one, and the median learnt route ratio
                             (route_ratio_last_50: the last 50 successful learning episodes')
                             over the runs that give one
    learning_curves.png      per variant, the mean over seeds of the 12-episode moving average
                             of the reward, with a 95% bootstrap band across seeds
    first_goal.png           the distribution over seeds of the first episode reaching the goal
    final_performance.png    the IQM of success over the last 50 episodes, 95% intervals

A *variant* is one maze with one combination of grid values; its runs differ by seed only
(the plan: :mod:`gtsom_nav.experiments.plan`). With several mazes, the summary also
aggregates each grid combination over the mazes (maze ``"all"``), bootstrapping seeds within
each maze (stratified, as rliable does).

Run folders are named from their settings and seed, so the same sweep started again skips
complete runs, resumes half-done ones and refuses a folder holding another config. A sweep
writes only into a new or empty folder or a sweep folder (its marker, or, written before the
marker existed, its sweep.json): never into a folder of someone else's files.

From Python::

    from gtsom_nav import Config
    from gtsom_nav.experiments.sweep import run_sweep

    result = run_sweep(Config(), "sweeps/a_T", seeds="0-19", mazes=["cross"],
                       grid=[("gtsom.a_T", [0.8, 0.85, 0.9])], backend="local")
    result.summary  # the rows of sweep_summary.csv

The statistics are :mod:`gtsom_nav.analysis.stats`; the figures :mod:`gtsom_nav.plots.sweep`.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from gtsom_nav.analysis.route_lengths import ROUTE_WINDOW
from gtsom_nav.analysis.runs import greedy_rates
from gtsom_nav.analysis.stats import (
    BOOTSTRAP_REPS,
    BOOTSTRAP_SEED,
    CONFIDENCE,
    CURVE_PERIOD,
    EVAL_AVERAGE_LAST,
    SUCCESS_WINDOW,
    interquartile_mean,
    median_with_ci,
    moving_average,
    stratified_bootstrap_ci,
)
from gtsom_nav.config import Config
from gtsom_nav.experiments.backends import BACKENDS, Backend, RunOutcome, RunTask, make_backend
from gtsom_nav.experiments.plan import (
    DEFAULT_SEEDS,
    PlannedRun,
    SweepError,
    parse_seeds,
    plan_sweep,
    run_status,
)
from gtsom_nav.io.files import atomic_write, csv_text, read_csv_rows
from gtsom_nav.io.run_folder import (
    CONFIG_FILE,
    EPISODE_COLUMNS,
    EPISODES_FILE,
    EVALUATION_FILE,
    SUMMARY_FILE,
    claim_folder,
    folder_kind,
    read_episodes,
    read_evaluation,
    release_folder,
)

__all__ = [
    "SPEC_FILE",
    "SUMMARY_CSV",
    "SUMMARY_JSON",
    "SWEEP_CSV",
    "SweepProgress",
    "SweepResult",
    "run_sweep",
    "summarize_sweep",
    "write_sweep_csv",
    "write_sweep_figures",
]

SPEC_FILE = "sweep.json"
SWEEP_CSV = "sweep.csv"
SUMMARY_JSON = "sweep_summary.json"
SUMMARY_CSV = "sweep_summary.csv"


# ---- results ------------------------------------------------------------------------------


def _setting_columns(runs: Sequence[PlannedRun]) -> list[str]:
    return [k for k, _ in runs[0].settings] if runs else []


def write_sweep_csv(runs: Sequence[PlannedRun], out_dir: str | Path) -> Path:
    """sweep.csv: every episode of every run, in plan order, with columns run, variant, maze,
    seed, the grid keys, then episodes.csv's columns (copied as text, exactly). Written
    atomically. Returns its path."""
    settings = _setting_columns(runs)
    values = [
        [run.name, run.variant, run.maze, run.seed, *(v for _, v in run.settings)]
        + [row.get(c, "") for c in EPISODE_COLUMNS]  # a run written before a column: empty
        for run in runs
        for row in read_csv_rows(run.out_dir / EPISODES_FILE)
    ]
    path = Path(out_dir) / SWEEP_CSV
    columns = ["run", "variant", "maze", "seed", *settings, *EPISODE_COLUMNS]
    atomic_write(path, csv_text(columns, values=values))
    return path


@dataclass
class _RunData:
    run: PlannedRun
    rewards: np.ndarray
    goals: np.ndarray  # 1.0 where the episode reached the goal
    #: Greedy success rate of each evaluation in evaluation.csv, in order; None without one.
    greedy: np.ndarray | None = None
    #: The run's summary.json greedy_route_ratio_final (the final evaluation's route against
    #: the fewest actions); None without one.
    greedy_route: float | None = None
    #: The run's summary.json route_ratio_last_50 (the last successful learning episodes' route
    #: against the fewest actions); None without one (no success, or an older run folder).
    route: float | None = None

    @property
    def reward_auc(self) -> float:
        """Mean episode reward over every episode (the area under the reward curve)."""
        return float(self.rewards.mean())

    @property
    def greedy_final(self) -> float:
        assert self.greedy is not None
        return float(self.greedy[-1])

    @property
    def greedy_last(self) -> float:
        assert self.greedy is not None
        return float(self.greedy[-EVAL_AVERAGE_LAST:].mean())

    @property
    def first_goal(self) -> int | None:
        hits = np.flatnonzero(self.goals)
        return int(hits[0]) + 1 if hits.size else None

    @property
    def success(self) -> float:
        return float(self.goals[-SUCCESS_WINDOW:].mean())

    @property
    def first_goal_or_never(self) -> float:
        """The first episode reaching the goal, or episodes + 1 for a run that never did (a
        censored value: it keeps such runs in a median over every run)."""
        first = self.first_goal
        return float(first if first is not None else len(self.rewards) + 1)


def _load_run_data(runs: Sequence[PlannedRun]) -> list[_RunData]:
    data = []
    for run in runs:
        rows = read_episodes(run.out_dir / EPISODES_FILE)
        greedy = None
        if (run.out_dir / EVALUATION_FILE).is_file():
            rates = greedy_rates(read_evaluation(run.out_dir / EVALUATION_FILE))
            if rates:
                greedy = np.array(list(rates.values()), dtype=float)
        summary_path = run.out_dir / SUMMARY_FILE
        summary = json.loads(summary_path.read_text("utf-8")) if summary_path.is_file() else {}
        data.append(
            _RunData(
                run,
                np.array([r["total_reward"] for r in rows], dtype=float),
                np.array([r["outcome"] == "goal" for r in rows], dtype=float),
                greedy,
                summary.get("greedy_route_ratio_final"),
                summary.get(f"route_ratio_last_{ROUTE_WINDOW}"),
            )
        )
    return data


def _group(data: Sequence[_RunData], key: Callable[[_RunData], Any]) -> dict[Any, list[_RunData]]:
    groups: dict[Any, list[_RunData]] = {}
    for d in data:
        groups.setdefault(key(d), []).append(d)
    return groups


def _median_or_none(values: Sequence[float]) -> float | None:
    return float(np.median(values)) if len(values) else None


def _iqm_columns(
    name: str, strata: list[list[_RunData]], measure: Callable[[_RunData], float]
) -> dict[str, float]:
    """``name``_iqm, _ci_low, _ci_high (stratified bootstrap), _median, _mean of a per-run
    measure over the runs of every stratum."""
    values = [[measure(d) for d in stratum] for stratum in strata]
    pooled = [v for stratum in values for v in stratum]
    low, high = stratified_bootstrap_ci(values)
    return {
        f"{name}_iqm": float(interquartile_mean(pooled)),
        f"{name}_ci_low": low,
        f"{name}_ci_high": high,
        f"{name}_median": float(np.median(pooled)),
        f"{name}_mean": float(np.mean(pooled)),
    }


def _summary_row(
    maze: str,
    settings: tuple[tuple[str, str], ...],
    members: list[_RunData],
    strata: list[list[_RunData]],
    variant: str,
) -> dict[str, Any]:
    successes = [d.success for d in members]
    firsts = [d.first_goal for d in members]
    reached = [f for f in firsts if f is not None]
    low, high = stratified_bootstrap_ci([[d.success for d in stratum] for stratum in strata])
    final_avg = [float(moving_average(d.rewards)[-1]) for d in members]
    extra = _iqm_columns("reward_auc", strata, lambda d: d.reward_auc)
    fg_median, fg_low, fg_high = median_with_ci(
        [[d.first_goal_or_never for d in stratum] for stratum in strata]
    )
    if all(d.greedy is not None for d in members):
        extra.update(_iqm_columns("greedy_success_final", strata, lambda d: d.greedy_final))
        extra.update(
            _iqm_columns(
                f"greedy_success_last_{EVAL_AVERAGE_LAST}", strata, lambda d: d.greedy_last
            )
        )
    routes = [d.greedy_route for d in members if d.greedy_route is not None]
    if routes:
        extra["greedy_route_ratio_median"] = float(np.median(routes))
        extra["runs_with_greedy_route"] = len(routes)
    learnt = [d.route for d in members if d.route is not None]
    if learnt:
        extra["route_ratio_median"] = float(np.median(learnt))
        extra["runs_with_route"] = len(learnt)
    return {
        "variant": variant,
        "maze": maze,
        **{k: v for k, v in settings},
        "runs": len(members),
        "seeds": " ".join(str(d.run.seed) for d in members),
        f"success_last_{SUCCESS_WINDOW}_iqm": float(interquartile_mean(successes)),
        f"success_last_{SUCCESS_WINDOW}_ci_low": low,
        f"success_last_{SUCCESS_WINDOW}_ci_high": high,
        f"success_last_{SUCCESS_WINDOW}_median": float(np.median(successes)),
        f"success_last_{SUCCESS_WINDOW}_mean": float(np.mean(successes)),
        "first_goal_median": _median_or_none(reached),
        "runs_reaching_goal": len(reached),
        f"final_reward_avg{CURVE_PERIOD}_median": float(np.median(final_avg)),
        "first_goal_median_all": fg_median,
        "first_goal_all_ci_low": fg_low,
        "first_goal_all_ci_high": fg_high,
        **extra,
    }


def summarize_sweep(runs: Sequence[PlannedRun]) -> list[dict[str, Any]]:
    """One row per variant (maze and grid values) over its seeds, then, with several mazes,
    one row per grid combination over every maze (``maze = "all"``, seeds resampled within
    each maze). Success is over the last :data:`SUCCESS_WINDOW` episodes; intervals are
    :data:`CONFIDENCE` stratified bootstrap intervals of the IQM. ``first_goal_median`` is
    over the runs that reached the goal (``runs_reaching_goal`` of them), None if none did.
    """
    data = _load_run_data(runs)
    rows = []
    for variant, members in _group(data, lambda d: d.run.variant).items():
        run = members[0].run
        rows.append(_summary_row(run.maze, run.settings, members, [members], variant))
    mazes = list(dict.fromkeys(r.maze for r in runs))
    if len(mazes) > 1:
        for settings, members in _group(data, lambda d: d.run.settings).items():
            strata = list(_group(members, lambda d: d.run.maze).values())
            label = "__".join(["all", *(f"{k}={v}" for k, v in sorted(settings))])
            rows.append(_summary_row("all", settings, members, strata, label))
    return rows


def _write_summary(rows: list[dict[str, Any]], runs: Sequence[PlannedRun], out_dir: Path) -> None:
    document = {
        "success_window": SUCCESS_WINDOW,
        "curve_period": CURVE_PERIOD,
        "statistic": "interquartile mean (25% trimmed mean) over runs",
        "interval": f"{CONFIDENCE:.0%} percentile stratified bootstrap, {BOOTSTRAP_REPS} "
        f"resamples, numpy default_rng({BOOTSTRAP_SEED})",
        "runs": len(runs),
        "variants": rows,
    }
    atomic_write(out_dir / SUMMARY_JSON, json.dumps(document, indent=2) + "\n")
    columns = list(dict.fromkeys(k for row in rows for k in row))
    cells = [
        {k: ("" if v is None else repr(v) if isinstance(v, float) else v) for k, v in row.items()}
        for row in rows
    ]
    atomic_write(out_dir / SUMMARY_CSV, csv_text(columns, cells))


def write_sweep_figures(
    runs: Sequence[PlannedRun], rows: list[dict[str, Any]], out_dir: Path
) -> list[Path]:
    """learning_curves.png, first_goal.png and final_performance.png of a finished sweep's
    runs and summary rows into ``out_dir`` (:func:`gtsom_nav.plots.sweep.sweep_figures`)."""
    from gtsom_nav.plots.sweep import VariantRuns, sweep_figures

    variants = [
        VariantRuns(
            maze=members[0].run.maze,
            settings=members[0].run.settings,
            rewards=[d.rewards for d in members],
            first_goals=[d.first_goal for d in members],
        )
        for members in _group(_load_run_data(runs), lambda d: d.run.variant).values()
    ]
    return sweep_figures(variants, rows, out_dir)


# ---- running ------------------------------------------------------------------------------


@dataclass
class SweepResult:
    """What run_sweep did."""

    out_dir: Path
    runs: list[PlannedRun]
    #: Names of the runs started from scratch, resumed from a checkpoint, skipped as complete.
    started: list[str]
    resumed: list[str]
    skipped: list[str]
    #: sweep_summary rows (see :func:`summarize_sweep`).
    summary: list[dict[str, Any]]
    #: The figures written (empty with ``figures=False``).
    figures: list[Path]


SweepProgress = Callable[[RunOutcome, int, int], None]


def _is_legacy_sweep(folder: Path) -> bool:
    """A sweep folder written before the marker existed: its sweep.json, or nothing but
    ``runs/`` holding run folders (as a sweep leaves it before writing sweep.json)."""
    if (folder / SPEC_FILE).is_file():
        return True
    runs = folder / "runs"
    if {p.name for p in folder.iterdir()} != {"runs"} or not runs.is_dir():
        return False
    return all(
        p.is_dir() and (folder_kind(p) == "run" or (p / CONFIG_FILE).is_file())
        for p in runs.iterdir()
    )


def run_sweep(
    config: Config,
    out_dir: str | Path,
    *,
    mazes: Sequence[str] | None = None,
    seeds: Iterable[int] | str = DEFAULT_SEEDS,
    grid: Sequence[tuple[str, Sequence[Any]]] = (),
    backend: str | Backend = "local",
    workers: int | None = None,
    address: str | None = None,
    figures: bool = True,
    run_figures: bool = False,
    checkpoint_every: int = 1,
    progress: SweepProgress | None = None,
    on_plan: Callable[[list[PlannedRun], dict[str, str]], None] | None = None,
) -> SweepResult:
    """Run every combination of ``mazes`` x ``grid`` values x ``seeds`` into ``out_dir``.

    Everything is checked before anything runs (keys, values, mazes, seeds, folders holding
    another config). Complete runs are skipped, half-done ones resumed. ``backend`` is a name
    (``"local"``, ``"ray"``, with ``workers`` and Ray's ``address``) or a :class:`Backend`
    (used and left open). ``progress(outcome, done, to_do)`` is called as each run finishes;
    ``on_plan(runs, status by name)`` once, before the first run starts. ``run_figures`` draws
    each run's own figures as ``gtsom-nav run`` does (off: they cost more than a short run);
    ``checkpoint_every`` is run_experiment's (episodes between checkpoints).
    Raises SweepError naming the failed runs when any failed; the others are kept.
    """
    if isinstance(seeds, str):
        seeds = parse_seeds(seeds)
    if isinstance(backend, str) and backend not in BACKENDS:
        raise SweepError(f"--backend: unknown backend {backend!r}; known: {', '.join(BACKENDS)}")
    if isinstance(backend, str) and backend == "local" and address is not None:
        raise SweepError("--address: for the ray backend only (--backend ray)")
    if workers is not None and workers < 1:
        raise SweepError(f"--workers: must be >= 1, got {workers}")
    if checkpoint_every < 1:
        raise SweepError(f"--checkpoint-every: must be >= 1, got {checkpoint_every}")
    out = Path(out_dir).resolve()
    runs = plan_sweep(config, out, mazes=mazes, seeds=seeds, grid=grid)
    # Locked before anything runs: a second sweep into this folder now is refused at once
    # (two sweeps at once each failed half their runs).
    claim_folder(out, "sweep", reuse=True, legacy=_is_legacy_sweep)
    try:
        return _run_sweep(
            config,
            out,
            runs,
            grid,
            backend,
            workers,
            address,
            figures,
            run_figures,
            checkpoint_every,
            progress,
            on_plan,
        )
    finally:
        release_folder(out)


def _run_sweep(
    config: Config,
    out: Path,
    runs: list[PlannedRun],
    grid: Sequence[tuple[str, Sequence[Any]]],
    backend: str | Backend,
    workers: int | None,
    address: str | None,
    figures: bool,
    run_figures: bool,
    checkpoint_every: int,
    progress: SweepProgress | None,
    on_plan: Callable[[list[PlannedRun], dict[str, str]], None] | None,
) -> SweepResult:
    status = {run.name: run_status(run) for run in runs}
    if on_plan is not None:
        on_plan(runs, status)

    spec = {
        "base_config": config.to_toml(comments=False),
        "mazes": list(dict.fromkeys(r.maze for r in runs)),
        "grid": [[k, [str(v) for v in values]] for k, values in grid],
        "seeds": list(dict.fromkeys(r.seed for r in runs)),
        "runs": [r.name for r in runs],
    }
    atomic_write(out / SPEC_FILE, json.dumps(spec, indent=2) + "\n")

    tasks = [
        RunTask(
            run.name,
            run.config,
            str(run.out_dir),
            resume=status[run.name] == "partial",
            figures=run_figures,
            checkpoint_every=checkpoint_every,
        )
        for run in runs
        if status[run.name] != "complete"
    ]
    failures: list[RunOutcome] = []
    if tasks:
        owned = isinstance(backend, str)
        pool = (
            make_backend(backend, workers=workers, address=address)
            if isinstance(backend, str)
            else backend
        )
        try:
            for done, outcome in enumerate(pool.run(tasks), start=1):
                if not outcome.ok:
                    failures.append(outcome)
                if progress is not None:
                    progress(outcome, done, len(tasks))
        finally:
            if owned:
                pool.close()
    if failures:
        listed = "; ".join(f"{f.name}: {f.error}" for f in failures[:3])
        listed += f"; and {len(failures) - 3} more" if len(failures) > 3 else ""
        raise SweepError(
            f"{len(failures)} of {len(tasks)} runs failed ({listed}); the other runs are kept: "
            "run the same sweep again to retry the failed ones"
        )

    write_sweep_csv(runs, out)
    rows = summarize_sweep(runs)
    _write_summary(rows, runs, out)
    drawn = write_sweep_figures(runs, rows, out) if figures else []
    return SweepResult(
        out_dir=out,
        runs=runs,
        started=[t.name for t in tasks if not t.resume],
        resumed=[t.name for t in tasks if t.resume],
        skipped=[r.name for r in runs if status[r.name] == "complete"],
        summary=rows,
        figures=drawn,
    )
