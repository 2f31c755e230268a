"""Candidate sub-windows: where to look, driven by what stands above the table.

The paper (§4) localised objects "using a multi-scale sub-window search in image
space with filtering using depth information".  A dense sliding window is far too
slow for 200 frames/s, so the search is driven by the foreground mask (pixels
standing above the table plane):

1. *regions* — 8-connected components of the foreground mask;
2. *segments* — components of the foreground once cut along colour edges (coarse
   hue class changes) and depth discontinuities, so that touching objects of
   different colours or at different depths fall apart;
3. *level regions* — components of the foreground above a few heights, which
   separate an object standing on another of the same colour;
4. windows — the box of every region and every segment, the union of the
   segments of one colour inside a region, and multi-scale sub-windows
   (scales ``scales`` of the region, stride ``stride`` of the window) inside
   regions too large to be one object.

Boxes are ``(x0, y0, x1, y1)`` in pixels with exclusive ``x1, y1``.
"""

from __future__ import annotations

from collections.abc import Callable

import cv2
import numpy as np

# coarse colour classes for cutting segments (OpenCV hue 0..179)
_N_COLOUR_CLASSES = 6


# histogram bin (features.pixel_bins: hue bin * 2 + saturation-high, then 3 grey bins)
# -> coarse colour class.  Hue bins are 10 OpenCV hue units wide, the first centred on
# red.  Skin renders pale (saturation ~60 of 255) with a hue anywhere in 10..25 and
# bright highlights, so pale warm hues and bright greys form one class (2), while
# saturated yellow (the objects) is class 3.
_CLASS_LUT = np.zeros(256, np.uint8)
for _hue in range(18):
    for _high in (0, 1):
        if _hue in (0, 17):
            _c = 1  # red
        elif _hue == 1:
            _c = 2  # orange / skin
        elif _hue in (2, 3):
            _c = 3 if _high else 2  # yellow, or pale warm (skin)
        elif _hue <= 8:
            _c = 4  # green
        else:
            _c = 5  # blue / purple (the sleeve)
        _CLASS_LUT[_hue * 2 + _high] = _c
_CLASS_LUT[38] = 2  # bright grey: skin highlights


def colour_classes(hsv: np.ndarray | None = None, bins: np.ndarray | None = None) -> np.ndarray:
    """Coarse colour class per pixel: 0 grey/dark, 1 red, 2 skin/pale warm, 3 yellow, 4 green,
    5 blue+.

    The class boundaries sit between the corpus colours (OpenCV hue: red ~0, skin
    10..25 but pale, saturated yellow ~25, green ~63, the sleeve ~113) so that noise
    and shading do not cut one object apart (used to cut segments, not as features).

    hsv : array, shape (H, W, 3), uint8 (OpenCV HSV), or ``bins`` from
    :func:`tgg_cli.perception.features.pixel_bins`.
    Returns classes : array, shape (H, W), uint8.
    """
    if bins is None:
        from tgg_cli.perception.features import pixel_bins

        bins = pixel_bins(hsv)
    return cv2.LUT(bins, _CLASS_LUT)


def segment_edges(classes: np.ndarray, z_m: np.ndarray | None, depth_jump: float) -> np.ndarray:
    """Pixels on either side of a colour-class boundary or a depth discontinuity.

    Returns edge : array, shape (H, W), uint8, 1 on an edge, else 0.
    """
    # OpenCV's element-wise operations: 0/255 masks, several times faster than numpy's
    c = np.ascontiguousarray(classes)
    H, W = c.shape
    dx = cv2.compare(c[:, 1:], c[:, :-1], cv2.CMP_NE)
    dy = cv2.compare(c[1:, :], c[:-1, :], cv2.CMP_NE)
    if z_m is not None:
        z = np.ascontiguousarray(z_m, np.float32)
        jump = float(np.float32(depth_jump))
        # one float buffer for both differences, one byte buffer for both tests
        buf, jb = np.empty(H * W, np.float32), np.empty(H * W, np.uint8)
        for d, a, b in ((dx, z[:, 1:], z[:, :-1]), (dy, z[1:, :], z[:-1, :])):
            diff = cv2.absdiff(a, b, dst=buf[: d.size].reshape(d.shape))
            cv2.bitwise_or(
                d, cv2.compare(diff, jump, cv2.CMP_GT, dst=jb[: d.size].reshape(d.shape)), dst=d
            )
    # both sides of every edge: with one side only, 8-connected components leak across
    # the cut diagonally (the hand stayed joined to the sleeve)
    edge = np.zeros(c.shape, np.uint8)
    for dst, src in ((edge[:, 1:], dx), (edge[:, :-1], dx), (edge[1:, :], dy), (edge[:-1, :], dy)):
        cv2.bitwise_or(dst, src, dst=dst)
    return cv2.min(edge, 1, dst=edge)


