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
  the objects of one class, and the confusion ``{true: {predicted: n}}``;
* stacked objects (:meth:`DetectionScore.stack_figures`) — recall, class and colour
  accuracy and median centre error of the counted objects that stand on another
  object (``upper``) and of those another object stands on (``support``), and the
  share of frames with a stack where both are found (``both``).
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
    n_called: dict[str, int] = field(default_factory=dict)  # detections by argmax class
    # stacked objects: role ("upper", "support") -> [n, hits, class ok, colour ok]
    stack_counts: dict[str, list[int]] = field(
        default_factory=lambda: {"upper": [0, 0, 0, 0], "support": [0, 0, 0, 0]}
    )
    stack_errors: dict[str, list[float]] = field(
        default_factory=lambda: {"upper": [], "support": []}
    )
    n_stacks: int = 0
    n_stacks_both: int = 0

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
        self._add_stacks(gts, counted, match_g, dets)
        hands = [j for j, o in enumerate(gts) if o.cls == "hand"]
        if hands:
            self.n_hand_frames += 1
            j = hands[0]
            i = match_g[j]
            self.n_hand_found += bool(i >= 0 and max(dets[i].cls, key=dets[i].cls.get) == "hand")

    def _add_stacks(self, gts, counted, match_g, dets) -> None:
        by_id = {o.oid: j for j, o in enumerate(gts) if o.oid}
        roles: dict[int, str] = {}
        for j, o in enumerate(gts):
            k = by_id.get(o.on) if o.on else None
            if k is not None and counted[j]:
                roles[j] = "upper"
                if counted[k]:
                    roles.setdefault(k, "support")
                    self.n_stacks += 1
                    self.n_stacks_both += bool(match_g[j] >= 0 and match_g[k] >= 0)
        for j, role in roles.items():
            c = self.stack_counts[role]
            c[0] += 1
            i = match_g[j]
            if i < 0:
                continue
            d, o = dets[i], gts[j]
            c[1] += 1
            c[2] += max(d.cls, key=d.cls.get) == o.cls
            c[3] += max(d.colour, key=d.colour.get) == o.colour
            self.stack_errors[role].append(float(np.linalg.norm(np.subtract(d.centre, o.centre))))

    def stack_figures(self) -> dict[str, dict[str, float]]:
        """Figures of stacked objects: per role ``upper`` / ``support``, recall, class and
        colour accuracy (over the found ones), median centre error [cm] and the count;
        ``both``: the share of stacks (upper on support, both counted) with both found."""
        out: dict[str, dict[str, float]] = {}
        for role, (n, hit, cls_ok, col_ok) in self.stack_counts.items():
            err = self.stack_errors[role]
            out[role] = {
                "n_objects": n,
                "recall": hit / n if n else float("nan"),
                "class_accuracy": cls_ok / hit if hit else float("nan"),
                "colour_accuracy": col_ok / hit if hit else float("nan"),
                "centre_error_cm": 100.0 * float(np.median(err)) if err else float("nan"),
            }
        out["both"] = {
            "n_stacks": self.n_stacks,
            "recall": self.n_stacks_both / self.n_stacks if self.n_stacks else float("nan"),
        }
        return out

    def class_figures(self, cls: str) -> dict[str, float]:
        """Recall and class accuracy of the objects of class ``cls`` (nan when none)."""
        n = self.per_class_objects.get(cls, 0)
        row = self.confusion.get(cls, {})
        matched = sum(row.values())
        return {
            "n_objects": n,
            "recall": (n - self.per_class_misses.get(cls, 0)) / n if n else float("nan"),
            "class_accuracy": row.get(cls, 0) / matched if matched else float("nan"),
            "confusion": dict(sorted(row.items())),
        }

    def figures(self) -> dict[str, float]:
        hits = max(self.n_hits, 1)
        return {
            "recall": self.n_hits / max(self.n_objects, 1),
            "precision": self.n_hits / max(self.n_hits + self.n_false, 1),
            "class_accuracy": self.n_cls_ok / max(self.n_cls, 1),
            "colour_accuracy": self.n_colour_ok / hits,
            "size_accuracy": self.n_size_ok / hits,
            "centre_error_cm": 100.0 * float(np.median(self.centre_errors))
            if self.centre_errors
            else float("nan"),
            "hand_recall": self.n_hand_found / max(self.n_hand_frames, 1),
            "n_objects": self.n_objects,
            "n_hand_frames": self.n_hand_frames,
        }
