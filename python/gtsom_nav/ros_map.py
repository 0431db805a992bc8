"""ROS map_server maps (YAML + PGM/PNG image) as :class:`gtsom_nav.OccupancyGrid`.

:meth:`GridMapper.save_ros_map` writes them (C++); :func:`read_ros_map` reads one back as an
occupancy grid, for instance to give a map saved by an earlier run to the ``mcl`` mode::

    mapper.save_ros_map("runs/cross/map.yaml")
    prior = read_ros_map("runs/cross/map.yaml")
    mcl = GridMapper(GridMapperParams(mode="mcl"), seed=1, prior_map=prior)

The file is read and checked by :func:`gtsom_nav.maze_io.read_ros_map_layers`, the same reader
``Maze.from_ros_map`` uses (every map_server key; errors name the file and the key or line).
Each pixel becomes a probability: trinary maps (the default) 1.0 where occupied, 0.0 where
free, 0.5 where unknown; ``scale`` maps keep the pixel's own occupancy p where unknown; ``raw``
maps take v / 100 (0.5 above 100). The origin's yaw must be 0: an OccupancyGrid is axis-aligned.
"""

from __future__ import annotations

import os

import numpy as np

from gtsom_nav._core import OccupancyGrid
from gtsom_nav.maze_io import read_ros_map_layers

__all__ = ["read_ros_map", "read_ros_map_yaml"]


def read_ros_map_yaml(yaml_path: str | os.PathLike) -> dict:
    """The keys of a map_server YAML file, checked, with its image read (see
    :func:`~gtsom_nav.maze_io.read_ros_map_layers`; this returns its ``doc``)."""
    return read_ros_map_layers(yaml_path)["doc"]


def read_ros_map(yaml_path: str | os.PathLike) -> OccupancyGrid:
    """Read a map_server map as an OccupancyGrid (row 0 at the lowest y, as the grid's)."""
    m = read_ros_map_layers(yaml_path)
    x, y, yaw = m["origin"]
    if yaw != 0.0:
        raise ValueError(
            f"{m['source']}: key 'origin': a rotated origin (yaw {yaw}) is not supported for an "
            "occupancy grid"
        )
    if m["mode"] == "raw":
        prob = m["occupancy"]
    else:
        unknown = m["occupancy"] if m["mode"] == "scale" else 0.5
        prob = np.where(m["occupied"], 1.0, np.where(m["free"], 0.0, unknown))
    # Image rows run from the top (highest y) down; the grid's row 0 is the lowest y.
    return OccupancyGrid(
        np.ascontiguousarray(prob[::-1], dtype=np.float64), m["resolution"], (x, y)
    )
