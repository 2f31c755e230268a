"""tgg_cli.viz.playback and utterance_graph: what the viewer is handed, without rerun."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from tgg_cli.errors import InputError
from tgg_cli.grounding.report import GroundingStep
from tgg_cli.language import parse
from tgg_cli.recording.types import Detection, FrameDetections, WorldObject
from tgg_cli.scene import camera_pose, default_intrinsics
from tgg_cli.viz import layout_grounding_graph, playback
from tgg_cli.viz.grounding_graph import (
    EVENT_COLOUR,
    FACT_COLOUR,
    REFUSED_COLOUR,
    TARGET_COLOUR,
    TRUE_COLOUR,
    utterance_graph,
)


def _det(centre, cls="box", colour="red", box=(10, 10, 20, 20), score=0.9) -> Detection:
    return Detection(
        box=box,
        cls={cls: 1.0},
        colour={colour: 1.0},
        size={"small": 1.0},
        centre=centre,
        extent=(0.06, 0.06, 0.06),
        score=score,
    )


def _step(t, facts=(), resolved_at=None, **kw) -> GroundingStep:
    return GroundingStep(
        t, "x", "declarative", "ok", facts=list(facts), resolved_at=resolved_at, **kw
    )


def _update(fact, belief):
    return {"fact": fact, "negated": False, "referent": {}, "belief": belief}


# --- beliefs ---------------------------------------------------------------------------
def test_belief_series_one_sample_per_utterance_and_the_end():
    steps = [
        _step(1.0, [_update("Mine", {"o1": 0.9, "o2": 0.2})]),
        _step(2.0),
        _step(3.0, [_update("Snack", {"o2": 0.95, "o1": 0.2})]),
    ]
    s = playback.belief_series(steps, ["o1", "o2"], t_end=5.0)
    assert s.times == [1.0, 2.0, 3.0, 5.0]
    assert s.values[("Mine", "o1")] == [0.9, 0.9, 0.9, 0.9]  # held between utterances
    assert s.values[("Snack", "o2")] == [0.5, 0.5, 0.95, 0.95]  # the prior before it is known
    assert set(s.values) == {("Mine", "o1"), ("Mine", "o2"), ("Snack", "o1"), ("Snack", "o2")}


def test_belief_series_replays_a_pending_statement_when_it_is_resolved():
    # said at 1.0 about a future event, resolved at the utterance at 4.0 (before it)
    steps = [
        _step(1.0, [_update("Snack", {"o1": 0.95})], resolved_at=4.0),
        _step(4.0, [_update("Snack", {"o1": 0.6})]),
    ]
    s = playback.belief_series(steps, ["o1"], t_end=4.0)
    assert s.times == [1.0, 4.0]  # the end coincides with the last utterance
    assert s.values[("Snack", "o1")] == [0.5, 0.6]


def test_belief_series_starts_from_the_initial_state():
    s = playback.belief_series([_step(2.0)], ["o1", "o2"], t_end=3.0, initial={"Mine": {"o1": 0.8}})
    assert s.values[("Mine", "o1")] == [0.8, 0.8]
    assert s.values[("Mine", "o2")] == [0.5, 0.5]


# --- objects, hand, workspace, depth ---------------------------------------------------
def test_object_poses_follow_the_detections_and_mark_unseen():
    world = [WorldObject("o1", "box", "red", "small", (0.8, 0.0, -0.12), (0.06, 0.06, 0.06))]
    frames = [FrameDetections(0.1 * k, [_det((0.8 + 0.01 * k, 0.0, -0.12))]) for k in range(5)]
    frames += [FrameDetections(0.5 + 0.1 * k, []) for k in range(4)]  # hidden
    p = playback.object_poses(world, frames)
    assert p.positions.shape == (9, 1, 3) and p.ids == ["o1"]
    assert p.positions[4, 0, 0] == pytest.approx(0.84)
    assert p.positions[-1, 0, 0] == pytest.approx(0.84)  # last seen pose
    assert list(p.seen[:, 0]) == [True] * 7 + [False] * 2  # after 3 misses
    assert p.at(0.25)["o1"][0] == pytest.approx(0.82)
    assert not p.held.any() and np.array_equal(p.shown, p.positions)  # no hand: not carried


def test_a_held_object_is_shown_with_the_hand():
    # on nothing at the start: in the hand; the hand moves and the object with it
    world = [WorldObject("o1", "box", "red", "small", (0.8, 0.0, 0.0), (0.06, 0.06, 0.06), on=None)]
    frames = [FrameDetections(0.1 * k, [_det((0.8, 0.02 * k, 0.0), cls="hand")]) for k in range(4)]
    p = playback.object_poses(world, frames)
    assert p.held[:, 0].all()
    np.testing.assert_allclose(p.shown[:, 0, 1], [0.0, 0.02, 0.04, 0.06])
    np.testing.assert_allclose(p.positions[:, 0, 1], 0.0)  # the grounding's pose stays


def test_hand_of_picks_the_most_confident_hand():
    dets = [
        _det((0, 0, 0), cls="hand", score=0.6),
        _det((1, 0, 0), cls="hand", score=0.9),
        _det((2, 0, 0)),
    ]
    assert playback.hand_of(dets).centre == (1, 0, 0)
    assert playback.hand_of(dets[2:]) is None


def test_workspace_crops_the_floor_and_the_robot():
    K = default_intrinsics(64, 48)
    T = camera_pose()
    world = [WorldObject("o1", "box", "red", "small", (0.8, 0.0, -0.12), (0.06, 0.06, 0.06))]
    bounds = playback.workspace_bounds(world, [])
    lo, hi = bounds
    assert lo[2] == pytest.approx(-0.15 - playback.WORKSPACE_BELOW)
    assert lo[0] == pytest.approx(0.8 - playback.WORKSPACE_MARGIN)
    # a depth image whose every pixel is 0.9 m away: some of it lies in the box
    depth = np.full((48, 64), 900, np.uint16)
    crop = playback.WorkspaceCrop(K, T, bounds, step=2)
    d, Kc = crop(depth), crop.intrinsics_
    assert d.shape == (24, 32) and (Kc.width, Kc.height) == (32, 24)
    assert Kc.fx == pytest.approx(K.fx / 2)
    kept = d > 0
    assert 0 < kept.sum() < kept.size
    # every kept pixel back-projects inside the box
    v, u = np.nonzero(kept)
    z = d[kept] / 1000.0
    cam = np.c_[(u - Kc.cx) / Kc.fx * z, (v - Kc.cy) / Kc.fy * z, z]
    w = cam @ T[:3, :3].T + T[:3, 3]
    assert np.all((w >= lo - 1e-9) & (w <= hi + 1e-9))
    assert playback.workspace_bounds([], []) is None
    with pytest.raises(InputError):
        crop(np.zeros((10, 10), np.uint16))  # not the calibrated size


def test_depth_range_ignores_missing_readings():
    d = np.zeros((10, 10), np.uint16)
    assert playback.depth_range(d) is None
    d[:5] = 730
    d[5:] = 1110
    assert playback.depth_range(d) == (700.0, 1150.0)


def test_track_frames_read_the_tracked_detections():
    frames = [
        FrameDetections(
            0.0, [_det((0, 0, 0), box=(1, 2, 3, 4)), _det((1, 0, 0), box=(5, 6, 7, 8))]
        ),
        FrameDetections(0.1, [_det((2, 0, 0), box=(9, 9, 9, 9))]),
    ]
    tf = playback.track_frames([(0.0, 1), (0.1, None), (0.2, 0)], frames)
    assert [(f.t, f.box, f.centre) for f in tf] == [(0.0, (5, 6, 7, 8), (1, 0, 0))]


# --- the grounding graph of every utterance --------------------------------------------
def _colours(g):
    lay = layout_grounding_graph(g)
    return dict(zip(lay.node_ids, lay.colours, strict=True)), lay


def test_a_statement_has_its_phrases_referents_fact_and_event():
    text = "The object that the person put down is mine."
    step = GroundingStep(
        6.4,
        text,
        "declarative",
        "ok",
        evidence={"t0": 2.9, "t1": 5.9, "source": "event"},
        referents={"y": {"o2": 1.0, "o1": 0.1}},
    )
    g = utterance_graph(step, parse(text).clauses)
    colours, lay = _colours(g)
    assert colours["c0.S:fact:Mine"] == FACT_COLOUR
    assert colours["c0.0:object:o2"] == TRUE_COLOUR
    event = [n for n in colours if n.endswith(":event:PutDown")]
    assert len(event) == 1 and colours[event[0]] == EVENT_COLOUR
    assert lay.labels[lay.node_ids.index(event[0])] == "PutDown 2.9–5.9 s"
    assert any(n.endswith(":person") for n in colours)  # "the person"
    assert lay.labels[lay.node_ids.index("c0.0")] == "NP: the object"


def test_a_command_keeps_the_dcg_graph_and_marks_its_targets():
    dcg = {
        "phrases": [
            {
                "id": 0,
                "kind": "NP",
                "words": ["my", "snack"],
                "var": "x",
                "children": [],
                "candidates": [
                    {"symbol": "object:o1", "p": 0.97},
                    {"symbol": "object:o3", "p": 0.01},
                ],
                "true": ["object:o1"],
            },
            {
                "id": 1,
                "kind": "VP",
                "words": ["pick", "up"],
                "var": None,
                "children": [0],
                "candidates": [{"symbol": "action:pick-up", "p": 0.9}],
                "true": ["action:pick-up"],
            },
        ],
        "root": 1,
    }
    step = GroundingStep(
        4.0, "Pick up my snack.", "imperative", "ok", action="pick-up", targets=["o1"], graph=dcg
    )
    colours, lay = _colours(utterance_graph(step, parse(step.utterance).clauses))
    assert colours["c0.0:object:o1"] == TARGET_COLOUR
    assert colours["c0.0:fact:Snack"] == FACT_COLOUR  # looked up in K
    assert lay.node_ids[0] == "c0.0" and lay.positions[lay.node_ids.index("c0.1")][1] == 0.0


def test_a_refused_or_unparsed_utterance_still_has_a_graph():
    step = GroundingStep(
        1.0,
        "Juggle the cup.",
        "imperative",
        "not-understood",
        message="the robot cannot juggle objects",
    )
    colours, lay = _colours(utterance_graph(step, []))
    assert lay.node_ids == ["u"] and colours["u"] == REFUSED_COLOUR
    shown = SimpleNamespace(**{**vars(step), "status": "ambiguous"})
    colours, _ = _colours(utterance_graph(shown, parse("Pick up the cup.").clauses))
    assert colours["c0.0"] == REFUSED_COLOUR
