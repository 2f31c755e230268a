"""Simulate and render one episode (or seed clip) into a recording plus its labels.

Timeline: ``spec.LEAD_IN_S`` of still scene, then one 3 s clip per action, then
(episodes) ``spec.TAIL_S`` before the command.  Every recording carries the
calibration, the ``world -> camera`` transform, the initial world model
(after physics has settled the objects), the utterances and, for episodes, the
annotation derived from the simulator's ground truth (truth.py).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
from scipy import ndimage

from tgg_cli import scene
from tgg_cli.corpus import truth
from tgg_cli.corpus.agent import CLIP_SECONDS, HandScript, script_action
from tgg_cli.corpus.catalogue import CATALOGUE
from tgg_cli.corpus.labels import (
    SEG_ARM,
    SEG_BIN,
    SEG_HAND,
    SEG_OBJECT0,
    SEG_TABLE,
    Labels,
)
from tgg_cli.corpus.render import RGBDCamera, SensorNoise
from tgg_cli.corpus.sim import TabletopSim
from tgg_cli.corpus.spec import HELD_LIFT, LEAD_IN_S, EpisodeSpec
from tgg_cli.corpus.world import PlacedObject
from tgg_cli.errors import InputError
from tgg_cli.recording.types import Annotation, WorldObject

SEG_EVERY = 3  # store a segmentation map every this many frames
HAND_MIN_PIXELS = 15  # fewer skin pixels than this: the hand counts as not visible
MIN_GAP = 0.02  # free space kept between objects' footprints [m]


def placed_objects(spec: EpisodeSpec) -> list[PlacedObject]:
    """Initial bbox centres from a spec (stacked objects on their support's top)."""
    pos: dict[str, tuple[float, float, float]] = {}
    by_id = {o.id: o for o in spec.objects}

    def place(oid: str, depth: int = 0) -> tuple[float, float, float]:
        if oid in pos:
            return pos[oid]
        if depth > len(by_id):
            raise InputError(f"episode {spec.id!r}: objects stand on each other in a cycle")
        o = by_id[oid]
        k = CATALOGUE[o.kind]
        if o.held:
            x, y = o.at if o.at is not None else (0.75, 0.0)
            p = (x, y, scene.TABLE_TOP_Z + HELD_LIFT + k.half_height)
        elif o.on == "table":
            x, y = o.at  # type: ignore[misc]
            p = (x, y, scene.TABLE_TOP_Z + k.half_height + 0.001)
        else:
            s = place(o.on, depth + 1)
            sk = CATALOGUE[by_id[o.on].kind]
            x, y = o.at if o.at is not None else (s[0], s[1])
            p = (x, y, s[2] + sk.half_height + k.half_height + 0.002)
        pos[oid] = p
        return p

    return [PlacedObject(o.id, CATALOGUE[o.kind], place(o.id), o.yaw) for o in spec.objects]


def free_spot(
    sim: TabletopSim,
    obj: str,
    want: np.ndarray,
    rng: np.random.Generator,
    exclude: tuple[str, ...] = (),
    axis: int | None = None,
) -> np.ndarray:
    """An (x, y) near ``want`` inside the workspace where ``obj`` touches nothing.

    ``axis`` (0 = x, 1 = y): search mostly along that axis, so that the motion keeps
    its direction (a slide stays lateral, a move toward stays along x).
    """
    r = sim.kinds[obj].footprint_radius
    others = [
        (sim.position(o)[:2], sim.kinds[o].footprint_radius)
        for o in sim.ids
        if o != obj and o not in exclude and sim.support(o) is not None
    ]
    lo = np.array([scene.WORKSPACE_X[0], scene.WORKSPACE_Y[0]]) + r * 0.6
    hi = np.array([scene.WORKSPACE_X[1], scene.WORKSPACE_Y[1]]) - r * 0.6
    best, best_d = np.clip(want, lo, hi), -np.inf
    for k in range(60):
        jitter = rng.normal(0.0, 0.03 + 0.01 * k, 2) if k else np.zeros(2)
        if axis is not None:
            jitter[1 - axis] *= 0.25
        c = np.clip(want + jitter, lo, hi)
        d = min((np.linalg.norm(c - q) - r - rq for q, rq in others), default=1.0)
        if d >= MIN_GAP:
            return c
        if d > best_d:
            best, best_d = c, d
    return best


def destination(
    sim: TabletopSim, spec: EpisodeSpec, i: int, rng: np.random.Generator
) -> np.ndarray | None:
    """The bbox centre (3,) the action's object should end at (None for pick-up)."""
    a = spec.actions[i]
    if a.action == "pick-up":
        return None
    k = sim.kinds[a.object]
    p = sim.position(a.object)
    if a.onto is not None:
        s = sim.position(a.onto)
        top = s[2] + sim.world_extent(a.onto)[2] / 2
        xy = np.asarray(a.to, float) if a.to is not None else s[:2]
        return np.array([xy[0], xy[1], top + k.half_height + 0.003])
    if a.to is not None:
        xy = np.asarray(a.to, float)
    elif a.action == "put-down":
        xy = free_spot(sim, a.object, p[:2], rng)
    else:
        xy = motion_goal(sim, a.action, a.object, rng)
    z = (
        p[2]
        if (a.action == "slide" and sim.support(a.object) == "table")
        else scene.TABLE_TOP_Z + k.half_height + 0.003
    )
    return np.array([xy[0], xy[1], z])


def motion_goal(sim: TabletopSim, action: str, obj: str, rng: np.random.Generator) -> np.ndarray:
    """(x, y) goal of a slide (along y) or a move toward/away from the robot (along x).

    Tries 20, 16, 12, 9 cm in the action's direction (a slide also the other way)
    with a little sideways jitter, keeping clear of the other objects; falls back
    to 12 cm straight on.
    """
    p = sim.position(obj)[:2]
    r = sim.kinds[obj].footprint_radius
    others = [
        (sim.position(o)[:2], sim.kinds[o].footprint_radius)
        for o in sim.ids
        if o != obj and sim.support(o) is not None and sim.support(o) != obj
    ]
    lo = np.array([scene.WORKSPACE_X[0], scene.WORKSPACE_Y[0]]) + r * 0.5
    hi = np.array([scene.WORKSPACE_X[1], scene.WORKSPACE_Y[1]]) - r * 0.5
    if action == "slide":
        first = -np.sign(p[1]) if abs(p[1]) > 0.12 else float(rng.choice((-1.0, 1.0)))
        dirs = [np.array([0.0, first]), np.array([0.0, -first])]
    elif action == "move-toward":
        dirs = [np.array([-1.0, 0.0])]
    else:
        dirs = [np.array([1.0, 0.0])]
    perp = np.array([[0.0, 1.0], [1.0, 0.0]])
    steps = (0.2, 0.16, 0.12, 0.09)
    if sim.support(obj) not in ("table", None):  # stepping off another object's top
        steps = (0.3, 0.26, 0.22) + steps
    for step in steps:
        for d in dirs:
            for _ in range(4):
                c = p + d * step * rng.uniform(0.9, 1.0) + perp @ d * rng.normal(0.0, 0.015)
                if np.any(c < lo) or np.any(c > hi):
                    continue
                if all(np.linalg.norm(c - q) - r - rq >= MIN_GAP for q, rq in others):
                    return c
    return np.clip(p + dirs[0] * 0.12, lo, hi)


def _seg_lut(sim: TabletopSim) -> np.ndarray:
    """geom id -> segmentation id (uint8)."""
    import mujoco

    m = sim.model
    lut = np.zeros(m.ngeom + 1, np.uint8)  # index -1 (background) maps to 0 via the last slot
    obj_index = {oid: SEG_OBJECT0 + i for i, oid in enumerate(sim.ids)}
    for g in range(m.ngeom):
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
        head = name.split("/")[0]
        if head in obj_index:
            lut[g] = obj_index[head]
        elif head == "hand":
            lut[g] = SEG_HAND
        elif head in ("forearm", "upperarm"):
            lut[g] = SEG_ARM
        elif head == "table":
            lut[g] = SEG_TABLE
        elif head == "bin":
            lut[g] = SEG_BIN
    return lut


class _Projector:
    """World points -> pixel coordinates with the recording's intrinsics and pose."""

    def __init__(self, intr, world_from_camera: np.ndarray):
        self.K = intr.K
        self.cam_from_world = np.linalg.inv(world_from_camera)

    def box(self, centre: np.ndarray, extent: np.ndarray) -> np.ndarray:
        """(4,) image box x0, y0, x1, y1 of an axis-aligned world box's 8 corners."""
        corners = centre + 0.5 * extent * np.array(
            [[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        )
        c = corners @ self.cam_from_world[:3, :3].T + self.cam_from_world[:3, 3]
        uv = (c @ self.K.T)[:, :2] / np.maximum(c[:, 2:3], 1e-6)
        return np.array([uv[:, 0].min(), uv[:, 1].min(), uv[:, 0].max(), uv[:, 1].max()])


def _arm_overlaps(seg: np.ndarray, proj: _Projector, sim: TabletopSim) -> bool:
    """Whether the arm's pixels overlap any object's projected box (then it may hide one)."""
    arm = (seg == SEG_HAND) | (seg == SEG_ARM)
    rows, cols = np.flatnonzero(arm.any(axis=1)), np.flatnonzero(arm.any(axis=0))
    ax0, ax1, ay0, ay1 = cols[0], cols[-1] + 1, rows[0], rows[-1] + 1
    for o in sim.ids:
        x0, y0, x1, y1 = proj.box(sim.position(o), sim.world_extent(o))
        if x0 < ax1 and ax0 < x1 and y0 < ay1 and ay0 < y1:
            return True
    return False


def _boxes(seg: np.ndarray, n_obj: int) -> np.ndarray:
    """(n_obj + 1, 4) boxes of the visible pixels of each object and the hand, NaN if unseen."""
    out = np.full((n_obj + 1, 4), np.nan, np.float32)
    sl = ndimage.find_objects(seg, max_label=SEG_OBJECT0 + n_obj)
    for i in range(n_obj + 1):
        label = SEG_HAND if i == n_obj else SEG_OBJECT0 + i
        s = sl[label - 1] if label - 1 < len(sl) else None
        if s is not None:
            out[i] = (s[1].start, s[0].start, s[1].stop, s[0].stop)
    return out


def record_episode(
    spec: EpisodeSpec,
    mcap_path: str | Path,
    labels_path: str | Path,
    *,
    width: int = scene.CAMERA_WIDTH,
    height: int = scene.CAMERA_HEIGHT,
    jpeg_quality: int = 85,
    noise: SensorNoise | None = None,
    max_frames: int | None = None,
    force: bool = True,
) -> dict[str, Any]:
    """Simulate, render and write one episode; returns its index record.

    The record holds the recording/labels paths (as given), the frame count, the
    events found in the simulator's state and, when the spec has a command, the
    annotation (action + sorted targets) derived from them.
    """
    from tgg_cli.recording import RecordingWriter

    rng = np.random.default_rng([int(spec.seed) & 0x7FFFFFFF, 7])
    noise = noise or SensorNoise()
    held0 = next((o.id for o in spec.objects if o.held), None)
    sim = TabletopSim(
        placed_objects(spec), light=spec.light, held=held0, width=width, height=height
    )
    ids = sim.ids
    n_obj = len(ids)
    lut = _seg_lut(sim)
    intr = scene.default_intrinsics(width, height)
    sensor = noise.sensor(height, width, rng)
    fps = scene.CAMERA_FPS
    n_lead = int(round(LEAD_IN_S * fps))
    n_clip = int(round(CLIP_SECONDS * fps))
    n_total = spec.n_frames(max_frames)

    utter = sorted(
        ((spec.sentence_time(s), s.text, "person") for s in spec.sentences), key=lambda u: u[0]
    )
    if spec.command is not None:
        utter.append((spec.command_time, spec.command.text, "person"))
    if spec.caption:
        # a seed clip's true caption: speaker "caption", so it is not mistaken for speech
        utter.append((n_total / fps - 1.0 / fps, spec.caption, "caption"))

    world0 = [
        WorldObject(
            o,
            sim.kinds[o].cls,
            sim.kinds[o].colour,
            sim.kinds[o].size,
            tuple(round(float(v), 5) for v in sim.position(o)),
            tuple(round(float(v), 5) for v in sim.world_extent(o)),
            sim.support(o),
            name=sim.kinds[o].noun,
        )
        for o in ids
    ]

    T = np.zeros(n_total)
    P = np.zeros((n_obj, n_total, 3))
    H = np.full((n_total, 3), np.nan)
    Htrue = np.zeros((n_total, 3))
    V = np.zeros((n_obj, n_total), np.float32)
    B = np.zeros((n_total, n_obj + 1, 4), np.float32)
    held: list[str | None] = []
    support: dict[str, list[str | None]] = {o: [] for o in ids}
    seg_frames, segs = [], []
    clip_frames: list[tuple[int, int]] = []
    script: HandScript | None = None
    proj = _Projector(intr, scene.camera_pose())
    with (
        RecordingWriter(
            mcap_path, force=force, jpeg_quality=jpeg_quality, zstd_level=3, zstd_hash_log=None
        ) as w,
        RGBDCamera(sim.model, width, height) as cam,
    ):
        w.write_calibration(0.0, intr)
        w.write_transform(0.0, scene.camera_pose())
        w.write_world_model(0.0, world0)
        ui = 0
        for f in range(n_total):
            clip = (f - n_lead) // n_clip if f >= n_lead else -1
            if clip >= len(spec.actions):
                clip = -1
            t_clip = 0.0
            if clip >= 0:
                t_clip = (f - n_lead - clip * n_clip + 1) / fps
                if (f - n_lead) % n_clip == 0:
                    a = spec.actions[clip]
                    dest = destination(sim, spec, clip, rng)
                    p = sim.position(a.object)
                    script = script_action(
                        a.action,
                        obj_id=a.object,
                        obj_pos=p,
                        obj_half_height=sim.world_extent(a.object)[2] / 2,
                        dest=dest,
                        rng=rng,
                        hand_start=sim.hand_pos.copy() if sim.attached else None,
                    )
                    clip_frames.append((f, min(f + n_clip - 1, n_total - 1)))
            sim.step_frame(script if clip >= 0 else None, t_clip)
            t = f / fps
            colour, depth = cam.render(sim.data)
            seg = lut[cam.segment(sim.data)]
            counts = np.bincount(seg.ravel(), minlength=SEG_OBJECT0 + n_obj)
            if counts[SEG_HAND] + counts[SEG_ARM] > 0 and _arm_overlaps(seg, proj, sim):
                bare = np.bincount(
                    lut[cam.segment(sim.data, arm=False)].ravel(), minlength=SEG_OBJECT0 + n_obj
                )
            else:  # the arm covers no object: nothing is hidden by it
                bare = counts
            with np.errstate(divide="ignore", invalid="ignore"):
                V[:, f] = np.where(
                    bare[SEG_OBJECT0 : SEG_OBJECT0 + n_obj] > 0,
                    counts[SEG_OBJECT0 : SEG_OBJECT0 + n_obj]
                    / np.maximum(bare[SEG_OBJECT0 : SEG_OBJECT0 + n_obj], 1),
                    0.0,
                )
            B[f] = _boxes(seg, n_obj)
            if counts[SEG_HAND] < HAND_MIN_PIXELS:
                B[f, n_obj] = np.nan
            else:
                H[f] = sim.hand_pos
            if f % SEG_EVERY == 0:
                seg_frames.append(f)
                segs.append(seg)
            T[f] = t
            P[:, f] = sim.positions()
            Htrue[f] = sim.hand_pos
            held.append(sim.attached)
            for o in ids:
                support[o].append(sim.support(o))
            while ui < len(utter) and utter[ui][0] <= t + 1e-9:
                w.write_utterance(*utter[ui])
                ui += 1
            w.write_frame(t, sensor.colour(colour), sensor.depth_mm(depth))
        for u in utter[ui:]:
            w.write_utterance(*u)

        positions = {o: P[k] for k, o in enumerate(ids)}
        events = truth.detect_events(T, positions, held, clip_frames)
        record: dict[str, Any] = {
            "id": spec.id,
            "kind": spec.kind,
            "n_frames": n_total,
            "duration": round(n_total / fps, 4),
            "events": [{"clip": e.clip, "action": e.action, "object": e.object} for e in events],
            "objects": [o.to_json() for o in world0],
        }
        if spec.command is not None:
            ann, info = annotate(spec, T, support, events)
            w.write_annotation(ann.t, ann)
            record["annotation"] = ann.to_json()
            record.update(info)
    seg_ids = {
        0: {"object": None, "class": "background"},
        SEG_TABLE: {"object": None, "class": "table"},
        SEG_BIN: {"object": None, "class": "bin"},
        SEG_HAND: {"object": None, "class": "hand"},
        SEG_ARM: {"object": None, "class": "arm"},
    }
    for k, o in enumerate(ids):
        kd = sim.kinds[o]
        seg_ids[SEG_OBJECT0 + k] = {
            "object": o,
            "class": kd.cls,
            "colour": kd.colour,
            "size": kd.size,
            "kind": kd.name,
        }
    Labels(
        t=T,
        object_ids=ids,
        positions=positions,
        extents={o: np.asarray(world0[k].extent) for k, o in enumerate(ids)},
        hand=H,
        hand_true=Htrue,
        visible_fraction={o: V[k] for k, o in enumerate(ids)},
        boxes={**{o: B[:, k] for k, o in enumerate(ids)}, "hand": B[:, n_obj]},
        seg_frames=np.array(seg_frames, np.int32),
        seg=np.array(segs, np.uint8).reshape(-1, height, width),
        seg_ids=seg_ids,
        held=held,
        support=support,
        clip_frames=clip_frames,
    ).save(labels_path)
    return record


def annotate(
    spec: EpisodeSpec,
    t: np.ndarray,
    support: dict[str, list[str | None]],
    events: list[truth.Event],
) -> tuple[Annotation, dict[str, Any]]:
    """The command's expected action and targets, from the simulator's ground truth."""
    assert spec.command is not None
    kinds = {o.id: CATALOGUE[o.kind] for o in spec.objects}
    gt = truth.GroundTruth(kinds, t, support, events)
    last_plural = False
    for s in sorted(spec.sentences, key=spec.sentence_time):
        if s.refer is None:
            continue
        if s.fact:
            gt.state(s.fact, s.refer, spec.sentence_time(s), negated=bool(s.negated))
        else:  # narration: only introduces a referent for a later pronoun
            gt.last = gt.resolve(s.refer, spec.sentence_time(s))
        last_plural = bool("and" in s.refer or s.refer.get("plural"))
    ref = spec.command.refer
    targets = sorted(gt.command(ref, spec.command_time))
    plural = bool(
        "and" in ref
        or ref.get("plural")
        or (ref.get("it") and last_plural)
        or (ref.get("fact") and _fact_plural(spec, ref))
    )
    ok = bool(targets) and (plural or len(targets) == 1)
    construction = list(spec.command.construction)
    ann = Annotation(
        t=round(spec.command_time, 6),
        utterance=spec.command.text,
        action=spec.command.action,
        targets=targets,
        episode=spec.id,
        kind=spec.kind,
        construction=construction,
    )
    info: dict[str, Any] = {"well_posed": ok}
    if spec.expected is not None:
        want = sorted(spec.expected["targets"])
        # "targets: []" is the author's "ill-posed": it agrees with any command the
        # simulation finds ill-posed (no referent, or several for a singular one)
        info["agrees_with_spec"] = spec.expected["action"] == ann.action and (
            want == targets or (not want and not ok)
        )
    if not math.isfinite(ann.t):
        raise InputError(f"episode {spec.id!r}: bad command time")
    return ann, info


def _fact_plural(spec: EpisodeSpec, refer: dict) -> bool:
    fact = refer.get("fact")
    return any(
        s.fact == fact
        and s.refer is not None
        and not s.negated
        and ("and" in s.refer or s.refer.get("plural"))
        for s in spec.sentences
    )
