"""Sentence tracker on whole corpus episodes: does the command's event reference ground?

For every short episode of the corpus (1-3 seed clips chained in one continuous
scene), parse the command, take the clause whose perceptual predicates include
an event ("the box that the human placed"), ground it with the sentence tracker
over the frames from the recording's start to the command (as the filter does),
and check the argmax of the event-described variable against the episode's
expected target.

    python benchmarks/episodes.py [--quick] [--json] [--corpus DIR] [--cache DIR]

``episode_accuracy``: the fraction of episodes whose event variable grounds right.
Detections come from the recording's cache, else the shipped detector; they are
cached as JSON in ``--cache`` (default /tmp/ep_dets) keyed by the detector file's
hash, so a retrained detector invalidates them.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def detections(corpus: Path, ep: dict, cache: Path) -> tuple[list, list]:
    from tgg_cli.atomic import write_text_atomic
    from tgg_cli.recording import Recording
    from tgg_cli.recording.types import FrameDetections

    rec = Recording(corpus / ep["recording"])
    world = rec.world_model()
    det_file = ROOT / "tgg_cli" / "models" / "detector.json"
    tag = hashlib.sha1(det_file.read_bytes()).hexdigest()[:10] if det_file.exists() else "none"
    p = cache / f"{ep['id']}.{tag}.json"
    if p.exists():
        return world, [FrameDetections.from_json(d) for d in json.loads(p.read_text())]
    dets = rec.detections()
    if dets is None:
        from tgg_cli.perception import detect_recording

        dets = detect_recording(rec)
    write_text_atomic(p, json.dumps([d.to_json() for d in dets]))
    return world, dets


def event_clause(text: str):
    """(perceptual predicates, the event-described variable) of the command's
    event reference, or None."""
    from tgg_cli.language import parse
    from tgg_cli.language.forms import EVENTS, PERCEPTUAL

    pu = parse(text)
    for cl in pu.clauses:
        preds = [p for p in cl.predicates if p.name in PERCEPTUAL]
        evs = [p for p in preds if p.name in EVENTS and not p.negated and len(p.args) >= 2]
        if evs:
            return preds, evs[0].args[1]
    return None


def run(corpus: Path, cache: Path, quick: bool, verbose: bool) -> dict:
    from tgg_cli.tracker import SentenceTracker

    idx = json.loads((corpus / "index.json").read_text())
    eps = [e for e in idx["episodes"] if e.get("kind") == "short"]
    if quick:
        eps = eps[::4]
    st = SentenceTracker.load()
    rows = []
    t_total = 0.0
    for ep in eps:
        form = event_clause(ep["command"]["text"])
        if form is None:
            continue
        preds, var = form
        world, dets = detections(corpus, ep, cache)
        t_cmd = float(ep["command"]["t"])
        t0 = dets[0].t if dets else 0.0
        tic = time.process_time()
        res = SentenceTracker.ground(st, dets, preds, world, window=(t0, t_cmd))
        t_total += time.process_time() - tic
        d = res.distributions.get(var, {})
        got = max(d, key=d.get) if d else None
        want = ep["intended"]["targets"]
        ok = got in want
        rows.append(
            {
                "id": ep["id"],
                "ok": ok,
                "got": got,
                "want": want,
                "text": ep["command"]["text"],
                "actions": [f"{a['action']} {a['object']}" for a in ep["actions"]],
                "p": round(d.get(got, 0.0), 3) if got else 0.0,
            }
        )
        if verbose:
            print(
                f"{ep['id']} {'ok ' if ok else 'BAD'} got={got} want={want} "
                f"{rows[-1]['actions']} | {ep['command']['text']}",
                file=sys.stderr,
            )
    n_ok = sum(r["ok"] for r in rows)
    return {
        "episode_accuracy": n_ok / max(1, len(rows)),
        "n_episodes": len(rows),
        "n_correct": n_ok,
        "cpu_s_per_episode": t_total / max(1, len(rows)),
        "failures": [r["id"] for r in rows if not r["ok"]],
        "rows": rows,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="every 4th short episode")
    ap.add_argument("--json", action="store_true", help="one JSON document on stdout")
    ap.add_argument("--corpus", type=Path, default=ROOT / "recordings" / "corpus")
    ap.add_argument("--cache", type=Path, default=Path("/tmp/ep_dets"))
    ap.add_argument("-v", "--verbose", action="store_true", help="one line per episode (stderr)")
    a = ap.parse_args()
    if not (a.corpus / "index.json").exists():
        print(f"no corpus at {a.corpus}", file=sys.stderr)
        sys.exit(2)
    out = run(a.corpus, a.cache, a.quick, a.verbose)
    if a.json:
        out = {k: v for k, v in out.items() if k != "rows"}
        print(json.dumps(out))
        return
    print(f"{'episodes':<24}{out['n_episodes']}")
    print(f"{'episode_accuracy':<24}{out['episode_accuracy']:.3f} ({out['n_correct']})")
    print(f"{'cpu s / episode':<24}{out['cpu_s_per_episode']:.3f}")
    print("failures: " + " ".join(out["failures"]))


if __name__ == "__main__":
    main()
