"""Recordings: the MCAP format (docs/recording-format.md), a streaming writer, a lazy
reader, and the ingest sources behind ``tgg ingest``.

>>> with RecordingWriter("rec.mcap") as w:          # doctest: +SKIP
...     w.write_calibration(0.0, intrinsics)
...     w.write_frame(0.0, rgb, depth_mm)
>>> rec = Recording("rec.mcap")                     # doctest: +SKIP
>>> for frame in rec.frames(): ...                  # doctest: +SKIP
"""

from tgg_cli.recording.edit import copy_with_detections
from tgg_cli.recording.reader import Frame, Recording
from tgg_cli.recording.salvage import salvage
from tgg_cli.recording.schemas import (
    ANNOTATION_TOPIC,
    CALIBRATION_TOPIC,
    COLOR_TOPIC,
    DEPTH_TOPIC,
    DETECTIONS_TOPIC,
    TF_TOPIC,
    UTTERANCE_TOPIC,
    WORLD_TOPIC,
)
from tgg_cli.recording.writer import RecordingWriter

__all__ = [
    "ANNOTATION_TOPIC",
    "CALIBRATION_TOPIC",
    "COLOR_TOPIC",
    "DEPTH_TOPIC",
    "DETECTIONS_TOPIC",
    "TF_TOPIC",
    "UTTERANCE_TOPIC",
    "WORLD_TOPIC",
    "Frame",
    "Recording",
    "RecordingWriter",
    "copy_with_detections",
    "salvage",
]
