"""ROS map_server maps (a YAML file naming a PGM or PNG image): as mazes
(:func:`maze_from_ros_map`) and as occupancy grids (:func:`read_ros_map`).

The YAML keys follow map_server:

``image``
    the image file, absolute or relative to the YAML file (required).
``resolution``
    metres per pixel, > 0 (required).
``origin``
    ``[x, y, yaw]``: the pose of the lower-left pixel's corner in the world frame (required).
``negate``
    0 (default) or 1: swap the white-free / black-occupied reading.
``occupied_thresh``, ``free_thresh``
    in [0, 1], free_thresh < occupied_thresh (defaults 0.65 and 0.196, map_saver's).
``mode``
    ``trinary`` (default), ``scale`` or ``raw``.

Each pixel's value v (0..255, the mean of its colour channels) gives an occupancy
p = (255 - v) / 255, or v / 255 with negate. p > occupied_thresh is a wall, p < free_thresh is
free, anything between is unknown. In ``scale`` mode a pixel with alpha < 255 is unknown too.
In ``raw`` mode v itself is the occupancy in percent (0..100, > 100 is unknown, ROS's -1 is
stored as 255): v > 100 * occupied_thresh is a wall, v < 100 * free_thresh is free.
Unknown pixels are free unless ``unknown_is_wall=True``.

Starts and goal, in the world frame (metres, radians), come from the arguments or, when these
are None, from two extra YAML keys that map_server ignores::

    starts: [[x, y, theta], ...]     # one or more
    goal: [x, y]                     # or [x, y, radius]

Maps of real buildings take three more keys, each also an argument of
:func:`maze_from_ros_map` (an argument that is not None wins over the key)::

    unknown_is_wall: true    # unknown pixels are walls (default false: free)
    free_opening: 0.15       # metres: close free space a disc of this radius cannot enter
    reachable_only: true     # keep only the free space connected to a start

A map made from laser scans (``gtsom-nav convert`` of a simplemap, a SLAM run) holds much
unknown space: outside the building, behind walls, in rooms the robot never looked into. For a
building it must be a wall (``unknown_is_wall``), or the robot would drive out of the map
through every unseen gap; the image's border pixels are then walls too (outside the image is
unknown), so the walls enclose every start and the goal. Where the laser saw through glass,
the map has thin spikes of free space: one pixel-wide free rays out into the unknown, and free
cells beyond a wall. With unknown as wall such a spike is a corridor one pixel wide: the robot
cannot enter it, but it costs hundreds of wall segments (its staircase outline) and lets the
simulated rays see through the glass. ``free_opening`` (metres, > 0; 0 or absent: off) removes
them: a morphological opening of the navigable pixels by a disc of that radius
(:func:`gtsom_nav.io.map_cleanup.open_free`): with the robot's radius, every place the robot's
body can be stays free and every spike narrower than the robot becomes wall. ``reachable_only``
then turns into wall every free pixel not 4-connected to a start (the islands the opening
leaves, the free space behind walls; :func:`gtsom_nav.io.map_cleanup.reachable`). A start on a
pixel those steps closed is refused, naming the key. The packaged ``faculty`` map sets all
three (``gtsom_nav/data/mazes/faculty.yaml``).

Walls are the outline of the wall pixels, merged into maximal straight segments (see
``Maze.from_occupancy``). Every problem raises before anything is built: ``FileNotFoundError``
for a missing YAML or image file, ``ValueError`` naming the file and the key (or the YAML line)
for everything else, an image larger than :data:`MAX_MAP_PIXELS` (``MAX_GRID_CELLS``, 2^24:
4096 x 4096) included, refused from its header before its pixels are decoded.

As an occupancy grid (:func:`read_ros_map`), for instance to give a map saved by an earlier
run (:meth:`GridMapper.save_ros_map`, C++) to the ``mcl`` mode::

    mapper.save_ros_map("runs/cross/map.yaml")
    prior = read_ros_map("runs/cross/map.yaml")
    mcl = GridMapper(GridMapperParams(mode="mcl"), seed=1, prior_map=prior)

each pixel becomes a probability: trinary maps (the default) 1.0 where occupied, 0.0 where
free, 0.5 where unknown; ``scale`` maps keep the pixel's own occupancy p where unknown; ``raw``
maps take v / 100 (0.5 above 100). The origin's yaw must be 0: an OccupancyGrid is axis-aligned.

Both read the file with :func:`read_ros_map_layers`, the one reader of ROS maps here.
"""

