"""Window features: colour histograms of the foreground plus a few shape and depth cues.

The paper (§4) recognised objects with "a binary SVM with colour histogram
features".  A colour histogram alone cannot tell a red apple from a red cup, so
each window's vector also carries cues the depth image gives for free: metric
width and height, height above the table, depth spread, and coarse 3x3 grids of
foreground occupancy and height (the object's silhouette and profile).

A can (closed cylinder) and a cup (open cylinder) have the same colour, silhouette
and height profile (in the rendered depth a cup's inside does not read lower than
its rim).  What differs is the *top*: seen from the head camera, a can's lid is a
flat disc that faces the light and renders near white (value ~250), a cup's top is
its shaded inside (value ~120, like its sides).  The *lid* cues (rgbd only) are the
mean HSV value of the foreground in the window's top-centre cell (top third of the
rows, middle half of the columns), the window's overall mean value, and the log
ratio of the top-centre value to that of the window's lower half (the side), which
does not depend on the light level.  One more integral image (value of the
foreground pixels) gives them for a few look-ups per window.

All per-window moments come from integral images, so the cost per window is a
few table look-ups plus one ``bincount`` for the histogram.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from tgg_cli.scene import Intrinsics

# histogram layout: 18 hue bins (10 OpenCV hue units each, the first centred on red)
# x 2 saturation levels + 3 achromatic value bins
N_HUE, SAT_SPLIT, ACHROMATIC_SAT = 18, 130, 50
N_HIST = N_HUE * 2 + 3
_GRID = 3

HIST_NAMES = tuple(f"hist{i}" for i in range(N_HIST))
RGBD_NAMES = (
    HIST_NAMES
    + (
        "fill",
        "spill",
        "log_aspect",
        "width_m",
        "height_m",
        "mean_h",
        "std_h",
        "top_h",
        "std_z",
        "std_x",
        "log_width_m",
        "log_top_h",
    )
    + tuple(f"occ{i}" for i in range(_GRID * _GRID))
    + tuple(f"prof{i}" for i in range(_GRID * _GRID))
    + ("lid_v", "mean_v", "lid_side_v")
)
LID_NAMES = ("lid_v", "mean_v", "lid_side_v")  # the lid cues (rgbd only; see module doc)
RGB_NAMES = (
    HIST_NAMES
    + ("fill", "spill", "log_aspect", "rel_w", "rel_h")
    + tuple(f"occ{i}" for i in range(_GRID * _GRID))
)


_HUE_BIN = (((np.arange(180) + 5) % 180) * N_HUE // 180).astype(np.uint8)  # hue -> hue bin
_LUT_H2 = np.zeros(256, np.uint8)
_LUT_H2[:180] = _HUE_BIN * 2
_LUT_V_BIN = (N_HUE * 2 + np.minimum(np.arange(256) // 86, 2)).astype(np.uint8)
_DARK_V = 35


def pixel_bins(hsv: np.ndarray) -> np.ndarray:
    """Histogram bin of every pixel (foreground or not).

    hsv : array, shape (H, W, 3), uint8 (OpenCV HSV, hue 0..179).
    Returns bins : array, shape (H, W), uint8 in [0, N_HIST): hue bin * 2 + (saturation
    high), or, for grey/dark pixels, ``2 N_HUE`` + value bin (dark, mid, light).
    """
    h, s, v = cv2.split(np.ascontiguousarray(hsv))
    # thresholds and comparisons (vectorised in OpenCV) where a table look-up is not
    # needed; results written into two reused buffers (fresh arrays are cold in cache)
    chroma = cv2.LUT(h, _LUT_H2)
    t = cv2.threshold(s, SAT_SPLIT - 1, 1, cv2.THRESH_BINARY)[1]
    cv2.add(chroma, t, dst=chroma)  # hue bin * 2 + high
    achrom = cv2.compare(s, ACHROMATIC_SAT, cv2.CMP_LT)  # 0 / 255
    cv2.bitwise_or(achrom, cv2.compare(v, _DARK_V, cv2.CMP_LT, dst=t), dst=achrom)
    cv2.bitwise_and(chroma, cv2.bitwise_not(achrom, dst=t), dst=chroma)
    cv2.bitwise_and(cv2.LUT(v, _LUT_V_BIN, dst=t), achrom, dst=t)
    return cv2.bitwise_or(chroma, t, dst=chroma)


def hist_bins(hsv: np.ndarray, fg: np.ndarray, bins: np.ndarray | None = None) -> np.ndarray:
    """Histogram bin of every pixel, 255 for background.

    hsv : array, shape (H, W, 3), uint8; fg : array, shape (H, W), bool.
    bins : :func:`pixel_bins` of ``hsv`` when already computed.
    Returns bins : array, shape (H, W), uint8 in [0, N_HIST) or 255.
    """
    b = pixel_bins(hsv) if bins is None else bins
    background = cv2.bitwise_not(fg.view(np.uint8) * np.uint8(255))
    return cv2.bitwise_or(b, background)


@dataclass
class FrameFeatures:
    """Per-frame integral images from which every window's features are read.

    Build with :meth:`build`; ``features(boxes)`` gives the matrix.
    """

    bins: np.ndarray  # (H, W) uint8 histogram bin, 255 = background
    integs: tuple[np.ndarray, ...]  # per moment channel (fg, h, h^2, z, z^2, x, x^2, v;
    # fg only without depth): (H+1, W+1) integral (int32
    # for the fg count and the value v, else float32)
    shape: tuple[int, int]
    fx: float
    fy: float
    has_depth: bool
    image_shape: tuple[int, int]  # the full image's (H, W) (the arrays may be a crop)
    z_ref: float = 0.0  # the z and x channels hold z - z_ref, x - x_ref [m]
    x_ref: float = 0.0

    @classmethod
    def build(
        cls,
        hsv: np.ndarray,
        fg: np.ndarray,
        z_m: np.ndarray | None,
        height: np.ndarray | None,
        intrinsics: Intrinsics,
        image_shape: tuple[int, int] | None = None,
        bins: np.ndarray | None = None,
    ) -> FrameFeatures:
        """hsv (H, W, 3) uint8; fg (H, W) bool; z_m, height (H, W) float32 [m] or None
        (finite everywhere: 0 depth for no reading).

        The arrays may be a crop: ``intrinsics`` are then the crop's (principal point
        shifted) and ``image_shape`` the full image's (H, W), for relative sizes.
        ``bins`` : :func:`pixel_bins` of ``hsv`` when already computed.
        """
        H, W = fg.shape
        fg8 = np.ascontiguousarray(fg).view(np.uint8)
        # one integral per channel (several times cheaper than merging them into one
        # multi-channel image first); the pixel count exactly, as int32
        integs = [cv2.integral(fg8)]
        z_ref = x_ref = 0.0
        if z_m is not None and height is not None:
            # z_m, height must be finite (0 for no reading); background pixels are zeroed.
            # Float32 integrals (3x cheaper than float64, half the memory): heights are
            # small; depth and lateral position are taken relative to their frame means
            # (z_ref, x_ref), so that the window variances do not cancel out
            # few, reused temporaries: fresh full-crop arrays are cold in the cache
            x_ray = (np.arange(W, dtype=np.float32) - np.float32(intrinsics.cx)) / np.float32(
                intrinsics.fx
            )
            z_ref = float(cv2.mean(z_m, mask=fg8)[0])
            xx = z_m * x_ray[None, :]
            x_ref = float(cv2.mean(xx, mask=fg8)[0])
            c = cv2.bitwise_and(height, height, mask=fg8)  # 0 off the foreground
            sq = np.empty_like(c)
            for i in range(3):
                if i == 1:  # masked writes into c leave its zeros off the foreground
                    cv2.subtract(z_m, z_ref, dst=c, mask=fg8, dtype=cv2.CV_32F)
                elif i == 2:
                    cv2.subtract(xx, x_ref, dst=c, mask=fg8, dtype=cv2.CV_32F)
                integs.append(cv2.integral(c, sdepth=cv2.CV_32F))
                integs.append(cv2.integral(cv2.multiply(c, c, dst=sq), sdepth=cv2.CV_32F))
            # HSV value of the foreground pixels (the lid cues); int32 holds 255 H W
            v = cv2.extractChannel(np.ascontiguousarray(hsv), 2)
            integs.append(cv2.integral(cv2.bitwise_and(v, v, mask=fg8)))
        integs = tuple(integs)
        return cls(
            hist_bins(hsv, fg, bins),
            integs,
            (H, W),
            float(intrinsics.fx),
            float(intrinsics.fy),
            z_m is not None,
            image_shape if image_shape is not None else (H, W),
            z_ref,
            x_ref,
        )

    @property
    def bins_capped(self) -> np.ndarray:
        """``bins`` with the background (255) as bin ``N_HIST``, cached."""
        b = self.__dict__.get("_bins_capped")
        if b is None:
            b = self.__dict__["_bins_capped"] = cv2.min(self.bins, N_HIST)
        return b

    def _corners(self, x0, y0, x1, y1) -> np.ndarray:
        """Flat indices into the integral images of the corners of rectangles, shape (4, n):
        (x1, y1), (x1, y0), (x0, y1), (x0, y0)."""
        W1 = self.shape[1] + 1
        r0, r1 = np.asarray(y0) * W1, np.asarray(y1) * W1
        return np.stack([r1 + x1, r0 + x1, r1 + x0, r0 + x0])

    def _corner_sums(self, idx: np.ndarray, channel: int) -> np.ndarray:
        """Sums of one channel over the rectangles of :meth:`_corners` (columns of
        ``idx``), in the channel's own type, shape (n,)."""
        t = self.integs[channel].ravel().take(idx)
        return t[0] - t[1] - t[2] + t[3]

    def features(self, boxes: np.ndarray) -> np.ndarray:
        """Feature matrix for windows.

        boxes : array, shape (n, 4), int, x0, y0, x1, y1 (exclusive).
        Returns X : array, shape (n, len(RGBD_NAMES)) with depth, else (n, len(RGB_NAMES)).
        """
        boxes = np.asarray(boxes, np.int64).reshape(-1, 4)
        n = len(boxes)
        if n == 0:
            return np.zeros((0, len(RGBD_NAMES if self.has_depth else RGB_NAMES)))
        H, W = self.shape
        x0, y0, x1, y1 = (boxes[:, i] for i in range(4))
        w = np.maximum(x1 - x0, 1).astype(np.float64)
        h = np.maximum(y1 - y0, 1).astype(np.float64)
        hist = self._histograms(x0, y0, x1, y1)
        # every rectangle whose sums a feature needs, for one corner look-up per channel:
        # [lid cell, lower half] (depth only) | windows | 3x3 cells | windows + margin
        # 3x3 grids: cell c of a row spans [gx_c, max(gx_{c+1}, gx_c + 1))
        k = np.arange(_GRID + 1)
        gx = x0[:, None] + (w[:, None] * k[None, :] / _GRID).astype(np.int64)
        gy = y0[:, None] + (h[:, None] * k[None, :] / _GRID).astype(np.int64)
        gx[:, _GRID], gy[:, _GRID] = x1, y1
        xs, ys = gx[:, :_GRID], gy[:, :_GRID]
        xe, ye = np.maximum(gx[:, 1:], xs + 1), np.maximum(gy[:, 1:], ys + 1)
        cell = (n, _GRID, _GRID)  # window, row, column
        cx0, cy0, cx1, cy1 = (
            np.broadcast_to(a, cell).ravel()
            for a in (xs[:, None, :], ys[:, :, None], xe[:, None, :], ye[:, :, None])
        )
        # foreground just outside the window: the window should hold the whole object
        # (np.minimum / np.maximum: np.clip's values at a fraction of its overhead)
        mx = np.ceil(w * 0.25).astype(np.int64)
        my = np.ceil(h * 0.25).astype(np.int64)
        ex0, ey0 = np.maximum(x0 - mx, 0), np.maximum(y0 - my, 0)
        ex1, ey1 = np.minimum(x1 + mx, W), np.minimum(y1 + my, H)
        rects = [[x0, cx0, ex0], [y0, cy0, ey0], [x1, cx1, ex1], [y1, cy1, ey1]]
        a = 0  # where the windows start
        if self.has_depth:
            # lid cues: the top-centre cell (rows [y0, y0 + h/3), columns
            # [x0 + w/4, x1 - w/4)) and the lower half of each window
            qx = (w // 4).astype(np.int64)
            lx0, lx1 = x0 + qx, np.minimum(np.maximum(x1 - qx, x0 + qx + 1), W)
            ly1 = np.minimum(y0 + np.maximum((h // 3).astype(np.int64), 1), H)
            sy0 = np.minimum(np.maximum(y0 + (h // 2).astype(np.int64), 0), np.maximum(y1 - 1, 0))
            for r, (lid, side) in zip(
                rects, ((lx0, x0), (y0, sy0), (lx1, x1), (ly1, y1)), strict=True
            ):
                r[:0] = [lid, side]
            a = 2 * n
        idx = self._corners(*(np.concatenate(r) for r in rects))
        c_win, c_cells = slice(a, a + n), slice(a + n, a + 10 * n)
        count = self._corner_sums(idx, 0).astype(np.float64)
        cnt = count[c_win]
        safe = np.maximum(cnt, 1.0)
        hist = np.sqrt(hist / safe[:, None])
        fill = cnt / (w * h)
        spill = np.minimum(np.maximum((count[a + 10 * n :] - cnt) / safe, 0), 3)
        log_aspect = np.log(w / h)
        area = np.maximum(
            np.diff(gy, axis=1)[:, :, None] * np.diff(gx, axis=1)[:, None, :], 1
        ).reshape(n, -1)
        cells = count[c_cells].reshape(n, -1)
        occ = cells / area
        if not self.has_depth:
            IH, IW = self.image_shape
            return np.column_stack([hist, fill, spill, log_aspect, w / IW, h / IH, occ])
        # the height channel over windows and cells; the others over the windows; the
        # value channel over the lid rectangles and the windows
        hs = self._corner_sums(idx[:, a : a + 10 * n], 1).astype(np.float64)
        S = [hs[:n]] + [self._corner_sums(idx[:, c_win], c).astype(np.float64) for c in range(2, 7)]
        vs = self._corner_sums(idx[:, : 3 * n], 7).astype(np.float64)
        prof_sum = np.where(cells > 0, hs[n:].reshape(n, -1) / np.maximum(cells, 1), 0)
        mean_h = S[0] / safe
        std_h = np.sqrt(np.maximum(S[1] / safe - mean_h**2, 0))
        mean_dz = S[2] / safe
        std_z = np.sqrt(np.maximum(S[3] / safe - mean_dz**2, 0))
        mean_z = mean_dz + self.z_ref
        mean_dx = S[4] / safe
        std_x = np.sqrt(np.maximum(S[5] / safe - mean_dx**2, 0))
        width_m = w * mean_z / self.fx
        height_m = h * mean_z / self.fy
        top_h = mean_h + 1.7 * std_h
        prof = np.minimum(np.maximum(prof_sum / np.maximum(top_h, 0.005)[:, None], 0), 2)
        # lid cues: mean value (HSV V / 255) of the foreground in the top-centre cell and
        # in the lower half
        mean_v = vs[2 * n :] / (255.0 * safe)
        lid_n, side_n = count[:n], count[n : 2 * n]
        lid_v = np.where(lid_n > 0, vs[:n] / (255.0 * np.maximum(lid_n, 1)), mean_v)
        side_v = np.where(side_n > 0, vs[n : 2 * n] / (255.0 * np.maximum(side_n, 1)), mean_v)
        lid_side_v = np.log((lid_v + 0.02) / (side_v + 0.02))
        empty = cnt < 1
        for arr in (
            mean_h,
            std_h,
            top_h,
            std_z,
            std_x,
            width_m,
            height_m,
            mean_v,
            lid_v,
            lid_side_v,
        ):
            arr[empty] = 0
        return np.column_stack(
            [
                hist,
                fill,
                spill,
                log_aspect,
                width_m,
                height_m,
                mean_h,
                std_h,
                top_h,
                std_z,
                std_x,
                np.log(np.maximum(width_m, 0.005)),
                np.log(np.maximum(top_h, 0.005)),
                occ,
                prof,
                lid_v,
                mean_v,
                lid_side_v,
            ]
        )

    def _histograms(self, x0, y0, x1, y1) -> np.ndarray:
        """Colour histogram counts of the foreground pixels of each window, shape (n, N_HIST).

        One histogram over all windows' pixels: background (255) counts in an extra bin
        N_HIST, dropped; window i's bins are offset by (N_HIST + 1) i.  The offset bins fit
        in uint16, whose histogram ``cv2.calcHist`` counts several times faster than
        ``np.bincount`` (counts exact in its float32 up to 2^24 pixels).
        """
        H, W = self.shape
        n = len(x0)
        n_bins = (N_HIST + 1) * n
        bins = self.bins_capped
        parts = [
            bins[a:b, c:d].ravel()
            for a, b, c, d in zip(y0.tolist(), y1.tolist(), x0.tolist(), x1.tolist(), strict=True)
        ]
        sizes = np.maximum(np.minimum(y1, H) - np.minimum(y0, H), 0) * np.maximum(
            np.minimum(x1, W) - np.minimum(x0, W), 0
        )
        if n_bins >= 2**16 or sizes.sum() >= 2**24 or sizes.sum() == 0:
            flat = np.concatenate(parts).astype(np.int64)
            flat += np.repeat(np.arange(n, dtype=np.int64) * (N_HIST + 1), sizes)
            hist = np.bincount(flat, minlength=n_bins)
        else:
            flat = np.concatenate(parts).astype(np.uint16)
            flat += np.repeat(np.arange(n, dtype=np.uint16) * np.uint16(N_HIST + 1), sizes)
            hist = cv2.calcHist([flat.reshape(1, -1)], [0], None, [n_bins], [0, n_bins])
        return hist.reshape(n, N_HIST + 1)[:, :N_HIST]
