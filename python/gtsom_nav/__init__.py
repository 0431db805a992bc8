"""gtsom-nav: robot navigation with a growing temporal self-organizing map (GTSOM), an
occupancy grid and reinforcement learning, after Menegaz & Engel.

The C++ core lives in :mod:`gtsom_nav._core`; this package re-exports it with a Pythonic
facade. Data flows World -> (Gtsom, GridMapper) -> StateSpace -> QLearner -> action.
"""

from gtsom_nav._core import (
    Gtsom,
    GtsomParams,
    GtsomStep,
    Odometry,
    Pose2D,
    RemovalGuard,
    StimulusMode,
    __version__,
)

__all__ = [
    "Gtsom",
    "GtsomParams",
    "GtsomStep",
    "Odometry",
    "Pose2D",
    "RemovalGuard",
    "StimulusMode",
    "__version__",
]
