"""Which objects did an event: motion intervals, each explained by the sentence tracker.

The null hypothesis of an event reference ("the box I slid") is that no object of
that description did that.  Every action of the person (pick up, put down, slide,
move toward or away) moves its object or takes it into the hand, so the candidates
are the objects seen to move (:func:`motions`, from following each object through
the detections with the follower's hand model).  Each candidate's motion is then
explained by the sentence tracker (:func:`classify_motion`): over the interval,
padded by ``PAD`` seconds, the event HMM of each of the person's five actions is
scored against the background (``SentenceTracker.explain``, the patient tied to that
object), and the object did the described event when that event is possible for the
motion (picking up and putting down need it in the hand), its log-likelihood ratio
is above ``safety.EVENT_THRESHOLD`` and within ``safety.RIVAL_EVENT_MARGIN`` of the
best possible action's.  Calibrated on the corpus's 96 seed clips
(benchmarks/null_hypothesis.py, docs/model.md "Event references").
"""

from __future__ import annotations

import bisect
import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np

from tgg_cli.errors import GroundingError, InputError
from tgg_cli.grounding.follower import UNSEEN_FRAMES, ObjectFollower
from tgg_cli.grounding.referents import EventTest
from tgg_cli.language.forms import Predicate
from tgg_cli.recording.types import FrameDetections, WorldObject

PERSON_EVENTS = ("PickUp", "PutDown", "Slide", "MoveToward", "MoveAwayFrom")
IN_HAND_EVENTS = ("PickUp", "PutDown")  # the object goes into or out of the hand
PAD = 0.7  # seconds around a motion interval given to the event HMMs (reach, release)


MOVE_STEP = 0.015  # a followed centre moving this much in MOVE_LAG is in motion [m]
MOVE_LAG = 0.3  # [s]
SMOOTH = 5  # frames of the running median over followed centres
MISSED_FRAMES = 2  # unseen at least this many frames in a row counts (one miss is noise)
MOVE_NET = 0.03  # net displacement over an interval that counts as moved [m]
HIDDEN_FRAMES = 4  # unseen or lifted this many frames in a row: carried [frames]
LIFTED = 0.05  # a centre this far above where the motion started is off the table [m]
MERGE_GAP = 0.5  # motion intervals closer than this are one [s]


class Motion(NamedTuple):
    """One motion of an object: when, and whether it was in the hand or off the table
    at some time in it (what picking up and putting down need)."""

    start: float
    end: float
    in_hand: bool


