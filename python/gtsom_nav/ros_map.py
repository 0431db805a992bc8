"""ROS map_server maps (YAML + PGM/PNG image) as :class:`gtsom_nav.OccupancyGrid`.

:meth:`GridMapper.save_ros_map` writes them (C++); :func:`read_ros_map` reads one back as an
occupancy grid, for instance to give a map saved by an earlier run to the ``mcl`` mode::

    mapper.save_ros_map("runs/cross/map.yaml")
    prior = read_ros_map("runs/cross/map.yaml")
    mcl = GridMapper(GridMapperParams(mode="mcl"), seed=1, prior_map=prior)

The format is map_server's (http://wiki.ros.org/map_server#YAML_format): ``image``,
``resolution`` (metres per cell), ``origin`` ([x, y, yaw] of the lower-left pixel; yaw must be
0 here), ``negate``, ``occupied_thresh``, ``free_thresh`` and an optional ``mode``
(``trinary`` default, ``scale``, ``raw``). A pixel's occupancy is p = (255 - v) / 255 (or
v / 255 when negated); trinary and scale maps classify p > occupied_thresh as occupied
(1.0), p < free_thresh as free (0.0), anything between as unknown (0.5, or p itself for
scale); raw maps take v / 100 for v <= 100 and unknown above. Only binary 8-bit PGM (P5) is
read without further packages; PNG needs Pillow.
"""

from __future__ import annotations

import ast
import os
from pathlib import Path

import numpy as np

from gtsom_nav._core import OccupancyGrid

__all__ = ["read_ros_map", "read_ros_map_yaml"]


def _parse_value(text: str, path: Path, lineno: int) -> object:
    text = text.strip()
    if not text:
        return ""
    try:
        return ast.literal_eval(text)  # numbers and [a, b, c] lists
    except (ValueError, SyntaxError):
        if text.startswith("[") or text.startswith("{"):
            raise ValueError(f"{path}:{lineno}: cannot parse value {text!r}") from None
        return text.strip("'\"")  # a bare or quoted string (image file names)


def read_ros_map_yaml(yaml_path: str | os.PathLike) -> dict:
    """The keys of a map_server YAML file (a flat mapping: ``key: value`` per line).

    Raises FileNotFoundError for a missing file and ValueError naming the file and line for
    a line that is not ``key: value``.
    """
    path = Path(yaml_path)
    out: dict = {}
    for lineno, raw in enumerate(path.read_text().splitlines(), start=1):
        line = raw.split("#", 1)[0].rstrip()
        if not line.strip():
            continue
        if ":" not in line:
            raise ValueError(f"{path}:{lineno}: expected 'key: value', got {raw!r}")
        key, value = line.split(":", 1)
        out[key.strip()] = _parse_value(value, path, lineno)
    return out


def _read_pgm(path: Path) -> np.ndarray:
    data = path.read_bytes()
    tokens: list[bytes] = []
    pos = 0
    while len(tokens) < 4:  # magic, width, height, maxval; comments start with '#'
        while pos < len(data) and data[pos : pos + 1].isspace():
            pos += 1
        if pos < len(data) and data[pos : pos + 1] == b"#":
            while pos < len(data) and data[pos : pos + 1] not in (b"\n", b"\r"):
                pos += 1
            continue
        start = pos
        while pos < len(data) and not data[pos : pos + 1].isspace():
            pos += 1
        if start == pos:
            raise ValueError(f"{path}: truncated PGM header")
        tokens.append(data[start:pos])
    if tokens[0] != b"P5":
        raise ValueError(f"{path}: not a binary PGM (P5), magic {tokens[0]!r}")
    width, height, maxval = (int(t) for t in tokens[1:])
    if maxval != 255:
        raise ValueError(f"{path}: only 8-bit PGM (maxval 255) is supported, got {maxval}")
    pixels = np.frombuffer(data, dtype=np.uint8, count=width * height, offset=pos + 1)
    return pixels.reshape(height, width)


def _read_image(path: Path) -> np.ndarray:
    if not path.is_file():
        raise FileNotFoundError(f"map image not found: {path}")
    if path.suffix.lower() == ".pgm":
        return _read_pgm(path)
    try:
        from PIL import Image
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ValueError(f"{path}: reading {path.suffix} images needs Pillow") from e
    with Image.open(path) as img:
        return np.asarray(img.convert("L"), dtype=np.uint8)


def read_ros_map(yaml_path: str | os.PathLike) -> OccupancyGrid:
    """Read a map_server map as an OccupancyGrid (row 0 at the lowest y, as the grid's)."""
    path = Path(yaml_path)
    meta = read_ros_map_yaml(path)
    for key in ("image", "resolution", "origin"):
        if key not in meta:
            raise ValueError(f"{path}: missing key '{key}'")
    resolution = float(meta["resolution"])
    if not resolution > 0:
        raise ValueError(f"{path}: resolution must be > 0, got {meta['resolution']!r}")
    origin = meta["origin"]
    if not isinstance(origin, (list, tuple)) or len(origin) != 3:
        raise ValueError(f"{path}: origin must be [x, y, yaw], got {origin!r}")
    if float(origin[2]) != 0.0:
        raise ValueError(f"{path}: a rotated origin (yaw {origin[2]}) is not supported")
    occ_t = float(meta.get("occupied_thresh", 0.65))
    free_t = float(meta.get("free_thresh", 0.196))
    if not 0.0 <= free_t <= occ_t <= 1.0:
        raise ValueError(f"{path}: need 0 <= free_thresh <= occupied_thresh <= 1")
    mode = str(meta.get("mode", "trinary"))
    if mode not in ("trinary", "scale", "raw"):
        raise ValueError(f"{path}: unknown mode {mode!r} (trinary, scale or raw)")
    image = _read_image(path.parent / str(meta["image"]))
    v = image.astype(np.float64)
    if mode == "raw":
        prob = np.where(v <= 100, v / 100.0, 0.5)
    else:
        p = v / 255.0 if int(meta.get("negate", 0)) else (255.0 - v) / 255.0
        unknown = p if mode == "scale" else np.full_like(p, 0.5)
        prob = np.where(p > occ_t, 1.0, np.where(p < free_t, 0.0, unknown))
    # Image rows run from the top (highest y) down; the grid's row 0 is the lowest y.
    return OccupancyGrid(np.ascontiguousarray(prob[::-1]), resolution, (origin[0], origin[1]))
