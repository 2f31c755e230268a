"""One Rerun recording of a grounded recording: what `--rrd` writes on `tgg ground`/`tgg eval`.

It replays the recording (camera, depth, detections, world, utterances) and, for
each grounding step, its parse, its DCG grounding graph, the fact beliefs K after
it, the chosen target(s) and the Baxter plan (simulated when a result is given).
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from tgg_cli.recording.types import FrameDetections


def write_grounding_rrd(rec_path: str | Path, report: Any, out: str | Path, *,
                        detections: list[FrameDetections] | None = None,
                        sims: Mapping[int, Any] | None = None,
                        initial_state: Any | None = None) -> Path:
    """Write ``out`` (.rrd) for a grounded recording and return its path.

    report : tgg_cli.grounding.GroundingReport (its ``steps``)
    sims : step index -> tgg_cli.planning.SimResult, for plans that were simulated
    initial_state : FactState K before the run (``--state``), so the curves start there
    """
    from tgg_cli.knowledge import FactState
    from tgg_cli.language import parse
    from tgg_cli.recording import Recording
    from tgg_cli.viz import RerunLog

    rec = Recording(rec_path)
    world = rec.world_model()
    log = RerunLog(app_id="tgg", recording_id=Path(rec_path).stem)
    log.log_recording(rec, detections if detections is not None else rec.detections())
    state = initial_state.copy() if initial_state is not None else FactState()
    if state.facts():
        log.log_facts(0.0, state.facts())
    plan_logged = False
    for i, step in enumerate(report.steps):
        t = float(step.t)
        try:
            log.log_parse(t, [f"{c.mood}: {c.logical_form}"
                              + (f"  asserts {', '.join(map(str, c.asserts))}" if c.asserts else "")
                              for c in parse(step.utterance).clauses])
        except Exception:  # noqa: BLE001 - an unparseable utterance has no parse to show
            log.log_parse(t, [f"not understood: {step.message or step.utterance}"])
        if step.graph:
            log.log_grounding_graph(t, step.graph)
        if step.facts:
            for upd in step.facts:
                if "belief" in upd:      # K as the filter left it (closed world included)
                    state.beliefs_[upd["fact"]] = dict(upd["belief"])
                else:
                    state.update(upd["fact"], upd["referent"], negated=upd.get("negated", False))
            log.log_facts(float(step.resolved_at or t), state.facts())
        if step.status != "ok":
            # a refusal says why, and what it rests on (the evidence of --json)
            why = f"{step.status}: {step.message or ''}"
            if step.question:
                why += f" — {step.question}"
            if step.evidence:
                why += f"  evidence: {json.dumps(step.evidence, default=str)}"
            log.log_utterance(t, "tgg", why, level="WARN")
        if step.mood == "imperative" and step.status == "ok" and step.targets:
            log.log_target(t, list(step.targets), world, action=step.action)
            if not plan_logged:
                plan_logged = _log_plan(log, step, (sims or {}).get(i), t)
    return log.save(out)


def _log_plan(log: Any, step: Any, sim: Any, t0: float) -> bool:
    """Animate the first command's Baxter plan (the robot meshes are large)."""
    from tgg_cli.planning import link_poses, robot_visual_meshes

    plan = step.plan
    if plan is None:
        return False
    times, q = (sim.times, sim.q) if sim is not None else (plan.times, plan.q)
    log.log_plan(t0, times, q, plan.joint_names, link_poses, robot_visual_meshes())
    return True


def write_simulation_rrd(runs: list[tuple[Any, Any]], out: str | Path, *, hz: float = 10.0) -> Path:
    """Write ``out`` (.rrd) for simulated plans: the scene, the objects as they move
    in the simulator, and Baxter animated along the simulated joint trajectory.

    runs : [(Plan, SimResult)], played one after another on the ``time`` timeline
    """
    import dataclasses

    import numpy as np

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
        times = np.asarray(res.times, float)
        log.log_plan(t0, times, res.q, plan.joint_names, link_poses, meshes)
        if times.size:
            step = max(1, int(round((times[-1] / max(times.size - 1, 1)) ** -1 / hz)))
            for k in range(0, times.size, step):
                moved = [dataclasses.replace(objs[i], position=tuple(float(v) for v in p[k, :3]))
                         for i, p in res.object_poses.items() if i in objs and k < len(p)]
                if moved:
                    log.log_world(moved, t=t0 + float(times[k]))
            t0 += float(times[-1]) + 1.0
    return log.save(out)
