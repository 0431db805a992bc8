"""The batched environment MazeVectorEnv (gymnasium.make_vec("gtsom_nav/Maze-v0")): the same
results as N MazeEnv in Gymnasium's SyncVectorEnv, NEXT_STEP autoreset, thread-count
independence, argument checks, and stable-baselines3's VecEnv API through sb3_vec_env.

Gymnasium 1.x ships no checker for vector environments (gymnasium.utils.env_checker checks
single envs): the reference here is Gymnasium's own SyncVectorEnv of MazeEnv."""

import gymnasium
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv
from gymnasium.vector.utils import batch_space

import gtsom_nav  # noqa: F401 (registers the environments)
from gtsom_nav.envs.maze import MazeEnv
from gtsom_nav.envs.vector import MAX_ENVS, MazeVectorEnv, sb3_vec_env

ID = "gtsom_nav/Maze-v0"
SHORT = {"max_steps": 9}  # timeouts as well as collisions within a short run


def actions(n, steps, seed=0):
    return np.random.default_rng(seed).integers(0, 3, size=(steps, n))


def trace(env, seed, acts):
    """Every (obs, reward, terminated, truncated, info) of a reset(seed) and the steps."""
    obs, info = env.reset(seed=seed)
    out = [
        (
            obs,
            np.zeros(env.num_envs),
            np.zeros(env.num_envs, bool),
            np.zeros(env.num_envs, bool),
            info,
        )
    ]
    for a in acts:
        out.append(env.step(a))
    return out


def assert_same(a, b, info_keys=("true_pose", "odometry", "ranges", "episode_step", "is_success")):
    assert len(a) == len(b)
    for t, (x, y) in enumerate(zip(a, b)):
        for k in range(4):  # obs, reward, terminated, truncated: bit for bit
            assert x[k].dtype == y[k].dtype, (t, k)
            assert np.array_equal(x[k], y[k]), (t, k)
        for key in info_keys:
            assert np.array_equal(np.asarray(x[4][key]), np.asarray(y[4][key])), (t, key)


def test_make_vec_returns_the_batched_env():
    for mode in ("vector_entry_point", None):  # None: make_vec picks the vector entry point
        env = gymnasium.make_vec(ID, num_envs=16, vectorization_mode=mode)
        assert isinstance(env, MazeVectorEnv)
        assert env.num_envs == 16
        assert env.metadata["autoreset_mode"] is AutoresetMode.NEXT_STEP
        assert env.single_action_space == gymnasium.spaces.Discrete(3)
        assert env.action_space == gymnasium.spaces.MultiDiscrete([3] * 16)
        assert env.observation_space == batch_space(env.single_observation_space, 16)
        assert env.observation_space.shape == (16, 16)
        obs, info = env.reset(seed=0)
        assert env.observation_space.contains(obs)
        assert set(info) >= {"outcome", "_outcome", "true_pose", "ranges", "episode_step"}
        obs, reward, term, trunc, _ = env.step(env.action_space.sample())
        assert env.observation_space.contains(obs)
        assert reward.shape == term.shape == trunc.shape == (16,)
        assert reward.dtype == np.float64 and term.dtype == trunc.dtype == np.bool_
        env.close()
    # The single env and Gymnasium's own vectorizers still work.
    assert isinstance(gymnasium.make_vec(ID, num_envs=2, vectorization_mode="sync"), SyncVectorEnv)


@pytest.mark.parametrize("seed", [7, [5, 123, 0, 2**63 + 1]])
def test_same_results_as_sync_vector_env_of_maze_env(seed):
    """N MazeEnv in SyncVectorEnv (Gymnasium's NEXT_STEP autoreset) and the batch: with the same
    seeds (an int s seeds env i with s + i in both) and actions, the same observations, rewards,
    terminated, truncated and infos, across many autoresets."""
    n = 4
    acts = actions(n, 300)
    sync = SyncVectorEnv([lambda: MazeEnv(**SHORT) for _ in range(n)])
    batched = MazeVectorEnv(num_envs=n, **SHORT)
    a, b = trace(sync, seed, acts), trace(batched, seed, acts)
    assert_same(a, b)
    ends = sum(int(np.sum(x[2] | x[3])) for x in b)
    assert ends > 50  # episodes ended, and were autoreset, along the way
    assert any(np.any(x[2]) for x in b) and any(np.any(x[3]) for x in b)
    for x, y in zip(a, b):  # outcomes: Outcome objects there, their int values here
        assert [int(o) for o in x[4]["outcome"]] == y[4]["outcome"].tolist()
    # Then a reset without a seed goes on from each world's generator, as MazeEnv's does.
    assert np.array_equal(sync.reset()[0], batched.reset()[0])


