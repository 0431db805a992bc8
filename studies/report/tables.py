"""The report's tables and checks: a study's table, every seed's table, the bars checked against
the numbers, the commands that reproduce a study."""

from __future__ import annotations

import math
from collections.abc import Sequence

from gtsom_nav.analysis.stats import SUCCESS_WINDOW
from studies.report.measures import (
    GROUP_RANGE,
    MethodSummary,
    Study,
)

# ---- the markdown -----------------------------------------------------------------------------


def fmt_episode(value: float) -> str:
    """An episode count, a median of them (a multiple of 0.5) or a bootstrap bound, which
    interpolates between order statistics: one decimal at most (30.5125 -> 30.5)."""
    return "never" if math.isinf(value) else f"{round(value, 1):g}"


def fmt_interval(value: float, low: float, high: float, digits: int = 2) -> str:
    return f"{value:.{digits}f} [{low:.{digits}f}, {high:.{digits}f}]"


def relative(summary: MethodSummary, reference: MethodSummary | None) -> str:
    """The median first goal against the reference's, as a signed percentage."""
    if reference is None or summary is reference or summary.method.kind == "dqn":
        return "n/a"  # DQN's episodes are not the agent's: compare steps (docs/baselines.md)
    mine, theirs = summary.first_goal_median(), reference.first_goal_median()
    if math.isinf(mine) or math.isinf(theirs):
        return "n/a"
    return f"{100.0 * (mine - theirs) / theirs:+.0f}%"


def fmt_ci(interval: tuple[float, float]) -> str:
    return f"[{fmt_episode(interval[0])}, {fmt_episode(interval[1])}]"


def overlaps(a: tuple[float, float, float], b: tuple[float, float, float]) -> bool:
    return a[1] <= b[2] and b[1] <= a[2]


def bars(
    results: dict[str, list[MethodSummary]], open_problems_reference: str = "default"
) -> list[str]:
    """The reproduction's bars, each checked against the measured numbers (a line per bar);
    the open problems' methods against the method keyed ``open_problems_reference`` (the
    study's reference)."""
    lines = []
    reproduce = results.get("reproduce", [])
    lo, hi = GROUP_RANGE
    for s in reproduce:
        if s.method.preset != "default" or s.maze != "cross":
            continue
        first, success, groups = s.first_goal_median(), s.success_median(), s.groups_in_range()
        ok = first <= 60 and success >= 0.8 and groups > len(s.runs) / 2
        lines.append(
            f"- {s.method.label}: median first goal {fmt_episode(first)} (bar: at most 60), "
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
        kept = overlaps(s.success(), ref.success()) or s.success()[0] >= ref.success()[0]
        lines.append(
            f"- {s.method.label}: median first goal {fmt_episode(first)} "
            f"{fmt_ci(s.first_goal_ci())} against the {ref.method.label}'s "
            f"{fmt_episode(theirs)} "
            f"{fmt_ci(ref.first_goal_ci())} ({relative(s, ref)}; bar: at least 30% "
            f"sooner), success IQM {s.success()[0]:.2f} against {ref.success()[0]:.2f} "
            "(bar: not hurt, intervals overlapping): "
            + ("**met**" if sooner and kept else "**not met**")
        )
    return lines


def study_table(study: Study, summaries: list[MethodSummary]) -> list[str]:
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
            f"{fmt_episode(s.first_goal_median())} [{fmt_episode(low)}, {fmt_episode(high)}]",
            *([relative(s, reference.get(s.maze))] if study.reference else []),
            f"{s.never()}/{n}",
            f"{s.success_median():.2f} / " + fmt_interval(*s.success()),
            fmt_interval(*s.auc(), digits=1),
            "n/a" if (greedy := s.greedy()) is None else fmt_interval(*greedy),
            "n/a"
            if s.method.kind == "dqn"
            else f"{s.groups_in_range()}/{n} ({s.groups_median():g})",
        ]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def seed_table(summary: MethodSummary) -> list[str]:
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


def commands(study: Study, seeds: str, work: str, summaries: Sequence[MethodSummary]) -> list[str]:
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


def reference(studies: Sequence[Study], key: str) -> str:
    """The reference method of the study keyed ``key`` ("default" when there is none)."""
    return next((s.reference for s in studies if s.key == key and s.reference), "default")
