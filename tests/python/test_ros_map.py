"""ROS map_server maps (gtsom_nav.io.ros_map): as mazes (maze_from_ros_map, the function
behind Maze.from_ros_map) and as occupancy grids (read_ros_map); every key checked, errors
naming the file and the key or line."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from PIL import Image

from conftest import room_pixels
from gtsom_nav import Maze
from gtsom_nav.io.ros_map import maze_from_ros_map, read_ros_map

# ---- as mazes ----------------------------------------------------------------------------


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


def test_ros_map_walls_origin_and_keys(tmp_path):
    path = write_map(tmp_path, room_pixels(), starts=[[-0.5, 2.5, 0.0]], goal=[1.5, 2.5])
    m = maze_from_ros_map(path)
    assert m.name == "map"
    # 30 x 10 pixels of 0.1 m from (-1, 2): the walls span x in [-1, 2], y in [2, 3].
    assert tuple(m.bounds) == pytest.approx((-1.0, 2.0, 2.0, 3.0))
    assert len(m.walls) == 8  # runs merged: outer and inner rectangle, 4 sides each
    assert m.clearance(0.5, 2.5) == pytest.approx(0.4)
    assert tuple(m.goal) == pytest.approx((1.5, 2.5, 0.3))
    # Arguments win over the YAML keys.
    m2 = maze_from_ros_map(path, starts=[(0.0, 2.5, 1.0)], goal=(1.0, 2.5, 0.2))
    assert m2.starts[0].theta == 1.0 and m2.goal.radius == 0.2
    # The C++ class's constructor is the same function, with the same keywords.
    m3 = Maze.from_ros_map(path, starts=[(0.0, 2.5, 1.0)], goal=(1.0, 2.5, 0.2), name="room")
    assert m3.walls == m2.walls and m3.starts == m2.starts and m3.name == "room"


def test_ros_map_png_negate_and_modes(tmp_path):
    inverted = 255 - room_pixels()
    path = write_map(
        tmp_path, inverted, fmt="png", negate=1, starts=[[-0.5, 2.5, 0.0]], goal=[1.5, 2.5]
    )
    assert len(maze_from_ros_map(path).walls) == 8
    # Grey (unknown) pixels across the room: free by default, a wall on request.
    px = room_pixels()
    px[:, 15] = 128
    path = write_map(tmp_path, px, name="grey", starts=[[-0.5, 2.5, 0.0]], goal=[1.5, 2.5])
    maze_from_ros_map(path)
    with pytest.raises(ValueError, match="unreachable"):
        maze_from_ros_map(path, unknown_is_wall=True)
    # raw: the pixel value is the occupancy in percent.
    raw = np.where(room_pixels() == 0, 100, 0)
    path = write_map(
        tmp_path, raw, name="raw", mode="raw", starts=[[-0.5, 2.5, 0.0]], goal=[1.5, 2.5]
    )
    assert len(maze_from_ros_map(path).walls) == 8


def test_ros_map_start_and_goal_errors(tmp_path):
    px = room_pixels()
    path = write_map(tmp_path, px)
    with pytest.raises(ValueError, match=r"map\.yaml: no starts"):
        maze_from_ros_map(path)
    with pytest.raises(ValueError, match=r"map\.yaml: no goal"):
        maze_from_ros_map(path, starts=[(-0.5, 2.5, 0.0)])
    with pytest.raises(ValueError, match=r"map\.yaml: start 0 .* inside a wall"):
        maze_from_ros_map(path, starts=[(-0.95, 2.5, 0.0)], goal=(1.5, 2.5))
    with pytest.raises(ValueError, match=r"map\.yaml: start 0 .* outside the map"):
        maze_from_ros_map(path, starts=[(-5.0, 2.5, 0.0)], goal=(1.5, 2.5))
    with pytest.raises(ValueError, match=r"map\.yaml: goal .* outside the map"):
        maze_from_ros_map(path, starts=[(-0.5, 2.5, 0.0)], goal=(9.0, 2.5))
    with pytest.raises(ValueError, match=r"map\.yaml: start 0 .* too close"):
        maze_from_ros_map(path, starts=[(-0.5, 2.15, 0.0)], goal=(1.5, 2.5))
    px[:, 15] = 0  # a wall across the room
    path = write_map(tmp_path, px, name="split")
    with pytest.raises(ValueError, match=r"split\.yaml: goal .* unreachable from start 0"):
        maze_from_ros_map(path, starts=[(-0.5, 2.5, 0.0)], goal=(1.5, 2.5))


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
        maze_from_ros_map(path)


def test_ros_map_file_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        maze_from_ros_map(tmp_path / "none.yaml")
    path = write_map(tmp_path, room_pixels(), image="gone.pgm")
    with pytest.raises(FileNotFoundError, match=r"map\.yaml: key 'image': image file not found"):
        maze_from_ros_map(path, starts=[(-0.5, 2.5, 0.0)], goal=(1.5, 2.5))
    (tmp_path / "junk.pgm").write_bytes(b"this is not an image")
    path = write_map(tmp_path, room_pixels(), image="junk.pgm")
    with pytest.raises(ValueError, match=r"map\.yaml: key 'image': cannot read"):
        maze_from_ros_map(path, starts=[(-0.5, 2.5, 0.0)], goal=(1.5, 2.5))
    bad = tmp_path / "bad.yaml"
    bad.write_text("image: map.pgm\nresolution: [0.1\norigin: [0, 0, 0]\n")
    with pytest.raises(ValueError, match=r"bad\.yaml:\d+:\d+: malformed YAML"):
        maze_from_ros_map(bad)
    listy = tmp_path / "list.yaml"
    listy.write_text("- 1\n- 2\n")
    with pytest.raises(ValueError, match=r"list\.yaml: expected a YAML mapping"):
        maze_from_ros_map(listy)


# ---- as occupancy grids ---------------------------------------------------------------


def test_read_ros_map_modes_by_hand(tmp_path):
    # A 2 x 2 image, top row first: 0, 50 / 100, 255 (map_server's raw -1 is stored as 255).
    (tmp_path / "m.pgm").write_bytes(b"P5\n2 2\n255\n" + bytes([0, 50, 100, 255]))
    head = "image: m.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\n"
    (tmp_path / "raw.yaml").write_text(head + "mode: raw\n")
    raw = read_ros_map(tmp_path / "raw.yaml")
    # Grid row 0 is the lowest y: the image's bottom row.
    np.testing.assert_array_equal(raw.probability, [[1.0, 0.5], [0.0, 0.5]])
    assert raw.origin == (1.0, 2.0) and raw.resolution == 0.5
    # Trinary: p = (255 - v) / 255 -> 1, 0.80, 0.61, 0; > 0.65 occupied, < 0.196 free.
    (tmp_path / "tri.yaml").write_text(head)
    tri = read_ros_map(tmp_path / "tri.yaml")
    np.testing.assert_array_equal(tri.probability, [[0.5, 0.0], [1.0, 1.0]])
    # Scale: the unknown pixel keeps its own p = 155 / 255.
    (tmp_path / "scale.yaml").write_text(head + "mode: scale\n")
    scale = read_ros_map(tmp_path / "scale.yaml")
    np.testing.assert_allclose(scale.probability, [[155 / 255, 0.0], [1.0, 1.0]], rtol=1e-6)
    (tmp_path / "yaw.yaml").write_text(head.replace("0.0]", "0.5]"))
    with pytest.raises(ValueError, match="rotated origin"):
        read_ros_map(tmp_path / "yaw.yaml")


def test_read_ros_map_errors(tmp_path):
    (tmp_path / "bad.yaml").write_text("image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n")
    with pytest.raises(FileNotFoundError, match=r"missing\.pgm"):
        read_ros_map(tmp_path / "bad.yaml")
    (tmp_path / "neg.yaml").write_text("image: x.pgm\nresolution: -1\norigin: [0, 0, 0]\n")
    with pytest.raises(ValueError, match="resolution"):
        read_ros_map(tmp_path / "neg.yaml")
    (tmp_path / "junk.yaml").write_text("image x.pgm\n")
    with pytest.raises(ValueError, match=r"junk\.yaml: expected a YAML mapping"):
        read_ros_map(tmp_path / "junk.yaml")
    (tmp_path / "broken.yaml").write_text("image: x.pgm\nresolution: [0.05\n")
    with pytest.raises(ValueError, match=r"broken\.yaml:3:1: malformed YAML"):
        read_ros_map(tmp_path / "broken.yaml")
