"""What can still be read from a damaged (truncated or corrupt) MCAP file.

The reader needs the summary at the end of the file; a file cut short (a crash, a
full disk, a copy interrupted) has none.  :func:`salvage` walks the records from the
front instead, decompresses as much of a cut-off chunk as the bytes allow, skips a
chunk that fails to decompress or fails its CRC, and reports what it found.
"""

from __future__ import annotations

import io
import struct
import zlib
from pathlib import Path
from typing import Any

import zstandard
from mcap.data_stream import ReadDataStream
from mcap.opcode import Opcode
from mcap.records import Channel, Message, Schema

from tgg_cli.errors import RecordingError
from tgg_cli.recording import protobuf as pb
from tgg_cli.recording import schemas as S
from tgg_cli.recording.mcap_io import MAGIC


class _Scan:
    def __init__(self) -> None:
        self.schemas: dict[int, str] = {}
        self.channels: dict[int, Channel] = {}
        self.counts: dict[int, int] = {}
        self.frame_times: set[int] = set()
        self.utterances: list[tuple[int, str, str]] = []
        self.first: int | None = None
        self.last: int | None = None
        self.problems: list[str] = []

    def record(self, opcode: int, body: bytes) -> None:
        stream = ReadDataStream(io.BytesIO(body))
        if opcode == Opcode.SCHEMA:
            s = Schema.read(stream)
            self.schemas[s.id] = s.name
        elif opcode == Opcode.CHANNEL:
            c = Channel.read(stream)
            self.channels[c.id] = c
        elif opcode == Opcode.MESSAGE:
            self.message(Message.read(stream, len(body)))

    def message(self, m: Message) -> None:
        self.counts[m.channel_id] = self.counts.get(m.channel_id, 0) + 1
        self.first = m.log_time if self.first is None else min(self.first, m.log_time)
        self.last = m.log_time if self.last is None else max(self.last, m.log_time)
        ch = self.channels.get(m.channel_id)
        if ch is None:
            return
        if ch.topic in (S.COLOR_TOPIC, S.DEPTH_TOPIC):
            self.frame_times.add(m.log_time)
        elif ch.topic == S.UTTERANCE_TOPIC:
            try:
                log = pb.decode_log(m.data)
            except RecordingError:
                return
            self.utterances.append((m.log_time, log.message, log.name or "person"))

    def records(self, data: bytes) -> None:
        """Every complete record in ``data`` (a chunk's records)."""
        i = 0
        while i + 9 <= len(data):
            opcode, length = struct.unpack_from("<BQ", data, i)
            if i + 9 + length > len(data):
                break
            self.record(opcode, data[i + 9 : i + 9 + length])
            i += 9 + length

    def chunk(self, body: bytes, offset: int, complete: bool) -> None:
        try:
            _start, _end, usize, crc, clen = struct.unpack_from("<QQQII", body, 0)
            compression = body[32 : 32 + clen].decode()
            (dlen,) = struct.unpack_from("<Q", body, 32 + clen)
        except (struct.error, UnicodeDecodeError):
            self.problems.append(f"chunk at byte {offset} has a broken header")
            return
        payload = body[40 + clen : 40 + clen + dlen]
        if compression == "zstd":
            try:
                if complete:
                    raw = zstandard.ZstdDecompressor().decompress(payload, max_output_size=usize)
                else:  # cut off: decode the prefix the bytes allow
                    raw = zstandard.ZstdDecompressor().decompressobj().decompress(payload)
            except zstandard.ZstdError:
                self.problems.append(f"chunk at byte {offset} does not decompress (corrupt)")
                return
        elif compression == "":
            raw = payload
        else:
            self.problems.append(f"chunk at byte {offset} uses {compression!r} compression")
            return
        if complete and crc and zlib.crc32(raw) != crc:
            self.problems.append(f"chunk at byte {offset} fails its CRC (corrupt)")
            return
        self.records(raw)


def salvage(path) -> dict[str, Any]:
    """Read a damaged MCAP front to back, as far as it goes.

    Returns ``{"path", "error": what is wrong (None if nothing was), "frames": frames
    seen, "duration_s", "channels": {topic: {"schema", "count"}}, "utterances": [...]}``.
    """
    p = Path(path)
    scan = _Scan()
    complete = False
    with open(p, "rb") as f:
        if f.read(len(MAGIC)) != MAGIC:
            scan.problems.append("not an MCAP file (bad magic bytes)")
        else:
            while True:
                offset = f.tell()
                head = f.read(9)
                if len(head) < 9:
                    scan.problems.append(f"truncated at byte {offset} (no footer)")
                    break
                opcode, length = struct.unpack("<BQ", head)
                body = f.read(length) if length < (1 << 32) else b""
                if len(body) < length:
                    if opcode == Opcode.CHUNK:
                        scan.chunk(body, offset, complete=False)
                        scan.problems.append(f"truncated inside the chunk at byte {offset}")
                    else:
                        scan.problems.append(f"truncated inside a record at byte {offset}")
                    break
                if opcode == Opcode.CHUNK:
                    scan.chunk(body, offset, complete=True)
                elif opcode == Opcode.FOOTER:
                    complete = True
                    break
                else:
                    try:
                        scan.record(opcode, body)
                    except Exception:  # a broken record: note it, go on with the next one
                        scan.problems.append(f"record at byte {offset} is corrupt")
    start = scan.first or 0
    return {
        "path": str(p),
        "error": "; ".join(scan.problems) if scan.problems else None,
        "complete": complete,
        "frames": len(scan.frame_times),
        "duration_s": ((scan.last - start) / 1e9) if scan.last is not None else 0.0,
        "channels": {
            ch.topic: {
                "schema": scan.schemas.get(ch.schema_id, ""),
                "count": scan.counts.get(cid, 0),
            }
            for cid, ch in scan.channels.items()
        },
        "utterances": [
            {"t": (t - start) / 1e9, "text": m, "speaker": s} for t, m, s in sorted(scan.utterances)
        ],
    }
