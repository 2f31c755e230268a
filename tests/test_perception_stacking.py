"""Stacked objects: an object standing on another is its own detection with its own 3-D box.

Synthetic frames (tgg_cli.perception.synthetic, exact 3-D truth) at 320x240, the
corpus camera's resolution, scored by the shipped model.
"""

from __future__ import annotations

import numpy as np
import pytest

from tgg_cli.perception import Detector
from tgg_cli.perception.evaluation import DetectionScore
from tgg_cli.perception.localise import visible_box
from tgg_cli.perception.stacking import FULL, Layer, StackTest
from tgg_cli.perception.synthetic import SceneObject, render, standing
from tgg_cli.perception.training import LabelledFrame, LabelledObject
from tgg_cli.perception.windows import non_max_suppression
from tgg_cli.recording.types import Detection
from tgg_cli.scene import TABLE_TOP_Z, camera_pose, default_intrinsics

K = default_intrinsics(320, 240)
T = camera_pose()
SEED = 3
LOW = (0.16, 0.21, 0.06)  # the corpus's large box
SMALL_BOX = (0.09, 0.11, 0.035)  # its small box


def _stack(top_shape: str, top_extent, top_colour: str, low_colour: str = "red"):
    low = standing("box", 0.80, 0.0, LOW, low_colour)
    up = SceneObject(
        top_shape, (0.80, 0.0, TABLE_TOP_Z + LOW[2] + top_extent[2] / 2), top_extent, top_colour
    )
    return low, up


@pytest.fixture(scope="module")
def detector():
    return Detector.load()


def _top(d: Detection, group: str = "cls") -> str:
    dist = getattr(d, group)
    return max(dist, key=dist.get)


# ------------------------------------------------------------------ the plateau test
def _height_map():
    """A 60x80 height map: a 6 cm box (rows 20..59, cols 10..69) with a 3.5 cm box on
    its top face (rows 22..39, cols 25..54), everything else table."""
    h = np.zeros((60, 80), np.float32)
    h[20:60, 10:70] = np.linspace(0.0, 0.06, 40, dtype=np.float32)[::-1, None]  # front face
    h[20:30, 10:70] = 0.06  # top face
    h[22:40, 25:55] = np.linspace(0.06, 0.095, 18, dtype=np.float32)[::-1, None]
    h[22:28, 25:55] = 0.095
    return h, h > 0.012


def test_plateau_test_finds_the_object_standing_on_a_box():
    h, fg = _height_map()
    h_p = StackTest().plateau_under(np.array([10, 20, 70, 60]), np.array([25, 22, 55, 40]), fg, h)
    assert h_p is not None and abs(h_p - 0.06) < 0.006


def test_plateau_test_refuses_a_part_of_one_object():
    h, fg = _height_map()
    st = StackTest()
    # the lower box's own top face: nothing stands above its plateau
    h1 = h.copy()
    h1[22:40, 25:55] = 0.06
    assert (
        st.plateau_under(np.array([10, 20, 70, 60]), np.array([25, 20, 55, 30]), h1 > 0.012, h1)
        is None
    )
    # the upper half of a cup (a vertical face sloping to the table): no plateau beside it
    cup = np.zeros((60, 80), np.float32)
    cup[10:60, 30:50] = np.linspace(0.0, 0.10, 50, dtype=np.float32)[::-1, None]
    assert (
        st.plateau_under(np.array([30, 10, 50, 60]), np.array([30, 10, 50, 35]), cup > 0.012, cup)
        is None
    )


def test_layers_split_the_heights_between_the_two_objects():
    h, fg = _height_map()
    layers = StackTest().layers(np.array([[10, 20, 70, 60], [25, 22, 55, 40]]), fg, h)
    low, up = layers
    assert low.hi < 0.075 and low.lo == -np.inf and low.base == 0.0
    assert up.lo > 0.06 and up.hi == np.inf and abs(up.base - 0.06) < 0.006
    # alone, a window is the full height range standing on the table
    assert StackTest().layers(np.array([[10, 20, 70, 60]]), fg, h) == [FULL]


# ------------------------------------------------------------------ NMS
def test_nms_keeps_a_nested_box_of_the_same_class_only_when_asked():
    boxes = np.array([[0, 0, 100, 100], [20, 20, 60, 60]], float)
    scores = np.array([0.9, 0.8])
    labels = np.array([2, 2])
    assert non_max_suppression(boxes, scores, labels=labels).tolist() == [0]
    asked = []

    def ok(outer, inner):
        asked.append((outer, inner))
        return True

    assert non_max_suppression(boxes, scores, labels=labels, nested_ok=ok).tolist() == [0, 1]
    assert asked == [(0, 1)]  # outer first, indices into boxes
    # overlap by IoU is still suppressed: nested_ok is only asked about containment
    twins = np.array([[0, 0, 100, 100], [2, 2, 100, 100]], float)
    assert non_max_suppression(twins, scores, labels=labels, nested_ok=ok).tolist() == [0]


