"""The lazy recording reader.

Opening a :class:`Recording` reads only the MCAP summary (schemas, channels, statistics,
chunk indexes).  Frames stream chunk by chunk; the small channels (utterances, world
model, calibration, ...) are read on demand from the chunks that hold them.  Memory use
does not grow with the recording's length.
"""

from __future__ import annotations

import json
import os
import struct
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import zstandard
from mcap.exceptions import McapError
from mcap.reader import SeekingReader
from mcap.records import Message
from mcap.stream_reader import CRCValidationError, StreamReader
from mcap.summary import Summary

from tgg_cli.errors import RecordingError
from tgg_cli.recording import protobuf as pb
from tgg_cli.recording import schemas as S
from tgg_cli.recording.mcap_io import FOOTER_AND_MAGIC, MAGIC, read_message_index_times
from tgg_cli.recording.types import Annotation, FrameDetections, Utterance, WorldObject
from tgg_cli.scene import Intrinsics

# what the mcap package and the wire format raise on a damaged file
_ERRORS = (
    McapError,
    CRCValidationError,
    ValueError,
    KeyError,
    struct.error,
    EOFError,
    OSError,
    zstandard.ZstdError,
    RuntimeError,
)


@dataclass
class Frame:
    """One time-aligned camera frame.

    index : position in the recording's frame sequence (0-based, over the whole file)
    t : seconds from the recording's start
    color : array, shape (H, W, 3), uint8, RGB — or None when the frame has no colour
    depth_mm : array, shape (H, W), uint16, millimetres, 0 = no reading — or None
    """

    index: int
    t: float
    color: np.ndarray | None
    depth_mm: np.ndarray | None


