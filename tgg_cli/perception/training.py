"""Training the detector from labelled frames (the corpus's label frames).

Every labelled frame goes through the same :class:`WindowSearch` the detector
uses, in both modes (``rgbd`` and image-only ``rgb``).  Candidate windows are
labelled against the ground-truth boxes:

* positive — IoU >= ``pos_iou`` with an object (or the hand), or the best window
  of an object when that reaches ``min_best_iou``;
* negative — IoU < ``neg_iou`` with every labelled box, or a *merge* (a window that
  holds most of two objects, e.g. the hand and what it holds);
* the rest (partial windows) are left out.

Episodes are split deterministically into a *fit* set (SVM weights) and a
*calibration* set (Platt scaling on held-out windows).  Heads: ``object:<c>``
(windows of class c vs background, one per DETECTOR_CLASSES entry), and, trained on
positive windows, one-vs-rest ``class:*``, ``colour:*`` and ``size:*`` (objects only).
The per-class 3-D correction (:class:`CentreModel`) is fitted on the fit set.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.perception.detector import (
    DEFAULT_MODEL,
    FEATURE_NAMES,
    HEAD_GROUPS,
    PROPERTY_GROUPS,
    Detector,
    HeadSet,
)
from tgg_cli.perception.features import LID_NAMES
from tgg_cli.perception.localise import CentreModel, visible_box
from tgg_cli.perception.search import WindowSearch
from tgg_cli.perception.svm import LinearSVM, PlattScaler
from tgg_cli.perception.windows import box_iou
from tgg_cli.scene import Intrinsics

log = logging.getLogger("tgg.perception")

TRAIN_FRAME_STRIDE = 5  # every 5th corpus frame (neighbours are nearly identical)


@dataclass
class LabelledObject:
    """Ground truth for one object (or the hand) in one frame."""

    box: tuple[float, float, float, float]  # image box x0, y0, x1, y1 [px] of the visible part
    cls: str  # one of DETECTOR_CLASSES
    colour: str | None  # one of COLOURS (None for the hand)
    size: str | None  # one of SIZES (None for the hand)
    centre: tuple[float, float, float]  # bounding-box centre, world [m]
    extent: tuple[float, float, float]  # bounding-box size along world x, y, z [m]
    visible: float = 1.0  # visible fraction in [0, 1]
    oid: str = ""  # object symbol ("" for the hand / unknown)
    on: str | None = None  # what it stands on: an object id, "table", or
    # None (held, or unknown)


@dataclass
class LabelledFrame:
    """One RGB-D frame with its ground truth."""

    color: np.ndarray  # (H, W, 3) uint8 RGB
    depth_mm: np.ndarray | None  # (H, W) uint16 mm
    intrinsics: Intrinsics
    world_from_camera: np.ndarray  # (4, 4)
    objects: list[LabelledObject]
    episode: str = ""  # split unit (frames of one episode stay together)
    t: float = 0.0
    source: str = ""  # the corpus folder it came from (calibration split per source)


@dataclass
class WindowSet:
    """Labelled windows of one mode.  X (n, d); y_obj (n,) bool; labels per positive."""

    X: list[np.ndarray] = field(default_factory=list)
    obj: list[np.ndarray] = field(default_factory=list)
    cls: list[str | None] = field(default_factory=list)
    colour: list[str | None] = field(default_factory=list)
    size: list[str | None] = field(default_factory=list)

    def add(
        self, X: np.ndarray, pos_of: np.ndarray, neg: np.ndarray, objects: list[LabelledObject]
    ) -> None:
        for i in range(len(X)):
            if pos_of[i] >= 0:
                o = objects[pos_of[i]]
                self.X.append(X[i])
                self.obj.append(np.array(True))
                self.cls.append(o.cls)
                self.colour.append(o.colour)
                self.size.append(o.size)
            elif neg[i]:
                self.X.append(X[i])
                self.obj.append(np.array(False))
                self.cls.append(None)
                self.colour.append(None)
                self.size.append(None)

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        X = np.asarray(self.X, np.float64)
        return (
            X,
            np.asarray(self.obj, bool),
            np.asarray(self.cls, object),
            np.asarray(self.colour, object),
            np.asarray(self.size, object),
        )


class DetectorTrainer:
    """Fits a :class:`Detector` to labelled frames.

    Parameters
    ----------
    C : SVM regularisation (inverse strength) for every head.
    pos_iou, neg_iou, min_best_iou : window labelling thresholds (see module doc).
    min_visible : objects less visible than this are neither positives nor
        counted as background (their windows are left out).
    merge_cover, merge_iou : a window holding at least ``merge_cover`` of two labelled
        boxes is background unless its IoU with one of them reaches ``merge_iou``.
    calib_fraction : share of episodes held out for Platt scaling.
    max_negatives_per_frame : subsample background windows per frame.
    class_weighted : in the property heads (class, colour, size), weigh every class of
        object the same (window weight ``n / (n_classes n_c)``), so a class with few
        examples (the cans) counts as much among a head's negatives as the others —
        the ``class:cup`` head must learn that a can is not a cup.
    seed : random seed (episode split, negative subsampling).
    property_only : features the objectness heads (``object:*``) do not use (their
        weights are 0): the lid cues (``features.LID_NAMES``) tell a can from a cup,
        not an object from background, and left out of objectness they leave the
        windows that are kept as they were without them.
    """

    def __init__(
        self,
        C: float = 1.0,
        pos_iou: float = 0.6,
        neg_iou: float = 0.45,
        min_best_iou: float = 0.5,
        min_visible: float = 0.3,
        merge_cover: float = 0.6,
        merge_iou: float = 0.8,
        calib_fraction: float = 0.25,
        max_negatives_per_frame: int = 40,
        seed: int = 0,
        search: WindowSearch | None = None,
        class_weighted: bool = False,
        property_only: tuple[str, ...] = LID_NAMES,
    ):
        self.C = C
        self.pos_iou = pos_iou
        self.neg_iou = neg_iou
        self.min_best_iou = min_best_iou
        self.min_visible = min_visible
        self.merge_cover = merge_cover
        self.merge_iou = merge_iou
        self.calib_fraction = calib_fraction
        self.max_negatives_per_frame = max_negatives_per_frame
        self.seed = seed
        self.search = search or WindowSearch()
        self.class_weighted = class_weighted
        self.property_only = tuple(property_only)

    # ----------------------------------------------------------------- windows
    def label_windows(
        self, boxes: np.ndarray, objects: list[LabelledObject], rng: np.random.Generator
    ) -> tuple[np.ndarray, np.ndarray]:
        """For each window: index of the object it is a positive of (-1 none), negative mask."""
        n = len(boxes)
        pos_of = np.full(n, -1)
        neg = np.ones(n, bool)
        if n == 0 or not objects:
            return pos_of, self._subsample(neg, rng)
        gt = np.array([o.box for o in objects], float)
        iou = box_iou(boxes.astype(float), gt)  # (n, m)
        usable = np.array([o.visible >= self.min_visible for o in objects])
        best_gt = iou.argmax(1)
        best = iou.max(1)
        # a window that holds most of two labelled objects is a merge: background unless
        # it is nearly exactly one of them (an apple standing on a box is inside the box)
        covered = _covered(boxes.astype(float), gt) >= self.merge_cover
        merge = (covered & usable[None, :]).sum(1) >= 2
        merge &= best < self.merge_iou
        neg = (best < self.neg_iou) | merge
        is_pos = (best >= self.pos_iou) & usable[best_gt] & ~merge
        pos_of[is_pos] = best_gt[is_pos]
        for j in np.nonzero(usable)[0]:
            k = int(np.argmax(iou[:, j]))
            if (
                iou[k, j] >= self.min_best_iou
                and pos_of[k] < 0
                and best_gt[k] == j
                and not merge[k]
            ):
                pos_of[k] = j
                neg[k] = False
        return pos_of, self._subsample(neg, rng)

    def _subsample(self, neg: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        idx = np.nonzero(neg)[0]
        if len(idx) > self.max_negatives_per_frame:
            keep = rng.choice(idx, self.max_negatives_per_frame, replace=False)
            neg = np.zeros_like(neg)
            neg[keep] = True
        return neg

    def collect(
        self, frames: Iterable[LabelledFrame], calib_episodes: set[str]
    ) -> tuple[dict[str, WindowSet], dict[str, WindowSet], dict]:
        """Featurise every frame in both modes; returns fit and calibration window sets."""
        rng = np.random.default_rng(self.seed)
        fit = {m: WindowSet() for m in FEATURE_NAMES}
        cal = {m: WindowSet() for m in FEATURE_NAMES}
        geo: dict[str, list] = {"boxes": [], "cls": [], "centre": [], "extent": []}
        n_frames = 0
        for fr in frames:
            n_frames += 1
            target = cal if fr.episode in calib_episodes else fit
            for mode in FEATURE_NAMES:
                fs = self.search.run(
                    fr.color,
                    fr.depth_mm if mode == "rgbd" else None,
                    fr.intrinsics,
                    fr.world_from_camera,
                    mode=mode,
                )
                if fs.mode != mode:
                    continue
                pos_of, neg = self.label_windows(fs.boxes, fr.objects, rng)
                target[mode].add(fs.X, pos_of, neg, fr.objects)
                if mode == "rgbd" and target is fit and fs.plane is not None:
                    for i in np.nonzero(pos_of >= 0)[0]:
                        o = fr.objects[pos_of[i]]
                        vb = visible_box(
                            fs.crop_boxes(fs.boxes[i][None])[0],
                            fs.fg,
                            fs.z_m,
                            fs.plane,
                            fs.intrinsics,
                            fr.world_from_camera,
                        )
                        if vb is not None and o.visible >= 0.7:
                            geo["boxes"].append(vb)
                            geo["cls"].append(o.cls)
                            geo["centre"].append(o.centre)
                            geo["extent"].append(o.extent)
            if n_frames % 200 == 0:
                log.info("featurised %d frames", n_frames)
        if n_frames == 0:
            raise InputError("no labelled frames to train the detector on")
        geo["n_frames"] = n_frames
        return fit, cal, geo

    # ----------------------------------------------------------------- fitting
    def fit(self, frames: Iterable[LabelledFrame] | list[LabelledFrame]) -> Detector:
        """Train on the frames (their episodes are split into fit / calibration)."""
        frames = list(frames) if not isinstance(frames, list) else frames
        calib: set[str] = set()
        for src in sorted({f.source for f in frames}):  # per corpus folder, so a small
            calib |= self.split_episodes(
                sorted(
                    {
                        f.episode
                        for f in frames  # folder (the cans)
                        if f.source == src
                    }
                )
            )  # is held out too
        fit, cal, geo = self.collect(frames, calib)
        self.untrained_heads_: dict[str, list[str]] = {}
        heads = {m: self.fit_heads(fit[m], cal[m], m) for m in FEATURE_NAMES}
        cm = CentreModel()
        if geo["boxes"]:
            cm.fit(
                geo["boxes"],
                geo["cls"],
                np.asarray(geo["centre"], float),
                np.asarray(geo["extent"], float),
            )
        info = {
            "seed": self.seed,
            "C": self.C,
            "class_weighted": self.class_weighted,
            "property_only": list(self.property_only),
            "frames": geo["n_frames"],
            "episodes": len({f.episode for f in frames}),
            "calibration_episodes": len(calib),
            "windows": {m: len(fit[m].X) + len(cal[m].X) for m in FEATURE_NAMES},
            "untrained_heads": self.untrained_heads_,
        }
        return Detector(heads, cm, search=self.search, info=info)

    def split_episodes(self, episodes: list[str]) -> set[str]:
        """Deterministic held-out set of episodes for calibration (at least one)."""
        if len(episodes) < 2:
            return set()
        rng = np.random.default_rng(self.seed + 1)
        k = max(1, int(round(self.calib_fraction * len(episodes))))
        return set(rng.choice(episodes, k, replace=False).tolist())

    def fit_heads(self, fit: WindowSet, cal: WindowSet, mode: str) -> HeadSet:
        """Standardise, train every binary SVM, and Platt-calibrate it on ``cal``."""
        X, y_obj, cls, colour, size = fit.arrays()
        if len(cal.X) == 0:  # no held-out episodes: calibrate on the fit windows
            Xc, yc_obj, ccls, ccol, csize = X, y_obj, cls, colour, size
        else:
            Xc, yc_obj, ccls, ccol, csize = cal.arrays()
        if len(X) == 0 or y_obj.all() or not y_obj.any():
            raise InputError(f"not enough {mode} windows to train on (need objects and background)")
        mean = X.mean(0)
        scale = X.std(0)
        scale[scale < 1e-6] = 1.0
        Z, Zc = (X - mean) / scale, (Xc - mean) / scale
        # the objectness heads see the features less the property-only ones (set to 0,
        # the training mean, so they get weight 0)
        drop = [i for i, n in enumerate(FEATURE_NAMES[mode]) if n in self.property_only]
        if drop:
            Zo, Zoc = Z.copy(), Zc.copy()
            Zo[:, drop] = 0.0
            Zoc[:, drop] = 0.0
        else:
            Zo, Zoc = Z, Zc
        names, W, b, A, B = [], [], [], [], []

        untrained: list[str] = []

        def head(
            name: str,
            rows: np.ndarray,
            y: np.ndarray,
            rows_c: np.ndarray,
            y_c: np.ndarray,
            weight: np.ndarray | None = None,
            objectness: bool = False,
        ) -> None:
            names.append(name)
            if not y.any():
                # nothing of this value in the training frames (the corpus has no cans):
                # a constant head at Platt's prior for an unseen class, 1 / (n + 2)
                untrained.append(name)
                W.append(np.zeros(Z.shape[1]))
                b.append(0.0)
                A.append(0.0)
                B.append(float(np.log(len(y) + 1.0)))
                return
            if y.all() or not y.any():
                raise InputError(f"head {name} ({mode}) has no examples of one side")
            Zf, Zfc = (Zo, Zoc) if objectness else (Z, Zc)
            svm = LinearSVM(C=self.C).fit(Zf[rows], y, sample_weight=weight)
            fc = svm.decision_function(Zfc[rows_c])
            if y_c.all() or not y_c.any():  # calibration set lacks a side: use fit set
                fc, y_c = svm.decision_function(Zf[rows]), y
            platt = PlattScaler().fit(fc, y_c)
            W.append(svm.coef_)
            b.append(svm.intercept_)
            A.append(platt.A_)
            B.append(platt.B_)

        # objectness per class: windows of class c vs background (other classes left out)
        for c in HEAD_GROUPS["object"]:
            rows = ~y_obj | (cls == c)
            rows_c = ~yc_obj | (ccls == c)
            head(f"object:{c}", rows, cls[rows] == c, rows_c, ccls[rows_c] == c, objectness=True)
        for group in PROPERTY_GROUPS:
            values = HEAD_GROUPS[group]
            lab, lab_c = {"class": (cls, ccls), "colour": (colour, ccol), "size": (size, csize)}[
                group
            ]
            rows = y_obj & np.array([v is not None for v in lab])
            rows_c = yc_obj & np.array([v is not None for v in lab_c])
            weight = _class_weights(cls[rows]) if self.class_weighted else None
            for v in values:
                head(f"{group}:{v}", rows, lab[rows] == v, rows_c, lab_c[rows_c] == v, weight)
        self.untrained_heads_[mode] = untrained
        return HeadSet(
            FEATURE_NAMES[mode],
            mean,
            scale,
            names,
            np.array(W).T,
            np.array(b),
            np.array(A),
            np.array(B),
        )


def _class_weights(cls: np.ndarray) -> np.ndarray:
    """Per-window weights, shape (n,), giving every class present the same total weight."""
    names, inverse, counts = np.unique(cls.astype(str), return_inverse=True, return_counts=True)
    return len(cls) / (len(names) * counts[inverse].astype(np.float64))


def _covered(windows: np.ndarray, gt: np.ndarray) -> np.ndarray:
    """Fraction of each labelled box inside each window, shape (n_windows, n_gt)."""
    ix = np.clip(
        np.minimum(windows[:, None, 2], gt[None, :, 2])
        - np.maximum(windows[:, None, 0], gt[None, :, 0]),
        0,
        None,
    )
    iy = np.clip(
        np.minimum(windows[:, None, 3], gt[None, :, 3])
        - np.maximum(windows[:, None, 1], gt[None, :, 1]),
        0,
        None,
    )
    area = np.maximum((gt[:, 2] - gt[:, 0]) * (gt[:, 3] - gt[:, 1]), 1e-9)
    return ix * iy / area[None, :]


DEFAULT_CORPUS_DIRS = (Path("recordings/corpus"), Path("recordings/detector-cans"))
CANS_SPEC = Path("corpus/detector/cans.yaml")  # builds recordings/detector-cans
SMALL_FOLDER = 100  # a folder with fewer training recordings than this is supplementary:
SMALL_FOLDER_STRIDE = 2  # every 2nd frame of it is read, so its few objects weigh more


def ensure_can_scenes(
    out_dir: str | Path = DEFAULT_CORPUS_DIRS[1], spec: str | Path = CANS_SPEC, workers: int = 1
) -> Path:
    """Build the detector's can scenes (``corpus/detector/cans.yaml``) if ``out_dir`` lacks them.

    Returns ``out_dir``.  The built-in corpus has no cans; these 24 short clips
    teach the ``can`` class.  Rendering takes well under a minute.
    """
    from tgg_cli.corpus.build import build_corpus

    out = Path(out_dir)
    if (out / "index.json").is_file():
        return out
    if not Path(spec).is_file():
        raise InputError(
            f"{out}: missing, and its spec {spec} is not here to build it from "
            "(run from the repository root)"
        )
    log.warning("%s is missing: building it from %s (the detector's can scenes)", out, spec)
    build_corpus(out, spec=spec, workers=workers, progress=False)
    return out


def train_detector(corpus_dirs=None, out=None, seed: int = 0) -> Path:
    """Train the detector on the label frames of one or more built corpora; write the model.

    corpus_dirs : a folder written by ``tgg corpus build``, or a list of them
        (default: ``recordings/corpus`` and ``recordings/detector-cans``, the latter
        built from ``corpus/detector/cans.yaml`` first if it is missing).  Each
        folder's recordings are split into train / test by the same CRC32 rule
        (:func:`corpus_frames.split_of`); only train recordings are read.  A small
        folder (< ``SMALL_FOLDER`` training recordings) is read every
        ``SMALL_FOLDER_STRIDE``-th frame instead of every ``TRAIN_FRAME_STRIDE``-th.
    out : model path (default: the shipped ``tgg_cli/models/detector.json``).
    Returns the path written.  The benchmark's held-out recordings are never used.
    """
    from tgg_cli.perception.corpus_frames import corpus_label_frames, corpus_recordings

    if corpus_dirs is None:
        dirs = [DEFAULT_CORPUS_DIRS[0], ensure_can_scenes()]
    elif isinstance(corpus_dirs, str | Path):
        dirs = [Path(corpus_dirs)]
    else:
        dirs = [Path(d) for d in corpus_dirs]
    if not dirs:
        raise InputError("no corpus folder to train the detector on")
    if len({d.resolve() for d in dirs}) != len(dirs):
        raise InputError("a corpus folder is given twice")
    frames: list[LabelledFrame] = []
    strides = {}
    for d in dirs:
        n_train = len(corpus_recordings(d, split="train"))
        stride = TRAIN_FRAME_STRIDE if n_train >= SMALL_FOLDER else SMALL_FOLDER_STRIDE
        strides[str(d)] = stride
        for fr in corpus_label_frames(d, split="train", seed=seed, frame_stride=stride):
            fr.source = str(d)
            fr.episode = f"{d.name}/{fr.episode}"  # ids may repeat across folders
            frames.append(fr)
        log.info("%s: %d training recordings, every %d-th frame", d, n_train, stride)
    det = DetectorTrainer(seed=seed).fit(frames)
    det.info["corpus"] = [str(d) for d in dirs]
    det.info["frame_stride"] = strides
    return det.save(out if out is not None else DEFAULT_MODEL)
