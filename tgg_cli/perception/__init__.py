"""Perception (paper §4): a depth-filtered multi-scale sub-window search scored by
binary SVMs on colour-histogram features, with 3-D localisation in the world frame.

>>> det = Detector.load()                                   # doctest: +SKIP
>>> dets = det.detect(rgb, depth_mm, intrinsics, world_from_camera)  # doctest: +SKIP
"""

from tgg_cli.perception.detector import Detector, detect_recording

__all__ = ["Detector", "detect_recording"]
