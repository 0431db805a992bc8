"""The maze task as a batched Gymnasium environment: N worlds stepped in one C++ call.

``gymnasium.make_vec("gtsom_nav/Maze-v0", num_envs=16)`` (or with
``vectorization_mode="vector_entry_point"``) builds a :class:`MazeVectorEnv`; ``sb3_vec_env``
adapts one to stable-baselines3's ``VecEnv`` API.
"""

from __future__ import annotations

import functools
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from gtsom_nav._core import WorldBatch, WorldParams
from gtsom_nav.envs.maze import (
    PoseFeatures,
    check_observation,
    observation_box,
    world_params_from,
)
from gtsom_nav.io.mazes import MazeSpec, load_maze

__all__ = ["MAX_ENVS", "MazeVectorEnv", "sb3_vec_env"]

#: Most sub-environments of one MazeVectorEnv (WorldBatch.kMaxWorlds: each holds a b2World).
MAX_ENVS = 4096

_KEEP, _RESET, _RESEED = 0, 1, 2  # WorldBatch.reset's kinds
_INFO_KEYS = ("outcome", "is_success", "true_pose", "odometry", "ranges", "episode_step")


def _is_int(x: object) -> bool:
    return isinstance(x, (int, np.integer)) and not isinstance(x, (bool, np.bool_))


