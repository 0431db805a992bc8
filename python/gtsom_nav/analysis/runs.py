"""Summaries of one run: from its episodes.csv and evaluation.csv rows (typed, as
:func:`gtsom_nav.io.run_folder.read_episodes` and ``read_evaluation`` return them)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from gtsom_nav.analysis.constants import EVAL_AVERAGE_LAST, SUCCESS_WINDOW

__all__ = ["greedy_rates", "summarize", "summarize_evaluation"]


def summarize(rows: Sequence[dict[str, Any]], *, window: int = SUCCESS_WINDOW) -> dict[str, Any]:
    """first_goal_episode (1-based, or None), success over the last ``window`` episodes, the
    final sizes, and the mean ATE, from episodes.csv rows."""
    first_goal = next((r["episode"] for r in rows if r["outcome"] == "goal"), None)
    last = rows[-window:]
    success = sum(r["outcome"] == "goal" for r in last) / len(last) if last else math.nan
    final = rows[-1] if rows else {}
    return {
        "episodes": len(rows),
        "first_goal_episode": first_goal,
        f"success_rate_last_{window}": success,
        "goals": sum(r["outcome"] == "goal" for r in rows),
        "collisions": sum(r["outcome"] == "collision" for r in rows),
        "timeouts": sum(r["outcome"] == "timeout" for r in rows),
        "final_units": final.get("n_units"),
        "final_groups": final.get("n_groups"),
        "final_states": final.get("n_states"),
        "mean_ate": sum(r["ate"] for r in rows) / len(rows) if rows else math.nan,
    }


def greedy_rates(rows: Sequence[dict[str, Any]]) -> dict[int, float]:
    """The greedy success rate (goal fraction) of each evaluation in evaluation.csv rows, by
    its ``after_episode``, in order."""
    by_eval: dict[int, list[bool]] = {}
    for r in rows:
        by_eval.setdefault(r["after_episode"], []).append(r["outcome"] == "goal")
    return {k: sum(by_eval[k]) / len(by_eval[k]) for k in sorted(by_eval)}


def summarize_evaluation(
    rows: Sequence[dict[str, Any]], *, last: int = EVAL_AVERAGE_LAST
) -> dict[str, Any]:
    """From evaluation.csv rows: the greedy success rate (goal fraction) of the final
    evaluation, its mean over the last ``last`` evaluations, the final evaluation's mean reward,
    and the first evaluation whose every episode reached the goal (its after_episode, or None).
    Every value is None without rows."""
    rates = greedy_rates(rows)
    order = list(rates)
    if not order:
        return {
            "evaluations": 0,
            "greedy_success_final": None,
            f"greedy_success_last_{last}": None,
            "greedy_reward_final": None,
            "greedy_first_all_goal_after": None,
        }
    final = [r for r in rows if r["after_episode"] == order[-1]]
    return {
        "evaluations": len(order),
        "greedy_success_final": rates[order[-1]],
        f"greedy_success_last_{last}": sum(rates[k] for k in order[-last:]) / len(order[-last:]),
        "greedy_reward_final": sum(r["total_reward"] for r in final) / len(final),
        "greedy_first_all_goal_after": next((k for k in order if rates[k] == 1.0), None),
    }
