"""Ingest sources: where camera frames come from.

A source yields :class:`SourceFrame` objects in time order; each loads its images
only when asked (so a bad image can be skipped with ``--skip-bad``).  Sources:

``tum``     a TUM RGB-D dataset folder (rgb.txt, depth.txt, PNGs)        — :mod:`.tum`
``images``  a colour folder and an optional depth folder                 — :mod:`.images`
``video``   a video file read with OpenCV, optional depth folder         — :mod:`.video`
``ros2``    a ROS 2 MCAP bag (sensor_msgs Image / CompressedImage / CameraInfo) — :mod:`.ros2`
``rosbag``  a ROS 1 ``.bag`` file or a ROS 2 bag folder (RealSense's layout too)  — :mod:`.rosbag`
"""

from __future__ import annotations

from pathlib import Path

from tgg_cli.errors import InputError
from tgg_cli.recording.sources.base import (
    BadFrameError,
    EncodedColor,
    Source,
    SourceFrame,
    associate,
    read_color_image,
    read_depth_image,
)

SOURCE_FORMATS = frozenset({"tum", "images", "video", "ros2", "rosbag"})
VIDEO_SUFFIXES = frozenset({".mp4", ".avi", ".mkv", ".mov", ".webm", ".m4v", ".mpg", ".mpeg"})


def detect_format(source: Path | None, color_dir: Path | None = None) -> str:
    """Which kind of source ``source`` is (see SOURCE_FORMATS)."""
    if source is None:
        if color_dir is not None:
            return "images"
        raise InputError("give a SOURCE (folder, video or ROS 2 bag) or --color DIR")
    if not source.exists():
        raise InputError(f"{source}: no such file or folder")
    if source.is_dir():
        if (source / "metadata.yaml").is_file():
            return "rosbag"
        lists = [n for n in ("rgb.txt", "depth.txt") if (source / n).exists()]
        if len(lists) == 2:
            return "tum"
        if lists or source.resolve().name.startswith("rgbd_dataset_"):
            missing = " and ".join(n for n in ("rgb.txt", "depth.txt") if n not in lists)
            raise InputError(
                f"{source}: looks like a TUM RGB-D folder but has no {missing}; "
                f"give --format images --depth-scale 5000 to read its image "
                f"folders without the lists"
            )
        if color_dir is not None or _image_subfolders(source) is not None:
            return "images"
        raise InputError(
            f"{source}: folder of no known layout (expected a TUM RGB-D folder with "
            f"rgb.txt and depth.txt, rgb|color/ and depth/ image folders, or a "
            f"ROS 2 bag folder with metadata.yaml)"
        )
    suffix = source.suffix.lower()
    if suffix == ".mcap":
        return "ros2"
    if suffix == ".bag":
        return "rosbag"
    if suffix in VIDEO_SUFFIXES:
        return "video"
    raise InputError(
        f"{source}: unknown kind of file (expected a video {sorted(VIDEO_SUFFIXES)}, "
        f"a ROS 1 .bag, a ROS 2 .mcap bag, or a folder); use --format to say which"
    )


def _image_subfolders(folder: Path) -> tuple[Path, Path | None] | None:
    for name in ("rgb", "color", "colour", "image", "images"):
        if (folder / name).is_dir():
            depth = folder / "depth"
            return folder / name, depth if depth.is_dir() else None
    return None


def open_source(
    fmt: str,
    source: Path | None,
    *,
    color_dir: Path | None = None,
    depth_dir: Path | None = None,
    fps: float | None = None,
    depth_scale: float | None = None,
    color_topic: str | None = None,
    depth_topic: str | None = None,
    keep_png: bool = False,
    sync_tolerance: float | None = None,
) -> Source:
    """Build the source of kind ``fmt`` (validates its layout; loads no image).

    sync_tolerance : largest colour-depth time difference that still pairs [s] (None:
        the source's own default: 20 ms for image folders, as TUM's associate.py; 50 ms
        for bags)."""
    if fmt not in SOURCE_FORMATS:
        raise InputError(f"unknown --format {fmt!r}; expected one of {sorted(SOURCE_FORMATS)}")
    if source is not None and not source.exists():
        raise InputError(f"{source}: no such file or folder")
    if fmt == "tum":
        from tgg_cli.recording.sources.tum import TumSource

        if source is None or not source.is_dir():
            raise InputError(f"{source}: a TUM RGB-D source must be a folder")
        return TumSource(source, depth_scale=depth_scale or 5000.0, keep_png=keep_png)
    if fmt == "images":
        from tgg_cli.recording.sources.images import ImageFolderSource

        if color_dir is None and source is not None:
            found = _image_subfolders(source) if source.is_dir() else None
            if found is None:
                raise InputError(f"{source}: no rgb/ or color/ subfolder; give --color DIR")
            color_dir, depth_dir = found[0], depth_dir or found[1]
        if color_dir is None:
            raise InputError("--color DIR is needed for an image-folder source")
        return ImageFolderSource(
            color_dir,
            depth_dir,
            fps=fps,
            depth_scale=depth_scale or 1000.0,
            keep_png=keep_png,
            max_diff_s=sync_tolerance or 0.02,
        )
    if fmt == "video":
        from tgg_cli.recording.sources.video import VideoSource

        if source is None or source.is_dir():
            raise InputError(f"{source}: a video source must be a file")
        return VideoSource(source, depth_dir=depth_dir, fps=fps, depth_scale=depth_scale or 1000.0)
    if fmt == "rosbag":
        from tgg_cli.recording.sources.rosbag import RosbagSource, is_rosbag

        if source is None or not is_rosbag(source):
            raise InputError(
                f"{source}: a ROS bag source must be a ROS 1 .bag file or a ROS 2 "
                f"bag folder (with metadata.yaml)"
            )
        return RosbagSource(
            source, color_topic=color_topic, depth_topic=depth_topic, max_diff_s=sync_tolerance
        )
    from tgg_cli.recording.sources.ros2 import Ros2BagSource

    if source is None or source.is_dir():
        raise InputError(f"{source}: a ROS 2 source must be an .mcap file")
    return Ros2BagSource(
        source, color_topic=color_topic, depth_topic=depth_topic, max_diff_s=sync_tolerance
    )


__all__ = [
    "SOURCE_FORMATS",
    "BadFrameError",
    "EncodedColor",
    "Source",
    "SourceFrame",
    "associate",
    "detect_format",
    "open_source",
    "read_color_image",
    "read_depth_image",
]
