"""Frontier optimism (``state_space.frontier_optimism``) and inheritance from the winner's own
states first (``inherit_scope = "same_unit_first"``) from Python: config keys, the state
space's frontier flag, the learner's shifted copy, and an Agent with both: seeded,
checkpointed bit for bit, and acting otherwise than the default. By hand in C++:
test_state_space.cpp, test_q_learner.cpp (docs/design.md §4.4)."""

from __future__ import annotations

import pytest

import gtsom_nav as gn
from conftest import small_config
from gtsom_nav.config import Config, ConfigError
from gtsom_nav.experiments.run import agent_params, config_fingerprint
from gtsom_nav.io.mazes import load_maze

FRONTIER = ["state_space.frontier_optimism=true", "state_space.inherit_scope=same_unit_first"]


def test_config_keys_round_trip_and_change_the_fingerprint():
    assert Config().state_space.frontier_optimism is False  # off in the default preset
    cfg = Config().apply(FRONTIER)
    assert Config.from_toml(cfg.to_toml()) == cfg
    params = agent_params(cfg).state_space
    assert params.frontier_optimism is True
    assert params.inherit_scope == gn.InheritScope.same_unit_first
    assert config_fingerprint(cfg) != config_fingerprint(Config())
    with pytest.raises(ConfigError, match=r"state_space\.inherit_scope"):
        Config().override("state_space.inherit_scope=same_place")
    with pytest.raises(ConfigError, match=r"state_space\.frontier_optimism"):
        Config().override("state_space.frontier_optimism=3")


def test_the_state_space_marks_new_states_where_no_state_was():
    params = gn.StateSpaceParams(inherit_values=True, inherit_radius=0.6, frontier_optimism=True)
    space = gn.make_state_space(params)
    first = space.identify(1, gn.Pose2D(0.0, 0.0, 0.0))
    assert first.is_new and first.frontier
    known = space.identify(2, gn.Pose2D(0.3, 0.0, 0.0))  # unit 1's state is 0.3 m away
    assert known.is_new and not known.frontier and known.inherit_from == first.state
    ahead = space.identify(1, gn.Pose2D(0.85, 0.0, 0.0))  # 0.55 m from the nearest
    assert ahead.is_new and ahead.frontier and ahead.inherit_from == known.state
    assert "frontier=True" in repr(ahead)
    assert ahead == gn.StateObservation(ahead.state, True, known.state, frontier=True)
    assert ahead != gn.StateObservation(ahead.state, True, known.state)


def test_a_shifted_copy_puts_the_best_action_at_the_initial_value():
    q = gn.QLearner(gn.QLearnerParams(initial_value=0.5), seed=1)
    q.add_state(2)
    q.set_q_values(2, [-12.0, -30.0, -2.0])
    q.add_state(5, 2, shifted=True)
    assert q.q_values(5).tolist() == [-9.5, -27.5, 0.5]
    q.add_state(6, 2)
    assert q.q_values(6).tolist() == [-12.0, -30.0, -2.0]


def test_an_agent_with_both_is_seeded_checkpointed_and_differs_from_the_default():
    maze = load_maze("t_maze")
    params = agent_params(small_config(12, "run.seed=5", *FRONTIER))
    a, twin = gn.Agent(maze, params), gn.Agent(maze, params)
    ra = [r.to_dict() for r in a.run(6)]
    assert ra == [r.to_dict() for r in twin.run(6)]
    b = gn.Agent.from_bytes(maze, params, a.to_bytes("t"), "t")
    assert [r.to_dict() for r in a.run(6)] == [r.to_dict() for r in b.run(6)]
    assert a.to_bytes() == b.to_bytes()
    plain = gn.Agent(maze, agent_params(small_config(12, "run.seed=5")))
    assert [r.to_dict() for r in plain.run(6)] != ra
