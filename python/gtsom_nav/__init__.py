"""gtsom-nav: robot navigation with a growing temporal self-organizing map (GTSOM), an
occupancy grid and reinforcement learning, after Menegaz & Engel.

The C++ core lives in :mod:`gtsom_nav._core`; this package re-exports it with a Pythonic
facade. Data flows World -> (Gtsom, GridMapper) -> StateSpace -> QLearner -> action.
"""

from gtsom_nav._core import (
    NO_STATE,
    Action,
    Agent,
    AgentParams,
    AgentStep,
    AnchorMode,
    Bounds,
    EpisodeRecord,
    MapperEpisodeRecord,
    EvaluationEpisode,
    EvaluationParams,
    Goal,
    GridMapper,
    GridMapperParams,
    GridStateSpace,
    Gtsom,
    GtsomParams,
    GtsomStateSpace,
    GtsomStep,
    InheritScope,
    LocalizationMode,
    MapAccuracy,
    MapperUpdate,
    Maze,
    OccupancyGrid,
    Odometry,
    Outcome,
    Pose2D,
    QLearner,
    QLearnerParams,
    RangeScan,
    RemovalGuard,
    RewardMode,
    Segment,
    StateSpace,
    StateInfo,
    StateObservation,
    StateQuery,
    StateSpaceKind,
    StateSpaceParams,
    StimulusMode,
    World,
    WorldParams,
    WorldStep,
    __version__,
    evaluate,
    evaluation_seed,
    make_state_space,
)
from gtsom_nav.config import Config, ConfigError
from gtsom_nav.maze_io import from_ros_map as _maze_from_ros_map
from gtsom_nav.ros_map import read_ros_map
from gtsom_nav.sweep import run_sweep

# Maze.from_ros_map is written in Python (PyYAML + Pillow); attach it where users look for it.
Maze.from_ros_map = staticmethod(_maze_from_ros_map)


def _register_envs() -> None:
    # Gymnasium >= 1.0 does not auto-load plugins: importing gtsom_nav registers the env.
    import gymnasium

    if "gtsom_nav/Maze-v0" not in gymnasium.registry:
        gymnasium.register(id="gtsom_nav/Maze-v0", entry_point="gtsom_nav.env:MazeEnv")


_register_envs()

__all__ = [
    "NO_STATE",
    "Action",
    "Agent",
    "AgentParams",
    "AgentStep",
    "AnchorMode",
    "Bounds",
    "Config",
    "ConfigError",
    "EpisodeRecord",
    "MapperEpisodeRecord",
    "EvaluationEpisode",
    "EvaluationParams",
    "Goal",
    "GridMapper",
    "GridMapperParams",
    "GridStateSpace",
    "Gtsom",
    "GtsomParams",
    "GtsomStateSpace",
    "GtsomStep",
    "InheritScope",
    "LocalizationMode",
    "MapAccuracy",
    "MapperUpdate",
    "Maze",
    "OccupancyGrid",
    "Odometry",
    "Outcome",
    "Pose2D",
    "QLearner",
    "QLearnerParams",
    "RangeScan",
    "RemovalGuard",
    "RewardMode",
    "Segment",
    "StateSpace",
    "StateInfo",
    "StateObservation",
    "StateQuery",
    "StateSpaceKind",
    "StateSpaceParams",
    "StimulusMode",
    "World",
    "WorldParams",
    "WorldStep",
    "__version__",
    "evaluate",
    "evaluation_seed",
    "make_state_space",
    "read_ros_map",
    "run_sweep",
]
