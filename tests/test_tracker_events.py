"""Event HMMs: hand features, visibility, held objects' identity, what EM may learn."""

from __future__ import annotations

import numpy as np
import pytest

from tgg_cli.recording.types import WorldObject
from tgg_cli.tracker import SentenceTracker
from tgg_cli.tracker.predicates import EVENT_FEATURES, N_AGENT, N_PAIR, N_PATIENT, EventHMM
from tgg_cli.tracker.priors import prior_events
from tgg_cli.tracker.synthetic import constant_frames
from tgg_cli.tracker.training import EventPrior, fit_events, synthetic_examples


def _base_scores(model: EventHMM, patient, pair, agent, hidden=None, agent_hidden=None):
    """Log-ratio per base state for one (agent, patient) pair at one frame."""
    ll = model.log_emission(
        np.asarray(patient, float)[None, None, :],
        np.asarray(pair, float)[None, None, None, :],
        np.asarray(agent, float)[None, None, :],
        None if hidden is None else np.array([[hidden]]),
        None if agent_hidden is None else np.array([[agent_hidden]]),
    )
    ll = ll[0, 0, 0]  # (n_states,)
    return np.array([ll[model.loop_state[q]] for q in range(model.n_base)])


def test_feature_layout():
    assert N_PATIENT + N_PAIR + N_AGENT == len(EVENT_FEATURES)
    for m in prior_events().values():
        assert m.means_.shape[1] == len(EVENT_FEATURES)
        assert np.array_equal(m.means_[0], m.means_[-1])  # after = before = background


def test_hand_motion_tells_pickup_from_putdown():
    ev = prior_events()
    names = ev["PickUp"].state_names
    # the object hidden in a hand that rises at 0.25 m/s, 12 cm above the table
    patient = [np.nan] * N_PATIENT
    pair = [np.nan, np.nan]
    up = _base_scores(ev["PickUp"], patient, pair, [0.2, 0.25, 0.0, 0.0])
    down = _base_scores(ev["PickUp"], patient, pair, [0.2, -0.25, 0.0, 0.0])
    lift = names.index("lift")
    assert up[lift] > 1.0 and up[lift] - down[lift] > 5.0
    pd = ev["PutDown"]
    lower = pd.state_names.index("lower")
    assert _base_scores(pd, patient, pair, [0.2, -0.2, 0.0, 0.0])[lower] > 1.0
    # carrying it toward the robot, low over the table, is a move, not a slide
    carry = [0.125, 0.0, -0.18, 0.0]
    mt = ev["MoveToward"]
    sl = ev["Slide"]
    move = _base_scores(mt, patient, pair, carry)[mt.state_names.index("move")]
    push = _base_scores(sl, patient, pair, carry)[sl.state_names.index("push")]
    assert move > push + 3.0


def test_hidden_patient_is_evidence_for_holding_and_unseen_hand_against_acting():
    m = prior_events()["PickUp"]
    nan5, nan2, nan4 = [np.nan] * N_PATIENT, [np.nan] * 2, [np.nan] * N_AGENT
    held = m.state_names.index("held")
    reach = m.state_names.index("reach")
    s_hidden = _base_scores(m, nan5, nan2, [0.27, 0.0, 0.0, 0.0], hidden=True)
    s_seen = _base_scores(m, nan5, nan2, [0.27, 0.0, 0.0, 0.0], hidden=False)
    assert s_hidden[held] == pytest.approx(
        np.log(m.hidden_[held] / m.hidden_[0])
        + (s_seen[held] - np.log1p(-m.hidden_[held]) + np.log1p(-m.hidden_[0]))
    )
    assert s_hidden[held] > s_seen[held]
    # nothing observed at all: the core states cost, so an event cannot happen unseen
    blind = _base_scores(m, nan5, nan2, nan4, hidden=False, agent_hidden=True)
    assert blind[0] == 0.0 and blind[-1] == 0.0
    assert blind[reach] < -1.0 and blind[held] < -1.0


