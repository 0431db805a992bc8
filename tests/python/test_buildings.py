"""The packaged faculty map: exactly what tools/make_faculty_map.py makes from MRPT's own
simplemap (so a reader can regenerate and check it), ROS maps written as PGM or PNG read back
alike, and a robot with a real scanner's geometry in the building."""

from __future__ import annotations

import math

import numpy as np
import pytest

import gtsom_nav
from conftest import load_script
from gtsom_nav.io.mazes import load_maze, packaged_maze_path
from gtsom_nav.io.ros_map import read_ros_map, write_ros_map


def tool():
    return load_script("tools/make_faculty_map.py")


def test_the_shipped_faculty_map_is_what_the_tool_makes_from_mrpts_simplemap(tmp_path):
    yaml_path = tool().make_faculty(tool().SIMPLEMAP, tmp_path)
    shipped = packaged_maze_path("faculty")
    assert yaml_path.read_bytes() == shipped.read_bytes()
    assert (tmp_path / "faculty.png").read_bytes() == shipped.with_suffix(".png").read_bytes()


def test_png_and_pgm_ros_maps_read_back_the_same(tmp_path):
    grid = read_ros_map(packaged_maze_path("faculty"))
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
    assert (scan.ranges < 20.0).sum() > 90  # walls within 20 m over half the field of view
    for _ in range(8):  # turning on the spot: no collision
        step = world.step(0)
    assert step.outcome == gtsom_nav.Outcome.running
