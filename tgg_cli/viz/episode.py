"""One Rerun recording of a grounded recording: what `--rrd` writes on `tgg ground`/`tgg eval`.

It replays the recording (camera, depth, the workspace's point cloud, every frame's
detections and the hand, the objects where they are followed to, the utterances)
and, for each grounding step, its parse and result, its grounding graph, the
sentence tracker's tracks (on the image and in 3-D) with the evidence interval, the
chosen target(s) and the Baxter plan (simulated when a result is given); the fact
beliefs K of every object at every utterance.  See docs/viz.md.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from tgg_cli.recording.types import FrameDetections

# evidence sources whose interval is a stretch of frames the tracker read
FRAME_SOURCES = frozenset({"event", "scene"})


def write_grounding_rrd(
    rec_path: str | Path,
    report: Any,
    out: str | Path,
    *,
    detections: list[FrameDetections] | None = None,
    sims: Mapping[int, Any] | None = None,
    initial_state: Any | None = None,
) -> Path:
    """Write ``out`` (.rrd) for a grounded recording and return its path.

    report : tgg_cli.grounding.GroundingReport (its ``steps``, and the ``frames`` of
        detections they were grounded on)
    detections : the frames' detections, when not the report's (else the recording's
        ``/perception/detections`` cache)
    sims : step index -> tgg_cli.planning.SimResult, for plans that were simulated
    initial_state : FactState K before the run (``--state``), so the curves start there

    Per utterance u<k> (k from 1, in time order): its parse, what it was grounded to
    (or why not), its grounding graph, its tracker tracks on the image (the evidence
    frames highlighted) and in 3-D, its evidence interval, the target and the plan;
    the fact beliefs of every object at every utterance.
    """
    from tgg_cli.errors import ParseError
    from tgg_cli.language import parse
    from tgg_cli.recording import Recording
    from tgg_cli.viz import RerunLog, playback
    from tgg_cli.viz.grounding_graph import utterance_graph

    rec = Recording(rec_path)
    world = rec.world_model()
    frames = (
        detections
        if detections is not None
        else (list(getattr(report, "frames", None) or []) or rec.detections() or [])
    )
    frames = sorted(frames, key=lambda f: f.t)
    times = [f.t for f in frames]
    poses = playback.object_poses(world, frames) if frames and world else None
    log = RerunLog(app_id="tgg", recording_id=Path(rec_path).stem)
    log.log_recording(rec, frames, poses=poses)
    plan_logged = False
    for i, step in enumerate(report.steps):
        t, u = float(step.t), f"u{i + 1}"
        try:
            clauses = list(parse(step.utterance).clauses)
        except ParseError:
            clauses = []
        log.log_parse(
            t,
            [
                f"{u} {c.mood}: {c.logical_form}"
                + (f"  asserts {', '.join(map(str, c.asserts))}" if c.asserts else "")
                for c in clauses
            ]
            or [f"{u} not understood"],
        )
        log.log_result(
            t, f"{u} {result_text(step)}", level="INFO" if step.status == "ok" else "WARN"
        )
        log.log_grounding_graph(t, utterance_graph(step, clauses))
        _log_step_tracks(log, u, i, step, frames, times)
        _log_step_evidence(log, u, step)
        if step.mood == "imperative" and step.status == "ok" and step.targets:
            now = poses.at(t) if poses is not None else {}
            objs = [dataclasses.replace(o, position=now.get(o.id, o.position)) for o in world]
            log.log_target(t, list(step.targets), objs, action=step.action)
            if not plan_logged:
                plan_logged = _log_plan(log, step, (sims or {}).get(i), t)
    k0 = initial_state.facts() if initial_state is not None else None
    t_end = max(rec.duration_s, times[-1] if times else 0.0, log.t_end)  # the plan's end too
    log.log_beliefs(playback.belief_series(report.steps, [o.id for o in world], t_end, initial=k0))
    return log.save(out)


def result_text(step: Any) -> str:
    """One line: what a step was grounded to, or why it was not."""
    if step.status != "ok":
        why = f"{step.status}: {step.message or ''}"
        if step.question:
            why += f" — {step.question}"
        ev = step.evidence or {}
        if ev.get("t0") is not None:
            why += (
                f"  (evidence {ev['t0']:.1f}–{ev.get('t1', ev['t0']):.1f} s, "
                f"{ev.get('source', '?')})"
            )
        return why
    if step.mood == "imperative":
        what = f"→ {step.action} {', '.join(step.targets)}"
        if step.destination:
            what += f" → {step.destination.removeprefix('region:')}"
        if step.confidence is not None:
            what += f"  (confidence {step.confidence:.2f})"
        return what
    if step.pending:
        return "→ waits for the event it announces"
    if step.facts:
        return "→ " + "; ".join(
            f"{'¬' if f.get('negated') else ''}{f['fact']}: "
            + ", ".join(
                o for o, p in sorted(f["referent"].items(), key=lambda kv: -kv[1]) if p >= 0.5
            )
            for f in step.facts
        )
    return "→ " + (step.message or "nothing to update")


def _referent_of(step: Any, var: str) -> str | None:
    ref = (step.referents or {}).get(var) or {}
    if not ref:
        return None
    best = max(ref, key=lambda o: ref[o])
    return best if ref[best] > 0 else None


def _log_step_tracks(
    log: Any, u: str, i: int, step: Any, frames: list[FrameDetections], times: list[float]
) -> None:
    """A step's tracker tracks: on the image (the evidence frames highlighted), and in
    3-D from the utterance on."""
    from tgg_cli.viz import playback
    from tgg_cli.viz.rerun_log import TRACK_PALETTE

    ev = step.evidence or {}
    span = (
        (float(ev["t0"]), float(ev["t1"]))
        if ev.get("source") in FRAME_SOURCES
        and ev.get("t0") is not None
        and ev.get("t1") is not None
        else None
    )
    in_3d, colours = {}, {}
    for k, (var, track) in enumerate(sorted((step.tracks or {}).items())):
        tf = playback.track_frames(track, frames, times)
        colour = TRACK_PALETTE[(i * 2 + k) % len(TRACK_PALETTE)]
        who = _referent_of(step, var)
        label = f"{u} {var}" + (f"→{who}" if who else "")
        log.log_image_track(u, var, [t for t, _ in track], tf, label, colour, highlight=span)
        if tf:
            in_3d[var] = [(f.t, f.centre) for f in tf]
            colours[var] = colour
    log.log_tracks(in_3d, t=float(step.t), colours=colours, lane=u)


def _log_step_evidence(log: Any, u: str, step: Any) -> None:
    """The interval the step's grounding rests on, as a lane of the evidence view."""
    ev = step.evidence or {}
    if ev.get("t0") is None:
        return
    t0, t1 = float(ev["t0"]), float(ev.get("t1", ev["t0"]))
    source = str(ev.get("source", "evidence"))
    if source == "fact":  # a fact stated earlier: from then until this utterance
        state = f"{u}: {ev.get('fact', 'fact')} (said at {ev.get('stated_at', t0):.1f} s)"
        t1 = max(t1, float(step.t))
    else:
        who = sorted({o for v in (step.referents or {}) if (o := _referent_of(step, v))})
        state = f"{u}: {source}" + (f" → {', '.join(who)}" if who else "")
    log.log_evidence(u, t0, max(t0, t1), state)


