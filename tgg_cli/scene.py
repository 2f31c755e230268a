"""The default tabletop scene, shared by the corpus, the detector and the planner.

World frame = Baxter's base frame: x forward from the robot, y to the robot's left,
z up, metres.  The person stands across the table at +x and reaches in towards the
robot; "toward" means towards the robot/camera (decreasing x), "away from" means
increasing x.

These are defaults: a recording carries its own calibration and ``world -> camera``
transform, and a plan carries its own object poses.  Change them here only, so the
corpus scene, the detector's 3-D output and the planner stay in one frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# --- table -------------------------------------------------------------------
TABLE_TOP_Z = -0.15  # table surface height in the world frame [m]
TABLE_CENTRE_XY = (0.80, 0.0)  # centre of the table top [m]
TABLE_SIZE_XY = (0.80, 1.40)  # full extent along x and y [m]
TABLE_THICKNESS = 0.04  # [m]

# region of the table where corpus objects are placed (x range, y range) [m]
WORKSPACE_X = (0.60, 0.95)
WORKSPACE_Y = (-0.38, 0.38)

# --- bin (destination of "pack up") -------------------------------------------
BIN_CENTRE = (0.62, 0.55, TABLE_TOP_Z)  # centre of the bin's floor, on the table [m]
BIN_SIZE = (0.24, 0.24, 0.10)  # outer x, y extent and wall height [m]
BIN_WALL = 0.01  # wall thickness [m]

# --- camera (where Baxter's head camera would be) -----------------------------
CAMERA_POSITION = (0.15, 0.0, 0.75)  # optical centre in world [m]
CAMERA_LOOK_AT = (0.78, 0.0, TABLE_TOP_Z)  # point on the table it looks at [m]
CAMERA_WIDTH, CAMERA_HEIGHT = 320, 240  # default render size [px]
CAMERA_HFOV_DEG = 60.0  # horizontal field of view
CAMERA_FPS = 15.0  # frames per second


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics.  Camera frame: X right, Y down, Z forward (OpenCV)."""

    fx: float
    fy: float
    cx: float
    cy: float
    width: int
    height: int

    @property
    def K(self) -> np.ndarray:  # noqa: N802 - the usual name
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])


def default_intrinsics(width: int = CAMERA_WIDTH, height: int = CAMERA_HEIGHT) -> Intrinsics:
    f = (width / 2.0) / np.tan(np.radians(CAMERA_HFOV_DEG) / 2.0)
    return Intrinsics(f, f, (width - 1) / 2.0, (height - 1) / 2.0, width, height)


def camera_pose(position=CAMERA_POSITION, look_at=CAMERA_LOOK_AT) -> np.ndarray:
    """4x4 transform world <- camera (maps camera-frame points into the world).

    Camera frame is OpenCV's: X right, Y down, Z forward along the optical axis.
    """
    p = np.asarray(position, float)
    z = np.asarray(look_at, float) - p
    z /= np.linalg.norm(z)
    up = np.array([0.0, 0.0, 1.0])
    x = np.cross(z, up)  # image right = robot's right (-y) for a camera looking along +x
    x /= np.linalg.norm(x)
    y = np.cross(z, x)  # image down
    T = np.eye(4)
    T[:3, 0], T[:3, 1], T[:3, 2], T[:3, 3] = x, y, z, p
    return T
