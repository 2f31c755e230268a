"""Perception on real RGB-D frames: the labelled tabletop and desk frames (issue 16).

    .venv/bin/python benchmarks/real.py [--data DIR] [--quick] [--json]

Each labelled frame of ``DIR`` (default ``../shared/realdata`` beside the repository;
see its README for sources and licences) is ingested as a one-frame recording by
``tgg ingest``'s library function (colour, depth, the intrinsics of labels.json, no
camera pose: ingest derives it from the table) and detected by the detector
``tgg detect`` would pick for it (:func:`tgg_cli.perception.detector_for`).  The
figures (:mod:`tgg_cli.perception.realdata` defines them) are given for all frames,
per source (the RealSense tabletop frames, the Kinect desk frames) and per split:
``dev`` are the frames the real-camera path was developed on (ucn_tabletop
000000-000003, four arrangements of one set of objects), ``held_out`` the frames
looked at only to measure (ucn_tabletop 000004-000005: other tables and objects; both
TUM desk frames: another camera).

Speed: frames per CPU second (``frames_per_s``) and per wall second of the detector
alone at 640x480 (one core: OpenCV and BLAS limited to one thread), the fastest of 5
passes over the frames (3 with ``--quick``), with the machine's load beside them.
"""

from __future__ import annotations

import os

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import gc  # noqa: E402
import json  # noqa: E402
import logging  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402

from tgg_cli.errors import TggError  # noqa: E402
from tgg_cli.perception import detect_recording  # noqa: E402
from tgg_cli.perception.realdata import (  # noqa: E402
    RealFrame,
    RealScore,
    load_real_frames,
    plane_under_objects,
)
from tgg_cli.recording import Recording  # noqa: E402
from tgg_cli.recording.ingest import IngestConfig, ingest  # noqa: E402

DEFAULT_DATA = Path(__file__).resolve().parent.parent.parent / "shared" / "realdata"
DEV = frozenset({f"ucn_tabletop/00000{i}.png" for i in range(4)})
TARGETS = {
    "table_found": 1.0,
    "object_recall": 0.90,
    "false_per_frame": 0.5,
    "class_accuracy": 0.80,
    "colour_accuracy": 0.80,
    "false_hands_per_frame": 0.1,
}
KEYS = (
    "table_found",
    "object_recall",
    "false_per_frame",
    "class_accuracy",
    "colour_accuracy",
    "false_hands_per_frame",
    "other_accuracy",
    "other_colour_accuracy",
)


def _detector_for(rec):
    try:
        from tgg_cli.perception import detector_for
    except ImportError:  # before the real-camera path existed
        from tgg_cli.perception import Detector

        return Detector.load()
    return detector_for(rec)


def _plane(det):
    """The table plane the detector used for its last frame (None when it had none)."""
    plane = getattr(det, "last_plane_", None)
    if plane is None and hasattr(det, "search"):  # the corpus detector's cache
        if det.last_note_ and "no table plane" in det.last_note_:
            return None
        planes = list(det.search.planes.planes_.values())
        plane = planes[-1][0] if planes else None
    return plane


class _Notes(logging.Handler):
    def __init__(self):
        super().__init__(logging.WARNING)
        self.seen: list[str] = []

    def emit(self, record):
        self.seen.append(record.getMessage())


def detect_frame(frame: RealFrame, work: Path):
    """Ingest one labelled frame, detect it; (detections, plane, recording, detector)."""
    folder = work / frame.name.replace("/", "_")
    (folder / "rgb").mkdir(parents=True)
    (folder / "depth").mkdir()
    (folder / "rgb" / "0.png").symlink_to(frame.color_path.resolve())
    (folder / "depth" / "0.png").symlink_to(frame.depth_path.resolve())
    k = frame.intrinsics
    out = folder / "frame.mcap"
    ingest(
        None,
        out,
        IngestConfig(
            color_dir=folder / "rgb",
            depth_dir=folder / "depth",
            fps=1.0,
            png=True,
            intrinsics=f"{k.fx},{k.fy},{k.cx},{k.cy}",
        ),
    )
    rec = Recording(out)
    det = _detector_for(rec)
    frames = detect_recording(rec, det, use_cache=False)
    return frames[0].detections, _plane(det), rec, det


