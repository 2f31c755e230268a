"""Table 2 of the paper, measured: grounding time and stored state as the history grows.

Paper §3.5 compares three ways of keeping state while a person talks about a
tabletop over time, after ``t`` utterances:

* **no state keeping** — nothing is carried; at step t every past utterance is
  re-grounded *jointly* from the raw observations (L_0:t, Z_0:t).  Here: each
  utterance's referent distribution is recomputed by the sentence tracker over
  the detections, then a joint MAP over one referent variable per utterance,
  consistent with the facts the utterances assert (a command's "my snack" must be
  what an earlier statement called a snack).  The joint has o^t assignments; it
  is enumerated exactly up to ``joint_cap`` assignments; beyond that the least
  probable candidate of any variable is dropped, one at a time, until the
  product of the domains fits the cap (the cap and the counts are reported).  Time O(t C_w^{tΛ} Z^{C_Λ}): super-linear in t.
* **TGG** (the paper's) — the state is the fact belief K only
  (:class:`~tgg_cli.knowledge.FactState`); each step parses the current
  utterance, runs the sentence tracker over Z_0:t for the perceptual predicates
  it needs (lazy perception) and looks the fact predicates up in K; a statement
  updates K.  Time O(t C_w^Λ Z^{C_Λ}): linear in t (the tracker's lattice grows
  with the frames); storage O(Γ^F o t).
* **full state keeping** — no observations are kept; as each stretch of frames
  arrives, every perceptual predicate is evaluated over every object tuple and
  stored: unary attributes per object, binary relations per ordered object pair
  (and per object with the table / bin / robot), events per (human, object)
  pair.  Grounding an utterance is a lookup in those tables plus K.  Time
  O(C_w^Λ Z^{C_Λ}), independent of t; storage O(Γ^P o^{C_Λ C_w} t + Γ^F o t).

The scenario is synthetic (:mod:`tgg_cli.tracker.synthetic`): o objects, a
person performing one action every ``clip_seconds``, detections at 15 Hz, and an
utterance after each action, in a cycle of three: a statement about the object
just acted on ("The red cup that I picked up is my snack."), a second one, and
a command that either looks a fact up ("Pick up my snack.", about the statement
before last) or refers to the event ("Point at the green box that I slid.").  All three strategies use the
same parser, tracker and fact filter; only what they keep differs.
"""

from __future__ import annotations

import gc
import json
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from tgg_cli.atomic import atomic_path
from tgg_cli.errors import InputError, ParseError
from tgg_cli.knowledge import FactState
from tgg_cli.language.forms import (
    EVENTS,
    PERCEPTUAL,
    RELATIONS,
    Assertion,
    ParsedUtterance,
    Predicate,
    is_fact,
)
from tgg_cli.recording.types import FrameDetections, Utterance, WorldObject
from tgg_cli.scene import CAMERA_FPS

STRATEGIES = ("no_state", "tgg", "full_state")
SCENARIO_ACTIONS = ("PickUp", "Slide", "MoveToward", "MoveAwayFrom")
VERB_PHRASE = {
    "PickUp": "picked up",
    "Slide": "slid",
    "MoveToward": "moved toward you",
    "MoveAwayFrom": "moved away from you",
}
# facts the person teaches, as "... is my <noun>." and looked up as "Pick up my <noun>."
# (a fact noun alone gives a fact-only description: nothing perceptual to re-read)
FACT_NOUNS = (
    "snack",
    "drink",
    "lunch",
    "dessert",
    "breakfast",
    "tea",
    "medicine",
    "present",
    "toy",
    "gift",
    "dinner",
    "favourite",
)
FIXED = ("table", "bin", "robot")  # untracked symbols a relation may name
UNARY = ("Object", "Fruit", "Cup", "Box", "Can", "Red", "Green", "Yellow", "Small", "Large")


# ----------------------------------------------------------------------------- scenario
@dataclass
class Scenario:
    """A synthetic history: frames Z, the world's symbols, utterances L, the truth.

    frames : detections per frame, 15 Hz, from t = 0
    world : object symbols with their initial poses
    utterances : one after each action, at the end of its clip
    script : (action, target id, t_start, t_end) per clip
    truth : the object each utterance refers to
    kinds : "statement" | "command-fact" | "command-event" per utterance
    """

    frames: list[FrameDetections]
    world: list[WorldObject]
    utterances: list[Utterance]
    script: list[tuple[str, str, float, float]]
    truth: list[str]
    kinds: list[str]

    def frames_until(self, t: float) -> int:
        """Number of frames with time <= t."""
        times = np.fromiter((f.t for f in self.frames), float, len(self.frames))
        return int(np.searchsorted(times, t, side="right"))


def _description(o: WorldObject, world: Sequence[WorldObject]) -> str:
    """ "red cup", or "small red cup" when colour and class do not single it out."""
    words = [o.colour or "", o.cls]
    same = [w for w in world if w.cls == o.cls and w.colour == o.colour]
    if len(same) > 1 and o.size:
        words.insert(0, o.size)
    return " ".join(w for w in words if w)


