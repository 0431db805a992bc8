"""The maze task as a Gymnasium environment, ``gtsom_nav/Maze-v0``."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from gtsom_nav._core import GridMapper, GridMapperParams, Outcome, World, WorldParams
from gtsom_nav.io.mazes import MazeSpec, load_maze

__all__ = [
    "OBSERVATIONS",
    "POSE_SOURCES",
    "MazeEnv",
    "PoseFeatures",
    "check_observation",
    "observation_box",
    "world_params_from",
]

#: The observation modes of MazeEnv (see its docstring).
OBSERVATIONS = ("ranges", "ranges_pose")
#: Where ``observation="ranges_pose"`` takes the pose from.
POSE_SOURCES = ("mapper", "ground_truth")


class PoseFeatures:
    """The pose part of the ``ranges_pose`` observation, one definition for MazeEnv and
    MazeVectorEnv: x and y centred on the maze's bounding box and divided by half its larger
    side (clipped to [-2, 2]), then cos and sin of the heading; float64 arithmetic, rounded to
    float32 at the end. Takes floats (4 features) or arrays of N poses (N x 4)."""

    def __init__(self, maze):
        b = maze.bounds
        self.centre = ((b.min_x + b.max_x) / 2, (b.min_y + b.max_y) / 2)
        self.half = max(b.max_x - b.min_x, b.max_y - b.min_y) / 2

    def __call__(self, x, y, theta) -> np.ndarray:
        cx, cy = self.centre
        fx = np.clip((x - cx) / self.half, -2.0, 2.0)
        fy = np.clip((y - cy) / self.half, -2.0, 2.0)
        return np.stack([fx, fy, np.cos(theta), np.sin(theta)], axis=-1).astype(np.float32)


def observation_box(observation: str, n_rays: int) -> spaces.Box:
    """One env's observation space: ``ranges`` in [0, 1], or ``ranges_pose`` with the four
    PoseFeatures in [-2, 2]."""
    if observation == "ranges":
        return spaces.Box(0.0, 1.0, shape=(n_rays,), dtype=np.float32)
    return spaces.Box(-2.0, 2.0, shape=(n_rays + 4,), dtype=np.float32)


def world_params_from(params: WorldParams | dict | None, overrides: dict) -> WorldParams:
    """The WorldParams of an environment: ``params`` (WorldParams, a dict of fields or None for
    the defaults) with the keyword ``overrides`` on top; TypeError for another type."""
    if params is None:
        fields: dict = {}
    elif isinstance(params, WorldParams):
        fields = params.to_dict()
    elif isinstance(params, dict):
        fields = dict(params)
    else:
        raise TypeError(f"params: expected WorldParams or dict, got {type(params).__name__}")
    fields.update(overrides)
    return WorldParams(**fields)


def check_observation(observation: str, pose_source: str) -> None:
    """ValueError naming a bad ``observation`` or ``pose_source`` (MazeEnv's arguments)."""
    if observation not in OBSERVATIONS:
        raise ValueError(
            f"observation must be one of {', '.join(OBSERVATIONS)}, got {observation!r}"
        )
    if pose_source not in POSE_SOURCES:
        raise ValueError(
            f"pose_source must be one of {', '.join(POSE_SOURCES)}, got {pose_source!r}"
        )


class MazeEnv(gym.Env):
    """
    ## Description

    The maze task of Menegaz & Engel (section 4): a circular robot with range sensors must
    find a goal object in a maze, starting at one of several start poses, with no prior
    knowledge, learning to avoid walls as part of the task. The default maze is the paper's
    cross: four 1 m corridors, the goal at the end of the north arm, the episode starting at
    the end of one of the other three, chosen at random. Physics (Box2D), sensors and
    odometry are those of :class:`gtsom_nav.World`.

    ## Action Space

    ``Discrete(3)``:

    | Num | Action                                 |
    |-----|----------------------------------------|
    | 0   | turn 90° left in place (``turn_angle``) |
    | 1   | turn 90° right in place                |
    | 2   | move forward 0.5 m (``forward_step``)  |

    ## Observation Space

    ``observation="ranges"`` (default): ``Box(0, 1, (n_rays,), float32)``, the range readings
    divided by ``range_max``. Ray i points at ``angle_min + i * angle_increment`` from the
    heading; with the default 16 rays over 360° ray 0 looks straight back, ray 4 right, ray 8
    ahead, ray 12 left. A ray with no echo reads exactly 1. Readings carry Gaussian noise
    (``range_noise_sigma``). Ranges alone are aliased: the cross looks the same in several
    arms.

    ``observation="ranges_pose"``: ``Box(-2, 2, (n_rays + 4,), float32)``, the ranges as above,
    then the pose as (x', y', cos theta, sin theta) with x' = (x - cx) / h, y' = (y - cy) / h,
    (cx, cy) the centre of the maze's bounds and h half their larger side (so the maze spans
    [-1, 1]; clipped to [-2, 2]). The pose comes from ``pose_source``: ``"mapper"`` (default), a
    :class:`gtsom_nav.GridMapper` with ``mapper_params`` (default: its default localization,
    scan_to_map) fed with the scans and the noisy odometry, as the GTSOM agent's state
    identifier is; or ``"ground_truth"``, the simulator's pose (an advantage no GTSOM run with
    a real mapper has). The mapper keeps its map across episodes and is told the start pose at
    each reset, as the agent's is.

    ## Rewards

    -1 for a move (``move_reward``) and for a turn (``turn_reward``); the step that collides
    gets -100 (``collision_reward``) and the step that reaches the goal +100 (``goal_reward``)
    instead of the move's -1.

    ## Starting State

    The robot at one of the maze's start poses, chosen uniformly at random by the world's
    generator (seeded through ``reset(seed=...)``). ``reset(options={"start_index": i})``
    starts at ``maze.starts[i]`` instead (no start draw); with a seed too, only the world's
    generator is reseeded (``World.reseed``: the Box2D world, the episode counter and the
    mapper's map are kept), which is how greedy evaluation episodes get their noise
    (``gtsom_nav.evaluation_seed``).

    ## Episode End

    - Termination: the robot's centre comes within the goal radius (0.3 m) of the goal, or
      the robot touches a wall (a Box2D contact).
    - Truncation: ``max_steps`` steps (default 500) without either.

    ## Info

    ``outcome`` (:class:`gtsom_nav.Outcome`), ``is_success`` (goal reached), ``true_pose``
    (x, y, theta: ground truth, for evaluation only), ``odometry`` (the noisy increment dx, dy,
    dtheta in the previous robot frame), ``ranges`` (metres), ``episode_step``.

    ## Arguments

    ```python
    import gymnasium
    import gtsom_nav  # registers the environment
    env = gymnasium.make("gtsom_nav/Maze-v0", maze="cross", render_mode="rgb_array",
                         n_rays=16, max_steps=500)
    ```

    - ``maze``: a built-in name (``cross``, ``t_maze``, ``corridor``, ``labyrinth``), a
      :class:`gtsom_nav.Maze`, a ROS map YAML path, or an ASCII maze file.
    - ``params``: a :class:`gtsom_nav.WorldParams` or a dict of its fields.
    - ``observation``: ``"ranges"`` or ``"ranges_pose"`` (see Observation Space).
    - ``pose_source``: ``"mapper"`` or ``"ground_truth"``; ``mapper_params``: a
      :class:`gtsom_nav.GridMapperParams` or a dict of its fields (``"mapper"`` only).
    - any further keyword: a field of WorldParams (e.g. ``n_rays=32``, ``forward_step=0.25``).
    - ``render_mode``: ``None`` or ``"rgb_array"``; ``render_width``: image width in pixels.

    ## Version History

    - v0: initial version.
    """

    metadata: dict[str, Any] = {"render_modes": ["rgb_array"], "render_fps": 4}  # noqa: RUF012 (gymnasium.Env declares it an instance attribute)

    def __init__(
        self,
        maze: MazeSpec = "cross",
        params: WorldParams | dict | None = None,
        render_mode: str | None = None,
        render_width: int = 480,
        observation: str = "ranges",
        pose_source: str = "mapper",
        mapper_params: GridMapperParams | dict | None = None,
        **overrides: Any,
    ):
        check_observation(observation, pose_source)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode must be None or one of {self.metadata['render_modes']}, "
                f"got {render_mode!r}"
            )
        self.world_params = world_params_from(params, overrides)
        self.maze = load_maze(maze)
        self.render_mode = render_mode
        self.render_width = int(render_width)
        # Seeded for real on the first reset: from reset(seed=) or from self.np_random.
        self.world = World(self.maze, self.world_params, 0)
        self._seeded = False
        self._closed = False
        n = self.world_params.n_rays
        self._range_max = self.world_params.range_max
        self.observation = observation
        self.pose_source = pose_source
        self.mapper: GridMapper | None = None
        if isinstance(mapper_params, dict):
            mapper_params = GridMapperParams(**mapper_params)
        elif mapper_params is not None and not isinstance(mapper_params, GridMapperParams):
            raise TypeError(
                "mapper_params: expected GridMapperParams or dict, got "
                f"{type(mapper_params).__name__}"
            )
        self.mapper_params = mapper_params or GridMapperParams()
        self.observation_space = observation_box(observation, n)
        self._pose_features_of = PoseFeatures(self.maze)
        if observation == "ranges_pose" and pose_source == "mapper":
            self.mapper = GridMapper(self.mapper_params, 0)
        self.action_space = spaces.Discrete(3)

    def _pose_features(self, s, *, start: bool) -> np.ndarray:
        if self.pose_source == "ground_truth":
            p = s.true_pose
        else:
            assert self.mapper is not None
            if start:
                self.mapper.reset_episode(s.true_pose, s.scan)
            else:
                self.mapper.update(s.scan, s.odometry, s.true_pose)
            p = self.mapper.pose
        return self._pose_features_of(p.x, p.y, p.theta)

    def _observe(self, s, *, start: bool = False) -> tuple[np.ndarray, dict]:
        ranges = s.ranges
        # The world clamps readings to [0, range_max], so the quotient is in [0, 1] exactly.
        obs = (ranges / self._range_max).astype(np.float32)
        if self.observation == "ranges_pose":
            obs = np.concatenate([obs, self._pose_features(s, start=start)])
        p, o = s.true_pose, s.odometry
        info = {
            "outcome": s.outcome,
            "is_success": s.outcome == Outcome.goal,
            "true_pose": np.array([p.x, p.y, p.theta]),
            "odometry": np.array([o.dx, o.dy, o.dtheta]),
            "ranges": ranges,
            "episode_step": s.episode_step,
        }
        return obs, info

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        self._check_open("reset")
        if seed is not None and (
            not isinstance(seed, (int, np.integer))
            or isinstance(seed, (bool, np.bool_))
            or not 0 <= seed < 2**64
        ):
            # The world's generator takes 64 bits: a larger seed would wrap onto a smaller one.
            raise ValueError(f"seed must be None or an int in [0, 2**64), got {seed!r}")
        super().reset(seed=None if seed is None else int(seed))
        options = dict(options or {})
        start_index = options.pop("start_index", None)
        if options:
            raise ValueError(
                f"options: this environment takes only 'start_index', got {sorted(options)}"
            )
        if start_index is not None:
            if not isinstance(start_index, (int, np.integer)) or isinstance(start_index, bool):
                raise ValueError(f"options['start_index'] must be an int, got {start_index!r}")
            n_starts = len(self.maze.starts)
            if not 0 <= start_index < n_starts:
                raise ValueError(
                    f"options['start_index'] must be in [0, {n_starts}), got {start_index}"
                )
            if seed is not None:
                self.world.reseed(int(seed))
            elif not self._seeded:
                self.world.reseed(int(self.np_random.integers(0, 2**63)))
            s = self.world.reset_at(int(start_index))
        elif seed is not None:
            s = self.world.reset(int(seed))
            if self.mapper is not None:  # a fresh world: a fresh map too
                self.mapper = GridMapper(self.mapper_params, int(seed))
        elif not self._seeded:
            s = self.world.reset(int(self.np_random.integers(0, 2**63)))
        else:
            s = self.world.reset()
        self._seeded = True
        return self._observe(s, start=True)

    def step(self, action):
        self._check_open("step")
        # Discrete.contains, without its per-call overhead (a third of a step).
        if isinstance(action, np.ndarray) and action.shape == () and action.dtype.kind in "iu":
            action = action.item()
        if (
            not isinstance(action, (int, np.integer))
            or isinstance(action, bool)
            or not 0 <= action < 3
        ):
            raise ValueError(f"action must be 0, 1 or 2, got {action!r}")
        if not self._seeded:
            raise RuntimeError("call reset() before step()")
        s = self.world.step(int(action))
        obs, info = self._observe(s, start=False)
        terminated = s.outcome in (Outcome.goal, Outcome.collision)
        truncated = s.outcome == Outcome.timeout
        return obs, float(s.reward), terminated, truncated, info

    def render(self):
        self._check_open("render")
        if self.render_mode != "rgb_array":
            return None
        from gtsom_nav.plots.render import render_rgb

        return render_rgb(self.world, width=self.render_width)

    def close(self) -> None:
        """Ends the environment: reset(), step() and render() after it raise RuntimeError
        (a closed env's step used to return normally). Calling close() again is a no-op."""
        self._closed = True
        super().close()

    def _check_open(self, call: str) -> None:
        if self._closed:
            raise RuntimeError(f"{call}() on a closed {type(self).__name__}: make a new one")
