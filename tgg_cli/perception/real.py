"""The real-camera detector: geometry first (table, standing points, clusters), then what
each cluster is (shape -> class, pixels -> colour name) and where it is.

One frame:

1. the table (:class:`~tgg_cli.perception.table.TableFinder`), fitted on the first
   frame of a fixed camera and kept while at least ``refit_share`` of the share of
   depth pixels that lay on it at fit time still do (the camera has not moved);
2. the standing points and the person's hand (:mod:`~tgg_cli.perception.hands`);
3. the objects, the hand's pixels left out (:mod:`~tgg_cli.perception.segment`);
4. per object: its image box, P(class) from its shape (:mod:`~tgg_cli.perception.shape`),
   P(colour) from its white-balanced pixels (:mod:`~tgg_cli.perception.colour`),
   P(size) from its size, and its 3-D box in the world frame: from the table up to
   its top, over its feet on the table; the hidden back half of a round object is
   filled in from the circle its sides fit.

The corpus detector (:class:`~tgg_cli.perception.detector.Detector`) stays the one for
rendered recordings; :func:`detector_for` says which one a recording gets.
"""

from __future__ import annotations

import logging

import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.perception.colour import colour_distribution, lab_of, white_balance
from tgg_cli.perception.geometry import (
    check_pose,
    depth_to_metres,
    pixel_rays,
    scaled_intrinsics,
    transform,
)
from tgg_cli.perception.hands import HandFinder
from tgg_cli.perception.search import check_images
from tgg_cli.perception.segment import ObjectSegmenter, Segmentation
from tgg_cli.perception.shape import class_scores, measure, surface_normals
from tgg_cli.perception.table import Table, TableFinder
from tgg_cli.perception.table import world_from_camera as derived_pose
from tgg_cli.recording.types import CLASS_NAMES, COLOUR_NAMES, SIZES, Detection
from tgg_cli.scene import Intrinsics

log = logging.getLogger("tgg.perception")

LARGE = 0.12  # an object whose height or length passes this is "large" [m]


class RealDetector:
    """Detects objects and the hand in real RGB-D frames (module doc).

    Parameters
    ----------
    finder, segmenter, hands : the stages (defaults: their default parameters).
    refit_share : keep a fixed camera's table while this share of the on-table pixels
        of fit time are still on it.
    """

    kind = "real-camera"

    def __init__(
        self,
        finder: TableFinder | None = None,
        segmenter: ObjectSegmenter | None = None,
        hands: HandFinder | None = None,
        refit_share: float = 0.6,
    ):
        self.finder = finder or TableFinder()
        self.segmenter = segmenter or ObjectSegmenter()
        self.hands = hands or HandFinder()
        self.refit_share = refit_share
        self.last_note_: str | None = None
        self.last_table_: Table | None = None
        self._fixed: tuple[tuple, Table, float] | None = None  # (camera key, table, share)
        self._moved = False  # a pose derived from the table has seen the table move

    @property
    def last_plane_(self):
        """The table plane of the last frame (camera frame), or None."""
        return None if self.last_table_ is None else self.last_table_.plane

    def table(
        self,
        depth_mm: np.ndarray,
        intrinsics: Intrinsics,
        world_from_camera: np.ndarray | None,
        pose_known: bool,
    ) -> tuple[Table | None, bool]:
        """The table of a frame (refitted only when the camera moved; module doc), and
        whether it moved since the fit."""
        key = (
            intrinsics,
            depth_mm.shape,
            None if world_from_camera is None else tuple(np.round(world_from_camera, 3).ravel()),
        )
        moved = False
        if self._fixed is not None and self._fixed[0] == key:
            share = _on_plane_share(self._fixed[1], depth_mm, intrinsics, self.finder)
            if np.isnan(share) or share >= self.refit_share * self._fixed[2]:
                return self._fixed[1], False
            moved = True
        table = self.finder.find(depth_mm, intrinsics, world_from_camera if pose_known else None)
        if table is not None:
            self._fixed = (key, table, _on_plane_share(table, depth_mm, intrinsics, self.finder))
        return table, moved

    def detect(
        self,
        color_rgb: np.ndarray,
        depth_mm: np.ndarray | None,
        intrinsics: Intrinsics,
        world_from_camera: np.ndarray | None,
        pose_known: bool = False,
    ) -> list[Detection]:
        """Detect objects and the hand in one frame.

        color_rgb : array, shape (H, W, 3), uint8 RGB; depth_mm : array, shape (H, W),
        uint16 millimetres (0 = no reading), registered to the colour image.
        world_from_camera : 4x4 camera -> world; None: the frame derived from the table
            (:func:`~tgg_cli.perception.table.world_from_camera`).
        pose_known : the pose is a measured one (the table must then be horizontal in
            the world), not one derived from the table.
        Returns detections, objects first; ``last_note_`` says why a frame has none
        (no depth, no table), else None.
        """
        if not isinstance(intrinsics, Intrinsics):
            raise InputError("intrinsics must be a tgg_cli.scene.Intrinsics")
        T = check_pose(world_from_camera)
        color, depth = check_images(color_rgb, depth_mm)
        self.last_note_ = None
        self.last_table_ = None
        if depth is None or not depth.any():
            self.last_note_ = "no depth: the real-camera detector needs depth"
            return []
        K = scaled_intrinsics(intrinsics, color.shape[1], color.shape[0])
        table, moved = self.table(depth, K, T, pose_known)
        # a fixed pose derived from the table (not measured) no longer fits a moved camera
        self._moved |= moved and not pose_known and T is not None
        if table is None:
            self.last_note_ = "no table plane in the depth: no objects"
            return []
        self.last_table_ = table
        if self._moved:
            self.last_note_ = (
                "the camera moved: the world frame derived from the first "
                "frame's table does not hold for the later frames (a moving "
                "camera needs its poses in /tf)"
            )
        if T is None:
            T = derived_pose(table)
        prep = self.segmenter.prepare(color, depth, K, table)
        gains = white_balance(prep.rgb[::2, ::2])
        lab = lab_of(prep.rgb, gains)
        hands = self.hands.find(prep.points, prep.height, lab, table, prep.intrinsics.fx, prep.feet)
        exclude = None
        for h in hands:
            exclude = h.mask if exclude is None else exclude | h.mask
        seg = self.segmenter.objects(prep, table, exclude)
        normals = surface_normals(seg.points)
        out = []
        for sl, mask in seg.crops():
            out.append(self._object(sl, mask, seg, normals, lab, table, T, depth.shape))
        for h in hands:
            out.append(self._hand(h.mask, h.score, seg, table, T, depth.shape))
        return out

    def _object(
        self,
        sl: tuple[slice, slice],
        mask: np.ndarray,
        seg: Segmentation,
        normals: np.ndarray,
        lab: np.ndarray,
        table: Table,
        T: np.ndarray,
        shape: tuple[int, int],
    ) -> Detection:
        """One object's detection; ``mask`` its pixels inside the work-image slices ``sl``."""
        pts = seg.points[sl]
        s = measure(mask, pts, seg.height[sl], normals[sl], table)
        cls = class_scores(s)
        cls_dist = {c: float(cls.get(c, 0.0)) for c in CLASS_NAMES}
        colour = colour_distribution(lab[sl][mask])
        p_large = 1.0 / (1.0 + np.exp(-(max(s.height, s.length) - LARGE) / 0.02))
        centre, extent = _world_box(pts[mask], table, T, s)
        score = float(1.0 / (1.0 + np.exp(-(s.height - 0.02) / 0.005)))
        return Detection(
            box=seg.image_box(mask, shape, (sl[0].start, sl[1].start)),
            cls=cls_dist,
            colour={c: float(colour[c]) for c in COLOUR_NAMES},
            size=dict(zip(SIZES, (1.0 - p_large, p_large), strict=True)),
            centre=centre,
            extent=extent,
            score=score,
        )

    def _hand(
        self,
        mask: np.ndarray,
        score: float,
        seg: Segmentation,
        table: Table,
        T: np.ndarray,
        shape: tuple[int, int],
    ) -> Detection:
        cls = dict.fromkeys(CLASS_NAMES, 0.0)
        cls["hand"] = 1.0
        pts = seg.points[mask]
        pts = pts[np.isfinite(pts).all(axis=1)]
        W = transform(T, pts.astype(np.float64)) if len(pts) else np.zeros((1, 3))
        lo, hi = np.percentile(W, 2, axis=0), np.percentile(W, 98, axis=0)
        return Detection(
            box=seg.image_box(mask, shape),
            cls=cls,
            colour={c: 1.0 / len(COLOUR_NAMES) for c in COLOUR_NAMES},
            size={"small": 1.0, "large": 0.0},
            centre=tuple(((lo + hi) / 2).tolist()),
            extent=tuple((hi - lo).tolist()),
            score=score,
        )


