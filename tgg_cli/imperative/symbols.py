"""The DCG's grounding symbols Γ (paper §2.1, Table 1) for one world model.

* actions: the robot's motions ``pick-up``, ``point``, ``pack-up`` (lift, then
  place in the bin) and ``place``;
* objects: one symbol per world object (``object:o3``);
* regions: where a thing can be put: ``region:table``, ``region:bin`` and
  ``region:on:o3`` (on top of object o3);
* constraints the planner must satisfy: ``constraint:contact`` (the end effector
  touches the target), ``constraint:proximity`` (it comes near a target or a
  destination), ``constraint:inside`` (the target ends inside the bin);
* ``aggregate``: the phrase denotes several objects acted on together.

Which symbols are candidates depends on the phrase kind (:data:`CANDIDATE_KINDS`).
"""

from __future__ import annotations

from dataclasses import dataclass

from tgg_cli.recording.types import ROBOT_ACTIONS, WorldObject

SYMBOL_KINDS = frozenset({"action", "object", "region", "constraint", "aggregate"})
CONSTRAINTS = ("contact", "proximity", "inside")
REGION_NAMES = ("table", "bin")

# which symbol kinds a phrase of each kind is compared with
CANDIDATE_KINDS: dict[str, tuple[str, ...]] = {
    "VP": ("action", "constraint"),
    "NP": ("object", "aggregate"),
    "CONJ": ("object", "aggregate"),
    "PRO": ("object", "aggregate"),
    "RC": ("object",),
    "PP": ("region",),
}

# the planner constraints each action implies (the generator's labels)
ACTION_CONSTRAINTS: dict[str, frozenset[str]] = {
    "pick-up": frozenset({"contact"}),
    "place": frozenset({"contact", "proximity"}),
    "pack-up": frozenset({"contact", "inside"}),
    "point": frozenset({"proximity"}),
}

# parser action names (forms.ROBOT_ACTIONS) -> PLAN.json / annotation names
ACTION_NAMES = {"PickUp": "pick-up", "Point": "point", "PackUp": "pack-up", "Place": "place"}


@dataclass(frozen=True, order=True)
class Symbol:
    """One grounding symbol γ ∈ Γ; ``ref`` is an object id for objects and ``on`` regions."""

    kind: str  # one of SYMBOL_KINDS
    name: str  # action / constraint / region name, "object" or "aggregate"
    ref: str | None = None

    @property
    def key(self) -> str:
        if self.kind == "object":
            return f"object:{self.ref}"
        if self.kind == "region" and self.ref is not None:
            return f"region:{self.name}:{self.ref}"
        if self.kind == "aggregate":
            return "aggregate"
        return f"{self.kind}:{self.name}"

    def __str__(self) -> str:
        return self.key


def world_symbols(world: list[WorldObject]) -> dict[str, list[Symbol]]:
    """Γ for a world, grouped by symbol kind."""
    return {
        "action": [Symbol("action", a) for a in ROBOT_ACTIONS],
        "constraint": [Symbol("constraint", c) for c in CONSTRAINTS],
        "object": [Symbol("object", "object", o.id) for o in world],
        "region": [Symbol("region", r) for r in REGION_NAMES]
        + [Symbol("region", "on", o.id) for o in world],
        "aggregate": [Symbol("aggregate", "aggregate")],
    }


def candidates_for(phrase_kind: str, gamma: dict[str, list[Symbol]]) -> list[Symbol]:
    """The candidate symbols of a phrase of kind ``phrase_kind``."""
    out: list[Symbol] = []
    for k in CANDIDATE_KINDS.get(phrase_kind, ()):
        out.extend(gamma[k])
    return out
