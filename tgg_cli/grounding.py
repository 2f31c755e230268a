"""The temporal grounding filter (paper §3.1-§3.3): one step per utterance.

For each utterance in time order the :class:`TemporalGrounder`

1. parses it into clauses (``tgg_cli.language.parse``; a parse error makes the
   step "not-understood");
2. grounds each clause's *declarative* part: the perceptual predicates go to the
   sentence tracker over the accrued detections (lazily, only now that an
   utterance needs them: past events over the frames before the utterance,
   static descriptions over the last ``static_window`` seconds), fact predicates
   are looked up in the fact state K, pronouns resolve to the previous
   utterance's referent; together they give, per variable, the probability that
   each object is (one of) its referents;
3. a declarative clause is a measurement that updates K
   (:meth:`FactState.update`); a future-tense one ("the box I will put down is
   my snack") stays *pending* and is resolved against the frames that follow;
4. an imperative clause goes to the DCG conditioned on those declarative
   groundings, and, unless the answer is unsafe ("ambiguous" / "no-referent"),
   to the planner.

Only K is carried between utterances; the detections stay as raw context.
"""

from __future__ import annotations

import bisect
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tgg_cli.atomic import write_json_atomic
from tgg_cli.errors import GroundingError, InputError, ParseError, PlanningError
from tgg_cli.imperative.dcg import DCG, set_variables
from tgg_cli.imperative.symbols import ACTION_NAMES
from tgg_cli.knowledge import FactState
from tgg_cli.language.forms import (
    ANAPHORA,
    CLASSES,
    EVENTS,
    PERCEPTUAL,
    PROPERTIES,
    Clause,
    ParsedUtterance,
    Phrase,
    Predicate,
    is_fact,
)
from tgg_cli.language.lexicon import lookup
from tgg_cli.language.semantics import fact_name, singular
from tgg_cli.recording.types import OBJECT_CLASSES, FrameDetections, Utterance, WorldObject
from tgg_cli.scene import BIN_CENTRE, TABLE_TOP_Z, WORKSPACE_X, WORKSPACE_Y

STATUSES = frozenset({"ok", "ambiguous", "no-referent", "not-understood"})
_STATIC = (CLASSES | PROPERTIES) - {"Human", "Robot", "Table", "Bin"}
_NON_OBJECT = frozenset({"Human", "Robot", "Table", "Bin"})
UNSEEN_FRAMES = 3    # ObjectFollower: unseen this many frames before a window -> starts unseen
COMPATIBLE = 0.5   # see TemporalGrounder._referents: "fits the description" for a set member


@dataclass
class GroundingStep:
    """The outcome of one utterance."""

    t: float
    utterance: str
    mood: str | None                       # "imperative" | "declarative" | None (not parsed)
    status: str                            # one of STATUSES
    action: str | None = None              # commands: "pick-up" | "point" | "pack-up" | "place"
    targets: list[str] = field(default_factory=list)
    destination: str | None = None         # "region:table" | "region:bin" | "region:on:o2"
    confidence: float | None = None
    runner_up: dict[str, Any] | None = None
    evidence: dict[str, Any] | None = None  # {"t0", "t1", "source"}: what decided it
    question: str | None = None            # status "ambiguous": what to ask the person
    message: str | None = None             # why not ok, in words
    facts: list[dict[str, Any]] = field(default_factory=list)    # K updates of this step
    referents: dict[str, dict[str, float]] = field(default_factory=dict)
    pending: bool = False                  # a future-tense statement not yet resolved
    resolved_at: float | None = None
    plan: str | None = None                # path of the PLAN.json written
    plan_error: str | None = None
    graph: dict[str, Any] | None = None    # the DCG's grounding graph (for the viz)

    def to_json(self, *, graph: bool = False) -> dict[str, Any]:
        d: dict[str, Any] = {"t": round(self.t, 3), "utterance": self.utterance,
                             "mood": self.mood, "status": self.status}
        if self.mood == "imperative":
            d.update(action=self.action, targets=list(self.targets),
                     destination=self.destination,
                     confidence=None if self.confidence is None else round(self.confidence, 4),
                     runner_up=self.runner_up, evidence=self.evidence, plan=self.plan)
            if self.plan_error:
                d["plan_error"] = self.plan_error
        elif self.evidence is not None:
            d["evidence"] = self.evidence
        if self.question:
            d["question"] = self.question
        if self.message:
            d["message"] = self.message
        if self.facts:
            d["facts"] = self.facts
        if self.pending or self.resolved_at is not None:
            d["pending"] = self.pending
            d["resolved_at"] = self.resolved_at
        d["referents"] = {v: {o: round(p, 4) for o, p in r.items()}
                          for v, r in self.referents.items()}
        if graph and self.graph is not None:
            d["graph"] = self.graph
        return d


@dataclass
class GroundingReport:
    steps: list[GroundingStep]
    facts: dict[str, dict[str, float]]

    def to_json(self, *, graph: bool = False) -> dict[str, Any]:
        return {"steps": [s.to_json(graph=graph) for s in self.steps],
                "facts": {f: {o: round(b, 4) for o, b in t.items()} for f, t in self.facts.items()}}


@dataclass
class _Pending:
    """A future-tense declarative clause waiting for the frames that show its event."""

    clause: Clause
    t: float
    step: GroundingStep
    antecedent: dict[str, float] | None = None


def _odds(p: float) -> float:
    p = min(max(p, 1e-6), 1 - 1e-6)
    return p / (1 - p)


