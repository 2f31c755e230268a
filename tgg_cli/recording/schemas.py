"""Topics, schemas and message encoders of a tgg recording (docs/recording-format.md).

Images, calibration, transforms and utterances use Foxglove's protobuf schemas
(``foxglove-sdk`` supplies the FileDescriptorSets and the encoders) so that Rerun and
Foxglove open the file as it is; tgg's own records are JSON with a JSON schema.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

# --- topics --------------------------------------------------------------------------------
COLOR_TOPIC = "/camera/color"
DEPTH_TOPIC = "/camera/depth"
CALIBRATION_TOPIC = "/camera/calibration"
TF_TOPIC = "/tf"
UTTERANCE_TOPIC = "/utterances"
WORLD_TOPIC = "/world/objects"
ANNOTATION_TOPIC = "/corpus/annotation"
DETECTIONS_TOPIC = "/perception/detections"

CAMERA_FRAME = "camera"  # OpenCV optical frame: X right, Y down, Z forward
WORLD_FRAME = "world"  # Baxter's base: x forward, y left, z up

METADATA_NAME = "tgg"  # metadata record: {"format": "tgg-recording", "version", "start_ns"}
FORMAT_VERSION = "1"

_VEC3 = {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3}
_PROBS = {"type": "object", "additionalProperties": {"type": "number"}}

WORLD_MODEL_SCHEMA: dict[str, Any] = {
    "title": "tgg.WorldModel",
    "description": "Object symbols with their initial poses, known a priori (paper section 2). "
    "World frame (Baxter base: x forward, y left, z up), metres.",
    "type": "object",
    "properties": {
        "objects": {
            "type": "array",
            "items": {
                "type": "object",
                "required": ["id", "class", "position"],
                "properties": {
                    "id": {"type": "string"},
                    "class": {"type": "string"},
                    "colour": {"type": ["string", "null"]},
                    "size": {"type": ["string", "null"]},
                    "position": {**_VEC3, "description": "bounding-box centre [m]"},
                    "extent": {**_VEC3, "description": "bounding-box size along x, y, z [m]"},
                    "on": {"type": ["string", "null"]},
                    "name": {"type": ["string", "null"]},
                },
            },
        },
    },
    "required": ["objects"],
}

ANNOTATION_SCHEMA: dict[str, Any] = {
    "title": "tgg.Annotation",
    "description": "Corpus only: the expected robot action for one command.",
    "type": "object",
    "required": ["t", "utterance", "action", "targets"],
    "properties": {
        "t": {"type": "number", "description": "time of the command [s from start]"},
        "utterance": {"type": "string"},
        "action": {"type": "string"},
        "targets": {"type": "array", "items": {"type": "string"}},
        "episode": {"type": "string"},
        "kind": {"type": "string"},
        "construction": {"type": "array", "items": {"type": "string"}},
        "destination": {"type": ["array", "null"], "items": {"type": "number"}},
    },
}

DETECTIONS_SCHEMA: dict[str, Any] = {
    "title": "tgg.Detections",
    "description": "Detections of one frame (cache written by tgg detect).",
    "type": "object",
    "required": ["t", "detections"],
    "properties": {
        "t": {"type": "number", "description": "frame time [s from start]"},
        "detections": {
            "type": "array",
            "items": {
                "type": "object",
                "properties": {
                    "box": {
                        "type": "array",
                        "items": {"type": "number"},
                        "description": "x0, y0, x1, y1 [px]",
                    },
                    "class": _PROBS,
                    "colour": _PROBS,
                    "size": _PROBS,
                    "centre": {**_VEC3, "description": "world frame [m]"},
                    "extent": {**_VEC3, "description": "world frame [m]"},
                    "score": {"type": "number"},
                },
            },
        },
    },
}

JSON_SCHEMAS = {
    WORLD_TOPIC: WORLD_MODEL_SCHEMA,
    ANNOTATION_TOPIC: ANNOTATION_SCHEMA,
    DETECTIONS_TOPIC: DETECTIONS_SCHEMA,
}


def json_schema_bytes(schema: dict[str, Any]) -> bytes:
    return json.dumps(schema, sort_keys=True).encode()


def json_message(doc: Any) -> bytes:
    return json.dumps(doc, separators=(",", ":"), ensure_ascii=False).encode()


# --- Foxglove protobuf ---------------------------------------------------------------------


def foxglove_schema(name: str) -> tuple[str, str, bytes]:
    """``(schema name, schema encoding, FileDescriptorSet bytes)`` of ``foxglove.<name>``."""
    from foxglove import messages

    s = getattr(messages, name).get_schema()
    return s.name, s.encoding, bytes(s.data)


PROTOBUF_TOPICS = {
    COLOR_TOPIC: "CompressedImage",
    DEPTH_TOPIC: "RawImage",
    CALIBRATION_TOPIC: "CameraCalibration",
    TF_TOPIC: "FrameTransforms",
    UTTERANCE_TOPIC: "Log",
}


def _timestamp(ns: int):
    from foxglove.messages import Timestamp

    return Timestamp(sec=ns // 1_000_000_000, nsec=ns % 1_000_000_000)


def encode_compressed_image(ns: int, data: bytes, fmt: str) -> bytes:
    from foxglove.messages import CompressedImage

    return CompressedImage(
        timestamp=_timestamp(ns), frame_id=CAMERA_FRAME, data=data, format=fmt
    ).encode()


def encode_depth(ns: int, depth_mm: np.ndarray) -> bytes:
    """``16UC1`` RawImage, millimetres, little-endian, rows packed (step = 2 * width)."""
    from foxglove.messages import RawImage

    h, w = depth_mm.shape
    return RawImage(
        timestamp=_timestamp(ns),
        frame_id=CAMERA_FRAME,
        width=w,
        height=h,
        encoding="16UC1",
        step=2 * w,
        data=np.ascontiguousarray(depth_mm, dtype="<u2").tobytes(),
    ).encode()


def encode_calibration(
    ns: int, fx: float, fy: float, cx: float, cy: float, width: int, height: int, distortion
) -> bytes:
    from foxglove.messages import CameraCalibration

    return CameraCalibration(
        timestamp=_timestamp(ns),
        frame_id=CAMERA_FRAME,
        width=int(width),
        height=int(height),
        distortion_model="plumb_bob",
        D=[float(v) for v in distortion],
        K=[fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0],
        R=[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        P=[fx, 0.0, cx, 0.0, 0.0, fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0],
    ).encode()


def encode_transform(ns: int, world_from_camera: np.ndarray) -> bytes:
    from foxglove.messages import FrameTransform, FrameTransforms, Quaternion, Vector3

    T = np.asarray(world_from_camera, float)
    x, y, z, w = rotation_to_quaternion(T[:3, :3])
    tx, ty, tz = (float(v) for v in T[:3, 3])
    return FrameTransforms(
        transforms=[
            FrameTransform(
                timestamp=_timestamp(ns),
                parent_frame_id=WORLD_FRAME,
                child_frame_id=CAMERA_FRAME,
                translation=Vector3(x=tx, y=ty, z=tz),
                rotation=Quaternion(x=x, y=y, z=z, w=w),
            )
        ]
    ).encode()


def encode_log(ns: int, text: str, speaker: str) -> bytes:
    from foxglove.messages import Log, LogLevel

    return Log(
        timestamp=_timestamp(ns), level=LogLevel.Info, message=text, name=speaker, file="", line=0
    ).encode()


# --- rotations -----------------------------------------------------------------------------


def rotation_to_quaternion(R: np.ndarray) -> tuple[float, float, float, float]:  # noqa: N803
    """3x3 rotation -> unit quaternion ``(x, y, z, w)`` with ``w >= 0``."""
    R = np.asarray(R, float)  # noqa: N806
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    if tr > 0:
        s = 2.0 * np.sqrt(tr + 1.0)
        w, x, y, z = (
            0.25 * s,
            (R[2, 1] - R[1, 2]) / s,
            (R[0, 2] - R[2, 0]) / s,
            (R[1, 0] - R[0, 1]) / s,
        )
    elif R[0, 0] > R[1, 1] and R[0, 0] > R[2, 2]:
        s = 2.0 * np.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2])
        w, x, y, z = (
            (R[2, 1] - R[1, 2]) / s,
            0.25 * s,
            (R[0, 1] + R[1, 0]) / s,
            (R[0, 2] + R[2, 0]) / s,
        )
    elif R[1, 1] > R[2, 2]:
        s = 2.0 * np.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2])
        w, x, y, z = (
            (R[0, 2] - R[2, 0]) / s,
            (R[0, 1] + R[1, 0]) / s,
            0.25 * s,
            (R[1, 2] + R[2, 1]) / s,
        )
    else:
        s = 2.0 * np.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1])
        w, x, y, z = (
            (R[1, 0] - R[0, 1]) / s,
            (R[0, 2] + R[2, 0]) / s,
            (R[1, 2] + R[2, 1]) / s,
            0.25 * s,
        )
    q = np.array([x, y, z, w])
    q /= np.linalg.norm(q)
    if q[3] < 0:
        q = -q
    return float(q[0]), float(q[1]), float(q[2]), float(q[3])


def quaternion_to_rotation(x: float, y: float, z: float, w: float) -> np.ndarray:
    """Quaternion ``(x, y, z, w)`` -> 3x3 rotation (normalised first; zero -> identity)."""
    q = np.array([x, y, z, w], float)
    n = np.linalg.norm(q)
    if n < 1e-12:
        return np.eye(3)
    x, y, z, w = q / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )
