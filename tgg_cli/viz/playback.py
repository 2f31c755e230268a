"""What a grounded recording shows over time, computed for the viewer (no rerun here).

Everything comes from the recording's data, never from the corpus scene: the objects'
poses from following the world model's objects through the detections (the same
:class:`~tgg_cli.grounding.ObjectFollower` the grounding uses for "now"), the hand
from the detections, the workspace from where the detections and objects are, the
fact beliefs from the grounding steps' K updates, the tracks from the steps' own
sentence-tracker tracks.  :mod:`tgg_cli.viz.episode` hands these to
:class:`~tgg_cli.viz.RerunLog`.
"""

from __future__ import annotations

import bisect
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.grounding.follower import UNSEEN_FRAMES, ObjectFollower
from tgg_cli.knowledge.state import PRIOR
from tgg_cli.recording.types import Detection, FrameDetections, WorldObject
from tgg_cli.scene import Intrinsics

HAND_MIN_P = 0.5  # a detection with P(hand) at least this is the hand
WORKSPACE_MARGIN = 0.15  # [m] around the objects and detections, in x and y
WORKSPACE_HEIGHT = 0.45  # [m] above the lowest object bottom
WORKSPACE_BELOW = 0.03  # [m] below it (the table top itself)


# --- objects and the hand -------------------------------------------------------------
@dataclass
class ObjectPoses:
    """Each world object's followed centre at every frame.

    times : array, shape (n_frames,) [s]
    ids : object ids, length n_objects
    positions : array, shape (n_frames, n_objects, 3) — last seen centre, world frame [m]
        (where the grounding and the planner take it to be)
    seen : array, shape (n_frames, n_objects), bool — not unseen for ``UNSEEN_FRAMES``
        frames or more (in the hand, hidden)
    held : array, shape (n_frames, n_objects), bool — the follower takes it to be in
        the person's hand (``ObjectFollower.held_``)
    shown : array, shape (n_frames, n_objects, 3) — where to draw it: at the hand's
        detection while it is held and the hand is seen, else ``positions``
    """

    times: np.ndarray
    ids: list[str]
    positions: np.ndarray
    seen: np.ndarray
    held: np.ndarray
    shown: np.ndarray

    def at(self, t: float) -> dict[str, tuple[float, float, float]]:
        """Each object's centre at time t (the last frame at or before t; the first
        frame's before it)."""
        if not len(self.times):
            return {}
        k = max(0, int(np.searchsorted(self.times, t, side="right")) - 1)
        return {o: tuple(float(v) for v in self.positions[k, i]) for i, o in enumerate(self.ids)}


def object_poses(world: Sequence[WorldObject], frames: Sequence[FrameDetections]) -> ObjectPoses:
    """Follow every world object through ``frames`` (sorted by time), one pose per frame."""
    follower = ObjectFollower(list(world))
    n = len(world)
    times = np.array([f.t for f in frames], dtype=float)
    pos = np.empty((len(frames), n, 3))
    seen = np.ones((len(frames), n), bool)
    held = np.zeros((len(frames), n), bool)
    shown = np.empty((len(frames), n, 3))
    for k, f in enumerate(frames):
        follower.advance(frames, f.t)
        pos[k] = follower.pos_
        seen[k] = follower.missed_ < UNSEEN_FRAMES
        held[k] = follower.held_
        shown[k] = pos[k]
        hands = np.array(
            [d.centre for d in f.detections if d.cls.get("hand", 0.0) >= HAND_MIN_P], dtype=float
        ).reshape(-1, 3)
        if len(hands):
            prev = shown[k - 1] if k else pos[k]
            for i in np.flatnonzero(held[k]):  # carried: with the hand nearest to it
                shown[k, i] = hands[int(np.argmin(np.linalg.norm(hands - prev[i], axis=1)))]
    return ObjectPoses(times, [o.id for o in world], pos, seen, held, shown)


def hand_of(detections: Sequence[Detection]) -> Detection | None:
    """The frame's hand: its most confident detection with P(hand) >= ``HAND_MIN_P``."""
    hands = [d for d in detections if d.cls.get("hand", 0.0) >= HAND_MIN_P]
    return max(hands, key=lambda d: d.cls.get("hand", 0.0) * d.score) if hands else None