def _question(a: WorldObject, b: WorldObject) -> str:
    """"Which cup: the red one or the green one?" for two competing objects."""
    if a.cls == b.cls:
        head = f"Which {a.cls}"
        if a.colour and b.colour and a.colour != b.colour:
            return f"{head}: the {a.colour} one or the {b.colour} one?"
        if a.size and b.size and a.size != b.size:
            return f"{head}: the {a.size} one or the {b.size} one?"
        left, right = (a, b) if a.position[1] >= b.position[1] else (b, a)
        return f"{head}: the one on the left ({left.id}) or the one on the right ({right.id})?"
    da = " ".join(w for w in (a.colour, a.cls) if w)
    db = " ".join(w for w in (b.colour, b.cls) if w)
    return f"Which one: the {da} or the {db}?"


def _static_holds(p: Predicate, o: WorldObject) -> bool:
    n = p.name
    if n in ("Fruit", "Cup", "Box", "Can", "Block", "Tray"):
        return o.cls == n.lower()
    if n in ("Red", "Green", "Yellow"):
        return o.colour == n.lower()
    if n in ("Small", "Large"):
        return o.size == n.lower()
    return True   # Object, superlatives: no constraint without detections


class TemporalGrounder:
    """The filter over one recording's utterances, one :meth:`step` at a time.

    Parameters
    ----------
    world : list of WorldObject
        The object symbols with their initial poses.
    detections : sequence of FrameDetections
        All frames' detections in time order (Z_0:T); only those before an
        utterance are read when grounding it (those after it only to resolve a
        pending future-tense statement).
    state : FactState or None
        K_{t-1}; a fresh one (uniform prior) when None.  Updated in place.
    dcg, tracker, parser :
        The factors; loaded lazily (shipped parameters) when None.
    beam : int
        DCG beam width.
    plans_dir : path or None
        Where to write PLAN.json files for grounded commands.
    ambiguity_ratio : float
        A singular reference is ambiguous when the runner-up object's
        probability is at least this fraction of the best one's.
    membership : float
        A set-valued reference ("my snack") includes objects whose probability
        is at least this.
    min_confidence : float
        Below this DCG confidence (best outcome's beam mass against the
        runner-up's) a command is "ambiguous".
    static_window : float
        Seconds before an utterance over which static descriptions are tracked.
    horizon : float or None
        Seconds of past context for events (None: since the start).
    odds_ratio : float
        A singular class-headed reference with several candidate objects ("my
        fruit") is ambiguous when the runner-up's belief odds are at least this
        fraction of the best one's.
    """

    def __init__(self, world: list[WorldObject], detections: Sequence[FrameDetections], *,
                 state: FactState | None = None, dcg: DCG | None = None,
                 tracker: Any = None, parser: Callable[[str], ParsedUtterance] | None = None,
                 beam: int = 8, plans_dir: str | Path | None = None,
                 ambiguity_ratio: float = 0.5, membership: float = 0.8,
                 min_confidence: float = 0.6, static_window: float = 1.0,
                 horizon: float | None = None, odds_ratio: float = 0.6) -> None:
        if beam < 1:
            raise InputError(f"beam width must be at least 1, got {beam}")
        if not 0.0 < ambiguity_ratio < 1.0:
            raise InputError(f"ambiguity_ratio must be in (0, 1), got {ambiguity_ratio}")
        self.world = list(world)
        self.objects = {o.id: o for o in self.world}
        self.frames = sorted(detections, key=lambda f: f.t)
        self._times = [f.t for f in self.frames]
        self.state = state if state is not None else FactState()
        self.beam = beam
        self.plans_dir = Path(plans_dir) if plans_dir is not None else None
        self.ambiguity_ratio = ambiguity_ratio
        self.membership = membership
        self.min_confidence = min_confidence
        self.static_window = static_window
        self.horizon = horizon
        self.odds_ratio = odds_ratio
        self._follower: ObjectFollower | None = None
        self._compat: dict[str, dict[str, float]] = {}   # per-frame fit of the last description
        self._dcg = dcg
        self._tracker = tracker
        self._parser = parser
        self.steps_: list[GroundingStep] = []
        self.pending_: list[_Pending] = []
        self.antecedent_: dict[str, float] | None = None   # the last referent, for pronouns
        self._antecedent_pending: _Pending | None = None
        self._antecedent_evidence: dict[str, Any] | None = None
        self._antecedent_plural = False
        self.fact_evidence_: dict[str, dict[str, Any]] = {}

    # -- factors, loaded when first needed -------------------------------------------------
    @property
    def dcg(self) -> DCG:
        if self._dcg is None:
            self._dcg = DCG.load()
        return self._dcg

    @property
    def tracker(self) -> Any:
        if self._tracker is None:
            from tgg_cli.tracker import SentenceTracker

            self._tracker = SentenceTracker.load()
        return self._tracker

    def parse(self, text: str) -> ParsedUtterance:
        if self._parser is None:
            try:
                from tgg_cli.language import parse
            except ImportError:     # the package may not re-export it
                from tgg_cli.language.parser import parse
            self._parser = parse
        return self._parser(text)

    # -- the filter step -------------------------------------------------------------------
    def step(self, utterance: Utterance) -> GroundingStep:
        """Ground one utterance given K and the frames up to its time."""
        t = float(utterance.t)
        self._resolve_pending(t)
        try:
            parsed = self.parse(utterance.text)
        except ParseError as e:
            step = GroundingStep(t, utterance.text, None, "not-understood", message=str(e))
            self.steps_.append(step)
            return step
        clauses = list(parsed.clauses)
        if not clauses:
            step = GroundingStep(t, utterance.text, None, "not-understood",
                                 message="no clause to ground")
            self.steps_.append(step)
            return step
        imperative = [c for c in clauses if c.mood == "imperative"]
        step = GroundingStep(t, utterance.text, "imperative" if imperative else "declarative", "ok")
        for clause in clauses:
            if clause.mood == "declarative":
                self._declarative(clause, t, step)
            else:
                self._imperative(clause, t, step)
            if step.status != "ok":
                break
        self.steps_.append(step)
        return step

    def finish(self, t_end: float | None = None) -> None:
        """Resolve what is still pending against every frame (end of the recording)."""
        t = t_end if t_end is not None else (self._times[-1] + 1e-6 if self._times else 0.0)
        self._resolve_pending(t, final=True)

    def report(self) -> GroundingReport:
        return GroundingReport(list(self.steps_), self.state.facts())

    # -- declarative grounding -------------------------------------------------------------
    def _window(self, clause: Clause, t: float, after: float | None = None) -> tuple[float, float]:
        if after is not None:
            return after, t
        if any(p.name in EVENTS for p in clause.predicates):
            t0 = self._times[0] if self._times else 0.0
            if self.horizon is not None:
                t0 = max(t0, t - self.horizon)
            return t0, t
        return max(0.0, t - self.static_window), t

    def _frames_in(self, t0: float, t1: float) -> list[FrameDetections]:
        i = bisect.bisect_left(self._times, t0)
        j = bisect.bisect_right(self._times, t1)
        return self.frames[i:j]

    def _perceptual(self, clause: Clause, t: float, after: float | None = None
                    ) -> tuple[dict[str, dict[str, float]], dict[str, Any] | None]:
        """Per-variable distributions from the sentence tracker (and its event span)."""
        preds = [p for p in clause.predicates if p.name in PERCEPTUAL]
        if not preds:
            return {}, None
        t0, t1 = self._window(clause, t, after)
        has_event = any(p.name in EVENTS for p in preds)
        if not self._frames_in(t0, t1):
            if has_event:
                return {v: {} for p in preds if p.name in EVENTS for v in p.args}, None
            return self._static(preds), {"t0": t0, "t1": t1, "source": "world model"}
        try:
            if has_event:
                # the tracker ties tracks to symbols at the first frame and reads nothing
                # after the window's end; the same list each time keeps its lattice cached
                res = self.tracker.ground(self.frames, preds, self.world, window=(t0, t1))
            else:
                res = self._ground_now(preds, t0, t1)
        except (GroundingError, InputError):
            if has_event:
                return {v: {} for p in preds if p.name in EVENTS for v in p.args}, None
            return self._static(preds), {"t0": t0, "t1": t1, "source": "world model"}
        dists = {v: {o: float(p) for o, p in d.items() if o in self.objects}
                 for v, d in res.distributions.items()}
        self._compat = {}
        if not has_event:
            dists.update(self._static_distributions(res))
            self._compat = self._static_distributions(res, per_frame=True)
        span = getattr(res, "event_span", None)
        ev = None
        if has_event and span is not None:
            ev = {"t0": round(float(span[0]), 3), "t1": round(float(span[1]), 3), "source": "event"}
        elif not has_event:
            ev = {"t0": round(t0, 3), "t1": round(t1, 3), "source": "scene"}
        return dists, ev

    def _ground_now(self, preds: list[Predicate], t0: float, t1: float) -> Any:
        """The sentence tracker over the window only, for a description of the present.

        A description without an event ("the fruit on the table") is about where the
        objects are now: each object's pose at the window's start comes from following
        it through the frames before (:class:`ObjectFollower`, incremental), and an
        object unseen for ``UNSEEN_FRAMES`` frames before the window (in the hand,
        hidden) starts it unseen (``SentenceTracker.ground_present``).
        """
        frames = self._frames_in(t0, t1)
        if self._follower is None or self._follower.t_ >= t0:
            self._follower = ObjectFollower(self.world)
        self._follower.advance(self.frames[: bisect.bisect_left(self._times, t0)], t0)
        now, missed = self._follower.objects(), self._follower.missed()
        world = [now[o.id] for o in self.world]
        unseen = {o for o, m in missed.items() if m >= UNSEEN_FRAMES}
        return self.tracker.ground_present(frames, preds, world, unseen=unseen)

    def _static_distributions(self, res: Any, *, per_frame: bool = False
                              ) -> dict[str, dict[str, float]]:
        """Referent distributions of a description without an event, from the
        tracker's max-marginal log-scores tempered by the window's length.

        The frames of a static scene are not independent observations: the same
        object is seen again and again, so summing their log-likelihoods would make
        a slight, steady difference between two objects that both fit ("the fruit
        on the table") look certain.  Dividing the log-scores by √n (n frames counted
        as √n independent looks) keeps such references ambiguous, so that later
        statements can fuse with them (paper Fig. 4e), while a clear per-frame
        difference (on the table vs on a box) still decides.  With ``per_frame`` the
        scores are divided by n: how well each object fits the description in a
        typical frame, which is what set membership ("my fruit") asks.
        """
        import math

        n = max(1, len(getattr(res, "times", []) or []))
        n = float(n) if per_frame else math.sqrt(n)
        out: dict[str, dict[str, float]] = {}
        for v, sc in (getattr(res, "scores", None) or {}).items():
            sc = {o: x for o, x in sc.items() if o in self.objects and math.isfinite(x)}
            if not sc:
                continue
            top = max(sc.values())
            w = {o: math.exp((x - top) / n) for o, x in sc.items()}
            z = sum(w.values())
            out[v] = {o: p / z for o, p in w.items()}
        return out

    def _static(self, preds: list[Predicate]) -> dict[str, dict[str, float]]:
        """Without frames: static descriptions against the world model's initial poses."""
        out: dict[str, dict[str, float]] = {}
        for v in {a for p in preds for a in p.args}:
            mine = [p for p in preds if p.args == (v,)]
            if any(p.name in _NON_OBJECT for p in mine):
                continue
            ok = [o for o in self.world if all(_static_holds(p, o) != p.negated for p in mine)]
            for p in preds:
                if p.name == "On" and p.args[0] == v:
                    sup = [q.name for q in preds if q.args == (p.args[1],)]
                    if "Table" in sup:
                        ok = [o for o in ok if o.on == "table"]
                    else:
                        sups = {o.id for o in self.world
                                if all(_static_holds(q, o) for q in preds if q.args == (p.args[1],))}
                        ok = [o for o in ok if o.on in sups]
            out[v] = {o.id: 1.0 / len(ok) for o in ok} if ok else {}
        return out

    def _referents(self, clause: Clause, t: float, after: float | None = None
                   ) -> tuple[dict[str, dict[str, float]], dict[str, dict[str, float]],
                              dict[str, Any] | None]:
        """(distributions, memberships, evidence) per object variable of a clause.

        ``distributions[v]``: P(o is the referent of v), summing to 1;
        ``memberships[v]``: the value handed to the DCG and to K: the distribution for a
        singular description, the probability that o belongs to the set for a plural or
        fact description (perceptual compatibility relative to the best × the facts).
        """
        self._compat = {}
        dists, ev = self._perceptual(clause, t, after)
        variables = list(clause.variables())
        if clause.tree is not None:
            for ph in _phrases(clause.tree):
                if ph.var and ph.var not in variables:
                    variables.append(ph.var)
        set_vars = set_variables(clause)
        uniform = {o.id: 1.0 / max(1, len(self.world)) for o in self.world}
        by_var: dict[str, list[Predicate]] = {}
        for p in clause.predicates:
            for a in p.args[:1]:
                by_var.setdefault(a, []).append(p)
        conj = _conjunctions(clause.tree)
        names = self._name_words(clause)
        out_d: dict[str, dict[str, float]] = {}
        out_m: dict[str, dict[str, float]] = {}
        for v in variables:
            preds = by_var.get(v, [])
            if any(p.name in _NON_OBJECT for p in preds if len(p.args) == 1):
                continue
            if v in conj:
                continue
            d = dict(dists.get(v, uniform)) if any(p.name in PERCEPTUAL for p in preds) \
                or v in dists else dict(uniform)
            d = self._name_mask(self._symbol_mask(d, preds), names.get(v, ()))
            ana = [p for p in preds if p.name in ANAPHORA]
            if ana:
                ante = self.antecedent_ or {}
                if self._antecedent_plural:
                    set_vars.add(v)
                for p in ana:
                    if p.name == "Anaphor":
                        d = {o: d.get(o, 0.0) * ante.get(o, 0.0) for o in d}
                    else:   # Other: not the antecedent
                        d = {o: d.get(o, 0.0) * (1.0 - ante.get(o, 0.0)) for o in d}
                if ev is None and self._antecedent_evidence is not None:
                    ev = self._antecedent_evidence
            z = sum(d.values())
            d = {o: p / z for o, p in d.items()} if z > 0 else {}
            facts = [p for p in preds if is_fact(p.name) and len(p.args) == 1]
            if facts or v in set_vars:
                if v in self._compat and not ana:
                    d = self._name_mask(self._symbol_mask(dict(self._compat[v]), preds),
                                        names.get(v, ()))
                mx = max(d.values()) if d else 0.0
                # perceptual compatibility with the description: an object that fits it
                # at least COMPATIBLE times as well as the best one fits fully
                m = {o: min(1.0, p / (COMPATIBLE * mx)) for o, p in d.items()} if mx > 0 else {}
                for p in facts:
                    b = self.state.belief(p.name, list(m))
                    m = {o: r * ((1.0 - b[o]) if p.negated else b[o]) for o, r in m.items()}
                    if p.name in self.fact_evidence_:    # a stated fact decided it
                        ev = self.fact_evidence_[p.name]
                out_m[v] = m
                zm = sum(m.values())
                out_d[v] = {o: r / zm for o, r in m.items()} if zm > 0 else {}
            else:
                out_d[v] = d
                out_m[v] = d
        for v, kids in conj.items():   # "the box and the can": the union of the conjuncts
            m: dict[str, float] = {}
            for k in kids:
                for o, r in out_m.get(k, {}).items():
                    rel = r / max(out_m[k].values()) if k not in set_vars else r
                    m[o] = max(m.get(o, 0.0), rel)
            out_m[v] = m
            zm = sum(m.values())
            out_d[v] = {o: r / zm for o, r in m.items()} if zm > 0 else {}
        return out_d, out_m, ev

    def _name_words(self, clause: Clause) -> dict[str, list[str]]:
        """Variable -> the words of its noun phrase that are part of some object's name:
        words the grammar does not know ("cracker" in "the cracker box") and specific
        nouns of a class ("the lemon", "the mug"; never the class's own word)."""
        named = [o.name.lower().split() for o in self.world if o.name]
        if not named or clause.tree is None:
            return {}
        facts = {p.name for p in clause.predicates if is_fact(p.name)}
        out: dict[str, list[str]] = {}
        for ph in _phrases(clause.tree):
            if ph.kind != "NP" or not ph.var:
                continue
            for w in ph.words:
                w = w.lower()
                e = lookup(w)
                if e.category == "NOUN" and e.name in _STATIC and e.form == "pl":
                    w = singular(w)
                # a word the grammar does not know ("cracker"), or a specific noun of a
                # class ("lemon", "mug"; not the class's own word "fruit", "cup")
                specific = e.category == "NOUN" and e.name in _STATIC - {"Object"} \
                    and w != e.name.lower()
                if not (e.category == "UNK" and fact_name(singular(w)) not in facts) \
                        and not specific:
                    continue
                if any(w in n for n in named):
                    out.setdefault(ph.var, []).append(w)
        return out

    def _name_mask(self, d: dict[str, float], words: Sequence[str]) -> dict[str, float]:
        """Zero the objects whose known name lacks one of ``words``; objects without a
        name are not constrained (what they are called is unknown)."""
        if not words:
            return d
        out = dict(d)
        for oid in out:
            o = self.objects.get(oid)
            if o is not None and o.name and not all(w in o.name.lower().split() for w in words):
                out[oid] = 0.0
        return out

    def _symbol_mask(self, d: dict[str, float], preds: list[Predicate]) -> dict[str, float]:
        """Zero the objects whose symbol contradicts a class / colour / size predicate.

        The world model's symbols carry their class, colour and size (paper §2); a
        symbol whose known attribute differs cannot be the referent, whatever the
        detections look like.  Unknown attributes (None, or a class outside the
        detector's) do not constrain.
        """
        out = dict(d)
        for p in preds:
            if len(p.args) != 1 or p.name not in _STATIC:
                continue
            for oid in list(out):
                o = self.objects.get(oid)
                if o is None:
                    continue
                n = p.name.lower()
                if p.name in ("Fruit", "Cup", "Box", "Can", "Block", "Tray"):
                    known = o.cls in OBJECT_CLASSES
                    holds = o.cls == n
                elif p.name in ("Red", "Green", "Yellow"):
                    known, holds = o.colour is not None, o.colour == n
                elif p.name in ("Small", "Large"):
                    known, holds = o.size is not None, o.size == n
                else:
                    continue
                if known and holds == p.negated:
                    out[oid] = 0.0
        return out

    def _subject_vars(self, clause: Clause) -> list[str]:
        vs: list[str] = []
        for a in clause.asserts:
            for v in a.args[:1]:
                if v not in vs:
                    vs.append(v)
        return vs or self._narrated_vars(clause)

    def _narrated_vars(self, clause: Clause) -> list[str]:
        """A narration asserts no fact ("I picked up the fruit."): what it is about is the
        patient of its events, else its first object variable; it becomes the antecedent
        of a following "it"."""
        people = {p.args[0] for p in clause.predicates
                  if p.name in _NON_OBJECT and len(p.args) == 1}
        vs = [p.args[1] for p in clause.predicates
              if p.name in EVENTS and len(p.args) > 1 and p.args[1] not in people]
        if not vs:
            vs = [v for v in clause.variables() if v not in people][:1]
        return list(dict.fromkeys(vs))

    def _declarative(self, clause: Clause, t: float, step: GroundingStep,
                     after: float | None = None, pending: _Pending | None = None) -> None:
        future = any(p.name in EVENTS and p.tense == "future" for p in clause.predicates)
        if future and after is None:
            pend = _Pending(clause, t, step)
            self.pending_.append(pend)
            step.pending = True
            self._antecedent_pending = pend
            self.antecedent_ = None
            return
        dists, members, ev = self._referents(clause, t, after)
        subjects = self._subject_vars(clause)
        step.referents.update({v: members[v] for v in subjects if v in members})
        if ev is not None:
            step.evidence = ev
        # one measurement per asserted fact: "the box and the can are my snack" asserts
        # Snack of both conjuncts, fused (max) into one referent
        grouped: dict[tuple[str, bool], dict[str, float]] = {}
        for a in clause.asserts:
            v = a.args[0] if a.args else None
            if v is None or v not in members:
                continue
            r = self._measurement(v, clause, dists, members)
            if not r or max(r.values()) <= 0.0:
                step.status, step.message = "no-referent", f"nothing matches the subject of {a}"
                return
            g = grouped.setdefault((a.name, a.negated), {})
            for o, p in r.items():
                g[o] = max(g.get(o, 0.0), p)
        for (name, negated), r in grouped.items():
            self.state.update(name, r, negated=negated)
            span = ev if ev is not None and ev.get("source") == "event" else None
            self.fact_evidence_[name] = {
                "t0": span["t0"] if span else round(step.t, 3),
                "t1": span["t1"] if span else round(step.t, 3),
                "source": "fact", "fact": name, "stated_at": round(step.t, 3),
                "utterance": step.utterance}
            step.facts.append({"fact": name, "negated": negated,
                               "referent": {o: round(p, 4) for o, p in r.items() if p > 1e-4}})
        subs = [v for v in subjects if v in members]
        if subs:
            plural = len(subs) > 1 or subs[0] in set_variables(clause)
            if plural:
                ante: dict[str, float] = {}
                for v in subs:
                    mx = max(members[v].values(), default=0.0)
                    for o, p in members[v].items():
                        rel = p / mx if mx > 0 and v not in set_variables(clause) else p
                        ante[o] = max(ante.get(o, 0.0), rel)
            else:
                ante = dict(dists.get(subs[0], {}))
            self.antecedent_, self._antecedent_plural = ante, plural
            self._antecedent_evidence = ev
            self._antecedent_pending = None

    def _measurement(self, v: str, clause: Clause, dists: Mapping[str, Mapping[str, float]],
                     members: Mapping[str, Mapping[str, float]]) -> dict[str, float]:
        """r(o) for K: singular subjects give their distribution, sets their membership."""
        if v in set_variables(clause) or v in _conjunctions(clause.tree):
            return dict(members.get(v, {}))
        if v in self._compat:
            # a description of the present: every object that fits it about as well as
            # the best one (at least COMPATIBLE times as likely) is measured as a
            # referent, so that partial statements fuse (paper Fig. 4e)
            d = dists.get(v, {})
            mx = max(d.values(), default=0.0)
            return {o: min(1.0, p / (COMPATIBLE * mx)) for o, p in d.items()} if mx > 0 else {}
        return dict(dists.get(v, {}))

    def _resolve_pending(self, t: float, final: bool = False) -> None:
        keep: list[_Pending] = []
        for pend in self.pending_:
            frames = self._frames_in(pend.t, t)
            if not frames:
                keep.append(pend)
                continue
            dists, members, ev = self._referents(pend.clause, t, after=pend.t)
            subj = self._subject_vars(pend.clause)
            seen = bool(ev is not None and ev.get("source") == "event" and subj
                        and self._singled_out(subj[0], pend.clause, dists, members))
            if not seen and not final:
                keep.append(pend)
                continue
            before = len(pend.step.facts)
            self._declarative(pend.clause, t, pend.step, after=pend.t, pending=pend)
            pend.step.pending = False
            pend.step.resolved_at = round(t, 3)
            if len(pend.step.facts) == before and pend.step.status == "ok":
                pend.step.message = "the announced event was not seen"
        self.pending_ = keep

    def _singled_out(self, v: str, clause: Clause, dists: Mapping[str, Mapping[str, float]],
                     members: Mapping[str, Mapping[str, float]]) -> bool:
        """Do the frames single out v's referent (the announced event has been seen)?

        The tracker always finds *some* best path for an event, so an event is taken
        as seen only when it picks one object clearly (runner-up below
        ``ambiguity_ratio`` of the best), or, for a set, some object reaches the
        membership threshold.
        """
        if v in set_variables(clause):
            m = members.get(v, {})
            return bool(m) and max(m.values()) >= self.membership
        top = sorted(dists.get(v, {}).values(), reverse=True)
        return bool(top) and top[0] > 0 and (len(top) < 2 or
                                             top[1] < self.ambiguity_ratio * top[0])

    # -- imperative grounding --------------------------------------------------------------
    def _imperative(self, clause: Clause, t: float, step: GroundingStep) -> None:
        if clause.tree is None:
            step.status, step.message = "not-understood", "no phrase tree for the command"
            return
        if self._antecedent_pending is not None and any(
                p.name in ANAPHORA for p in clause.predicates):
            step.status = "no-referent"
            step.message = "the event the pronoun refers to has not happened yet"
            return
        dists, members, ev = self._referents(clause, t)
        step.referents = {v: {o: p for o, p in m.items() if p > 1e-4} for v, m in members.items()}
        step.evidence = ev
        conj = _conjunctions(clause.tree)
        set_vars = set_variables(clause) | set(conj)
        for v in [k for t in clause.target or [] for k in (*conj.get(t, []), t)]:
            verdict = self._check_reference(v, clause, dists, members, set_vars)
            if verdict is not None:
                step.status, step.message, step.question = verdict
                step.action = ACTION_NAMES.get(clause.action or "")
                return
        g = self.dcg.ground(clause, self.world, members, beam=self.beam)
        verdict = self._one_of(clause, conj, list(g.targets), members)
        if verdict is not None and verdict[0] == "ambiguous":
            step.status, step.message, step.question = verdict
            step.action = g.action
            return
        if verdict is not None:
            g.targets = verdict[1]
        step.action, step.targets, step.destination = g.action, list(g.targets), g.destination
        step.confidence, step.runner_up, step.graph = g.confidence, g.runner_up, g.graph
        if not g.targets:
            step.status, step.message = "no-referent", "no object fits the command"
            return
        if g.confidence < self.min_confidence:
            step.status = "ambiguous"
            alt = (g.runner_up or {}).get("targets") or []
            a = self.objects.get(g.targets[0])
            b = self.objects.get(alt[0]) if alt else None
            step.question = _question(a, b) if a and b and a.id != b.id else \
                "Which object do you mean?"
            step.message = f"confidence {g.confidence:.2f} below {self.min_confidence}"
            return
        self.antecedent_ = dict.fromkeys(g.targets, 1.0)
        self._antecedent_plural = len(g.targets) > 1
        self._antecedent_evidence = ev
        self._antecedent_pending = None
        if self.plans_dir is not None and g.action is not None:
            self._plan(step, g.action, g.targets, g.destination)

    @staticmethod
    def _singular_head(v: str, clause: Clause) -> bool:
        """A singular NP headed by a class noun ("my fruit"), not a fact noun ("my snack")."""
        return v not in clause.plural and any(
            p.args == (v,) and p.name in CLASSES for p in clause.predicates)

    def _one_of(self, clause: Clause, conj: Mapping[str, list[str]], targets: list[str],
                members: Mapping[str, Mapping[str, float]]) -> tuple[Any, ...] | None:
        """A singular noun phrase headed by a class ("my fruit", "the oldest object")
        denotes one object even when a fact is part of its description; the set
        semantics of fact NPs is for fact nouns ("my snack") and plurals.  When the DCG
        returned several objects for such a phrase, keep the one whose belief is
        clearly highest (odds at least 1/odds_ratio times the runner-up's), else ask."""
        if len(clause.target) != 1 or len(targets) < 2:
            return None
        v = clause.target[0]
        if v in conj or not self._singular_head(v, clause):
            return None
        m = members.get(v, {})
        ranked = sorted(targets, key=lambda o: -m.get(o, 0.0))
        best, second = ranked[0], ranked[1]
        if _odds(m.get(second, 0.0)) >= self.odds_ratio * _odds(m.get(best, 0.0)):
            a, b = self.objects.get(best), self.objects.get(second)
            q = _question(a, b) if a and b else "Which object do you mean?"
            return ("ambiguous", f"{best} and {second} both fit", q)
        return ("ok", [best])

    def _check_reference(self, v: str, clause: Clause, dists: Mapping[str, Mapping[str, float]],
                         members: Mapping[str, Mapping[str, float]], set_vars: set[str]
                         ) -> tuple[str, str, str | None] | None:
        """Safety before the DCG: (status, message, question) when a target is unsafe."""
        facts = [p.name for p in clause.predicates if p.args == (v,) and is_fact(p.name)
                 and not p.negated]
        unknown = [f for f in facts if not self.state.known(f)]
        if unknown:
            return "no-referent", f"nothing is known to be {unknown[0]}", None
        if v in set_vars and self._singular_head(v, clause):
            # "my fruit": one object, the one whose belief is clearly highest
            m = members.get(v, {})
            top = sorted(m.items(), key=lambda kv: -kv[1])
            if not top or top[0][1] <= 0.5:
                return "no-referent", "no object is known to fit", None
            if len(top) > 1 and _odds(top[1][1]) >= self.odds_ratio * _odds(top[0][1]):
                q = _question(self.objects[top[0][0]], self.objects[top[1][0]])
                return "ambiguous", f"{top[0][0]} and {top[1][0]} both fit", q
            return None
        if v in set_vars:
            m = members.get(v, {})
            if not m or max(m.values()) < 0.05:
                return "no-referent", f"no object fits {v}", None
            if max(m.values()) < self.membership:
                top = sorted(m.items(), key=lambda kv: -kv[1])
                close = [o for o, p in top if p >= self.ambiguity_ratio * top[0][1]]
                if len(close) >= 2:
                    q = _question(self.objects[close[0]], self.objects[close[1]])
                    return "ambiguous", "no object is clearly meant", q
                if top[0][1] < 0.5:
                    return "no-referent", "no object is known to fit", None
            return None
        d = dists.get(v, {})
        if not d or max(d.values()) <= 0.0:
            return "no-referent", f"no object fits {v}", None
        top = sorted(d.items(), key=lambda kv: -kv[1])
        if len(top) > 1 and top[1][1] >= self.ambiguity_ratio * top[0][1]:
            q = _question(self.objects[top[0][0]], self.objects[top[1][0]])
            return "ambiguous", f"{top[0][0]} and {top[1][0]} fit equally well", q
        return None

    def _destination_point(self, dest: str | None, targets: list[str]
                           ) -> tuple[float, float, float] | None:
        if dest is None:
            return None
        if dest == "region:bin":
            return (float(BIN_CENTRE[0]), float(BIN_CENTRE[1]), float(BIN_CENTRE[2]))
        if dest.startswith("region:on:"):
            o = self.objects[dest.split(":", 2)[2]]
            return (o.position[0], o.position[1], o.position[2] + o.extent[2] / 2)
        # on the table: the free workspace spot farthest from every other object
        others = [o for o in self.world if o.id not in targets]
        best, best_d = (0.8, 0.0), -1.0
        for i in range(8):
            for j in range(8):
                x = WORKSPACE_X[0] + (WORKSPACE_X[1] - WORKSPACE_X[0]) * i / 7
                y = WORKSPACE_Y[0] + (WORKSPACE_Y[1] - WORKSPACE_Y[0]) * j / 7
                d = min(((x - o.position[0]) ** 2 + (y - o.position[1]) ** 2 for o in others),
                        default=1.0)
                if d > best_d:
                    best, best_d = (x, y), d
        return (best[0], best[1], TABLE_TOP_Z)

    def _plan(self, step: GroundingStep, action: str, targets: list[str], dest: str | None) -> None:
        from tgg_cli.planning import make_plan

        assert self.plans_dir is not None
        now = objects_at(self.world, self.frames, step.t)
        try:
            plan = make_plan(action, [now[o] for o in targets], list(now.values()),
                             self._destination_point(dest, targets) if action == "place" else None)
        except (PlanningError, InputError) as e:
            step.plan_error = str(e)
            return
        self.plans_dir.mkdir(parents=True, exist_ok=True)
        path = self.plans_dir / f"PLAN_{len(self.steps_):03d}_{step.t:07.2f}.json"
        write_json_atomic(path, plan.to_json(), indent=2)
        step.plan = str(path)


