"""What an object's 3-D points say about its shape: its size on the table, box or
cylinder, open or closed top — and from that its class.

Per object (the points of one :class:`~tgg_cli.perception.segment.Segmentation`
label), in the table's frame (heights along its normal, feet in its plane):

* ``height`` — the top (95 % of the heights) [m];
* ``footprint`` — length and width [m] of the feet of the points (each point dropped
  along the normal onto the table): their 2-98 % extent along their principal axes;
* ``sides`` — the points on near-vertical surfaces (normal within 70°..110° of the
  table's), and how their normals' azimuths spread: ``boxness`` is the length of the
  mean of ``exp(4 i azimuth)`` (1 for the faces of a box, whose side normals lie 90°
  apart; near 0 for a cylinder, whose side normals turn with the surface);
* ``circle`` — a circle fitted to the feet of the side points: radius and the RMS
  residual relative to it;
* ``hollow`` — of the points on surfaces facing up, the share well below the top
  (looking into a cup or a bowl one sees its inside bottom; a can's lid or a box's
  top faces up at the top);
* ``flat_top`` — the share of points on a surface facing up (normal within 25° of the
  table's), near the top;
* ``oblique`` — the share of points on surfaces tilted 25°..65° from level: a ball's
  surface turns through every tilt, a cylinder's or a box's are upright or level.

:func:`class_scores` turns these into P(class) over fruit, cup, box, can and
``object`` with a plain generative model: each class is a shape (sphere, open
cylinder, cuboid, closed cylinder) with the sizes household objects of that kind
have; anything larger, flatter or of no such shape is ``object``.  The numbers are
physical sizes, not fitted to any labelled frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tgg_cli.perception.table import Table

CLASSES = ("fruit", "cup", "box", "can", "object")


@dataclass
class Shape:
    """Shape measurements of one object (see the module doc); lengths in metres."""

    height: float
    length: float  # the footprint's longer side
    width: float  # and its shorter side
    boxness: float  # 0..1
    side_share: float  # share of the points on near-vertical surfaces
    circle_radius: float  # NaN when there are too few side points
    circle_residual: float  # RMS / radius, NaN likewise
    hollow: float  # 0..1
    flat_top: float  # 0..1
    oblique: float  # 0..1: share of points on surfaces neither upright nor level
    n_points: int
    depth: float = 1.0  # median distance from the camera [m]


def surface_normals(points: np.ndarray) -> np.ndarray:
    """Unit normals of an organised point image (h, w, 3) -> (h, w, 3), NaN where a
    neighbour has no reading; oriented towards the camera."""
    P = points.astype(np.float32)
    dx = np.full_like(P, np.nan)
    dy = np.full_like(P, np.nan)
    dx[:, 1:-1] = P[:, 2:] - P[:, :-2]
    dy[1:-1] = P[2:] - P[:-2]
    n = np.cross(dx, dy)
    norm = np.linalg.norm(n, axis=-1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        n = n / norm
    flip = (n * P).sum(-1) > 0  # towards the camera (origin)
    n[flip] *= -1
    return n


def measure(
    mask: np.ndarray, points: np.ndarray, height: np.ndarray, normals: np.ndarray, table: Table
) -> Shape:
    """The :class:`Shape` of one object.

    mask : array, shape (h, w), bool — its pixels; points, normals : arrays, shape
    (h, w, 3), camera frame; height : array, shape (h, w) [m] above the table.
    """
    Q = points[mask].astype(np.float64)
    hh = height[mask].astype(np.float64)
    N = normals[mask].astype(np.float64)
    ok = np.isfinite(Q).all(axis=1) & np.isfinite(hh)
    Q, hh = Q[ok], hh[ok]
    N = N[ok]
    n_pts = len(Q)
    if n_pts < 5:
        return Shape(
            float(np.max(hh)) if n_pts else 0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            np.nan,
            np.nan,
            0.0,
            0.0,
            0.0,
            n_pts,
        )
    top = float(np.percentile(hh, 95))
    feet = table.plane_coords(Q)  # (n, 2)
    length, width = _footprint(feet)
    up = np.asarray(table.plane.normal, float)
    nvalid = np.isfinite(N).all(axis=1)
    cos_up = np.where(nvalid, N @ up, np.nan)
    side = nvalid & (np.abs(cos_up) < np.cos(np.radians(70)))
    side_share = float(side.sum()) / n_pts
    boxness = 0.0
    radius = residual = np.nan
    if side.sum() >= 8:
        az = np.arctan2(N[side] @ table.axes[1], N[side] @ table.axes[0])
        boxness = float(np.abs(np.exp(4j * az).mean()))
        radius, residual = _circle(feet[side])
    facing_up = nvalid & (cos_up > np.cos(np.radians(25))) & (hh > top - 0.02)
    flat_top = float(facing_up.sum()) / n_pts
    tilted = nvalid & (cos_up > np.cos(np.radians(65))) & (cos_up < np.cos(np.radians(25)))
    oblique = float(tilted.sum()) / max(int(nvalid.sum()), 1)
    # hollow: of the points on surfaces facing up, the share well below the top (the
    # inside bottom of a cup or a bowl; a can's or a box's top faces up at the top)
    facing = nvalid & (cos_up > np.cos(np.radians(35)))
    deep = hh < top - max(0.02, 0.3 * top)
    n_facing = int(facing.sum())
    hollow = float((facing & deep).sum()) / n_facing if n_facing >= 5 else 0.0
    return Shape(
        top,
        float(length),
        float(width),
        boxness,
        side_share,
        radius,
        residual,
        hollow,
        flat_top,
        oblique,
        n_pts,
        float(np.median(Q[:, 2])),
    )


def _footprint(feet: np.ndarray) -> tuple[float, float]:
    """Length and width [m] of a set of feet (n, 2): their 2-98 % extent along their
    principal axes (robust to the odd stray point at an object's edge)."""
    c = feet - feet.mean(axis=0)
    _, _, vt = np.linalg.svd(c, full_matrices=False)
    proj = c @ vt.T
    lo, hi = np.percentile(proj, [2, 98], axis=0)
    ext = hi - lo
    return float(ext.max()), float(ext.min())


def _circle(xy: np.ndarray) -> tuple[float, float]:
    """Least-squares circle through points (n, 2): (radius, RMS residual / radius)."""
    x, y = xy[:, 0], xy[:, 1]
    A = np.stack([x, y, np.ones_like(x)], axis=1)
    rhs = x * x + y * y
    try:
        (cx2, cy2, c), *_ = np.linalg.lstsq(A, rhs, rcond=None)
    except np.linalg.LinAlgError:
        return np.nan, np.nan
    cx, cy = cx2 / 2, cy2 / 2
    r2 = c + cx * cx + cy * cy
    if not r2 > 0:
        return np.nan, np.nan
    r = float(np.sqrt(r2))
    res = np.sqrt(np.mean((np.hypot(x - cx, y - cy) - r) ** 2))
    return r, float(res / r)


def _sig(x: float) -> float:
    return float(1.0 / (1.0 + np.exp(-np.clip(x, -30.0, 30.0))))


def _between(x: float, lo: float, hi: float, soft: float) -> float:
    """Soft indicator of ``lo <= x <= hi`` (each edge a logistic of width ``soft``)."""
    return _sig((x - lo) / soft) * _sig((hi - x) / soft)


# P(a shape of no class-like kind is still one of the classes' objects): the weight of
# ``object`` against a class whose every test passes
OBJECT_WEIGHT = 0.15
DEPTH_NOISE = 0.003  # depth noise [m] at 1 m; it grows with the square of the distance


def class_scores(s: Shape) -> dict[str, float]:
    """P(class) over :data:`CLASSES` from a :class:`Shape` (module doc).

    Each class multiplies soft tests (logistic edges a few millimetres or percent
    wide) of what its objects are like:

    * box — flat faces at right angles (``boxness`` above 0.45), or a flat top over a
      footprint too wide for a can (a food box with rounded edges), 3..45 cm;
    * can — a cylinder (side normals that turn: ``boxness`` under 0.3, a circle that
      fits the feet of the sides, few ``oblique`` surfaces: upright sides and a level
      top) of radius 2..7 cm, 4..25 cm tall, with a closed
      top: its lid faces up at the top (``flat_top``), or it is tall for its width
      (a cup is seldom taller than 1.7 times its diameter);
    * cup — such a cylinder of radius 2.5..6.5 cm, 4..16 cm tall, open: looking into
      it shows its inside bottom (``hollow``), or only a rim faces up;
    * fruit — a small round thing (under 12 cm, about as tall as wide) that is no
      box and no cylinder: its surface turns through every tilt (``oblique``), its
      sides are not mostly upright;
    * object — everything else, with the constant weight :data:`OBJECT_WEIGHT`.
    """
    H, L, W = s.height, s.length, s.width
    r = s.circle_radius if np.isfinite(s.circle_radius) else W / 2
    res = s.circle_residual if np.isfinite(s.circle_residual) else 1.0
    boxy = _sig((s.boxness - 0.45) / 0.05)
    # a circle fits the feet of a cylinder's sides to the depth's noise, which grows with
    # the square of the distance (about 3 mm at 1 m for structured light and stereo)
    fit = 0.3 + DEPTH_NOISE * s.depth**2 / max(r, 0.01)
    cylinder = (
        _sig((0.3 - s.boxness) / 0.05)
        * _sig((s.side_share - 0.3) / 0.05)
        * _sig((fit - res) / 0.05)
        * _sig((0.4 - s.oblique) / 0.05)
    )
    aspect = H / max(2 * r, 1e-3)
    lid = _sig((s.flat_top - 0.08) / 0.03)
    inside = _sig((s.hollow - 0.07) / 0.02)
    rim_only = _sig((0.06 - s.flat_top) / 0.015)
    tall = _sig((aspect - 1.7) / 0.15)
    closed = max(lid, tall) * (1.0 - inside)
    opened = max(inside, rim_only) * (1.0 - tall)
    # a flat-topped prism too wide to be a can: a box with rounded edges (a food box)
    prism = _sig((s.flat_top - 0.3) / 0.05) * (1.0 - cylinder) * _sig((r - 0.07) / 0.01)
    score = {
        "box": max(boxy, prism) * _between(max(H, L), 0.03, 0.45, 0.01),
        "can": cylinder * _between(r, 0.02, 0.07, 0.005) * _between(H, 0.04, 0.25, 0.01) * closed,
        "cup": cylinder * _between(r, 0.025, 0.065, 0.005) * _between(H, 0.04, 0.16, 0.01) * opened,
        "fruit": _sig((0.12 - L) / 0.01)
        * _sig((0.12 - H) / 0.01)
        * _between(H / max(L, 1e-3), 0.6, 1.4, 0.1)
        * (1.0 - boxy)
        * (1.0 - cylinder)
        * _sig((s.oblique - 0.35) / 0.05)
        * _sig((0.55 - s.side_share) / 0.05),
        "object": OBJECT_WEIGHT,
    }
    total = sum(score.values())
    return {c: score[c] / total for c in CLASSES}
