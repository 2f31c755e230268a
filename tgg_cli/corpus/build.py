"""``tgg corpus build`` and ``tgg corpus check``: render the corpus, index it, replay it.

Layout of a built corpus folder (docs/corpus.md)::

    DIR/index.json               what was built: clips, episodes, annotations, figures
    DIR/clips/<cNNN>.mcap        the 96 seed clips (3 s, one action, a true caption)
    DIR/episodes/<sNNN|lNNN>.mcap  the 255 episodes (short / long)
    DIR/labels/<id>.npz          per-frame ground truth of every recording (labels.py)
"""

from __future__ import annotations

import json
import os
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import Any

from tgg_cli.atomic import write_json_atomic, write_text_atomic
from tgg_cli.corpus.labels import Labels
from tgg_cli.corpus.spec import EpisodeSpec, episode_from_json, load_spec
from tgg_cli.errors import InputError
from tgg_cli.inputs import read_json

INDEX_VERSION = 1
DEFAULT_DIR = Path("recordings/corpus")


def plan(
    *,
    seed: int = 0,
    episodes: int | None = None,
    clips: int | None = None,
    spec: str | Path | None = None,
) -> tuple[list[EpisodeSpec], list[EpisodeSpec]]:
    """The clips and episodes a build renders (no rendering).

    With ``spec`` they come from the file; otherwise from the built-in generator
    (``seed``).  ``episodes`` keeps the first N episodes and, unless ``clips`` is
    given, the first N seed clips too (a proportionally small build).
    """
    if spec is not None:
        cl, eps = load_spec(spec)
    else:
        from tgg_cli.corpus.generate import generate_corpus

        cl, eps = generate_corpus(seed)
    if episodes is not None:
        if episodes < 0:
            raise InputError(f"--episodes must be >= 0, got {episodes}")
        eps = _balanced(eps, episodes)
        if clips is None:
            clips = min(episodes, len(cl))
    if clips is not None:
        cl = cl[: max(0, clips)]
    return cl, eps


def _balanced(eps: list[EpisodeSpec], n: int) -> list[EpisodeSpec]:
    """The first n episodes, alternating short and long so a small build has both."""
    short = [e for e in eps if e.kind != "long"]
    long_ = [e for e in eps if e.kind == "long"]
    out: list[EpisodeSpec] = []
    while len(out) < n and (short or long_):
        for pool in (short, long_):
            if pool and len(out) < n:
                out.append(pool.pop(0))
    return out


def dry_run(**kw: Any) -> dict[str, Any]:
    """``{"clips": [...], "episodes": [...]}`` of what a build would render."""
    cl, eps = plan(**kw)
    return {"clips": [_clip_summary(c) for c in cl], "episodes": [_episode_summary(e) for e in eps]}


def export_spec(path: str | Path, **kw: Any) -> Path:
    """Write what a build would render as a spec file (JSON, one recording a line)."""
    cl, eps = plan(**kw)
    lines = ['{"clips": [']
    lines += [
        json.dumps(c.to_json(), separators=(",", ":")) + ("," if i < len(cl) - 1 else "")
        for i, c in enumerate(cl)
    ]
    lines += ['], "episodes": [']
    lines += [
        json.dumps(e.to_json(), separators=(",", ":")) + ("," if i < len(eps) - 1 else "")
        for i, e in enumerate(eps)
    ]
    lines += ["]}"]
    return write_text_atomic(path, "\n".join(lines) + "\n")


def _clip_summary(c: EpisodeSpec) -> dict[str, Any]:
    a = c.actions[0]
    o = next(o for o in c.objects if o.id == a.object)
    from tgg_cli.corpus.catalogue import CATALOGUE

    k = CATALOGUE[o.kind]
    return {
        "id": c.id,
        "caption": c.caption,
        "action": a.action,
        "object": a.object,
        "kind": o.kind,
        "class": k.cls,
        "colour": k.colour,
        "size": k.size,
        "layout": c.layout,
        "seed": c.seed,
        "spec": c.to_json(),
    }


def _episode_summary(e: EpisodeSpec) -> dict[str, Any]:
    assert e.command is not None
    return {
        "id": e.id,
        "kind": e.kind,
        "clips": [a.clip for a in e.actions],
        "actions": [{"action": a.action, "object": a.object} for a in e.actions],
        "sentences": [
            {"t": round(e.sentence_time(s), 4), "text": s.text}
            for s in sorted(e.sentences, key=e.sentence_time)
        ],
        "command": {"t": round(e.command_time, 4), "text": e.command.text},
        "construction": e.command.construction,
        "expected": e.expected,
        "seed": e.seed,
        "spec": e.to_json(),
    }


