"""Descriptions of the present ("the fruit on the table") are grounded where the
objects are now: the sentence tracker over the window only, symbols tied to tracks by
following each object through the frames before it (ObjectFollower)."""

from __future__ import annotations

import pytest

from tgg_cli.grounding import ObjectFollower, TemporalGrounder, object_states
from tgg_cli.recording.types import Detection, FrameDetections, Utterance, WorldObject

CLASSES = ("fruit", "cup", "box", "can", "hand")


def det(c, cls, colour="green", size="small", ext=(0.06, 0.06, 0.05)):
    p = {k: (0.96 if k == cls else 0.01) for k in CLASSES}
    col = {k: (0.96 if k == colour else 0.02) for k in ("red", "green", "yellow")}
    sz = {k: (0.95 if k == size else 0.05) for k in ("small", "large")}
    return Detection((0, 0, 10, 10), p, col, sz, tuple(c), ext, 0.95)


def carried_fruit_frames(n=75, lift_at=30):
    """o2 (green lime) rests on the table; o3 (yellow lemon) is lifted at frame
    ``lift_at`` and carried in the hand (merged with it: no detection of its own)."""
    frames = []
    for k in range(n):
        t = k / 15
        dets = [
            det((0.90, 0.07, -0.125), "fruit", "green"),
            det((0.70, -0.30, -0.10), "cup", "yellow", "large", (0.09, 0.09, 0.1)),
        ]
        if k < lift_at - 6:
            dets.append(det((0.88, -0.09, -0.123), "fruit", "yellow"))
            dets.append(det((1.10, -0.10, 0.05), "hand", "red"))
        elif k < lift_at:  # the hand reaches it
            dets.append(det((0.88, -0.09, -0.123), "fruit", "yellow"))
            dets.append(det((0.88, -0.09, -0.03), "hand", "red"))
        else:  # carried up and held
            z = min(0.05, -0.08 + 0.01 * (k - lift_at))
            dets.append(det((0.88, -0.09, z), "hand", "red", ext=(0.1, 0.1, 0.12)))
        frames.append(FrameDetections(t, dets))
    return frames


WORLD = [
    WorldObject("o2", "fruit", "green", "small", (0.90, 0.07, -0.125), (0.05,) * 3),
    WorldObject("o3", "fruit", "yellow", "small", (0.88, -0.09, -0.123), (0.07, 0.05, 0.05)),
    WorldObject("o6", "cup", "yellow", "large", (0.70, -0.30, -0.10), (0.09, 0.09, 0.1)),
]


def test_a_carried_object_is_not_on_the_table():
    frames = carried_fruit_frames()
    g = TemporalGrounder(WORLD, frames)
    step = g.step(Utterance(frames[-1].t, "The small fruit on the table is mine."))
    assert step.status == "ok", step.to_json()
    b = g.state.belief("Mine", ["o2", "o3"])
    assert b["o2"] > 0.9 and b["o3"] < 0.6, b


def test_partial_statements_fuse_to_one_object():
    frames = carried_fruit_frames(lift_at=1000)  # nothing is lifted
    g = TemporalGrounder(WORLD, frames)
    t = frames[-1].t
    g.step(Utterance(t, "The yellow object is mine."))  # o3 or o6
    g.step(Utterance(t, "The fruit on the table is mine."))  # o2 or o3
    step = g.step(Utterance(t + 0.1, "Point at my fruit."))
    assert step.status == "ok" and step.targets == ["o3"], step.to_json()


def test_follower_is_incremental():
    frames = carried_fruit_frames()
    f = ObjectFollower(WORLD)
    for k in (10, 31, 50, 75):
        f.advance(frames[:k], frames[k - 1].t)
    now, missed = object_states(WORLD, frames, frames[-1].t)
    assert f.objects() == now and f.missed() == missed
    assert missed["o3"] >= 40 and missed["o2"] == 0


def test_ground_present_needs_frames():
    from tgg_cli.errors import GroundingError
    from tgg_cli.language.forms import Predicate
    from tgg_cli.tracker.model import SentenceTracker

    with pytest.raises(GroundingError):
        SentenceTracker.load().ground_present([], [Predicate("Fruit", ("x",))], WORLD)