def test_same_results_as_lone_maze_envs_stepped_by_hand():
    """The NEXT_STEP contract spelled out with N plain MazeEnv: the step after an episode's end
    is a reset (action ignored, reward 0, not terminated or truncated)."""
    n, seeds = 3, [11, 22, 33]
    envs = [MazeEnv(**SHORT) for _ in range(n)]
    batched = MazeVectorEnv(num_envs=n, **SHORT)
    obs, _ = batched.reset(seed=seeds)
    for i, e in enumerate(envs):
        assert np.array_equal(obs[i], e.reset(seed=seeds[i])[0])
    done = np.zeros(n, bool)
    for a in actions(n, 100, seed=1):
        obs, reward, term, trunc, _ = batched.step(a)
        for i, e in enumerate(envs):
            if done[i]:
                o, r, te, tr = (*e.reset()[:1], 0.0, False, False)
            else:
                o, r, te, tr, _ = e.step(int(a[i]))
            assert np.array_equal(obs[i], o) and reward[i] == r
            assert term[i] == te and trunc[i] == tr
        done = term | trunc


def test_ranges_pose_ground_truth_matches_sync_vector_env():
    kw = {"observation": "ranges_pose", "pose_source": "ground_truth", **SHORT}
    acts = actions(3, 120, seed=2)
    sync = SyncVectorEnv([lambda: MazeEnv(**kw) for _ in range(3)])
    batched = MazeVectorEnv(num_envs=3, **kw)
    assert batched.single_observation_space == sync.single_observation_space
    assert_same(trace(sync, 3, acts), trace(batched, 3, acts))


def test_same_bits_with_one_or_two_threads():
    acts = actions(8, 200, seed=4)
    runs = []
    for threads in (1, 2, 3):
        env = MazeVectorEnv(num_envs=8, threads=threads, maze="labyrinth", max_steps=20)
        assert env.num_threads == threads
        runs.append(trace(env, 99, acts))
    assert_same(runs[0], runs[1])
    assert_same(runs[0], runs[2])


def test_reset_mask_resets_only_the_masked_worlds():
    env = MazeVectorEnv(num_envs=3, **SHORT)
    env.reset(seed=0)
    obs, *_ = env.step(np.array([2, 2, 2]))
    mask = np.array([False, True, False])
    again, info = env.reset(options={"reset_mask": mask})
    assert np.array_equal(again[[0, 2]], obs[[0, 2]])  # kept rows: the latest observation
    assert info["episode_step"].tolist() == [1, 0, 1]
    assert info["_episode_step"].tolist() == mask.tolist()
    # A world reset by mask after its episode ended is not reset again by the next step.
    env.reset(seed=0)
    for _ in range(SHORT["max_steps"]):
        *_, trunc, _ = env.step(np.zeros(3, dtype=np.int64))  # turning in place: timeouts
    assert trunc.all()
    env.reset(options={"reset_mask": np.array([True, False, False])})
    *_, info = env.step(np.zeros(3, dtype=np.int64))
    assert info["episode_step"].tolist() == [1, 0, 0]  # env 0 stepped, 1 and 2 autoreset


def test_arrays_are_fresh_each_call():
    env = MazeVectorEnv(num_envs=2)
    obs, _ = env.reset(seed=1)
    kept = obs.copy()
    for _ in range(5):
        env.step(np.array([2, 0]))
    assert np.array_equal(obs, kept)


@pytest.mark.parametrize(
    ("bad", "match"),
    [
        (np.array([0, 1]), r"actions: expected shape \(3,\)"),
        (np.zeros((3, 1), dtype=np.int64), r"actions: expected shape \(3,\)"),
        (np.array([0.0, 1.0, 2.0]), "actions: expected integers, got dtype float64"),
        (np.array([True, False, True]), "actions: expected integers, got dtype bool"),
        (np.array([0, 3, 1]), r"actions\[1\] must be 0 \(turn_left\)"),
        ([0, 1, -1], r"actions\[2\] must be"),
        ("forward", "actions: expected integers"),
    ],
)
def test_bad_actions_raise_value_error_naming_them(bad, match):
    env = MazeVectorEnv(num_envs=3)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=match):
        env.step(bad)
    # Nothing moved: the next good step is the first step of every episode.
    *_, info = env.step(np.array([0, 0, 0]))
    assert info["episode_step"].tolist() == [1, 1, 1]


@pytest.mark.parametrize("num_envs", [0, -1, MAX_ENVS + 1, 10**9, True, 2.0, "4"])
def test_bad_num_envs(num_envs):
    with pytest.raises(ValueError, match="num_envs must be an int in"):
        MazeVectorEnv(num_envs=num_envs)


