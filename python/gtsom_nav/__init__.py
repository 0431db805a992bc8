"""gtsom-nav: robot navigation with a growing temporal self-organizing map (GTSOM), an
occupancy grid and reinforcement learning, after Menegaz & Engel.

The C++ core lives in :mod:`gtsom_nav._core`; this package re-exports it with a Pythonic
facade. Data flows World -> (Gtsom, GridMapper) -> StateSpace -> QLearner -> action.

The package is layered; a module imports only from its own layer or the ones below it
(tests/python/test_layout.py checks this, and that no two modules import each other):

1. ``_core``: the C++ module.
2. ``io`` (run-folder files, atomic writes, CSV, mazes by name or file, ROS maps) and
   ``analysis`` (IQM, bootstrap intervals, moving averages, run summaries, the shared
   constants, GTSOM measures and the GTSOM's test streams): plain values in and out.
3. ``config``: :class:`Config`, its presets and the field reflection under it.
4. ``plots``: figures and renders, from values (rows, agents, curves, worlds, recordings).
5. ``envs``: the Gymnasium environment ``gtsom_nav/Maze-v0`` and its registration.
6. ``experiments``: one run (``run``), where runs execute (``backends``), sweeps (``plan``,
   ``sweep``), the results report (``report``), the baselines (``baselines``), the demo.
7. ``cli``: the ``gtsom-nav`` command line.

This facade sits above them all. Importing it loads the C++ module, the config and the io
layer, and registers the environment (at once if Gymnasium is loaded, else when it is
imported); numpy, Gymnasium, the sweep, report and plotting machinery (and matplotlib) load
on first use: ``gtsom_nav.run_sweep``, ``gtsom_nav.run_experiment`` and the ROS map readers
are resolved lazily.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from gtsom_nav._core import (
    NO_STATE,
    Action,
    Agent,
    AgentParams,
    AgentStep,
    AnchorMode,
    Bounds,
    EdgeAging,
    EpisodeRecord,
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
    MapperEpisodeRecord,
    MapperUpdate,
    Maze,
    OccupancyGrid,
    Odometry,
    Outcome,
    PlanningOrder,
    Pose2D,
    QLearner,
    QLearnerParams,
    RangeScan,
    RemovalGuard,
    RewardMode,
    Segment,
    StateInfo,
    StateObservation,
    StateQuery,
    StateSpace,
    StateSpaceKind,
    StateSpaceParams,
    StimulusMode,
    World,
    WorldBatch,
    WorldParams,
    WorldStep,
    __version__,
    evaluate,
    evaluation_seed,
    forward_blocked,
    make_state_space,
)
from gtsom_nav.config import Config, ConfigError
from gtsom_nav.envs import register_envs_when_imported
from gtsom_nav.io.mazes import load_maze

if TYPE_CHECKING:
    from gtsom_nav.experiments.run import run_experiment
    from gtsom_nav.experiments.sweep import run_sweep
    from gtsom_nav.io.ros_map import maze_from_ros_map, read_ros_map

# Gymnasium >= 1.0 does not auto-load plugins: importing gtsom_nav registers the env, now if
# Gymnasium is loaded, else when it is imported (it and numpy cost ~0.15 s: a run needs neither).
register_envs_when_imported()

#: Names resolved on first use (module __getattr__), with the module that defines each.
_LAZY = {
    "maze_from_ros_map": "gtsom_nav.io.ros_map",
    "read_ros_map": "gtsom_nav.io.ros_map",
    "run_experiment": "gtsom_nav.experiments.run",
    "run_sweep": "gtsom_nav.experiments.sweep",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'gtsom_nav' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *_LAZY})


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
    "EdgeAging",
    "EpisodeRecord",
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
    "MapperEpisodeRecord",
    "MapperUpdate",
    "Maze",
    "OccupancyGrid",
    "Odometry",
    "Outcome",
    "PlanningOrder",
    "Pose2D",
    "QLearner",
    "QLearnerParams",
    "RangeScan",
    "RemovalGuard",
    "RewardMode",
    "Segment",
    "StateInfo",
    "StateObservation",
    "StateQuery",
    "StateSpace",
    "StateSpaceKind",
    "StateSpaceParams",
    "StimulusMode",
    "World",
    "WorldBatch",
    "WorldParams",
    "WorldStep",
    "__version__",
    "evaluate",
    "evaluation_seed",
    "forward_blocked",
    "load_maze",
    "make_state_space",
    "maze_from_ros_map",
    "read_ros_map",
    "run_experiment",
    "run_sweep",
]
