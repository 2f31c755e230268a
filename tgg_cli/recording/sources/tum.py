"""A TUM RGB-D dataset folder (https://cvg.cit.tum.de/data/datasets/rgbd-dataset/file_formats).

``rgb.txt`` and ``depth.txt`` list ``timestamp filename`` lines (``#`` comments);
colour PNGs are 8-bit RGB, depth PNGs 16-bit with 5000 units per metre.  Colour and
depth are paired one to one by nearest timestamp within 20 ms, as TUM's
``associate.py`` does; unpaired images are dropped (and counted in a warning).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.recording.calibration import tum_intrinsics
from tgg_cli.recording.sources.base import (
    Source,
    SourceFrame,
    associate,
    read_color_image,
    read_depth_image,
)


def read_tum_list(path: Path) -> tuple[np.ndarray, list[str]]:
    """``timestamp filename`` lines -> (times [ns] int64 shape (n,), filenames), sorted."""
    if not path.exists():
        raise InputError(f"{path}: no such file")
    stamps, names = [], []
    for i, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
        s = line.strip()
        if not s or s.startswith("#"):
            continue
        parts = s.split()
        if len(parts) < 2:
            raise InputError(f"{path}:{i}: expected 'timestamp filename', got {s!r}")
        try:
            whole, _, frac = parts[0].partition(".")
            ns = int(whole) * 1_000_000_000 + int((frac or "0").ljust(9, "0")[:9])
        except ValueError:
            raise InputError(f"{path}:{i}: {parts[0]!r} is not a timestamp in seconds") from None
        stamps.append(ns)
        names.append(parts[1])
    if not stamps:
        raise InputError(f"{path}: lists no images")
    order = np.argsort(np.asarray(stamps, np.int64), kind="stable")
    return np.asarray(stamps, np.int64)[order], [names[k] for k in order]


class TumSource(Source):
    """A TUM RGB-D folder.

    Parameters
    ----------
    folder : the dataset folder (holds rgb.txt, depth.txt, rgb/, depth/)
    depth_scale : depth PNG units per metre (5000 for TUM)
    max_diff_s : largest colour-depth time difference that still pairs [s]
    keep_png : pass 8-bit RGB PNGs through undecoded (for PNG recordings)
    """

    kind = "tum"

    def __init__(
        self,
        folder: Path,
        depth_scale: float = 5000.0,
        max_diff_s: float = 0.02,
        keep_png: bool = False,
    ):
        self.folder = Path(folder)
        self.keep_png = keep_png
        self.depth_scale = depth_scale
        self.max_diff_s = max_diff_s
        self.color_ns_, self.color_files_ = read_tum_list(self.folder / "rgb.txt")
        self.depth_ns_, self.depth_files_ = read_tum_list(self.folder / "depth.txt")
        self.pairs_ = associate(self.color_ns_, self.depth_ns_, round(max_diff_s * 1e9))
        if not self.pairs_:
            raise InputError(
                f"{self.folder}: no colour and depth images within "
                f"{max_diff_s * 1000:.0f} ms of each other"
            )
        self.n_frames = len(self.pairs_)

    def warnings(self) -> list[str]:
        n_c, n_d = len(self.color_ns_), len(self.depth_ns_)
        if n_c == n_d == self.n_frames:
            return []
        return [
            f"{self.folder}: paired {self.n_frames} frames; {n_c - self.n_frames} colour and "
            f"{n_d - self.n_frames} depth images had no partner within "
            f"{self.max_diff_s * 1000:.0f} ms"
        ]

    def frames(self) -> Iterator[SourceFrame]:
        for i, j in self.pairs_:
            color_path = self.folder / self.color_files_[i]
            depth_path = self.folder / self.depth_files_[j]

            def load(c=color_path, d=depth_path):
                return read_color_image(c, self.keep_png), read_depth_image(d, self.depth_scale)

            yield SourceFrame(int(self.color_ns_[i]), str(color_path), load)

    def calibration(self, width: int, height: int):
        return tum_intrinsics(self.folder, width, height)
