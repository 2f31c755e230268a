"""Detector figures on corpus frames held out from training (issue 4).

    .venv/bin/python benchmarks/perception.py [--corpus DIR] [--model FILE] [--quick] [--json]

Accuracy on the corpus's *test* split (episodes whose id hashes to it; training
never sees them): detection recall and precision for objects at least half
visible (IoU >= 0.5), class / colour / size accuracy, median 3-D centre error, hand
recall.  Speed on one core (OpenCV and BLAS limited to one thread), as frames per
CPU-second of the detector (the figure least affected by what else the machine
runs) and per wall-clock second: at 320x240 (the corpus frames) and at 640x480 (the
same frames upsampled, intrinsics scaled), on an evenly spaced subset of the
held-out frames (240, ``--quick`` 60), 5 alternating passes per resolution so that
both see the same load, the fastest pass reported (see :func:`timed`).

Stacked objects (``stacked``): the same figures for the counted objects that stand on
another object (``upper``: a box, a fruit or a cup on a box) and for the objects
they stand on (``support``), with ``both`` the share of such stacks where the two
are found; ``stacked_upper_recall`` and ``stacked_support_recall`` repeat them at
the top level.

Cans: the built-in corpus has none, so the can figures come from the test split of
the detector's can scenes (``--cans``, default recordings/detector-cans, built from
corpus/detector/cans.yaml): ``can_class_accuracy`` (held-out cans found and called
"can"), ``can_recall``, the cans' confusion, the cups' class accuracy in the same
scenes (the can/cup distinction), the usual figures over those scenes, and
``false_cans_on_corpus`` (detections called "can" on the corpus's test frames,
which hold no can).
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import gc  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402

from tgg_cli.errors import TggError  # noqa: E402
from tgg_cli.perception import Detector  # noqa: E402
from tgg_cli.perception.corpus_frames import corpus_label_frames  # noqa: E402
from tgg_cli.perception.evaluation import DetectionScore  # noqa: E402
from tgg_cli.perception.geometry import scaled_intrinsics  # noqa: E402
from tgg_cli.perception.training import LabelledFrame, LabelledObject  # noqa: E402

CAN_TARGETS = {"can_class_accuracy": 0.97, "can_recall": 0.97}
TARGETS = {
    "recall": 0.97,
    "precision": 0.97,
    "class_accuracy": 0.97,
    "colour_accuracy": 0.98,
    "size_accuracy": 0.95,
    "centre_error_cm": 1.5,
    "hand_recall": 0.95,
    "fps_320x240": 200.0,
    "fps_640x480": 60.0,
}


def upsample(fr: LabelledFrame, factor: int = 2) -> LabelledFrame:
    """The same frame at ``factor`` times the resolution (boxes and intrinsics scaled)."""
    h, w = fr.color.shape[:2]
    color = cv2.resize(fr.color, (w * factor, h * factor), interpolation=cv2.INTER_LINEAR)
    depth = cv2.resize(fr.depth_mm, (w * factor, h * factor), interpolation=cv2.INTER_NEAREST)
    K = scaled_intrinsics(fr.intrinsics, w * factor, h * factor)
    objs = [
        LabelledObject(
            tuple(v * factor for v in o.box),
            o.cls,
            o.colour,
            o.size,
            o.centre,
            o.extent,
            o.visible,
            o.oid,
            o.on,
        )
        for o in fr.objects
    ]
    return LabelledFrame(color, depth, K, fr.world_from_camera, objs, fr.episode, fr.t)


def timed(
    det: Detector, frames: list[LabelledFrame], big: list[LabelledFrame], repeats: int = 5
) -> dict[str, float]:
    """Frames per CPU second and per wall second of ``det`` at both resolutions.

    ``frames`` (320x240) and ``big`` (the same frames at 640x480) are timed in
    alternating passes (small then large, large then small, ...), so both figures see
    the same machine load (interleaving them frame by frame instead would charge each
    320x240 frame for the 640x480 frame that flushed the caches before it).  As with
    ``timeit``, the figure is the fastest pass (the others are slowed by whatever else
    the machine runs; the mean over passes is reported too), and the garbage
    collector is paused while timing: its pauses depend on the caller's heap (here
    ~1700 decoded frames), not on the detector.
    """
    for fr in frames[:3] + big[:3]:  # warm-up: caches, plane fit
        det.detect(fr.color, fr.depth_mm, fr.intrinsics, fr.world_from_camera)
    cpu: dict[str, list[float]] = {"small": [], "big": []}
    wall: dict[str, list[float]] = {"small": [], "big": []}
    gc.collect()
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        for r in range(repeats):
            passes = (("small", frames), ("big", big))
            for key, group in passes if r % 2 == 0 else passes[::-1]:
                c0, w0 = time.process_time(), time.perf_counter()
                for fr in group:
                    det.detect(fr.color, fr.depth_mm, fr.intrinsics, fr.world_from_camera)
                cpu[key].append(time.process_time() - c0)
                wall[key].append(time.perf_counter() - w0)
    finally:
        if was_enabled:
            gc.enable()
    n = len(frames)

    def rate(ts: list[float]) -> float:
        return n / max(min(ts), 1e-9)

    def mean_rate(ts: list[float]) -> float:
        return n * len(ts) / max(sum(ts), 1e-9)

    return {
        "fps_320x240": rate(cpu["small"]),
        "fps_640x480": rate(cpu["big"]),
        "wall_fps_320x240": rate(wall["small"]),
        "wall_fps_640x480": rate(wall["big"]),
        "fps_320x240_mean": mean_rate(cpu["small"]),
        "fps_640x480_mean": mean_rate(cpu["big"]),
        "fps_320x240_passes": [n / max(t, 1e-9) for t in cpu["small"]],
        "speed_frames": n,
        "speed_repeats": repeats,
    }


def score_frames(det: Detector, frames: list[LabelledFrame]) -> DetectionScore:
    """Scores of ``det`` on ``frames`` (no timing)."""
    score = DetectionScore()
    for fr in frames:
        score.add(fr, det.detect(fr.color, fr.depth_mm, fr.intrinsics, fr.world_from_camera))
    return score


def can_figures(det: Detector, cans_dir: Path, quick: bool) -> dict:
    """Figures on the held-out can scenes (see the module doc)."""
    frames = list(
        corpus_label_frames(cans_dir, split="test", seed=0, frame_stride=6 if quick else 3)
    )
    score = score_frames(det, frames)
    fig = score.figures()
    can, cup = score.class_figures("can"), score.class_figures("cup")
    return {
        "can_class_accuracy": can["class_accuracy"],
        "can_recall": can["recall"],
        "can_n_objects": can["n_objects"],
        "can_confusion": can["confusion"],
        "cup_class_accuracy_can_scenes": cup["class_accuracy"],
        "can_scenes": {
            k: fig[k]
            for k in (
                "recall",
                "precision",
                "class_accuracy",
                "colour_accuracy",
                "size_accuracy",
                "centre_error_cm",
                "hand_recall",
                "n_objects",
            )
        }
        | {"n_frames": len(frames)},
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", type=Path, default=Path("recordings/corpus"))
    ap.add_argument(
        "--cans",
        type=Path,
        default=Path("recordings/detector-cans"),
        help="the detector's can scenes (tgg corpus build --spec "
        "corpus/detector/cans.yaml -o DIR); '' to skip",
    )
    ap.add_argument("--model", type=Path, default=None, help="default: the shipped model")
    ap.add_argument("--quick", action="store_true", help="fewer frames (under a minute)")
    ap.add_argument("--json", action="store_true", help="print one JSON document")
    args = ap.parse_args(argv)
    cv2.setNumThreads(1)
    try:
        det = Detector.load(args.model)
        stride, max_recs = (9, 25) if args.quick else (3, None)
        frames = list(
            corpus_label_frames(
                args.corpus, split="test", seed=0, frame_stride=stride, max_recordings=max_recs
            )
        )
    except TggError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    score = score_frames(det, frames)
    cans = {}
    if str(args.cans) not in ("", "."):
        try:
            cans = can_figures(det, args.cans, args.quick)
        except TggError as e:
            print(f"warning: no can figures: {e}", file=sys.stderr)
    # speed: an evenly spaced subset of the same held-out frames, at both resolutions
    n_speed = 60 if args.quick else 240
    small = frames[:: max(1, len(frames) // n_speed)][:n_speed]
    big = [upsample(f) for f in small]
    score640 = score_frames(det, big)
    speed = timed(Detector.load(args.model), small, big)
    fig = score.figures()
    stacked = score.stack_figures()
    doc = {
        "recall": fig["recall"],
        "precision": fig["precision"],
        "class_accuracy": fig["class_accuracy"],
        "colour_accuracy": fig["colour_accuracy"],
        "size_accuracy": fig["size_accuracy"],
        "centre_error_cm": fig["centre_error_cm"],
        "hand_recall": fig["hand_recall"],
        **speed,
        "recall_640x480": score640.figures()["recall"],
        "n_frames": len(frames),
        "n_objects": fig["n_objects"],
        "n_hand_frames": fig["n_hand_frames"],
        "misses_by_class": score.per_class_misses,
        "false_cans_on_corpus": score.n_called.get("can", 0),
        "stacked": stacked,
        "stacked_upper_recall": stacked["upper"]["recall"],
        "stacked_support_recall": stacked["support"]["recall"],
        **cans,
        "quick": args.quick,
        "model": str(args.model or "shipped"),
        "corpus": str(args.corpus),
    }
    if args.json:
        print(json.dumps(doc, indent=2))
        return 0
    print(
        f"perception on {len(frames)} held-out corpus frames ({fig['n_objects']} objects "
        f"at least half visible, {fig['n_hand_frames']} frames with the hand)"
    )
    print(f"{'figure':<18}{'measured':>12}{'target':>10}  ok")
    for k, target in TARGETS.items():
        v = doc[k]
        ok = v <= target if k == "centre_error_cm" else v >= target
        print(f"{k:<18}{v:>12.3f}{target:>10.3f}  {'yes' if ok else 'NO'}")
    for k, target in CAN_TARGETS.items() if cans else ():
        v = doc[k]
        print(f"{k:<18}{v:>12.3f}{target:>10.3f}  {'yes' if v >= target else 'NO'}")
    if cans:
        cs = doc["can_scenes"]
        print(
            f"can scenes ({cs['n_frames']} held-out frames, {doc['can_n_objects']} cans): "
            f"cans called {doc['can_confusion']}; cup class accuracy "
            f"{doc['cup_class_accuracy_can_scenes']:.3f}; recall {cs['recall']:.3f}, "
            f"precision {cs['precision']:.3f}, class {cs['class_accuracy']:.3f}, colour "
            f"{cs['colour_accuracy']:.3f}, size {cs['size_accuracy']:.3f}, centre "
            f"{cs['centre_error_cm']:.2f} cm, hand {cs['hand_recall']:.3f}"
        )
    up, sup = stacked["upper"], stacked["support"]
    print(
        f"stacked objects ({up['n_objects']} on another object, "
        f"{stacked['both']['n_stacks']} stacks): "
        f"upper recall {up['recall']:.3f}, class {up['class_accuracy']:.3f}, colour "
        f"{up['colour_accuracy']:.3f}, centre {up['centre_error_cm']:.2f} cm; support recall "
        f"{sup['recall']:.3f}, class {sup['class_accuracy']:.3f}, colour "
        f"{sup['colour_accuracy']:.3f}, centre {sup['centre_error_cm']:.2f} cm; both found "
        f"{stacked['both']['recall']:.3f}"
    )
    print(
        f"detections called 'can' on the corpus's test frames (no cans there): "
        f"{doc['false_cans_on_corpus']}"
    )
    print(
        f"(speed: fastest of {speed['speed_repeats']} passes over {speed['speed_frames']} "
        f"frames; mean over passes {speed['fps_320x240_mean']:.0f} / "
        f"{speed['fps_640x480_mean']:.0f} fps per CPU second; wall-clock "
        f"{speed['wall_fps_320x240']:.0f} / {speed['wall_fps_640x480']:.0f}; "
        f"recall at 640x480 {doc['recall_640x480']:.3f}; misses by class "
        f"{score.per_class_misses})"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
