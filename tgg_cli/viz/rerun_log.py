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
    world/camera/image/detections Boxes2D per frame, label "cup red 0.93"
    world/camera/image/tracks/<u>/<var>  Boxes2D: the sentence tracker's track of a
                                  variable for utterance <u>, per frame of its window;
                                  .../id its label (Points2D), .../trail its path so far
    world/camera/depth            DepthImage, meter=1000 (uint16 mm), Turbo colormap over
                                  a fixed depth_range
    world/cloud                   the depth inside the workspace only, subsampled: its own
                                  Transform3D + Pinhole + DepthImage (the 3-D point cloud)
    world/detections              Boxes3D of the same detections (wireframes, no labels)
    world/hand                    Ellipsoids3D: the hand detection, per frame
    world/scene/table, world/scene/bin   the tabletop scene (log_scene)
    world/objects/<id>            static shape (sphere, cylinder, box) labelled with the id,
                                  details as AnyValues; Transform3D per frame (its followed
                                  pose); faded while it is unseen (in the hand)
    world/tracks/<u>/<var>        a tracker's 3-D track (LineStrips3D), until the next utterance
    world/target                  the chosen target(s), bright boxes
    world/robot/<link>            Transform3D world <- link, per plan step
    world/robot/<link>/visual_<k> static mesh_to_link + Asset3D / Mesh3D / fallback box
    utterances                    TextLog "speaker: text"
    grounding/parse               TextLog, one entry per logical form
    grounding/result              TextLog: what each utterance was grounded to, or why not
    grounding/graph               GraphNodes + GraphEdges (see grounding_graph)
    evidence/<u>                  StateChange: the interval utterance <u>'s evidence came from
    facts/<fact>/<obj>            Scalars: belief P(fact(obj)), held between samples
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from datetime import timedelta
from pathlib import Path
from typing import Any

import numpy as np

from tgg_cli.atomic import atomic_path
from tgg_cli.errors import InputError, TggError
from tgg_cli.recording.types import Detection, WorldObject
from tgg_cli.scene import Intrinsics
from tgg_cli.viz import playback

# --- colours (RGBA) ----------------------------------------------------------
COLOUR_RGBA = {
    "red": (220, 50, 47, 255),
    "green": (60, 180, 75, 255),
    "yellow": (235, 200, 40, 255),
}
HAND_RGBA = (240, 170, 130, 255)
UNKNOWN_RGBA = (170, 170, 170, 255)
TARGET_RGBA = (255, 0, 255, 255)  # chosen target(s): bright magenta
ROBOT_RGBA = (90, 90, 95, 255)  # robot links without a mesh colour
TABLE_RGBA = (160, 120, 80, 120)
BIN_RGBA = (60, 60, 200, 160)
DETECTION_3D_RGBA = (200, 200, 200, 140)  # raw 3-D detections: thin grey wireframes
UNSEEN_ALPHA = 70  # an object unseen (in the hand) is drawn faded
# one colour per track (utterance x variable), distinct from the object colours
TRACK_PALETTE = (
    (0, 200, 255, 255),
    (255, 140, 0, 255),
    (190, 90, 255, 255),
    (0, 230, 160, 255),
    (255, 90, 160, 255),
    (120, 160, 255, 255),
)
ROUND_CLASSES = frozenset({"fruit"})  # drawn as spheres (ellipsoids)
CYLINDER_CLASSES = frozenset({"cup", "can"})  # drawn as upright cylinders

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
    """``"o3 large red box"`` (the selection panel's description; the 3-D label is the id)."""
    return " ".join([obj.id] + [w for w in (obj.size, obj.colour, obj.cls) if w])