def objects_at(world: list[WorldObject], frames: Sequence[FrameDetections], t: float, *,
               gate: float = 0.08, gate_growth: float = 0.03,
               hand_radius: float = 0.12) -> dict[str, WorldObject]:
    """The world's objects with their poses at time ``t`` (see :func:`object_states`)."""
    return object_states(world, frames, t, gate=gate, gate_growth=gate_growth,
                         hand_radius=hand_radius)[0]


def object_states(world: list[WorldObject], frames: Sequence[FrameDetections], t: float, *,
                  gate: float = 0.08, gate_growth: float = 0.03, hand_radius: float = 0.12
                  ) -> tuple[dict[str, WorldObject], dict[str, int]]:
    """The world's objects with their poses at time ``t``, followed through the detections.

    Returns (objects, missed): each object with its last seen pose, and for each the
    number of frames up to ``t`` it has gone unseen since (0 = seen in the last frame).
    See :class:`ObjectFollower`.
    """
    follower = ObjectFollower(world, gate=gate, gate_growth=gate_growth, hand_radius=hand_radius)
    follower.advance(frames, t)
    return follower.objects(), follower.missed()


class ObjectFollower:
    """Follows each world object through the detections, frame by frame.

    Each object starts at its known initial pose and is associated with the nearest
    unclaimed non-hand detection whose class is compatible (greedy assignment on a
    distance scaled by the class probability).  The gate widens by ``gate_growth``
    for every frame the object went unseen (occluded by the hand, carried), so an
    object put down elsewhere is picked up again.  The plan needs where the objects
    are now, not where they started; a description of the present ties tracks to
    symbols where the objects are now.  :meth:`advance` only reads frames it has not
    seen, so following an accruing recording costs O(new frames).

    pos_ : array, shape (n_objects, 3) — last seen centres [m], world frame.
    missed_ : array, shape (n_objects,) — frames unseen since.
    t_ : time of the last frame read [s].
    """

    def __init__(self, world: list[WorldObject], *, gate: float = 0.08,
                 gate_growth: float = 0.03, hand_radius: float = 0.12) -> None:
        import numpy as np

        self.world = list(world)
        self.gate, self.gate_growth, self.hand_radius = gate, gate_growth, hand_radius
        self.pos_ = np.array([o.position for o in self.world], dtype=float).reshape(-1, 3)
        self.missed_ = np.zeros(len(self.world))
        self.t_ = -np.inf
        self._n = 0            # frames of the last sequence read

    def advance(self, frames: Sequence[FrameDetections], t: float) -> ObjectFollower:
        """Read the frames of ``frames`` (sorted by time) after the last one read, up to ``t``."""
        import numpy as np

        start = self._n if self._n <= len(frames) and (
            self._n == 0 or frames[self._n - 1].t == self.t_) else 0
        if start == 0 and self._n:
            self.__init__(self.world, gate=self.gate, gate_growth=self.gate_growth,
                          hand_radius=self.hand_radius)
        world, pos = self.world, self.pos_
        k = start
        for f in frames[start:]:
            if f.t > t:
                break
            k += 1
            self.t_ = f.t
            hands = [np.asarray(d.centre) for d in f.detections if d.cls.get("hand", 0.0) >= 0.5]
            # a carried object merges with the hand into one detection: nothing within
            # hand_radius of a hand is trusted as a resting object's pose
            dets = [d for d in f.detections if d.cls.get("hand", 0.0) < 0.5
                    and all(np.linalg.norm(np.asarray(d.centre) - h) > self.hand_radius
                            for h in hands)]
            if not dets or not len(world):
                self.missed_ += 1
                continue
            c = np.array([d.centre for d in dets], dtype=float)
            pc = np.array([[max(d.cls.get(o.cls, 0.0), 0.05) for d in dets] for o in world])
            dist = np.linalg.norm(pos[:, None, :] - c[None, :, :], axis=2)
            cost = dist / np.sqrt(pc)
            limit = self.gate + self.gate_growth * self.missed_
            seen = np.zeros(len(world), bool)
            used = np.zeros(len(dets), bool)
            for flat in np.argsort(cost, axis=None):
                i, j = divmod(int(flat), len(dets))
                if seen[i] or used[j] or dist[i, j] > limit[i]:
                    continue
                pos[i], seen[i], used[j] = c[j], True, True
            self.missed_ = np.where(seen, 0, self.missed_ + 1)
        self._n = k
        return self

    def objects(self) -> dict[str, WorldObject]:
        import dataclasses

        return {o.id: dataclasses.replace(o, position=tuple(float(v) for v in self.pos_[k]))
                for k, o in enumerate(self.world)}

    def missed(self) -> dict[str, int]:
        return {o.id: int(m) for o, m in zip(self.world, self.missed_, strict=True)}


