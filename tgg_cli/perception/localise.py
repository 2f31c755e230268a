"""Back-projection of a detection window to a 3-D centre and extent in the world frame.

The depth camera sees an object's near surface only.  The window's foreground
pixels that belong to the object (the main depth cluster inside the window) are
back-projected into the world; robust ranges of those points along the camera's
horizontal viewing direction (*forward*), across it (*lateral*) and up give the
visible box.  The hidden half is restored:

* up — an object whose lowest visible point is near the table stands on it, so its
  bounding box runs from the table to its top: ``centre z = (top + table) / 2``;
* forward/lateral — a per-class linear correction learned from the training
  frames, ``true - visible = k_class * lateral width`` for the centre and
  ``true = s_class * visible`` for the extent (:class:`CentreModel`).

Without depth the window's bottom-centre ray is intersected with the table plane
(the default table height when nothing else is known), and the extent comes from
the window's size at that distance.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tgg_cli.perception.geometry import transform
from tgg_cli.perception.plane import TablePlane, scene_plane
from tgg_cli.perception.stacking import FULL, Layer
from tgg_cli.recording.types import DETECTOR_CLASSES
from tgg_cli.scene import Intrinsics

ON_TABLE_TOLERANCE = 0.035  # lowest visible point this close to the table: stands on it [m]


@dataclass
class VisibleBox:
    """Robust extent of an object's visible points, in the view-aligned world frame."""

    lo: np.ndarray  # (3,) forward, lateral, up minima [m]
    hi: np.ndarray  # (3,) maxima [m]
    forward: np.ndarray  # (3,) world unit vector (horizontal viewing direction)
    lateral: np.ndarray  # (3,) world unit vector (up x forward: to the camera's left)
    table_z: float  # world height of what the object stands on (the table, or
    # the top face of the object under it) [m]
    n_points: int


@dataclass
class CentreModel:
    """Per-class correction from the visible box to the full bounding box.

    centre_k_ : dict class -> (3,) centre offsets per metre of lateral width
        (forward, lateral, up; up unused — the table rule sets it).
    extent_s_ : dict class -> (3,) multiplicative extent factors (forward, lateral, up).
    """

    centre_k_: dict[str, list[float]] = field(
        default_factory=lambda: {c: [0.0, 0.0, 0.0] for c in DETECTOR_CLASSES}
    )
    extent_s_: dict[str, list[float]] = field(
        default_factory=lambda: {c: [1.0, 1.0, 1.0] for c in DETECTOR_CLASSES}
    )

    def to_json(self) -> dict:
        return {"centre_k": self.centre_k_, "extent_s": self.extent_s_}

    @classmethod
    def from_json(cls, d: dict) -> CentreModel:
        m = cls()
        m.centre_k_.update({k: [float(x) for x in v] for k, v in d.get("centre_k", {}).items()})
        m.extent_s_.update({k: [float(x) for x in v] for k, v in d.get("extent_s", {}).items()})
        return m

    def fit(
        self,
        boxes: list[VisibleBox],
        classes: list[str],
        centres: np.ndarray,
        extents: np.ndarray,
        min_examples: int = 10,
    ) -> CentreModel:
        """Least-squares fit per class.

        centres, extents : arrays, shape (n, 3), world frame, ground truth.
        """
        by_cls: dict[str, list[int]] = {}
        for i, c in enumerate(classes):
            by_cls.setdefault(c, []).append(i)
        for c, idx in by_cls.items():
            if len(idx) < min_examples:
                continue
            res, wid, ext_v, ext_t = [], [], [], []
            for i in idx:
                vb = boxes[i]
                basis = np.stack([vb.forward, vb.lateral, [0.0, 0.0, 1.0]])
                mid = (vb.lo + vb.hi) / 2
                true_c = basis @ centres[i]
                res.append(true_c - mid)
                wid.append(vb.hi[1] - vb.lo[1])
                ext_v.append(vb.hi - vb.lo)
                true_e = np.abs(basis[:2, :2]) @ extents[i][:2]  # rotate footprint extent
                ext_t.append([true_e[0], true_e[1], extents[i][2]])
            res, wid = np.asarray(res), np.maximum(np.asarray(wid), 1e-3)
            ext_v, ext_t = np.maximum(np.asarray(ext_v), 1e-3), np.asarray(ext_t)
            # k = argmin sum (res - k w)^2 per axis; s = argmin sum (t - s v)^2 per axis
            k = (res * wid[:, None]).sum(0) / (wid**2).sum()
            s = (ext_t * ext_v).sum(0) / (ext_v**2).sum(0)
            self.centre_k_[c] = [float(k[0]), float(k[1]), 0.0]
            self.extent_s_[c] = [float(s[0]), float(s[1]), float(s[2])]
        return self

    def apply(self, vb: VisibleBox, cls: str) -> tuple[np.ndarray, np.ndarray]:
        """Centre and extent (world x, y, z) [m] for a visible box of class ``cls``."""
        # plain floats: these are 3-vectors, numpy's per-call cost would dominate
        k0, k1, _ = self.centre_k_.get(cls, (0.0, 0.0, 0.0))
        s0, s1, s2 = self.extent_s_.get(cls, (1.0, 1.0, 1.0))
        lo0, lo1, lo2 = vb.lo.tolist()
        hi0, hi1, hi2 = vb.hi.tolist()
        on_support = lo2 - vb.table_z < ON_TABLE_TOLERANCE
        if on_support:
            lo2 = vb.table_z
        width = max(hi1 - lo1, 1e-3)
        c0 = (lo0 + hi0) / 2 + k0 * width
        c1 = (lo1 + hi1) / 2 + k1 * width
        c2 = (lo2 + hi2) / 2 + 0.0
        e0, e1 = (hi0 - lo0) * s0, (hi1 - lo1) * s1
        e2 = (hi2 - lo2) * (1.0 if lo2 == vb.table_z else s2)
        f0, f1, f2 = vb.forward.tolist()
        l0, l1, l2 = vb.lateral.tolist()
        centre = np.array(
            [c0 * f0 + c1 * l0 + 0.0, c0 * f1 + c1 * l1 + 0.0, c0 * f2 + c1 * l2 + c2]
        )
        # extent along world axes of the view-aligned box
        fx, fy = abs(f0), abs(f1)
        return centre, np.array([e0 * fx + e1 * fy, e0 * fy + e1 * fx, e2])


