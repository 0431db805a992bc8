"""Fuzzing the ROS map_server reader (gtsom_nav.io.ros_map: the YAML keys and the PGM/PNG image;
``Maze.from_ros_map`` and ``read_ros_map`` on top of it).

The properties: any YAML text (random keys and values with the extremes 0, -1, 1e308, nan,
huge integers, strings, lists and aliases; or a valid file mutated character by character) and
any image (a valid PGM or PNG with flipped, cut or inserted bytes, or a PGM header claiming any
size) either reads as a valid map or raises the documented exception: FileNotFoundError for a
missing file, ValueError naming the YAML file for everything else; never another exception, a
hang or a huge allocation. A valid read is truly valid: every pixel in exactly one of
occupied / free / unknown, occupancies in [0, 1], a finite resolution > 0 and origin; a maze
from it has finite walls, and its starts and goal inside the map.
"""

from __future__ import annotations

import io
import math
import time

import numpy as np
import pytest
import yaml
from hypothesis import example, given
from hypothesis import strategies as st
from PIL import Image

from conftest import room_pixels
from gtsom_nav import Maze
from gtsom_nav._core import DEFAULT_ROBOT_RADIUS
from gtsom_nav.io.ros_map import MAX_MAP_PIXELS, read_ros_map, read_ros_map_layers

BASE = {
    "image": "map.pgm",
    "resolution": 0.1,
    "origin": [-1.0, 2.0, 0.0],
    "negate": 0,
    "occupied_thresh": 0.65,
    "free_thresh": 0.196,
    "starts": [[-0.5, 2.5, 0.0]],
    "goal": [1.5, 2.5],
}

EXTREME_NUMBERS = [0, 1, -1, 2, 0.5, 1e308, -1e308, math.inf, -math.inf, math.nan, 10**400, 5e-324]
odd_values = st.recursive(
    st.sampled_from(EXTREME_NUMBERS)
    | st.text(max_size=8)
    | st.booleans()
    | st.none()
    | st.sampled_from(["trinary", "scale", "raw", "map.pgm", "map.png", "/", ""]),
    lambda inner: (
        st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=4), inner, max_size=3)
    ),
    max_leaves=8,
)


def png_bytes(pixels) -> bytes:
    out = io.BytesIO()
    Image.fromarray(np.asarray(pixels, dtype=np.uint8)).save(out, format="PNG")
    return out.getvalue()


def pgm_bytes(pixels) -> bytes:
    px = np.asarray(pixels, dtype=np.uint8)
    return b"P5\n%d %d\n255\n" % (px.shape[1], px.shape[0]) + px.tobytes()


def check_read_or_refuse(yaml_path) -> dict | None:
    """read_ros_map_layers either refuses as documented or gives a truly valid map; then the
    maze and the occupancy grid made from it do the same."""
    src = str(yaml_path)
    t0 = time.monotonic()
    try:
        m = read_ros_map_layers(yaml_path)
    except FileNotFoundError:
        return None
    except ValueError as e:
        assert str(e).startswith(src), str(e)
        assert len(str(e)) < 2000, "an error message quoting a huge value"
        return None
    finally:
        assert time.monotonic() - t0 < 10.0, "the reader took more than 10 s"
    occ, free, unknown = m["occupied"], m["free"], m["unknown"]
    assert occ.shape == free.shape == unknown.shape == m["occupancy"].shape and occ.ndim == 2
    assert 0 < occ.size <= MAX_MAP_PIXELS
    assert np.all(occ.astype(int) + free + unknown == 1)
    assert np.all((m["occupancy"] >= 0) & (m["occupancy"] <= 1))
    assert math.isfinite(m["resolution"]) and m["resolution"] > 0
    assert len(m["origin"]) == 3 and all(math.isfinite(v) for v in m["origin"])
    try:
        maze = Maze.from_ros_map(yaml_path)
    except ValueError as e:
        assert str(e).startswith(src), str(e)
    else:
        walls = maze.walls_array()
        assert len(walls) and np.all(np.isfinite(walls))
        for p in maze.starts:  # the default robot fits at every start (the goal may touch a wall)
            assert maze.clearance(p.x, p.y) >= DEFAULT_ROBOT_RADIUS
        assert math.isfinite(maze.goal.x) and math.isfinite(maze.goal.y)
        assert maze.goal.radius > 0 and math.isfinite(maze.goal.radius)
    try:
        grid = read_ros_map(yaml_path)
    except ValueError as e:
        assert str(e).startswith(src) and "rotated origin" in str(e), str(e)
    else:
        assert np.all((grid.probability >= 0) & (grid.probability <= 1))
    return m


