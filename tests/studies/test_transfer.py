"""Agent.set_maze from Python and the change-and-transfer studies (experiments/transfer.py):
refusals that change nothing, the moved and closed crosses, hand-computed windows, and rows
that are the same for the same seed, in a process pool or not."""

from __future__ import annotations

import pytest

import gtsom_nav
from gtsom_nav import Config, Maze
from gtsom_nav.experiments.run import agent_params
from studies import outcomes, transfer


def small() -> Config:
    return Config.preset("default").set("world.max_steps", 120)


def test_set_maze_refuses_a_maze_the_robot_does_not_fit_and_changes_nothing():
    config = small().set("world.robot_radius", 0.3)
    agent = gtsom_nav.Agent(Maze.builtin("cross"), agent_params(config))
    agent.run(2)
    before = agent.to_bytes()
    narrow = Maze.from_ascii("#######\n#S...G#\n#######\n", 0.5)  # 0.5 m corridor
    with pytest.raises(ValueError, match="radius"):
        agent.set_maze(narrow)
    assert agent.to_bytes() == before
    assert agent.maze.name == "cross"
    agent.begin_episode()
    with pytest.raises(RuntimeError, match="between episodes"):
        agent.set_maze(Maze.builtin("t_maze"))


def test_set_maze_to_a_new_place_keeps_the_network_and_drops_states():
    agent = gtsom_nav.Agent(Maze.builtin("cross"), agent_params(small()))
    agent.run(3)
    units = agent.gtsom.n_units
    assert agent.state_space.n_states > 0
    agent.set_maze(Maze.builtin("corridor"), new_place=True)
    assert agent.maze.name == "corridor"
    assert agent.state_space.n_states == 0 and agent.gtsom.n_units == units
    record = agent.run_episode()
    assert record.n_states > 0
    # A checkpoint after the move is of the new maze.
    data = agent.to_bytes()
    with pytest.raises(RuntimeError, match="maze"):
        gtsom_nav.Agent.from_bytes(Maze.builtin("cross"), agent.params, data)
    assert (
        gtsom_nav.Agent.from_bytes(Maze.builtin("corridor"), agent.params, data).to_bytes() == data
    )


def test_the_moved_goal_and_the_closed_door_are_the_cross_changed():
    cross = Maze.builtin("cross")
    moved, closed = transfer.cross_goal_west(), transfer.cross_south_closed()
    assert [(w.a, w.b) for w in moved.walls] == [(w.a, w.b) for w in cross.walls]
    assert moved.name == "cross" and moved.content_hash != cross.content_hash
    assert (moved.goal.x, moved.goal.y) == (-cross.goal.y, 0.0)
    assert len(closed.walls) == len(cross.walls) + 1
    # No start in the closed (south) arm, none in the goal.
    assert all(not transfer._in_south_arm(s.x, s.y) for s in closed.starts)
    assert all(abs(s.x - moved.goal.x) + abs(s.y - moved.goal.y) > 1.0 for s in moved.starts)


def test_episodes_to_rate_by_hand():
    g, c = "goal", "collision"
    assert transfer.episodes_to_rate([c, g, g, g, c], window=4, rate=0.75) == 4
    assert transfer.episodes_to_rate([c, g, c, g, g], window=4, rate=0.75) == 5
    assert transfer.episodes_to_rate([g, g, g], window=4, rate=0.75) is None  # never a window
    assert transfer.episodes_to_rate([c] * 30) is None


def test_outcome_names_and_first_goal_by_hand():
    agent = gtsom_nav.Agent(Maze.builtin("cross"), agent_params(small()))
    records = agent.run(3)
    names = outcomes.outcome_names(records)
    assert names == [str(r.outcome).split(".")[-1] for r in records]
    assert set(names) <= {"goal", "collision", "timeout"}
    assert outcomes.first_goal(["collision", "timeout", "goal", "goal"]) == 3
    assert outcomes.first_goal(["collision"] * 4) is None


def test_a_study_row_is_the_same_for_the_same_seed_in_a_pool_or_not():
    config = small()
    direct = transfer.goal_moved(config, 4, train=4, after=6)
    assert set(direct) == {
        "seed", "trained_first_goal", "trained_to_80", "trained_collisions_50",
        "fresh_first_goal", "fresh_to_80", "fresh_collisions_50",
    }  # fmt: skip
    assert direct == transfer.goal_moved(config, 4, train=4, after=6)
    pooled = transfer.run_study("goal_moved", config, [4, 5], workers=2, train=4, after=6)
    assert pooled[0] == direct and pooled[1]["seed"] == 5
    with pytest.raises(ValueError, match="unknown study"):
        transfer.run_study("nope", config, [1])


def test_the_goal_moved_study_can_meet_the_moved_cross_as_a_new_place():
    config = small().set("state_space.unit_prior", True)
    row = transfer.goal_moved(config, 3, train=5, after=6, new_place=True)
    # By hand: the same trained agent, moved with new_place, its first 6 episodes after.
    agent = gtsom_nav.Agent(Maze.builtin("cross"), agent_params(config.copy().set("run.seed", 3)))
    agent.run(5)
    units = agent.gtsom.n_units
    agent.set_maze(transfer.cross_goal_west(), new_place=True)
    assert agent.state_space.n_states == 0 and agent.gtsom.n_units == units
    names = outcomes.outcome_names(agent.run(6))
    assert row["trained_first_goal"] == outcomes.first_goal(names)
    assert row["trained_collisions_50"] == names.count("collision")
    # The fresh agent does not depend on how the trained one met the change.
    same = transfer.goal_moved(config, 3, train=5, after=6)
    fresh = [k for k in row if k.startswith("fresh_")]
    assert [row[k] for k in fresh] == [same[k] for k in fresh]


def test_the_door_and_new_maze_studies_report_what_they_measure():
    config = small()
    door = transfer.door_closed(config, 2, train=6, after=4)
    assert (
        door["units_only_south"] >= 0
        and door["states_south_before"] >= door["states_south_after"] >= 0
    )
    new = transfer.new_maze(config, 2, maze="corridor", train=4, after=5)
    assert 0 <= new["trained_collisions_20"] <= 5 and 0 <= new["fresh_collisions_20"] <= 5


def test_with_forget_after_the_closed_arms_states_go_and_the_learner_follows():
    # 40 episodes on the cross, then the south arm walled off: with forget_after the states
    # anchored in the arm go once the robot has taken that many steps elsewhere; without it
    # they stay (states go only with their unit).
    kept = transfer.door_closed(small(), 5, train=40, after=30)
    assert kept["states_south_before"] > 0
    assert kept["states_south_after"] == kept["states_south_before"]
    assert kept["states_south_gone_by"] is None
    config = small().set("state_space.forget_after", 300)
    door = transfer.door_closed(config, 5, train=40, after=30)
    assert door["states_south_before"] > 0 and door["states_south_after"] == 0
    assert 1 <= door["states_south_gone_by"] <= 30
    # Every state the learner holds is a live state of the space, and the reverse.
    agent = gtsom_nav.Agent(Maze.builtin("cross"), agent_params(config))
    agent.run(25)
    ids = {s.id for s in agent.state_space.states()}
    assert ids == set(agent.learner.q_table()[0].tolist())
