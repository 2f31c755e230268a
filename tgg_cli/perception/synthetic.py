"""A tiny ray-cast renderer of tabletop scenes, for tests and sanity checks.

It draws spheres (fruit), vertical cylinders (cups, cans), axis-aligned boxes and a
skin-coloured "hand" box on the default table, as an RGB image and a uint16
millimetre depth image seen by a pinhole camera.  It is not the corpus renderer
(MuJoCo, ``tgg_cli.corpus``); it exists so that the detector's geometry can be
checked against exactly known 3-D centres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tgg_cli.scene import (
    TABLE_CENTRE_XY,
    TABLE_SIZE_XY,
    TABLE_TOP_Z,
    Intrinsics,
    camera_pose,
    default_intrinsics,
)

# colours close to the corpus's (tgg_cli.corpus.catalogue)
RGB = {
    "red": (204, 20, 18),
    "green": (26, 148, 38),
    "yellow": (242, 204, 20),
    "skin": (219, 163, 133),
    "table": (148, 143, 135),
    "floor": (64, 64, 69),
}


@dataclass
class SceneObject:
    """One primitive standing at ``centre`` (its bounding-box centre, world frame [m])."""

    shape: str  # "sphere", "cylinder" or "box"
    centre: tuple[float, float, float]
    extent: tuple[float, float, float]  # full size along world x, y, z [m]
    colour: str  # key of RGB

    def box(self, intrinsics: Intrinsics, world_from_camera: np.ndarray) -> tuple:
        """Image box (x0, y0, x1, y1) of the projected 3-D bounding box corners."""
        c, e = np.asarray(self.centre), np.asarray(self.extent) / 2
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        P = c + corners * e
        cam = (P - world_from_camera[:3, 3]) @ world_from_camera[:3, :3]
        u = cam[:, 0] / cam[:, 2] * intrinsics.fx + intrinsics.cx
        v = cam[:, 1] / cam[:, 2] * intrinsics.fy + intrinsics.cy
        return (float(u.min()), float(v.min()), float(u.max()), float(v.max()))


def render(
    objects: list[SceneObject],
    intrinsics: Intrinsics | None = None,
    world_from_camera: np.ndarray | None = None,
    noise_mm: float = 1.0,
    seed: int = 0,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ray-cast the table and the objects.

    Returns
    -------
    color : array, shape (H, W, 3), uint8 RGB.
    depth_mm : array, shape (H, W), uint16 millimetres (0 = no reading, e.g. far floor).
    labels : array, shape (H, W), int — index of the object hit, -1 table, -2 floor.
    """
    K = intrinsics or default_intrinsics()
    T = camera_pose() if world_from_camera is None else world_from_camera
    rng = np.random.default_rng(seed)
    H, W = K.height, K.width
    u, v = np.meshgrid(np.arange(W), np.arange(H))
    rays_c = np.stack([(u - K.cx) / K.fx, (v - K.cy) / K.fy, np.ones_like(u, float)], -1)
    R, o = T[:3, :3], T[:3, 3]
    d = rays_c.reshape(-1, 3) @ R.T  # world directions (unit camera z)
    n_pix = d.shape[0]
    t_best = np.full(n_pix, np.inf)
    label = np.full(n_pix, -2)
    normal = np.zeros((n_pix, 3))
    normal[:, 2] = 1.0

    def take(t, lab, nrm):
        better = np.isfinite(t) & (t > 1e-6) & (t < t_best)
        t_best[better] = t[better]
        label[better] = lab
        normal[better] = nrm[better] if nrm.ndim == 2 else nrm

    # table top (within its rectangle); the floor far below gives no depth reading
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (TABLE_TOP_Z - o[2]) / d[:, 2]
    hit = o + t[:, None] * d
    on = (np.abs(hit[:, 0] - TABLE_CENTRE_XY[0]) <= TABLE_SIZE_XY[0] / 2) & (
        np.abs(hit[:, 1] - TABLE_CENTRE_XY[1]) <= TABLE_SIZE_XY[1] / 2
    )
    take(np.where(on, t, np.inf), -1, np.array([0.0, 0.0, 1.0]))

    for i, ob in enumerate(objects):
        c, e = np.asarray(ob.centre, float), np.asarray(ob.extent, float) / 2
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            if ob.shape == "sphere":
                r = e.mean()
                oc = o - c
                a = (d * d).sum(1)
                b = 2 * d @ oc
                cc = oc @ oc - r * r
                disc = b * b - 4 * a * cc
                t = np.where(disc >= 0, (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a), np.inf)
                p = o + t[:, None] * d
                nrm = (p - c) / r
            elif ob.shape == "cylinder":
                r = (e[0] + e[1]) / 2
                dx, dy = d[:, 0], d[:, 1]
                ox, oy = o[0] - c[0], o[1] - c[1]
                a = dx * dx + dy * dy
                b = 2 * (dx * ox + dy * oy)
                cc = ox * ox + oy * oy - r * r
                disc = b * b - 4 * a * cc
                ts = np.where(disc >= 0, (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a), np.inf)
                zs = o[2] + ts * d[:, 2]
                ts = np.where(np.abs(zs - c[2]) <= e[2], ts, np.inf)
                tt = (c[2] + e[2] - o[2]) / d[:, 2]
                pt = o + tt[:, None] * d
                tt = np.where((pt[:, 0] - c[0]) ** 2 + (pt[:, 1] - c[1]) ** 2 <= r * r, tt, np.inf)
                t = np.minimum(ts, tt)
                p = o + t[:, None] * d
                nrm = np.zeros_like(p)
                side = ts <= tt
                nrm[side, 0] = (p[side, 0] - c[0]) / r
                nrm[side, 1] = (p[side, 1] - c[1]) / r
                nrm[~side, 2] = 1.0
            else:  # axis-aligned box, slab test
                lo, hi = c - e, c + e
                t1 = (lo - o) / d
                t2 = (hi - o) / d
                tmin = np.minimum(t1, t2)
                tmax = np.maximum(t1, t2)
                tn = tmin.max(1)
                tf = tmax.min(1)
                t = np.where(tn <= tf, tn, np.inf)
                axis = tmin.argmax(1)
                nrm = np.zeros((n_pix, 3))
                nrm[np.arange(n_pix), axis] = -np.sign(d[np.arange(n_pix), axis])
        take(t, i, nrm)

    light = np.array([-0.4, 0.2, 1.0])
    light /= np.linalg.norm(light)
    shade = 0.55 + 0.45 * np.clip(normal @ light, 0, 1)
    base = np.empty((n_pix, 3))
    base[label == -2] = RGB["floor"]
    base[label == -1] = RGB["table"]
    for i, ob in enumerate(objects):
        base[label == i] = RGB[ob.colour]
    color = base * shade[:, None] + rng.normal(0, 3.0, (n_pix, 3))
    color = np.clip(color, 0, 255).astype(np.uint8).reshape(H, W, 3)
    z_cam = t_best  # rays have unit camera-z, so t is the depth
    depth = np.where(label == -2, 0.0, z_cam * 1000.0 + rng.normal(0, noise_mm, n_pix))
    depth = np.clip(np.nan_to_num(depth, posinf=0.0), 0, 65535).astype(np.uint16).reshape(H, W)
    return color, depth, label.reshape(H, W)


