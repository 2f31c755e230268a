"""The sentence tracker (paper §3.3.2, after Barbu et al. 2013).

Given the detections of past frames and the perceptual predicates of a
declarative form, it builds one factorial HMM:

* one **tracker** chain per participant variable, whose state at frame t is the
  detection it follows or "unseen"; emission = detection likelihood for the
  variable's class, colour and size (+ one-state static predicates), transition =
  motion coherence between consecutive 3-D positions;
* one **event** chain per multi-state event predicate, observing its argument
  tracks (:mod:`tgg_cli.tracker.predicates`);
* one-state static relations as pairwise factors between trackers,

and runs factorised Viterbi over it (:mod:`tgg_cli.tracker.viterbi`).  Tracks tie
to the world model's object symbols through their position at frame 0 of
``frames`` (which should be the recording's start, where the world model's
initial poses hold): the answer per variable is a distribution over object ids,
the normalised max-marginals of that tie.
"""

from __future__ import annotations

import copy
import json
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tgg_cli.atomic import write_json_atomic
from tgg_cli.errors import GroundingError, InputError, ModelError
from tgg_cli.language.forms import EVENTS, PERCEPTUAL, RELATIONS, SUPERLATIVES, Predicate
from tgg_cli.recording.types import COLOUR_NAMES, DETECTOR_CLASSES, FrameDetections, WorldObject
from tgg_cli.tracker.lattice import DetectionLattice
from tgg_cli.tracker.predicates import (
    ACTIONS,
    CLASS_OF,
    COLOUR_OF,
    FIXED_SYMBOLS,
    SIZE_OF,
    EventHMM,
    agent_features,
    attribute_log_prob,
    fixed_box,
    pair_features,
    patient_features,
    relation_log_score,
    superlative_log_score,
)
from tgg_cli.tracker.viterbi import Component, Factor, ViterbiResult, factorial_viterbi

MODELS_DIR = Path(__file__).resolve().parent.parent / "models"
DEFAULT_PATH = MODELS_DIR / "tracker.json"
FORMAT = "tgg.tracker/1"


@dataclass
class TrackerResult:
    """What the sentence tracker found.

    distributions : variable -> object id -> probability (normalised max-marginals);
        "human" for Human variables, "table" / "robot" / "bin" for fixed symbols
    tracks : variable -> detection index per frame of the window (None = unseen)
    event_span : (start, end) [s] of the event's core states, None without an event
    log_score : the best joint path's score
    scores : variable -> object id -> log max-marginal (before normalisation)
    times : the window's frame times [s]
    event_states : "PickUp(x,y)" -> event HMM (base) state per frame of the window
    in_hand : variable -> per frame of the window, whether the track is on a held
        slot (the object inside the person's hand; ``tracks`` says None there)
    """

    distributions: dict[str, dict[str, float]]
    tracks: dict[str, list[int | None]]
    event_span: tuple[float, float] | None
    log_score: float
    scores: dict[str, dict[str, float]] = field(default_factory=dict)
    times: list[float] = field(default_factory=list)
    event_states: dict[str, list[int]] = field(default_factory=dict)
    in_hand: dict[str, list[bool]] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        return {
            "distributions": self.distributions,
            "tracks": self.tracks,
            "event_span": list(self.event_span) if self.event_span else None,
            "log_score": self.log_score,
        }


@dataclass
class EventSlot:
    """An event predicate placed in the joint model."""

    predicate: Predicate
    model: EventHMM
    agent: str | None  # tracked variable, or None
    patient: str
    component: int


@dataclass
class Problem:
    """One grounding problem: the lattice, the factorial HMM and its bookkeeping."""

    lat: DetectionLattice  # all detections of frames 0..T-1
    w0: int  # first frame of the window
    variables: list[str]  # every variable, in order of appearance
    fixed: dict[str, str]  # variable -> fixed symbol (table, robot, bin)
    humans: set[str]
    tracked: list[str]  # variables with a tracker chain, in component order
    events: list[EventSlot]
    components: list[Component]
    factors: list[Factor]
    identity: dict[str, np.ndarray]  # object variable -> (S_v, n_objects) tie scores
    object_ids: list[str]
    var_lat: dict[str, DetectionLattice] = field(
        default_factory=dict
    )  # candidates of each variable
    candidates: dict[str, np.ndarray] = field(default_factory=dict)  # (T, k): detection indices


