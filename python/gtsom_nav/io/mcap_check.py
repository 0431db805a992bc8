"""The CRC-32 checksums of an MCAP file, checked where the writer filled them in.

MCAP (https://mcap.dev/spec) carries optional CRC-32s (zlib's): each Chunk record's
``uncompressed_crc`` over its records, and the Footer's ``summary_crc`` over the summary
section (both checked here), and the DataEnd record's ``data_section_crc`` (not checked: its
coverage of the leading magic is read differently by writers). A writer may leave any of them
0, meaning "not computed": rosbags (which writes gtsom-nav's bags) leaves all of
them 0, and the other bag formats (ROS 1 ``.bag``, sqlite3 ``.db3``) carry no checksum at all,
so a flipped byte in such a bag is not detected (docs/robustness.md). Where a CRC is present,
:func:`check_mcap_crcs` checks it, reading the file once, a record at a time (memory: the
largest chunk).

Only checksums are checked here: a file whose structure is broken (truncated, a record's
length beyond the end) is left to the bag reader, which names what it could not read.
"""

from __future__ import annotations

import os
import struct
import zlib
from pathlib import Path

__all__ = ["MAGIC", "McapChecksumError", "check_mcap_crcs"]

MAGIC = b"\x89MCAP0\r\n"
_CHUNK, _DATA_END, _FOOTER = 0x06, 0x0F, 0x02
_BLOCK = 1 << 20  # bytes read at a time for the summary CRC
_MAX_CHUNK = 1 << 30  # a longer chunk (a damaged length, most likely) is left unchecked


class McapChecksumError(ValueError):
    """An MCAP file whose content does not match one of its CRC-32s (the message names the
    file, the record and its byte offset)."""


def _decompress(compression: str, data: bytes, size: int) -> bytes | None:
    """A chunk's records, or None when its compression cannot be undone here."""
    if compression == "":
        return data
    try:
        if compression == "zstd":
            import zstandard  # type: ignore[import-not-found]

            return zstandard.ZstdDecompressor().decompress(data, max_output_size=size)
        if compression == "lz4":
            import lz4.frame  # type: ignore[import-untyped]

            return lz4.frame.decompress(data)
    except ImportError:
        return None
    return None


def check_mcap_crcs(path: str | os.PathLike[str]) -> int:
    """Check every non-zero CRC of the MCAP file at ``path``; returns how many were checked
    (0 for a file that carries none, such as rosbags writes). McapChecksumError naming the
    file and the record on a mismatch."""
    path = Path(path)
    size = path.stat().st_size
    checked = 0
    with open(path, "rb") as f:
        if f.read(len(MAGIC)) != MAGIC:
            return 0  # not MCAP by its magic: the reader says so
        offset = len(MAGIC)
        summary_start = None
        while offset + 9 <= size:
            head = f.read(9)
            if len(head) < 9:
                return checked
            opcode, length = head[0], struct.unpack_from("<Q", head, 1)[0]
            if length > size - offset - 9:
                return checked  # broken structure: the reader's to report
            if opcode == _DATA_END:
                summary_start = offset + 9 + length
                break
            if opcode == _CHUNK and 32 <= length <= _MAX_CHUNK:
                body = f.read(length)
                _, _, usize, stored, clen = struct.unpack_from("<QQQII", body, 0)
                if stored and 32 + clen + 8 <= length:
                    compression = body[32 : 32 + clen].decode("utf-8", "replace")
                    rlen = struct.unpack_from("<Q", body, 32 + clen)[0]
                    data = body[40 + clen : 40 + clen + rlen]
                    records = _decompress(compression, data, usize)
                    if records is not None:
                        checked += 1
                        if zlib.crc32(records) != stored:
                            raise McapChecksumError(
                                f"{path}: the chunk at byte {offset} does not match its CRC-32 "
                                f"(stored {stored:#010x}, computed {zlib.crc32(records):#010x}):"
                                " the file is damaged"
                            )
            else:
                f.seek(length, os.SEEK_CUR)
            offset += 9 + length
        if summary_start is None or size < summary_start + len(MAGIC) + 9 + 20:
            return checked
        # The footer: opcode, length, summary_start, summary_offset_start, summary_crc; then
        # the magic. Its CRC covers the summary section up to the CRC field itself.
        footer = size - len(MAGIC) - 9 - 20
        f.seek(footer)
        tail = f.read(9 + 20)
        if tail[0] != _FOOTER:
            return checked
        start, _, stored = struct.unpack_from("<QQI", tail, 9)
        if not stored or not start:
            return checked
        begin = start
        if not summary_start <= begin <= footer:
            return checked
        f.seek(begin)
        crc = 0
        left = footer + 9 + 16 - begin
        while left:
            block = f.read(min(left, _BLOCK))
            if not block:
                return checked
            crc = zlib.crc32(block, crc)
            left -= len(block)
        if crc != stored:
            raise McapChecksumError(
                f"{path}: the summary section does not match its CRC-32 (footer at byte "
                f"{footer}: stored {stored:#010x}, computed {crc:#010x}): the file is damaged"
            )
        return checked + 1
