"""Which stage caused a wrong answer: perception, parse, tracker, DCG or fact state.

The attribution walks the pipeline in data-flow order and blames the first stage
whose output is already wrong, using the corpus's ground truth:

1. *parse* — the utterance was not understood, or the parser's action differs;
2. *perception* — a target object was never detected near its initial pose;
3. *fact state* / *tracker* — the declarative grounding of the target variable does
   not put the true target(s) first: blame K when the description used a fact
   predicate ("my snack") whose statements were not about events, the sentence
   tracker otherwise (it grounds event statements and event descriptions);
4. *DCG* — everything upstream was right, the imperative grounding was not.
"""

from __future__ import annotations

from typing import Any

import numpy as np

ACTION_OF = {"PickUp": "pick-up", "Point": "point", "PackUp": "pack-up", "Place": "place"}
NEAR_M = 0.06


def failure_stage(
    rec, world, steps: list[dict[str, Any]], step: dict[str, Any] | None, ann
) -> tuple[str, str]:
    from tgg_cli.errors import TggError
    from tgg_cli.language import parse
    from tgg_cli.language.forms import is_fact

    if step is None:
        return "parse", "no grounding step for the command"
    if step.get("status") == "not-understood":
        return "parse", str(step.get("message") or step.get("question") or "not understood")
    try:
        parsed = parse(ann.utterance)
    except TggError as e:
        return "parse", str(e)
    imps = [c for c in parsed.clauses if c.mood == "imperative"]
    if not imps or ACTION_OF.get(imps[-1].action or "") != ann.action:
        got = imps[-1].action if imps else None
        return "parse", f"parser gave action {got!r}, expected {ann.action!r}"
    missing = _undetected(rec, world, ann.targets)
    if missing:
        return "perception", f"target {', '.join(missing)} never detected near its initial pose"
    clause = imps[-1]
    referents = step.get("referents") or {}
    uses_fact = any(is_fact(p.name) for p in clause.predicates)
    uses_fact = uses_fact or any(s.get("mood") == "declarative" for s in steps)
    wrong = []
    k = len(ann.targets)
    for var in clause.target:
        dist = referents.get(var) or {}
        if dist:
            ranked = sorted(dist, key=lambda o: -dist[o])
            top = ranked[:k] if len(clause.target) == 1 else ranked[:1]
            if not set(top) <= set(ann.targets):
                wrong.append((var, ",".join(top)))
    if wrong:
        var, best = wrong[0]
        stage = "fact state" if uses_fact and _fact_only(clause, var) else "tracker"
        if stage == "fact state" and _taught_by_events(steps):
            stage = "tracker"  # K was fed by statements about events the tracker misread
        return stage, f"{var} grounded to {best}, expected {', '.join(ann.targets)}"
    if step.get("status") in ("ambiguous", "no-referent"):
        stage = "fact state" if uses_fact else "tracker"
        return stage, f"{step.get('status')}: {step.get('question') or ''}".strip()
    return "DCG", (
        f"got {step.get('action')} {step.get('targets')}, "
        f"expected {ann.action} {sorted(ann.targets)}"
    )


def _taught_by_events(steps: list[dict[str, Any]]) -> bool:
    """Whether a statement that updated K had its referent decided by an event."""
    return any(
        s.get("mood") == "declarative"
        and s.get("facts")
        and (s.get("evidence") or {}).get("source") == "event"
        for s in steps
    )


def _fact_only(clause, var: str) -> bool:
    from tgg_cli.language.forms import EVENTS, is_fact

    preds = [p for p in clause.predicates if var in p.args]
    return any(is_fact(p.name) for p in preds) and not any(p.name in EVENTS for p in preds)


def _undetected(rec, world, targets: list[str]) -> list[str]:
    """Targets with no detection within NEAR_M of their initial pose in the first frames."""
    try:
        frames = rec.detections()
    except Exception:  # noqa: BLE001 - diagnosis must not fail the evaluation
        return []
    if not frames:
        return []
    objs = {o.id: o for o in world}
    first = frames[: max(1, min(len(frames), 8))]
    missing = []
    for tid in targets:
        o = objs.get(tid)
        if o is None:
            continue
        p = np.asarray(o.position)
        seen = any(
            np.linalg.norm(np.asarray(d.centre) - p) < NEAR_M for f in first for d in f.detections
        )
        if not seen:
            missing.append(tid)
    return missing
