"""gtsom-nav: robot navigation with a growing temporal self-organizing map (GTSOM), an
occupancy grid and reinforcement learning, after Menegaz & Engel.

The C++ core lives in :mod:`gtsom_nav._core`; this package re-exports it with a Pythonic
facade. Data flows World -> (Gtsom, GridMapper) -> StateSpace -> QLearner -> action.
"""

from gtsom_nav._core import (
    AnchorMode,
    GridStateSpace,
    Gtsom,
    GtsomParams,
    GtsomStateSpace,
    GtsomStep,
    make_state_identifier,
    NO_STATE,
    Odometry,
    Pose2D,
    QLearner,
    QLearnerParams,
    RewardMode,
    StateIdentifier,
    StateInfo,
    StateObservation,
    StateQuery,
    StateSpaceKind,
    StateSpaceParams,
    StimulusMode,
    __version__,
)
from gtsom_nav.config import Config, ConfigError

__all__ = [
    "AnchorMode",
    "GridStateSpace",
    "Gtsom",
    "GtsomParams",
    "GtsomStateSpace",
    "GtsomStep",
    "make_state_identifier",
    "NO_STATE",
    "Odometry",
    "Pose2D",
    "QLearner",
    "QLearnerParams",
    "RewardMode",
    "StateIdentifier",
    "StateInfo",
    "StateObservation",
    "StateQuery",
    "StateSpaceKind",
    "StateSpaceParams",
    "StimulusMode",
    "__version__",
    "Config",
    "ConfigError",
]
