"""Hostile inputs to the readers, the mapper and the maze builder: each case once crashed the
interpreter, ran without bound, or read a wrong value, and is now refused with a message that
names what was wrong (docs/robustness.md). Cases that used to crash run in a child process,
so that a crash fails the test instead of killing pytest."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import gtsom_nav as gn
from gtsom_nav import _core
from gtsom_nav.experiments.replay import tum_lines, tum_stamp
from gtsom_nav.io.ros_map import MAX_MAP_YAML_BYTES, read_ros_map
from gtsom_nav.io.scan_log import yaw_from_quaternion


def run_child(code: str, timeout: float = 120) -> subprocess.CompletedProcess:
    """``code`` in a fresh interpreter: a segfault is a return code, not a dead pytest."""
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(code)],
        capture_output=True,
        text=True,
        timeout=timeout,
    )


# ---- the mapper's first scan ------------------------------------------------------------------


@pytest.mark.parametrize("ray, range_max", [(3000.0, 1e4), (300.0, 400.0), (1000.0, 1001.0)])
def test_a_first_scan_beyond_max_map_size_is_refused_not_a_segfault(ray, range_max):
    # Was SIGSEGV (3000 m rays), or a 12,240^2-cell grid (300 m): the reach check of a fresh
    # mapper took the initial extent only, not the sensor's range.
    child = run_child(
        f"""
        import numpy as np
        from gtsom_nav import GridMapper, GridMapperParams, Pose2D, RangeScan
        m = GridMapper(GridMapperParams(), seed=0)
        scan = RangeScan(np.full(16, {ray}), -np.pi, 2 * np.pi / 16, {range_max})
        try:
            m.reset_episode(Pose2D(0, 0, 0), scan)
        except ValueError as e:
            print("refused:", e)
        else:
            print("accepted", m.occupancy_grid().width)
        """
    )
    assert child.returncode == 0, child.stderr
    assert "refused:" in child.stdout and "max_map_size" in child.stdout, child.stdout


def test_a_fresh_mapper_still_takes_a_scan_within_max_map_size():
    m = gn.GridMapper(gn.GridMapperParams(), seed=0)
    reach = gn.GridMapperParams().max_map_size / 2 - 3.0  # + 2 m of growth slack: inside
    m.reset_episode(gn.Pose2D(0, 0, 0), gn.RangeScan(np.full(16, 3.0), -np.pi, np.pi / 8, reach))
    assert m.occupancy_grid().width * m.occupancy_grid().resolution <= 400.0


# ---- simplemaps -------------------------------------------------------------------------------


def write_simplemap(path, poses, ray=4.0, range_max=5.0, rays=32):
    scans = [
        gn.RangeScan(np.full(rays, ray), -np.pi / 2, np.pi / (rays - 1), range_max) for _ in poses
    ]
    _core.write_simplemap(str(path), scans, np.asarray(poses, dtype=float))
    return path


@pytest.mark.parametrize("shift", [1e7, 1e5, 1e4])
def test_a_simplemap_with_a_far_pose_is_refused_naming_the_file_and_the_pose(tmp_path, shift):
    # Was a segfault (+1e7 m), 19.5 GB and a 2,001,480 x 620 PGM (+1e5 m), or a map our own
    # reader then refused (+1e4 m): the grid grew to the far pose unbounded.
    path = write_simplemap(tmp_path / "far.simplemap", [(0, 0, 0), (1, 0, 0), (shift, 0, 0)])
    child = run_child(
        f"""
        from gtsom_nav.io.convert import convert
        try:
            convert({str(path)!r}, {str(tmp_path / "m.yaml")!r})
        except ValueError as e:
            print("refused:", e)
        """
    )
    assert child.returncode == 0, child.stderr
    assert "refused:" in child.stdout, child.stdout
    assert str(path) in child.stdout and "pose 2" in child.stdout, child.stdout
    assert not (tmp_path / "m.yaml").exists() and not (tmp_path / "m.pgm").exists()


def test_a_simplemap_within_the_bound_converts_and_reads_back(tmp_path):
    path = write_simplemap(tmp_path / "near.simplemap", [(0, 0, 0), (30, 0, 0), (30, 30, 1.0)])
    from gtsom_nav.io.convert import convert

    convert(path, tmp_path / "m.yaml")
    grid = read_ros_map(tmp_path / "m.yaml")
    assert grid.width * grid.height <= _core.MAX_GRID_CELLS
    assert (np.asarray(grid.probability) > 0.5).any()  # the 4 m echoes are walls


# ---- mazes of many walls ----------------------------------------------------------------------


def noise_map(tmp_path, side: int, seed: int = 0):
    from PIL import Image

    rng = np.random.default_rng(seed)
    pixels = np.where(rng.random((side, side)) < 0.5, 0, 254).astype(np.uint8)
    pixels[side // 2 - 3 : side // 2 + 3, side // 2 - 3 : side // 2 + 3] = 254
    pixels[side // 2 - 3 : side // 2 + 3, side // 2 + 6 : side // 2 + 12] = 254
    Image.fromarray(pixels, mode="L").save(tmp_path / "noise.pgm")
    c = side / 2 * 0.05
    (tmp_path / "noise.yaml").write_text(
        "image: noise.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\n"
        f"starts: [[{c}, {c}, 0.0]]\ngoal: [{c + 0.45}, {c}, 0.1]\n"
    )
    return tmp_path / "noise.yaml"


def test_a_noise_map_of_too_many_walls_is_refused_before_the_world_is_built(tmp_path):
    # A 4096^2 noise PGM (within MAX_GRID_CELLS) loaded as 8.39M walls and crashed World();
    # 1024^2 (524,288 walls) took 1 GB. Bounded: the count is refused as the outline is made.
    yaml_path = noise_map(tmp_path, 1024)
    child = run_child(
        f"""
        import gtsom_nav as gn
        from gtsom_nav.io.ros_map import maze_from_ros_map
        try:
            maze = maze_from_ros_map({str(yaml_path)!r}, robot_radius=0.0)
            gn.World(maze, gn.WorldParams(), seed=0)
            print("accepted", len(maze.walls))
        except ValueError as e:
            print("refused:", e)
        """
    )
    assert child.returncode == 0, child.stderr
    assert "refused:" in child.stdout and "walls" in child.stdout, child.stdout
    assert str(yaml_path) in child.stdout


def test_a_maze_given_too_many_walls_directly_is_refused():
    n = (1 << 18) + 1
    walls = [
        ((float(i % 512), float(i // 512)), (i % 512 + 0.5, float(i // 512))) for i in range(n)
    ]
    with pytest.raises(ValueError, match="walls, more than the 262144"):
        gn.Maze(walls, [(0.25, -0.5, 0.0)], (300.0, 300.0), robot_radius=0.0)


def test_the_packaged_real_map_is_far_below_the_wall_bound():
    from gtsom_nav.io.mazes import load_maze

    assert 32 * len(load_maze("faculty").walls) < 1 << 18  # 6,486 walls


# ---- map YAML size ----------------------------------------------------------------------------


def test_a_map_yaml_beyond_the_size_bound_is_refused_before_parsing(tmp_path):
    # A 4 MB YAML (a long list under an unused key) took 47 s and 1.5 GB to parse.
    from PIL import Image

    Image.fromarray(np.full((8, 8), 254, dtype=np.uint8), mode="L").save(tmp_path / "m.pgm")
    body = "image: m.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nunused: ["
    filler = ", ".join(["1"] * (MAX_MAP_YAML_BYTES // 3 + 10))
    (tmp_path / "m.yaml").write_text(body + filler + "]\n")
    with pytest.raises(ValueError, match="larger than MAX_MAP_YAML_BYTES"):
        read_ros_map(tmp_path / "m.yaml")
    (tmp_path / "ok.yaml").write_text(body + "1]\n")
    assert read_ros_map(tmp_path / "ok.yaml").width == 8
    assert MAX_MAP_YAML_BYTES >= 100 * len((gn.io.mazes.packaged_maze_path("faculty")).read_bytes())


# ---- stamps, quaternions ----------------------------------------------------------------------


@pytest.mark.parametrize(
    "ns, text",
    [
        (-4_500_000_000, "-4.500000000"),
        (-1, "-0.000000001"),
        (-1_000_000_000, "-1.000000000"),
        (0, "0.000000000"),
        (1_700_000_000_123_456_789, "1700000000.123456789"),
    ],
)
def test_tum_stamps_before_1970_keep_their_value(ns, text):
    # divmod of a negative stamp wrote -5.500000000 and -1.999999999.
    assert tum_stamp(ns) == text
    line = tum_lines(np.array([ns]), np.zeros((1, 3)))
    assert line.split()[0] == text


@pytest.mark.parametrize("q", [(0, 0, 0, 0), (0, 0, 0, 0.5), (0, 0, 2, 0), (np.nan, 0, 0, 1)])
def test_a_quaternion_that_is_not_a_rotation_is_refused(q):
    # The zero quaternion read as yaw 0.
    with pytest.raises(ValueError, match="not a rotation"):
        yaw_from_quaternion(*q)


def test_unit_quaternions_still_read():
    assert yaw_from_quaternion(0, 0, 0, 1) == 0.0
    assert yaw_from_quaternion(0.0, 0.0, np.sin(0.5), np.cos(0.5)) == pytest.approx(1.0)


# ---- actions ----------------------------------------------------------------------------------


def test_a_uint64_action_beyond_int64_is_reported_as_given():
    # 2**64 - 1 was cast to int64 and reported as "got -1".
    batch = gn.WorldBatch(gn.Maze.builtin("cross"), 2, gn.WorldParams(), seed=0)
    batch.reset(np.ones(2, dtype=np.int64))
    with pytest.raises(ValueError, match="got 18446744073709551615"):
        batch.step(np.array([2**64 - 1, 0], dtype=np.uint64))