def object_colour(obj: WorldObject, alpha: int = 255) -> tuple[int, int, int, int]:
    r, g, b, _ = COLOUR_RGBA.get(obj.colour or "", UNKNOWN_RGBA)
    return (r, g, b, alpha)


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
    depth_range : (near, far) [mm] of the depth colormap; None: from the first depth
        frame (:func:`tgg_cli.viz.playback.depth_range`), the same for every frame
    cloud_step : the 3-D point cloud (``world/cloud``) keeps every this-many-th pixel
        in each direction of the depth inside the workspace; 0 logs no cloud
    blueprint : log the default layout (:func:`tgg_cli.viz.blueprint.default_blueprint`),
        its 3-D eye on the workspace :meth:`log_recording` found

    Attributes
    ----------
    depth_range_ : the depth colormap range in use [mm], once a depth frame is logged
    workspace_ : (lo, hi) world-frame box of the objects (:func:`playback.workspace_bounds`),
        once :meth:`log_recording` has seen the detections
    """

    def __init__(
        self,
        app_id: str = "tgg",
        recording_id: str | None = None,
        *,
        jpeg_quality: int | None = 90,
        max_fps: float | None = None,
        plan_hz: float = 10.0,
        max_candidates: int = 5,
        mesh_cell: float = 0.004,
        depth_range: tuple[float, float] | None = None,
        cloud_step: int = 2,
        blueprint: bool = True,
    ):
        if jpeg_quality is not None and not 1 <= int(jpeg_quality) <= 100:
            raise InputError(f"jpeg_quality must be in 1..100, got {jpeg_quality}")
        if max_fps is not None and max_fps <= 0:
            raise InputError(f"max_fps must be positive, got {max_fps}")
        if plan_hz <= 0:
            raise InputError(f"plan_hz must be positive, got {plan_hz}")
        if depth_range is not None and not 0 <= depth_range[0] < depth_range[1]:
            raise InputError(
                f"depth_range must be (near, far) with 0 <= near < far, got {depth_range}"
            )
        if cloud_step < 0:
            raise InputError(f"cloud_step must be >= 0, got {cloud_step}")
        import rerun as rr

        self.app_id = app_id
        self.jpeg_quality = jpeg_quality
        self.max_fps = max_fps
        self.plan_hz = float(plan_hz)
        self.max_candidates = int(max_candidates)
        self.mesh_cell = float(mesh_cell)
        self.cloud_step = int(cloud_step)
        self._rr = rr
        # chunks close by size only, never on a 200 ms tick: the file's chunk layout
        # does not depend on how fast this machine logs
        batcher = rr.ChunkBatcherConfig.DEFAULT()
        batcher.flush_tick = timedelta(days=1)
        self.rec = rr.RecordingStream(app_id, recording_id=recording_id, batcher_config=batcher)
        self.rec.set_log_time_enabled(False)  # one timeline only: "time"
        self.rec.set_log_tick_enabled(False)
        self.blueprint = bool(blueprint)
        self.depth_range_: tuple[float, float] | None = (
            (float(depth_range[0]), float(depth_range[1])) if depth_range is not None else None
        )
        self.workspace_: tuple[np.ndarray, np.ndarray] | None = None
        self._last_frame_t: float | None = None
        self._t_max = 0.0  # the latest time logged [s]
        self._robot_links_: set[str] = set()  # links whose visuals are logged
        self._series_named_: set[str] = set()  # fact series that got their name
        self._shapes_: dict[str, Any] = {}  # object id -> its shape's archetype class
        self.fallback_meshes_: list[str] = []  # meshes shown as boxes (unsupported type)
        self.saved_path_: Path | None = None

    @property
    def t_end(self) -> float:
        """The latest time logged so far [s] (0 before anything timed)."""
        return self._t_max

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
        self._t_max = max(self._t_max, t)
        return False

    def _log(self, path: str, *archetypes: Any, static: bool = False) -> None:
        self.rec.log(path, *archetypes, static=static)

    def _part(self, name: str) -> str:
        """One entity-path part (slashes, spaces... escaped)."""
        return self._rr.escape_entity_path_part(str(name))

    # --- camera --------------------------------------------------------------
    def log_camera(
        self, intrinsics: Intrinsics, world_from_camera: Any | None, t: float | None = None
    ) -> None:
        """The camera's pose and pinhole at ``world/camera`` (static unless t is given).

        world_from_camera : array, shape (4, 4), maps camera-frame points into the world
            (camera: X right, Y down, Z forward — OpenCV, as tgg_cli.scene.camera_pose);
            None logs the pinhole only (the camera then sits at the world origin)
        """
        rr = self._rr
        static = self._time(t)
        if world_from_camera is not None:
            T = _as_pose(world_from_camera, "world_from_camera")
            self._log(
                "world/camera",
                rr.Transform3D(translation=T[:3, 3], mat3x3=T[:3, :3]),
                static=static,
            )
        self._log(
            "world/camera",
            rr.Pinhole(
                image_from_camera=intrinsics.K,
                resolution=[intrinsics.width, intrinsics.height],
                camera_xyz=rr.ViewCoordinates.RDF,
                image_plane_distance=0.25,
            ),
            static=static,
        )

    def log_frame(
        self, t: float, color_rgb: np.ndarray | None, depth_mm: np.ndarray | None = None
    ) -> bool:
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

                ok, buf = cv2.imencode(
                    ".jpg",
                    np.ascontiguousarray(img[:, :, ::-1]),
                    [cv2.IMWRITE_JPEG_QUALITY, int(self.jpeg_quality)],
                )
                if not ok:
                    raise InputError("could not JPEG-encode a colour frame")
                self._log(
                    "world/camera/image",
                    rr.EncodedImage(contents=buf.tobytes(), media_type="image/jpeg"),
                )
        if depth_mm is not None:
            d = np.asarray(depth_mm)
            if d.ndim != 2 or d.dtype != np.uint16:
                raise InputError(f"depth frame must be HxW uint16 [mm], got {d.shape} {d.dtype}")
            if self.depth_range_ is None:
                self.depth_range_ = playback.depth_range(d)
            self._log(
                "world/camera/depth",
                rr.DepthImage(d, meter=1000.0, colormap="turbo", depth_range=self.depth_range_),
            )
        return True

    def log_cloud_camera(self, intrinsics: Intrinsics, world_from_camera: Any) -> None:
        """The pinhole of the workspace cloud at ``world/cloud`` (static): the camera's
        pose, the subsampled image's intrinsics, no image plane drawn."""
        rr = self._rr
        self._check_open()
        T = _as_pose(world_from_camera, "world_from_camera")
        self._log(
            "world/cloud",
            rr.Transform3D(translation=T[:3, 3], mat3x3=T[:3, :3]),
            rr.Pinhole(
                image_from_camera=intrinsics.K,
                resolution=[intrinsics.width, intrinsics.height],
                camera_xyz=rr.ViewCoordinates.RDF,
                image_plane_distance=0.01,
                line_width=0.0,
            ),
            static=True,
        )

    def log_cloud(self, t: float, depth_mm: np.ndarray) -> None:
        """The workspace's depth at time t (``world/cloud``; 0 outside it), which the 3-D
        view draws as a point cloud (:class:`tgg_cli.viz.playback.WorkspaceCrop`)."""
        rr = self._rr
        self._time(t)
        d = np.asarray(depth_mm)
        if d.ndim != 2 or d.dtype != np.uint16:
            raise InputError(f"depth frame must be HxW uint16 [mm], got {d.shape} {d.dtype}")
        self._log(
            "world/cloud",
            rr.DepthImage(
                d,
                meter=1000.0,
                colormap="turbo",
                depth_range=self.depth_range_,
                point_fill_ratio=0.6,
            ),
        )

    def log_detections(self, t: float, detections: Iterable[Detection]) -> None:
        """Detections of one frame: labelled image boxes and their 3-D boxes (an empty
        list clears the previous frame's)."""
        rr = self._rr
        self._time(t)
        dets = list(detections)
        boxes = np.array([d.box for d in dets], dtype=np.float64).reshape(-1, 4)
        labels = [detection_label(d) for d in dets]
        colours = [detection_colour(d) for d in dets]
        self._log(
            "world/camera/image/detections",
            rr.Boxes2D(
                array=boxes,
                array_format=rr.Box2DFormat.XYXY,
                labels=labels,
                colors=colours,
                show_labels=True,
            ),
        )
        self._log(
            "world/detections",
            rr.Boxes3D(
                centers=np.array([d.centre for d in dets], float).reshape(-1, 3),
                sizes=np.array([d.extent for d in dets], float).reshape(-1, 3),
                colors=[DETECTION_3D_RGBA],
                radii=[0.001],
            ),
        )

    def log_hand(self, t: float, hand: Detection | None) -> None:
        """The person's hand at ``world/hand`` (a sphere at its detection's centre);
        None clears it (no hand in the frame)."""
        rr = self._rr
        self._time(t)
        centres = [hand.centre] if hand is not None else []
        self._log(
            "world/hand",
            rr.Ellipsoids3D(
                centers=np.array(centres, float).reshape(-1, 3),
                half_sizes=np.full((len(centres), 3), 0.04),
                colors=[HAND_RGBA],
                fill_mode="solid",
                labels=["hand"] if centres else [],
                show_labels=True,
            ),
        )

    # --- world ------------------------------------------------------------
    def log_scene(self) -> None:
        """The default tabletop (tgg_cli.scene): table top and bin, static."""
        from tgg_cli import scene

        rr = self._rr
        self._check_open()
        cx, cy = scene.TABLE_CENTRE_XY
        self._log(
            "world/scene/table",
            rr.Boxes3D(
                centers=[[cx, cy, scene.TABLE_TOP_Z - scene.TABLE_THICKNESS / 2]],
                sizes=[[*scene.TABLE_SIZE_XY, scene.TABLE_THICKNESS]],
                colors=[TABLE_RGBA],
                fill_mode="solid",
                labels=["table"],
            ),
            static=True,
        )
        bx, by, bz = scene.BIN_CENTRE
        self._log(
            "world/scene/bin",
            rr.Boxes3D(
                centers=[[bx, by, bz + scene.BIN_SIZE[2] / 2]],
                sizes=[list(scene.BIN_SIZE)],
                colors=[BIN_RGBA],
                labels=["bin"],
            ),
            static=True,
        )

    def _log_shape(self, obj: WorldObject) -> None:
        """An object's shape at the origin of ``world/objects/<id>`` (static): a sphere for
        fruit, an upright cylinder for cups and cans, a box otherwise; labelled with its
        id, its class, colour, size and name as AnyValues (the selection panel)."""
        rr = self._rr
        path = f"world/objects/{self._part(obj.id)}"
        ex = np.asarray(obj.extent, dtype=float)
        colour, label = [object_colour(obj)], [obj.id]
        if obj.cls in ROUND_CLASSES:
            shape = rr.Ellipsoids3D(
                half_sizes=[ex / 2], colors=colour, labels=label, fill_mode="solid"
            )
        elif obj.cls in CYLINDER_CLASSES:
            shape = rr.Cylinders3D(
                lengths=[ex[2]],
                radii=[max(ex[0], ex[1]) / 2],
                colors=colour,
                labels=label,
                fill_mode="solid",
            )
        else:
            shape = rr.Boxes3D(sizes=[ex], colors=colour, labels=label, fill_mode="solid")
        details = {
            k: v
            for k, v in (
                ("class", obj.cls),
                ("colour", obj.colour),
                ("size", obj.size),
                ("name", obj.name),
                ("on", obj.on),
                ("description", object_label(obj)),
            )
            if v
        }
        self._log(path, shape, rr.AnyValues(**details), static=True)
        self._shapes_[obj.id] = type(shape)

    def log_world(self, objects: Iterable[WorldObject], t: float | None = None) -> None:
        """The objects at ``world/objects/<id>``: each one's shape (once, static) and its
        pose (a Transform3D to ``obj.position``; static unless t is given)."""
        rr = self._rr
        static = self._time(t)
        for obj in objects:
            if obj.id not in self._shapes_:
                self._log_shape(obj)
            self._log(
                f"world/objects/{self._part(obj.id)}",
                rr.Transform3D(translation=obj.position),
                static=static,
            )

    def log_object_poses(self, objects: Sequence[WorldObject], poses: playback.ObjectPoses) -> None:
        """Each object's followed pose at every frame (one Transform3D column per object;
        a carried object at the hand, ``poses.shown``), its shape drawn faded while it is
        unseen (``poses.seen`` false)."""
        rr = self._rr
        self._check_open()
        by_id = {o.id: o for o in objects}
        if not len(poses.times):
            return
        times = rr.TimeColumn("time", duration=np.asarray(poses.times, dtype=np.float64))
        for i, oid in enumerate(poses.ids):
            obj = by_id.get(oid)
            if obj is None:
                continue
            if oid not in self._shapes_:
                self._log_shape(obj)
            path = f"world/objects/{self._part(oid)}"
            self.rec.send_columns(
                path,
                indexes=[times],
                columns=rr.Transform3D.columns(
                    translation=np.asarray(poses.shown[:, i], dtype=np.float64)
                ),
            )
            seen = np.asarray(poses.seen[:, i], bool)
            change = np.flatnonzero(np.r_[True, seen[1:] != seen[:-1]])
            if len(change) > 1 or not seen[0]:
                shape = self._shapes_[oid]
                for k in change:
                    self._time(float(poses.times[k]))
                    alpha = 255 if seen[k] else UNSEEN_ALPHA
                    self._log(path, shape.from_fields(colors=[object_colour(obj, alpha)]))

    def log_tracks(
        self,
        tracks: Mapping[str, Sequence[tuple[float, Sequence[float]]]],
        t: float | None = None,
        colours: Mapping[str, Sequence[int]] | None = None,
        lane: str | None = None,
    ) -> None:
        """Tracker tracks, one 3-D line strip per variable at ``world/tracks/<var>``
        (``world/tracks/<lane>/<var>`` with a lane, e.g. the utterance).

        tracks : {var: [(time, (x, y, z)), ...]} in time order, world frame [m]
        t : when the tracks became known (e.g. the utterance's time); None = static.
            Tracks of an earlier time are cleared first (the view shows the latest
            utterance's tracks).
        colours : {var: RGBA}; by default one of ``TRACK_PALETTE`` each
        """
        rr = self._rr
        static = self._time(t)
        if not static:
            self._log("world/tracks", rr.Clear(recursive=True))
        for k, (var, samples) in enumerate(tracks.items()):
            pts = np.array([p for _, p in samples], dtype=np.float64).reshape(-1, 3)
            colour = (colours or {}).get(var, TRACK_PALETTE[k % len(TRACK_PALETTE)])
            where = f"{self._part(lane)}/{self._part(var)}" if lane else self._part(var)
            self._log(
                f"world/tracks/{where}",
                rr.LineStrips3D(
                    [pts], colors=[colour], radii=[0.003], labels=[str(var)], show_labels=False
                ),
                static=static,
            )

    def log_image_track(
        self,
        lane: str,
        var: str,
        window: Sequence[float],
        frames: Sequence[playback.TrackFrame],
        label: str,
        colour: Sequence[int] = TRACK_PALETTE[0],
        highlight: tuple[float, float] | None = None,
    ) -> None:
        """A sentence-tracker track on the camera image, at
        ``world/camera/image/tracks/<lane>/<var>``: at every frame time of its ``window`` the
        box of the detection it follows (nothing while it is unseen), labelled; inside
        ``highlight`` (t0, t1) — the frames the grounding used as evidence — the box is
        drawn thicker.  ``…/id`` carries the label (at the box's top-left corner),
        ``…/trail`` is its path so far.  All are cleared after the window's last frame."""
        rr = self._rr
        self._check_open()
        path = f"world/camera/image/tracks/{self._part(lane)}/{self._part(var)}"
        by_t = {round(f.t, 6): f for f in frames}
        trail: list[tuple[float, float]] = []
        window = sorted(float(t) for t in window)
        for t in window:
            self._time(t)
            f = by_t.get(round(t, 6))
            if f is None:
                self._log(
                    path, rr.Boxes2D(array=np.zeros((0, 4)), array_format=rr.Box2DFormat.XYXY)
                )
                self._log(f"{path}/id", rr.Points2D(np.zeros((0, 2))))
                continue
            on = highlight is not None and highlight[0] - 1e-6 <= t <= highlight[1] + 1e-6
            x0, y0, x1, y1 = f.box
            trail.append(((x0 + x1) / 2, (y0 + y1) / 2))
            self._log(
                path,
                rr.Boxes2D(
                    array=[f.box],
                    array_format=rr.Box2DFormat.XYXY,
                    colors=[colour],
                    radii=[2.5 if on else 1.0],
                    draw_order=20.0,
                ),
            )
            # the label at the box's top-left corner, away from the detection's label
            self._log(
                f"{path}/id",
                rr.Points2D(
                    [(x0, y0)],
                    colors=[colour],
                    radii=[2.0],
                    labels=[label],
                    show_labels=True,
                    draw_order=21.0,
                ),
            )
            self._log(
                f"{path}/trail",
                rr.LineStrips2D([trail], colors=[colour], radii=[0.8], draw_order=19.0),
            )
        if window:
            step = (window[-1] - window[0]) / max(len(window) - 1, 1) or 1.0 / 15
            self._time(window[-1] + step)
            self._log(path, rr.Clear(recursive=True))

    def log_target(
        self,
        t: float,
        targets: Sequence[str],
        objects: Iterable[WorldObject] | Mapping[str, WorldObject],
        action: str | None = None,
    ) -> None:
        """Highlight the chosen target(s) at ``world/target`` (bright boxes a little
        larger than the objects, where they are at t; the first one labelled with the
        action).  Raises InputError for an id not among objects."""
        rr = self._rr
        self._time(t)
        by_id = dict(objects) if isinstance(objects, Mapping) else {o.id: o for o in objects}
        missing = [x for x in targets if x not in by_id]
        if missing:
            raise InputError(f"target(s) {', '.join(missing)} not among the world's objects")
        chosen = [by_id[x] for x in targets]
        word = action or "target"
        self._log(
            "world/target",
            rr.Boxes3D(
                centers=np.array([o.position for o in chosen], float).reshape(-1, 3),
                sizes=np.array([o.extent for o in chosen], float).reshape(-1, 3) * 1.25,
                colors=[TARGET_RGBA] * len(chosen),
                radii=[0.004],
                labels=[f"{word} {', '.join(targets)}"] + [""] * (len(chosen) - 1),
            ),
        )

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
        self._log(
            "grounding/graph",
            rr.GraphNodes(
                g.node_ids,
                labels=g.labels,
                colors=g.colours,
                positions=g.positions,
                radii=g.radii,
                show_labels=True,
            ),
            rr.GraphEdges(g.edges, graph_type="directed"),
        )

    def log_facts(self, t: float, facts: Mapping[str, Mapping[str, float]]) -> None:
        """Fact beliefs as time series: ``facts/<fact>/<obj>`` = P(fact(obj))."""
        rr = self._rr
        self._time(t)
        for fact, per_obj in facts.items():
            for obj, p in per_obj.items():
                path = f"facts/{self._part(fact)}/{self._part(obj)}"
                if path not in self._series_named_:
                    self._series_named_.add(path)
                    self._log(
                        path,
                        rr.SeriesLines(names=f"{fact}({obj})", interpolation_mode="StepAfter"),
                        static=True,
                    )
                self._log(path, rr.Scalars(float(p)))

    def log_beliefs(self, series: playback.BeliefSeries) -> None:
        """K over the whole run: every fact's belief for every object at every sample
        time of ``series`` (one per utterance, then the end), held between samples."""
        for k, t in enumerate(series.times):
            facts: dict[str, dict[str, float]] = {}
            for (fact, obj), values in series.values.items():
                facts.setdefault(fact, {})[obj] = values[k]
            self.log_facts(t, facts)

    def log_result(self, t: float, text: str, level: str = "INFO") -> None:
        """What an utterance was grounded to (or why not), at ``grounding/result``."""
        rr = self._rr
        level = level.upper()
        if level not in TEXT_LEVELS:
            raise InputError(f"level must be one of {sorted(TEXT_LEVELS)}, got {level!r}")
        self._time(t)
        self._log("grounding/result", rr.TextLog(text, level=level))

    def log_evidence(self, lane: str, t0: float, t1: float, state: str) -> None:
        """An interval a grounding rests on, as a lane of the state timeline at
        ``evidence/<lane>``: ``state`` from t0 until t1 (at least one frame long)."""
        rr = self._rr
        t0, t1 = float(t0), float(t1)
        if t1 < t0:
            raise InputError(f"evidence interval ends before it starts: {t0} > {t1}")
        path = f"evidence/{self._part(lane)}"
        self._time(t0)
        self._log(path, rr.StateChange(state=[state]))
        self._time(max(t1, t0 + 1.0 / 15))
        self._log(path, rr.StateChange(state=[""]))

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
                self._log(
                    path,
                    rr.Mesh3D(
                        vertex_positions=m.vertices,
                        triangle_indices=m.triangles,
                        vertex_normals=m.normals,
                        albedo_factor=m.colour or ROBOT_RGBA,
                    ),
                    static=True,
                )
            else:
                self._log_fallback_box(path, str(p))
            self._robot_links_.add(link)

    def _log_fallback_box(self, path: str, mesh: str) -> None:
        self.fallback_meshes_.append(mesh)
        self._log(
            path,
            self._rr.Boxes3D(
                centers=[[0, 0, 0]],
                sizes=[[0.06, 0.06, 0.06]],
                colors=[ROBOT_RGBA],
                fill_mode="solid",
            ),
            static=True,
        )

    def log_plan(
        self,
        t0: float,
        times: Sequence[float],
        q: np.ndarray,
        joint_names: Sequence[str],
        link_poses_fn: PoseFn,
        meshes: Iterable[tuple[str, str | os.PathLike, Any]],
    ) -> int:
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
            raise InputError(
                f"plan: q has shape {q.shape}, expected ({times.size}, {len(joint_names)})"
            )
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
            if not self._robot_links_:  # no meshes given: show each link as axes
                for link in poses:
                    self._log(
                        f"world/robot/{self._part(link)}", rr.TransformAxes3D(0.05), static=True
                    )
                    self._robot_links_.add(link)
            for link, T in poses.items():
                if link not in self._robot_links_:
                    continue
                T = _as_pose(T, f"pose of link {link}")
                self._log(
                    f"world/robot/{self._part(link)}",
                    rr.Transform3D(translation=T[:3, 3], mat3x3=T[:3, :3]),
                )
        return len(steps)

    # --- a whole recording ------------------------------------------------------
    def log_recording(
        self,
        recording: Any,
        detections: Iterable[Any] | None = None,
        start: float | None = None,
        end: float | None = None,
        scene: bool = True,
        poses: playback.ObjectPoses | None = None,
    ) -> int:
        """Everything a recording holds: calibration and camera pose, RGB-D frames
        (``start <= t <= end``, subject to ``max_fps``) with the workspace's point cloud,
        the utterances, the detections of every frame (``detections`` — FrameDetections —
        or else the recording's ``/perception/detections`` cache, if any) with the hand,
        and the world model's objects where they are in each frame (followed through
        the detections; at their initial poses without detections).

        recording : a :class:`tgg_cli.recording.Recording` (streams; frames are not kept)
        scene : also log the default table and bin (:meth:`log_scene`)
        poses : the objects' poses over these frames, when the caller has them already
            (:func:`tgg_cli.viz.playback.object_poses`)
        Sets ``workspace_`` (the 3-D view's default eye looks at it).
        Returns the number of camera frames logged.
        """
        self._check_open()
        K = recording.calibration()
        T = recording.camera_pose()
        if K is not None:
            self.log_camera(K, T)
        if scene:
            self.log_scene()
        world = list(recording.world_model())
        for u in recording.utterances():
            self.log_utterance(u.t, u.speaker, u.text)
        dets = recording.detections() if detections is None else detections
        frames_d = sorted(
            (
                fd
                for fd in dets or []
                if (start is None or fd.t >= start) and (end is None or fd.t <= end)
            ),
            key=lambda fd: fd.t,
        )
        self.workspace_ = playback.workspace_bounds(world, frames_d)
        crop = None
        if K is not None and T is not None and self.workspace_ is not None and self.cloud_step > 0:
            crop = playback.WorkspaceCrop(K, T, self.workspace_, self.cloud_step)
            self.log_cloud_camera(crop.intrinsics_, T)
        n = 0
        for frame in recording.frames(start, end):
            if not self.log_frame(frame.t, frame.color, frame.depth_mm):
                continue
            n += 1
            if crop is not None and frame.depth_mm is not None:
                self.log_cloud(frame.t, crop(frame.depth_mm))
        for fd in frames_d:
            self.log_detections(fd.t, fd.detections)
            self.log_hand(fd.t, playback.hand_of(fd.detections))
        if frames_d and world:
            self.log_object_poses(
                world, poses if poses is not None else playback.object_poses(world, frames_d)
            )
        else:
            self.log_world(world)
        return n

    # --- output ------------------------------------------------------------
    def save(self, path: str | os.PathLike) -> Path:
        """Write the recording (with the default blueprint) to ``path`` atomically
        (:func:`tgg_cli.atomic.atomic_path`); the log is closed afterwards.  Returns the
        path."""
        self._check_open()
        path = Path(path)
        blueprint = None
        if self.blueprint:
            from tgg_cli.viz.blueprint import default_blueprint

            blueprint = default_blueprint(self.workspace_, self.t_end)
        try:
            with atomic_path(path) as tmp:
                self.rec.save(tmp, default_blueprint=blueprint)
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
            e = out.setdefault(
                chunk.entity_path.lstrip("/"),
                {
                    "static": False,
                    "temporal": False,
                    "timelines": set(),
                    "columns": set(),
                    "rows": 0,
                },
            )
            e["static"] |= bool(chunk.is_static)
            e["temporal"] |= not chunk.is_static
            e["timelines"] |= set(chunk.timeline_names)
            e["columns"] |= {c for c in chunk.to_record_batch().schema.names if ":" in c}
            e["rows"] += int(chunk.num_rows)
    except (OSError, ValueError, RuntimeError) as e:
        raise InputError(f"cannot read Rerun file {path}: {e}") from e
    return out


