"""ROS bags read with ``rosbags`` (pure Python): ROS 1 ``.bag`` files and ROS 2 bag
folders (``metadata.yaml`` with sqlite3 or MCAP storage), RealSense's layout included.

Topics: ``--color-topic`` / ``--depth-topic``, else found by type and name as for ROS 2
MCAP bags (a ``sensor_msgs`` Image or CompressedImage topic with "depth" in its name is
depth, another image topic is colour; RealSense's ``/device_0/sensor_*/Depth_0/image/data``
and ``.../Color_0/image/data`` are found so).  Each image topic's CameraInfo is the one
sharing the longest topic prefix with it.

Depth: ``16UC1`` / ``mono16`` in the sensor's depth units (RealSense records them as
``.../option/Depth Units/value``, metres per unit; REP 118 millimetres otherwise),
``32FC1`` metres, or ``compressedDepth`` PNG.  Colour: ``rgb8``, ``bgr8``, ``rgba8``,
``bgra8``, ``mono8`` or compressed (JPEG, PNG).

Colour and depth pair by their capture stamps (``header.stamp``; the bag time when a
stamp is 0), nearest first, within ``max_diff_s`` (``--sync-tolerance``); each frame
keeps its depth's offset from its colour (``SourceFrame.depth_offset_ns``).  When the
depth has intrinsics of its own (it is not registered to colour, as in a RealSense bag
recorded without alignment), it is registered to the colour camera with the streams'
extrinsics (RealSense ``.../tf/0``: each stream's pose in the reference stream's frame)
and stored in the colour camera's pixels (:func:`register_depth`).
"""

from __future__ import annotations

import struct
from collections.abc import Iterator
from pathlib import Path

import cv2
import numpy as np

from tgg_cli.errors import InputError, RecordingError
from tgg_cli.recording.reader import raw_depth_to_mm
from tgg_cli.recording.schemas import quaternion_to_rotation
from tgg_cli.recording.sources.base import BadFrameError, Source, SourceFrame, associate, to_rgb8
from tgg_cli.recording.sources.ros2 import prefer_topic
from tgg_cli.scene import Intrinsics

IMAGE = "sensor_msgs/msg/Image"
COMPRESSED = "sensor_msgs/msg/CompressedImage"
CAMERA_INFO = "sensor_msgs/msg/CameraInfo"
TRANSFORM = "geometry_msgs/msg/Transform"
DEFAULT_SYNC_S = 0.05


def is_rosbag(path: Path) -> bool:
    """A ROS 1 ``.bag`` file or a ROS 2 bag folder (``metadata.yaml``)?"""
    return (path.is_file() and path.suffix.lower() == ".bag") or (
        path.is_dir() and (path / "metadata.yaml").is_file()
    )


