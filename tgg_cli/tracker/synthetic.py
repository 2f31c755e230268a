"""Synthetic detection sequences for tests and benchmarks.

A tabletop with a few objects at rest and a hand that performs scripted actions
(approach, pick up, put down, slide, move toward / away from the robot), one
3-second clip after another with continuous scene state.  Detections are noisy
(3-D centre noise, class/colour/size probabilities that favour the truth),
sometimes missed (more often while the hand covers an object), with occasional
false positives, and shuffled within each frame, so a tracker learns nothing
from the detection order.  World frame as in :mod:`tgg_cli.scene`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tgg_cli.recording.types import (
    COLOURS,
    DETECTOR_CLASSES,
    SIZES,
    Detection,
    FrameDetections,
    WorldObject,
)
from tgg_cli.scene import CAMERA_FPS, TABLE_TOP_Z, WORKSPACE_X, WORKSPACE_Y

SYNTH_ACTIONS = ("PickUp", "PutDown", "Slide", "MoveToward", "MoveAwayFrom", "Approach")
EXTENTS = {
    ("fruit", "small"): (0.06, 0.06, 0.06),
    ("fruit", "large"): (0.09, 0.09, 0.09),
    ("cup", "small"): (0.07, 0.07, 0.08),
    ("cup", "large"): (0.09, 0.09, 0.12),
    ("box", "small"): (0.08, 0.12, 0.05),
    ("box", "large"): (0.10, 0.18, 0.08),
    ("can", "small"): (0.06, 0.06, 0.09),
    ("can", "large"): (0.08, 0.08, 0.12),
}
HAND_EXTENT = (0.09, 0.08, 0.05)
HAND_HOME = np.array([1.30, 0.0, TABLE_TOP_Z + 0.30])
LIFT = 0.15


@dataclass
class SyntheticClip:
    """frames : detections per frame; world : object symbols with initial poses;
    script : (action, target id, t_start, t_end) per clip; positions : true
    object centres, id -> array (T, 3); hand : true hand centre, shape (T, 3)."""

    frames: list[FrameDetections]
    world: list[WorldObject]
    script: list[tuple[str, str, float, float]]
    positions: dict[str, np.ndarray] = field(default_factory=dict)
    hand: np.ndarray | None = None


def _ease(u: np.ndarray) -> np.ndarray:
    u = np.clip(u, 0.0, 1.0)
    return 0.5 - 0.5 * np.cos(np.pi * u)


def random_world(rng: np.random.Generator, n_objects: int = 5) -> list[WorldObject]:
    """Objects at rest on the table, at least 12 cm apart, all attributes known."""
    objs: list[WorldObject] = []
    classes = ("fruit", "cup", "box", "can")
    tries = 0
    while len(objs) < n_objects and tries < 2000:
        tries += 1
        cls = str(rng.choice(classes))
        colour = str(rng.choice(COLOURS))
        size = str(rng.choice(SIZES))
        ext = EXTENTS[(cls, size)]
        x = rng.uniform(WORKSPACE_X[0], WORKSPACE_X[1] - 0.05)
        y = rng.uniform(WORKSPACE_Y[0] + 0.05, WORKSPACE_Y[1] - 0.05)
        if any(np.hypot(x - o.position[0], y - o.position[1]) < 0.14 for o in objs):
            continue
        objs.append(
            WorldObject(
                f"o{len(objs)}",
                cls,
                colour,
                size,
                (float(x), float(y), TABLE_TOP_Z + ext[2] / 2),
                ext,
                "table",
            )
        )
    return objs


def _segment(
    action: str,
    p0: np.ndarray,
    ext: tuple[float, float, float],
    hand0: np.ndarray,
    t: np.ndarray,
    rng: np.random.Generator,
    others: list[np.ndarray] | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Object and hand trajectories of one clip; t in [0, 1] (fraction of the clip).
    A slide goes to the side (+-y) whose end point is farther from ``others``."""
    grasp = np.array([0.0, 0.0, ext[2] / 2 + 0.03])
    obj = np.repeat(p0[None], t.size, axis=0)
    rest = p0.copy()
    if action == "PutDown":
        rest[2] = TABLE_TOP_Z + ext[2] / 2
    away = np.array([HAND_HOME[0], p0[1] + rng.uniform(-0.1, 0.1), HAND_HOME[2]])

    def approach(u0: float, u1: float) -> np.ndarray:
        u = _ease((t - u0) / (u1 - u0))[:, None]
        return hand0[None] * (1 - u) + (p0 + grasp)[None] * u

    def retreat(u0: float, u1: float, frm: np.ndarray) -> np.ndarray:
        u = _ease((t - u0) / (u1 - u0))[:, None]
        return frm[None] * (1 - u) + away[None] * u

    if action == "PickUp":
        u = _ease((t - 0.35) / 0.3)[:, None]
        obj = p0[None] + u * np.array([0.0, 0.0, LIFT])[None]
        hand = np.where(t[:, None] < 0.35, approach(0.0, 0.33), obj + grasp)
    elif action == "PutDown":
        u = _ease((t - 0.2) / 0.35)[:, None]
        obj = p0[None] * (1 - u) + rest[None] * u
        hand = np.where(t[:, None] < 0.6, obj + grasp, retreat(0.6, 1.0, rest + grasp))
    elif action in ("Slide", "MoveToward", "MoveAwayFrom"):
        if action == "Slide":

            def clearance(dy: float) -> float:
                end = p0[:2] + np.array([0.0, dy])
                edge = WORKSPACE_Y[1] + 0.05 - abs(end[1])
                return min([edge] + [float(np.linalg.norm(end - q[:2])) for q in others or []])

            dy = max((0.16, -0.16), key=clearance)
            move, lift = np.array([0.0, dy, 0.0]), 0.0
        else:
            dx = -0.2 if action == "MoveToward" else 0.2
            move, lift = np.array([dx, 0.0, 0.0]), 0.04
        u = _ease((t - 0.35) / 0.35)[:, None]
        up = lift * np.sin(np.pi * np.clip((t - 0.35) / 0.35, 0, 1))[:, None]
        obj = p0[None] + u * move[None] + up * np.array([0.0, 0.0, 1.0])[None]
        end = p0 + move
        hand = np.where(
            t[:, None] < 0.35,
            approach(0.0, 0.33),
            np.where(t[:, None] < 0.72, obj + grasp, retreat(0.72, 1.0, end + grasp)),
        )
    elif action == "Approach":
        hand = np.where(t[:, None] < 0.6, approach(0.0, 0.55), (p0 + grasp + 0.02)[None])
    else:
        raise ValueError(f"unknown synthetic action {action!r}")
    return obj, hand


