"""A stand-in parser for the corpus generator's templates, for the DCG and grounding
tests: it builds the same clause shapes as the real parser for those templates."""

from __future__ import annotations

import re

from tgg_cli.errors import ParseError
from tgg_cli.language.forms import Clause, ParsedUtterance, Phrase, Predicate

_VERBS = [
    ("pick up", "PickUp"),
    ("lift", "PickUp"),
    ("grab", "PickUp"),
    ("point at", "Point"),
    ("point to", "Point"),
    ("pack up", "PackUp"),
    ("put", "Place"),
    ("place", "Place"),
]
_CLS = {
    "fruit": "Fruit",
    "cup": "Cup",
    "box": "Box",
    "can": "Can",
    "table": "Table",
    "bin": "Bin",
    "fruits": "Fruit",
    "cups": "Cup",
    "boxes": "Box",
    "cans": "Can",
}
_ADJ = {
    "red": "Red",
    "green": "Green",
    "yellow": "Yellow",
    "small": "Small",
    "big": "Large",
    "large": "Large",
}
_EVENTS = {"put down": "PutDown", "picked up": "PickUp", "slid": "Slide"}


class _Vars:
    def __init__(self) -> None:
        self.names = iter("xyzwvutsrqp")

    def new(self) -> str:
        return next(self.names)


def _np(text: str, vs: _Vars, preds: list[Predicate], plural: list[str]) -> Phrase:
    text = text.strip()
    if " and " in text:
        a, b = text.split(" and ", 1)
        v = vs.new()
        kids = [_np(a, vs, preds, plural), _np(b, vs, preds, plural)]
        plural.append(v)
        return Phrase("CONJ", ("and",), kids, v)
    v = vs.new()
    if text in ("it", "them"):
        preds.append(Predicate("Anaphor", (v,)))
        if text == "them":
            plural.append(v)
        return Phrase("PRO", (text,), [], v)
    m = re.match(r"^my (\w+)$", text)
    if m:
        n = m.group(1)
        if n in _CLS:
            preds += [Predicate("Mine", (v,)), Predicate(_CLS[n], (v,))]
        else:
            preds.append(Predicate(n.capitalize(), (v,)))
        return Phrase("NP", ("my", n), [], v)
    words = text.split()
    if words[0] != "the":
        raise ParseError(text)
    head = [words[0]]
    i = 1
    while i < len(words) and words[i] in _ADJ:
        preds.append(Predicate(_ADJ[words[i]], (v,)))
        head.append(words[i])
        i += 1
    if i >= len(words) or words[i] not in _CLS:
        raise ParseError(text)
    preds.append(Predicate(_CLS[words[i]], (v,)))
    if words[i].endswith("s") and words[i] != "fruits" or words[i] == "fruits":
        if words[i] in ("fruits", "cups", "boxes", "cans"):
            plural.append(v)
    head.append(words[i])
    rest = " ".join(words[i + 1 :])
    kids: list[Phrase] = []
    if rest.startswith("on "):
        sub = _np(rest[3:], vs, preds, plural)
        preds.append(Predicate("On", (v, sub.var or "")))
        kids.append(Phrase("PP", ("on",), [sub]))
    elif rest:
        ev = rest.removeprefix("that ").removeprefix("i ").strip()
        if ev not in _EVENTS:
            raise ParseError(text)
        h = vs.new()
        preds += [Predicate("Human", (h,)), Predicate(_EVENTS[ev], (h, v), tense="past")]
        kids.append(Phrase("RC", tuple(rest.split()), [], v))
    return Phrase("NP", tuple(head), kids, v)


def standin_parse(text: str) -> ParsedUtterance:
    t = text.lower().strip().rstrip(".")
    for verb, action in _VERBS:  # noqa: B007 (used after the break)
        if t.startswith(verb + " "):
            rest = t[len(verb) + 1 :]
            break
        if verb.endswith(" up") and t.startswith(verb.split()[0] + " ") and t.endswith(" up"):
            rest = t[len(verb.split()[0]) + 1 : -3]
            break
    else:
        raise ParseError(text)
    vs = _Vars()
    preds: list[Predicate] = []
    plural: list[str] = []
    dest_np = None
    if action == "Place":
        rest, _, dest = rest.rpartition(" on ")
        dest_np = _np(dest, vs, preds, plural)
    target = _np(rest, vs, preds, plural)
    kids = [target] + ([Phrase("PP", ("on",), [dest_np])] if dest_np else [])
    tree = Phrase("VP", tuple(verb.split()), kids)
    clause = Clause(
        "imperative",
        preds,
        action=action,
        target=[target.var or ""],
        destination=dest_np.var if dest_np else None,
        plural=plural,
        tree=tree,
        text=text,
    )
    return ParsedUtterance(text, [clause])