class Recording:
    """A tgg recording (``.mcap``), opened lazily.

    Raises :class:`RecordingError` (naming the file and what is wrong) when the file is
    missing, is not MCAP, or is truncated / corrupt so that its index cannot be read.
    """

    def __init__(self, path) -> None:
        self.path = Path(path)
        p = self.path
        if not p.exists():
            raise RecordingError(f"{p}: no such file")
        if p.is_dir():
            raise RecordingError(f"{p}: is a folder, expected an .mcap recording")
        size = p.stat().st_size
        with open(p, "rb") as f:
            head = f.read(len(MAGIC))
            if head != MAGIC:
                raise RecordingError(f"{p}: not an MCAP file (bad magic bytes)")
            if size < len(MAGIC) + FOOTER_AND_MAGIC:
                raise RecordingError(f"{p}: truncated ({size} bytes, no footer)")
            f.seek(-len(MAGIC), os.SEEK_END)
            if f.read(len(MAGIC)) != MAGIC:
                raise RecordingError(
                    f"{p}: truncated or unfinished (no end magic; the writer did not close it)"
                )
            try:
                f.seek(0)
                summary = SeekingReader(f).get_summary()
            except _ERRORS as e:
                raise RecordingError(f"{p}: corrupt summary section ({e})") from None
        if summary is None:
            raise RecordingError(f"{p}: has no summary section (index); cannot read it lazily")
        self._summary: Summary = summary
        self._topic_ids: dict[str, int] = {c.topic: cid for cid, c in summary.channels.items()}
        stats = summary.statistics
        self._counts = dict(stats.channel_message_counts) if stats else {}
        self._start_log = stats.message_start_time if stats and stats.message_count else 0
        self._end_log = stats.message_end_time if stats and stats.message_count else 0
        self.start_ns: int = self._read_start_ns()
        self.duration_s: float = max(0.0, (self._end_log - self.start_ns) / 1e9)
        self._frame_times_cache: np.ndarray | None = None
        self._image_size: tuple[int, int] | None = None  # (width, height) every frame has

    def __repr__(self) -> str:
        return f"Recording({str(self.path)!r})"

    # --- low level ------------------------------------------------------------------------
    def _metadata(self) -> dict[str, str]:
        """The tgg metadata record (``{}`` when absent or unreadable)."""
        for mi in (
            self._summary.metadata_indexes if hasattr(self._summary, "metadata_indexes") else ()
        ):
            if mi.name != S.METADATA_NAME:
                continue
            try:
                with open(self.path, "rb") as f:
                    f.seek(mi.offset)
                    rec = next(StreamReader(f, skip_magic=True).records)
                return dict(rec.metadata)
            except (*_ERRORS, StopIteration, AttributeError, TypeError):
                continue
        return {}

    def _read_start_ns(self) -> int:
        """The writer's epoch (tgg metadata), else the smallest log_time."""
        start = self._start_log
        self._meta = self._metadata()
        try:
            meta_start = int(self._meta.get("start_ns", start))
        except ValueError:
            return start
        if "start_ns" in self._meta and (meta_start <= start or not self._counts):
            return meta_start
        return start

    def scene_info(self) -> dict[str, str]:
        """What the writer recorded about the scene (docs/recording-format.md,
        "Metadata"): ``frames`` ("camera" for a recording of a real camera made by
        ``tgg ingest``), ``camera_pose`` ("given", "table": derived from the table, or
        "default": the scene's default), ``table`` (the plane "nx,ny,nz,d" in the camera
        frame) and ``robot_pose`` ("x,y,yaw_deg" of the robot base in the table frame);
        keys the writer did not set are absent."""
        return {k: v for k, v in self._meta.items() if k not in ("format", "version", "start_ns")}

    def _ns(self, t: float) -> int:
        return self.start_ns + round(float(t) * 1e9)

    def _t(self, ns: int) -> float:
        return (ns - self.start_ns) / 1e9

    def has_topic(self, topic: str) -> bool:
        return topic in self._topic_ids

    def count(self, topic: str) -> int:
        """Number of messages on ``topic`` (0 when absent)."""
        cid = self._topic_ids.get(topic)
        return int(self._counts.get(cid, 0)) if cid is not None else 0

    def messages(
        self,
        topics: list[str] | None = None,
        start_ns: int | None = None,
        end_ns: int | None = None,
    ) -> Iterator[tuple[str, Message]]:
        """``(topic, mcap Message)`` in log-time order; ``end_ns`` exclusive."""
        if topics is not None:
            topics = [t for t in topics if t in self._topic_ids]
            if not topics:
                return
        with open(self.path, "rb") as f:
            reader = SeekingReader(f, validate_crcs=True)
            reader._summary = self._summary  # already read and validated in __init__
            try:
                for _schema, channel, msg in reader.iter_messages(
                    topics=topics, start_time=start_ns, end_time=end_ns
                ):
                    yield channel.topic, msg
            except _ERRORS as e:
                raise RecordingError(f"{self.path}: corrupt data ({e})") from None

    def _frame_times(self) -> np.ndarray:
        """Sorted unique log_times [ns] of all frames (colour ∪ depth), from the indexes."""
        if self._frame_times_cache is None:
            ids = {
                self._topic_ids[t] for t in (S.COLOR_TOPIC, S.DEPTH_TOPIC) if t in self._topic_ids
            }
            try:
                with open(self.path, "rb") as f:
                    times = read_message_index_times(f, self._summary.chunk_indexes, ids)
            except (ValueError, OSError) as e:
                raise RecordingError(f"{self.path}: corrupt message index ({e})") from None
            self._frame_times_cache = np.unique(times)
        return self._frame_times_cache

    # --- frames ---------------------------------------------------------------------------
    def n_frames(self) -> int:
        return int(len(self._frame_times()))

    def frame_times(self) -> np.ndarray:
        """Frame times [s], shape (n_frames,)."""
        return (self._frame_times() - self.start_ns) / 1e9

    def frames(self, start: float | None = None, end: float | None = None) -> Iterator[Frame]:
        """Decoded, time-aligned (colour, depth) frames with ``start <= t <= end``, streaming."""
        times = self._frame_times()
        start_ns = self._ns(start) if start is not None else None
        end_ns = self._ns(end) + 1 if end is not None else None
        cur_ns: int | None = None
        color_msg = depth_msg = None
        for topic, msg in self.messages([S.COLOR_TOPIC, S.DEPTH_TOPIC], start_ns, end_ns):
            if msg.log_time != cur_ns:
                if cur_ns is not None:
                    yield self._decode_frame(times, cur_ns, color_msg, depth_msg)
                cur_ns, color_msg, depth_msg = msg.log_time, None, None
            if topic == S.COLOR_TOPIC:
                color_msg = msg
            else:
                depth_msg = msg
        if cur_ns is not None:
            yield self._decode_frame(times, cur_ns, color_msg, depth_msg)

    def _decode_frame(self, times: np.ndarray, ns: int, color_msg, depth_msg) -> Frame:
        index = int(np.searchsorted(times, ns))
        t = self._t(ns)
        where = f"{self.path}: frame {index} (t={t:.3f} s)"
        color = decode_color(color_msg.data, where) if color_msg is not None else None
        depth = decode_depth(depth_msg.data, where) if depth_msg is not None else None
        self._check_size(where, color, depth)
        return Frame(index, t, color, depth)

    def _check_size(self, where: str, color: np.ndarray | None, depth: np.ndarray | None) -> None:
        """Every image of a recording has one size: the calibration's (else the first
        frame's); depth and colour of a frame agree."""
        sizes = {
            name: (img.shape[1], img.shape[0])
            for name, img in (("colour", color), ("depth", depth))
            if img is not None
        }
        if self._image_size is None:
            k = self.calibration()
            self._image_size = (
                (k.width, k.height)
                if k is not None and k.width > 0 and k.height > 0
                else next(iter(sizes.values()))
            )
        for name, (w, h) in sizes.items():
            if (w, h) != self._image_size:
                raise RecordingError(
                    f"{where}: {name} image is {w}x{h}, the recording's "
                    f"frames are {self._image_size[0]}x{self._image_size[1]}"
                )

    # --- small channels -------------------------------------------------------------------
    def utterances(self) -> list[Utterance]:
        out = []
        for _, msg in self.messages([S.UTTERANCE_TOPIC]):
            log = self._decode(pb.decode_log, msg, "utterance")
            out.append(Utterance(self._t(msg.log_time), log.message, log.name or "person"))
        return out

    def _decode(self, fn, msg: Message, what: str):
        try:
            return fn(msg.data)
        except (RecordingError, *_ERRORS) as e:
            raise RecordingError(
                f"{self.path}: {what} at t={self._t(msg.log_time):.3f} s cannot be decoded ({e})"
            ) from None

    def _json(self, msg: Message, what: str) -> Any:
        try:
            return json.loads(msg.data)
        except (ValueError, UnicodeDecodeError) as e:
            raise RecordingError(
                f"{self.path}: {what} at t={self._t(msg.log_time):.3f} s is not valid JSON ({e})"
            ) from None

    def calibration(self, at: float | None = None) -> Intrinsics | None:
        """Intrinsics in effect at time ``at`` (default: the first calibration), or None."""
        return self._latest(S.CALIBRATION_TOPIC, at, self._intrinsics)

    def distortion(self, at: float | None = None) -> np.ndarray | None:
        """Distortion coefficients D (plumb_bob: k1, k2, p1, p2, k3), or None."""
        return self._latest(
            S.CALIBRATION_TOPIC,
            at,
            lambda m: np.asarray(
                self._decode(pb.decode_camera_calibration, m, "calibration").D, float
            ),
        )

    def _intrinsics(self, msg: Message) -> Intrinsics:
        c = self._decode(pb.decode_camera_calibration, msg, "calibration")
        if len(c.K) < 9:
            raise RecordingError(
                f"{self.path}: calibration at t={self._t(msg.log_time):.3f} s has no 3x3 K"
            )
        K = c.K  # noqa: N806
        fx, fy, cx, cy = float(K[0]), float(K[4]), float(K[2]), float(K[5])
        if not all(np.isfinite((fx, fy, cx, cy))) or fx <= 0 or fy <= 0:
            raise RecordingError(
                f"{self.path}: calibration at t={self._t(msg.log_time):.3f} s "
                f"is not usable (fx {fx}, fy {fy}, cx {cx}, cy {cy})"
            )
        return Intrinsics(fx, fy, cx, cy, int(c.width), int(c.height))

    def camera_pose(self, at: float | None = None) -> np.ndarray | None:
        """4x4 world_from_camera at time ``at`` (default: the first), or None."""
        return self._latest(S.TF_TOPIC, at, self._pose)

    def _pose(self, msg: Message) -> np.ndarray | None:
        for tf in self._decode(pb.decode_frame_transforms, msg, "transform"):
            if tf.child_frame_id == S.CAMERA_FRAME and tf.parent_frame_id == S.WORLD_FRAME:
                T = np.eye(4)
                T[:3, :3] = S.quaternion_to_rotation(*tf.rotation)
                T[:3, 3] = tf.translation
                if not np.all(np.isfinite(T)):
                    raise RecordingError(
                        f"{self.path}: camera pose at t={self._t(msg.log_time):.3f} s is not finite"
                    )
                return T
        return None

    def _latest(self, topic: str, at: float | None, convert):
        """The value of the last message at or before ``at`` (first message if ``at`` is None)."""
        found = None
        end_ns = self._ns(at) + 1 if at is not None else None
        for _, msg in self.messages([topic], None, end_ns):
            value = convert(msg)
            if value is None:
                continue
            found = value
            if at is None:
                break
        if found is None and at is not None:  # nothing before `at`: the first one after
            for _, msg in self.messages([topic]):
                value = convert(msg)
                if value is not None:
                    return value
        return found

    def world_model(self) -> list[WorldObject]:
        """The object symbols with their initial poses (first /world/objects message)."""
        for _, msg in self.messages([S.WORLD_TOPIC]):
            doc = self._json(msg, "world model")
            try:
                return [WorldObject.from_json(o) for o in doc["objects"]]
            except (KeyError, TypeError, ValueError) as e:
                raise RecordingError(f"{self.path}: malformed world model ({e!r})") from None
        return []

    def annotations(self) -> list[Annotation]:
        out = []
        for _, msg in self.messages([S.ANNOTATION_TOPIC]):
            try:
                out.append(Annotation.from_json(self._json(msg, "annotation")))
            except (KeyError, TypeError, ValueError) as e:
                raise RecordingError(f"{self.path}: malformed annotation ({e!r})") from None
        return out

    def detections(self) -> list[FrameDetections] | None:
        """The ``/perception/detections`` cache in time order, or None when absent."""
        if S.DETECTIONS_TOPIC not in self._topic_ids:
            return None
        out = []
        for _, msg in self.messages([S.DETECTIONS_TOPIC]):
            try:
                fd = FrameDetections.from_json(self._json(msg, "detections"))
            except (KeyError, TypeError, ValueError) as e:
                raise RecordingError(f"{self.path}: malformed detections ({e!r})") from None
            out.append(fd)
        return out

    # --- summary --------------------------------------------------------------------------
    def channels(self) -> dict[str, dict[str, Any]]:
        """topic -> {"schema", "encoding", "count"}."""
        out = {}
        for cid, ch in sorted(self._summary.channels.items()):
            schema = self._summary.schemas.get(ch.schema_id)
            out[ch.topic] = {
                "schema": schema.name if schema else "",
                "encoding": ch.message_encoding,
                "count": int(self._counts.get(cid, 0)),
            }
        return out

    def frame_size(self) -> tuple[int, int] | None:
        """(width, height) of the first frame, or None without frames."""
        for _topic, msg in self.messages([S.DEPTH_TOPIC]):
            raw = self._decode(pb.decode_raw_image, msg, "depth")
            return raw.width, raw.height
        for _topic, msg in self.messages([S.COLOR_TOPIC]):
            c = decode_color(msg.data, f"{self.path}: first colour frame")
            return c.shape[1], c.shape[0]
        return None

    def color_format(self) -> str | None:
        for _, msg in self.messages([S.COLOR_TOPIC]):
            return self._decode(pb.decode_compressed_image, msg, "colour").format
        return None

    def summary(self) -> dict[str, Any]:
        """What ``tgg info --json`` prints."""
        times = self.frame_times()
        n = int(len(times))
        fps = float((n - 1) / (times[-1] - times[0])) if n > 1 and times[-1] > times[0] else None
        size = self.frame_size()
        k = self.calibration()
        pose = self.camera_pose()
        det = self.count(S.DETECTIONS_TOPIC) if self.has_topic(S.DETECTIONS_TOPIC) else None
        return {
            "path": str(self.path),
            "size_bytes": self.path.stat().st_size,
            "start_ns": int(self.start_ns),
            "duration_s": round(self.duration_s, 6),
            "frames": n,
            "frame_size": list(size) if size else None,
            "fps": round(fps, 3) if fps is not None else None,
            "color_format": self.color_format(),
            "channels": self.channels(),
            "calibration": None
            if k is None
            else {
                "fx": k.fx,
                "fy": k.fy,
                "cx": k.cx,
                "cy": k.cy,
                "width": k.width,
                "height": k.height,
            },
            "camera_pose": None if pose is None else np.round(pose, 6).tolist(),
            "utterances": [
                {"t": round(u.t, 6), "text": u.text, "speaker": u.speaker}
                for u in self.utterances()
            ],
            "objects": [o.to_json() for o in self.world_model()],
            "annotations": self.count(S.ANNOTATION_TOPIC),
            "detections": det,
            "scene": self.scene_info(),
        }