def _detect(
    cls: str,
    colour: str | None,
    size: str | None,
    centre: np.ndarray,
    ext: tuple[float, float, float],
    rng: np.random.Generator,
    noise: float,
    confidence: tuple[float, float],
) -> Detection:
    def probs(names: tuple[str, ...], true: str | None) -> dict[str, float]:
        if true is None:
            p = rng.dirichlet(np.ones(len(names)))
        else:
            p = rng.dirichlet(np.ones(len(names)) * 0.7) * (1 - rng.uniform(*confidence))
            p[names.index(true)] += 1.0 - p.sum()
        return {n: float(v) for n, v in zip(names, p, strict=True)}

    c = centre + rng.normal(0, noise, 3)
    e = np.asarray(ext) * rng.uniform(0.9, 1.1, 3)
    # a rough image box, for completeness (the tracker reads the 3-D centre)
    u = 160 - 300 * (c[1] / max(c[0], 0.3))
    v = 120 + 300 * (0.3 - c[2]) / max(c[0], 0.3) - 100
    half = 300 * e[1] / max(c[0], 0.3) / 2
    return Detection(
        (float(u - half), float(v - half), float(u + half), float(v + half)),
        probs(DETECTOR_CLASSES, cls),
        probs(COLOURS, colour),
        probs(SIZES, size),
        tuple(float(x) for x in c),
        tuple(float(x) for x in e),  # type: ignore[arg-type]
        float(rng.uniform(0.6, 1.0)),
    )


def generate_clip(action: str, *, seed: int = 0, n_objects: int = 5, **kw) -> SyntheticClip:
    """One 3-second clip of ``action`` on a random target (see :func:`generate_episode`)."""
    return generate_episode([action], seed=seed, n_objects=n_objects, **kw)


