"""Benchmark: DCG accuracy on held-out instructions, grounding latency per command.

* ``dcg_accuracy``: exact match (action, targets, destination) of the shipped DCG
  on ``corpus/dcg/test*.jsonl``, parsed by the real parser, with the simulated
  declarative groundings of :mod:`tgg_cli.imperative.data`.
* ``synthetic_grounding_accuracy``: of those timed commands whose answer is
  unique, the share grounded "ok" to the right object (tracker + DCG together).
* ``latency_ms_median`` / ``latency_ms_p95``: wall time of one
  ``TemporalGrounder.step`` for a command (parse + sentence tracker over the
  cached detections + fact lookup + DCG), over 10 s of context (synthetic
  detections of four 2.5-second clips, 15 fps).

    python benchmarks/grounding.py [--quick] [--json] [--beam N]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
EVENT_WORDS = {"PickUp": "that I picked up", "PutDown": "that I put down", "Slide": "that I slid"}


def dcg_accuracy(beam: int, limit: int | None) -> dict:
    from tgg_cli.imperative.data import read_instructions
    from tgg_cli.imperative.dcg import DCG
    from tgg_cli.imperative.training import evaluate_dcg

    test = read_instructions(ROOT / "corpus" / "dcg", "test")
    if limit:
        test = test[:limit]
    t = time.perf_counter()
    ev = evaluate_dcg(DCG.load(), test, beam=beam)
    ev["seconds"] = time.perf_counter() - t
    return ev


def latency(n_episodes: int, beam: int) -> dict:
    from tgg_cli.grounding import TemporalGrounder
    from tgg_cli.imperative.dcg import DCG
    from tgg_cli.recording.types import Utterance
    from tgg_cli.tracker import SentenceTracker
    from tgg_cli.tracker.synthetic import generate_episode

    dcg, tracker = DCG.load(), SentenceTracker.load()
    times: list[float] = []
    statuses: dict[str, int] = {}
    checked = correct = 0
    rng = np.random.default_rng(0)
    for e in range(n_episodes):
        actions = [str(a) for a in rng.choice(sorted(EVENT_WORDS), size=4)]
        ep = generate_episode(actions, seed=100 + e, n_objects=5, clip_seconds=2.5)
        g = TemporalGrounder(ep.world, ep.frames, dcg=dcg, tracker=tracker, beam=beam)
        by_id = {o.id: o for o in ep.world}
        t_now = ep.frames[-1].t
        commands = []
        for action, oid, _, _ in ep.script:
            o = by_id[oid]
            same = {x for a, x, _, _ in ep.script if a == action and by_id[x].cls == o.cls}
            commands.append(
                (f"pick up the {o.cls} {EVENT_WORDS[action]}", oid if len(same) == 1 else None)
            )
            unique = sum(x.cls == o.cls and x.colour == o.colour for x in ep.world) == 1
            commands.append((f"point at the {o.colour} {o.cls}", oid if unique else None))
        for text, truth in commands:
            t = time.perf_counter()
            s = g.step(Utterance(t_now, text))
            times.append((time.perf_counter() - t) * 1000.0)
            statuses[s.status] = statuses.get(s.status, 0) + 1
            if truth is not None:
                checked += 1
                correct += s.status == "ok" and s.targets == [truth]
    return {
        "n_commands": len(times),
        "context_s": 10.0,
        "latency_ms_median": statistics.median(times),
        "latency_ms_p95": float(np.percentile(times, 95)),
        "latency_ms_max": max(times),
        "statuses": statuses,
        "synthetic_grounding_accuracy": correct / checked if checked else 0.0,
        "synthetic_checked": checked,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a smaller run (under a minute)")
    ap.add_argument("--json", action="store_true", help="print one JSON document")
    ap.add_argument("--beam", type=int, default=8)
    args = ap.parse_args(argv)
    acc = dcg_accuracy(args.beam, 60 if args.quick else None)
    lat = latency(3 if args.quick else 12, args.beam)
    doc = {
        "dcg_accuracy": acc["accuracy"],
        "dcg_heldout_n": acc["n"],
        "latency_ms_median": lat["latency_ms_median"],
        "latency_ms_p95": lat["latency_ms_p95"],
        "latency_ms_max": lat["latency_ms_max"],
        "n_commands": lat["n_commands"],
        "context_s": lat["context_s"],
        "beam": args.beam,
        "statuses": lat["statuses"],
        "synthetic_grounding_accuracy": lat["synthetic_grounding_accuracy"],
        "synthetic_checked": lat["synthetic_checked"],
        "dcg_wrong": acc["wrong"][:10],
    }
    if args.json:
        sys.stdout.write(json.dumps(doc, indent=2) + "\n")
        return 0
    print(f"{'figure':<28}{'value':>12}{'target':>12}")
    print(
        f"{'DCG exact (held out)':<28}{acc['accuracy'] * 100:>11.1f}%{'>= 95 %':>12}"
        f"   ({acc['correct']}/{acc['n']})"
    )
    print(f"{'latency median [ms]':<28}{lat['latency_ms_median']:>12.1f}{'<= 50':>12}")
    print(f"{'latency p95 [ms]':<28}{lat['latency_ms_p95']:>12.1f}{'<= 200':>12}")
    print(
        f"{'commands timed':<28}{lat['n_commands']:>12d}   over {lat['context_s']:.0f} s "
        f"of context, beam {args.beam}"
    )
    print(
        f"{'grounded right (synthetic)':<28}{lat['synthetic_grounding_accuracy'] * 100:>11.1f}%"
        f"{'':>12}   ({lat['synthetic_checked']} commands with a unique answer; "
        f"tracker + DCG end to end)"
    )
    for w in acc["wrong"][:10]:
        print("  wrong:", w)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
