"""Captioned seed clips of a built corpus, as tracker training / evaluation examples.

Each seed clip (``tgg corpus build``) is a 3-second recording of one action with a
true caption ("the person picked up the red cup").  An example holds the clip's
detections, the perceptual form of its caption (from the parser) and the world
model.  Detections come, in order of preference, from the recording's
``/perception/detections`` cache (``tgg detect``), from the shipped detector, or
— when no detector is trained — from the clip's labels with detector-like noise
(:func:`detections_from_labels`); ``source`` says which.

Clips are split into train and held-out test by a hash of their id (one in five
is test), the same rule as the detector's (tgg_cli.perception.corpus_frames).
"""

from __future__ import annotations

import zlib
from pathlib import Path
from typing import Any

import numpy as np

from tgg_cli.errors import InputError, ModelError, TggError
from tgg_cli.language.forms import Predicate
from tgg_cli.recording.types import COLOURS, FrameDetections, WorldObject
from tgg_cli.tracker.synthetic import HAND_EXTENT, _detect

TEST_EVERY = 5
ACTION_EVENT = {
    "pick-up": "PickUp",
    "put-down": "PutDown",
    "slide": "Slide",
    "move-toward": "MoveToward",
    "move-away-from": "MoveAwayFrom",
}
SOURCES = frozenset({"auto", "cache", "detector", "labels"})


def split_of(clip_id: str) -> str:
    return "test" if zlib.crc32(clip_id.encode()) % TEST_EVERY == 0 else "train"


def detections_from_labels(
    labels: Any,
    world: list[WorldObject],
    *,
    seed: int = 0,
    noise: float = 0.01,
    miss_rate: float = 0.05,
    min_visible: float = 0.3,
) -> list[FrameDetections]:
    """Detector-like detections from a clip's ground truth (for when no detector
    is trained): every object at least ``min_visible`` visible, and the hand when
    seen, with 3-D noise, class/colour/size probabilities that favour the truth,
    random misses, shuffled order."""
    rng = np.random.default_rng(seed)
    by_id = {o.id: o for o in world}
    frames = []
    for k, t in enumerate(labels.t):
        dets = []
        for oid in labels.object_ids:
            o = by_id.get(oid)
            if o is None:
                continue
            vis = labels.visible_fraction.get(oid)
            if vis is not None and vis[k] < min_visible or rng.random() < miss_rate:
                continue
            colour = o.colour if o.colour in COLOURS else None
            dets.append(
                _detect(
                    o.cls,
                    colour,
                    o.size,
                    np.asarray(labels.positions[oid][k], float),
                    tuple(labels.extents[oid]),
                    rng,
                    noise,
                    (0.55, 0.9),
                )
            )
        h = labels.hand[k]
        if np.all(np.isfinite(h)) and rng.random() > miss_rate:
            dets.append(
                _detect(
                    "hand", None, None, np.asarray(h, float), HAND_EXTENT, rng, noise, (0.55, 0.9)
                )
            )
        order = rng.permutation(len(dets))
        frames.append(FrameDetections(float(t), [dets[i] for i in order]))
    return frames


def caption_predicates(caption: str, clip: dict[str, Any]) -> list[Predicate]:
    """The declarative form of a caption (the parser), or, if it cannot be parsed,
    the form built from the clip's index entry (action, class, colour, size)."""
    try:
        from tgg_cli.language import parse

        for clause in parse(caption).clauses:
            if any(p.name in ACTION_EVENT.values() for p in clause.predicates):
                return list(clause.predicates)
    except TggError:
        pass
    event = ACTION_EVENT[clip["action"]]
    form = [Predicate("Human", ("x",)), Predicate(event, ("x", "y"), "past")]
    cls = {"fruit": "Fruit", "cup": "Cup", "box": "Box", "can": "Can"}.get(clip.get("class"))
    form.append(Predicate(cls or "Object", ("y",)))
    for key in ("colour", "size"):
        if clip.get(key):
            form.append(Predicate(str(clip[key]).capitalize(), ("y",)))
    return form


def corpus_examples(
    corpus_dir: Path, *, seed: int = 0, split: str = "train", source: str = "auto"
) -> tuple[list, str]:
    """Training examples from a corpus's seed clips; returns (examples, source used)."""
    from tgg_cli.corpus.build import load_index, load_labels
    from tgg_cli.recording import Recording
    from tgg_cli.tracker.training import Example

    if source not in SOURCES:
        raise InputError(f"source must be one of {sorted(SOURCES)}, got {source!r}")
    if not Path(corpus_dir).is_dir():
        raise InputError(f"{corpus_dir}: no such corpus folder (build one with `tgg corpus build`)")
    if (Path(corpus_dir) / "index.json").exists():
        clips = load_index(corpus_dir).get("clips", [])
        if isinstance(clips, dict):
            clips = list(clips.values())
    else:
        clips = _scan_clips(Path(corpus_dir))
    detector = None
    out, used = [], set()
    for i, clip in enumerate(sorted(clips, key=lambda c: c["id"])):
        if split != "all" and split_of(clip["id"]) != split:
            continue
        if clip.get("action") not in ACTION_EVENT or not clip.get("object"):
            continue
        rec = Recording(Path(corpus_dir) / clip["recording"])
        world = rec.world_model()
        frames = rec.detections() if source in ("auto", "cache") else None
        how = "cache"
        if frames is None and source in ("auto", "detector"):
            try:
                from tgg_cli.perception import Detector, detect_recording

                detector = detector or Detector.load()
                frames, how = detect_recording(rec, detector, use_cache=False), "detector"
            except ModelError:
                if source == "detector":
                    raise
                frames = None
        if frames is None:
            labels = load_labels(corpus_dir, clip["id"])
            frames = detections_from_labels(labels, world, seed=seed * 1000 + i)
            how = "labels"
        used.add(how)
        form = caption_predicates(clip.get("caption", ""), clip)
        out.append(
            Example(frames, form, world, clip["id"], clip["object"], ACTION_EVENT[clip["action"]])
        )
    if not out:
        raise InputError(f"{corpus_dir}: no captioned seed clips in the {split!r} split")
    return out, "+".join(sorted(used))


def _scan_clips(root: Path) -> list[dict[str, Any]]:
    """Clip entries of a corpus folder without index.json (a build in progress):
    the caption is the clip's utterance, the action its parsed event, the object
    the one the hand held longest (labels), else the one that moved most."""
    from tgg_cli.corpus.build import load_labels
    from tgg_cli.language import parse
    from tgg_cli.recording import Recording

    event_action = {v: k for k, v in ACTION_EVENT.items()}
    out = []
    for path in sorted((root / "clips").glob("*.mcap")):
        cid = path.stem
        if not (root / "labels" / f"{cid}.npz").exists():
            continue
        try:
            utts = Recording(path).utterances()
            caption = utts[0].text if utts else ""
            labels = load_labels(root, cid)
            clauses = parse(caption).clauses if caption else []
        except TggError:
            continue
        events = [p.name for c in clauses for p in c.predicates if p.name in event_action]
        if not events:
            continue
        held = [h for h in labels.held if h]
        if held:
            target = max(set(held), key=held.count)
        else:
            target = max(
                labels.object_ids, key=lambda o: float(np.ptp(labels.positions[o], axis=0).max())
            )
        out.append(
            {
                "id": cid,
                "caption": caption,
                "action": event_action[events[0]],
                "object": target,
                "recording": f"clips/{path.name}",
            }
        )
    return out
