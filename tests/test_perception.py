"""Perception: table plane, window search, SVMs, NMS, localisation, the detector.

Frames come from the tiny ray-cast renderer in tgg_cli.perception.synthetic (exact
3-D truth), at 160x120 to keep the tests fast.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from tgg_cli.errors import InputError, ModelError
from tgg_cli.perception import Detector
from tgg_cli.perception.features import RGBD_NAMES, FrameFeatures, hist_bins
from tgg_cli.perception.localise import CentreModel, visible_box
from tgg_cli.perception.plane import PlaneCache, TablePlaneFitter, scene_plane
from tgg_cli.perception.search import WindowSearch, salient_mask
from tgg_cli.perception.svm import LinearSVM, PlattScaler
from tgg_cli.perception.synthetic import labelled_frame, random_scene, render, standing
from tgg_cli.perception.training import DetectorTrainer
from tgg_cli.perception.windows import box_iou, non_max_suppression
from tgg_cli.recording.types import COLOURS, DETECTOR_CLASSES, SIZES
from tgg_cli.scene import TABLE_TOP_Z, camera_pose, default_intrinsics

K = default_intrinsics(160, 120)
T = camera_pose()
SEED = 1234


def _scene_objects():
    return [
        standing("sphere", 0.70, 0.15, (0.08, 0.08, 0.08), "red"),
        standing("cylinder", 0.80, -0.12, (0.08, 0.08, 0.13), "yellow"),
        standing("box", 0.88, 0.12, (0.16, 0.21, 0.06), "green"),
    ]


# ----------------------------------------------------------------------------- plane
def test_ransac_recovers_the_table_plane_with_missing_depth():
    _, depth, _ = render(_scene_objects(), K, T, seed=SEED)
    rng = np.random.default_rng(SEED)
    depth[rng.random(depth.shape) < 0.3] = 0  # 30 % of pixels without a reading
    plane = TablePlaneFitter(seed=0).fit(depth, K, T)
    truth = scene_plane(T)
    assert plane is not None
    assert np.dot(plane.normal, truth.normal) > np.cos(np.radians(1.0))
    assert abs(plane.offset - truth.offset) < 0.005


def test_ransac_refuses_images_without_a_plane():
    fitter = TablePlaneFitter(seed=0)
    assert fitter.fit(np.zeros((120, 160), np.uint16), K, T) is None
    rng = np.random.default_rng(SEED)
    noise = rng.integers(300, 4000, (120, 160)).astype(np.uint16)
    assert fitter.fit(noise, K, T) is None


def test_plane_cache_fits_once_per_camera_and_refits_when_the_view_changes():
    _, depth, _ = render(_scene_objects(), K, T, seed=SEED)
    cache = PlaneCache(TablePlaneFitter(seed=0))
    p1 = cache.get(depth, K, T)
    assert cache.get(depth, K, T) is p1
    # the camera moved but reports the same pose: the view no longer matches the plane
    T2 = camera_pose(position=(0.15, 0.0, 0.45))
    _, depth2, _ = render(_scene_objects(), K, T2, seed=SEED)
    p2 = cache.get(depth2, K, T)
    assert p2 is not p1 and abs(p2.offset - 0.60) < 0.01


def test_depth_band_matches_height_threshold():
    _, depth, _ = render(_scene_objects(), K, T, seed=SEED)
    plane = scene_plane(T)
    near, far = plane.depth_band_mm(K, depth.shape, 0.012, 0.6)
    band = (depth > near) & (depth < far)
    z = np.where(depth > 0, depth / 1000.0, np.nan).astype(np.float32)
    with np.errstate(invalid="ignore"):
        h = plane.height_map(z, K)
        direct = (h > 0.012) & (h < 0.6)
    assert (band != direct).mean() < 0.002
    assert band.sum() > 200


# ----------------------------------------------------------------------------- windows
def test_proposals_cover_every_isolated_object_and_nothing_on_an_empty_table():
    fr = labelled_frame([(o, "x", None, None) for o in _scene_objects()], K, T, seed=SEED)
    fs = WindowSearch().run(fr.color, fr.depth_mm, K, T)
    gt = np.array([o.box for o in fr.objects])
    assert box_iou(fs.boxes, gt).max(0).min() > 0.7
    empty_c, empty_d, _ = render([], K, T, seed=SEED)
    fs0 = WindowSearch().run(empty_c, empty_d, K, T)
    assert len(fs0.boxes) == 0


def test_level_sets_separate_an_object_standing_on_a_same_colour_box():
    box = standing("box", 0.8, 0.0, (0.16, 0.21, 0.06), "green")
    lime = standing("sphere", 0.8, 0.0, (0.055, 0.055, 0.055), "green", base_z=TABLE_TOP_Z + 0.06)
    fr = labelled_frame(
        [(box, "box", "green", "large"), (lime, "fruit", "green", "small")], K, T, seed=SEED
    )
    fs = WindowSearch().run(fr.color, fr.depth_mm, K, T)
    lime_box = np.array([fr.objects[1].box])
    assert box_iou(fs.boxes, lime_box).max() > 0.6


def test_nms_keeps_the_best_of_overlapping_windows():
    boxes = np.array([[0, 0, 10, 10], [1, 1, 11, 11], [20, 20, 30, 30], [2, 2, 6, 6]], float)
    scores = np.array([0.9, 0.8, 0.7, 0.95])
    assert non_max_suppression(boxes, scores, 0.45, 0.5).tolist() == [3, 0, 2]
    # same label: the small window inside the big one goes; different labels may nest
    labels = np.array([0, 0, 1, 0])
    assert non_max_suppression(boxes, scores, 0.45, 0.5, labels=labels).tolist() == [3, 2]
    labels = np.array([0, 0, 1, 2])
    assert non_max_suppression(boxes, scores, 0.45, 0.5, labels=labels).tolist() == [3, 0, 2]
    assert non_max_suppression(boxes, scores * 0.1, 0.45, 0.5).tolist() == []


def test_iou_by_hand():
    a = np.array([[0, 0, 2, 2]])
    b = np.array([[1, 1, 3, 3], [0, 0, 2, 2], [5, 5, 6, 6]])
    assert np.allclose(box_iou(a, b), [[1 / 7, 1.0, 0.0]])


# ----------------------------------------------------------------------------- features
def test_histogram_part_is_a_distribution_and_depth_cues_are_metric():
    obj = standing("box", 0.8, 0.0, (0.10, 0.10, 0.10), "red")
    fr = labelled_frame([(obj, "box", "red", "small")], K, T, seed=SEED)
    fs = WindowSearch().run(fr.color, fr.depth_mm, K, T)
    box = fs.crop_boxes(np.array([fr.objects[0].box], int))
    X = fs.features.features(box)[0]
    names = list(RGBD_NAMES)
    hist = X[[i for i, n in enumerate(names) if n.startswith("hist")]]
    assert abs((hist**2).sum() - 1.0) < 1e-6
    assert hist.argmax() in (0, 1)  # red hue bin
    assert 0.07 < X[names.index("top_h")] < 0.13
    assert 0.08 < X[names.index("width_m")] < 0.2


def test_hist_bins_separate_red_skin_and_background():
    import cv2

    rgb = np.array([[[204, 20, 18], [219, 163, 133], [148, 143, 135]]], np.uint8)
    hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)
    b = hist_bins(hsv, np.array([[True, True, False]]))
    assert b[0, 0] != b[0, 1] and b[0, 2] == 255


def test_salient_mask_finds_a_rare_saturated_blob():
    import cv2

    img = np.full((60, 80, 3), (148, 143, 135), np.uint8)
    img[20:30, 30:45] = (30, 160, 40)
    m = salient_mask(cv2.cvtColor(img, cv2.COLOR_RGB2HSV))
    assert m[20:30, 30:45].all() and m.sum() == 150


# ----------------------------------------------------------------------------- SVM
def test_linear_svm_separates_and_platt_is_calibrated():
    rng = np.random.default_rng(SEED)
    X = rng.normal(size=(600, 3))
    w_true = np.array([2.0, -1.0, 0.5])
    p = 1 / (1 + np.exp(-(X @ w_true)))
    y = rng.random(600) < p
    svm = LinearSVM(C=1.0).fit(X, y)
    f = svm.decision_function(X)
    assert np.corrcoef(f, X @ w_true)[0, 1] > 0.95
    platt = PlattScaler().fit(f, y)
    q = platt.predict_proba(f)
    # calibrated: mean predicted probability per bin tracks the empirical frequency
    for lo, hi in ((0.0, 0.3), (0.3, 0.7), (0.7, 1.0)):
        sel = (q >= lo) & (q < hi)
        assert abs(q[sel].mean() - y[sel].mean()) < 0.1
    assert np.all(np.diff(platt.predict_proba(np.linspace(-3, 3, 7))) > 0)


def test_svm_refuses_one_sided_data():
    with pytest.raises(InputError):
        LinearSVM().fit(np.zeros((5, 2)), np.ones(5))


# ----------------------------------------------------------------------------- 3-D
def test_visible_box_and_table_rule_give_the_bbox_centre():
    obj = standing("box", 0.78, -0.05, (0.10, 0.12, 0.06), "yellow")
    fr = labelled_frame([(obj, "box", "yellow", "small")], K, T, seed=SEED)
    fs = WindowSearch().run(fr.color, fr.depth_mm, K, T)
    cbox = fs.crop_boxes(np.array([fr.objects[0].box], int))[0]
    vb = visible_box(cbox, fs.fg, fs.z_m, fs.plane, fs.intrinsics, T)
    centre, extent = CentreModel().apply(vb, "box")
    assert abs(centre[2] - obj.centre[2]) < 0.01  # z = (top + table) / 2
    assert abs(extent[2] - 0.06) < 0.015
    assert np.hypot(centre[0] - obj.centre[0], centre[1] - obj.centre[1]) < 0.03


# ----------------------------------------------------------------------------- detector
@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    rng = np.random.default_rng(SEED)
    frames = [
        labelled_frame(
            random_scene(rng, int(rng.integers(2, 5))), K, T, seed=i, episode=f"e{i // 3}"
        )
        for i in range(30)
    ]
    det = DetectorTrainer(seed=0).fit(frames)
    path = det.save(tmp_path_factory.mktemp("model") / "detector.json")
    return det, path


def test_detector_finds_classes_colours_and_centres(trained):
    det, _ = trained
    rng = np.random.default_rng(SEED + 1)
    hits = n = 0
    errors = []
    for i in range(4):
        fr = labelled_frame(random_scene(rng, 3), K, T, seed=100 + i)
        dets = det.detect(fr.color, fr.depth_mm, K, T)
        for d in dets:
            assert set(d.cls) == set(DETECTOR_CLASSES) and abs(sum(d.cls.values()) - 1) < 1e-9
            assert set(d.colour) == set(COLOURS) and set(d.size) == set(SIZES)
            assert 0.0 <= d.score <= 1.0
        gts = [o for o in fr.objects if o.visible > 0.8]
        if not dets:
            n += len(gts)
            continue
        iou = box_iou(np.array([d.box for d in dets]), np.array([o.box for o in gts]))
        for j, o in enumerate(gts):
            n += 1
            k = int(iou[:, j].argmax())
            if iou[k, j] >= 0.5 and max(dets[k].cls, key=dets[k].cls.get) == o.cls:
                hits += 1
                errors.append(np.linalg.norm(np.subtract(dets[k].centre, o.centre)))
    assert hits / n >= 0.75, f"seed {SEED}: {hits}/{n}"
    assert np.median(errors) < 0.03


def test_empty_table_gives_no_detections(trained):
    det, _ = trained
    color, depth, _ = render([], K, T, seed=SEED)
    assert det.detect(color, depth, K, T) == []


def test_detector_survives_images_unlike_its_training_data(trained):
    det, _ = trained
    rng = np.random.default_rng(SEED)
    noise = rng.integers(0, 256, (120, 160, 3), dtype=np.uint8)
    for color, depth in (
        (noise, None),
        (noise, np.zeros((120, 160), np.uint16)),
        (noise, rng.integers(0, 5000, (120, 160)).astype(np.uint16)),
        (np.zeros((1, 1, 3), np.uint8), np.zeros((1, 1), np.uint16)),
        (np.zeros((3, 2, 3), np.uint8), None),
        (rng.integers(0, 256, (900, 1200, 3), dtype=np.uint8), None),
        (np.zeros((120, 160), np.uint8), None),  # grey image
    ):
        dets = det.detect(color, depth, K, T)
        assert isinstance(dets, list)
    assert det.last_note_ is not None  # the fallback
    with pytest.raises(InputError):
        det.detect(np.zeros((4, 4, 5), np.uint8), None, K, T)
    with pytest.raises(InputError):
        det.detect(noise, None, K, np.zeros((3, 3)))


def test_no_depth_falls_back_to_image_windows_on_the_table(trained):
    det, _ = trained
    fr = labelled_frame(
        [(standing("box", 0.8, 0.0, (0.16, 0.21, 0.06), "red"), "box", "red", "large")],
        K,
        T,
        seed=SEED,
    )
    dets = det.detect(fr.color, None, K, T)
    assert det.last_note_ and "no depth" in det.last_note_
    best = max(dets, key=lambda d: box_iou(np.array([d.box]), np.array([fr.objects[0].box]))[0, 0])
    assert box_iou(np.array([best.box]), np.array([fr.objects[0].box]))[0, 0] > 0.5
    assert abs(best.centre[2] - TABLE_TOP_Z) < 0.15  # on the table, roughly


def test_model_round_trip_and_bad_model_files(trained, tmp_path):
    det, path = trained
    again, twice = Detector.load(path), Detector.load(path)
    for m in ("rgbd", "rgb"):
        assert np.allclose(again.heads[m].W_, det.heads[m].W_)
        assert np.allclose(again.heads[m].A_, det.heads[m].A_)
    color, depth, _ = render(_scene_objects(), K, T, seed=SEED)
    a = [d.to_json() for d in again.detect(color, depth, K, T)]
    b = [d.to_json() for d in twice.detect(color, depth, K, T)]
    assert a == b and a
    with pytest.raises(ModelError):
        Detector.load(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(ModelError):
        Detector.load(bad)
    doc = json.loads(path.read_text())
    doc["modes"]["rgbd"]["feature_names"] = doc["modes"]["rgbd"]["feature_names"][:-1]
    bad.write_text(json.dumps(doc))
    with pytest.raises(ModelError, match="retrain"):
        Detector.load(bad)


def test_training_is_deterministic(trained):
    det, _ = trained
    rng = np.random.default_rng(SEED)
    frames = [
        labelled_frame(
            random_scene(rng, int(rng.integers(2, 5))), K, T, seed=i, episode=f"e{i // 3}"
        )
        for i in range(30)
    ]
    again = DetectorTrainer(seed=0).fit(frames)
    assert np.array_equal(again.heads["rgbd"].W_, det.heads["rgbd"].W_)


def test_shipped_model_loads_and_runs():
    det = Detector.load()
    color, depth, _ = render(_scene_objects(), K, T, seed=SEED)
    dets = det.detect(color, depth, K, T)
    assert isinstance(dets, list)
    assert FrameFeatures is not None


def test_a_real_photo_without_depth_does_not_crash():
    """skimage's coffee photo (a real cup on a saucer), colour only."""
    from pathlib import Path

    import cv2

    img = cv2.imread(str(Path(__file__).parent / "data" / "coffee_320x213.jpg"))
    assert img is not None
    rgb = cv2.cvtColor(img, cv2.COLOR_BGR2RGB)
    det = Detector.load()
    dets = det.detect(rgb, None, default_intrinsics(rgb.shape[1], rgb.shape[0]), None)
    assert det.last_note_ and "no depth" in det.last_note_
    for d in dets:
        assert 0 <= d.box[0] < d.box[2] <= rgb.shape[1] and np.isfinite(d.centre).all()


