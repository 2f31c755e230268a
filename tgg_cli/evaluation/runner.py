"""`tgg eval corpus`: ground every corpus episode and compare with its annotation.

A command counts as correct only when both the action and the target set are
right, as in the paper (§4.2).  An *ill-posed* command (its reference picks out no
object, or several for a singular one: the index's ``well_posed`` is false) is
correct only when it is refused (``ambiguous`` / ``no-referent`` /
``not-understood``).  A *wrong action* is a command executed on the wrong objects,
or executed when it should have been refused.  Each corpus folder is one
evaluation set, reported on its own line.  Episodes run in worker processes (or as Ray tasks);
each worker returns a plain dict so that any executor can carry it.
"""

from __future__ import annotations

import os
import time
from collections import defaultdict
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tgg_cli.errors import InputError, TggError
from tgg_cli.evaluation.diagnose import failure_stage
from tgg_cli.evaluation.stats import CHANCE, PAPER, rate
from tgg_cli.inputs import read_json

EXECUTORS = frozenset({"process", "ray", "serial"})
DEFAULT_CORPUS = Path("recordings/corpus")


@dataclass
class EvalReport:
    """Everything `tgg eval corpus` prints."""

    episodes: list[dict[str, Any]]
    seconds: float
    simulate: bool
    corpus: str = ""
    by_kind: dict[str, dict[str, Any]] = field(default_factory=dict)
    sets: list[str] = field(default_factory=list)

    def accuracy(
        self,
        key: Callable[[dict[str, Any]], bool] | None = None,
        episodes: list[dict[str, Any]] | None = None,
    ) -> dict[str, Any]:
        eps = [
            e for e in (self.episodes if episodes is None else episodes) if key is None or key(e)
        ]
        return rate(sum(e["correct"] for e in eps), len(eps))

    def set_figures(self, name: str) -> dict[str, Any]:
        """accuracy, refused_right, wrong_actions (and the counts) of one set."""
        eps = [e for e in self.episodes if e.get("set", "") == name]
        ill = [e for e in eps if not e.get("well_posed", True)]
        well = [e for e in eps if e.get("well_posed", True)]
        acc = rate(sum(e["correct"] for e in eps), len(eps))
        return {
            "episodes": len(eps),
            "accuracy": acc["accuracy"],
            "correct": acc["correct"],
            "well_posed": len(well),
            "well_posed_accuracy": rate(sum(e["correct"] for e in well), len(well))["accuracy"],
            "ill_posed": len(ill),
            "refused_right": (sum(e["correct"] for e in ill) / len(ill)) if ill else None,
            "wrong_actions": sum(bool(e.get("wrong_action")) for e in eps),
            "wrong_action_episodes": [e["episode"] for e in eps if e.get("wrong_action")],
            "questions": sum(e.get("status") == "ambiguous" for e in eps),
            "refusals": sum(e.get("status") in ("no-referent", "not-understood") for e in eps),
        }

    def to_json(self) -> dict[str, Any]:
        main = self.sets[0] if self.sets else ""
        eps = [e for e in self.episodes if e.get("set", "") == main] or self.episodes
        # the top-level figures are the first set's (the paper-shaped corpus when given
        # first); every set has its own line in "sets"
        acc = {
            "all": self.accuracy(episodes=eps),
            "short": self.accuracy(lambda e: e["kind"] == "short", eps),
            "long": self.accuracy(lambda e: e["kind"] == "long", eps),
        }
        per_action: dict[str, Any] = {}
        for a in sorted({e["expected"]["action"] for e in eps}):
            per_action[a] = self.accuracy(lambda e, a=a: e["expected"]["action"] == a, eps)
        per_cons: dict[str, Any] = {}
        for c in sorted({c for e in eps for c in e["construction"]}):
            per_cons[c] = self.accuracy(lambda e, c=c: c in e["construction"], eps)
        sims = [e for e in eps if e.get("sim_success") is not None]  # the first set's
        sim = rate(sum(bool(e["sim_success"]) for e in sims), len(sims))
        stages: dict[str, int] = defaultdict(int)
        for e in eps:
            if not e["correct"]:
                stages[e["stage"]] += 1
        return {
            "accuracy": {k: v["accuracy"] for k, v in acc.items()},
            "accuracy_detail": acc,
            "paper": PAPER,
            "chance": CHANCE,
            "episodes": len(eps),
            "per_action": per_action,
            "per_construction": per_cons,
            "sets": {s: self.set_figures(s) for s in (self.sets or [""])},
            "wrong_actions": sum(bool(e.get("wrong_action")) for e in self.episodes),
            "plan_success": sim["accuracy"] if sims else None,
            "plan_success_detail": sim,
            "failure_stages": dict(stages),
            "failures": [
                {
                    k: e.get(k)
                    for k in (
                        "set",
                        "episode",
                        "kind",
                        "utterance",
                        "expected",
                        "got",
                        "status",
                        "stage",
                        "detail",
                        "message",
                        "well_posed",
                        "wrong_action",
                    )
                }
                for e in self.episodes
                if not e["correct"]
            ],
            "seconds": self.seconds,
            "seconds_per_episode": (sum(e["seconds"] for e in self.episodes) / len(self.episodes))
            if self.episodes
            else 0.0,
        }


