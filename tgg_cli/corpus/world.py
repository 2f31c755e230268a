"""The simulated tabletop as an MJCF model: table, bin, objects, the person's arm, the camera.

World frame = Baxter's base (``tgg_cli.scene``): x forward, y left, z up, metres.

* Objects are free bodies named by their symbol (``o1`` ...), so physics settles
  them; every geom of object ``oK`` is named ``oK/...``.
* The person's arm is three mocap bodies (``hand``, ``forearm``, ``upperarm``) in
  geom group 2; they never collide with anything (contype = conaffinity = 0).
  Grasping is a kinematic attachment (see :mod:`tgg_cli.corpus.agent`).
* The camera ``head`` sits at ``scene.CAMERA_POSITION`` looking at
  ``scene.CAMERA_LOOK_AT``.  MuJoCo cameras look along their -z axis with +y up,
  OpenCV cameras along +z with +y down, so ``x_mj = x_cv`` and ``y_mj = -y_cv``;
  ``fovy = 2 atan((H/2) / fy)`` makes MuJoCo's pinhole equal the OpenCV
  intrinsics of ``scene.default_intrinsics`` (principal point at the image
  centre, ``(W-1)/2, (H-1)/2`` in pixel-index coordinates).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tgg_cli import scene
from tgg_cli.corpus.catalogue import (
    BIN_RGB,
    COLOUR_RGB,
    CUP_WALL_THICKNESS,
    CUP_WALLS,
    FLOOR_RGB,
    SKIN_RGB,
    SLEEVE_RGB,
    TABLE_RGB,
    ObjectKind,
)

SUBSTEPS = 10  # physics steps per camera frame
ARM_GROUP = 2  # geom group of the person's arm and hand
HAND_SIZE = (0.085, 0.075, 0.026)  # palm box full size along hand x, y, z [m]
FOREARM_LENGTH = 0.27
UPPERARM_LENGTH = 0.30
FOREARM_RADIUS = 0.034
UPPERARM_RADIUS = 0.045


@dataclass(frozen=True)
class PlacedObject:
    """An object symbol, its catalogue kind and its initial bbox centre in the world."""

    id: str
    kind: ObjectKind
    position: tuple[float, float, float]
    yaw: float = 0.0  # rotation about world z [rad]; multiples of pi/2 keep extents


def _rgba(rgb, a: float = 1.0) -> str:
    return " ".join(f"{v:.3f}" for v in (*rgb, a))


def _object_geoms(obj: PlacedObject) -> str:
    k = obj.kind
    ex, ey, ez = k.extent
    rgba = _rgba(COLOUR_RGB[k.colour])
    dens_mass = f'mass="{k.mass:.3f}"'
    name = obj.id
    if k.shape == "sphere":
        return (
            f'<geom name="{name}/body" type="sphere" size="{ex / 2:.4f}" rgba="{rgba}" '
            f'{dens_mass} condim="6" friction="1 0.02 0.01"/>'
        )
    if k.shape == "ellipsoid":
        return (
            f'<geom name="{name}/body" type="ellipsoid" size="{ex / 2:.4f} {ey / 2:.4f} '
            f'{ez / 2:.4f}" rgba="{rgba}" {dens_mass} condim="6" friction="1 0.02 0.01"/>'
        )
    if k.shape == "box":
        return (
            f'<geom name="{name}/body" type="box" size="{ex / 2:.4f} {ey / 2:.4f} '
            f'{ez / 2:.4f}" rgba="{rgba}" {dens_mass}/>'
        )
    if k.shape == "cylinder":
        return (
            f'<geom name="{name}/body" type="cylinder" size="{ex / 2:.4f} {ez / 2:.4f}" '
            f'rgba="{rgba}" {dens_mass}/>'
        )
    if k.shape == "open-cylinder":
        r, h, t = ex / 2, ez / 2, CUP_WALL_THICKNESS
        bottom = 0.004
        m_each = k.mass / (CUP_WALLS + 2)
        parts = [
            f'<geom name="{name}/bottom" type="cylinder" size="{r:.4f} {bottom:.4f}" '
            f'pos="0 0 {-h + bottom:.4f}" rgba="{rgba}" group="3" mass="{2 * m_each:.4f}"/>'
        ]
        half_chord = r * math.sin(math.pi / CUP_WALLS) * 1.08
        for i in range(CUP_WALLS):
            a = 2 * math.pi * i / CUP_WALLS
            cx, cy = (r - t / 2) * math.cos(a), (r - t / 2) * math.sin(a)
            parts.append(
                f'<geom name="{name}/wall{i}" type="box" size="{t / 2:.4f} {half_chord:.4f} '
                f'{h:.4f}" pos="{cx:.4f} {cy:.4f} 0" euler="0 0 {a:.4f}" group="3" '
                f'rgba="{rgba}" mass="{m_each:.4f}"/>'
            )
        # what the camera sees: a smooth outer wall (visual only) and the dark inside
        # seen through the opening; the collision walls above are in hidden group 3
        parts.append(
            f'<geom name="{name}/shell" type="cylinder" size="{r:.4f} {h:.4f}" '
            f'rgba="{rgba}" contype="0" conaffinity="0" mass="0.0001"/>'
        )
        inner = _rgba(tuple(0.45 * c for c in COLOUR_RGB[k.colour]))
        parts.append(
            f'<geom name="{name}/inside" type="cylinder" size="{r - t:.4f} 0.0008" '
            f'pos="0 0 {h:.4f}" rgba="{inner}" contype="0" '
            f'conaffinity="0" mass="0.0001"/>'
        )
        return "\n".join(parts)
    raise ValueError(f"unknown shape {k.shape!r}")


def build_mjcf(
    objects: list[PlacedObject],
    *,
    width: int = scene.CAMERA_WIDTH,
    height: int = scene.CAMERA_HEIGHT,
    light: float = 1.0,
) -> str:
    """MJCF XML of the tabletop with ``objects`` at their initial poses.

    ``light`` scales the diffuse light (light variation between episodes).
    """
    intr = scene.default_intrinsics(width, height)
    fovy = math.degrees(2.0 * math.atan((height / 2.0) / intr.fy))
    T = scene.camera_pose()
    x_mj, y_mj = T[:3, 0], -T[:3, 1]
    cam_pos = " ".join(f"{v:.6f}" for v in T[:3, 3])
    cam_xy = " ".join(f"{v:.6f}" for v in (*x_mj, *y_mj))

    tx, ty = scene.TABLE_CENTRE_XY
    sx, sy = scene.TABLE_SIZE_XY
    tz = scene.TABLE_TOP_Z - scene.TABLE_THICKNESS / 2
    bx, by, bz = scene.BIN_CENTRE
    bsx, bsy, bsz = scene.BIN_SIZE
    w = scene.BIN_WALL
    bin_geoms = "\n".join(
        [
            f'<geom name="bin/floor" type="box" size="{bsx / 2} {bsy / 2} {w / 2}" '
            f'pos="{bx} {by} {bz + w / 2}" rgba="{_rgba(BIN_RGB)}"/>',
            f'<geom name="bin/w0" type="box" size="{w / 2} {bsy / 2} {bsz / 2}" '
            f'pos="{bx - bsx / 2 + w / 2} {by} {bz + bsz / 2}" rgba="{_rgba(BIN_RGB)}"/>',
            f'<geom name="bin/w1" type="box" size="{w / 2} {bsy / 2} {bsz / 2}" '
            f'pos="{bx + bsx / 2 - w / 2} {by} {bz + bsz / 2}" rgba="{_rgba(BIN_RGB)}"/>',
            f'<geom name="bin/w2" type="box" size="{bsx / 2} {w / 2} {bsz / 2}" '
            f'pos="{bx} {by - bsy / 2 + w / 2} {bz + bsz / 2}" rgba="{_rgba(BIN_RGB)}"/>',
            f'<geom name="bin/w3" type="box" size="{bsx / 2} {w / 2} {bsz / 2}" '
            f'pos="{bx} {by + bsy / 2 - w / 2} {bz + bsz / 2}" rgba="{_rgba(BIN_RGB)}"/>',
        ]
    )
    bodies = []
    for o in objects:
        px, py, pz = o.position
        bodies.append(
            f'<body name="{o.id}" pos="{px:.5f} {py:.5f} {pz:.5f}" euler="0 0 {o.yaw:.5f}">'
            f'<freejoint name="{o.id}/free"/>{_object_geoms(o)}</body>'
        )
    hx, hy, hz = (s / 2 for s in HAND_SIZE)
    skin, sleeve = _rgba(SKIN_RGB), _rgba(SLEEVE_RGB)
    arm_attr = f'contype="0" conaffinity="0" group="{ARM_GROUP}"'
    d = 0.55 * light
    return f"""<mujoco model="tgg-tabletop">
  <option timestep="{1.0 / (scene.CAMERA_FPS * SUBSTEPS):.8f}" integrator="implicitfast"/>
  <visual>
    <global offwidth="{max(width, 640)}" offheight="{max(height, 480)}"/>
    <quality shadowsize="0" offsamples="0"/>
    <map znear="0.05" zfar="8"/>
    <headlight ambient="{0.32 * light:.3f} {0.32 * light:.3f} {0.32 * light:.3f}"
               diffuse="{0.25 * light:.3f} {0.25 * light:.3f} {0.25 * light:.3f}" specular="0 0 0"/>
  </visual>
  <statistic extent="1.0" center="0.8 0 0"/>
  <default><geom solref="0.01 1" solimp="0.95 0.99 0.001"/></default>
  <worldbody>
    <light name="top" pos="0.9 0.2 1.8" dir="0 -0.1 -1" directional="true" castshadow="false"
           diffuse="{d:.3f} {d:.3f} {d:.3f}" specular="0.15 0.15 0.15"/>
    <light name="side" pos="0.2 -1.0 1.0" dir="0.4 1 -0.8" directional="true" castshadow="false"
           diffuse="{0.25 * light:.3f} {0.25 * light:.3f} {0.25 * light:.3f}" specular="0 0 0"/>
    <geom name="floor" type="plane" size="4 4 0.1" pos="0 0 -0.85" rgba="{_rgba(FLOOR_RGB)}"/>
    <geom name="table" type="box" size="{sx / 2} {sy / 2} {scene.TABLE_THICKNESS / 2}"
          pos="{tx} {ty} {tz}" rgba="{_rgba(TABLE_RGB)}"/>
    {bin_geoms}
    <camera name="head" pos="{cam_pos}" xyaxes="{cam_xy}" fovy="{fovy:.6f}"/>
    <body name="hand" mocap="true" pos="1.6 0 0.3">
      <geom name="hand/palm" type="box" size="{hx} {hy} {hz}" rgba="{skin}" {arm_attr}/>
      <geom name="hand/fingers" type="capsule" fromto="{-hx} {-hy * 0.8} 0 {-hx} {hy * 0.8} 0"
            size="{hz * 0.95}" rgba="{skin}" {arm_attr}/>
      <geom name="hand/thumb" type="capsule" fromto="{hx * 0.2} {-hy} 0 {-hx * 0.6} {-hy * 1.35} {-hz}"
            size="{hz * 0.6}" rgba="{skin}" {arm_attr}/>
      <geom name="hand/wrist" type="capsule" fromto="{hx} 0 0 {hx * 1.6} 0 {hz * 0.5}"
            size="{hz * 1.1}" rgba="{skin}" {arm_attr}/>
    </body>
    <body name="forearm" mocap="true" pos="1.8 0 0.4">
      <geom name="forearm/geom" type="capsule" fromto="0 0 0 0 0 {FOREARM_LENGTH}"
            size="{FOREARM_RADIUS}" rgba="{sleeve}" {arm_attr}/>
    </body>
    <body name="upperarm" mocap="true" pos="2.0 0 0.5">
      <geom name="upperarm/geom" type="capsule" fromto="0 0 0 0 0 {UPPERARM_LENGTH}"
            size="{UPPERARM_RADIUS}" rgba="{sleeve}" {arm_attr}/>
    </body>
    {chr(10).join(bodies)}
  </worldbody>
</mujoco>
"""


def quat_z_to(v: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) rotating +z onto the direction ``v`` (3,)."""
    v = np.asarray(v, float)
    v = v / (np.linalg.norm(v) + 1e-12)
    z = np.array([0.0, 0.0, 1.0])
    c = float(np.dot(z, v))
    if c < -0.999999:
        return np.array([0.0, 1.0, 0.0, 0.0])
    axis = np.cross(z, v)
    q = np.array([1.0 + c, *axis])
    return q / np.linalg.norm(q)


def quat_yaw(yaw: float) -> np.ndarray:
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