def write(tmp_path, doc_or_text, image: bytes | None = None, image_name="map.pgm"):
    if image is not None:
        (tmp_path / image_name).write_bytes(image)
    path = tmp_path / "map.yaml"
    if isinstance(doc_or_text, str):
        path.write_text(doc_or_text, encoding="utf-8")
    else:
        path.write_text(yaml.safe_dump(doc_or_text, allow_unicode=True), encoding="utf-8")
    return path


@given(
    st.dictionaries(st.sampled_from([*BASE, "mode", "unknown_key"]), odd_values, max_size=5),
    st.sets(st.sampled_from(list(BASE))),
)
def test_yaml_keys_with_odd_values_read_or_raise(tmp_path_factory, changes, dropped):
    tmp_path = tmp_path_factory.mktemp("yaml")
    doc = {k: v for k, v in {**BASE, **changes}.items() if k not in dropped}
    path = write(tmp_path, doc, pgm_bytes(room_pixels()))
    check_read_or_refuse(path)


@given(
    st.lists(
        st.tuples(
            st.floats(0, 1),
            st.sampled_from(["insert", "delete", "replace"]),
            st.text(alphabet="[]{}:,-&*!|>'\"#\t\n 019.e+x\x00\ufeff", min_size=1, max_size=4),
        ),
        min_size=1,
        max_size=4,
    )
)
def test_mutated_yaml_text_reads_or_raises(tmp_path_factory, edits):
    tmp_path = tmp_path_factory.mktemp("text")
    text = yaml.safe_dump(BASE)
    for where, kind, s in edits:
        i = int(where * len(text))
        if kind == "insert":
            text = text[:i] + s + text[i:]
        elif kind == "delete":
            text = text[:i] + text[i + len(s) :]
        else:
            text = text[:i] + s + text[i + len(s) :]
    check_read_or_refuse(write(tmp_path, text, pgm_bytes(room_pixels())))


@given(
    st.sampled_from(["pgm", "png"]),
    st.lists(
        st.tuples(
            st.sampled_from(["flip", "truncate", "insert", "delete"]),
            st.floats(0, 1),
            st.binary(min_size=1, max_size=8),
        ),
        min_size=1,
        max_size=3,
    ),
    st.sampled_from(["trinary", "scale", "raw"]),
)
# Pillow's SyntaxError ("broken PNG file") got through before the fix.
@example(fmt="png", edits=[("insert", 0.71875, b"\x08")], mode="trinary")
def test_mutated_images_read_or_raise(tmp_path_factory, fmt, edits, mode):
    tmp_path = tmp_path_factory.mktemp("image")
    data = pgm_bytes(room_pixels()) if fmt == "pgm" else png_bytes(room_pixels())
    for kind, where, b in edits:
        i = int(where * len(data))
        if kind == "flip":
            data = (
                data[:i]
                + bytes(x ^ y for x, y in zip(data[i : i + len(b)], b))
                + data[i + len(b) :]
            )
        elif kind == "truncate":
            data = data[:i]
        elif kind == "insert":
            data = data[:i] + b + data[i:]
        else:
            data = data[:i] + data[i + len(b) :]
    doc = {**BASE, "image": f"map.{fmt}", "mode": mode}
    check_read_or_refuse(write(tmp_path, doc, data, f"map.{fmt}"))


