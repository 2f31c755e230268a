"""Objects on a real table, geometry first: the points standing on the table, clustered.

One frame, on an image of at most ``max_width`` pixels (larger ones are shrunk by an
integer factor; the result comes back in the image's pixels):

1. **Standing points** — pixels whose 3-D point is ``min_height(z)`` .. ``max_height``
   above the table plane and whose foot lies on the table (inside its visible hull,
   :meth:`Table.on_table`).  ``min_height`` grows with the depth's noise.
2. **Pieces** — connected components of the standing points once cut along depth
   discontinuities (neighbours more than ``depth_jump(z)`` apart in depth) and along
   strong colour edges (CIELAB difference above ``colour_edge``); the cut pixels then
   join their nearest piece.  Two objects touching in the image are cut apart by
   depth where one stands in front of the other and by colour where they touch at the
   same depth.
3. **Merging** — the pieces are regrouped by what holds them up.  A piece is
   *supported* when its lowest points reach the table (``support_height``), or when
   what lies just below it in the image is nearer the camera (its foot is hidden).
   Adjacent pieces close in 3-D (``near(z)``) merge when their colours are alike
   (``similar_colour``: one object cut by shading or a self-occlusion), and an
   unsupported piece merges into a neighbour it rests on unless the neighbour's top
   is a plateau it stands on (a can standing on a tin: the
   :class:`~tgg_cli.perception.stacking.StackTest`).  Groups still unsupported join
   the nearest group within ``reach`` in 3-D (a plant's leaves, a mug's handle), or
   are dropped unless low enough to stand on a foot they hide (a ball): everything on
   a table stands on something.
4. **Objects** — groups at least ``min_object_height`` tall and ``min_size`` wide.

:func:`segment_objects` returns a :class:`Segmentation`: a label image and, per object,
its pixels.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np
from scipy.ndimage import find_objects

from tgg_cli.perception.geometry import depth_to_metres, pixel_rays
from tgg_cli.perception.stacking import StackTest
from tgg_cli.perception.table import Table
from tgg_cli.scene import Intrinsics

_CROSS = cv2.getStructuringElement(cv2.MORPH_CROSS, (3, 3))
LIGHTNESS_WEIGHT = 0.4  # of CIELAB lightness in colour differences (see _lab)


@dataclass
class Segmentation:
    """The objects of one frame, at the work resolution.

    labels : array, shape (h, w), int32 — 0 = not an object, k = object k (1-based).
    n : number of objects.
    scale : image pixels per work pixel.
    intrinsics : the work image's intrinsics.
    z : array, shape (h, w), float32 — depth [m], NaN = none.
    points : array, shape (h, w, 3), float32 — camera-frame points [m].
    height : array, shape (h, w), float32 — height above the table [m].
    lab : array, shape (h, w, 3), float32 — CIELAB of the work image, lightness weighted
        (:func:`_lab`).
    rgb : array, shape (h, w, 3), uint8 — the work image.
    standing : array, shape (h, w), bool — the standing points (step 1).
    feet : array, shape (h, w, 2), float32 — each point's foot in the table's plane
        coordinates (:meth:`Table.plane_coords`) [m].
    """

    labels: np.ndarray
    n: int
    scale: int
    intrinsics: Intrinsics
    z: np.ndarray
    points: np.ndarray
    height: np.ndarray
    lab: np.ndarray
    rgb: np.ndarray
    standing: np.ndarray
    feet: np.ndarray

    def masks(self) -> list[np.ndarray]:
        """Each object's pixels, a bool mask (h, w) per object."""
        return [self.labels == k for k in range(1, self.n + 1)]

    def crops(self) -> list[tuple[tuple[slice, slice], np.ndarray]]:
        """Each object's bounding slices (rows, columns) and its mask inside them."""
        out = []
        for k, sl in enumerate(find_objects(self.labels, self.n), start=1):
            if sl is not None:
                out.append((sl, self.labels[sl] == k))
        return out

    def image_box(
        self, mask: np.ndarray, image_shape: tuple[int, int], origin: tuple[int, int] = (0, 0)
    ) -> tuple[float, float, float, float]:
        """The image box (x0, y0, x1, y1; exclusive) of a work-resolution mask (whose
        top-left pixel is ``origin`` = (row, column) of the work image)."""
        ys, xs = np.nonzero(mask)
        ys, xs = ys + origin[0], xs + origin[1]
        s = self.scale
        H, W = image_shape
        return (
            float(xs.min() * s),
            float(ys.min() * s),
            float(min(W, (xs.max() + 1) * s)),
            float(min(H, (ys.max() + 1) * s)),
        )


