"""Recordings: the MCAP format (docs/recording-format.md), a streaming writer, a lazy
reader, and the ingest sources behind ``tgg ingest``.

>>> with RecordingWriter("rec.mcap") as w:          # doctest: +SKIP
...     w.write_calibration(0.0, intrinsics)
...     w.write_frame(0.0, rgb, depth_mm)
>>> rec = Recording("rec.mcap")                     # doctest: +SKIP
>>> for frame in rec.frames(): ...                  # doctest: +SKIP

The names below are imported on first use, so that ``import tgg_cli.recording.types``
(which every stage does) does not load OpenCV and the MCAP libraries.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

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

if TYPE_CHECKING:
    from tgg_cli.recording.edit import copy_with_detections
    from tgg_cli.recording.reader import Frame, Recording
    from tgg_cli.recording.salvage import salvage
    from tgg_cli.recording.writer import EncodedColor, RecordingWriter

_LAZY = {
    "Frame": "tgg_cli.recording.reader",
    "Recording": "tgg_cli.recording.reader",
    "RecordingWriter": "tgg_cli.recording.writer",
    "EncodedColor": "tgg_cli.recording.writer",
    "copy_with_detections": "tgg_cli.recording.edit",
    "salvage": "tgg_cli.recording.salvage",
}


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'tgg_cli.recording' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


__all__ = [
    "ANNOTATION_TOPIC",
    "CALIBRATION_TOPIC",
    "COLOR_TOPIC",
    "DEPTH_TOPIC",
    "DETECTIONS_TOPIC",
    "TF_TOPIC",
    "UTTERANCE_TOPIC",
    "WORLD_TOPIC",
    "EncodedColor",
    "Frame",
    "Recording",
    "RecordingWriter",
    "copy_with_detections",
    "salvage",
]