from __future__ import annotations

import math
import os
import reprlib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from gtsom_nav._core import (
    DEFAULT_GOAL_RADIUS,
    DEFAULT_ROBOT_RADIUS,
    MAX_GRID_CELLS,
    Maze,
    OccupancyGrid,
)

__all__ = [
    "MAX_MAP_PIXELS",
    "MAX_MAP_YAML_BYTES",
    "maze_from_ros_map",
    "read_ros_map",
    "read_ros_map_layers",
    "read_ros_map_walls",
    "read_ros_map_yaml",
    "write_ros_map",
]

#: The largest image (width x height, pixels) the reader accepts: Maze.from_occupancy's limit,
#: MAX_GRID_CELLS. Larger images are refused with a ValueError naming the file and this limit.
MAX_MAP_PIXELS: int = MAX_GRID_CELLS

#: The largest map YAML the reader parses, bytes. PyYAML's pure-Python loader takes about
#: 9 s and 70 MB for 256 KiB of YAML (a long list under an unused key; measured here, on a
#: shared 2-core machine), 2.2 s for 64 KiB; 4 MB took 47 s and 1.5 GB. A map_server YAML is
#: a few hundred bytes (faculty.yaml: 313), a few KiB with a long list of starts: 64 KiB is
#: room for about 1,500 starts, and is read in well under the time the image takes.
MAX_MAP_YAML_BYTES: int = 64 * 1024

_DEFAULT_OCCUPIED = 0.65
_DEFAULT_FREE = 0.196
_MODES = ("trinary", "scale", "raw")

# Values quoted in errors are cut short: YAML aliases can make a tiny file's value huge (a
# 400-byte file, a list of 10^7 items), and repr() of it whole takes seconds and gigabytes.
_short = reprlib.Repr()
_short.maxlevel, _short.maxlist, _short.maxdict, _short.maxstring, _short.maxother = 2, 6, 6, 60, 60


def _show(v: Any) -> str:
    r = _short.repr(v)
    return r if len(r) <= 200 else r[:197] + "..."


def _is_number(v: Any) -> bool:
    if not isinstance(v, (int, float)) or isinstance(v, bool):
        return False
    try:
        return math.isfinite(v)
    except OverflowError:  # an int beyond the float range
        return False


def _number(doc: dict, key: str, src: str, default: float | None = None) -> float:
    if key not in doc:
        if default is None:
            raise ValueError(f"{src}: missing required key '{key}'")
        return default
    v = doc[key]
    if not _is_number(v):
        raise ValueError(f"{src}: key '{key}' must be a finite number, got {_show(v)}")
    return float(v)


def _numbers(v: Any, lengths: Sequence[int], what: str, src: str) -> list[float]:
    if (
        not isinstance(v, (list, tuple))
        or len(v) not in lengths
        or not all(_is_number(x) for x in v)
    ):
        want = " or ".join(str(n) for n in lengths)
        raise ValueError(f"{src}: {what} must be a list of {want} finite numbers, got {_show(v)}")
    return [float(x) for x in v]


def _flag(doc: dict, key: str, src: str, given: bool | None) -> bool:
    if given is not None:
        return bool(given)
    v = doc.get(key, False)
    if not isinstance(v, bool):
        raise ValueError(f"{src}: key '{key}' must be true or false, got {_show(v)}")
    return v


