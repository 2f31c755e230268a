"""Which objects did an event: motions from followed detections, one hand at a time."""

from __future__ import annotations

from tgg_cli.grounding.events import Explained, motions, one_hand
from tgg_cli.recording.types import Detection, FrameDetections, WorldObject

FPS = 15.0


def motion_intervals(world, frames, t0, t1):
    """Each object's motions as (start, end) [s]."""
    return {o: [(m.start, m.end) for m in ms] for o, ms in motions(world, frames, t0, t1).items()}


def _det(c, cls="cup"):
    p = dict.fromkeys(("fruit", "cup", "box", "can", "hand"), 0.0)
    p[cls] = 1.0
    return Detection((0, 0, 1, 1), p, {"red": 1.0}, {"small": 1.0}, c, (0.06,) * 3, 0.9)


def _world():
    return [
        WorldObject("o1", "cup", "red", "small", (0.7, 0.0, -0.1), (0.06,) * 3),
        WorldObject("o2", "box", "red", "large", (0.8, 0.3, -0.1), (0.1,) * 3),
    ]


def _frames(o1_at, n=90, hidden=(), hand=None):
    """o1 where ``o1_at(k)`` says (None: not detected), o2 always at rest, a hand where
    ``hand(k)`` says (None: no hand)."""
    out = []
    for k in range(n):
        dets = [_det((0.8, 0.3, -0.1), "box")]
        c = o1_at(k)
        if c is not None and k not in hidden:
            dets.append(_det(c))
        h = hand(k) if hand else None
        if h is not None:
            dets.append(_det(h, "hand"))
        out.append(FrameDetections(k / FPS, dets))
    return out


def _hand_over_o1(first, last):
    """A hand at o1 from frame ``first`` to ``last``: 10 cm above it when taking it and
    putting it down, lifted 20 cm more in between (carrying it)."""

    def at(k):
        if not first <= k <= last:
            return None
        lift = min(k - first, last - k, 10) / 10 * 0.2
        return (0.7, 0.0, lift)

    return at


def test_objects_at_rest_did_nothing():
    frames = _frames(lambda k: (0.7, 0.0, -0.1))
    assert motion_intervals(_world(), frames, 0.0, frames[-1].t) == {"o1": [], "o2": []}


def test_a_slide_is_one_motion():
    # frames 30-50: o1 slides 20 cm along y
    def at(k):
        return (0.7, 0.01 * min(max(k - 30, 0), 20), -0.1)

    m = motion_intervals(_world(), _frames(at), 0.0, 89 / FPS)
    assert m["o2"] == [] and len(m["o1"]) == 1
    a, b = m["o1"][0]
    assert 1.8 <= a <= 2.3 and 3.0 <= b <= 3.6


def test_taken_carried_and_put_back_is_two_motions():
    # o1 disappears into the hand for frames 25-60 and comes back 1 cm away
    def at(k):
        return (0.7, 0.0 if k < 25 else 0.01, -0.1)

    frames = _frames(at, hidden=range(25, 61), hand=_hand_over_o1(22, 64))
    m = motion_intervals(_world(), frames, 0.0, 89 / FPS)
    assert len(m["o1"]) == 2 and m["o1"][0][1] == m["o1"][1][0]


def test_out_of_sight_with_no_hand_at_it_is_occluded_not_moved():
    # the same frames, but the hand is 30 cm away (passing between o1 and the camera)
    def at(k):
        return (0.7, 0.0 if k < 25 else 0.01, -0.1)

    far = lambda k: (0.7, 0.3, 0.0) if 22 <= k <= 64 else None  # noqa: E731
    m = motion_intervals(_world(), _frames(at, hidden=range(25, 61), hand=far), 0.0, 89 / FPS)
    assert m["o1"] == []