# --- the workspace and the depth ------------------------------------------------------
def workspace_bounds(
    world: Sequence[WorldObject], frames: Sequence[FrameDetections]
) -> tuple[np.ndarray, np.ndarray] | None:
    """The box the objects live in: (lo, hi), each shape (3,), world frame [m].

    x and y span the world objects and the non-hand detections (2nd to 98th
    percentile, so a stray detection does not stretch it) plus ``WORKSPACE_MARGIN``;
    z runs from ``WORKSPACE_BELOW`` under the lowest object bottom to
    ``WORKSPACE_HEIGHT`` above it.  None when there is nothing to bound.
    """
    centres = [o.position for o in world]
    bottoms = [o.position[2] - o.extent[2] / 2 for o in world]
    for f in frames:
        for d in f.detections:
            if d.cls.get("hand", 0.0) < HAND_MIN_P:
                centres.append(d.centre)
                bottoms.append(d.centre[2] - d.extent[2] / 2)
    if not centres:
        return None
    c = np.asarray(centres, dtype=float)
    lo_xy = np.percentile(c[:, :2], 2, axis=0) - WORKSPACE_MARGIN
    hi_xy = np.percentile(c[:, :2], 98, axis=0) + WORKSPACE_MARGIN
    z0 = float(np.percentile(bottoms, 2)) - WORKSPACE_BELOW
    return np.r_[lo_xy, z0], np.r_[hi_xy, z0 + WORKSPACE_BELOW + WORKSPACE_HEIGHT]


def depth_range(depth_mm: np.ndarray) -> tuple[float, float] | None:
    """A fixed colour range for a recording's depth [mm]: the 1st-99th percentile of a
    frame's valid readings, widened to multiples of 50 mm.  None without readings."""
    d = np.asarray(depth_mm)
    v = d[d > 0]
    if not v.size:
        return None
    lo, hi = np.percentile(v, [1, 99])
    lo, hi = 50.0 * np.floor(lo / 50.0), 50.0 * np.ceil(hi / 50.0)
    return float(lo), float(max(hi, lo + 50.0))