class RosbagSource(Source):
    """Parameters
    ----------
    path : the ``.bag`` file or the ROS 2 bag folder
    color_topic, depth_topic : image topics (None: found by type and name)
    max_diff_s : largest colour-depth stamp difference that still pairs [s]
    """

    kind = "rosbag"

    def __init__(
        self,
        path: Path,
        color_topic: str | None = None,
        depth_topic: str | None = None,
        max_diff_s: float | None = None,
    ):
        from rosbags.highlevel import AnyReader

        self.path = Path(path)
        self.max_diff_s = DEFAULT_SYNC_S if max_diff_s is None else float(max_diff_s)
        self._reader_cls = AnyReader
        with _Opened(AnyReader, self.path) as reader:
            self._setup(reader, color_topic, depth_topic)

    # -- setup ---------------------------------------------------------------------------
    def _setup(self, reader, color_topic: str | None, depth_topic: str | None) -> None:
        conns = {c.topic: c for c in reader.connections}
        images = sorted(t for t, c in conns.items() if c.msgtype in (IMAGE, COMPRESSED))
        if not images:
            listing = ", ".join(f"{t} ({c.msgtype})" for t, c in sorted(conns.items())[:12])
            raise InputError(
                f"{self.path}: no sensor_msgs Image/CompressedImage topics "
                f"(topics: {listing or 'none'})"
            )
        for name, topic in (("--color-topic", color_topic), ("--depth-topic", depth_topic)):
            if topic is not None and topic not in images:
                raise InputError(
                    f"{self.path}: {name} {topic} is not an image topic here "
                    f"(image topics: {', '.join(images)})"
                )
        if depth_topic is None:
            depth_topic = prefer_topic(
                sorted(t for t in images if "depth" in t.lower() and t != color_topic),
                ("aligned", "image_rect_raw", "image_raw", "image/data"),
            )
        if color_topic is None:
            color_topic = prefer_topic(
                sorted(t for t in images if "depth" not in t.lower() and t != depth_topic),
                ("color", "rgb", "image_raw", "image/data"),
            )
        self.color_topic, self.depth_topic = color_topic, depth_topic
        infos = [t for t, c in conns.items() if c.msgtype == CAMERA_INFO]
        self._info_topic = {
            role: _closest(topic, infos)
            for role, topic in (("color", color_topic), ("depth", depth_topic))
            if topic
        }
        # capture stamps of every image message (from the header, without decoding pixels)
        stamps: dict[str, list[int]] = {t: [] for t in (color_topic, depth_topic) if t}
        wanted = [conns[t] for t in stamps]
        self._ros1 = not reader.is2
        for conn, t_bag, raw in reader.messages(connections=wanted):
            stamps[conn.topic].append(_stamp(raw, self._ros1) or int(t_bag))
        self.color_ns_ = np.asarray(stamps.get(color_topic, []), np.int64)
        self.depth_ns_ = np.asarray(stamps.get(depth_topic, []), np.int64)
        # message k of a topic in bag order -> its rank by stamp (associate wants sorted)
        self._c_order = np.argsort(self.color_ns_, kind="stable")
        self._d_order = np.argsort(self.depth_ns_, kind="stable")
        if color_topic and depth_topic:
            pairs = associate(
                self.color_ns_[self._c_order],
                self.depth_ns_[self._d_order],
                round(self.max_diff_s * 1e9),
            )
            if not pairs:
                gap = _nearest_gap(self.color_ns_, self.depth_ns_)
                raise InputError(
                    f"{self.path}: no {color_topic} and {depth_topic} messages "
                    f"within {self.max_diff_s * 1000:.0f} ms of each other (the "
                    f"nearest are {gap * 1000:.0f} ms apart; raise "
                    f"--sync-tolerance)"
                )
            self.pairs_ = [(int(self._c_order[i]), int(self._d_order[j])) for i, j in pairs]
        elif color_topic:
            self.pairs_ = [(int(i), None) for i in self._c_order]
        else:
            self.pairs_ = [(None, int(j)) for j in self._d_order]
        self.n_frames = len(self.pairs_)
        self._units = _depth_units(reader, conns, depth_topic)
        self._calib = {
            role: _read_info(reader, conns[t]) for role, t in self._info_topic.items() if t
        }
        self._color_from_depth = _extrinsics(reader, conns, color_topic, depth_topic)

    def warnings(self) -> list[str]:
        out = [
            f"{self.path}: colour {self.color_topic or '(none)'}, depth "
            f"{self.depth_topic or '(none)'}, camera info "
            f"{self._info_topic.get('color') or self._info_topic.get('depth') or '(none)'}"
        ]
        if self.color_topic and self.depth_topic:
            offs = [abs(int(self.depth_ns_[j]) - int(self.color_ns_[i])) for i, j in self.pairs_]
            dropped_c = len(self.color_ns_) - len(self.pairs_)
            dropped_d = len(self.depth_ns_) - len(self.pairs_)
            out.append(
                f"paired {len(self.pairs_)} colour and depth images (offsets up to "
                f"{max(offs) / 1e6:.0f} ms, tolerance {self.max_diff_s * 1000:.0f} ms); "
                f"dropped {dropped_c} colour and {dropped_d} depth images without a "
                f"partner"
            )
        if self._needs_registration():
            out.append(
                "depth has its own intrinsics: registered to the colour camera with the "
                "bag's stream extrinsics"
            )
        return out

    def _needs_registration(self) -> bool:
        c, d = self._calib.get("color"), self._calib.get("depth")
        if c is None or d is None or self.color_topic is None:
            return False
        kc, kd = c[0], d[0]
        return not np.allclose(
            [kc.fx, kc.fy, kc.cx, kc.cy, kc.width, kc.height],
            [kd.fx, kd.fy, kd.cx, kd.cy, kd.width, kd.height],
            atol=0.5,
        )

    def calibration(self, width: int, height: int):
        found = self._calib.get("color") if self.color_topic else self._calib.get("depth")
        if found is None:
            return None
        k, dist = found
        if (k.width, k.height) not in ((width, height), (0, 0)):
            raise InputError(
                f"{self.path}: the camera info is for {k.width}x{k.height} images, "
                f"the frames are {width}x{height}"
            )
        return Intrinsics(k.fx, k.fy, k.cx, k.cy, width, height), dist

    # -- frames ---------------------------------------------------------------------------
    def frames(self) -> Iterator[SourceFrame]:
        role: dict[tuple[str, int], tuple[int, int]] = {}
        for n, (i, j) in enumerate(self.pairs_):
            if i is not None:
                role[(self.color_topic, i)] = (n, 0)
            if j is not None:
                role[(self.depth_topic, j)] = (n, 1)
        topics = [t for t in (self.color_topic, self.depth_topic) if t]
        need = len(topics)
        seen = dict.fromkeys(topics, 0)
        pending: dict[int, list] = {}
        ready: dict[int, SourceFrame] = {}
        next_n = 0
        register = self._needs_registration()
        with _Opened(self._reader_cls, self.path) as reader:
            try:
                conns = {c.topic: c for c in reader.connections}
                for conn, _t, raw in reader.messages(connections=[conns[t] for t in topics]):
                    k = seen[conn.topic]
                    seen[conn.topic] += 1
                    r = role.get((conn.topic, k))
                    if r is None:
                        continue
                    n, slot = r
                    entry = pending.setdefault(n, [None, None, 0])
                    entry[slot] = (conn.msgtype, reader, bytes(raw))
                    entry[2] += 1
                    if entry[2] == need:
                        del pending[n]
                        ready[n] = self._frame(n, entry, register)
                        while next_n in ready:  # in time order
                            yield ready.pop(next_n)
                            next_n += 1
            except (RecordingError, struct.error) as e:
                raise InputError(f"{self.path}: damaged bag ({e})") from None
        for n in sorted(ready):
            yield ready[n]

    def _frame(self, n: int, entry, register: bool) -> SourceFrame:
        i, j = self.pairs_[n]
        t_c = int(self.color_ns_[i]) if i is not None else None
        t_d = int(self.depth_ns_[j]) if j is not None else None
        t_ns = t_c if t_c is not None else t_d
        name = f"{self.path} frame {n} (t={t_ns / 1e9:.3f})"
        c, d, _ = entry

        def load():
            color = self._decode(c, name, depth=False) if c is not None else None
            depth = self._decode(d, name, depth=True) if d is not None else None
            if depth is not None and register:
                kc = self._calib["color"][0]
                kd = self._calib["depth"][0]
                shape = color.shape[:2] if color is not None else (kc.height, kc.width)
                depth = register_depth(depth, kd, kc, self._color_from_depth, shape)
            return color, depth

        offset = (t_d - t_c) if t_c is not None and t_d is not None else 0
        return SourceFrame(int(t_ns), name, load, depth_offset_ns=int(offset))

    def _decode(self, part, name: str, depth: bool) -> np.ndarray:
        msgtype, reader, raw = part
        try:
            m = reader.deserialize(raw, msgtype)
        except Exception as e:  # rosbags' deserialiser raises assorted errors on bad bytes
            raise BadFrameError(f"{name}: message cannot be decoded ({type(e).__name__})") from None
        data = np.asarray(m.data, np.uint8).tobytes()
        if msgtype == COMPRESSED:
            fmt = str(m.format).lower()
            if depth and "compresseddepth" in fmt:
                data = data[12:]  # compressed_depth_image_transport's ConfigHeader
            img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
            if img is None:
                raise BadFrameError(f"{name}: compressed image ({m.format}) cannot be decoded")
            if depth:
                if img.ndim != 2 or img.dtype != np.uint16:
                    raise BadFrameError(f"{name}: compressed depth is not 16-bit single-channel")
                return img
            return to_rgb8(img, name)
        enc = str(m.encoding).lower()
        w, h, step = int(m.width), int(m.height), int(m.step)
        if depth:
            try:
                mm = raw_depth_to_mm(data, w, h, step, m.encoding, name, bool(m.is_bigendian))
            except RecordingError as e:
                raise BadFrameError(str(e)) from None
            if enc in ("16uc1", "mono16") and self._units and abs(self._units - 0.001) > 1e-7:
                scaled = np.rint(mm.astype(np.float64) * (self._units * 1000.0))
                mm = np.clip(scaled, 0, 65535).astype(np.uint16)
            return mm
        channels = {
            "rgb8": 3,
            "bgr8": 3,
            "rgba8": 4,
            "bgra8": 4,
            "mono8": 1,
            "8uc1": 1,
            "8uc3": 3,
        }.get(enc)
        if channels is None:
            raise BadFrameError(f"{name}: unsupported colour encoding {m.encoding!r}")
        step = step or w * channels
        if len(data) < step * h or step < w * channels:
            raise BadFrameError(f"{name}: image {w}x{h} does not match its {len(data)} bytes")
        arr = np.frombuffer(data, np.uint8, count=step * h).reshape(h, step)[:, : w * channels]
        arr = arr.reshape(h, w, channels) if channels > 1 else arr.reshape(h, w)
        if enc == "rgb8":
            return np.ascontiguousarray(arr)
        if enc == "rgba8":
            return np.ascontiguousarray(arr[..., :3])
        return to_rgb8(np.ascontiguousarray(arr), name)


