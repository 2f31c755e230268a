"""Perception (paper §4), two paths behind one interface (``detect(rgb, depth_mm,
intrinsics, world_from_camera) -> list[Detection]``):

* :class:`Detector` — the paper's depth-filtered multi-scale sub-window search scored by
  binary SVMs on colour-histogram features, trained on the corpus's rendered frames;
* :class:`RealDetector` — geometry first, for real cameras: the table plane from the
  depth, the points standing on it clustered into objects, each named by its shape and
  its white-balanced colour, the hand only where an arm reaches in.

:func:`detector_for` picks one for a recording (the real one for ``tgg ingest``'s
recordings of a camera, the corpus one for rendered recordings).

>>> det = detector_for(rec)                                   # doctest: +SKIP
>>> dets = det.detect(rgb, depth_mm, intrinsics, world_from_camera)  # doctest: +SKIP
"""

from tgg_cli.perception.detector import Detector
from tgg_cli.perception.real import RealDetector
from tgg_cli.perception.run import detect_recording, detector_for

__all__ = ["Detector", "RealDetector", "detect_recording", "detector_for"]