class ObjectSegmenter:
    """The geometry-first object segmentation (module doc); parameters in metres.

    Parameters
    ----------
    max_width : the work image is at most this wide.
    min_height_base, min_height_quadratic : a standing point is at least
        ``base + quadratic z^2`` above the table (about three times the depth noise).
    max_height : and at most this.
    margin : its foot within this of the visible table.
    depth_jump_base, depth_jump_slope : neighbours further apart in depth than
        ``base + slope z`` are cut.
    colour_edge : when set, pixels whose two neighbours (left and right, or above and
        below) are more than this apart in CIELAB (after a 3x3 blur) are cut too (off by
        default: on the real frames, print, lids and highlights cut single objects apart
        more often than colour separates two touching ones).
    near_base, near_slope : adjacent pieces within ``base + slope z`` (median 3-D
        distance across their boundary) are close.
    similar_colour, similar_hue, chromatic : pieces whose median colours both have a
        chroma of ``chromatic`` are alike when their hues are within ``similar_hue``
        degrees, others when within ``similar_colour`` (:meth:`_alike`).
    support_height, foot_share : a piece stands on the table when this share of its foot
        (its lowest pixel in each image column) is this close to the table
        (:meth:`_supported`).
    round_foot : a group still unsupported after merging (nothing to rest on) is kept
        when its lowest points (5 %) are within ``support_height + round_foot * top`` of
        the table: a round object hides its own foot.
    reach : an unsupported or small group joins the nearest group within this.
    min_object_height : an object's top (95 % of its heights) at least this high.
    min_size : and both its image extents at least this wide [m] at its depth.
    part_size : a group smaller than this joins the near neighbour it shares the longest
        boundary with (highlights, print, shadows cut out by colour edges).
    stack : the :class:`StackTest` for a piece standing on another.
    """

    def __init__(
        self,
        max_width: int = 320,
        min_height_base: float = 0.008,
        min_height_quadratic: float = 0.004,
        max_height: float = 0.6,
        margin: float = 0.03,
        depth_jump_base: float = 0.005,
        depth_jump_slope: float = 0.012,
        colour_edge: float | None = None,
        near_base: float = 0.012,
        near_slope: float = 0.01,
        similar_colour: float = 10.0,
        similar_hue: float = 25.0,
        chromatic: float = 12.0,
        support_height: float = 0.025,
        foot_share: float = 0.3,
        round_foot: float = 0.3,
        reach: float = 0.04,
        min_object_height: float = 0.025,
        min_size: float = 0.025,
        part_size: float = 0.04,
        stack: StackTest | None = None,
    ):
        self.max_width = max_width
        self.min_height_base = min_height_base
        self.min_height_quadratic = min_height_quadratic
        self.max_height = max_height
        self.margin = margin
        self.depth_jump_base = depth_jump_base
        self.depth_jump_slope = depth_jump_slope
        self.colour_edge = colour_edge
        self.near_base = near_base
        self.near_slope = near_slope
        self.similar_colour = similar_colour
        self.similar_hue = similar_hue
        self.chromatic = chromatic
        self.support_height = support_height
        self.foot_share = foot_share
        self.round_foot = round_foot
        self.reach = reach
        self.min_object_height = min_object_height
        self.min_size = min_size
        self.part_size = part_size
        self.stack = stack or StackTest()

    # ---------------------------------------------------------------------------------
    def segment(
        self, color_rgb: np.ndarray, depth_mm: np.ndarray, intrinsics: Intrinsics, table: Table
    ) -> Segmentation:
        """Segment one frame: colour (H, W, 3) uint8 RGB, depth (H, W) uint16 mm."""
        return self.objects(self.prepare(color_rgb, depth_mm, intrinsics, table), table)

    def prepare(
        self, color_rgb: np.ndarray, depth_mm: np.ndarray, intrinsics: Intrinsics, table: Table
    ) -> Segmentation:
        """Step 1: the work images and the standing points (no objects yet: ``n`` 0)."""
        H0, W0 = depth_mm.shape
        s = max(1, -(-W0 // self.max_width)) if self.max_width else 1
        h, w = H0 // s, W0 // s
        depth = np.ascontiguousarray(depth_mm[: h * s : s, : w * s : s])
        rgb = color_rgb if s == 1 else cv2.resize(color_rgb, (w, h), interpolation=cv2.INTER_AREA)
        rgb = np.ascontiguousarray(rgb[:h, :w])
        K = Intrinsics(
            intrinsics.fx / s,
            intrinsics.fy / s,
            (intrinsics.cx + 0.5) / s - 0.5,
            (intrinsics.cy + 0.5) / s - 0.5,
            w,
            h,
        )
        z = depth_to_metres(depth)
        P = pixel_rays(K, (h, w)) * z[..., None]
        n = np.asarray(table.plane.normal, np.float32)
        height = P @ n + np.float32(table.plane.offset)
        zf = np.nan_to_num(z, nan=0.0)
        with np.errstate(invalid="ignore"):
            standing = (height > self.min_height_base + self.min_height_quadratic * zf * zf) & (
                height < self.max_height
            )
        standing &= np.isfinite(z)
        feet = table.plane_coords(P).astype(np.float32)
        standing &= table.on_table(P, margin=self.margin, feet=feet)
        standing = cv2.morphologyEx(standing.view(np.uint8), cv2.MORPH_OPEN, _CROSS).astype(bool)
        return Segmentation(
            np.zeros((h, w), np.int32), 0, s, K, z, P, height, _lab(rgb), rgb, standing, feet
        )

    def objects(
        self, prep: Segmentation, table: Table, exclude: np.ndarray | None = None
    ) -> Segmentation:
        """Steps 2-4 on a :meth:`prepare`-d frame; ``exclude`` (h, w) bool: pixels that are
        no object's (the person's hand)."""
        standing = prep.standing if exclude is None else prep.standing & ~exclude
        zf = np.nan_to_num(prep.z, nan=0.0)
        comps, pieces = self._pieces(standing, zf, prep.lab)
        labels, n_obj = self._merge(
            comps, pieces, prep.points, zf, prep.height, prep.lab, prep.intrinsics
        )
        return Segmentation(
            labels,
            n_obj,
            prep.scale,
            prep.intrinsics,
            prep.z,
            prep.points,
            prep.height,
            prep.lab,
            prep.rgb,
            standing,
            prep.feet,
        )

    # ---------------------------------------------------------------------------------
    def _pieces(
        self, standing: np.ndarray, zf: np.ndarray, lab: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Step 2: ``(components, pieces)``, label images (h, w) int32 (0 off the standing
        points): the components cut by depth alone, and the pieces cut by depth and colour
        (every piece inside one component)."""
        # depth discontinuities: the pixels on either side of each pixel further apart
        # in depth than the tolerance (real depth smears an edge over a pixel or two)
        depth_cut = np.zeros(standing.shape, bool)
        tol = self.depth_jump_base + self.depth_jump_slope * zf
        depth_cut[:, 1:-1] |= np.abs(zf[:, 2:] - zf[:, :-2]) > tol[:, 1:-1]
        depth_cut[1:-1] |= np.abs(zf[2:] - zf[:-2]) > tol[1:-1]
        if self.colour_edge:
            # colour edges: the difference between the pixels on either side of each
            # pixel (a ramp two pixels wide is one edge, not two half-edges)
            blur = cv2.GaussianBlur(lab, (3, 3), 0)
            dx = np.zeros(standing.shape, np.float32)
            dy = np.zeros(standing.shape, np.float32)
            dx[:, 1:-1] = np.linalg.norm(blur[:, 2:] - blur[:, :-2], axis=-1)
            dy[1:-1] = np.linalg.norm(blur[2:] - blur[:-2], axis=-1)
            depth_colour_cut = depth_cut | (np.maximum(dx, dy) > self.colour_edge)
        else:
            depth_colour_cut = depth_cut
        comps = _grow(_components(standing & ~depth_cut), standing)
        pieces = _components(standing & ~depth_colour_cut)
        # a piece belongs to the component of most of its pixels; grown only inside it
        owner = np.zeros(int(pieces.max()) + 1, np.int32)
        sel = pieces > 0
        if sel.any():
            key = pieces[sel].astype(np.int64) * (int(comps.max()) + 1) + comps[sel]
            uk, cnt = np.unique(key, return_counts=True)
            pk, ck = uk // (int(comps.max()) + 1), uk % (int(comps.max()) + 1)
            best = np.zeros(len(owner))
            for p_, c_, n_ in zip(pk.tolist(), ck.tolist(), cnt.tolist(), strict=True):
                if c_ and n_ > best[p_]:
                    best[p_], owner[p_] = n_, c_
        pieces[sel & (owner[pieces] != comps)] = 0
        pieces = _grow(pieces, comps > 0, inside=(comps, owner))
        # pixels of a component no piece reached: a piece of their own per component
        rest = (comps > 0) & (pieces == 0)
        if rest.any():
            pieces[rest] = int(pieces.max()) + comps[rest]
        return comps, pieces

    # ---------------------------------------------------------------------------------
    def _merge(
        self,
        comps: np.ndarray,
        pieces: np.ndarray,
        P: np.ndarray,
        zf: np.ndarray,
        height: np.ndarray,
        lab: np.ndarray,
        K: Intrinsics,
    ) -> tuple[np.ndarray, int]:
        """Step 3 and 4: the object label image (h, w) and the number of objects."""
        ids = np.unique(pieces)
        ids = ids[ids > 0]
        if len(ids) == 0:
            return np.zeros_like(pieces), 0
        remap = np.zeros(int(pieces.max()) + 1, np.int32)
        remap[ids] = np.arange(1, len(ids) + 1)
        lab_img = remap[pieces]
        m = len(ids)
        comp_of = np.zeros(m + 1, np.int64)
        comp_of[lab_img[lab_img > 0]] = comps[lab_img > 0]
        pc = _PieceStats(lab_img, m, height, lab, zf, K.fx)
        supported = self._supported(lab_img, zf, height, m)
        pairs, gaps, zs, lengths, _ = _boundaries(lab_img, P, lab)
        same = comp_of[pairs[:, 0]] == comp_of[pairs[:, 1]] if len(pairs) else np.zeros(0, bool)
        near = gaps <= self.near_base + self.near_slope * zs
        groups = _Groups(m, supported, pc)
        # (a) adjacent pieces close in 3-D of alike colour merge (one object cut by
        # print, shading or a highlight); two pieces that could each stand alone (on the
        # table, and not small) only when their colours are close, not just their hues
        for q in np.argsort(gaps, kind="stable").tolist():
            if not near[q]:
                continue
            a, b = (int(v) for v in pairs[q])
            ra, rb = groups.find(a), groups.find(b)
            if ra == rb:
                continue
            alone = all(
                groups.supported[r] and groups.extent(r) >= self.part_size for r in (ra, rb)
            )
            if alone:
                if np.linalg.norm(pc.colour[a] - pc.colour[b]) >= self.similar_colour:
                    continue
            elif not self._alike(pc.colour[a], pc.colour[b]):
                continue
            groups.union(ra, rb)
        # (b) an unsupported group rests on the near neighbour it shares the longest
        # boundary with, unless it stands on a plateau of it (a stack)
        self._absorb(
            groups,
            pairs,
            lengths,
            near,
            lab_img,
            height,
            lambda g: not groups.supported[g],
            stack_test=True,
        )
        # (c) what is left small or unsupported in a depth component joins the neighbour in
        # it it shares the longest boundary with, else the component's largest group
        self._absorb(
            groups,
            pairs,
            lengths,
            same,
            lab_img,
            height,
            lambda g: groups.extent(g) < self.part_size or not groups.supported[g],
            stack_test=True,
            comp_of=comp_of,
        )
        # (d) groups still unsupported or small join the nearest group within reach;
        # unsupported ones that do not are dropped
        roots = groups.roots()
        loose = [g for g in roots if not groups.supported[g] or groups.extent(g) < self.part_size]
        if loose and len(roots) > 1:
            root_of = np.array([groups.find(k) for k in range(m + 1)])
            g_img = root_of[lab_img]
            samples = {g: _sample(P, (g_img == g) & (lab_img > 0)) for g in roots}
            bounds = {
                g: (None if v is None else (v.min(axis=0), v.max(axis=0)))
                for g, v in samples.items()
            }
            for g in loose:
                best, best_d = None, self.reach
                if bounds[g] is None:
                    continue
                for other in roots:
                    if other == g or bounds[other] is None:
                        continue
                    lo = np.maximum(bounds[g][0], bounds[other][0])
                    hi = np.minimum(bounds[g][1], bounds[other][1])
                    if np.any(lo - hi > best_d):  # their boxes are too far apart
                        continue
                    d = _min_distance(samples[g], samples[other])
                    if d < best_d:
                        best, best_d = other, d
                if best is not None:
                    groups.union(best, g)
        out = np.zeros_like(lab_img)
        n_obj = 0
        for g in groups.roots():
            mask = groups.mask(lab_img, g)
            base, top = np.percentile(height[mask], [5, 95])
            if top < self.min_object_height:
                continue
            # a group resting on nothing it could hang from stands on the table with its
            # foot hidden under it (a ball seen from above), unless it is far above it
            if not groups.supported[g] and base > self.support_height + self.round_foot * top:
                continue
            if groups.extent(g, smaller=True) < self.min_size:
                continue
            n_obj += 1
            out[mask] = n_obj
        return out, n_obj

    def _absorb(
        self,
        groups: _Groups,
        pairs: np.ndarray,
        lengths: np.ndarray,
        allowed: np.ndarray,
        lab_img: np.ndarray,
        height: np.ndarray,
        needs,
        *,
        stack_test: bool,
        comp_of: np.ndarray | None = None,
    ) -> None:
        """Merge every group for which ``needs(g)`` into the neighbour (over ``allowed``
        boundaries) it shares the longest boundary with — or, with ``comp_of``, else into
        the largest other group of its component — unless it stands on that neighbour's
        plateau (``stack_test``); repeated until nothing changes."""
        for _ in range(len(groups.parent)):
            changed = False
            roots = groups.roots()
            shared: dict[tuple[int, int], float] = {}
            for q in np.nonzero(allowed)[0].tolist():
                ra, rb = groups.find(int(pairs[q, 0])), groups.find(int(pairs[q, 1]))
                if ra != rb:
                    key = (min(ra, rb), max(ra, rb))
                    shared[key] = shared.get(key, 0.0) + float(lengths[q])
            for g in roots:
                if not needs(g):
                    continue
                cands = [(n, (b if a == g else a)) for (a, b), n in shared.items() if g in (a, b)]
                best = max(cands)[1] if cands else None
                if best is None and comp_of is not None:
                    mates = [h for h in roots if h != g and comp_of[h] == comp_of[g]]
                    best = max(mates, key=lambda h: groups.count[h]) if mates else None
                if best is None:
                    continue
                if stack_test and self._stacked_group(lab_img, groups, g, best, height):
                    continue
                groups.union(best, g)
                changed = True
                break
            if not changed:
                return

    def _alike(self, c1: np.ndarray, c2: np.ndarray) -> bool:
        """Are two median colours (weighted CIELAB) one object's?  Two chromatic colours
        are when their hues are within ``similar_hue`` degrees (shading darkens a colour
        and a highlight pales it, neither turns its hue); otherwise when they are within
        ``similar_colour``."""
        ch1, ch2 = float(np.hypot(c1[1], c1[2])), float(np.hypot(c2[1], c2[2]))
        if min(ch1, ch2) >= self.chromatic:
            d = abs(np.degrees(np.arctan2(c1[2], c1[1]) - np.arctan2(c2[2], c2[1])))
            return min(d, 360.0 - d) < self.similar_hue
        return float(np.linalg.norm(c1 - c2)) < self.similar_colour

    def _stacked_group(self, lab_img, groups, upper: int, lower: int, height) -> bool:
        """:meth:`_stacked` for two groups."""
        roots = np.array([groups.find(k) for k in range(len(groups.parent))])
        g = roots[lab_img]
        g[lab_img == 0] = 0
        return self._stacked(g, upper, lower, height)

    def _supported(
        self, lab_img: np.ndarray, zf: np.ndarray, height: np.ndarray, m: int
    ) -> np.ndarray:
        """Per piece (index 0..m): does it stand on the table?

        Its *foot* is its lowest pixel in each image column it covers (a camera looks
        down on a table, so what an object stands on lies below it in the image).  A
        piece is supported when at least ``foot_share`` of its foot is within
        ``support_height`` of the table, or is hidden: just below it lies another piece
        nearer the camera.  Heights inside an object do not count: looking into a cup,
        its bottom is near the table, but its rim is its lower edge in the image.
        """
        h, w = lab_img.shape
        out = np.zeros(m + 1, bool)
        ys, xs = np.nonzero(lab_img)
        if len(ys) == 0:
            return out
        k = lab_img[ys, xs]
        key = k.astype(np.int64) * w + xs
        order = np.lexsort((-ys, key))  # per (piece, column), lowest first
        first = np.ones(len(order), bool)
        first[1:] = key[order][1:] != key[order][:-1]
        sel = order[first]
        kk, xx, yy = k[sel], xs[sel], ys[sel]
        low = np.nan_to_num(height[yy, xx], nan=1.0) < self.support_height
        below = np.minimum(yy + 2, h - 1)
        zb, zs, lb = zf[below, xx], zf[yy, xx], lab_img[below, xx]
        hidden = (lb != kk) & (lb > 0) & (zb > 0) & (zb < zs - 0.02)
        n_cols = np.maximum(np.bincount(kk, minlength=m + 1), 1)
        on = np.bincount(kk[low | hidden], minlength=m + 1)
        out[1:] = on[1:] >= self.foot_share * n_cols[1:]
        return out

    def _stacked(self, lab_img: np.ndarray, upper: int, lower: int, height: np.ndarray) -> bool:
        """Does piece ``upper`` stand on a plateau of piece ``lower`` (a stack)?"""
        both = (lab_img == upper) | (lab_img == lower)
        ys, xs = np.nonzero(both)
        uy, ux = np.nonzero(lab_img == upper)
        outer = np.array([xs.min(), ys.min(), xs.max() + 1, ys.max() + 1])
        inner = np.array([ux.min(), uy.min(), ux.max() + 1, uy.max() + 1])
        return self.stack.plateau_under(outer, inner, both, np.nan_to_num(height)) is not None


def _lab(rgb: np.ndarray) -> np.ndarray:
    """CIELAB of an RGB uint8 image, lightness weighted by ``LIGHTNESS_WEIGHT``: float32
    (h, w, 3), L in 0..100 * weight, a and b signed.  Shading (the lit top of a box and
    its side in shadow) changes lightness far more than hue and chroma, so a colour
    difference in this space is mostly one of colour, not of light."""
    lab = cv2.cvtColor(rgb, cv2.COLOR_RGB2Lab).astype(np.float32)
    lab[..., 0] *= LIGHTNESS_WEIGHT * 100.0 / 255.0
    lab[..., 1:] -= 128.0
    return lab


def _components(mask: np.ndarray) -> np.ndarray:
    """4-connected components of a mask, int32 labels; pieces under 4 pixels (noise along
    the cuts) are left unlabelled."""
    n, lab = cv2.connectedComponents(
        mask.view(np.uint8) if mask.dtype == bool else mask.astype(np.uint8), connectivity=4
    )
    lab = lab.astype(np.int32)
    tiny = np.bincount(lab.ravel(), minlength=n) < 4
    tiny[0] = False
    lab[tiny[lab]] = 0
    return lab


def _grow(
    labels: np.ndarray,
    mask: np.ndarray,
    max_iter: int = 6,
    inside: tuple[np.ndarray, np.ndarray] | None = None,
) -> np.ndarray:
    """Give the unlabelled pixels of ``mask`` the label of a labelled 4-neighbour,
    repeatedly (up to ``max_iter`` pixels away); what stays unlabelled stays 0.
    ``inside`` = (region labels, region of each label): grow a label only into its own
    region."""
    out = labels.copy()
    for _ in range(max_iter):
        todo = mask & (out == 0)
        if not todo.any():
            break
        # dilation takes the largest neighbouring label: fine for a boundary pixel
        grown = cv2.dilate(out.astype(np.float32), _CROSS).astype(np.int32)
        take = todo & (grown > 0)
        if inside is not None:
            regions, owner = inside
            take &= owner[grown] == regions
        if not take.any():
            break
        out[take] = grown[take]
    return out


def _boundaries(labels: np.ndarray, P: np.ndarray, lab: np.ndarray):
    """Adjacent label pairs (a < b) and, per pair, the median 3-D distance [m] between
    the pixel pairs across their boundary, the median depth there [m], the number of
    such pixel pairs, and their median CIELAB difference:
    (pairs (p, 2), gaps (p,), z (p,), lengths (p,), across (p,))."""
    As, Bs, Ds, Zs, Cs = [], [], [], [], []
    for axis in (0, 1):
        a = labels[:-1] if axis == 0 else labels[:, :-1]
        b = labels[1:] if axis == 0 else labels[:, 1:]
        pa = P[:-1] if axis == 0 else P[:, :-1]
        pb = P[1:] if axis == 0 else P[:, 1:]
        ca = lab[:-1] if axis == 0 else lab[:, :-1]
        cb = lab[1:] if axis == 0 else lab[:, 1:]
        sel = (a != b) & (a > 0) & (b > 0)
        if not sel.any():
            continue
        As.append(np.minimum(a[sel], b[sel]))
        Bs.append(np.maximum(a[sel], b[sel]))
        Ds.append(np.linalg.norm(pa[sel] - pb[sel], axis=-1))
        Zs.append(np.minimum(pa[sel][:, 2], pb[sel][:, 2]))
        Cs.append(np.linalg.norm(ca[sel] - cb[sel], axis=-1))
    if not As:
        e = np.zeros(0)
        return np.zeros((0, 2), np.int64), e, e, e, e
    A, B, D, Z, C = (np.concatenate(v) for v in (As, Bs, Ds, Zs, Cs))
    key = A.astype(np.int64) * (int(labels.max()) + 1) + B
    order = np.argsort(key, kind="stable")
    key, D, Z, C, A, B = key[order], D[order], Z[order], C[order], A[order], B[order]
    _, starts = np.unique(key, return_index=True)
    ends = np.append(starts[1:], len(key))
    pairs = np.stack([A[starts], B[starts]], axis=1)
    spans = list(zip(starts.tolist(), ends.tolist(), strict=True))
    gaps = np.array([np.median(D[s:e]) for s, e in spans])
    zs = np.array([np.median(Z[s:e]) for s, e in spans])
    across = np.array([np.median(C[s:e]) for s, e in spans])
    return pairs, gaps, zs, (ends - starts).astype(float), across


class _PieceStats:
    """Per piece (index 1..m): pixel count, median colour, image bounds, median depth."""

    def __init__(
        self,
        labels: np.ndarray,
        m: int,
        height: np.ndarray,
        lab: np.ndarray,
        zf: np.ndarray,
        fx: float,
    ):
        flat = labels.ravel()
        self.fx = fx
        self.count = np.bincount(flat, minlength=m + 1).astype(float)
        ys, xs = np.indices(labels.shape)
        big = np.iinfo(np.int32).max
        self.x0 = np.full(m + 1, big)
        self.y0 = np.full(m + 1, big)
        self.x1 = np.full(m + 1, -1)
        self.y1 = np.full(m + 1, -1)
        np.minimum.at(self.x0, flat, xs.ravel())
        np.minimum.at(self.y0, flat, ys.ravel())
        np.maximum.at(self.x1, flat, xs.ravel())
        np.maximum.at(self.y1, flat, ys.ravel())
        order = np.argsort(flat, kind="stable")
        starts = np.searchsorted(flat[order], np.arange(m + 2))
        labf = lab.reshape(-1, 3)
        zr = zf.ravel()
        self.colour = np.zeros((m + 1, 3))
        self.z = np.zeros(m + 1)
        for k in range(1, m + 1):
            idx = order[starts[k] : starts[k + 1]]
            self.colour[k] = np.median(labf[idx], axis=0)
            self.z[k] = np.median(zr[idx])


class _Groups:
    """Union-find over pieces, keeping each group's support, image bounds and depth."""

    def __init__(self, m: int, supported: np.ndarray, pc: _PieceStats):
        self.parent = np.arange(m + 1)
        self.supported = supported.copy()
        self.box = np.stack([pc.x0, pc.y0, pc.x1, pc.y1], axis=1).astype(float)
        self.z = pc.z.copy()
        self.count = pc.count.copy()
        self.fx = pc.fx

    def find(self, a: int) -> int:
        p = self.parent
        while p[a] != a:
            p[a] = p[p[a]]
            a = int(p[a])
        return a

    def union(self, a: int, b: int) -> None:
        ra, rb = self.find(a), self.find(b)
        if ra == rb:
            return
        self.parent[rb] = ra
        self.supported[ra] |= self.supported[rb]
        ba, bb = self.box[ra], self.box[rb]
        self.box[ra] = [min(ba[0], bb[0]), min(ba[1], bb[1]), max(ba[2], bb[2]), max(ba[3], bb[3])]
        n = self.count[ra] + self.count[rb]
        self.z[ra] = (self.z[ra] * self.count[ra] + self.z[rb] * self.count[rb]) / max(n, 1)
        self.count[ra] = n

    def roots(self) -> list[int]:
        return sorted({self.find(k) for k in range(1, len(self.parent))})

    def extent(self, g: int, smaller: bool = False) -> float:
        """The group's larger (``smaller``: smaller) image extent [m] at its depth."""
        x0, y0, x1, y1 = self.box[g]
        pick = min if smaller else max
        return float(pick(x1 - x0 + 1, y1 - y0 + 1) * self.z[g] / self.fx)

    def mask(self, labels: np.ndarray, g: int) -> np.ndarray:
        roots = np.array([self.find(k) for k in range(len(self.parent))])
        return (roots[labels] == g) & (labels > 0)


def _sample(P: np.ndarray, mask: np.ndarray, n: int = 150) -> np.ndarray | None:
    """Up to ``n`` evenly spaced camera-frame points (k, 3) of a mask (None if empty)."""
    pts = P[mask]
    pts = pts[np.isfinite(pts).all(axis=1)]
    if len(pts) == 0:
        return None
    step = max(1, len(pts) // n)
    return pts[::step].astype(np.float64)


def _min_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Smallest distance between two point sets (k, 3), (l, 3)."""
    d2 = ((a[:, None, :] - b[None, :, :]) ** 2).sum(-1)
    return float(np.sqrt(d2.min()))