def build_scenario(
    n_utterances: int = 10,
    *,
    n_objects: int = 5,
    seed: int = 0,
    clip_seconds: float = 3.0,
    fps: float = CAMERA_FPS,
) -> Scenario:
    """A person acts on the objects one after another and talks about it.

    The table is redrawn (seeded) until colour and class single out every object
    where that is possible.  Targets cycle through a random permutation of the
    objects, actions through :data:`SCENARIO_ACTIONS`; utterance k comes half a
    frame before clip k ends.
    """
    from tgg_cli.tracker.synthetic import generate_episode, random_world

    if n_utterances < 1:
        raise InputError(f"need at least one utterance, got {n_utterances}")
    if n_objects < 2:
        raise InputError(f"need at least two objects, got {n_objects}")
    rng = np.random.default_rng(seed)
    world = random_world(rng, n_objects)
    if len(world) < n_objects:
        raise InputError(f"cannot place {n_objects} objects on the table")
    for _ in range(100 if n_objects <= 8 else 0):  # prefer colour + class naming each object
        if len({(o.cls, o.colour) for o in world}) == len(world):
            break
        redraw = random_world(rng, n_objects)
        if len(redraw) == n_objects:
            world = redraw
    order = list(rng.permutation(n_objects))
    targets = [int(order[k % n_objects]) for k in range(n_utterances)]
    actions = [SCENARIO_ACTIONS[k % len(SCENARIO_ACTIONS)] for k in range(n_utterances)]
    ep = generate_episode(
        actions, seed=seed, world=world, targets=targets, clip_seconds=clip_seconds, fps=fps
    )
    utterances: list[Utterance] = []
    truth: list[str] = []
    kinds: list[str] = []
    asserted: list[tuple[int, str]] = []  # (fact index, object id) of past statements
    n_facts = 0
    for k, (action, oid, _t0, t1) in enumerate(ep.script):
        o = next(w for w in ep.world if w.id == oid)
        desc = _description(o, ep.world)
        t = t1 - 0.5 / fps
        if k % 3 < 2 or not asserted:
            f = n_facts % len(FACT_NOUNS)
            n_facts += 1
            text = f"The {desc} that I {VERB_PHRASE[action]} is my {FACT_NOUNS[f]}."
            asserted.append((f, oid))
            utterances.append(Utterance(t, text))
            truth.append(oid)
            kinds.append("statement")
        elif k % 6 == 2:
            f, ref = asserted[-2] if len(asserted) > 1 else asserted[-1]
            utterances.append(Utterance(t, f"Pick up my {FACT_NOUNS[f]}."))
            truth.append(ref)
            kinds.append("command-fact")
        else:
            utterances.append(Utterance(t, f"Point at the {desc} that I {VERB_PHRASE[action]}."))
            truth.append(oid)
            kinds.append("command-event")
    return Scenario(ep.frames, ep.world, utterances, ep.script, truth, kinds)


# ----------------------------------------------------------------------------- queries
@dataclass
class Query:
    """What one clause asks: the referent variable and the predicates that constrain it.

    var : the referent (a statement's subject, a command's target)
    perceptual : the clause's perceptual predicates (all variables)
    facts : fact predicates on ``var`` (looked up in K)
    asserts : facts the clause asserts of ``var``
    has_event : whether an event predicate is among the perceptual ones
    """

    mood: str
    var: str
    perceptual: list[Predicate]
    facts: list[Predicate]
    asserts: list[Assertion]
    has_event: bool


def clause_queries(parsed: ParsedUtterance) -> list[Query]:
    """One :class:`Query` per clause that has a referent."""
    out: list[Query] = []
    for c in parsed.clauses:
        if c.mood == "declarative" and c.asserts and c.asserts[0].args:
            var = c.asserts[0].args[0]
        elif c.mood == "imperative" and c.target:
            var = c.target[0]
        else:
            continue
        perceptual = [p for p in c.predicates if p.name in PERCEPTUAL]
        facts = [p for p in c.predicates if is_fact(p.name) and p.args == (var,)]
        asserts = [a for a in c.asserts if a.args[:1] == (var,)]
        out.append(
            Query(
                c.mood, var, perceptual, facts, asserts, any(p.name in EVENTS for p in perceptual)
            )
        )
    return out


def _normalise(scores: np.ndarray) -> np.ndarray:
    """Softmax of log-scores, shape (n_objects,); uniform if all are -inf."""
    s = np.asarray(scores, float)
    if not np.isfinite(s).any():
        return np.full(s.shape, 1.0 / max(1, s.size))
    p = np.exp(s - s[np.isfinite(s)].max())
    return p / p.sum()


def _with_facts(
    d: np.ndarray, facts: list[Predicate], state: FactState, ids: list[str]
) -> np.ndarray:
    """Perceptual referent distribution times the fact beliefs, renormalised."""
    m = d / d.max() if d.max() > 0 else d.copy()
    for p in facts:
        b = state.belief(p.name, ids)
        bv = np.array([b[o] for o in ids])
        m = m * ((1.0 - bv) if p.negated else bv)
    z = m.sum()
    return m / z if z > 0 else m


# ----------------------------------------------------------------------------- strategies
class LazyPerception:
    """The sentence tracker run over Z_0:t for one query (shared by no-state and TGG).

    static_window : s before the utterance over which a description without an
        event is tracked (as :class:`tgg_cli.grounding.TemporalGrounder` does)
    """

    def __init__(self, tracker: Any, world: list[WorldObject], static_window: float = 1.0) -> None:
        self.tracker = tracker
        self.world = world
        self.ids = [o.id for o in world]
        self.static_window = static_window

    def lattice(self, frames: Sequence[FrameDetections]):
        from tgg_cli.tracker.lattice import DetectionLattice

        return DetectionLattice.from_frames(frames, self.tracker.velocity_lag)

    def distribution(self, lat: Any, q: Query, t: float) -> np.ndarray:
        """P(o is the referent of q.var) from perception alone, shape (n_objects,)."""
        n = len(self.ids)
        if not q.perceptual:
            return np.full(n, 1.0 / n)
        t0 = float(lat.t[0]) if q.has_event else max(float(lat.t[0]), t - self.static_window)
        res = self.tracker.ground(lat, q.perceptual, self.world, window=(t0, t))
        d = res.distributions.get(q.var) or {}
        v = np.array([float(d.get(o, 0.0)) for o in self.ids])
        return v / v.sum() if v.sum() > 0 else np.full(n, 1.0 / n)


