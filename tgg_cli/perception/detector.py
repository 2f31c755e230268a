"""The detector: window search, calibrated SVM scores, NMS, 3-D localisation.

Model file (``tgg_cli/models/detector.json``, plain JSON, no pickle)::

    {"format": "tgg-detector", "version": 1,
     "modes": {"rgbd": Head-set, "rgb": Head-set},
     "centre_model": {...}, "params": {...}, "training": {...}}

where a head-set holds the feature names, the standardisation (mean, scale) and,
per binary SVM (``object:<c>``, ``class:<c>``, ``colour:<c>``, ``size:<s>``), the
weights ``coef``, ``intercept`` and Platt's ``A``, ``B``.
"""

from __future__ import annotations

import json
import logging
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from tgg_cli.atomic import write_json_atomic
from tgg_cli.errors import InputError, ModelError
from tgg_cli.perception.features import RGB_NAMES, RGBD_NAMES
from tgg_cli.perception.geometry import check_pose
from tgg_cli.perception.localise import (
    CentreModel,
    locate_without_depth,
    table_height,
    visible_boxes,
)
from tgg_cli.perception.search import FrameSearch, WindowSearch
from tgg_cli.perception.stacking import StackTest
from tgg_cli.perception.windows import non_max_suppression
from tgg_cli.recording.types import COLOURS, DETECTOR_CLASSES, SIZES, Detection
from tgg_cli.scene import Intrinsics, camera_pose

log = logging.getLogger("tgg.perception")

MODEL_FORMAT, MODEL_VERSION = "tgg-detector", 2
DEFAULT_MODEL = Path(__file__).resolve().parent.parent / "models" / "detector.json"
FEATURE_NAMES = {"rgbd": RGBD_NAMES, "rgb": RGB_NAMES}
# "object:<c>": windows of class c vs background (P(object) is their max: one linear
# boundary for hands and objects alike is too crude); the others over positive windows
HEAD_GROUPS = {
    "object": DETECTOR_CLASSES,
    "class": DETECTOR_CLASSES,
    "colour": COLOURS,
    "size": SIZES,
}
PROPERTY_GROUPS = ("class", "colour", "size")


@dataclass
class HeadSet:
    """The calibrated binary SVMs of one mode, as one weight matrix for fast scoring.

    mean_, scale_ : arrays, shape (d,) — feature standardisation.
    names_ : head names, e.g. ``"object"``, ``"class:cup"``.
    W_ : array, shape (d, n_heads); b_, A_, B_ : arrays, shape (n_heads,).
    """

    feature_names: tuple[str, ...]
    mean_: np.ndarray
    scale_: np.ndarray
    names_: list[str]
    W_: np.ndarray
    b_: np.ndarray
    A_: np.ndarray
    B_: np.ndarray

    def probabilities(self, X: np.ndarray) -> np.ndarray:
        """Platt probabilities of every head, shape (n, n_heads), for raw features X (n, d)."""
        Z = (X - self.mean_) / self.scale_
        F = Z @ self.W_ + self.b_
        return np.exp(-np.logaddexp(0, F * self.A_ + self.B_))

    def to_json(self) -> dict[str, Any]:
        return {
            "feature_names": list(self.feature_names),
            "mean": self.mean_.tolist(),
            "scale": self.scale_.tolist(),
            "heads": {
                n: {
                    "coef": self.W_[:, i].tolist(),
                    "intercept": float(self.b_[i]),
                    "A": float(self.A_[i]),
                    "B": float(self.B_[i]),
                }
                for i, n in enumerate(self.names_)
            },
        }

    @classmethod
    def from_json(cls, d: dict[str, Any], mode: str) -> HeadSet:
        names = tuple(d["feature_names"])
        if names != FEATURE_NAMES[mode]:
            raise ModelError(
                f"detector model's {mode} features do not match this code; "
                "retrain with `tgg train detector`"
            )
        heads = d["heads"]
        needed = [f"{g}:{v}" for g, vals in HEAD_GROUPS.items() for v in vals]
        missing = [h for h in needed if h not in heads]
        if missing:
            raise ModelError(f"detector model lacks heads {missing}")
        W = np.array([heads[h]["coef"] for h in needed], np.float64).T
        if W.shape[0] != len(names):
            raise ModelError("detector model's weights do not match its feature list")
        return cls(
            names,
            np.asarray(d["mean"], float),
            np.asarray(d["scale"], float),
            needed,
            W,
            np.array([heads[h]["intercept"] for h in needed], float),
            np.array([heads[h]["A"] for h in needed], float),
            np.array([heads[h]["B"] for h in needed], float),
        )