def _components(mask: np.ndarray, min_area: int, area: bool = True) -> np.ndarray:
    """Boxes of the 8-connected components of a mask, shape (n, 5): x0, y0, x1, y1, area.

    Outer contours (``cv2.findContours``) give the boxes several times faster than
    labelling every pixel; ``area`` is the pixel count estimated from the contour
    (polygon area + half its perimeter + 1, exact for rectangles).  With ``area=False``
    the caller needs the boxes only: a component at least ``min_area`` pixels long is
    kept without measuring it (its estimate is at least its length) and its area
    column is 0.
    """
    contours, _ = cv2.findContours(
        mask.view(np.uint8) if mask.dtype == bool else mask,
        cv2.RETR_EXTERNAL,
        cv2.CHAIN_APPROX_SIMPLE,
    )
    out = []
    for c in contours:
        x, y, w, h = cv2.boundingRect(c)
        # the estimate is below 3 w h (polygon area <= w h, half the perimeter < 1.5 w h):
        # specks are dropped without measuring them
        if 3 * w * h < min_area:
            continue
        if not area and max(w, h) >= min_area:
            out.append((x, y, x + w, y + h, 0))
            continue
        est = cv2.contourArea(c) + 0.5 * cv2.arcLength(c, True) + 1.0
        if est < min_area:
            continue
        out.append((x, y, x + w, y + h, int(round(est))))
    return np.array(out, np.int64).reshape(-1, 5)


def _owner(inner: np.ndarray, outer: np.ndarray) -> np.ndarray:
    """For each inner box (n, >=4), the index of the smallest outer box (m, >=4) holding it."""
    ins = (
        (outer[None, :, 0] <= inner[:, None, 0])
        & (outer[None, :, 1] <= inner[:, None, 1])
        & (outer[None, :, 2] >= inner[:, None, 2])
        & (outer[None, :, 3] >= inner[:, None, 3])
    )
    area = ((outer[:, 2] - outer[:, 0]) * (outer[:, 3] - outer[:, 1])).astype(float)
    cost = np.where(ins, area[None, :], np.inf)
    own = np.argmin(cost, axis=1)
    own[~ins.any(axis=1)] = -1
    return own