def test_bad_arguments():
    with pytest.raises(ValueError, match="threads"):
        MazeVectorEnv(num_envs=2, threads=-1)
    with pytest.raises(ValueError, match="pose_source='ground_truth'"):
        MazeVectorEnv(num_envs=2, observation="ranges_pose")
    with pytest.raises(ValueError, match="NEXT_STEP only"):
        MazeVectorEnv(num_envs=2, autoreset_mode=AutoresetMode.SAME_STEP)
    with pytest.raises(ValueError, match="render_mode must be None"):
        MazeVectorEnv(num_envs=2, render_mode="rgb_array")
    with pytest.raises(ValueError, match="n_rays"):
        MazeVectorEnv(num_envs=2, n_rays=0)
    env = MazeVectorEnv(num_envs=2)
    with pytest.raises(RuntimeError, match=r"call reset\(\) before step\(\)"):
        env.step(np.array([0, 0]))
    with pytest.raises(ValueError, match="num_envs=2 entries"):
        env.reset(seed=[1, 2, 3])
    with pytest.raises(ValueError, match=r"seed\[1\]"):
        env.reset(seed=[1, -2])
    with pytest.raises(ValueError, match=r"seed must be"):
        env.reset(seed=1.5)
    with pytest.raises(ValueError, match="reset_mask"):
        env.reset(options={"reset_mask": [True, False]})
    with pytest.raises(ValueError, match="at least one True"):
        env.reset(options={"reset_mask": np.zeros(2, bool)})
    with pytest.raises(ValueError, match="only 'reset_mask'"):
        env.reset(options={"start_index": 0})


def test_calls_after_close_raise():
    env = MazeVectorEnv(num_envs=2)
    env.reset(seed=0)
    env.close()
    assert env.closed
    with pytest.raises(RuntimeError, match=r"step\(\) on a closed MazeVectorEnv"):
        env.step(np.array([0, 0]))
    with pytest.raises(RuntimeError, match=r"reset\(\) on a closed MazeVectorEnv"):
        env.reset()
    env.close()  # a second close is a no-op


def test_gymnasium_vector_wrappers():
    env = gymnasium.wrappers.vector.RecordEpisodeStatistics(MazeVectorEnv(num_envs=4, **SHORT))
    env.reset(seed=0)
    episodes = 0
    for a in actions(4, 40):
        *_, info = env.step(a)
        if "episode" in info:
            episodes += int(info["_episode"].sum())
            assert np.all(info["episode"]["l"][info["_episode"]] <= SHORT["max_steps"])
    assert episodes > 0


def test_stable_baselines3_vec_env_api():
    """The adapter against SB3's own DummyVecEnv of MazeEnv: SB3 resets a finished env within
    the step that ended it; with the same seeds and actions both give the same observations,
    rewards, dones and terminal observations."""
    from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv

    n = 3
    ours = sb3_vec_env(MazeVectorEnv(num_envs=n, **SHORT))
    ref = DummyVecEnv([lambda: MazeEnv(**SHORT) for _ in range(n)])
    assert isinstance(ours, VecEnv)
    assert ours.num_envs == n and ours.observation_space == ref.observation_space
    assert ours.action_space == ref.action_space
    ours.seed(40)
    ref.seed(40)
    assert np.array_equal(ours.reset(), ref.reset())
    dones_seen = truncations = 0
    for a in actions(n, 80, seed=5):
        ours.step_async(a)
        o, r, d, infos = ours.step_wait()
        ro, rr, rd, rinfos = ref.step(a)
        assert np.array_equal(o, ro) and np.array_equal(r, rr) and np.array_equal(d, rd)
        assert r.dtype == rr.dtype
        for i in np.flatnonzero(d):
            dones_seen += 1
            assert np.array_equal(
                infos[i]["terminal_observation"], rinfos[i]["terminal_observation"]
            )
            assert infos[i]["TimeLimit.truncated"] == rinfos[i]["TimeLimit.truncated"]
            truncations += infos[i]["TimeLimit.truncated"]
    assert dones_seen > 10 and truncations > 0
    assert ours.get_attr("num_envs") == [n] * n
    assert ours.env_is_wrapped(gymnasium.Wrapper) == [False] * n
    ours.close()


@pytest.mark.slow
def test_stable_baselines3_learns_on_it():
    from stable_baselines3 import PPO

    venv = sb3_vec_env(MazeVectorEnv(num_envs=4, **SHORT))
    model = PPO("MlpPolicy", venv, n_steps=16, batch_size=32, n_epochs=1, seed=0, device="cpu")
    model.learn(total_timesteps=128)
    assert model.num_timesteps >= 128
    venv.close()
