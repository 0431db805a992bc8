"""A maze by name or file: the one lookup of ``run.maze``, ``--maze`` and the env's ``maze``.

Built-in names are the C++ mazes (``Maze.builtin_names()``: drawn in code) and the packaged
maps (:data:`PACKAGED_MAZES`: ROS map_server maps shipped in ``gtsom_nav/data/mazes/``, read
with :func:`~gtsom_nav.io.ros_map.maze_from_ros_map` under their name, the YAML's own keys
saying how: ``faculty``, the Malaga CS faculty building, issue 13). :func:`builtin_names`
lists both; ``gtsom-nav mazes``, ``load_maze`` and the env take either."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Union

from gtsom_nav._core import Maze

__all__ = ["PACKAGED_MAZES", "MazeSpec", "builtin_names", "load_maze", "packaged_maze_path"]

#: Maps shipped as package data: name -> YAML file in gtsom_nav/data/mazes/ (tools/
#: make_faculty_map.py regenerates faculty's).
PACKAGED_MAZES: dict[str, str] = {"faculty": "faculty.yaml"}


def packaged_maze_path(name: str) -> Path:
    """The YAML file of a packaged maze (KeyError for another name)."""
    return Path(__file__).resolve().parent.parent / "data" / "mazes" / PACKAGED_MAZES[name]


def builtin_names() -> list[str]:
    """Every built-in maze name, sorted: the C++ mazes and the packaged maps."""
    return sorted({*Maze.builtin_names(), *PACKAGED_MAZES})


#: What names a maze: a Maze, a built-in name, an ASCII maze (text with newlines, or a file),
#: or a ROS map_server YAML file.
MazeSpec = Union[Maze, str, "os.PathLike[str]"]


def load_maze(spec: MazeSpec) -> Maze:
    """A maze from a :class:`Maze` (returned as is), a built-in name (:func:`builtin_names`:
    ``Maze.builtin_names()`` and the packaged maps), ASCII maze text (a str with newlines), an
    ASCII maze file (named after its stem) or a ROS map_server YAML (``.yaml``/``.yml``, see
    :func:`~gtsom_nav.io.ros_map.maze_from_ros_map`). Raises ValueError naming the spec,
    TypeError for something else."""
    if isinstance(spec, Maze):
        return spec
    if not isinstance(spec, (str, os.PathLike)):
        raise TypeError(
            f"maze: expected a Maze, a built-in name or a path, got {type(spec).__name__}"
        )
    text = os.fspath(spec)
    if isinstance(spec, str) and text in Maze.builtin_names():
        return Maze.builtin(text)
    if isinstance(spec, str) and text in PACKAGED_MAZES:
        from gtsom_nav.io.ros_map import maze_from_ros_map

        return maze_from_ros_map(packaged_maze_path(text), name=text)
    if "\n" in text:
        return Maze.from_ascii(text)
    path = Path(text)
    if path.suffix.lower() in (".yaml", ".yml"):
        from gtsom_nav.io.ros_map import maze_from_ros_map  # numpy, yaml: on first use

        return maze_from_ros_map(text)
    if path.is_file():
        # The C++ file reader: errors name the file (bytes that are not UTF-8 included: they
        # are refused as unknown characters), and the maze is named after its stem.
        return Maze.from_ascii(path)
    raise ValueError(
        f"maze {text!r}: not a built-in ({', '.join(builtin_names())}) nor an existing "
        "file (.txt ASCII maze or .yaml ROS map)"
    )
