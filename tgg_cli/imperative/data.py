"""DCG training data: a documented generator of instructions over random worlds.

Each *instruction* (one JSON object per line of ``corpus/dcg/*.jsonl``) holds

* ``text``: the command, e.g. "pick up the red cup that I put down";
* ``world``: the object symbols (WorldObject JSON), randomised;
* ``events``: what the person did before the command (``[{"name": "PutDown",
  "object": "o2"}]``), ``facts``: what is true of which objects (``{"Snack":
  ["o1", "o4"]}``), ``antecedent``: the objects an earlier utterance referred
  to (for "it" / "them");
* ``truth``: the intended grounding ``{"action", "targets", "destination"}``;
* ``seed``: for the simulated declarative groundings.

The generator (:func:`generate_instructions`) chooses an action and a target,
then a referring expression that picks out exactly the target in that world
(by class, colour, size, support, a past event, a fact, a conjunction, a plural
or a pronoun), so the truth is known by construction.  The *parse* is not
stored: training parses ``text`` with the real parser
(:func:`tgg_cli.language.parse`), and :func:`phrase_labels` labels every phrase
of the parsed tree by evaluating the clause's logical form in the world (a
small constraint search); an instruction whose parsed targets disagree with the
generator's truth is left out and counted.  :func:`simulate_referents` draws the
declarative groundings the filter would hand the DCG (sentence tracker and fact
state), with noise, so that the factors learn to weigh them against the words.
"""

from __future__ import annotations

import itertools
import json
import random
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tgg_cli.atomic import write_text_atomic
from tgg_cli.errors import InputError
from tgg_cli.imperative.dcg import make_context, phrase_candidates, postorder, set_variables
from tgg_cli.imperative.features import Features, factor_features
from tgg_cli.imperative.symbols import ACTION_CONSTRAINTS, Symbol, world_symbols
from tgg_cli.inputs import parse_json, read_text
from tgg_cli.language.forms import Clause, Phrase, is_fact
from tgg_cli.recording.types import COLOURS, OBJECT_CLASSES, WorldObject
from tgg_cli.scene import TABLE_TOP_Z, WORKSPACE_X, WORKSPACE_Y

NOUNS = {"fruit": ["fruit"], "cup": ["cup"], "box": ["box"], "can": ["can"]}
PLURALS = {"fruit": "fruits", "cup": "cups", "box": "boxes", "can": "cans"}
SIZE_WORDS = {"small": ["small"], "large": ["big", "large"]}
EXTENTS = {
    "fruit": (0.07, 0.07, 0.07),
    "cup": (0.08, 0.08, 0.10),
    "box": (0.16, 0.06, 0.22),
    "can": (0.07, 0.07, 0.12),
}
EVENT_PHRASES = {
    "PutDown": ["that I put down", "I put down", "the person placed", "that the human put down"],
    "PickUp": ["that I picked up", "I picked up", "the person lifted", "that was picked up"],
    "Slide": ["that I slid", "the human pushed", "that the person slid"],
    "MoveToward": ["I moved toward you", "that the person moved toward the robot"],
    "MoveAwayFrom": ["that I moved away from you", "the human moved away from you"],
}
VERBS = {
    "pick-up": ["pick up", "lift", "grab", "take"],
    "point": ["point at", "point to", "show me"],
    "pack-up": ["pack up", "put away"],
    "place": ["put", "place"],
}
FACT_NOUNS = {"Snack": "snack", "Favourite": "favourite"}
SINGLETONS = {"table", "bin", "human", "robot"}
_STATIC = frozenset(
    {"Fruit", "Cup", "Box", "Can", "Object", "Red", "Green", "Yellow", "Small", "Large"}
)


# -- worlds ---------------------------------------------------------------------------
def random_world(rng: random.Random, n_objects: int | None = None) -> list[WorldObject]:
    """3-8 objects on the table, some standing on a box."""
    n = n_objects or rng.randint(3, 8)
    world: list[WorldObject] = []
    for i in range(n):
        cls = rng.choice(OBJECT_CLASSES)
        size = rng.choice(("small", "large"))
        ext = tuple(e * (0.8 if size == "small" else 1.2) for e in EXTENTS[cls])
        x, y = rng.uniform(*WORKSPACE_X), rng.uniform(*WORKSPACE_Y)
        on = "table"
        boxes = [o for o in world if o.cls == "box" and o.on == "table"]
        if boxes and cls != "box" and rng.random() < 0.2:
            base = rng.choice(boxes)
            on, (x, y) = base.id, base.position[:2]
        z = TABLE_TOP_Z + ext[2] / 2 if on == "table" else TABLE_TOP_Z + 0.22 + ext[2] / 2
        world.append(
            WorldObject(
                f"o{i + 1}",
                cls,
                rng.choice(COLOURS),
                size,
                (round(x, 3), round(y, 3), round(z, 3)),
                tuple(round(e, 3) for e in ext),
                on,
            )
        )  # type: ignore[arg-type]
    return world


