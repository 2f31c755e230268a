"""A video file (mp4, avi, mkv, ... through OpenCV), with an optional depth folder.

Frame times are ``index / fps`` (``--fps``, else the container's rate).  Depth images,
when given, pair with video frames by position in natural sort order.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import cv2

from tgg_cli.errors import InputError
from tgg_cli.recording.sources.base import (
    Source,
    SourceFrame,
    list_images,
    read_depth_image,
    to_rgb8,
)


class VideoSource(Source):
    """Parameters
    ----------
    path : the video file
    depth_dir : folder of 16-bit depth images paired by position, or None
    fps : frame rate overriding the container's
    depth_scale : depth units per metre
    """

    kind = "video"

    def __init__(
        self,
        path: Path,
        depth_dir: Path | None = None,
        fps: float | None = None,
        depth_scale: float = 1000.0,
    ):
        self.path = Path(path)
        self.depth_dir = Path(depth_dir) if depth_dir is not None else None
        self.depth_scale = depth_scale
        cap = cv2.VideoCapture(str(self.path))
        try:
            if not cap.isOpened():
                raise InputError(f"{self.path}: cannot be opened as a video")
            container_fps = float(cap.get(cv2.CAP_PROP_FPS) or 0.0)
            count = int(cap.get(cv2.CAP_PROP_FRAME_COUNT) or 0)
        finally:
            cap.release()
        self.fps = float(fps) if fps is not None else container_fps
        if not self.fps > 0:
            raise InputError(f"{self.path}: the video has no frame rate; give --fps")
        self.depth_files_ = list_images(self.depth_dir) if self.depth_dir is not None else []
        n = count if count > 0 else None
        if self.depth_files_:
            n = min(n, len(self.depth_files_)) if n is not None else len(self.depth_files_)
        self.n_frames = n
        self._count = count
        self._late: list[str] = []

    def warnings(self) -> list[str]:
        out = list(self._late)
        if self.depth_files_ and self._count and self._count != len(self.depth_files_):
            out.append(
                f"{self.path} has {self._count} frames and {self.depth_dir} "
                f"{len(self.depth_files_)} depth images; the extra ones are left out"
            )
        return out

    def frames(self) -> Iterator[SourceFrame]:
        cap = cv2.VideoCapture(str(self.path))
        try:
            i = 0
            while True:
                if self.depth_files_ and i >= len(self.depth_files_):
                    break
                ok, bgr = cap.read()
                if not ok:
                    if self._count and i < self._count - 1:
                        self._late.append(
                            f"{self.path}: stopped at frame {i} of {self._count}; "
                            f"the rest cannot be decoded"
                        )
                    break
                depth_path = self.depth_files_[i] if self.depth_files_ else None

                def load(bgr=bgr, d=depth_path, i=i):
                    color = to_rgb8(bgr, f"{self.path} frame {i}")
                    depth = read_depth_image(d, self.depth_scale) if d is not None else None
                    return color, depth

                yield SourceFrame(round(i * 1e9 / self.fps), f"{self.path} frame {i}", load)
                i += 1
        finally:
            cap.release()
