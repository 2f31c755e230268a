"""Labelled frames from a built corpus: its recordings plus ``labels/<id>.npz``.

A corpus folder (``tgg corpus build``) holds the recordings (``<id>.mcap``) and,
per recording, a labels file (:class:`tgg_cli.corpus.labels.Labels`) with every
frame's image box of each object and of the hand, 3-D bounding-box centres,
extents and visible fractions.

Episodes are split into *train* and *test* by a hash of their id (one in
``TEST_EVERY`` goes to test), so ``tgg train detector`` and
``benchmarks/perception.py`` agree on the held-out set whatever the seed.
"""

from __future__ import annotations

import zlib
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.perception.training import LabelledFrame, LabelledObject

TEST_EVERY = 5
SPLITS = frozenset({"train", "test", "all"})
HAND_EXTENT = (0.085, 0.075, 0.026)  # the corpus palm box (corpus.world.HAND_SIZE) [m]


def split_of(rec_id: str) -> str:
    """ "test" for one in TEST_EVERY recording ids (by CRC32), else "train"."""
    return "test" if zlib.crc32(rec_id.encode()) % TEST_EVERY == 0 else "train"


def corpus_recordings(corpus_dir, split: str = "all") -> list[tuple[str, Path, Path]]:
    """(id, recording path, labels path) of every labelled recording in a corpus, sorted."""
    if split not in SPLITS:
        raise InputError(f"split must be one of {sorted(SPLITS)}, got {split!r}")
    root = Path(corpus_dir)
    if not root.is_dir():
        raise InputError(f"{root}: no such corpus folder (build one with `tgg corpus build`)")
    mcaps = {p.stem: p for p in root.rglob("*.mcap")}
    out = []
    for lab in sorted(root.rglob("labels/*.npz")):
        rec_id = lab.stem
        if rec_id in mcaps and (split == "all" or split_of(rec_id) == split):
            out.append((rec_id, mcaps[rec_id], lab))
    if not out:
        raise InputError(
            f"{root}: no labelled recordings (labels/<id>.npz beside <id>.mcap)"
            + ("" if split == "all" else f" in the {split} split")
        )
    return out


def corpus_label_frames(
    corpus_dir,
    split: str = "train",
    seed: int = 0,
    frame_stride: int = 3,
    max_recordings: int | None = None,
) -> Iterator[LabelledFrame]:
    """Stream the labelled frames of a corpus split.

    frame_stride : keep every ``frame_stride``-th frame (offset drawn from ``seed``
        per recording) — neighbouring frames are nearly identical.
    """
    from tgg_cli.corpus.labels import Labels
    from tgg_cli.recording import Recording
    from tgg_cli.scene import camera_pose, default_intrinsics

    recs = corpus_recordings(corpus_dir, split)
    if max_recordings is not None:
        recs = recs[:max_recordings]
    rng = np.random.default_rng(seed)
    for rec_id, mcap, lab_path in recs:
        lab = Labels.load(lab_path)
        rec = Recording(mcap)
        K = rec.calibration()
        T = rec.camera_pose()
        T = camera_pose() if T is None else T
        meta = {v["object"]: v for v in lab.seg_ids.values() if v.get("object")}
        offset = int(rng.integers(frame_stride)) if frame_stride > 1 else 0
        for fr in rec.frames():
            f = fr.index
            if f >= lab.n_frames or (f - offset) % frame_stride or fr.color is None:
                continue
            Kf = K or default_intrinsics(fr.color.shape[1], fr.color.shape[0])
            objects = []
            for oid in lab.object_ids:
                b = lab.boxes[oid][f]
                if not np.all(np.isfinite(b)) or b[2] <= b[0] or b[3] <= b[1]:
                    continue
                m = meta.get(oid, {})
                objects.append(
                    LabelledObject(
                        tuple(float(v) for v in b),
                        str(m.get("class", "object")),
                        m.get("colour"),
                        m.get("size"),
                        tuple(float(v) for v in lab.positions[oid][f]),
                        tuple(float(v) for v in lab.extents[oid]),
                        float(lab.visible_fraction[oid][f]),
                        oid,
                        _support(lab, oid, f),
                    )
                )
            hb = lab.boxes["hand"][f]
            if np.all(np.isfinite(hb)) and np.all(np.isfinite(lab.hand[f])):
                objects.append(
                    LabelledObject(
                        tuple(float(v) for v in hb),
                        "hand",
                        None,
                        None,
                        tuple(float(v) for v in lab.hand[f]),
                        HAND_EXTENT,
                        1.0,
                    )
                )
            yield LabelledFrame(fr.color, fr.depth_mm, Kf, T, objects, rec_id, fr.t)


def _support(lab, oid: str, f: int) -> str | None:
    """What object ``oid`` stands on at frame ``f`` (an object id, "table"), or None."""
    s = lab.support.get(oid)
    if not s or f >= len(s):
        return None
    return s[f]
