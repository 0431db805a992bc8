"""The Gymnasium environment gtsom_nav/Maze-v0: registration, checkers, seeding, rendering."""

import math

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import gtsom_nav
from gtsom_nav import Maze, Outcome
from gtsom_nav.envs.maze import MazeEnv


def make(**kw):
    return gymnasium.make("gtsom_nav/Maze-v0", **kw)


def test_registered_on_import():
    assert "gtsom_nav/Maze-v0" in gymnasium.registry
    gymnasium.register_envs(gtsom_nav)  # the Gymnasium 1.x idiom is a no-op that must work
    env = make(maze="cross")
    assert isinstance(env.unwrapped, MazeEnv)
    assert env.action_space == gymnasium.spaces.Discrete(3)
    assert env.observation_space.shape == (16,)
    assert env.observation_space.dtype == np.float32
    assert env.metadata["render_fps"] > 0
    env.close()


def test_gymnasium_check_env():
    env = make(maze="cross", render_mode="rgb_array").unwrapped
    check_env(env, skip_render_check=False)


def test_stable_baselines3_check_env():
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    sb3_check_env(MazeEnv(maze="labyrinth"), warn=True)


def rollout(env, seed, actions):
    obs, info = env.reset(seed=seed)
    trace = [(obs, 0.0, False, False, info["true_pose"])]
    for a in actions:
        obs, r, term, trunc, info = env.step(a)
        trace.append((obs, r, term, trunc, info["true_pose"]))
        if term or trunc:
            obs, info = env.reset()
            trace.append((obs, 0.0, False, False, info["true_pose"]))
    return trace


def test_same_seed_same_actions_same_rollout():
    actions = np.random.default_rng(3).integers(0, 3, size=600)
    a = rollout(make(maze="cross"), 17, actions)
    b = rollout(make(maze="cross"), 17, actions)
    assert len(a) == len(b) > 600  # episodes ended and were reset along the way
    for x, y in zip(a, b):
        assert np.array_equal(x[0], y[0])
        assert x[1:4] == y[1:4]
        assert np.array_equal(x[4], y[4])
    c = rollout(make(maze="cross"), 18, actions)
    assert any(not np.array_equal(x[0], y[0]) for x, y in zip(a, c))


def test_observation_reward_and_info():
    env = make(maze="cross", range_noise_sigma=0.0)
    obs, info = env.reset(seed=0)
    assert obs.dtype == np.float32 and obs.shape == (16,)
    assert ((obs >= 0) & (obs <= 1)).all()
    assert np.allclose(obs, info["ranges"] / 4.0)
    assert obs[8] == 1.0  # straight ahead from every start: more than 4 m of corridor
    assert info["outcome"] == Outcome.running and info["episode_step"] == 0
    assert not info["is_success"]
    x, y, _ = info["true_pose"]
    assert math.hypot(x, y) == pytest.approx(3.5)
    obs, reward, term, trunc, info = env.step(1)
    assert (reward, term, trunc) == (-1.0, False, False)
    assert info["odometry"].shape == (3,)


def test_terminated_on_collision_truncated_at_cap():
    env = make(maze="cross", max_steps=4)
    env.reset(seed=1)
    env.step(0)
    env.step(0)  # facing back toward the end wall, 0.5 m away
    _, r, term, trunc, info = env.step(2)
    assert (r, term, trunc) == (-100.0, True, False)
    assert info["outcome"] == Outcome.collision
    env.reset(seed=1)
    for _ in range(3):
        assert env.step(0)[3] is False
    _, r, term, trunc, info = env.step(0)
    assert (term, trunc, info["outcome"]) == (False, True, Outcome.timeout)


def test_reaching_the_goal_is_success():
    c = Maze.builtin("cross")
    maze = Maze(c.walls_array(), [(0.0, -3.5, math.pi / 2)], c.goal)
    env = make(maze=maze)
    env.reset(seed=0)
    for _ in range(13):
        assert env.step(2)[2] is False
    _, r, term, _, info = env.step(2)
    assert (r, term, info["is_success"]) == (100.0, True, True)


def test_arguments(tmp_path):
    env = make(maze="t_maze", n_rays=8, fov=math.pi)
    assert env.observation_space.shape == (8,)
    assert env.reset(seed=0)[0].shape == (8,)
    params = gtsom_nav.WorldParams(n_rays=4)
    assert make(params=params).observation_space.shape == (4,)
    assert make(params={"n_rays": 5}, n_rays=6).observation_space.shape == (6,)
    p = tmp_path / "room.txt"
    p.write_text("#######\n#S...G#\n#######\n")
    assert make(maze=str(p)).unwrapped.maze.name == "room"
    with pytest.raises(ValueError, match="not a built-in"):
        make(maze="nowhere")
    with pytest.raises(TypeError, match="unknown parameter 'bogus'"):
        make(bogus=1)
    with pytest.raises(ValueError, match="render_mode"):
        MazeEnv(render_mode="human")  # (gymnasium.make would wrap it for a window instead)
    env = make()
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action"):
        env.step(7)
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"start": 1})


def test_render_rgb_array_without_display(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    env = make(maze="cross", render_mode="rgb_array", render_width=400)
    env.reset(seed=2)
    img = env.render()
    assert img.dtype == np.uint8 and img.ndim == 3 and img.shape[2] == 3
    assert img.shape[1] == 400
    # The robot's blue disc is drawn at its true pose, the green goal at (0, 3.5).
    u = env.unwrapped
    b = u.maze.bounds
    scale = (400 - 24) / (b.max_x - b.min_x)

    def pixel(x, y):
        col = round(12 + (x - b.min_x) * scale)
        row = round(img.shape[0] - 12 - (y - b.min_y) * scale)
        return tuple(int(v) for v in img[row, col])

    pose = u.world.pose
    assert pixel(
        pose.x + 0.1 * math.cos(pose.theta + 2), pose.y + 0.1 * math.sin(pose.theta + 2)
    ) == (40, 90, 200)
    assert pixel(0.0, 3.5) == (40, 170, 70)
    assert pixel(2.5, 2.5) == (250, 250, 247)  # outside the corridors: background
    before = img.copy()
    env.step(2)
    assert not np.array_equal(env.render(), before)  # the picture follows the robot
    assert MazeEnv(maze="cross").render() is None  # no render_mode: nothing drawn


def test_a_closed_env_refuses_to_step_reset_or_render():
    # Regression: step() after close() returned normally.
    env = gymnasium.make("gtsom_nav/Maze-v0", render_mode="rgb_array")
    env.reset(seed=1)
    env.close()
    for call in (lambda: env.step(2), lambda: env.reset(seed=1), env.render):
        with pytest.raises(RuntimeError, match="closed MazeEnv"):
            call()
    env.close()  # a second close is a no-op


@pytest.mark.parametrize("seed", [2**64, -1, True, np.True_, 1.5, "3"])
def test_seeds_outside_64_bits_or_not_ints_are_refused(seed):
    # Regression: seed=2**64 wrapped onto seed 0 and seed=True was taken as 1.
    env = MazeEnv()
    with pytest.raises(ValueError, match=r"seed must be None or an int in \[0, 2\*\*64\)"):
        env.reset(seed=seed)


def test_the_largest_seed_is_taken_as_an_int_or_a_numpy_integer():
    a, b = MazeEnv(), MazeEnv()
    obs_a, _ = a.reset(seed=2**64 - 1)
    obs_b, _ = b.reset(seed=np.uint64(2**64 - 1))
    assert np.array_equal(obs_a, obs_b)
    for action in [2, 2, 0, 2]:
        assert np.array_equal(a.step(action)[0], b.step(action)[0])
