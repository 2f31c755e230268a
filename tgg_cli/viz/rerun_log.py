"""RerunLog: one ``.rrd`` recording of a grounding run, for scrubbing in the Rerun viewer.

The only module in tgg that imports rerun (lazily, on construction).  Each
:class:`RerunLog` owns its own ``rr.RecordingStream`` — never the global one — so
tests and parallel workers do not clash.  Everything is buffered in memory until
:meth:`RerunLog.save` writes the file atomically.

Entity paths (time on the ``time`` timeline, seconds from the recording start;
context that never changes is logged ``static=True``)::

    world                         world frame = Baxter base: x forward, y left, z up [m]
    world/camera                  Transform3D world <- camera + Pinhole
                                  (camera: X right, Y down, Z forward)
    world/camera/image            colour frame (JPEG-encoded unless jpeg_quality=None)
    world/camera/image/detections Boxes2D, label "cup red 0.93"
    world/camera/depth            DepthImage, meter=1000 (uint16 millimetres)
    world/detections              Boxes3D of the same detections
    world/scene/table, world/scene/bin   the tabletop scene (log_scene)
    world/objects/<id>            the world model's objects (initial poses)
    world/tracks/<var>            a tracker's 3-D track (LineStrips3D), .../now its head
    world/target                  the chosen target(s), bright boxes
    world/robot/<link>            Transform3D world <- link, per plan step
    world/robot/<link>/visual_<k> static mesh_to_link + Asset3D / Mesh3D / fallback box
    utterances                    TextLog "speaker: text"
    grounding/parse               TextLog, one entry per logical form
    grounding/graph               GraphNodes + GraphEdges (true correspondences green)
    facts/<fact>/<obj>            Scalars: belief P(fact(obj))
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tgg_cli.atomic import atomic_path
from tgg_cli.errors import InputError, TggError
from tgg_cli.recording.types import Detection, WorldObject
from tgg_cli.scene import Intrinsics

# --- colours (RGBA) ----------------------------------------------------------
COLOUR_RGBA = {
    "red": (220, 50, 47, 255),
    "green": (60, 180, 75, 255),
    "yellow": (235, 200, 40, 255),
}
HAND_RGBA = (240, 170, 130, 255)
UNKNOWN_RGBA = (170, 170, 170, 255)
TARGET_RGBA = (255, 0, 255, 255)         # chosen target(s): bright magenta
TRACK_RGBA = (0, 200, 255, 255)
ROBOT_RGBA = (90, 90, 95, 255)           # robot links without a mesh colour
TABLE_RGBA = (160, 120, 80, 120)
BIN_RGBA = (60, 60, 200, 160)

# media types rr.Asset3D reads from a file's suffix
ASSET3D_SUFFIXES = frozenset({".glb", ".gltf", ".obj", ".stl"})
COLLADA_SUFFIXES = frozenset({".dae"})
TEXT_LEVELS = frozenset({"CRITICAL", "ERROR", "WARN", "INFO", "DEBUG", "TRACE"})

PoseFn = Callable[[np.ndarray, Sequence[str]], Mapping[str, np.ndarray]]


def _argmax(d: Mapping[str, float]) -> tuple[str, float]:
    if not d:
        return "", 0.0
    k = max(d, key=lambda key: d[key])
    return k, float(d[k])


def detection_label(det: Detection) -> str:
    """``"cup red 0.93"``: most likely class, most likely colour (not for the hand), score."""
    cls, _ = _argmax(det.cls)
    colour, _ = _argmax(det.colour)
    words = [cls or "object"] + ([colour] if colour and cls != "hand" else [])
    return f"{' '.join(words)} {det.score:.2f}"


def detection_colour(det: Detection) -> tuple[int, int, int, int]:
    cls, _ = _argmax(det.cls)
    if cls == "hand":
        return HAND_RGBA
    return COLOUR_RGBA.get(_argmax(det.colour)[0], UNKNOWN_RGBA)


def object_label(obj: WorldObject) -> str:
    """``"o3 large red box"``."""
    return " ".join([obj.id] + [w for w in (obj.size, obj.colour, obj.cls) if w])


def _as_pose(T: Any, what: str) -> np.ndarray:
    T = np.asarray(T, dtype=np.float64)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        raise InputError(f"{what}: expected a finite 4x4 transform, got shape {T.shape}")
    return T


class RerunLog:
    """Builds one Rerun recording of a tgg run; :meth:`save` writes it as ``.rrd``.

    Parameters
    ----------
    app_id : Rerun application id (the viewer groups recordings by it)
    recording_id : fixed recording id (default: a fresh random one)
    jpeg_quality : colour frames are stored as JPEG of this quality (1-100);
        None stores raw RGB (about 15x larger)
    max_fps : log at most this many camera frames per second of recording time
        (later frames in between are skipped); None logs every frame
    plan_hz : a plan is animated at most this many steps per second
    max_candidates : candidate groundings shown per phrase in the graph view
    mesh_cell : COLLADA robot meshes are simplified by vertex clustering on a grid of
        this many metres (0 keeps every triangle; Baxter: 332k -> 127k triangles at 4 mm)
    blueprint : log the default layout (:func:`tgg_cli.viz.blueprint.default_blueprint`)
    """

    def __init__(self, app_id: str = "tgg", recording_id: str | None = None, *,
                 jpeg_quality: int | None = 90, max_fps: float | None = None,
                 plan_hz: float = 10.0, max_candidates: int = 6, mesh_cell: float = 0.004,
                 blueprint: bool = True):
        if jpeg_quality is not None and not 1 <= int(jpeg_quality) <= 100:
            raise InputError(f"jpeg_quality must be in 1..100, got {jpeg_quality}")
        if max_fps is not None and max_fps <= 0:
            raise InputError(f"max_fps must be positive, got {max_fps}")
        if plan_hz <= 0:
            raise InputError(f"plan_hz must be positive, got {plan_hz}")
        import rerun as rr

        self.app_id = app_id
        self.jpeg_quality = jpeg_quality
        self.max_fps = max_fps
        self.plan_hz = float(plan_hz)
        self.max_candidates = int(max_candidates)
        self.mesh_cell = float(mesh_cell)
        self._rr = rr
        self.rec = rr.RecordingStream(app_id, recording_id=recording_id)
        self.rec.set_log_time_enabled(False)     # one timeline only: "time"
        self.rec.set_log_tick_enabled(False)
        self._blueprint = None
        if blueprint:
            from tgg_cli.viz.blueprint import default_blueprint

            self._blueprint = default_blueprint()
        self._last_frame_t: float | None = None
        self._robot_links_: set[str] = set()     # links whose visuals are logged
        self._series_named_: set[str] = set()    # fact series that got their name
        self.fallback_meshes_: list[str] = []    # meshes shown as boxes (unsupported type)
        self.saved_path_: Path | None = None

    # --- helpers -----------------------------------------------------------
    def _check_open(self) -> None:
        if self.saved_path_ is not None:
            raise TggError(f"this Rerun log was already saved to {self.saved_path_}")

    def _time(self, t: float | None) -> bool:
        """Set the time cursor; returns True for static (t is None)."""
        self._check_open()
        if t is None:
            return True
        t = float(t)
        if not np.isfinite(t):
            raise InputError(f"time must be finite, got {t}")
        self.rec.set_time("time", duration=t)
        return False

    def _log(self, path: str, *archetypes: Any, static: bool = False) -> None:
        self.rec.log(path, *archetypes, static=static)

    def _part(self, name: str) -> str:
        """One entity-path part (slashes, spaces... escaped)."""
        return self._rr.escape_entity_path_part(str(name))

    # --- camera --------------------------------------------------------------
    def log_camera(self, intrinsics: Intrinsics, world_from_camera: Any | None,
                   t: float | None = None) -> None:
        """The camera's pose and pinhole at ``world/camera`` (static unless t is given).

        world_from_camera : array, shape (4, 4), maps camera-frame points into the world
            (camera: X right, Y down, Z forward — OpenCV, as tgg_cli.scene.camera_pose);
            None logs the pinhole only (the camera then sits at the world origin)
        """
        rr = self._rr
        static = self._time(t)
        if world_from_camera is not None:
            T = _as_pose(world_from_camera, "world_from_camera")
            self._log("world/camera", rr.Transform3D(translation=T[:3, 3], mat3x3=T[:3, :3]),
                      static=static)
        self._log("world/camera",
                  rr.Pinhole(image_from_camera=intrinsics.K,
                             resolution=[intrinsics.width, intrinsics.height],
                             camera_xyz=rr.ViewCoordinates.RDF, image_plane_distance=0.25),
                  static=static)

    def log_frame(self, t: float, color_rgb: np.ndarray | None,
                  depth_mm: np.ndarray | None = None) -> bool:
        """One RGB-D frame at time t.  Returns False when skipped by ``max_fps``.

        color_rgb : array, shape (H, W, 3), uint8, RGB order
        depth_mm : array, shape (H, W), uint16 millimetres, 0 = no reading
        """
        rr = self._rr
        self._time(t)
        if self.max_fps is not None and self._last_frame_t is not None:
            if t - self._last_frame_t < 1.0 / self.max_fps - 1e-9 and t >= self._last_frame_t:
                return False
        self._last_frame_t = float(t)
        if color_rgb is not None:
            img = np.asarray(color_rgb)
            if img.ndim != 3 or img.shape[2] != 3 or img.dtype != np.uint8:
                raise InputError(f"colour frame must be HxWx3 uint8, got {img.shape} {img.dtype}")
            if self.jpeg_quality is None:
                self._log("world/camera/image", rr.Image(img, color_model="RGB"))
            else:
                import cv2

                ok, buf = cv2.imencode(".jpg", np.ascontiguousarray(img[:, :, ::-1]),
                                       [cv2.IMWRITE_JPEG_QUALITY, int(self.jpeg_quality)])
                if not ok:
                    raise InputError("could not JPEG-encode a colour frame")
                self._log("world/camera/image",
                          rr.EncodedImage(contents=buf.tobytes(), media_type="image/jpeg"))
        if depth_mm is not None:
            d = np.asarray(depth_mm)
            if d.ndim != 2 or d.dtype != np.uint16:
                raise InputError(f"depth frame must be HxW uint16 [mm], got {d.shape} {d.dtype}")
            self._log("world/camera/depth", rr.DepthImage(d, meter=1000.0))
        return True

    def log_detections(self, t: float, detections: Iterable[Detection]) -> None:
        """Detections of one frame: labelled image boxes and their 3-D boxes (an empty
        list clears the previous frame's)."""
        rr = self._rr
        self._time(t)
        dets = list(detections)
        boxes = np.array([d.box for d in dets], dtype=np.float64).reshape(-1, 4)
        labels = [detection_label(d) for d in dets]
        colours = [detection_colour(d) for d in dets]
        self._log("world/camera/image/detections",
                  rr.Boxes2D(array=boxes, array_format=rr.Box2DFormat.XYXY,
                             labels=labels, colors=colours, show_labels=True))
        self._log("world/detections",
                  rr.Boxes3D(centers=np.array([d.centre for d in dets], float).reshape(-1, 3),
                             sizes=np.array([d.extent for d in dets], float).reshape(-1, 3),
                             labels=labels, colors=colours))

    # --- world ------------------------------------------------------------
    def log_scene(self) -> None:
        """The default tabletop (tgg_cli.scene): table top and bin, static."""
        from tgg_cli import scene

        rr = self._rr
        self._check_open()
        cx, cy = scene.TABLE_CENTRE_XY
        self._log("world/scene/table",
                  rr.Boxes3D(centers=[[cx, cy, scene.TABLE_TOP_Z - scene.TABLE_THICKNESS / 2]],
                             sizes=[[*scene.TABLE_SIZE_XY, scene.TABLE_THICKNESS]],
                             colors=[TABLE_RGBA], fill_mode="solid", labels=["table"]),
                  static=True)
        bx, by, bz = scene.BIN_CENTRE
        self._log("world/scene/bin",
                  rr.Boxes3D(centers=[[bx, by, bz + scene.BIN_SIZE[2] / 2]],
                             sizes=[list(scene.BIN_SIZE)], colors=[BIN_RGBA], labels=["bin"]),
                  static=True)

    def log_world(self, objects: Iterable[WorldObject], t: float | None = None) -> None:
        """The world model's objects as labelled boxes at ``world/objects/<id>``
        (static initial poses unless t is given)."""
        rr = self._rr
        static = self._time(t)
        for obj in objects:
            self._log(f"world/objects/{self._part(obj.id)}",
                      rr.Boxes3D(centers=[obj.position], sizes=[obj.extent],
                                 colors=[COLOUR_RGBA.get(obj.colour or "", UNKNOWN_RGBA)],
                                 labels=[object_label(obj)], fill_mode="solid"),
                      static=static)

    def log_tracks(self, tracks: Mapping[str, Sequence[tuple[float, Sequence[float]]]],
                   t: float | None = None) -> None:
        """Tracker tracks, one 3-D line strip per variable at ``world/tracks/<var>``.

        tracks : {var: [(time, (x, y, z)), ...]} in time order, world frame [m]
        t : when the tracks became known (e.g. the utterance's time); None = static
        The head of each track (``world/tracks/<var>/now``) moves with the time cursor.
        """
        rr = self._rr
        static = self._time(t)
        for var, samples in tracks.items():
            pts = np.array([p for _, p in samples], dtype=np.float64).reshape(-1, 3)
            path = f"world/tracks/{self._part(var)}"
            if not static:
                self._time(t)
            self._log(path, rr.LineStrips3D([pts], colors=[TRACK_RGBA], radii=[0.004],
                                            labels=[str(var)]), static=static)
            for ts, p in samples:
                self._time(ts)
                self._log(f"{path}/now", rr.Points3D([p], colors=[TRACK_RGBA], radii=[0.012]))

    def log_target(self, t: float, targets: Sequence[str],
                   objects: Iterable[WorldObject] | Mapping[str, WorldObject],
                   action: str | None = None) -> None:
        """Highlight the chosen target(s) at ``world/target`` (bright boxes a little
        larger than the objects).  Raises InputError for an id not among objects."""
        rr = self._rr
        self._time(t)
        by_id = dict(objects) if isinstance(objects, Mapping) else {o.id: o for o in objects}
        missing = [x for x in targets if x not in by_id]
        if missing:
            raise InputError(f"target(s) {', '.join(missing)} not among the world's objects")
        chosen = [by_id[x] for x in targets]
        prefix = f"{action} " if action else "target "
        self._log("world/target",
                  rr.Boxes3D(centers=np.array([o.position for o in chosen], float).reshape(-1, 3),
                             sizes=np.array([o.extent for o in chosen], float).reshape(-1, 3) * 1.25,
                             colors=[TARGET_RGBA] * len(chosen), radii=[0.004],
                             labels=[prefix + o.id for o in chosen]))

    # --- language and grounding ---------------------------------------------------
    def log_utterance(self, t: float, speaker: str, text: str, level: str = "INFO") -> None:
        """What was said, as a text log at ``utterances``."""
        rr = self._rr
        level = level.upper()
        if level not in TEXT_LEVELS:
            raise InputError(f"level must be one of {sorted(TEXT_LEVELS)}, got {level!r}")
        self._time(t)
        self._log("utterances", rr.TextLog(f"{speaker}: {text}", level=level))

    def log_parse(self, t: float, logical_forms: Sequence[str]) -> None:
        """An utterance's parse, one text-log entry per logical form at ``grounding/parse``."""
        rr = self._rr
        self._time(t)
        for form in logical_forms:
            self._log("grounding/parse", rr.TextLog(str(form), level="INFO"))

    def log_grounding_graph(self, t: float, graph: Mapping[str, Any]) -> None:
        """The DCG's grounding graph at ``grounding/graph``: phrases (blue), their
        candidate groundings (true correspondences green, larger; others grey) and
        edges.  Format in :mod:`tgg_cli.viz.grounding_graph`."""
        from tgg_cli.viz.grounding_graph import layout_grounding_graph

        rr = self._rr
        self._time(t)
        g = layout_grounding_graph(dict(graph), max_candidates=self.max_candidates)
        self._log("grounding/graph",
                  rr.GraphNodes(g.node_ids, labels=g.labels, colors=g.colours,
                                positions=g.positions, radii=g.radii, show_labels=True),
                  rr.GraphEdges(g.edges, graph_type="directed"))

    def log_facts(self, t: float, facts: Mapping[str, Mapping[str, float]]) -> None:
        """Fact beliefs as time series: ``facts/<fact>/<obj>`` = P(fact(obj))."""
        rr = self._rr
        self._time(t)
        for fact, per_obj in facts.items():
            for obj, p in per_obj.items():
                path = f"facts/{self._part(fact)}/{self._part(obj)}"
                if path not in self._series_named_:
                    self._series_named_.add(path)
                    self._log(path, rr.SeriesLines(names=f"{fact}({obj})"), static=True)
                self._log(path, rr.Scalars(float(p)))

    # --- robot -------------------------------------------------------------
    def _log_link_visuals(self, meshes: Iterable[tuple[str, str | os.PathLike, Any]]) -> None:
        """Static visuals under world/robot/<link>/visual_<k>."""
        from tgg_cli.viz.collada import read_collada, simplify

        rr = self._rr
        count: dict[str, int] = {}
        for link, mesh_path, mesh_to_link in meshes:
            k = count.get(link, 0)
            count[link] = k + 1
            path = f"world/robot/{self._part(link)}/visual_{k}"
            M = _as_pose(mesh_to_link, f"mesh_to_link of {link}")
            self._log(path, rr.Transform3D(translation=M[:3, 3], mat3x3=M[:3, :3]), static=True)
            p = Path(mesh_path)
            suffix = p.suffix.lower()
            if suffix in ASSET3D_SUFFIXES and p.exists():
                self._log(path, rr.Asset3D(path=p), static=True)
            elif suffix in COLLADA_SUFFIXES and p.exists():
                try:
                    m = simplify(read_collada(p), self.mesh_cell)
                except InputError:
                    self._log_fallback_box(path, str(p))
                    continue
                self._log(path, rr.Mesh3D(vertex_positions=m.vertices,
                                          triangle_indices=m.triangles,
                                          vertex_normals=m.normals,
                                          albedo_factor=m.colour or ROBOT_RGBA), static=True)
            else:
                self._log_fallback_box(path, str(p))
            self._robot_links_.add(link)

    def _log_fallback_box(self, path: str, mesh: str) -> None:
        self.fallback_meshes_.append(mesh)
        self._log(path, self._rr.Boxes3D(centers=[[0, 0, 0]], sizes=[[0.06, 0.06, 0.06]],
                                         colors=[ROBOT_RGBA], fill_mode="solid"), static=True)

    def log_plan(self, t0: float, times: Sequence[float], q: np.ndarray,
                 joint_names: Sequence[str], link_poses_fn: PoseFn,
                 meshes: Iterable[tuple[str, str | os.PathLike, Any]]) -> int:
        """Animate Baxter along a joint trajectory.

        t0 : recording time at which the plan starts [s]
        times : array, shape (n_steps,), seconds from the plan's start (non-decreasing)
        q : array, shape (n_steps, n_joints), joint positions [rad / m] in joint_names order
        link_poses_fn : (q_row, joint_names) -> {link: 4x4 world <- link}
        meshes : [(link, mesh_path, 4x4 link <- mesh)], e.g.
            ``tgg_cli.planning.robot_visual_meshes()``; .glb/.gltf/.obj/.stl go in as
            Asset3D, .dae is converted to a Mesh3D, anything else becomes a 6 cm box
        Steps are subsampled to at most ``plan_hz`` per second (first and last kept);
        the first pose is also logged at time 0 so the robot shows before the plan.
        Returns the number of steps logged.
        """
        rr = self._rr
        self._check_open()
        times = np.asarray(times, dtype=np.float64).reshape(-1)
        q = np.asarray(q, dtype=np.float64)
        if q.ndim != 2 or q.shape[0] != times.size or q.shape[1] != len(joint_names):
            raise InputError(f"plan: q has shape {q.shape}, expected ({times.size}, {len(joint_names)})")
        if times.size == 0:
            return 0
        if np.any(np.diff(times) < 0) or not np.all(np.isfinite(times)):
            raise InputError("plan: times must be finite and non-decreasing")
        if not self._robot_links_:
            self._log_link_visuals(meshes)
        keep = [0]
        for i in range(1, times.size):
            if times[i] - times[keep[-1]] >= 1.0 / self.plan_hz - 1e-9:
                keep.append(i)
        if keep[-1] != times.size - 1:
            keep.append(times.size - 1)
        steps = [(0.0, 0)] if float(t0) > 0 else []
        steps += [(float(t0) + float(times[i]), i) for i in keep]
        for t, i in steps:
            self._time(t)
            poses = link_poses_fn(q[i], list(joint_names))
            if not self._robot_links_:      # no meshes given: show each link as axes
                for link in poses:
                    self._log(f"world/robot/{self._part(link)}", rr.TransformAxes3D(0.05),
                              static=True)
                    self._robot_links_.add(link)
            for link, T in poses.items():
                if link not in self._robot_links_:
                    continue
                T = _as_pose(T, f"pose of link {link}")
                self._log(f"world/robot/{self._part(link)}",
                          rr.Transform3D(translation=T[:3, 3], mat3x3=T[:3, :3]))
        return len(steps)

    # --- a whole recording ------------------------------------------------------
    def log_recording(self, recording: Any, detections: Iterable[Any] | None = None,
                      start: float | None = None, end: float | None = None,
                      scene: bool = True) -> int:
        """Everything a recording holds: calibration and camera pose, RGB-D frames
        (``start <= t <= end``, subject to ``max_fps``), the world model, the utterances
        and the detections (``detections`` — FrameDetections — or else the recording's
        ``/perception/detections`` cache, if any).

        recording : a :class:`tgg_cli.recording.Recording` (streams; frames are not kept)
        scene : also log the default table and bin (:meth:`log_scene`)
        Returns the number of camera frames logged.
        """
        self._check_open()
        K = recording.calibration()
        if K is not None:
            self.log_camera(K, recording.camera_pose())
        if scene:
            self.log_scene()
        self.log_world(recording.world_model())
        for u in recording.utterances():
            self.log_utterance(u.t, u.speaker, u.text)
        n = 0
        for frame in recording.frames(start, end):
            n += bool(self.log_frame(frame.t, frame.color, frame.depth_mm))
        dets = recording.detections() if detections is None else detections
        for fd in dets or []:
            if (start is None or fd.t >= start) and (end is None or fd.t <= end):
                self.log_detections(fd.t, fd.detections)
        return n

    # --- output ------------------------------------------------------------
    def save(self, path: str | os.PathLike) -> Path:
        """Write the recording (with the default blueprint) to ``path`` atomically
        (:func:`tgg_cli.atomic.atomic_path`); the log is closed afterwards.  Returns the
        path."""
        self._check_open()
        path = Path(path)
        try:
            with atomic_path(path) as tmp:
                self.rec.save(tmp, default_blueprint=self._blueprint)
                self.rec.flush()
                self.rec.disconnect()
        except Exception as e:
            if isinstance(e, TggError):
                raise
            raise InputError(f"could not write {path}: {e}") from e
        self.saved_path_ = path
        return path



def rrd_entity_paths(path: str | os.PathLike) -> dict[str, dict[str, Any]]:
    """Read an ``.rrd`` back with rerun's own reader (``rerun.chunk.RrdReader``).

    Returns, for each entity path of the file's first recording (without the leading
    slash), ``{"static": bool, "temporal": bool, "timelines": set[str], "columns": set[str],
    "rows": int}`` gathered over its chunks ("static"/"temporal": it has static / timed
    data); columns are named ``"Archetype:field"``.
    Raises InputError for a file rerun cannot read.
    """
    from rerun.chunk import RrdReader

    out: dict[str, dict[str, Any]] = {}
    try:
        for chunk in RrdReader(str(path)).stream():
            e = out.setdefault(chunk.entity_path.lstrip("/"), {
                "static": False, "temporal": False, "timelines": set(), "columns": set(),
                "rows": 0})
            e["static"] |= bool(chunk.is_static)
            e["temporal"] |= not chunk.is_static
            e["timelines"] |= set(chunk.timeline_names)
            e["columns"] |= {c for c in chunk.to_record_batch().schema.names if ":" in c}
            e["rows"] += int(chunk.num_rows)
    except (OSError, ValueError, RuntimeError) as e:
        raise InputError(f"cannot read Rerun file {path}: {e}") from e
    return out
