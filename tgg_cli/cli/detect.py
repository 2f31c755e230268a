"""`tgg detect` — per-frame detections of a recording (paper §4 perception)."""

from __future__ import annotations

import logging
from enum import StrEnum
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


class DetectorPath(StrEnum):
    auto = "auto"
    real = "real"
    corpus = "corpus"


@handle_errors
def detect(
    recording: Path = typer.Argument(
        ..., exists=True, dir_okay=False, readable=True, help="A tgg recording (.mcap)."
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON document on stdout."),
    cache: bool = typer.Option(
        False,
        "--cache",
        help="Write the detections into a /perception/detections channel of a new recording.",
    ),
    out: Path = typer.Option(
        None,
        "-o",
        "--out",
        help="With --cache: the new recording (default: REC.detections.mcap beside REC).",
    ),
    force: bool = typer.Option(False, "--force", help="With --cache: overwrite OUT."),
    model: Path = typer.Option(
        None,
        "--model",
        help="Corpus detector model (default: the shipped one); implies --detector corpus.",
    ),
    path: DetectorPath = typer.Option(
        DetectorPath.auto,
        "--detector",
        help="Which detector: "
        "'real' (geometry first, for real cameras), 'corpus' "
        "(window search + SVMs trained on the rendered corpus) or "
        "'auto': real for recordings made by `tgg ingest`, corpus "
        "for rendered ones.",
    ),
    fresh: bool = typer.Option(
        False, "--fresh", help="Detect again even when REC already carries a detections cache."
    ),
) -> None:
    """Detect the objects and the hand in every frame: class, colour, size, 3-D centre.

    Two detectors behind one interface.  A recording made by `tgg ingest` (a real
    camera; `tgg info` says "frames from a camera") gets the real-camera detector: the
    table plane fitted to the depth, the points standing on it clustered into objects,
    each classed by its shape (fruit, cup, box, can, or object) and named by its
    white-balanced colour, the hand only where an arm reaches in over the table.  A
    rendered recording (`tgg corpus build`, or any other) gets the corpus detector: the
    paper's depth-filtered window search scored by SVMs trained on the corpus.
    `--detector` overrides the choice; stderr says which one ran.
    """
    from tgg_cli.atomic import check_output
    from tgg_cli.errors import InputError
    from tgg_cli.perception import Detector, RealDetector, detect_recording, detector_for
    from tgg_cli.recording import Recording, copy_with_detections

    if out is not None and not cache:
        raise InputError("-o/--out only goes with --cache")
    if model is not None and path == DetectorPath.real:
        raise InputError("--model is the corpus detector's; it does not go with --detector real")
    dst = None
    if cache:
        dst = check_output(
            out if out is not None else recording.with_name(recording.stem + ".detections.mcap"),
            force=force,
        )
    rec = Recording(recording)
    chosen = model is not None or path != DetectorPath.auto
    det = None
    if chosen or fresh or rec.detections() is None:
        if model is not None or path == DetectorPath.corpus:
            det = Detector.load(model)
        elif path == DetectorPath.real:
            det = RealDetector()
        else:
            det = detector_for(rec)
    logger = logging.getLogger("tgg.perception")
    handler = _WarnHandler()
    logger.addHandler(handler)
    old_level = logger.level
    logger.setLevel(logging.INFO)
    try:
        frames = detect_recording(
            rec, det, progress=not json_out, use_cache=not fresh and not chosen
        )
    finally:
        logger.removeHandler(handler)
        logger.setLevel(old_level)
    written = None
    if dst is not None:
        written = copy_with_detections(rec, dst, frames, force=force)
    note(
        "detector: "
        + (
            "the recording's detections cache"
            if det is None
            else "real-camera (geometry first)"
            if isinstance(det, RealDetector)
            else "corpus (window search + SVMs)"
        )
    )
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
