"""The fact state K: a belief P(σ(o)) for every fact predicate σ and object o.

Paper §3.1 (eq. 3) and §3.3.4: factual groundings are assumed uncorrelated, so
the belief over each grounding variable σ(o) is updated independently by a
binary Bayes filter that starts from a uniform prior (0.5).  A declarative
statement asserting σ of a noun phrase is a *measurement*: the declarative
grounding gives, for each object o, the probability r(o) that o is (one of)
what the noun phrase refers to, and the update multiplies the odds of σ(o) by
the likelihood ratio

    L(o) = P(z | σ(o)=true) / P(z | σ(o)=false)
         = (r·α + (1-r)·½) / (r·(1-α) + (1-r)·½)

where α is the reliability of a statement (the probability that what a person
asserts of the thing they refer to is true).  A negated statement swaps α and
1-α.

Facts are closed-world: a person who says "the box the person put down is
fragile" would have said so of another box that is fragile too.  Not being named
in a statement of σ is weak evidence against σ(o): an object with r(o) = 0 in an
affirmative statement is updated by the likelihood ratio β (``closed_world``,
0.25), i.e. with

    L(o) = (r·α + (1-r)·β·½) / (r·(1-α) + (1-r)·½),

and an object no statement of a known σ has measured has the closed-world prior
β / (1 + β) = 0.2.  A negated statement says nothing of the objects it does not
name (β = 1 for it).  Before each measurement a small transition pulls the beliefs of the
updated fact towards ½ (a two-state Markov chain that flips with probability
ε), so that a later statement can change a fact.  docs/model.md derives this.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from tgg_cli.atomic import write_json_atomic
from tgg_cli.errors import InputError
from tgg_cli.inputs import read_json

SCHEMA_VERSION = 1
PRIOR = 0.5  # prior of σ(o) before anything is known of σ
CLOSED_WORLD = 0.25  # β: likelihood ratio of not being named in a statement of σ
_EPS = 1e-6  # beliefs are kept in [_EPS, 1-_EPS]


class FactState:
    """Independent binary Bayes filters over fact groundings σ(o).

    Parameters
    ----------
    reliability : float, in (0.5, 1)
        α, the probability that a statement is true of the object it refers to.
    forgetting : float, in [0, 0.5)
        ε, the per-statement probability that a fact changed since it was last
        heard; applied to every object's belief of the fact being updated.
    closed_world : float, in (0, 1]
        β, the likelihood ratio of an object not being named in an affirmative
        statement of σ (1: open world, the paper's uniform prior).
    """

    def __init__(
        self,
        reliability: float = 0.95,
        forgetting: float = 0.05,
        closed_world: float = CLOSED_WORLD,
    ) -> None:
        if not 0.0 < closed_world <= 1.0:
            raise ValueError(f"closed_world must be in (0, 1], got {closed_world}")
        self.closed_world = closed_world
        if not 0.5 < reliability < 1.0:
            raise ValueError(f"reliability must be in (0.5, 1), got {reliability}")
        if not 0.0 <= forgetting < 0.5:
            raise ValueError(f"forgetting must be in [0, 0.5), got {forgetting}")
        self.reliability = reliability
        self.forgetting = forgetting
        self.beliefs_: dict[str, dict[str, float]] = {}
        self.n_updates_ = 0

    # -- the filter -----------------------------------------------------------------
    def likelihood_ratio(self, r: float, *, negated: bool = False) -> float:
        """P(z | σ(o)=true) / P(z | σ(o)=false) for a referent probability ``r``."""
        r = min(max(float(r), 0.0), 1.0)
        a = 1.0 - self.reliability if negated else self.reliability
        beta = 1.0 if negated else self.closed_world
        return (r * a + (1.0 - r) * 0.5 * beta) / (r * (1.0 - a) + (1.0 - r) * 0.5)

    def update(self, fact: str, referent: Mapping[str, float], *, negated: bool = False) -> None:
        """Fuse one statement "σ holds (or, negated, does not hold) of the referent".

        Parameters
        ----------
        fact : str
            The fact predicate σ, e.g. ``"Mine"`` or ``"Snack"``.
        referent : mapping object id -> float in [0, 1]
            r(o), the probability that o is (one of) what the subject refers to.
            Several objects may have r near 1 ("the box and the can are my
            snack"); a listed object with r = 0 was not named (closed world: its
            odds are multiplied by β); objects not listed keep their belief apart
            from the forgetting transition.
        negated : bool
            The statement denies σ ("the cup is not mine").
        """
        if not fact:
            raise InputError("a fact needs a name")
        table = self.beliefs_.setdefault(fact, {})
        eps = self.forgetting
        for o in table:  # transition: facts may have changed since they were heard
            table[o] = (1.0 - eps) * table[o] + eps * (1.0 - table[o])
        for o, r in referent.items():
            r = float(r)
            if not math.isfinite(r) or r < 0.0 or r > 1.0 + 1e-9:
                raise InputError(
                    f"referent probability of {o} for {fact} must be in [0, 1], got {r}"
                )
            if r <= 0.0 and (negated or self.closed_world == 1.0):
                continue
            b = table.get(o, PRIOR)
            odds = b / (1.0 - b) * self.likelihood_ratio(r, negated=negated)
            table[o] = min(max(odds / (1.0 + odds), _EPS), 1.0 - _EPS)
        self.n_updates_ += 1

    # -- queries --------------------------------------------------------------------
    def belief(self, fact: str, objects: Iterable[str] | None = None) -> dict[str, float]:
        """P(σ(o)) per object; objects never measured get the prior: ½ for a fact
        nothing is known of, the closed-world prior β/(1+β) for a known one.

        With ``objects`` the result covers exactly those ids; otherwise only the
        objects the fact has been stated of (an empty dict for an unknown fact).
        """
        table = self.beliefs_.get(fact, {})
        if objects is None:
            return dict(table)
        prior = self.closed_world / (1.0 + self.closed_world) if fact in self.beliefs_ else PRIOR
        return {o: table.get(o, prior) for o in objects}

    def facts(self) -> dict[str, dict[str, float]]:
        """fact -> object id -> belief, for every fact heard so far."""
        return {f: dict(sorted(t.items())) for f, t in sorted(self.beliefs_.items())}

    def known(self, fact: str) -> bool:
        return fact in self.beliefs_

    def copy(self) -> FactState:
        k = FactState(self.reliability, self.forgetting, self.closed_world)
        k.beliefs_ = {f: dict(t) for f, t in self.beliefs_.items()}
        k.n_updates_ = self.n_updates_
        return k

    # -- persistence ----------------------------------------------------------------
    def to_json(self) -> dict[str, Any]:
        return {
            "schema_version": SCHEMA_VERSION,
            "reliability": self.reliability,
            "forgetting": self.forgetting,
            "closed_world": self.closed_world,
            "n_updates": self.n_updates_,
            "facts": self.facts(),
        }

    def save(self, path: str | Path) -> Path:
        """Write K as JSON atomically (temp file + os.replace); returns the path."""
        return write_json_atomic(path, self.to_json(), indent=2, sort_keys=True)

    @classmethod
    def from_json(cls, doc: Any, *, source: str = "fact state") -> FactState:
        """K from :meth:`to_json`'s document; anything else is an InputError naming
        ``source`` and what is wrong (version, missing ``facts``, a belief outside [0, 1])."""
        if not isinstance(doc, dict):
            raise InputError(f"{source}: not a fact state (expected a JSON object)")
        version = doc.get("schema_version")
        if version != SCHEMA_VERSION:
            raise InputError(f"{source}: schema_version {version!r} is not {SCHEMA_VERSION}")
        facts = doc.get("facts")
        if not isinstance(facts, dict):
            raise InputError(
                f'{source}: malformed fact state (needs "facts": {{FACT: {{OBJECT: BELIEF}}}})'
            )
        try:
            k = cls(
                _number(doc.get("reliability", 0.95)),
                _number(doc.get("forgetting", 0.05)),
                _number(doc.get("closed_world", CLOSED_WORLD)),
            )
            for fact, table in facts.items():
                if not fact or not isinstance(table, dict):
                    raise ValueError(f"fact {fact!r} needs a name and {{OBJECT: BELIEF}}")
                beliefs = {str(o): _number(b) for o, b in table.items()}
                if any(not (0.0 <= b <= 1.0) for b in beliefs.values()):
                    raise ValueError(f"belief of {fact} outside [0, 1]")
                k.beliefs_[str(fact)] = {o: min(max(b, _EPS), 1 - _EPS) for o, b in beliefs.items()}
            n = doc.get("n_updates", 0)
            if isinstance(n, bool) or not isinstance(n, int) or n < 0:
                raise ValueError(f"n_updates must be a count, got {n!r}")
            k.n_updates_ = n
        except (TypeError, ValueError) as e:
            raise InputError(f"{source}: malformed fact state ({e})") from None
        return k

    @classmethod
    def load(cls, path: str | Path) -> FactState:
        """Read a file written by :meth:`save`; a missing or bad file is an InputError."""
        return cls.from_json(read_json(path, "fact state"), source=str(path))

    def __repr__(self) -> str:
        return f"FactState({len(self.beliefs_)} facts, {self.n_updates_} updates)"


def _number(v: Any) -> float:
    """A finite JSON number (not a bool, a string or NaN)."""
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
        raise ValueError(f"expected a number, got {v!r}")
    return float(v)