def timed(items, repeats: int) -> tuple[float, float]:
    """Frames per CPU second and per wall second of the detectors on their frames (the
    fastest pass of each; CPU time is the figure least moved by what else runs)."""
    cpu = wall = float("inf")
    gc.disable()
    try:
        for _ in range(repeats):
            t0, c0 = time.perf_counter(), time.process_time()
            for det, args in items:
                det.detect(*args)
            wall = min(wall, time.perf_counter() - t0)
            cpu = min(cpu, time.process_time() - c0)
    finally:
        gc.enable()
    return len(items) / cpu, len(items) / wall


def run(data: Path, quick: bool = False) -> dict:
    cv2.setNumThreads(1)
    frames = load_real_frames(data)
    scores = {"all": RealScore(), "dev": RealScore(), "held_out": RealScore()}
    per_frame = []
    items = []
    logger = logging.getLogger("tgg")
    with tempfile.TemporaryDirectory(prefix="tgg-real-") as tmp:
        for fr in frames:
            notes = _Notes()
            logger.addHandler(notes)
            try:
                dets, plane, rec, det = detect_frame(fr, Path(tmp))
            finally:
                logger.removeHandler(notes)
            color, depth = fr.images()
            under = plane_under_objects(fr, depth, plane) if plane is not None else 0.0
            found = plane is not None and not (under < 0.7)
            split = "dev" if fr.name in DEV else "held_out"
            scores.setdefault(fr.source, RealScore())
            for key in ("all", fr.source, split):
                scores[key].add(fr, dets, found)
            one = RealScore()
            one.add(fr, dets, found)
            per_frame.append(
                {
                    "frame": fr.name,
                    "split": split,
                    "detections": len(dets),
                    "plane_under_objects": None if under != under else round(under, 2),
                    "notes": sorted(set(notes.seen)),
                    **one.figures(),
                }
            )
            items.append((det, (color, depth, rec.calibration(), rec.camera_pose())))
    fps_cpu, fps_wall = timed(items, 3 if quick else 5)
    doc = scores["all"].figures()
    doc["frames_per_s"] = round(fps_cpu, 1)
    doc["frames_per_wall_s"] = round(fps_wall, 1)
    doc["load_average"] = [round(v, 2) for v in os.getloadavg()]
    doc["frame_size"] = "640x480"
    doc["per_source"] = {
        k: s.figures() for k, s in scores.items() if k not in ("all", "dev", "held_out")
    }
    doc["per_split"] = {k: scores[k].figures() for k in ("dev", "held_out")}
    doc["per_frame"] = per_frame
    doc["misses"] = scores["all"].misses
    doc["wrong"] = scores["all"].wrong
    doc["false"] = scores["all"].false
    doc["targets"] = TARGETS
    doc["data"] = str(data)
    return doc


def print_table(doc: dict) -> None:
    cols = [("all", doc)] + list(doc["per_source"].items()) + list(doc["per_split"].items())
    names = [c for c, _ in cols]
    print(
        f"real RGB-D frames ({doc['data']}): {doc['frames']} frames, {doc['objects']} "
        f"objects; detector {doc['frames_per_s']} frames per CPU second "
        f"({doc['frames_per_wall_s']} per wall second, load {doc['load_average'][0]}) at "
        f"{doc['frame_size']}"
    )
    print(f"{'':24s}" + "".join(f"{n:>14s}" for n in names) + f"{'target':>10s}")
    for k in ("frames", "objects") + KEYS:
        row = f"{k:24s}"
        for _, d in cols:
            v = d.get(k)
            row += f"{'-' if v is None else v:>14}"
        t = TARGETS.get(k)
        row += f"{'' if t is None else ('>= ' if 'false' not in k else '<= ') + str(t):>10s}"
        print(row)
    for title, key in (("missed", "misses"), ("wrong", "wrong"), ("false", "false")):
        if doc[key]:
            print(f"\n{title}:")
            for line in doc[key]:
                print(f"  {line}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument(
        "--data",
        type=Path,
        default=DEFAULT_DATA,
        help="the realdata folder (labels.json); default ../shared/realdata",
    )
    ap.add_argument("--quick", action="store_true", help="fewer timing passes")
    ap.add_argument("--json", action="store_true", help="print one JSON document")
    args = ap.parse_args(argv)
    try:
        doc = run(args.data, args.quick)
    except TggError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(doc, indent=1))
    else:
        print_table(doc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