class SentenceTracker:
    """Joint tracking and event recognition for one declarative form.

    Parameters (hyper-parameters; the learned ones are the event HMMs'):
    motion_sigma : m, positional noise between consecutive frames (around the
        position predicted from the previous detection's velocity)
    max_speed, max_speed_hand : m/s, motion beyond the constant-velocity prediction
        that the motion model tolerates, for an object and for the person's hand
    reacquire : log-score of picking a detection up again after "unseen"
    p_wide, wide_sigma : weight and extra spread [m] of the wide component of the
        motion model (heavy tails for fast starts and stops)
    p_miss : P(tracked -> unseen) per frame, where the followed detection ends
    p_leave : P(tracked -> unseen) where the followed detection goes on (another
        detection within ``continue_gate`` of its prediction in the next frame):
        an object does not vanish while its detection stays, so a track cannot
        drop a visible object and re-emerge on another one cheaply
    continue_gate : m, how near the prediction a continuation must be
    p_stay_unseen : P(unseen -> unseen) per frame
    unseen_base, unseen_per_attribute : log-score of "unseen" per frame, plus per
        attribute predicate (what a perfect detection would have scored)
    held_slots : "held" slots per frame (:func:`~tgg_cli.tracker.lattice.add_held`):
        an object inside the person's hand, at the hand's detection (0 = none)
    held_score : log-score per frame of an object variable on a held slot (its
        class, colour and size are not seen while it is in the hand)
    identity_sigma : m, spread of a frame-0 detection around its object's initial pose
    identity_unseen : log-score of tying an object to a track unseen at frame 0 (about
        log P(the detector misses a visible object in one frame))
    identity_unseen_held : the same for an object the world model has resting on
        nothing (``on`` None: in the person's hand, which mostly hides it)
    attribute_mismatch : log-score when the world model's known class/colour/size
        of an object contradicts the variable's predicate
    static_weight : total weight of one static relation over the window
    relation_scale : m, softness of static relations
    temperature : of the normalised max-marginals
    velocity_lag : s, baseline of the per-detection velocity estimate
    coasting : virtual slots per frame that bridge missed detections
    max_candidates : detections per frame a described variable (a class plus at
        least one property, or the person) may follow: its best-scoring ones
        (candidate pruning; 0 = all)
    max_candidates_generic : the same for a variable with at most a class
    present_reacquire, present_identity_sigma : ``reacquire`` and ``identity_sigma``
        of :meth:`ground_present` (a description of the present, over its window)
    """

    def __init__(
        self,
        events: dict[str, EventHMM] | None = None,
        *,
        motion_sigma: float = 0.015,
        max_speed: float = 0.15,
        max_speed_hand: float = 0.6,
        reacquire: float = -6.0,
        p_wide: float = 0.1,
        wide_sigma: float = 0.05,
        p_miss: float = 0.05,
        p_leave: float = 1e-6,
        continue_gate: float = 0.06,
        p_stay_unseen: float = 0.8,
        unseen_base: float = -1.5,
        unseen_per_attribute: float = -1.2,
        held_slots: int = 1,
        held_score: float = -0.5,
        identity_sigma: float = 0.06,
        identity_unseen: float = -3.0,
        identity_unseen_held: float = -0.5,
        attribute_mismatch: float = -2.3,
        static_weight: float = 5.0,
        relation_scale: float = 0.015,
        temperature: float = 1.0,
        velocity_lag: float = 0.25,
        coasting: int = 3,
        max_candidates: int = 4,
        max_candidates_generic: int = 8,
        present_reacquire: float = -30.0,
        present_identity_sigma: float = 0.01,
        identity_appearance: float = 1.0,
        appearance_floor: float = 0.02,
        coast_appearance: float = 1.0,
    ) -> None:
        from tgg_cli.tracker.priors import prior_events

        self.events = dict(events) if events is not None else prior_events()
        self.motion_sigma = motion_sigma
        self.max_speed = max_speed
        self.max_speed_hand = max_speed_hand
        self.reacquire = reacquire
        self.p_wide = p_wide
        self.wide_sigma = wide_sigma
        self.p_miss = p_miss
        self.p_leave = p_leave
        self.continue_gate = continue_gate
        self.p_stay_unseen = p_stay_unseen
        self.unseen_base = unseen_base
        self.unseen_per_attribute = unseen_per_attribute
        self.held_slots = held_slots
        self.held_score = held_score
        self.identity_sigma = identity_sigma
        self.identity_unseen = identity_unseen
        self.identity_unseen_held = identity_unseen_held
        self.attribute_mismatch = attribute_mismatch
        self.static_weight = static_weight
        self.relation_scale = relation_scale
        self.temperature = temperature
        self.velocity_lag = velocity_lag
        self.coasting = coasting
        self.max_candidates = max_candidates
        self.max_candidates_generic = max_candidates_generic
        self.present_reacquire = present_reacquire
        self.present_identity_sigma = present_identity_sigma
        self.identity_appearance = identity_appearance
        self.appearance_floor = appearance_floor
        self.coast_appearance = coast_appearance
        self._lattice_cache: tuple[Any, int, DetectionLattice] | None = None

    HYPER = (
        "motion_sigma",
        "max_speed",
        "max_speed_hand",
        "reacquire",
        "p_wide",
        "wide_sigma",
        "p_miss",
        "p_leave",
        "continue_gate",
        "p_stay_unseen",
        "unseen_base",
        "unseen_per_attribute",
        "held_slots",
        "held_score",
        "identity_sigma",
        "identity_unseen",
        "identity_unseen_held",
        "attribute_mismatch",
        "static_weight",
        "relation_scale",
        "temperature",
        "velocity_lag",
        "coasting",
        "max_candidates",
        "max_candidates_generic",
        "present_reacquire",
        "present_identity_sigma",
        "identity_appearance",
        "appearance_floor",
        "coast_appearance",
    )

    # ------------------------------------------------------------------ io
    @classmethod
    def load(cls, path: str | Path | None = None) -> SentenceTracker:
        """Load parameters (default: the shipped tgg_cli/models/tracker.json)."""
        p = Path(path) if path is not None else DEFAULT_PATH
        if not p.exists():
            if path is None:
                return cls()  # nothing shipped yet: the hand prior
            raise ModelError(f"tracker parameters not found: {p}")
        try:
            doc = json.loads(p.read_text())
        except (OSError, json.JSONDecodeError) as e:
            raise ModelError(f"cannot read tracker parameters {p}: {e}") from None
        if doc.get("format") != FORMAT:
            raise ModelError(f"{p}: not a {FORMAT} file")
        events = {n: EventHMM.from_json(n, d) for n, d in doc.get("events", {}).items()}
        hyper: dict[str, Any] = {
            k: float(v) for k, v in doc.get("hyper", {}).items() if k in cls.HYPER
        }
        for k in ("coasting", "max_candidates", "max_candidates_generic", "held_slots"):
            if k in hyper:
                hyper[k] = int(hyper[k])
        return cls(events or None, **hyper)

    def to_json(self) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "hyper": {k: getattr(self, k) for k in self.HYPER},
            "events": {n: m.to_json() for n, m in sorted(self.events.items())},
        }

    def save(self, path: str | Path, extra: dict[str, Any] | None = None) -> Path:
        """Write the parameters atomically (:func:`tgg_cli.atomic.write_json_atomic`)."""
        doc = self.to_json()
        if extra:
            doc.update(extra)
        return write_json_atomic(path, doc, indent=1)

    # ------------------------------------------------------------------ api
    def lattice(self, frames: Sequence[FrameDetections] | DetectionLattice) -> DetectionLattice:
        """The padded lattice of ``frames`` (cached for the last list seen)."""
        if isinstance(frames, DetectionLattice):
            return frames
        # the cache holds the list itself: an id alone can be reused by a new list once
        # the old one is freed, which handed a later window an earlier window's lattice
        c = self._lattice_cache
        if c is not None and c[0] is frames and c[1] == len(frames):
            return c[2]
        lat = DetectionLattice.from_frames(
            frames, self.velocity_lag, self.coasting, held=self.held_slots
        )
        self._lattice_cache = (frames, len(frames), lat)
        return lat

    def ground(
        self,
        frames: Sequence[FrameDetections] | DetectionLattice,
        predicates: list[Predicate],
        world: list[WorldObject],
        *,
        window: tuple[float, float] | None = None,
    ) -> TrackerResult:
        """Ground the perceptual predicates of a form over ``frames``.

        frames : the accrued detections, from the recording's start (or a lattice)
        predicates : the form; fact predicates are ignored here
        world : the object symbols with their initial poses
        window : (start, end) [s] where the described event / state is looked for;
            frames after ``end`` are not read; ``start == end`` means "now"
        """
        prob = self.build(self.lattice(frames), predicates, world, window=window)
        vit = factorial_viterbi(prob.components, prob.factors, prob.lat.n_frames)
        return self.result(prob, vit)

    def ground_present(
        self,
        frames: Sequence[FrameDetections],
        predicates: list[Predicate],
        world: list[WorldObject],
        *,
        unseen: Collection[str] = (),
    ) -> TrackerResult:
        """Ground a description of the present ("the fruit on the table") over a window.

        ``frames`` are only the window's; ``world`` holds each object's pose at the
        window's start (followed through the frames before it, e.g. by
        :class:`tgg_cli.grounding.ObjectFollower`) and ``unseen`` the objects not seen
        just before it (in the hand, hidden), which start the window unseen.  Tying
        tracks to symbols at the recording's first frame instead would let a track
        leave its object (carried away, hidden) and take up another object's detection
        that fits the description better, so that both symbols score alike.  Here the
        tie is tight (``present_identity_sigma``) because the poses are fresh, and a
        lost track does not re-acquire another detection inside the window
        (``present_reacquire``).
        """
        import dataclasses

        frames = list(frames)
        if not frames:
            raise GroundingError("no frames in the window")
        trk = copy.copy(self)
        trk.reacquire, trk.identity_sigma = self.present_reacquire, self.present_identity_sigma
        trk._lattice_cache = None
        lat = DetectionLattice.from_frames(
            frames, self.velocity_lag, self.coasting, held=self.held_slots
        )
        hidden = set(unseen)
        world = [dataclasses.replace(o, on=None) if o.id in hidden else o for o in world]
        return trk.ground(lat, predicates, world, window=(frames[0].t, frames[-1].t))

    def explain(
        self,
        frames: Sequence[FrameDetections] | DetectionLattice,
        patient: list[Predicate],
        events: Sequence[str],
        world: list[WorldObject],
        *,
        window: tuple[float, float] | None = None,
        tense: str = "past",
        allowed: Collection[str] | None = None,
    ) -> dict[str, float]:
        """How well each of ``events`` explains what happened to the patient ``y``.

        ``patient`` describes ``y`` (e.g. ``[Object(y)]``); for each event name E the
        form ``Human(x) ∧ E(x, y) ∧ patient`` is scored against the null hypothesis,
        the null (the same form without the event) computed once.  Returns event name -> LLR [nats].

        The null hypothesis is the same factorial HMM without the event chain (the
        event HMM in its background state, whose emission ratio is 0; the tracks
        re-chosen freely), so LLR = log score of the best joint path whose patient is
        tied to one of ``allowed`` with the event − the same without it.
        """
        lat = self.lattice(frames)
        null = [Predicate("Human", ("x",))] + list(patient)
        res0 = self.ground(lat, null, world, window=window)
        ids = [o.id for o in world] if allowed is None else list(allowed)
        s0 = max((res0.scores.get("y", {}).get(o, -np.inf) for o in ids), default=-np.inf)
        out: dict[str, float] = {}
        for name in events:
            if name not in self.events:
                out[name] = -np.inf
                continue
            form = null + [Predicate(name, ("x", "y"), tense)]
            res = self.ground(lat, form, world, window=window)
            s1 = max((res.scores.get("y", {}).get(o, -np.inf) for o in ids), default=-np.inf)
            out[name] = float(s1 - s0) if np.isfinite(s1) and np.isfinite(s0) else -np.inf
        return out

    def action_scores(
        self,
        frames: Sequence[FrameDetections] | DetectionLattice,
        world: list[WorldObject],
        *,
        window: tuple[float, float] | None = None,
    ) -> dict[str, dict[str, float]]:
        """Event name -> object id -> log-score of "the person <event> the object".

        The five actions of the corpus; the best-scoring (event, object) pair is
        the one that best explains the clip.
        """
        lat = self.lattice(frames)
        out: dict[str, dict[str, float]] = {}
        for name in ACTIONS:
            form = [
                Predicate("Human", ("x",)),
                Predicate(name, ("x", "y"), "past"),
                Predicate("Object", ("y",)),
            ]
            res = self.ground(lat, form, world, window=window)
            out[name] = res.scores.get("y", {})
        return out

    # ------------------------------------------------------------------ model
    def build(
        self,
        lat_full: DetectionLattice,
        predicates: list[Predicate],
        world: list[WorldObject],
        *,
        window: tuple[float, float] | None = None,
    ) -> Problem:
        """Assemble the factorial HMM of one form over the lattice."""
        preds = [p for p in predicates if p.name in PERCEPTUAL]
        T_all = lat_full.n_frames
        if window is not None:
            a, b = float(window[0]), float(window[1])
            if b < a:
                raise InputError(f"window ends before it starts: {window}")
            T = max(1, int(np.searchsorted(lat_full.t, b + 1e-9, side="right")))
            w0 = min(int(np.searchsorted(lat_full.t, a - 1e-9, side="left")), T - 1)
            if a == b:
                w0 = T - 1
        else:
            T, w0 = T_all, 0
        lat = lat_full.slice(0, T)
        S = lat.n_states

        variables: list[str] = []
        for p in preds:
            for v in p.args:
                if v not in variables:
                    variables.append(v)
        fixed = {
            p.args[0]: FIXED_SYMBOLS[p.name] for p in preds if p.name in FIXED_SYMBOLS and p.args
        }
        humans = {p.args[0] for p in preds if p.name == "Human" and p.args}
        tracked = [v for v in variables if v not in fixed]
        comp = {v: k for k, v in enumerate(tracked)}

        # window weights of the one-state static predicates
        wt = np.zeros(T)
        wt[w0:] = self.static_weight / (T - w0)

        components: list[Component] = []
        factors: list[Factor] = []
        object_ids = [o.id for o in world]
        identity: dict[str, np.ndarray] = {}
        var_lat: dict[str, DetectionLattice] = {}
        candidates: dict[str, np.ndarray] = {}
        for v in tracked:
            unary_full, n_attr = self._unary(lat, v, preds, humans, wt)
            # candidate pruning: the variable's best detections in each frame
            k = lat.n_detections
            limit = (
                self.max_candidates if (n_attr > 1 or v in humans) else self.max_candidates_generic
            )
            n_held = int(lat.held.any(axis=0).sum()) if v not in humans else 0
            if limit and limit + n_held < k:
                k = int(limit) + n_held
            # held slots always stay candidates (an object may be in the hand)
            key = np.where(lat.held & np.isfinite(unary_full[:, :-1]), np.inf, unary_full[:, :-1])
            order = np.argsort(-key, axis=1, kind="stable")[:, :k]
            top = np.take_along_axis(unary_full[:, :-1], order, axis=1)
            cand = np.where(np.isfinite(top), order, -1)
            lv = lat.gather(cand)
            var_lat[v], candidates[v] = lv, cand
            unary = np.concatenate([np.where(cand >= 0, top, -np.inf), unary_full[:, -1:]], axis=1)
            S = lv.n_states
            factors.append(Factor((comp[v],), _const(unary)))
            if v in humans:
                init = np.zeros(S)
            else:
                ident = self._identity(lv, v, preds, world)
                identity[v] = ident
                init = ident.max(axis=1) if ident.shape[1] else np.zeros(S)
            speed = self.max_speed_hand if v in humans else self.max_speed
            components.append(Component(S, self._transitions(lv, speed), init, np.zeros(S)))

        # static relations between two tracked variables
        for p in preds:
            if p.name not in RELATIONS or len(p.args) != 2:
                continue
            a, b = p.args
            if a in comp and b in comp and a != b:
                factors.append(
                    self._relation_factor(var_lat[a], var_lat[b], p, comp[a], comp[b], wt)
                )

        events: list[EventSlot] = []
        for p in preds:
            if p.name not in EVENTS or p.negated or p.name not in self.events:
                continue
            agent = p.args[0] if len(p.args) >= 2 else None
            patient = p.args[1] if len(p.args) >= 2 else (p.args[0] if p.args else None)
            if patient is None or patient not in comp:
                continue
            if agent is not None and (agent not in comp or agent == patient):
                agent = None
            model = self.events[p.name]
            if T < model.n_states:
                continue  # too few frames to see the event at all
            # the event's core and after states need n_states - 1 frames: a window
            # shorter than that ("now") lets the event start before it
            ev_w0 = max(0, min(w0, T - (model.n_states - 1)))
            # a past event is over before it is spoken of: its "after" state holds
            # for the window's last min_duration frames (where the window has room)
            done = 0
            if p.tense == "past" and T - ev_w0 >= model.n_states + model.min_duration:
                done = int(model.min_duration)
            k = len(components)
            components.append(
                Component(model.n_states, model.log_transmat, model.log_init, model.log_final)
            )
            events.append(EventSlot(p, model, agent, patient, k))
            factors.append(
                self._event_factor(
                    None if agent is None else var_lat[agent],
                    var_lat[patient],
                    model,
                    None if agent is None else comp[agent],
                    comp[patient],
                    k,
                    ev_w0,
                    T - done,
                )
            )
        if not components:
            # nothing to track (e.g. only "the table"): a trivial one-state chain
            components.append(Component(1, np.zeros((1, 1)), np.zeros(1), np.zeros(1)))
        return Problem(
            lat,
            w0,
            variables,
            fixed,
            humans,
            tracked,
            events,
            components,
            factors,
            identity,
            object_ids,
            var_lat,
            candidates,
        )

    def result(self, prob: Problem, vit: ViterbiResult) -> TrackerResult:
        """Turn a Viterbi answer into distributions, tracks and the event span."""
        lat, w0 = prob.lat, prob.w0
        mm = vit.max_marginal0
        K = mm.ndim
        distributions: dict[str, dict[str, float]] = {}
        scores: dict[str, dict[str, float]] = {}
        tracks: dict[str, list[int | None]] = {}
        in_hand: dict[str, list[bool]] = {}
        for k, v in enumerate(prob.tracked):
            cand = prob.candidates[v]
            path = vit.path[:, k]
            kk = cand.shape[1]
            det = np.where(path < kk, cand[np.arange(len(path)), np.minimum(path, kk - 1)], -1)
            det = np.where(
                (det >= 0) & lat.virtual[np.arange(len(path)), np.maximum(det, 0)], -1, det
            )  # coasting = unseen
            tracks[v] = [None if d < 0 else int(d) for d in det[w0:]]
            slot = np.minimum(path, kk - 1)
            held = (path < kk) & prob.var_lat[v].held[np.arange(len(path)), slot]
            in_hand[v] = [bool(h) for h in held[w0:]]
            if v in prob.humans:
                distributions[v] = {"human": 1.0}
                continue
            ident = prob.identity[v]
            if ident.shape[1] == 0:
                distributions[v] = {}
                continue
            Mk = mm.max(axis=tuple(a for a in range(K) if a != k))  # (S,)
            top = ident.max(axis=1)
            ok = np.isfinite(top) & np.isfinite(Mk)
            base = np.where(ok, Mk - np.where(ok, top, 0.0), -np.inf)
            sc = base[:, None] + ident  # (S, n_objects)
            s = sc.max(axis=0)
            scores[v] = {o: float(x) for o, x in zip(prob.object_ids, s, strict=True)}
            if not np.isfinite(s.max()):  # nothing fits: no answer
                p = np.full(len(s), 1.0 / len(s))
            else:
                p = np.exp((s - s.max()) / self.temperature)
                p /= p.sum()
            distributions[v] = {o: float(x) for o, x in zip(prob.object_ids, p, strict=True)}
        for v, sym in prob.fixed.items():
            distributions[v] = {sym: 1.0}
        span = None
        states: dict[str, list[int]] = {}
        times = lat.t[w0:]
        for ev in prob.events:
            q = ev.model.base_of[vit.path[w0:, ev.component]]
            states[str(ev.predicate)] = [int(x) for x in q]
            core = np.flatnonzero((q > 0) & (q < ev.model.n_base - 1))
            if core.size:
                s0, s1 = float(times[core[0]]), float(times[core[-1]])
                span = (s0, s1) if span is None else (min(span[0], s0), max(span[1], s1))
        return TrackerResult(
            distributions,
            tracks,
            span,
            vit.log_score,
            scores,
            [float(x) for x in times],
            states,
            in_hand,
        )

    # ------------------------------------------------------------------ factors
    def _transitions(self, lat: DetectionLattice, max_speed: float):
        """Tracker transitions, time-varying: callable (t0, t1) -> (t1-t0, S, S)."""
        D = lat.n_detections
        log_keep, log_miss = np.log1p(-self.p_miss), np.log(self.p_miss)
        log_leave = np.log(self.p_leave)
        log_stay, log_back = np.log(self.p_stay_unseen), np.log1p(-self.p_stay_unseen)
        cache: dict[tuple[int, int], np.ndarray] = {}

        def fn(t0: int, t1: int) -> np.ndarray:
            if (t0, t1) in cache:
                return cache[(t0, t1)]
            idx = np.arange(t0, t1)
            prev = np.maximum(idx - 1, 0)
            dt = np.maximum(lat.t[idx] - lat.t[prev], 1e-3)
            sig2 = (self.motion_sigma**2 + (max_speed * dt) ** 2)[:, None, None]
            c_now = lat.centre[idx]
            # constant-velocity prediction from the previous detection
            c_pred = lat.centre[prev] + lat.velocity[prev] * dt[:, None, None]
            d2 = ((c_pred[:, :, None, :] - c_now[:, None, :, :]) ** 2).sum(-1)
            A = np.full((t1 - t0, D + 1, D + 1), -np.inf)
            ok = lat.valid[prev][:, :, None] & lat.valid[idx][:, None, :]
            # heavy-tailed motion: a narrow Gaussian around the prediction mixed with
            # a wide one (fast starts and stops), normalised so a perfect match scores 0
            narrow = np.log1p(-self.p_wide) - 0.5 * d2 / sig2
            wide = (
                np.log(self.p_wide)
                + 1.5 * np.log(sig2 / (sig2 + self.wide_sigma**2))
                - 0.5 * d2 / (sig2 + self.wide_sigma**2)
            )
            A[:, :D, :D] = np.where(ok, log_keep + np.logaddexp(narrow, wide), -np.inf)
            if self.coast_appearance:
                A[:, :D, :D] += self.coast_appearance * self._coast_appearance(lat, prev, idx)
            goes_on = np.where(ok, d2, np.inf).min(axis=2) < self.continue_gate**2
            A[:, :D, D] = np.where(goes_on, log_leave, log_miss)
            held_now = lat.held[idx]
            if held_now.any():
                # into the hand (onto a held slot) the object's own detection ends:
                # like going unseen, it costs p_leave where a real detection goes on
                real = ok & ~lat.virtual[idx][:, None, :]
                real_on = np.where(real, d2, np.inf).min(axis=2) < self.continue_gate**2
                enter = (~lat.held[prev])[:, :, None] & held_now[:, None, :]
                cost = np.where(real_on, log_leave, log_miss) - log_keep  # (Tc, D)
                A[:, :D, :D] += np.where(enter, cost[:, :, None], 0.0)
            n_now = np.maximum(lat.valid[idx].sum(axis=1), 1)
            A[:, D, :D] = np.where(
                lat.valid[idx], (self.reacquire + log_back - np.log(n_now))[:, None], -np.inf
            )
            A[:, D, D] = log_stay
            # nor does an object appear in the hand from nowhere: it gets there from
            # where it was seen (unseen -> held is not a transition)
            A[:, D, :D] = np.where(lat.held[idx], -np.inf, A[:, D, :D])
            cache.clear()
            cache[(t0, t1)] = A
            return A

        return fn

    def _unary(
        self,
        lat: DetectionLattice,
        v: str,
        preds: list[Predicate],
        humans: set[str],
        wt: np.ndarray,
    ) -> tuple[np.ndarray, int]:
        """Tracker emission of variable v, shape (T, S), and its number of attributes."""
        T, D = lat.n_frames, lat.n_detections
        seen = np.log(np.clip(lat.score, 1e-3, 1.0))
        n_attr = 0
        has_class = v in humans
        for p in preds:
            if p.args != (v,):
                continue
            if (
                p.name in CLASS_OF
                or p.name in COLOUR_OF
                or p.name in SIZE_OF
                or p.name in ("Object", "Tray")
            ):
                lp = attribute_log_prob(lat, p.name, p.negated)
                if lp is not None:
                    seen = seen + lp
                    n_attr += 1
                    has_class |= p.name in CLASS_OF or p.name in ("Object", "Tray")
            elif p.name in SUPERLATIVES:
                seen = seen + wt[:, None] * superlative_log_score(lat, p.name, 0.02)
        if not has_class:
            seen = seen + attribute_log_prob(lat, "Object")
            n_attr += 1
        # relations whose other argument is a fixed symbol (the table, the robot, the bin)
        fixed_of = {
            p.args[0]: FIXED_SYMBOLS[p.name] for p in preds if p.name in FIXED_SYMBOLS and p.args
        }
        box = {"centre": lat.centre, "extent": lat.extent}
        # an object in the hand: its appearance is not seen (the person is not held)
        held = np.full((T, D), -np.inf if v in humans else self.held_score)
        unseen = np.full(T, self.unseen_base + self.unseen_per_attribute * n_attr)
        for p in preds:
            if p.name not in RELATIONS or len(p.args) != 2 or v not in p.args:
                continue
            other = p.args[1] if p.args[0] == v else p.args[0]
            if other not in fixed_of:
                continue
            fb = fixed_box(fixed_of[other])
            ll = (
                relation_log_score(p.name, box, fb, self.relation_scale)
                if p.args[0] == v
                else relation_log_score(p.name, fb, box, self.relation_scale)
            )
            if p.negated:
                ll = np.log(np.clip(-np.expm1(ll), 1e-9, 1.0))
            seen = seen + wt[:, None] * ll
            held = held + wt[:, None] * ll
            unseen = unseen + wt * np.log(0.5)
        out = np.empty((T, D + 1))
        out[:, :D] = np.where(lat.valid, np.where(lat.held, held, seen), -np.inf)
        out[:, D] = unseen
        return out, n_attr

    def _identity(
        self, lat: DetectionLattice, v: str, preds: list[Predicate], world: list[WorldObject]
    ) -> np.ndarray:
        """Tie scores of frame-0 states to object symbols, shape (S, n_objects)."""
        D = lat.n_detections
        if not world:
            return np.zeros((D + 1, 0))
        pos = np.array([o.position for o in world], float)  # (O, 3)
        d2 = ((lat.centre[0][:, None, :] - pos[None]) ** 2).sum(-1)  # (D, O)
        out = np.empty((D + 1, len(world)))
        out[:D] = -0.5 * d2 / self.identity_sigma**2
        if self.identity_appearance:
            out[:D] += self.identity_appearance * self._appearance_match(lat, world)
        out[:D][~lat.valid[0]] = -np.inf
        out[D] = [
            self.identity_unseen_held if o.on is None else self.identity_unseen for o in world
        ]
        # what the world model already knows about each object's class, colour, size
        prior = np.zeros(len(world))
        for p in preds:
            if p.args != (v,) or p.negated:
                continue
            for j, o in enumerate(world):
                if p.name in CLASS_OF and o.cls and o.cls != CLASS_OF[p.name]:
                    prior[j] += self.attribute_mismatch
                elif p.name in COLOUR_OF and o.colour and o.colour != COLOUR_OF[p.name]:
                    prior[j] += self.attribute_mismatch
                elif p.name in SIZE_OF and o.size and o.size != SIZE_OF[p.name]:
                    prior[j] += self.attribute_mismatch
        return out + prior[None, :]

    def _coast_appearance(
        self, lat: DetectionLattice, prev: np.ndarray, idx: np.ndarray
    ) -> np.ndarray:
        """Log-agreement of class and colour of a step onto a coasting slot: log of the
        probability sum_c P_i(c) P_j(c) that the two show the same class (colour), per
        property, floored at ``appearance_floor`` (about -0.1 onto a detection's own
        coast when the detector is sure of it); shape (len(idx), D, D), 0 onto anything
        else.  (The Bhattacharyya coefficient, 0 onto its own coast, penalises a change
        less and was measured too: the same 246 of 255 episodes, but s010 answered the
        wrong object where this asks.)

        A coasting slot carries on a missed detection with its appearance; without
        this a track on a red box could step onto the coast of the yellow box lifted
        off it (5 cm away) and so into the hand."""
        out = np.zeros((len(idx), lat.n_detections, lat.n_detections))
        coast = lat.virtual[idx] & ~lat.held[idx] if lat.held is not None else lat.virtual[idx]
        if not coast.any():
            return out
        for probs in (lat.cls, lat.colour):
            agree = np.einsum("tic,tjc->tij", probs[prev], probs[idx])
            out += np.log(np.clip(agree, self.appearance_floor, 1.0))
        return np.where(coast[:, None, :], out, 0.0)

    def _appearance_match(self, lat: DetectionLattice, world: list[WorldObject]) -> np.ndarray:
        """log P(class) + log P(colour) of each frame-0 detection being each object as the
        world model describes it (floored at ``appearance_floor``; a property the world
        model leaves open adds 0), shape (D, n_objects).

        Position alone ties a track loosely (``identity_sigma``): a lime lying on a box
        is 6 cm from the box's pose, so without this the box's symbol could take the
        lime's track at the cost of half a nat.
        """
        out = np.zeros((lat.n_detections, len(world)))
        fl = np.log(self.appearance_floor)
        for probs, names, attr in (
            (lat.cls[0], DETECTOR_CLASSES, "cls"),
            (lat.colour[0], COLOUR_NAMES, "colour"),
        ):
            logp = np.log(np.clip(probs, self.appearance_floor, 1.0))  # (D, C)
            for j, o in enumerate(world):
                val = getattr(o, attr, None)
                if val in names:
                    out[:, j] += np.maximum(logp[:, names.index(val)], fl)
        if lat.virtual is not None:  # a held slot shows the hand, not the object in it
            out[lat.virtual[0]] = 0.0
        return out

    def _relation_factor(
        self,
        lat_a: DetectionLattice,
        lat_b: DetectionLattice,
        p: Predicate,
        ka: int,
        kb: int,
        wt: np.ndarray,
    ) -> Factor:
        Da, Db = lat_a.n_detections, lat_b.n_detections
        scale = self.relation_scale

        def fn(t0: int, t1: int) -> np.ndarray:
            a = {
                "centre": lat_a.centre[t0:t1, :, None, :],
                "extent": lat_a.extent[t0:t1, :, None, :],
            }
            b = {
                "centre": lat_b.centre[t0:t1, None, :, :],
                "extent": lat_b.extent[t0:t1, None, :, :],
            }
            ll = relation_log_score(p.name, a, b, scale)  # (Tc, Da, Db)
            if p.negated:
                ll = np.log(np.clip(-np.expm1(ll), 1e-9, 1.0))
            out = np.full((t1 - t0, Da + 1, Db + 1), np.log(0.5))
            out[:, :Da, :Db] = ll
            out = out * wt[t0:t1, None, None]
            return out if ka < kb else np.swapaxes(out, 1, 2)

        return Factor((min(ka, kb), max(ka, kb)), fn)

    def _event_factor(
        self,
        lat_a: DetectionLattice | None,
        lat_b: DetectionLattice,
        model: EventHMM,
        ka: int | None,
        kb: int,
        kq: int,
        w0: int,
        w_done: int | None = None,
    ) -> Factor:
        """Event HMM emission over (agent, patient, event state); from frame
        ``w_done`` on only the "after" state is allowed."""

        def fn(t0: int, t1: int) -> np.ndarray:
            pf = patient_features(lat_b, t0, t1)
            pair = pair_features(lat_a, lat_b, t0, t1) if lat_a is not None else None
            own = agent_features(lat_a, t0, t1) if lat_a is not None else None
            hid = np.ones((t1 - t0, lat_b.n_states), bool)
            hid[:, :-1] = lat_b.virtual[t0:t1] | ~lat_b.valid[t0:t1]
            hid_a = None
            if lat_a is not None:
                hid_a = np.ones((t1 - t0, lat_a.n_states), bool)
                hid_a[:, :-1] = lat_a.virtual[t0:t1] | ~lat_a.valid[t0:t1]
            ll = model.log_emission(pf, pair, own, hid, hid_a)  # (Tc, Sa|1, Sb, Q)
            if w0 > t0:
                # the event happens inside the window: it may be under way when the
                # window opens (its first core state: reaching, holding), no further
                ll[: min(w0, t1) - t0, ..., model.base_of >= 2] = -np.inf
            if w_done is not None and w_done < t1:
                ll[max(w_done, t0) - t0 :, ..., model.base_of < model.n_base - 1] = -np.inf
            if ka is None:
                return ll[:, 0]
            return ll if ka < kb else np.swapaxes(ll, 1, 2)

        axes = (kb, kq) if ka is None else (min(ka, kb), max(ka, kb), kq)
        return Factor(axes, fn)


def _const(arr: np.ndarray):
    def fn(t0: int, t1: int) -> np.ndarray:
        return arr[t0:t1]

    return fn
