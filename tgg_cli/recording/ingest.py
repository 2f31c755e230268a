"""``tgg ingest``: turn a source (TUM folder, image folders, video, ROS 2 bag) plus a
transcript into a tgg recording.

Everything that can be checked before the first frame is checked first (output path,
source layout, transcript, objects, camera pose), so bad input fails fast and leaves
no file.  Frames then stream from the source into a :class:`RecordingWriter`; the
output appears only when the whole recording is written.
"""

from __future__ import annotations

import math
import time
from collections import deque
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tgg_cli.atomic import check_output
from tgg_cli.errors import InputError
from tgg_cli.inputs import read_json
from tgg_cli.recording.calibration import parse_camera_pose, parse_intrinsics
from tgg_cli.recording.reader import Recording
from tgg_cli.recording.sources import BadFrameError, SourceFrame, detect_format, open_source
from tgg_cli.recording.transcripts import parse_say, read_transcript
from tgg_cli.recording.types import Utterance, WorldObject
from tgg_cli.recording.writer import RecordingWriter
from tgg_cli.scene import camera_pose, default_intrinsics

ProgressFn = Callable[[int, int | None], None]
WarnFn = Callable[[str], None]
# (depth (H, W) uint16 mm, intrinsics, robot pose or None) -> (world_from_camera,
# scene info) derived from the table, or None when the depth shows no table
PoseFromTable = Callable[..., tuple[np.ndarray, dict[str, str]] | None]


@dataclass
class IngestConfig:
    """Options of ``tgg ingest`` (all optional)."""

    fmt: str | None = None  # source kind (SOURCE_FORMATS); None = detect
    color_dir: Path | None = None  # --color DIR (image-folder source)
    depth_dir: Path | None = None  # --depth DIR (image-folder or video source)
    fps: float | None = None  # frame rate when file names / the video have none
    depth_scale: float | None = None  # depth image units per metre (TUM 5000, mm 1000)
    color_topic: str | None = None  # ROS 2 bag topics
    depth_topic: str | None = None
    utterances: Path | None = None  # transcript file (SRT, WebVTT, JSONL, plain)
    transcript_format: str | None = None
    say: list[str] = field(default_factory=list)  # "SECONDS:TEXT"
    intrinsics: str | None = None  # "fx,fy,cx,cy" or camera_info YAML
    camera_pose: str | None = None  # 16 numbers / file (--extrinsics); None = derived
    # from the table (``pose_from_table``) or the default
    robot_pose: tuple[float, float, float] | None = None  # robot base in the table frame
    # (x, y, yaw_deg) for a derived pose; None = default
    sync_tolerance: float | None = None  # colour-depth pairing tolerance [s] (bags, folders)
    objects: Path | None = None  # JSON list of world objects with initial poses
    png: bool = False  # lossless colour
    jpeg_quality: int = 90
    force: bool = False  # overwrite OUT
    skip_bad: bool = False  # skip unreadable frames with a warning
    max_frames: int | None = None  # stop after this many frames
    workers: int = 1  # threads decoding frames ahead of the writer

    def __post_init__(self) -> None:
        if self.fps is not None and not 0 < self.fps < math.inf:
            raise InputError(f"--fps must be a finite number > 0, got {self.fps}")
        if self.depth_scale is not None and not 0 < self.depth_scale < math.inf:
            raise InputError(f"--depth-scale must be a finite number > 0, got {self.depth_scale}")
        if self.workers < 1:
            raise InputError(f"--workers must be >= 1, got {self.workers}")
        if self.max_frames is not None and self.max_frames < 1:
            raise InputError(f"--max-frames must be >= 1, got {self.max_frames}")
        if self.sync_tolerance is not None and not self.sync_tolerance > 0:
            raise InputError(f"--sync-tolerance must be > 0, got {self.sync_tolerance}")
        if self.robot_pose is not None and self.camera_pose is not None:
            raise InputError(
                "--robot-pose places the robot in the frame derived from the table; "
                "with --extrinsics the camera pose is already in the world frame"
            )


def read_objects(path: Path) -> list[WorldObject]:
    """``--objects FILE``: a JSON list of objects (or ``{"objects": [...]}``), each with at
    least ``id`` and ``position`` (world frame, metres)."""
    p = Path(path)
    doc = read_json(p, "list of world objects (--objects)")
    items = doc.get("objects") if isinstance(doc, dict) else doc
    if not isinstance(items, list):
        raise InputError(f'{p}: expected a list of objects or {{"objects": [...]}}')
    out, ids = [], set()
    for k, d in enumerate(items):
        try:
            o = WorldObject.from_json(d)
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise InputError(f"{p}: object {k}: {e!s} (needs id and position [x, y, z])") from None
        if o.id in ids:
            raise InputError(f"{p}: object {k}: duplicate id {o.id!r}")
        ids.add(o.id)
        out.append(o)
    return out