class TGGStrategy:
    """The paper's middle column: K carried, perception re-read lazily over Z_0:t."""

    name = "tgg"

    def __init__(
        self, perception: LazyPerception, parser: Callable[[str], ParsedUtterance]
    ) -> None:
        self.perception = perception
        self.parser = parser
        self.state_ = FactState()

    def step(self, frames: Sequence[FrameDetections], utterance: Utterance) -> str | None:
        """Ground the current utterance; returns its referent (an object id)."""
        ids = self.perception.ids
        lat = self.perception.lattice(frames)
        referent = None
        for q in clause_queries(self.parser(utterance.text)):
            d = self.perception.distribution(lat, q, utterance.t)
            r = _with_facts(d, q.facts, self.state_, ids)
            for a in q.asserts:
                self.state_.update(
                    a.name, dict(zip(ids, r.tolist(), strict=True)), negated=a.negated
                )
            referent = ids[int(np.argmax(r))] if r.sum() > 0 else None
        return referent

    def state_size(self) -> tuple[int, int]:
        """(bytes, entries) of the state carried to the next step: K."""
        facts = self.state_.facts()
        return _json_bytes(self.state_.to_json()), sum(len(t) for t in facts.values())


class NoStateStrategy:
    """The paper's first column: nothing kept; every past utterance re-grounded jointly.

    joint_cap : most joint assignments enumerated per step
    reliability : α of a statement, as in :class:`FactState`, for the fact terms
    """

    name = "no_state"

    def __init__(
        self,
        perception: LazyPerception,
        parser: Callable[[str], ParsedUtterance],
        joint_cap: int = 500_000,
        reliability: float = 0.95,
        chunk: int = 65_536,
    ) -> None:
        if joint_cap < 1:
            raise InputError(f"joint_cap must be at least 1, got {joint_cap}")
        self.perception = perception
        self.parser = parser
        self.joint_cap = joint_cap
        self.reliability = reliability
        self.chunk = chunk
        self.last_enumerated_ = 0
        self.last_joint_size_ = 0
        self.last_joint_ms_ = 0.0
        self.last_assignment_: list[str] = []

    def step(self, frames: Sequence[FrameDetections], history: Sequence[Utterance]) -> str | None:
        """Re-ground L_0:t jointly over Z_0:t; returns the current utterance's referent."""
        lat = self.perception.lattice(frames)
        logp: list[np.ndarray] = []
        queries: list[Query] = []
        for u in history:
            for q in clause_queries(self.parser(u.text)):
                d = self.perception.distribution(lat, q, u.t)
                logp.append(np.log(np.clip(d, 1e-300, 1.0)))
                queries.append(q)
        if not queries:
            return None
        c0 = time.process_time()
        best = self.joint_map(logp, queries)
        self.last_joint_ms_ = 1000.0 * (time.process_time() - c0)
        self.last_assignment_ = [self.perception.ids[i] for i in best]
        return self.last_assignment_[-1]

    def joint_map(self, logp: list[np.ndarray], queries: list[Query]) -> list[int]:
        """argmax over a = (a_1..a_V) of sum_v log P_v(a_v) + sum of fact terms.

        logp : V arrays, shape (n_objects,) — each variable's perceptual log-probability
        A command's fact predicate σ on a_s scores log b, where b is the belief a
        Bayes filter with reliability α gives σ(a_s) after the earlier statements
        that asserted σ of their own referents a_r (b = ½ when none did).
        """
        V = len(logp)
        n = logp[0].size
        order = [np.argsort(-lp, kind="stable") for lp in logp]
        sizes = [n] * V
        self.last_joint_size_ = n**V
        while math.prod(sizes) > self.joint_cap:  # cut the least probable candidate
            open_ = [i for i in range(V) if sizes[i] > 1]
            if not open_:
                break
            v = min(open_, key=lambda i: (logp[i][order[i][sizes[i] - 1]], -i))
            sizes[v] -= 1
        domains = [order[v][: sizes[v]] for v in range(V)]
        total = math.prod(sizes)
        self.last_enumerated_ = total
        llr = math.log(self.reliability / (1.0 - self.reliability))
        terms: list[tuple[int, bool, list[tuple[int, float]]]] = []
        for s, q in enumerate(queries):
            for p in q.facts:
                src = [
                    (r, -1.0 if a.negated else 1.0)
                    for r in range(s)
                    for a in queries[r].asserts
                    if a.name == p.name
                ]
                terms.append((s, p.negated, src))
        best_score, best_idx = -np.inf, 0
        for start in range(0, total, self.chunk):
            idx = np.arange(start, min(total, start + self.chunk))
            A = np.empty((idx.size, V), np.int64)
            rest = idx.copy()
            for v in range(V - 1, -1, -1):
                A[:, v] = domains[v][rest % sizes[v]]
                rest //= sizes[v]
            score = np.zeros(idx.size)
            for v in range(V):
                score += logp[v][A[:, v]]
            for s, negated, src in terms:
                c = np.zeros(idx.size)
                for r, sign in src:
                    c += sign * (A[:, r] == A[:, s])
                lb = -np.logaddexp(0.0, -c * llr)  # log sigmoid(c * llr)
                lnb = -np.logaddexp(0.0, c * llr)
                score += lnb if negated else lb
            i = int(np.argmax(score))
            if score[i] > best_score:
                best_score, best_idx = float(score[i]), start + i
        out = []
        rest_i = best_idx
        for v in range(V - 1, -1, -1):
            out.append(int(domains[v][rest_i % sizes[v]]))
            rest_i //= sizes[v]
        return out[::-1]

    def state_size(self) -> tuple[int, int]:
        """Nothing is carried between steps."""
        return 0, 0