def _render_job(
    kind: str,
    spec_json: dict,
    out_dir: str,
    width: int,
    height: int,
    jpeg_quality: int,
    max_frames: int | None,
) -> dict[str, Any]:
    os.environ.setdefault("MUJOCO_GL", "egl")
    from tgg_cli.corpus.record import record_episode

    spec = episode_from_json(spec_json)
    sub = "clips" if kind == "clip" else "episodes"
    rel_rec = f"{sub}/{spec.id}.mcap"
    rel_lab = f"labels/{spec.id}.npz"
    t0 = time.perf_counter()
    rec = record_episode(
        spec,
        Path(out_dir) / rel_rec,
        Path(out_dir) / rel_lab,
        width=width,
        height=height,
        jpeg_quality=jpeg_quality,
        max_frames=max_frames,
    )
    rec["seconds"] = round(time.perf_counter() - t0, 3)
    rec["recording"], rec["labels"] = rel_rec, rel_lab
    return rec


def build_corpus(
    out_dir: str | Path = DEFAULT_DIR,
    *,
    seed: int = 0,
    episodes: int | None = None,
    spec: str | Path | None = None,
    workers: int = 1,
    progress: bool = True,
    clips: int | None = None,
    max_frames: int | None = None,
    width: int | None = None,
    height: int | None = None,
    jpeg_quality: int = 85,
    reuse: bool = True,
) -> Path:
    """Render the corpus into ``out_dir``; returns the path of its ``index.json``.

    ``max_frames`` cuts every recording short (tests); ``workers`` renders in
    parallel processes.  A progress bar goes to stderr when ``progress``.  With
    ``reuse``, a recording already in ``out_dir`` whose spec and render settings
    are unchanged (per its old index.json) is kept instead of rendered again.
    """
    from tgg_cli import scene

    width = width or scene.CAMERA_WIDTH
    height = height or scene.CAMERA_HEIGHT
    if workers < 1:
        raise InputError(f"--workers must be >= 1, got {workers}")
    cl, eps = plan(seed=seed, episodes=episodes, clips=clips, spec=spec)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: exists and is not a folder")
    out.mkdir(parents=True, exist_ok=True)
    jobs = [("clip", c) for c in cl] + [("episode", e) for e in eps]
    t_start = time.perf_counter()
    results: dict[str, dict[str, Any]] = {}
    first_build = None
    if reuse:
        results = _reusable(out, jobs, width, height, jpeg_quality, max_frames)
        if results:  # keep the figures of the build that rendered most of it
            old = load_index(out).get("figures", {})
            first_build = old.get("first_build") or {
                k: old.get(k)
                for k in (
                    "recordings",
                    "frames",
                    "build_minutes",
                    "cpu_minutes",
                    "disk_mb",
                    "workers",
                )
            }
        jobs = [(k, s) for k, s in jobs if s.id not in results]
    n_reused = len(results)
    cpu0 = _cpu_seconds()
    bar = _progress(progress, len(jobs))
    args = [(k, s.to_json(), str(out), width, height, jpeg_quality, max_frames) for k, s in jobs]
    try:
        if workers == 1 or len(jobs) <= 1:
            for a in args:
                r = _render_job(*a)
                results[r["id"]] = r
                bar.advance(r["id"])
        else:
            import multiprocessing as mp

            with ProcessPoolExecutor(
                max_workers=workers, mp_context=mp.get_context("spawn")
            ) as pool:
                futs = [pool.submit(_render_job, *a) for a in args]
                for f in as_completed(futs):
                    r = f.result()
                    results[r["id"]] = r
                    bar.advance(r["id"])
    finally:
        bar.close()
    minutes = (time.perf_counter() - t_start) / 60.0
    cpu_minutes = (_cpu_seconds() - cpu0) / 60.0
    index = {
        "version": INDEX_VERSION,
        "seed": seed,
        "spec": str(spec) if spec else None,
        "width": width,
        "height": height,
        "fps": scene.CAMERA_FPS,
        "jpeg_quality": jpeg_quality,
        "max_frames": max_frames,
        "clips": [_clip_index(c, results[c.id]) for c in cl],
        "episodes": [_episode_index(e, results[e.id]) for e in eps],
    }
    n_frames = sum(r["n_frames"] for r in results.values())
    disk = sum(
        (out / r[k]).stat().st_size for r in results.values() for k in ("recording", "labels")
    )
    index["figures"] = {
        "recordings": len(results),
        "reused": n_reused,
        "frames": n_frames,
        "build_minutes": round(minutes, 3),
        "cpu_minutes": round(cpu_minutes, 3),
        "disk_mb": round(disk / 2**20, 2),
        "workers": workers,
        "ill_posed": [e["id"] for e in index["episodes"] if not e["well_posed"]],
        "disagree_with_spec": [
            e["id"] for e in index["episodes"] if e.get("agrees_with_spec") is False
        ],
    }
    if first_build is not None:
        index["figures"]["first_build"] = first_build
    return _write_json(out / "index.json", index)


