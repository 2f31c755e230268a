"""The real-camera path: the table and the frame derived from it, colour names, the
geometry-first detector, ROS bags, and the TUM desk frame end to end.

tests/data/tum_desk holds one TUM RGB-D frame (CC BY 4.0, see its README).  Tests that
read ../shared/realdata (the labelled frames, the RealSense bag) skip without it.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from tgg_cli.cli import app
from tgg_cli.perception import RealDetector, detect_recording, detector_for
from tgg_cli.perception.colour import colour_distribution, lab_of, white_balance
from tgg_cli.perception.realdata import RealScore, load_real_frames
from tgg_cli.perception.synthetic import render, standing
from tgg_cli.perception.table import (
    NEAR_EDGE_TO_BASE,
    TableFinder,
    default_robot_pose,
    world_from_camera,
)
from tgg_cli.perception.windows import box_iou
from tgg_cli.recording import Recording
from tgg_cli.scene import TABLE_TOP_Z, camera_pose, default_intrinsics

runner = CliRunner()
DATA = Path(__file__).parent / "data" / "tum_desk"
SHARED = Path(__file__).resolve().parents[1].parent / "shared" / "realdata"
TUM_K = "520.9,521.0,325.1,249.7"
MUG_BOX = (442, 291, 488, 353)  # the white mug in the TUM frame (labels.json)


def _top(d: dict[str, float]) -> str:
    return max(d, key=d.get)


# --- the table ----------------------------------------------------------------------
def test_table_found_without_a_pose_and_the_floor_below_is_not_it():
    K = default_intrinsics(320, 240)
    T = camera_pose()
    _, depth, labels = render([], K, T, seed=0)
    assert (labels == -2).any() and (labels == -1).any()  # the floor shows too
    table = TableFinder().find(depth, K)  # no pose given
    assert table is not None
    # the camera's height above the table: that of the scene's camera
    assert table.plane.offset == pytest.approx(T[2, 3] - TABLE_TOP_Z, abs=0.01)
    up_cam = T[:3, :3].T @ np.array([0.0, 0.0, 1.0])
    assert float(np.dot(table.plane.normal, up_cam)) > np.cos(np.radians(2))


def test_derived_frame_puts_the_table_at_the_scene_height_and_x_along_the_view():
    K = default_intrinsics(320, 240)
    T_true = camera_pose()
    _, depth, _ = render([], K, T_true, seed=0)
    table = TableFinder().find(depth, K)
    T = world_from_camera(table)
    # points on the table land at the table's height in the derived world frame
    origin_world = T[:3, :3] @ table.origin + T[:3, 3]
    assert origin_world[2] == pytest.approx(TABLE_TOP_Z, abs=1e-6)
    # x is the camera's view projected on the table, z up
    view = T[:3, :3] @ np.array([0.0, 0.0, 1.0])
    assert view[1] == pytest.approx(0.0, abs=1e-6) and view[0] > 0
    assert (T[:3, :3] @ np.asarray(table.plane.normal))[2] == pytest.approx(1.0, abs=1e-6)
    # the robot's base 0.40 m behind the table's near edge: the near edge is at x = 0.40
    x_base, y_base, yaw = default_robot_pose(table)
    assert (x_base, y_base, yaw) == (
        pytest.approx(table.hull[:, 0].min() - NEAR_EDGE_TO_BASE),
        0.0,
        0.0,
    )


# --- colours --------------------------------------------------------------------------
@pytest.mark.parametrize(
    "rgb, name",
    [
        ((200, 30, 30), "red"),
        ((30, 160, 40), "green"),
        ((235, 205, 30), "yellow"),
        ((40, 60, 200), "blue"),
        ((240, 130, 20), "orange"),
        ((100, 55, 20), "brown"),
        ((250, 160, 190), "pink"),
        ((120, 40, 150), "purple"),
        ((245, 245, 245), "white"),
        ((128, 128, 128), "grey"),
        ((15, 15, 15), "black"),
    ],
)
def test_colour_names(rgb, name):
    patch = np.full((10, 10, 3), rgb, np.uint8)
    assert _top(colour_distribution(lab_of(patch).reshape(-1, 3))) == name


def test_a_tinted_white_is_white_after_white_balance():
    # a camera that renders white as pale blue: a white object and a grey wall
    frame = np.full((40, 40, 3), (200, 215, 245), np.uint8)
    frame[:20] = (120, 128, 150)
    gains = white_balance(frame)
    assert gains[0] > 1.0 > gains[2]
    obj = lab_of(frame[20:], gains).reshape(-1, 3)
    assert _top(colour_distribution(obj)) == "white"
    assert _top(colour_distribution(lab_of(frame[20:]).reshape(-1, 3))) == "blue"


# --- the detector on a rendered table ----------------------------------------------------
def test_real_detector_finds_each_standing_object_with_its_class_and_colour():
    K = default_intrinsics(640, 480)
    T = camera_pose()
    objs = [
        standing("box", 0.75, 0.18, (0.16, 0.21, 0.06), "red"),
        standing("cylinder", 0.85, -0.15, (0.08, 0.08, 0.13), "yellow"),
        standing("sphere", 0.70, -0.05, (0.08, 0.08, 0.08), "green"),
    ]
    color, depth, _ = render(objs, K, T, seed=1)
    det = RealDetector()
    dets = det.detect(color, depth, K, T, pose_known=True)
    assert det.last_note_ is None and det.last_plane_ is not None
    assert len(dets) == 3
    found = {}
    for d in dets:
        centre = np.asarray(d.centre)
        k = int(np.argmin([np.hypot(*(centre[:2] - np.asarray(o.centre[:2]))) for o in objs]))
        found[k] = d
        assert np.linalg.norm(centre[:2] - np.asarray(objs[k].centre[:2])) < 0.04
        assert d.centre[2] - d.extent[2] / 2 == pytest.approx(TABLE_TOP_Z, abs=0.02)
    assert sorted(found) == [0, 1, 2]
    assert [_top(found[k].cls) for k in range(3)] == ["box", "can", "fruit"]
    assert [_top(found[k].colour) for k in range(3)] == ["red", "yellow", "green"]


def test_no_table_no_objects_and_a_note():
    K = default_intrinsics(320, 240)
    wall = np.full((240, 320), 1500, np.uint16)  # a wall straight ahead
    color = np.full((240, 320, 3), 128, np.uint8)
    det = RealDetector()
    assert det.detect(color, wall, K, None) == []
    assert "no table plane" in det.last_note_
    assert det.detect(color, None, K, None) == [] and "no depth" in det.last_note_


# --- ingest, info, detect on the TUM frame ----------------------------------------------------
@pytest.fixture(scope="module")
def tum_recording(tmp_path_factory):
    out = tmp_path_factory.mktemp("tum") / "desk.mcap"
    r = runner.invoke(
        app,
        [
            "ingest",
            str(DATA),
            "-o",
            str(out),
            "--fps",
            "1",
            "--intrinsics",
            TUM_K,
            "--say",
            "0:pick up the mug",
            "--json",
        ],
    )
    assert r.exit_code == 0, r.output
    return out


def test_ingest_derives_the_camera_pose_from_the_table(tum_recording):
    r = runner.invoke(app, ["info", str(tum_recording), "--json"])
    assert r.exit_code == 0, r.output
    scene = json.loads(r.stdout)["scene"]
    assert scene["frames"] == "camera" and scene["camera_pose"] == "table"
    n = [float(v) for v in scene["table"].split(",")]
    assert abs(np.linalg.norm(n[:3]) - 1) < 1e-3 and 0.3 < n[3] < 2.0
    r = runner.invoke(app, ["info", str(tum_recording)])
    assert "derived from the table" in r.stdout


def test_detect_uses_the_real_camera_path_and_finds_the_desk_objects(tum_recording):
    rec = Recording(tum_recording)
    assert isinstance(detector_for(rec), RealDetector)
    r = runner.invoke(app, ["detect", str(tum_recording), "--json"])
    assert r.exit_code == 0, r.output
    assert "real-camera" in r.stderr
    dets = json.loads(r.stdout)["frames"][0]["detections"]
    assert 8 <= len(dets) <= 30
    assert not [d for d in dets if _top(d["class"]) == "hand"]  # nobody at the desk
    boxes = np.array([d["box"] for d in dets], float)
    mug = int(np.argmax(box_iou(boxes, np.array([MUG_BOX], float))[:, 0]))
    assert box_iou(boxes[mug : mug + 1], np.array([MUG_BOX], float))[0, 0] >= 0.5
    assert _top(dets[mug]["class"]) == "cup" and _top(dets[mug]["colour"]) == "white"


@pytest.mark.slow
def test_tum_desk_end_to_end_pick_up_the_mug(tum_recording):
    """ingest -> ground --simulate: the mug is grounded and picked up in MuJoCo, with the
    scene built from the detections."""
    r = runner.invoke(app, ["ground", str(tum_recording), "--simulate", "--json"])
    assert r.exit_code == 0, r.output
    step = json.loads(r.stdout)["steps"][0]
    assert step["status"] == "ok" and step["action"] == "pick-up"
    (target,) = step["targets"]
    # the target symbol is the detection on the mug
    frames = detect_recording(Recording(tum_recording))
    objs = sorted(
        (d for d in frames[0].detections if _top(d.cls) != "hand"),
        key=lambda d: (d.box[0] + d.box[2]) / 2,
    )
    box = np.array([objs[int(target[1:]) - 1].box], float)
    assert box_iou(box, np.array([MUG_BOX], float))[0, 0] >= 0.5
    assert step["simulation"]["success"], step["simulation"]


def test_ingest_bad_robot_pose_is_one_line_exit_2(tmp_path):
    out = tmp_path / "x.mcap"
    r = runner.invoke(
        app, ["ingest", str(DATA), "-o", str(out), "--fps", "1", "--robot-pose", "1,2"]
    )
    assert r.exit_code == 2 and "robot-pose" in r.output and "Traceback" not in r.output
    r = runner.invoke(
        app,
        [
            "ingest",
            str(DATA),
            "-o",
            str(out),
            "--fps",
            "1",
            "--robot-pose",
            "0,0,0",
            "--extrinsics",
            ",".join(["0"] * 16),
        ],
    )
    assert r.exit_code == 2 and not out.exists()


# --- ROS bags ----------------------------------------------------------------------------
def _write_ros1_bag(path: Path, depth_offset_ns: int, depth_k=None) -> None:
    from rosbags.rosbag1 import Writer
    from rosbags.typesys import Stores, get_typestore

    ts = get_typestore(Stores.ROS1_NOETIC)
    Image, Info = ts.types["sensor_msgs/msg/Image"], ts.types["sensor_msgs/msg/CameraInfo"]
    Header, Time = ts.types["std_msgs/msg/Header"], ts.types["builtin_interfaces/msg/Time"]
    RoI = ts.types["sensor_msgs/msg/RegionOfInterest"]
    w, h = 64, 48
    t0 = 1_700_000_000_000_000_000

    def header(ns):
        return Header(seq=0, stamp=Time(sec=ns // 10**9, nanosec=ns % 10**9), frame_id="cam")

    def info(ns, k):
        return Info(
            header=header(ns),
            height=h,
            width=w,
            distortion_model="plumb_bob",
            D=np.zeros(5),
            K=np.array(k, float),
            R=np.eye(3).ravel(),
            P=np.zeros(12),
            binning_x=0,
            binning_y=0,
            roi=RoI(x_offset=0, y_offset=0, height=0, width=0, do_rectify=False),
        )

    k = [50.0, 0, 32.0, 0, 50.0, 24.0, 0, 0, 1]
    rgb = np.zeros((h, w, 3), np.uint8)
    rgb[..., 0] = 200
    depth = np.full((h, w), 800, "<u2")
    with Writer(path) as bag:
        c_col = bag.add_connection("/camera/color/image_raw", Image.__msgtype__, typestore=ts)
        c_dep = bag.add_connection("/camera/depth/image_rect_raw", Image.__msgtype__, typestore=ts)
        c_ci = bag.add_connection("/camera/color/camera_info", Info.__msgtype__, typestore=ts)
        c_di = bag.add_connection("/camera/depth/camera_info", Info.__msgtype__, typestore=ts)
        bag.write(c_ci, t0, ts.serialize_ros1(info(t0, k), Info.__msgtype__))
        bag.write(c_di, t0, ts.serialize_ros1(info(t0, depth_k or k), Info.__msgtype__))
        img = Image(
            header=header(t0),
            height=h,
            width=w,
            encoding="rgb8",
            is_bigendian=0,
            step=3 * w,
            data=rgb.ravel(),
        )
        bag.write(c_col, t0, ts.serialize_ros1(img, Image.__msgtype__))
        td = t0 + depth_offset_ns
        dimg = Image(
            header=header(td),
            height=h,
            width=w,
            encoding="16UC1",
            is_bigendian=0,
            step=2 * w,
            data=depth.view(np.uint8).ravel(),
        )
        bag.write(c_dep, td, ts.serialize_ros1(dimg, Image.__msgtype__))


def test_ros1_bag_pairs_colour_and_depth_within_the_tolerance_and_keeps_the_offset(tmp_path):
    bag = tmp_path / "cam.bag"
    _write_ros1_bag(bag, 30_000_000)
    out = tmp_path / "cam.mcap"
    r = runner.invoke(app, ["ingest", str(bag), "-o", str(out), "--json"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["format"] == "rosbag" and doc["frames"] == 1
    assert doc["depth_offset_ms"]["max"] == pytest.approx(30.0, abs=0.01)
    assert any("paired 1 colour and depth" in w for w in doc["warnings"])
    frame = next(Recording(out).frames())
    assert frame.depth_mm[10, 10] == 800 and tuple(frame.color[10, 10]) == (200, 0, 0)
    # 80 ms apart: not paired at the default 50 ms, paired with a wider tolerance
    bag = tmp_path / "slow.bag"
    _write_ros1_bag(bag, 80_000_000)
    r = runner.invoke(app, ["ingest", str(bag), "-o", str(out), "--force"])
    assert r.exit_code == 2 and "--sync-tolerance" in r.output
    r = runner.invoke(
        app, ["ingest", str(bag), "-o", str(out), "--force", "--sync-tolerance", "0.1"]
    )
    assert r.exit_code == 0, r.output


def test_ros1_bag_depth_with_its_own_intrinsics_is_registered_to_colour(tmp_path):
    bag = tmp_path / "cam.bag"
    # the depth camera sees twice as wide: a flat wall lands on the colour image's middle
    _write_ros1_bag(bag, 0, depth_k=[25.0, 0, 32.0, 0, 25.0, 24.0, 0, 0, 1])
    out = tmp_path / "cam.mcap"
    r = runner.invoke(app, ["ingest", str(bag), "-o", str(out), "--json"])
    assert r.exit_code == 0, r.output
    assert any("registered" in w for w in json.loads(r.stdout)["warnings"])
    frame = next(Recording(out).frames())
    assert (frame.depth_mm == 800).mean() > 0.95


@pytest.mark.skipif(not (SHARED / "bags").is_dir(), reason="needs ../shared/realdata")
def test_the_realsense_bag_ingests(tmp_path):
    out = tmp_path / "rs.mcap"
    bag = SHARED / "bags" / "realsense_single_depth_color_640x480.bag"
    r = runner.invoke(app, ["ingest", str(bag), "-o", str(out), "--json"])
    assert r.exit_code == 2 and "--sync-tolerance" in r.output  # stamped 102 ms apart
    r = runner.invoke(
        app, ["ingest", str(bag), "-o", str(out), "--sync-tolerance", "0.2", "--json"]
    )
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["frames"] == 1 and doc["frame_size"] == [640, 480]
    assert doc["scene"]["camera_pose"] == "default"  # a wall, no table
    assert (next(Recording(out).frames()).depth_mm > 0).mean() > 0.5


# --- the labelled real frames -------------------------------------------------------------
@pytest.mark.slow
@pytest.mark.skipif(not (SHARED / "labels.json").is_file(), reason="needs ../shared/realdata")
def test_labelled_real_frames_floor():
    """A floor under benchmarks/real.py's figures (the report gives the figures)."""
    score = RealScore()
    det = RealDetector()
    for fr in load_real_frames(SHARED):
        color, depth = fr.images()
        dets = det.detect(color, depth, fr.intrinsics, None)
        score.add(fr, dets, det.last_plane_ is not None)
    f = score.figures()
    assert f["table_found"] == 1.0
    assert f["object_recall"] >= 0.65
    assert f["false_hands_per_frame"] <= 0.1
    assert f["class_accuracy"] >= 0.75 and f["colour_accuracy"] >= 0.75
