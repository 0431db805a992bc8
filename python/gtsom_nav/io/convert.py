"""``gtsom-nav convert IN OUT``: data between MRPT's and ROS's formats, chosen by the names.

==========================================  ==========================================
IN                                          OUT
==========================================  ==========================================
``FILE.rawlog`` (MRPT rawlog)               a ROS 2 bag folder (``DIR``, no suffix)
a ROS bag (``.bag``, ``.mcap``, ``.db3``,   a ROS 2 bag folder (``DIR``, no suffix)
a ROS 2 bag folder)
``FILE.simplemap`` / ``FILE.simplemap.gz``  a ROS map: ``MAP.yaml`` and ``MAP.pgm`` beside it
==========================================  ==========================================

A log goes through :class:`~gtsom_nav.io.scan_log.ScanLog` (so rawlog -> bag and bag -> bag
are exact: reading OUT gives the log read from IN, bit for bit); a simplemap through MRPT's
occupancy grid (:func:`gtsom_nav.io.rawlog.simplemap_to_occupancy_grid`,
:func:`gtsom_nav.io.ros_map.write_ros_map`). An existing OUT is refused unless ``force``, and
then only a file, or a folder that holds a ROS 2 bag and nothing else, is replaced: the new
OUT is written beside it (a hidden ``.OUT.*.tmp``) and then swapped in (Linux's atomic
exchange of two names), so that a full disk or a kill leaves the old OUT, never nothing.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path
from typing import Any

from gtsom_nav.analysis.constants import CONVERSIONS
from gtsom_nav.io.logs import log_kind, read_log

__all__ = ["CONVERSIONS", "convert"]


def _is_simplemap(path: Path) -> bool:
    return path.name.endswith((".simplemap", ".simplemap.gz"))


def _check_replaceable(out: Path, force: bool) -> None:
    """Refuse an existing ``out`` without ``force``, and with it anything but a file or a bag
    folder (nothing is removed here: :func:`_replace` does, once the new OUT is written)."""
    if not os.path.lexists(out):
        return
    if not force:
        raise FileExistsError(f"{out}: exists; give --force to replace it")
    if out.is_dir() and not out.is_symlink():
        names = {p.name for p in out.iterdir()}
        bag_files = {n for n in names if n.endswith((".mcap", ".db3", ".db3-shm", ".db3-wal"))}
        if "metadata.yaml" not in names or names - bag_files - {"metadata.yaml"}:
            raise FileExistsError(
                f"{out}: a folder that is not a ROS 2 bag; --force replaces only files and bags"
            )


def _remove(path: Path) -> None:
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path)
    else:
        path.unlink()


_RENAME_EXCHANGE = 2  # linux/fs.h


def _exchange(a: Path, b: Path) -> bool:
    """Swap ``a`` and ``b`` atomically (Linux renameat2 RENAME_EXCHANGE); False where the
    system cannot (then nothing changed)."""
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd = -100
    result = renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), _RENAME_EXCHANGE)
    return result == 0


def _replace(new: Path, out: Path) -> None:
    """Put the written ``new`` (beside ``out``) in ``out``'s place, then remove the old OUT: a
    failure or a kill at any moment leaves the old OUT or the new one (with the other beside
    it as a hidden ``.OUT.*.tmp``), never neither."""
    if not os.path.lexists(out):
        os.rename(new, out)
        return
    if _exchange(new, out):
        _remove(new)  # the old OUT, now at the temporary name
        return
    old = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".old.tmp", dir=out.parent))
    os.rename(out, old / out.name)
    os.rename(new, out)
    shutil.rmtree(old)


def convert(
    src: str | os.PathLike[str],
    out: str | os.PathLike[str],
    *,
    force: bool = False,
    storage: str = "mcap",
    resolution: float = 0.05,
    **bag_options: Any,
) -> str:
    """Convert ``src`` into ``out`` (the module docstring's table). Returns a one-line
    description of what was written. ValueError for a pair of names it does not convert."""
    src, out = Path(src), Path(out)
    kind = "simplemap" if _is_simplemap(src) else log_kind(src)
    if kind is None:
        raise ValueError(
            f"{src}: not a format gtsom-nav converts; it converts: " + "; ".join(CONVERSIONS)
        )
    if not os.path.exists(src):
        raise FileNotFoundError(2, "No such file or directory", str(src))
    if kind == "simplemap":
        if out.suffix != ".yaml":
            raise ValueError(f"{out}: a simplemap converts into a ROS map: give OUT as MAP.yaml")
        from gtsom_nav.io import rawlog, ros_map

        pgm = out.with_suffix(".pgm")
        if not force:
            for p in (out, pgm):
                if os.path.lexists(p):
                    raise FileExistsError(f"{p}: exists; give --force to replace it")
        grid = rawlog.simplemap_to_occupancy_grid(src, resolution=resolution)
        ros_map.write_ros_map(grid, out)
        return f"{out} (+ {pgm.name}): {grid.width} x {grid.height} cells of {resolution:g} m"
    if out.suffix:
        raise ValueError(
            f"{out}: a log converts into a ROS 2 bag, a folder: give OUT without a suffix "
            "(writing ROS 1 bags or single files is not supported)"
        )
    from gtsom_nav.io.ros_bag import write_ros2_bag

    _check_replaceable(out, force)
    log = read_log(src, **bag_options)
    # Written beside OUT, then put in its place: a full disk or a kill never costs the old OUT
    # (it was deleted first, and a half-written OUT then blocked every retry).
    out.parent.mkdir(parents=True, exist_ok=True)
    scratch = Path(tempfile.mkdtemp(prefix=f".{out.name}.", suffix=".tmp", dir=out.parent))
    try:
        write_ros2_bag(log, scratch / out.name, storage=storage)
        _replace(scratch / out.name, out)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    notes = "".join(f"; note: {n}" for n in log.notes)
    return f"{out}: a ROS 2 bag ({storage}) of {len(log)} scans of {log.n_rays} rays{notes}"
