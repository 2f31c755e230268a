"""Low-level MCAP I/O: a streaming chunked writer and index helpers for the reader.

The ``mcap`` package's writer compresses every chunk with zstd's default level (3),
which costs more than the whole rest of ingest for raw 16-bit depth.  This writer is
the same format with the level chosen by the caller (1 by default: ~2.5x faster,
~25 % larger depth), message records copied once, straight into a chunk buffer that is
reused from chunk to chunk, and every
index the seeking reader uses (message indexes, chunk indexes, statistics, summary
offsets, metadata indexes).  Reading goes through ``mcap.reader.make_reader``.

Spec: https://mcap.dev/spec.  Integers are little-endian.
"""

from __future__ import annotations

import struct
import zlib
from collections import defaultdict
from typing import IO

import numpy as np
import zstandard

try:  # ISA-L's CRC-32 is ~6x zlib's; the same checksum
    from isal.isal_zlib import crc32 as _crc32
except ImportError:  # pragma: no cover - depends on the environment
    from zlib import crc32 as _crc32
from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import (
    Channel,
    ChunkIndex,
    DataEnd,
    Footer,
    Header,
    Metadata,
    MetadataIndex,
    Schema,
    Statistics,
    SummaryOffset,
)

MAGIC = b"\x89MCAP0\r\n"
FOOTER_AND_MAGIC = 1 + 8 + 8 + 8 + 4 + len(MAGIC)

_MSG_HEAD = struct.Struct("<BQHIQQ")  # opcode, length, channel_id, sequence, log, publish
_MSG_FIXED = 2 + 4 + 8 + 8


def _byte_view(buf) -> memoryview:
    """A flat byte view of a buffer (bytes, bytearray, numpy array, ...)."""
    m = memoryview(buf)
    if m.nbytes == 0:
        return memoryview(b"")
    if not m.c_contiguous:
        m = memoryview(m.tobytes())
    return m if m.format == "B" and m.ndim == 1 else m.cast("B")


