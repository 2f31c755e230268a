"""Stacked objects: telling an object that stands on another from a part of one object.

When an object stands on another (a box on a box, a lime on a box), its window
nests inside the lower object's window in the image.  Image boxes alone cannot
tell that apart from a window on a *part* of one object (the top face of a box,
the upper half of a cup), which non-maximum suppression must remove.  The height
above the table can:

* the lower object's visible top face is a **plateau** — many pixels at one
  height ``h_p``, some of them beside or behind the upper object in the image
  (on image rows above the upper window's bottom edge);
* the upper object's pixels **stand clearly above** the plateau.

A window on the top face of a single box has no pixels above its plateau; a
window on the upper half of a cup has no plateau beside it (the rest of the cup
lies below it in the image and slopes down to the table).

:func:`plateau_under` runs that test on one (outer, inner) pair of windows and
returns ``h_p``; :class:`Layer` records, per detection, which heights belong to it
(the lower object keeps what is at most ``h_p + split_margin``; the upper object
what stands above that, and it stands on the plateau rather than on the table).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Layer:
    """Heights above the table [m] that belong to one detection's object.

    lo, hi : pixels with ``lo < height <= hi`` are the object's (the window holds
        other objects' pixels too when objects stand on one another).
    base : the height of what it stands on (0 = the table; a plateau for an object
        standing on another one).
    """

    lo: float = -np.inf
    hi: float = np.inf
    base: float = 0.0


FULL = Layer()


class StackTest:
    """Decides whether an inner window is an object standing on the outer one.

    Parameters
    ----------
    plateau_quantile : the plateau height ``h_p`` is this quantile of the heights of
        the outer window's foreground outside the inner window.
    plateau_band : pixels within this of ``h_p`` [m] are on the plateau.
    min_plateau_px, min_plateau_share : the plateau beside/behind the inner window
        (ring pixels on rows above the inner window's bottom) needs at least this many
        pixels and this share of the ring's pixels.
    rise : inner pixels more than this above ``h_p`` [m] stand on the plateau.
    min_rise_share : at least this share of the inner window's foreground must.
    min_top : the inner object's top (95 % height) at least this above ``h_p`` [m].
    min_plateau_height : the plateau is at least this high above the table [m] (it is
        an object's top face, not the table).
    split_margin : the lower object owns heights up to ``h_p + split_margin`` [m].
    """

    def __init__(
        self,
        plateau_quantile: float = 0.9,
        plateau_band: float = 0.01,
        min_plateau_px: int = 8,
        min_plateau_share: float = 0.1,
        rise: float = 0.015,
        min_rise_share: float = 0.4,
        min_top: float = 0.025,
        min_plateau_height: float = 0.02,
        split_margin: float = 0.01,
    ):
        self.plateau_quantile = plateau_quantile
        self.plateau_band = plateau_band
        self.min_plateau_px = min_plateau_px
        self.min_plateau_share = min_plateau_share
        self.rise = rise
        self.min_rise_share = min_rise_share
        self.min_top = min_top
        self.min_plateau_height = min_plateau_height
        self.split_margin = split_margin

    def plateau_under(
        self, outer: np.ndarray, inner: np.ndarray, fg: np.ndarray, height: np.ndarray
    ) -> float | None:
        """The plateau height ``h_p`` [m] the inner window's object stands on, or None.

        outer, inner : (4,) int windows x0, y0, x1, y1 (crop coordinates), the inner
            one mostly inside the outer one.
        fg : array, shape (H, W), bool foreground; height : array, shape (H, W),
            float32 height above the table [m] (valid where fg).
        Returns None when the inner window is not an object standing on the outer one.
        """
        ox0, oy0, ox1, oy1 = (int(v) for v in outer)
        ix0, iy0, ix1, iy1 = (int(v) for v in inner)
        ix0, iy0 = max(ix0, ox0), max(iy0, oy0)
        ix1, iy1 = min(ix1, ox1), min(iy1, oy1)
        if ix1 <= ix0 or iy1 <= iy0:
            return None
        f = fg[oy0:oy1, ox0:ox1]
        h = height[oy0:oy1, ox0:ox1]
        ring = f.copy()
        ring[iy0 - oy0 : iy1 - oy0, ix0 - ox0 : ix1 - ox0] = False
        hr = h[ring]
        if len(hr) < self.min_plateau_px:
            return None
        k = int(self.plateau_quantile * (len(hr) - 1))
        h_p = float(np.partition(hr, k)[k])
        if h_p < self.min_plateau_height:
            return None
        # plateau pixels beside or behind the inner object (rows above its bottom edge)
        beside = ring[: iy1 - oy0]
        on = np.abs(h[: iy1 - oy0][beside] - h_p) < self.plateau_band
        n_on = int(np.count_nonzero(on))
        if n_on < max(self.min_plateau_px, self.min_plateau_share * len(hr)):
            return None
        hi = h[iy0 - oy0 : iy1 - oy0, ix0 - ox0 : ix1 - ox0][
            f[iy0 - oy0 : iy1 - oy0, ix0 - ox0 : ix1 - ox0]
        ]
        if len(hi) < self.min_plateau_px:
            return None
        if np.count_nonzero(hi > h_p + self.rise) < self.min_rise_share * len(hi):
            return None
        k = int(0.95 * (len(hi) - 1))
        if float(np.partition(hi, k)[k]) < h_p + self.min_top:
            return None
        return h_p

    def layers(
        self, boxes: np.ndarray, fg: np.ndarray, height: np.ndarray, containment: float = 0.5
    ) -> list[Layer]:
        """The :class:`Layer` of each detection, from the stacks among them.

        boxes : array, shape (n, 4), int, the kept detections' windows (crop
            coordinates); a pair is tested when the smaller window has at least
            ``containment`` of its area inside the larger one (an object on top sticks
            out above its support's window in the image).  A detection that holds another one standing on it keeps
            the heights up to the lowest such plateau (+ ``split_margin``); one that
            stands on another keeps the heights above its plateau and stands on it.
        """
        from tgg_cli.perception.windows import box_containment

        n = len(boxes)
        out = [FULL] * n
        if n < 2:
            return out
        b = np.asarray(boxes, np.int64)
        area = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
        cont = box_containment(b, b)
        hi = np.full(n, np.inf)
        lo = np.full(n, -np.inf)
        # i outer, j inner: the smaller window mostly inside the larger one
        pairs = np.argwhere((area[None, :] < area[:, None]) & (cont >= containment))
        for i, j in pairs.tolist():
            h_p = self.plateau_under(b[i], b[j], fg, height)
            if h_p is None:
                continue
            hi[i] = min(hi[i], h_p + self.split_margin)
            lo[j] = max(lo[j], h_p + self.split_margin)
        for i in range(n):
            if np.isfinite(hi[i]) or np.isfinite(lo[i]):
                base = lo[i] - self.split_margin if np.isfinite(lo[i]) else 0.0
                out[i] = Layer(float(lo[i]), float(hi[i]), float(base))
        return out
