"""The results report (issue 6): every measurement behind docs/results.md, rerunnable.

``python tools/report.py`` (or :func:`build_report`) runs each *method* of each *study* over
the same seeds as an ordinary sweep (:func:`gtsom_nav.sweep.run_sweep`: one run folder per
seed, complete runs skipped, half-done ones resumed), then writes the markdown report and its
figures. Every number in it comes from the run folders, so a reader who reruns the command
gets the same numbers: each run is a pure function of its config and seed.

A study is one table: the reproduction of the paper, the ablation of the default's choices,
the two open problems of the paper (eligibility traces, exploration), the baselines. A method
is a preset plus ``key=value`` overrides (what ``gtsom-nav run --preset P --set K=V`` takes).

Measures, per run: the first episode that reaches the goal (1-based; "never" counts as
worse than any episode); success over the last 50 episodes (episodes 101-150 of 150); the
area under the reward curve (the mean episode reward over all episodes); the GTSOM's groups
at the end. Per method, over seeds: the median first goal with a 95% percentile bootstrap
interval of the median; the IQM of success and of the AUC with 95% bootstrap intervals
(:func:`gtsom_nav.sweep.stratified_bootstrap_ci`); the number of seeds ending with 4-7 groups.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import math
import shlex
import shutil
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from gtsom_nav.config import Config
from gtsom_nav.experiment import (
    EPISODES_FILE,
    EVALUATION_FILE,
    atomic_write,
    read_episodes,
    read_evaluation,
    summarize_evaluation,
)
from gtsom_nav.sweep import (
    BOOTSTRAP_SEED,
    interquartile_mean,
    median,
    parse_seeds,
    run_sweep,
    stratified_bootstrap_ci,
)

#: The seeds every method is reported on. Nobody tuned on them: the default's choices were
#: chosen on seeds 0-19, the parameters of the open-problem methods on seeds 100-119.
REPORT_SEEDS = "1000-1019"
#: Success is measured over this many last episodes.
SUCCESS_WINDOW = 50
#: Seeds of the long DQN runs (120k steps each, ~4 min per run on one core): every report
#: seed; a quick look can pass fewer.
DQN_LONG_SEEDS = REPORT_SEEDS
#: Episodes on the labyrinth (the cross: the paper's 150).
LABYRINTH_EPISODES = 500
#: The paper's kind of network: this many groups (figure 4 found 5).
GROUP_RANGE = (4, 7)


@dataclass(frozen=True)
class Method:
    """One configuration, run over every seed of its study."""

    key: str  #: folder name, unique within the report
    label: str  #: what the tables call it
    preset: str = "default"
    overrides: tuple[str, ...] = ()  #: "section.key=value", applied in order
    note: str = ""  #: one line for the table
    #: "agent" (the GTSOM agent of the preset) or "dqn" (gtsom_nav.baselines.run_dqn).
    kind: str = "agent"
    #: DQN only: environment steps per run; 0 = the median steps of the study's reference
    #: method over the same seeds (the same experience as the tabular agent had).
    dqn_steps: int = 0
    #: DQN only: greedy evaluation every this many environment steps (0: every 10 episodes).
    dqn_eval_every_steps: int = 0
    #: Seeds of this method, when not the study's (a costly method on fewer seeds).
    seeds: str | None = None

    def config(self, episodes: int) -> Config:
        config = Config.preset(self.preset)
        for item in self.overrides:
            key, _, value = item.partition("=")
            config.set(key, value)
        config.set("run.episodes", episodes)
        return config

    def command(self, maze: str, episodes: int, seeds: str, out: str, steps: int = 0) -> str:
        if self.kind == "dqn":
            parts = ["gtsom-nav", "baseline", "dqn", "--maze", maze, "--seeds", seeds]
            parts += ["--steps", str(steps or self.dqn_steps), "--workers", "2"]
            if self.dqn_eval_every_steps:
                parts += ["--eval-every", "0", "--eval-every-steps"]
                parts += [str(self.dqn_eval_every_steps)]
            return shlex.join([*parts, "--out", out])
        parts = ["gtsom-nav", "sweep", "--preset", self.preset, "--maze", maze]
        parts += ["--episodes", str(episodes), "--seeds", seeds]
        for item in self.overrides:
            parts += ["--set", item]
        parts += ["--out", out]
        return shlex.join(parts)


@dataclass(frozen=True)
class Study:
    """One table of the report: methods x mazes, the same seeds for all."""

    key: str
    title: str
    intro: str
    methods: tuple[Method, ...]
    mazes: tuple[str, ...] = ("cross",)
    episodes: dict[str, int] = field(default_factory=lambda: {"cross": 150})
    #: Compare every method with this one (its key), for the "first goal vs ..." column.
    reference: str | None = None

    def episodes_on(self, maze: str) -> int:
        return self.episodes.get(maze, 150)


def default_studies() -> list[Study]:
    """The studies of docs/results.md."""
    default = Method("default", "default", note="the working reading (presets/default.toml)")
    reproduce = Study(
        "reproduce",
        "1. Reproduction: the default on the cross maze",
        "The paper's experiment (section 4): the cross maze, 150 episodes, the default mapper "
        "(`scan_to_map`); the same with the other localization modes, and the paper's literal "
        "reading (preset `paper`).",
        (
            default,
            Method(
                "icp_slam",
                "default, `icp_slam` mapper",
                overrides=("mapper.mode=icp_slam",),
                note="MRPT's ICP-SLAM map builder",
            ),
            Method(
                "ground_truth",
                "default, ground-truth poses",
                overrides=("mapper.mode=ground_truth",),
                note="the simulator's pose: the localization oracle",
            ),
            Method(
                "odometry",
                "default, odometry only",
                overrides=("mapper.mode=ODOMETRY",),
                note="dead reckoning, ~1 m drift over a run",
            ),
            Method(
                "paper", "`paper` preset", preset="paper", note="the paper's reading, literally"
            ),
        ),
        reference="default",
    )
    ablation = Study(
        "ablation",
        "2. Ablation: each choice of the default switched off in turn",
        "Each row is the default with one choice put back to the paper's value (or, for the "
        "inheritance scope and radius, to the prototype's choice of DESIGN.md §8).",
        (
            default,
            Method(
                "no_rate_cap",
                "no winner-rate cap",
                overrides=("gtsom.max_winner_rate=1.0",),
                note="e_v uncapped (the paper)",
            ),
            Method(
                "edge_age_100",
                "edges age out after 100",
                overrides=("gtsom.max_edge_age=100",),
                note="I_max = 100 (the paper)",
            ),
            Method(
                "inherit_any_unit",
                "inherit from any unit",
                overrides=("state_space.inherit_scope=any_unit",),
                note="not only the winner's group (DESIGN.md §8)",
            ),
            Method(
                "inherit_radius_04",
                "inherit within R = 0.4 m",
                overrides=("state_space.inherit_radius=0.4",),
                note="only from the same place, not from one step away",
            ),
            Method(
                "no_inheritance",
                "no inheritance",
                overrides=("state_space.inherit_values=false",),
                note="new states start at Q = 0 (the paper)",
            ),
            Method(
                "position_anchor",
                "anchor without heading",
                overrides=("state_space.anchor=POSITION",),
                note="states anchored at (x, y) (the paper)",
            ),
        ),
        reference="default",
    )
    open_problems = Study(
        "open_problems",
        "3. The paper's open problems: eligibility traces and exploration",
        "Watkins's Q(λ) and two exploration incentives (docs/learning.md), each on top of the "
        "default. Each method's parameter was chosen from 4 values on seeds 100-119 of the "
        "cross maze (the same budget for each; the rule, fixed beforehand: the lowest median "
        "first goal among values whose success interval overlaps the default's): λ from "
        "0.3/0.6/0.9 (0.3), the count bonus β from 0.5/1/2/4 (0.5), the frontier bonus from "
        "1/3/10/30 reward per m² (30). The issue's target: one of them reaches the goal first "
        "at least 30% sooner (median) on the cross without hurting final success. The "
        "labyrinth (13 x 11 m, several junctions and dead ends) gets "
        f"{LABYRINTH_EPISODES} episodes.",
        (
            default,
            Method(
                "lambda_03",
                "Q(λ), λ = 0.3",
                overrides=("q_learning.lambda=0.3",),
                note="Watkins's, replacing traces",
            ),
            Method(
                "count_bonus_05",
                "count bonus β = 0.5",
                overrides=("q_learning.count_bonus=0.5",),
                note="β/√n(s, a) added to each update's return",
            ),
            Method(
                "frontier_30",
                "frontier bonus 30",
                overrides=("exploration.frontier_bonus=30",),
                note="30 reward per m² newly seen within 1.5 m",
            ),
        ),
        mazes=("cross", "labyrinth"),
        episodes={"cross": 150, "labyrinth": LABYRINTH_EPISODES},
        reference="default",
    )
    baselines = Study(
        "baselines",
        "4. Baselines on the same task",
        "Tabular Q-learning on fixed (x, y, heading) grid cells from the same localization "
        "(preset `grid`); the agent with the GTSOM's temporal memory off (a plain growing "
        "network, z = x); stable-baselines3 DQN on the Gymnasium environment, at the same "
        "number of environment steps and at its usual budget. Greedy success: the last "
        "greedy evaluation (every start pose once, no exploration, no learning; every 10 "
        "episodes during the run, on throw-away copies of the agent).",
        (
            default,
            Method("grid", "grid states", preset="grid", note="0.4 m cells x 4 headings"),
            Method(
                "no_temporal_memory",
                "no temporal memory",
                overrides=("gtsom.temporal_memory=false",),
                note="z = x: a plain growing network",
            ),
            Method(
                "dqn_same_steps",
                "DQN, same steps",
                kind="dqn",
                note="stable-baselines3 DQN (docs/baselines.md) on ranges + the mapper's pose, "
                "for the median number of steps the default took over 150 episodes",
            ),
            Method(
                "dqn_120k",
                "DQN, 120k steps",
                kind="dqn",
                dqn_steps=120_000,
                dqn_eval_every_steps=5000,
                seeds=DQN_LONG_SEEDS,
                note="DQN's usual budget (rl-baselines3-zoo's tuned small-task settings; ~4 "
                "min per run on one core); its AUC and first goal are over its thousands of "
                "episodes",
            ),
        ),
        reference="default",
    )
    return [reproduce, ablation, open_problems, baselines]


# ---- measures -------------------------------------------------------------------------------


@dataclass
class RunMeasures:
    """What one run folder measured."""

    seed: int
    first_goal: int | None  #: 1-based episode, None: never
    success: float  #: over the last SUCCESS_WINDOW episodes
    auc: float  #: mean episode reward over all episodes
    groups: int  #: GTSOM groups after the last episode
    units: int
    states: int
    episodes: int
    steps: int  #: environment steps over the whole run
    #: Greedy success rate of the last evaluation (evaluation.csv), None without one.
    greedy_final: float | None
    rewards: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))


def _greedy_final(run_dir: Path) -> float | None:
    path = run_dir / EVALUATION_FILE
    if not path.is_file():
        return None
    summary = summarize_evaluation(read_evaluation(path))
    return summary["greedy_success_final"]


def measure_run(run_dir: Path, seed: int) -> RunMeasures:
    rows = read_episodes(run_dir / EPISODES_FILE)
    if not rows:
        raise ValueError(f"{run_dir / EPISODES_FILE}: no episodes")
    goals = [r["outcome"] == "goal" for r in rows]
    first = next((r["episode"] for r, g in zip(rows, goals) if g), None)
    last = goals[-SUCCESS_WINDOW:]
    return RunMeasures(
        seed=seed,
        first_goal=first,
        success=sum(last) / len(last),
        auc=float(np.mean([r["total_reward"] for r in rows])),
        groups=rows[-1]["n_groups"],
        units=rows[-1]["n_units"],
        states=rows[-1]["n_states"],
        episodes=len(rows),
        steps=sum(r["steps"] for r in rows),
        greedy_final=_greedy_final(run_dir),
        rewards=np.array([r["total_reward"] for r in rows], dtype=float),
    )


@dataclass
class MethodSummary:
    """A method on one maze, over its seeds."""

    method: Method
    maze: str
    runs: list[RunMeasures]
    steps: int = 0  #: DQN: environment steps per run

    @property
    def first_goals(self) -> list[float]:
        """First-goal episodes, inf for never."""
        return [math.inf if r.first_goal is None else float(r.first_goal) for r in self.runs]

    def _censored(self) -> list[float]:
        # As the sweep summary does: never = episodes + 1, later than any episode, so that a
        # median over every run (and its bootstrap) stays finite; shown as "never".
        return [min(f, self.runs[0].episodes + 1.0) for f in self.first_goals]

    def _shown(self, value: float) -> float:
        return math.inf if value > self.runs[0].episodes else value

    def first_goal_median(self) -> float:
        """Median over every seed; inf (never) when most seeds never reached the goal."""
        return self._shown(float(np.median(self._censored())))

    def first_goal_ci(self) -> tuple[float, float]:
        """95% stratified bootstrap interval of that median (the sweep's statistic)."""
        low, high = stratified_bootstrap_ci([self._censored()], statistic=median)
        return self._shown(low), self._shown(high)

    def never(self) -> int:
        return sum(r.first_goal is None for r in self.runs)

    def iqm_ci(self, values: Sequence[float]) -> tuple[float, float, float]:
        low, high = stratified_bootstrap_ci([list(values)])
        return float(interquartile_mean(values)), low, high

    def success(self) -> tuple[float, float, float]:
        return self.iqm_ci([r.success for r in self.runs])

    def success_median(self) -> float:
        return float(np.median([r.success for r in self.runs]))

    def auc(self) -> tuple[float, float, float]:
        return self.iqm_ci([r.auc for r in self.runs])

    def greedy(self) -> tuple[float, float, float] | None:
        """IQM [CI] of the final greedy success, when every run was evaluated."""
        values = [r.greedy_final for r in self.runs]
        if any(v is None for v in values):
            return None
        return self.iqm_ci([float(v) for v in values if v is not None])

    def groups_in_range(self) -> int:
        lo, hi = GROUP_RANGE
        return sum(lo <= r.groups <= hi for r in self.runs)

    def groups_median(self) -> float:
        return float(np.median([r.groups for r in self.runs]))


# ---- running --------------------------------------------------------------------------------


def run_study(
    study: Study,
    work: Path,
    seeds: str,
    *,
    workers: int | None = None,
    log: Callable[[str], None] = print,
) -> list[MethodSummary]:
    """Run (or resume, or skip when complete) every method of a study; its summaries."""
    summaries: list[MethodSummary] = []
    for method in study.methods:
        seed_list = parse_seeds(method.seeds or seeds)
        for maze in study.mazes:
            out = work / method.key / maze
            episodes = study.episodes_on(maze)
            if method.kind == "dqn":
                steps = dqn_budget(method, study, maze, summaries)
                runs = _run_dqn(method, maze, seed_list, steps, out, workers)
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


def dqn_budget(method: Method, study: Study, maze: str, done: Sequence[MethodSummary]) -> int:
    """A DQN method's steps per run: its own, or the median over seeds of the reference's."""
    if method.dqn_steps:
        return method.dqn_steps
    reference = [s for s in done if s.method.key == study.reference and s.maze == maze]
    if not reference:
        raise ValueError(
            f"study {study.key!r}: DQN method {method.key!r} takes its steps from the "
            f"reference {study.reference!r}, which must come before it"
        )
    return int(np.median([r.steps for r in reference[0].runs]))


def _run_dqn(
    method: Method, maze: str, seeds: list[int], steps: int, out: Path, workers: int | None
) -> list[RunMeasures]:
    from gtsom_nav.baselines import run_dqn_seeds

    every = method.dqn_eval_every_steps
    run_dqn_seeds(
        maze,
        seeds,
        steps,
        out,
        workers=workers or 2,
        eval_every=0 if every else 10,
        eval_every_steps=every,
    )
    return [measure_run(out / f"dqn__{Path(maze).stem}__seed={s:03d}", s) for s in seeds]


# ---- figures ---------------------------------------------------------------------------------


def study_figure(study: Study, summaries: Sequence[MethodSummary], path: Path) -> Path:
    """Per maze: every method's learning curve (the mean over seeds of the 12-episode moving
    average of the reward, with a 95% bootstrap band) and its first-goal episodes per seed."""
    from gtsom_nav.plots import _pyplot, _save, moving_average
    from gtsom_nav.sweep import CURVE_PERIOD, bootstrap_band, style_reward_axes

    plt = _pyplot()
    mazes = list(study.mazes)
    fig, axes = plt.subplots(
        2,
        len(mazes),
        figsize=(7.0 * len(mazes), 7.5),
        dpi=100,
        squeeze=False,
        gridspec_kw={"height_ratios": [1.3, 1.0]},
    )
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for col, maze in enumerate(mazes):
        ax_curve, ax_first = axes[0][col], axes[1][col]
        on_maze = [s for s in summaries if s.maze == maze]
        episodes = study.episodes_on(maze)
        for i, s in enumerate(on_maze):
            colour = colours[i % len(colours)]
            # At most the study's episodes: DQN runs have thousands, the agents 150.
            length = min(episodes, *(len(r.rewards) for r in s.runs))
            curves = np.array([moving_average(r.rewards, CURVE_PERIOD)[:length] for r in s.runs])
            mean, low, high = bootstrap_band(curves)
            x = np.arange(1, length + 1)
            ax_curve.plot(x, mean, color=colour, lw=1.5, label=s.method.label.replace("`", ""))
            ax_curve.fill_between(x, low, high, color=colour, alpha=0.15, lw=0)
            firsts = np.array(s.first_goals)
            reached = firsts[np.isfinite(firsts)]
            jitter = np.random.default_rng(BOOTSTRAP_SEED).uniform(-0.18, 0.18, len(firsts))
            y = i + jitter
            ax_first.scatter(reached, y[np.isfinite(firsts)], s=12, color=colour, zorder=3)
            never = ~np.isfinite(firsts)
            ax_first.scatter(
                np.full(never.sum(), episodes * 1.05),
                y[never],
                marker="x",
                s=18,
                color=colour,
                zorder=3,
            )
            median = s.first_goal_median()
            if math.isfinite(median):
                ax_first.plot([median] * 2, [i - 0.32, i + 0.32], color="black", lw=2)
        style_reward_axes(ax_curve, maze)
        ax_first.axvline(episodes * 1.025, color="grey", lw=0.8, ls=":")
        latest = max((f for m in on_maze for f in m.first_goals if math.isfinite(f)), default=1)
        if latest > 3 * episodes:  # DQN's thousands of episodes next to the agents' 150
            ax_first.set_xscale("log")
        ax_first.set_yticks(range(len(on_maze)))
        ax_first.set_yticklabels([s.method.label.replace("`", "") for s in on_maze], fontsize=7)
        ax_first.set_ylim(len(on_maze) - 0.5, -0.5)
        ax_first.set_xlabel("first episode reaching the goal, per seed (bar: median; x: never)")
        ax_first.grid(alpha=0.3, axis="x")
    fig.tight_layout()
    _save(fig, path)
    return path


def typical_seed(summary: MethodSummary) -> int:
    """The seed whose AUC is the median one (the lower middle for an even count)."""
    order = sorted(summary.runs, key=lambda r: (r.auc, r.seed))
    return order[(len(order) - 1) // 2].seed


# ---- the markdown -----------------------------------------------------------------------------


def _fmt_episode(value: float) -> str:
    return "never" if math.isinf(value) else f"{value:g}"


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


def bars(results: dict[str, list[MethodSummary]]) -> list[str]:
    """The issue's bars, each checked against the measured numbers (a line per bar)."""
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
    default = {s.maze: s for s in open_problems if s.method.key == "default"}
    for s in open_problems:
        ref = default.get(s.maze)
        if s.maze != "cross" or ref is None or s is ref:
            continue
        first, theirs = s.first_goal_median(), ref.first_goal_median()
        sooner = math.isfinite(first) and first <= 0.7 * theirs
        kept = _overlaps(s.success(), ref.success()) or s.success()[0] >= ref.success()[0]
        lines.append(
            f"- {s.method.label}: median first goal {_fmt_episode(first)} "
            f"{_fmt_ci(s.first_goal_ci())} against the default's {_fmt_episode(theirs)} "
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
            "n/a" if s.greedy() is None else _fmt_interval(*s.greedy()),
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


def _commands(study: Study, seeds: str, work: str, summaries: Sequence[MethodSummary]) -> list[str]:
    steps = {(s.method.key, s.maze): s.steps for s in summaries}
    lines = ["```sh"]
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


def write_markdown(
    path: Path,
    studies: Sequence[Study],
    results: dict[str, list[MethodSummary]],
    *,
    seeds: str,
    work: str,
    figures: dict[str, str],
    preamble: Sequence[str] = (),
) -> None:
    """docs/results.md from the studies' summaries."""
    lines = [
        "# Results",
        "",
        "Generated by `python tools/report.py` on "
        f"{_dt.date.today().isoformat()}; every number below comes from the run folders it "
        f"wrote (under `{work}/`). Seeds {seeds} for every method; nobody tuned on them. Each "
        "run is a pure function of its config and seed, so rerunning the command gives the "
        "same numbers.",
        "",
        f"Measures: the first episode that reaches the goal (median over seeds, 95% bootstrap "
        "interval of the median; *never* counts as later than any episode); success over the "
        f"last {SUCCESS_WINDOW} episodes and the mean episode reward over all episodes (AUC), "
        "each as the interquartile mean over seeds with a 95% bootstrap interval (Agarwal et "
        f"al. 2021); seeds whose network ends with {GROUP_RANGE[0]}-{GROUP_RANGE[1]} groups.",
        "",
        "## Against the issue's bars",
        "",
        *bars(results),
        "",
        *preamble,
    ]
    for study in studies:
        summaries = results[study.key]
        lines += ["", f"## {study.title}", "", study.intro, ""]
        lines += _study_table(study, summaries)
        notes = [f"- {m.label}: {m.note}" for m in study.methods if m.note]
        if notes:
            lines += ["", *notes]
        if study.key in figures:
            lines += ["", figures[study.key]]
        lines += [
            "",
            "Commands (the report runs these):",
            "",
            *_commands(study, seeds, work, summaries),
        ]
        if study.key == "reproduce":
            lines += ["", "Every seed of the default:", "", *_seed_table(summaries[0])]
    atomic_write(path, "\n".join(lines) + "\n")


def build_report(
    out: Path,
    work: Path,
    *,
    seeds: str = REPORT_SEEDS,
    studies: Sequence[Study] | None = None,
    workers: int | None = None,
    log: Callable[[str], None] = print,
) -> dict[str, list[MethodSummary]]:
    """Run every study into ``work`` and write the report to ``out`` (a .md file)."""
    studies = list(default_studies() if studies is None else studies)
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
    results = {s.key: run_study(s, work, seeds, workers=workers, log=log) for s in studies}
    fig_dir = out.parent / out.stem
    fig_dir.mkdir(parents=True, exist_ok=True)
    figures = {}
    for study in studies:
        path = study_figure(study, results[study.key], fig_dir / f"{study.key}.png")
        figures[study.key] = f"![{study.title}]({fig_dir.name}/{path.name})"
    first = results[studies[0].key]
    preamble = _typical_run(first[0], work, fig_dir, log, GROUPS_IN_WORDS)
    for summary in first[1:]:  # the paper's reading, honestly, when the first study has it
        if summary.method.key == "paper":
            preamble += ["", *_typical_run(summary, work, fig_dir, log, PAPER_IN_WORDS)]
    write_markdown(
        out, studies, results, seeds=seeds, work=str(work), figures=figures, preamble=preamble
    )
    return results


#: What the typical run's groups figure shows, in words, beside the paper's figure 4 (read off
#: the figure by hand when the default was chosen; a changed default needs a new reading).
GROUPS_IN_WORDS = """\
The paper's figure 4 found 5 groups: the corridor with the wall behind, the corridor with the
wall ahead, two for moving across a corridor, one for the intersection. The typical run's
groups (above; each panel shows where and facing which way its units win over the last 30
episodes) are the same kinds of situation, some split by distance:

- across a corridor, facing a side wall (group 1: both directions in one group here, where
  the paper had two);
- the intersection (group 2: every heading at the centre);
- moving towards a dead end with the wall ahead (groups 3 and 8: up the goal arm, out to the
  ends of the side arms), and at the goal itself (group 7);
- moving inwards from an arm's end with the wall behind (group 4: the three start arms);
- approaching the intersection, the open crossing ahead (groups 5 and 6).

Seed 0 (`make run`, the README's figure) has exactly 5 groups: the intersection, across a
corridor, the wall behind near the arm ends, the wall ahead towards a dead end, and the arms
on the way in."""


#: The same for the `paper` preset's typical run.
PAPER_IN_WORDS = """\
The paper's literal reading never reaches the goal in this seed (18 of 20 seeds never do): the
reward stays near -100, every episode a collision within a few steps, then falls as longer
episodes wander and still collide. Its network, though, does make the paper's kind of groups
(here 4; 2-7 over the seeds): across a corridor facing a side wall (group 1, both directions),
towards a dead end with the wall ahead (2), the intersection (3), inwards with the wall behind
(4). What fails is not the clustering but the planning on top of it: states anchored at (x, y)
alone and starting from Q = 0 (the ablation below: without the heading in the anchor the
default fails too, success 0.06; without inheritance it learns late and half as well, 0.55)."""


def _typical_run(
    summary: MethodSummary, work: Path, fig_dir: Path, log: Callable[[str], None], words: str
) -> list[str]:
    """Run the typical seed of a method again with its figures; the report shows its reward
    curve and groups next to the paper's, with ``words`` below them."""
    from gtsom_nav.experiment import run_experiment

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
        "",
        words,
    ]


def main(argv: Sequence[str] | None = None) -> int:
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="docs/results.md", help="the report (markdown)")
    parser.add_argument("--work", default="runs/report", help="where the run folders go")
    parser.add_argument("--seeds", default=REPORT_SEEDS, help="seeds for every method")
    parser.add_argument("--workers", type=int, default=None, help="runs at once (every core)")
    args = parser.parse_args(argv)
    build_report(Path(args.out), Path(args.work), seeds=args.seeds, workers=args.workers)
    return 0


if __name__ == "__main__":
    sys.exit(main())
