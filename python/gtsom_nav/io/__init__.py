"""Files on disk: run folders (:mod:`~gtsom_nav.io.run_folder`), atomic writes and CSV text
(:mod:`~gtsom_nav.io.files`), mazes by name or file (:mod:`~gtsom_nav.io.mazes`), ROS
map_server maps (:mod:`~gtsom_nav.io.ros_map`), recorded laser logs
(:mod:`~gtsom_nav.io.scan_log`: the ScanLog type; :mod:`~gtsom_nav.io.ros_bag`: ROS 1 and
ROS 2 bags through rosbags, the ``ros`` extra; :mod:`~gtsom_nav.io.logs`: any log by its
name) and the converter between MRPT's and ROS's formats (:mod:`~gtsom_nav.io.convert`).

The io layer sits just above :mod:`gtsom_nav._core` and imports nothing else of gtsom_nav.
The ROS map readers (numpy, yaml) load on first use; rosbags loads only when a bag is read
or written.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from gtsom_nav.io.files import LineAppender, atomic_write, csv_text, read_csv_rows
from gtsom_nav.io.mazes import load_maze

if TYPE_CHECKING:
    from gtsom_nav.io.ros_map import maze_from_ros_map, read_ros_map, read_ros_map_layers

_LAZY = ("maze_from_ros_map", "read_ros_map", "read_ros_map_layers")


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        from gtsom_nav.io import ros_map

        value = getattr(ros_map, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'gtsom_nav.io' has no attribute {name!r}")


__all__ = [
    "LineAppender",
    "atomic_write",
    "csv_text",
    "load_maze",
    "maze_from_ros_map",
    "read_csv_rows",
    "read_ros_map",
    "read_ros_map_layers",
]
