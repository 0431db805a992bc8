"""Dyna-Q planning (``q_learning.planning_steps``) from Python: the parameter (validation,
config key, fingerprint), the learner's model, and an Agent that plans: seeded, checkpointed
bit for bit, and acting otherwise than one that does not. The update itself is tested by hand
in C++ (test_q_planning.cpp)."""

from __future__ import annotations

import pickle

import pytest

import gtsom_nav as gn
from conftest import small_config
from gtsom_nav import _core
from gtsom_nav.config import Config, ConfigError
from gtsom_nav.experiments.run import agent_params, config_fingerprint
from gtsom_nav.io.mazes import load_maze


@pytest.mark.parametrize("bad", [-1, 100_001])
def test_planning_steps_out_of_range_is_refused_naming_the_field(bad):
    message = r"QLearnerParams\.planning_steps must be in \[0, 100000\]"
    with pytest.raises(ValueError, match=message):
        _core.QLearnerParams(planning_steps=bad)
    with pytest.raises(ConfigError, match=r"q_learning\.planning_steps"):
        Config().set("q_learning.planning_steps", bad)
    with pytest.raises(ConfigError, match=r"q_learning\.planning_steps"):
        Config().override("q_learning.planning_steps=2.5")


@pytest.mark.parametrize("bad", [-0.5, float("nan"), 1e101])
def test_a_bad_planning_bonus_is_refused_naming_the_field(bad):
    with pytest.raises(
        ValueError, match=r"QLearnerParams\.planning_bonus must be in \[0, 1e\+100\]"
    ):
        _core.QLearnerParams(planning_bonus=bad)
    with pytest.raises(ConfigError, match=r"q_learning\.planning_bonus"):
        Config().set("q_learning.planning_bonus", bad)


def test_config_key_round_trips_and_changes_the_fingerprint():
    assert Config().q_learning.planning_steps == 0  # off in the default preset
    assert Config().q_learning.planning_bonus == 0.0
    cfg = Config().apply(["q_learning.planning_steps=10", "q_learning.planning_bonus=0.1"])
    assert Config.from_toml(cfg.to_toml()) == cfg
    assert agent_params(cfg).q_learning.planning_steps == 10
    assert agent_params(cfg).q_learning.planning_bonus == 0.1
    assert config_fingerprint(cfg) != config_fingerprint(Config())


def test_learner_exposes_its_model_and_pickles_it():
    q = gn.QLearner(
        _core.QLearnerParams(learning_rate=0.5, discount=0.9, epsilon=0.0, planning_steps=1),
        seed=1,
    )
    q.add_state(0)
    q.set_q_values(0, [0.0, 0.0, 1.0])
    q.act(0)
    q.observe_reward(10.0)
    q.end_episode(True)
    # Real update 1 -> 5.5, one planning update of the same decision 5.5 -> 7.75.
    assert q.q_values(0)[2] == pytest.approx(7.75)
    assert q.model(0, 2) == (10.0, 0.0, -1)
    assert q.model(0, 0) is None
    assert (q.n_modelled, q.n_planning_updates, q.n_updates) == (1, 1, 1)
    copy = pickle.loads(pickle.dumps(q))
    assert copy.model(0, 2) == (10.0, 0.0, -1)
    assert copy.n_planning_updates == 1
    with pytest.raises(IndexError, match="action 3"):
        q.model(0, 3)
    with pytest.raises(IndexError, match="no state 9"):
        q.model(9, 0)


def test_a_planning_agent_is_seeded_checkpointed_and_differs_from_one_that_does_not():
    maze = load_maze("cross")
    params = agent_params(small_config(10, "run.seed=4", "q_learning.planning_steps=10"))
    a, twin = gn.Agent(maze, params), gn.Agent(maze, params)
    ra = [r.to_dict() for r in a.run(5)]
    assert ra == [r.to_dict() for r in twin.run(5)]
    assert 0 < a.learner.n_planning_updates <= 10 * a.learner.n_updates
    b = gn.Agent.from_bytes(maze, params, a.to_bytes("t"), "t")
    assert b.learner.n_modelled == a.learner.n_modelled > 0
    assert [r.to_dict() for r in a.run(5)] == [r.to_dict() for r in b.run(5)]
    assert a.to_bytes() == b.to_bytes()
    plain = gn.Agent(maze, agent_params(small_config(10, "run.seed=4")))
    assert [r.to_dict() for r in plain.run(5)] != ra
    assert plain.learner.n_modelled == 0