class FullStateStrategy:
    """The paper's last column: every perceptual predicate over every tuple, eagerly.

    As each stretch of frames arrives (:meth:`observe`), it evaluates and stores,
    per stretch: every unary attribute of :data:`UNARY` per object (summed
    log-probability of the detections associated with it), every relation of
    ``RELATIONS`` per ordered object pair and per (object, fixed symbol), and
    every event per (human, object) pair (the sentence tracker over the stretch,
    tied to the objects' tracked poses at its start: the log-likelihood ratio of
    "the person <event> o" against "o is there, nothing happens to it").  The
    frames are then dropped.  Grounding (:meth:`step`) reads those tables (running
    maxima of the events, running means of the attributes, the latest relations)
    and K.

    gate : m, farthest a detection may be from an object's last pose to be its
    appearance_weight : weight of class disagreement in the association cost
    relation_weight : weight of a stored relation's log-score in a lookup
    """

    name = "full_state"

    def __init__(
        self,
        tracker: Any,
        world: list[WorldObject],
        parser: Callable[[str], ParsedUtterance],
        gate: float = 0.12,
        appearance_weight: float = 0.15,
        relation_weight: float = 5.0,
    ) -> None:
        self.tracker = tracker
        self.world = world
        self.parser = parser
        self.ids = [o.id for o in world]
        self.gate = gate
        self.appearance_weight = appearance_weight
        self.relation_weight = relation_weight
        self.events = sorted(n for n in tracker.events if n in EVENTS)
        self.poses_ = np.array([o.position for o in world], float)  # (O, 3)
        self.unseen_s_ = np.zeros(len(world))  # s since last seen
        self.segments_: list[dict[str, Any]] = []
        n = len(self.ids)
        self.event_max_ = {e: np.full(n, -np.inf) for e in self.events}
        self.unary_sum_ = {u: np.zeros(n) for u in UNARY}
        self.n_frames_ = 0
        self.relation_now_: dict[str, np.ndarray] = {}
        self.state_ = FactState()

    # -- eager perception ------------------------------------------------------------
    def observe(self, frames: Sequence[FrameDetections]) -> None:
        """Evaluate every perceptual predicate over every tuple on a new stretch."""
        from tgg_cli.tracker.lattice import DetectionLattice
        from tgg_cli.tracker.predicates import attribute_log_prob, fixed_box, relation_log_score

        if not frames:
            return
        lat = DetectionLattice.from_frames(frames, self.tracker.velocity_lag)
        assoc, start = self._associate(lat)  # (T, O) detection index or -1
        seg_world = [
            replace(o, position=tuple(float(x) for x in start[j])) for j, o in enumerate(self.world)
        ]
        seg: dict[str, Any] = {
            "t0": float(lat.t[0]),
            "t1": float(lat.t[-1]),
            "event": {},
            "unary": {},
            "relation": {},
            "pose": {},
        }
        # events over (human, object) pairs: the log-likelihood ratio of "the person
        # <event> o" against "o is there and nothing happened to it", per object
        llr = {e: np.full(len(self.ids), -np.inf) for e in self.events}
        for j, o in enumerate(self.world):
            attrs = _attributes(o)
            base = self.tracker.ground(lat, [Predicate("Human", ("x",)), *attrs], seg_world)
            b = base.scores.get("y", {}).get(o.id, -np.inf)
            for e in self.events:
                form = [Predicate("Human", ("x",)), Predicate(e, ("x", "y"), "past"), *attrs]
                res = self.tracker.ground(lat, form, seg_world)
                llr[e][j] = res.scores.get("y", {}).get(o.id, -np.inf) - b
        for e in self.events:
            self.event_max_[e] = np.maximum(self.event_max_[e], llr[e])
            seg["event"][e] = dict(zip(self.ids, llr[e].tolist(), strict=True))
        T = lat.n_frames
        for u in UNARY:  # unary attributes per object
            lp = attribute_log_prob(lat, u)  # (T, D)
            rows = np.arange(T)[:, None].repeat(len(self.ids), 1)
            v = np.where(assoc >= 0, lp[rows, np.maximum(assoc, 0)], math.log(0.5)).sum(0)
            self.unary_sum_[u] += v
            seg["unary"][u] = dict(zip(self.ids, v.tolist(), strict=True))
        self.n_frames_ += T
        # relations per ordered pair, at the stretch's end (objects' extents from the world)
        ext = np.array([o.extent for o in self.world], float)
        a = {"centre": self.poses_[:, None, :], "extent": ext[:, None, :]}
        b = {"centre": self.poses_[None, :, :], "extent": ext[None, :, :]}
        fixed = [fixed_box(s) for s in FIXED]
        fc = np.array([f["centre"] for f in fixed])[None]
        fe = np.array([f["extent"] for f in fixed])[None]
        self.relation_now_ = {}
        for r in sorted(RELATIONS):
            pair = relation_log_score(r, a, b, self.tracker.relation_scale)  # (O, O)
            with_fixed = relation_log_score(
                r, a, {"centre": fc, "extent": fe}, self.tracker.relation_scale
            )  # (O, F)
            self.relation_now_[r] = np.concatenate([pair, with_fixed], axis=1)
            table = {}
            for i, oi in enumerate(self.ids):
                for j, oj in enumerate(self.ids):
                    if i != j:
                        table[f"{oi}|{oj}"] = float(pair[i, j])
                for j, s in enumerate(FIXED):
                    table[f"{oi}|{s}"] = float(with_fixed[i, j])
            seg["relation"][r] = table
        seg["pose"] = {
            o: [round(float(x), 4) for x in self.poses_[j]] for j, o in enumerate(self.ids)
        }
        self.segments_.append(seg)

    def _associate(self, lat: Any) -> tuple[np.ndarray, np.ndarray]:
        """Greedy frame-to-frame association of detections to objects; updates poses.

        An object unseen for a while may be re-acquired farther away (its gate
        grows by ``gate`` per second unseen, up to 3 ``gate``).  Returns the
        detection each object took per frame, shape (T, O), -1 = none, and the
        objects' poses after the first frame, shape (O, 3).
        """
        from tgg_cli.recording.types import DETECTOR_CLASSES

        T, n_obj = lat.n_frames, len(self.ids)
        cls_idx = np.array(
            [DETECTOR_CLASSES.index(o.cls) if o.cls in DETECTOR_CLASSES else 0 for o in self.world]
        )
        out = np.full((T, n_obj), -1, np.int64)
        start = self.poses_.copy()
        for t in range(T):
            valid = np.flatnonzero(lat.valid[t])
            if valid.size:
                c = lat.centre[t, valid]  # (n, 3)
                dist = np.linalg.norm(self.poses_[:, None, :] - c[None], axis=-1)  # (O, n)
                agree = lat.cls[t, valid][:, cls_idx].T  # (O, n)
                cost = dist + self.appearance_weight * (1.0 - agree)
                gate = np.minimum(self.gate * (1.0 + self.unseen_s_), 3.0 * self.gate)
                cost[dist > gate[:, None]] = np.inf
                taken: set[int] = set()
                for flat in np.argsort(cost, axis=None):
                    i, j = divmod(int(flat), valid.size)
                    if not np.isfinite(cost[i, j]):
                        break
                    if out[t, i] >= 0 or j in taken:
                        continue
                    out[t, i] = int(valid[j])
                    taken.add(j)
                    self.poses_[i] = c[j]
            dt = float(lat.t[t] - lat.t[t - 1]) if t else 1.0 / CAMERA_FPS
            self.unseen_s_ = np.where(out[t] >= 0, 0.0, self.unseen_s_ + dt)
            if t == 0:
                start = self.poses_.copy()
        return out, start

    # -- grounding: a lookup --------------------------------------------------------------
    def scores(self, q: Query) -> np.ndarray:
        """Log-score of every object as q.var, from the stored tables, shape (n_objects,)."""
        n = len(self.ids)
        per_frame = {u: s / max(1, self.n_frames_) for u, s in self.unary_sum_.items()}
        ref_frames = self.n_frames_ / max(1, len(self.segments_))

        def unary(v: str) -> np.ndarray:
            s = np.zeros(n)
            for p in q.perceptual:
                if p.args != (v,) or p.name not in per_frame:
                    continue
                m = per_frame[p.name]
                if p.negated:
                    m = np.log(np.clip(-np.expm1(m), 1e-9, 1.0))
                s += ref_frames * m
            return s

        s = unary(q.var)
        humans = {p.args[0] for p in q.perceptual if p.name == "Human"}
        fixed_of = {
            p.args[0]: p.name.lower() for p in q.perceptual if p.name in ("Table", "Bin", "Robot")
        }
        for p in q.perceptual:
            if (
                p.name in self.event_max_
                and len(p.args) == 2
                and p.args[1] == q.var
                and p.args[0] in humans
            ):
                s = s + self.event_max_[p.name]
            elif p.name in self.relation_now_ and len(p.args) == 2 and q.var in p.args:
                rel = self.relation_now_[p.name]  # (O, O + F)
                other = p.args[1] if p.args[0] == q.var else p.args[0]
                if other in fixed_of:
                    col = n + FIXED.index(fixed_of[other])
                    s = s + self.relation_weight * rel[:, col]
                else:
                    pair = rel[:, :n] if p.args[0] == q.var else rel[:, :n].T
                    pair = np.where(np.eye(n, dtype=bool), -np.inf, pair)
                    s = s + (self.relation_weight * pair + unary(other)[None]).max(axis=1)
        return s

    def step(self, utterance: Utterance) -> str | None:
        """Ground the current utterance from the stored state; returns its referent."""
        referent = None
        for q in clause_queries(self.parser(utterance.text)):
            d = (
                _normalise(self.scores(q))
                if q.perceptual
                else np.full(len(self.ids), 1.0 / len(self.ids))
            )
            r = _with_facts(d, q.facts, self.state_, self.ids)
            for a in q.asserts:
                self.state_.update(
                    a.name, dict(zip(self.ids, r.tolist(), strict=True)), negated=a.negated
                )
            referent = self.ids[int(np.argmax(r))] if r.sum() > 0 else None
        return referent

    def state_size(self) -> tuple[int, int]:
        """(bytes, entries): every stored perceptual grounding (Γ^P) plus K (Γ^F)."""
        doc = {"perceptual": self.segments_, "facts": self.state_.to_json()}
        entries = sum(
            len(tab)
            for seg in self.segments_
            for key in ("event", "unary", "relation")
            for tab in seg[key].values()
        )
        entries += sum(len(t) for t in self.state_.facts().values())
        return _json_bytes(doc), entries

    def n_tuples(self) -> int:
        """Object tuples evaluated per stretch: objects, ordered pairs, pairs with the
        fixed symbols, (human, object) pairs."""
        o = len(self.ids)
        return o + o * (o - 1) + o * len(FIXED) + o


