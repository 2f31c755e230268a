"""Per-frame ground truth of a corpus recording, stored beside it as ``labels/<id>.npz``.

The on-disk form (docs/corpus.md) is one compressed npz:

==================  =======================  ==============================================
key                 shape / dtype            meaning
==================  =======================  ==============================================
``t``               (n,) float64             frame times [s from the recording start]
``positions``       (n_obj, n, 3) float32    bbox centre of each object, world frame [m]
``extents``         (n_obj, 3) float32       bbox full size along world x, y, z [m]
``hand``            (n, 3) float32           palm centre [m], NaN when no hand pixel is seen
``hand_true``       (n, 3) float32           palm centre [m] always (the simulator's state)
``visible``         (n_obj, n) float32       visible fraction: pixels seen / pixels it would
                                             cover without the person's arm (0 when off view)
``boxes``           (n, n_obj + 1, 4) f32    image boxes x0, y0, x1, y1 [px] of the visible
                                             pixels (last row: the hand), NaN when unseen
``seg_frames``      (k,) int32               frame indices that have a segmentation map
``seg``             (k, H, W) uint8          segmentation ids (table in ``meta.seg_ids``)
``meta``            () str (JSON)            object ids, held/support per frame, clip frame
                                             ranges, the segmentation id table
==================  =======================  ==============================================

Segmentation ids: 0 background (floor, far walls), 1 table, 2 bin, 3 hand (skin),
4 arm (sleeve), 10 + i the i-th object of ``object_ids``.
"""

from __future__ import annotations

import json
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tgg_cli.atomic import atomic_path
from tgg_cli.errors import InputError

SEG_BACKGROUND, SEG_TABLE, SEG_BIN, SEG_HAND, SEG_ARM, SEG_OBJECT0 = 0, 1, 2, 3, 4, 10


@dataclass
class Labels:
    """Ground truth for one recording (see the module docstring for units)."""

    t: np.ndarray  # (n,)
    object_ids: list[str]
    positions: dict[str, np.ndarray]  # id -> (n, 3)
    extents: dict[str, np.ndarray]  # id -> (3,)
    hand: np.ndarray  # (n, 3), NaN when not visible
    hand_true: np.ndarray  # (n, 3)
    visible_fraction: dict[str, np.ndarray]  # id -> (n,)
    boxes: dict[str, np.ndarray]  # id or "hand" -> (n, 4), NaN when unseen
    seg_frames: np.ndarray  # (k,)
    seg: np.ndarray  # (k, H, W) uint8
    seg_ids: dict[int, dict]  # id -> {"object", "class", "colour", "size"}
    held: list[str | None] = field(default_factory=list)  # (n,)
    support: dict[str, list[str | None]] = field(default_factory=dict)  # id -> (n,)
    clip_frames: list[tuple[int, int]] = field(default_factory=list)

    @property
    def n_frames(self) -> int:
        return len(self.t)

    def segmentation(self, frame: int) -> np.ndarray | None:
        """The (H, W) uint8 segmentation map of a frame index, or None when not stored."""
        k = np.searchsorted(self.seg_frames, frame)
        if k < len(self.seg_frames) and self.seg_frames[k] == frame:
            return self.seg[k]
        return None

    def save(self, path: str | Path) -> Path:
        """Write atomically (:func:`tgg_cli.atomic.atomic_path`); returns the path."""
        ids = self.object_ids
        meta = {
            "object_ids": ids,
            "held": self.held,
            "support": self.support,
            "clip_frames": [list(c) for c in self.clip_frames],
            "seg_ids": {str(k): v for k, v in self.seg_ids.items()},
        }
        boxes = np.stack([self.boxes[i] for i in ids] + [self.boxes["hand"]], axis=1)
        with atomic_path(path) as tmp:  # named .part.npz: savez adds no second suffix
            np.savez_compressed(
                tmp,
                t=self.t.astype(np.float64),
                positions=np.stack([self.positions[i] for i in ids]).astype(np.float32),
                extents=np.stack([self.extents[i] for i in ids]).astype(np.float32),
                hand=self.hand.astype(np.float32),
                hand_true=self.hand_true.astype(np.float32),
                visible=np.stack([self.visible_fraction[i] for i in ids]).astype(np.float32),
                boxes=boxes.astype(np.float32),
                seg_frames=self.seg_frames.astype(np.int32),
                seg=self.seg.astype(np.uint8),
                meta=np.array(json.dumps(meta)),
            )
        return Path(path)

    @classmethod
    def load(cls, path: str | Path) -> Labels:
        p = Path(path)
        if not p.is_file():
            raise InputError(f"labels not found: {p}")
        try:
            with open(p, "rb") as f, np.load(f, allow_pickle=False) as z:
                meta = json.loads(str(z["meta"]))
                ids = list(meta["object_ids"])
                boxes = z["boxes"]
                lab = cls(
                    t=z["t"],
                    object_ids=ids,
                    positions={i: z["positions"][k] for k, i in enumerate(ids)},
                    extents={i: z["extents"][k] for k, i in enumerate(ids)},
                    hand=z["hand"],
                    hand_true=z["hand_true"],
                    visible_fraction={i: z["visible"][k] for k, i in enumerate(ids)},
                    boxes={
                        **{i: boxes[:, k] for k, i in enumerate(ids)},
                        "hand": boxes[:, len(ids)],
                    },
                    seg_frames=z["seg_frames"],
                    seg=z["seg"],
                    seg_ids={int(k): v for k, v in meta["seg_ids"].items()},
                    held=list(meta["held"]),
                    support={k: list(v) for k, v in meta["support"].items()},
                    clip_frames=[tuple(c) for c in meta["clip_frames"]],
                )
        except (
            OSError,
            KeyError,
            ValueError,
            IndexError,
            TypeError,
            EOFError,
            zlib.error,
            zipfile.BadZipFile,
        ) as e:
            raise InputError(f"{p}: not a tgg labels file, truncated or damaged ({e})") from None
        return lab
