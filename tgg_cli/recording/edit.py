"""Derived recordings: a copy of a recording with a new channel."""

from __future__ import annotations

from pathlib import Path

from tgg_cli.errors import RecordingError
from tgg_cli.recording import schemas as S
from tgg_cli.recording.reader import Recording
from tgg_cli.recording.types import FrameDetections
from tgg_cli.recording.writer import RecordingWriter


def copy_with_detections(
    src, dst, detections: list[FrameDetections], *, force: bool = False
) -> Path:
    """Write ``dst`` = every message of ``src`` plus a ``/perception/detections`` channel.

    An existing detections channel in ``src`` is dropped.  Messages are copied as bytes
    (images are not re-encoded); detections are interleaved in time order.  ``dst`` may
    be ``src`` itself (with ``force``): the new file replaces it only when complete.
    """
    rec = src if isinstance(src, Recording) else Recording(src)
    dets = sorted(detections, key=lambda d: d.t)
    with RecordingWriter(dst, force=force, start_ns=rec.start_ns) as w:
        for key, value in rec.scene_info().items():
            w.set_info(key, value)
        schemas = rec._summary.schemas
        for _cid, ch in sorted(rec._summary.channels.items()):
            if ch.topic == S.DETECTIONS_TOPIC:
                continue
            schema = schemas.get(ch.schema_id)
            w.register_passthrough(
                ch.topic,
                ch.message_encoding,
                schema.name if schema else "",
                schema.encoding if schema else "",
                schema.data if schema else b"",
                ch.metadata,
            )
        i = 0
        for topic, msg in rec.messages():
            if topic == S.DETECTIONS_TOPIC:
                continue
            while i < len(dets) and rec._ns(dets[i].t) <= msg.log_time:
                w.write_detections(dets[i])
                i += 1
            w.write_raw(topic, msg.log_time, msg.data)
        for d in dets[i:]:
            w.write_detections(d)
    out = Path(dst)
    if not out.exists():  # pragma: no cover - the writer raises before this
        raise RecordingError(f"{out}: was not written")
    return out
