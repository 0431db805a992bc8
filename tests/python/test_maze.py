"""Maze from Python: built-ins, ASCII text and files, ROS map_server maps, and every bad input."""

import math
import pickle

import numpy as np
import pytest
import yaml
from PIL import Image

import gtsom_nav
from gtsom_nav import Goal, Maze, Pose2D, Segment


def test_builtins():
    names = Maze.builtin_names()
    assert names == sorted(names)
    assert {"cross", "t_maze", "corridor", "labyrinth"} <= set(names)
    for n in names:
        m = Maze.builtin(n)
        assert m.name == n
        assert len(m.walls) > 0 and len(m.starts) > 0
    with pytest.raises(ValueError, match=r"unknown built-in maze 'maze9'.*cross"):
        Maze.builtin("maze9")


def test_cross_geometry():
    m = Maze.builtin("cross")
    assert tuple(m.bounds) == (-4.0, -4.0, 4.0, 4.0)
    assert tuple(m.goal) == (0.0, 3.5, 0.3)
    assert len(m.starts) == 3
    for s in m.starts:
        assert math.hypot(s.x, s.y) == pytest.approx(3.5)
        # facing the centre
        assert math.cos(s.theta) == pytest.approx(-s.x / 3.5, abs=1e-12)
        assert math.sin(s.theta) == pytest.approx(-s.y / 3.5, abs=1e-12)
    w = m.walls_array()
    assert w.shape == (12, 4) and w.dtype == np.float64
    assert m.clearance(0.0, 0.0) == pytest.approx(math.sqrt(0.5))


def test_walls_array_is_a_copy():
    m = Maze.builtin("cross")
    w = m.walls_array()
    w[:] = 0
    assert m.walls_array()[0, 0] == -4.0
    m.goal.radius = 5.0  # a copy: the validated maze cannot be changed
    m.starts[0].x = 0.0
    assert m.goal.radius == 0.3 and m.starts[0].x == 3.5


def test_constructor_accepts_arrays_tuples_and_objects():
    c = Maze.builtin("cross")
    a = Maze(c.walls_array(), [(3.5, 0.0, math.pi)], (0.0, 3.5), name="mine")
    b = Maze(c.walls, [Pose2D(3.5, 0.0, math.pi)], Goal(0.0, 3.5, 0.3), name="mine")
    assert np.array_equal(a.walls_array(), b.walls_array())
    assert a.goal == b.goal
    assert a.walls[0] == Segment((-4.0, 0.5), (-0.5, 0.5))
    assert "mine" in repr(a)


def test_constructor_errors():
    c = Maze.builtin("cross")
    w = c.walls_array()
    with pytest.raises(ValueError, match="no wall"):
        Maze(np.zeros((0, 4)), c.starts, c.goal)
    with pytest.raises(ValueError, match="no start"):
        Maze(w, [], c.goal)
    with pytest.raises(ValueError, match=r"shape \(N, 4\)"):
        Maze(np.zeros((3, 3)), c.starts, c.goal)
    with pytest.raises(TypeError, match="starts"):
        Maze(w, "abc", c.goal)
    with pytest.raises(ValueError, match=r"starts\[0\]"):
        Maze(w, [(1.0,)], c.goal)
    with pytest.raises(ValueError, match=r"goal at .* outside"):
        Maze(w, c.starts, (0.0, 9.0))
    with pytest.raises(ValueError, match=r"start 0 .*\(0\.1 m away"):
        Maze(w, [(2.0, 0.4, 0.0)], c.goal)
    far = np.vstack([w, [[0.0, 0.0, 1e39, 0.0]]])
    with pytest.raises(ValueError, match="wall 12 lies beyond 100000 m"):
        Maze(far, c.starts, c.goal)
    cut = np.vstack([w, [[-0.5, 2.0, 0.5, 2.0]]])
    with pytest.raises(ValueError, match="unreachable from start 0"):
        Maze(cut, c.starts, c.goal)


def test_pickle_round_trip():
    m = Maze.builtin("labyrinth")
    m2 = pickle.loads(pickle.dumps(m))
    assert np.array_equal(m.walls_array(), m2.walls_array())
    assert m2.goal == m.goal and m2.name == m.name
    assert [tuple(s) for s in m2.starts] == [tuple(s) for s in m.starts]


ROOM = "#######\n#S...G#\n#######\n"


def test_ascii_text_and_frame():
    m = Maze.from_ascii(ROOM, cell_size=0.5)
    assert tuple(m.bounds) == (0.0, 0.0, 3.5, 1.5)
    (s,) = m.starts
    assert (s.x, s.y, s.theta) == (0.75, 0.75, 0.0)
    assert (m.goal.x, m.goal.y) == (2.75, 0.75)
    assert len(m.walls) == 8  # outer and inner outline, merged


