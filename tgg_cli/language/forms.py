"""Semantic forms: what the parser produces and every later stage reads.

An utterance becomes a :class:`ParsedUtterance` with one or more :class:`Clause`;
each clause is imperative or declarative and holds a conjunction of
:class:`Predicate` over variables ``x, y, z, w, v, u, ...`` (the paper's §3.3.1
notation), e.g. "The box I put down on the table is mine." gives the declarative
clause ``Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)`` asserting
``Mine(y)``.

Predicate names are canonical (the sets below) so that the tracker, the fact
state and the DCG agree.  Any other name is a *fact* predicate (``Mine``,
``Snack``, ``Oldest``, ``Fresh``...): the fact vocabulary grows online.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

CLASSES = frozenset(
    {"Human", "Robot", "Object", "Fruit", "Cup", "Box", "Can", "Block", "Tray", "Bin", "Table"}
)
# colours: the corpus's three and the common real ones; sizes
COLOURS = frozenset(
    {
        "Red",
        "Green",
        "Yellow",
        "Blue",
        "Pink",
        "Purple",
        "White",
        "Black",
        "Brown",
        "Grey",
        "Orange",
    }
)
PROPERTIES = COLOURS | {"Small", "Large"}
RELATIONS = frozenset({"On", "Under", "Near", "LeftOf", "RightOf", "InFrontOf", "Behind"})
EVENTS = frozenset({"PickUp", "PutDown", "Slide", "MoveToward", "MoveAwayFrom", "Approach"})
# superlatives and ordinals are perceptual, relative to the other candidates
SUPERLATIVES = frozenset(
    {
        "Biggest",
        "Smallest",
        "Leftmost",
        "Rightmost",
        "Nearest",
        "Farthest",
        "First",
        "Last",
        "Middle",
    }
)
# reference predicates the parser emits for pronouns and "the other one";
# the grounding filter resolves them against earlier referents
ANAPHORA = frozenset({"Anaphor", "Other"})
# the robot's commands; "Slide" is a push along the table ("push the red block
# left"): understood, and refused by the grounding filter where the robot cannot do it
ROBOT_ACTIONS = frozenset({"PickUp", "Point", "PackUp", "Place", "Slide"})
# which way a slid object goes ("push the block left"): Clause.direction
DIRECTIONS = frozenset({"left", "right", "middle", "aside", "away"})
PERCEPTUAL = CLASSES | PROPERTIES | RELATIONS | EVENTS | SUPERLATIVES

TENSES = frozenset({"past", "present", "future"})
MOODS = frozenset({"imperative", "declarative"})


def is_fact(name: str) -> bool:
    """True for a fact predicate (anything not perceptual and not an anaphor)."""
    return name not in PERCEPTUAL and name not in ANAPHORA


@dataclass(frozen=True)
class Predicate:
    """A predicate applied to variables, e.g. ``PutDown(x, y)`` in the past tense."""

    name: str
    args: tuple[str, ...]
    tense: str | None = None  # for events: "past" | "present" | "future"; else None
    negated: bool = False  # "the cup that I did not pick up"

    def __str__(self) -> str:
        s = f"{self.name}({','.join(self.args)})"
        return f"¬{s}" if self.negated else s

    def to_json(self) -> dict[str, Any]:
        d: dict[str, Any] = {"name": self.name, "args": list(self.args), "tense": self.tense}
        if self.negated:
            d["negated"] = True
        return d


@dataclass(frozen=True)
class Assertion:
    """A fact a declarative clause asserts, e.g. ``Mine(y)`` (or ``¬Mine(y)``)."""

    name: str
    args: tuple[str, ...]
    negated: bool = False

    def __str__(self) -> str:
        s = f"{self.name}({','.join(self.args)})"
        return f"¬{s}" if self.negated else s

    def to_json(self) -> dict[str, Any]:
        return {"name": self.name, "args": list(self.args), "negated": self.negated}


@dataclass
class Phrase:
    """A node of the phrase tree the DCG grounds bottom-up.

    ``kind``: "VP" (the command), "NP" (a noun phrase; ``var`` is its referent),
    "PP" (a preposition with its NP child), "RC" (a relative clause), "CONJ"
    (an aggregate of NP children), "PRO" (a pronoun; ``var`` is its referent).
    """

    kind: str
    words: tuple[str, ...]  # the phrase's own words (head, modifiers)
    children: list[Phrase] = field(default_factory=list)
    var: str | None = None  # the variable an NP/PRO/CONJ refers to

    def to_json(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "words": list(self.words),
            "var": self.var,
            "children": [c.to_json() for c in self.children],
        }


@dataclass
class Clause:
    """One imperative or declarative constituent of an utterance."""

    mood: str  # "imperative" | "declarative"
    predicates: list[Predicate]  # the perceptual/fact description
    asserts: list[Assertion] = field(default_factory=list)  # declaratives: facts asserted
    action: str | None = None  # imperatives: one of ROBOT_ACTIONS
    target: list[str] = field(default_factory=list)  # imperatives: variable(s) acted on
    destination: str | None = None  # imperatives: variable of "on/in Y"
    plural: list[str] = field(default_factory=list)  # variables whose NP is plural
    tree: Phrase | None = None  # phrase tree for the DCG
    text: str = ""  # the words of this clause
    # imperatives: variables of objects the person excluded ("..., not the red one");
    # their description is among ``predicates``, they are never targets
    excluded: list[str] = field(default_factory=list)
    direction: str | None = None  # Slide: one of DIRECTIONS, or None

    @property
    def logical_form(self) -> str:
        return " ∧ ".join(str(p) for p in self.predicates)

    def variables(self) -> list[str]:
        seen: list[str] = []
        for p in self.predicates:
            for a in p.args:
                if a not in seen:
                    seen.append(a)
        return seen

    def to_json(self) -> dict[str, Any]:
        d: dict[str, Any] = {
            "mood": self.mood,
            "text": self.text,
            "predicates": [p.to_json() for p in self.predicates],
            "asserts": [a.to_json() for a in self.asserts],
            "logical_form": self.logical_form,
            "plural": list(self.plural),
        }
        if self.mood == "imperative":
            d["action"] = self.action
            d["target"] = list(self.target)
            d["destination"] = self.destination
            if self.excluded:
                d["excluded"] = list(self.excluded)
            if self.direction is not None:
                d["direction"] = self.direction
        if self.tree is not None:
            d["tree"] = self.tree.to_json()
        return d


@dataclass
class ParsedUtterance:
    """The parse of one utterance: its clauses in the order spoken."""

    text: str
    clauses: list[Clause]
    dropped: list[str] = field(default_factory=list)  # unknown modifiers that were dropped
    # words the robust layer removed: fillers, adverbs, request wrappers, discourse
    # markers ("could you", "please", "very"); they carry no fact and no reference
    skipped: list[str] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        return {
            "text": self.text,
            "clauses": [c.to_json() for c in self.clauses],
            "dropped": list(self.dropped),
            "skipped": list(self.skipped),
        }
