"""Word categories: normalised words -> the tokens the grammar is written over.

:func:`tokenise` looks every word up in the lexicon (:mod:`lexicon`) and merges
multi-word tokens; some readings depend on the neighbouring words (its docstring).
"""

from __future__ import annotations

from tgg_cli.language.forms import EVENTS
from tgg_cli.language.lexicon import (
    MAX_MULTI,
    MULTIWORD,
    NOUN_READINGS,
    Entry,
    lookup,
)

# categories that can start a nominal after "this"/"that"/"these"/"those"
_NOMINAL = frozenset({"ADJ", "NOUN", "UNK", "MIDDLE"})
_DEMONSTRATIVES = {"this": "PRON", "that": "THAT", "these": "PRON", "those": "PRON"}
# before a nominal these are adjectives ("the left cup", "the middle one")
_POSITIONS = frozenset({"LEFT", "RIGHT", "MIDDLE"})
_QUANTIFIERS = frozenset({"all", "both", "each", "either"})
_DET_WORDS = frozenset({"the", "my", "our", "your", "these", "those"})
_PARTICIPLES = frozenset({"part", "past_part", "base_past"})
_INDEFINITES = frozenset({"something", "anything", "everything"})
_GET = {"get": "present", "gets": "present", "got": "past", "gotten": "past"}


def tokenise(words: list[str]) -> list[tuple[str, str, Entry]]:
    """Categorise normalised words: a list of ``(category, word, entry)``.

    Some readings depend on the next word: a demonstrative before a nominal is a
    determiner ("that cup"), otherwise a pronoun ("pick that up", "those are mine")
    or, for "that", a relative pronoun; "left"/"right"/"middle" before a nominal are
    adjectives ("the left cup"); "orange" before a nominal is a colour, else a fruit;
    "going to"/"about to" are one future auxiliary.  Multi-word prepositions,
    positions and directions ("next to", "on the right", "closer to") become one
    token.
    """
    out: list[tuple[str, str, Entry]] = []
    n = len(words)
    i = 0
    while i < n:
        w = words[i]
        nxt = words[i + 1] if i + 1 < n else None
        if w in _QUANTIFIERS and nxt is not None:
            span = (
                2
                if nxt in _DET_WORDS
                else 3
                if (nxt == "of" and i + 2 < n and words[i + 2] in _DET_WORDS)
                else 0
            )
            if span:  # "all the", "both of my": one DET
                last = lookup(words[i + span - 1])
                out.append(("DET", " ".join(words[i : i + span]), Entry("DET", last.name, "pl")))
                i += span
                continue
        if (
            w in _GET
            and nxt is not None
            and lookup(nxt).category.startswith("V_")
            and lookup(nxt).form in ("part", "past", "past_part", "base_past")
        ):
            # "the tin that got pushed": a passive with "get"
            out.append(("BE", w, Entry("BE", None, _GET[w])))
            i += 1
            continue
        if w in _INDEFINITES:
            # "something yellow" is read as "yellow something": the adjectives first
            j = i + 1
            while j < n and lookup(words[j]).category == "ADJ":
                out.append(("ADJ", words[j], lookup(words[j])))
                j += 1
            out.append(("NOUN", w, lookup(w)))
            i = j
            continue
        if w in ("going", "about") and nxt == "to":
            out.append(("AUX", f"{w} to", Entry("AUX", None, "future")))
            i += 2
            continue
        for span in range(min(MAX_MULTI, n - i), 1, -1):
            e = MULTIWORD.get(tuple(words[i : i + span]))
            if (
                e is not None
                and e.category == "REGION"
                and i + span < n
                and lookup(words[i + span]).category in _NOMINAL
            ):
                e = None  # "at the middle one": not a position
            if e is not None:
                out.append((e.category, " ".join(words[i : i + span]), e))
                i += span
                break
        else:
            e = None
        if e is not None:
            continue
        e = lookup(w)
        cat = e.category
        if w in _DEMONSTRATIVES:
            if nxt is not None and lookup(nxt).category in _NOMINAL:
                cat = "DET"
                e = Entry("DET", None, "pl" if w in ("these", "those") else None)
            else:
                cat = _DEMONSTRATIVES[w]
                e = Entry(cat, "Anaphor", "pl" if w in ("these", "those") else None)
        elif cat in _POSITIONS and nxt is not None and lookup(nxt).category in _NOMINAL:
            cat = "ADJ"
            e = Entry("ADJ", e.name)
        elif w == "orange" and not _before_noun(words, i + 1):
            cat = "NOUN"
            e = Entry("NOUN", "Fruit")
        elif cat == "LOC":
            # "the cup (that is) sitting on the box" = "the cup (that is) on the box";
            # "that sits on" = "that is on"
            if out and out[-1][0] in ("THAT", "WHICH"):
                out.append(("BE", w, Entry("BE", None, "present")))
            i += 1
            continue
        elif (
            cat.startswith("V_")
            and e.form in _PARTICIPLES
            and out
            and out[-1][0] == "DET"
            and _before_noun(words, i + 1)
            and e.name in EVENTS
        ):
            # "the slid box" is a reduced relative, "the box that was slid": the
            # adjectives and the noun first, then the passive clause
            j = i + 1
            while lookup(words[j]).category == "ADJ":
                j += 1
            out += tokenise(words[i + 1 : j + 1])
            out += [
                ("THAT", "that", Entry("THAT")),
                ("BE", "was", Entry("BE", None, "past")),
                (cat, w, e),
            ]
            i = j + 1
            continue
        elif (
            cat.startswith("V_")
            and e.form in _PARTICIPLES
            and out
            and out[-1][0] == "DET"
            and _before_noun(words, i + 1)
        ):
            # a participle of no person's event before a noun: a modifier, dropped
            # like an unknown one
            cat, e = "UNK", Entry("UNK", None, "participle")
        elif w in NOUN_READINGS and out and out[-1][0] in ("DET", "ADJ"):
            cat = "NOUN"  # "in the bin": the noun, not "to bin"
            e = NOUN_READINGS[w]
        elif cat == "WHICH" and out and out[-1][0] in ("NOUN", "ADJ", "PRON"):
            cat = "THAT"  # "the cup which I ...": a relative pronoun
        if cat == "UNK":
            # an unknown word can only be a modifier ("the cracker box"); the grammar
            # reads it as an adjective, the interpreter drops it or refuses it
            cat = "ADJ"
        out.append((cat, w, e))
        i += 1
    return _embedded_seeing(out)