def _attributes(o: WorldObject, var: str = "y") -> list[Predicate]:
    """The world model's class, colour and size of an object as predicates on ``var``."""
    cls = {"fruit": "Fruit", "cup": "Cup", "box": "Box", "can": "Can"}.get(o.cls, "Object")
    out = [Predicate(cls, (var,))]
    if o.colour:
        out.append(Predicate(o.colour.capitalize(), (var,)))
    if o.size:
        out.append(Predicate(o.size.capitalize(), (var,)))
    return out


def _json_bytes(doc: Any) -> int:
    return len(json.dumps(doc, separators=(",", ":")).encode())


# ----------------------------------------------------------------------------- benchmark
@dataclass
class ScalingResult:
    """Per step t = 1..N: time [ms] and stored state per strategy, plus the fits."""

    t: list[int]
    ms: dict[str, list[float]]  # CPU time [ms] (the machine may be shared)
    wall_ms: dict[str, list[float]]  # wall-clock time [ms]
    state_bytes: dict[str, list[int]]
    state_entries: dict[str, list[int]]
    retained_bytes: dict[str, list[int]]  # raw observations kept (L, Z) per strategy
    update_ms: list[float]  # full state: eager evaluation of each stretch
    referents: dict[str, list[str | None]]
    truth: list[str]
    utterances: list[str]
    joint_enumerated: list[int]
    joint_size: list[int]
    joint_cap: int
    joint_ms: list[float]  # no state: the joint MAP's share of ms
    tuples: dict[str, list[int]]  # storage vs tuples sweep (full state)
    slopes: dict[str, float]
    checks: dict[str, bool]
    config: dict[str, Any]
    plot: str | None = None
    notes: list[str] = field(default_factory=list)

    def uncapped_ms(self) -> list[float]:
        """No state: the time each step would take with the whole joint enumerated,
        extrapolated from the measured cost per assignment (= ``ms`` where uncapped)."""
        return [
            m - j + j * size / max(1, n)
            for m, j, size, n in zip(
                self.ms["no_state"],
                self.joint_ms,
                self.joint_size,
                self.joint_enumerated,
                strict=True,
            )
        ]

    def to_json(self) -> dict[str, Any]:
        def strat(s: str) -> dict[str, Any]:
            d: dict[str, Any] = {
                "ms": [round(x, 3) for x in self.ms[s]],
                "wall_ms": [round(x, 3) for x in self.wall_ms[s]],
                "state_bytes": self.state_bytes[s],
                "state_entries": self.state_entries[s],
                "retained_bytes": self.retained_bytes[s],
                "referents": self.referents[s],
                "accuracy": _accuracy(self.referents[s], self.truth),
            }
            if s == "full_state":
                d["update_ms"] = [round(x, 3) for x in self.update_ms]
            if s == "no_state":
                d["joint_enumerated"] = self.joint_enumerated
                d["joint_size"] = self.joint_size
                d["joint_cap"] = self.joint_cap
                d["joint_ms"] = [round(x, 3) for x in self.joint_ms]
                d["uncapped_ms_estimate"] = [round(x, 1) for x in self.uncapped_ms()]
            return d

        return {
            "t": self.t,
            **{s: strat(s) for s in STRATEGIES},
            "truth": self.truth,
            "utterances": self.utterances,
            "tuples": self.tuples,
            "slopes": self.slopes,
            "checks": self.checks,
            "config": self.config,
            "plot": self.plot,
            "notes": self.notes,
        }