HEADER_NUMBERS = st.sampled_from(
    [b"0", b"1", b"-1", b"2", b"30", b"255", b"256", b"65535", b"65536", b"100000",
     b"4096", b"4097", b"2147483648", b"1e308", b"nan", b"99999999999999999999"]
)  # fmt: skip


@given(HEADER_NUMBERS, HEADER_NUMBERS, HEADER_NUMBERS, st.binary(max_size=64))
@example(b"100000", b"100000", b"255", b"")  # PIL's DecompressionBombError before the fix
@example(b"4097", b"4096", b"255", b"")  # just above MAX_MAP_PIXELS: refused from the header
def test_pgm_headers_claiming_any_size_read_or_raise(tmp_path_factory, w, h, maxval, body):
    tmp_path = tmp_path_factory.mktemp("pgm")
    data = b"P5\n" + w + b" " + h + b"\n" + maxval + b"\n" + body
    check_read_or_refuse(write(tmp_path, BASE, data))


# ---- regressions found by the fuzzing (each failed before its fix) ----------------------------


def test_a_huge_pgm_header_is_refused_naming_the_file_and_the_limit(tmp_path):
    """Was PIL's DecompressionBombError (10^10 pixels) or, between 2^24 and PIL's limit, a
    decode of the whole image."""
    assert MAX_MAP_PIXELS == 1 << 24
    for w, h in ((100000, 100000), (4097, 4096)):
        path = write(tmp_path, BASE, b"P5\n%d %d\n255\n" % (w, h))
        with pytest.raises(ValueError, match=r"map\.yaml: key 'image': .*map\.pgm.* larger than "
                           r"MAX_MAP_PIXELS \(16777216 pixels"):  # fmt: skip
            read_ros_map_layers(path)


def test_an_integer_beyond_the_float_range_is_a_value_error(tmp_path):
    """Was OverflowError (math.isfinite of a 400-digit int)."""
    path = write(tmp_path, {**BASE, "resolution": 10**400}, pgm_bytes(room_pixels()))
    with pytest.raises(ValueError, match="key 'resolution' must be a finite number"):
        read_ros_map_layers(path)


def test_deeply_nested_yaml_is_a_value_error(tmp_path):
    """Was RecursionError from PyYAML's composer."""
    path = write(tmp_path, yaml.safe_dump(BASE) + "negate: " + "[" * 3000 + "\n")
    with pytest.raises(ValueError, match=r"map\.yaml: malformed YAML"):
        read_ros_map_layers(path)


def test_a_yaml_alias_bomb_is_refused_quickly(tmp_path):
    """A 10^7-element value from 400 bytes of aliases: quoting it whole in the error took 30 s
    and 1 GB."""
    lines = ["a: &a [x, x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 8):
        lines.append(f"{chr(97 + i)}: &{chr(97 + i)} [" + ", ".join([f"*{chr(96 + i)}"] * 10) + "]")
    text = (
        "\n".join(lines)
        + "\n"
        + yaml.safe_dump({**BASE, "negate": None}).replace("negate: null", "negate: *h")
    )
    path = write(tmp_path, text, pgm_bytes(room_pixels()))
    t0 = time.monotonic()
    with pytest.raises(ValueError, match="key 'negate' must be 0 or 1") as e:
        read_ros_map_layers(path)
    assert time.monotonic() - t0 < 2.0 and len(str(e.value)) < 1000


def test_an_image_name_too_long_is_a_value_error(tmp_path):
    """Was OSError (ENAMETOOLONG) from Path.is_file."""
    path = write(tmp_path, {**BASE, "image": "a" * 300 + ".pgm"})
    with pytest.raises(ValueError, match=r"map\.yaml: key 'image': cannot read"):
        read_ros_map_layers(path)
