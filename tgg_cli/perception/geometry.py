"""Pinhole geometry shared by the detector: pixel rays, back-projection, world transforms.

Camera frame is OpenCV's: X right, Y down, Z forward (metres).  The world frame is
Baxter's base frame (x forward, y left, z up).  ``world_from_camera`` is the 4x4
transform that maps camera-frame points into the world.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.scene import Intrinsics


@lru_cache(maxsize=16)
def _rays(fx: float, fy: float, cx: float, cy: float, width: int, height: int) -> np.ndarray:
    u = (np.arange(width, dtype=np.float32) - np.float32(cx)) / np.float32(fx)
    v = (np.arange(height, dtype=np.float32) - np.float32(cy)) / np.float32(fy)
    rays = np.empty((height, width, 3), np.float32)
    rays[..., 0] = u[None, :]
    rays[..., 1] = v[:, None]
    rays[..., 2] = 1.0
    rays.setflags(write=False)
    return rays


def pixel_rays(intrinsics: Intrinsics, shape: tuple[int, int] | None = None) -> np.ndarray:
    """Camera-frame rays with unit z for every pixel.

    Returns
    -------
    rays : array, shape (height, width, 3), float32 — (x/z, y/z, 1); read-only, cached.
    """
    h, w = shape if shape is not None else (intrinsics.height, intrinsics.width)
    return _rays(
        float(intrinsics.fx),
        float(intrinsics.fy),
        float(intrinsics.cx),
        float(intrinsics.cy),
        int(w),
        int(h),
    )


def scaled_intrinsics(intrinsics: Intrinsics, width: int, height: int) -> Intrinsics:
    """The intrinsics of the same camera at another resolution (e.g. a resized image)."""
    if width == intrinsics.width and height == intrinsics.height:
        return intrinsics
    if intrinsics.width <= 0 or intrinsics.height <= 0:
        raise InputError("intrinsics have no image size")
    sx, sy = width / intrinsics.width, height / intrinsics.height
    return Intrinsics(
        intrinsics.fx * sx,
        intrinsics.fy * sy,
        (intrinsics.cx + 0.5) * sx - 0.5,
        (intrinsics.cy + 0.5) * sy - 0.5,
        int(width),
        int(height),
    )


def depth_to_metres(depth_mm: np.ndarray) -> np.ndarray:
    """uint16 millimetres (0 = no reading) -> float32 metres with NaN for no reading.

    depth_mm : array, shape (H, W), uint16 (or any numeric type) in millimetres.
    """
    z = depth_mm.astype(np.float32) * np.float32(0.001)
    z[depth_mm <= 0] = np.nan
    return z


def back_project(
    us: np.ndarray, vs: np.ndarray, z_m: np.ndarray, intrinsics: Intrinsics
) -> np.ndarray:
    """Pixels with depth -> camera-frame points.

    us, vs, z_m : arrays, shape (n,) — column, row, depth [m].
    Returns points : array, shape (n, 3), camera frame [m].
    """
    x = (np.asarray(us, np.float64) - intrinsics.cx) / intrinsics.fx * z_m
    y = (np.asarray(vs, np.float64) - intrinsics.cy) / intrinsics.fy * z_m
    return np.stack([x, y, np.asarray(z_m, np.float64)], axis=-1)


def transform(T: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply a 4x4 transform to points of shape (n, 3)."""
    return points @ T[:3, :3].T + T[:3, 3]


def project(points_cam: np.ndarray, intrinsics: Intrinsics) -> np.ndarray:
    """Camera-frame points (n, 3) -> pixel coordinates (n, 2) (u, v)."""
    z = points_cam[:, 2]
    return np.stack(
        [
            points_cam[:, 0] / z * intrinsics.fx + intrinsics.cx,
            points_cam[:, 1] / z * intrinsics.fy + intrinsics.cy,
        ],
        axis=-1,
    )


_EYE3 = np.eye(3)


def check_pose(world_from_camera: np.ndarray | None) -> np.ndarray | None:
    """Validate a 4x4 rigid transform (or None)."""
    if world_from_camera is None:
        return None
    T = np.asarray(world_from_camera, np.float64)
    if T.shape != (4, 4) or not np.all(np.isfinite(T)):
        raise InputError(f"world_from_camera must be a finite 4x4 matrix, got shape {T.shape}")
    R = T[:3, :3]
    if float(np.abs(R @ R.T - _EYE3).max()) > 1e-3:
        raise InputError("world_from_camera has a rotation part that is not orthonormal")
    return T