def test_ascii_file_and_pathlike(tmp_path):
    p = tmp_path / "room.txt"
    p.write_text(ROOM)
    for arg in (p, str(p)):
        m = Maze.from_ascii(arg)
        assert m.name == "room"
        assert len(m.walls) == 8
    assert Maze.from_ascii(p, name="other").name == "other"
    with pytest.raises(FileNotFoundError, match="maze file not found"):
        Maze.from_ascii(tmp_path / "missing.txt")
    with pytest.raises(FileNotFoundError):
        Maze.from_ascii("no newline here, so a path")
    with pytest.raises(TypeError):
        Maze.from_ascii(42)


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("#####\n#S.G#\n##x##\n", r"maze\.txt:3:3: unknown character 'x'"),
        ("#####\n#..G#\n#####\n", r"maze\.txt: no start"),
        ("#####\n#S..#\n#####\n", r"maze\.txt: no goal"),
        ("#####\n#SG.#\n#.G.#\n#####\n", r"maze\.txt:3:3: a second goal .* line 2, column 3"),
        ("#######\n#S.#.G#\n#######\n", r"maze\.txt:2:6: goal is unreachable .* line 2, column 2"),
        ("####\n#S##\n##G#\n####\n", r"maze\.txt:3:3: goal is unreachable"),
        ("\n   \n\n", r"maze\.txt: empty maze"),
        ("S..G\n", r"maze\.txt: no wall"),
    ],
)
def test_ascii_file_errors_name_file_line_column(tmp_path, text, message):
    p = tmp_path / "maze.txt"
    p.write_text(text)
    with pytest.raises(ValueError, match=message):
        Maze.from_ascii(p)


def test_ascii_robot_size_and_arguments():
    with pytest.raises(ValueError, match=r"<text>:2:2: start does not fit a robot of radius 0.15"):
        Maze.from_ascii(ROOM, cell_size=0.25)
    Maze.from_ascii(ROOM, cell_size=0.25, robot_radius=0.1)  # a smaller robot fits
    with pytest.raises(ValueError, match="cell_size"):
        Maze.from_ascii(ROOM, cell_size=-1.0)
    with pytest.raises(ValueError, match="goal_radius"):
        Maze.from_ascii(ROOM, goal_radius=0.0)


# ---- ROS map_server maps ---------------------------------------------------------------


def write_map(tmp_path, pixels, name="map", fmt="pgm", **yaml_keys):
    """A map_server map: `pixels` is a uint8 image (rows top to bottom)."""
    image = f"{name}.{fmt}"
    Image.fromarray(np.asarray(pixels, dtype=np.uint8)).save(tmp_path / image)
    doc = {
        "image": image,
        "resolution": 0.1,
        "origin": [-1.0, 2.0, 0.0],
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
    }
    doc.update(yaml_keys)
    doc = {k: v for k, v in doc.items() if v is not None}
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def room_pixels(w=30, h=10):
    """A room of w x h pixels: black (0) border one pixel thick, white (254) inside."""
    px = np.full((h, w), 254, dtype=np.uint8)
    px[0, :] = px[-1, :] = px[:, 0] = px[:, -1] = 0
    return px


def test_ros_map_walls_origin_and_keys(tmp_path):
    path = write_map(tmp_path, room_pixels(), starts=[[-0.5, 2.5, 0.0]], goal=[1.5, 2.5])
    m = Maze.from_ros_map(path)
    assert m.name == "map"
    # 30 x 10 pixels of 0.1 m from (-1, 2): the walls span x in [-1, 2], y in [2, 3].
    assert tuple(m.bounds) == pytest.approx((-1.0, 2.0, 2.0, 3.0))
    assert len(m.walls) == 8  # runs merged: outer and inner rectangle, 4 sides each
    assert m.clearance(0.5, 2.5) == pytest.approx(0.4)
    assert tuple(m.goal) == pytest.approx((1.5, 2.5, 0.3))
    # Arguments win over the YAML keys.
    m2 = gtsom_nav.maze_io.from_ros_map(path, starts=[(0.0, 2.5, 1.0)], goal=(1.0, 2.5, 0.2))
    assert m2.starts[0].theta == 1.0 and m2.goal.radius == 0.2


def test_ros_map_png_negate_and_modes(tmp_path):
    inverted = 255 - room_pixels()
    path = write_map(
        tmp_path, inverted, fmt="png", negate=1, starts=[[-0.5, 2.5, 0.0]], goal=[1.5, 2.5]
    )
    assert len(Maze.from_ros_map(path).walls) == 8
    # Grey (unknown) pixels across the room: free by default, a wall on request.
    px = room_pixels()
    px[:, 15] = 128
    path = write_map(tmp_path, px, name="grey", starts=[[-0.5, 2.5, 0.0]], goal=[1.5, 2.5])
    Maze.from_ros_map(path)
    with pytest.raises(ValueError, match="unreachable"):
        Maze.from_ros_map(path, unknown_is_wall=True)
    # raw: the pixel value is the occupancy in percent.
    raw = np.where(room_pixels() == 0, 100, 0)
    path = write_map(
        tmp_path, raw, name="raw", mode="raw", starts=[[-0.5, 2.5, 0.0]], goal=[1.5, 2.5]
    )
    assert len(Maze.from_ros_map(path).walls) == 8