def test_large_images_are_searched_at_the_working_resolution(trained):
    det, _ = trained
    K2 = default_intrinsics(640, 480)
    fr = labelled_frame([(o, "x", None, None) for o in _scene_objects()], K2, T, seed=SEED)
    fs = det.search.run(fr.color, fr.depth_mm, K2, T)
    assert fs.scale == 2 and fs.fg.shape[1] <= 320
    gt = np.array([o.box for o in fr.objects])
    assert box_iou(fs.boxes, gt).max(0).min() > 0.7  # boxes in full-size pixels
    dets = det.detect(fr.color, fr.depth_mm, K2, T)
    assert len(dets) >= 2
    assert min(np.linalg.norm(np.subtract(d.centre, fr.objects[0].centre)) for d in dets) < 0.03


# ----------------------------------------------------------------------------- lid cues
def _lid_window(lid_value: int):
    """A red cylinder-like window: top-centre cell of value ``lid_value``, sides 120."""
    import cv2

    hsv = np.zeros((40, 40, 3), np.uint8)
    hsv[..., 0], hsv[..., 1], hsv[..., 2] = 0, 220, 120
    hsv[5:15, 15:25, 2] = lid_value  # window rows 5..35, cols 10..30
    fg = np.zeros((40, 40), bool)
    fg[5:35, 10:30] = True
    z = np.full((40, 40), 1.0, np.float32)
    height = np.where(fg, 0.1, 0.0).astype(np.float32)
    rgb = cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)
    hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)
    K40 = default_intrinsics(40, 40)
    X = FrameFeatures.build(hsv, fg, z, height, K40).features(np.array([[10, 5, 30, 35]]))[0]
    names = list(RGBD_NAMES)
    return {n: X[names.index(n)] for n in ("lid_v", "mean_v", "lid_side_v")}, hsv, fg


