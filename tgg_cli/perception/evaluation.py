"""Scoring detections against labelled frames (the figures of benchmarks/perception.py).

Per frame, detections and labelled boxes are matched greedily by IoU (best pair
first, IoU >= ``iou``).  Objects at least ``min_visible`` visible are the ones that
count; a detection matched to a less visible object or to the hand is neither a
hit nor a false positive for the object figures.

* recall — matched counted objects / counted objects;
* precision — detections matched to counted objects / (those + unmatched detections);
* class, colour, size accuracy — argmax agreement over matched counted objects (class
  also over matched hands);
* centre error — median distance [cm] between detected and true 3-D centres;
* hand recall — frames with a labelled hand where a detection of class ``hand``
  matches its box;
* per class (:meth:`DetectionScore.class_figures`) — recall and class accuracy of
  the objects of one class, and the confusion ``{true: {predicted: n}}``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tgg_cli.perception.training import LabelledFrame
from tgg_cli.perception.windows import box_iou
from tgg_cli.recording.types import Detection


@dataclass
class DetectionScore:
    """Running counts; :meth:`figures` gives the summary."""

    iou: float = 0.5
    min_visible: float = 0.5
    n_objects: int = 0
    n_hits: int = 0
    n_false: int = 0
    n_cls_ok: int = 0
    n_cls: int = 0
    n_colour_ok: int = 0
    n_size_ok: int = 0
    n_hand_frames: int = 0
    n_hand_found: int = 0
    centre_errors: list[float] = field(default_factory=list)
    per_class_misses: dict[str, int] = field(default_factory=dict)
    per_class_objects: dict[str, int] = field(default_factory=dict)
    confusion: dict[str, dict[str, int]] = field(default_factory=dict)
    n_called: dict[str, int] = field(default_factory=dict)     # detections by argmax class

    def add(self, frame: LabelledFrame, dets: list[Detection]) -> None:
        gts = frame.objects
        n_d, n_g = len(dets), len(gts)
        counted = [o.cls != "hand" and o.visible >= self.min_visible for o in gts]
        self.n_objects += sum(counted)
        for j, o in enumerate(gts):
            if counted[j]:
                self.per_class_objects[o.cls] = self.per_class_objects.get(o.cls, 0) + 1
        match_d = np.full(n_d, -1)
        match_g = np.full(n_g, -1)
        if n_d and n_g:
            iou = box_iou(np.array([d.box for d in dets]), np.array([o.box for o in gts]))
            order = np.dstack(np.unravel_index(np.argsort(-iou, axis=None), iou.shape))[0]
            for i, j in order:
                if iou[i, j] < self.iou:
                    break
                if match_d[i] < 0 and match_g[j] < 0:
                    match_d[i], match_g[j] = j, i
        for i, d in enumerate(dets):
            top = max(d.cls, key=d.cls.get)
            self.n_called[top] = self.n_called.get(top, 0) + 1
            j = match_d[i]
            if j < 0:
                self.n_false += 1
                continue
            o = gts[j]
            cls = max(d.cls, key=d.cls.get)
            if o.cls == "hand" or counted[j]:
                self.n_cls += 1
                self.n_cls_ok += cls == o.cls
                row = self.confusion.setdefault(o.cls, {})
                row[cls] = row.get(cls, 0) + 1
            if not counted[j]:
                continue
            self.n_hits += 1
            self.n_colour_ok += max(d.colour, key=d.colour.get) == o.colour
            self.n_size_ok += max(d.size, key=d.size.get) == o.size
            self.centre_errors.append(float(np.linalg.norm(np.subtract(d.centre, o.centre))))
        for j, o in enumerate(gts):
            if counted[j] and match_g[j] < 0:
                self.per_class_misses[o.cls] = self.per_class_misses.get(o.cls, 0) + 1
        hands = [j for j, o in enumerate(gts) if o.cls == "hand"]
        if hands:
            self.n_hand_frames += 1
            j = hands[0]
            i = match_g[j]
            self.n_hand_found += bool(i >= 0 and max(dets[i].cls, key=dets[i].cls.get) == "hand")

    def class_figures(self, cls: str) -> dict[str, float]:
        """Recall and class accuracy of the objects of class ``cls`` (nan when none)."""
        n = self.per_class_objects.get(cls, 0)
        row = self.confusion.get(cls, {})
        matched = sum(row.values())
        return {"n_objects": n,
                "recall": (n - self.per_class_misses.get(cls, 0)) / n if n else float("nan"),
                "class_accuracy": row.get(cls, 0) / matched if matched else float("nan"),
                "confusion": dict(sorted(row.items()))}

    def figures(self) -> dict[str, float]:
        hits = max(self.n_hits, 1)
        return {
            "recall": self.n_hits / max(self.n_objects, 1),
            "precision": self.n_hits / max(self.n_hits + self.n_false, 1),
            "class_accuracy": self.n_cls_ok / max(self.n_cls, 1),
            "colour_accuracy": self.n_colour_ok / hits,
            "size_accuracy": self.n_size_ok / hits,
            "centre_error_cm": 100.0 * float(np.median(self.centre_errors))
            if self.centre_errors else float("nan"),
            "hand_recall": self.n_hand_found / max(self.n_hand_frames, 1),
            "n_objects": self.n_objects,
            "n_hand_frames": self.n_hand_frames,
        }