# -- referring expressions ------------------------------------------------------------
@dataclass
class Scene:
    world: list[WorldObject]
    events: list[tuple[str, str]] = field(default_factory=list)
    facts: dict[str, set[str]] = field(default_factory=dict)
    antecedent: list[str] = field(default_factory=list)

    def obj(self, oid: str) -> WorldObject:
        return next(o for o in self.world if o.id == oid)


Test = Callable[[WorldObject], bool]


def _describe(
    rng: random.Random, scene: Scene, target: WorldObject, construction: str
) -> str | None:
    """A singular NP that denotes exactly ``target`` in ``scene``, or None."""
    noun = rng.choice(NOUNS[target.cls])
    tests: list[Test] = [lambda o: o.cls == target.cls]
    words: list[str] = []
    tail = ""
    if construction == "colour":
        words.append(target.colour or "")
        tests.append(lambda o: o.colour == target.colour)
    elif construction == "size":
        words.append(rng.choice(SIZE_WORDS[target.size or "small"]))
        tests.append(lambda o: o.size == target.size)
    elif construction == "colour+size":
        words += [rng.choice(SIZE_WORDS[target.size or "small"]), target.colour or ""]
        tests += [lambda o: o.size == target.size, lambda o: o.colour == target.colour]
    elif construction == "support":
        if target.on == "table":
            tail = "on the table"
        else:
            base = scene.obj(target.on or "")
            tail = f"on the {base.colour} box" if rng.random() < 0.5 else "on the box"
            if "the box" in tail and sum(o.cls == "box" for o in scene.world) > 1:
                tail = f"on the {base.colour} box"
        tests.append(lambda o: o.on == target.on)
    elif construction == "event":
        name = rng.choice(sorted(EVENT_PHRASES))
        scene.events.append((name, target.id))
        tail = rng.choice(EVENT_PHRASES[name])
        tests.append(lambda o: (name, o.id) in scene.events)
    elif construction == "fact-mine":
        scene.facts.setdefault("Mine", set()).add(target.id)
        return (
            None
            if sum(o.cls == target.cls and o.id in scene.facts["Mine"] for o in scene.world) != 1
            else f"my {noun}"
        )
    elif construction != "class":
        raise ValueError(construction)
    if sum(all(t(o) for t in tests) for o in scene.world) != 1:
        return None
    np_ = " ".join(["the", *[w for w in words if w], noun])
    return f"{np_} {tail}".strip()


CONSTRUCTIONS = (
    "class",
    "colour",
    "size",
    "colour+size",
    "support",
    "event",
    "fact-mine",
    "fact",
    "conj",
    "plural",
    "pronoun",
)


def _target_phrase(
    rng: random.Random, scene: Scene, construction: str
) -> tuple[str, list[str]] | None:
    """(NP text, target ids) for one construction, or None when the world does not allow it."""
    world = scene.world
    if construction == "fact":
        fact = rng.choice(sorted(FACT_NOUNS))
        k = rng.choice((1, 1, 2))
        members = rng.sample([o.id for o in world], min(k, len(world)))
        scene.facts[fact] = set(members)
        return f"my {FACT_NOUNS[fact]}", sorted(members)
    if construction == "pronoun":
        k = rng.choice((1, 1, 2))
        members = rng.sample([o.id for o in world], min(k, len(world)))
        scene.antecedent = sorted(members)
        return ("it" if len(members) == 1 else "them"), sorted(members)
    if construction == "plural":
        cls = rng.choice(OBJECT_CLASSES)
        colour = rng.choice(COLOURS)
        members = [o.id for o in world if o.cls == cls and o.colour == colour]
        if len(members) < 2:
            return None
        return f"the {colour} {PLURALS[cls]}", sorted(members)
    if construction == "conj":
        a, b = rng.sample(world, 2)
        da = _describe(rng, scene, a, rng.choice(("class", "colour")))
        db = _describe(rng, scene, b, rng.choice(("class", "colour")))
        if da is None or db is None:
            return None
        return f"{da} and {db}", sorted([a.id, b.id])
    target = rng.choice(world)
    d = _describe(rng, scene, target, construction)
    return (d, [target.id]) if d else None


