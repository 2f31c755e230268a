"""Test doubles for the grounding filter: a scripted sentence tracker and the frames
that go with it (objects detected where they are, moving during scripted events)."""

from __future__ import annotations

from dataclasses import dataclass, field

from tgg_cli.language.forms import EVENTS
from tgg_cli.recording.types import FrameDetections


@dataclass
class ScriptedTracker:
    """Grounds static predicates in the world model and events in a script of
    (event, object id, t0, t1), as the sentence tracker would from the frames."""

    events: list[tuple[str, str, float, float]] = field(default_factory=list)
    calls: list[tuple[float, float]] = field(default_factory=list)
    relation_scale: float = 0.015  # [m], as the shipped tracker's

    def ground_present(self, frames, predicates, world, unseen=()):
        return self.ground(frames, predicates, world, (frames[0].t, frames[-1].t))

    def ground(self, frames, predicates, world, window):
        self.calls.append(window)
        t0, t1 = window
        by_id = {o.id: o for o in world}
        out, span = {}, None
        variables = {a for p in predicates for a in p.args}
        for v in variables:
            unary = [p for p in predicates if p.args == (v,)]
            if any(p.name in ("Human", "Table") for p in unary):
                continue
            ok = []
            for o in world:
                good = True
                for p in unary:
                    n = p.name.lower()
                    if n in ("fruit", "cup", "box", "can"):
                        good &= o.cls == n
                    elif n in ("red", "green", "yellow"):
                        good &= o.colour == n
                for p in predicates:
                    if p.name == "On" and p.args[0] == v:
                        good &= o.on == "table"
                    if p.name in EVENTS and p.args[-1] == v:
                        hits = [
                            e
                            for e in self.events
                            if e[0] == p.name and e[1] == o.id and e[2] >= t0 and e[3] <= t1
                        ]
                        good &= bool(hits)
                        if hits:
                            span = hits[0][2:]
                if good:
                    ok.append(o.id)
            w = {o: (1.0 if o in ok else 0.01) for o in by_id}
            z = sum(w.values())
            out[v] = {o: x / z for o, x in w.items()}
        return type("R", (), {"distributions": out, "event_span": span, "log_score": 0.0})()

    def explain(self, frames, patient, events, world, window, tense="past", allowed=None):
        """The five actions' evidence as the real tracker's ``explain``: +50 nats for a
        scripted event of that name on an allowed object in the window, else -10."""
        ids = {o.id for o in world} if allowed is None else set(allowed)
        t0, t1 = window
        return {
            e: (
                50.0
                if any(
                    s[0] == e and s[1] in ids and s[2] >= t0 - 1e-6 and s[3] <= t1 + 1e-6
                    for s in self.events
                )
                else -10.0
            )
            for e in events
        }


def scripted_frames(world=None, events=(), t_end=10.0, fps=15.0):
    """Frames in which every object is detected where it is; during a scripted event
    its detection slides 10 cm along y (what an object the person acts on does, and
    what the filter's motion test looks for), lifted 10 cm off the table while it
    happens for a pick-up or put-down (the object goes into or out of the hand)."""
    from tgg_cli.recording.types import Detection

    out = []
    for i in range(int(t_end * fps) + 1):
        t = i / fps
        dets = []
        for o in world or []:
            dy = dz = 0.0
            for name, oid, t0, t1 in events:
                if oid == o.id and t >= t0:
                    dy += 0.1 * min(1.0, (t - t0) / max(t1 - t0, 1e-6))
                if oid == o.id and name in ("PickUp", "PutDown") and t0 < t < t1:
                    dz = 0.1
            x, y, z = o.position
            dets.append(
                Detection(
                    (0, 0, 1, 1),
                    {o.cls: 1.0},
                    {o.colour: 1.0},
                    {o.size: 1.0},
                    (x, y + dy, z + dz),
                    o.extent,
                    1.0,
                )
            )
        out.append(FrameDetections(t, dets))
    return out
