"""The detection lattice: every frame's detections, padded into arrays.

Frames carry different numbers of detections; the lattice pads them to the
largest count ``D`` (``valid`` marks the real ones) and adds one more state per
tracker, ``D`` = "unseen".  Padded entries score ``-inf`` in every tracker, so
they are never chosen.  Features a predicate reads off one detection (height
above the table, velocity) are computed here once, vectorised over time.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.recording.types import COLOURS, DETECTOR_CLASSES, SIZES, FrameDetections
from tgg_cli.scene import TABLE_TOP_Z

HAND = DETECTOR_CLASSES.index("hand")


@dataclass
class DetectionLattice:
    """Detections of ``T`` frames padded to ``D`` per frame.

    t : array, shape (T,) — frame times [s]
    valid : array, shape (T, D), bool
    centre, extent : arrays, shape (T, D, 3) — world frame [m]
    cls : array, shape (T, D, 5) — P(class) in DETECTOR_CLASSES order
    colour : array, shape (T, D, 3) — P(colour) in COLOURS order
    size : array, shape (T, D, 2) — P(size) in SIZES order
    score : array, shape (T, D) — P(object or hand)
    velocity : array, shape (T, D, 3) — [m/s], from the most similar detection
        about ``velocity_lag`` seconds earlier (0 where none is close)
    """

    t: np.ndarray
    valid: np.ndarray
    centre: np.ndarray
    extent: np.ndarray
    cls: np.ndarray
    colour: np.ndarray
    size: np.ndarray
    score: np.ndarray
    velocity: np.ndarray

    @property
    def n_frames(self) -> int:
        return int(self.t.shape[0])

    @property
    def n_detections(self) -> int:
        return int(self.valid.shape[1])

    @property
    def n_states(self) -> int:
        """Tracker states: one per detection slot plus "unseen"."""
        return self.n_detections + 1

    @property
    def bottom_height(self) -> np.ndarray:
        """Height of each detection's bottom above the table top [m], shape (T, D)."""
        return self.centre[..., 2] - 0.5 * self.extent[..., 2] - TABLE_TOP_Z

    def slice(self, t0: int, t1: int) -> DetectionLattice:
        """Frames t0..t1-1 (views, no copy)."""
        return DetectionLattice(*(getattr(self, f)[t0:t1] for f in (
            "t", "valid", "centre", "extent", "cls", "colour", "size", "score", "velocity")))

    @classmethod
    def from_frames(cls, frames: Sequence[FrameDetections] | DetectionLattice,
                    velocity_lag: float = 0.2) -> DetectionLattice:
        """Pad a sequence of frames (sorted by time) into a lattice."""
        if isinstance(frames, DetectionLattice):
            return frames
        T = len(frames)
        if T == 0:
            raise InputError("no frames to ground over")
        counts = np.fromiter((len(f.detections) for f in frames), dtype=np.int64, count=T)
        D = max(1, int(counts.max()))
        t = np.fromiter((f.t for f in frames), dtype=float, count=T)
        if np.any(np.diff(t) < 0):
            raise InputError("frames are not in time order")
        n = int(counts.sum())
        flat_c = np.empty((n, 3))
        flat_e = np.empty((n, 3))
        flat_cls = np.zeros((n, len(DETECTOR_CLASSES)))
        flat_col = np.zeros((n, len(COLOURS)))
        flat_size = np.zeros((n, len(SIZES)))
        flat_s = np.empty(n)
        i = 0
        for f in frames:
            for d in f.detections:
                flat_c[i] = d.centre
                flat_e[i] = d.extent
                flat_cls[i] = [d.cls.get(c, 0.0) for c in DETECTOR_CLASSES]
                flat_col[i] = [d.colour.get(c, 0.0) for c in COLOURS]
                flat_size[i] = [d.size.get(c, 0.0) for c in SIZES]
                flat_s[i] = d.score
                i += 1
        row = np.repeat(np.arange(T), counts)
        col = np.arange(n) - np.repeat(np.cumsum(counts) - counts, counts)
        valid = np.zeros((T, D), bool)
        valid[row, col] = True

        def pad(flat: np.ndarray, fill: float) -> np.ndarray:
            out = np.full((T, D) + flat.shape[1:], fill)
            out[row, col] = flat
            return out

        centre = pad(flat_c, 0.0)
        lat = cls(t, valid, centre, pad(flat_e, 0.0), pad(flat_cls, 0.0), pad(flat_col, 0.0),
                  pad(flat_size, 0.0), pad(flat_s, 0.0), np.zeros_like(centre))
        lat.velocity = estimate_velocity(lat, velocity_lag)
        return lat


def estimate_velocity(lat: DetectionLattice, lag: float = 0.2, gate: float = 0.25,
                      appearance_weight: float = 0.15) -> np.ndarray:
    """Velocity of every detection from its most similar detection ``lag`` s earlier.

    Similarity = 3-D distance + ``appearance_weight`` * (1 - class agreement);
    no velocity (0) when the best match is farther than ``gate`` metres.
    Returns an array, shape (T, D, 3) [m/s].
    """
    T, D = lat.valid.shape
    prev = np.searchsorted(lat.t, lat.t - lag, side="right") - 1
    prev = np.clip(prev, 0, None)
    prev = np.minimum(prev, np.arange(T) - 1)
    ok_t = prev >= 0
    prev = np.clip(prev, 0, None)
    vel = np.zeros((T, D, 3))
    chunk = 8192
    for a in range(0, T, chunk):
        b = min(T, a + chunk)
        p = prev[a:b]
        c_now, c_prev = lat.centre[a:b], lat.centre[p]
        dist = np.linalg.norm(c_now[:, :, None, :] - c_prev[:, None, :, :], axis=-1)
        agree = np.einsum("tdc,tec->tde", lat.cls[a:b], lat.cls[p])
        cost = dist + appearance_weight * (1.0 - agree)
        cost = np.where(lat.valid[p][:, None, :], cost, np.inf)
        j = cost.argmin(axis=2)                                        # (Tc, D)
        best_dist = np.take_along_axis(dist, j[:, :, None], axis=2)[..., 0]
        matched = np.take_along_axis(c_prev, j[:, :, None].repeat(3, axis=2), axis=1)
        dt = (lat.t[a:b] - lat.t[p])[:, None, None]
        good = (ok_t[a:b, None] & lat.valid[a:b] & (best_dist < gate))[..., None] & (dt > 0)
        vel[a:b] = np.where(good, (c_now - matched) / np.where(dt > 0, dt, 1.0), 0.0)
    return vel