def standing(
    shape: str,
    x: float,
    y: float,
    extent: tuple[float, float, float],
    colour: str,
    base_z: float = TABLE_TOP_Z,
) -> SceneObject:
    """An object standing on a surface at height ``base_z``."""
    return SceneObject(shape, (x, y, base_z + extent[2] / 2), extent, colour)


# class -> (shape, {size: extent}) of the synthetic catalogue (close to the corpus's)
SYNTHETIC_KINDS = {
    "fruit": ("sphere", {"small": (0.055, 0.055, 0.055), "large": (0.08, 0.08, 0.08)}),
    "cup": ("cylinder", {"small": (0.065, 0.065, 0.07), "large": (0.09, 0.09, 0.10)}),
    "can": ("cylinder", {"small": (0.066, 0.066, 0.10), "large": (0.08, 0.08, 0.13)}),
    "box": ("box", {"small": (0.09, 0.11, 0.035), "large": (0.16, 0.21, 0.06)}),
}
HAND_EXTENT = (0.085, 0.075, 0.03)


def random_scene(
    rng: np.random.Generator, n_objects: int = 4, hand: bool = True
) -> list[tuple[SceneObject, str, str | None, str | None]]:
    """A random non-overlapping tabletop: (object, class, colour, size) tuples; the hand last."""
    from tgg_cli.scene import WORKSPACE_X, WORKSPACE_Y

    out: list[tuple[SceneObject, str, str | None, str | None]] = []
    placed: list[tuple[float, float, float]] = []
    classes = list(SYNTHETIC_KINDS)
    for _ in range(200):
        if len(out) >= n_objects:
            break
        cls = classes[int(rng.integers(len(classes)))]
        size = ("small", "large")[int(rng.integers(2))]
        colour = ("red", "green", "yellow")[int(rng.integers(3))]
        shape, sizes = SYNTHETIC_KINDS[cls]
        ext = sizes[size]
        x = float(rng.uniform(*WORKSPACE_X))
        y = float(rng.uniform(*WORKSPACE_Y))
        r = 0.5 * float(np.hypot(ext[0], ext[1]))
        if any(np.hypot(x - px, y - py) < r + pr + 0.02 for px, py, pr in placed):
            continue
        placed.append((x, y, r))
        out.append((standing(shape, x, y, ext, colour), cls, colour, size))
    if hand:
        x = float(rng.uniform(0.7, 1.0))
        y = float(rng.uniform(-0.3, 0.3))
        z = TABLE_TOP_Z + float(rng.uniform(0.12, 0.3))
        out.append((SceneObject("box", (x, y, z), HAND_EXTENT, "skin"), "hand", None, None))
    return out


def labelled_frame(
    scene: list[tuple[SceneObject, str, str | None, str | None]],
    intrinsics: Intrinsics | None = None,
    world_from_camera: np.ndarray | None = None,
    seed: int = 0,
    episode: str = "",
):
    """Render a scene and label it: visible-pixel boxes, visible fractions, 3-D truth.

    Returns a :class:`tgg_cli.perception.training.LabelledFrame`.
    """
    from tgg_cli.perception.training import LabelledFrame, LabelledObject

    K = intrinsics or default_intrinsics()
    T = camera_pose() if world_from_camera is None else world_from_camera
    objs = [s[0] for s in scene]
    color, depth, labels = render(objs, K, T, seed=seed)
    out = []
    for i, (ob, cls, colour, size) in enumerate(scene):
        vs, us = np.nonzero(labels == i)
        if len(us) == 0:
            continue
        _, _, alone = render([ob], K, T, seed=seed)
        visible = len(us) / max(1, int((alone == 0).sum()))
        out.append(
            LabelledObject(
                (float(us.min()), float(vs.min()), float(us.max() + 1), float(vs.max() + 1)),
                cls,
                colour,
                size,
                ob.centre,
                ob.extent,
                float(min(visible, 1.0)),
            )
        )
    return LabelledFrame(color, depth, K, T, out, episode)
