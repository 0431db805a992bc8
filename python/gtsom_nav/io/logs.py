"""Any laser log by its name: :func:`read_log` reads an MRPT rawlog (``.rawlog``, through
:func:`gtsom_nav.io.rawlog.read_rawlog`, C++) or a ROS bag (a ``.bag`` file, a ``.mcap`` or
``.db3`` file, or a ROS 2 bag folder, through :func:`gtsom_nav.io.ros_bag.read_bag`) into a
:class:`~gtsom_nav.io.scan_log.ScanLog`; :func:`log_kind` tells which a path is."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from gtsom_nav.io.scan_log import ScanLog, ScanStream

__all__ = ["LOG_KINDS", "log_kind", "open_log", "read_log", "read_rawlog"]

#: What :func:`log_kind` recognises, and by what.
LOG_KINDS = {
    "rawlog": "an MRPT rawlog: FILE.rawlog",
    "bag": "a ROS bag: FILE.bag (ROS 1), FILE.mcap or FILE.db3, or a ROS 2 bag folder "
    "(holding metadata.yaml)",
}


def log_kind(path: str | os.PathLike[str]) -> str | None:
    """ "rawlog", "bag" or None (not a log by its name)."""
    p = Path(path)
    if p.name.endswith((".rawlog", ".rawlog.gz")):
        return "rawlog"
    if p.suffix in (".bag", ".mcap", ".db3") or (p / "metadata.yaml").is_file():
        return "bag"
    return None


def read_rawlog(path: str | os.PathLike[str], **options: Any) -> ScanLog:
    """:func:`gtsom_nav.io.rawlog.read_rawlog` (MRPT's CRawlog, in the core), imported on
    first use."""
    from gtsom_nav.io import rawlog

    return rawlog.read_rawlog(path, **options)


def read_log(path: str | os.PathLike[str], **bag_options: Any) -> ScanLog:
    """The log at ``path`` (:func:`log_kind`); ``bag_options`` go to ``read_bag`` (topics,
    ``skip_gaps``, ...). A missing path is FileNotFoundError; an unknown kind a ValueError."""
    kind = log_kind(path)
    if kind is None:
        known = "; ".join(LOG_KINDS.values())
        raise ValueError(f"{os.fspath(path)}: not a laser log by its name (known: {known})")
    if not os.path.exists(path):
        raise FileNotFoundError(2, "No such file or directory", os.fspath(path))
    if kind == "rawlog":
        if bag_options:
            raise ValueError(f"{', '.join(bag_options)}: options of ROS bags, not of rawlogs")
        return read_rawlog(path)
    from gtsom_nav.io.ros_bag import read_bag

    return read_bag(path, **bag_options)


def open_log(path: str | os.PathLike[str], **bag_options: Any) -> ScanLog | ScanStream:
    """The log at ``path`` for one pass over its scans (a replay): a bag as a
    :class:`~gtsom_nav.io.scan_log.ScanStream` (its ranges read as they are used, so memory
    does not grow with the log's length), a rawlog as :func:`read_log` reads it (MRPT's
    reader holds the file). Same checks and errors as :func:`read_log`."""
    kind = log_kind(path)
    if kind != "bag":
        return read_log(path, **bag_options)
    if not os.path.exists(path):
        raise FileNotFoundError(2, "No such file or directory", os.fspath(path))
    from gtsom_nav.io.ros_bag import stream_bag

    return stream_bag(path, **bag_options)
