"""Decode the few Foxglove protobuf messages a recording holds, without ``google.protobuf``,
and encode the two image messages of every frame without copying their pixels.

foxglove-sdk encodes messages (``foxglove.messages.X(...).encode()``) but cannot decode
them, and the protobuf runtime is not a dependency, so the reader parses the wire format
itself.  Only the wire format is needed: field numbers below are those of the Foxglove
``.proto`` files (checked against foxglove-sdk's encoder in tests/test_recording.py).

Each ``decode_*`` takes the message bytes and returns plain Python / numpy values.
Unknown fields are skipped, so newer schema versions still read.

``compressed_image_parts`` / ``raw_image_parts`` give a message as ``(head, data, tail)``:
the bytes ``foxglove.messages.CompressedImage`` / ``RawImage`` would encode, with the
image buffer in the middle passed through as it is (the writer copies it once, into the
chunk), instead of foxglove-sdk's three copies of a 600 kB depth image per frame.
Checked byte for byte against foxglove-sdk in tests/test_recording_fast.py.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np

from tgg_cli.errors import RecordingError

# wire types
_VARINT, _I64, _LEN, _I32 = 0, 1, 2, 5


def _varint(buf: memoryview, i: int) -> tuple[int, int]:
    value = shift = 0
    while True:
        if i >= len(buf):
            raise RecordingError("protobuf message ends inside a varint")
        c = buf[i]
        i += 1
        value |= (c & 0x7F) << shift
        if c < 0x80:
            return value, i
        shift += 7


def fields(data: bytes | memoryview) -> dict[int, list]:
    """Split one protobuf message into ``{field_number: [raw values in order]}``.

    Varints come back as ``int``, fixed 32/64-bit values as 4/8-byte ``memoryview``,
    length-delimited values as ``memoryview`` slices of ``data`` (no copy).
    """
    buf = memoryview(data)
    out: dict[int, list] = {}
    i, n = 0, len(buf)
    while i < n:
        key, i = _varint(buf, i)
        number, wire = key >> 3, key & 7
        if wire == _VARINT:
            value, i = _varint(buf, i)
        elif wire == _LEN:
            length, i = _varint(buf, i)
            if i + length > n:
                raise RecordingError("protobuf field runs past the end of its message")
            value = buf[i : i + length]
            i += length
        elif wire == _I64:
            value = buf[i : i + 8]
            i += 8
        elif wire == _I32:
            value = buf[i : i + 4]
            i += 4
        else:
            raise RecordingError(f"unsupported protobuf wire type {wire}")
        if i > n:
            raise RecordingError("protobuf message is truncated")
        out.setdefault(number, []).append(value)
    return out


def _last(f: dict[int, list], number: int, default=None):
    values = f.get(number)
    return values[-1] if values else default


def _str(f: dict[int, list], number: int) -> str:
    v = _last(f, number)
    return "" if v is None else bytes(v).decode("utf-8", errors="replace")


def _fixed32(f: dict[int, list], number: int) -> int:
    """A ``fixed32`` field (Foxglove's width/height/step)."""
    v = _last(f, number)
    if v is None:
        return 0
    if isinstance(v, int):  # tolerate a uint32 varint
        return v
    return struct.unpack("<I", v)[0]


def _double(v) -> float:
    return struct.unpack("<d", v)[0]


def _doubles(f: dict[int, list], number: int) -> np.ndarray:
    """A repeated double, packed (one LEN value) or not (several I64 values)."""
    parts = []
    for v in f.get(number, ()):
        parts.append(np.frombuffer(v, dtype="<f8"))
    return np.concatenate(parts) if parts else np.zeros(0)


def _timestamp_ns(f: dict[int, list], number: int = 1) -> int:
    v = _last(f, number)
    if v is None:
        return 0
    t = fields(v)
    return int(_last(t, 1, 0)) * 1_000_000_000 + int(_last(t, 2, 0))


# --- foxglove.CompressedImage: 1 timestamp, 2 data, 3 format, 4 frame_id --------------------


@dataclass
class CompressedImageMsg:
    timestamp_ns: int
    frame_id: str
    data: memoryview
    format: str


def decode_compressed_image(data: bytes) -> CompressedImageMsg:
    f = fields(data)
    return CompressedImageMsg(
        _timestamp_ns(f), _str(f, 4), _last(f, 2, memoryview(b"")), _str(f, 3)
    )


# --- foxglove.RawImage: 1 timestamp, 2 width, 3 height, 4 encoding, 5 step, 6 data, 7 frame_id


@dataclass
class RawImageMsg:
    timestamp_ns: int
    frame_id: str
    width: int
    height: int
    encoding: str
    step: int
    data: memoryview


def decode_raw_image(data: bytes) -> RawImageMsg:
    f = fields(data)
    return RawImageMsg(
        _timestamp_ns(f),
        _str(f, 7),
        _fixed32(f, 2),
        _fixed32(f, 3),
        _str(f, 4),
        _fixed32(f, 5),
        _last(f, 6, memoryview(b"")),
    )


# --- foxglove.CameraCalibration: 1 timestamp, 2 width, 3 height, 4 distortion_model, 5 D,
#     6 K, 7 R, 8 P, 9 frame_id ---------------------------------------------------------------


@dataclass
class CameraCalibrationMsg:
    timestamp_ns: int
    frame_id: str
    width: int
    height: int
    distortion_model: str
    D: np.ndarray  # noqa: N815 - the schema's names
    K: np.ndarray  # noqa: N815
    R: np.ndarray  # noqa: N815
    P: np.ndarray  # noqa: N815


def decode_camera_calibration(data: bytes) -> CameraCalibrationMsg:
    f = fields(data)
    return CameraCalibrationMsg(
        _timestamp_ns(f),
        _str(f, 9),
        _fixed32(f, 2),
        _fixed32(f, 3),
        _str(f, 4),
        _doubles(f, 5),
        _doubles(f, 6),
        _doubles(f, 7),
        _doubles(f, 8),
    )


# --- foxglove.FrameTransforms: 1 repeated FrameTransform --------------------------------------
#     FrameTransform: 1 timestamp, 2 parent_frame_id, 3 child_frame_id, 4 translation (Vector3:
#     1 x, 2 y, 3 z), 5 rotation (Quaternion: 1 x, 2 y, 3 z, 4 w)


@dataclass
class FrameTransformMsg:
    timestamp_ns: int
    parent_frame_id: str
    child_frame_id: str
    translation: tuple[float, float, float]
    rotation: tuple[float, float, float, float]  # x, y, z, w


def _vector(v, n: int, defaults: tuple[float, ...]) -> tuple[float, ...]:
    if v is None:
        return defaults
    f = fields(v)
    return tuple(_double(_last(f, k + 1)) if f.get(k + 1) else defaults[k] for k in range(n))


def decode_frame_transforms(data: bytes) -> list[FrameTransformMsg]:
    out = []
    for sub in fields(data).get(1, ()):
        f = fields(sub)
        out.append(
            FrameTransformMsg(
                _timestamp_ns(f),
                _str(f, 2),
                _str(f, 3),
                _vector(_last(f, 4), 3, (0.0, 0.0, 0.0)),  # type: ignore[arg-type]
                # protobuf's default for a missing field is 0, also for w
                _vector(_last(f, 5), 4, (0.0, 0.0, 0.0, 0.0)),  # type: ignore[arg-type]
            )
        )
    return out


# --- foxglove.Log: 1 timestamp, 2 level, 3 message, 4 name, 5 file, 6 line -------------------


@dataclass
class LogMsg:
    timestamp_ns: int
    level: int
    message: str
    name: str


def decode_log(data: bytes) -> LogMsg:
    f = fields(data)
    return LogMsg(_timestamp_ns(f), int(_last(f, 2, 0)), _str(f, 3), _str(f, 4))


# --- encoding (the per-frame image messages) --------------------------------------------------


def _put_varint(value: int) -> bytes:
    out = bytearray()
    while value > 0x7F:
        out.append((value & 0x7F) | 0x80)
        value >>= 7
    out.append(value)
    return bytes(out)


def _key(number: int, wire: int) -> bytes:
    return _put_varint((number << 3) | wire)


def _len_field(number: int, value: bytes) -> bytes:
    """A length-delimited field; proto3 leaves out an empty one."""
    return _key(number, _LEN) + _put_varint(len(value)) + value if value else b""


def _fixed32_field(number: int, value: int) -> bytes:
    return _key(number, _I32) + struct.pack("<I", value) if value else b""


def _timestamp_field(ns: int) -> bytes:
    """Field 1, a ``google.protobuf.Timestamp`` (always written, as foxglove-sdk does)."""
    sec, nsec = divmod(int(ns), 1_000_000_000)
    body = (_key(1, _VARINT) + _put_varint(sec) if sec else b"") + (
        _key(2, _VARINT) + _put_varint(nsec) if nsec else b""
    )
    return _key(1, _LEN) + _put_varint(len(body)) + body


def _data_head(number: int, n: int) -> bytes:
    return _key(number, _LEN) + _put_varint(n) if n else b""


def compressed_image_parts(ns: int, data, fmt: str, frame_id: str) -> tuple[bytes, object, bytes]:
    """``foxglove.CompressedImage`` as (head, data, tail); data : any contiguous buffer."""
    n = memoryview(data).nbytes
    head = _timestamp_field(ns) + _data_head(2, n)
    tail = _len_field(3, fmt.encode()) + _len_field(4, frame_id.encode())
    return head, data, tail


def raw_image_parts(
    ns: int, width: int, height: int, encoding: str, step: int, data, frame_id: str
) -> tuple[bytes, object, bytes]:
    """``foxglove.RawImage`` as (head, data, tail); data : contiguous buffer, rows packed."""
    n = memoryview(data).nbytes
    head = (
        _timestamp_field(ns)
        + _fixed32_field(2, width)
        + _fixed32_field(3, height)
        + _len_field(4, encoding.encode())
        + _fixed32_field(5, step)
        + _data_head(6, n)
    )
    return head, data, _len_field(7, frame_id.encode())