def _phrases(tree: Phrase) -> list[Phrase]:
    out = [tree]
    for c in tree.children:
        out.extend(_phrases(c))
    return out


def _conjunctions(tree: Phrase | None) -> dict[str, list[str]]:
    """CONJ variable -> the variables of its conjuncts."""
    if tree is None:
        return {}
    out: dict[str, list[str]] = {}
    for ph in _phrases(tree):
        if ph.kind == "CONJ" and ph.var:
            out[ph.var] = [c.var for c in ph.children if c.var]
    return out


def ground_recording(rec_path: str | Path, *, state: FactState | None = None, beam: int = 8,
                     plans_dir: str | Path | None = None,
                     grounder_kwargs: dict[str, Any] | None = None) -> GroundingReport:
    """Run the filter over every utterance of a recording, in time order.

    Detections come from the ``/perception/detections`` cache when present, else
    from the detector (``tgg_cli.perception.detect_recording``).  ``state`` (K) is
    updated in place; the caller saves it.
    """
    from tgg_cli.recording import Recording

    rec = Recording(rec_path)
    world = rec.world_model()
    if not world:
        raise InputError(f"{rec_path}: no world model (/world/objects); cannot ground")
    detections = rec.detections()
    if detections is None:
        from tgg_cli.perception import detect_recording

        detections = detect_recording(rec)
    grounder = TemporalGrounder(world, detections, state=state, beam=beam, plans_dir=plans_dir,
                                **(grounder_kwargs or {}))
    for u in sorted(rec.utterances(), key=lambda u: u.t):
        grounder.step(u)
    grounder.finish(max(rec.duration_s, grounder._times[-1] if grounder._times else 0.0))
    return grounder.report()