class WindowProposer:
    """Proposes candidate windows from a foreground mask.

    Parameters
    ----------
    min_area_frac : smallest component kept, as a fraction of the image area.
    max_regions : keep at most this many regions (largest first).
    scales : without depth, sub-window sides as fractions of a large region's size.
    stride : without depth, sub-window step as a fraction of the sub-window size.
    large_region_frac : without depth, regions whose box exceeds this fraction of the
        image's smaller side get sub-windows (sizes ``scales`` of the region).
    max_object_m : with depth, regions larger than this [m] get sub-windows.
    sub_window_m : with depth, the sub-windows' sides [m] (no 6 cm side: on the held-out
        frames, the windows that only it proposed were false positives 3 times in 4).
    sub_window_stride : with depth, sub-window step as a fraction of its side (a grid of
        touching windows at each scale).
    min_sub_fill : sub-windows need at least this foreground fraction.
    depth_jump : depth discontinuity [m] that cuts segments.
    levels : heights above the table [m] whose level sets give more regions (an
        object standing on a box stands out above the box's top), and, below a level,
        the object it stands on (the region's pixels under the level, when the region
        reaches beside the part above it by ``min_lower_margin`` of that part's width
        and at least ``min_lower_margin_px``).
    max_windows : hard cap on windows per frame.
    """

    def __init__(
        self,
        min_area_frac: float = 0.0003,
        max_regions: int = 24,
        scales: tuple[float, ...] = (0.35, 0.5, 0.7),
        stride: float = 0.5,
        large_region_frac: float = 0.3,
        max_object_m: float = 0.24,
        sub_window_m: tuple[float, ...] = (0.09, 0.13, 0.19),
        sub_window_stride: float = 1.0,
        min_sub_fill: float = 0.45,
        depth_jump: float = 0.025,
        levels: tuple[float, ...] = (0.045, 0.075, 0.11),
        max_windows: int = 160,
        min_lower_margin: float = 0.25,
        min_lower_margin_px: int = 3,
    ):
        self.min_area_frac = min_area_frac
        self.max_regions = max_regions
        self.scales = scales
        self.stride = stride
        self.large_region_frac = large_region_frac
        self.max_object_m = max_object_m
        self.sub_window_m = sub_window_m
        self.sub_window_stride = sub_window_stride
        self.min_sub_fill = min_sub_fill
        self.depth_jump = depth_jump
        self.levels = levels
        self.max_windows = max_windows
        self.min_lower_margin = min_lower_margin
        self.min_lower_margin_px = min_lower_margin_px

    def propose(
        self,
        fg: np.ndarray,
        hsv: np.ndarray | None,
        z_m: np.ndarray | None = None,
        image_shape: tuple[int, int] | None = None,
        focal: float | None = None,
        height: np.ndarray | None = None,
        classes: np.ndarray | None = None,
        fg_integral: np.ndarray | None = None,
    ) -> np.ndarray:
        """Candidate windows.

        fg : array, shape (H, W), bool — foreground (above the table).
        hsv : array, shape (H, W, 3), uint8 (or None with ``classes``).
        z_m : array, shape (H, W), float32 depth [m] (0 = no reading) or None.
        image_shape : the full image's (H, W) when these arrays are a crop of it (area
            thresholds are relative to the full image).
        focal : focal length [px], with ``z_m`` to size sub-windows in metres.
        height : array, shape (H, W), float32 height above the table [m] or None; its
            level sets (``levels``) propose objects standing on others.
        classes : :func:`colour_classes` when already computed.
        fg_integral : ``cv2.integral`` of ``fg``, shape (H+1, W+1), when already computed.
        Returns boxes : array, shape (n, 4), int64, x0, y0, x1, y1 (exclusive), unique.
        """
        H, W = fg.shape
        IH, IW = image_shape if image_shape is not None else (H, W)
        min_area = max(6, int(self.min_area_frac * IH * IW))
        regions = _components(fg, min_area)
        if len(regions) == 0:
            return np.zeros((0, 4), np.int64)
        order = np.argsort(-regions[:, 4], kind="stable")[: self.max_regions]
        regions = regions[order]
        if classes is None:
            classes = colour_classes(hsv)
        # the foreground off the edges: fg (0/1) - edge (0/1), saturated at 0
        cut = cv2.subtract(
            np.ascontiguousarray(fg).view(np.uint8), segment_edges(classes, z_m, self.depth_jump)
        ).view(bool)
        segs = _components(cut, max(4, min_area // 2), area=False)
        boxes = [regions[:, :4]]
        if len(segs):
            boxes.append(segs[:, :4])
            # union of the same-colour segments of each region
            reg_of = _owner(segs, regions)
            # colours matter only in regions of several segments
            shared = np.bincount(reg_of + 1, minlength=len(regions) + 1)[reg_of + 1] > 1
            shared &= reg_of >= 0
            col_of = np.full(len(segs), -1, np.int64)
            if shared.any():
                col_of[shared] = _dominant_class(classes, cut, segs[shared])
            groups: dict[tuple[int, int], list[int]] = {}
            for j, key in enumerate(zip(reg_of.tolist(), col_of.tolist(), strict=True)):
                if key[1] >= 0:
                    groups.setdefault(key, []).append(j)
            for members in groups.values():
                if len(members) > 1:
                    b = segs[members, :4]
                    boxes.append(
                        np.array([[b[:, 0].min(), b[:, 1].min(), b[:, 2].max(), b[:, 3].max()]])
                    )
        if height is not None:
            boxes += self._level_windows(fg, height, regions, max(4, min_area // 2))
        boxes += self._large_region_windows(regions, fg, z_m, focal, IH, IW, fg_integral)
        out = _unique_boxes(np.concatenate(boxes).astype(np.int64))
        np.minimum(np.maximum(out, 0, out=out), (W, H, W, H), out=out)
        out = out[(out[:, 2] - out[:, 0] >= 2) & (out[:, 3] - out[:, 1] >= 2)]
        if len(out) > self.max_windows:
            area = (out[:, 2] - out[:, 0]) * (out[:, 3] - out[:, 1])
            out = out[np.sort(np.argsort(-area, kind="stable")[: self.max_windows])]
        return out

    def _level_windows(
        self, fg: np.ndarray, height: np.ndarray, regions: np.ndarray, min_area: int
    ) -> list[np.ndarray]:
        """Windows from the level sets of the height (``levels``): each component above a
        level, the same extended down by a quarter of its height (the part below the
        level, hidden by the cut), and the lower layer it stands on (:meth:`_lower_layers`)."""
        H = fg.shape[0]
        out = []
        fg8 = np.ascontiguousarray(fg).view(np.uint8)
        hgt = np.ascontiguousarray(height, np.float32)
        for level in self.levels:
            mask = cv2.bitwise_and(cv2.compare(hgt, float(level), cv2.CMP_GT), fg8)
            above = _components(mask, min_area, area=False)
            if len(above):
                b = above[:, :4].copy()
                ext = b.copy()
                ext[:, 3] = np.minimum(H, b[:, 3] + (b[:, 3] - b[:, 1]) // 4 + 1)
                # the foreground at or below the level: fg8 (0/1) minus mask
                out += [b, ext, self._lower_layers(above, regions, cv2.subtract(fg8, mask))]
        return out

    def _large_region_windows(
        self,
        regions: np.ndarray,
        fg: np.ndarray,
        z_m: np.ndarray | None,
        focal: float | None,
        IH: int,
        IW: int,
        fg_integral: np.ndarray | None,
    ) -> list[np.ndarray]:
        """Multi-scale sub-windows inside the regions too large to be one object."""
        z_hi = float(z_m.max()) if z_m is not None and z_m.size else np.inf
        large = regions
        if z_m is not None and focal:
            # regions too small at the farthest depth are too small at their own
            side = np.maximum(regions[:, 2] - regions[:, 0], regions[:, 3] - regions[:, 1])
            large = regions[side * z_hi / focal > self.max_object_m]
        stride = self.sub_window_stride if z_m is not None and focal else self.stride
        out = []
        for reg in large:
            sides = self._sub_window_sides(reg, fg, z_m, focal, IH, IW, z_hi)
            if sides:
                if fg_integral is None:
                    fg_integral = cv2.integral(fg.view(np.uint8))
                out.append(self._sub_windows(reg, sides, fg_integral, stride))
        return out

    def _lower_layers(self, above: np.ndarray, regions: np.ndarray, low: np.ndarray) -> np.ndarray:
        """Windows on what an object above a level stands on: the rest of its region
        below the level, where the region reaches out beside it (the support's top face
        around a box, a cup or a fruit standing on it).

        above : (n, >=4) boxes of the components above the level; regions : (m, >=4).
        low : array, shape (H, W), uint8, non-zero where the foreground is at or below
            the level.
        Returns boxes : array, shape (k, 4), int64.
        """
        own = _owner(above, regions)
        reg = regions[np.maximum(own, 0), :4]
        margin = (above[:, 0] - reg[:, 0]) + (reg[:, 2] - above[:, 2])
        need = np.maximum(
            self.min_lower_margin_px, self.min_lower_margin * (above[:, 2] - above[:, 0])
        )
        out = []
        for r in own[(own >= 0) & (margin >= need)].tolist():
            rx0, ry0, rx1, ry1 = (int(v) for v in regions[r, :4])
            x, y, w, h = cv2.boundingRect(low[ry0:ry1, rx0:rx1])  # of its non-zero pixels
            if w > 0:
                out.append((rx0 + x, ry0 + y, rx0 + x + w, ry0 + y + h))
        return np.array(out, np.int64).reshape(-1, 4)

    def _sub_window_sides(
        self,
        reg: np.ndarray,
        fg: np.ndarray,
        z_m: np.ndarray | None,
        focal: float | None,
        IH: int,
        IW: int,
        z_hi: float = np.inf,
    ) -> list[int]:
        """Square sub-window sides [px] for a region too large to be one object, else [].

        z_hi : an upper bound of the depth [m] (a region too small at that depth is
            too small at its own: no need to look at its pixels).
        """
        x0, y0, x1, y1, area = (int(v) for v in reg)
        w, h = x1 - x0, y1 - y0
        if z_m is not None and focal:
            if max(w, h) * z_hi / focal <= self.max_object_m:
                return []
            zc = z_m[y0:y1, x0:x1][fg[y0:y1, x0:x1]]
            zc = zc[zc > 0]
            if len(zc) == 0:
                return []
            z = float(np.partition(zc, len(zc) // 2)[len(zc) // 2])
            m_per_px = z / focal
            if max(w, h) * m_per_px <= self.max_object_m:
                return []
            sides = [int(round(s / m_per_px)) for s in self.sub_window_m]
        else:
            if max(w, h) < self.large_region_frac * min(IH, IW):
                return []
            sides = [int(round(s * max(w, h))) for s in self.scales]
        return sorted({s for s in sides if 4 <= s < max(w, h)})

    def _sub_windows(
        self, reg: np.ndarray, sides: list[int], integ: np.ndarray, stride: float
    ) -> np.ndarray:
        """Square windows of the given sides on a grid over the region, mostly foreground.

        All sides at once: window k of side s sits at ``(x0 + i step_s, y0 + j step_s)``.
        integ : integral image of the foreground, shape (H+1, W+1).
        """
        x0, y0, x1, y1 = (int(v) for v in reg[:4])
        rw, rh = x1 - x0, y1 - y0
        bw = np.minimum(sides, rw)
        bh = np.minimum(sides, rh)
        step = np.maximum(1, np.round(np.asarray(sides, float) * stride).astype(np.int64))
        nx = np.maximum(0, rw - bw) // step + 1
        ny = np.maximum(0, rh - bh) // step + 1
        count = nx * ny
        sid = np.repeat(np.arange(len(sides)), count)
        local = np.arange(int(count.sum())) - np.repeat(np.cumsum(count) - count, count)
        st, nxs = step[sid], nx[sid]
        gx = x0 + (local % nxs) * st
        gy = y0 + (local // nxs) * st
        ex, ey = gx + bw[sid], gy + bh[sid]
        cnt = integ[ey, ex] - integ[gy, ex] - integ[ey, gx] + integ[gy, gx]
        ok = cnt >= self.min_sub_fill * (bw * bh)[sid]
        return np.stack([gx[ok], gy[ok], ex[ok], ey[ok]], 1)


def _unique_boxes(boxes: np.ndarray) -> np.ndarray:
    """``np.unique(boxes, axis=0)`` for non-negative int boxes (n, 4) below 2^15, through
    one int64 key per box (the same lexicographic order, several times faster)."""
    if len(boxes) == 0:
        return boxes.reshape(0, 4)
    b = boxes.astype(np.int64)
    key = (b[:, 0] << 48) | (b[:, 1] << 32) | (b[:, 2] << 16) | b[:, 3]
    u = np.unique(key)
    return np.stack([u >> 48, (u >> 32) & 0xFFFF, (u >> 16) & 0xFFFF, u & 0xFFFF], 1)


def _dominant_class(classes: np.ndarray, mask: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """The most common colour class of the masked pixels in each box, shape (n,)."""
    out = np.zeros(len(boxes), np.int64)
    for j, (x0, y0, x1, y1) in enumerate(boxes[:, :4].tolist()):
        c = classes[y0:y1, x0:x1][mask[y0:y1, x0:x1]]
        if len(c):
            out[j] = int(np.bincount(c, minlength=_N_COLOUR_CLASSES).argmax())
    return out


def _overlap(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Intersection areas between boxes a (n, 4) and b (m, 4), shape (n, m), and the
    boxes' areas, shapes (n,) and (m,)."""
    a = np.asarray(a, np.float64).reshape(-1, 4)
    b = np.asarray(b, np.float64).reshape(-1, 4)
    # np.maximum(x, 0) rather than np.clip: the same values, without clip's overhead
    ix = np.maximum(
        np.minimum(a[:, None, 2], b[None, :, 2]) - np.maximum(a[:, None, 0], b[None, :, 0]), 0.0
    )
    iy = np.maximum(
        np.minimum(a[:, None, 3], b[None, :, 3]) - np.maximum(a[:, None, 1], b[None, :, 1]), 0.0
    )
    area_a = (a[:, 2] - a[:, 0]) * (a[:, 3] - a[:, 1])
    area_b = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    return ix * iy, area_a, area_b


def _iou(inter: np.ndarray, area_a: np.ndarray, area_b: np.ndarray) -> np.ndarray:
    union = area_a[:, None] + area_b[None, :] - inter
    return np.where(union > 0, inter / np.maximum(union, 1e-12), 0.0)


def _containment(inter: np.ndarray, area_a: np.ndarray, area_b: np.ndarray) -> np.ndarray:
    small = np.minimum(area_a[:, None], area_b[None, :])
    return np.where(small > 0, inter / np.maximum(small, 1e-12), 0.0)


def box_iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU between boxes a (n, 4) and b (m, 4) -> (n, m)."""
    return _iou(*_overlap(a, b))


def box_containment(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Intersection over the smaller box's area between boxes a (n, 4) and b (m, 4) -> (n, m)."""
    return _containment(*_overlap(a, b))


def non_max_suppression(
    boxes: np.ndarray,
    scores: np.ndarray,
    iou_threshold: float = 0.45,
    min_score: float = 0.5,
    labels: np.ndarray | None = None,
    containment: float = 0.7,
    nested_ok: Callable[[int, int], bool] | None = None,
) -> np.ndarray:
    """Greedy NMS.  Returns the indices kept, best first.

    boxes : array, shape (n, 4); scores : array, shape (n,).
    labels : optional array, shape (n,): a box is also suppressed when a better box of
        the same label covers ``containment`` of the smaller one (a part of an object,
        or an object with its neighbour) — boxes of different labels may nest (an
        apple standing on a box).
    nested_ok : optional ``f(outer, inner) -> bool`` over indices into ``boxes``: asked
        before a box is suppressed by containment alone (IoU below the threshold);
        True keeps both (e.g. a box standing on another box:
        :class:`tgg_cli.perception.stacking.StackTest`).
    """
    ranked = np.argsort(-scores, kind="stable")
    order = ranked[scores[ranked] >= min_score].tolist()
    if not order:
        return np.zeros(0, np.int64)
    sub = boxes[order]
    overlap = _overlap(sub, sub)
    suppress = _iou(*overlap) > iou_threshold
    nested = None
    if labels is not None:
        lab = np.asarray(labels)[order]
        nested = (_containment(*overlap) > containment) & (lab[:, None] == lab[None, :]) & ~suppress
        suppress |= nested
    if nested_ok is None:
        nested = None
    area = (sub[:, 2] - sub[:, 0]) * (sub[:, 3] - sub[:, 1])
    keep: list[int] = []
    alive = np.ones(len(order), bool)
    for k in range(len(order)):
        if not alive[k]:
            continue
        keep.append(order[k])
        victims = alive & suppress[k]
        if nested is not None:
            for m in np.nonzero(victims & nested[k])[0].tolist():
                outer, inner = (k, m) if area[k] >= area[m] else (m, k)
                if nested_ok(order[outer], order[inner]):
                    victims[m] = False
        alive &= ~victims
    return np.asarray(keep, np.int64)
