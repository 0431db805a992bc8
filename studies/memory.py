"""Temporal memory: a maze where the recent past tells apart two places that the current
readings cannot, with the pose estimate kept out of the state or in it.

The maze is ``twin_junctions`` (packaged, 1 m cells): a corridor east from the start passes
junction J1, an opening on the right into a dead end (the correct action: forward); 5 m on,
the corridor turns left (north), and 2 m after the turn junction J2 has the same opening on
the right, now into the goal's branch (the correct action: turn right). With the range
sensors cut to :data:`TWIN_RANGE` m the readings at the two junctions' centres are the same to
1e-7 m (a test), so only the recent past (the turn four steps before J2) tells them apart: the
temporal memory's y(t) (eq. 1) still carries it.

Conditions (:data:`CONDITIONS`, overrides on the ``working`` preset, whose states are per
unit: under the default's sharing within a group, R = 1 km would make one state per group): the
network with or without its temporal memory (``gtsom.temporal_memory``), and states that keep
the pose (a state per unit and place) or one state per unit whatever the pose
(``state_space.anchor = "position"`` with R = 1 km: "at equal pose estimates"). With the pose
in the state the fixed-goal task is Markov without memory; without it, J1 and J2 share a state
unless the network gives them different units.

Measured per seed (:func:`twin_junctions`): first goal, success over the last 50 episodes, the
share of the units that won at J1 or J2 that won at both (0: told apart; None until the robot
has been at both), and how often it took the correct action at each junction over the last 50
episodes.
"""

from __future__ import annotations

import math
from typing import Any

from gtsom_nav._core import Agent
from gtsom_nav.config import Config
from gtsom_nav.experiments.run import agent_params
from gtsom_nav.io.mazes import load_maze
from studies.outcomes import first_goal, outcome_names

__all__ = ["CONDITIONS", "J1", "J2", "PRESET", "TWIN_RANGE", "junction_visits", "twin_junctions"]

#: Range of the sensors in the memory study, metres: short enough that the two junctions of
#: ``twin_junctions`` look the same (the corner 2 m behind J2 is out of reach).
TWIN_RANGE = 1.5

#: The junctions' centres and the heading at which the robot arrives: (x m, y m, theta rad),
#: and the correct action there (Action values: 0 turn left, 1 turn right, 2 forward).
J1 = (4.5, 3.5, 0.0)
J2 = (9.5, 5.5, math.pi / 2)
RIGHT_AT_J1 = 2
RIGHT_AT_J2 = 1

#: How near a true pose must be to a junction's to count as a visit: metres, radians.
NEAR = 0.25
NEAR_HEADING = 0.4

_POSE_FREE = ["state_space.anchor=position", "state_space.radius=1000"]

#: The preset the conditions start from: states per unit (see the module docstring).
PRESET = "working"

#: The study's conditions: overrides on :data:`PRESET` (plus world.range_max).
CONDITIONS: dict[str, list[str]] = {
    "pose in the state, memory on": [],
    "pose in the state, memory off": ["gtsom.temporal_memory=false"],
    "no pose, memory on": _POSE_FREE,
    "no pose, memory off": [*_POSE_FREE, "gtsom.temporal_memory=false"],
}


def _near(x: float, y: float, theta: float, at: tuple[float, float, float]) -> bool:
    turn = math.remainder(theta - at[2], 2 * math.pi)
    return abs(x - at[0]) < NEAR and abs(y - at[1]) < NEAR and abs(turn) < NEAR_HEADING


def junction_visits(
    trace: dict[str, Any], at: tuple[float, float, float], from_episode: int = 1
) -> tuple[set[int], list[int]]:
    """The units that won at a junction (true pose within NEAR, NEAR_HEADING of ``at``) in
    episodes >= ``from_episode``, and the action taken there at each visit."""
    units: set[int] = set()
    actions: list[int] = []
    episode = trace["episode"].tolist()
    rows = zip(
        episode,
        trace["winner"].tolist(),
        trace["true_x"].tolist(),
        trace["true_y"].tolist(),
        trace["true_theta"].tolist(),
    )
    for i, (e, w, x, y, th) in enumerate(rows):
        if e < from_episode or not _near(x, y, th, at):
            continue
        units.add(int(w))
        # a row's action is the one that led to it: the next row of the episode holds the
        # action taken here (none when the episode ended here)
        if i + 1 < len(episode) and episode[i + 1] == e:
            actions.append(int(trace["action"][i + 1]))
    return units, actions


def twin_junctions(config: Config, seed: int, episodes: int = 300) -> dict[str, Any]:
    """One seed on ``twin_junctions`` with the sensors cut to TWIN_RANGE (module docstring)."""
    c = config.copy().set("run.seed", seed).set("world.range_max", TWIN_RANGE)
    agent = Agent(load_maze("twin_junctions"), agent_params(c))
    agent.recording = True
    outcomes = outcome_names(agent.run(episodes))
    trace = agent.trace()
    last = max(1, episodes - 49)
    u1, _ = junction_visits(trace, J1)
    u2, _ = junction_visits(trace, J2)
    _, late1 = junction_visits(trace, J1, last)
    _, late2 = junction_visits(trace, J2, last)
    return {
        "seed": seed,
        "first_goal": first_goal(outcomes),
        "success_last_50": outcomes[-50:].count("goal") / len(outcomes[-50:]),
        "shared_units": len(u1 & u2) / len(u1 | u2) if u1 and u2 else None,
        "right_at_j1": late1.count(RIGHT_AT_J1) / len(late1) if late1 else None,
        "right_at_j2": late2.count(RIGHT_AT_J2) / len(late2) if late2 else None,
        "states": agent.state_space.n_states,
        "units": agent.gtsom.n_units,
    }
