"""The sentence tracker on chained clips: an object carried in the hand keeps its identity."""

import numpy as np
import pytest

from tgg_cli.language.forms import Predicate
from tgg_cli.tracker import SentenceTracker
from tgg_cli.tracker.lattice import DetectionLattice
from tgg_cli.tracker.synthetic import generate_episode


def _form(event: str) -> list[Predicate]:
    return [
        Predicate("Human", ("x",)),
        Predicate(event, ("x", "y"), "past"),
        Predicate("Object", ("y",)),
    ]


def _hits(st: SentenceTracker, seeds: range) -> int:
    hits = 0
    for seed in seeds:
        # picked up, then put down: hidden whenever the hand is near it (as the real
        # detector merges hand and held object into one "hand" detection)
        clip = generate_episode(
            ["PickUp", "PutDown"], seed=seed, targets=[1, 1], occluded_miss_rate=1.0
        )
        for event in ("PickUp", "PutDown"):
            d = st.ground(clip.frames, _form(event), clip.world).distributions["y"]
            print("seed", seed, event, clip.script[0][1], max(d, key=d.get))
            hits += max(d, key=d.get) == clip.script[0][1]
    return hits


def test_held_slots_keep_the_carried_objects_identity():
    seeds = range(8)
    with_held = _hits(SentenceTracker.load(), seeds)
    st = SentenceTracker.load()
    st.held_slots = 0
    without = _hits(st, seeds)
    assert with_held >= 11  # of 16
    assert with_held > without


def test_held_slots_follow_the_hand():
    clip = generate_episode(["PickUp"], seed=3, occluded_miss_rate=1.0)
    lat = DetectionLattice.from_frames(clip.frames, held=1)
    base = DetectionLattice.from_frames(clip.frames)
    assert lat.n_detections == base.n_detections + 1
    h = lat.held[:, -1]
    hand = (base.valid & ~base.virtual & (base.cls[..., 4] > 0.5)).any(axis=1)
    assert np.array_equal(h, hand)  # one per frame with a hand detection
    assert lat.virtual[h, -1].all()  # not a detection of the frame
    t = np.flatnonzero(h)[0]
    j = int(np.argmax(np.where(base.valid[t] & ~base.virtual[t], base.cls[t, :, 4], -1)))
    assert lat.centre[t, -1] == pytest.approx(base.centre[t, j])


def test_an_object_does_not_appear_in_the_hand_from_nowhere():
    clip = generate_episode(["PickUp"], seed=3, occluded_miss_rate=1.0)
    st = SentenceTracker.load()
    prob = st.build(st.lattice(clip.frames), _form("PickUp"), clip.world)
    k = prob.tracked.index("y")
    lv = prob.var_lat["y"]
    A = prob.components[k].log_trans(0, lv.n_frames)
    D = lv.n_detections
    held = lv.held
    assert held.any()
    assert np.all(np.isneginf(A[:, D, :D][held]))  # unseen -> held: never
    res = st.ground(clip.frames, _form("PickUp"), clip.world)
    assert len(res.in_hand["y"]) == len(res.tracks["y"])
    assert all(res.tracks["y"][t] is None for t, h in enumerate(res.in_hand["y"]) if h)


def test_a_past_event_is_over_before_the_window_ends():
    # the window ends while the object is being put down (PutDown runs 3.0-6.0 s)
    clip = generate_episode(["PickUp", "PutDown"], seed=2, targets=[1, 1], occluded_miss_rate=1.0)
    st = SentenceTracker.load()
    m = st.events["PutDown"].min_duration
    after = st.events["PutDown"].n_base - 1
    past = [
        Predicate("Human", ("x",)),
        Predicate("PutDown", ("x", "y"), "past"),
        Predicate("Object", ("y",)),
    ]
    untensed = [
        Predicate("Human", ("x",)),
        Predicate("PutDown", ("x", "y")),
        Predicate("Object", ("y",)),
    ]
    q = st.ground(clip.frames, past, clip.world, window=(0.0, 4.5)).event_states["PutDown(x,y)"]
    assert q[-m:] == [after] * m  # "put down": over by now
    q = st.ground(clip.frames, untensed, clip.world, window=(0.0, 4.5)).event_states["PutDown(x,y)"]
    assert q[-m:] != [after] * m  # not required without the past
