"""What the conversation so far makes available: antecedents and pending statements.

* The *antecedent* is the referent of the last utterance that had one: a command's
  targets, a statement's subject, a narration's patient ("I slid the lemon.").  It
  has a number: singular (one object) or plural (an aggregate, "the apple and the
  lime"), and pronouns resolve to it only when their number agrees: "it" / "that
  one" need a singular antecedent, "them" / "those" / "both" a plural one.
* A *pending* statement is a future-tense declarative ("the box I will put down is
  my snack") waiting for the frames that show its event.  While it waits, a pronoun
  refers to its (not yet seen) subject.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from tgg_cli.grounding.referents import phrases
from tgg_cli.language.forms import Clause
from tgg_cli.language.lexicon import lookup

if TYPE_CHECKING:
    from tgg_cli.grounding.report import GroundingStep


@dataclass
class Antecedent:
    """A referent a later pronoun may take up.

    referent : object id -> weight in [0, 1] (a distribution for a singular one, a
        membership for a plural one)
    plural : an aggregate ("them")
    evidence : what decided the referent (for the pronoun's own evidence)
    t : when it was introduced [s]
    """

    referent: dict[str, float]
    plural: bool
    evidence: dict[str, Any] | None = None
    t: float = 0.0

    def objects(self, floor: float = 0.5) -> list[str]:
        """The objects it names: weight at least ``floor`` of the best one's."""
        mx = max(self.referent.values(), default=0.0)
        return [
            o
            for o, w in sorted(self.referent.items(), key=lambda kv: -kv[1])
            if mx > 0 and w >= floor * mx
        ]


@dataclass
class Pending:
    """A future-tense declarative clause waiting for the frames that show its event."""

    clause: Clause
    t: float
    step: GroundingStep


@dataclass
class Discourse:
    """The antecedent and the pending statements of one run of the filter."""

    antecedent: Antecedent | None = None
    pending: list[Pending] = field(default_factory=list)
    awaited: Pending | None = None  # the pending statement a pronoun now refers to

    def introduce(
        self, referent: dict[str, float], *, plural: bool, evidence: dict[str, Any] | None, t: float
    ) -> None:
        """A new antecedent (a grounded command's targets, a statement's subject)."""
        if not referent or max(referent.values(), default=0.0) <= 0.0:
            return
        self.antecedent = Antecedent(dict(referent), plural, evidence, t)
        self.awaited = None

    def wait_for(self, pend: Pending) -> None:
        """A future statement: later pronouns refer to its subject, not yet seen."""
        self.pending.append(pend)
        self.awaited = pend
        self.antecedent = None


def pronoun_number(clause: Clause, var: str) -> str:
    """ "plural" / "singular" / "any" for the pronoun that introduces ``var``.

    The number comes from the parser (``clause.plural``) and from the lexicon's entries
    for the phrase's words: a plural pronoun or determiner ("them", "those", "both")
    makes it plural; a singular pronoun ("it") or the pro-noun "one" ("that one")
    singular.
    """
    if var in clause.plural:
        return "plural"
    if clause.tree is not None:
        for ph in phrases(clause.tree):
            if ph.var != var:
                continue
            entries = [lookup(w.lower()) for w in ph.words]
            if any(e.category in ("PRON", "DET") and e.form == "pl" for e in entries):
                return "plural"
            if any(
                (e.category == "PRON" or (e.category == "NOUN" and e.name == "Object"))
                and e.form != "pl"
                for e in entries
            ):
                return "singular"
    return "any"
