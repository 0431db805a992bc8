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
    "learning_route_ratio",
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


def _ratios(rows: Sequence[dict[str, Any]], key: str, fewest: Sequence[int | None]) -> list[float]:
    """steps / fewest actions from each row's start (``row[key]``), for the rows whose start
    and its fewest actions are known."""
    out = []
    for r in rows:
        start = r.get(key)
        f = fewest[start] if start is not None and 0 <= start < len(fewest) else None
        q = route_ratio(r["steps"], f)
        if q is not None and math.isfinite(q):
            out.append(q)
    return out


def learning_route_ratio(
    episodes: Sequence[dict[str, Any]],
    fewest: Sequence[int | None],
    *,
    window: int = ROUTE_WINDOW,
) -> tuple[float | None, int]:
    """The learnt route of the learning episodes: the median, over the last ``window`` of
    ``episodes`` (typed episodes.csv rows, :func:`gtsom_nav.io.run_folder.read_episodes`) that
    reached the goal, of steps / ``fewest[start]`` (the fewest actions from the start that
    episode began at), and how many episodes it is the median of.

    An episode among those whose start is not known (None: a live robot's, or a file written
    before episodes.csv had the column) or whose start's fewest actions are None (the lattice
    search does not reach the goal from it) has no ratio and is left out of the median and of
    the count; ``(None, 0)`` when none is left (no episode reached the goal, an old file).
    The window is of successes, counted before the unknown ones are left out: it stays the
    last ``window`` successes of the run. By hand: steps 20, 30, 15 from starts 0, 1, 0 with
    fewest [10, 15] are ratios 2, 2, 1.5, median 2.0 over 3.
    """
    goals = [r for r in episodes if r["outcome"] == "goal"][-window:] if window > 0 else []
    ratios = _ratios(goals, "start", fewest)
    return _median(ratios), len(ratios)


def summarize_routes(
    evaluations: Sequence[dict[str, Any]] | None,
    fewest: Sequence[int | None],
    *,
    episodes: Sequence[dict[str, Any]] | None = None,
    window: int = ROUTE_WINDOW,
) -> dict[str, Any]:
    """The learnt route's length as a multiple of the fewest actions, from episodes.csv and
    evaluation.csv rows (typed: evaluation rows with ``start_index``, episode rows with
    ``start``, both with ``steps`` and ``outcome``) and the fewest actions from each start
    (:func:`fewest_lengths`):

    - ``fewest_actions``: the fewest actions from each start, in order;
    - ``route_ratio_last_<window>`` and ``route_ratio_last_<window>_n``, given ``episodes``:
      :func:`learning_route_ratio`, the median over the last ``window`` learning episodes that
      reached the goal of steps / fewest actions from that episode's start (None without one),
      and how many episodes it is over;
    - ``greedy_route_ratio_final``, unless ``evaluations`` is None (a run without greedy
      evaluations): the same median over the final greedy evaluation's episodes that reached
      the goal (None without evaluation rows or without a goal in the final one).
    """
    out: dict[str, Any] = {"fewest_actions": list(fewest)}
    if evaluations is not None:
        final_eval = evaluations[-1]["after_episode"] if evaluations else None
        final = [
            r for r in evaluations if r["after_episode"] == final_eval and r["outcome"] == "goal"
        ]
        out["greedy_route_ratio_final"] = _median(_ratios(final, "start_index", fewest))
    if episodes is not None:
        ratio, n = learning_route_ratio(episodes, fewest, window=window)
        out[f"route_ratio_last_{window}"] = ratio
        out[f"route_ratio_last_{window}_n"] = n
    return out
