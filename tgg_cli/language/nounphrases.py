"""Noun phrases: from an ``np`` subtree to its referent variable and description.

:class:`NounPhrases` is the part of the interpreter (:mod:`semantics`) that reads
noun phrases; it holds the per-utterance state (the words, their lexicon entries,
the dropped modifiers, the variable counter).  A noun phrase gives a
:class:`NounPhrase`: its variable, its predicates in the order of the module
docstring of :mod:`semantics`, its phrase for the DCG, and the facts its own words
name (``facts``: "my snack", "the fragile cup" — what a copula may move to the
asserted side, see :mod:`copula`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from lark import Token, Tree

from tgg_cli.errors import ParseError
from tgg_cli.language.forms import CLASSES, Phrase, Predicate, is_fact
from tgg_cli.language.lexicon import Entry

if TYPE_CHECKING:  # the relative clauses' reader
    RC = tuple[list[Predicate], list[Predicate], Phrase]


def fact_name(word: str) -> str:
    """A fact predicate named after a word: "fresh" -> "Fresh"."""
    return word[:1].upper() + word[1:]


def singular(word: str) -> str:
    """A plural noun's singular, for naming facts ("snacks" -> "snack")."""
    if len(word) > 4 and word.endswith("ies"):
        return word[:-3] + "y"
    if len(word) > 3 and word.endswith(("ches", "shes", "xes", "sses")):
        return word[:-2]
    if len(word) > 3 and word.endswith("s") and not word.endswith(("ss", "us", "is")):
        return word[:-1]
    return word


@dataclass
class NounPhrase:
    """The meaning of a noun phrase: its referent and everything said of it."""

    var: str
    preds: list[Predicate]
    phrase: Phrase
    plural: bool = False
    facts: list[str] = field(default_factory=list)  # facts its own words name
    negative: bool = False  # "none of the cans", "neither ... nor"


def aggregate(nps: list[NounPhrase]) -> Phrase:
    """One phrase for a list of noun phrases: the phrase itself, or a CONJ of them."""
    if len(nps) == 1:
        return nps[0].phrase
    return Phrase("CONJ", ("and",), [np.phrase for np in nps])


def agent_class(np: NounPhrase) -> str | None:
    """The class predicate of a noun phrase's own variable, if any."""
    for p in np.preds:
        if p.args == (np.var,) and p.name in CLASSES:
            return p.name
    return None


def substitute(preds: list[Predicate], old: str, new: str) -> list[Predicate]:
    """``preds`` with the variable ``old`` renamed ``new``."""
    return [
        Predicate(p.name, tuple(new if a == old else a for a in p.args), p.tense, p.negated)
        for p in preds
    ]