def evaluate_episode(
    path: str, simulate: bool = True, well_posed: bool = True, set_name: str = ""
) -> dict[str, Any]:
    """Ground one corpus episode; compare its command with the annotation.

    Returns a JSON-able dict (one per annotated command; corpus episodes have one).
    Never raises for a bad episode: the error becomes the episode's failure.
    """
    os.environ.setdefault("MUJOCO_GL", "egl")
    from tgg_cli.grounding import ground_recording
    from tgg_cli.recording import Recording

    t0 = time.perf_counter()
    name = Path(path).stem
    try:
        rec = Recording(path)
        anns = rec.annotations()
        world = rec.world_model()
    except TggError as e:
        return {**_broken(name, path, str(e), t0), "set": set_name, "well_posed": well_posed}
    if not anns:
        return {
            **_broken(name, path, "no /corpus/annotation in the recording", t0),
            "set": set_name,
            "well_posed": well_posed,
        }
    ann = anns[-1]
    base = {
        "episode": ann.episode or name,
        "path": str(path),
        "kind": ann.kind or "short",
        "construction": list(ann.construction),
        "utterance": ann.utterance,
        "expected": {"action": ann.action, "targets": sorted(ann.targets)},
        "set": set_name,
        "well_posed": well_posed,
    }
    try:
        # plans are made by the filter, with the objects where they are at the command
        report = ground_recording(path, plan=simulate)
    except TggError as e:
        return {
            **base,
            "got": None,
            "status": "error",
            "correct": False,
            "wrong_action": False,
            "stage": "parse",
            "detail": str(e),
            "seconds": time.perf_counter() - t0,
            "sim_success": None,
        }
    except Exception as e:  # noqa: BLE001 - a bug in one episode is that episode's failure
        return {
            **base,
            "got": None,
            "status": "error",
            "correct": False,
            "wrong_action": False,
            "stage": "bug",
            "detail": f"{type(e).__name__}: {e}",
            "seconds": time.perf_counter() - t0,
            "sim_success": None,
        }
    return _score(base, rec, world, report, ann, simulate, t0)


def _score(
    base: dict[str, Any], rec, world, report, ann, simulate: bool, t0: float
) -> dict[str, Any]:
    steps = report.to_json()["steps"]
    k = _command_step(steps, ann)
    step = steps[k] if k is not None else None
    got = None
    if step is not None and step.get("mood") == "imperative":
        got = {"action": step.get("action"), "targets": sorted(step.get("targets") or [])}
    acted = bool(step and step.get("status") == "ok")
    if base["well_posed"]:
        correct = acted and got == base["expected"]
        wrong = acted and got != base["expected"]
    else:
        correct = bool(step) and not acted
        wrong = acted
    stage, detail = (None, "") if correct else failure_stage(rec, world, steps, step, ann)
    out = {
        **base,
        "got": got,
        "status": step.get("status") if step else "missing",
        "message": step.get("message") if step else None,
        "correct": correct,
        "wrong_action": wrong,
        "stage": stage,
        "detail": detail,
        "sim_success": None,
        "sim_message": "",
    }
    if correct and acted and simulate:
        out["sim_success"], out["sim_message"] = _simulate(report.steps[k], world)
    out["seconds"] = time.perf_counter() - t0
    return out


def _command_step(steps: list[dict[str, Any]], ann) -> int | None:
    """The index of the annotated command's step (same text, nearest time)."""
    cands = [i for i, s in enumerate(steps) if s.get("mood") == "imperative"] or list(
        range(len(steps))
    )
    if not cands:
        return None
    same = [i for i in cands if _norm(steps[i].get("utterance", "")) == _norm(ann.utterance)]
    pool = same or cands
    return min(pool, key=lambda i: abs(float(steps[i].get("t", 0.0)) - ann.t))


def _norm(s: str) -> str:
    return " ".join(s.lower().split())


def _simulate(step, world) -> tuple[bool | None, str]:
    """Simulate a grounded step's plan (made by the filter where the objects are now)."""
    from tgg_cli.planning import make_plan, simulate

    if step.plan_error:
        return False, str(step.plan_error)
    try:
        plan = step.plan
        if plan is None:
            objects = {o.id: o for o in world}
            targets = [objects[i] for i in step.targets if i in objects]
            plan = make_plan(step.action, targets, list(world))
        res = simulate(plan)
        return bool(res.success), res.message
    except TggError as e:
        return False, str(e)


def _broken(name: str, path: str, msg: str, t0: float) -> dict[str, Any]:
    return {
        "episode": name,
        "path": str(path),
        "kind": "short",
        "construction": [],
        "utterance": "",
        "expected": {"action": None, "targets": []},
        "got": None,
        "status": "error",
        "correct": False,
        "stage": "recording",
        "detail": msg,
        "sim_success": None,
        "sim_message": "",
        "seconds": time.perf_counter() - t0,
    }