def generate_instructions(n: int, seed: int = 0) -> list[dict[str, Any]]:
    """``n`` instructions with random worlds and their true groundings (see module doc)."""
    rng = random.Random(seed)
    out: list[dict[str, Any]] = []
    i = 0
    while len(out) < n:
        i += 1
        scene = Scene(random_world(rng))
        action = rng.choice(("pick-up", "pick-up", "point", "pack-up", "place"))
        construction = CONSTRUCTIONS[len(out) % len(CONSTRUCTIONS)]
        got = _target_phrase(rng, scene, construction)
        if got is None:
            continue
        np_, targets = got
        verb = rng.choice(VERBS[action])
        destination = None
        if action == "place":
            if len(targets) != 1:
                continue
            supports = [
                o for o in scene.world if o.cls == "box" and o.id not in targets and o.on == "table"
            ]
            if supports and rng.random() < 0.5:
                base = rng.choice(supports)
                same = [o for o in supports if o.colour == base.colour]
                if sum(o.cls == "box" for o in scene.world) == 1:
                    dest_np = "the box"
                elif (
                    len(same) == 1
                    and sum(o.cls == "box" and o.colour == base.colour for o in scene.world) == 1
                ):
                    dest_np = f"the {base.colour} box"
                else:
                    continue
                destination = f"region:on:{base.id}"
            else:
                dest_np, destination = "the table", "region:table"
            text = f"{verb} {np_} on {dest_np}"
        elif (
            (verb.endswith(" up") or verb == "put away")
            and rng.random() < 0.3
            and np_ in ("it", "them")
        ):
            head, particle = verb.split()
            text = f"{head} {np_} {particle}"
        else:
            text = f"{verb} {np_}"
        out.append(
            {
                "id": f"dcg-{seed}-{len(out):04d}",
                "text": text,
                "construction": construction,
                "world": [o.to_json() for o in scene.world],
                "events": [{"name": e, "object": o} for e, o in scene.events],
                "facts": {f: sorted(s) for f, s in sorted(scene.facts.items())},
                "antecedent": scene.antecedent,
                "truth": {"action": action, "targets": targets, "destination": destination},
                "seed": rng.randrange(2**31),
            }
        )
    return out


def write_instructions(path: Path, instructions: list[dict[str, Any]]) -> Path:
    """Write instructions as JSON lines, atomically; returns the path."""
    return write_text_atomic(
        path, "".join(json.dumps(d, sort_keys=True) + "\n" for d in instructions)
    )


def read_instructions(data_dir: Path, split: str | None = None) -> list[dict[str, Any]]:
    """All instructions under ``data_dir`` (``split``: only ``{split}*.jsonl``)."""
    data_dir = Path(data_dir)
    if not data_dir.is_dir():
        raise InputError(f"DCG data folder {data_dir} does not exist")
    files = sorted(data_dir.glob(f"{split or ''}*.jsonl"))
    if not files:
        raise InputError(f"no *.jsonl instruction files in {data_dir}")
    out = []
    for p in files:
        for n, line in enumerate(read_text(p, "DCG instructions").splitlines(), 1):
            if line.strip():
                out.append(parse_json(line, f"{p}:{n}", "instruction"))
    return out


def scene_of(inst: dict[str, Any]) -> Scene:
    return Scene(
        [WorldObject.from_json(o) for o in inst["world"]],
        [(e["name"], e["object"]) for e in inst.get("events", [])],
        {f: set(v) for f, v in inst.get("facts", {}).items()},
        list(inst.get("antecedent", [])),
    )


