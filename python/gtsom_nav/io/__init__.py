"""Files on disk: run folders (:mod:`~gtsom_nav.io.run_folder`), atomic writes and CSV text
(:mod:`~gtsom_nav.io.files`), mazes by name or file (:mod:`~gtsom_nav.io.mazes`) and ROS
map_server maps (:mod:`~gtsom_nav.io.ros_map`).

The io layer sits just above :mod:`gtsom_nav._core` and imports nothing else of gtsom_nav.
"""

from gtsom_nav.io.files import atomic_write, csv_text, read_csv_rows
from gtsom_nav.io.mazes import load_maze
from gtsom_nav.io.ros_map import maze_from_ros_map, read_ros_map, read_ros_map_layers

__all__ = [
    "atomic_write",
    "csv_text",
    "load_maze",
    "maze_from_ros_map",
    "read_csv_rows",
    "read_ros_map",
    "read_ros_map_layers",
]
