"""What the building runs add to the learner: the scan's prediction of a collision
(``gtsom_nav.forward_blocked``, ``QLearner.learn_outcome``, ``exploration.predict_collisions``)
and prioritized sweeping (``q_learning.planning_order = "prioritized"``). Values by hand, the
property each must keep, and the checkpoints bit for bit."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import gtsom_nav as gn
from conftest import small_config
from gtsom_nav import _core
from gtsom_nav.config import Config, ConfigError
from gtsom_nav.experiments.run import agent_params
from gtsom_nav.io.mazes import load_maze

FORWARD = 2


def one_ray(angle: float, distance: float, **kw) -> gn.RangeScan:
    return gn.RangeScan(np.array([distance]), angle_min=angle, angle_increment=0.0, **kw)


# ---- the scan's prediction ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("angle", "distance", "blocked"),
    [
        (0.0, 0.6, True),  # 0.1 m past the step's end: inside the 0.15 m disc there
        (0.0, 0.7, False),  # 0.2 m past it
        (math.atan2(0.14, 0.3), math.hypot(0.3, 0.14), True),  # beside the path, 0.14 m off
        (math.atan2(0.16, 0.3), math.hypot(0.3, 0.16), False),  # 0.16 m off
        (math.pi, 0.1, True),  # behind, touching the disc where it stands
        (math.pi, 0.2, False),
    ],
)
def test_forward_blocked_is_a_return_within_the_swept_disc(angle, distance, blocked):
    assert gn.forward_blocked(one_ray(angle, distance), 0.15, 0.5) is blocked


def test_forward_blocked_places_rays_through_the_sensor_pose_and_skips_invalid_ones():
    ahead = gn.Pose2D(0.1, 0.0, 0.0)  # 0.1 m ahead of the centre: 0.5 m there is 0.6 m
    assert gn.forward_blocked(one_ray(0.0, 0.5, sensor_pose=ahead), 0.15, 0.5)
    assert not gn.forward_blocked(one_ray(0.0, 0.5), 0.15, 0.3)
    backwards = gn.Pose2D(0.1, 0.0, math.pi)  # the ray ends 0.4 m behind the centre
    assert not gn.forward_blocked(one_ray(0.0, 0.5, sensor_pose=backwards), 0.15, 0.5)
    dead = gn.RangeScan(np.array([0.55]), valid=np.array([0], dtype=np.uint8))
    assert not gn.forward_blocked(dead, 0.15, 0.5)


@pytest.mark.parametrize("bad", [-0.1, float("nan"), float("inf")])
def test_forward_blocked_refuses_a_bad_radius_or_distance(bad):
    with pytest.raises(ValueError, match="radius must be finite and >= 0"):
        gn.forward_blocked(one_ray(0.0, 1.0), bad, 0.5)
    with pytest.raises(ValueError, match="distance must be finite and >= 0"):
        gn.forward_blocked(one_ray(0.0, 1.0), 0.15, bad)


def learner(**kw) -> gn.QLearner:
    params = dict(learning_rate=1.0, discount=0.9, epsilon=0.0)
    params.update(kw)
    q = gn.QLearner(_core.QLearnerParams(**params), seed=3)
    for s in (0, 1, 2):
        q.add_state(s)
        q.set_q_values(s, [-1.0, -1.0, 0.0])  # forward is the greedy action everywhere
    return q


def test_learn_outcome_is_a_counted_terminal_update_and_ends_the_held_decision():
    q = learner(learning_rate=0.5)
    assert q.act(0) == FORWARD
    q.observe_reward(-1.0)  # one step of the held forward taken
    q.learn_outcome(0, FORWARD, -100.0)
    # The held decision first, from state 0 itself: -1 + 0.9 * 0 = -1 (lr 0.5: 0 -> -0.5);
    # then the prediction: -0.5 + 0.5 * (-100 + 0.5) = -50.25.
    assert q.q_values(0)[FORWARD] == pytest.approx(-50.25)
    assert list(q.update_counts(0)) == [0, 0, 2] and q.n_updates == 2
    assert q.act(0) != FORWARD  # decided anew, on the new values
    with pytest.raises(IndexError, match="no state 9"):
        q.learn_outcome(9, FORWARD, -100.0)
    with pytest.raises(IndexError, match="action 3"):
        q.learn_outcome(0, 3, -100.0)
    with pytest.raises(ValueError, match="return_value must be finite"):
        q.learn_outcome(0, FORWARD, float("nan"))
    assert q.q_values(0)[FORWARD] == pytest.approx(-50.25)  # refused: nothing changed


def test_an_agent_that_predicts_collisions_never_drives_into_a_wall_its_scan_shows():
    maze = load_maze("cross")
    settings = ["run.seed=2", "exploration.predict_collisions=true", "q_learning.epsilon=0"]
    params = agent_params(small_config(20, *settings))
    agent = gn.Agent(maze, params)
    w = params.world
    blocked_steps = 0
    for _ in range(20):
        agent.begin_episode()
        while agent.in_episode:
            blocked = gn.forward_blocked(agent.world.last_step.scan, w.robot_radius, w.forward_step)
            step = agent.step()
            blocked_steps += blocked
            assert not (blocked and step.action == FORWARD)
    assert blocked_steps > 20  # the property was put to the test
    plain = gn.Agent(maze, agent_params(small_config(20, *settings[:1], *settings[2:])))
    outcomes = [r.outcome for r in plain.run(20)]
    assert gn.Outcome.collision in outcomes  # without the prediction the robot hits walls


def test_the_prediction_is_a_config_key_and_an_agent_with_it_resumes_bit_for_bit():
    assert Config().exploration.predict_collisions is False  # off in the default preset
    with pytest.raises(ConfigError, match=r"exploration\.predict_collisions"):
        Config().set("exploration.predict_collisions", 3)
    maze = load_maze("cross")
    params = agent_params(small_config(10, "run.seed=6", "exploration.predict_collisions=true"))
    a = gn.Agent(maze, params)
    a.run(4)
    b = gn.Agent.from_bytes(maze, params, a.to_bytes("t"), "t")
    assert [r.to_dict() for r in a.run(4)] == [r.to_dict() for r in b.run(4)]
    assert a.to_bytes() == b.to_bytes()


# ---- prioritized sweeping ----------------------------------------------------------------


def chain_episode(q: gn.QLearner) -> None:
    """0 -> 1 -> 2 -> goal by forward steps: -1 a step, +10 at the goal."""
    for s in (0, 1, 2):
        assert q.act(s) == FORWARD
        q.observe_reward(10.0 if s == 2 else -1.0)
    q.end_episode(True)


def test_one_visit_to_the_goal_reaches_back_along_the_chain():
    # Real updates (lr 1, discount 0.9): Q(0,f) = -1, Q(1,f) = -1 (and its predecessor (0,f)
    # swept to -1 + 0.9 * -1 = -1.9), Q(2,f) = 10; then the sweep: (1,f) = -1 + 0.9 * 10 = 8,
    # (0,f) = -1 + 0.9 * 8 = 6.2.
    q = learner(planning_steps=10, planning_order=gn.PlanningOrder.prioritized)
    chain_episode(q)
    assert [q.q_values(s)[FORWARD] for s in (0, 1, 2)] == pytest.approx([6.2, 8.0, 10.0])
    assert q.n_planning_updates == 3
    plain = learner()  # one-step Q-learning: the goal's value stays where it was earned
    chain_episode(plain)
    assert [plain.q_values(s)[FORWARD] for s in (0, 1, 2)] == pytest.approx([-1.0, -1.0, 10.0])
    drawn = learner(planning_steps=10)  # Dyna-Q's random draws: the model, not the order
    chain_episode(drawn)
    assert drawn.n_planning_updates == 30


def test_the_sweep_is_bounded_per_update_and_its_queue_survives_a_checkpoint():
    q = learner(planning_steps=1, planning_order=gn.PlanningOrder.prioritized)
    chain_episode(q)
    # One planning update after each real one: (0,f) at -1.9, then (1,f) at 8; (0,f) waits.
    assert [q.q_values(s)[FORWARD] for s in (0, 1, 2)] == pytest.approx([-1.9, 8.0, 10.0])
    copy = pickle.loads(pickle.dumps(q))
    assert copy.to_bytes() == q.to_bytes()
    for learner_ in (q, copy):
        learner_.act(1)  # a step forward from 1; its update pops (0,f) from the queue
        learner_.observe_reward(-1.0)
        learner_.act(2)
    assert q.q_values(0)[FORWARD] == pytest.approx(6.2)
    assert copy.to_bytes() == q.to_bytes()


def test_planning_order_is_checked_and_a_config_key():
    assert Config().q_learning.planning_order == gn.PlanningOrder.random
    cfg = Config().apply(["q_learning.planning_steps=5", "q_learning.planning_order=prioritized"])
    assert Config.from_toml(cfg.to_toml()) == cfg
    assert agent_params(cfg).q_learning.planning_order == gn.PlanningOrder.prioritized
    with pytest.raises(ConfigError, match=r"q_learning\.planning_order"):
        Config().set("q_learning.planning_order", "sideways")


def test_a_sweeping_agent_is_seeded_and_resumes_bit_for_bit():
    maze = load_maze("cross")
    settings = [
        "run.seed=8",
        "q_learning.planning_steps=20",
        "q_learning.planning_order=prioritized",
    ]
    params = agent_params(small_config(10, *settings))
    a, twin = gn.Agent(maze, params), gn.Agent(maze, params)
    first = [r.to_dict() for r in a.run(5)]
    assert first == [r.to_dict() for r in twin.run(5)]
    assert a.learner.n_planning_updates > 0
    b = gn.Agent.from_bytes(maze, params, a.to_bytes("t"), "t")
    assert [r.to_dict() for r in a.run(5)] == [r.to_dict() for r in b.run(5)]
    assert a.to_bytes() == b.to_bytes()
