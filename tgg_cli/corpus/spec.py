"""Episode specs: what to render (objects, the person's actions, sentences, the command).

A spec file (YAML or JSON, docs/corpus.md) holds ``episodes: [...]`` (and may
hold ``clips: [...]`` in the same form, without a command).  Validation names
the episode and the field of any mistake and raises :class:`InputError`.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from tgg_cli import scene
from tgg_cli.corpus.agent import ACTIONS, CLIP_SECONDS
from tgg_cli.corpus.catalogue import CATALOGUE
from tgg_cli.corpus.truth import check_refer
from tgg_cli.errors import InputError
from tgg_cli.inputs import read_text

COMMAND_ACTIONS = ("pick-up", "point", "pack-up")
LEAD_IN_S = 0.4  # still frames before the first clip [s]
TAIL_S = 0.6  # still frames after the last clip, before the command [s]
HELD_LIFT = 0.17  # how high above the table a held object starts [m]


@dataclass
class ObjectSpec:
    id: str
    kind: str  # catalogue key, e.g. "red-cup"
    at: tuple[float, float] | None = None  # x, y on the table [m] (or where it is held)
    on: str = "table"  # "table" or the id of the object it stands on
    held: bool = False  # starts in the person's hand
    yaw: float = 0.0  # rotation about z [rad], multiples of pi/2


@dataclass
class ActionSpec:
    action: str  # one of agent.ACTIONS
    object: str
    to: tuple[float, float] | None = None  # destination x, y (None: chosen at render time)
    onto: str | None = None  # put-down / move-*: onto another object's top
    clip: str | None = None  # the seed clip with the same pairing


@dataclass
class SentenceSpec:
    text: str
    t: float | None = None  # seconds from the start, or:
    after: int | None = None  # said at the end of this clip (index), or
    before: int | None = None  # said just before this clip starts
    fact: str | None = None  # declaratives: the fact asserted ("snack")
    refer: dict | None = None  # what the subject refers to (truth.py)
    construction: list[str] = field(default_factory=list)
    negated: bool | None = None  # True: "REFER is not FACT" (None: affirmative)


@dataclass
class CommandSpec:
    text: str
    action: str  # pick-up | point | pack-up
    refer: dict = field(default_factory=dict)
    construction: list[str] = field(default_factory=list)


@dataclass
class EpisodeSpec:
    id: str
    objects: list[ObjectSpec]
    actions: list[ActionSpec]
    sentences: list[SentenceSpec] = field(default_factory=list)
    command: CommandSpec | None = None
    expected: dict | None = None  # {"action", "targets"}: the author's answer
    kind: str = "spec"  # short | long | clip | spec
    seed: int = 0
    light: float = 1.0
    caption: str | None = None  # seed clips: the true caption
    layout: str | None = None  # seed clips: "table" | "stacked"

    @property
    def duration(self) -> float:
        return LEAD_IN_S + CLIP_SECONDS * len(self.actions) + (TAIL_S if self.command else 0.0)

    def clip_start(self, i: int) -> float:
        return LEAD_IN_S + CLIP_SECONDS * i

    def sentence_time(self, s: SentenceSpec) -> float:
        if s.t is not None:
            return float(s.t)
        if s.after is not None:
            return self.clip_start(s.after) + CLIP_SECONDS
        if s.before is not None:
            return max(0.0, self.clip_start(s.before) - 0.1)
        return self.clip_start(len(self.actions))

    @property
    def command_time(self) -> float:
        return self.duration - 1.0 / scene.CAMERA_FPS

    def n_frames(self, max_frames: int | None = None) -> int:
        """Frames of its recording: lead-in, the clips, the tail (at most ``max_frames``)."""
        fps = scene.CAMERA_FPS
        n = (
            int(round(LEAD_IN_S * fps))
            + int(round(CLIP_SECONDS * fps)) * len(self.actions)
            + (int(round(TAIL_S * fps)) if self.command else 0)
        )
        return n if max_frames is None else min(n, max_frames)

    def to_json(self) -> dict[str, Any]:
        d = _clean(asdict(self))
        if self.expected is not None:  # keep "targets: []" (an ill-posed command's answer)
            d["expected"] = {
                "action": self.expected["action"],
                "targets": list(self.expected["targets"]),
            }
        return d


def _clean(d: Any) -> Any:
    if isinstance(d, dict):
        return {k: _clean(v) for k, v in d.items() if v is not None and v != [] and v != {}}
    if isinstance(d, list | tuple):
        return [_clean(v) for v in d]
    return d


# --- parsing and validation ---------------------------------------------------------------
def _req(d: dict, key: str, where: str) -> Any:
    if key not in d:
        raise InputError(f"{where}: missing field {key!r}")
    return d[key]


def _xy(v: Any, where: str) -> tuple[float, float]:
    try:
        x, y = (float(a) for a in v)
    except (TypeError, ValueError):
        raise InputError(f"{where}: expected [x, y] in metres, got {v!r}") from None
    return x, y


def _allowed(d: dict, keys: set[str], where: str) -> None:
    bad = set(d) - keys
    if bad:
        raise InputError(f"{where}: unknown field(s) {sorted(bad)}; allowed: {sorted(keys)}")


def episode_from_json(d: Any, default_id: str = "episode") -> EpisodeSpec:
    """Parse and validate one episode mapping."""
    if not isinstance(d, dict):
        raise InputError(f"{default_id}: an episode must be a mapping")
    eid = str(d.get("id", default_id))
    w = f"episode {eid!r}"
    _allowed(
        d,
        {
            "id",
            "objects",
            "actions",
            "sentences",
            "command",
            "expected",
            "kind",
            "seed",
            "light",
            "caption",
            "layout",
        },
        w,
    )
    objs = []
    raw_objs = _req(d, "objects", w)
    if not isinstance(raw_objs, list) or not raw_objs:
        raise InputError(f"{w}: 'objects' must be a non-empty list")
    for i, o in enumerate(raw_objs):
        wo = f"{w} objects[{i}]"
        if not isinstance(o, dict):
            raise InputError(f"{wo}: must be a mapping")
        _allowed(o, {"id", "kind", "at", "on", "held", "yaw"}, wo)
        k = str(_req(o, "kind", wo))
        if k not in CATALOGUE:
            raise InputError(f"{wo}.kind: unknown kind {k!r}; known: {', '.join(CATALOGUE)}")
        at = _xy(o["at"], f"{wo}.at") if "at" in o else None
        on = str(o.get("on", "table"))
        if at is None and on == "table":
            raise InputError(f"{wo}: needs 'at' (x, y) or 'on' (an object id)")
        objs.append(
            ObjectSpec(
                str(_req(o, "id", wo)),
                k,
                at,
                on,
                bool(o.get("held", False)),
                float(o.get("yaw", 0.0)),
            )
        )
    ids = [o.id for o in objs]
    if len(set(ids)) != len(ids):
        raise InputError(f"{w}.objects: object ids must be unique")
    for i, o in enumerate(objs):
        if o.on != "table" and o.on not in ids:
            raise InputError(f"{w} objects[{i}].on: {o.on!r} is neither 'table' nor an object id")
        if o.at is not None:
            x, y = o.at
            if not (
                scene.TABLE_CENTRE_XY[0] - scene.TABLE_SIZE_XY[0] / 2
                < x
                < scene.TABLE_CENTRE_XY[0] + scene.TABLE_SIZE_XY[0] / 2
                and abs(y) < scene.TABLE_SIZE_XY[1] / 2
            ):
                raise InputError(f"{w} objects[{i}].at: ({x}, {y}) is off the table")
    if sum(o.held for o in objs) > 1:
        raise InputError(f"{w}.objects: at most one object can start in the hand")
    acts = []
    for i, a in enumerate(d.get("actions", []) or []):
        wa = f"{w} actions[{i}]"
        if not isinstance(a, dict):
            raise InputError(f"{wa}: must be a mapping")
        _allowed(a, {"action", "object", "to", "onto", "clip"}, wa)
        act = str(_req(a, "action", wa))
        if act not in ACTIONS:
            raise InputError(f"{wa}.action: {act!r} is not one of {list(ACTIONS)}")
        ob = str(_req(a, "object", wa))
        if ob not in ids:
            raise InputError(f"{wa}.object: {ob!r} is not an object of this episode")
        onto = a.get("onto")
        if onto is not None and onto not in ids:
            raise InputError(f"{wa}.onto: {onto!r} is not an object of this episode")
        acts.append(
            ActionSpec(
                act, ob, _xy(a["to"], f"{wa}.to") if "to" in a else None, onto, a.get("clip")
            )
        )
    _check_hand(objs, acts, w)
    sents = []
    for i, s in enumerate(d.get("sentences", []) or []):
        ws = f"{w} sentences[{i}]"
        if isinstance(s, str):
            s = {"text": s}
        if not isinstance(s, dict):
            raise InputError(f"{ws}: must be a mapping or a string")
        _allowed(
            s, {"text", "t", "after", "before", "fact", "refer", "construction", "negated"}, ws
        )
        for key in ("after", "before"):
            if key in s and not (isinstance(s[key], int) and 0 <= s[key] < len(acts)):
                raise InputError(f"{ws}.{key}: must be a clip index 0..{len(acts) - 1}")
        if "refer" in s:
            check_refer(s["refer"], f"{ws}.refer")
        if "fact" in s and "refer" not in s:
            raise InputError(f"{ws}: a 'fact' needs the 'refer' it is asserted of")
        neg = s.get("negated")
        if neg is not None and not isinstance(neg, bool):
            raise InputError(f"{ws}.negated: must be true or false, got {neg!r}")
        if neg and "fact" not in s:
            raise InputError(f"{ws}: 'negated' needs the 'fact' it denies")
        sents.append(
            SentenceSpec(
                str(_req(s, "text", ws)),
                s.get("t"),
                s.get("after"),
                s.get("before"),
                s.get("fact"),
                s.get("refer"),
                list(s.get("construction", [])),
                True if neg else None,
            )
        )
    cmd = None
    if d.get("command") is not None:
        c = d["command"]
        wc = f"{w} command"
        if not isinstance(c, dict):
            raise InputError(f"{wc}: must be a mapping")
        _allowed(c, {"text", "action", "refer", "construction"}, wc)
        act = str(_req(c, "action", wc))
        if act not in COMMAND_ACTIONS:
            raise InputError(f"{wc}.action: {act!r} is not one of {list(COMMAND_ACTIONS)}")
        check_refer(_req(c, "refer", wc), f"{wc}.refer")
        cmd = CommandSpec(
            str(_req(c, "text", wc)), act, dict(c["refer"]), list(c.get("construction", []))
        )
    exp = d.get("expected")
    if exp is not None:
        if not isinstance(exp, dict) or "action" not in exp or "targets" not in exp:
            raise InputError(f"{w}.expected: needs 'action' and 'targets'")
        bad = [t for t in exp["targets"] if t not in ids]
        if bad:
            raise InputError(f"{w}.expected.targets: unknown object id(s) {bad}")
        exp = {"action": str(exp["action"]), "targets": sorted(str(t) for t in exp["targets"])}
    return EpisodeSpec(
        eid,
        objs,
        acts,
        sents,
        cmd,
        exp,
        str(d.get("kind", "spec")),
        int(d.get("seed", 0)),
        float(d.get("light", 1.0)),
        d.get("caption"),
        d.get("layout"),
    )


def _check_hand(objs: list[ObjectSpec], acts: list[ActionSpec], where: str) -> None:
    """The person has one hand: put-down needs the object in it, the rest a free hand."""
    held = next((o.id for o in objs if o.held), None)
    for i, a in enumerate(acts):
        wa = f"{where} actions[{i}]"
        if a.action == "put-down":
            if held != a.object:
                raise InputError(
                    f"{wa}: put-down of {a.object!r}, but the hand holds "
                    f"{held!r} (pick it up first or start it 'held')"
                )
            held = None
        else:
            if held is not None:
                raise InputError(f"{wa}: {a.action} needs a free hand, but it holds {held!r}")
            if a.action == "pick-up":
                held = a.object


def _yaml_on(d: Any) -> Any:
    """YAML 1.1 reads the key ``on`` as the boolean True; give it its name back."""
    if isinstance(d, dict):
        return {("on" if k is True else k): _yaml_on(v) for k, v in d.items()}
    if isinstance(d, list):
        return [_yaml_on(v) for v in d]
    return d


def load_spec(path: str | Path) -> tuple[list[EpisodeSpec], list[EpisodeSpec]]:
    """Read a spec file: (clips, episodes)."""
    p = Path(path)
    if not p.is_file():
        raise InputError(f"spec file not found: {p}")
    text = read_text(p, "spec file (YAML or JSON)")
    try:
        if p.suffix.lower() == ".json":
            doc = json.loads(text)
        else:
            import yaml

            doc = _yaml_on(yaml.safe_load(text))
    except Exception as e:  # noqa: BLE001 - any parser error is bad input
        raise InputError(f"{p}: cannot parse spec: {str(e).splitlines()[0]}") from None
    if isinstance(doc, list):
        doc = {"episodes": doc}
    if not isinstance(doc, dict) or not (doc.get("episodes") or doc.get("clips")):
        raise InputError(f"{p}: a spec needs 'episodes: [...]' (and/or 'clips')")
    clips = [episode_from_json(c, f"clip{i}") for i, c in enumerate(doc.get("clips") or [])]
    eps = [episode_from_json(e, f"episode{i}") for i, e in enumerate(doc.get("episodes") or [])]
    for e in eps:
        if e.command is None:
            raise InputError(f"episode {e.id!r}: missing field 'command'")
    return clips, eps