def _accuracy(refs: Sequence[str | None], truth: Sequence[str]) -> float:
    return round(sum(r == g for r, g in zip(refs, truth, strict=True)) / max(1, len(truth)), 4)


def loglog_slope(x: Sequence[float], y: Sequence[float]) -> float:
    """Least-squares slope of log y against log x (points with y <= 0 left out)."""
    xa, ya = np.asarray(x, float), np.asarray(y, float)
    ok = (xa > 0) & (ya > 0)
    if ok.sum() < 2:
        return float("nan")
    return float(np.polyfit(np.log(xa[ok]), np.log(ya[ok]), 1)[0])


def linear_r2(x: Sequence[float], y: Sequence[float]) -> float:
    """R² of the least-squares line y = a + b x."""
    xa, ya = np.asarray(x, float), np.asarray(y, float)
    if xa.size < 3 or np.ptp(ya) == 0:
        return float("nan")
    b, a = np.polyfit(xa, ya, 1)
    res = ya - (a + b * xa)
    return float(1.0 - (res**2).sum() / ((ya - ya.mean()) ** 2).sum())


def run_scaling(
    n_utterances: int = 12,
    *,
    n_objects: int = 5,
    seed: int = 0,
    joint_cap: int = 500_000,
    repeats: int = 3,
    tuple_objects: Sequence[int] = (3, 4, 5, 6, 8),
    tuple_utterances: int = 3,
    tracker: Any = None,
    parser: Callable[[str], ParsedUtterance] | None = None,
    log: Callable[[str], None] | None = None,
) -> ScalingResult:
    """Run the three strategies of Table 2 over one synthetic history.

    n_utterances : N, the history length (t = 1..N)
    n_objects : o, objects on the table
    joint_cap : most joint assignments the no-state strategy enumerates per step
    repeats : passes over the whole history; each step's time is the minimum
    Times are the process's CPU time (``time.process_time``), which a machine
    shared with other jobs disturbs less than the wall clock (also reported).
    tuple_objects : object counts of the storage-vs-tuples sweep (full state)
    tuple_utterances : history length of each sweep scenario
    tracker, parser : the factors (shipped sentence tracker, tgg parser when None)
    log : progress callback (one line per message)
    """
    if repeats < 1:
        raise InputError(f"repeats must be at least 1, got {repeats}")
    if tracker is None:
        from tgg_cli.tracker import SentenceTracker

        tracker = SentenceTracker.load()
    if parser is None:
        from tgg_cli.language import parse as parser
    say = log or (lambda _m: None)
    sc = build_scenario(n_utterances, n_objects=n_objects, seed=seed)
    sweeps = [build_scenario(tuple_utterances, n_objects=o, seed=seed) for o in tuple_objects]
    for u in sc.utterances:  # fail early, with the sentence, on a bad parse
        try:
            if not clause_queries(parser(u.text)):
                raise InputError(f"scenario utterance without a referent: {u.text!r}")
        except ParseError as e:
            raise InputError(f"scenario utterance does not parse: {u.text!r} ({e})") from None
    ends = [sc.frames_until(u.t) for u in sc.utterances]
    starts = [0] + ends[:-1]
    frame_bytes = np.cumsum([_json_bytes(f.to_json()) for f in sc.frames])
    text_bytes = np.cumsum([len(u.text.encode()) for u in sc.utterances])
    N = len(sc.utterances)
    ms = {s: [math.inf] * N for s in STRATEGIES}  # CPU time of the process
    wall_ms = {s: [math.inf] * N for s in STRATEGIES}  # wall clock
    update_ms = [math.inf] * N
    sizes: dict[str, list[tuple[int, int]]] = {s: [] for s in STRATEGIES}
    refs: dict[str, list[str | None]] = {s: [] for s in STRATEGIES}
    enumerated: list[int] = []
    joint_size: list[int] = []
    joint_ms = [math.inf] * N
    # warm-up: imports, numpy code paths; every sentence parsed once, so that the
    # parser's cache makes parsing cost the same (nothing) for the three strategies
    for u in sc.utterances:
        parser(u.text)
    warm = LazyPerception(tracker, sc.world)
    for q in clause_queries(parser(sc.utterances[0].text)):
        warm.distribution(warm.lattice(sc.frames[: ends[0]]), q, sc.utterances[0].t)
    for rep in range(repeats):
        say(f"pass {rep + 1}/{repeats}: {N} utterances, {len(sc.world)} objects, {ends[-1]} frames")
        perception = LazyPerception(tracker, sc.world)
        tgg = TGGStrategy(perception, parser)
        nost = NoStateStrategy(
            perception, parser, joint_cap=joint_cap, reliability=tgg.state_.reliability
        )
        full = FullStateStrategy(tracker, sc.world, parser)
        for k, u in enumerate(sc.utterances):
            z = sc.frames[: ends[k]]  # Z_0:t, as it has arrived
            gc.collect()
            gc.disable()  # no collector pauses inside a timing
            c0, w0 = time.process_time(), time.perf_counter()
            r_ns = nost.step(z, sc.utterances[: k + 1])
            c1, w1 = time.process_time(), time.perf_counter()
            r_tgg = tgg.step(z, u)
            c2, w2 = time.process_time(), time.perf_counter()
            full.observe(sc.frames[starts[k] : ends[k]])
            c3, w3 = time.process_time(), time.perf_counter()
            r_full = full.step(u)
            c4, w4 = time.process_time(), time.perf_counter()
            gc.enable()
            for s, dt, dw in (
                ("no_state", c1 - c0, w1 - w0),
                ("tgg", c2 - c1, w2 - w1),
                ("full_state", c4 - c3, w4 - w3),
            ):
                ms[s][k] = min(ms[s][k], 1000.0 * dt)
                wall_ms[s][k] = min(wall_ms[s][k], 1000.0 * dw)
            update_ms[k] = min(update_ms[k], 1000.0 * (c3 - c2))
            joint_ms[k] = min(joint_ms[k], nost.last_joint_ms_)
            if rep == 0:
                for s, r in (("no_state", r_ns), ("tgg", r_tgg), ("full_state", r_full)):
                    refs[s].append(r)
                for s, strat in (("no_state", nost), ("tgg", tgg), ("full_state", full)):
                    sizes[s].append(strat.state_size())
                enumerated.append(nost.last_enumerated_)
                joint_size.append(nost.last_joint_size_)
                say(
                    f"t={k + 1:2d} {u.text!r}: no-state {ms['no_state'][k]:.0f} ms, "
                    f"TGG {ms['tgg'][k]:.0f} ms, full {ms['full_state'][k]:.1f} ms"
                )
    retained = {
        "no_state": [int(frame_bytes[e - 1] + text_bytes[k]) for k, e in enumerate(ends)],
        "tgg": [int(frame_bytes[e - 1]) for e in ends],
        "full_state": [0] * N,
    }
    # storage against the number of object tuples (full state), a few table sizes
    tuples: dict[str, list[int]] = {
        "objects": [],
        "tuples": [],
        "full_state_bytes": [],
        "tgg_bytes": [],
    }
    for o, sw in zip(tuple_objects, sweeps, strict=True):
        say(f"storage sweep: {o} objects")
        e_sw = [sw.frames_until(u.t) for u in sw.utterances]
        fs = FullStateStrategy(tracker, sw.world, parser)
        tg = TGGStrategy(LazyPerception(tracker, sw.world), parser)
        a = 0
        for k, u in enumerate(sw.utterances):
            fs.observe(sw.frames[a : e_sw[k]])
            fs.step(u)
            tg.step(sw.frames[: e_sw[k]], u)
            a = e_sw[k]
        tuples["objects"].append(o)
        tuples["tuples"].append(fs.n_tuples())
        tuples["full_state_bytes"].append(fs.state_size()[0])
        tuples["tgg_bytes"].append(tg.state_size()[0])
    ts = list(range(1, N + 1))
    late = (N - 1) // 2
    events = [any(q.has_event for q in clause_queries(parser(u.text))) for u in sc.utterances]
    state_bytes = {s: [b for b, _ in sizes[s]] for s in STRATEGIES}
    state_entries = {s: [e for _, e in sizes[s]] for s in STRATEGIES}
    slopes = {
        "no_state_ms_vs_t": loglog_slope(ts, ms["no_state"]),
        "tgg_ms_vs_t": loglog_slope(ts, ms["tgg"]),
        "full_state_ms_vs_t": loglog_slope(ts, ms["full_state"]),
        "full_state_update_ms_vs_t": loglog_slope(ts, update_ms),
        "tgg_bytes_vs_t": loglog_slope(ts, state_bytes["tgg"]),
        "full_state_bytes_vs_t": loglog_slope(ts, state_bytes["full_state"]),
        "full_state_bytes_vs_tuples": loglog_slope(tuples["tuples"], tuples["full_state_bytes"]),
        "tgg_ms_linear_r2": linear_r2(ts, ms["tgg"]),
        # the later half of the history, where constant overheads matter least
        "no_state_ms_vs_t_late": loglog_slope(ts[late:], ms["no_state"][late:]),
        # the steps that read the whole past (an event to find), where the bounds bite
        "no_state_event_ms_vs_t": loglog_slope(
            [t for t in ts if events[t - 1]],
            [m for m, e in zip(ms["no_state"], events, strict=True) if e],
        ),
        "tgg_event_ms_vs_t": loglog_slope(
            [t for t in ts if events[t - 1]],
            [m for m, e in zip(ms["tgg"], events, strict=True) if e],
        ),
    }
    slopes = {k: round(v, 3) if math.isfinite(v) else float("nan") for k, v in slopes.items()}
    checks = {
        "tgg_linear_in_t": bool(0.6 <= slopes["tgg_event_ms_vs_t"] <= 1.3),
        "no_state_superlinear": bool(
            slopes["no_state_ms_vs_t_late"] >= 1.5
            and slopes["no_state_ms_vs_t_late"] > slopes["tgg_event_ms_vs_t"] + 0.4
        ),
        "full_state_grounding_flat": bool(slopes["full_state_ms_vs_t"] < 0.5),
        "full_state_storage_linear_in_t": bool(0.8 <= slopes["full_state_bytes_vs_t"] <= 1.2),
        "full_state_storage_grows_with_tuples": bool(slopes["full_state_bytes_vs_tuples"] >= 0.8),
        "storage_order": bool(
            all(
                f > g >= 0
                for f, g in zip(state_bytes["full_state"], state_bytes["tgg"], strict=True)
            )
        ),
    }
    notes = [
        f"no-state joint: one referent variable per utterance, exact up to {joint_cap} "
        "assignments, then the least probable candidates dropped until it fits"
    ]
    capped = [k + 1 for k in range(N) if enumerated[k] < joint_size[k]]
    if capped:
        notes.append(f"no-state joint capped at t = {capped[0]}..{capped[-1]}")
    config = {
        "n_utterances": N,
        "n_objects": len(sc.world),
        "seed": seed,
        "repeats": repeats,
        "frames": ends[-1],
        "fps": CAMERA_FPS,
        "joint_cap": joint_cap,
        "tuple_objects": list(tuple_objects),
        "tuple_utterances": tuple_utterances,
    }
    return ScalingResult(
        ts,
        ms,
        wall_ms,
        state_bytes,
        state_entries,
        retained,
        update_ms,
        refs,
        sc.truth,
        [u.text for u in sc.utterances],
        enumerated,
        joint_size,
        joint_cap,
        joint_ms,
        tuples,
        slopes,
        checks,
        config,
        notes=notes,
    )