class Detector:
    """Colour-histogram SVM detector over depth-filtered sub-windows (paper §4).

    Parameters
    ----------
    heads : dict mode -> :class:`HeadSet` ("rgbd" and "rgb").
    centre_model : per-class 3-D correction (:class:`CentreModel`).
    min_score : keep detections with P(object) at least this.
    nms_iou : non-maximum suppression overlap.
    containment : also suppress a window of the same class that a better one covers
        this much of (intersection over the smaller area).
    search : the :class:`WindowSearch` (mask, proposals, features).
    stack : the :class:`~tgg_cli.perception.stacking.StackTest` that keeps a window
        nested in another of the same class when its object stands on the other's
        (a box on a box) and splits their pixels by height for the 3-D box (default
        one; ``False`` turns it off).
    """

    def __init__(
        self,
        heads: dict[str, HeadSet],
        centre_model: CentreModel | None = None,
        min_score: float = 0.5,
        nms_iou: float = 0.45,
        containment: float = 0.7,
        search: WindowSearch | None = None,
        info: dict[str, Any] | None = None,
        stack: StackTest | bool | None = None,
    ):
        if set(heads) != set(FEATURE_NAMES):
            raise ModelError(f"detector needs heads for modes {sorted(FEATURE_NAMES)}")
        self.heads = heads
        self.centre_model = centre_model or CentreModel()
        self.min_score = min_score
        self.nms_iou = nms_iou
        self.containment = containment
        self.search = search or WindowSearch()
        self.stack = StackTest() if stack is None else (stack or None)
        self.info = info or {}
        self.last_note_: str | None = None
        self._head_index_cache: dict[tuple, dict[str, np.ndarray]] = {}

    # ------------------------------------------------------------------ persistence
    @classmethod
    def load(cls, path: str | os.PathLike | None = None) -> Detector:
        """Load a model file (default: the shipped ``tgg_cli/models/detector.json``)."""
        p = Path(path) if path is not None else DEFAULT_MODEL
        if not p.is_file():
            raise ModelError(f"no detector model at {p}; run `tgg train detector` first")
        try:
            d = json.loads(p.read_text())
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
            raise ModelError(f"cannot read detector model {p}: {e}") from None
        if not isinstance(d, dict) or d.get("format") != MODEL_FORMAT:
            raise ModelError(f"{p} is not a tgg detector model")
        if d.get("version") != MODEL_VERSION:
            raise ModelError(
                f"{p} has model version {d.get('version')}, this code reads "
                f"{MODEL_VERSION}; retrain with `tgg train detector`"
            )
        try:
            heads = {m: HeadSet.from_json(d["modes"][m], m) for m in FEATURE_NAMES}
        except (KeyError, TypeError, ValueError) as e:
            raise ModelError(f"detector model {p} is incomplete: {e}") from None
        params = d.get("params", {})
        search = WindowSearch(min_height=float(params.get("min_height", 0.012)))
        return cls(
            heads,
            CentreModel.from_json(d.get("centre_model", {})),
            min_score=float(params.get("min_score", 0.5)),
            nms_iou=float(params.get("nms_iou", 0.45)),
            containment=float(params.get("containment", 0.7)),
            search=search,
            info=d.get("training", {}),
        )

    def to_json(self) -> dict[str, Any]:
        return {
            "format": MODEL_FORMAT,
            "version": MODEL_VERSION,
            "modes": {m: h.to_json() for m, h in self.heads.items()},
            "centre_model": self.centre_model.to_json(),
            "params": {
                "min_score": self.min_score,
                "nms_iou": self.nms_iou,
                "containment": self.containment,
                "min_height": self.search.min_height,
            },
            "training": self.info,
        }

    def save(self, path: str | os.PathLike) -> Path:
        """Write the model atomically (:func:`tgg_cli.atomic.write_json_atomic`)."""
        return write_json_atomic(path, self.to_json(), indent=1)

    # ------------------------------------------------------------------ detection
    def detect(
        self,
        color_rgb: np.ndarray,
        depth_mm: np.ndarray | None,
        intrinsics: Intrinsics,
        world_from_camera: np.ndarray | None,
    ) -> list[Detection]:
        """Detect objects and the hand in one frame.

        color_rgb : array, shape (H, W, 3), uint8 RGB.
        depth_mm : array, shape (H, W), uint16 millimetres (0 = no reading), or None.
        intrinsics : the colour camera's pinhole intrinsics (rescaled if the image size
            differs from theirs).
        world_from_camera : 4x4 transform camera -> world; None means the default
            scene camera (``scene.camera_pose()``).
        Returns detections, best first; ``last_note_`` says why a frame fell back to
        image-only windows (None otherwise).
        """
        if not isinstance(intrinsics, Intrinsics):
            raise InputError("intrinsics must be a tgg_cli.scene.Intrinsics")
        T = check_pose(world_from_camera)
        fs = self.search.run(color_rgb, depth_mm, intrinsics, T)
        self.last_note_ = fs.note
        return self.detections_from_search(fs, camera_pose() if T is None else T)

    def score(self, fs: FrameSearch) -> np.ndarray:
        """Head probabilities for every candidate window, shape (n, n_heads)."""
        if len(fs.boxes) == 0:
            return np.zeros((0, len(self.heads[fs.mode].names_)))
        return self.heads[fs.mode].probabilities(fs.X)

    def detections_from_search(self, fs: FrameSearch, T: np.ndarray) -> list[Detection]:
        """Score, suppress and localise the windows of one :class:`FrameSearch`."""
        P = self.score(fs)
        if len(P) == 0:
            return []
        idx = self._head_index(fs.mode)
        obj = P[:, idx["object"]].max(axis=1)
        label = np.argmax(P[:, idx["class"]], axis=1)
        stacked = None
        crop = fs.crop_boxes(fs.boxes) if len(fs.boxes) else fs.boxes
        if fs.mode == "rgbd" and fs.height is not None and self.stack is not None:
            stacked = self._stacked_test(fs, crop)
        keep = non_max_suppression(
            fs.boxes.astype(float),
            obj,
            self.nms_iou,
            self.min_score,
            labels=label,
            containment=self.containment,
            nested_ok=stacked,
        )
        if len(keep) == 0:
            return []
        layers = None
        if stacked is not None and len(keep) > 1:
            layers = self.stack.layers(crop[keep], fs.fg, fs.height)
        # one-vs-rest probabilities -> distributions (uniform when all are ~0)
        Pk = P[keep]
        dists = {}
        for g in PROPERTY_GROUPS:
            G = Pk[:, idx[g]]
            tot = G.sum(axis=1, keepdims=True)
            ok = tot > 1e-12
            dists[g] = np.where(ok, G / np.where(ok, tot, 1.0), 1.0 / G.shape[1])
        cls_of = np.argmax(dists["class"], axis=1).tolist()
        dists = {g: d.tolist() for g, d in dists.items()}
        out: list[Detection] = []
        vbs = [None] * len(keep)
        if fs.mode == "rgbd" and fs.plane is not None:
            vbs = visible_boxes(
                crop[keep],
                fs.fg,
                fs.z_m,
                fs.plane,
                fs.intrinsics,
                T,
                table_z=table_height(fs.plane, T),
                height=fs.height,
                layers=layers,
            )
        for n_kept, (i, vb) in enumerate(zip(keep.tolist(), vbs, strict=True)):
            dist = {
                g: dict(zip(HEAD_GROUPS[g], dists[g][n_kept], strict=True)) for g in PROPERTY_GROUPS
            }
            if vb is not None:
                centre, extent = self.centre_model.apply(vb, DETECTOR_CLASSES[cls_of[n_kept]])
            else:
                centre, extent = locate_without_depth(crop[i], fs.intrinsics, T, fs.plane)
            out.append(
                Detection(
                    box=tuple(map(float, fs.boxes[i].tolist())),
                    cls=dist["class"],
                    colour=dist["colour"],
                    size=dist["size"],
                    centre=tuple(np.asarray(centre, float).tolist()),
                    extent=tuple(np.maximum(extent, 0.0).tolist()),
                    score=float(obj[i]),
                )
            )
        return out

    def _head_index(self, mode: str) -> dict[str, np.ndarray]:
        """Columns of the head probabilities per group ("object", "class", ...), cached."""
        key = (mode, id(self.heads[mode]))
        if key not in self._head_index_cache:
            col = {n: i for i, n in enumerate(self.heads[mode].names_)}
            self._head_index_cache[key] = {
                g: np.array([col[f"{g}:{v}"] for v in vals]) for g, vals in HEAD_GROUPS.items()
            }
        return self._head_index_cache[key]

    def _stacked_test(self, fs: FrameSearch, crop: np.ndarray):
        """``f(outer, inner) -> bool``: does window ``inner`` stand on window ``outer``?

        A cheap look at the integral images first (the inner window's mean height must
        exceed that of the rest of the outer window), then :meth:`StackTest.plateau_under`.
        """
        S = fs.features.integs[:2] if fs.features is not None else None

        def sums(b: np.ndarray) -> np.ndarray:
            x0, y0, x1, y1 = (int(v) for v in b)
            return np.array([s[y1, x1] - s[y0, x1] - s[y1, x0] + s[y0, x0] for s in S])

        def test(outer: int, inner: int) -> bool:
            bo, bi = crop[outer], crop[inner]
            if S is not None:
                so, si = sums(bo), sums(bi)
                n_ring = so[0] - si[0]
                if si[0] < 1 or n_ring < 1:
                    return False
                if si[1] / si[0] < (so[1] - si[1]) / n_ring + self.stack.rise:
                    return False
            return self.stack.plateau_under(bo, bi, fs.fg, fs.height) is not None

        return test
