"""The built-in corpus: 96 seed clips and 255 episodes (180 short, 75 long), from a seed.

Generation is symbolic (no physics): scenes are sampled, the person's actions
are planned with explicit destinations, sentences are filled from
``templates.yaml`` together with their structured references, and a
:class:`~tgg_cli.corpus.truth.GroundTruth` over the *planned* history checks
that every command has exactly the referent(s) it should and that the actions
matter (the description without the event is ambiguous).  The rendered
episode's annotation is recomputed from the simulator's own state
(``record.annotate``); ``expected`` here is the plan's answer.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tgg_cli import scene
from tgg_cli.corpus.agent import ACTIONS, CLIP_SECONDS
from tgg_cli.corpus.catalogue import CATALOGUE, PAPER_OBJECTS, ObjectKind
from tgg_cli.corpus.record import MIN_GAP, motion_goal
from tgg_cli.corpus.spec import (
    LEAD_IN_S,
    ActionSpec,
    CommandSpec,
    EpisodeSpec,
    ObjectSpec,
    SentenceSpec,
)
from tgg_cli.corpus.truth import Event, GroundTruth

N_CLIPS, N_SHORT, N_LONG = 96, 180, 75
STACK_ON = ("red-box", "yellow-box")  # kinds with a usable top
STACKABLE = {
    "red-box": (
        "red-apple",
        "green-lime",
        "yellow-lemon",
        "red-cup",
        "green-cup",
        "yellow-cup",
        "yellow-box",
    ),
    "yellow-box": ("green-lime", "yellow-lemon"),
}


@functools.cache
def templates() -> dict:
    import yaml

    return yaml.safe_load((Path(__file__).with_name("templates.yaml")).read_text("utf-8"))


# --- a symbolic scene ----------------------------------------------------------------------
@dataclass
class _Obj:
    kind: ObjectKind
    xy: np.ndarray
    support: str | None  # "table", an object id, or None (held)


class SymbolicScene:
    """Object kinds, x-y positions and supports, with the interface motion_goal needs."""

    def __init__(self, objs: dict[str, _Obj]):
        self.o = objs
        self.ids = list(objs)
        self.kinds = {i: v.kind for i, v in objs.items()}

    def position(self, oid: str) -> np.ndarray:
        v = self.o[oid]
        return np.array([v.xy[0], v.xy[1], scene.TABLE_TOP_Z + v.kind.half_height])

    def support(self, oid: str) -> str | None:
        return self.o[oid].support

    def snapshot(self) -> dict[str, str | None]:
        return {i: v.support for i, v in self.o.items()}

    def copy(self) -> SymbolicScene:
        return SymbolicScene({i: _Obj(v.kind, v.xy.copy(), v.support) for i, v in self.o.items()})


def _free(objs: dict[str, _Obj], k: ObjectKind, xy: np.ndarray) -> bool:
    r = k.footprint_radius
    return all(
        np.linalg.norm(xy - v.xy) - r - v.kind.footprint_radius >= MIN_GAP + 0.01
        for v in objs.values()
        if v.support == "table"
    )


def random_scene(
    rng: np.random.Generator,
    *,
    stacked: str | None = None,
    on: str | None = None,
    on_x: tuple[float, float] | None = None,
) -> SymbolicScene | None:
    """The eight paper objects at random free spots; ``stacked`` stands on ``on``.

    ``on_x``: x range for the supporting object's centre (room to step off it).
    """
    order = list(PAPER_OBJECTS)
    rng.shuffle(order)
    order.sort(key=lambda n: -CATALOGUE[n].footprint_radius)  # big ones first
    objs: dict[str, _Obj] = {}
    ids = {n: f"o{PAPER_OBJECTS.index(n) + 1}" for n in PAPER_OBJECTS}
    for n in order:
        if n == stacked:
            continue
        k = CATALOGUE[n]
        r = k.footprint_radius
        x_lo, x_hi = scene.WORKSPACE_X[0] + r * 0.5, scene.WORKSPACE_X[1] - r * 0.5
        if n == on and on_x is not None:
            x_lo, x_hi = max(x_lo, on_x[0]), min(x_hi, on_x[1])
        for _ in range(200):
            xy = np.array(
                [
                    rng.uniform(x_lo, x_hi),
                    rng.uniform(scene.WORKSPACE_Y[0] + r * 0.5, scene.WORKSPACE_Y[1] - r * 0.5),
                ]
            )
            if _free(objs, k, xy):
                objs[ids[n]] = _Obj(k, xy, "table")
                break
        else:
            return None
    if stacked is not None:
        base = ids[on]  # type: ignore[index]
        objs[ids[stacked]] = _Obj(CATALOGUE[stacked], objs[base].xy.copy(), base)
    return SymbolicScene({i: objs[i] for i in sorted(objs, key=lambda s: int(s[1:]))})


def plan_action(
    sc: SymbolicScene, action: str, oid: str, rng: np.random.Generator, onto: str | None = None
) -> ActionSpec | None:
    """Plan one action symbolically (destination included) and apply it to ``sc``."""
    v = sc.o[oid]
    if action == "pick-up":
        if v.support is None or any(w.support == oid for w in sc.o.values()):
            return None
        v.support = None
        return ActionSpec(action, oid)
    if action == "put-down":
        if v.support is not None:
            return None
        if onto is not None:
            v.xy, v.support = sc.o[onto].xy.copy(), onto
            return ActionSpec(action, oid, tuple(round(float(c), 4) for c in v.xy), onto)
        for _ in range(100):
            xy = v.xy + rng.normal(0.0, 0.08, 2)
            r = v.kind.footprint_radius
            xy = np.clip(
                xy,
                [scene.WORKSPACE_X[0] + r / 2, scene.WORKSPACE_Y[0] + r / 2],
                [scene.WORKSPACE_X[1] - r / 2, scene.WORKSPACE_Y[1] - r / 2],
            )
            if _free({i: w for i, w in sc.o.items() if i != oid}, v.kind, xy):
                v.xy, v.support = xy, "table"
                return ActionSpec(action, oid, (round(float(xy[0]), 4), round(float(xy[1]), 4)))
        return None
    # slide / move-toward / move-away-from: the object must be free to move
    if v.support is None or any(w.support == oid for w in sc.o.values()):
        return None
    if action == "slide" and v.support != "table":
        return None
    goal = motion_goal(sc, action, oid, rng)
    d = goal - v.xy
    if action == "slide" and not (abs(d[1]) >= 0.09 and abs(d[1]) > 2 * abs(d[0])):
        return None
    if action != "slide" and not (
        abs(d[0]) >= 0.09 and abs(d[0]) > 2 * abs(d[1]) and (d[0] < 0) == (action == "move-toward")
    ):
        return None
    if not _free({i: w for i, w in sc.o.items() if i != oid}, v.kind, goal):
        return None
    v.xy, v.support = goal, "table"
    return ActionSpec(action, oid, (round(float(goal[0]), 4), round(float(goal[1]), 4)))


def layout_of(sc_before: SymbolicScene, a: ActionSpec) -> str:
    if a.action == "put-down":
        return "stacked" if a.onto is not None else "table"
    return "stacked" if sc_before.support(a.object) not in ("table", None) else "table"


# --- references and words --------------------------------------------------------------------
def heads(k: ObjectKind) -> list[tuple[str, dict]]:
    """Descriptions of an object kind, each with its reference."""
    return [
        (f"{k.colour} {k.cls}", {"class": k.cls, "colour": k.colour}),
        (f"{k.size} {k.cls}", {"class": k.cls, "size": k.size}),
        (k.cls, {"class": k.cls}),
        (f"{k.colour} object", {"class": "object", "colour": k.colour}),
        ("object", {"class": "object"}),
    ]


def _pick(rng: np.random.Generator, xs: list):
    return xs[int(rng.integers(len(xs)))]


class _History:
    """The planned history of an episode: events and supports at clip boundaries."""

    def __init__(self, sc0: SymbolicScene):
        self.sc = sc0.copy()
        self.t = [0.0]
        self.support = {i: [s] for i, s in sc0.snapshot().items()}
        self.events: list[Event] = []
        self.actions: list[ActionSpec] = []
        self.layouts: list[str] = []

    def do(self, action: str, oid: str, rng: np.random.Generator, onto: str | None = None) -> bool:
        before = self.sc.copy()
        a = plan_action(self.sc, action, oid, rng, onto)
        if a is None:
            self.sc = before
            return False
        c = len(self.actions)
        t0 = LEAD_IN_S + CLIP_SECONDS * c
        self.events.append(Event(c, action, oid, t0, t0 + CLIP_SECONDS))
        self.actions.append(a)
        self.layouts.append(layout_of(before, a))
        self.t.append(t0 + CLIP_SECONDS)
        for i, s in self.sc.snapshot().items():
            self.support[i].append(s)
        return True

    def truth(self) -> GroundTruth:
        return GroundTruth(self.sc.kinds, np.array(self.t), self.support, self.events)


def _random_actions(h: _History, n: int, rng: np.random.Generator, held: str | None) -> bool:
    """Append n feasible random actions; an object in the hand is put down first."""
    for _ in range(n):
        for _ in range(40):
            held_now = next((i for i, v in h.sc.o.items() if v.support is None), None)
            if held_now is not None:
                ok = h.do("put-down", held_now, rng)
            else:
                act = _pick(rng, ["pick-up", "slide", "move-toward", "move-away-from"])
                ok = h.do(act, _pick(rng, h.sc.ids), rng)
            if ok:
                break
        else:
            return False
    return True


# --- episodes ------------------------------------------------------------------------------------
def _scene_for(rng: np.random.Generator) -> tuple[SymbolicScene, str | None]:
    """A random scene; sometimes an object stacked, sometimes one starting in the hand."""
    for _ in range(50):
        stacked = on = None
        if rng.random() < 0.4:
            on = _pick(rng, list(STACK_ON))
            stacked = _pick(rng, list(STACKABLE[on]))
            if stacked in STACK_ON and on == stacked:
                continue
        sc = random_scene(rng, stacked=stacked, on=on)
        if sc is None:
            continue
        held = None
        if rng.random() < 0.3:
            cand = [
                i
                for i, v in sc.o.items()
                if v.support == "table" and not any(w.support == i for w in sc.o.values())
            ]
            held = _pick(rng, cand)
            sc.o[held].support = None
        return sc, held
    raise RuntimeError("could not sample a scene")


def _objects_spec(sc: SymbolicScene) -> list[ObjectSpec]:
    out = []
    for i, v in sc.o.items():
        xy = (round(float(v.xy[0]), 4), round(float(v.xy[1]), 4))
        if v.support is None:
            out.append(ObjectSpec(i, v.kind.name, xy, "table", held=True))
        elif v.support == "table":
            out.append(ObjectSpec(i, v.kind.name, xy))
        else:
            out.append(ObjectSpec(i, v.kind.name, None, v.support))
    return out


def _event_np(
    gt: GroundTruth,
    target: str,
    event: str,
    t: float,
    rng: np.random.Generator,
    tense: str = "past",
    who: list[str] | None = None,
) -> tuple[str, dict] | None:
    """'the HEAD (that) the person VERBED' naming exactly ``target`` where HEAD alone is ambiguous."""
    T = templates()
    k = gt.kinds[target]
    options = []
    for head, ref in heads(k):
        r = dict(ref, event=event, tense=tense)
        if gt.resolve(r, t) == {target} and len(gt.resolve(ref, t)) >= 2:
            options.append((head, r))
    if not options:
        return None
    head, r = _pick(rng, options)
    verb = _pick(rng, T["verbs"][event][tense])
    rel = _pick(rng, who or T["relative_past" if tense == "past" else "relative_future"])
    return f"the {head} {rel.format(verb=verb)}", r


def _command_text(action: str, np_text: str, rng: np.random.Generator) -> str:
    s = _pick(rng, templates()["commands"][action]).format(np=np_text)
    return s[0].upper() + s[1:]


def _cap(s: str) -> str:
    return s[0].upper() + s[1:]


def _restable(gt: GroundTruth, ids: set[str], t: float, action: str) -> bool:
    """Targets must be resting (not in the hand) unless the robot only points."""
    f = gt._frame(t)
    return action == "point" or all(gt.support[i][f] is not None for i in ids)


def _short(i: int, seed: int, attempt: int = 0) -> EpisodeSpec | None:
    rng = np.random.default_rng([seed, 1, i, attempt])
    sc, held = _scene_for(rng)
    h = _History(sc)
    n = 1 if i % 3 == 0 else 2
    forced = None
    if i == 0:  # the paper's example: one object picked up, another put down
        forced = "paper-red"
    elif i == 1:
        forced = "paper-box"
    elif i == 2:
        forced = "paper-box-passive"
    if forced == "paper-red":
        reds = [j for j, v in sc.o.items() if v.kind.colour == "red" and v.kind.cls != "box"]
        if held is not None:
            sc.o[held].support = "table"
        a, b = reds[0], reds[1]
        if any(v.support == a for v in sc.o.values()) or sc.o[a].support != "table":
            return None
        sc.o[a].support = None
        h = _History(sc)
        if not (h.do("put-down", a, rng) and h.do("pick-up", b, rng)):
            return None
        gt = h.truth()
        tc = h.t[-1] + 1.0
        if gt.resolve({"class": "object", "colour": "red", "event": "put-down"}, tc) != {a}:
            return None
        text, ref, action = (
            "Pick up the red object the person put down.",
            {"class": "object", "colour": "red", "event": "put-down"},
            "pick-up",
        )
    elif forced in ("paper-box", "paper-box-passive"):
        boxes = [j for j, v in sc.o.items() if v.kind.cls == "box"]
        if held is not None:
            sc.o[held].support = "table"
        a, b = boxes
        if any(v.support == a for v in sc.o.values()) or sc.o[a].support != "table":
            return None
        sc.o[a].support = None
        h = _History(sc)
        if not (h.do("put-down", a, rng) and h.do("slide", b, rng)):
            return None
        if forced == "paper-box":
            text, ref = "Lift the box that I put down.", {"class": "box", "event": "put-down"}
        else:
            text = "Lift the box that was placed by the person on the table."
            ref = {"class": "box", "event": "put-down", "on": "table"}
        action = "pick-up"
    else:
        if not _random_actions(h, n, rng, held):
            return None
        gt = h.truth()
        tc = h.t[-1] + 1.0
        ev = _pick(rng, h.events)
        got = _event_np(gt, ev.object, ev.action, tc, rng)
        if got is None:
            return None
        np_text, ref = got
        action = _pick(rng, ["pick-up", "point", "pack-up"])
        text = _command_text(action, np_text, rng)
    gt = h.truth()
    tc = h.t[-1] + 1.0
    targets = gt.command(ref, tc)
    if len(targets) != 1 or not _restable(gt, targets, tc, action):
        return None
    return _episode(
        f"s{i + 1:03d}",
        "short",
        seed,
        i,
        sc,
        h,
        [],
        CommandSpec(text, action, ref, ["past-event"] + (["relation"] if "on" in ref else [])),
        targets,
        rng,
    )


def _episode(
    eid: str,
    kind: str,
    seed: int,
    i: int,
    sc0: SymbolicScene,
    h: _History,
    sentences: list[SentenceSpec],
    cmd: CommandSpec,
    targets: set[str],
    rng: np.random.Generator,
) -> EpisodeSpec:
    acts = h.actions
    for a, lay in zip(acts, h.layouts, strict=True):
        a.clip = clip_key(a.action, sc0.kinds[a.object].name, lay)
    return EpisodeSpec(
        eid,
        _objects_spec(sc0),
        acts,
        sentences,
        cmd,
        {"action": cmd.action, "targets": sorted(targets)},
        kind,
        seed=int(rng.integers(1 << 30)),
        light=round(float(rng.uniform(0.8, 1.2)), 3),
    )


LONG_TYPES = (
    "event-fact",
    "fusion",
    "aggregate",
    "future-pronoun",
    "narration-pronoun",
    "relation-fact",
)


def _long(i: int, seed: int, attempt: int = 0) -> EpisodeSpec | None:
    T = templates()
    rng = np.random.default_rng([seed, 2, i, attempt])
    sc, held = _scene_for(rng)
    typ = LONG_TYPES[i % len(LONG_TYPES)]
    n = 2 + int(rng.integers(2))
    h = _History(sc)
    sentences: list[SentenceSpec] = []
    paper = i < len(LONG_TYPES)  # the first of each type uses the paper's sentences
    # more of the paper's sentences: "the fruit I placed on the table is my snack" (i = 6),
    # "the box I put down on the table is mine" (i = 12), example (e) (i = 7)
    placed = {6: "fruit", 12: "box"}.get(i)
    paper_e = i == 7
    if (typ == "future-pronoun" and paper) or placed:
        boxes = [j for j, v in sc.o.items() if v.kind.cls == (placed or "box")]
        a = boxes[int(rng.integers(len(boxes)))]
        if held is not None:
            sc.o[held].support = "table"
        if any(v.support == a for v in sc.o.values()) or sc.o[a].support != "table":
            return None
        sc.o[a].support = None
        h = _History(sc)
        held = a
    if not _random_actions(h, n, rng, held):
        return None
    gt = h.truth()
    end = h.t[-1]
    tc = end + 1.0

    def after(c: int) -> float:
        return LEAD_IN_S + CLIP_SECONDS * (c + 1)

    construction: list[str]
    if typ == "event-fact":
        ev = _pick(rng, h.events)
        got = _event_np(gt, ev.object, ev.action, after(ev.clip), rng)
        if placed:
            ev = h.events[0]
            ref = {"class": placed, "event": "put-down", "on": "table"}
            got = None
            if ev.action == "put-down" and gt.resolve(ref, after(ev.clip)) == {ev.object}:
                got = (
                    {
                        "fruit": "the fruit I placed on the table",
                        "box": "the box I put down on the table",
                    }[placed],
                    ref,
                )
        if got is None:
            return None
        np_text, ref = got
        fact = {"fruit": "snack", "box": "mine"}.get(placed or "", _pick(rng, ["snack", "mine"]))
        sentences.append(
            SentenceSpec(
                _cap(_pick(rng, T["facts"][fact]["is"]).format(np=np_text)),
                after=ev.clip,
                fact=fact,
                refer=ref,
                construction=["past-event"],
            )
        )
        gt.state(fact, ref, after(ev.clip))
        cref = {"fact": fact}
        cls = gt.kinds[ev.object].cls
        cnp = _pick(rng, T["facts"][fact]["np"]).format(cls=cls)
        if "{cls}" in T["facts"][fact]["np"][0]:
            cref["class"] = cls
        construction = ["past-event", "fact-lookup"]
    elif typ == "fusion":
        c1 = int(rng.integers(n))
        fact = "oldest" if paper or rng.random() < 0.5 else "mine"
        opts = []
        for o in sc.ids:
            k = sc.kinds[o]
            r1 = {"class": "object", "colour": k.colour}
            r2 = {"class": k.cls, "on": "table"}
            t2 = after(n - 1)
            if (
                (gt.resolve(r1, 0.0) & gt.resolve(r2, t2)) == {o}
                and len(gt.resolve(r2, t2)) >= 2
                and len(gt.resolve(r1, 0.0)) >= 2
            ):
                opts.append((o, r1, r2))
        if paper:
            opts = [
                x
                for x in opts
                if sc.kinds[x[0]].colour == "green" and sc.kinds[x[0]].cls == "fruit"
            ] or opts
        if paper_e:  # "The fruit on the table is mine." "The green fruit is mine."
            fact = "mine"
            lime = next(o for o in sc.ids if sc.kinds[o].name == "green-lime")
            r2 = {"class": "fruit", "on": "table"}
            r1 = {"class": "fruit", "colour": "green"}
            t1 = after(c1)
            if not (
                gt.resolve(r2, t1) & gt.resolve(r1, t1) == {lime} and len(gt.resolve(r2, t1)) >= 2
            ):
                return None
            sentences.append(
                SentenceSpec(
                    "The fruit on the table is mine.",
                    after=c1,
                    fact=fact,
                    refer=r2,
                    construction=["relation"],
                )
            )
            sentences.append(
                SentenceSpec("The green fruit is mine.", after=n - 1, fact=fact, refer=r1)
            )
            gt.state(fact, r2, t1)
            gt.state(fact, r1, after(n - 1))
            k = sc.kinds[lime]
            opts = [(lime, r1, r2)]
        if not opts:
            return None
        o, r1, r2 = _pick(rng, opts)
        k = sc.kinds[o]
        if not paper_e:
            s1 = _cap(_pick(rng, T["facts"][fact]["is"]).format(np=f"the {k.colour} object"))
            s2 = _cap(_pick(rng, T["facts"][fact]["is"]).format(np=f"the {k.cls} on the table"))
            sentences.append(SentenceSpec(s1, after=c1, fact=fact, refer=r1))
            sentences.append(
                SentenceSpec(s2, after=n - 1, fact=fact, refer=r2, construction=["relation"])
            )
            gt.state(fact, r1, after(c1))
            gt.state(fact, r2, after(n - 1))
        cls = "object" if fact == "oldest" else k.cls
        cnp = _pick(rng, T["facts"][fact]["np"]).format(cls=cls)
        cref = {"fact": fact} if cls == "object" else {"fact": fact, "class": cls}
        construction = ["fact-lookup", "fusion"]
    elif typ == "aggregate":
        ev = _pick(rng, h.events)
        got = _event_np(gt, ev.object, ev.action, after(n - 1), rng)
        others = [o for o in sc.ids if o != ev.object]
        o2 = _pick(rng, others)
        h2 = [(hd, r) for hd, r in heads(sc.kinds[o2]) if gt.resolve(r, 0.0) == {o2}]
        if got is None or not h2:
            return None
        np1, r1 = got
        np2, r2 = _pick(rng, h2)
        fact = "snack"
        ref = {"and": [r1, r2]}
        text = _cap(_pick(rng, T["facts"][fact]["are"]).format(np=f"{np1} and the {np2}"))
        sentences.append(
            SentenceSpec(
                text, after=n - 1, fact=fact, refer=ref, construction=["aggregate", "past-event"]
            )
        )
        gt.state(fact, ref, after(n - 1))
        cref = {"fact": fact, "plural": True}
        cnp = "my snack"
        construction = ["aggregate", "fact-lookup"]
    elif typ == "future-pronoun":
        ev = _pick(rng, h.events)
        got = _event_np(
            gt, ev.object, ev.action, LEAD_IN_S + CLIP_SECONDS * ev.clip - 0.1, rng, tense="future"
        )
        if paper:
            if ev.action != "put-down" or gt.kinds[ev.object].cls != "box":
                ev = next((e for e in h.events if e.action == "put-down"), ev)
            ref = {"class": "box", "event": "put-down", "tense": "future"}
            got = ("the box I will put down", ref) if ev.action == "put-down" else None
        if got is None:
            return None
        np_text, ref = got
        fact = "snack" if paper else _pick(rng, ["snack", "mine"])
        t_s = LEAD_IN_S + CLIP_SECONDS * ev.clip - 0.1
        sentences.append(
            SentenceSpec(
                _cap(_pick(rng, T["facts"][fact]["is"]).format(np=np_text)),
                before=ev.clip,
                fact=fact,
                refer=ref,
                construction=["future-event"],
            )
        )
        gt.state(fact, ref, t_s)
        cref = {"it": True}
        cnp = None
        construction = ["future-event", "pronoun"]
    elif typ == "narration-pronoun":
        ev = _pick(rng, h.events)
        hs = [
            (hd, r)
            for hd, r in heads(sc.kinds[ev.object])
            if gt.resolve(dict(r, event=ev.action), after(ev.clip)) == {ev.object}
        ]
        if not hs:
            return None
        hd, r = _pick(rng, hs)
        ref = dict(r, event=ev.action)
        verb = _pick(rng, T["verbs"][ev.action]["past"])
        if ev.action.startswith("move"):
            # "The person moved the cup toward the robot.": particles after the object
            parts = verb.split(" ", 1)
            text = _pick(rng, ["The person {v} the {hd}{rest}.", "I {v} the {hd}{rest}."]).format(
                v=parts[0], hd=hd, rest=(" " + parts[1]) if len(parts) > 1 else ""
            )
        else:
            text = _pick(rng, T["narration"]).format(verb=verb, head=hd)
        sentences.append(SentenceSpec(text, after=ev.clip, refer=ref, construction=["past-event"]))
        gt.last = gt.resolve(ref, after(ev.clip))
        cref = {"it": True}
        cnp = None
        construction = ["pronoun", "past-event"]
    else:  # relation-fact: "the cracker box on the table is my snack"
        t_s = after(n - 1)
        opts = []
        for o in sc.ids:
            k = sc.kinds[o]
            for hd, r in heads(k):
                rr = dict(r, on="table")
                if gt.resolve(rr, t_s) == {o} and len(gt.resolve(r, t_s)) >= 2:
                    opts.append((o, hd, rr))
        if paper:
            box = next(o for o in sc.ids if sc.kinds[o].name == "red-box")
            if gt.resolve({"kind": "red-box", "on": "table"}, t_s) == {box}:
                opts = [(box, "cracker box", {"kind": "red-box", "on": "table"})]
        if not opts:
            return None
        o, hd, rr = _pick(rng, opts)
        fact = "snack" if paper else _pick(rng, ["snack", "mine", "fresh"])
        sentences.append(
            SentenceSpec(
                _cap(_pick(rng, T["facts"][fact]["is"]).format(np=f"the {hd} on the table")),
                after=n - 1,
                fact=fact,
                refer=rr,
                construction=["relation"],
            )
        )
        gt.state(fact, rr, t_s)
        cls = sc.kinds[o].cls
        cnp = _pick(rng, T["facts"][fact]["np"]).format(cls=cls)
        cref = {"fact": fact}
        if "{cls}" in T["facts"][fact]["np"][0]:
            cref["class"] = cls
        construction = ["fact-lookup", "relation"]
    action = (
        "pick-up"
        if (paper and typ in ("future-pronoun", "relation-fact"))
        else "point"
        if ((paper or paper_e) and typ == "fusion")
        else "pack-up"
        if placed == "fruit"
        else _pick(rng, ["pick-up", "point", "pack-up"])
    )
    if typ == "aggregate":
        action = "pack-up" if paper or rng.random() < 0.6 else _pick(rng, ["point", "pick-up"])
    if paper_e:
        text = "Point at my fruit."
    elif placed == "fruit":
        text = "Pack up my snack."
    elif cnp is None:
        text = _pick(rng, T["pronoun_commands"][action])
    else:
        text = _command_text(action, cnp, rng)
    targets = gt.command(cref, tc)
    want_plural = bool(cref.get("plural"))
    if not targets or (len(targets) != 1 and not want_plural) or (want_plural and len(targets) < 2):
        return None
    if not _restable(gt, targets, tc, action):
        return None
    return _episode(
        f"l{i + 1:03d}",
        "long",
        seed,
        i,
        sc,
        h,
        sentences,
        CommandSpec(text, action, cref, construction),
        targets,
        rng,
    )


# --- seed clips -------------------------------------------------------------------------------------
def clip_key(action: str, kind: str, layout: str) -> str:
    """The pairing a seed clip covers, used to link episodes' actions to seed clips."""
    return f"{action}|{kind}|{layout}"