def motions(
    world: list[WorldObject], frames: Sequence[FrameDetections], t0: float, t1: float
) -> dict[str, list[Motion]]:
    """When each object moved, as seen by following it (:class:`ObjectFollower`).

    Every action of the person (pick up, put down, slide, move toward or away)
    moves the object or takes it out of view into the hand, so an object that
    stays where it is in the detections did none of them.  A motion is a run of
    frames in which the object's followed centre (a running median over the
    ``SMOOTH`` frames it was seen in) moved more than ``MOVE_STEP`` in the last
    ``MOVE_LAG`` seconds or it is out of sight in the hand (``MISSED_FRAMES`` in a
    row; the follower's ``held_``: an object occluded by the arm did not move by it),
    runs closer than ``MERGE_GAP`` merged; it is kept when the object ends
    ``MOVE_NET`` from where it started or was in the hand for ``HIDDEN_FRAMES`` frames
    in a row (picked up and put back where it was).  A motion in which the object is
    carried (in the hand while the holding hand is ``LIFTED`` above its lowest point,
    or the object ``LIFTED`` above where it started) and then rests again is two
    actions, taking it and putting it down: it is split in the middle of the carry.
    A slide under the hand hides the object too, but the hand stays low.

    Returns object id -> [Motion] within [t0, t1].
    """
    follower = ObjectFollower(world)
    sel = [f for f in frames if f.t <= t1]
    if not sel:
        return {o.id: [] for o in world}
    times = np.array([f.t for f in sel])
    pos = np.empty((len(sel), len(world), 3))
    missed = np.zeros((len(sel), len(world)))
    held = np.zeros((len(sel), len(world)), bool)
    hand_z = np.full((len(sel), len(world)), np.nan)
    for k, f in enumerate(sel):
        follower.advance(sel, f.t)
        pos[k], missed[k], held[k] = follower.pos_, follower.missed_, follower.held_
        hand_z[k] = np.where(follower.held_, follower.hand_[:, 2], np.nan)
    seen = missed == 0
    # out of sight in the hand (an object out of sight with no hand at it is occluded:
    # the arm or a carried object between it and the camera; it did not move by it)
    hidden = (missed >= MISSED_FRAMES) & held
    # the detector's noise: positions as a running median over SMOOTH seen frames (an
    # unseen object keeps its last pose, and a pose half-hidden just before it goes out
    # of sight is one outlier), and the displacement over the last MOVE_LAG seconds (a
    # frame-to-frame step would miss a slow slide and flag the noise)
    pos = _seen_median(pos, seen, SMOOTH)
    lag = np.searchsorted(times, times - MOVE_LAG, side="left")
    step = np.linalg.norm(pos - pos[lag], axis=2)
    active = (step > MOVE_STEP) | hidden
    out: dict[str, list[Motion]] = {}
    for i, o in enumerate(world):
        runs: list[list[int]] = []
        for k in np.flatnonzero(active[:, i] & (times >= t0)):
            if runs and times[k] - times[runs[-1][1]] <= MERGE_GAP:
                runs[-1][1] = int(k)
            else:
                runs.append([int(k), int(k)])
        kept: list[Motion] = []
        for a, b in runs:
            before, after = pos[max(a - 1, 0), i], pos[min(b + 1, len(sel) - 1), i]
            carried = _lifted(hidden[a : b + 1, i], hand_z[a : b + 1, i]) | (
                pos[a : b + 1, i, 2] - before[2] > LIFTED
            )
            longest = _longest_run(carried)
            # moved: it ends elsewhere, or it was in the hand long enough to have been
            # carried (a cup picked up and put back where it was)
            if (
                _longest_run(hidden[a : b + 1, i]) < HIDDEN_FRAMES
                and longest < HIDDEN_FRAMES
                and np.linalg.norm(after - before) < MOVE_NET
            ):
                continue
            cut = (
                _carry_middle(
                    carried,
                    rested_before=bool(seen[max(0, a - 3) : a, i].any()),
                    rests_after=bool(
                        (
                            seen[b + 1 : b + 4, i]
                            & (pos[b + 1 : b + 4, i, 2] - before[2] <= LIFTED)
                        ).any()
                    ),
                )
                if longest >= HIDDEN_FRAMES
                else None
            )
            held = bool(
                hidden[a : b + 1, i].any() or (pos[a : b + 1, i, 2] - before[2] > LIFTED).any()
            )
            if cut is not None:
                kept += [
                    Motion(float(times[a]), float(times[a + cut]), held),
                    Motion(float(times[a + cut]), float(times[b]), held),
                ]
            else:
                kept.append(Motion(float(times[a]), float(times[b]), held))
        out[o.id] = kept
    return out


def _seen_median(pos: np.ndarray, seen: np.ndarray, n: int) -> np.ndarray:
    """Each object's centre as a running median over the ``n`` frames it was seen in
    around each frame (centred; the window shrinks at the ends), held through the frames
    it is unseen.  pos: (frames, objects, 3); seen: (frames, objects)."""
    out = pos.copy()
    h = n // 2
    for i in range(pos.shape[1]):
        idx = np.flatnonzero(seen[:, i])
        if not len(idx):
            continue
        x = pos[idx, i]
        sm = np.array([np.median(x[max(0, k - h) : k + h + 1], axis=0) for k in range(len(x))])
        at = np.clip(np.searchsorted(idx, np.arange(len(pos)), side="right") - 1, 0, None)
        out[:, i] = sm[at]
    return out


def _lifted(hidden: np.ndarray, hand_z: np.ndarray) -> np.ndarray:
    """Of the frames an object is in the hand, those it is carried in: the holding
    hand ``LIFTED`` above its lowest point of the run (where it took the object or
    put it down).  A hand that slides the object along the table hides it too, but
    stays low.  Where the hand is not known, every frame in the hand counts."""
    out = hidden.copy()
    k, n = 0, len(hidden)
    while k < n:
        if not hidden[k]:
            k += 1
            continue
        e = k
        while e < n and hidden[e]:
            e += 1
        z = hand_z[k:e]
        if np.isfinite(z).any():
            base = np.nanmin(z)
            up = np.nan_to_num(z - base, nan=0.0) > LIFTED
            # from the first frame the hand is up to the last: the carry
            if up.any():
                first, last = np.flatnonzero(up)[[0, -1]]
                out[k:e] = False
                out[k + first : k + last + 1] = True
            else:
                out[k:e] = False
        k = e
    return out


