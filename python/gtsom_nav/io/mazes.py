"""A maze by name or file: the one lookup of ``run.maze``, ``--maze`` and the env's ``maze``.

Built-in names are the C++ mazes (``Maze._drawn_names()``: drawn in code) and the packaged
mazes (:data:`PACKAGED_MAZES`: files shipped in ``gtsom_nav/data/mazes/``, read by their
suffix under their suite name, not their file's stem):

- ASCII mazes (``.txt``, :meth:`Maze.from_ascii`'s format, 1 m cells like ``labyrinth``):
  ``four_rooms``, ``zigzag``, ``office``, ``large``, the maze suite's own;
- ROS map_server maps (``.yaml``, read with :func:`~gtsom_nav.io.ros_map.maze_from_ros_map`,
  the YAML's own keys saying how): ``faculty``, the Malaga CS faculty building.

:data:`SUITE` names the maze suite the results compare presets on, in order.
:func:`builtin_names` lists every built-in name (``Maze.builtin_names()`` is the same list);
``gtsom-nav mazes``, ``load_maze``, ``Maze.builtin`` and the env take any of them."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Union

from gtsom_nav._core import Maze

__all__ = [
    "PACKAGED_ASCII_CELL_SIZE",
    "PACKAGED_MAZES",
    "PACKAGED_MAZE_DIR",
    "SUITE",
    "MazeSpec",
    "builtin_names",
    "load_maze",
    "load_packaged_maze",
    "packaged_maze_path",
]

#: Where the packaged mazes live: the package data folder gtsom_nav/data/mazes/ (installed
#: with the package: the wheel takes every file under python/gtsom_nav).
PACKAGED_MAZE_DIR: Path = Path(__file__).resolve().parent.parent / "data" / "mazes"

#: Mazes shipped as package data: name -> file in :data:`PACKAGED_MAZE_DIR`, read by its
#: suffix (``.txt`` ASCII, ``.yaml`` ROS map). The ASCII files are the source (drawn by hand,
#: ``large`` from a seeded generator then kept as text); tools/make_faculty_map.py
#: regenerates faculty's map.
PACKAGED_MAZES: dict[str, str] = {
    "four_rooms": "four_rooms.txt",
    "zigzag": "zigzag.txt",
    "office": "office.txt",
    "large": "large.txt",
    "twin_junctions": "twin_junctions.txt",
    "faculty": "faculty.yaml",
}

#: Side of a cell of the packaged ASCII mazes, metres: 1 m, as the built-in labyrinth, so a
#: one-character corridor is 1 m wide for the 0.15 m robot.
PACKAGED_ASCII_CELL_SIZE = 1.0

#: The maze suite, in the order its tables list it: the C++ built-ins, the
#: packaged ASCII mazes, then the real building. Every name is a built-in name.
SUITE: tuple[str, ...] = (
    "cross",
    "t_maze",
    "corridor",
    "labyrinth",
    "four_rooms",
    "zigzag",
    "office",
    "large",
    "faculty",
)

#: Packaged mazes made for one study, not in the suite: ``twin_junctions`` (the temporal-memory
#: study) is meant for sensors cut to 1.5 m.
STUDY_MAZES: tuple[str, ...] = ("twin_junctions",)


def packaged_maze_path(name: str) -> Path:
    """The file of a packaged maze (KeyError for another name)."""
    return PACKAGED_MAZE_DIR / PACKAGED_MAZES[name]


def load_packaged_maze(name: str) -> Maze:
    """A packaged maze by name, read by its file's suffix and named ``name``. A file the
    reader refuses raises ValueError naming the maze and the reader's ``file:line:column``."""
    path = packaged_maze_path(name)
    try:
        if path.suffix.lower() in (".yaml", ".yml"):
            from gtsom_nav.io.ros_map import maze_from_ros_map  # numpy, yaml: on first use

            return maze_from_ros_map(path, name=name)
        return Maze.from_ascii(path, cell_size=PACKAGED_ASCII_CELL_SIZE, name=name)
    except ValueError as err:
        raise ValueError(f"packaged maze {name!r}: {err}") from err


def builtin_names() -> list[str]:
    """Every built-in maze name, sorted: the C++ mazes and the packaged mazes."""
    return sorted({*Maze._drawn_names(), *PACKAGED_MAZES})


#: What names a maze: a Maze, a built-in name, an ASCII maze (text with newlines, or a file),
#: or a ROS map_server YAML file.
MazeSpec = Union[Maze, str, "os.PathLike[str]"]


def load_maze(spec: MazeSpec) -> Maze:
    """A maze from a :class:`Maze` (returned as is), a built-in name (:func:`builtin_names`:
    the mazes drawn in C++ and the packaged mazes), ASCII maze text (a str with newlines), an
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
    if isinstance(spec, str) and text in Maze._drawn_names():
        return Maze.builtin(text)
    if isinstance(spec, str) and text in PACKAGED_MAZES:
        return load_packaged_maze(text)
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