def test_an_object_in_the_hand_comes_back_under_the_hand_not_at_a_stray_detection():
    from tgg_cli.grounding.follower import ObjectFollower

    # o1 is taken at frame 10; the hand carries it 30 cm along y and puts it down at
    # frame 40; meanwhile (frames 20-30) a stray cup-like detection appears 25 cm away
    def hand(k):
        return None if not 8 <= k <= 46 else (0.7, min(0.3, 0.01 * max(0, k - 10)), 0.0)

    frames = []
    for k in range(50):
        dets = [_det((0.8, 0.3, -0.1), "box")]
        if k < 10:
            dets.append(_det((0.7, 0.0, -0.1)))
        elif k >= 45:
            dets.append(_det((0.7, 0.3, -0.1)))
        if 20 <= k <= 30:
            dets.append(_det((0.95, 0.0, -0.1)))
        if hand(k) is not None:
            dets.append(_det(hand(k), "hand"))
        frames.append(FrameDetections(k / FPS, dets))
    f = ObjectFollower(_world()).advance(frames, frames[30].t)
    assert f.held_[0] and f.missed_[0] > 10  # not the stray detection
    f.advance(frames, frames[-1].t)
    assert not f.held_[0] and abs(f.pos_[0][1] - 0.3) < 0.01


def test_held_from_the_start_then_put_down_is_one_motion():
    world = [
        WorldObject("o1", "cup", "red", "small", (0.7, 0.0, 0.1), (0.06,) * 3, on=None),
        _world()[1],
    ]

    def at(k):
        return (0.7, 0.1, -0.1)

    m = motion_intervals(
        world,
        _frames(at, hidden=range(0, 30), hand=lambda k: (0.7, 0.1, 0.0) if k <= 32 else None),
        0.0,
        89 / FPS,
    )
    assert len(m["o1"]) == 1 and m["o1"][0][0] < 0.2


def test_a_brief_miss_is_not_a_motion():
    frames = _frames(lambda k: (0.7, 0.0, -0.1), hidden={40})
    assert motion_intervals(_world(), frames, 0.0, frames[-1].t)["o1"] == []


def test_one_hand_drops_the_borrowed_motion():
    actor = Explained("o1", (1.0, 3.0), {"Slide": 90.0, "PickUp": 10.0})
    nudged = Explained("o2", (1.2, 2.8), {"Slide": 60.0, "PickUp": 5.0})
    later = Explained("o3", (5.0, 7.0), {"Slide": 60.0, "PickUp": 5.0})
    kept = one_hand([actor, nudged, later], [actor, nudged, later], "Slide")
    assert [c.object for c in kept] == ["o1", "o3"]
    close = Explained("o2", (1.2, 2.8), {"Slide": 85.0, "PickUp": 5.0})
    assert len(one_hand([actor, close], [actor, close], "Slide")) == 2  # a question


def test_an_action_counts_within_the_margin_of_the_best():
    e = Explained("o1", (1.0, 3.0), {"PickUp": 100.0, "PutDown": 95.0, "Slide": 20.0})
    assert e.did("PickUp", 30.0, 12.0) and e.did("PutDown", 30.0, 12.0)
    assert not e.did("Slide", 30.0, 12.0)


def test_a_hand_holding_one_object_does_not_take_another():
    # the hand takes o1 at frame 10 and carries it over o2, which is hidden behind the
    # carried cup (frames 30-45): o2 is occluded, not taken, and did not move
    def hand(k):
        return (
            None
            if k < 8
            else (
                0.7 + 0.1 * min(1.0, max(0, k - 10) / 20),
                0.3 * min(1.0, max(0, k - 10) / 20),
                0.05,
            )
        )

    frames = []
    for k in range(60):
        dets = [] if 30 <= k <= 45 else [_det((0.8, 0.3, -0.1), "box")]
        if k < 10:
            dets.append(_det((0.7, 0.0, -0.1)))
        if hand(k) is not None:
            dets.append(_det(hand(k), "hand"))
        frames.append(FrameDetections(k / FPS, dets))
    m = motion_intervals(_world(), frames, 0.0, frames[-1].t)
    assert m["o2"] == [] and len(m["o1"]) == 1


def test_a_hand_passing_by_does_not_take_what_it_hides():
    # the hand sweeps over o2 at 1.5 m/s (10 cm a frame) and hides it for two frames
    # on the way to o1; o2 did not move
    def hand(k):
        return (0.8, 0.3 - 0.1 * (k - 20), 0.05) if 18 <= k <= 23 else None

    frames = []
    for k in range(40):
        dets = [] if 20 <= k <= 23 else [_det((0.8, 0.3, -0.1), "box")]
        dets.append(_det((0.7, 0.0, -0.1)))
        if hand(k) is not None:
            dets.append(_det(hand(k), "hand"))
        frames.append(FrameDetections(k / FPS, dets))
    from tgg_cli.grounding.follower import ObjectFollower

    f = ObjectFollower(_world()).advance(frames, frames[22].t)
    assert not f.held_[1]
