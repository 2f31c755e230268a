"""The table plane: a RANSAC fit to the depth image, and each pixel's height above it.

The plane is kept in the camera frame as ``n . p + d = 0`` with the unit normal ``n``
pointing up, away from the table towards the camera, so ``n . p + d`` is a point's
signed height above the table [m] and ``d`` is the camera's height above it.
For a fixed camera the fit is done once and cached (:class:`PlaneCache`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tgg_cli.perception.geometry import depth_to_metres, pixel_rays, transform
from tgg_cli.scene import TABLE_TOP_Z, Intrinsics


@dataclass(frozen=True)
class TablePlane:
    """A plane in the camera frame: ``n . p + d = 0``, n unit, pointing up."""

    normal: tuple[float, float, float]  # unit normal, camera frame
    offset: float  # d [m]; the camera's height above the plane
    inlier_fraction: float = 1.0  # share of sampled depth points on the plane
    source: str = "ransac"  # "ransac" or "scene" (the default table height)

    def height_map(self, z_m: np.ndarray, intrinsics: Intrinsics) -> np.ndarray:
        """Height of every pixel's 3-D point above the plane.

        z_m : array, shape (H, W), float32 depth [m], NaN = no reading.
        Returns heights : array, shape (H, W), float32 [m], NaN where no reading.
        """
        rays = pixel_rays(intrinsics, z_m.shape)
        n = np.asarray(self.normal, np.float32)
        n_dot_ray = _n_dot_ray(rays, n)
        return z_m * n_dot_ray + np.float32(self.offset)

    def ray_dot_normal(self, intrinsics: Intrinsics, shape: tuple[int, int]) -> np.ndarray:
        """``n . ray`` of every pixel, shape (H, W), float32, read-only; cached, so that a
        crop's heights are ``z * ray_dot_normal[crop] + d``."""
        return _n_dot_ray(pixel_rays(intrinsics, shape), np.asarray(self.normal, np.float32))

    def depth_band_mm(
        self, intrinsics: Intrinsics, shape: tuple[int, int], min_height: float, max_height: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Per-pixel depth band [mm] in which a reading stands min..max_height above the plane.

        For a pixel whose ray meets the table (``n . ray < 0``), height decreases with
        depth, so ``height > min_height`` iff ``depth < lo`` ... returned as
        ``(near_mm, far_mm)``, uint16 arrays of shape (H, W): a pixel is foreground iff
        ``near_mm < depth_mm < far_mm``.  Rays that never reach the table get an empty band.
        Cached per (plane, intrinsics, shape, heights).
        """
        key = (self, intrinsics, shape, min_height, max_height)
        band = _BAND_CACHE.get(key)
        if band is not None:
            return band
        rays = pixel_rays(intrinsics, shape)
        ndr = rays @ np.asarray(self.normal, np.float32)
        down = ndr < -1e-4
        safe = np.where(down, ndr, -1.0)
        # z * ndr + d = h  ->  z = (h - d) / ndr
        far = np.where(down, (min_height - self.offset) / safe * 1000.0, 0.0)
        near = np.where(down, (max_height - self.offset) / safe * 1000.0, 0.0)
        far_mm = np.clip(np.floor(far), 0, 65535).astype(np.uint16)
        near_mm = np.clip(np.ceil(near), 0, 65535).astype(np.uint16)
        if len(_BAND_CACHE) > 8:
            _BAND_CACHE.clear()
        _BAND_CACHE[key] = (near_mm, far_mm)
        return near_mm, far_mm

    def heights(self, points_cam: np.ndarray) -> np.ndarray:
        """Heights [m] of camera-frame points, shape (n, 3) -> (n,)."""
        return points_cam @ np.asarray(self.normal) + self.offset

    @classmethod
    def from_world_z(cls, z: float, world_from_camera: np.ndarray) -> TablePlane:
        """The horizontal world plane at height ``z``, expressed in the camera frame."""
        R, t = world_from_camera[:3, :3], world_from_camera[:3, 3]
        n_cam = R.T @ np.array([0.0, 0.0, 1.0])  # world up in camera coordinates
        # world z of camera point p: (R p + t)_z = n_cam . p + t_z
        return cls(tuple(float(v) for v in n_cam), float(t[2] - z), 1.0, "scene")


_NDR_CACHE: dict[tuple, np.ndarray] = {}
_BAND_CACHE: dict[tuple, tuple[np.ndarray, np.ndarray]] = {}


def _n_dot_ray(rays: np.ndarray, n: np.ndarray) -> np.ndarray:
    key = (id(rays), rays.shape, tuple(np.round(n, 7)))
    out = _NDR_CACHE.get(key)
    if out is None:
        out = rays @ n
        if len(_NDR_CACHE) > 32:
            _NDR_CACHE.clear()
        _NDR_CACHE[key] = out
    return out


class TablePlaneFitter:
    """RANSAC fit of the dominant (near-)horizontal plane in a depth image.

    Parameters
    ----------
    n_iter : RANSAC hypotheses.
    inlier_threshold : distance [m] under which a point supports a plane.
    stride : sample every ``stride``-th pixel in each direction.
    max_tilt_deg : when the camera pose is known, reject planes whose normal is
        further than this from world up (the table is horizontal).
    min_inlier_fraction : below this the fit is refused (returns None).
    seed : random seed (the fit is deterministic for a given image).
    """

    def __init__(
        self,
        n_iter: int = 200,
        inlier_threshold: float = 0.008,
        stride: int = 4,
        max_tilt_deg: float = 20.0,
        min_inlier_fraction: float = 0.2,
        seed: int = 0,
    ):
        self.n_iter = n_iter
        self.inlier_threshold = inlier_threshold
        self.stride = stride
        self.max_tilt_deg = max_tilt_deg
        self.min_inlier_fraction = min_inlier_fraction
        self.seed = seed

    def fit(
        self,
        depth_mm: np.ndarray,
        intrinsics: Intrinsics,
        world_from_camera: np.ndarray | None = None,
    ) -> TablePlane | None:
        """Fit the table plane.

        depth_mm : array, shape (H, W), uint16 millimetres, 0 = no reading.
        Returns the plane, or None when the depth does not show one.
        """
        s = max(1, int(self.stride))
        z = depth_to_metres(depth_mm[::s, ::s])
        rays = pixel_rays(intrinsics, depth_mm.shape)[::s, ::s]
        ok = np.isfinite(z)
        if ok.sum() < 50:
            return None
        P = (rays[ok] * z[ok, None]).astype(np.float64)  # (n, 3) camera frame
        rng = np.random.default_rng(self.seed)
        n_pts = len(P)
        up_cam = None
        if world_from_camera is not None:
            up_cam = world_from_camera[:3, :3].T @ np.array([0.0, 0.0, 1.0])
        cos_tilt = np.cos(np.radians(self.max_tilt_deg))
        idx = rng.integers(0, n_pts, size=(self.n_iter, 3))
        a, b, c = P[idx[:, 0]], P[idx[:, 1]], P[idx[:, 2]]
        normals = np.cross(b - a, c - a)
        norm = np.linalg.norm(normals, axis=1)
        good = norm > 1e-9
        normals[good] /= norm[good, None]
        # orient every hypothesis towards the camera (d > 0)
        d = -np.einsum("ij,ij->i", normals, a)
        flip = d < 0
        normals[flip] *= -1
        d[flip] *= -1
        if up_cam is not None:
            good &= normals @ up_cam >= cos_tilt
        if not good.any():
            return None
        normals, d = normals[good], d[good]
        # score hypotheses in chunks: counts of |n.p + d| < thr
        sub = P if n_pts <= 4000 else P[rng.choice(n_pts, 4000, replace=False)]
        counts = (np.abs(sub @ normals.T + d) < self.inlier_threshold).sum(axis=0)
        best = int(np.argmax(counts))
        n, dd = normals[best], d[best]
        # least-squares refinement on the inliers (two rounds)
        for _ in range(2):
            inl = np.abs(P @ n + dd) < self.inlier_threshold
            if inl.sum() < 3:
                return None
            Q = P[inl]
            mu = Q.mean(axis=0)
            _, _, vt = np.linalg.svd(Q - mu, full_matrices=False)
            n = vt[-1]
            if n @ (-mu) < 0:  # camera (origin) on the positive side
                n = -n
            dd = -float(n @ mu)
        frac = float((np.abs(P @ n + dd) < self.inlier_threshold).mean())
        if frac < self.min_inlier_fraction:
            return None
        if up_cam is not None and n @ up_cam < cos_tilt:
            return None
        return TablePlane(tuple(float(v) for v in n), float(dd), frac, "ransac")


def pose_key(
    intrinsics: Intrinsics, world_from_camera: np.ndarray | None, shape: tuple[int, int]
) -> tuple:
    """A hashable key for one fixed camera (intrinsics, image size, pose to 1 mm / 1 mrad)."""
    pose = () if world_from_camera is None else tuple(np.round(world_from_camera[:3], 3).ravel())
    return (
        round(intrinsics.fx, 2),
        round(intrinsics.fy, 2),
        round(intrinsics.cx, 2),
        round(intrinsics.cy, 2),
        shape,
        pose,
    )


class PlaneCache:
    """Fits the table plane once per fixed camera and reuses it.

    A cached plane is checked on each new frame with a few sampled pixels; if most
    valid pixels no longer lie on or above it (the camera moved while its reported
    pose did not), it is fitted again.
    """

    def __init__(self, fitter: TablePlaneFitter | None = None, max_entries: int = 8):
        self.fitter = fitter or TablePlaneFitter()
        self.max_entries = max_entries
        self.planes_: dict[tuple, tuple[TablePlane, float]] = {}  # key -> (plane, share)

    def get(
        self, depth_mm: np.ndarray, intrinsics: Intrinsics, world_from_camera: np.ndarray | None
    ) -> TablePlane | None:
        """The table plane for this frame's camera, or None when there is none."""
        key = pose_key(intrinsics, world_from_camera, depth_mm.shape)
        entry = self.planes_.get(key)
        if entry is not None and self._still_fits(entry, depth_mm, intrinsics):
            return entry[0]
        plane = self.fitter.fit(depth_mm, intrinsics, world_from_camera)
        if plane is None:
            return None
        if len(self.planes_) >= self.max_entries:
            self.planes_.clear()
        self.planes_[key] = (plane, _on_plane(plane, depth_mm, intrinsics))
        return plane

    @staticmethod
    def _still_fits(
        entry: tuple[TablePlane, float], depth_mm: np.ndarray, intrinsics: Intrinsics
    ) -> bool:
        """Is a good part of the table still where it was at fit time?

        Objects and the person's arm may cover some of it, so the share of pixels on
        the plane may drop to ``0.6`` of its value at fit time before the plane is refitted.
        """
        plane, frac0 = entry
        frac = _on_plane(plane, depth_mm, intrinsics)
        return bool(np.isnan(frac) or frac >= 0.6 * frac0)


def _on_plane(plane: TablePlane, depth_mm: np.ndarray, intrinsics: Intrinsics) -> float:
    """Share of sampled valid pixels within 2 cm of the plane (NaN when there are none)."""
    sub = depth_mm[::16, ::16]
    valid = sub > 0
    n = int(np.count_nonzero(valid))
    if n < 10:
        return float("nan")
    # n . ray of the sampled pixels: a view of the cached full-image map
    ndr = plane.ray_dot_normal(intrinsics, depth_mm.shape)[::16, ::16]
    h = sub[valid].astype(np.float32) * np.float32(0.001) * ndr[valid] + plane.offset
    return np.count_nonzero(np.abs(h) < 0.02) / n


def scene_plane(world_from_camera: np.ndarray) -> TablePlane:
    """The default table (``scene.TABLE_TOP_Z``) as a plane in this camera's frame."""
    return TablePlane.from_world_z(TABLE_TOP_Z, world_from_camera)


def world_heights(points_cam: np.ndarray, world_from_camera: np.ndarray) -> np.ndarray:
    """World z of camera-frame points (n, 3) -> (n,)."""
    return transform(world_from_camera, points_cam)[:, 2]
