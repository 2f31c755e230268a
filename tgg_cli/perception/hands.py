"""The person's hand in a real frame: skin (or a sleeve) where depth shows an arm reaching
in over the table.

A hand is reported only when three things hold together:

1. **Raised** — a connected region (work image, 8-connected) of points at least
   ``min_height`` above the table plane.
2. **Reaching in** — the region comes from outside the table: at least
   ``min_outside`` of its feet lie beyond the table's visible hull (the person stands
   beside or behind the table), or it touches the image border; and at least
   ``min_inside`` of them lie over the table (it reaches in).  An object standing on
   the table does neither.
3. **Skin** — over the table, enough of it (``min_skin`` of its pixels there, and a
   patch ``min_hand`` .. ``max_hand`` metres across) is skin-coloured: CIELAB hue
   between ``skin_hue`` degrees, chroma between ``skin_chroma`` and lightness above
   ``skin_lightness`` (after the frame's white balance).  The arm may be in a
   sleeve of any colour: the sleeve is the depth evidence of step 2, the skin that of
   the hand itself.

The hand's box is that of its part over the table.  A table with nobody at it has no
region that reaches in, so no hand.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from tgg_cli.perception.table import Table


@dataclass
class Hand:
    """A found hand: its pixels (work image mask), and how sure the finder is."""

    mask: np.ndarray
    score: float


class HandFinder:
    """Finds the person's hand (module doc); lengths in metres, angles in degrees."""

    def __init__(
        self,
        min_height: float = 0.03,
        max_height: float = 0.8,
        min_outside: float = 0.15,
        min_inside: float = 0.1,
        min_skin: float = 0.25,
        min_hand: float = 0.04,
        max_hand: float = 0.3,
        skin_hue: tuple[float, float] = (20.0, 80.0),
        skin_chroma: tuple[float, float] = (10.0, 45.0),
        skin_lightness: float = 35.0,
        min_pixels: int = 30,
    ):
        self.min_height = min_height
        self.max_height = max_height
        self.min_outside = min_outside
        self.min_inside = min_inside
        self.min_skin = min_skin
        self.min_hand = min_hand
        self.max_hand = max_hand
        self.skin_hue = skin_hue
        self.skin_chroma = skin_chroma
        self.skin_lightness = skin_lightness
        self.min_pixels = min_pixels

    def skin(self, lab: np.ndarray) -> np.ndarray:
        """Skin-coloured pixels of a CIELAB image (..., 3) -> bool (...)."""
        L, a, b = lab[..., 0], lab[..., 1], lab[..., 2]
        C = np.hypot(a, b)
        h = np.degrees(np.arctan2(b, a)) % 360.0
        return (
            (h >= self.skin_hue[0])
            & (h <= self.skin_hue[1])
            & (C >= self.skin_chroma[0])
            & (C <= self.skin_chroma[1])
            & (L >= self.skin_lightness)
        )

    def find(
        self,
        points: np.ndarray,
        height: np.ndarray,
        lab: np.ndarray,
        table: Table,
        fx: float,
        feet: np.ndarray | None = None,
    ) -> list[Hand]:
        """The hands in one work image.

        points : array, shape (h, w, 3) camera frame; height : array, shape (h, w) [m];
        lab : array, shape (h, w, 3) white-balanced CIELAB; fx : the work image's focal
        length [px]; feet : the points' :meth:`Table.plane_coords`, when computed.
        """
        with np.errstate(invalid="ignore"):
            raised = (height > self.min_height) & (height < self.max_height)
        raised &= np.isfinite(height)
        if not raised.any():
            return []
        inside = table.on_table(points, margin=0.0, feet=feet)
        n, lab_img, stats, _ = cv2.connectedComponentsWithStats(raised.view(np.uint8), 8)
        h, w = raised.shape
        skin = self.skin(lab)
        out: list[Hand] = []
        for k in range(1, n):
            x, y, bw, bh, area = stats[k]
            if area < self.min_pixels:
                continue
            m = lab_img == k
            ins = m & inside
            n_in = int(ins.sum())
            share_out = 1.0 - n_in / area
            border = x == 0 or y == 0 or x + bw >= w or y + bh >= h
            if n_in < self.min_inside * area or not (share_out >= self.min_outside or border):
                continue
            sk = ins & skin
            if sk.sum() < max(self.min_pixels // 2, self.min_skin * n_in):
                continue
            ys, xs = np.nonzero(sk)
            z = float(np.nanmedian(points[..., 2][sk]))
            across = max(xs.max() - xs.min() + 1, ys.max() - ys.min() + 1) * z / fx
            if not self.min_hand <= across <= self.max_hand:
                continue
            # the hand: the skin patch and what joins it over the table
            hand = cv2.dilate(sk.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool) & ins
            score = float(min(1.0, sk.sum() / max(n_in, 1) + 0.5))
            out.append(Hand(hand, score))
        return out
