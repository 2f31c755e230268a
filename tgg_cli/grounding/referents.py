"""From a clause and the evidence to candidate distributions over the world's objects.

Pure functions: nothing here keeps state between utterances (that is
:mod:`tgg_cli.grounding.discourse`) or decides whether an answer is safe (that is
:mod:`tgg_cli.grounding.safety`).

Two kinds of value per object variable v of a clause:

* a *distribution* P(o is the referent of v), summing to 1 over the objects;
* a *membership* m(o) in [0, 1]: the probability that o belongs to the set the
  noun phrase denotes ("my snack", "the box and the can"), which is what the DCG
  and the fact state K receive for sets and fact descriptions.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from tgg_cli.language.forms import (
    CLASSES,
    COLOURS,
    PROPERTIES,
    RELATIONS,
    Clause,
    Phrase,
    Predicate,
    is_fact,
)
from tgg_cli.language.lexicon import KIND_NOUN_CLASSES, lookup
from tgg_cli.language.semantics import fact_name, singular
from tgg_cli.recording.types import OBJECT_CLASSES, WorldObject
from tgg_cli.tracker.predicates import (
    CLASS_OF,
    FIXED_SYMBOLS,
    SIZE_OF,
    fixed_box,
    relation_log_score,
)

NON_OBJECT = frozenset({"Human", "Robot", "Table", "Bin"})
STATIC = (CLASSES | PROPERTIES) - NON_OBJECT
COMPATIBLE = 0.5  # an object fitting a description at least this fraction as well as the
# best one fits it fully (set membership, partial statements)


@dataclass
class Referents:
    """What the evidence says about each object variable of one clause.

    dists : variable -> object id -> P(o is the referent)
    members : variable -> object id -> membership in [0, 1] (see the module doc)
    evidence : what decided it: {"t0", "t1", "source"} (event, scene, fact, world model)
    compat : variable -> object id -> per-frame fit of a description of the present
        (how well o fits it in a typical frame), for set membership and partial statements
    event : the event test of the clause's event reference, if it has one
        (:class:`EventTest`)
    tracks : variable -> [(t, detection index in that frame, or None when unseen)], the
        sentence tracker's track over its window (for the viz)
    """

    dists: dict[str, dict[str, float]] = field(default_factory=dict)
    members: dict[str, dict[str, float]] = field(default_factory=dict)
    evidence: dict[str, Any] | None = None
    compat: dict[str, dict[str, float]] = field(default_factory=dict)
    event: EventTest | None = None
    tracks: dict[str, list[tuple[float, int | None]]] = field(default_factory=dict)


@dataclass
class EventTest:
    """The null-hypothesis test of an event reference ("the box I slid").

    variable : the patient variable of the event
    event : the event predicate's name ("Slide")
    candidates : the motion intervals of the objects the description can denote,
        each explained by the five actions (:class:`tgg_cli.grounding.events.Explained`)
    others : the same for the objects outside the description that moved
    did : the candidates that did the event, best first
    """

    variable: str
    event: str
    candidates: list[Any] = field(default_factory=list)
    others: list[Any] = field(default_factory=list)
    did: list[str] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        return {
            "variable": self.variable,
            "event": self.event,
            "did": list(self.did),
            "candidates": [c.to_json() for c in self.candidates],
            "others": [c.to_json() for c in self.others],
        }


# --- the tree -------------------------------------------------------------------------------
def phrases(tree: Phrase) -> list[Phrase]:
    """Every phrase of a tree, the root first."""
    out = [tree]
    for c in tree.children:
        out.extend(phrases(c))
    return out


def conjunctions(tree: Phrase | None) -> dict[str, list[str]]:
    """CONJ variable -> the variables of its conjuncts."""
    if tree is None:
        return {}
    out: dict[str, list[str]] = {}
    for ph in phrases(tree):
        if ph.kind == "CONJ" and ph.var:
            out[ph.var] = [c.var for c in ph.children if c.var]
    return out


def clause_variables(clause: Clause) -> list[str]:
    """The clause's variables, those of its phrase tree included, in order."""
    variables = list(clause.variables())
    if clause.tree is not None:
        for ph in phrases(clause.tree):
            if ph.var and ph.var not in variables:
                variables.append(ph.var)
    return variables