def _two_boxes(names):
    world = [
        WorldObject(
            "o7", "box", "red", "large", (0.86, -0.06, -0.12), (0.16, 0.21, 0.06), name=names[0]
        ),
        WorldObject(
            "o8", "box", "yellow", "small", (0.87, 0.26, -0.13), (0.09, 0.11, 0.035), name=names[1]
        ),
    ]
    frames = [
        FrameDetections(
            k / 15,
            [
                det((0.86, -0.06, -0.12), "box", "red", "large", (0.16, 0.21, 0.06)),
                det((0.87, 0.26, -0.13), "box", "yellow", "small", (0.09, 0.11, 0.035)),
            ],
        )
        for k in range(30)
    ]
    return world, frames


@pytest.mark.parametrize(
    "names,text,expect",
    [
        (("cracker box", "gelatin box"), "The cracker box is my snack.", {"o7"}),
        (("cracker box", "gelatin box"), "The gelatin box on the table is my snack.", {"o8"}),
        # a word no object is called and the grammar does not know narrows the reference
        # in a way the robot cannot follow: not understood, nothing asserted
        ((None, None), "The cracker box is my snack.", None),
        (("cracker box", "gelatin box"), "The shiny box is my snack.", None),
    ],
)
def test_object_names_narrow_a_reference(names, text, expect):
    world, frames = _two_boxes(names)
    g = TemporalGrounder(world, frames)
    step = g.step(Utterance(frames[-1].t, text))
    if expect is None:
        word = "cracker" if "cracker" in text else "shiny"
        assert step.status == "not-understood" and repr(word) in step.message
        assert not step.facts and not g.state.known("Snack")
        return
    b = g.state.belief("Snack", ["o7", "o8"])
    assert {o for o, p in b.items() if p > 0.8} == expect, b


def test_world_object_name_round_trips():
    o = WorldObject(
        "o1", "can", "red", "small", (0.7, 0.0, -0.1), (0.066, 0.066, 0.1), name="soup can"
    )
    assert WorldObject.from_json(o.to_json()) == o
    bare = WorldObject("o2", "cup", None, None, (0.7, 0.1, -0.1), (0.06,) * 3)
    assert "name" not in bare.to_json() and WorldObject.from_json(bare.to_json()) == bare


def test_a_noun_of_a_kind_narrows_by_name_but_a_synonym_of_the_class_does_not():
    # fruit nouns name kinds (a lemon is not a lime); cup nouns are synonyms (a mug is a
    # cup, whatever the world model calls each one)
    world = [
        WorldObject("o1", "cup", "red", "large", (0.70, 0.2, -0.10), (0.09, 0.09, 0.1), name="mug"),
        WorldObject(
            "o2", "cup", "green", "small", (0.70, -0.2, -0.11), (0.064, 0.064, 0.07), name="cup"
        ),
        WorldObject(
            "o3", "fruit", "yellow", "small", (0.85, 0.2, -0.11), (0.06,) * 3, name="lemon"
        ),
        WorldObject(
            "o4", "fruit", "yellow", "small", (0.85, -0.2, -0.11), (0.06,) * 3, name="yellow apple"
        ),
    ]
    frames = [
        FrameDetections(
            k / 15,
            [
                det((0.70, 0.2, -0.10), "cup", "red", "large", (0.09, 0.09, 0.1)),
                det((0.70, -0.2, -0.11), "cup", "green", "small", (0.064, 0.064, 0.07)),
                det((0.85, 0.2, -0.11), "fruit", "yellow", "small", (0.06,) * 3),
                det((0.85, -0.2, -0.11), "fruit", "yellow", "small", (0.06,) * 3),
            ],
        )
        for k in range(30)
    ]
    for text, expect in (
        ("The lemon is mine.", {"o3"}),
        ("The fruit is mine.", {"o3", "o4"}),
        ("The cups are mine.", {"o1", "o2"}),
        ("The mug is mine.", {"o1", "o2"}),
    ):
        g = TemporalGrounder(world, frames)
        g.step(Utterance(frames[-1].t, text))
        b = g.state.belief("Mine", ["o1", "o2", "o3", "o4"])
        assert {o for o, p in b.items() if p > 0.8} == expect, (text, b)