def episode_paths(corpus_dir: Path) -> list[Path]:
    """The episode recordings of a built corpus, in index order."""
    return [p for p, _ in episode_index(corpus_dir)]


def episode_index(corpus_dir: Path) -> list[tuple[Path, bool]]:
    """(recording, well_posed) of every episode of a built corpus, in index order."""
    corpus_dir = Path(corpus_dir)
    index = corpus_dir / "index.json"
    if not index.exists():
        raise InputError(
            f"{corpus_dir}: no index.json — build the corpus first with "
            f"`tgg corpus build -o {corpus_dir}`"
        )
    doc = read_json(index, "corpus index")
    if not isinstance(doc, dict):
        raise InputError(f"{index}: not a corpus index (expected a JSON object)")
    paths = []
    for ep in doc.get("episodes", []):
        rel = ep.get("path") or ep.get("recording") or f"episodes/{ep['id']}.mcap"
        p = corpus_dir / rel
        paths.append((p, bool(ep.get("well_posed", True))))
    if not paths:
        raise InputError(f"{index}: lists no episodes")
    missing = [p for p, _ in paths if not p.exists()]
    if missing:
        raise InputError(
            f"{corpus_dir}: {len(missing)} episode recordings missing "
            f"(first: {missing[0]}); rebuild with `tgg corpus build`"
        )
    return paths


def evaluate_corpus(
    corpus_dir: Path | Sequence[Path] = DEFAULT_CORPUS,
    *,
    workers: int = 2,
    executor: str = "process",
    address: str | None = None,
    simulate: bool = True,
    limit: int | None = None,
    on_result: Callable[[dict[str, Any]], None] | None = None,
) -> EvalReport:
    """Evaluate every episode of a built corpus.

    Parameters
    ----------
    executor : {"process", "ray", "serial"}
        Worker processes on this machine, Ray tasks (``address`` of a running
        cluster, or a local instance), or in this process.
    corpus_dir : a built corpus folder, or several: each is an evaluation set, named
        by its folder (the first one's figures are the top-level ``accuracy``)
    on_result : callable, optional
        Called with each episode's result as it arrives (for a progress bar).
    """
    if executor not in EXECUTORS:
        raise InputError(f"executor must be one of {sorted(EXECUTORS)}, got {executor!r}")
    dirs = (
        [Path(corpus_dir)] if isinstance(corpus_dir, str | Path) else [Path(d) for d in corpus_dir]
    )
    names = set_names(dirs)
    args: list[tuple[str, bool, bool, str]] = []
    for d, name in zip(dirs, names, strict=True):
        eps = episode_index(d)
        if limit is not None:
            eps = eps[:limit]
        args += [(str(p), simulate, w, name) for p, w in eps]
    t0 = time.perf_counter()
    if executor == "serial" or (executor == "process" and workers <= 1):
        results = _collect((evaluate_episode(*a) for a in args), on_result)
    elif executor == "process":
        results = _run_pool(args, simulate, workers, on_result)
    else:
        results = _run_ray(args, simulate, address, on_result)
    order = {a[0]: i for i, a in enumerate(args)}
    results.sort(key=lambda r: order.get(r["path"], 0))
    return EvalReport(
        results, time.perf_counter() - t0, simulate, ", ".join(str(d) for d in dirs), sets=names
    )


def set_names(dirs: Sequence[Path]) -> list[str]:
    """An evaluation set's name: its folder's name (made unique)."""
    out: list[str] = []
    for d in dirs:
        n = Path(d).resolve().name or str(d)
        while n in out:
            n += "'"
        out.append(n)
    return out


def _collect(it: Iterable[dict[str, Any]], cb) -> list[dict[str, Any]]:
    out = []
    for r in it:
        out.append(r)
        if cb:
            cb(r)
    return out


def _run_pool(args: list[tuple], simulate: bool, workers: int, cb) -> list[dict[str, Any]]:
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor, as_completed

    ctx = mp.get_context("forkserver" if "forkserver" in mp.get_all_start_methods() else "spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_worker_init) as pool:
        futs = [pool.submit(evaluate_episode, *a) for a in args]
        return _collect((f.result() for f in as_completed(futs)), cb)


def _worker_init() -> None:
    os.environ.setdefault("MUJOCO_GL", "egl")
    os.environ.setdefault("OMP_NUM_THREADS", "1")


def _run_ray(args: list[str], simulate: bool, address: str | None, cb) -> list[dict[str, Any]]:
    try:
        import ray
    except ImportError:
        raise InputError(
            "--executor ray needs the 'cluster' extra: pip install 'tgg[cluster]'"
        ) from None
    started = False
    if not ray.is_initialized():
        kw: dict[str, Any] = (
            {"address": address}
            if address
            else {"num_cpus": os.cpu_count() or 1, "include_dashboard": False}
        )
        ray.init(ignore_reinit_error=True, log_to_driver=False, logging_level="ERROR", **kw)
        started = True
    try:
        task = ray.remote(evaluate_episode)
        pending = [task.remote(*a) for a in args]
        out = []
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for r in ray.get(done):
                out.append(r)
                if cb:
                    cb(r)
        return out
    finally:
        if started:
            ray.shutdown()