def rrd_column(path: str | os.PathLike, entity: str, column: str) -> list[tuple[float | None, Any]]:
    """Every row of one component column of one entity, read back with rerun's own
    reader: ``[(time [s] or None for static, value)]``, static rows first, then by time.

    entity : path without the leading slash, e.g. ``"world/camera/image/detections"``
    column : ``"Archetype:field"``, e.g. ``"Boxes2D:half_sizes"``
    Raises InputError for a file rerun cannot read.
    """
    import pyarrow as pa
    from rerun.chunk import RrdReader

    rows: list[tuple[float | None, Any]] = []
    try:
        for chunk in RrdReader(str(path)).stream():
            if chunk.entity_path.lstrip("/") != entity:
                continue
            rb = chunk.to_record_batch()
            if column not in rb.schema.names:
                continue
            if "time" in rb.schema.names:  # durations in ns
                times: list[float | None] = [
                    None if v is None else v / 1e9
                    for v in rb.column("time").cast(pa.int64()).to_pylist()
                ]
            else:
                times = [None] * rb.num_rows
            rows += list(zip(times, rb.column(column).to_pylist(), strict=True))
    except (OSError, ValueError, RuntimeError) as e:
        raise InputError(f"cannot read Rerun file {path}: {e}") from e
    rows.sort(key=lambda r: (r[0] is not None, r[0] or 0.0))
    return rows
