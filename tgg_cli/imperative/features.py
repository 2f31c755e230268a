"""Feature functions of the DCG's log-linear factors.

A factor compares one phrase λ_i with one candidate symbol γ_ij given the true
groundings Φ_c of the phrase's children and the declarative groundings of the
phrase's variable (paper eq. 9).  Its features conjoin the phrase's words with
the candidate's properties (class, colour, size, what it stands on, region and
action names), the children's true groundings, and the declarative grounding
probability of the candidate for the phrase's variable.  Features are sparse:
a mapping name -> value (mostly 1.0).  Each word also contributes its lexicon
lexeme ("mugs" -> Cup), so that synonyms and plurals share weights.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from tgg_cli.imperative.symbols import Symbol
from tgg_cli.language.forms import Phrase
from tgg_cli.recording.types import WorldObject

Features = dict[str, float]

# lexeme -> the candidate property value it names
_LEX_VALUES: dict[str, dict[str, str]] = {
    "cls": {
        "Fruit": "fruit",
        "Cup": "cup",
        "Box": "box",
        "Can": "can",
        "Block": "block",
        "Tray": "tray",
    },
    "col": {"Red": "red", "Green": "green", "Yellow": "yellow"},
    "size": {"Small": "small", "Large": "large"},
}


def phrase_words(phrase: Phrase) -> list[str]:
    """The phrase's own words, lower-cased, multi-word tokens split."""
    out: list[str] = []
    for w in phrase.words:
        out.extend(str(w).lower().split())
    return out


def lexemes(words: list[str], tokens: tuple[str, ...] = ()) -> list[str]:
    """The lexicon's canonical names of the words ("mugs" -> "Cup", "big" -> "Large"),
    and of the phrase's multi-word tokens ("get rid of" -> "PackUp").

    Word features generalise to synonyms and plural forms through these.
    """
    from tgg_cli.language.lexicon import MULTIWORD, lookup

    out = []
    for w in words:
        name = lookup(w).name
        if name and name not in out:
            out.append(name)
    for t in tokens:
        e = MULTIWORD.get(tuple(str(t).lower().split()))
        if e is not None and e.name and e.name not in out:
            out.append(e.name)
    return out


def subtree_words(phrase: Phrase) -> list[str]:
    """All the words under a phrase (its own and its descendants')."""
    out = phrase_words(phrase)
    for c in phrase.children:
        out.extend(subtree_words(c))
    return out


@dataclass
class PhraseContext:
    """What a factor may look at besides the candidate.

    ``children`` pairs each child phrase with its true groundings (in the
    hypothesis being scored); ``referent`` is the declarative grounding of the
    phrase's variable (object id -> probability) or None when there is none.
    """

    phrase: Phrase
    children: list[tuple[Phrase, frozenset[Symbol]]]
    referent: Mapping[str, float] | None
    is_set: bool = False  # plural NP or fact NP: may denote several objects
    parser_action: str | None = None  # the parser's action for the clause (PickUp, ...)
    words: list[str] = field(default_factory=list)
    lex: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        if not self.words:
            self.words = phrase_words(self.phrase)
        if not self.lex:
            # a command's multi-word verb ("get rid of") also gives its own lexeme
            self.lex = lexemes(self.words, self.phrase.words if self.phrase.kind == "VP" else ())


def factor_features(ctx: PhraseContext, cand: Symbol, world: Mapping[str, WorldObject]) -> Features:
    """f(λ_i, γ_ij, Φ_c, Φ_dec) for one phrase-candidate pair."""
    pk = ctx.phrase.kind
    f: Features = {f"b|{pk}|{cand.kind}": 1.0}
    if cand.kind == "object":
        _object_features(f, ctx, cand, world)
    elif cand.kind == "aggregate":
        _aggregate_features(f, ctx)
    elif cand.kind == "region":
        _region_features(f, ctx, cand)
    elif cand.kind in ("action", "constraint"):
        _command_features(f, ctx, cand)
    return f


