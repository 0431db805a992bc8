"""The agent's API for observations made outside it (what the ROS 2 node drives):
begin_episode(scan, start_pose), choose_action(), observe(...) run the same step as
Agent.step, so an agent fed a World's observations this way equals one that owns the World."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import small_config
from gtsom_nav._core import Outcome, RangeScan, World, component_seed
from gtsom_nav.experiments.run import new_agent

WORLD_SEED_TAG = 1  # agent.cpp's tag of the world's seed


def drive(agent, world, episodes):
    """``episodes`` episodes of ``agent`` on ``world`` through the outside API."""
    for _ in range(episodes):
        start = world.reset()
        agent.begin_episode(start.scan, start.true_pose)
        while True:
            action = agent.choose_action()
            s = world.step(action)
            step = agent.observe(
                s.scan, s.odometry, s.reward, s.outcome, s.episode_step, s.true_pose
            )
            assert step.action == action and step.outcome == s.outcome
            if step.outcome != Outcome.running:
                break


@pytest.mark.parametrize("settings", [(), ("mapper.mode=ground_truth", "gtsom_input.sectors=8")])
def test_outside_observations_give_the_agents_own_episodes(settings):
    config = small_config(15, "world.max_steps=80", "run.seed=11", *settings)
    own = new_agent(config)
    own.run(15)
    fed = new_agent(config)
    world = World(fed.maze, config.world, component_seed(config.run.seed, WORLD_SEED_TAG))
    drive(fed, world, 15)
    # The same episodes, but begun on observations from outside: at no start the agent knows.
    assert [r.start_index for r in fed.history] == [-1] * 15
    assert {r.start_index for r in own.history} <= {0, 1, 2}
    assert [r.to_dict() | {"start_index": -1} for r in own.history] == [
        r.to_dict() for r in fed.history
    ]
    assert fed.total_steps == own.total_steps
    # What was learnt too: the Q-table with its generator, the network, the map's estimate.
    assert fed.learner.to_bytes() == own.learner.to_bytes()
    assert np.array_equal(fed.gtsom.weights, own.gtsom.weights)
    assert tuple(fed.mapper.pose) == tuple(own.mapper.pose)


def test_the_outside_api_refuses_steps_out_of_order():
    config = small_config(1)
    agent = new_agent(config)
    world = World(agent.maze, config.world, 1)
    start = world.reset()
    with pytest.raises(RuntimeError, match="no episode is running"):
        agent.choose_action()
    with pytest.raises(ValueError, match="rays"):
        agent.begin_episode(RangeScan(np.ones(config.world.n_rays + 1)), start.true_pose)
    agent.begin_episode(start.scan, start.true_pose)
    with pytest.raises(RuntimeError, match="an episode is running"):
        agent.begin_episode(start.scan, start.true_pose)
    with pytest.raises(RuntimeError, match="no action awaits"):
        agent.observe(start.scan, start.odometry, -1.0, Outcome.running, 1)
    agent.choose_action()
    with pytest.raises(RuntimeError, match="awaits observe"):
        agent.choose_action()
    with pytest.raises(RuntimeError, match="awaits observe"):
        agent.step()
    with pytest.raises(ValueError, match="rays"):
        agent.observe(RangeScan(np.ones(3)), start.odometry, -1.0, Outcome.running, 1)
    s = world.step(0)
    step = agent.observe(s.scan, s.odometry, s.reward, s.outcome, 1)  # no true pose: fine
    assert step.episode_step == 1 and agent.total_steps == 1


def test_no_returns_read_as_rays_that_saw_nothing():
    # A ray flagged invalid feeds the network as range_max would (input 1), whatever its range.
    config = small_config(1, "mapper.mode=odometry")
    a, b = new_agent(config), new_agent(config)
    world = World(a.maze, config.world, 3)
    start = world.reset()
    n = config.world.n_rays
    ranges = np.asarray(start.scan.ranges)
    seen = ranges.copy()
    seen[:4] = config.world.range_max
    unseen = ranges.copy()
    unseen[:4] = 0.0
    valid = np.ones(n, dtype=bool)
    valid[:4] = False
    a.begin_episode(
        RangeScan(seen, start.scan.angle_min, start.scan.angle_increment, config.world.range_max),
        start.true_pose,
    )
    b.begin_episode(
        RangeScan(
            unseen,
            start.scan.angle_min,
            start.scan.angle_increment,
            config.world.range_max,
            valid=valid,
        ),
        start.true_pose,
    )
    assert np.array_equal(a.gtsom.weights, b.gtsom.weights)