class NounPhrases:
    """Reads noun phrases; the base of the interpreter (see :mod:`semantics`)."""

    def __init__(self, words: list[str], entries: list[Entry]):
        self.words = words
        self.entries = entries
        self.dropped: list[str] = []
        self._n = 0
        self._clause_plural: list[str] = []
        self._excluded: list[Tree] = []

    def _start_clause(self) -> None:
        self._clause_plural = []

    def rc(self, tree: Tree, head_var: str) -> RC:  # pragma: no cover - see Semantics
        raise NotImplementedError

    # ---- helpers ------------------------------------------------------------------
    def _new_var(self) -> str:
        self._n += 1
        return f"_{self._n}"

    def _word(self, tok: Token) -> str:
        return self.words[tok.start_pos]

    def _entry(self, tok: Token) -> Entry:
        return self.entries[tok.start_pos]

    def _tokens(self, tree: Tree | Token) -> list[Token]:
        if isinstance(tree, Token):
            return [tree]
        toks = list(tree.scan_values(lambda v: isinstance(v, Token)))
        return sorted(toks, key=lambda t: t.start_pos)

    def _is_one(self, tok: Token) -> bool:
        return tok.type == "NOUN" and self._word(tok) in ("one", "ones")

    def _text(self, tree: Tree | Token) -> str:
        return " ".join(self._word(t) for t in self._tokens(tree))

    def _own_words(self, children: list) -> tuple[str, ...]:
        return tuple(self._word(c) for c in children if isinstance(c, Token))

    def _prep_name(self, prep: Tree) -> str:
        return self._entry(prep.children[0]).name or "On"

    def _plural(self, v: str) -> None:
        self._clause_plural.append(v)

    # ---- agents ---------------------------------------------------------------------
    def agent(self, tree: Tree) -> NounPhrase:
        """ "I", "you", "the person", "the robot", "a man"."""
        v = self._new_var()
        last = tree.children[-1]
        default = "Human" if last.type == "PERS" else "Object"
        return NounPhrase(
            v,
            [Predicate(self._entry(last).name or default, (v,))],
            Phrase("NP", self._own_words(tree.children), var=v),
        )

    def _known(self, tok: Token) -> Entry:
        """The entry of a word that must be in the lexicon (else ParseError naming it)."""
        e = self._entry(tok)
        if e.category == "UNK":
            unknown = [
                w
                for w, x in zip(self.words, self.entries, strict=True)
                if x.category == "UNK" and x.form is None
            ]
            names = ", ".join(f'"{w}"' for w in dict.fromkeys(unknown))
            raise ParseError(
                f'cannot parse "{" ".join(self.words)}": unknown word'
                f"{'s' if len(set(unknown)) > 1 else ''} {names}"
            )
        return e

    # ---- noun phrases ------------------------------------------------------------------
    def nps(self, tree: Tree) -> list[NounPhrase]:
        out = [self.np(c) for c in tree.children if isinstance(c, Tree)]
        if tree.data == "nps_neither":
            for np in out:
                np.negative = True
        return out

    def np(self, tree: Tree) -> NounPhrase:
        """``np: core postmod*``; the core is a nominal ("the red cup"), a headless one
        ("the oldest"), a pronoun or "mine"."""
        core, *postmods = tree.children
        if isinstance(core, Token):
            if core.type in ("PRON", "THAT"):
                return self._pronoun(core, postmods)
            if core.type == "MINE":
                return self._mine(core)
            return self._nominal([core], postmods)  # a bare noun: "cups"
        return self._nominal(list(core.children), postmods)

    def _pronoun(self, tok: Token, postmods: list[Tree]) -> NounPhrase:
        v = self._new_var()
        e = self._entry(tok)
        if e.form == "pl":
            self._plural(v)
        phrase = Phrase("PRO", (self._word(tok),), var=v)
        before, after = self._postmods(v, postmods, phrase)
        return NounPhrase(v, before + [Predicate("Anaphor", (v,))] + after, phrase, e.form == "pl")

    def _mine(self, tok: Token) -> NounPhrase:
        """ "mine" as a noun phrase: "mine is the red one", "pick up mine"."""
        v = self._new_var()
        name = self._entry(tok).name or "Mine"
        return NounPhrase(
            v, [Predicate(name, (v,))], Phrase("NP", (self._word(tok),), var=v), facts=[name]
        )

    def _nominal(self, children: list, postmods: list[Tree]) -> NounPhrase:
        """ "the red cup", "my snack", "the oldest", "one of the boxes" with its
        modifiers after it."""
        v = self._new_var()
        det_names: list[str] = []
        det_words: list[str] = []
        plural = one_of = negative = False
        mods: list[Token] = []
        head: Token | None = None
        for c in children:
            if isinstance(c, Token):
                if c.type == "DET":
                    e = self._entry(c)
                    det_words.append(self._word(c))
                    if e.name:
                        det_names.append(e.name)
                    plural = plural or e.form == "pl"
                    one_of = one_of or e.form == "one"
                    negative = negative or e.form == "neg"
                elif c.type == "ADJ":
                    mods.append(c)
                elif c.type == "NOUN":
                    head = c
        if head is None and mods:
            self._known(mods[-1])  # "the zorp": an unknown word is no object
        own_words = det_words + [self._word(t) for t in mods]
        if head is not None:
            own_words.append(self._word(head))
        mod_names = [n for n in (self._entry(t).name for t in mods) if n is not None]

        # pronoun-like: "that one", "this one", "the other one", "the other (two)"
        if (
            head is not None
            and self._is_one(head)
            and not mods
            and any(w in ("this", "that") for w in det_words)
        ):
            return self._anaphor(v, "Anaphor", own_words, postmods)
        if mod_names == ["Other"] and (head is None or self._is_one(head)):
            if any(self._entry(t).form == "pl" for t in mods) or (
                head is not None and self._entry(head).form == "pl"
            ):
                self._plural(v)
            return self._anaphor(v, "Other", own_words, postmods)

        own: list[Predicate] = []
        facts: list[str] = []
        head_entry = self._entry(head) if head is not None else None
        head_class = head_entry is not None and not is_fact(head_entry.name or "Object")
        for tok in mods:
            e = self._entry(tok)
            if e.category == "UNK":  # "the cracker box": part of a name, dropped
                self.dropped.append(self._word(tok))
                continue
            plural = plural or e.form == "pl"
            if e.name is not None:
                own.append(Predicate(e.name, (v,)))
                if is_fact(e.name):
                    facts.append(e.name)
        # "my box" -> Mine(x) ∧ Box(x); "my snack", "my favourite cup": the fact only
        for name in det_names:
            if head_class and not facts:
                own.insert(0, Predicate(name, (v,)))
                facts.insert(0, name)
        if head is not None and head_entry is not None:
            plural = plural or head_entry.form == "pl"
            name = head_entry.name or "Object"
            own.append(Predicate(name, (v,)))
            if is_fact(name):
                facts.append(name)
        if not own:
            own.append(Predicate("Object", (v,)))
        if one_of:
            plural = False
        partitive = [m for m in postmods if m.data == "partitive"]
        if partitive:  # "the biggest of the red boxes": one of them
            if head is not None:
                raise ParseError(f'"{self._word(head)} of ..." is not understood')
            inner = self.np(partitive[0].children[-1])
            if inner.var in self._clause_plural:
                self._clause_plural.remove(inner.var)
            own = [p for p in own if p.name != "Object"] + substitute(inner.preds, inner.var, v)
            facts += inner.facts
            own_words += ["of", *inner.phrase.words]
            postmods = [m for m in postmods if m.data != "partitive"]
            plural = False
        phrase = Phrase("NP", tuple(own_words), var=v)
        before, after = self._postmods(v, postmods, phrase)
        if plural:
            self._plural(v)
        return NounPhrase(v, before + own + after, phrase, plural, facts, negative)

    def _anaphor(self, v: str, name: str, words: list[str], postmods: list[Tree]) -> NounPhrase:
        phrase = Phrase("PRO", tuple(words), var=v)
        before, after = self._postmods(v, postmods, phrase)
        return NounPhrase(v, before + [Predicate(name, (v,))] + after, phrase)

    def _postmods(
        self, v: str, postmods: list, phrase: Phrase
    ) -> tuple[list[Predicate], list[Predicate]]:
        """Predicates a noun's modifiers add: (before its own, after its own)."""
        before: list[Predicate] = []
        after: list[Predicate] = []
        rc_after: list[Predicate] = []
        words = list(phrase.words)
        for m in postmods:
            if m.data == "pp":
                prep = next(c for c in m.children if isinstance(c, Tree) and c.data == "prep")
                np = self.np(m.children[-1])
                after.append(Predicate(self._prep_name(prep), (v, np.var)))
                after.extend(np.preds)
                phrase.children.append(Phrase("PP", self._own_words(prep.children), [np.phrase]))
            elif m.data == "region":
                tok = m.children[0]
                after.append(Predicate(self._entry(tok).name or "Middle", (v,)))
                words.append(self._word(tok))
            elif m.data == "sup_ref":  # "the can farthest from me"
                tok = m.children[0]
                name = self._known(tok).name
                if name is not None:
                    after.append(Predicate(name, (v,)))
                words.append(self._word(tok))
            else:
                b, a, rc_phrase = self.rc(m, v)
                before.extend(b)
                rc_after.extend(a)
                phrase.children.append(rc_phrase)
        phrase.words = tuple(words)
        return before, after + rc_after