def test_ros_map_start_and_goal_errors(tmp_path):
    px = room_pixels()
    path = write_map(tmp_path, px)
    with pytest.raises(ValueError, match=r"map\.yaml: no starts"):
        Maze.from_ros_map(path)
    with pytest.raises(ValueError, match=r"map\.yaml: no goal"):
        Maze.from_ros_map(path, starts=[(-0.5, 2.5, 0.0)])
    with pytest.raises(ValueError, match=r"map\.yaml: start 0 .* inside a wall"):
        Maze.from_ros_map(path, starts=[(-0.95, 2.5, 0.0)], goal=(1.5, 2.5))
    with pytest.raises(ValueError, match=r"map\.yaml: start 0 .* outside the map"):
        Maze.from_ros_map(path, starts=[(-5.0, 2.5, 0.0)], goal=(1.5, 2.5))
    with pytest.raises(ValueError, match=r"map\.yaml: goal .* outside the map"):
        Maze.from_ros_map(path, starts=[(-0.5, 2.5, 0.0)], goal=(9.0, 2.5))
    with pytest.raises(ValueError, match=r"map\.yaml: start 0 .* too close"):
        Maze.from_ros_map(path, starts=[(-0.5, 2.15, 0.0)], goal=(1.5, 2.5))
    px[:, 15] = 0  # a wall across the room
    path = write_map(tmp_path, px, name="split")
    with pytest.raises(ValueError, match=r"split\.yaml: goal .* unreachable from start 0"):
        Maze.from_ros_map(path, starts=[(-0.5, 2.5, 0.0)], goal=(1.5, 2.5))


@pytest.mark.parametrize(
    ("keys", "message"),
    [
        ({"resolution": 0}, r"key 'resolution' must be > 0"),
        ({"resolution": -0.05}, r"key 'resolution' must be > 0"),
        ({"resolution": "fine"}, r"key 'resolution' must be a finite number"),
        ({"resolution": None}, r"missing required key 'resolution'"),
        ({"image": None}, r"missing required key 'image'"),
        ({"origin": None}, r"missing required key 'origin'"),
        ({"origin": [0, 0]}, r"key 'origin'"),
        ({"negate": 2}, r"key 'negate' must be 0 or 1"),
        ({"occupied_thresh": 1.5}, r"key 'occupied_thresh' must be in \[0, 1\]"),
        ({"free_thresh": -0.1}, r"key 'free_thresh' must be in \[0, 1\]"),
        ({"free_thresh": 0.7}, r"key 'free_thresh' \(0.7\) must be below 'occupied_thresh'"),
        ({"mode": "fancy"}, r"key 'mode' must be one of trinary, scale, raw"),
        ({"starts": [[0, 0]]}, r"key 'starts' item 0"),
        ({"starts": []}, r"key 'starts' must be a non-empty list"),
        ({"goal": "north"}, r"key 'goal'"),
    ],
)
def test_ros_map_bad_keys(tmp_path, keys, message):
    base = {"starts": [[-0.5, 2.5, 0.0]], "goal": [1.5, 2.5]}
    base.update(keys)
    path = write_map(tmp_path, room_pixels(), **base)
    with pytest.raises(ValueError, match=r"map\.yaml: " + message):
        Maze.from_ros_map(path)


def test_ros_map_file_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        Maze.from_ros_map(tmp_path / "none.yaml")
    path = write_map(tmp_path, room_pixels(), image="gone.pgm")
    with pytest.raises(FileNotFoundError, match=r"map\.yaml: key 'image': image file not found"):
        Maze.from_ros_map(path, starts=[(-0.5, 2.5, 0.0)], goal=(1.5, 2.5))
    (tmp_path / "junk.pgm").write_bytes(b"this is not an image")
    path = write_map(tmp_path, room_pixels(), image="junk.pgm")
    with pytest.raises(ValueError, match=r"map\.yaml: key 'image': cannot read"):
        Maze.from_ros_map(path, starts=[(-0.5, 2.5, 0.0)], goal=(1.5, 2.5))
    bad = tmp_path / "bad.yaml"
    bad.write_text("image: map.pgm\nresolution: [0.1\norigin: [0, 0, 0]\n")
    with pytest.raises(ValueError, match=r"bad\.yaml:\d+:\d+: malformed YAML"):
        Maze.from_ros_map(bad)
    listy = tmp_path / "list.yaml"
    listy.write_text("- 1\n- 2\n")
    with pytest.raises(ValueError, match=r"list\.yaml: expected a YAML mapping"):
        Maze.from_ros_map(listy)


def test_occupancy_array_directly():
    grid = room_pixels() == 0
    m = Maze.from_occupancy(grid, 0.1, (0.0, 0.0, 0.0), [(0.5, 0.5, 0.0)], (2.5, 0.5))
    assert tuple(m.bounds) == pytest.approx((0.0, 0.0, 3.0, 1.0))
    with pytest.raises(ValueError, match="2-D"):
        Maze.from_occupancy(grid.ravel(), 0.1, (0, 0, 0), [(0.5, 0.5, 0.0)], (2.5, 0.5))
