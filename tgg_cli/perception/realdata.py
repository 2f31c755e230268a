"""Hand-labelled real RGB-D frames (``shared/realdata/labels.json``) and their scoring.

The labels (see that folder's README) give, per frame, the colour and depth files,
the colour intrinsics, whether a table is visible, the person's hand (a box or
null), things seen that do not stand on the table (``ignore``), and every object
standing on the table: image box, class (fruit, cup, box, can, other), colour
(red, green, yellow, other), name, support, and ``difficult`` for an object almost
fully hidden.

Scoring (:class:`RealScore`), per frame:

* detections other than hands are matched to labelled objects greedily by IoU (best
  pair first, IoU >= ``iou``);
* ``object_recall`` — matched objects / objects that are not ``difficult``;
* ``false_per_frame`` — detections (not hands) matched to no object, that are
  neither on an ``ignore`` region (half their box inside one) nor on a difficult
  object, per frame;
* ``class_accuracy`` — argmax class of the matched objects labelled fruit, cup, box
  or can; ``other_accuracy`` the same for objects labelled "other" (right when
  called ``object``);
* ``colour_accuracy`` — argmax colour of the matched objects labelled red, green or
  yellow; ``other_colour_accuracy`` — matched objects labelled "other" that are not
  called red, green or yellow;
* ``false_hands_per_frame`` — hand detections not on the labelled hand;
* ``table_found`` — frames with a visible table where a plane was fitted to the
  depth and at least 70 % of the labelled objects standing on the table have the
  plane under their feet (median height of the depth pixels in a band just below the
  box within 2.5 cm of it).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.perception.geometry import depth_to_metres, pixel_rays
from tgg_cli.perception.windows import box_iou
from tgg_cli.recording.types import Detection
from tgg_cli.scene import Intrinsics

LABEL_CLASSES = frozenset({"fruit", "cup", "box", "can"})  # scored for class accuracy
LABEL_COLOURS = frozenset({"red", "green", "yellow"})  # scored for colour accuracy


@dataclass
class RealObject:
    """One labelled object standing on the table (or on another object)."""

    box: tuple[int, int, int, int]  # x0, y0, x1, y1 (exclusive) [px]
    cls: str  # fruit, cup, box, can or other
    colour: str  # red, green, yellow or other
    name: str
    on: str = "table"
    difficult: bool = False


@dataclass
class RealFrame:
    """One labelled frame; images are read on demand (:meth:`images`)."""

    source: str  # the folder it comes from ("ucn_tabletop", "tum_desk")
    color_path: Path
    depth_path: Path
    intrinsics: Intrinsics
    table_visible: bool
    hand: tuple[int, int, int, int] | None
    ignore: list[tuple[int, int, int, int]]
    objects: list[RealObject]

    @property
    def name(self) -> str:
        return f"{self.source}/{self.color_path.name}"

    def images(self) -> tuple[np.ndarray, np.ndarray]:
        """(colour RGB uint8 (H, W, 3), depth uint16 mm (H, W))."""
        from tgg_cli.recording.sources.base import read_color_image, read_depth_image

        return read_color_image(self.color_path), read_depth_image(self.depth_path)


def load_real_frames(data_dir: str | Path) -> list[RealFrame]:
    """The labelled frames of a realdata folder (``DIR/labels.json``), in label order."""
    root = Path(data_dir)
    path = root / "labels.json"
    if not path.is_file():
        raise InputError(f"{root}: no labels.json (expected the shared realdata folder)")
    try:
        doc = json.loads(path.read_text())
        frames = []
        for f in doc["frames"]:
            fx, fy, cx, cy = (float(v) for v in f["intrinsics"])
            frames.append(
                RealFrame(
                    source=str(f["set"]),
                    color_path=root / f["file"],
                    depth_path=root / f["depth_file"],
                    intrinsics=Intrinsics(fx, fy, cx, cy, int(f["width"]), int(f["height"])),
                    table_visible=bool(f.get("table_visible", True)),
                    hand=tuple(f["hand"]) if f.get("hand") else None,
                    ignore=[tuple(g["box"]) for g in f.get("ignore", [])],
                    objects=[
                        RealObject(
                            tuple(o["box"]),
                            str(o["class"]),
                            str(o["colour"]),
                            str(o.get("name", "")),
                            str(o.get("on", "table")),
                            bool(o.get("difficult", False)),
                        )
                        for o in f["objects"]
                    ],
                )
            )
    except (KeyError, TypeError, ValueError, json.JSONDecodeError) as e:
        raise InputError(f"{path}: not a realdata label file ({e})") from None
    return frames


def top(d: dict[str, float]) -> str:
    """The most probable key of a distribution."""
    return max(d, key=d.get)


def plane_under_objects(
    frame: RealFrame, depth_mm: np.ndarray, plane, band: int = 6, tolerance: float = 0.025
) -> float:
    """Share of the labelled objects standing on the table whose feet the plane meets.

    For each such object, the depth pixels in a ``band``-pixel strip just below its
    box (the middle half of its width) are back-projected; the object counts when
    their median height above ``plane`` is within ``tolerance`` [m].  Objects cut by
    the bottom edge of the image, or with no reading there, are left out.  NaN when
    none is left.
    """
    H, W = depth_mm.shape
    z = depth_to_metres(depth_mm)
    rays = pixel_rays(frame.intrinsics, (H, W))
    n = np.asarray(plane.normal, np.float64)
    ok = total = 0
    for o in frame.objects:
        if o.on != "table" or o.difficult:
            continue
        x0, _, x1, y1 = o.box
        if y1 + 2 >= H:
            continue
        w = x1 - x0
        cols = slice(max(0, x0 + w // 4), min(W, x1 - w // 4))
        rows = slice(y1, min(H, y1 + band))
        zz = z[rows, cols]
        valid = np.isfinite(zz)
        if valid.sum() < 3:
            continue
        h = (rays[rows, cols][valid] @ n) * zz[valid] + plane.offset
        total += 1
        ok += abs(float(np.median(h))) < tolerance
    return ok / total if total else float("nan")


@dataclass
class RealScore:
    """Running counts over labelled real frames; :meth:`figures` gives the summary."""

    iou: float = 0.5
    n_frames: int = 0
    n_table_frames: int = 0
    n_table_found: int = 0
    n_objects: int = 0
    n_found: int = 0
    n_false: int = 0
    n_false_hands: int = 0
    n_cls: int = 0
    n_cls_ok: int = 0
    n_other: int = 0
    n_other_ok: int = 0
    n_colour: int = 0
    n_colour_ok: int = 0
    n_other_colour: int = 0
    n_other_colour_ok: int = 0
    misses: list[str] = field(default_factory=list)
    wrong: list[str] = field(default_factory=list)
    false: list[str] = field(default_factory=list)

    def add(self, frame: RealFrame, dets: list[Detection], table_found: bool) -> None:
        """Score one frame's detections (``table_found``: see the module doc)."""
        self.n_frames += 1
        if frame.table_visible:
            self.n_table_frames += 1
            self.n_table_found += bool(table_found)
        hands = [d for d in dets if top(d.cls) == "hand"]
        objs = [d for d in dets if top(d.cls) != "hand"]
        gts = frame.objects
        match_d = np.full(len(objs), -1)
        match_g = np.full(len(gts), -1)
        if objs and gts:
            iou = box_iou(
                np.array([d.box for d in objs], float), np.array([o.box for o in gts], float)
            )
            for flat in np.argsort(-iou, axis=None, kind="stable"):
                i, j = np.unravel_index(flat, iou.shape)
                if iou[i, j] < self.iou:
                    break
                if match_d[i] < 0 and match_g[j] < 0:
                    match_d[i], match_g[j] = j, i
        for j, o in enumerate(gts):
            if not o.difficult:
                self.n_objects += 1
                if match_g[j] >= 0:
                    self.n_found += 1
                else:
                    self.misses.append(f"{frame.name}: {o.name} {list(o.box)}")
            i = match_g[j]
            if i < 0:
                continue
            d = objs[i]
            cls, col = top(d.cls), top(d.colour)
            if o.cls in LABEL_CLASSES:
                self.n_cls += 1
                self.n_cls_ok += cls == o.cls
                if cls != o.cls:
                    self.wrong.append(f"{frame.name}: {o.name} ({o.cls}) called {cls}")
            else:
                self.n_other += 1
                self.n_other_ok += cls == "object"
            if o.colour in LABEL_COLOURS:
                self.n_colour += 1
                self.n_colour_ok += col == o.colour
                if col != o.colour:
                    self.wrong.append(f"{frame.name}: {o.name} ({o.colour}) called {col}")
            else:
                self.n_other_colour += 1
                self.n_other_colour_ok += col not in LABEL_COLOURS
        ignore = np.array(frame.ignore, float).reshape(-1, 4)
        for i, d in enumerate(objs):
            if match_d[i] >= 0:
                continue
            if _mostly_inside(d.box, ignore):
                continue
            self.n_false += 1
            self.false.append(f"{frame.name}: {top(d.cls)} {[round(v) for v in d.box]}")
        for d in hands:
            if frame.hand is not None and _overlaps(d.box, frame.hand):
                continue
            self.n_false_hands += 1
            self.false.append(f"{frame.name}: hand {[round(v) for v in d.box]}")

    def figures(self) -> dict[str, Any]:
        def ratio(a: int, b: int) -> float | None:
            return round(a / b, 3) if b else None

        return {
            "frames": self.n_frames,
            "objects": self.n_objects,
            "table_found": ratio(self.n_table_found, self.n_table_frames),
            "object_recall": ratio(self.n_found, self.n_objects),
            "false_per_frame": ratio(self.n_false, self.n_frames),
            "class_accuracy": ratio(self.n_cls_ok, self.n_cls),
            "colour_accuracy": ratio(self.n_colour_ok, self.n_colour),
            "false_hands_per_frame": ratio(self.n_false_hands, self.n_frames),
            "other_accuracy": ratio(self.n_other_ok, self.n_other),
            "other_colour_accuracy": ratio(self.n_other_colour_ok, self.n_other_colour),
            "n_class_scored": self.n_cls,
            "n_colour_scored": self.n_colour,
        }


def _mostly_inside(box, regions: np.ndarray, share: float = 0.5) -> bool:
    """Is at least ``share`` of ``box``'s area inside one of ``regions`` (n, 4)?"""
    if len(regions) == 0:
        return False
    x0, y0, x1, y1 = box
    area = max((x1 - x0) * (y1 - y0), 1e-9)
    iw = np.clip(np.minimum(x1, regions[:, 2]) - np.maximum(x0, regions[:, 0]), 0, None)
    ih = np.clip(np.minimum(y1, regions[:, 3]) - np.maximum(y0, regions[:, 1]), 0, None)
    return bool(((iw * ih) / area >= share).any())


def _overlaps(box, region) -> bool:
    """A hand detection on the labelled hand: any overlap with its (loose) box."""
    x0, y0, x1, y1 = box
    a0, b0, a1, b1 = region
    return min(x1, a1) > max(x0, a0) and min(y1, b1) > max(y0, b0)
