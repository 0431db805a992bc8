"""A run's routes against the fewest actions from each start, without numpy: what a run's
summary.json reports of its routes.

The fewest actions come from :mod:`gtsom_nav.analysis.routes`' search over the action lattice;
the built-in mazes' answers under the presets' action models are kept in the package
(:data:`TABLE_FILE`, written by ``tools/make_fewest_actions.py`` and checked against the search
by the tests), so that a run on one of them reads its answer instead of searching (the search
needs numpy and takes 0.1-6 s: more than the whole of the paper's run). Another maze or action
model is searched when asked.
"""

from __future__ import annotations

import functools
import json
import math
import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

__all__ = [
    "ROUTE_WINDOW",
    "TABLE_FILE",
    "action_model",
    "fewest_lengths",
    "route_ratio",
    "summarize_routes",
    "tabled_fewest",
]

#: The built-in mazes' fewest actions: a JSON list of {"maze", "content_hash", the
#: :func:`action_model` keys, "fewest"} entries.
TABLE_FILE: Path = Path(__file__).resolve().parent.parent / "data" / "fewest_actions.json"

#: How many of the last successful episodes the learnt route's ratio is the median of.
ROUTE_WINDOW = 50


def action_model(maze: Any, world_params: Any) -> dict[str, Any]:
    """What the fewest actions of ``maze`` depend on besides its walls: the robot's radius
    (metres), the forward step (metres) and its sub-steps, the turn (radians) and the goal's
    radius (metres: the params' ``goal_radius``, or the maze's when that is 0, as the world
    takes it)."""
    goal_radius = world_params.goal_radius if world_params.goal_radius > 0 else maze.goal.radius
    return {
        "robot_radius": float(world_params.robot_radius),
        "forward_step": float(world_params.forward_step),
        "substeps": int(world_params.substeps),
        "turn_angle": float(world_params.turn_angle),
        "goal_radius": float(goal_radius),
    }


@functools.lru_cache(maxsize=1)
def _table() -> tuple[dict[str, Any], ...]:
    return tuple(json.loads(TABLE_FILE.read_text(encoding="utf-8")))


def tabled_fewest(maze: Any, world_params: Any) -> list[int | None] | None:
    """The kept fewest actions from each start of ``maze`` (matched by its content hash, every
    wall, start and the goal) under ``world_params``' action model; None when not kept."""
    model = action_model(maze, world_params)
    for entry in _table():
        if entry["content_hash"] == maze.content_hash and all(
            entry[k] == v for k, v in model.items()
        ):
            return list(entry["fewest"])
    return None


def fewest_lengths(maze: Any, world_params: Any) -> list[int | None]:
    """The fewest actions from each start of ``maze`` to its goal (None for a start whose
    lattice does not reach it): kept, or searched (:func:`~gtsom_nav.analysis.routes.
    maze_fewest_actions`, numpy)."""
    kept = tabled_fewest(maze, world_params)
    if kept is not None:
        return kept
    from gtsom_nav.analysis.routes import maze_fewest_actions  # numpy: only when searched

    return [r.length for r in maze_fewest_actions(maze, world_params)]


def route_ratio(steps: int, fewest: int | None) -> float | None:
    """A route's length as a multiple of the fewest actions (1.0: a shortest route); None where
    the fewest is unknown."""
    if fewest is None or fewest <= 0:
        return None
    return steps / fewest


def _median(values: list[float]) -> float | None:
    return float(statistics.median(values)) if values else None


def summarize_routes(
    evaluations: Sequence[dict[str, Any]],
    fewest: Sequence[int | None],
    *,
    episodes: Sequence[dict[str, Any]] | None = None,
    window: int = ROUTE_WINDOW,
) -> dict[str, Any]:
    """The learnt route's length as a multiple of the fewest actions, from episodes.csv and
    evaluation.csv rows (typed, each with ``start_index``, ``steps`` and ``outcome``) and the
    fewest actions from each start (:func:`fewest_lengths`):

    - ``fewest_actions``: the fewest actions from each start, in order;
    - ``route_ratio_last_<window>``, given ``episodes``: the median, over the last ``window``
      learning episodes that reached the goal, of steps / fewest actions from that episode's
      start (None without one);
    - ``greedy_route_ratio_final``: the same median over the final greedy evaluation's episodes
      that reached the goal (None without evaluations or without a goal in the final one).
    """

    def ratios(rows: Sequence[dict[str, Any]]) -> list[float]:
        out = []
        for r in rows:
            f = fewest[r["start_index"]] if 0 <= r["start_index"] < len(fewest) else None
            q = route_ratio(r["steps"], f)
            if q is not None and math.isfinite(q):
                out.append(q)
        return out

    final_eval = evaluations[-1]["after_episode"] if evaluations else None
    final = [r for r in evaluations if r["after_episode"] == final_eval and r["outcome"] == "goal"]
    out: dict[str, Any] = {
        "fewest_actions": list(fewest),
        "greedy_route_ratio_final": _median(ratios(final)),
    }
    if episodes is not None:
        goals = [r for r in episodes if r["outcome"] == "goal"][-window:]
        out[f"route_ratio_last_{window}"] = _median(ratios(goals))
    return out