# --- image decoding ------------------------------------------------------------------------


_IMREAD_RGB = getattr(cv2, "IMREAD_COLOR_RGB", None)


def decode_color(data: bytes, where: str) -> np.ndarray:
    """A foxglove.CompressedImage message -> RGB uint8 array, shape (H, W, 3)."""
    try:
        msg = pb.decode_compressed_image(data)
    except RecordingError as e:
        raise RecordingError(f"{where}: colour message cannot be decoded ({e})") from None
    buf = np.frombuffer(msg.data, np.uint8)
    try:
        if not len(buf):
            img = None
        elif _IMREAD_RGB is not None:
            img = cv2.imdecode(buf, _IMREAD_RGB)
        else:  # OpenCV < 4.10
            img = cv2.imdecode(buf, cv2.IMREAD_COLOR)
            img = cv2.cvtColor(img, cv2.COLOR_BGR2RGB) if img is not None else None
    except cv2.error:
        img = None
    if img is None:
        raise RecordingError(
            f"{where}: colour image ({msg.format or 'unknown format'}) cannot be decoded"
        )
    return img


def decode_depth(data: bytes, where: str) -> np.ndarray:
    """A foxglove.RawImage message -> uint16 millimetres, shape (H, W)."""
    try:
        msg = pb.decode_raw_image(data)
    except RecordingError as e:
        raise RecordingError(f"{where}: depth message cannot be decoded ({e})") from None
    return raw_depth_to_mm(msg.data, msg.width, msg.height, msg.step, msg.encoding, where)