def ingest(
    source: Path | None,
    out: Path,
    config: IngestConfig | None = None,
    *,
    progress: ProgressFn | None = None,
    warn: WarnFn | None = None,
    pose_from_table: PoseFromTable | None = None,
) -> dict[str, Any]:
    """Ingest ``source`` into the recording ``out``; returns a summary dict.

    The camera pose (``/tf``) is ``config.camera_pose`` when given; else, with
    ``pose_from_table`` (``tgg ingest`` passes
    :func:`tgg_cli.perception.table.derived_camera_pose`), the one derived from the
    table in the first frame's depth; else the scene's default, with a warning.  The
    recording's metadata says which (``Recording.scene_info``) and that its frames come
    from a camera.

    The summary is :meth:`Recording.summary` of the new file plus ``source``,
    ``format``, ``skipped`` (frames left out with ``skip_bad``), ``warnings``,
    ``elapsed_s`` and ``ingest_fps``.
    """
    cfg = config or IngestConfig()
    warnings: list[str] = []

    def _warn(msg: str) -> None:
        warnings.append(msg)
        if warn is not None:
            warn(msg)

    t0 = time.perf_counter()
    out = check_output(out, force=cfg.force)
    source = Path(source) if source is not None else None
    if source is not None and out.exists() and source.resolve() == out.resolve():
        raise InputError(f"{out}: the output would overwrite the source")
    fmt = cfg.fmt or detect_format(source, cfg.color_dir)
    src = open_source(
        fmt,
        source,
        color_dir=cfg.color_dir,
        depth_dir=cfg.depth_dir,
        fps=cfg.fps,
        depth_scale=cfg.depth_scale,
        color_topic=cfg.color_topic,
        depth_topic=cfg.depth_topic,
        keep_png=cfg.png,
        sync_tolerance=cfg.sync_tolerance,
    )
    for w in src.warnings():
        _warn(w)
    utterances: list[Utterance] = []
    if cfg.utterances is not None:
        utterances += read_transcript(cfg.utterances, cfg.transcript_format)
    utterances += [parse_say(s) for s in cfg.say]
    utterances.sort(key=lambda u: u.t)
    objects = read_objects(cfg.objects) if cfg.objects is not None else None
    pose = parse_camera_pose(cfg.camera_pose) if cfg.camera_pose else None

    total = (
        src.n_frames
        if cfg.max_frames is None
        else (min(src.n_frames, cfg.max_frames) if src.n_frames is not None else cfg.max_frames)
    )
    skipped: list[str] = []
    offsets: list[int] = []  # depth minus colour capture time per frame [ns]
    pose_note: str | None = None  # why the default camera pose was written
    writer: RecordingWriter | None = None
    size: tuple[int, int] | None = None
    start_ns = 0
    last_t = 0.0
    n = 0
    next_utt = 0
    try:
        for sf, loaded in _load_frames(src.frames(), cfg.workers):
            if cfg.max_frames is not None and n >= cfg.max_frames:
                break
            try:
                if isinstance(loaded, BaseException):
                    raise loaded
                color, depth = loaded
            except BadFrameError as e:
                if not cfg.skip_bad:
                    raise
                skipped.append(str(e))
                _warn(f"skipped {e}")
                if progress:
                    progress(n + len(skipped), total)
                continue
            shape = _frame_shape(color, depth, sf.name)
            if writer is None:
                size = shape
                start_ns = sf.t_ns
                writer = RecordingWriter(
                    out,
                    force=cfg.force,
                    png=cfg.png,
                    jpeg_quality=cfg.jpeg_quality,
                    start_ns=max(0, start_ns),
                )
                start_ns = writer.start_ns
                pose_note = _write_header(
                    writer, src, cfg, size, depth, pose, objects, _warn, pose_from_table
                )
            elif shape != size:
                raise InputError(
                    f"{sf.name}: frame is {shape[1]}x{shape[0]}, the first frame "
                    f"was {size[1]}x{size[0]}"
                )
            t = (sf.t_ns - start_ns) / 1e9
            if t < 0:
                raise InputError(f"{sf.name}: time goes before the first frame")
            while next_utt < len(utterances) and utterances[next_utt].t <= t:
                u = utterances[next_utt]
                writer.write_utterance(u.t, u.text, u.speaker)
                next_utt += 1
            writer.write_frame(t, color, depth, sf.depth_offset_ns)
            if sf.depth_offset_ns:
                offsets.append(sf.depth_offset_ns)
            last_t = t
            n += 1
            if progress:
                progress(n + len(skipped), total)
        if writer is None:
            what = f"; {len(skipped)} skipped as unreadable" if skipped else ""
            raise InputError(f"{source or cfg.color_dir}: no frames could be read{what}")
        if pose_note:
            _warn(pose_note)
        late = utterances[next_utt:]
        for u in late:
            writer.write_utterance(u.t, u.text, u.speaker)
        if late:
            _warn(f"{len(late)} utterance(s) come after the last frame (t={last_t:.2f} s)")
        for w in src.warnings():
            if w not in warnings:
                _warn(w)
        writer.close()
    except BaseException:
        if writer is not None:
            writer.abort()
        raise
    elapsed = time.perf_counter() - t0
    summary = Recording(out).summary()
    summary.update(
        {
            "source": str(source if source is not None else cfg.color_dir),
            "format": fmt,
            "skipped": skipped,
            "warnings": warnings,
            "elapsed_s": round(elapsed, 3),
            "ingest_fps": round(n / elapsed, 1) if elapsed > 0 else None,
        }
    )
    if offsets:
        a = np.abs(np.asarray(offsets, np.float64)) / 1e6
        summary["depth_offset_ms"] = {
            "frames": len(offsets),
            "max": round(float(a.max()), 3),
            "median": round(float(np.median(a)), 3),
        }
    return summary