def read_ros_map_walls(
    yaml_path: str | os.PathLike,
    unknown_is_wall: bool | None = None,
    free_opening: float | None = None,
) -> dict:
    """Read and check a map_server YAML and its image.

    Returns a dict with ``walls`` (a bool array, rows top to bottom, True = wall),
    ``resolution``, ``origin`` (x, y, yaw), ``starts`` and ``goal`` (from the YAML, or None),
    ``reachable_only`` (the YAML key, default False), and ``source`` (the YAML path as given).
    ``unknown_is_wall`` and ``free_opening`` (metres): None takes the YAML key (module
    docstring), default false and 0.
    """
    m = read_ros_map_layers(yaml_path)
    src, doc = m["source"], m["doc"]
    unknown_is_wall = _flag(doc, "unknown_is_wall", src, unknown_is_wall)
    if free_opening is None:
        free_opening = _number(doc, "free_opening", src, 0.0)
        where = "key 'free_opening'"
    else:
        where = "free_opening"
        if not _is_number(free_opening):
            raise ValueError(f"{src}: {where} must be a finite number, got {_show(free_opening)}")
    if free_opening < 0:
        raise ValueError(f"{src}: {where} must be >= 0 metres (0: off), got {free_opening}")
    m["reachable_only"] = _flag(doc, "reachable_only", src, None)
    navigable = m["free"] if unknown_is_wall else ~m["occupied"]
    if unknown_is_wall:
        # Outside the image is unknown: a wall, so that the walls enclose every free pixel.
        navigable = navigable.copy()
        navigable[[0, -1], :] = False
        navigable[:, [0, -1]] = False
    if free_opening > 0:
        from gtsom_nav.io.map_cleanup import open_free

        navigable = open_free(navigable, float(free_opening) / m["resolution"])
    m["free_opening"] = float(free_opening)
    m["navigable"] = navigable
    m["walls"] = ~navigable
    return m


def _pixel_of(m: dict, x: float, y: float) -> tuple[int, int]:
    """The (row, column) of the image pixel holding world point (x, y) (may be outside)."""
    ox, oy, yaw = m["origin"]
    c, s = math.cos(yaw), math.sin(yaw)
    u, v = c * (x - ox) + s * (y - oy), -s * (x - ox) + c * (y - oy)
    res = m["resolution"]
    height = m["walls"].shape[0]
    return height - 1 - math.floor(v / res), math.floor(u / res)


def _clean_for_starts(
    m: dict, starts: Sequence[Sequence[float]], goal: Sequence[float], from_yaml: tuple[bool, bool]
) -> None:
    """Refuse a start on a pixel the cleaning closed (naming the key); with reachable_only,
    keep only the free space 4-connected to a start, and refuse a goal left outside it."""
    src = m["source"]
    key = "key 'starts' item" if from_yaml[0] else "start"
    nav = m["navigable"]
    seeds = []
    for i, s in enumerate(starts):
        row, col = _pixel_of(m, s[0], s[1])
        inside = 0 <= row < nav.shape[0] and 0 <= col < nav.shape[1]
        if inside and not nav[row, col] and m["free_opening"] > 0 and m["free"][row, col]:
            raise ValueError(
                f"{src}: {key} {i} ({s[0]:g}, {s[1]:g}) is in free space that free_opening "
                f"({m['free_opening']:g} m) closed: too narrow for the robot"
            )
        seeds.append((row, col))
    if m["reachable_only"]:
        from gtsom_nav.io.map_cleanup import reachable

        m["navigable"] = reachable(nav, seeds)
        m["walls"] = ~m["navigable"]
        row, col = _pixel_of(m, goal[0], goal[1])
        # (When no start is on a free pixel, Maze.from_occupancy names the start.)
        if m["navigable"].any() and 0 <= row < nav.shape[0] and 0 <= col < nav.shape[1]:
            if nav[row, col] and not m["navigable"][row, col]:
                gkey = "key 'goal'" if from_yaml[1] else "goal"
                raise ValueError(
                    f"{src}: {gkey} ({goal[0]:g}, {goal[1]:g}) is unreachable from start 0: its "
                    "free space is not connected to any start (reachable_only)"
                )


