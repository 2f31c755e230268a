"""Camera intrinsics given on the command line, in a ROS camera_info YAML, or known
for the TUM RGB-D cameras."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.inputs import read_yaml
from tgg_cli.scene import Intrinsics

# TUM RGB-D's published calibrations of the Kinects (colour camera; fx, fy, cx, cy, D).
# https://cvg.cit.tum.de/data/datasets/rgbd-dataset/file_formats#intrinsic_camera_calibration_of_the_kinect
TUM_CAMERAS = {
    "freiburg1": ((517.3, 516.5, 318.6, 255.3), (0.2624, -0.9531, -0.0054, 0.0026, 1.1633)),
    "freiburg2": ((520.9, 521.0, 325.1, 249.7), (0.2312, -0.7849, -0.0033, -0.0001, 0.9172)),
    "freiburg3": ((535.4, 539.2, 320.1, 247.6), (0.0, 0.0, 0.0, 0.0, 0.0)),
}


def tum_intrinsics(folder: Path, width: int, height: int):
    """The published calibration for a folder named like ``rgbd_dataset_freiburg1_xyz``."""
    m = re.search(r"freiburg([123])", folder.resolve().name)
    if not m:
        return None
    (fx, fy, cx, cy), dist = TUM_CAMERAS[f"freiburg{m.group(1)}"]
    return Intrinsics(fx, fy, cx, cy, width, height), dist


def parse_intrinsics(value: str, width: int, height: int) -> tuple[Intrinsics, tuple]:
    """``"fx,fy,cx,cy"`` or a ROS camera_info YAML path -> (Intrinsics, distortion D).

    ``width``/``height`` (from the first frame) fill in what the numbers leave out and
    must agree with the YAML's image size.
    """
    parts = value.split(",")
    if len(parts) == 4 and not Path(value).exists():
        try:
            fx, fy, cx, cy = (float(p) for p in parts)
        except ValueError:
            raise InputError(f"--intrinsics {value!r}: expected fx,fy,cx,cy numbers") from None
        k = Intrinsics(fx, fy, cx, cy, width, height)
        check_intrinsics(k, f"--intrinsics {value!r}")
        return k, (0.0, 0.0, 0.0, 0.0, 0.0)
    p = Path(value)
    if not p.exists():
        raise InputError(f"--intrinsics {value!r}: neither fx,fy,cx,cy nor an existing YAML file")
    return read_camera_info_yaml(p, width, height)


def check_intrinsics(k: Intrinsics, where: str) -> Intrinsics:
    """Refuse intrinsics that are not finite or whose focal lengths are not > 0."""
    values = (k.fx, k.fy, k.cx, k.cy)
    if not all(math.isfinite(v) for v in values):
        raise InputError(
            f"{where}: intrinsics must be finite numbers, got fx {k.fx} fy {k.fy} "
            f"cx {k.cx} cy {k.cy}"
        )
    if k.fx <= 0 or k.fy <= 0:
        raise InputError(f"{where}: focal lengths must be > 0, got fx {k.fx} fy {k.fy}")
    return k


def read_camera_info_yaml(path: Path, width: int, height: int) -> tuple[Intrinsics, tuple]:
    """A ROS camera_info YAML (camera_calibration_parsers' layout, or a dumped ROS 2
    CameraInfo with ``k``/``d``/``width``/``height``)."""
    doc = read_yaml(path, "camera_info file (--intrinsics)")
    if not isinstance(doc, dict):
        raise InputError(f"{path}: expected a camera_info mapping")

    def matrix(*keys):
        for k in keys:
            v = doc.get(k)
            if isinstance(v, dict):
                v = v.get("data")
            if v is not None:
                return np.asarray(v, float).ravel()
        return None

    try:
        K = matrix("camera_matrix", "K", "k")  # noqa: N806
        D = matrix("distortion_coefficients", "D", "d")  # noqa: N806
    except (TypeError, ValueError):
        raise InputError(f"{path}: camera_matrix / distortion must be lists of numbers") from None
    if K is None or K.size != 9:
        raise InputError(f"{path}: no 3x3 camera_matrix (or k) with 9 numbers")
    try:
        w = int(doc.get("image_width", doc.get("width", width)) or width)
        h = int(doc.get("image_height", doc.get("height", height)) or height)
    except (TypeError, ValueError):
        raise InputError(f"{path}: image_width / image_height must be whole numbers") from None
    if (w, h) != (width, height):
        raise InputError(
            f"{path}: calibration is for {w}x{h} images, the frames are {width}x{height}"
        )
    dist = tuple(float(v) for v in D) if D is not None and D.size else (0.0,) * 5
    if not all(math.isfinite(v) for v in dist):
        raise InputError(f"{path}: distortion coefficients must be finite")
    k = Intrinsics(float(K[0]), float(K[4]), float(K[2]), float(K[5]), w, h)
    return check_intrinsics(k, str(path)), dist


def parse_camera_pose(value: str) -> np.ndarray:
    """``--camera-pose``: 16 comma-separated numbers (row-major world_from_camera) or a
    JSON/YAML file holding a 4x4 list."""
    p = Path(value)
    if p.exists():
        data = read_yaml(p, "4x4 matrix (--camera-pose)")
        try:
            T = np.asarray(
                data.get("world_from_camera", data) if isinstance(data, dict) else data,  # noqa: N806
                float,
            )
        except (TypeError, ValueError):
            raise InputError(f"{p}: expected a 4x4 matrix (world_from_camera)") from None
    else:
        try:
            T = np.asarray([float(v) for v in value.split(",")], float)  # noqa: N806
        except ValueError:
            raise InputError(f"--camera-pose {value!r}: expected 16 numbers or a file") from None
    if T.size != 16 or not np.all(np.isfinite(T)):
        raise InputError(f"--camera-pose {value!r}: expected a 4x4 matrix (16 numbers)")
    T = T.reshape(4, 4)  # noqa: N806
    R = T[:3, :3]  # noqa: N806
    if not np.allclose(R @ R.T, np.eye(3), atol=1e-3) or not np.allclose(T[3], [0, 0, 0, 1]):
        raise InputError(f"--camera-pose {value!r}: not a rigid transform")
    return T