# -- the oracle: evaluate a clause's logical form in the true scene ---------------------
def _holds(name: str, args: tuple[str, ...], env: dict[str, str], scene: Scene) -> bool | None:
    """Truth of one predicate under an assignment; None when not decidable yet."""
    if any(a not in env for a in args):
        return None
    vals = [env[a] for a in args]
    objs = {o.id: o for o in scene.world}
    v0 = vals[0]
    o0 = objs.get(v0)
    if len(args) == 1:
        if name in ("Fruit", "Cup", "Box", "Can"):
            return o0 is not None and o0.cls == name.lower()
        if name == "Object":
            return o0 is not None
        if name in ("Table", "Bin", "Human", "Robot"):
            return v0 == name.lower()
        if name in ("Red", "Green", "Yellow"):
            return o0 is not None and o0.colour == name.lower()
        if name in ("Small", "Large"):
            return o0 is not None and o0.size == name.lower()
        if name == "Anaphor":
            return v0 in scene.antecedent
        if name == "Other":
            return o0 is not None and v0 not in scene.antecedent
        if is_fact(name):
            return v0 in scene.facts.get(name, set())
        return True  # superlatives etc.: not generated
    v1 = vals[1]
    if name == "On":
        return o0 is not None and o0.on == v1
    if name in ("PutDown", "PickUp", "Slide", "MoveToward", "MoveAwayFrom", "Approach"):
        return v0 == "human" and (name, v1) in scene.events
    return True


def evaluate_clause(clause: Clause, scene: Scene) -> dict[str, set[str]]:
    """S_v for every variable: the values it takes in some satisfying assignment."""
    variables = clause.variables()
    for ph in postorder(clause.tree) if clause.tree else []:
        if ph.var and ph.var not in variables:
            variables.append(ph.var)
    domain = [o.id for o in scene.world] + sorted(SINGLETONS)
    preds = clause.predicates
    sat: dict[str, set[str]] = {v: set() for v in variables}
    constrained = {a for p in preds for a in p.args}
    if len(variables) > 5:
        return sat
    for values in itertools.product(domain, repeat=len(variables)):
        env = dict(zip(variables, values, strict=True))
        ok = True
        for p in preds:
            h = _holds(p.name, p.args, env, scene)
            if h is None:
                continue
            if h == p.negated:
                ok = False
                break
        if ok:
            for v, val in env.items():
                sat[v].add(val)
    for v in variables:
        if v not in constrained:  # e.g. the variable of a conjunction: no description
            sat[v] = set()
    return sat


def phrase_labels(
    clause: Clause, scene: Scene, truth: dict[str, Any]
) -> dict[int, frozenset[Symbol]] | None:
    """The true correspondences of every phrase (keyed by postorder index), or None.

    None when the parse and the generator disagree on the targets or the destination.
    """
    if clause.tree is None:
        return None
    sat = evaluate_clause(clause, scene)
    objects = {o.id for o in scene.world}
    phrases = postorder(clause.tree)
    idx = {id(p): i for i, p in enumerate(phrases)}
    labels: dict[int, frozenset[Symbol]] = {}
    for i, p in enumerate(phrases):
        true: set[Symbol] = set()
        if p.kind in ("NP", "PRO", "RC", "CONJ"):
            vals = sat.get(p.var, set()) if p.var else set()
            if p.kind == "CONJ" or (
                p.kind == "NP" and not (vals & objects) and any(c.kind == "NP" for c in p.children)
            ):
                for c in p.children:
                    vals = vals | {s.ref for s in labels[idx[id(c)]] if s.kind == "object"}
            obj_vals = sorted(vals & objects)
            if (
                p.kind == "NP"
                and len(obj_vals) > 1
                and p.var not in set_variables(clause)
                and not any(c.kind == "NP" for c in p.children)
            ):
                return None  # a singular description that is not unique
            true |= {Symbol("object", "object", o) for o in obj_vals}
            if len(obj_vals) > 1 and p.kind != "RC":
                true.add(Symbol("aggregate", "aggregate"))
        elif p.kind == "PP":
            for c in p.children:
                vals = sat.get(c.var, set()) if c.var else set()
                if "table" in vals:
                    true.add(Symbol("region", "table"))
                elif "bin" in vals:
                    true.add(Symbol("region", "bin"))
                else:
                    true |= {Symbol("region", "on", o) for o in vals & objects}
        elif p.kind == "VP":
            true.add(Symbol("action", truth["action"]))
            true |= {Symbol("constraint", c) for c in ACTION_CONSTRAINTS[truth["action"]]}
        labels[i] = frozenset(true)
    from tgg_cli.imperative.dcg import destination_phrase, target_phrases

    got = sorted(
        {
            s.ref
            for tp in target_phrases(clause, clause.tree)
            for s in labels[idx[id(tp)]]
            if s.kind == "object"
        }
    )
    if got != sorted(truth["targets"]):
        return None
    dp = destination_phrase(clause, clause.tree)
    want = truth.get("destination")
    have = sorted(s.key for s in labels[idx[id(dp)]]) if dp is not None else []
    if (want is None) != (dp is None) or (want is not None and have != [want]):
        return None
    return labels


