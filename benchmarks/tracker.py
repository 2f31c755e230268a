"""Sentence-tracker figures (issue 6).

    python benchmarks/tracker.py [--quick] [--json] [--corpus DIR] [--model FILE]

* object_accuracy / action_accuracy — held-out corpus seed clips (the test split
  of tgg_cli.tracker.corpus_data) when a built corpus is there, else held-out
  synthetic clips (``data`` says which): given the clip's true caption, does the
  right object win; of the five actions, does the true one explain the clip best.
* factorised_speedup — naive joint-matrix Viterbi time / factorised Viterbi time
  on a lattice of 3 participants, 3 predicates, 10 detections per frame (answers
  checked equal).
* vs_hmmlearn — single-HMM Viterbi throughput against hmmlearn's compiled
  implementation, same model and data (>= 1: at least as fast).
* ms_10s — median ms to ground a two-participant event sentence over 150 frames
  x 10 detections; s_1h — seconds over 54,000 frames (lattice built once, as the
  grounding filter keeps it), with per-frame time and memory at three lengths.
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from tgg_cli.language.forms import Predicate  # noqa: E402
from tgg_cli.tracker import DetectionLattice, SentenceTracker  # noqa: E402
from tgg_cli.tracker.synthetic import caption_form, constant_frames, generate_clip  # noqa: E402
from tgg_cli.tracker.viterbi import factorial_viterbi, naive_viterbi, viterbi  # noqa: E402

ACTIONS = ("PickUp", "PutDown", "Slide", "MoveToward", "MoveAwayFrom")


def log(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


# --------------------------------------------------------------------------- accuracy
def accuracy(st: SentenceTracker, corpus: Path | None, quick: bool) -> dict:
    examples, data = [], "synthetic"
    if corpus is not None and (corpus / "index.json").exists():
        from tgg_cli.tracker.corpus_data import corpus_examples

        examples, source = corpus_examples(corpus, split="test")
        data = f"corpus:{source}"
    if not examples:
        from tgg_cli.tracker.training import Example

        n = 4 if quick else 12
        for seed in range(900, 900 + n):
            for a in ACTIONS:
                clip = generate_clip(a, seed=seed)
                tgt = next(o for o in clip.world if o.id == clip.script[0][1])
                examples.append(
                    Example(
                        clip.frames, caption_form(a, tgt), clip.world, f"s{seed}-{a}", tgt.id, a
                    )
                )
    if quick:
        examples = examples[:20]
    obj_ok = act_ok = 0
    confusion: dict[str, dict[str, int]] = {}
    for ex in examples:
        res = st.ground(ex.frames, ex.form, ex.world)
        patient = next((p.args[1] for p in ex.form if p.name in ACTIONS and len(p.args) > 1), "y")
        dist = res.distributions.get(patient, {})
        obj_ok += bool(dist) and max(dist, key=dist.get) == ex.target
        sc = st.action_scores(ex.frames, ex.world)
        best = max(sc, key=lambda e: max(sc[e].values(), default=-np.inf))
        act_ok += best == ex.action
        confusion.setdefault(ex.action, {}).setdefault(best, 0)
        confusion[ex.action][best] += 1
    n = len(examples)
    return {
        "data": data,
        "n_clips": n,
        "object_accuracy": obj_ok / n,
        "action_accuracy": act_ok / n,
        "action_confusion": confusion,
    }


# --------------------------------------------------------------------------- factorised vs naive
def factorised_vs_naive(quick: bool) -> dict:
    n_det = 6 if quick else 10
    frames, world = constant_frames(6, n_det, seed=3)
    st = SentenceTracker(max_candidates=0, max_candidates_generic=0, coasting=0)
    from tgg_cli.tracker.priors import prior_events

    ev = prior_events()["Approach"]
    ev.min_duration = 1
    ev.__post_init__()
    st.events["Approach"] = ev
    form = [
        Predicate("Human", ("x",)),
        Predicate("Approach", ("x", "y"), "past"),
        Predicate("Object", ("y",)),
        Predicate("Near", ("y", "z")),
        Predicate("LeftOf", ("y", "z")),
        Predicate("Object", ("z",)),
    ]
    prob = st.build(st.lattice(frames), form, world)
    sizes = [c.n for c in prob.components]
    T = prob.lat.n_frames
    t0 = time.perf_counter()
    fa = factorial_viterbi(prob.components, prob.factors, T)
    t_fact = time.perf_counter() - t0
    gc.collect()
    t0 = time.perf_counter()
    na = naive_viterbi(prob.components, prob.factors, T)
    t_naive = time.perf_counter() - t0
    return {
        "lattice": {
            "participants": 3,
            "predicates": 3,
            "detections_per_frame": n_det,
            "components": sizes,
            "joint_states": int(np.prod(sizes)),
            "frames": T,
        },
        "factorised_ms": 1e3 * t_fact,
        "naive_ms": 1e3 * t_naive,
        "factorised_speedup": t_naive / t_fact,
        "same_answer": bool(abs(fa.log_score - na.log_score) < 1e-6 * max(1, abs(na.log_score))),
    }


# --------------------------------------------------------------------------- hmmlearn
def vs_hmmlearn(quick: bool) -> dict:
    """hmmlearn's compiled Viterbi (``_hmmc.viterbi``, what ``decode`` runs) against ours.

    Headline: the sentence tracker's own kind of model — a factorial HMM of two
    11-state trackers and a 5-state event chain (605 joint states), the same
    transition matrices and the same per-frame joint log-likelihoods for both;
    hmmlearn needs the 605 x 605 joint transition matrix, ours takes the max one
    component at a time.  Also reported: a plain 11-state HMM, where hmmlearn's
    C loop beats numpy (batched over sequences or not).
    """
    from hmmlearn import _hmmc

    from tgg_cli.tracker.viterbi import Component, Factor

    rng = np.random.default_rng(0)
    T = 1500 if quick else 3000
    sizes = (11, 11, 5)
    mats = [rng.dirichlet(np.ones(n), size=n) for n in sizes]
    starts = [rng.dirichlet(np.ones(n)) for n in sizes]
    X = rng.normal(size=(T,) + sizes)
    joint_A = mats[0]
    joint_pi = starts[0]
    for m, p in zip(mats[1:], starts[1:], strict=True):
        joint_A, joint_pi = np.kron(joint_A, m), np.kron(joint_pi, p)
    flat = np.ascontiguousarray(X.reshape(T, -1))
    t0 = time.perf_counter()
    ref_logp, ref_path = _hmmc.viterbi(joint_pi, joint_A, flat)
    t_ref = time.perf_counter() - t0
    comps = [
        Component(n, np.log(m), np.log(p), np.zeros(n))
        for n, m, p in zip(sizes, mats, starts, strict=True)
    ]
    t0 = time.perf_counter()
    res = factorial_viterbi(comps, [Factor((0, 1, 2), lambda a, b: X[a:b])], T)
    t_ours = time.perf_counter() - t0
    ours_flat = np.ravel_multi_index(tuple(res.path.T), sizes)
    same = bool(np.isclose(res.log_score, ref_logp) and (ours_flat == ref_path).all())

    # a plain single HMM, 11 states: many sequences (batched) and one long one
    n, n_seq, L = 11, (100 if quick else 400), 150
    ls, lt = np.log(starts[0]), np.log(mats[0])
    Xs = rng.normal(size=(n_seq, L, n))
    t0 = time.perf_counter()
    refs = [_hmmc.viterbi(starts[0], mats[0], np.ascontiguousarray(Xs[i])) for i in range(n_seq)]
    t_ref_b = time.perf_counter() - t0
    t0 = time.perf_counter()
    lp, _ = viterbi(ls, lt, Xs)
    t_ours_b = time.perf_counter() - t0
    same_b = bool(np.allclose(lp, [r[0] for r in refs]))
    return {
        "joint_model": {
            "components": list(sizes),
            "joint_states": int(np.prod(sizes)),
            "frames": T,
        },
        "hmmlearn_s": t_ref,
        "ours_s": t_ours,
        "vs_hmmlearn": t_ref / t_ours,
        "same_answer": same,
        "plain_hmm": {
            "states": n,
            "sequences": n_seq,
            "frames": L,
            "hmmlearn_s": t_ref_b,
            "ours_s": t_ours_b,
            "ratio": t_ref_b / t_ours_b,
            "same_answer": same_b,
        },
    }


# --------------------------------------------------------------------------- timing
def _tile(lat: DetectionLattice, n: int) -> DetectionLattice:
    """A longer lattice: ``lat`` repeated until it has ``n`` frames (times continued)."""
    reps = -(-n // lat.n_frames)
    dt = lat.t[-1] - lat.t[0] + (lat.t[1] - lat.t[0])
    t = np.concatenate([lat.t + i * dt for i in range(reps)])[:n]
    fields = {
        f: np.concatenate([getattr(lat, f)] * reps)[:n]
        for f in (
            "valid",
            "centre",
            "extent",
            "cls",
            "colour",
            "size",
            "score",
            "velocity",
            "virtual",
            "held",
        )
    }
    return DetectionLattice(t, **fields)


def timing(st: SentenceTracker, quick: bool) -> dict:
    frames, world = constant_frames(150, 10, seed=1)
    target = world[2]
    form = caption_form("PickUp", target)
    runs_all, runs_lat, cpu_lat = [], [], []
    lat = st.lattice(frames)
    for _ in range(8 if quick else 30):
        t0, c0 = time.perf_counter(), time.process_time()
        st.ground(lat, form, world)
        runs_lat.append(time.perf_counter() - t0)
        cpu_lat.append(time.process_time() - c0)
    for _ in range(3 if quick else 10):
        fresh = list(frames)  # a new list: no lattice cache
        t0 = time.perf_counter()
        st.ground(fresh, form, world)
        runs_all.append(time.perf_counter() - t0)
    out = {
        "ms_10s": 1e3 * float(np.median(runs_lat)),
        "ms_10s_cpu": 1e3 * float(np.median(cpu_lat)),
        "ms_10s_with_lattice_build": 1e3 * float(np.median(runs_all)),
    }

    base_frames, _ = constant_frames(1350, 10, seed=2)  # 90 s of scene
    t0 = time.process_time()
    base = DetectionLattice.from_frames(
        base_frames, st.velocity_lag, st.coasting, held=st.held_slots
    )
    build_per_frame = (time.process_time() - t0) / len(base_frames)
    lengths = [1350, 5400, 13500] if quick else [5400, 18000, 54000]
    rows = []
    for n in lengths:
        big = _tile(base, n)
        gc.collect()
        t0, c0 = time.perf_counter(), time.process_time()
        st.ground(big, form, world)
        sec, cpu = time.perf_counter() - t0, time.process_time() - c0
        tracemalloc.start()
        st.ground(big, form, world)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        rows.append(
            {
                "frames": n,
                "s": sec,
                "cpu_s": cpu,
                "us_per_frame": 1e6 * sec / n,
                "peak_mib": peak / 2**20,
                "kib_per_frame": peak / 1024 / n,
            }
        )
        log(f"  {n} frames: {sec:.2f} s, peak {peak / 2**20:.0f} MiB")
    s_1h = rows[-1]["s"] * 54000 / rows[-1]["frames"]
    out.update(
        {
            "s_1h": s_1h,
            "s_1h_cpu": rows[-1]["cpu_s"] * 54000 / rows[-1]["frames"],
            "s_1h_extrapolated": rows[-1]["frames"] != 54000,
            "scaling": rows,
            "lattice_build_cpu_s_1h": build_per_frame * 54000,
        }
    )
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="smaller version, under a minute")
    ap.add_argument("--json", action="store_true", help="print one JSON document")
    ap.add_argument("--corpus", type=Path, default=Path("recordings/corpus"))
    ap.add_argument("--model", type=Path, default=None, help="tracker parameters")
    ap.add_argument("--only", default="", help="comma list: accuracy,factorised,hmmlearn,timing")
    args = ap.parse_args()
    st = SentenceTracker.load(args.model)
    only = set(filter(None, args.only.split(",")))
    doc: dict = {}
    if not only or "accuracy" in only:
        log("accuracy ...")
        doc.update(accuracy(st, args.corpus, args.quick))
    if not only or "factorised" in only:
        log("factorised vs naive ...")
        f = factorised_vs_naive(args.quick)
        doc["factorised_speedup"] = f["factorised_speedup"]
        doc["factorised"] = f
    if not only or "hmmlearn" in only:
        log("vs hmmlearn ...")
        h = vs_hmmlearn(args.quick)
        doc["vs_hmmlearn"] = h["vs_hmmlearn"]
        doc["hmmlearn"] = h
    if not only or "timing" in only:
        log("timing ...")
        doc.update(timing(st, args.quick))
    doc["quick"] = args.quick
    doc["load_average"] = os.getloadavg()[0]
    doc["cpus"] = os.cpu_count()
    if args.json:
        print(json.dumps(doc, indent=2))
        return
    rows = [
        ("object_accuracy", "right object, true caption"),
        ("action_accuracy", "true action explains best"),
        ("factorised_speedup", "naive / factorised Viterbi"),
        ("vs_hmmlearn", "hmmlearn time / ours (batch)"),
        ("ms_10s", "ms, 150 frames x 10 dets"),
        ("s_1h", "s, 54,000 frames x 10 dets"),
    ]
    print(f"{'figure':<22}{'value':>12}  meaning")
    for k, meaning in rows:
        if k in doc:
            v = doc[k]
            print(f"{k:<22}{v:>12.3f}  {meaning}")
    if "scaling" in doc:
        print("\nframes      s  cpu s   us/frame  peak MiB")
        for r in doc["scaling"]:
            print(
                f"{r['frames']:>6} {r['s']:>6.2f} {r['cpu_s']:>6.2f} {r['us_per_frame']:>10.1f}"
                f" {r['peak_mib']:>9.1f}"
            )
        print(
            f"(wall times with load average {doc['load_average']:.1f} on {doc['cpus']} CPUs;"
            f" ms_10s_cpu {doc['ms_10s_cpu']:.1f}, s_1h_cpu {doc['s_1h_cpu']:.2f})"
        )


if __name__ == "__main__":
    main()
