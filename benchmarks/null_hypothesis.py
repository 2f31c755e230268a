"""Calibration of the event null hypothesis (issue 14).

    python benchmarks/null_hypothesis.py [--corpus DIR] [--quick] [--json]

An event reference ("the box I slid") is answered only by an object that was seen
to move and whose motion the described action explains (tgg_cli/grounding/events.py).
On every seed clip of a built corpus (one person action on one object, 3 s):

* ``motion_recall``: the acted-on object has a motion interval;
  ``still_movers_per_clip``: motion intervals of objects nobody touched;
* each motion interval is scored with the five actions' event HMMs against the
  background (picking up and putting down only where the object was in the hand); ``true_margin`` is, for the acted-on object, the true action's
  log-likelihood ratio minus the best other action's (> 0: the true one wins),
  ``wrong_gap`` the best action's minus each wrong action's;
* ``margin`` is the threshold the filter uses (``safety.RIVAL_EVENT_MARGIN``): an
  action within it of the best one counts as done.  ``accepted_wrong`` /
  ``rejected_true`` count the errors it makes on the clips.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

EVENT_OF = {
    "pick-up": "PickUp",
    "put-down": "PutDown",
    "slide": "Slide",
    "move-toward": "MoveToward",
    "move-away-from": "MoveAwayFrom",
}


def clip_rows(corpus: Path, spec: Path, limit: int | None) -> list[dict]:
    from tgg_cli.grounding.events import classify_motion, motions
    from tgg_cli.perception import detect_recording
    from tgg_cli.recording import Recording
    from tgg_cli.tracker import SentenceTracker

    clips = json.loads(spec.read_text())["clips"]
    clips = [c for c in clips if (corpus / "clips" / f"{c['id']}.mcap").exists()]
    clips = clips[:limit] if limit else clips
    st = SentenceTracker.load()
    rows = []
    for i, c in enumerate(clips):
        rec = Recording(corpus / "clips" / f"{c['id']}.mcap")
        world = rec.world_model()
        frames = rec.detections() or detect_recording(rec, progress=False)
        times = [f.t for f in frames]
        truth = {a["object"]: EVENT_OF[a["action"]] for a in c["actions"]}
        moved = motions(world, frames, frames[0].t, frames[-1].t)
        for oid, ms in moved.items():
            for m in ms:
                ex = classify_motion(st, frames, times, world, oid, (m.start, m.end))
                rows.append(
                    {
                        "clip": c["id"],
                        "object": oid,
                        "acted": oid in truth,
                        "truth": truth.get(oid),
                        "interval": [m.start, m.end],
                        "in_hand": m.in_hand,
                        "llr": ex.llr,
                    }
                )
        for oid in truth:
            if not moved.get(oid):
                rows.append(
                    {
                        "clip": c["id"],
                        "object": oid,
                        "acted": True,
                        "truth": truth[oid],
                        "interval": None,
                        "llr": {},
                    }
                )
        print(f"\r{i + 1}/{len(clips)} clips", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    return rows


def summarise(rows: list[dict], margin: float, threshold: float) -> dict:
    from tgg_cli.grounding.events import IN_HAND_EVENTS

    clips = {r["clip"] for r in rows}
    acted = [r for r in rows if r["acted"]]
    found = [r for r in acted if r["interval"] is not None]
    still = [r for r in rows if not r["acted"]]
    true_margin, wrong_gap, acc = [], [], 0
    accepted_wrong = rejected_true = 0
    for r in found:
        # picking up and putting down are possible only for a motion in the hand
        # (events.Explained.possible)
        llr = {
            e: x for e, x in r["llr"].items() if r.get("in_hand", True) or e not in IN_HAND_EVENTS
        }
        if r["truth"] not in llr:
            llr[r["truth"]] = -np.inf
        best = max(llr, key=llr.get)
        acc += best == r["truth"]
        others = [x for e, x in llr.items() if e != r["truth"]]
        true_margin.append(llr[r["truth"]] - max(others))
        for e, x in llr.items():
            done = x >= threshold and x >= llr[best] - margin
            if e == r["truth"]:
                rejected_true += not done
            else:
                wrong_gap.append(llr[best] - x)
                accepted_wrong += done
    q = lambda a, p: round(float(np.percentile(a, p)), 1) if len(a) else None  # noqa: E731
    return {
        "clips": len(clips),
        "motion_recall": len(found) / max(1, len(acted)),
        "still_movers_per_clip": len(still) / max(1, len(clips)),
        "action_accuracy": acc / max(1, len(found)),
        "true_margin": {
            "min": q(true_margin, 0),
            "p5": q(true_margin, 5),
            "median": q(true_margin, 50),
        },
        "wrong_gap": {"min": q(wrong_gap, 0), "p5": q(wrong_gap, 5), "median": q(wrong_gap, 50)},
        "margin": margin,
        "threshold": threshold,
        "rejected_true": rejected_true,
        "accepted_wrong": accepted_wrong,
        "wrong_actions_scored": len(wrong_gap),
    }


def main() -> None:
    from tgg_cli.atomic import write_text_atomic
    from tgg_cli.grounding.safety import EVENT_THRESHOLD, RIVAL_EVENT_MARGIN

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", type=Path, default=Path("recordings/corpus"))
    ap.add_argument(
        "--spec",
        type=Path,
        default=Path("corpus/builtin-seed0.json"),
        help="the clips' specs (their true actions)",
    )
    ap.add_argument("--quick", action="store_true", help="the first 12 clips only")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--dump", type=Path, help="write every row here (JSON)")
    a = ap.parse_args()
    if not (a.corpus / "clips").is_dir():
        print(f"no built corpus at {a.corpus} (run `tgg corpus build`)", file=sys.stderr)
        sys.exit(2)
    rows = clip_rows(a.corpus, a.spec, 12 if a.quick else None)
    if a.dump:
        write_text_atomic(a.dump, json.dumps(rows))
    s = summarise(rows, RIVAL_EVENT_MARGIN, EVENT_THRESHOLD)
    if a.json:
        print(json.dumps(s, indent=1))
        return
    for k, v in s.items():
        print(f"{k:24s} {v}")


if __name__ == "__main__":
    main()