class _Opened:
    """``with _Opened(AnyReader, path) as reader``: an open reader, closed after."""

    def __init__(self, cls, path: Path):
        try:
            self._r = cls([path])
        except Exception as e:  # rosbags raises its own errors for damaged bags
            raise InputError(f"{path}: not a readable ROS bag ({type(e).__name__}: {e})") from None

    def __enter__(self):
        try:
            self._r.open()
        except Exception as e:  # rosbags raises its own errors for damaged bags
            raise InputError(
                f"{self._r.paths[0]}: not a readable ROS bag ({type(e).__name__}: {e})"
            ) from None
        return self._r

    def __exit__(self, *exc) -> None:
        self._r.close()


def _stamp(raw: bytes, ros1: bool) -> int:
    """``header.stamp`` [ns] of a serialised Image / CompressedImage (its first field)."""
    try:
        if ros1:  # uint32 seq, uint32 sec, uint32 nsec
            _, sec, nsec = struct.unpack_from("<III", raw, 0)
        else:  # CDR: 4-byte header, int32 sec, uint32 ns
            little = raw[1] == 1
            sec, nsec = struct.unpack_from("<iI" if little else ">iI", raw, 4)
    except (struct.error, IndexError):
        return 0
    return int(sec) * 1_000_000_000 + int(nsec)


