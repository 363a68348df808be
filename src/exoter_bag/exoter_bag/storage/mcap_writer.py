"""A chunked MCAP writer made to survive a kill.

:class:`McapFileWriter` writes MCAP (ros2 profile) with the record classes of the ``mcap``
package: Header; Schema and Channel records straight to the file when they are added (so a
truncated file still declares every channel before its messages); messages into chunks that
are compressed (zstd, lz4 or none) and written, with their message indexes, whenever the
open chunk reaches ``chunk_size`` bytes or :meth:`flush_chunk` is called (the recorder calls
it on a timer). Each chunk goes to the OS in one unbuffered write, so after a SIGKILL the file
holds every complete chunk written so far. :meth:`close` writes DataEnd, the summary
(schemas, channels, statistics, chunk and metadata indexes, summary offsets) and the footer.
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path

import lz4.frame
import mcap
import zstandard
from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import (
    Channel,
    Chunk,
    ChunkIndex,
    DataEnd,
    Footer,
    Header,
    McapRecord,
    MessageIndex,
    Metadata,
    MetadataIndex,
    Schema,
    Statistics,
    SummaryOffset,
)

MAGIC = b"\x89MCAP0\r\n"
PROFILE = "ros2"
LIBRARY = f"exoter_bag writer (mcap-python {mcap.__version__})"
COMPRESSIONS = ("zstd", "lz4", "none")
DEFAULT_CHUNK_SIZE = 768 * 1024  # rosbag2's MCAP default
_MESSAGE_HEAD = struct.Struct("<BQHIQQ")  # opcode, length, channel, sequence, log, publish


def _record_bytes(record: McapRecord) -> bytes:
    builder = RecordBuilder()
    record.write(builder)
    return builder.end()


class McapFileWriter:
    """Writes one MCAP file; see the module docstring."""

    def __init__(self, path: Path, compression: str = "zstd",
                 chunk_size: int = DEFAULT_CHUNK_SIZE) -> None:
        if compression not in COMPRESSIONS:
            raise ValueError(f"compression must be one of {', '.join(COMPRESSIONS)}, "
                             f"got {compression!r}")
        self.path = path
        self.compression = compression
        self.chunk_size = chunk_size
        self._zstd = zstandard.ZstdCompressor(level=3) if compression == "zstd" else None
        self._file = open(path, "xb", buffering=0)
        self._offset = 0
        self.schemas: dict[int, Schema] = {}
        self.channels: dict[int, Channel] = {}
        self._chunk: list[bytes] = []
        self._chunk_len = 0
        self._chunk_start = 0
        self._chunk_end = 0
        self._chunk_index: dict[int, list[tuple[int, int]]] = {}
        self._chunk_indexes: list[ChunkIndex] = []
        self._metadata: list[Metadata] = []
        self.message_count = 0
        self.channel_counts: dict[int, int] = {}
        self.start_time: int | None = None
        self.end_time = 0
        self.closed = False
        self._write(MAGIC + _record_bytes(Header(profile=PROFILE, library=LIBRARY)))

    # -- writing ---------------------------------------------------------------------------
    def _write(self, data: bytes) -> None:
        view = memoryview(data)
        while view:
            written = self._file.write(view)
            view = view[written:]
        self._offset += len(data)

    def add_schema(self, name: str, encoding: str, data: bytes) -> int:
        schema = Schema(id=len(self.schemas) + 1, name=name, encoding=encoding, data=data)
        self.schemas[schema.id] = schema
        self._write(_record_bytes(schema))
        return schema.id

    def add_channel(self, topic: str, message_encoding: str, schema_id: int,
                    metadata: dict[str, str]) -> int:
        channel = Channel(id=len(self.channels) + 1, topic=topic,
                          message_encoding=message_encoding, schema_id=schema_id,
                          metadata=dict(metadata))
        self.channels[channel.id] = channel
        self.channel_counts[channel.id] = 0
        self._write(_record_bytes(channel))
        return channel.id

    def add_message(self, channel_id: int, log_time: int, publish_time: int, data: bytes,
                    sequence: int = 0) -> None:
        """Append a message to the open chunk (written once the chunk is full)."""
        if not self._chunk:
            self._chunk_start = self._chunk_end = log_time
        else:
            self._chunk_start = min(self._chunk_start, log_time)
            self._chunk_end = max(self._chunk_end, log_time)
        self._chunk_index.setdefault(channel_id, []).append((log_time, self._chunk_len))
        record = _MESSAGE_HEAD.pack(Opcode.MESSAGE, 22 + len(data), channel_id,
                                    sequence & 0xFFFFFFFF, log_time, publish_time) + data
        self._chunk.append(record)
        self._chunk_len += len(record)
        self.message_count += 1
        self.channel_counts[channel_id] += 1
        self.start_time = log_time if self.start_time is None else min(self.start_time, log_time)
        self.end_time = max(self.end_time, log_time)
        if self._chunk_len >= self.chunk_size:
            self.flush_chunk()

    def _compress(self, data: bytes) -> tuple[str, bytes]:
        if self._zstd is not None:
            return "zstd", self._zstd.compress(data)
        if self.compression == "lz4":
            return "lz4", lz4.frame.compress(data)
        return "", data

    def flush_chunk(self) -> None:
        """Compress the open chunk and write it and its message indexes to the file."""
        if not self._chunk:
            return
        raw = b"".join(self._chunk)
        compression, data = self._compress(raw)
        chunk_bytes = _record_bytes(Chunk(
            compression=compression, data=data, message_start_time=self._chunk_start,
            message_end_time=self._chunk_end, uncompressed_crc=zlib.crc32(raw),
            uncompressed_size=len(raw)))
        chunk_offset = self._offset
        index_offset = chunk_offset + len(chunk_bytes)
        offsets: dict[int, int] = {}
        parts = [chunk_bytes]
        length = 0
        for channel_id, records in self._chunk_index.items():
            offsets[channel_id] = index_offset + length
            part = _record_bytes(MessageIndex(channel_id=channel_id, records=records))
            parts.append(part)
            length += len(part)
        self._write(b"".join(parts))
        self._chunk_indexes.append(ChunkIndex(
            message_start_time=self._chunk_start, message_end_time=self._chunk_end,
            chunk_start_offset=chunk_offset, chunk_length=len(chunk_bytes),
            message_index_offsets=offsets, message_index_length=length,
            compression=compression, compressed_size=len(data), uncompressed_size=len(raw)))
        self._chunk, self._chunk_len, self._chunk_index = [], 0, {}

    def add_metadata(self, name: str, metadata: dict[str, str]) -> None:
        """A Metadata record, written at close (rosbag2 writes its 'rosbag2' record then)."""
        self._metadata.append(Metadata(name=name, metadata=dict(metadata)))

    def close(self) -> None:
        """Write the last chunk, the summary and the footer; close the file."""
        if self.closed:
            return
        self.flush_chunk()
        metadata_indexes = []
        for record in self._metadata:
            data = _record_bytes(record)
            metadata_indexes.append(MetadataIndex(offset=self._offset, length=len(data),
                                                  name=record.name))
            self._write(data)
        self._write(_record_bytes(DataEnd(data_section_crc=0)))
        summary_start = self._offset
        groups: list[tuple[int, list[McapRecord]]] = [
            (Opcode.SCHEMA, list(self.schemas.values())),
            (Opcode.CHANNEL, list(self.channels.values())),
            (Opcode.STATISTICS, [Statistics(
                message_count=self.message_count, schema_count=len(self.schemas),
                channel_count=len(self.channels), attachment_count=0,
                metadata_count=len(self._metadata), chunk_count=len(self._chunk_indexes),
                message_start_time=self.start_time or 0, message_end_time=self.end_time,
                channel_message_counts=dict(self.channel_counts))]),
            (Opcode.CHUNK_INDEX, list(self._chunk_indexes)),
            (Opcode.METADATA_INDEX, metadata_indexes),
        ]
        summary = bytearray()
        offsets = []
        for opcode, records in groups:
            if not records:
                continue
            start = len(summary)
            for record in records:
                summary += _record_bytes(record)
            offsets.append(SummaryOffset(group_opcode=opcode, group_start=summary_start + start,
                                         group_length=len(summary) - start))
        offset_start = summary_start + len(summary)
        for record in offsets:
            summary += _record_bytes(record)
        footer_head = struct.pack("<BQQQ", Opcode.FOOTER, 20, summary_start, offset_start)
        crc = zlib.crc32(footer_head, zlib.crc32(bytes(summary)))
        footer = _record_bytes(Footer(summary_start=summary_start,
                                      summary_offset_start=offset_start, summary_crc=crc))
        self._write(bytes(summary) + footer + MAGIC)
        self._file.close()
        self.closed = True

    def abandon(self) -> None:
        """Close the file as it is (no summary): what a crash leaves, for tests."""
        if not self.closed:
            self._file.close()
            self.closed = True
