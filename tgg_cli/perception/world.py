"""A world model (object symbols with their initial poses, paper §2) from detections, for
a recording that carries none: a real camera's recording made by ``tgg ingest``."""

from __future__ import annotations

from collections.abc import Sequence

from tgg_cli.recording.types import FrameDetections, WorldObject


def world_model_from_detections(
    frames: Sequence[FrameDetections], min_score: float = 0.5
) -> list[WorldObject]:
    """One symbol per object detected in the first frame that has any (``o1``, ``o2``, ...
    from left to right in the image): its most probable class, colour and size, its
    3-D centre and extent (world frame), on the table — or on the object whose top it
    stands on (its base within 3 cm of that object's top, its centre over it).  Hands
    and detections under ``min_score`` are left out.  Two objects side by side whose
    boxes overlap (a detection's box is only an estimate of the hidden back) are shrunk
    until they touch (:func:`_separate`): symbols are solid.
    """
    first = next(
        (
            f
            for f in sorted(frames, key=lambda f: f.t)
            if any(_is_object(d, min_score) for d in f.detections)
        ),
        None,
    )
    if first is None:
        return []
    dets = sorted(
        (d for d in first.detections if _is_object(d, min_score)),
        key=lambda d: (d.box[0] + d.box[2]) / 2,
    )
    out: list[WorldObject] = []
    for k, d in enumerate(dets):
        out.append(
            WorldObject(
                id=f"o{k + 1}",
                cls=max(d.cls, key=d.cls.get),
                colour=max(d.colour, key=d.colour.get),
                size=max(d.size, key=d.size.get),
                position=tuple(float(v) for v in d.centre),
                extent=tuple(float(v) for v in d.extent),
            )
        )
    _separate(out)
    for o in out:
        base = o.position[2] - o.extent[2] / 2
        for other in out:
            if other is o:
                continue
            top = other.position[2] + other.extent[2] / 2
            inside = all(
                abs(o.position[i] - other.position[i]) < other.extent[i] / 2 for i in (0, 1)
            )
            if inside and abs(base - top) < 0.03 and other.position[2] < o.position[2]:
                o.on = other.id
    return out


def _is_object(d, min_score: float) -> bool:
    return d.score >= min_score and max(d.cls, key=d.cls.get) != "hand"


def _separate(objects: list[WorldObject]) -> None:
    """Shrink, in place, the boxes of objects side by side (their height ranges overlap)
    that interpenetrate: along the axis (world x or y) of the smaller overlap, each gives
    up half of it on the side facing the other."""
    for i, a in enumerate(objects):
        for b in objects[i + 1 :]:
            pa, pb = list(a.position), list(b.position)
            ea, eb = list(a.extent), list(b.extent)
            over = [
                min(pa[k] + ea[k] / 2, pb[k] + eb[k] / 2)
                - max(pa[k] - ea[k] / 2, pb[k] - eb[k] / 2)
                for k in range(3)
            ]
            if min(over) <= 0:
                continue
            k = 0 if over[0] < over[1] else 1
            half = over[k] / 2 + 1e-3
            sign = 1.0 if pa[k] < pb[k] else -1.0  # a's side facing b
            for p, e, s in ((pa, ea, sign), (pb, eb, -sign)):
                cut = min(half, e[k] * 0.45)
                e[k] -= cut
                p[k] -= s * cut / 2
            a.position, a.extent = tuple(pa), tuple(ea)
            b.position, b.extent = tuple(pb), tuple(eb)
