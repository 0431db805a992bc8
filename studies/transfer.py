"""Change and transfer: a trained agent in a changed world, next to a fresh agent of the same
seed in that world.

Each study is one function of a config and a seed, returning a plain dict (a row), so that
:func:`run_study` can spread seeds over processes and every seed is reported:

- :func:`goal_moved`: ``train`` episodes on the cross, then the goal moves from the north
  arm's end to the west one's (:func:`cross_goal_west`, the same walls) and the agent goes on
  (``Agent.set_maze``: the same place, or with ``new_place`` a new one that keeps only the
  network and its unit priors); a fresh agent learns the moved cross from scratch.
  Measured after the move: the first goal, the first episode that ends a 20-episode window
  with >= 80% goals, and the collisions in the first 50 episodes.
- :func:`new_maze`: ``train`` episodes on the cross, then another maze as a new place
  (``Agent.set_maze(maze, new_place=True)``: the map and the states go, the network stays);
  a fresh agent learns that maze. Measured: collisions in the first 20 episodes, first goal.
- :func:`door_closed`: ``train`` episodes on the cross, then its south arm is walled off at
  the junction (:func:`cross_south_closed`; the south start moves to the east arm). Measured:
  when the units that won only in the closed arm are gone, the states anchored there that
  remain and when the last of them went (with ``state_space.forget_after``), and success
  before and after.
- :func:`long_run`: the groups of the network over a long run on the cross.
- ``twin_junctions``: the temporal-memory study (item 6), :mod:`studies.memory`.

Seeds: the held-out 1000-1019 in the report (docs/results.md), never the tuning seeds.
Everything is seeded: the same config and seed give the same row, bit for bit.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

from gtsom_nav._core import Agent, Goal, Maze, Pose2D, Segment
from gtsom_nav.config import Config
from gtsom_nav.experiments.backends import available_cpus, process_pool_map
from gtsom_nav.experiments.run import agent_params
from gtsom_nav.io.mazes import load_maze
from studies.memory import twin_junctions
from studies.outcomes import first_goal, outcome_names

__all__ = [
    "STUDIES",
    "cross_goal_west",
    "cross_south_closed",
    "door_closed",
    "episodes_to_rate",
    "goal_moved",
    "long_run",
    "new_maze",
    "run_study",
]

#: The window and rate of "reaches 80% success": the first episode that ends a window of this
#: many episodes with at least this share of goals.
RATE_WINDOW = 20
RATE = 0.8


def cross_goal_west() -> Maze:
    """The cross with its goal moved from the north arm's end to the west arm's, and the west
    start to the north arm's end, facing the centre: the same walls and name, another goal."""
    c = Maze.builtin("cross")
    d = c.goal.y
    starts = [Pose2D(d, 0.0, math.pi), Pose2D(0.0, d, -math.pi / 2), Pose2D(0.0, -d, math.pi / 2)]
    return Maze(list(c.walls), starts, Goal(-d, 0.0, c.goal.radius), "cross")


def cross_south_closed() -> Maze:
    """The cross with a wall across its south arm at the junction (a door closed: the arm is
    out of reach); the start that was at the south arm's end moves into the east arm, 1.5 m
    from the centre, facing it."""
    c = Maze.builtin("cross")
    h = 0.5  # the cross's half corridor width, metres (Maze.cross's default)
    door = Segment((-h, -h), (h, -h))
    starts = [c.starts[0], c.starts[1], Pose2D(1.5, 0.0, math.pi)]
    return Maze([*c.walls, door], starts, c.goal, "cross_south_closed")


def _agent(config: Config, maze: Maze, seed: int) -> Agent:
    return Agent(maze, agent_params(config.copy().set("run.seed", seed)))


def episodes_to_rate(
    outcomes: Sequence[str], window: int = RATE_WINDOW, rate: float = RATE
) -> int | None:
    """The first episode (1-based) that ends a ``window``-episode window with at least
    ``rate`` goals, or None."""
    need = math.ceil(rate * window - 1e-9)
    goals = 0
    for i, o in enumerate(outcomes):
        goals += o == "goal"
        if i >= window:
            goals -= outcomes[i - window] == "goal"
        if i + 1 >= window and goals >= need:
            return i + 1
    return None


def goal_moved(
    config: Config, seed: int, train: int = 150, after: int = 150, new_place: bool = False
) -> dict[str, Any]:
    """One seed of the goal-moved study (module docstring). new_place: the trained agent meets
    the moved cross as a new place (``set_maze(moved, new_place=True)``: its map and states go,
    its network stays, and with ``state_space.unit_prior`` what each unit learnt of the actions
    starts its new states) instead of going on in the same place."""
    moved = cross_goal_west()
    trained = _agent(config, Maze.builtin("cross"), seed)
    trained.run(train)
    trained.set_maze(moved, new_place=new_place)
    fresh = _agent(config, moved, seed)
    row: dict[str, Any] = {"seed": seed}
    for name, agent in (("trained", trained), ("fresh", fresh)):
        o = outcome_names(agent.run(after))
        row[f"{name}_first_goal"] = first_goal(o)
        row[f"{name}_to_80"] = episodes_to_rate(o)
        row[f"{name}_collisions_50"] = o[:50].count("collision")
    return row