def raw_depth_to_mm(
    data, width: int, height: int, step: int, encoding: str, where: str, big_endian: bool = False
) -> np.ndarray:
    """Raw depth pixels (16UC1/mono16 mm or 32FC1 m) -> uint16 mm, shape (H, W)."""
    enc = encoding.upper()
    if enc in ("16UC1", "MONO16"):
        itemsize, dtype = 2, (">u2" if big_endian else "<u2")
    elif enc == "32FC1":
        itemsize, dtype = 4, (">f4" if big_endian else "<f4")
    else:
        raise RecordingError(f"{where}: unsupported depth encoding {encoding!r}")
    step = step or width * itemsize
    if width <= 0 or height <= 0 or step < width * itemsize or len(data) < step * height:
        raise RecordingError(
            f"{where}: depth image {width}x{height} step {step} does not match "
            f"its {len(data)} bytes"
        )
    buf = np.frombuffer(data, np.uint8, count=step * height).reshape(height, step)
    arr = buf[:, : width * itemsize].copy().view(dtype).reshape(height, width)
    if enc == "32FC1":
        mm = np.nan_to_num(arr.astype(np.float64) * 1000.0, nan=0.0, posinf=0.0, neginf=0.0)
        return np.clip(np.rint(mm), 0, 65535).astype(np.uint16)
    return arr.astype(np.uint16, copy=False)