def _cpu_seconds() -> float:
    """CPU time of this process and its finished children (user + system) [s]."""
    import resource

    a, b = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return a.ru_utime + a.ru_stime + b.ru_utime + b.ru_stime


def _reusable(
    out: Path,
    jobs: list[tuple[str, EpisodeSpec]],
    width: int,
    height: int,
    jpeg_quality: int,
    max_frames: int | None,
) -> dict[str, dict[str, Any]]:
    """Records of an earlier build in ``out`` that this build would render identically:
    same spec, same render settings, as many frames (``--max-frames`` cuts them)."""
    try:
        old = load_index(out)
    except InputError:
        return {}
    if (
        old.get("width"),
        old.get("height"),
        old.get("jpeg_quality", 85),
        old.get("max_frames"),
    ) != (width, height, jpeg_quality, max_frames):
        return {}
    entries = {e["id"]: e for e in old.get("clips", []) + old.get("episodes", [])}
    keep: dict[str, dict[str, Any]] = {}
    for kind, s in jobs:
        e = entries.get(s.id)
        if e is None or not all((out / e.get(k, "")).is_file() for k in ("recording", "labels")):
            continue
        if e.get("n_frames") != s.n_frames(max_frames):  # cut short by an older build
            continue
        if kind == "clip":
            same = (
                e.get("spec") == s.to_json()
                if "spec" in e
                else {k: e.get(k) for k in ("seed", "caption", "action", "object", "layout")}
                == {
                    k: v
                    for k, v in _clip_summary(s).items()
                    if k in ("seed", "caption", "action", "object", "layout")
                }
            )
        else:
            same = e.get("spec") == s.to_json()
        if not same:
            continue
        r = {
            k: e[k]
            for k in ("id", "recording", "labels", "n_frames", "duration", "events", "objects")
            if k in e
        }
        if kind != "clip":
            r.update(annotation=e["annotation"], well_posed=e["well_posed"])
            if "agrees_with_spec" in e:
                r["agrees_with_spec"] = e["agrees_with_spec"]
        keep[s.id] = r
    return keep


def _clip_index(c: EpisodeSpec, r: dict[str, Any]) -> dict[str, Any]:
    d = _clip_summary(c)
    d.update(
        recording=r["recording"],
        labels=r["labels"],
        n_frames=r["n_frames"],
        duration=r["duration"],
        events=r["events"],
        objects=r["objects"],
    )
    return d


def _episode_index(e: EpisodeSpec, r: dict[str, Any]) -> dict[str, Any]:
    d = _episode_summary(e)
    d["intended"] = d.pop("expected")
    ann = r["annotation"]
    d.update(
        recording=r["recording"],
        labels=r["labels"],
        n_frames=r["n_frames"],
        duration=r["duration"],
        events=r["events"],
        objects=r["objects"],
        expected={"action": ann["action"], "targets": ann["targets"]},
        annotation=ann,
        well_posed=r["well_posed"],
    )
    if "agrees_with_spec" in r:
        d["agrees_with_spec"] = r["agrees_with_spec"]
    return d


def _write_json(path: Path, doc: Any) -> Path:
    return write_json_atomic(path, doc, indent=1)