def _longest_run(mask: np.ndarray) -> int:
    best = cur = 0
    for m in mask:
        cur = cur + 1 if m else 0
        best = max(best, cur)
    return best


def _carry_middle(hidden: np.ndarray, *, rested_before: bool, rests_after: bool) -> int | None:
    """The middle frame of the longest carried run when the object rests on both sides
    of it within the motion (taken, carried, put down), else None.  ``rested_before``:
    the object was seen at rest just before the motion (a carry from the motion's
    first frame then counts as taken); ``rests_after``: it is seen just after it (a
    carry to the motion's last frame then counts as put down).  A carry still going
    on (in the hand at the end) or there from the recording's start (held, then put
    down) is one action."""
    best, start, cur = (0, 0), 0, 0
    for k, m in enumerate(hidden):
        if m:
            start = k if cur == 0 else start
            cur += 1
            if cur > best[0]:
                best = (cur, start)
        else:
            cur = 0
    n, s0 = best
    if (
        n < HIDDEN_FRAMES
        or (s0 == 0 and not rested_before)
        or (s0 + n >= len(hidden) and not rests_after)
    ):
        return None
    if s0 + n // 2 == 0:
        return None
    return s0 + n // 2


@dataclass
class Explained:
    """One object's motion interval and how the five actions explain it.

    llr : event name -> log-likelihood ratio [nats] against the background
    """

    object: str
    interval: tuple[float, float]
    llr: dict[str, float] = field(default_factory=dict)
    in_hand: bool = True  # in the hand or off the table in it (Motion.in_hand)

    def possible(self, event: str) -> bool:
        """Picking up and putting down take the object into or out of the hand: a
        motion it never left the table in (pushed, or only occluded) did neither."""
        return self.in_hand or event not in IN_HAND_EVENTS

    def best_possible(self) -> float:
        return max((x for e, x in self.llr.items() if self.possible(e)), default=-np.inf)

    @property
    def best(self) -> str:
        """The action that explains the motion best, of those it can have been."""
        return max(self.llr, key=lambda e: (self.possible(e), self.llr[e]))

    def did(self, event: str, threshold: float, margin: float) -> bool:
        x = self.llr.get(event, -np.inf)
        return bool(self.possible(event) and x >= threshold and x >= self.best_possible() - margin)

    def to_json(self) -> dict[str, Any]:
        return {
            "object": self.object,
            "interval": [round(self.interval[0], 3), round(self.interval[1], 3)],
            "in_hand": self.in_hand,
            "llr_nats": {e: round(float(x), 1) for e, x in self.llr.items()},
        }


def classify_motion(
    tracker: Any,
    frames: Sequence[FrameDetections],
    times: Sequence[float],
    world: list[WorldObject],
    oid: str,
    interval: tuple[float, float],
    tense: str = "past",
    follower: ObjectFollower | None = None,
) -> Explained:
    """Score the five actions on one object's motion interval (padded by ``PAD``).

    The tracker runs over the padded interval's frames only, with every object where
    it is at the interval's start (followed through the frames before) and an
    object unseen just before it (in the hand) starting it unseen, as for a
    description of the present.  ``follower``: one already following ``frames`` up to
    before the interval (it is advanced; a new one when None or past the start).
    """
    a, b = interval[0] - PAD, interval[1] + PAD
    i, j = bisect.bisect_left(times, a), bisect.bisect_right(times, b)
    sub = list(frames[i:j])
    out = Explained(oid, (float(interval[0]), float(interval[1])))
    if len(sub) < 3:
        return out
    if follower is None or follower.t_ >= sub[0].t:
        follower = ObjectFollower(world)
    follower.advance(frames, times[i - 1] if i > 0 else -np.inf)
    now, missed = follower.objects(), follower.missed()
    here = [
        dataclasses.replace(now[o.id], on=None) if missed[o.id] >= UNSEEN_FRAMES else now[o.id]
        for o in world
    ]
    try:
        out.llr = tracker.explain(
            sub,
            [Predicate("Object", ("y",))],
            PERSON_EVENTS,
            here,
            window=(sub[0].t, sub[-1].t),
            tense=tense,
            allowed=[oid],
        )
    except (GroundingError, InputError):
        out.llr = dict.fromkeys(PERSON_EVENTS, -np.inf)
    return out