# -- simulated declarative groundings ---------------------------------------------------
def simulate_referents(
    clause: Clause, scene: Scene, seed: int, sat: dict[str, set[str]] | None = None
) -> dict[str, dict[str, float]]:
    """The declarative groundings the filter would give (tracker + fact state), with noise.

    Set variables get membership probabilities: for a fact, members 0.8-0.99,
    perceptually compatible non-members 0.3-0.78 (e.g. an object the fact was only
    ambiguously stated of); for a pronoun, the antecedent's objects 0.9-1, others
    below 0.05; for a plural description, members 0.7-1 and compatible others
    below 0.5 (relative to the best); incompatible objects below 0.1; singular
    variables get a distribution peaked on their referent (second best below
    half the best, as the filter reports anything closer as ambiguous).  One
    variable described by static properties only (class, colour, size) has no
    declarative grounding one time in five and a flat one one time in ten: its
    words must decide.
    """
    rng = random.Random(seed)
    sat = sat if sat is not None else evaluate_clause(clause, scene)
    objects = [o.id for o in scene.world]
    set_vars = set_variables(clause)
    classes = {
        p.args[0]: p.name.lower()
        for p in clause.predicates
        if len(p.args) == 1 and p.name.lower() in OBJECT_CLASSES
    }
    objs = {o.id: o for o in scene.world}
    out: dict[str, dict[str, float]] = {}
    for v, vals in sat.items():
        members = [o for o in objects if o in vals]
        if not members:
            continue
        static = all(p.name in _STATIC for p in clause.predicates if v in p.args)
        u = rng.random() if static else 1.0
        if u < 0.2:
            continue
        if u < 0.3:
            out[v] = {o: 1.0 / len(objects) for o in objects}
            continue
        compat = {o for o in objects if v not in classes or objs[o].cls == classes[v]}
        preds = [p.name for p in clause.predicates if p.args == (v,)]
        if any(is_fact(n) for n in preds):  # beliefs of K × perceptual compatibility
            lo, hi, lo_c, hi_c = 0.8, 0.99, 0.3, 0.78
        elif "Anaphor" in preds:  # the antecedent's objects
            lo, hi, lo_c, hi_c = 0.9, 1.0, 0.0, 0.05
        else:  # a plural description: relative to the best
            lo, hi, lo_c, hi_c = 0.7, 1.0, 0.0, 0.5
        if v in set_vars or len(members) > 1:
            out[v] = {
                o: (
                    rng.uniform(lo, hi)
                    if o in vals
                    else rng.uniform(lo_c, hi_c)
                    if o in compat
                    else rng.uniform(0.0, 0.1)
                )
                for o in objects
            }
        else:
            w = {
                o: (
                    rng.uniform(3.0, 20.0)
                    if o in vals
                    else rng.uniform(0.0, 1.4)
                    if o in compat
                    else rng.uniform(0.0, 0.3)
                )
                for o in objects
            }
            z = sum(w.values())
            out[v] = {o: x / z for o, x in w.items()}
    return out


# -- factor examples --------------------------------------------------------------------
@dataclass
class FactorExample:
    features: Features
    label: int
    instruction: str


def imperative_clause(parsed: Any) -> Clause | None:
    for c in parsed.clauses:
        if c.mood == "imperative" and c.tree is not None:
            return c
    return None


def factor_examples(inst: dict[str, Any], clause: Clause) -> Iterator[FactorExample] | None:
    """Every (phrase, candidate) factor of one instruction, children teacher-forced."""
    scene = scene_of(inst)
    labels = phrase_labels(clause, scene, inst["truth"])
    if labels is None:
        return None
    referents = simulate_referents(clause, scene, int(inst.get("seed", 0)))
    gamma = world_symbols(scene.world)
    objs = {o.id: o for o in scene.world}
    set_vars = set_variables(clause)
    phrases = postorder(clause.tree)  # type: ignore[arg-type]
    idx = {id(p): i for i, p in enumerate(phrases)}

    def gen() -> Iterator[FactorExample]:
        for i, p in enumerate(phrases):
            kids = [(c, labels[idx[id(c)]]) for c in p.children]
            ctx = make_context(p, kids, clause, referents, set_vars)
            for s in phrase_candidates(p, clause, gamma):
                yield FactorExample(factor_features(ctx, s, objs), int(s in labels[i]), inst["id"])

    return gen()


def phrase_of(tree: Phrase) -> list[Phrase]:
    return postorder(tree)