def unary_predicates(clause: Clause) -> dict[str, list[Predicate]]:
    """Variable -> the predicates whose first argument it is."""
    by_var: dict[str, list[Predicate]] = {}
    for p in clause.predicates:
        for a in p.args[:1]:
            by_var.setdefault(a, []).append(p)
    return by_var


# --- the world model's symbols --------------------------------------------------------------
def attribute_holds(p: Predicate, o: WorldObject) -> bool | None:
    """Does the symbol ``o`` have the class / colour / size ``p`` names?

    None when the predicate is no such attribute (Object, superlatives, relations)
    or the symbol's attribute is unknown (None, or a class outside the detector's).
    """
    n = p.name
    if n in CLASS_OF and n != "Human":
        return None if o.cls not in OBJECT_CLASSES else o.cls == CLASS_OF[n]
    if n in COLOURS:
        return None if o.colour is None else o.colour == n.lower()
    if n in SIZE_OF:
        return None if o.size is None else o.size == SIZE_OF[n]
    return None


def symbol_mask(
    d: Mapping[str, float], preds: Iterable[Predicate], objects: Mapping[str, WorldObject]
) -> dict[str, float]:
    """Zero the objects whose symbol contradicts a class / colour / size predicate.

    The world model's symbols carry their class, colour and size (paper §2); a
    symbol whose known attribute differs cannot be the referent, whatever the
    detections look like.  Unknown attributes do not constrain.
    """
    out = dict(d)
    for p in preds:
        if len(p.args) != 1 or p.name not in STATIC:
            continue
        for oid in list(out):
            o = objects.get(oid)
            holds = None if o is None else attribute_holds(p, o)
            if holds is not None and holds == p.negated:
                out[oid] = 0.0
    return out


def world_model_distributions(
    preds: Sequence[Predicate], world: Sequence[WorldObject]
) -> dict[str, dict[str, float]]:
    """Without frames: static descriptions against the world model's initial poses."""
    out: dict[str, dict[str, float]] = {}

    def fits(q: Predicate, o: WorldObject) -> bool:
        h = attribute_holds(q, o)
        return True if h is None else h != q.negated

    for v in {a for p in preds for a in p.args}:
        mine = [p for p in preds if p.args == (v,)]
        if any(p.name in NON_OBJECT for p in mine):
            continue
        ok = [o for o in world if all(fits(p, o) for p in mine)]
        for p in preds:
            if p.name == "On" and p.args[0] == v:
                sup = [q for q in preds if q.args == (p.args[1],)]
                if any(q.name == "Table" for q in sup):
                    ok = [o for o in ok if o.on == "table"]
                else:
                    sups = {o.id for o in world if all(fits(q, o) for q in sup)}
                    ok = [o for o in ok if o.on in sups]
        out[v] = {o.id: 1.0 / len(ok) for o in ok} if ok else {}
    return out


# --- names ----------------------------------------------------------------------------------
def name_words(clause: Clause, world: Sequence[WorldObject]) -> dict[str, list[str]]:
    """Variable -> the words of its noun phrase that are part of some object's name:
    words the grammar does not know ("cracker" in "the cracker box") and nouns of a
    kind ("the lemon": ``lexicon.KIND_NOUN_CLASSES``; never the class's own word, and
    never a synonym of it: "the mug" is any cup, whatever the cups are called)."""
    named = [o.name.lower().split() for o in world if o.name]
    if not named or clause.tree is None:
        return {}
    facts = {p.name for p in clause.predicates if is_fact(p.name)}
    out: dict[str, list[str]] = {}
    for ph in phrases(clause.tree):
        if ph.kind != "NP" or not ph.var:
            continue
        for w in ph.words:
            w = w.lower()
            e = lookup(w)
            if e.category == "NOUN" and e.name in STATIC and e.form == "pl":
                w = singular(w)
            specific = e.category == "NOUN" and e.name in KIND_NOUN_CLASSES and w != e.name.lower()
            if not (e.category == "UNK" and fact_name(singular(w)) not in facts) and not specific:
                continue
            if any(w in n for n in named):
                out.setdefault(ph.var, []).append(w)
    return out