def view_axes(world_from_camera: np.ndarray, point: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Horizontal forward (camera -> point) and lateral (left) unit vectors in the world."""
    fx = float(point[0]) - float(world_from_camera[0, 3])
    fy = float(point[1]) - float(world_from_camera[1, 3])
    n = (fx * fx + fy * fy) ** 0.5
    if n < 1e-6:
        fx, fy, n = 1.0, 0.0, 1.0
    fx, fy = fx / n, fy / n
    return np.array([fx, fy, 0.0]), np.array([-fy, fx, 0.0])  # lateral = up x forward


def table_height(plane: TablePlane, world_from_camera: np.ndarray) -> float:
    """World z of the table plane (its point nearest the camera)."""
    p0 = -np.asarray(plane.normal) * plane.offset
    return float(transform(world_from_camera, p0[None])[0, 2])


def visible_box(
    box: np.ndarray,
    fg: np.ndarray,
    z_m: np.ndarray,
    plane: TablePlane,
    intrinsics: Intrinsics,
    world_from_camera: np.ndarray,
    cluster: float = 0.05,
    table_z: float | None = None,
    height: np.ndarray | None = None,
    layer: Layer | None = None,
) -> VisibleBox | None:
    """The visible box of the object in a window (None when it has no depth pixels).

    box : (4,) x0, y0, x1, y1; fg, z_m : arrays, shape (H, W) (z_m in metres, 0 = none).
    table_z : the table's world height, when already known (one per frame).
    height, layer : the height above the table [m], shape (H, W), and the
        :class:`~tgg_cli.perception.stacking.Layer` of heights that belong to this
        object (the window also holds an object standing on it, or the one it stands
        on); the object then stands on ``layer.base`` instead of the table.

    One window of :func:`visible_boxes`.
    """
    return visible_boxes(
        np.asarray(box)[None],
        fg,
        z_m,
        plane,
        intrinsics,
        world_from_camera,
        cluster,
        table_z,
        height,
        None if layer is None else [layer],
    )[0]


def visible_boxes(
    boxes: np.ndarray,
    fg: np.ndarray,
    z_m: np.ndarray,
    plane: TablePlane,
    intrinsics: Intrinsics,
    world_from_camera: np.ndarray,
    cluster: float = 0.05,
    table_z: float | None = None,
    height: np.ndarray | None = None,
    layers: list[Layer] | None = None,
) -> list[VisibleBox | None]:
    """:func:`visible_box` of every window of a frame, boxes (n, 4) (``layers``: one per
    window, or None).

    Each window's pixels are chosen on their own (foreground with a reading, in its
    layer, in the main depth cluster); the back-projection, the view axes and the
    order statistics then run over the pixels of all windows at once (one array op
    per frame instead of one per window).
    """
    if table_z is None:
        table_z = table_height(plane, world_from_camera)
    out: list[VisibleBox | None] = [None] * len(boxes)
    sel, bases = [], []  # per window with points: (index, us, vs, z), base height
    for k, box in enumerate(np.asarray(boxes, np.int64).reshape(-1, 4).tolist()):
        pts = _window_points(
            box, fg, z_m, height, None if layers is None else layers[k], cluster, intrinsics.fx
        )
        if pts is not None:
            sel.append((k, *pts[:3]))
            bases.append(table_z + pts[3])
    if not sel:
        return out
    # camera points of all windows as rows (x, y, z) of one (3, N) array (reductions and
    # sorts along contiguous rows are several times faster than down (N, 3) columns)
    counts = np.array([len(t[3]) for t in sel])
    starts = np.cumsum(counts) - counts
    us = np.concatenate([t[1] for t in sel])
    vs = np.concatenate([t[2] for t in sel])
    z = np.concatenate([t[3] for t in sel])
    cam = np.empty((3, len(z)))
    np.multiply(us - intrinsics.cx, z, out=cam[0])
    cam[0] /= intrinsics.fx
    np.multiply(vs - intrinsics.cy, z, out=cam[1])
    cam[1] /= intrinsics.fy
    cam[2] = z
    # world points P = R cam + t; view axes per window: forward = the horizontal
    # direction from the camera to the window's mean point, lateral = up x forward
    R, t = world_from_camera[:3, :3], world_from_camera[:3, 3]
    P = R @ cam
    P += t[:, None]
    mean = np.add.reduceat(P, starts, axis=1) / counts
    f = mean[:2] - t[:2, None]
    norm = np.hypot(f[0], f[1])
    flat = norm < 1e-6
    f = np.where(flat, np.array([[1.0], [0.0]]), f / np.where(flat, 1.0, norm))
    fx, fy = np.repeat(f[0], counts), np.repeat(f[1], counts)
    V = np.empty_like(P)  # (forward, lateral, up) of every point
    np.multiply(P[0], fx, out=V[0])
    V[0] += P[1] * fy
    np.multiply(P[1], fx, out=V[1])
    V[1] -= P[0] * fy
    V[2] = P[2]
    # the 2 % and 98 % order statistics of each window's rows (sorting the rows is
    # several times faster than numpy's partition with two kth values)
    for s0, c in zip(starts.tolist(), counts.tolist(), strict=True):
        V[:, s0 : s0 + c].sort(axis=1)
    k_lo = starts + (0.02 * (counts - 1)).astype(np.int64)
    k_hi = starts + np.round(0.98 * (counts - 1)).astype(np.int64)
    lo, hi = V[:, k_lo].T, V[:, k_hi].T
    zero = np.zeros(len(sel))
    fwd = np.stack([f[0], f[1], zero], 1)
    lat = np.stack([-f[1], f[0], zero], 1)
    for j, (k, *_rest) in enumerate(sel):
        out[k] = VisibleBox(lo[j], hi[j], fwd[j], lat[j], bases[j], int(counts[j]))
    return out


def _window_points(
    box: list[int],
    fg: np.ndarray,
    z_m: np.ndarray,
    height: np.ndarray | None,
    layer: Layer | None,
    cluster: float,
    fx: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, float] | None:
    """The pixels of one window that belong to its object: (us, vs, z, base), image
    columns, rows and depths [m] of the foreground pixels with a reading (in ``layer``
    when it holds at least 4 of them; ``base`` is then the layer's support height, else
    0), in the main depth cluster around the median depth of the window's central half.
    None with fewer than 4 pixels."""
    x0, y0, x1, y1 = box
    zc = z_m[y0:y1, x0:x1]
    m = fg[y0:y1, x0:x1] & (zc > 0)
    base = 0.0
    if layer is not None and height is not None and layer != FULL:
        hc = height[y0:y1, x0:x1]
        mm = m & (hc > layer.lo) & (hc <= layer.hi)
        if np.count_nonzero(mm) >= 4:
            m, base = mm, layer.base
    vs, us = np.nonzero(m)
    n = len(vs)
    if n < 4:
        return None
    z = zc[vs, us]
    h, w = y1 - y0, x1 - x0
    c0, c1, r0, r1 = w // 4, w - w // 4, h // 4, h - h // 4
    zr = zc[r0:r1, c0:c1][m[r0:r1, c0:c1]]
    if len(zr) < 4:
        zr = z
    z_ref = float(np.partition(zr, len(zr) // 2)[len(zr) // 2])
    keep = np.abs(z - z_ref) < max(cluster, 0.8 * (w * z_ref / fx))
    n_keep = int(np.count_nonzero(keep))
    if n_keep >= 4 and n_keep < n:
        z, us, vs = z[keep], us[keep], vs[keep]
    return us + x0, vs + y0, z, base


def locate_without_depth(
    box: np.ndarray,
    intrinsics: Intrinsics,
    world_from_camera: np.ndarray,
    plane: TablePlane | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Centre and extent of a window assumed to stand on the table (no depth).

    The bottom-centre pixel's ray meets the table plane at the object's front foot.
    """
    plane = plane or scene_plane(world_from_camera)
    x0, y0, x1, y1 = (float(v) for v in box)
    n = np.asarray(plane.normal)
    ray = np.array(
        [((x0 + x1) / 2 - intrinsics.cx) / intrinsics.fx, (y1 - intrinsics.cy) / intrinsics.fy, 1.0]
    )
    denom = float(n @ ray)
    # n.(t ray) + d = 0  ->  t = -d / (n.ray); only rays that go down onto the table
    t = -plane.offset / denom if denom < -1e-6 else 2.0
    t = float(np.clip(t, 0.2, 5.0))
    foot = transform(world_from_camera, (t * ray)[None])[0]
    width = (x1 - x0) * t / intrinsics.fx
    tall = (y1 - y0) * t / intrinsics.fy
    table_z = table_height(plane, world_from_camera)
    fwd, lat = view_axes(world_from_camera, foot)
    centre = foot + fwd * width / 2
    centre[2] = table_z + tall / 2
    return centre, np.array([width, width, tall])