def clip_pairings() -> list[tuple[str, str, str]]:
    """All feasible (action, object kind, layout) pairings, then second takes up to 96."""
    base = []
    for kname in PAPER_OBJECTS:
        stackable = any(kname in v for v in STACKABLE.values())
        for action in ACTIONS:
            base.append((action, kname, "table"))
            if stackable and action != "slide":
                base.append((action, kname, "stacked"))
    extra = [
        p
        for a in ("move-toward", "move-away-from", "slide", "put-down", "pick-up")
        for p in base
        if p[0] == a and p[2] == "table"
    ]
    return (base + extra)[:N_CLIPS]


def _clip(j: int, pairing: tuple[str, str, str], seed: int, take: int) -> EpisodeSpec | None:
    T = templates()
    action, kname, layout = pairing
    rng = np.random.default_rng([seed, 3, j])
    stacked = on = None
    if layout == "stacked" and action != "put-down":
        on = next(b for b in STACK_ON if kname in STACKABLE[b])
        stacked = kname
    on_x = {"move-toward": (0.84, 0.95), "move-away-from": (0.6, 0.7)}.get(action)
    sc = random_scene(rng, stacked=stacked, on=on, on_x=on_x if stacked else None)
    if sc is None:
        return None
    oid = next(i for i, k in sc.kinds.items() if k.name == kname)
    onto = None
    if action == "put-down":
        if any(v.support == oid for v in sc.o.values()):
            return None
        sc.o[oid].support = None
        if layout == "stacked":
            onto = next(
                i
                for i, k in sc.kinds.items()
                if k.name in STACK_ON
                and kname in STACKABLE[k.name]
                and not any(v.support == i for v in sc.o.values())
            )
    h = _History(sc)
    if not h.do(action, oid, rng, onto=onto):
        return None
    k = CATALOGUE[kname]
    caption = T["captions"][action].format(head=f"{k.colour} {k.cls}")
    a = h.actions[0]
    a.clip = None
    cid = f"c{j + 1:03d}"
    return EpisodeSpec(
        cid,
        _objects_spec(sc),
        [a],
        [],
        None,
        None,
        "clip",
        seed=int(rng.integers(1 << 30)),
        light=round(float(rng.uniform(0.8, 1.2)), 3),
        caption=caption,
        layout=layout,
    )