def unknown_modifiers(dropped: Sequence[str], world: Sequence[WorldObject]) -> list[str]:
    """Of the modifiers the parser dropped (words it does not know, participles before
    a noun), those that are part of no object's name ("stacked" in "the stacked
    block"; not "cracker" in "the cracker box" when the box is called that)."""
    named = [o.name.lower().split() for o in world if o.name]
    return [w for w in dropped if not any(w.lower() in n for n in named)]


def name_mask(
    d: Mapping[str, float], words: Sequence[str], objects: Mapping[str, WorldObject]
) -> dict[str, float]:
    """Zero the objects whose known name lacks one of ``words``; objects without a
    name are not constrained (what they are called is unknown).  When that would zero
    every candidate, the words narrow nothing (they are another name of the class)."""
    out = dict(d)
    if not words:
        return out
    for oid in out:
        o = objects.get(oid)
        if o is not None and o.name and not all(w in o.name.lower().split() for w in words):
            out[oid] = 0.0
    if not any(p > 0 for p in out.values()):
        # no candidate is called that: the word names the class ("the green mug" for a
        # green cup called "cup"), and narrows nothing
        return dict(d)
    return out


# --- the tracker's answer -------------------------------------------------------------------
def tempered_distributions(
    scores: Mapping[str, Mapping[str, float]],
    n_frames: int,
    objects: Iterable[str],
    *,
    per_frame: bool = False,
) -> dict[str, dict[str, float]]:
    """Referent distributions of a description without an event, from the tracker's
    max-marginal log-scores tempered by the window's length.

    The frames of a static scene are not independent observations: the same
    object is seen again and again, so summing their log-likelihoods would make a
    slight, steady difference between two objects that both fit ("the fruit on the
    table") look certain.  Dividing the log-scores by √n (n frames counted as √n
    independent looks) keeps such references ambiguous, so that later statements
    can fuse with them (paper Fig. 4e), while a clear per-frame difference (on the
    table vs on a box) still decides.  With ``per_frame`` the scores are divided by
    n: how well each object fits the description in a typical frame, which is what
    set membership ("my fruit") asks.
    """
    keep = set(objects)
    n = max(1, n_frames)
    div = float(n) if per_frame else math.sqrt(n)
    out: dict[str, dict[str, float]] = {}
    for v, sc in scores.items():
        sc = {o: x for o, x in sc.items() if o in keep and math.isfinite(x)}
        if not sc:
            continue
        top = max(sc.values())
        w = {o: math.exp((x - top) / div) for o, x in sc.items()}
        z = sum(w.values())
        out[v] = {o: p / z for o, p in w.items()}
    return out


def distinct_marginals(
    ds: Sequence[Mapping[str, float]], *, keep: int = 6, floor: float = 1e-4
) -> list[dict[str, float]] | None:
    """Each distribution conditioned on all of them denoting distinct objects.

    ``ds``: the referent distributions of coordinated singular noun phrases ("the mug
    and the glass").  The joint is P(o_1, …, o_n) ∝ Π d_k(o_k) over assignments of
    distinct objects; the result is each conjunct's marginal of it.  Each conjunct's
    candidates are its ``keep`` likeliest objects at least ``floor`` of its best.
    None when no distinct assignment has weight (nothing to condition on)."""
    import itertools

    if len(ds) > 4:
        return None
    cands = []
    for d in ds:
        top = max(d.values(), default=0.0)
        c = sorted((o for o, p in d.items() if top > 0 and p >= floor * top), key=lambda o: -d[o])[
            :keep
        ]
        cands.append(c)
    out: list[dict[str, float]] = [dict.fromkeys(d, 0.0) for d in ds]
    z = 0.0
    for combo in itertools.product(*cands):
        if len(set(combo)) < len(combo):
            continue
        w = math.prod(d[o] for d, o in zip(ds, combo, strict=True))
        z += w
        for k, o in enumerate(combo):
            out[k][o] += w
    if z <= 0:
        return None
    return [{o: p / z for o, p in m.items()} for m in out]


