"""Sentence tracker: grounding synthetic clips, windows, static forms, io."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tgg_cli.errors import InputError, ModelError
from tgg_cli.language.forms import Predicate
from tgg_cli.recording.types import Detection, FrameDetections
from tgg_cli.tracker import DetectionLattice, SentenceTracker, TrackerResult
from tgg_cli.tracker.synthetic import caption_form, generate_clip, generate_episode


@pytest.fixture(scope="module")
def tracker():
    return SentenceTracker.load()


def _target(clip, i=0):
    return next(o for o in clip.world if o.id == clip.script[i][1])


def _best(dist):
    return max(dist, key=dist.get)


@pytest.mark.parametrize("action", ["PickUp", "PutDown", "Slide", "MoveToward", "MoveAwayFrom"])
def test_caption_grounds_the_right_object(tracker, action):
    hits = 0
    for seed in range(4):
        clip = generate_clip(action, seed=500 + seed)
        res = tracker.ground(clip.frames, caption_form(action, _target(clip)), clip.world)
        print("seed", 500 + seed, res.distributions["y"])
        hits += _best(res.distributions["y"]) == clip.script[0][1]
        assert res.distributions["x"] == {"human": 1.0}
        assert sum(res.distributions["y"].values()) == pytest.approx(1.0)
        assert len(res.tracks["y"]) == len(clip.frames)
        assert res.event_span is not None and 0.0 <= res.event_span[0] <= res.event_span[1] <= 3.0
    assert hits >= 3


def test_tracks_follow_the_target(tracker):
    clip = generate_clip("PickUp", seed=11)
    res = tracker.ground(clip.frames, caption_form("PickUp", _target(clip)), clip.world)
    truth = clip.positions[clip.script[0][1]]
    errs = [
        np.linalg.norm(np.array(clip.frames[t].detections[d].centre) - truth[t])
        for t, d in enumerate(res.tracks["y"])
        if d is not None
    ]
    held = [t for t, h in enumerate(res.in_hand["y"]) if h]
    # on the target's detections, or inside the hand while the hand is at the target
    assert len(errs) + len(held) > 0.7 * len(clip.frames)
    assert len(errs) >= 5 and np.median(errs) < 0.03
    assert all(np.linalg.norm(clip.hand[t] - truth[t]) < 0.15 for t in held)
    assert all(res.event_states["PickUp(x,y)"][t] >= 2 for t in held)  # lifted, held
    # the hand track follows hand detections
    hand = [
        clip.frames[t].detections[d].cls["hand"]
        for t, d in enumerate(res.tracks["x"])
        if d is not None
    ]
    assert np.mean(hand) > 0.5


def test_action_scores_prefer_the_true_action(tracker):
    right = 0
    cases = [
        ("PickUp", 21),
        ("PutDown", 22),
        ("Slide", 23),
        ("MoveToward", 24),
        ("MoveAwayFrom", 25),
    ]
    for action, seed in cases:
        clip = generate_clip(action, seed=seed)
        sc = tracker.action_scores(clip.frames, clip.world)
        assert set(sc) == {"PickUp", "PutDown", "Slide", "MoveToward", "MoveAwayFrom"}
        best = max(sc, key=lambda e: max(sc[e].values()))
        print(action, {e: round(max(v.values()), 1) for e, v in sc.items()})
        right += best == action
    assert right >= 4


def test_window_selects_the_event_in_it(tracker):
    # two slides of two different objects: the window picks which one is meant
    ep = generate_episode(["Slide", "Slide"], seed=5, targets=[0, 3])
    form = [
        Predicate("Human", ("x",)),
        Predicate("Slide", ("x", "y"), "past"),
        Predicate("Object", ("y",)),
    ]
    first = tracker.ground(ep.frames, form, ep.world, window=(0.0, 3.0))
    second = tracker.ground(ep.frames, form, ep.world, window=(3.0, 6.0))
    assert _best(first.distributions["y"]) == ep.world[0].id
    assert _best(second.distributions["y"]) == ep.world[3].id
    assert second.event_span[0] >= 3.0 - 1e-9
    assert len(second.tracks["y"]) == len(second.times)
    assert second.times[0] >= 3.0 - 1e-9


def test_static_description_and_fixed_symbols(tracker):
    clip = generate_clip("Approach", seed=8)
    target = clip.world[2]
    form = caption_form("PickUp", target)[2:]  # just the noun phrase
    form += [Predicate("On", ("y", "z")), Predicate("Table", ("z",))]
    res = tracker.ground(clip.frames, form, clip.world)
    assert res.distributions["z"] == {"table": 1.0}
    assert res.event_span is None
    assert _best(res.distributions["y"]) == target.id


def test_relation_between_two_tracked_objects(tracker):
    clip = generate_clip("Approach", seed=9, n_objects=4)
    by_y = sorted(clip.world, key=lambda o: o.position[1])
    left, right = by_y[-1], by_y[0]  # +y is the robot's left
    form = [
        Predicate("Object", ("y",)),
        Predicate("LeftOf", ("y", "z")),
        Predicate("Object", ("z",)),
    ]
    tr = SentenceTracker(static_weight=50.0)
    res = tr.ground(clip.frames, form, clip.world)
    assert res.distributions["y"][left.id] > res.distributions["y"][right.id]
    assert res.distributions["z"][right.id] > res.distributions["z"][left.id]


def test_now_window_reads_the_last_frame(tracker):
    clip = generate_clip("PickUp", seed=3)
    tgt = _target(clip)
    form = [Predicate("Object", ("y",)), Predicate("On", ("y", "z")), Predicate("Table", ("z",))]
    t_end = clip.frames[-1].t
    res = tracker.ground(clip.frames, form, clip.world, window=(t_end, t_end))
    assert len(res.tracks["y"]) == 1
    # the lifted object is not on the table at the end
    assert _best(res.distributions["y"]) != tgt.id


def test_lattice_pads_varying_counts():
    def det(x):
        return Detection(
            (0, 0, 1, 1),
            {"fruit": 0.9, "cup": 0.1 / 4, "box": 0.1 / 4, "can": 0.1 / 4, "hand": 0.1 / 4},
            {"red": 1.0, "green": 0.0, "yellow": 0.0},
            {"small": 1.0, "large": 0.0},
            (x, 0.0, -0.12),
            (0.06, 0.06, 0.06),
            0.9,
        )

    frames = [
        FrameDetections(0.0, [det(0.7)]),
        FrameDetections(0.1, []),
        FrameDetections(0.2, [det(0.8), det(0.7), det(0.9)]),
    ]
    lat = DetectionLattice.from_frames(frames, coasting=0)
    assert lat.n_detections == 3 and lat.n_states == 4
    assert lat.valid.tolist() == [[True, False, False], [False, False, False], [True, True, True]]
    assert lat.centre[2, 1, 0] == pytest.approx(0.7)
    # coasting: the detection missed in frame 1 continues there as a virtual slot
    lat = DetectionLattice.from_frames(frames, coasting=2)
    assert lat.n_detections == 5
    assert lat.virtual[1].tolist() == [False, False, False, True, False]
    assert lat.centre[1, 3, 0] == pytest.approx(0.7)
    assert lat.score[1, 3] < lat.score[0, 0]
    assert not lat.virtual[2].any()  # frame 2 has its continuation
    st = SentenceTracker()
    res = st.ground(frames, [Predicate("Fruit", ("y",))], [])
    assert res.tracks["y"][1] is None  # nothing detected in frame 1
    assert res.tracks["y"][2] == 1  # the coherent continuation
    with pytest.raises(InputError):
        DetectionLattice.from_frames([])
    with pytest.raises(InputError):
        DetectionLattice.from_frames(list(reversed(frames)))


def test_fact_predicates_are_ignored(tracker):
    clip = generate_clip("Slide", seed=2)
    form = caption_form("Slide", _target(clip))
    a = tracker.ground(clip.frames, form, clip.world)
    b = tracker.ground(clip.frames, form + [Predicate("Mine", ("y",))], clip.world)
    assert a.distributions == b.distributions
    assert isinstance(a, TrackerResult) and json.dumps(a.to_json())


def test_save_load_roundtrip(tmp_path, tracker):
    p = tracker.save(tmp_path / "t.json")
    back = SentenceTracker.load(p)
    assert back.to_json() == tracker.to_json()
    (tmp_path / "bad.json").write_text("{}")
    with pytest.raises(ModelError):
        SentenceTracker.load(tmp_path / "bad.json")
    with pytest.raises(ModelError):
        SentenceTracker.load(tmp_path / "missing.json")


def test_bad_window_is_an_input_error(tracker):
    clip = generate_clip("Slide", seed=2)
    with pytest.raises(InputError):
        tracker.ground(
            clip.frames, caption_form("Slide", _target(clip)), clip.world, window=(2.0, 1.0)
        )


def test_short_windows_still_answer(tracker):
    clip = generate_clip("PickUp", seed=3)
    form = caption_form("PickUp", _target(clip))
    t_end = clip.frames[-1].t
    now = tracker.ground(clip.frames, form, clip.world, window=(t_end, t_end))
    assert np.isfinite(now.log_score)
    assert sum(now.distributions["y"].values()) == pytest.approx(1.0)
    tiny = tracker.ground(clip.frames[:2], form, clip.world)  # too short for an event
    assert tiny.event_span is None and np.isfinite(tiny.log_score)


def test_identity_ties_by_appearance_as_well_as_pose():
    """A lime lying on a box is 6 cm from the box's pose: by position alone the box's
    symbol could take the lime's track for half a nat; the world model's class and
    colour of each object make that tie cost several nats."""
    from tgg_cli.recording.types import WorldObject

    def det(cls, colour, z):
        return Detection(
            (0, 0, 1, 1),
            {c: (0.96 if c == cls else 0.01) for c in ("fruit", "cup", "box", "can", "hand")},
            {c: (0.98 if c == colour else 0.01) for c in ("red", "green", "yellow")},
            {"small": 0.5, "large": 0.5},
            (0.78, 0.28, z),
            (0.06, 0.06, 0.06),
            0.95,
        )

    frames = [FrameDetections(0.0, [det("box", "red", -0.12), det("fruit", "green", -0.06)])]
    world = [
        WorldObject("o2", "fruit", "green", "small", (0.78, 0.28, -0.06), (0.05,) * 3, "o7"),
        WorldObject("o7", "box", "red", "large", (0.78, 0.28, -0.12), (0.2, 0.1, 0.1)),
    ]
    lat = DetectionLattice.from_frames(frames, coasting=0)
    preds = [Predicate("Object", ("y",))]
    tie = SentenceTracker()._identity(lat, "y", preds, world)  # (D + 1, objects)
    lime, box = 1, 0
    assert tie[lime, 0] - tie[lime, 1] > 5.0  # the lime's detection is o2's, not o7's
    assert tie[box, 1] - tie[box, 0] > 5.0
    loose = SentenceTracker(identity_appearance=0.0)._identity(lat, "y", preds, world)
    assert tie[lime, 0] - tie[lime, 1] > 5 * (loose[lime, 0] - loose[lime, 1])
    # a property the world model leaves open adds nothing
    world[1] = WorldObject("o7", "box", None, "large", (0.78, 0.28, -0.12), (0.2, 0.1, 0.1))
    open_colour = SentenceTracker()._identity(lat, "y", preds, world)
    assert open_colour[box, 1] > tie[box, 1] - 1e-9


def test_a_coast_carries_on_its_own_detection_only():
    """A track on a red box stepping onto the coasting slot of the yellow box just
    lifted off it pays for the change of class/colour; the yellow box's own track and
    steps onto real detections pay nothing."""

    def det(colour, z):
        return Detection(
            (0, 0, 1, 1),
            {"fruit": 0.01, "cup": 0.01, "box": 0.96, "can": 0.01, "hand": 0.01},
            {c: (0.98 if c == colour else 0.01) for c in ("red", "green", "yellow")},
            {"small": 0.5, "large": 0.5},
            (0.74, 0.31, z),
            (0.1,) * 3,
            0.95,
        )

    frames = [
        FrameDetections(0.0, [det("red", -0.12), det("yellow", -0.03)]),
        FrameDetections(1 / 15, [det("red", -0.12)]),
    ]
    lat = DetectionLattice.from_frames(frames, coasting=2)
    coast = int(np.flatnonzero(lat.virtual[1])[0])
    red, yellow = 0, 1
    assert lat.colour[1, coast].argmax() == 2  # the yellow box, carried on
    A = SentenceTracker()._coast_appearance(lat, np.array([0]), np.array([1]))[0]
    assert A[red, coast] < -3.0
    assert A[yellow, coast] > -0.2
    assert A[red, red] == 0.0 and A[yellow, red] == 0.0
    full = SentenceTracker()._transitions(lat, 0.15)(1, 2)[0]
    plain = SentenceTracker(coast_appearance=0.0)._transitions(lat, 0.15)(1, 2)[0]
    assert full[red, coast] < plain[red, coast] - 3.0
    assert full[yellow, coast] == pytest.approx(plain[yellow, coast], abs=0.2)


def test_explain_tells_the_action_done_to_an_object(tracker):
    """The null hypothesis per object: of the five actions, the one done to the target
    explains its frames best, and better than the background (LLR > 0)."""
    events = ["PickUp", "PutDown", "Slide", "MoveToward", "MoveAwayFrom"]
    right = 0
    for k, action in enumerate(events):
        clip = generate_clip(action, seed=700 + k, miss_rate=0.0, occluded_miss_rate=0.0)
        oid = clip.script[0][1]
        llr = tracker.explain(
            clip.frames, [Predicate("Object", ("y",))], events, clip.world, allowed=[oid]
        )
        print(action, {e: round(x, 1) for e, x in llr.items()})
        assert llr[action] > 0
        right += max(llr, key=llr.get) == action
    assert right >= 4