def test_lid_cues_tell_a_bright_closed_top_from_a_shaded_open_one():
    can, hsv, fg = _lid_window(250)
    cup, _, _ = _lid_window(100)
    assert abs(can["lid_v"] - hsv[5:15, 15:25, 2].mean() / 255) < 0.01
    assert can["lid_v"] > 0.95 and cup["lid_v"] < 0.45
    assert can["lid_side_v"] > 0.6 > 0.0 > cup["lid_side_v"]  # ratio to the side
    assert abs(can["mean_v"] - hsv[fg][:, 2].mean() / 255) < 0.01


def test_lid_cues_from_integrals_match_direct_pixel_means():
    fr = labelled_frame(random_scene(np.random.default_rng(SEED), 4), K, T, seed=SEED)
    fs = WindowSearch().run(fr.color, fr.depth_mm, K, T)
    import cv2

    ox, oy = fs.origin
    h, w = fs.fg.shape
    v = cv2.cvtColor(fr.color, cv2.COLOR_RGB2HSV)[oy : oy + h, ox : ox + w, 2] / 255.0
    names = list(RGBD_NAMES)
    crop = fs.crop_boxes(fs.boxes)
    assert len(crop) > 3
    for b, x in zip(crop, fs.X, strict=True):
        x0, y0, x1, y1 = (int(t) for t in b)
        bw, bh = x1 - x0, y1 - y0
        q = bw // 4
        cell = (slice(y0, y0 + max(bh // 3, 1)), slice(x0 + q, max(x1 - q, x0 + q + 1)))
        f = fs.fg[cell]
        if f.any():
            assert abs(x[names.index("lid_v")] - v[cell][f].mean()) < 1e-6
        f = fs.fg[y0:y1, x0:x1]
        if f.any():
            assert abs(x[names.index("mean_v")] - v[y0:y1, x0:x1][f].mean()) < 1e-6