class MazeVectorEnv(gym.vector.VectorEnv):
    """
    ``num_envs`` copies of :class:`gtsom_nav.envs.maze.MazeEnv`'s task, stepped together in C++
    (:class:`gtsom_nav.WorldBatch`) with the GIL released, on up to ``threads`` threads.

    ## Spaces

    ``single_action_space`` is ``Discrete(3)`` and ``action_space`` ``MultiDiscrete([3] *
    num_envs)``; ``single_observation_space`` is MazeEnv's (``observation="ranges"``:
    ``Box(0, 1, (n_rays,), float32)``; ``"ranges_pose"`` with ``pose_source="ground_truth"``:
    ``Box(-2, 2, (n_rays + 4,), float32)``), batched to ``(num_envs, ...)``. The mapper pose
    source is not batched: ``pose_source="mapper"`` with ``"ranges_pose"`` raises ValueError.

    ## Autoreset

    Gymnasium 1.x's default, ``AutoresetMode.NEXT_STEP`` (``metadata["autoreset_mode"]``): the
    step after a sub-environment's episode ends (terminated or truncated) resets it instead of
    stepping it; its action is ignored and its row holds the reset's observation, reward 0,
    terminated and truncated False. ``reset(options={"reset_mask": mask})`` resets only the
    sub-environments where the boolean ``mask`` (shape ``(num_envs,)``) is True.

    ## Seeding

    As ``gymnasium.vector.SyncVectorEnv`` of N MazeEnv: ``reset(seed=s)`` seeds sub-environment
    i with ``s + i``, ``reset(seed=[s_0, ..., s_n-1])`` with ``s_i`` (None: no reseed); a
    sub-environment first reset without a seed is seeded from this env's ``np_random``. Same
    seeds and same actions: the same observations, rewards, terminated and truncated as N
    MazeEnv in a SyncVectorEnv, bit for bit, whatever the number of threads.

    ## Info

    MazeEnv's keys, batched: ``outcome`` (int32 Outcome values, not Outcome objects),
    ``is_success``, ``true_pose`` (num_envs, 3), ``odometry`` (num_envs, 3), ``ranges``
    (num_envs, n_rays) in metres, ``episode_step``; each with its ``_key`` mask as Gymnasium's
    vector envs give (all True after a step; the reset rows after a masked reset).

    ## Arguments

    MazeEnv's (``maze``, ``params``, ``observation``, ``pose_source``, any WorldParams field),
    plus ``num_envs`` (in [1, MAX_ENVS]) and ``threads`` (0: min(cores, ceil(num_envs / 4))).
    ``render_mode`` must be None and ``autoreset_mode`` NEXT_STEP.
    """

    metadata: dict[str, Any] = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}  # noqa: RUF012 (gymnasium's VectorEnv declares it so)

    def __init__(
        self,
        num_envs: int = 1,
        maze: MazeSpec = "cross",
        params: WorldParams | dict | None = None,
        observation: str = "ranges",
        pose_source: str = "mapper",
        threads: int = 0,
        render_mode: str | None = None,
        autoreset_mode: AutoresetMode | str = AutoresetMode.NEXT_STEP,
        **overrides: Any,
    ):
        if not _is_int(num_envs) or not 1 <= num_envs <= MAX_ENVS:
            raise ValueError(f"num_envs must be an int in [1, {MAX_ENVS}], got {num_envs!r}")
        if not _is_int(threads) or threads < 0:
            raise ValueError(f"threads must be an int >= 0 (0: automatic), got {threads!r}")
        check_observation(observation, pose_source)
        if observation == "ranges_pose" and pose_source != "ground_truth":
            raise ValueError(
                "MazeVectorEnv: observation='ranges_pose' needs pose_source='ground_truth' "
                f"(the mapper is not batched), got pose_source={pose_source!r}"
            )
        if render_mode is not None:
            raise ValueError(
                f"MazeVectorEnv renders nothing: render_mode must be None, got {render_mode!r}"
            )
        if AutoresetMode(autoreset_mode) != AutoresetMode.NEXT_STEP:
            raise ValueError(
                f"MazeVectorEnv implements AutoresetMode.NEXT_STEP only, got {autoreset_mode!r}"
            )
        self.world_params = world_params_from(params, overrides)
        self.maze = load_maze(maze)
        self.num_envs = int(num_envs)
        self.render_mode = None
        self.observation = observation
        self.pose_source = pose_source
        self._batch: WorldBatch | None = WorldBatch(
            self.maze, self.num_envs, self.world_params, int(threads)
        )
        n = self.world_params.n_rays
        self.single_observation_space = observation_box(observation, n)
        self._pose_features = PoseFeatures(self.maze)
        self.single_action_space = spaces.Discrete(3)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._seeded = np.zeros(self.num_envs, dtype=np.bool_)
        self._started = False

    @property
    def num_threads(self) -> int:
        """Threads a step runs on (the caller's included)."""
        return self._open_batch("num_threads").num_threads

    def reset(
        self,
        *,
        seed: int | list[int | None] | None = None,
        options: dict[str, Any] | None = None,
    ) -> tuple[np.ndarray, dict[str, Any]]:
        batch = self._open_batch("reset")
        n = self.num_envs
        options = dict(options or {})
        mask = options.pop("reset_mask", None)
        if options:
            raise ValueError(
                f"options: MazeVectorEnv takes only 'reset_mask', got {sorted(options)}"
            )
        if mask is not None:
            if not isinstance(mask, np.ndarray) or mask.dtype != np.bool_ or mask.shape != (n,):
                raise ValueError(
                    f"options['reset_mask'] must be a bool numpy array of shape ({n},), got "
                    f"{mask!r}"
                )
            if not mask.any():
                raise ValueError("options['reset_mask'] must have at least one True entry")
        if seed is None:
            seeds: list = [None] * n
        elif isinstance(seed, (int, np.integer)) and not isinstance(seed, (bool, np.bool_)):
            if not 0 <= seed <= 2**64 - n:
                raise ValueError(f"seed must be an int in [0, 2**64 - num_envs], got {seed!r}")
            seeds = [int(seed) + i for i in range(n)]
            self._np_random, self._np_random_seed = seeding.np_random(int(seed))
        elif isinstance(seed, (list, tuple, np.ndarray)):
            seeds = list(seed)
            if len(seeds) != n:
                raise ValueError(
                    f"seed: a list of seeds must have num_envs={n} entries, got {len(seeds)}"
                )
            for i, s in enumerate(seeds):
                # The world's generator takes 64 bits: a larger seed would wrap onto a smaller one.
                if s is not None and (not _is_int(s) or not 0 <= s < 2**64):
                    raise ValueError(f"seed[{i}] must be None or an int in [0, 2**64), got {s!r}")
        else:
            raise ValueError(f"seed must be None, an int or a list of num_envs seeds, got {seed!r}")
        kinds = np.full(n, _RESET, dtype=np.uint8)
        seed_array = np.zeros(n, dtype=np.uint64)
        for i, s in enumerate(seeds):
            if mask is not None and not mask[i]:
                kinds[i] = _KEEP
            elif s is not None:
                kinds[i], seed_array[i] = _RESEED, s
            elif not self._seeded[i]:
                # As MazeEnv's first reset without a seed: a seed from np_random.
                kinds[i], seed_array[i] = _RESEED, self.np_random.integers(0, 2**63)
        rows = batch.reset(kinds, seed_array)
        self._seeded |= kinds == _RESEED
        self._started = True
        return self._observe(rows), self._info(rows, None if mask is None else mask.copy())

    def step(
        self, actions: Any
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        batch = self._open_batch("step")
        if not self._started:
            raise RuntimeError("call reset() before step()")
        # Dtype, shape and values are checked in C++ (ValueError naming the bad one).
        rows = batch.step(actions if isinstance(actions, np.ndarray) else np.asarray(actions))
        return self._observe(rows), rows[1], rows[2], rows[3], self._info(rows, None)

    def _observe(self, rows: tuple) -> np.ndarray:
        obs = rows[0]
        if self.observation == "ranges":
            return obs
        pose = rows[6]
        feats = self._pose_features(pose[:, 0], pose[:, 1], pose[:, 2])  # MazeEnv's, per row
        return np.concatenate([obs, feats], axis=1)

    def _info(self, rows: tuple, mask: np.ndarray | None) -> dict[str, Any]:
        # One allocation for the six masks (each key its own row: changing one changes no other).
        masks = np.empty((len(_INFO_KEYS), self.num_envs), dtype=np.bool_)
        masks[:] = True if mask is None else mask
        m = iter(masks)
        return {
            "outcome": rows[4],
            "_outcome": next(m),
            "is_success": rows[9],
            "_is_success": next(m),
            "true_pose": rows[6],
            "_true_pose": next(m),
            "odometry": rows[7],
            "_odometry": next(m),
            "ranges": rows[8],
            "_ranges": next(m),
            "episode_step": rows[5],
            "_episode_step": next(m),
        }

    def render(self) -> None:
        return None

    def close_extras(self, **kwargs: Any) -> None:
        """Frees the worlds and their threads; reset() and step() then raise RuntimeError."""
        self._batch = None

    def _open_batch(self, call: str) -> WorldBatch:
        if self._batch is None:
            raise RuntimeError(f"{call}() on a closed {type(self).__name__}: make a new one")
        return self._batch

    def __repr__(self) -> str:
        return f"MazeVectorEnv(maze={self.maze.name!r}, num_envs={self.num_envs})"


@functools.lru_cache(maxsize=1)
def _sb3_adapter() -> type:
    # stable-baselines3 (and torch with it) is an optional dependency: imported on first use.
    from stable_baselines3.common.vec_env import VecEnv

    class MazeSB3VecEnv(VecEnv):
        """A MazeVectorEnv behind stable-baselines3's VecEnv API (reset, step_async,
        step_wait). SB3 resets a finished sub-environment within the step that ended it: the
        step's observation row is then the reset's, the final one in
        ``infos[i]["terminal_observation"]``, ``infos[i]["TimeLimit.truncated"]`` telling a
        timeout."""

        def __init__(self, env: MazeVectorEnv):
            self.env = env
            self._actions: np.ndarray | None = None
            super().__init__(env.num_envs, env.single_observation_space, env.single_action_space)

        def reset(self) -> np.ndarray:
            seeds = self._seeds if any(s is not None for s in self._seeds) else None
            obs, _ = self.env.reset(seed=seeds)
            self._reset_seeds()
            self._reset_options()
            return obs

        def step_async(self, actions: np.ndarray) -> None:
            self._actions = np.asarray(actions)

        def step_wait(self):
            if self._actions is None:
                raise RuntimeError("step_wait() without step_async()")
            obs, reward, terminated, truncated, info = self.env.step(self._actions)
            self._actions = None
            done = terminated | truncated
            infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
            if done.any():
                for i in np.flatnonzero(done):
                    infos[i] = {
                        "terminal_observation": obs[i].copy(),
                        "TimeLimit.truncated": bool(truncated[i] and not terminated[i]),
                        "is_success": bool(info["is_success"][i]),
                    }
                obs, _ = self.env.reset(options={"reset_mask": done})
            return obs, reward.astype(np.float32), done, infos

        def close(self) -> None:
            self.env.close()

        def get_attr(self, attr_name: str, indices=None) -> list[Any]:
            return [getattr(self.env, attr_name) for _ in self._get_indices(indices)]

        def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
            setattr(self.env, attr_name, value)

        def env_method(self, method_name: str, *args, indices=None, **kwargs) -> list[Any]:
            return [
                getattr(self.env, method_name)(*args, **kwargs) for _ in self._get_indices(indices)
            ]

        def env_is_wrapped(self, wrapper_class: type, indices=None) -> list[bool]:
            return [False for _ in self._get_indices(indices)]

    return MazeSB3VecEnv


def sb3_vec_env(env: MazeVectorEnv) -> Any:
    """``env`` as a stable-baselines3 ``VecEnv`` (needs stable-baselines3: the ``test`` or
    ``baselines`` extra). Attributes and methods reach the one batched env (``get_attr`` gives
    its value once per index)."""
    if not isinstance(env, MazeVectorEnv):
        raise TypeError(f"sb3_vec_env: expected a MazeVectorEnv, got {type(env).__name__}")
    return _sb3_adapter()(env)
