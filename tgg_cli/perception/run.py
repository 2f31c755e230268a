"""Running perception over a recording: which detector it gets, and every frame's
detections (the ``/perception/detections`` cache when the recording carries one)."""

from __future__ import annotations

import logging

from tgg_cli.perception.detector import Detector
from tgg_cli.perception.real import RealDetector
from tgg_cli.recording import CALIBRATION_TOPIC, TF_TOPIC, Recording
from tgg_cli.recording.types import FrameDetections
from tgg_cli.scene import default_intrinsics

log = logging.getLogger("tgg.perception")


def detector_for(rec, model=None):
    """The detector a recording gets: the real-camera one (:class:`RealDetector`) for a
    recording of a camera (made by ``tgg ingest``, its metadata says ``frames:
    camera``), the corpus one (:class:`~tgg_cli.perception.detector.Detector`, the
    shipped or ``model`` file) for rendered recordings and any other."""
    if model is None and rec.scene_info().get("frames") == "camera":
        return RealDetector()
    return Detector.load(model)


def detect_recording(
    rec, detector: Detector | None = None, *, progress: bool = False, use_cache: bool = True
) -> list:
    """Detections for every frame of a recording.

    rec : a :class:`tgg_cli.recording.Recording` (or a path to one).
    detector : default the one the recording gets (:func:`tgg_cli.perception.detector_for`:
        the real-camera detector for a camera's recording, else the shipped corpus model).
    progress : log progress every 100 frames (logger ``tgg.perception``, INFO).
    use_cache : return the recording's ``/perception/detections`` cache when present.
    Returns a list of :class:`FrameDetections` in frame order.  Frames that fall back to
    image-only windows are reported once per reason with a logged warning.
    """
    if not isinstance(rec, Recording):
        rec = Recording(rec)
    if use_cache:
        cached = rec.detections()
        if cached is not None:
            return cached
    det = detector if detector is not None else detector_for(rec)
    real = getattr(det, "kind", None) == "real-camera"
    pose_known = rec.scene_info().get("camera_pose", "given") == "given"
    K0 = rec.calibration()
    T0 = rec.camera_pose()
    dynamic_pose = rec.count(TF_TOPIC) > 1  # follow a moving camera
    dynamic_calib = rec.count(CALIBRATION_TOPIC) > 1
    warned: set[str] = set()
    out: list[FrameDetections] = []
    for n, frame in enumerate(rec.frames()):
        if frame.color is None:
            out.append(FrameDetections(frame.t, []))
            continue
        K = rec.calibration(frame.t) if dynamic_calib else K0
        T = rec.camera_pose(frame.t) if dynamic_pose else T0
        if K is None:
            h, w = frame.color.shape[:2]
            K = default_intrinsics(w, h)
            _warn_once(warned, "no calibration: assuming the default camera intrinsics")
        if T is None:
            _warn_once(
                warned,
                "no world->camera transform: "
                + (
                    "a world frame derived from the table"
                    if real
                    else "assuming the default camera pose"
                ),
            )
        if real:
            dets = det.detect(frame.color, frame.depth_mm, K, T, pose_known=pose_known)
        else:
            dets = det.detect(frame.color, frame.depth_mm, K, T)
        out.append(FrameDetections(frame.t, dets))
        if det.last_note_:
            _warn_once(warned, det.last_note_)
        if progress and (n + 1) % 100 == 0:
            log.info("detected %d frames", n + 1)
    return out


def _warn_once(seen: set[str], msg: str) -> None:
    if msg not in seen:
        seen.add(msg)
        log.warning(msg)
