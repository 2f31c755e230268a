"""Two image folders: colour images and (optionally) 16-bit depth images.

Timestamps come from the file names (``1305031102.175304.png``, or 16+ digit
nanosecond / 13-digit millisecond integers) and colour pairs with depth by nearest
time within 20 ms; with ``--fps`` (or names that hold no time) frames are numbered in
natural sort order and paired by position.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.recording.sources.base import (
    Source,
    SourceFrame,
    associate,
    list_images,
    read_color_image,
    read_depth_image,
    stamp_from_name,
)


class ImageFolderSource(Source):
    """Parameters
    ----------
    color_dir : folder of colour images
    depth_dir : folder of 16-bit depth images, or None
    fps : frame rate; when given, times are index / fps and pairing is by position
    depth_scale : depth units per metre (1000 = millimetres)
    keep_png : pass 8-bit RGB PNGs through undecoded (for PNG recordings)
    """

    kind = "images"

    def __init__(
        self,
        color_dir: Path,
        depth_dir: Path | None = None,
        fps: float | None = None,
        depth_scale: float = 1000.0,
        max_diff_s: float = 0.02,
        keep_png: bool = False,
    ):
        self.color_dir = Path(color_dir)
        self.keep_png = keep_png
        self.depth_dir = Path(depth_dir) if depth_dir is not None else None
        self.fps = fps
        self.depth_scale = depth_scale
        self.max_diff_s = max_diff_s
        if fps is not None and not fps > 0:
            raise InputError(f"--fps must be > 0, got {fps}")
        self.color_files_ = list_images(self.color_dir)
        self.depth_files_ = list_images(self.depth_dir) if self.depth_dir is not None else []
        self._unpaired = 0
        stamps = [stamp_from_name(p) for p in self.color_files_ + self.depth_files_]
        if fps is None and any(s is None for s in stamps):
            bad = next(
                p
                for p, s in zip(self.color_files_ + self.depth_files_, stamps, strict=True)
                if s is None
            )
            raise InputError(
                f"{bad}: no timestamp in the file name (like 1305031102.175304.png); give --fps"
            )
        if fps is not None:
            n = len(self.color_files_)
            if self.depth_files_:
                n = min(n, len(self.depth_files_))
                self._unpaired = abs(len(self.color_files_) - len(self.depth_files_))
            self.times_ = [round(i * 1e9 / fps) for i in range(n)]
            self.pairs_ = [(i, i if self.depth_files_ else None) for i in range(n)]
        else:
            c_ns = np.asarray(stamps[: len(self.color_files_)], np.int64)
            order = np.argsort(c_ns, kind="stable")
            self.color_files_ = [self.color_files_[k] for k in order]
            c_ns = c_ns[order]
            if self.depth_files_:
                d_ns = np.asarray(stamps[len(order) :], np.int64)
                dorder = np.argsort(d_ns, kind="stable")
                self.depth_files_ = [self.depth_files_[k] for k in dorder]
                pairs = associate(c_ns, d_ns[dorder], round(max_diff_s * 1e9))
                if not pairs:
                    raise InputError(
                        f"{self.color_dir} and {self.depth_dir}: no colour and "
                        f"depth images within {max_diff_s * 1000:.0f} ms"
                    )
                self._unpaired = len(self.color_files_) + len(self.depth_files_) - 2 * len(pairs)
                self.pairs_ = pairs
            else:
                self.pairs_ = [(i, None) for i in range(len(self.color_files_))]
            self.times_ = [int(c_ns[i]) for i, _ in self.pairs_]
        self.n_frames = len(self.pairs_)

    def warnings(self) -> list[str]:
        if not self._unpaired:
            return []
        return [
            f"{self._unpaired} images in {self.color_dir} / {self.depth_dir} had no partner "
            f"and were left out"
        ]

    def frames(self) -> Iterator[SourceFrame]:
        for (i, j), t_ns in zip(self.pairs_, self.times_, strict=True):
            c = self.color_files_[i]
            d = self.depth_files_[j] if j is not None else None

            def load(c=c, d=d):
                color = read_color_image(c, self.keep_png)
                depth = read_depth_image(d, self.depth_scale) if d is not None else None
                return color, depth

            yield SourceFrame(t_ns, str(c), load)
