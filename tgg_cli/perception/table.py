"""The table in a real depth image: a robust plane fit, the table's visible region, and
the world frame derived from it.

A real camera's pose is seldom known, so the table is found without one:

1. **Planes** — RANSAC on the back-projected depth (every ``stride``-th pixel).
   Hypotheses are drawn from three pixels near one another (one surface, far more
   often than three pixels drawn anywhere), a point supports a plane within
   ``inlier_base + inlier_quadratic * z^2`` metres (the noise of structured-light and
   stereo depth grows with the square of the depth), and the best plane is refined by
   least squares on its inliers.  Up to ``max_planes`` planes are taken in turn, each
   from the points the earlier ones left.  Only planes a camera can look down on
   are kept: the normal, oriented towards the camera, within ``max_view_tilt_deg``
   of the image's "up" (``-y``), or within ``max_tilt_deg`` of world up when the
   camera pose is known.
2. **Region** — a plane's support is the largest 4-connected region of its inlier
   pixels (after a small closing), not the raw inlier count: a floor seen around a
   table falls apart into pieces, a plane through the tops of scattered objects is no
   region at all.
3. **Choice** — the table is the *highest* of the planes parallel to the best-supported
   one (within ``parallel_deg``) whose region holds at least ``min_region_share`` of
   the best region and ``min_region`` of the valid pixels: a floor around a table is
   below it, a tabletop never below the floor.
4. **Extent** — the convex hull of the region in the plane's own 2-D coordinates;
   an object stands on the table when its points project (along the normal) into it.

:func:`table_frame` then gives the world frame the issue asks for when a recording
has no camera pose: z along the table's normal, origin at the middle of the visible
table top, x along the camera's view projected on the table.  The robot's base is
placed in it by :func:`world_from_table` (default: :func:`default_robot_pose`, the
corpus's geometry — facing along the view, ``NEAR_EDGE_TO_BASE`` = 0.40 m behind the
near edge of the visible table, at its middle, the table top 0.15 m below the base), so
that plans made in the world frame (Baxter's base frame, DESIGN §3) reach the table.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.perception.geometry import depth_to_metres, pixel_rays
from tgg_cli.perception.plane import TablePlane
from tgg_cli.scene import TABLE_CENTRE_XY, TABLE_SIZE_XY, TABLE_TOP_Z, Intrinsics

# the robot's base stands this far behind the near edge of the table, as in the corpus
# scene (the table's near edge 0.40 m in front of Baxter's base) [m]
NEAR_EDGE_TO_BASE = float(TABLE_CENTRE_XY[0] - TABLE_SIZE_XY[0] / 2)


@dataclass(frozen=True)
class Table:
    """The table plane and its visible extent, camera frame.

    plane : the plane (``n . p + d = 0``, n up towards the camera).
    axes : array, shape (2, 3) — two orthonormal in-plane directions (camera frame);
        ``axes[0]`` is the camera's view (its z axis) projected on the plane.
    origin : array, shape (3,) — the middle of the visible table top (camera frame).
    hull : array, shape (k, 2) — convex hull of the visible table in the plane
        coordinates ``(p - origin) @ axes.T`` [m].
    region_share : share of the valid depth pixels on the table's region.
    """

    plane: TablePlane
    axes: np.ndarray
    origin: np.ndarray
    hull: np.ndarray
    region_share: float

    def plane_coords(self, points: np.ndarray) -> np.ndarray:
        """Camera-frame points (..., 3) -> their foot on the table in plane coordinates
        (..., 2) [m]."""
        return (points - self.origin) @ self.axes.T

    def footprint_mask(
        self, cell: float = 0.01, margin: float = 0.03
    ) -> tuple[np.ndarray, np.ndarray]:
        """The hull rasterised on a grid of ``cell`` metres, grown by ``margin``:
        ``(mask (gh, gw) bool, corner (2,))``; plane point q is on it when
        ``mask[floor((q - corner) / cell)[::-1]]``."""
        lo = self.hull.min(axis=0) - margin - cell
        hi = self.hull.max(axis=0) + margin + cell
        gw, gh = (np.ceil((hi - lo) / cell).astype(int) + 1).tolist()
        grid = np.zeros((gh, gw), np.uint8)
        pts = np.round((self.hull - lo) / cell).astype(np.int32)
        cv2.fillConvexPoly(grid, pts, 1)
        r = int(np.ceil(margin / cell))
        if r > 0:
            grid = cv2.dilate(
                grid, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))
            )
        return grid.astype(bool), lo

    def on_table(
        self,
        points: np.ndarray,
        cell: float = 0.01,
        margin: float = 0.03,
        feet: np.ndarray | None = None,
    ) -> np.ndarray:
        """Whether each camera-frame point (..., 3) stands over the table (within
        ``margin`` of its visible hull); NaN points are not.  ``feet`` : their
        :meth:`plane_coords` when already computed (``points`` is then not read)."""
        grid, lo = self.footprint_mask(cell, margin)
        q = self.plane_coords(points) if feet is None else feet
        gh, gw = grid.shape
        with np.errstate(invalid="ignore"):
            fx = (q[..., 0] - np.float32(lo[0])) * np.float32(1.0 / cell)
            fy = (q[..., 1] - np.float32(lo[1])) * np.float32(1.0 / cell)
            ok = (fx >= 0) & (fx < gw) & (fy >= 0) & (fy < gh)  # False for NaN
        ix = np.where(ok, fx, 0).astype(np.int32)
        iy = np.where(ok, fy, 0).astype(np.int32)
        return grid.ravel()[iy * gw + ix] & ok


class TableFinder:
    """Finds the table in one depth image (see the module doc).

    Parameters
    ----------
    stride : fit on every ``stride``-th pixel in each direction.
    n_iter : RANSAC hypotheses per plane.
    neighbourhood : the three pixels of a hypothesis lie within this many (strided)
        pixels of the first.
    inlier_base, inlier_quadratic : inlier band ``base + quadratic * z^2`` [m].
    max_planes : planes taken in turn.
    max_view_tilt_deg : without a camera pose, the normal within this of image up.
    max_tilt_deg : with a camera pose, the normal within this of world up.
    parallel_deg, min_region_share, min_region : the choice of the table (module doc).
    seed : the fit is deterministic for a given image.
    """

    def __init__(
        self,
        stride: int = 4,
        n_iter: int = 120,
        neighbourhood: int = 10,
        inlier_base: float = 0.006,
        inlier_quadratic: float = 0.003,
        max_planes: int = 3,
        max_view_tilt_deg: float = 75.0,
        max_tilt_deg: float = 20.0,
        parallel_deg: float = 15.0,
        min_region_share: float = 0.5,
        min_region: float = 0.05,
        seed: int = 0,
    ):
        if stride < 1 or n_iter < 1 or max_planes < 1:
            raise InputError("stride, n_iter and max_planes must be >= 1")
        self.stride = stride
        self.n_iter = n_iter
        self.neighbourhood = neighbourhood
        self.inlier_base = inlier_base
        self.inlier_quadratic = inlier_quadratic
        self.max_planes = max_planes
        self.max_view_tilt_deg = max_view_tilt_deg
        self.max_tilt_deg = max_tilt_deg
        self.parallel_deg = parallel_deg
        self.min_region_share = min_region_share
        self.min_region = min_region
        self.seed = seed

    def band(self, z: np.ndarray) -> np.ndarray:
        """The inlier band [m] at depth z [m]."""
        return self.inlier_base + self.inlier_quadratic * z * z

    def find(
        self,
        depth_mm: np.ndarray,
        intrinsics: Intrinsics,
        world_from_camera: np.ndarray | None = None,
    ) -> Table | None:
        """The table, or None when the depth shows no plane a camera looks down on.

        depth_mm : array, shape (H, W), uint16 millimetres, 0 = no reading.
        world_from_camera : a *known* camera pose (then the table is horizontal in the
            world); None when the pose is unknown.
        """
        s = self.stride
        H, W = depth_mm.shape
        z = depth_to_metres(depth_mm[::s, ::s])
        rays = pixel_rays(intrinsics, (H, W))[::s, ::s]
        P = rays * z[..., None]  # (h, w, 3), NaN: none
        valid = np.isfinite(z)
        n_valid = int(valid.sum())
        if n_valid < 100:
            return None
        if world_from_camera is not None:
            up = np.asarray(world_from_camera, float)[:3, :3].T @ np.array([0.0, 0.0, 1.0])
            min_up = np.cos(np.radians(self.max_tilt_deg))
        else:
            up = np.array([0.0, -1.0, 0.0])
            min_up = np.cos(np.radians(self.max_view_tilt_deg))
        band = self.band(np.where(valid, z, 0.0))
        rng = np.random.default_rng(self.seed)
        free = valid.copy()
        planes: list[tuple[np.ndarray, float, np.ndarray]] = []  # (n, d, region mask)
        for _ in range(self.max_planes):
            if free.sum() < 100:
                break
            fit = self._ransac(P, free, band, up, min_up, rng)
            if fit is None:
                break
            n, d = fit
            h = P @ n + d
            inl = valid & (np.abs(h) < band)
            planes.append((n, d, self._region(inl)))
            free &= ~inl
        if not planes:
            return None
        sizes = np.array([int(r.sum()) for _, _, r in planes])
        ref = planes[int(np.argmax(sizes))][0]
        cos_par = np.cos(np.radians(self.parallel_deg))
        ok = [
            k
            for k, (n, _, _) in enumerate(planes)
            if n @ ref >= cos_par
            and sizes[k] >= self.min_region_share * sizes.max()
            and sizes[k] >= self.min_region * n_valid
        ]
        if not ok:
            return None
        k = min(ok, key=lambda k: planes[k][1])  # the highest: nearest the camera
        n, d, region = planes[k]
        n, d = _refine(P[region], n)
        if n @ up < min_up:
            return None
        plane = TablePlane(
            tuple(float(v) for v in n), float(d), float(region.sum()) / n_valid, "ransac"
        )
        return _table(plane, P[region], float(region.sum()) / n_valid)

    def _ransac(self, P, free, band, up, min_up, rng) -> tuple[np.ndarray, float] | None:
        """The best plane through the ``free`` points (local triplets, refined)."""
        h, w = free.shape
        ys, xs = np.nonzero(free)
        m = len(ys)
        first = rng.integers(0, m, self.n_iter)
        r = self.neighbourhood
        cand = []
        for _ in range(2):  # two more pixels near the first
            dy = rng.integers(-r, r + 1, self.n_iter)
            dx = rng.integers(-r, r + 1, self.n_iter)
            cand.append((np.clip(ys[first] + dy, 0, h - 1), np.clip(xs[first] + dx, 0, w - 1)))
        a = P[ys[first], xs[first]]
        b = P[cand[0]]
        c = P[cand[1]]
        N = np.cross(b - a, c - a)
        norm = np.linalg.norm(N, axis=1)
        good = np.isfinite(norm) & (norm > 1e-12)
        good &= free[cand[0]] & free[cand[1]]
        N[good] /= norm[good, None]
        d = -np.einsum("ij,ij->i", N, a)
        flip = d < 0
        N[flip] *= -1
        d[flip] *= -1
        good &= N @ up >= min_up
        if not good.any():
            return None
        N, d = N[good], d[good]
        pts = P[free]
        bnd = band[free]
        k = min(len(pts), 2000)
        sub = rng.choice(len(pts), k, replace=False)
        counts = (np.abs(pts[sub] @ N.T + d) < bnd[sub, None]).sum(axis=0)
        best = int(np.argmax(counts))
        n, dd = N[best], float(d[best])
        for _ in range(2):
            inl = np.abs(pts @ n + dd) < bnd
            if inl.sum() < 3:
                return None
            n, dd = _refine(pts[inl], n)
        return n, dd

    def _region(self, inliers: np.ndarray) -> np.ndarray:
        """The largest 4-connected region of a plane's inlier pixels (after a closing)."""
        m = cv2.morphologyEx(inliers.astype(np.uint8), cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
        n, lab, stats, _ = cv2.connectedComponentsWithStats(m, connectivity=4)
        if n < 2:
            return np.zeros_like(inliers)
        k = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
        return (lab == k) & inliers


def _refine(Q: np.ndarray, n_hint: np.ndarray) -> tuple[np.ndarray, float]:
    """Least-squares plane through points Q (m, 3), its normal on ``n_hint``'s side."""
    Q = Q[np.isfinite(Q).all(axis=1)].astype(np.float64)
    mu = Q.mean(axis=0)
    _, _, vt = np.linalg.svd(Q - mu, full_matrices=False)
    n = vt[-1]
    if n @ n_hint < 0:
        n = -n
    return n, -float(n @ mu)


def _table(plane: TablePlane, region_pts: np.ndarray, share: float) -> Table:
    """The :class:`Table` of a plane and its region's camera-frame points (m, 3)."""
    n = np.asarray(plane.normal, float)
    view = np.array([0.0, 0.0, 1.0])
    x = view - (view @ n) * n
    if np.linalg.norm(x) < 1e-6:  # looking straight down: image up
        x = np.array([0.0, -1.0, 0.0]) - (-n[1]) * n
    x /= np.linalg.norm(x)
    y = np.cross(n, x)
    axes = np.stack([x, y])
    Q = region_pts.astype(np.float64)
    foot = Q - np.outer(Q @ n + plane.offset, n)  # onto the plane
    q = foot @ axes.T
    hull = cv2.convexHull(q.astype(np.float32)).reshape(-1, 2).astype(np.float64)
    centre = _polygon_centroid(hull)
    origin = centre @ axes - n * plane.offset  # on the plane
    return Table(plane, axes, origin, hull - centre, share)


def _polygon_centroid(poly: np.ndarray) -> np.ndarray:
    x, y = poly[:, 0], poly[:, 1]
    xs, ys = np.roll(x, -1), np.roll(y, -1)
    cross = x * ys - xs * y
    a = cross.sum() / 2
    if abs(a) < 1e-12:
        return poly.mean(axis=0)
    return np.array([((x + xs) * cross).sum(), ((y + ys) * cross).sum()]) / (6 * a)


def table_frame(table: Table) -> np.ndarray:
    """4x4 ``table_from_camera``: z along the normal, origin at the middle of the visible
    table top, x along the camera's view projected on the table."""
    n = np.asarray(table.plane.normal, float)
    R = np.stack([table.axes[0], table.axes[1], n])  # rows: table axes in camera frame
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = -R @ table.origin
    return T


def default_robot_pose(table: Table) -> tuple[float, float, float]:
    """The robot's base in the table frame (x, y [m], yaw [deg]) by default: facing along
    the camera's view, ``NEAR_EDGE_TO_BASE`` behind the near edge of the visible table,
    at its middle across the view."""
    return float(table.hull[:, 0].min() - NEAR_EDGE_TO_BASE), 0.0, 0.0


def world_from_table(robot_pose: tuple[float, float, float]) -> np.ndarray:
    """4x4 ``world_from_table`` for the robot's base at ``robot_pose`` = (x, y, yaw_deg)
    in the table frame; the world frame is the base's (Baxter's: the table top at
    ``scene.TABLE_TOP_Z``)."""
    x, y, yaw = (float(v) for v in robot_pose)
    c, s = np.cos(np.radians(yaw)), np.sin(np.radians(yaw))
    table_from_world = np.array(
        [[c, -s, 0.0, x], [s, c, 0.0, y], [0.0, 0.0, 1.0, -TABLE_TOP_Z], [0.0, 0.0, 0.0, 1.0]]
    )
    return np.linalg.inv(table_from_world)


def world_from_camera(
    table: Table, robot_pose: tuple[float, float, float] | None = None
) -> np.ndarray:
    """The camera pose in the world (robot base) frame derived from the table (the robot
    at ``robot_pose``, default :func:`default_robot_pose`)."""
    pose = default_robot_pose(table) if robot_pose is None else robot_pose
    return world_from_table(pose) @ table_frame(table)


def parse_robot_pose(value: str) -> tuple[float, float, float]:
    """``--robot-pose X,Y,YAW``: the robot base in the table frame [m, m, deg]."""
    try:
        parts = [float(v) for v in value.split(",")]
    except ValueError:
        raise InputError(f"--robot-pose {value!r}: expected X,Y,YAW numbers") from None
    if len(parts) != 3 or not np.all(np.isfinite(parts)):
        raise InputError(f"--robot-pose {value!r}: expected X,Y,YAW (metres, metres, degrees)")
    return parts[0], parts[1], parts[2]


def derived_camera_pose(
    depth_mm: np.ndarray,
    intrinsics: Intrinsics,
    robot_pose: tuple[float, float, float] | None = None,
) -> tuple[np.ndarray, dict[str, str]] | None:
    """``tgg ingest``'s camera pose for a recording without one: ``(world_from_camera,
    scene info)`` derived from the table in a depth image, or None when it shows none.

    The info (``Recording.scene_info``) names the table plane in the camera frame
    (``table``: "nx,ny,nz,d") and the robot base in the table frame (``robot_pose``).
    """
    table = TableFinder().find(depth_mm, intrinsics)
    if table is None:
        return None
    robot_pose = default_robot_pose(table) if robot_pose is None else robot_pose
    n, d = table.plane.normal, table.plane.offset
    info = {
        "camera_pose": "table",
        "table": ",".join(f"{v:.5f}" for v in (*n, d)),
        "robot_pose": ",".join(f"{v:.3f}" for v in robot_pose),
    }
    return world_from_camera(table, robot_pose), info
