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
from tgg_cli.recording.types import COLOUR_NAMES, DETECTOR_CLASSES, SIZES, FrameDetections
from tgg_cli.scene import TABLE_TOP_Z

HAND = DETECTOR_CLASSES.index("hand")


@dataclass
class DetectionLattice:
    """Detections of ``T`` frames padded to ``D`` per frame.

    t : array, shape (T,) — frame times [s]
    valid : array, shape (T, D), bool
    centre, extent : arrays, shape (T, D, 3) — world frame [m]
    cls : array, shape (T, D, 5) — P(class) in DETECTOR_CLASSES order
    colour : array, shape (T, D, 11) — P(colour) in COLOUR_NAMES order (the corpus
        detector names only the first three, COLOURS: the others are 0)
    size : array, shape (T, D, 2) — P(size) in SIZES order
    score : array, shape (T, D) — P(object or hand)
    velocity : array, shape (T, D, 3) — [m/s], central difference between the
        most similar detections about ``velocity_lag`` s before and after
    virtual : array, shape (T, D), bool — a coasting or held slot, not a detection
        of the frame
    held : array, shape (T, D), bool — a "held" slot (see :func:`add_held`): an
        object inside the person's hand, where the hand's detection is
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
    virtual: np.ndarray | None = None
    held: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.virtual is None:
            self.virtual = np.zeros(self.valid.shape, bool)
        if self.held is None:
            self.held = np.zeros(self.valid.shape, bool)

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
        return DetectionLattice(
            *(
                getattr(self, f)[t0:t1]
                for f in (
                    "t",
                    "valid",
                    "centre",
                    "extent",
                    "cls",
                    "colour",
                    "size",
                    "score",
                    "velocity",
                    "virtual",
                    "held",
                )
            )
        )

    def gather(self, cand: np.ndarray) -> DetectionLattice:
        """The sub-lattice of candidate detections ``cand``, shape (T, k) (-1 = none):
        slot j of frame t is detection ``cand[t, j]`` of this lattice."""
        c = np.clip(cand, 0, None)
        rows = np.arange(self.n_frames)[:, None]

        def g(a: np.ndarray) -> np.ndarray:
            return a[rows, c]

        valid = g(self.valid) & (cand >= 0)
        return DetectionLattice(
            self.t,
            valid,
            g(self.centre),
            g(self.extent),
            g(self.cls),
            g(self.colour),
            g(self.size),
            g(self.score),
            g(self.velocity),
            g(self.virtual),
            g(self.held),
        )

    @classmethod
    def from_frames(
        cls,
        frames: Sequence[FrameDetections] | DetectionLattice,
        velocity_lag: float = 0.25,
        coasting: int = 3,
        held: int = 0,
    ) -> DetectionLattice:
        """Pad a sequence of frames (sorted by time) into a lattice, with up to
        ``coasting`` virtual slots per frame for missed detections and ``held``
        slots per frame for an object inside the hand (:func:`add_held`)."""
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
        dets = [d for f in frames for d in f.detections]
        if n:
            flat_c = np.array([d.centre for d in dets], float).reshape(n, 3)
            flat_e = np.array([d.extent for d in dets], float).reshape(n, 3)
            flat_cls = np.array([[d.cls.get(c, 0.0) for c in DETECTOR_CLASSES] for d in dets])
            flat_col = np.array([[d.colour.get(c, 0.0) for c in COLOUR_NAMES] for d in dets])
            flat_size = np.array([[d.size.get(c, 0.0) for c in SIZES] for d in dets])
            flat_s = np.array([d.score for d in dets], float)
        else:
            flat_c, flat_e = np.zeros((0, 3)), np.zeros((0, 3))
            flat_cls = np.zeros((0, len(DETECTOR_CLASSES)))
            flat_col, flat_size = np.zeros((0, len(COLOUR_NAMES))), np.zeros((0, len(SIZES)))
            flat_s = np.zeros(0)
        row = np.repeat(np.arange(T), counts)
        col = np.arange(n) - np.repeat(np.cumsum(counts) - counts, counts)
        valid = np.zeros((T, D), bool)
        valid[row, col] = True

        def pad(flat: np.ndarray, fill: float) -> np.ndarray:
            out = np.full((T, D) + flat.shape[1:], fill)
            out[row, col] = flat
            return out

        centre = pad(flat_c, 0.0)
        lat = cls(
            t,
            valid,
            centre,
            pad(flat_e, 0.0),
            pad(flat_cls, 0.0),
            pad(flat_col, 0.0),
            pad(flat_size, 0.0),
            pad(flat_s, 0.0),
            np.zeros_like(centre),
        )
        lat.velocity = estimate_velocity(lat, velocity_lag)
        lat = add_coasting(lat, coasting) if coasting else lat
        return add_held(lat, held) if held else lat


def add_held(lat: DetectionLattice, n_held: int = 1) -> DetectionLattice:
    """Add "held" slots: an object carried in the person's hand.

    The detector sees a held object and the hand holding it as one "hand"
    detection, so a carried object has no detection of its own.  For each of the
    ``n_held`` best-scoring real hand detections of a frame, a virtual slot at the
    hand's place, with its motion, stands for "the object inside this hand": a
    tracker that moves onto it (where its object meets the hand) and off it again
    (where the object reappears) follows the object through the carry with its
    motion model intact, instead of through "unseen", which any object could claim.
    Its class reads "hand" (so superlatives skip it); trackers score it with their
    own held score (:class:`~tgg_cli.tracker.model.SentenceTracker`).  Returns a
    lattice with ``D + n_held`` slots.
    """
    T, D = lat.valid.shape
    H = int(n_held)
    hand = lat.valid & ~lat.virtual & (lat.cls[..., HAND] > 0.5)
    key = np.where(hand, lat.score, -np.inf)
    src = np.argsort(-key, axis=1, kind="stable")[:, :H]  # (T, H)
    ok = np.take_along_axis(hand, src, axis=1)
    rows = np.arange(T)[:, None]

    def widen(a: np.ndarray, new: np.ndarray) -> np.ndarray:
        return np.concatenate([a, new.astype(a.dtype)], axis=1)

    one_hot = np.zeros((T, H, lat.cls.shape[2]))
    one_hot[..., HAND] = 1.0
    return DetectionLattice(
        lat.t,
        widen(lat.valid, ok),
        widen(lat.centre, lat.centre[rows, src]),
        widen(lat.extent, lat.extent[rows, src]),
        widen(lat.cls, one_hot),
        widen(lat.colour, np.zeros((T, H, lat.colour.shape[2]))),
        widen(lat.size, np.zeros((T, H, lat.size.shape[2]))),
        widen(lat.score, np.where(ok, lat.score[rows, src], 0.0)),
        widen(lat.velocity, lat.velocity[rows, src]),
        widen(lat.virtual, ok),
        widen(lat.held, ok),
    )


def add_coasting(
    lat: DetectionLattice,
    n_virtual: int = 3,
    max_age: int = 8,
    gate: float = 0.06,
    decay: float = 0.7,
) -> DetectionLattice:
    """Bridge missed detections with virtual "coasting" slots.

    A detection (real or coasting, younger than ``max_age`` frames) that has no
    detection within ``gate`` metres of its constant-velocity prediction in the
    next frame continues there as a virtual detection with the same appearance
    and ``decay`` times its score (at most ``n_virtual`` per frame, the
    best-scoring first).  A tracker can then ride through a short occlusion with
    its motion model intact, instead of through "unseen", which forgets where
    the object was.  Returns a lattice with ``D + n_virtual`` slots.
    """
    T, D = lat.valid.shape
    V = int(n_virtual)
    W = D + V

    def widen(a: np.ndarray, fill: float | bool) -> np.ndarray:
        out = np.full((T, W) + a.shape[2:], fill, dtype=a.dtype)
        out[:, :D] = a
        return out

    valid, centre, extent = widen(lat.valid, False), widen(lat.centre, 0.0), widen(lat.extent, 0.0)
    cls_, colour, size = widen(lat.cls, 0.0), widen(lat.colour, 0.0), widen(lat.size, 0.0)
    score, velocity = widen(lat.score, 0.0), widen(lat.velocity, 0.0)
    virtual = np.zeros((T, W), bool)
    age = np.zeros((T, W), np.int64)
    dts = np.diff(lat.t, prepend=lat.t[0])
    slots = D + np.arange(V)
    # real detections without a real continuation, all frames at once (chunked)
    lost_real = np.zeros((T, D), bool)
    for a in range(1, T, 4096):
        b = min(T, a + 4096)
        pred = lat.centre[a - 1 : b - 1] + lat.velocity[a - 1 : b - 1] * dts[a:b, None, None]
        d2 = ((pred[:, :, None, :] - lat.centre[a:b, None, :, :]) ** 2).sum(-1)
        d2 = np.where(lat.valid[a:b, None, :], d2, np.inf)
        lost_real[a - 1 : b - 1] = lat.valid[a - 1 : b - 1] & (d2.min(axis=2) >= gate * gate)
    need = lost_real.any(axis=1)
    for t in range(1, T):
        if not (need[t - 1] or virtual[t - 1].any()):
            continue
        alive = valid[t - 1] & (age[t - 1] < max_age)
        if not alive.any():
            continue
        pred = centre[t - 1] + velocity[t - 1] * dts[t]
        cur = lat.valid[t]
        if cur.any():
            d2 = ((pred[:, None, :] - lat.centre[t][None, :, :]) ** 2).sum(-1)
            matched = np.where(cur[None, :], d2, np.inf).min(axis=1) < gate * gate
        else:
            matched = np.zeros(W, bool)
        lost = np.flatnonzero(alive & ~matched)
        if lost.size == 0:
            continue
        lost = lost[np.argsort(-score[t - 1, lost], kind="stable")][:V]
        s = slots[: lost.size]
        valid[t, s] = True
        virtual[t, s] = True
        centre[t, s] = pred[lost]
        extent[t, s], cls_[t, s] = extent[t - 1, lost], cls_[t - 1, lost]
        colour[t, s], size[t, s] = colour[t - 1, lost], size[t - 1, lost]
        score[t, s] = score[t - 1, lost] * decay
        velocity[t, s] = velocity[t - 1, lost]
        age[t, s] = age[t - 1, lost] + 1
    return DetectionLattice(
        lat.t, valid, centre, extent, cls_, colour, size, score, velocity, virtual
    )


def estimate_velocity(
    lat: DetectionLattice, lag: float = 0.25, gate: float = 0.25, appearance_weight: float = 0.15
) -> np.ndarray:
    """Velocity of every detection by a central difference over +-``lag`` seconds.

    Each detection is matched to its most similar detection about ``lag`` s
    earlier and later (similarity = 3-D distance + ``appearance_weight`` *
    (1 - class agreement); no match beyond ``gate`` metres); the velocity is the
    displacement between the two matches over their time difference (one-sided
    at the ends of the sequence, 0 without any match).
    Returns an array, shape (T, D, 3) [m/s].
    """
    T, D = lat.valid.shape
    idx = np.arange(T)
    before = np.minimum(np.searchsorted(lat.t, lat.t - lag, side="right") - 1, idx - 1)
    after = np.maximum(np.searchsorted(lat.t, lat.t + lag, side="left"), idx + 1)
    disp = np.zeros((T, D, 3))
    dt = np.zeros((T, D))
    for other, sign in ((before, -1.0), (after, 1.0)):
        ok_t = (other >= 0) & (other < T)
        o = np.clip(other, 0, T - 1)
        for a in range(0, T, 8192):
            b = min(T, a + 8192)
            p = o[a:b]
            c_now, c_o = lat.centre[a:b], lat.centre[p]
            dist = np.linalg.norm(c_now[:, :, None, :] - c_o[:, None, :, :], axis=-1)
            agree = np.einsum("tdc,tec->tde", lat.cls[a:b], lat.cls[p])
            cost = np.where(
                lat.valid[p][:, None, :], dist + appearance_weight * (1.0 - agree), np.inf
            )
            j = cost.argmin(axis=2)  # (Tc, D)
            best = np.take_along_axis(dist, j[:, :, None], axis=2)[..., 0]
            matched = np.take_along_axis(c_o, j[:, :, None].repeat(3, axis=2), axis=1)
            good = ok_t[a:b, None] & lat.valid[a:b] & (best < gate)
            step = sign * (matched - c_now)  # forward in time
            disp[a:b] += np.where(good[..., None], step, 0.0)
            dt[a:b] += np.where(good, np.abs(lat.t[p] - lat.t[a:b])[:, None], 0.0)
    return np.where(dt[..., None] > 0, disp / np.maximum(dt, 1e-9)[..., None], 0.0)
