"""Never act on a guess: when a reference is refused, and the question or reason.

A wrong action is the worst thing the robot can do, worse than a question and far
worse than a refusal.  Every check here returns a :class:`Verdict` (status,
one-sentence reason, question, evidence) or None when the reference is safe:

* an event reference ("the box I slid") whose best track does not beat the null
  hypothesis (no such event, ``EventTest``) by the calibrated threshold is
  ``no-referent``, saying what was seen instead;
* two objects that fit about equally (a singular reference) are ``ambiguous``,
  with a question that names them by what tells them apart;
* a fact nothing is known to have, or that no object clearly has, is
  ``no-referent``;
* a referent described by a static relation that no candidate stands in now ("the
  can on the box" when no can is on a box) is ``no-referent`` (:func:`relation_verdict`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from tgg_cli.grounding.referents import EventTest
from tgg_cli.recording.types import WorldObject

# The event test's constants [nats], calibrated on the corpus's 96 seed clips by
# benchmarks/null_hypothesis.py (docs/model.md "Event references"):
EVENT_THRESHOLD = 30.0  # the event's track against the background (1 of 96 true below)
RIVAL_EVENT_MARGIN = 12.0  # another action explaining the same motion better by more refutes it

EVENT_WORDS = {
    "PickUp": ("picked up", "being picked up"),
    "PutDown": ("put down", "being put down"),
    "Slide": ("slid", "being slid"),
    "MoveToward": ("moved toward you", "being moved toward you"),
    "MoveAwayFrom": ("moved away from you", "being moved away from you"),
    "Approach": ("approached", "being approached"),
}


RELATION_WORDS = {
    "On": "on",
    "Under": "under",
    "Near": "near",
    "LeftOf": "left of",
    "RightOf": "right of",
    "InFrontOf": "in front of",
    "Behind": "behind",
}
RELATION_HOLDS = 0.5  # P(relation) of the chosen object below this: it does not hold


@dataclass
class Verdict:
    """A refusal: ``status`` (ambiguous | no-referent), ``reason``, optional question."""

    status: str
    reason: str
    question: str | None = None
    evidence: dict[str, Any] = field(default_factory=dict)


def odds(p: float) -> float:
    p = min(max(p, 1e-6), 1 - 1e-6)
    return p / (1 - p)


def describe(o: WorldObject) -> str:
    """ "the red cup" (what the world model knows of an object), else its id."""
    words = [w for w in (o.colour, o.cls) if w]
    return ("the " + " ".join(words)) if words else o.id


def question(a: WorldObject, b: WorldObject) -> str:
    """ "Which cup: the red one or the green one?" for two competing objects."""
    if a.cls == b.cls:
        head = f"Which {a.cls}"
        if a.colour and b.colour and a.colour != b.colour:
            return f"{head}: the {a.colour} one or the {b.colour} one?"
        if a.size and b.size and a.size != b.size:
            return f"{head}: the {a.size} one or the {b.size} one?"
        left, right = (a, b) if a.position[1] >= b.position[1] else (b, a)
        return f"{head}: the one on the left ({left.id}) or the one on the right ({right.id})?"
    return f"Which one: {describe(a)} or {describe(b)}?"


def ambiguous_between(
    ids: Sequence[str],
    objects: Mapping[str, WorldObject],
    reason: str,
    evidence: dict[str, Any] | None = None,
) -> Verdict:
    a, b = objects.get(ids[0]), objects.get(ids[1])
    q = question(a, b) if a is not None and b is not None else "Which object do you mean?"
    return Verdict("ambiguous", reason, q, {"candidates": list(ids), **(evidence or {})})


def event_verdict(
    test: EventTest, description: str, objects: Mapping[str, WorldObject], *, singular: bool
) -> Verdict | None:
    """The null hypothesis of an event reference: refused when no object of the
    ``description`` ("box") did the event, saying what was seen instead; ambiguous
    when a singular reference fits several objects that did it."""
    past, being = EVENT_WORDS.get(test.event, (test.event, test.event))
    if not test.did:
        reason = f"I saw no {description} {being}"
        evidence: dict = {
            "event_test": test.to_json(),
            "t0": None,
            "t1": None,
            "source": "no event",
        }
        seen = [c for c in test.candidates + test.others if c.llr]
        if seen:
            c = max(seen, key=lambda c: c.llr[c.best])
            o = objects.get(c.object)
            what = describe(o) if o is not None else c.object
            reason += (
                f"; I saw {what} {EVENT_WORDS.get(c.best, (c.best,))[0]} at "
                f"{c.interval[0]:.1f}–{c.interval[1]:.1f} s"
            )
            evidence.update(
                t0=round(c.interval[0], 3),
                t1=round(c.interval[1], 3),
                source="seen instead",
                object=c.object,
                event=c.best,
            )
        return Verdict("no-referent", reason, None, evidence)
    if singular and len(test.did) >= 2:
        return ambiguous_between(
            test.did,
            objects,
            (
                f"both {test.did[0]} and {test.did[1]} were {past}"
                if len(test.did) == 2
                else f"{', '.join(test.did)} were all {past}"
            ),
            {"event_test": test.to_json()},
        )
    return None


def singular_verdict(
    d: Mapping[str, float], objects: Mapping[str, WorldObject], ratio: float, what: str
) -> Verdict | None:
    """A singular reference: refused when nothing fits or the runner-up fits at least
    ``ratio`` times as well as the best."""
    top = sorted(d.items(), key=lambda kv: -kv[1])
    if not top or top[0][1] <= 0.0:
        return Verdict("no-referent", f"no object fits {what}")
    if len(top) > 1 and top[1][1] >= ratio * top[0][1]:
        return ambiguous_between(
            [top[0][0], top[1][0]],
            objects,
            f"{top[0][0]} and {top[1][0]} fit {what} equally well",
            {"distribution": {o: round(p, 4) for o, p in top[:4]}},
        )
    return None


def belief_verdict(
    m: Mapping[str, float], objects: Mapping[str, WorldObject], odds_ratio: float, what: str
) -> Verdict | None:
    """ "my fruit": one object, the one whose belief is clearly highest."""
    top = sorted(m.items(), key=lambda kv: -kv[1])
    ev = {"beliefs": {o: round(p, 4) for o, p in top[:4]}}
    if not top or top[0][1] <= 0.5:
        return Verdict("no-referent", f"no object is known to be {what}", None, ev)
    if len(top) > 1 and odds(top[1][1]) >= odds_ratio * odds(top[0][1]):
        return ambiguous_between(
            [top[0][0], top[1][0]], objects, f"{top[0][0]} and {top[1][0]} are both {what}", ev
        )
    return None


def set_verdict(
    m: Mapping[str, float],
    objects: Mapping[str, WorldObject],
    membership: float,
    ratio: float,
    what: str,
) -> Verdict | None:
    """A set ("my snack", "them"): some object must clearly belong to it."""
    top = sorted(m.items(), key=lambda kv: -kv[1])
    ev = {"memberships": {o: round(p, 4) for o, p in top[:6]}}
    if not top or top[0][1] < 0.05:
        return Verdict("no-referent", f"no object is {what}", None, ev)
    if top[0][1] < membership:
        close = [o for o, p in top if p >= ratio * top[0][1]]
        if len(close) >= 2:
            return ambiguous_between(close, objects, f"no object is clearly {what}", ev)
        if top[0][1] < 0.5:
            return Verdict("no-referent", f"no object is known to be {what}", None, ev)
    return None


def relation_verdict(
    target: WorldObject,
    relation: str,
    other: str,
    holds: float,
    partner: WorldObject | str | None,
    description: str,
) -> Verdict | None:
    """The chosen object must itself stand in the described relation ("the can on top
    of the crate"): the tracker ranks the candidates against each other, so when no
    can is on a crate it still ranks one first.  ``holds``: P(relation) of ``target``
    with its best partner (``partner``), from where they are now; ``other``: how the
    partner was described ("box", "table")."""
    if holds >= RELATION_HOLDS:
        return None
    words = RELATION_WORDS.get(relation, relation)
    near = f"; {describe(target)} is not {words} " + (
        f"the {partner}"
        if isinstance(partner, str)
        else describe(partner)
        if partner is not None
        else f"any {other}"
    )
    return Verdict(
        "no-referent",
        f"I see no {description} {words} a {other}{near}",
        None,
        {
            "relation": relation,
            "object": target.id,
            "partner": partner if isinstance(partner, str) or partner is None else partner.id,
            "p_relation": round(holds, 3),
        },
    )


def pronoun_verdict(ante: Any, number: str, objects: Mapping[str, WorldObject]) -> Verdict | None:
    """A pronoun of ``number`` ("singular": it, that one; "plural": them, those) against
    its antecedent (``discourse.Antecedent`` or None): none → ``no-referent``; an
    aggregate that may or may not take in an object (membership between 0.35 and 0.8
    of the best) → a question; "them" for one object → ``no-referent``; "it" for
    several → ``ambiguous``."""
    word = "them" if number == "plural" else "it"
    if ante is None:
        return Verdict(
            "no-referent", f"I do not know what {word!r} refers to: nothing was mentioned before"
        )
    named = ante.objects()
    mx = max(ante.referent.values(), default=0.0)
    unsure = [o for o, w in ante.referent.items() if mx > 0 and 0.35 <= w / mx < 0.8]
    if ante.plural and unsure:
        return ambiguous_between(
            sorted(unsure, key=lambda o: -ante.referent[o]) + named,
            objects,
            f"{word!r} may or may not take in {', '.join(sorted(unsure))}",
            {"antecedent": {o: round(w, 3) for o, w in ante.referent.items()}},
        )
    if number == "plural" and len(named) < 2:
        return Verdict(
            "no-referent",
            f"{word!r} needs several objects, but only "
            f"{', '.join(named) or 'nothing'} was mentioned before",
            None,
            {"antecedent": named},
        )
    if number == "singular" and len(named) > 1:
        return ambiguous_between(
            named, objects, f"{word!r} could be any of {', '.join(named)}", {"antecedent": named}
        )
    return None