def new_maze(
    config: Config, seed: int, maze: str = "t_maze", train: int = 150, after: int = 100
) -> dict[str, Any]:
    """One seed of the new-maze study (module docstring)."""
    target = load_maze(maze)
    trained = _agent(config, Maze.builtin("cross"), seed)
    trained.run(train)
    trained.set_maze(target, new_place=True)
    fresh = _agent(config, target, seed)
    row: dict[str, Any] = {"seed": seed, "maze": maze}
    for name, agent in (("trained", trained), ("fresh", fresh)):
        o = outcome_names(agent.run(after))
        row[f"{name}_collisions_20"] = o[:20].count("collision")
        row[f"{name}_first_goal"] = first_goal(o)
        row[f"{name}_success_last_50"] = o[-50:].count("goal") / len(o[-50:])
    return row


def _in_south_arm(x: float, y: float) -> bool:
    return y < -0.5 and abs(x) <= 0.5


def _states_in_south_arm(agent: Agent) -> int:
    return sum(_in_south_arm(s.anchor.x, s.anchor.y) for s in agent.state_space.states())


def door_closed(config: Config, seed: int, train: int = 150, after: int = 300) -> dict[str, Any]:
    """One seed of the door study (module docstring): which units won only in the south arm
    over the training (the recorded trace), and the episode after the door closed by which
    each of them was removed."""
    agent = _agent(config, Maze.builtin("cross"), seed)
    agent.recording = True
    agent.run(train)
    t = agent.trace()
    south: set[int] = set()
    elsewhere: set[int] = set()
    for w, x, y in zip(t["winner"].tolist(), t["true_x"].tolist(), t["true_y"].tolist()):
        (south if _in_south_arm(x, y) else elsewhere).add(int(w))
    alive = set(agent.gtsom.ids.tolist())
    only_south = (south - elsewhere) & alive
    states_south = _states_in_south_arm(agent)
    agent.recording = False
    agent.clear_trace()
    before = outcome_names(agent.history[-50:])
    agent.set_maze(cross_south_closed())
    gone_by: int | None = 0 if not only_south else None
    states_gone_by: int | None = 0 if not states_south else None
    after_outcomes: list[str] = []
    for e in range(after):
        after_outcomes += outcome_names([agent.run_episode()])
        if gone_by is None and not only_south & set(agent.gtsom.ids.tolist()):
            gone_by = e + 1
        if states_gone_by is None and not _states_in_south_arm(agent):
            states_gone_by = e + 1
    return {
        "seed": seed,
        "units_only_south": len(only_south),
        "units_only_south_gone_by": gone_by,
        "states_south_before": states_south,
        "states_south_after": _states_in_south_arm(agent),
        "states_south_gone_by": states_gone_by,
        "success_last_50_before": before.count("goal") / len(before),
        "success_last_50_after": after_outcomes[-50:].count("goal") / 50,
        "to_80_after": episodes_to_rate(after_outcomes),
    }


def long_run(config: Config, seed: int, episodes: int = 1500) -> dict[str, Any]:
    """The groups, units and states of the network at episodes 150, 500, 1500 and ``episodes``
    (those within the run) on the cross, the first goal, and the success over episodes 101-150
    and the last 50."""
    agent = _agent(config, Maze.builtin("cross"), seed)
    records = agent.run(episodes)
    row: dict[str, Any] = {"seed": seed}
    for e in sorted({150, 500, 1500, episodes}):
        if e <= episodes:
            row[f"groups_{e}"] = records[e - 1].n_groups
            row[f"units_{e}"] = records[e - 1].n_units
            row[f"states_{e}"] = records[e - 1].n_states
    o = outcome_names(records)
    row["first_goal"] = first_goal(o)
    row["success_101_150"] = o[100:150].count("goal") / 50
    row["success_last_50"] = o[-50:].count("goal") / 50
    return row


#: The studies by name.
STUDIES: dict[str, Callable[..., dict[str, Any]]] = {
    "goal_moved": goal_moved,
    "new_maze": new_maze,
    "door_closed": door_closed,
    "long_run": long_run,
    "twin_junctions": twin_junctions,
}


def _one(task: tuple[str, str, int, dict[str, Any]]) -> dict[str, Any]:
    name, toml, seed, kw = task
    return STUDIES[name](Config.from_toml(toml), seed, **kw)


def run_study(
    name: str,
    config: Config,
    seeds: Sequence[int],
    workers: int | None = None,
    **kw: Any,
) -> list[dict[str, Any]]:
    """``STUDIES[name]`` for every seed, over ``workers`` processes (default: the cores);
    rows in seed order."""
    if name not in STUDIES:
        raise ValueError(f"unknown study {name!r}; known: {', '.join(STUDIES)}")
    toml = config.to_toml(comments=False)
    tasks = [(name, toml, s, kw) for s in seeds]
    rows: list[dict[str, Any] | None] = [None] * len(tasks)
    for i, row in process_pool_map(_one, tasks, workers=workers or available_cpus()):
        rows[i] = row
    return [r for r in rows if r is not None]