def _object_features(
    f: Features, ctx: PhraseContext, cand: Symbol, world: Mapping[str, WorldObject]
) -> None:
    pk = ctx.phrase.kind
    o = world[cand.ref]  # type: ignore[index]
    for w in ctx.words:
        f[f"w|{w}|cls|{o.cls}"] = 1.0
        f[f"w|{w}|col|{o.colour}"] = 1.0
        f[f"w|{w}|size|{o.size}"] = 1.0
        f[f"w|{w}|obj"] = 1.0
    for x in ctx.lex:
        f[f"lex|{x}|cls|{o.cls}"] = 1.0
        f[f"lex|{x}|col|{o.colour}"] = 1.0
        f[f"lex|{x}|size|{o.size}"] = 1.0
        # the word names a property the candidate has (or lacks)
        for prop, value in (("cls", o.cls), ("col", o.colour), ("size", o.size)):
            named = _LEX_VALUES[prop].get(x)
            if named is not None and value is not None:
                f[f"{pk}|{prop}|{'match' if named == value else 'miss'}"] = 1.0
    mode = "set" if ctx.is_set else "one"
    ref = ctx.referent
    if ref:
        p = float(ref.get(o.id, 0.0))
        mx = max(ref.values())
        others = [v for k, v in ref.items() if k != o.id]
        second = max(others) if others else 0.0
        rel = p / mx if mx > 0 else 0.0
        f[f"{pk}|{mode}|p"] = p
        f[f"{pk}|{mode}|prel"] = rel
        f[f"{pk}|{mode}|logp"] = max(math.log(max(p, 1e-9)), -10.0) / 10.0
        f[f"{pk}|{mode}|margin"] = p - second
        if mx > 0 and p >= mx:
            f[f"{pk}|{mode}|ismax"] = 1.0
        for th in (0.25, 0.5, 0.75, 0.8, 0.9):
            if p >= th:
                f[f"{pk}|{mode}|p>={th}"] = 1.0
            if rel >= th:
                f[f"{pk}|{mode}|rel>={th}"] = 1.0
    else:
        f[f"{pk}|noref"] = 1.0
    for child, true in ctx.children:
        ck = child.kind
        if cand in true:
            f[f"{pk}|child|{ck}|true"] = 1.0
        elif any(s.kind == "object" for s in true):
            f[f"{pk}|child|{ck}|false"] = 1.0
        if ck == "PP":
            for s in true:
                if s.kind != "region":
                    continue
                target = s.ref if s.name == "on" else s.name
                tag = "match" if o.on == target else "miss"
                for w in phrase_words(child):
                    f[f"pp|{w}|{s.name}|{tag}"] = 1.0


def _aggregate_features(f: Features, ctx: PhraseContext) -> None:
    pk = ctx.phrase.kind
    nonempty = [
        c
        for c, true in ctx.children
        if any(s.kind == "object" for s in true) and c.kind in ("NP", "PRO", "CONJ")
    ]
    if len(nonempty) > 1:
        f[f"{pk}|agg|children>1"] = 1.0
    if ctx.is_set:
        f[f"{pk}|agg|set"] = 1.0
    ref = ctx.referent
    if ref:
        mx = max(ref.values())
        n_high = sum(1 for v in ref.values() if v >= 0.75)
        n_rel = sum(1 for v in ref.values() if mx > 0 and v / mx >= 0.75)
        if n_high > 1:
            f[f"{pk}|agg|high>1"] = 1.0
        if n_rel > 1:
            f[f"{pk}|agg|{'set' if ctx.is_set else 'one'}|rel>1"] = 1.0
    for w in ctx.words:
        f[f"w|{w}|agg"] = 1.0


def _region_features(f: Features, ctx: PhraseContext, cand: Symbol) -> None:
    for w in ctx.words:
        f[f"w|{w}|reg|{cand.name}"] = 1.0
    for child, true in ctx.children:
        for w in subtree_words(child):
            f[f"cw|{w}|reg|{cand.name}"] = 1.0
        objs = {s.ref for s in true if s.kind == "object"}
        if cand.name == "on":
            f["reg|on|child_true" if cand.ref in objs else "reg|on|child_false"] = 1.0
        elif objs:
            f[f"reg|{cand.name}|child_has_object"] = 1.0


def _command_features(f: Features, ctx: PhraseContext, cand: Symbol) -> None:
    tag = f"{cand.kind[:3]}|{cand.name}"
    for w in ctx.words:
        f[f"w|{w}|{tag}"] = 1.0
    for x in ctx.lex:
        f[f"lex|{x}|{tag}"] = 1.0
    for a, b in zip(ctx.words, ctx.words[1:], strict=False):
        f[f"ww|{a}_{b}|{tag}"] = 1.0
    if ctx.parser_action:
        f[f"parser|{ctx.parser_action}|{tag}"] = 1.0
    for child, true in ctx.children:
        if child.kind == "PP":
            f[f"{tag}|has_pp"] = 1.0
            for s in true:
                if s.kind == "region":
                    f[f"{tag}|pp_reg|{s.name}"] = 1.0
        if any(s.kind == "aggregate" for s in true):
            f[f"{tag}|child_agg"] = 1.0
