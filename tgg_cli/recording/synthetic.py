"""Tiny synthetic RGB-D sequences on disk, for tests, the demo and the ingest benchmark.

:func:`make_tum_folder` writes a TUM RGB-D style folder: a table-coloured background
whose depth is a tilted plane, and a red block that slides across it, standing out of
the plane.  Colour and depth timestamps are offset by a few milliseconds, as a Kinect's
are, so the pairing logic has work to do.
"""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from tgg_cli.atomic import atomic_path, write_text_atomic


def synthetic_frame(
    i: int, width: int, height: int, n_frames: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    """One frame: (RGB uint8 (H, W, 3), depth uint16 mm (H, W))."""
    yy, xx = np.mgrid[0:height, 0:width]
    color = np.empty((height, width, 3), np.uint8)
    color[..., 0] = 150 + (xx * 40 // max(1, width))
    color[..., 1] = 110 + (yy * 40 // max(1, height))
    color[..., 2] = 80
    depth = (1400 - yy * (600 / max(1, height))).astype(np.float64)
    # a block sliding left to right
    bw, bh = max(2, width // 8), max(2, height // 6)
    x0 = int((width - bw) * i / max(1, n_frames - 1))
    y0 = height // 2 - bh // 2
    color[y0 : y0 + bh, x0 : x0 + bw] = (200, 30, 30)
    depth[y0 : y0 + bh, x0 : x0 + bw] -= 80
    color = np.clip(color.astype(np.int16) + rng.integers(-3, 4, color.shape), 0, 255).astype(
        np.uint8
    )
    depth += rng.normal(0.0, 2.0, depth.shape)
    depth[:2, :] = 0  # a band with no reading, as real sensors have
    return color, np.clip(depth, 0, 65535).astype(np.uint16)


def make_tum_folder(
    folder,
    n_frames: int = 10,
    width: int = 64,
    height: int = 48,
    fps: float = 30.0,
    seed: int = 0,
    t0: float = 1305031102.175304,
    depth_offset_s: float = 0.004,
) -> Path:
    """Write a TUM RGB-D style folder (rgb.txt, depth.txt, rgb/*.png, depth/*.png).

    Depth PNGs use TUM's scale (5000 per metre).  Returns the folder.
    """
    root = Path(folder)
    (root / "rgb").mkdir(parents=True, exist_ok=True)
    (root / "depth").mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    rgb_lines = ["# color images", "# file: 'synthetic'", "# timestamp filename"]
    depth_lines = ["# depth maps", "# file: 'synthetic'", "# timestamp filename"]
    for i in range(n_frames):
        color, depth_mm = synthetic_frame(i, width, height, n_frames, rng)
        tc = t0 + i / fps
        td = tc + depth_offset_s
        cname, dname = f"rgb/{tc:.6f}.png", f"depth/{td:.6f}.png"
        for name, img in (
            (cname, cv2.cvtColor(color, cv2.COLOR_RGB2BGR)),
            (dname, (depth_mm.astype(np.uint32) * 5).clip(0, 65535).astype(np.uint16)),
        ):
            with atomic_path(root / name) as tmp:
                cv2.imwrite(str(tmp), img, [cv2.IMWRITE_PNG_COMPRESSION, 1])
        rgb_lines.append(f"{tc:.6f} {cname}")
        depth_lines.append(f"{td:.6f} {dname}")
    write_text_atomic(root / "rgb.txt", "\n".join(rgb_lines) + "\n")
    write_text_atomic(root / "depth.txt", "\n".join(depth_lines) + "\n")
    return root
