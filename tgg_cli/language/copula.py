"""Statements with the copula: what is asserted of what (paper §3.2, §3.3.1).

A copular clause "S is C" describes one referent from both sides and asserts the
*facts* among what is said; the perceptual words on either side describe it:

* C names a fact ("the apple is my snack", "the glass is fragile", "that's my
  mug"): the facts of C are asserted of S; C's perceptual words join S's
  description ("that's my mug" -> ``Anaphor(x) ∧ Cup(x)``, asserts ``Mine(x)``).
* C names none but S's own words do — a *partial statement* ("my cup is green",
  "my cup is one of the small ones") or an *inverted* one ("my breakfast is the
  apple and the mug"): S's facts are asserted, and the description is S's
  perceptual words with C's ("Cup(x) ∧ Green(x)", asserts ``Mine(x)``); a list
  in C gives one subject per item, the same clause shape as "the apple and the
  mug are my breakfast".  The grounding filter fuses such partial statements.
* Neither names a fact ("the box is red", "the cup is on the tray"): C's
  predicates are asserted, as a description the filter can check.

"not" negates what is asserted ("my lunch is not the green can" -> ``¬Lunch`` of
the green can); so do "neither ... nor" and "none of" in the subject.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from lark import Token, Tree

from tgg_cli.errors import ParseError
from tgg_cli.language.forms import Assertion, Clause, Phrase, Predicate, is_fact
from tgg_cli.language.nounphrases import NounPhrase, NounPhrases, aggregate
from tgg_cli.language.nounphrases import substitute as _substitute


@dataclass
class _Said:
    """What one complement says: facts, perceptual names, a relation, an NP."""

    negated: bool
    facts: list[str] = field(default_factory=list)
    percepts: list[str] = field(default_factory=list)
    relation: tuple[str, NounPhrase] | None = None
    np: NounPhrase | None = None


class Copula(NounPhrases):
    """The copula's part of the interpreter (see the module docstring)."""

    _last_complements: list[tuple[bool, Tree]] | None = None

    def copular(self, tree: Tree) -> Clause:
        nps_t, _, complements_t = tree.children
        subjects = self.nps(nps_t)
        complements = _complements(complements_t)
        self._last_complements = complements
        return self._copula(subjects, complements)

    def copular_ellipsis(self, tree: Tree) -> Clause:
        """ "the green apple is not mine, the red one is": the previous complement."""
        subjects = self.nps(tree.children[0])
        if not self._last_complements:
            raise ParseError(f'nothing is said of "{self._text(tree.children[0])}"')
        return self._copula(subjects, [(False, c) for _, c in self._last_complements])

    def belongs(self, tree: Tree) -> Clause:
        """ "X belongs to me" = "X is mine"; "X belongs to you" = "X is yours"."""
        nps_t, vgroup_t, *_, owner = tree.children
        subjects = self.nps(nps_t)
        negated = any(t.type == "NOT" for t in vgroup_t.children)
        negated ^= any(s.negative for s in subjects)
        name = self._owner(owner)
        return Clause(
            mood="declarative",
            predicates=[p for s in subjects for p in s.preds],
            asserts=[Assertion(name, (s.var,), negated) for s in subjects],
            tree=aggregate(subjects),
        )

    def _owner(self, tok: Token) -> str:
        word = self._word(tok)
        if self._entry(tok).name == "Robot":
            return "Yours"
        if word in ("me", "us", "myself", "ourselves", "i", "we"):
            return "Mine"
        raise ParseError(f'say "belongs to me" or "to you", not "to {word}"')

    def _purpose(self, tree: Tree | Token) -> list[str]:
        """The facts of what a thing is kept for: "for later", "for my lunch", "for me"."""
        if isinstance(tree, Token):
            if tree.type == "LATER":
                return [self._entry(tree).name or "Later"]
            return [self._owner(tree)]
        np = self.np(tree)
        if not np.facts:
            raise ParseError(f'"for {self._text(tree)}" names no fact')
        return np.facts

    # ---- complements ----------------------------------------------------------------
    def _said(self, negated: bool, tree: Tree) -> _Said:
        kind = tree.data
        out = _Said(negated)
        if kind == "c_mine":
            out.facts = [self._entry(tree.children[0]).name or "Mine"]
        elif kind == "c_adj":
            for tok in tree.children:
                name = self._known(tok).name
                if name is not None:
                    (out.facts if is_fact(name) else out.percepts).append(name)
        elif kind == "c_sup_ref":
            name = self._known(tree.children[0]).name
            if name is not None:
                out.percepts.append(name)
        elif kind == "c_region":
            out.percepts = [self._entry(tree.children[0].children[0]).name or "Middle"]
        elif kind == "c_relation":
            np = self.np(tree.children[1])
            out.relation = (self._prep_name(tree.children[0]), np)
        elif kind == "c_for":
            out.facts = self._purpose(tree.children[-1])
        else:  # c_np
            np = self.np(tree.children[0])
            out.np = np
            out.facts = list(np.facts)
            out.percepts = [
                p.name
                for p in np.preds
                if p.args == (np.var,) and not is_fact(p.name) and p.name != "Object"
            ]
        return out

    def _copula(self, subjects: list[NounPhrase], complements: list[tuple[bool, Tree]]) -> Clause:
        neg_subject = any(s.negative for s in subjects)
        said = [self._said(neg ^ neg_subject, c) for neg, c in complements]
        if not subjects or not said:
            raise ParseError("a statement needs a subject and what is said of it")
        preds = [p for s in subjects for p in s.preds]
        asserts: list[Assertion] = []
        if any(s.facts for s in said):
            # the complement names the facts; its perceptual words describe the subject
            for s in said:
                for sub in subjects:
                    asserts.extend(Assertion(f, (sub.var,), s.negated) for f in s.facts)
                    if not s.negated:
                        preds.extend(Predicate(n, (sub.var,)) for n in s.percepts)
                self._relation(s, subjects, preds, asserts)
            return Clause(
                mood="declarative",
                predicates=_dedupe(preds),
                asserts=asserts,
                tree=aggregate(subjects),
            )
        own_facts = [f for s in subjects for f in s.facts]
        descriptive = all(s.relation is None for s in said)
        if own_facts and descriptive:
            return self._partial(subjects, said)
        # nothing names a fact: the complement's predicates are asserted
        for s in said:
            for sub in subjects:
                asserts.extend(Assertion(n, (sub.var,), s.negated) for n in s.percepts)
            self._relation(s, subjects, preds, asserts)
        if not asserts:
            raise ParseError("nothing is said of the subject")
        return Clause(
            mood="declarative", predicates=_dedupe(preds), asserts=asserts, tree=aggregate(subjects)
        )

    def _relation(
        self, s: _Said, subjects: list[NounPhrase], preds: list[Predicate], asserts: list[Assertion]
    ) -> None:
        if s.relation is None:
            return
        name, np = s.relation
        preds.extend(np.preds)
        for sub in subjects:
            asserts.append(Assertion(name, (sub.var, np.var), s.negated))

    def _partial(self, subjects: list[NounPhrase], said: list[_Said]) -> Clause:
        """ "my cup is green", "my breakfast is the apple and the mug" (module docstring)."""
        facts = list(dict.fromkeys(f for s in subjects for f in s.facts))
        negated = any(s.negated for s in said)
        described = [p for s in subjects for p in s.preds if p.name not in facts]
        nps = [s.np for s in said if s.np is not None]
        adjs = [n for s in said if s.np is None for n in s.percepts]
        if len(nps) > 1 or (nps and len(subjects) == 1 and not described):
            # inverted: the complement's noun phrases are what the facts hold of
            own = [p for p in described if p.args == (subjects[0].var,)]
            preds: list[Predicate] = []
            for np in nps:
                preds.extend(np.preds)
                preds.extend(Predicate(p.name, (np.var,)) for p in own)
                preds.extend(Predicate(n, (np.var,)) for n in adjs)
            asserts = [Assertion(f, (np.var,), negated) for np in nps for f in facts]
            return Clause(
                mood="declarative", predicates=_dedupe(preds), asserts=asserts, tree=aggregate(nps)
            )
        preds = list(described)
        for sub in subjects:
            for np in nps:  # "my mug is the red one": Cup ∧ Red, the "one" adds nothing
                preds.extend(
                    _substitute(
                        [p for p in np.preds if not (p.name == "Object" and p.args == (np.var,))],
                        np.var,
                        sub.var,
                    )
                )
            preds.extend(Predicate(n, (sub.var,)) for n in adjs)
        asserts = [Assertion(f, (sub.var,), negated) for sub in subjects for f in facts]
        return Clause(
            mood="declarative", predicates=_dedupe(preds), asserts=asserts, tree=aggregate(subjects)
        )

    def _rc_copular(
        self, tree: Tree, head_var: str
    ) -> tuple[list[Predicate], list[Predicate], Phrase]:
        after: list[Predicate] = []
        for negated, c in _complements(tree.children[-1]):
            s = self._said(negated, c)
            for name in s.facts + s.percepts:
                after.append(Predicate(name, (head_var,), None, s.negated))
            if s.relation is not None:
                name, np = s.relation
                after.append(Predicate(name, (head_var, np.var), None, s.negated))
                after.extend(np.preds)
            elif s.np is not None:  # "the box that is my snack": its relations
                after.extend(p for p in s.np.preds if p.args != (s.np.var,))
        return [], after, Phrase("RC", self._own_words(tree.children) or ("that",), var=head_var)


def _complements(tree: Tree) -> list[tuple[bool, Tree]]:
    """``complements: ncomp (_clist ncomp)*`` as (negated, complement) pairs."""
    out = []
    for c in tree.children:
        if isinstance(c, Tree):
            negated = c.data == "ncomp"
            out.append((negated, c.children[-1] if negated else c))
    return out


def _dedupe(preds: list[Predicate]) -> list[Predicate]:
    return list(dict.fromkeys(preds))