def _nearest_gap(a: np.ndarray, b: np.ndarray) -> float:
    if len(a) == 0 or len(b) == 0:
        return float("inf")
    return float(np.abs(a[:, None] - b[None, :]).min()) / 1e9


def _closest(topic: str | None, candidates: list[str]) -> str | None:
    """The candidate sharing the longest leading run of path parts with ``topic``."""
    if topic is None or not candidates:
        return None
    parts = topic.split("/")

    def common(c: str) -> int:
        n = 0
        for x, y in zip(parts, c.split("/"), strict=False):
            if x != y:
                break
            n += 1
        return n

    best = max(candidates, key=lambda c: (common(c), -len(c)))
    return best if common(best) > 1 or len(candidates) == 1 else None


def _read_info(reader, conn) -> tuple[Intrinsics, tuple] | None:
    for _c, _t, raw in reader.messages(connections=[conn]):
        m = reader.deserialize(raw, conn.msgtype)
        k = np.asarray(getattr(m, "k", getattr(m, "K", ())), float).ravel()
        if k.size != 9 or k[0] <= 0:
            continue
        d = tuple(float(v) for v in np.asarray(getattr(m, "d", getattr(m, "D", ())), float))
        return Intrinsics(
            float(k[0]), float(k[4]), float(k[2]), float(k[5]), int(m.width), int(m.height)
        ), (d or (0.0,) * 5)
    return None