class _progress:
    """A rich progress bar on stderr (or nothing)."""

    def __init__(self, on: bool, total: int):
        self.p = None
        if on:
            from rich.console import Console
            from rich.progress import (
                BarColumn,
                MofNCompleteColumn,
                Progress,
                TextColumn,
                TimeElapsedColumn,
                TimeRemainingColumn,
            )

            self.p = Progress(
                TextColumn("rendering"),
                BarColumn(),
                MofNCompleteColumn(),
                TextColumn("{task.description}"),
                TimeElapsedColumn(),
                TimeRemainingColumn(),
                console=Console(stderr=True),
            )
            self.p.start()
            self.task = self.p.add_task("", total=total)

    def advance(self, what: str) -> None:
        if self.p is not None:
            self.p.update(self.task, advance=1, description=what)

    def close(self) -> None:
        if self.p is not None:
            self.p.stop()


# --- reading a built corpus ----------------------------------------------------------------------
def load_index(corpus_dir: str | Path = DEFAULT_DIR) -> dict[str, Any]:
    """The corpus's ``index.json`` as a dict (paths in it are relative to ``corpus_dir``)."""
    p = Path(corpus_dir) / "index.json"
    if not p.is_file():
        raise InputError(f"{corpus_dir}: no index.json (build it with `tgg corpus build`)")
    doc = read_json(p, "corpus index")
    if not isinstance(doc, dict) or doc.get("version") != INDEX_VERSION:
        got = doc.get("version") if isinstance(doc, dict) else None
        raise InputError(f"{p}: index version {got!r}, expected {INDEX_VERSION}")
    return doc


def load_labels(corpus_dir: str | Path, recording_id: str) -> Labels:
    """Per-frame ground truth of one recording (clip or episode id) of a built corpus."""
    p = Path(corpus_dir) / "labels" / f"{recording_id}.npz"
    if not p.is_file():
        raise InputError(f"{corpus_dir}: no labels for {recording_id!r}")
    return Labels.load(p)


def check_corpus(corpus_dir: str | Path = DEFAULT_DIR) -> dict[str, Any]:
    """Replay every episode's ground truth and confirm its annotation.

    For each episode: read the recording's ``/corpus/annotation`` and its labels
    (the simulator's trajectories), find the events again from the trajectories,
    resolve the spec's references against them, and compare.  Also checks that
    each seed clip shows its action on its object.
    """
    import numpy as np

    from tgg_cli.corpus import truth
    from tgg_cli.corpus.record import annotate
    from tgg_cli.recording import Recording

    root = Path(corpus_dir)
    idx = load_index(root)
    problems: list[str] = []
    n_ok = 0
    for e in idx["episodes"]:
        eid = e["id"]
        if "spec" not in e:
            problems.append(f"{eid}: index.json lacks the episode's spec")
            continue
        spec = episode_from_json(e["spec"])
        rec = Recording(root / e["recording"])
        anns = rec.annotations()
        if len(anns) != 1:
            problems.append(f"{eid}: {len(anns)} annotations in the recording, expected 1")
            continue
        lab = load_labels(root, eid)
        events = truth.detect_events(lab.t, lab.positions, lab.held, lab.clip_frames)
        replay, info = annotate(spec, lab.t, lab.support, events)
        got = anns[0]
        if (got.action, sorted(got.targets)) != (replay.action, replay.targets):
            problems.append(
                f"{eid}: annotation {got.action} {got.targets} but the replay gives "
                f"{replay.action} {replay.targets}"
            )
        elif not info["well_posed"] and (e.get("intended") or {}).get("targets") != []:
            problems.append(f"{eid}: command picks out {replay.targets}, not one object")
        elif not info["well_posed"]:
            n_ok += 1  # an ill-posed command by design (adversarial sets): to be refused
        elif e.get("expected", {}).get("targets") != replay.targets:
            problems.append(f"{eid}: index.json says {e.get('expected')}")
        else:
            n_ok += 1
        times = rec.frame_times()
        if len(times) != lab.n_frames or not np.allclose(times, lab.t, atol=1e-3):
            problems.append(f"{eid}: labels and recording frames differ")
    n_clip_ok = 0
    for c in idx["clips"]:
        lab = load_labels(root, c["id"])
        events = truth.detect_events(lab.t, lab.positions, lab.held, lab.clip_frames)
        if any(ev.action == c["action"] and ev.object == c["object"] for ev in events):
            n_clip_ok += 1
        else:
            problems.append(
                f"{c['id']}: {c['action']} of {c['object']} not seen in the simulation"
                f" (saw {[(ev.action, ev.object) for ev in events]})"
            )
    return {
        "episodes": len(idx["episodes"]),
        "episodes_ok": n_ok,
        "clips": len(idx["clips"]),
        "clips_ok": n_clip_ok,
        "problems": problems,
        "ok": not problems,
    }