def compatibility(d: Mapping[str, float]) -> dict[str, float]:
    """r(o) = min(1, d(o) / (COMPATIBLE · max d)): an object that fits a description at
    least COMPATIBLE times as well as the best one fits it fully."""
    mx = max(d.values(), default=0.0)
    return {o: min(1.0, p / (COMPATIBLE * mx)) for o, p in d.items()} if mx > 0 else {}


def normalised(d: Mapping[str, float]) -> dict[str, float]:
    z = sum(d.values())
    return {o: p / z for o, p in d.items()} if z > 0 else {}


# --- static relations, now ------------------------------------------------------------------
def relation_holds(name: str, a: WorldObject | str, b: WorldObject | str, scale: float) -> float:
    """P(name(a, b)) from where the two are now: each an object (its followed pose and
    the world model's extent) or a fixed symbol ("table", "robot", "bin"); the
    tracker's relation score (``tracker.predicates.relation_log_score``)."""

    def box(x: WorldObject | str) -> dict[str, Any]:
        if isinstance(x, str):
            return fixed_box(x)
        import numpy as np

        return {"centre": np.asarray(x.position, float), "extent": np.asarray(x.extent, float)}

    return float(math.exp(float(relation_log_score(name, box(a), box(b), scale))))


def relation_partners(clause: Clause, v: str) -> list[tuple[Predicate, str, str | None]]:
    """The static relations of ``v`` in a clause: (predicate, the other variable, its
    fixed symbol or None), negated ones left out."""
    fixed = {
        p.args[0]: FIXED_SYMBOLS[p.name]
        for p in clause.predicates
        if p.name in FIXED_SYMBOLS and len(p.args) == 1
    }
    out = []
    for p in clause.predicates:
        if (
            p.name in RELATIONS
            and len(p.args) == 2
            and v in p.args
            and not p.negated
            and p.args[0] != p.args[1]
        ):
            other = p.args[1] if p.args[0] == v else p.args[0]
            out.append((p, other, fixed.get(other)))
    return out


def relation_fits(
    rel: Predicate,
    v: str,
    candidates: Sequence[str],
    now: Mapping[str, WorldObject],
    partners: Sequence[WorldObject | str],
    scale: float,
) -> list[tuple[str, float, WorldObject | str | None]]:
    """For each candidate object of ``v``: P(``rel``) with its best partner where they
    are now (:func:`relation_holds`; ``v`` is the relation's first or second
    argument), and that partner (None when there is none but the object itself)."""
    out = []
    for o in candidates:
        a = now[o]
        scored = [
            (relation_holds(rel.name, *((a, b) if rel.args[0] == v else (b, a)), scale), b)
            for b in partners
            if not (isinstance(b, WorldObject) and b.id == o)
        ]
        holds, best = max(scored, key=lambda x: x[0], default=(0.0, None))
        out.append((o, holds, best))
    return out


def exclude(
    clause: Clause, ref: Referents, objects: Mapping[str, WorldObject], ambiguity_ratio: float
) -> None:
    """ "…, not the red one": the objects the excluded phrases single out are no
    candidates for the targets (an excluded phrase that fits several objects about
    equally, the runner-up at least ``ambiguity_ratio`` of the best, removes none of
    them: it does not say which).  ``ref``'s target tables are updated in place."""
    gone: set[str] = set()
    heads = [
        p
        for v in clause.target or []
        for p in clause.predicates
        if p.args == (v,) and p.name in CLASS_OF and not p.negated
    ]
    for x in getattr(clause, "excluded", None) or []:
        d = ref.dists.get(x, {})
        own = [p for p in clause.predicates if p.args == (x,)]
        if not any(p.name in CLASS_OF for p in own):
            # "not the green one": "one" stands for the target's noun
            d = normalised(symbol_mask(d, [type(p)(p.name, (x,)) for p in heads], objects))
        top = sorted(d.items(), key=lambda kv: -kv[1])
        if top and top[0][1] > 0 and (len(top) < 2 or top[1][1] < ambiguity_ratio * top[0][1]):
            gone.add(top[0][0])
    if not gone:
        return
    for v in clause.target or []:
        for table in (ref.dists, ref.members):
            if v in table:
                table[v] = {o: (0.0 if o in gone else p) for o, p in table[v].items()}
        ref.dists[v] = normalised(ref.dists.get(v, {}))