def generate_episode(
    actions: list[str],
    *,
    seed: int = 0,
    n_objects: int = 5,
    targets: list[int] | None = None,
    clip_seconds: float = 3.0,
    fps: float = CAMERA_FPS,
    noise: float = 0.008,
    miss_rate: float = 0.05,
    occluded_miss_rate: float = 0.3,
    false_rate: float = 0.05,
    confidence: tuple[float, float] = (0.55, 0.9),
    world: list[WorldObject] | None = None,
) -> SyntheticClip:
    """Clips of ``actions`` one after another, the scene state carried over.

    A PutDown clip starts with its target held above its place (the world model's
    initial pose is then in the air).  Returns frames, world, and the script.
    """
    rng = np.random.default_rng(seed)
    world = list(world) if world is not None else random_world(rng, n_objects)
    if not world:
        raise ValueError("a synthetic episode needs at least one object")
    pos = {o.id: np.array(o.position, float) for o in world}
    ext = {o.id: o.extent for o in world}
    n_per = max(2, int(round(clip_seconds * fps)))
    tracks = {o.id: [] for o in world}
    hand_track: list[np.ndarray] = []
    script = []
    hand = HAND_HOME.copy()
    for i, action in enumerate(actions):
        j = targets[i] if targets is not None else int(rng.integers(len(world)))
        oid = world[j].id
        if action == "PutDown":
            pos[oid] = pos[oid] + np.array([0.0, 0.0, LIFT])
            if i == 0:  # starts held: the initial pose
                o = world[j]
                world[j] = WorldObject(
                    o.id, o.cls, o.colour, o.size, tuple(float(x) for x in pos[oid]), o.extent, None
                )  # type: ignore[arg-type]
        u = np.arange(n_per) / (n_per - 1)
        others = [p for k, p in pos.items() if k != oid]
        obj, hand_seg = _segment(action, pos[oid], ext[oid], hand, u, rng, others)
        t0 = i * clip_seconds
        script.append((action, oid, t0, t0 + clip_seconds))
        for k in range(n_per):
            for o in world:
                tracks[o.id].append(obj[k] if o.id == oid else pos[o.id].copy())
            hand_track.append(hand_seg[k])
        pos[oid] = obj[-1].copy()
        if action == "PickUp":  # put it back (off-screen cut)
            pos[oid][2] = TABLE_TOP_Z + ext[oid][2] / 2
        hand = hand_seg[-1]
    T = len(hand_track)
    positions = {k: np.array(v) for k, v in tracks.items()}
    hand_arr = np.array(hand_track)
    frames = []
    by_id = {o.id: o for o in world}
    for k in range(T):
        dets = []
        for oid, P in positions.items():
            o = by_id[oid]
            near = np.linalg.norm(P[k] - hand_arr[k]) < 0.09
            if rng.random() < (occluded_miss_rate if near else miss_rate):
                continue
            dets.append(_detect(o.cls, o.colour, o.size, P[k], o.extent, rng, noise, confidence))
        if rng.random() > miss_rate:
            dets.append(
                _detect("hand", None, None, hand_arr[k], HAND_EXTENT, rng, noise, confidence)
            )
        if rng.random() < false_rate:
            c = np.array([rng.uniform(*WORKSPACE_X), rng.uniform(*WORKSPACE_Y), TABLE_TOP_Z + 0.03])
            fp = _detect(
                str(rng.choice(("fruit", "cup", "box", "can"))),
                None,
                None,
                c,
                (0.06, 0.06, 0.06),
                rng,
                noise,
                (0.2, 0.5),
            )
            fp.score = float(rng.uniform(0.3, 0.6))
            dets.append(fp)
        order = rng.permutation(len(dets))
        frames.append(FrameDetections(k / fps, [dets[i] for i in order]))
    return SyntheticClip(frames, world, script, positions, hand_arr)


def caption_form(action: str, target: WorldObject):
    """The perceptual form of "the person <action> the <size> <colour> <class>"."""
    from tgg_cli.language.forms import Predicate

    cls_name = {"fruit": "Fruit", "cup": "Cup", "box": "Box", "can": "Can"}.get(
        target.cls, "Object"
    )
    form = [
        Predicate("Human", ("x",)),
        Predicate(action, ("x", "y"), "past"),
        Predicate(cls_name, ("y",)),
    ]
    if target.colour:
        form.append(Predicate(target.colour.capitalize(), ("y",)))
    if target.size:
        form.append(Predicate(target.size.capitalize(), ("y",)))
    return form


def constant_frames(
    n_frames: int, n_detections: int, *, seed: int = 0, fps: float = CAMERA_FPS
) -> tuple[list[FrameDetections], list[WorldObject]]:
    """A long sequence with exactly ``n_detections`` per frame (benchmarks): the
    scene of :func:`generate_episode` repeated clip after clip, padded with false
    positives where detections were missed."""
    rng = np.random.default_rng(seed)
    world = random_world(rng, n_detections - 1)
    per_clip = int(round(3.0 * fps))
    n_clips = -(-n_frames // per_clip)
    acts = [str(a) for a in rng.choice(SYNTH_ACTIONS[:5], size=n_clips)]
    ep = generate_episode(
        acts, seed=seed, world=world, miss_rate=0.0, occluded_miss_rate=0.0, false_rate=0.0
    )
    frames = ep.frames[:n_frames]
    for f in frames:
        while len(f.detections) < n_detections:
            c = np.array([rng.uniform(*WORKSPACE_X), rng.uniform(*WORKSPACE_Y), TABLE_TOP_Z + 0.03])
            f.detections.append(
                _detect("fruit", None, None, c, (0.06, 0.06, 0.06), rng, 0.01, (0.2, 0.5))
            )
        del f.detections[n_detections:]
    return frames, ep.world