def read_ros_map_layers(yaml_path: str | os.PathLike) -> dict:
    """Read and check a map_server YAML and its image: the one reader of ROS maps here, for
    mazes (:func:`read_ros_map_walls`) and occupancy grids (:func:`read_ros_map`).

    Returns a dict with ``occupied``, ``free`` and ``unknown`` (bool arrays, rows top to
    bottom, each pixel in exactly one), ``occupancy`` (float array in [0, 1]: the pixel's
    occupancy p, or v / 100 in raw mode; 0.5 where raw v > 100), ``mode``, ``resolution``,
    ``origin`` (x, y, yaw), ``starts`` and ``goal`` (from the YAML, or None), ``doc`` (every
    YAML key) and ``source`` (the YAML path as given).
    """
    import yaml
    from PIL import Image

    src = os.fspath(yaml_path)
    path = Path(src)
    if not path.is_file():
        raise FileNotFoundError(2, "map YAML file not found", src)
    try:
        with open(path, "rb") as f:
            raw = f.read(MAX_MAP_YAML_BYTES + 1)
        if len(raw) > MAX_MAP_YAML_BYTES:
            raise ValueError(
                f"{src}: the map YAML is larger than MAX_MAP_YAML_BYTES ({MAX_MAP_YAML_BYTES} "
                "bytes); a map_server YAML holds a few keys (a few hundred bytes)"
            )
        text = raw.decode("utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise ValueError(f"{src}: cannot read the map YAML: {e}") from None
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"{src}:{mark.line + 1}:{mark.column + 1}" if mark is not None else src
        problem = getattr(e, "problem", None) or str(e)
        raise ValueError(f"{where}: malformed YAML: {problem}") from None
    except RecursionError:  # PyYAML composes nested collections recursively
        raise ValueError(f"{src}: malformed YAML: collections nested too deeply") from None
    if not isinstance(doc, dict):
        raise ValueError(f"{src}: expected a YAML mapping of map_server keys, got {_show(doc)}")

    if "image" not in doc:
        raise ValueError(f"{src}: missing required key 'image'")
    if not isinstance(doc["image"], str) or not doc["image"]:
        raise ValueError(f"{src}: key 'image' must be a file name, got {_show(doc['image'])}")
    resolution = _number(doc, "resolution", src)
    if resolution <= 0:
        raise ValueError(
            f"{src}: key 'resolution' must be > 0 (metres per pixel), got {resolution}"
        )
    if "origin" not in doc:
        raise ValueError(f"{src}: missing required key 'origin'")
    origin = _numbers(doc["origin"], (3,), "key 'origin' ([x, y, yaw])", src)
    negate = doc.get("negate", 0)
    if negate not in (0, 1) or isinstance(negate, float):
        raise ValueError(f"{src}: key 'negate' must be 0 or 1, got {_show(negate)}")
    occ_th = _number(doc, "occupied_thresh", src, _DEFAULT_OCCUPIED)
    free_th = _number(doc, "free_thresh", src, _DEFAULT_FREE)
    for key, v in (("occupied_thresh", occ_th), ("free_thresh", free_th)):
        if not 0.0 <= v <= 1.0:
            raise ValueError(f"{src}: key '{key}' must be in [0, 1], got {v}")
    if free_th >= occ_th:
        raise ValueError(
            f"{src}: key 'free_thresh' ({free_th}) must be below 'occupied_thresh' ({occ_th})"
        )
    mode = doc.get("mode", "trinary")
    if mode not in _MODES:
        raise ValueError(f"{src}: key 'mode' must be one of {', '.join(_MODES)}, got {_show(mode)}")

    image_path = Path(doc["image"])
    if not image_path.is_absolute():
        image_path = path.parent / image_path
    try:
        found = image_path.is_file()
    except (OSError, ValueError) as e:  # a name too long, a NUL byte
        raise ValueError(f"{src}: key 'image': cannot read {_show(str(image_path))}: {e}") from None
    if not found:
        raise FileNotFoundError(2, f"{src}: key 'image': image file not found", str(image_path))
    too_big = (
        f"{src}: key 'image': {str(image_path)!r} is larger than MAX_MAP_PIXELS "
        f"({MAX_MAP_PIXELS} pixels, 4096 x 4096)"
    )
    claimed = None  # the header's size, when too big to decode
    try:
        # Image.open reads the header only. PIL's own guard against decompression bombs (a
        # warning, an error beyond twice its limit) sits far above ours and names no file.
        with Image.open(image_path) as img:
            if img.width * img.height > MAX_MAP_PIXELS:
                claimed = img.size
            else:
                img.load()
                value, alpha = _pixel_values(img)
    except (Image.DecompressionBombError, Image.DecompressionBombWarning) as e:
        raise ValueError(f"{too_big}: {e}") from None
    except MemoryError:
        raise
    except Exception as e:
        # A broken file: Pillow raises UnidentifiedImageError or OSError mostly, but also
        # SyntaxError (a broken PNG chunk), EOFError, ValueError and struct.error.
        raise ValueError(f"{src}: key 'image': cannot read {str(image_path)!r}: {e}") from None
    if claimed is not None:
        raise ValueError(f"{too_big}: its header says {claimed[0]} x {claimed[1]}")
    if value.size == 0:
        raise ValueError(f"{src}: key 'image': {str(image_path)!r} has no pixel")

    if mode == "raw":
        occupied = (value > 100.0 * occ_th) & (value <= 100.0)
        free = value < 100.0 * free_th
    else:
        p = value / 255.0 if negate else (255.0 - value) / 255.0
        occupied = p > occ_th
        free = p < free_th
        if mode == "scale" and alpha is not None:
            unknown_alpha = alpha < 255
            occupied &= ~unknown_alpha
            free &= ~unknown_alpha
    unknown = ~(occupied | free)
    if mode == "raw":
        occupancy = np.where(value <= 100.0, value / 100.0, 0.5)
    else:
        occupancy = value / 255.0 if negate else (255.0 - value) / 255.0

    starts = doc.get("starts")
    if starts is not None:
        if not isinstance(starts, list) or not starts:
            raise ValueError(f"{src}: key 'starts' must be a non-empty list of [x, y, theta]")
        starts = [
            _numbers(s, (3,), f"key 'starts' item {i} ([x, y, theta])", src)
            for i, s in enumerate(starts)
        ]
    goal = doc.get("goal")
    if goal is not None:
        goal = _numbers(goal, (2, 3), "key 'goal' ([x, y] or [x, y, radius])", src)
    return {
        "occupied": occupied,
        "free": free,
        "unknown": unknown,
        "occupancy": occupancy,
        "mode": mode,
        "doc": doc,
        "resolution": resolution,
        "origin": origin,
        "starts": starts,
        "goal": goal,
        "source": src,
    }


def _pixel_values(img) -> tuple[np.ndarray, np.ndarray | None]:
    """The mean colour value (0..255, float) of every pixel, and its alpha (or None)."""
    mode = img.mode
    if mode == "L":  # 8-bit grey (a PGM): its values as they are, no colour conversion
        return np.asarray(img, dtype=np.float64), None
    if mode in ("I;16", "I;16B", "I;16L", "I"):
        a = np.asarray(img, dtype=np.float64)
        scale = 65535.0 if a.max(initial=0) > 255 else 255.0
        return a * (255.0 / scale), None
    has_alpha = mode in ("LA", "RGBA", "PA") or (mode == "P" and "transparency" in img.info)
    rgba = np.asarray(img.convert("RGBA" if has_alpha else "RGB"), dtype=np.float64)
    value = rgba[..., :3].mean(axis=2)
    return value, (rgba[..., 3] if has_alpha else None)


def maze_from_ros_map(
    yaml_path: str | os.PathLike,
    starts: Sequence[Sequence[float]] | None = None,
    goal: Sequence[float] | None = None,
    robot_radius: float | None = None,
    goal_radius: float | None = None,
    unknown_is_wall: bool | None = None,
    name: str | None = None,
    free_opening: float | None = None,
) -> Maze:
    """A Maze from a ROS map_server map (YAML + PGM/PNG); see this module's docstring.

    ``starts``: ``[(x, y, theta), ...]`` in metres and radians, world frame; ``goal``:
    ``(x, y)`` or ``(x, y, radius)``. When None they come from the YAML keys ``starts`` and
    ``goal``. ``goal_radius`` (metres) applies to a goal given without a radius (default
    0.3 m). ``robot_radius`` (default 0.15 m) is the robot the navigability check uses.
    ``unknown_is_wall``, ``free_opening``: None takes the YAML key (module docstring).
    Errors about starts or goal taken from the YAML name its key.
    """
    m = read_ros_map_walls(yaml_path, unknown_is_wall=unknown_is_wall, free_opening=free_opening)
    src = m["source"]
    starts_from_yaml, goal_from_yaml = starts is None, goal is None
    if starts is None:
        starts = m["starts"]
        if starts is None:
            raise ValueError(
                f"{src}: no starts: pass starts=[(x, y, theta), ...] or add the key "
                "'starts: [[x, y, theta], ...]'"
            )
    if goal is None:
        goal = m["goal"]
        if goal is None:
            raise ValueError(f"{src}: no goal: pass goal=(x, y) or add the key 'goal: [x, y]'")
    goal = list(goal)
    if len(goal) == 2:
        goal.append(DEFAULT_GOAL_RADIUS if goal_radius is None else float(goal_radius))
    _clean_for_starts(m, starts, goal, (starts_from_yaml, goal_from_yaml))
    try:
        return Maze.from_occupancy(
            m["walls"],
            m["resolution"],
            m["origin"],
            [list(s) for s in starts],
            goal,
            source=src,
            robot_radius=DEFAULT_ROBOT_RADIUS if robot_radius is None else float(robot_radius),
            name=name if name is not None else Path(src).stem,
        )
    except ValueError as e:
        # Name the YAML key the bad start or goal came from ("...: start 0 (x, y) is ...").
        text = str(e)
        rest = text[len(src) + 2 :] if text.startswith(src + ": ") else ""
        if starts_from_yaml and rest.startswith("start "):
            raise ValueError(f"{src}: key 'starts' item {rest[len('start ') :]}") from None
        if goal_from_yaml and rest.startswith("goal "):
            raise ValueError(f"{src}: key 'goal' {rest[len('goal ') :]}") from None
        raise


# ---- occupancy grids ----------------------------------------------------------------------


def read_ros_map_yaml(yaml_path: str | os.PathLike) -> dict:
    """The keys of a map_server YAML file, checked, with its image read (see
    :func:`read_ros_map_layers`; this returns its ``doc``)."""
    return read_ros_map_layers(yaml_path)["doc"]


def read_ros_map(yaml_path: str | os.PathLike) -> OccupancyGrid:
    """Read a map_server map as an OccupancyGrid (row 0 at the lowest y, as the grid's)."""
    m = read_ros_map_layers(yaml_path)
    x, y, yaw = m["origin"]
    if yaw != 0.0:
        raise ValueError(
            f"{m['source']}: key 'origin': a rotated origin (yaw {yaw}) is not supported for an "
            "occupancy grid"
        )
    if m["mode"] == "raw":
        prob = m["occupancy"]
    else:
        unknown = m["occupancy"] if m["mode"] == "scale" else 0.5
        prob = np.where(m["occupied"], 1.0, np.where(m["free"], 0.0, unknown))
    # Image rows run from the top (highest y) down; the grid's row 0 is the lowest y.
    return OccupancyGrid(
        np.ascontiguousarray(prob[::-1], dtype=np.float64), m["resolution"], (x, y)
    )


def write_ros_map(
    grid: OccupancyGrid,
    yaml_path: str | os.PathLike,
    *,
    starts: Sequence[Sequence[float]] | None = None,
    goal: Sequence[float] | None = None,
    image_format: str = "pgm",
    unknown_is_wall: bool | None = None,
) -> Path:
    """Write ``grid`` as a map_server map: ``yaml_path`` and, beside it, an 8-bit binary PGM
    with the same stem, as :meth:`GridMapper.save_ros_map` writes them. Trinary: occupied
    (p > 0.5) 0, free (p < 0.5) 254, unknown (exactly 0.5) 205; the image's top row is the
    grid's highest y; YAML ``negate: 0``, ``occupied_thresh: 0.65``, ``free_thresh: 0.196``,
    ``origin`` the grid's lower-left corner with yaw 0. ``starts`` (``[[x, y, theta], ...]``)
    and ``goal`` (``[x, y]`` or ``[x, y, radius]``), when given, are written as the extra keys
    :func:`maze_from_ros_map` reads. :func:`read_ros_map` reads the grid back with each cell
    1.0, 0.0 or 0.5. ``image_format`` ``"png"`` writes an 8-bit grey PNG instead (much
    smaller for large maps); ``unknown_is_wall``, when given, is written as that YAML key
    (:func:`maze_from_ros_map`). Returns the image's path. ValueError for an empty grid, an
    unknown image format or non-finite starts or goal."""
    if image_format not in ("pgm", "png"):
        raise ValueError(f"image_format must be 'pgm' or 'png', got {image_format!r}")
    from gtsom_nav.io.files import atomic_write

    prob = np.asarray(grid.probability, dtype=np.float64)
    if prob.ndim != 2 or prob.size == 0:
        raise ValueError(f"{yaml_path}: the grid is empty")
    pixels = np.full(prob.shape, 205, dtype=np.uint8)
    pixels[prob > 0.5] = 0
    pixels[prob < 0.5] = 254
    pixels = pixels[::-1]  # image rows from the top (highest y) down
    yaml_file = Path(yaml_path)
    pgm_file = yaml_file.with_suffix("." + image_format)
    height, width = (int(v) for v in np.shape(pixels))
    if image_format == "png":
        import io

        from PIL import Image

        buf = io.BytesIO()
        Image.fromarray(np.ascontiguousarray(pixels), mode="L").save(buf, format="PNG")
        atomic_write(pgm_file, buf.getvalue())
    else:
        header = f"P5\n# gtsom-nav write_ros_map\n{width} {height}\n255\n".encode("ascii")
        atomic_write(pgm_file, header + pixels.tobytes())

    def number(v: float) -> str:
        return repr(float(v))

    lines = [
        f"image: {pgm_file.name}",
        "mode: trinary",
        f"resolution: {number(grid.resolution)}",
        f"origin: [{number(grid.origin_x)}, {number(grid.origin_y)}, 0.0]",
        "negate: 0",
        "occupied_thresh: 0.65",
        "free_thresh: 0.196",
    ]
    if unknown_is_wall is not None:
        lines.append(f"unknown_is_wall: {'true' if unknown_is_wall else 'false'}")
    if starts is not None:
        rows = [_numbers(list(s), (3,), "starts", str(yaml_file)) for s in starts]
        if not all(math.isfinite(v) for r in rows for v in r):
            raise ValueError(f"{yaml_file}: starts must be finite")
        lines.append(
            "starts: [" + ", ".join("[" + ", ".join(map(number, r)) + "]" for r in rows) + "]"
        )
    if goal is not None:
        g = _numbers(list(goal), (2, 3), "goal", str(yaml_file))
        if not all(math.isfinite(v) for v in g):
            raise ValueError(f"{yaml_file}: goal must be finite")
        lines.append("goal: [" + ", ".join(map(number, g)) + "]")
    atomic_write(yaml_file, "\n".join(lines) + "\n")
    return pgm_file
