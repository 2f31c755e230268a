"""One frame's window search: foreground mask, candidate windows and their features.

The detector and its training share this, so that the SVMs are trained on exactly
the windows they will be asked to score.

Two modes:

* ``"rgbd"`` — the foreground is every pixel standing ``min_height``..``max_height``
  above the table plane (RANSAC fit, cached per camera; pixels with no depth
  reading are ignored);
* ``"rgb"`` — no usable depth: the foreground is the *colour-salient* pixels
  (saturated, and of a colour rare in the image, unlike the table that fills it),
  and the features drop their depth cues.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.perception.features import FrameFeatures, pixel_bins
from tgg_cli.perception.geometry import scaled_intrinsics
from tgg_cli.perception.plane import PlaneCache, TablePlane, scene_plane
from tgg_cli.perception.windows import WindowProposer, colour_classes
from tgg_cli.scene import Intrinsics

MODES = frozenset({"rgbd", "rgb"})


@dataclass
class FrameSearch:
    """What the window search found in one frame (inputs to scoring and localisation).

    The per-pixel arrays cover only the *crop* — the foreground's bounding box plus a
    margin — whose top-left pixel is ``origin`` in the image; ``intrinsics`` are the
    crop's (principal point shifted), so crop pixels back-project exactly.
    """

    mode: str  # "rgbd" or "rgb"
    boxes: np.ndarray  # (n, 4) int64 candidate windows, image coordinates
    X: np.ndarray  # (n, d) raw features
    origin: tuple[int, int]  # (x, y) of the crop in the image
    fg: np.ndarray  # (h, w) bool foreground, crop
    z_m: np.ndarray | None  # (h, w) float32 depth [m], 0 = no reading, crop
    height: np.ndarray | None  # (h, w) float32 height above the table [m] (valid
    # where fg), crop
    plane: TablePlane | None
    intrinsics: Intrinsics  # of the crop
    features: FrameFeatures | None = None  # integral images (crop), to featurise other windows
    note: str | None = None  # why the frame fell back (for a warning), else None
    scale: int = 1  # image pixels per search pixel (large images shrink)

    def crop_boxes(self, boxes: np.ndarray) -> np.ndarray:
        """Image boxes (n, 4) -> crop coordinates (at the search resolution)."""
        ox, oy = self.origin
        b = np.asarray(boxes, np.int64)
        if self.scale > 1:
            b = b // self.scale
        return b - np.array([ox, oy, ox, oy])


def check_images(
    color_rgb: np.ndarray, depth_mm: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray | None]:
    """Validate shapes and types; resize depth to the colour image if they differ."""
    color = np.asarray(color_rgb)
    if color.ndim == 2:
        color = np.repeat(color[..., None], 3, axis=2)
    if color.ndim != 3 or color.shape[2] not in (3, 4) or min(color.shape[:2]) < 1:
        raise InputError(f"colour image must be HxWx3 RGB, got shape {color.shape}")
    if color.shape[2] == 4:
        color = color[..., :3]
    if color.dtype != np.uint8:
        if np.issubdtype(color.dtype, np.floating) and np.nanmax(color) <= 1.0:
            color = color * 255.0
        color = np.clip(np.nan_to_num(color), 0, 255).astype(np.uint8)
    color = np.ascontiguousarray(color)
    if depth_mm is None:
        return color, None
    depth = np.asarray(depth_mm)
    if depth.ndim == 3 and depth.shape[2] == 1:
        depth = depth[..., 0]
    if depth.ndim != 2:
        raise InputError(f"depth image must be HxW, got shape {depth.shape}")
    if depth.dtype != np.uint16:
        depth = np.clip(np.nan_to_num(depth.astype(np.float64)), 0, 65535).astype(np.uint16)
    if depth.shape != color.shape[:2]:
        depth = cv2.resize(depth, (color.shape[1], color.shape[0]), interpolation=cv2.INTER_NEAREST)
    return color, depth


class WindowSearch:
    """Foreground + proposals + features for one frame.

    Parameters
    ----------
    min_height, max_height : a pixel is foreground when it stands this high above
        the table [m].
    min_valid_depth : below this fraction of pixels with a depth reading the frame
        is searched in ``"rgb"`` mode.
    max_width : wider images are searched shrunk by an integer factor to at most this
        width (0: never); boxes come back in the image's pixels.
    proposer : the :class:`WindowProposer`.
    planes : the :class:`PlaneCache` (one fit per fixed camera).
    """

    def __init__(
        self,
        min_height: float = 0.012,
        max_height: float = 0.6,
        min_valid_depth: float = 0.05,
        max_width: int = 320,
        proposer: WindowProposer | None = None,
        planes: PlaneCache | None = None,
    ):
        self.min_height = min_height
        self.max_height = max_height
        self.min_valid_depth = min_valid_depth
        self.max_width = max_width
        self.proposer = proposer or WindowProposer()
        self.planes = planes or PlaneCache()

    def run(
        self,
        color_rgb: np.ndarray,
        depth_mm: np.ndarray | None,
        intrinsics: Intrinsics,
        world_from_camera: np.ndarray | None,
        mode: str | None = None,
    ) -> FrameSearch:
        """Search one frame.  ``mode`` forces "rgb" or "rgbd" (default: by the data)."""
        if mode is not None and mode not in MODES:
            raise InputError(f"mode must be one of {sorted(MODES)}, got {mode!r}")
        color, depth = check_images(color_rgb, depth_mm)
        H0, W0 = color.shape[:2]
        K0 = scaled_intrinsics(intrinsics, W0, H0)
        # the search runs at most max_width pixels wide: features are metric or relative,
        # so the model applies at any resolution; boxes are scaled back at the end
        scale = max(1, -(-W0 // self.max_width)) if self.max_width else 1
        if scale > 1 and min(H0, W0) >= 2 * scale:
            W, H = W0 // scale, H0 // scale
            color = cv2.resize(color, (W, H), interpolation=cv2.INTER_AREA)
            if depth is not None:
                depth = np.ascontiguousarray(depth[: H * scale : scale, : W * scale : scale])
            K = Intrinsics(
                K0.fx / scale,
                K0.fy / scale,
                (K0.cx + 0.5) / scale - 0.5,
                (K0.cy + 0.5) / scale - 0.5,
                W,
                H,
            )
        else:
            scale, H, W, K = 1, H0, W0, K0
        note = None
        plane = None
        if mode != "rgb":
            if depth is None:
                note = "no depth: image-only windows"
            elif np.count_nonzero(depth) < self.min_valid_depth * depth.size:
                note = "too few depth readings: image-only windows"
            else:
                plane = self.planes.get(depth, K, world_from_camera)
                if plane is None and world_from_camera is not None:
                    plane = scene_plane(world_from_camera)
                    note = "no table plane in the depth: using the default table height"
                elif plane is None:
                    note = "no table plane in the depth and no camera pose: image-only windows"
        hsv_full = None
        if plane is not None and depth is not None:
            near, far = plane.depth_band_mm(K, (H, W), self.min_height, self.max_height)
            lo, hi = _inclusive_band(near, far)
            fg_full = _open(cv2.inRange(depth, lo, hi))  # near < depth < far
            used = "rgbd"
        else:
            hsv_full = cv2.cvtColor(color, cv2.COLOR_RGB2HSV)
            fg_full = _open(salient_mask(hsv_full))
            used = "rgb"
        x, y, w, h = cv2.boundingRect(fg_full.view(np.uint8))
        if w == 0 or h == 0:
            x, y, w, h = 0, 0, min(W, 2), min(H, 2)
        mx, my = int(0.15 * w) + 6, int(0.15 * h) + 6
        x0, y0, x1, y1 = max(0, x - mx), max(0, y - my), min(W, x + w + mx), min(H, y + h + my)
        fg = fg_full[y0:y1, x0:x1]
        hsv = (
            hsv_full[y0:y1, x0:x1]
            if hsv_full is not None
            else cv2.cvtColor(np.ascontiguousarray(color[y0:y1, x0:x1]), cv2.COLOR_RGB2HSV)
        )
        Kc = Intrinsics(K.fx, K.fy, K.cx - x0, K.cy - y0, x1 - x0, y1 - y0)
        z_m = height = None
        if used == "rgbd":
            # 0 = no reading (no NaNs: they would poison the integral images); every
            # foreground pixel has a reading, and only foreground pixels are used
            z_m = depth[y0:y1, x0:x1].astype(np.float32)
            z_m *= np.float32(0.001)  # in place: no second temporary
            height = z_m * plane.ray_dot_normal(K, (H, W))[y0:y1, x0:x1]
            height += np.float32(plane.offset)
        bins = pixel_bins(hsv)
        feats = FrameFeatures.build(hsv, fg, z_m, height, Kc, image_shape=(H, W), bins=bins)
        boxes = self.proposer.propose(
            fg,
            None,
            z_m,
            image_shape=(H, W),
            focal=K.fx,
            height=height,
            classes=colour_classes(bins=bins),
            fg_integral=feats.integs[0],
        )
        X = feats.features(boxes)
        boxes = (boxes + np.array([x0, y0, x0, y0], np.int64)) * scale
        boxes[:, [0, 2]] = np.minimum(boxes[:, [0, 2]], W0)
        boxes[:, [1, 3]] = np.minimum(boxes[:, [1, 3]], H0)
        return FrameSearch(used, boxes, X, (x0, y0), fg, z_m, height, plane, Kc, feats, note, scale)


_KERNEL3 = np.ones((3, 3), np.uint8)
_INCLUSIVE: dict[tuple[int, int], tuple[np.ndarray, np.ndarray]] = {}


def _inclusive_band(near: np.ndarray, far: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(near + 1, far - 1)`` (uint16, clipped) for ``cv2.inRange``'s inclusive bounds;
    cached for the (cached, read-only) band arrays."""
    key = (id(near), id(far))
    band = _INCLUSIVE.get(key)
    if band is None or band[2] is not near or band[3] is not far:
        lo = np.clip(near.astype(np.int32) + 1, 0, 65535).astype(np.uint16)
        hi = np.clip(far.astype(np.int32) - 1, 0, 65535).astype(np.uint16)
        if len(_INCLUSIVE) > 8:
            _INCLUSIVE.clear()
        band = _INCLUSIVE[key] = (lo, hi, near, far)
    return band[0], band[1]


def _open(mask: np.ndarray) -> np.ndarray:
    """Remove isolated speckle (3x3 opening).  mask: bool, or uint8 (0 / non-zero)."""
    m = mask.view(np.uint8) if mask.dtype == bool else mask.astype(np.uint8, copy=False)
    out = cv2.morphologyEx(m, cv2.MORPH_OPEN, _KERNEL3)
    return cv2.min(out, 1).view(bool)


def salient_mask(hsv: np.ndarray, rare: float = 0.04) -> np.ndarray:
    """Colour-salient pixels: saturated and of a colour that covers < ``rare`` of the image.

    hsv : array, shape (H, W, 3), uint8.  Returns mask : array, shape (H, W), bool.
    """
    h, s, v = hsv[..., 0], hsv[..., 1], hsv[..., 2]
    q = (np.minimum(h, 179) // 15).astype(np.int32) * 16 + (s // 64) * 4 + (v // 64)
    freq = np.bincount(q.ravel(), minlength=12 * 16) / q.size
    return (freq[q] < rare) & (s >= 60) & (v >= 40)
