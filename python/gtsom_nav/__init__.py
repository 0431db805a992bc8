"""gtsom-nav: robot navigation with a growing temporal self-organizing map (GTSOM), an
occupancy grid and reinforcement learning, after Menegaz & Engel.

The C++ core lives in :mod:`gtsom_nav._core`; this package re-exports it with a Pythonic
facade. Data flows World -> (Gtsom, GridMapper) -> StateSpace -> QLearner -> action.
"""

from gtsom_nav._core import (
    EpisodeStats,
    GridMapper,
    GridMapperParams,
    Gtsom,
    GtsomParams,
    GtsomStep,
    IcpParams,
    LocalizationMode,
    MapAccuracy,
    MapperUpdate,
    MclParams,
    OccupancyGrid,
    Odometry,
    OdometryNoise,
    Pose2D,
    RemovalGuard,
    StimulusMode,
    __version__,
)
from gtsom_nav.ros_map import read_ros_map

__all__ = [
    "EpisodeStats",
    "GridMapper",
    "GridMapperParams",
    "Gtsom",
    "GtsomParams",
    "GtsomStep",
    "IcpParams",
    "LocalizationMode",
    "MapAccuracy",
    "MapperUpdate",
    "MclParams",
    "OccupancyGrid",
    "Odometry",
    "OdometryNoise",
    "Pose2D",
    "RemovalGuard",
    "StimulusMode",
    "__version__",
    "read_ros_map",
]