def _log_plan(log: Any, step: Any, sim: Any, t0: float) -> bool:
    """Animate the first command's Baxter plan (the robot meshes are large); with a
    simulation, the objects move as they did in it."""
    from tgg_cli.planning import link_poses, robot_visual_meshes

    plan = step.plan
    if plan is None:
        return False
    times, q = (sim.times, sim.q) if sim is not None else (plan.times, plan.q)
    log.log_plan(t0, times, q, plan.joint_names, link_poses, robot_visual_meshes())
    if sim is not None:
        _log_sim_objects(log, {o.id: o for o in plan.objects}, sim, t0, log.plan_hz)
    return True


def _log_sim_objects(log: Any, objs: Mapping[str, Any], res: Any, t0: float, hz: float) -> None:
    """The objects as they move in a simulation (``res.object_poses``), at most ``hz``
    steps per second, from time t0 on."""
    import numpy as np

    times = np.asarray(res.times, float)
    if not times.size:
        return
    step = max(1, int(round((times[-1] / max(times.size - 1, 1)) ** -1 / hz)))
    for k in range(0, times.size, step):
        moved = [
            dataclasses.replace(objs[i], position=tuple(float(v) for v in p[k, :3]))
            for i, p in res.object_poses.items()
            if i in objs and k < len(p)
        ]
        if moved:
            log.log_world(moved, t=t0 + float(times[k]))


def write_simulation_rrd(runs: list[tuple[Any, Any]], out: str | Path, *, hz: float = 10.0) -> Path:
    """Write ``out`` (.rrd) for simulated plans: the scene, the objects as they move
    in the simulator, and Baxter animated along the simulated joint trajectory.

    runs : [(Plan, SimResult)], played one after another on the ``time`` timeline
    """
    from tgg_cli.planning import link_poses, robot_visual_meshes
    from tgg_cli.viz import RerunLog

    log = RerunLog(app_id="tgg", recording_id="simulation")
    log.log_scene()
    meshes = robot_visual_meshes()
    t0 = 0.0
    for plan, res in runs:
        objs = {o.id: o for o in plan.objects}
        for o in plan.targets:
            objs.setdefault(o.id, o)
        log.log_world(list(objs.values()), t=t0)
        log.log_target(t0, [o.id for o in plan.targets], list(objs.values()), action=plan.action)
        log.log_plan(t0, res.times, res.q, plan.joint_names, link_poses, meshes)
        _log_sim_objects(log, objs, res, t0, hz)
        if len(res.times):
            t0 += float(res.times[-1]) + 1.0
    return log.save(out)
