"""gtsom-nav: robot navigation with a growing temporal self-organizing map (GTSOM), an
occupancy grid and reinforcement learning, after Menegaz & Engel.

The C++ core lives in :mod:`gtsom_nav._core`; this package re-exports it with a Pythonic
facade. Data flows World -> (Gtsom, GridMapper) -> StateSpace -> QLearner -> action.
"""

from gtsom_nav._core import (
    NO_STATE,
    AnchorMode,
    GridStateSpace,
    Gtsom,
    GtsomParams,
    GtsomStateSpace,
    GtsomStep,
    Odometry,
    Pose2D,
    QLearner,
    QLearnerParams,
    RemovalGuard,
    RewardMode,
    StateIdentifier,
    StateInfo,
    StateObservation,
    StateQuery,
    StateSpaceKind,
    StateSpaceParams,
    StimulusMode,
    __version__,
    make_state_identifier,
)
from gtsom_nav.config import Config, ConfigError

__all__ = [
    "NO_STATE",
    "AnchorMode",
    "Config",
    "ConfigError",
    "GridStateSpace",
    "Gtsom",
    "GtsomParams",
    "GtsomStateSpace",
    "GtsomStep",
    "Odometry",
    "Pose2D",
    "QLearner",
    "QLearnerParams",
    "RemovalGuard",
    "RewardMode",
    "StateIdentifier",
    "StateInfo",
    "StateObservation",
    "StateQuery",
    "StateSpaceKind",
    "StateSpaceParams",
    "StimulusMode",
    "__version__",
    "make_state_identifier",
]
