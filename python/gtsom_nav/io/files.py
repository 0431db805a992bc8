"""Writing files atomically, and CSV text in and out (the one writer and reader of every CSV
of a run or a sweep folder)."""

from __future__ import annotations

import csv
import io
import os
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

__all__ = ["LineAppender", "atomic_write", "atomic_write_chunks", "csv_text", "read_csv_rows"]


#: The process's umask, read once at import (reading it means setting it: not thread-safe).
_UMASK = os.umask(0o022)
os.umask(_UMASK)


def atomic_write(path: str | os.PathLike[str], data: str | bytes, *, durable: bool = False) -> None:
    """Write ``data`` to ``path`` atomically: a temporary file beside it, then a rename, so a
    killed process leaves the old file or the new one, never a part. ``durable`` also fsyncs
    the data before the rename (survives a power cut too; ~2 ms a call here). The folder is
    created when missing."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        os.fchmod(fd, 0o666 & ~_UMASK)  # mkstemp's 0600 -> what open() would have given
        if isinstance(data, bytes):
            with os.fdopen(fd, "wb") as fb:
                fb.write(data)
                if durable:
                    fb.flush()
                    os.fsync(fb.fileno())
        else:
            with os.fdopen(fd, "w", encoding="utf-8") as ft:
                ft.write(data)
                if durable:
                    ft.flush()
                    os.fsync(ft.fileno())
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_chunks(path: str | os.PathLike[str], chunks: Iterable[str]) -> None:
    """:func:`atomic_write` of the text ``chunks`` make, written as they come: a file too long
    to build as one string (a replay's situations.csv of 10^6 scans) costs a chunk's memory."""
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        os.fchmod(fd, 0o666 & ~_UMASK)
        with os.fdopen(fd, "w", encoding="utf-8") as ft:
            for chunk in chunks:
                ft.write(chunk)
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def csv_text(
    columns: Sequence[str],
    rows: Iterable[Mapping[str, Any]] = (),
    *,
    values: Iterable[Sequence[Any]] = (),
    header: bool = True,
) -> str:
    """The text of a CSV file: a header of ``columns`` (unless not ``header``: lines to
    append to one), then ``rows`` (dicts keyed by column) and ``values`` (sequences in column
    order). Lines end in ``\\n``."""
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=list(columns), lineterminator="\n")
    if header:
        writer.writeheader()
    writer.writerows(rows)
    csv.writer(out, lineterminator="\n").writerows(values)
    return out.getvalue()


def read_csv_rows(path: str | os.PathLike[str]) -> list[dict[str, str]]:
    """The rows of a CSV file with a header, as text (``csv.DictReader``). A file that is not
    UTF-8 CSV raises ValueError naming it (OSError as ``open`` raises it)."""
    with open(path, newline="", encoding="utf-8") as f:
        try:
            return list(csv.DictReader(f))
        except (csv.Error, UnicodeDecodeError) as e:
            raise ValueError(f"{os.fspath(path)}: not a readable CSV file ({e})") from None


class LineAppender:
    """A text file open for appending whole lines: each :meth:`append` is one ``write`` of
    complete lines, then a flush, so that a killed process leaves every line it appended in
    the file (the kernel has it) and at most one torn line at the end, if the kill came inside
    that ``write``. No fsync: after a power cut the file may lack its last lines (a reader
    must be able to redo them; a run's resume does, from its checkpoint). A context manager;
    the folder must exist."""

    def __init__(self, path: str | os.PathLike[str]):
        self.path = Path(path)
        self._file = open(self.path, "a", encoding="utf-8", newline="")

    def append(self, text: str) -> None:
        """Append ``text`` (whole lines, each ending in ``\\n``) and flush it to the OS."""
        self._file.write(text)
        self._file.flush()

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> LineAppender:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
