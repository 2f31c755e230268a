"""Hard-EM training of the event HMMs: monotone objective, exact M-step, data."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from tgg_cli.errors import InputError
from tgg_cli.recording.types import WorldObject
from tgg_cli.tracker import SentenceTracker
from tgg_cli.tracker.corpus_data import caption_predicates, detections_from_labels, split_of
from tgg_cli.tracker.predicates import EVENT_FEATURES
from tgg_cli.tracker.priors import prior_events
from tgg_cli.tracker.training import EventPrior, GaussianPrior, fit_events, synthetic_examples


@pytest.fixture(scope="module")
def fitted():
    examples = synthetic_examples(8, seed=4)
    st, history = fit_events(SentenceTracker(), examples, n_iter=4, tol=0.0)
    return st, history


def test_objective_never_decreases(fitted):
    _, history = fitted
    print("objective", history)
    assert len(history) >= 3
    for a, b in zip(history[:-1], history[1:], strict=True):
        assert b >= a - 1e-6 * max(1.0, abs(a))
    assert history[-1] > history[0]


def test_training_moves_parameters_and_keeps_the_prior_support(fitted):
    st, _ = fitted
    prior = prior_events()
    changed = [
        n
        for n in ("PickUp", "PutDown", "Slide", "MoveToward", "MoveAwayFrom")
        if not np.allclose(st.events[n].stds_, prior[n].stds_)
        or not np.allclose(st.events[n].self_loop_, prior[n].self_loop_)
    ]
    assert len(changed) == 5
    # the background (before/after) state is never trained
    for n, m in st.events.items():
        assert np.allclose(m.means_[0], prior[n].means_[0])
        assert np.allclose(m.means_[-1], m.means_[0]) and np.allclose(m.stds_[-1], m.stds_[0])
    # Approach appears in no caption: unchanged
    assert np.allclose(st.events["Approach"].stds_, prior["Approach"].stds_)


def test_gaussian_map_is_the_maximum():
    rng = np.random.default_rng(0)
    g = GaussianPrior(
        np.array([0.0, 1.0]), np.array([0.04, 0.09]), mean_radius=10.0, std_range=(0.01, 100.0)
    )
    X = rng.normal([0.3, 0.5], [0.1, 0.4], size=(40, 2))
    X[::7, 1] = np.nan

    def objective(mu, var):
        ok = ~np.isnan(X)
        ll = np.where(ok, -0.5 * (X - mu) ** 2 / var - 0.5 * np.log(var), 0.0).sum()
        return ll + g.log_prob(mu, var)

    mu, var = g.map(X)
    best = objective(mu, var)
    for _ in range(50):
        assert objective(mu + rng.normal(0, 0.02, 2), var * np.exp(rng.normal(0, 0.1, 2))) <= best


def test_event_prior_mask_is_the_informative_features():
    m = prior_events()["PickUp"]
    p = EventPrior(m)
    assert not p.mask[0].any() and not p.mask[-1].any()
    lift = {EVENT_FEATURES[i] for i in np.flatnonzero(p.mask[2])}
    assert lift == {"height", "vz", "distance", "hand_vz", "hand_lateral"}


def test_no_examples_is_an_input_error():
    with pytest.raises(InputError):
        fit_events(SentenceTracker(), [])


def test_detections_from_labels():
    T = 5
    labels = SimpleNamespace(
        t=np.arange(T) / 15.0,
        object_ids=["o1", "o2"],
        positions={
            "o1": np.tile([0.7, 0.1, -0.1], (T, 1)),
            "o2": np.tile([0.8, -0.2, -0.1], (T, 1)),
        },
        extents={"o1": np.array([0.06, 0.06, 0.08]), "o2": np.array([0.08, 0.08, 0.1])},
        hand=np.vstack([np.full((2, 3), np.nan), np.tile([1.0, 0.0, 0.1], (3, 1))]),
        visible_fraction={"o1": np.ones(T), "o2": np.array([1, 1, 0.1, 1, 1.0])},
    )
    world = [
        WorldObject("o1", "cup", "red", "small", (0.7, 0.1, -0.1), (0.06, 0.06, 0.08)),
        WorldObject("o2", "box", "green", "large", (0.8, -0.2, -0.1), (0.08, 0.08, 0.1)),
    ]
    frames = detections_from_labels(labels, world, seed=1, miss_rate=0.0)
    assert [len(f.detections) for f in frames] == [2, 2, 2, 3, 3]
    cups = [d for f in frames for d in f.detections if abs(d.centre[1] - 0.1) < 0.05]
    assert all(d.cls["cup"] == max(d.cls.values()) for d in cups)


def test_caption_form_and_split():
    form = caption_predicates(
        "the person picked up the red cup", {"action": "pick-up", "class": "cup", "colour": "red"}
    )
    names = {p.name for p in form}
    assert {"Human", "PickUp", "Cup", "Red"} <= names
    fallback = caption_predicates(
        "", {"action": "slide", "class": "box", "colour": "green", "size": "large"}
    )
    assert {p.name for p in fallback} == {"Human", "Slide", "Box", "Green", "Large"}
    ids = [f"c{i:03d}" for i in range(1, 97)]
    n_test = sum(split_of(i) == "test" for i in ids)
    assert 5 <= n_test <= 40
