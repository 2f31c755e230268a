"""Ground truth from the simulator's state: what happened, and what a sentence refers to.

Annotations are never copied from a template.  A sentence in an episode spec
carries a structured *reference* (``refer``) that says what it means; its
referent is computed here from the simulated trajectories:

* events: for each clip and object, from the object's positions and the hand's
  grasp state at the clip's first and last frame (:func:`detect_events`);
* relations: what each object rests on at the sentence's time
  (``support`` per frame, from the simulator);
* facts: a fact's extension is the intersection of the referent sets of all
  the statements made about it so far (so "the fruit on the table is mine" and
  "the green fruit is mine" fuse), and a statement naming several objects
  ("the box and the can are my snack") gives their union; a negated statement
  ("the red cup is not mine") removes its referents from the fact, now and from
  any later statement of it.

A reference is a dict (the spec format, docs/corpus.md) with any of
``kind`` (a catalogue name, "red-box": "the cracker box"),
``class`` (fruit | cup | box | can | object), ``colour``, ``size``,
``event`` (an action name) with ``tense`` (past | future), ``on``
("table" or a class name), ``fact`` (a fact name), ``and`` (a list of
references: an aggregate), ``it`` (true: the previous sentence's referent).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tgg_cli.corpus.agent import ACTIONS
from tgg_cli.corpus.catalogue import ObjectKind

MOVE_MIN = 0.05  # net displacement that counts as moving an object [m]
LIFT_MIN = 0.06  # height gain that counts as lifting it [m]

REFER_KEYS = frozenset(
    {"kind", "class", "colour", "size", "event", "tense", "on", "fact", "and", "it", "plural"}
)


@dataclass(frozen=True)
class Event:
    """An action the person performed on an object, found in the simulator's state."""

    clip: int  # index of the clip within the episode
    action: str  # one of agent.ACTIONS
    object: str  # object id
    t0: float  # clip start [s from the recording start]
    t1: float  # clip end [s]


def detect_events(
    t: np.ndarray,
    positions: dict[str, np.ndarray],
    held: list[str | None],
    clip_frames: list[tuple[int, int]],
) -> list[Event]:
    """Events per clip from trajectories.

    t : (n,) frame times [s];  positions : object id -> (n, 3) bbox centres [m];
    held : (n,) the object the hand holds in each frame (None: none);
    clip_frames : per clip, (first, last) frame index (inclusive).
    """
    events: list[Event] = []
    for c, (f0, f1) in enumerate(clip_frames):
        for oid, p in positions.items():
            h0, h1 = held[f0] == oid, held[f1] == oid
            seg = p[f0 : f1 + 1]
            d = seg[-1] - seg[0]
            lift = float(seg[:, 2].max() - seg[0, 2])
            action = None
            if not h0 and h1 and lift > LIFT_MIN:
                action = "pick-up"
            elif h0 and not h1:
                action = "put-down"
            elif not h0 and not h1 and float(np.hypot(d[0], d[1])) > MOVE_MIN:
                if abs(d[1]) > abs(d[0]):
                    action = "slide"
                else:
                    action = "move-toward" if d[0] < 0 else "move-away-from"
            if action is not None:
                events.append(Event(c, action, oid, float(t[f0]), float(t[f1])))
    return events


class GroundTruth:
    """Resolves references against one episode's simulated history.

    Parameters
    ----------
    kinds : object id -> catalogue kind (class, colour, size).
    t : (n,) frame times;  support : object id -> list (n,) of what it rests on.
    events : from :func:`detect_events`.
    """

    def __init__(
        self,
        kinds: dict[str, ObjectKind],
        t: np.ndarray,
        support: dict[str, list[str | None]],
        events: list[Event],
    ):
        self.kinds, self.t, self.support, self.events = kinds, np.asarray(t), support, events
        self.facts: dict[str, set[str]] = {}
        self.denied: dict[str, set[str]] = {}  # objects a negated statement excluded
        self.last: set[str] = set()

    def _frame(self, t: float) -> int:
        return int(np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, len(self.t) - 1))

    def resolve(self, refer: dict, t: float) -> set[str]:
        """The set of object ids a reference picks out at time ``t`` [s]."""
        if refer.get("it"):
            return set(self.last)
        if "and" in refer:
            out: set[str] = set()
            for r in refer["and"]:
                out |= self.resolve(r, t)
            return out
        ids = set(self.kinds)
        cls = refer.get("class")
        if cls and cls != "object":
            ids = {i for i in ids if self.kinds[i].cls == cls}
        if refer.get("kind"):
            ids = {i for i in ids if self.kinds[i].name == refer["kind"]}
        for key in ("colour", "size"):
            if refer.get(key):
                ids = {i for i in ids if getattr(self.kinds[i], key) == refer[key]}
        if refer.get("event"):
            future = refer.get("tense", "past") == "future"
            hit = {
                e.object
                for e in self.events
                if e.action == refer["event"]
                and ((e.t0 >= t - 0.5) if future else (e.t1 <= t + 0.5))
            }
            ids &= hit
        if refer.get("on"):
            f = self._frame(t)
            on = refer["on"]
            if on == "table":
                ids = {i for i in ids if self.support[i][f] == "table"}
            else:
                ids = {
                    i
                    for i in ids
                    if (s := self.support[i][f]) is not None
                    and s in self.kinds
                    and self.kinds[s].cls == on
                }
        if refer.get("fact"):
            ids &= self.facts.get(refer["fact"], set())
        return ids

    def state(
        self,
        fact: str,
        refer: dict,
        t: float,
        *,
        t_resolve: float | None = None,
        negated: bool = False,
    ) -> set[str]:
        """Record a statement "REFER is FACT" (or, ``negated``, "REFER is not FACT")
        made at ``t``; returns its referents.

        ``t_resolve`` is when the reference is evaluated (for a future event: the
        end of the episode); the fact's extension intersects the statements, minus
        every object a negated statement named.
        """
        ids = self.resolve(refer, t if t_resolve is None else t_resolve)
        if negated:
            self.denied[fact] = self.denied.get(fact, set()) | ids
            if fact in self.facts:
                self.facts[fact] = self.facts[fact] - ids
        else:
            ext = ids if fact not in self.facts else self.facts[fact] & ids
            self.facts[fact] = ext - self.denied.get(fact, set())
        self.last = ids
        return ids

    def command(self, refer: dict, t: float) -> set[str]:
        ids = self.resolve(refer, t)
        self.last = ids
        return ids


def check_refer(refer: object, where: str) -> None:
    """Validate a reference's shape; raises InputError naming ``where``."""
    from tgg_cli.errors import InputError

    if not isinstance(refer, dict):
        raise InputError(f"{where}: 'refer' must be a mapping, got {type(refer).__name__}")
    bad = set(refer) - REFER_KEYS
    if bad:
        raise InputError(
            f"{where}: unknown reference field(s) {sorted(bad)}; allowed: {sorted(REFER_KEYS)}"
        )
    if "event" in refer and refer["event"] not in ACTIONS:
        raise InputError(f"{where}: 'event' must be one of {list(ACTIONS)}, got {refer['event']!r}")
    if refer.get("tense", "past") not in ("past", "future"):
        raise InputError(f"{where}: 'tense' must be past or future")
    for i, r in enumerate(refer.get("and", []) or []):
        check_refer(r, f"{where}.and[{i}]")