class McapStreamWriter:
    """Write an MCAP file front to back, one zstd chunk at a time.

    Parameters
    ----------
    stream : binary file opened for writing (seekable or not)
    chunk_size : target uncompressed bytes per chunk
    zstd_level : zstd compression level of the chunks (1 = fast, 3 = zstd's default)
    zstd_hash_log : log2 of the match finder's hash table (None = the level's own, 14 at
        level 1); 12 keeps the table in L1 cache: ~15 % faster on raw depth, ~4 % larger
    profile, library : the Header record's fields
    """

    def __init__(
        self,
        stream: IO[bytes],
        *,
        chunk_size: int = 4 << 20,
        zstd_level: int = 1,
        zstd_hash_log: int | None = 12,
        profile: str = "",
        library: str = "tgg",
    ) -> None:
        self.chunk_size = chunk_size
        self.zstd_level = zstd_level
        self.zstd_hash_log = zstd_hash_log
        self.profile = profile
        self.library = library
        self._stream = stream
        self._offset = 0
        if zstd_hash_log is None:
            self._compressor = zstandard.ZstdCompressor(level=zstd_level)
        else:
            params = zstandard.ZstdCompressionParameters.from_level(
                zstd_level, source_size=chunk_size, hash_log=zstd_hash_log
            )
            self._compressor = zstandard.ZstdCompressor(compression_params=params)
        self._schemas: dict[int, Schema] = {}
        self._channels: dict[int, Channel] = {}
        # the current chunk's records, uncompressed: a buffer kept from chunk to chunk (one
        # copy of each message, no join); _chunk_len bytes of it are in use
        self._chunk_buf = bytearray(chunk_size + (1 << 20))
        self._chunk_len = 0
        self._chunk_start = self._chunk_end = 0
        self._chunk_index: dict[int, list[tuple[int, int]]] = {}
        self._chunk_indexes: list[ChunkIndex] = []
        self._metadata_indexes: list[MetadataIndex] = []
        self._counts: dict[int, int] = defaultdict(int)
        self._n_messages = 0
        self._start = self._end = 0
        self._started = self._finished = False

    # --- records outside chunks -------------------------------------------------------------
    def _write(self, data: bytes) -> None:
        self._stream.write(data)
        self._offset += len(data)

    def _write_record(self, record) -> None:
        b = RecordBuilder()
        record.write(b)
        self._write(b.end())

    def start(self) -> None:
        self._write(MAGIC)
        self._write_record(Header(profile=self.profile, library=self.library))
        self._started = True

    def register_schema(self, name: str, encoding: str, data: bytes) -> int:
        """Add a schema; returns its id (> 0)."""
        sid = len(self._schemas) + 1
        self._schemas[sid] = Schema(id=sid, name=name, encoding=encoding, data=bytes(data))
        self._write_record(self._schemas[sid])
        return sid

    def register_channel(
        self,
        topic: str,
        message_encoding: str,
        schema_id: int,
        metadata: dict[str, str] | None = None,
    ) -> int:
        """Add a channel; returns its id (> 0)."""
        cid = len(self._channels) + 1
        self._channels[cid] = Channel(
            id=cid,
            topic=topic,
            message_encoding=message_encoding,
            schema_id=schema_id,
            metadata=dict(metadata or {}),
        )
        self._write_record(self._channels[cid])
        return cid

    def add_metadata(self, name: str, data: dict[str, str]) -> None:
        self._finish_chunk()
        offset = self._offset
        b = RecordBuilder()
        Metadata(name=name, metadata=dict(data)).write(b)
        raw = b.end()
        self._write(raw)
        self._metadata_indexes.append(MetadataIndex(offset=offset, length=len(raw), name=name))

    # --- messages ---------------------------------------------------------------------------
    def add_message(
        self,
        channel_id: int,
        log_time: int,
        data,
        publish_time: int | None = None,
        sequence: int = 0,
    ) -> None:
        """Append one message to the current chunk (``log_time`` in ns).

        data : the message bytes, any contiguous buffer, or a tuple/list of such buffers
               whose concatenation is the message (copied into the chunk at once, so the
               caller may reuse them afterwards)
        """
        if publish_time is None:
            publish_time = log_time
        views = (
            [_byte_view(p) for p in data] if isinstance(data, (tuple, list)) else [_byte_view(data)]
        )
        size = sum(v.nbytes for v in views)
        head = _MSG_HEAD.pack(
            Opcode.MESSAGE, _MSG_FIXED + size, channel_id, sequence, log_time, publish_time
        )
        if self._chunk_len == 0:
            self._chunk_start = self._chunk_end = log_time
        else:
            self._chunk_start = min(self._chunk_start, log_time)
            self._chunk_end = max(self._chunk_end, log_time)
        self._chunk_index.setdefault(channel_id, []).append((log_time, self._chunk_len))
        pos = self._chunk_len
        end = pos + len(head) + size
        buf = self._chunk_buf
        if end > len(buf):
            buf.extend(bytes(max(end - len(buf), len(buf) // 2)))
        buf[pos : pos + len(head)] = head
        pos += len(head)
        for v in views:
            buf[pos : pos + v.nbytes] = v
            pos += v.nbytes
        self._chunk_len = end
        if self._n_messages == 0:
            self._start = self._end = log_time
        else:
            self._start = min(self._start, log_time)
            self._end = max(self._end, log_time)
        self._n_messages += 1
        self._counts[channel_id] += 1
        if self._chunk_len >= self.chunk_size:
            self._finish_chunk()

    def _finish_chunk(self) -> None:
        if self._chunk_len == 0:
            return
        n_raw = self._chunk_len
        with memoryview(self._chunk_buf)[:n_raw] as raw:
            compressed = self._compressor.compress(raw)
            crc = _crc32(raw)
        chunk_start = self._offset
        compression = b"zstd"
        head = struct.pack(
            "<BQQQQI",
            Opcode.CHUNK,
            8 + 8 + 8 + 4 + 4 + len(compression) + 8 + len(compressed),
            self._chunk_start,
            self._chunk_end,
            n_raw,
            crc,
        )
        self._write(
            head
            + struct.pack("<I", len(compression))
            + compression
            + struct.pack("<Q", len(compressed))
        )
        self._write(compressed)
        chunk_length = self._offset - chunk_start
        offsets: dict[int, int] = {}
        index_start = self._offset
        parts = []
        pos = index_start
        for cid, entries in self._chunk_index.items():
            arr = np.asarray(entries, dtype="<u8").tobytes()
            rec = struct.pack("<BQHI", Opcode.MESSAGE_INDEX, 2 + 4 + len(arr), cid, len(arr)) + arr
            offsets[cid] = pos
            pos += len(rec)
            parts.append(rec)
        self._write(b"".join(parts))
        self._chunk_indexes.append(
            ChunkIndex(
                message_start_time=self._chunk_start,
                message_end_time=self._chunk_end,
                chunk_start_offset=chunk_start,
                chunk_length=chunk_length,
                message_index_offsets=offsets,
                message_index_length=self._offset - index_start,
                compression="zstd",
                compressed_size=len(compressed),
                uncompressed_size=n_raw,
            )
        )
        self._chunk_index = {}
        self._chunk_len = 0

    # --- end --------------------------------------------------------------------------------
    def finish(self) -> None:
        """Write the last chunk, the summary section and the footer (does not close)."""
        if self._finished:
            return
        self._finish_chunk()
        self._write_record(DataEnd(data_section_crc=0))
        summary_start = self._offset
        groups: list[tuple[int, list]] = [
            (Opcode.SCHEMA, list(self._schemas.values())),
            (Opcode.CHANNEL, list(self._channels.values())),
            (
                Opcode.STATISTICS,
                [
                    Statistics(
                        message_count=self._n_messages,
                        schema_count=len(self._schemas),
                        channel_count=len(self._channels),
                        attachment_count=0,
                        metadata_count=len(self._metadata_indexes),
                        chunk_count=len(self._chunk_indexes),
                        message_start_time=self._start,
                        message_end_time=self._end,
                        channel_message_counts=dict(self._counts),
                    )
                ],
            ),
            (Opcode.CHUNK_INDEX, self._chunk_indexes),
            (Opcode.METADATA_INDEX, self._metadata_indexes),
        ]
        b = RecordBuilder()
        offsets = []
        for opcode, records in groups:
            if not records:
                continue
            g0 = b.count
            for r in records:
                r.write(b)
            offsets.append(
                SummaryOffset(
                    group_opcode=opcode, group_start=summary_start + g0, group_length=b.count - g0
                )
            )
        summary_offset_start = summary_start + b.count
        for o in offsets:
            o.write(b)
        summary = b.end()
        crc = zlib.crc32(summary)
        crc = zlib.crc32(
            struct.pack("<BQQQ", Opcode.FOOTER, 8 + 8 + 4, summary_start, summary_offset_start), crc
        )
        self._write(summary)
        self._write_record(
            Footer(
                summary_start=summary_start,
                summary_offset_start=summary_offset_start,
                summary_crc=crc,
            )
        )
        self._write(MAGIC)
        self._finished = True


def read_message_index_times(
    stream: IO[bytes], chunk_indexes: list[ChunkIndex], channel_ids: set[int]
) -> np.ndarray:
    """log_time [ns] of every message on ``channel_ids``, from the message indexes.

    Reads only the small MessageIndex records after each chunk (16 bytes per message),
    never a chunk's data.  Returns an unsorted int64 array, shape (n_messages,).
    """
    out = []
    for ci in chunk_indexes:
        for cid, offset in ci.message_index_offsets.items():
            if cid not in channel_ids:
                continue
            stream.seek(offset)
            head = stream.read(1 + 8 + 2 + 4)
            if len(head) < 15 or head[0] != Opcode.MESSAGE_INDEX:
                raise ValueError(f"bad message index at byte {offset}")
            (n,) = struct.unpack_from("<I", head, 11)
            body = stream.read(n)
            if len(body) < n:
                raise ValueError(f"message index at byte {offset} is truncated")
            times = np.frombuffer(body, dtype="<u8").reshape(-1, 2)[:, 0]
            if len(times) and (
                int(times.min()) < ci.message_start_time or int(times.max()) > ci.message_end_time
            ):
                raise ValueError(f"message index at byte {offset} has times outside its chunk's")
            out.append(times)
    if not out:
        return np.zeros(0, dtype=np.int64)
    return np.concatenate(out).astype(np.int64)
