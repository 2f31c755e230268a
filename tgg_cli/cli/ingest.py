"""`tgg ingest` and `tgg info` — make a recording, look inside one."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import Any

import typer

from tgg_cli.cli._common import err_console, handle_errors, out_console, plain, print_json, warn


class SourceFormat(StrEnum):
    tum = "tum"
    images = "images"
    video = "video"
    ros2 = "ros2"
    rosbag = "rosbag"


class TranscriptFormat(StrEnum):
    srt = "srt"
    vtt = "vtt"
    jsonl = "jsonl"
    plain = "plain"


def ingest_command(
    source: Path = typer.Argument(
        None,
        help="TUM RGB-D folder, video file, ROS 1 .bag, ROS 2 "
        "bag (.mcap file or folder), or a folder with rgb/ (or "
        "color/) and depth/ image folders.",
    ),
    out: Path = typer.Option(..., "-o", "--out", help="The recording to write (.mcap)."),
    fmt: SourceFormat = typer.Option(None, "--format", help="Kind of SOURCE (default: detect)."),
    color: Path = typer.Option(None, "--color", help="Folder of colour images."),
    depth: Path = typer.Option(None, "--depth", help="Folder of 16-bit depth images."),
    fps: float = typer.Option(
        None, "--fps", help="Frame rate, when file names or the video carry no times."
    ),
    depth_scale: float = typer.Option(
        None,
        "--depth-scale",
        help="Depth image units per metre (default: 5000 for TUM, 1000 = millimetres otherwise).",
    ),
    color_topic: str = typer.Option(None, "--color-topic", help="ROS colour image topic."),
    depth_topic: str = typer.Option(None, "--depth-topic", help="ROS depth image topic."),
    sync_tolerance: float = typer.Option(
        None,
        "--sync-tolerance",
        help="Pair colour and "
        "depth captured at most this many seconds apart "
        "(default 0.05 for bags, 0.02 for image folders).",
    ),
    utterances: Path = typer.Option(
        None,
        "--utterances",
        "-u",
        help='Transcript: SRT, WebVTT, JSONL ({"t", "text", "speaker"}) or \'SECONDS TEXT\' lines.',
    ),
    transcript_format: TranscriptFormat = typer.Option(
        None, "--transcript-format", help="Transcript format (default: detect)."
    ),
    say: list[str] = typer.Option(None, "--say", help="An utterance 'SECONDS:TEXT' (repeatable)."),
    intrinsics: str = typer.Option(
        None, "--intrinsics", help="fx,fy,cx,cy or a ROS camera_info YAML file."
    ),
    camera_pose: str = typer.Option(
        None,
        "--extrinsics",
        "--camera-pose",
        help="A known "
        "camera pose: world_from_camera as 16 row-major numbers or "
        "a JSON/YAML 4x4, in the robot's base frame (default: "
        "derived from the table in the first frame's depth).",
    ),
    robot_pose: str = typer.Option(
        None,
        "--robot-pose",
        help="X,Y,YAW: the robot's base in "
        "the frame derived from the table (origin at the middle of "
        "the visible table, x along the view) [m, m, deg]; default: "
        "0.40 m behind the table's near edge, facing along the "
        "view.",
    ),
    objects: Path = typer.Option(
        None,
        "--objects",
        help="JSON list of world objects (id, class, "
        "position, ..., optional name) with their initial poses.",
    ),
    png: bool = typer.Option(False, "--png", help="Store colour losslessly (PNG, not JPEG)."),
    jpeg_quality: int = typer.Option(90, "--jpeg-quality", min=1, max=100, help="JPEG quality."),
    force: bool = typer.Option(False, "--force", "-f", help="Overwrite OUT if it exists."),
    skip_bad: bool = typer.Option(
        False, "--skip-bad", help="Skip unreadable frames with a warning instead of stopping."
    ),
    max_frames: int = typer.Option(None, "--max-frames", help="Stop after N frames."),
    workers: int = typer.Option(
        1,
        "--workers",
        min=1,
        help="Threads decoding source images ahead of the writer (same output for any number).",
    ),
    as_json: bool = typer.Option(False, "--json", help="Print the summary as one JSON document."),
) -> None:
    """Turn RGB-D frames and a transcript into a tgg recording (MCAP).

    Without --extrinsics, the camera pose is derived from the table in the first frame's
    depth (z up along its normal, x along the camera's view on the table) with the robot
    placed by --robot-pose; `tgg info` says which.
    """
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeRemainingColumn,
    )

    from tgg_cli.perception.table import derived_camera_pose, parse_robot_pose
    from tgg_cli.recording.ingest import IngestConfig, ingest

    cfg = IngestConfig(
        fmt=fmt.value if fmt else None,
        color_dir=color,
        depth_dir=depth,
        fps=fps,
        depth_scale=depth_scale,
        color_topic=color_topic,
        depth_topic=depth_topic,
        utterances=utterances,
        transcript_format=transcript_format.value if transcript_format else None,
        say=list(say or []),
        intrinsics=intrinsics,
        camera_pose=camera_pose,
        robot_pose=parse_robot_pose(robot_pose) if robot_pose is not None else None,
        sync_tolerance=sync_tolerance,
        objects=objects,
        png=png,
        jpeg_quality=jpeg_quality,
        force=force,
        skip_bad=skip_bad,
        max_frames=max_frames,
        workers=workers,
    )
    columns = (
        TextColumn("ingest"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("frames"),
        TimeRemainingColumn(),
    )
    with Progress(
        *columns, console=err_console, transient=True, disable=not err_console.is_terminal
    ) as bar:
        task = bar.add_task("ingest", total=None)

        def progress(done: int, total: int | None) -> None:
            bar.update(task, completed=done, total=total)

        summary = ingest(
            source, out, cfg, progress=progress, warn=warn, pose_from_table=derived_camera_pose
        )
    if as_json:
        print_json(summary)
    else:
        render_summary(summary, title=f"wrote {summary['path']}")


def info_command(
    recording: Path = typer.Argument(..., help="A tgg recording (.mcap)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON document."),
) -> None:
    """Show a recording: channels, duration, frames, utterances, world objects."""
    from tgg_cli.errors import RecordingError
    from tgg_cli.recording import Recording, salvage

    try:
        summary = Recording(recording).summary()
    except RecordingError as e:
        if not Path(recording).is_file():
            raise
        s = salvage(recording)
        if as_json:
            print_json({"error": str(e), "salvaged": s})
        n_utt = len(s["utterances"])
        counts = ", ".join(f"{t} {c['count']}" for t, c in s["channels"].items()) or "nothing"
        detail = f" ({s['error']})" if s["error"] else ""
        raise RecordingError(
            f"{e}{detail}; could still read {s['frames']} frames ({s['duration_s']:.2f} s), "
            f"{n_utt} utterance(s); messages: {counts}"
        ) from None
    if as_json:
        print_json(summary)
    else:
        render_summary(summary, title=str(summary["path"]))


def render_summary(s: dict[str, Any], title: str) -> None:
    """A one-screen table of a recording's summary (stdout)."""
    from rich.table import Table

    size = s.get("frame_size")
    head = Table.grid(padding=(0, 2))
    head.add_column(style="bold")
    head.add_column()
    head.add_row("recording", plain(title))
    head.add_row("duration", f"{s['duration_s']:.2f} s")
    frames = f"{s['frames']}"
    if size:
        frames += f"  {size[0]}x{size[1]}"
    if s.get("fps"):
        frames += f"  {s['fps']:.2f} fps"
    if s.get("color_format"):
        frames += f"  colour {s['color_format']}"
    head.add_row("frames", plain(frames))
    k = s.get("calibration")
    if k:
        head.add_row(
            "intrinsics", f"fx {k['fx']:.1f}  fy {k['fy']:.1f}  cx {k['cx']:.1f}  cy {k['cy']:.1f}"
        )
    scene = s.get("scene") or {}
    pose_from = {
        "table": "derived from the table",
        "given": "given (--extrinsics)",
        "default": "the scene's default (no table found)",
    }.get(scene.get("camera_pose"))
    if pose_from:
        if scene.get("camera_pose") == "table":
            pose_from += f"; robot base at {scene.get('robot_pose', '?')} (x, y, yaw) in its frame"
        head.add_row("camera pose", pose_from)
    if scene.get("frames"):
        head.add_row(
            "frames from",
            "a camera (real-camera detector)" if scene["frames"] == "camera" else scene["frames"],
        )
    if s.get("depth_offset_ms"):
        o = s["depth_offset_ms"]
        head.add_row(
            "depth paired",
            f"{o['frames']} frames, depth at most {o['max']:.0f} ms "
            f"from colour (median {o['median']:.0f} ms)",
        )
    if "elapsed_s" in s:
        rate = f"  ({s['ingest_fps']} frames/s)" if s.get("ingest_fps") else ""
        head.add_row("took", f"{s['elapsed_s']:.2f} s{rate}")
        if s.get("skipped"):
            head.add_row("skipped", f"{len(s['skipped'])} unreadable frame(s)")
    out_console.print(head)

    ch = Table(title="channels", title_justify="left", box=None, pad_edge=False)
    ch.add_column("topic")
    ch.add_column("schema")
    ch.add_column("messages", justify="right")
    for topic, c in s["channels"].items():
        ch.add_row(plain(topic), plain(c["schema"]), str(c["count"]))
    out_console.print(ch)

    utts = s.get("utterances") or []
    if utts:
        ut = Table(title="utterances", title_justify="left", box=None, pad_edge=False)
        ut.add_column("t [s]", justify="right")
        ut.add_column("speaker")
        ut.add_column("text")
        shown = utts if len(utts) <= 12 else utts[:11]
        for u in shown:
            ut.add_row(f"{u['t']:.2f}", plain(u["speaker"]), plain(u["text"]))
        if len(shown) < len(utts):
            ut.add_row("…", "", f"{len(utts) - len(shown)} more")
        out_console.print(ut)

    objs = s.get("objects") or []
    if objs:
        ot = Table(title="world objects", title_justify="left", box=None, pad_edge=False)
        named = any(o.get("name") for o in objs)
        for col in ("id", "class", "colour", "size", "position [m]", "on") + (
            ("name",) if named else ()
        ):
            ot.add_column(col)
        for o in objs[:12]:
            pos = ", ".join(f"{v:.2f}" for v in o["position"])
            row = [
                o["id"],
                o["class"],
                o.get("colour") or "-",
                o.get("size") or "-",
                pos,
                o.get("on") or "-",
            ] + ([o.get("name") or "-"] if named else [])
            ot.add_row(*(plain(v) for v in row))
        out_console.print(ot)


def register(app: typer.Typer) -> None:
    """Add ``ingest`` and ``info`` to ``app``."""
    app.command("ingest")(handle_errors(ingest_command))
    app.command("info")(handle_errors(info_command))
