"""Q(lambda), the count bonus and the frontier bonus from Python: parameters (validation,
kwargs, pickling, config keys and aliases), the learner's traces and counts, and the Agent's
learning-only bonus (docs/learning.md). The numbers themselves are tested in C++
(test_q_lambda.cpp, test_exploration.cpp)."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import gtsom_nav as gn
from gtsom_nav import _core
from gtsom_nav.config import Config, ConfigError
from gtsom_nav.experiments.run import agent_params, config_fingerprint


@pytest.mark.parametrize("bad", [-0.1, 1.5, math.nan])
def test_lambda_out_of_range_is_refused_naming_the_field(bad):
    with pytest.raises(ValueError, match=r"QLearnerParams\.trace_decay must be in"):
        _core.QLearnerParams(trace_decay=bad)
    with pytest.raises(ConfigError, match=r"q_learning\.lambda") as e:
        Config().set("q_learning.lambda", bad)
    assert e.value.key == "q_learning.lambda (trace_decay)"


@pytest.mark.parametrize("bad", [-1.0, math.nan, math.inf])
def test_bad_bonuses_are_refused_naming_the_field(bad):
    with pytest.raises(ValueError, match=r"QLearnerParams\.count_bonus must be in \[0, 1e\+100\]"):
        _core.QLearnerParams(count_bonus=bad)
    with pytest.raises(ValueError, match=r"ExplorationParams\.frontier_bonus must be finite"):
        _core.ExplorationParams(frontier_bonus=bad)
    with pytest.raises(ConfigError, match=r"exploration\.frontier_bonus"):
        Config().override(f"exploration.frontier_bonus={bad}")
    with pytest.raises(ValueError, match=r"ExplorationParams\.frontier_radius must be in"):
        _core.ExplorationParams(frontier_radius=0.0)


def test_new_params_default_off_and_round_trip():
    q = _core.QLearnerParams()
    assert (q.trace_decay, q.count_bonus) == (0.0, 0.0)
    e = _core.ExplorationParams()
    assert e.frontier_bonus == 0.0
    assert e.frontier_radius == 1.5
    q2 = _core.QLearnerParams(trace_decay=0.9, count_bonus=0.5)
    e2 = _core.ExplorationParams(frontier_bonus=2.0, frontier_radius=1.0)
    for p in (q2, e2):
        assert pickle.loads(pickle.dumps(p)) == p
        assert p.copy() == p
    assert q2 != q
    assert "trace_decay=0.9" in repr(q2)
    assert "frontier_bonus=2.0" in repr(e2)
    assert _core.AgentParams().exploration == e


def test_config_keys_alias_and_fingerprint():
    cfg = Config().apply(
        ["q_learning.lambda=0.9", "q_learning.count_bonus=0.5", "exploration.frontier_bonus=2"]
    )
    assert cfg.get("q_learning.trace_decay") == 0.9
    assert cfg.get("q_learning.lambda") == 0.9
    assert cfg.q_learning.count_bonus == 0.5
    assert cfg.exploration.frontier_bonus == 2.0
    text = cfg.to_toml()
    assert "[exploration]" in text
    assert "trace_decay = 0.9" in text
    assert Config.from_toml(text) == cfg
    params = agent_params(cfg)
    assert params.q_learning.trace_decay == 0.9
    assert params.exploration.frontier_bonus == 2.0
    # Each new key changes the fingerprint (checkpoints are never resumed under another).
    base = config_fingerprint(Config())
    for override in (
        "q_learning.lambda=0.5",
        "q_learning.count_bonus=1",
        "exploration.frontier_bonus=1",
    ):
        assert config_fingerprint(Config().override(override)) != base
    # Defaults: traces and the count bonus off in the default preset; the frontier bonus on
    # there (one of the default's three extensions), off in the paper's reading.
    assert Config().q_learning.trace_decay == 0.0
    assert Config().q_learning.count_bonus == 0.0
    assert Config().exploration.frontier_bonus == 30.0
    assert Config.preset("paper").exploration.frontier_bonus == 0.0


def test_learner_exposes_traces_and_counts():
    q = gn.QLearner(
        _core.QLearnerParams(learning_rate=0.5, discount=0.9, epsilon=0.0, trace_decay=0.5), seed=1
    )
    for s in (0, 1):
        q.add_state(s)
        q.set_q_values(s, [0.0, 0.0, 1.0])
    q.act(0)
    q.observe_reward(-1.0)
    q.act(1)
    # Q(0, 2) = 1 + 0.5 * (-1 + 0.9 - 1) = 0.45, trace 0.9 * 0.5 = 0.45 (test_q_lambda.cpp).
    assert q.q_values(0)[2] == pytest.approx(0.45)
    np.testing.assert_allclose(q.traces(0), [0.0, 0.0, 0.45])
    assert q.update_counts(0).tolist() == [0, 0, 1]
    assert q.n_active_traces == 1
    assert gn.QLearner.TRACE_CUTOFF == 1e-6
    copy = pickle.loads(pickle.dumps(q))  # traces and counts travel with the learner
    np.testing.assert_array_equal(copy.traces(0), q.traces(0))
    assert copy.update_counts(0).tolist() == [0, 0, 1]
    q.end_episode(True)
    assert q.n_active_traces == 0
    with pytest.raises(IndexError):
        q.traces(7)


def test_frontier_bonus_is_learning_only():
    cfg = Config().apply(
        ["mapper.mode=ground_truth", "exploration.frontier_bonus=2", "world.max_steps=150"]
    )
    agent = gn.Agent(gn.Maze.builtin("cross"), agent_params(cfg))
    agent.recording = True
    record = agent.run_episode()
    trace = agent.trace()
    steps = trace["action"] >= 0
    assert trace["exploration_bonus"][steps].sum() > 0.0
    assert record.total_reward == trace["reward"][steps].sum()  # the task's reward alone
    grid = agent.mapper.count_cells(0.0, 0.0, 1.0)
    assert 0 <= grid.unknown <= grid.total