_AUXILIARIES = frozenset({"AUX", "BE", "NOT"})


def _embedded_seeing(toks: list[tuple[str, str, Entry]]) -> list[tuple[str, str, Entry]]:
    """ "you saw me pick up the apple" states what the person did: the seer and the
    verb of seeing go, the one seen takes their auxiliaries ("you didn't see me ..."
    -> "me didn't ..."; "the crate you watched me nudge" -> "the crate me nudge")."""
    out = list(toks)
    for k in range(len(out) - 1, 0, -1):
        if out[k][0] != "V_SEE" or k + 1 >= len(out) or out[k + 1][0] != "PERS":
            continue
        j = k
        while j > 0 and out[j - 1][0] in _AUXILIARIES:
            j -= 1
        if j == 0 or out[j - 1][0] not in ("PERS", "NOUN"):
            continue
        start = j - 1
        if out[start][0] == "NOUN" and start > 0 and out[start - 1][0] == "DET":
            start -= 1  # "the robot saw me ..."
        out[start : k + 2] = [out[k + 1], *out[j:k]]
    return out


def _before_noun(words: list[str], i: int) -> bool:
    """True when ``words[i:]`` starts with adjectives and then a noun."""
    while i < len(words) and lookup(words[i]).category == "ADJ":
        i += 1
    return i < len(words) and lookup(words[i]).category in ("NOUN", "UNK")