def _world_box(
    pts: np.ndarray, table: Table, T: np.ndarray, s
) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """Centre and extent (world x, y, z) of an object from its camera-frame points
    (n, 3): from the table to its top, over its feet; a round object's depth along the
    view is at least its fitted diameter."""
    pts = pts[np.isfinite(pts).all(axis=1)].astype(np.float64)
    n = np.asarray(table.plane.normal, float)
    feet_cam = pts - np.outer(pts @ n + table.plane.offset, n)
    feet = transform(T, feet_cam)
    cam = T[:3, 3]
    fwd = feet[:, :2].mean(axis=0) - cam[:2]
    norm = float(np.hypot(*fwd))
    fwd = fwd / norm if norm > 1e-6 else np.array([1.0, 0.0])
    lat = np.array([-fwd[1], fwd[0]])
    f = feet[:, :2] @ fwd
    g = feet[:, :2] @ lat
    f0, f1 = np.percentile(f, [2, 98])
    g0, g1 = np.percentile(g, [2, 98])
    depth = f1 - f0
    if np.isfinite(s.circle_radius) and s.circle_residual < 0.3 and s.boxness < 0.3:
        depth = max(depth, min(2 * s.circle_radius, 2 * (g1 - g0)))
    fc, gc = f0 + depth / 2, (g0 + g1) / 2
    xy = fc * fwd + gc * lat
    table_z = float(np.median(feet[:, 2]))
    cz = table_z + s.height / 2
    # extent along world x and y of the (depth x width) rectangle along the view axes
    ex = abs(fwd[0]) * depth + abs(lat[0]) * (g1 - g0)
    ey = abs(fwd[1]) * depth + abs(lat[1]) * (g1 - g0)
    return (float(xy[0]), float(xy[1]), float(cz)), (float(ex), float(ey), float(s.height))


def _on_plane_share(
    table: Table, depth_mm: np.ndarray, intrinsics: Intrinsics, finder: TableFinder
) -> float:
    """Share of sampled depth readings on the table's plane (NaN when there are few)."""
    z = depth_to_metres(depth_mm[::8, ::8])
    ok = np.isfinite(z)
    if ok.sum() < 10:
        return float("nan")
    rays = pixel_rays(intrinsics, depth_mm.shape)[::8, ::8]
    h = rays[ok] @ np.asarray(table.plane.normal, np.float32) * z[ok] + table.plane.offset
    return float(np.mean(np.abs(h) < finder.band(z[ok])))