class WorkspaceCrop:
    """Keeps only the depth of the points inside a world-frame box, subsampled.

    intrinsics : the depth image's pinhole (camera: X right, Y down, Z forward)
    world_from_camera : array, shape (4, 4)
    bounds : (lo, hi), each shape (3,), world frame [m] (:func:`workspace_bounds`)
    step : keep every step-th pixel in each direction

    ``intrinsics_`` is the pinhole of the smaller image (so a viewer back-projects it
    to the same points); each pixel's ray in the world frame is computed once.
    """

    def __init__(
        self,
        intrinsics: Intrinsics,
        world_from_camera: np.ndarray,
        bounds: tuple[np.ndarray, np.ndarray],
        step: int = 2,
    ) -> None:
        self.step = int(step)
        h = -(-intrinsics.height // self.step)
        w = -(-intrinsics.width // self.step)
        K = Intrinsics(
            intrinsics.fx / step,
            intrinsics.fy / step,
            intrinsics.cx / step,
            intrinsics.cy / step,
            w,
            h,
        )
        self.intrinsics_ = K
        T = np.asarray(world_from_camera, dtype=np.float64)
        u, v = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
        rays = np.stack([(u - K.cx) / K.fx, (v - K.cy) / K.fy, np.ones_like(u)], axis=-1)
        self._rays = rays @ T[:3, :3].T  # (h, w, 3): world direction per metre of depth
        self._origin = T[:3, 3]
        self.lo, self.hi = (np.asarray(x, dtype=np.float64) for x in bounds)

    def __call__(self, depth_mm: np.ndarray) -> np.ndarray:
        """depth_mm : array, shape (H, W), uint16 millimetres (0 = no reading).
        Returns the subsampled depth, uint16 mm, 0 outside the workspace."""
        d = np.asarray(depth_mm)[:: self.step, :: self.step]
        if d.shape != self._rays.shape[:2]:
            raise InputError(
                f"depth frame of shape {np.asarray(depth_mm).shape} does not match the calibration"
            )
        p = self._rays * (d.astype(np.float64) / 1000.0)[..., None] + self._origin
        inside = (d > 0) & np.all((p >= self.lo) & (p <= self.hi), axis=-1)
        return np.where(inside, d, 0).astype(np.uint16)


# --- beliefs --------------------------------------------------------------------------
@dataclass
class BeliefSeries:
    """K over time: ``values[(fact, obj)][k]`` is P(fact(obj)) after the utterance at
    ``times[k]`` (the last time is the recording's end).

    times : list of float, one per utterance (in time order), then the end [s]
    values : (fact, object id) -> list of float, aligned with ``times``
    """

    times: list[float] = field(default_factory=list)
    values: dict[tuple[str, str], list[float]] = field(default_factory=dict)


def belief_series(
    steps: Sequence[Any],
    objects: Sequence[str],
    t_end: float,
    initial: Mapping[str, Mapping[str, float]] | None = None,
) -> BeliefSeries:
    """Every fact's belief for every object, sampled at every utterance and at the end.

    steps : GroundingStep list; each K update in ``step.facts`` carries the fact's
        belief over all objects after it (``"belief"``).  A future-tense statement
        updates K when it is resolved (``resolved_at``), before the utterance then
        grounded; updates are replayed in that order.
    initial : K before the run (``--state``); facts nobody has mentioned are at the prior.
    Objects a fact was never stated of keep the value they had (the prior ½ before
    the fact is known).
    """
    K: dict[str, dict[str, float]] = {f: dict(b) for f, b in (initial or {}).items()}
    updates = []  # (time, resolved-pending first, order, fact update)
    for i, s in enumerate(steps):
        late = s.resolved_at is not None
        t = float(s.resolved_at) if late else float(s.t)
        for u in s.facts or []:
            updates.append((t, 0 if late else 1, i, u))
    updates.sort(key=lambda x: x[:3])
    facts = sorted(set(K) | {u["fact"] for *_, u in updates})
    objects = list(objects)
    samples = sorted({float(s.t) for s in steps}) + [float(t_end)]
    out = BeliefSeries(times=[])
    out.values = {(f, o): [] for f in facts for o in objects}
    j = 0
    for k, t in enumerate(samples):
        last = k == len(samples) - 1
        while j < len(updates) and (updates[j][0] <= t + 1e-9 or last):
            u = updates[j][3]
            K.setdefault(u["fact"], {}).update(
                {o: float(b) for o, b in (u.get("belief") or u.get("referent", {})).items()}
            )
            j += 1
        if out.times and t <= out.times[-1] + 1e-9:  # the end at the last utterance
            for key, vals in out.values.items():
                vals[-1] = K.get(key[0], {}).get(key[1], vals[-1])
            continue
        out.times.append(t)
        for (f, o), vals in out.values.items():
            vals.append(float(K.get(f, {}).get(o, vals[-1] if vals else PRIOR)))
    return out


# --- tracks ---------------------------------------------------------------------------
@dataclass
class TrackFrame:
    """One frame of a track: where its detection is."""

    t: float
    box: tuple[float, float, float, float]  # image box x0, y0, x1, y1 [px]
    centre: tuple[float, float, float]  # world frame [m]


def track_frames(
    track: Sequence[tuple[float, int | None]],
    frames: Sequence[FrameDetections],
    times: Sequence[float] | None = None,
) -> list[TrackFrame]:
    """The frames a track saw its detection in (unseen frames left out).

    track : [(t, detection index in the frame at t, or None)] as in ``GroundingStep.tracks``
    frames : the detections the step was grounded on (``GroundingReport.frames``)
    """
    times = list(times) if times is not None else [f.t for f in frames]
    out = []
    for t, det in track:
        if det is None:
            continue
        k = bisect.bisect_left(times, float(t) - 1e-6)
        if k >= len(frames) or abs(times[k] - float(t)) > 1e-4:
            continue
        dets = frames[k].detections
        if 0 <= det < len(dets):
            d = dets[det]
            out.append(
                TrackFrame(
                    float(t),
                    tuple(float(x) for x in d.box),  # type: ignore[arg-type]
                    tuple(float(x) for x in d.centre),
                )
            )  # type: ignore[arg-type]
    return out
