"""The streaming recording writer.

The file appears only when complete (:class:`tgg_cli.atomic.atomic_path`): messages go
to a temporary file beside the target (``.NAME.XXXX.part.mcap``), which ``close()``
renames over the target.  Any exception (KeyboardInterrupt and SIGTERM included) inside
a ``with RecordingWriter(...)`` block, or a writer dropped without ``close()``, removes
the temporary file and leaves an existing target untouched.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from tgg_cli.atomic import atomic_path, check_output
from tgg_cli.errors import InputError
from tgg_cli.recording import protobuf as pb
from tgg_cli.recording import schemas as S
from tgg_cli.recording.mcap_io import McapStreamWriter
from tgg_cli.recording.types import Annotation, FrameDetections, WorldObject
from tgg_cli.scene import Intrinsics


@dataclass
class EncodedColor:
    """A colour image kept in its file encoding, stored as it is (no decode/re-encode).

    data : the encoded bytes; format : "png" or "jpeg"; width, height : pixels
    """

    data: bytes
    format: str
    width: int
    height: int

    @property
    def shape(self) -> tuple[int, int, int]:
        return (self.height, self.width, 3)


class RecordingWriter:
    """Write a tgg recording (MCAP, zstd chunks) as messages arrive.

    Parameters
    ----------
    path : output ``.mcap`` file; appears only at ``close()``
    force : overwrite an existing ``path`` (otherwise :class:`InputError`, file untouched)
    png : store colour losslessly as PNG instead of JPEG
    jpeg_quality : JPEG quality 1..100
    start_ns : log_time of ``t = 0`` [ns]; every ``t`` argument is seconds after it
    chunk_size : target uncompressed bytes per MCAP chunk
    zstd_level : chunk compression level
    zstd_hash_log : log2 of zstd's match-finder table (None = the level's own); the
        default 12 compresses ~15 % faster for files a few % larger (ingest speed);
        the corpus, built once and kept, uses None for the smaller files
    """

    def __init__(
        self,
        path,
        *,
        force: bool = False,
        png: bool = False,
        jpeg_quality: int = 90,
        start_ns: int = 0,
        chunk_size: int = 4 << 20,
        zstd_level: int = 1,
        zstd_hash_log: int | None = 12,
    ) -> None:
        if not 1 <= int(jpeg_quality) <= 100:
            raise InputError(f"jpeg quality must be 1..100, got {jpeg_quality}")
        if int(start_ns) < 0:
            raise InputError(f"start_ns must be >= 0, got {start_ns}")
        self.path = check_output(path, force=force)
        self.force = force
        self.png = png
        self.jpeg_quality = int(jpeg_quality)
        self.start_ns = int(start_ns)
        self._size: tuple[int, int] | None = None  # (height, width) of the first frame
        self._channels: dict[str, int] = {}
        self._closed = False
        self._info: dict[str, str] = {}
        self.n_frames = 0
        self._out = atomic_path(self.path, overwrite=force)
        self._file = open(self._out.open(), "wb", buffering=1 << 20)  # noqa: SIM115
        self._mcap = McapStreamWriter(
            self._file,
            chunk_size=chunk_size,
            zstd_level=zstd_level,
            zstd_hash_log=zstd_hash_log,
            profile="",
            library="tgg",
        )
        try:
            self._mcap.start()
        except BaseException:
            self.abort()
            raise

    # --- context manager -------------------------------------------------------------------
    def __enter__(self) -> RecordingWriter:
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is None:
            self.close()
        else:
            self.abort()

    def __del__(self) -> None:  # a writer dropped without close() leaves nothing behind
        try:
            if not self._closed:
                self.abort()
        except Exception:
            pass

    # --- helpers ---------------------------------------------------------------------------
    def _ns(self, t: float) -> int:
        t = float(t)
        if not math.isfinite(t):
            raise InputError(f"time must be finite, got {t}")
        ns = self.start_ns + round(t * 1e9)
        if ns < 0:
            raise InputError(f"time {t} s is before the recording's epoch")
        if ns >= 2**63:  # MCAP log times are 64-bit nanoseconds
            raise InputError(f"time {t:g} s is too far after the recording's epoch")
        return ns

    def _channel(self, topic: str) -> int:
        cid = self._channels.get(topic)
        if cid is not None:
            return cid
        if topic in S.PROTOBUF_TOPICS:
            name, encoding, data = S.foxglove_schema(S.PROTOBUF_TOPICS[topic])
            sid = self._mcap.register_schema(name, encoding, data)
            cid = self._mcap.register_channel(topic, "protobuf", sid)
        else:
            schema = S.JSON_SCHEMAS[topic]
            sid = self._mcap.register_schema(
                schema["title"], "jsonschema", S.json_schema_bytes(schema)
            )
            cid = self._mcap.register_channel(topic, "json", sid)
        self._channels[topic] = cid
        return cid

    def _put(self, topic: str, ns: int, data) -> None:
        """data : message bytes, or a tuple of buffers that concatenate to them."""
        if self._closed:
            raise InputError(f"{self.path}: writer is closed")
        self._mcap.add_message(self._channel(topic), ns, data)

    def register_passthrough(
        self,
        topic: str,
        message_encoding: str,
        schema_name: str,
        schema_encoding: str,
        schema_data: bytes,
        metadata: dict[str, str] | None = None,
    ) -> None:
        """Declare a channel copied from another file (its schema as it was there)."""
        if topic in self._channels:
            return
        sid = (
            self._mcap.register_schema(schema_name, schema_encoding, schema_data)
            if schema_name or schema_data
            else 0
        )
        self._channels[topic] = self._mcap.register_channel(topic, message_encoding, sid, metadata)

    def write_raw(self, topic: str, ns: int, data: bytes) -> None:
        """Write already-encoded message bytes on one of the recording's topics."""
        self._put(topic, int(ns), data)

    # --- messages --------------------------------------------------------------------------
    def write_calibration(
        self, t: float, intrinsics: Intrinsics, distortion=(0, 0, 0, 0, 0)
    ) -> None:
        """Camera intrinsics (write at the start and whenever they change)."""
        k = intrinsics
        self._put(
            S.CALIBRATION_TOPIC,
            ns := self._ns(t),
            S.encode_calibration(
                ns,
                float(k.fx),
                float(k.fy),
                float(k.cx),
                float(k.cy),
                int(k.width),
                int(k.height),
                distortion,
            ),
        )

    def write_transform(self, t: float, world_from_camera: np.ndarray) -> None:
        """4x4 pose of the camera: maps camera-frame points (X right, Y down, Z forward)
        into the world frame.  Parent frame ``world``, child ``camera``."""
        T = np.asarray(world_from_camera, float)
        if T.shape != (4, 4) or not np.all(np.isfinite(T)):
            raise InputError(f"world_from_camera must be a finite 4x4 matrix, got shape {T.shape}")
        self._put(S.TF_TOPIC, ns := self._ns(t), S.encode_transform(ns, T))

    def write_frame(
        self,
        t: float,
        color: np.ndarray | EncodedColor | None,
        depth_mm: np.ndarray | None,
        depth_offset_ns: int = 0,
    ) -> None:
        """One camera frame.

        color : array, shape (H, W, 3), uint8, RGB — or an already encoded
                :class:`EncodedColor` (stored as it is) — or None
        depth_mm : array, shape (H, W), uint16, millimetres, 0 = no reading — or None
        depth_offset_ns : the depth's capture time minus the colour's (they were paired
                nearest in time): kept in the depth message's own timestamp
        Both share one log_time, so the reader pairs them back.
        """
        if color is None and depth_mm is None:
            raise InputError("a frame needs colour, depth or both")
        size = None
        if isinstance(color, EncodedColor):
            if color.format not in ("png", "jpeg"):
                raise InputError(f"encoded colour must be png or jpeg, got {color.format!r}")
            size = (color.height, color.width)
        elif color is not None:
            color = np.asarray(color)
            if color.dtype != np.uint8 or color.ndim != 3 or color.shape[2] != 3:
                raise InputError(f"colour must be HxWx3 uint8 RGB, got {color.dtype} {color.shape}")
            size = color.shape[:2]
        if depth_mm is not None:
            depth_mm = np.asarray(depth_mm)
            if depth_mm.dtype != np.uint16 or depth_mm.ndim != 2:
                raise InputError(
                    f"depth must be HxW uint16 millimetres, got {depth_mm.dtype} {depth_mm.shape}"
                )
            if size is not None and depth_mm.shape != size:
                raise InputError(
                    f"depth {depth_mm.shape[1]}x{depth_mm.shape[0]} and colour "
                    f"{size[1]}x{size[0]} differ in size"
                )
            size = depth_mm.shape
        ns = self._ns(t)
        # the image messages go to the chunk as (head, pixels, tail): the same bytes as
        # schemas.encode_compressed_image / encode_depth, without copying the pixels
        if isinstance(color, EncodedColor):
            self._put(
                S.COLOR_TOPIC,
                ns,
                pb.compressed_image_parts(ns, color.data, color.format, S.CAMERA_FRAME),
            )
        elif color is not None:
            bgr = cv2.cvtColor(color, cv2.COLOR_RGB2BGR)
            if self.png:
                ok, buf = cv2.imencode(".png", bgr, [cv2.IMWRITE_PNG_COMPRESSION, 1])
                fmt = "png"
            else:
                ok, buf = cv2.imencode(".jpg", bgr, [cv2.IMWRITE_JPEG_QUALITY, self.jpeg_quality])
                fmt = "jpeg"
            if not ok:
                raise InputError(f"could not encode colour frame at t={t}")
            self._put(S.COLOR_TOPIC, ns, pb.compressed_image_parts(ns, buf, fmt, S.CAMERA_FRAME))
        if depth_mm is not None:  # 16UC1, little-endian, rows packed (step = 2 * width)
            h, w = depth_mm.shape
            self._put(
                S.DEPTH_TOPIC,
                ns,
                pb.raw_image_parts(
                    max(0, ns + int(depth_offset_ns)),
                    w,
                    h,
                    "16UC1",
                    2 * w,
                    np.ascontiguousarray(depth_mm, dtype="<u2"),
                    S.CAMERA_FRAME,
                ),
            )
        if self._size is None:
            self._size = size
        self.n_frames += 1

    def write_utterance(self, t: float, text: str, speaker: str = "person") -> None:
        """What a person said; ``t`` = end of speech."""
        self._put(S.UTTERANCE_TOPIC, ns := self._ns(t), S.encode_log(ns, str(text), str(speaker)))

    def write_world_model(self, t: float, objects: list[WorldObject]) -> None:
        """Object symbols with their initial poses (world frame, metres)."""
        doc = {"objects": [o.to_json() for o in objects]}
        self._put(S.WORLD_TOPIC, self._ns(t), S.json_message(doc))

    def write_annotation(self, t: float, annotation: Annotation) -> None:
        self._put(S.ANNOTATION_TOPIC, self._ns(t), S.json_message(annotation.to_json()))

    def write_detections(self, frame: FrameDetections) -> None:
        """One frame's detections; log_time = ``frame.t``."""
        self._put(S.DETECTIONS_TOPIC, self._ns(frame.t), S.json_message(frame.to_json()))

    def set_info(self, key: str, value: str) -> None:
        """A scene fact for the tgg metadata record (``Recording.scene_info``), e.g.
        ``frames = "camera"``; written at ``close()``."""
        if key in ("format", "version", "start_ns"):
            raise InputError(f"{key!r} is the writer's own metadata")
        self._info[str(key)] = str(value)

    # --- end -------------------------------------------------------------------------------
    def close(self) -> Path:
        """Finish the file and move it into place; returns the path."""
        if self._closed:
            return self.path
        try:
            self._mcap.add_metadata(
                S.METADATA_NAME,
                {
                    **self._info,
                    "format": "tgg-recording",
                    "version": S.FORMAT_VERSION,
                    "start_ns": str(self.start_ns),
                },
            )
            self._mcap.finish()
            self._file.close()
            self._out.commit()  # refuses a file that appeared meanwhile, unless force
        except BaseException:
            self.abort()
            raise
        self._closed = True
        return self.path

    def abort(self) -> None:
        """Drop everything written so far; the target is left as it was."""
        self._closed = True
        try:
            self._file.close()
        except Exception:
            pass
        self._out.discard()