# ------------------------------------------------------------------ 3-D box per layer
def test_visible_box_of_a_layer_excludes_the_object_on_top(detector):
    low, up = _stack("box", SMALL_BOX, "yellow")
    color, depth, _ = render([low, up], K, T, seed=SEED)
    fs = detector.search.run(color, depth, K, T)
    box = fs.crop_boxes(np.array([low.box(K, T)], float).round().astype(int))[0]
    both = visible_box(box, fs.fg, fs.z_m, fs.plane, fs.intrinsics, T)
    own = visible_box(
        box, fs.fg, fs.z_m, fs.plane, fs.intrinsics, T, height=fs.height, layer=Layer(hi=0.07)
    )
    table = both.table_z
    assert both.hi[2] - table > 0.085  # the top box's pixels are in it
    assert abs(own.hi[2] - table - LOW[2]) < 0.01  # ... and not in its own layer
    on = visible_box(
        box,
        fs.fg,
        fs.z_m,
        fs.plane,
        fs.intrinsics,
        T,
        height=fs.height,
        layer=Layer(lo=0.07, base=0.06),
    )
    assert abs(on.table_z - (table + 0.06)) < 1e-9  # it stands on the plateau


# ------------------------------------------------------------------ end to end
@pytest.mark.parametrize(
    "top",
    [
        ("box", SMALL_BOX, "yellow"),
        ("sphere", (0.07, 0.07, 0.07), "green"),
        ("cylinder", (0.08, 0.08, 0.10), "red"),
    ],
    ids=["yellow-box-on-box", "green-fruit-on-box", "red-cup-on-red-box"],
)
def test_detector_finds_both_stacked_objects_with_their_own_3d_boxes(detector, top):
    shape, extent, colour = top
    low, up = _stack(shape, extent, colour)
    color, depth, _ = render([low, up], K, T, seed=SEED)
    dets = detector.detect(color, depth, K, T)
    assert len(dets) == 2, [(_top(d), _top(d, "colour")) for d in dets]
    lower = min(dets, key=lambda d: d.centre[2])
    upper = max(dets, key=lambda d: d.centre[2])
    assert (_top(lower), _top(lower, "colour")) == ("box", "red")
    assert _top(upper, "colour") == colour
    assert abs(lower.centre[2] - low.centre[2]) < 0.01  # not raised by the top one
    assert abs(lower.extent[2] - LOW[2]) < 0.015
    assert abs(upper.centre[2] - up.centre[2]) < 0.015
    assert abs(upper.extent[2] - extent[2]) < 0.015
    assert np.hypot(lower.centre[0] - 0.80, lower.centre[1]) < 0.02


def test_without_the_stack_test_the_two_boxes_merge():
    det = Detector.load()
    det.stack = None  # the old behaviour
    low, up = _stack("box", SMALL_BOX, "yellow")
    color, depth, _ = render([low, up], K, T, seed=SEED)
    dets = det.detect(color, depth, K, T)
    assert len(dets) == 1 and dets[0].extent[2] > 0.085  # one box, both heights


# ------------------------------------------------------------------ the benchmark figure
def test_stack_figures_count_upper_objects_and_their_supports():
    objs = [
        LabelledObject(
            (0, 0, 40, 30), "box", "red", "large", (0.8, 0, -0.12), LOW, 1.0, "o7", "table"
        ),
        LabelledObject(
            (10, 0, 30, 15), "box", "yellow", "small", (0.8, 0, -0.07), SMALL_BOX, 1.0, "o8", "o7"
        ),
        LabelledObject(
            (60, 0, 70, 10),
            "fruit",
            "green",
            "small",
            (0.7, 0.2, -0.12),
            (0.05,) * 3,
            1.0,
            "o2",
            "table",
        ),
    ]
    frame = LabelledFrame(np.zeros((40, 80, 3), np.uint8), None, K, T, objs)

    def det(box, cls, colour, centre):
        return Detection(box, {cls: 1.0}, {colour: 1.0}, {"large": 1.0}, centre, (0.1,) * 3, 0.9)

    score = DetectionScore()
    score.add(
        frame,
        [
            det((0, 0, 40, 30), "box", "red", (0.8, 0, -0.12)),
            det((60, 0, 70, 10), "fruit", "green", (0.7, 0.2, -0.12)),
        ],
    )
    f = score.stack_figures()
    assert f["upper"]["n_objects"] == 1 and f["upper"]["recall"] == 0.0
    assert f["support"]["n_objects"] == 1 and f["support"]["recall"] == 1.0
    assert f["support"]["class_accuracy"] == 1.0 and f["both"]["recall"] == 0.0
    score.add(
        frame,
        [
            det((0, 0, 40, 30), "box", "red", (0.8, 0, -0.12)),
            det((10, 0, 30, 15), "box", "red", (0.8, 0, -0.06)),
        ],
    )
    f = score.stack_figures()
    assert f["upper"]["recall"] == 0.5 and f["upper"]["colour_accuracy"] == 0.0
    assert abs(f["upper"]["centre_error_cm"] - 1.0) < 1e-6
    assert f["both"] == {"n_stacks": 2, "recall": 0.5}
