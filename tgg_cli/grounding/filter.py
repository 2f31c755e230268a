"""The temporal grounding filter (paper §3.1-§3.3): one step per utterance.

For each utterance in time order the :class:`TemporalGrounder`

1. parses it into clauses (a parse error makes the step ``not-understood``);
2. grounds each clause's declarative part (:meth:`TemporalGrounder.referents`):
   perceptual predicates go to the sentence tracker over the accrued detections
   (lazily, only now that an utterance needs them: past events over the frames
   before the utterance, descriptions of the present over the last
   ``static_window`` seconds), fact predicates are looked up in K, pronouns resolve
   to an antecedent of their number (:mod:`~tgg_cli.grounding.discourse`); an event
   reference is tested against its null hypothesis (:mod:`~tgg_cli.grounding.safety`);
3. a declarative clause is a measurement that updates K; a future-tense one stays
   pending and is resolved against the frames that follow;
4. an imperative clause goes to the DCG conditioned on those groundings and,
   unless a check refuses it (``ambiguous`` / ``no-referent``), to the planner.

Only K is carried between utterances; the detections stay as raw context.
"""

from __future__ import annotations

import bisect
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from tgg_cli.errors import GroundingError, InputError, ParseError, PlanningError
from tgg_cli.grounding import referents as R
from tgg_cli.grounding import safety as S
from tgg_cli.grounding.discourse import Discourse, Pending, pronoun_number
from tgg_cli.grounding.events import PERSON_EVENTS, EventWitness
from tgg_cli.grounding.follower import UNSEEN_FRAMES, ObjectFollower
from tgg_cli.grounding.plans import plan_command
from tgg_cli.grounding.report import GroundingReport, GroundingStep
from tgg_cli.imperative.dcg import DCG, set_variables
from tgg_cli.imperative.symbols import ACTION_NAMES
from tgg_cli.knowledge import FactState
from tgg_cli.language.forms import (
    ANAPHORA,
    CLASSES,
    COLOURS,
    EVENTS,
    PERCEPTUAL,
    Clause,
    ParsedUtterance,
    Predicate,
    is_fact,
)
from tgg_cli.recording.types import FrameDetections, Utterance, WorldObject
from tgg_cli.tracker.predicates import CLASS_OF, SIZE_OF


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
        K_{t-1}; a fresh one when None.  Updated in place.
    dcg, tracker, parser :
        The factors; loaded lazily (shipped parameters) when None.
    beam : int
        DCG beam width.
    plan : bool
        Make a Baxter plan (``GroundingStep.plan``) for every grounded command.
    ambiguity_ratio : float
        A singular reference is ambiguous when the runner-up object's probability
        is at least this fraction of the best one's.
    membership : float
        A set-valued reference ("my snack") includes objects whose probability is
        at least this.
    min_confidence : float
        Below this DCG confidence (best outcome's beam mass against the runner-up's)
        a command is "ambiguous".
    static_window : float
        Seconds before an utterance over which static descriptions are tracked.
    horizon : float or None
        Seconds of past context for events (None: since the start).
    odds_ratio : float
        A singular class-headed reference with several candidate objects ("my
        fruit") is ambiguous when the runner-up's belief odds are at least this
        fraction of the best one's.
    event_threshold : float
        The event null hypothesis's threshold [nats] (:data:`safety.EVENT_THRESHOLD`).
    """

    def __init__(
        self,
        world: list[WorldObject],
        detections: Sequence[FrameDetections],
        *,
        state: FactState | None = None,
        dcg: DCG | None = None,
        tracker: Any = None,
        parser: Callable[[str], ParsedUtterance] | None = None,
        beam: int = 8,
        plan: bool = False,
        ambiguity_ratio: float = 0.5,
        membership: float = 0.8,
        min_confidence: float = 0.6,
        static_window: float = 1.0,
        horizon: float | None = None,
        odds_ratio: float = 0.6,
        event_threshold: float = S.EVENT_THRESHOLD,
    ) -> None:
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
        self.make_plans = plan
        self.ambiguity_ratio = ambiguity_ratio
        self.membership = membership
        self.min_confidence = min_confidence
        self.static_window = static_window
        self.horizon = horizon
        self.odds_ratio = odds_ratio
        self.event_threshold = event_threshold
        self._follower: ObjectFollower | None = None
        self._dcg = dcg
        self._tracker = tracker
        self._parser = parser
        self.steps_: list[GroundingStep] = []
        self.discourse_ = Discourse()
        self._witness: EventWitness | None = None
        self._now_follower: ObjectFollower | None = None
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

    @property
    def witness(self) -> EventWitness:
        """Which objects did an event (motions and their explanations, cached)."""
        if self._witness is None:
            self._witness = EventWitness(self.tracker, self.world, self.frames)
        return self._witness

    def parse(self, text: str) -> ParsedUtterance:
        if self._parser is None:
            from tgg_cli.language import parse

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
            step = GroundingStep(
                t, utterance.text, None, "not-understood", message="no clause to ground"
            )
            self.steps_.append(step)
            return step
        imperative = [c for c in clauses if c.mood == "imperative"]
        step = GroundingStep(
            t,
            utterance.text,
            "imperative" if imperative else "declarative",
            "ok",
            skipped=list(getattr(parsed, "skipped", []) or [])
            + list(getattr(parsed, "dropped", []) or []),
        )
        unknown = R.unknown_modifiers(getattr(parsed, "dropped", []) or [], self.world)
        if unknown:
            # "the stacked block": a word that would narrow the reference, which the
            # robot does not know and no object is called; dropping it could pick the
            # wrong object
            step.refuse(
                "not-understood",
                f"I do not know the word {unknown[0]!r} "
                f"(it is not part of any object's name), so I cannot tell which "
                f"object is meant",
            )
            self.steps_.append(step)
            return step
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
        return GroundingReport(list(self.steps_), self.state.facts(), frames=self.frames)

    # -- perception over a window ----------------------------------------------------------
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

    def _perceptual(self, clause: Clause, t: float, after: float | None = None) -> R.Referents:
        """Per-variable distributions from the sentence tracker (and its event span)."""
        preds = [p for p in clause.predicates if p.name in PERCEPTUAL]
        out = R.Referents()
        if not preds:
            return out
        t0, t1 = self._window(clause, t, after)
        has_event = any(p.name in EVENTS for p in preds)
        world_model = R.Referents(
            dists=R.world_model_distributions(preds, self.world),
            evidence={"t0": t0, "t1": t1, "source": "world model"},
        )
        no_event = R.Referents(dists={v: {} for p in preds if p.name in EVENTS for v in p.args})
        if not self._frames_in(t0, t1):
            return no_event if has_event else world_model
        try:
            if has_event:
                out = self._ground_event(clause, preds, (t0, t1), test=after is None)
            else:
                res = self._ground_now(preds, t0, t1)
                n = len(getattr(res, "times", None) or [])
                out.dists = {
                    v: {o: float(p) for o, p in d.items() if o in self.objects}
                    for v, d in res.distributions.items()
                }
                scores = getattr(res, "scores", None) or {}
                out.dists.update(R.tempered_distributions(scores, n, self.objects))
                out.compat = R.tempered_distributions(scores, n, self.objects, per_frame=True)
                out.evidence = {"t0": round(t0, 3), "t1": round(t1, 3), "source": "scene"}
                out.tracks = track_samples(res)
        except (GroundingError, InputError):
            return no_event if has_event else world_model
        return out

    def _ground_event(
        self, clause: Clause, preds: list[Predicate], window: tuple[float, float], *, test: bool
    ) -> R.Referents:
        """An event reference: the tracker's answer and (``test``) its null hypothesis.

        The candidates are the objects the description can denote that were seen to
        move in the window; each motion is explained by the five actions
        (:mod:`tgg_cli.grounding.events`), and only the objects whose motion the
        described event explains are kept in the answer.
        """
        ev_pred = next(
            (p for p in preds if p.name in EVENTS and not p.negated and p.name in PERSON_EVENTS),
            None,
        )
        res = self.tracker.ground(self.frames, preds, self.world, window=window)
        out = R.Referents(tracks=track_samples(res))
        out.dists = {
            v: {o: float(p) for o, p in d.items() if o in self.objects}
            for v, d in res.distributions.items()
        }
        span = res.event_span
        if span is not None:
            out.evidence = {
                "t0": round(float(span[0]), 3),
                "t1": round(float(span[1]), 3),
                "source": "event",
            }
        if ev_pred is None or not test:
            return out
        v = ev_pred.args[1] if len(ev_pred.args) >= 2 else ev_pred.args[0]
        et = self.witness.test(
            ev_pred, v, self._allowed(v, preds, clause), window, self.event_threshold
        )
        out.event = et
        if et.did:
            # the answer is among the objects that did it: the tracker's distribution
            # over them, or (when it favours none of them) their evidence
            # (a plural, "the cups I moved", is every object that did it: the tracker's
            # one best track says nothing about the others)
            d = {o: out.dists.get(v, {}).get(o, 0.0) for o in et.did}
            out.dists[v] = (
                {o: 1.0 / len(et.did) for o in et.did}
                if v in clause.plural
                else R.normalised(d) or {o: 1.0 / len(et.did) for o in et.did}
            )
            top = max(out.dists[v], key=lambda o: out.dists[v][o])
            if (
                out.evidence is None
                or top != max(res.distributions.get(v, {top: 1.0}).items(), key=lambda kv: kv[1])[0]
            ):
                # the tracker's own event span is another object's: the motion's interval
                c = max(
                    (c for c in et.candidates if c.object == top), key=lambda c: c.llr[ev_pred.name]
                )
                out.evidence = {
                    "t0": round(c.interval[0], 3),
                    "t1": round(c.interval[1], 3),
                    "source": "event",
                }
        return out

    def _allowed(self, v: str, preds: list[Predicate], clause: Clause) -> list[str]:
        """The objects the description of ``v`` can denote (the world model's symbols)."""
        mine = [p for p in preds if p.args == (v,)]
        d = R.symbol_mask(dict.fromkeys(self.objects, 1.0), mine, self.objects)
        d = R.name_mask(d, R.name_words(clause, self.world).get(v, ()), self.objects)
        return [o for o, x in d.items() if x > 0]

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

    # -- referents -------------------------------------------------------------------------
    def referents(self, clause: Clause, t: float, after: float | None = None) -> R.Referents:
        """Distributions and memberships per object variable of a clause.

        ``dists[v]``: P(o is the referent of v), summing to 1; ``members[v]``: the value
        handed to the DCG and to K: the distribution for a singular description, the
        probability that o belongs to the set for a plural or fact description
        (perceptual compatibility relative to the best × the facts).
        """
        per = self._perceptual(clause, t, after)
        dists, ev = per.dists, per.evidence
        variables = R.clause_variables(clause)
        set_vars = set_variables(clause)
        uniform = {o.id: 1.0 / max(1, len(self.world)) for o in self.world}
        by_var = R.unary_predicates(clause)
        conj = R.conjunctions(clause.tree)
        names = R.name_words(clause, self.world)
        out = R.Referents(evidence=ev, compat=per.compat, event=per.event, tracks=per.tracks)
        singular_vars: set[str] = set()  # those whose members are their distribution
        for v in variables:
            preds = by_var.get(v, [])
            if any(p.name in R.NON_OBJECT for p in preds if len(p.args) == 1) or v in conj:
                continue
            d = (
                dict(dists.get(v, uniform))
                if any(p.name in PERCEPTUAL for p in preds) or v in dists
                else dict(uniform)
            )
            d = R.name_mask(R.symbol_mask(d, preds, self.objects), names.get(v, ()), self.objects)
            ana = [p for p in preds if p.name in ANAPHORA]
            ante = self.discourse_.antecedent
            if ana and ante is not None and ante.plural and all(p.name == "Anaphor" for p in ana):
                # "them": the aggregate itself, each object with its membership
                set_vars.add(v)
                out.members[v] = {
                    o: min(1.0, ante.referent.get(o, 0.0)) if d.get(o, 0.0) > 0 else 0.0 for o in d
                }
                out.dists[v] = R.normalised(out.members[v])
                if out.evidence is None:
                    out.evidence = ante.evidence
                continue
            if ana:
                weights = ante.referent if ante is not None else {}
                for p in ana:
                    if p.name == "Anaphor":
                        d = {o: d.get(o, 0.0) * weights.get(o, 0.0) for o in d}
                    else:  # Other: not the antecedent
                        d = {o: d.get(o, 0.0) * (1.0 - weights.get(o, 0.0)) for o in d}
                if out.evidence is None and ante is not None:
                    out.evidence = ante.evidence
            d = R.normalised(d)
            facts = [p for p in preds if is_fact(p.name) and len(p.args) == 1]
            if facts or v in set_vars:
                if v in per.compat and not ana:
                    d = R.name_mask(
                        R.symbol_mask(dict(per.compat[v]), preds, self.objects),
                        names.get(v, ()),
                        self.objects,
                    )
                m = R.compatibility(d)
                for p in facts:
                    b = self.state.belief(p.name, list(m))
                    m = {o: r * ((1.0 - b[o]) if p.negated else b[o]) for o, r in m.items()}
                    if p.name in self.fact_evidence_:  # a stated fact decided it
                        out.evidence = self.fact_evidence_[p.name]
                out.members[v] = m
                out.dists[v] = R.normalised(m)
            else:
                out.dists[v] = d
                out.members[v] = d
                singular_vars.add(v)
        for v, kids in conj.items():  # "the box and the can": the union of the conjuncts
            m: dict[str, float] = {}
            # singular conjuncts denote distinct objects ("the mug and the glass" with
            # two cups: one each, not the likelier cup twice)
            single = [k for k in kids if k in singular_vars and out.members.get(k)]
            joint = (
                R.distinct_marginals([out.members[k] for k in single]) if len(single) >= 2 else None
            )
            if joint is not None:
                for k, dk in zip(single, joint, strict=True):
                    out.dists[k] = out.members[k] = dk
                for dk in joint:  # the conjuncts' referents are distinct: P's add
                    for o, p in dk.items():
                        m[o] = min(1.0, m.get(o, 0.0) + p)
            for k in kids:
                if joint is not None and k in single:
                    continue
                km = out.members.get(k, {})
                top = sorted(km.values(), reverse=True)
                # a singular conjunct that singles out its object counts it fully; one
                # that does not ("the lime" with two limes) keeps its distribution, so
                # the aggregate never takes in objects its words do not pick out
                decided = (
                    bool(top)
                    and top[0] > 0
                    and (len(top) < 2 or top[1] < self.ambiguity_ratio * top[0])
                )
                for o, r in km.items():
                    rel = r / top[0] if k not in set_vars and decided else r
                    m[o] = max(m.get(o, 0.0), rel)
            out.members[v] = m
            out.dists[v] = R.normalised(m)
        return out

    # -- safety ----------------------------------------------------------------------------
    def _event_verdict(self, clause: Clause, ref: R.Referents) -> S.Verdict | None:
        """The null hypothesis of the clause's event reference."""
        test = ref.event
        if test is None:
            return None
        singular = clause.mood == "imperative" and test.variable not in clause.plural
        return S.event_verdict(
            test, self._description(clause, test.variable), self.objects, singular=singular
        )

    def _description(self, clause: Clause, v: str) -> str:
        """ "red box" / "object": the words of v's class, colour and size."""
        preds = [p for p in clause.predicates if p.args == (v,) and not p.negated]
        colour = [p.name.lower() for p in preds if p.name in COLOURS]
        size = [p.name.lower() for p in preds if p.name in SIZE_OF]
        cls = [p.name.lower() for p in preds if p.name in CLASS_OF and p.name != "Human"]
        return " ".join(size + colour + (cls[:1] or ["object"]))

    def _pronoun_verdict(self, clause: Clause, v: str) -> S.Verdict | None:
        """A pronoun needs an antecedent of its number ("it": one object, "them": several)."""
        if not any(p.args == (v,) and p.name == "Anaphor" for p in clause.predicates):
            return None
        return S.pronoun_verdict(
            self.discourse_.antecedent, pronoun_number(clause, v), self.objects
        )

    def _check_reference(
        self, v: str, clause: Clause, ref: R.Referents, set_vars: set[str]
    ) -> S.Verdict | None:
        """Safety before the DCG: a Verdict when a target is unsafe."""
        facts = [
            p.name
            for p in clause.predicates
            if p.args == (v,) and is_fact(p.name) and not p.negated
        ]
        unknown = [f for f in facts if not self.state.known(f)]
        if unknown:
            return S.Verdict("no-referent", f"nothing is known to be {unknown[0]}")
        verdict = self._pronoun_verdict(clause, v)
        if verdict is not None:
            return verdict
        what = " and ".join(facts) if facts else "the description"
        if v in set_vars and self._singular_head(v, clause):
            return S.belief_verdict(ref.members.get(v, {}), self.objects, self.odds_ratio, what)
        if v in set_vars:
            return S.set_verdict(
                ref.members.get(v, {}), self.objects, self.membership, self.ambiguity_ratio, what
            )
        return S.singular_verdict(
            ref.dists.get(v, {}), self.objects, self.ambiguity_ratio, self._description(clause, v)
        )

    def _relations(self, clause: Clause, ref: R.Referents, t: float, v: str) -> S.Verdict | None:
        """A referent described by a static relation ("the can on the box", a command's
        target or a statement's subject) must stand in it now, with some object its
        partner's description can denote: the tracker ranks the candidates against
        each other, so when no can is on a box it still ranks one first.  The
        candidates that do not are dropped; when none is left, the verdict says why of
        the best-ranked one.  (An event reference's relations are the tracker's, over
        the event.)"""
        if any(p.name in EVENTS for p in clause.predicates):
            return None
        rels = R.relation_partners(clause, v)
        d = ref.dists.get(v, {})
        cands = sorted((o for o, x in d.items() if x > 0), key=lambda o: -d[o])
        if not rels or not cands:
            return None
        now = self._now(t)
        for p, other, fixed in rels:
            if fixed is not None:
                partners: list[Any] = [fixed]
            else:
                partners = [
                    now[o]
                    for o in self._allowed(
                        other, [q for q in clause.predicates if q.args == (other,)], clause
                    )
                ]
            fits, first = [], None
            for o, holds, best in R.relation_fits(
                p, v, cands, now, partners, self.tracker.relation_scale
            ):
                a = now[o]
                verdict = S.relation_verdict(
                    a,
                    p.name,
                    self._description(clause, other) if fixed is None else fixed,
                    holds,
                    best,
                    self._description(clause, v),
                )
                if verdict is None:
                    fits.append(o)
                elif first is None:
                    first = verdict
            if not fits:
                return first
            cands = fits
        for table in (ref.dists, ref.members):
            if v in table:
                table[v] = {o: (x if o in cands else 0.0) for o, x in table[v].items()}
        ref.dists[v] = R.normalised(ref.dists[v])
        return None

    def _now(self, t: float) -> dict[str, WorldObject]:
        """The world's objects where they are at ``t`` (followed through the frames,
        incrementally: utterances come in time order)."""
        if self._now_follower is None or self._now_follower.t_ > t:
            self._now_follower = ObjectFollower(self.world)
        return self._now_follower.advance(self.frames, t).objects()

    @staticmethod
    def _singular_head(v: str, clause: Clause) -> bool:
        """A singular NP headed by a class noun ("my fruit"), not a fact noun ("my snack")."""
        return v not in clause.plural and any(
            p.args == (v,) and p.name in CLASSES for p in clause.predicates
        )

    def _one_of(
        self,
        clause: Clause,
        conj: Mapping[str, list[str]],
        targets: list[str],
        members: Mapping[str, Mapping[str, float]],
    ) -> tuple[S.Verdict | None, list[str]]:
        """A singular noun phrase headed by a class ("my fruit", "the oldest object")
        denotes one object even when a fact is part of its description; the set
        semantics of fact NPs is for fact nouns ("my snack") and plurals.  When the DCG
        returned several objects for such a phrase, keep the one whose belief is
        clearly highest (odds at least 1/odds_ratio times the runner-up's), else ask."""
        if len(clause.target) != 1 or len(targets) < 2:
            return None, targets
        v = clause.target[0]
        if v in conj or not self._singular_head(v, clause):
            return None, targets
        m = members.get(v, {})
        ranked = sorted(targets, key=lambda o: -m.get(o, 0.0))
        best, second = ranked[0], ranked[1]
        if S.odds(m.get(second, 0.0)) >= self.odds_ratio * S.odds(m.get(best, 0.0)):
            return S.ambiguous_between(
                [best, second], self.objects, f"{best} and {second} both fit"
            ), targets
        return None, [best]

    # -- declarative grounding -------------------------------------------------------------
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
        people = {
            p.args[0] for p in clause.predicates if p.name in R.NON_OBJECT and len(p.args) == 1
        }
        vs = [
            p.args[1]
            for p in clause.predicates
            if p.name in EVENTS and len(p.args) > 1 and p.args[1] not in people
        ]
        if not vs:
            vs = [v for v in clause.variables() if v not in people][:1]
        return list(dict.fromkeys(vs))

    def _declarative(
        self, clause: Clause, t: float, step: GroundingStep, after: float | None = None
    ) -> None:
        future = any(p.name in EVENTS and p.tense == "future" for p in clause.predicates)
        if future and after is None:
            self.discourse_.wait_for(Pending(clause, t, step))
            step.pending = True
            return
        ref = self.referents(clause, t, after)
        dists, members = ref.dists, ref.members
        subjects = self._subject_vars(clause)
        step.referents.update({v: members[v] for v in subjects if v in members})
        if ref.evidence is not None:
            step.evidence = ref.evidence
        step.tracks.update(ref.tracks)
        if clause.asserts:
            verdict = self._event_verdict(clause, ref)
            if verdict is not None and verdict.status == "no-referent":
                step.refuse(verdict.status, verdict.reason, verdict.question, verdict.evidence)
                return
        conj = R.conjunctions(clause.tree)
        for v in subjects:
            verdict = self._relations(clause, ref, t, v) if v not in conj else None
            if verdict is not None:
                step.refuse(verdict.status, verdict.reason, verdict.question, verdict.evidence)
                return
        set_vars = set_variables(clause)
        # one measurement per asserted fact: "the box and the can are my snack" asserts
        # Snack of both conjuncts, fused (max) into one referent
        grouped: dict[tuple[str, bool], dict[str, float]] = {}
        # "the mug and the glass are fragile": singular subjects of one fact denote
        # distinct objects (with two cups, one each, not the likelier cup twice); the
        # marginals of their distinct joint add up
        singles: dict[tuple[str, bool], list[str]] = {}
        for a in clause.asserts:
            v = a.args[0] if a.args else None
            if v in members and v not in set_vars and v not in conj:
                singles.setdefault((a.name, a.negated), []).append(v)
        distinct: dict[str, dict[str, float]] = {}
        for vs in singles.values():
            joint = R.distinct_marginals([dists.get(v, {}) for v in vs]) if len(vs) > 1 else None
            distinct.update(zip(vs, joint or [], strict=False))
        for a in clause.asserts:
            v = a.args[0] if a.args else None
            if v is None or v not in members:
                continue
            if v in set_vars or v in conj:
                r = dict(members.get(v, {}))
            elif v in ref.compat:
                # a description of the present: every object that fits it about as well
                # as the best one is measured as a referent (partial statements fuse)
                r = R.compatibility(distinct.get(v) or dists.get(v, {}))
            else:
                r = dict(distinct.get(v) or dists.get(v, {}))
            if not r or max(r.values()) <= 0.0:
                step.refuse("no-referent", f"nothing matches the subject of {a}")
                return
            g = grouped.setdefault((a.name, a.negated), {})
            add = v in distinct and v not in ref.compat
            for o, p in r.items():
                g[o] = min(1.0, g.get(o, 0.0) + p) if add else max(g.get(o, 0.0), p)
        for (name, negated), r in grouped.items():
            self.state.update(name, {o: r.get(o, 0.0) for o in self.objects}, negated=negated)
            span = (
                ref.evidence
                if ref.evidence is not None and ref.evidence.get("source") == "event"
                else None
            )
            self.fact_evidence_[name] = {
                "t0": span["t0"] if span else round(step.t, 3),
                "t1": span["t1"] if span else round(step.t, 3),
                "source": "fact",
                "fact": name,
                "stated_at": round(step.t, 3),
                "utterance": step.utterance,
            }
            step.facts.append(
                {
                    "fact": name,
                    "negated": negated,
                    "referent": {o: round(p, 4) for o, p in r.items() if p > 1e-4},
                    "belief": {
                        o: round(b, 4)
                        for o, b in self.state.belief(name, list(self.objects)).items()
                    },
                }
            )
        subs = [v for v in subjects if v in members]
        if subs:
            plural = len(subs) > 1 or subs[0] in set_vars or subs[0] in conj
            if plural:
                ante: dict[str, float] = {}
                for v in subs:
                    if v in distinct:  # one object each: their marginals add up
                        for o, p in distinct[v].items():
                            ante[o] = min(1.0, ante.get(o, 0.0) + p)
                        continue
                    mx = max(members[v].values(), default=0.0)
                    for o, p in members[v].items():
                        rel = p / mx if mx > 0 and v not in set_vars else p
                        ante[o] = max(ante.get(o, 0.0), rel)
            else:
                ante = dict(dists.get(subs[0], {}))
            self.discourse_.introduce(ante, plural=plural, evidence=ref.evidence, t=t)

    def _resolve_pending(self, t: float, final: bool = False) -> None:
        keep: list[Pending] = []
        for pend in self.discourse_.pending:
            frames = self._frames_in(pend.t, t)
            if not frames:
                keep.append(pend)
                continue
            ref = self.referents(pend.clause, t, after=pend.t)
            subj = self._subject_vars(pend.clause)
            seen = bool(
                ref.evidence is not None
                and ref.evidence.get("source") == "event"
                and subj
                and self._singled_out(subj[0], pend.clause, ref)
            )
            if not seen and not final:
                keep.append(pend)
                continue
            before = len(pend.step.facts)
            self._declarative(pend.clause, t, pend.step, after=pend.t)
            pend.step.pending = False
            pend.step.resolved_at = round(t, 3)
            if len(pend.step.facts) == before and pend.step.status == "ok":
                pend.step.message = "the announced event was not seen"
            if self.discourse_.awaited is pend:
                self.discourse_.awaited = None
        self.discourse_.pending = keep

    def _singled_out(self, v: str, clause: Clause, ref: R.Referents) -> bool:
        """Do the frames single out v's referent (the announced event has been seen)?

        The tracker always finds *some* best path for an event, so an event is taken
        as seen only when it picks one object clearly (runner-up below
        ``ambiguity_ratio`` of the best), or, for a set, some object reaches the
        membership threshold.
        """
        if v in set_variables(clause):
            m = ref.members.get(v, {})
            return bool(m) and max(m.values()) >= self.membership
        top = sorted(ref.dists.get(v, {}).values(), reverse=True)
        return bool(top) and top[0] > 0 and (len(top) < 2 or top[1] < self.ambiguity_ratio * top[0])

    # -- imperative grounding --------------------------------------------------------------
    def _imperative(self, clause: Clause, t: float, step: GroundingStep) -> None:
        if clause.tree is None:
            step.refuse("not-understood", "no phrase tree for the command")
            return
        step.action = ACTION_NAMES.get(clause.action or "")
        if step.action is None:
            what = (clause.action or "that").lower()
            step.refuse(
                "not-understood",
                f"the robot cannot {what} objects: it can pick "
                "them up, point at them and pack them up",
            )
            return
        if self.discourse_.awaited is not None and any(
            p.name in ANAPHORA for p in clause.predicates
        ):
            step.refuse("no-referent", "the event the pronoun refers to has not happened yet")
            return
        ref = self.referents(clause, t)
        step.referents = {
            v: {o: p for o, p in m.items() if p > 1e-4} for v, m in ref.members.items()
        }
        step.evidence = ref.evidence
        step.tracks.update(ref.tracks)
        verdict = self._event_verdict(clause, ref)
        if verdict is not None:
            step.refuse(verdict.status, verdict.reason, verdict.question, verdict.evidence)
            return
        conj = R.conjunctions(clause.tree)
        set_vars = set_variables(clause) | set(conj)
        R.exclude(clause, ref, self.objects, self.ambiguity_ratio)
        verdict = (
            self._relations(clause, ref, t, clause.target[0])
            if len(clause.target or []) == 1
            else None
        )
        if verdict is not None:
            step.refuse(verdict.status, verdict.reason, verdict.question, verdict.evidence)
            return
        for v in [k for tv in clause.target or [] for k in (*conj.get(tv, []), tv)]:
            verdict = self._check_reference(v, clause, ref, set_vars)
            if verdict is not None:
                step.refuse(verdict.status, verdict.reason, verdict.question, verdict.evidence)
                return
        g = self.dcg.ground(clause, self.world, ref.members, beam=self.beam)
        verdict, targets = self._one_of(clause, conj, list(g.targets), ref.members)
        step.action = g.action
        if verdict is not None:
            step.refuse(verdict.status, verdict.reason, verdict.question, verdict.evidence)
            return
        step.targets, step.destination = list(targets), g.destination
        step.confidence, step.runner_up, step.graph = g.confidence, g.runner_up, g.graph
        if not targets:
            step.refuse("no-referent", "no object fits the command")
            return
        if g.confidence < self.min_confidence:
            alt = (g.runner_up or {}).get("targets") or []
            a = self.objects.get(targets[0])
            b = self.objects.get(alt[0]) if alt else None
            q = S.question(a, b) if a and b and a.id != b.id else "Which object do you mean?"
            step.refuse(
                "ambiguous",
                f"the command's grounding is uncertain (confidence "
                f"{g.confidence:.2f} below {self.min_confidence})",
                q,
            )
            return
        self.discourse_.introduce(
            dict.fromkeys(targets, 1.0), plural=len(targets) > 1, evidence=ref.evidence, t=t
        )
        if self.make_plans and g.action is not None:
            self._plan(step, g.action, targets, g.destination)

    # -- the plan --------------------------------------------------------------------------
    def _plan(self, step: GroundingStep, action: str, targets: list[str], dest: str | None) -> None:
        try:
            step.plan = plan_command(self.world, self.frames, step.t, action, targets, dest)
        except (PlanningError, InputError) as e:
            step.plan_error = str(e)


def track_samples(res: Any) -> dict[str, list[tuple[float, int | None]]]:
    """A TrackerResult's tracks as variable -> [(frame time, detection index or None)]."""
    times = list(getattr(res, "times", None) or [])
    return {
        v: list(zip(times, dets, strict=False))
        for v, dets in (getattr(res, "tracks", None) or {}).items()
    }


def ground_recording(
    rec_path: str | Path,
    *,
    state: FactState | None = None,
    beam: int = 8,
    plan: bool = False,
    grounder_kwargs: dict[str, Any] | None = None,
) -> GroundingReport:
    """Run the filter over every utterance of a recording, in time order.

    Detections come from the ``/perception/detections`` cache when present, else
    from the detector (``tgg_cli.perception.detect_recording``).  A recording without a
    world model (a camera's) takes its symbols from the first frame's detections
    (``tgg_cli.perception.world.world_model_from_detections``).  ``state`` (K) is
    updated in place; the caller saves it.  With ``plan`` each grounded command
    carries its Baxter plan (``GroundingStep.plan``).
    """
    from tgg_cli.recording import Recording

    rec = Recording(rec_path)
    world = rec.world_model()
    detections = rec.detections()
    if detections is None:
        from tgg_cli.perception import detect_recording

        detections = detect_recording(rec)
    if not world:  # a camera's recording: the objects seen first are the world's symbols
        from tgg_cli.perception.world import world_model_from_detections

        world = world_model_from_detections(detections)
    if not world:
        raise InputError(
            f"{rec_path}: no world model (/world/objects) and no object detected; cannot ground"
        )
    grounder = TemporalGrounder(
        world, detections, state=state, beam=beam, plan=plan, **(grounder_kwargs or {})
    )
    for u in sorted(rec.utterances(), key=lambda u: u.t):
        grounder.step(u)
    grounder.finish(max(rec.duration_s, grounder._times[-1] if grounder._times else 0.0))
    return grounder.report()
