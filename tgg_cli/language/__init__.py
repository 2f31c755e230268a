"""Language (paper §3.3.1): utterances -> imperative and declarative forms.

``parse(text)`` returns a :class:`~tgg_cli.language.forms.ParsedUtterance`: its
clauses in order, each a conjunction of predicates over variables x, y, z, ...
(e.g. "The box I put down on the table is mine." -> declarative
``Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)`` asserting ``Mine(y)``).
The grammar is ``grammar.lark``; see docs/language.md for the conventions.
"""

from tgg_cli.language.forms import (
    Assertion,
    Clause,
    ParsedUtterance,
    Phrase,
    Predicate,
    is_fact,
)
from tgg_cli.language.parser import normalise, parse

__all__ = [
    "Assertion",
    "Clause",
    "ParsedUtterance",
    "Phrase",
    "Predicate",
    "is_fact",
    "normalise",
    "parse",
]
