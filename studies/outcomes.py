"""Episode outcomes as the studies count them (experiments/transfer.py, experiments/memory.py)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

__all__ = ["first_goal", "outcome_names"]


def outcome_names(records: Sequence[Any]) -> list[str]:
    """The outcome of each episode record as its name: "goal", "collision", "timeout"."""
    return [str(r.outcome).rsplit(".", 1)[-1] for r in records]


def first_goal(outcomes: Sequence[str]) -> int | None:
    """The first episode (1-based) that reached the goal, or None."""
    return next((i + 1 for i, o in enumerate(outcomes) if o == "goal"), None)
