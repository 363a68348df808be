"""Reading an MCAP file record by record as far as it is readable (for recovery).

:func:`scan` yields the messages of complete chunks (and unchunked messages) in file order
and records the schemas, channels and metadata it meets; it stops at the first record that
is cut off or does not parse (a chunk whose size, CRC or compression is wrong) and says where
and why.
"""

from __future__ import annotations

import io
import struct
import zlib
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import lz4.frame
import zstandard
from mcap.data_stream import ReadDataStream
from mcap.opcode import Opcode
from mcap.records import Channel, Chunk, Footer, Header, McapRecord, Message, Metadata, Schema

from exoter_bag.storage.mcap_writer import MAGIC

_RECORD_HEAD = struct.Struct("<BQ")


@dataclass
class ScanResult:
    """What :func:`scan` found: the readable records and where reading stopped."""

    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    metadata: list[Metadata] = field(default_factory=list)
    complete: bool = False  # footer and closing magic read
    stopped_at: int = 0  # byte offset where reading stopped
    problem: str = ""  # why it stopped, if not complete


def _parse(opcode: int, body: bytes) -> McapRecord | None:
    stream = ReadDataStream(io.BytesIO(body))
    kinds = {Opcode.SCHEMA: Schema, Opcode.CHANNEL: Channel, Opcode.METADATA: Metadata,
             Opcode.FOOTER: Footer, Opcode.HEADER: Header}
    if opcode == Opcode.MESSAGE:
        return Message.read(stream, len(body))
    if opcode == Opcode.CHUNK:
        return Chunk.read(stream)
    if opcode in kinds:
        return kinds[opcode].read(stream)
    return None  # indexes, statistics, summary offsets, data end: rebuilt by a writer


def _chunk_records(chunk: Chunk) -> list[tuple[int, bytes]]:
    if chunk.compression == "zstd":
        raw = zstandard.ZstdDecompressor().decompress(chunk.data,
                                                       max_output_size=chunk.uncompressed_size)
    elif chunk.compression == "lz4":
        raw = lz4.frame.decompress(chunk.data)
    elif chunk.compression == "":
        raw = chunk.data
    else:
        raise ValueError(f"unknown chunk compression {chunk.compression!r}")
    if len(raw) != chunk.uncompressed_size:
        raise ValueError("chunk size mismatch")
    if chunk.uncompressed_crc and zlib.crc32(raw) != chunk.uncompressed_crc:
        raise ValueError("chunk CRC mismatch")
    out, pos = [], 0
    while pos < len(raw):
        if pos + 9 > len(raw):
            raise ValueError("record cut inside a chunk")
        opcode, length = _RECORD_HEAD.unpack_from(raw, pos)
        if pos + 9 + length > len(raw):
            raise ValueError("record cut inside a chunk")
        out.append((opcode, raw[pos + 9:pos + 9 + length]))
        pos += 9 + length
    return out


def scan(path: Path, result: ScanResult) -> Iterator[Message]:
    """Yield the messages of an MCAP file in file order, as far as it is readable.

    Schemas, channels and metadata records go into ``result``; when the generator ends,
    ``result`` says whether the file was complete and, if not, where and why reading stopped.
    A chunk is all or nothing: a damaged chunk ends the scan before any of its messages.
    """
    with open(path, "rb") as f:
        size = f.seek(0, io.SEEK_END)
        f.seek(0)
        if f.read(len(MAGIC)) != MAGIC:
            result.problem = "not an MCAP file (no MCAP magic at its start)"
            return
        pos = len(MAGIC)
        while True:
            result.stopped_at = pos
            head = f.read(9)
            if len(head) < 9:
                result.problem = f"truncated at byte {pos} of {size} (no footer)"
                return
            opcode, length = _RECORD_HEAD.unpack(head)
            if length > size - pos - 9:
                result.problem = f"truncated at byte {pos} of {size} (a record is cut off)"
                return
            body = f.read(length)
            try:
                record = _parse(opcode, body)
                inner = _chunk_records(record) if isinstance(record, Chunk) else []
                messages = [Message.read(ReadDataStream(io.BytesIO(b)), len(b))
                            for op, b in inner if op == Opcode.MESSAGE]
                for op, b in inner:
                    if op in (Opcode.SCHEMA, Opcode.CHANNEL):
                        _remember(result, _parse(op, b))
            except Exception as exc:  # noqa: BLE001 - any parse failure means damage here
                result.problem = f"damaged at byte {pos} of {size} ({exc or type(exc).__name__})"
                return
            pos += 9 + length
            if isinstance(record, Footer):
                result.complete = f.read(len(MAGIC)) == MAGIC
                result.stopped_at = pos
                if not result.complete:
                    result.problem = "no MCAP magic after the footer"
                return
            _remember(result, record)
            if isinstance(record, Message):
                yield record
            yield from messages


def _remember(result: ScanResult, record: McapRecord | None) -> None:
    if isinstance(record, Schema):
        result.schemas.setdefault(record.id, record)
    elif isinstance(record, Channel):
        result.channels.setdefault(record.id, record)
    elif isinstance(record, Metadata):
        result.metadata.append(record)
