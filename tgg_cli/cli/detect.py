"""`tgg detect` — per-frame detections of a recording (paper §4 perception)."""

from __future__ import annotations

import logging
from pathlib import Path

import typer

from tgg_cli.cli._common import handle_errors, note, print_json, warn


class _WarnHandler(logging.Handler):
    """Library warnings (logger ``tgg.perception``) -> the CLI's stderr warning line."""

    def emit(self, record: logging.LogRecord) -> None:
        if record.levelno >= logging.WARNING:
            warn(record.getMessage())
        else:
            note(record.getMessage())


@handle_errors
def detect(
    recording: Path = typer.Argument(..., exists=True, dir_okay=False, readable=True,
                                     help="A tgg recording (.mcap)."),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON document on stdout."),
    cache: bool = typer.Option(False, "--cache", help="Write the detections into a "
                               "/perception/detections channel of a new recording."),
    out: Path = typer.Option(None, "-o", "--out", help="With --cache: the new recording "
                             "(default: REC.detections.mcap beside REC)."),
    force: bool = typer.Option(False, "--force", help="With --cache: overwrite OUT."),
    model: Path = typer.Option(None, "--model", help="Detector model (default: the shipped one)."),
    fresh: bool = typer.Option(False, "--fresh", help="Detect again even when REC already "
                               "carries a detections cache."),
) -> None:
    """Detect the objects and the hand in every frame: class, colour, size, 3-D centre."""
    from tgg_cli.atomic import check_output
    from tgg_cli.errors import InputError
    from tgg_cli.perception import Detector, detect_recording
    from tgg_cli.recording import Recording, copy_with_detections

    if out is not None and not cache:
        raise InputError("-o/--out only goes with --cache")
    dst = None
    if cache:
        dst = check_output(out if out is not None else
                           recording.with_name(recording.stem + ".detections.mcap"), force=force)
    rec = Recording(recording)
    det = Detector.load(model) if (model is not None or fresh or rec.detections() is None) \
        else None
    logger = logging.getLogger("tgg.perception")
    handler = _WarnHandler()
    logger.addHandler(handler)
    old_level = logger.level
    logger.setLevel(logging.INFO)
    try:
        frames = detect_recording(rec, det, progress=not json_out,
                                  use_cache=not fresh and model is None)
    finally:
        logger.removeHandler(handler)
        logger.setLevel(old_level)
    written = None
    if dst is not None:
        written = copy_with_detections(rec, dst, frames, force=force)
    if json_out:
        doc = {"frames": [f.to_json() for f in frames]}
        if written is not None:
            doc["cache"] = str(written)
        print_json(doc)
        return
    n_det = sum(len(f.detections) for f in frames)
    note(f"{len(frames)} frames, {n_det} detections")
    for f in frames:
        parts = []
        for d in f.detections:
            cls = max(d.cls, key=d.cls.get)
            col = max(d.colour, key=d.colour.get)
            size = max(d.size, key=d.size.get)
            what = cls if cls == "hand" else f"{size} {col} {cls}"
            x, y, z = d.centre
            parts.append(f"{what} {d.score:.2f} @ ({x:.3f}, {y:.3f}, {z:.3f})")
        typer.echo(f"t={f.t:7.3f}  " + ("; ".join(parts) if parts else "-"))
    if written is not None:
        note(f"wrote {written}")


def register(app: typer.Typer) -> None:
    """Add this module's commands to ``app``."""
    app.command("detect")(detect)