def generate_corpus(
    seed: int = 0, *, n_clips: int = N_CLIPS, n_short: int = N_SHORT, n_long: int = N_LONG
) -> tuple[list[EpisodeSpec], list[EpisodeSpec]]:
    """(seed clips, episodes) of the built-in corpus; deterministic in ``seed``."""
    clips = []
    pairings = clip_pairings()
    seen: dict[tuple, int] = {}
    for j, p in enumerate(pairings[:n_clips]):
        take = seen.get(p, 0)
        seen[p] = take + 1
        for attempt in range(200):
            c = _clip(j + 1000 * attempt, p, seed, take)
            if c is not None:
                c.id = f"c{j + 1:03d}"
                clips.append(c)
                break
        else:
            raise RuntimeError(f"could not plan seed clip {p}")
    episodes = []
    for maker, n in ((_short, n_short), (_long, n_long)):
        for i in range(n):
            for attempt in range(400):
                e = maker(i, seed, attempt)
                if e is not None:
                    e.id = f"{e.id[0]}{i + 1:03d}"
                    episodes.append(e)
                    break
            else:
                raise RuntimeError(f"could not plan episode {maker.__name__} {i}")
    keys = {
        clip_key(
            c.actions[0].action,
            next(o.kind for o in c.objects if o.id == c.actions[0].object),
            c.layout or "",
        ): c.id
        for c in reversed(clips)
    }
    for e in episodes:
        for a in e.actions:
            a.clip = keys.get(a.clip or "", None)
    return clips, episodes
