"""Real buildings as worlds (issue 13, item 4): the faculty building of MRPT's simplemap as a
built-in maze (unknown space as wall, a task across the building), reproducible from MRPT's
data, and a robot with a real scanner's geometry in it."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

import gtsom_nav
from gtsom_nav.io.mazes import BUILDING_MAPS, building_names, load_maze
from gtsom_nav.io.ros_map import maze_from_ros_map, read_ros_map, write_ros_map

REPO = Path(__file__).resolve().parents[2]


def tool():
    spec = importlib.util.spec_from_file_location(
        "make_building_maps", REPO / "tools" / "make_building_maps.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_shipped_faculty_map_is_what_the_tool_makes_from_mrpts_simplemap(tmp_path):
    yaml_path = tool().make_faculty(Path("/usr/share/mrpt/datasets"), tmp_path)
    shipped = BUILDING_MAPS["faculty"]
    assert yaml_path.read_bytes() == shipped.read_bytes()
    png = shipped.with_suffix(".png")
    assert (tmp_path / "faculty.png").read_bytes() == png.read_bytes()


def test_faculty_is_a_builtin_maze_with_a_task_across_the_building():
    assert "faculty" in building_names()
    maze = load_maze("faculty")
    assert maze.name == "faculty"
    assert len(maze.walls) > 5000  # thousands of wall segments: a real building
    b = maze.bounds
    assert b.max_x - b.min_x > 90 and b.max_y - b.min_y > 90
    (start,) = maze.starts
    assert math.hypot(maze.goal.x - start.x, maze.goal.y - start.y) > 25.0


def test_unknown_space_is_wall_from_the_yaml_key():
    path = BUILDING_MAPS["faculty"]
    as_wall = maze_from_ros_map(path)  # the YAML says unknown_is_wall: true
    as_free = maze_from_ros_map(path, unknown_is_wall=False)
    # Unknown space outlined as walls: many more segments than the occupied cells alone.
    assert len(as_wall.walls) > 2 * len(as_free.walls)
    assert len(maze_from_ros_map(path, unknown_is_wall=True).walls) == len(as_wall.walls)


def test_a_bad_unknown_is_wall_key_is_refused_naming_it(tmp_path):
    grid = read_ros_map(BUILDING_MAPS["faculty"])
    write_ros_map(grid, tmp_path / "b.yaml", starts=[(-22.0, -10.0, 0.0)], goal=(8.0, -14.0))
    text = (tmp_path / "b.yaml").read_text() + "unknown_is_wall: maybe\n"
    (tmp_path / "b.yaml").write_text(text)
    with pytest.raises(ValueError, match=r"b\.yaml: key 'unknown_is_wall' must be true or false"):
        maze_from_ros_map(tmp_path / "b.yaml")


def test_png_and_pgm_ros_maps_read_back_the_same(tmp_path):
    grid = read_ros_map(BUILDING_MAPS["faculty"])
    write_ros_map(grid, tmp_path / "a.yaml")
    write_ros_map(grid, tmp_path / "b.yaml", image_format="png")
    a, b = read_ros_map(tmp_path / "a.yaml"), read_ros_map(tmp_path / "b.yaml")
    assert np.array_equal(a.probability, b.probability)
    assert np.array_equal(a.probability, grid.probability)
    with pytest.raises(ValueError, match="image_format must be 'pgm' or 'png'"):
        write_ros_map(grid, tmp_path / "c.yaml", image_format="jpg")


def test_a_robot_with_a_real_scanner_in_the_faculty():
    params = gtsom_nav.WorldParams(n_rays=181, fov=math.pi, range_max=20.0)
    world = gtsom_nav.World(load_maze("faculty"), params=params, seed=0)
    world.reset()
    scan = world.last_step.scan
    assert len(scan) == 181
    assert scan.angle_min == pytest.approx(-math.pi / 2)
    r = scan.ranges
    assert (r < 20.0).sum() > 90  # walls within 20 m over half the field of view
    for _ in range(8):  # turning on the spot: no collision
        step = world.step(0)
    assert step.outcome == gtsom_nav.Outcome.running