def _depth_units(reader, conns, depth_topic: str | None) -> float | None:
    """RealSense's depth units [m per unit] of the depth topic's sensor, if recorded."""
    if depth_topic is None:
        return None
    sensor = "/".join(depth_topic.split("/")[:3])  # /device_0/sensor_0
    conn = conns.get(f"{sensor}/option/Depth Units/value")
    if conn is None:
        return None
    for _c, _t, raw in reader.messages(connections=[conn]):
        v = float(reader.deserialize(raw, conn.msgtype).data)
        return v if v > 0 else None
    return None


def _stream_pose(reader, conns, image_topic: str | None) -> np.ndarray | None:
    """RealSense: a stream's ``.../tf/0`` (geometry_msgs/Transform) as a 4x4."""
    if image_topic is None or "/image/" not in image_topic:
        return None
    conn = conns.get(image_topic.split("/image/")[0] + "/tf/0")
    if conn is None or conn.msgtype != TRANSFORM:
        return None
    for _c, _t, raw in reader.messages(connections=[conn]):
        m = reader.deserialize(raw, conn.msgtype)
        T = np.eye(4)
        q = m.rotation
        T[:3, :3] = quaternion_to_rotation(q.x, q.y, q.z, q.w)
        T[:3, 3] = (m.translation.x, m.translation.y, m.translation.z)
        return T
    return None


def _extrinsics(reader, conns, color_topic, depth_topic) -> np.ndarray:
    """``colour_from_depth`` (4x4): from the streams' poses in the reference stream's
    frame (RealSense ``tf/0``), identity when the bag records none."""
    tc = _stream_pose(reader, conns, color_topic)
    td = _stream_pose(reader, conns, depth_topic)
    if tc is None and td is None:
        return np.eye(4)
    tc = np.eye(4) if tc is None else tc
    td = np.eye(4) if td is None else td
    return np.linalg.inv(tc) @ td


def register_depth(
    depth_mm: np.ndarray,
    k_depth: Intrinsics,
    k_color: Intrinsics,
    color_from_depth: np.ndarray,
    shape: tuple[int, int],
) -> np.ndarray:
    """Depth (H, W) uint16 mm in the depth camera -> depth in the colour camera's pixels.

    Every reading is back-projected with ``k_depth``, moved into the colour camera by
    ``color_from_depth`` (4x4) and projected with ``k_color`` (scaled to ``shape``); where
    several land on one pixel the nearest wins; the pixels between landed readings take
    their nearest neighbour's; the rest is 0.
    """
    h, w = shape
    sx, sy = w / max(k_color.width, 1), h / max(k_color.height, 1)
    vs, us = np.nonzero(depth_mm)
    z = depth_mm[vs, us].astype(np.float64) / 1000.0
    x = (us - k_depth.cx) / k_depth.fx * z
    y = (vs - k_depth.cy) / k_depth.fy * z
    P = np.stack([x, y, z], axis=1) @ color_from_depth[:3, :3].T + color_from_depth[:3, 3]
    ok = P[:, 2] > 0.05
    P = P[ok]
    u = np.rint((P[:, 0] / P[:, 2] * k_color.fx + k_color.cx) * sx).astype(np.int64)
    v = np.rint((P[:, 1] / P[:, 2] * k_color.fy + k_color.cy) * sy).astype(np.int64)
    inside = (u >= 0) & (u < w) & (v >= 0) & (v < h)
    u, v, zz = u[inside], v[inside], np.clip(np.rint(P[inside, 2] * 1000.0), 1, 65535)
    out = np.full(h * w, 65535, np.int64)
    np.minimum.at(out, v * w + u, zz.astype(np.int64))
    img = out.reshape(h, w).astype(np.uint16)
    # the colour camera sees finer than the depth one: fill the pixels between landed
    # readings with their nearest neighbour's depth (a 3x3 minimum, twice; a hole wider
    # than that stays empty)
    for _ in range(max(1, int(np.ceil(max(k_color.fx * sx / k_depth.fx, 1.0))))):
        filled = cv2.erode(img, np.ones((3, 3), np.uint8))
        hole = img == 65535
        img[hole] = filled[hole]
    img[img == 65535] = 0
    return img