def test_event_json_roundtrip_keeps_visibility():
    m = prior_events()["Slide"]
    back = EventHMM.from_json("Slide", m.to_json())
    assert np.allclose(back.hidden_, m.hidden_) and np.allclose(back.agent_hidden_, m.agent_hidden_)
    old = m.to_json()
    old.pop("hidden")
    old.pop("agent_hidden")
    legacy = EventHMM.from_json("Slide", old)  # files without them: no effect
    assert np.allclose(legacy.hidden_, legacy.hidden_[0])


def test_held_object_unseen_at_frame_0_keeps_its_identity():
    frames, world = constant_frames(3, 2, seed=1)
    st = SentenceTracker()
    lat = st.lattice(frames)
    held = WorldObject("oh", "cup", "red", "small", (0.7, 0.0, 0.1), (0.06, 0.06, 0.08), on=None)
    ident = st._identity(lat, "y", [], [*world, held])
    D = lat.n_detections
    assert ident[D, -1] == st.identity_unseen_held
    assert (ident[D, :-1] == st.identity_unseen).all()
    assert st.identity_unseen_held > st.identity_unseen


def test_em_keeps_background_and_spreads():
    examples = synthetic_examples(10, seed=3)
    st, hist = fit_events(SentenceTracker(), examples, n_iter=3)
    assert all(b >= a - 1e-6 for a, b in zip(hist, hist[1:], strict=False))
    prior = prior_events()
    for name, m in st.events.items():
        p = prior[name]
        assert m.self_loop_[0] == pytest.approx(p.self_loop_[0])  # background loop
        assert np.allclose(m.stds_, p.stds_)  # spreads fixed
        assert np.allclose(m.hidden_, p.hidden_)
        assert np.allclose(m.means_[0], p.means_[0])
    moved = any(
        not np.allclose(st.events[n].means_, prior[n].means_)
        or not np.allclose(st.events[n].self_loop_, prior[n].self_loop_)
        for n in st.events
    )
    assert moved
    assert EventPrior(prior["PickUp"]).mask[0].sum() == 0


def test_dropping_a_detection_that_goes_on_costs_more_than_losing_one():
    # detection 0 stays put every frame; detection 1 is there in frame 0 only
    from tgg_cli.recording.types import Detection, FrameDetections

    def det(x, y):
        return Detection(
            (0, 0, 1, 1),
            {"cup": 1.0},
            {"red": 1.0},
            {"small": 1.0},
            (x, y, -0.1),
            (0.06, 0.06, 0.08),
            0.99,
        )

    frames = [
        FrameDetections(0.0, [det(0.7, 0.0), det(0.9, 0.3)]),
        FrameDetections(1 / 15, [det(0.7, 0.0)]),
    ]
    st = SentenceTracker(coasting=0)
    lat = st.lattice(frames)
    A = st._transitions(lat, st.max_speed)(1, 2)[0]  # (D+1, D+1), D = 2 slots
    D = lat.n_detections
    assert A[0, D] == pytest.approx(np.log(st.p_leave))
    assert A[1, D] == pytest.approx(np.log(st.p_miss))
    assert A[0, D] < A[1, D]


def test_event_under_way_when_the_window_opens():
    # put-down clips start with the object already held: "the box I will put
    # down", said a moment later, still refers to it
    from tgg_cli.tracker.synthetic import caption_form, generate_clip

    st = SentenceTracker.load()
    hits = 0
    for seed in range(1, 5):
        clip = generate_clip("PutDown", seed=seed)
        tgt = next(o for o in clip.world if o.id == clip.script[0][1])
        res = st.ground(clip.frames, caption_form("PutDown", tgt), clip.world, window=(0.4, 2.2))
        d = res.distributions["y"]
        hits += max(d, key=d.get) == tgt.id
        assert res.event_span is not None and 0.4 - 1e-6 <= res.event_span[0] <= 2.2 + 1e-6
        held = res.event_states["PutDown(x,y)"]
        assert held[0] in (0, 1)  # before, or the first core state (held)
    assert hits >= 3