def one_hand(
    done: list[Explained], explained: list[Explained], event: str, overlap: float = 0.5
) -> list[Explained]:
    """One person, one hand: of motions that overlap in time (intersection at least
    ``overlap`` of the shorter one), only the best-explained one was the person's
    action, unless another is within ``safety.RIVAL_EVENT_MARGIN`` of it.  A
    candidate loses to a simultaneous motion it explains worse: its own, borrowed
    evidence is the other object's action seen through a nearby track (an object
    nudged by the hand, a track that swapped onto the carried object).  ``explained``:
    every motion of the window, explained."""
    from tgg_cli.grounding.safety import RIVAL_EVENT_MARGIN

    keep = []
    rivals = explained
    for c in done:
        mine = c.llr[event]
        beaten = False
        for r in rivals:
            if r is c or r.object == c.object or not r.llr:
                continue
            a0, a1 = c.interval
            b0, b1 = r.interval
            inter = min(a1, b1) - max(a0, b0)
            shorter = max(1e-6, min(a1 - a0, b1 - b0))
            if inter / shorter < overlap:
                continue
            if r.best_possible() - mine > RIVAL_EVENT_MARGIN:
                beaten = True
                break
        if not beaten:
            keep.append(c)
    return keep


class EventWitness:
    """The event test over one recording, its motions and explanations cached (every
    command of a recording asks about the same frames)."""

    def __init__(
        self, tracker: Any, world: list[WorldObject], frames: Sequence[FrameDetections]
    ) -> None:
        self.tracker, self.world, self.frames = tracker, list(world), list(frames)
        self.times = [f.t for f in self.frames]
        self._motions: dict[tuple[float, float], dict[str, list[Motion]]] = {}
        self._explained: dict[tuple[str, tuple[float, float], str], Explained] = {}
        self._follower = ObjectFollower(self.world)  # advanced from one motion to the next

    def motions(self, window: tuple[float, float]) -> dict[str, list[Motion]]:
        key = (round(window[0], 6), round(window[1], 6))
        if key not in self._motions:
            self._motions[key] = motions(self.world, self.frames, *window)
        return self._motions[key]

    def explained(self, oid: str, motion: Motion, tense: str) -> Explained:
        key = (oid, motion, tense)
        if key not in self._explained:
            if self._follower.t_ >= motion.start - PAD:  # only ever moves forward
                self._follower = ObjectFollower(self.world)
            ex = classify_motion(
                self.tracker,
                self.frames,
                self.times,
                self.world,
                oid,
                (motion.start, motion.end),
                tense,
                follower=self._follower,
            )
            ex.in_hand = motion.in_hand
            self._explained[key] = ex
        return self._explained[key]

    def test(
        self,
        event: Predicate,
        v: str,
        allowed: Sequence[str],
        window: tuple[float, float],
        threshold: float,
    ) -> EventTest:
        """Which of the ``allowed`` objects (those the description can denote) did
        ``event`` in ``window``: a motion of theirs that the event explains, not a
        simultaneous motion's borrowed evidence (:func:`one_hand`)."""
        from tgg_cli.grounding.safety import RIVAL_EVENT_MARGIN

        moved = self.motions(window)
        tense = event.tense or "past"
        et = EventTest(v, event.name)
        et.candidates = [self.explained(o, iv, tense) for o in allowed for iv in moved.get(o, [])]
        # the other objects' motions that overlap a candidate's (for the one-hand rule)
        for oid, intervals in moved.items():
            if oid in allowed:
                continue
            for iv in intervals:
                if any(
                    min(iv[1], c.interval[1]) > max(iv[0], c.interval[0]) for c in et.candidates
                ):
                    et.others.append(self.explained(oid, iv, tense))
        done = [c for c in et.candidates if c.did(event.name, threshold, RIVAL_EVENT_MARGIN)]
        done = one_hand(done, et.candidates + et.others, event.name)
        did: dict[str, float] = {}
        for c in done:
            did[c.object] = max(did.get(c.object, -np.inf), c.llr[event.name])
        et.did = sorted(did, key=lambda o: -did[o])
        if not et.did:  # a refusal says what was seen instead: every motion explained
            seen = {(c.object, c.interval) for c in et.others}
            et.others += [
                self.explained(o, iv, tense)
                for o, ivs in moved.items()
                if o not in allowed
                for iv in ivs
                if (o, iv) not in seen
            ]
        return et