# ----------------------------------------------------------------------------- plot
def _fmt_slope(v: float) -> str:
    return f"{v:.2f}".replace("-0.00", "0.00")


def plot_scaling(result: ScalingResult, path: str | Path) -> Path:
    """Write a PNG: time vs t, state size vs t, full-state storage vs tuples.

    Written atomically (temp file + rename); returns the path.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker

    path = Path(path)
    labels = {
        "no_state": "no state keeping",
        "tgg": "TGG (facts only)",
        "full_state": "full state keeping",
    }
    colours = {"no_state": "tab:red", "tgg": "tab:blue", "full_state": "tab:green"}
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.2))
    t = result.t
    ax = axes[0]
    for s in STRATEGIES:
        ax.plot(
            t,
            result.ms[s],
            "o-",
            color=colours[s],
            label=f"{labels[s]} (slope {_fmt_slope(result.slopes[s + '_ms_vs_t'])})",
        )
    capped = [k for k in range(len(t)) if result.joint_enumerated[k] < result.joint_size[k]]
    if capped:
        k0 = max(0, capped[0] - 1)
        ax.plot(
            t[k0:],
            result.uncapped_ms()[k0:],
            "o--",
            color=colours["no_state"],
            alpha=0.45,
            mfc="none",
            label="no state, whole joint (extrapolated)",
        )
    ax.plot(
        t,
        result.update_ms,
        "x--",
        color=colours["full_state"],
        alpha=0.6,
        label="full state: eager update per stretch",
    )
    tt = np.asarray(t, float)
    for s, power, style in (("tgg", 1, ":"), ("no_state", 2, "-.")):
        ax.plot(
            tt,
            result.ms[s][-1] * (tt / tt[-1]) ** power,
            style,
            color="0.55",
            lw=1,
            label=f"guide ∝ t{'²' if power == 2 else ''}",
        )
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xticks([x for x in t if x in (1, 2, 3, 4, 6, 8, 12, 16, 24, 32)])
    ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("utterances t")
    ax.set_ylabel("CPU time per step [ms]")
    ax.set_title("Grounding time (log-log)")
    ax.legend(fontsize=7.5, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    ax.grid(True, which="both", alpha=0.3)
    ax = axes[1]
    for s in ("tgg", "full_state"):
        ax.plot(t, result.state_bytes[s], "o-", color=colours[s], label=f"{labels[s]} state")
    ax.plot(
        t,
        result.retained_bytes["no_state"],
        "s:",
        color="tab:gray",
        label="raw observations kept (no state: L, Z; TGG: Z)",
    )
    ax.set_yscale("log")
    ax.set_xticks(t)
    ax.set_xlabel("utterances t")
    ax.set_ylabel("bytes (JSON)")
    ax.set_title("Stored state (no state keeping stores none)")
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    ax.grid(True, which="both", alpha=0.3)
    ax = axes[2]
    tu = result.tuples
    ax.plot(
        tu["tuples"],
        tu["full_state_bytes"],
        "o-",
        color=colours["full_state"],
        label=f"full state (slope {_fmt_slope(result.slopes['full_state_bytes_vs_tuples'])})",
    )
    ax.plot(tu["tuples"], tu["tgg_bytes"], "o-", color=colours["tgg"], label="TGG state")
    for x, y, o in zip(tu["tuples"], tu["full_state_bytes"], tu["objects"], strict=True):
        ax.annotate(f"o={o}", (x, y), textcoords="offset points", xytext=(4, -10), fontsize=8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xticks(tu["tuples"])
    ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("object tuples per stretch (o + o(o-1) + 3o + o)")
    ax.set_ylabel(f"bytes after {result.config['tuple_utterances']} utterances")
    ax.set_title("Storage vs object tuples")
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    ax.grid(True, which="both", alpha=0.3)
    fig.suptitle(
        f"Table 2 measured: {result.config['n_objects']} objects, "
        f"{result.config['frames']} frames at {result.config['fps']:g} Hz"
    )
    fig.tight_layout()
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=110, format="png")
    finally:
        plt.close(fig)
    return path
