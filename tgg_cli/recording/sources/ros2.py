"""A ROS 2 bag in MCAP form: sensor_msgs/Image, CompressedImage and CameraInfo.

Topics: ``--color-topic`` / ``--depth-topic``, else found by type and name (a topic
with "depth" in its name is depth, another image topic is colour).  A CameraInfo in
the colour topic's namespace (or the only one) gives the intrinsics.  Colour and depth
pair by nearest log time within 50 ms
(``--sync-tolerance``).  Depth: ``16UC1``/``mono16`` millimetres
(REP 118), ``32FC1`` metres, or ``compressedDepth`` PNG (16UC1).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
from mcap.exceptions import McapError
from mcap.reader import make_reader

from tgg_cli.errors import InputError
from tgg_cli.recording.mcap_io import read_message_index_times
from tgg_cli.recording.reader import raw_depth_to_mm
from tgg_cli.recording.sources.base import (
    BadFrameError,
    Source,
    SourceFrame,
    associate,
    imdecode,
    to_rgb8,
)
from tgg_cli.scene import Intrinsics

IMAGE = "sensor_msgs/msg/Image"
COMPRESSED = "sensor_msgs/msg/CompressedImage"
CAMERA_INFO = "sensor_msgs/msg/CameraInfo"


def _open(path: Path):
    f = open(path, "rb")  # noqa: SIM115 - closed by the caller
    try:
        reader = make_reader(f)
        summary = reader.get_summary()
    except (McapError, ValueError, OSError, EOFError) as e:
        f.close()
        raise InputError(f"{path}: not a readable MCAP file ({e})") from None
    if summary is None:
        f.close()
        raise InputError(
            f"{path}: MCAP file has no summary (index); re-index it with 'mcap recover'"
        )
    return f, reader, summary


class Ros2BagSource(Source):
    """Parameters
    ----------
    path : the ``.mcap`` bag
    color_topic, depth_topic : image topics (None: find by type and name)
    max_diff_s : largest colour-depth time difference that still pairs [s]
    """

    kind = "ros2"

    def __init__(
        self,
        path: Path,
        color_topic: str | None = None,
        depth_topic: str | None = None,
        max_diff_s: float | None = None,
    ):
        self.path = Path(path)
        self.max_diff_s = 0.05 if max_diff_s is None else float(max_diff_s)
        f, reader, summary = _open(self.path)
        try:
            self._setup(f, summary, color_topic, depth_topic)
        finally:
            f.close()

    def _setup(self, f, summary, color_topic, depth_topic) -> None:
        types: dict[str, str] = {}
        ids: dict[str, int] = {}
        for cid, ch in summary.channels.items():
            schema = summary.schemas.get(ch.schema_id)
            if schema is not None:
                types[ch.topic] = schema.name
                ids[ch.topic] = cid
        if any(s.name.startswith("tgg.") for s in summary.schemas.values()) or any(
            s.name.startswith("foxglove.") for s in summary.schemas.values()
        ):
            raise InputError(
                f"{self.path}: is a tgg/Foxglove recording, not a ROS 2 bag; use it directly"
            )
        images = [t for t, ty in types.items() if ty in (IMAGE, COMPRESSED)]
        if not images:
            listing = ", ".join(f"{t} ({ty})" for t, ty in sorted(types.items())) or "none"
            raise InputError(
                f"{self.path}: no sensor_msgs Image/CompressedImage topics (topics: {listing})"
            )
        for name, topic in (("--color-topic", color_topic), ("--depth-topic", depth_topic)):
            if topic is not None and topic not in images:
                raise InputError(
                    f"{self.path}: {name} {topic} is not an image topic here "
                    f"(image topics: {', '.join(sorted(images))})"
                )
        if depth_topic is None:
            depth = sorted(t for t in images if "depth" in t.lower() and t != color_topic)
            depth_topic = prefer_topic(depth, ("aligned", "image_rect_raw", "image_raw"))
        if color_topic is None:
            color = sorted(t for t in images if "depth" not in t.lower() and t != depth_topic)
            color_topic = prefer_topic(color, ("color", "rgb", "image_raw"))
        if color_topic is None and depth_topic is None:  # pragma: no cover - images non-empty
            raise InputError(f"{self.path}: no colour or depth image topic")
        self.color_topic, self.depth_topic = color_topic, depth_topic
        self.types_ = types
        infos = sorted(t for t, ty in types.items() if ty == CAMERA_INFO)
        ref = color_topic or depth_topic
        ns = ref.rsplit("/", 1)[0]
        same_ns = [t for t in infos if t.rsplit("/", 1)[0] == ns]
        self.info_topic = (same_ns or infos or [None])[0]

        def times(topic):
            if topic is None:
                return np.zeros(0, np.int64)
            try:
                t = read_message_index_times(f, summary.chunk_indexes, {ids[topic]})
            except ValueError:
                t = np.zeros(0, np.int64)
            if len(t) == 0:  # no message indexes: scan (no decoding)
                f.seek(0)
                t = np.asarray(
                    [m.log_time for _, _, m in make_reader(f).iter_messages(topics=[topic])],
                    np.int64,
                )
            return np.sort(t, kind="stable")

        self.color_ns_, self.depth_ns_ = times(color_topic), times(depth_topic)
        if color_topic and depth_topic:
            self.pairs_ = associate(self.color_ns_, self.depth_ns_, round(self.max_diff_s * 1e9))
            if not self.pairs_:
                raise InputError(
                    f"{self.path}: no {color_topic} and {depth_topic} messages "
                    f"within {self.max_diff_s * 1000:.0f} ms of each other"
                )
        elif color_topic:
            self.pairs_ = [(i, None) for i in range(len(self.color_ns_))]
        else:
            self.pairs_ = [(None, j) for j in range(len(self.depth_ns_))]
        self.n_frames = len(self.pairs_)
        self._info = None

    def warnings(self) -> list[str]:
        out = [
            f"{self.path}: colour {self.color_topic or '(none)'}, depth "
            f"{self.depth_topic or '(none)'}, camera info {self.info_topic or '(none)'}"
        ]
        unpaired = (
            len(self.color_ns_)
            + len(self.depth_ns_)
            - (2 * self.n_frames if self.color_topic and self.depth_topic else self.n_frames)
        )
        if unpaired:
            out.append(
                f"{unpaired} image messages had no partner within "
                f"{self.max_diff_s * 1000:.0f} ms and were left out"
            )
        return out

    def frames(self) -> Iterator[SourceFrame]:
        from mcap_ros2.decoder import DecoderFactory

        # message k (in log-time order) of a topic -> frame number and role
        role: dict[tuple[str, int], tuple[int, int]] = {}
        for n, (i, j) in enumerate(self.pairs_):
            if i is not None:
                role[(self.color_topic, i)] = (n, 0)
            if j is not None:
                role[(self.depth_topic, j)] = (n, 1)
        topics = [t for t in (self.color_topic, self.depth_topic) if t]
        seen = dict.fromkeys(topics, 0)
        pending: dict[int, list] = {}
        need = 2 if len(topics) == 2 else 1
        factory = DecoderFactory()
        decoders = {}
        with open(self.path, "rb") as f:
            reader = make_reader(f)
            try:
                for schema, channel, msg in reader.iter_messages(topics=topics):
                    k = seen[channel.topic]
                    seen[channel.topic] += 1
                    r = role.get((channel.topic, k))
                    if r is None:
                        continue
                    n, slot = r
                    if channel.topic not in decoders:
                        decoders[channel.topic] = factory.decoder_for(
                            channel.message_encoding, schema
                        )
                    entry = pending.setdefault(n, [None, None, 0, None])
                    entry[slot] = (schema.name, decoders[channel.topic], msg.data, msg.log_time)
                    entry[2] += 1
                    if slot == 0 or entry[3] is None:
                        entry[3] = msg.log_time
                    if entry[2] == need:
                        del pending[n]
                        yield self._frame(n, entry)
            except McapError as e:
                raise InputError(f"{self.path}: corrupt bag ({e})") from None

    def _frame(self, n: int, entry) -> SourceFrame:
        c, d, _, t_ns = entry
        name = f"{self.path} frame {n} (t={t_ns / 1e9:.3f})"

        def load():
            color = _decode(c, name, depth=False) if c is not None else None
            depth = _decode(d, name, depth=True) if d is not None else None
            return color, depth

        return SourceFrame(int(t_ns), name, load)

    def calibration(self, width: int, height: int):
        if self.info_topic is None:
            return None
        from mcap_ros2.decoder import DecoderFactory

        with open(self.path, "rb") as f:
            reader = make_reader(f, decoder_factories=[DecoderFactory()])
            for _, _, _, info in reader.iter_decoded_messages(topics=[self.info_topic]):
                k = list(info.k)
                if len(k) != 9 or k[0] <= 0:
                    continue
                if (int(info.width), int(info.height)) not in ((width, height), (0, 0)):
                    raise InputError(
                        f"{self.path}: {self.info_topic} is for {info.width}x"
                        f"{info.height} images, the frames are {width}x{height}"
                    )
                dist = tuple(float(v) for v in info.d) or (0.0,) * 5
                return Intrinsics(
                    float(k[0]), float(k[4]), float(k[2]), float(k[5]), width, height
                ), dist
        return None


def prefer_topic(topics: list[str], words: tuple[str, ...]) -> str | None:
    """The first topic holding the first of ``words`` that any holds, else the first."""
    for w in words:
        for t in topics:
            if w in t.lower():
                return t
    return topics[0] if topics else None


def _decode(part, name: str, depth: bool) -> np.ndarray:
    schema_name, decoder, data, _ = part
    try:
        m = decoder(data)
    except Exception as e:  # the CDR decoder raises assorted errors on bad bytes
        raise BadFrameError(f"{name}: message cannot be decoded ({type(e).__name__})") from None
    if schema_name == COMPRESSED:
        return _decode_compressed(m, name, depth)
    enc = str(m.encoding).lower()
    w, h, step = int(m.width), int(m.height), int(m.step)
    buf = bytes(m.data)
    if depth:
        try:
            return raw_depth_to_mm(buf, w, h, step, m.encoding, name, bool(m.is_bigendian))
        except Exception as e:
            raise BadFrameError(str(e)) from None
    channels = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4, "mono8": 1, "8uc1": 1, "8uc3": 3}.get(
        enc
    )
    if channels is None:
        raise BadFrameError(f"{name}: unsupported colour encoding {m.encoding!r}")
    step = step or w * channels
    if len(buf) < step * h or step < w * channels:
        raise BadFrameError(f"{name}: image {w}x{h} does not match its {len(buf)} bytes")
    arr = np.frombuffer(buf, np.uint8, count=step * h).reshape(h, step)[:, : w * channels]
    arr = arr.reshape(h, w, channels) if channels > 1 else arr.reshape(h, w)
    if enc in ("rgb8",):
        return np.ascontiguousarray(arr)
    if enc == "rgba8":
        return np.ascontiguousarray(arr[..., :3])
    return to_rgb8(np.ascontiguousarray(arr), name)  # bgr8, bgra8, 8UC3 (BGR), mono8


def _decode_compressed(m, name: str, depth: bool) -> np.ndarray:
    fmt = str(m.format).lower()
    data = bytes(m.data)
    if depth:
        if "compresseddepth" in fmt:
            if "32fc1" in fmt:
                raise BadFrameError(f"{name}: compressedDepth 32FC1 is not supported")
            data = data[12:]  # compressed_depth_image_transport's ConfigHeader
        img = imdecode(data)
        if img is None or img.ndim != 2 or img.dtype != np.uint16:
            raise BadFrameError(f"{name}: compressed depth is not a 16-bit single-channel image")
        return img
    img = imdecode(data)
    if img is None:
        raise BadFrameError(f"{name}: compressed image ({m.format}) cannot be decoded")
    return to_rgb8(img, name)