def _load_frames(frames: Iterator[SourceFrame], workers: int):
    """``(frame, (color, depth) or the exception its load raised)`` in source order.

    With ``workers > 1`` up to ``2 * workers`` frames decode ahead in threads (OpenCV
    releases the GIL); the order, and so the output file, is the same as with one.
    """
    if workers <= 1:
        for sf in frames:
            try:
                yield sf, sf.load()
            except BadFrameError as e:
                yield sf, e
        return

    def load(sf: SourceFrame):
        try:
            return sf.load()
        except BadFrameError as e:
            return e

    with ThreadPoolExecutor(max_workers=workers) as pool:
        queue: deque = deque()
        try:
            for sf in frames:
                queue.append((sf, pool.submit(load, sf)))
                if len(queue) >= 2 * workers:
                    head, fut = queue.popleft()
                    yield head, fut.result()
            while queue:
                head, fut = queue.popleft()
                yield head, fut.result()
        finally:
            for _, fut in queue:
                fut.cancel()


def _frame_shape(color: np.ndarray | None, depth: np.ndarray | None, name: str) -> tuple[int, int]:
    if color is not None and depth is not None and color.shape[:2] != depth.shape:
        raise InputError(
            f"{name}: depth {depth.shape[1]}x{depth.shape[0]} and colour "
            f"{color.shape[1]}x{color.shape[0]} differ in size"
        )
    if color is None and depth is None:
        raise InputError(f"{name}: frame has neither colour nor depth")
    return color.shape[:2] if color is not None else depth.shape  # type: ignore[union-attr]


def _write_header(
    writer: RecordingWriter,
    src,
    cfg: IngestConfig,
    size: tuple[int, int],
    depth: np.ndarray | None,
    pose: np.ndarray | None,
    objects: list[WorldObject] | None,
    warn: WarnFn,
    pose_from_table: PoseFromTable | None,
) -> str | None:
    """Calibration, camera pose and world model at t = 0; the scene metadata.  Returns
    a warning for the end of the run when the default camera pose stands in."""
    h, w = size
    if cfg.intrinsics:
        k, dist = parse_intrinsics(cfg.intrinsics, w, h)
    else:
        found = src.calibration(w, h)
        if found is not None:
            k, dist = found
        else:
            k, dist = default_intrinsics(w, h), (0.0,) * 5
            warn(
                f"no intrinsics given; assuming a {w}x{h} pinhole with the scene's 60° "
                f"horizontal field of view (use --intrinsics)"
            )
    writer.write_calibration(0.0, k, dist)
    writer.set_info("frames", "camera")
    note = None
    if pose is not None:
        writer.set_info("camera_pose", "given")
    else:
        derived = None
        if pose_from_table is not None and depth is not None:
            derived = pose_from_table(depth, k, cfg.robot_pose)
        if derived is not None:
            pose, info = derived
            for key, value in info.items():
                writer.set_info(key, value)
        else:
            pose = camera_pose()
            writer.set_info("camera_pose", "default")
            why = "no depth" if depth is None else "no table plane in the first frame's depth"
            if pose_from_table is not None:
                note = f"{why}: using the scene's default camera pose (give --extrinsics)"
    writer.write_transform(0.0, pose)
    if objects is not None:
        writer.write_world_model(0.0, objects)
    return note
