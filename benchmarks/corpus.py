"""Corpus figures (issue 3): RGB-D render rate, whole-corpus build time, disk size.

    python benchmarks/corpus.py            # render rate + a fresh full build (2 workers)
    python benchmarks/corpus.py --quick    # render rate + a small build, extrapolated
    python benchmarks/corpus.py --corpus recordings/corpus   # figures of an existing build
    python benchmarks/corpus.py --json     # one JSON document on stdout

Targets: render_fps >= 200 (320x240, one core, shadows off), build_minutes <= 10
(2 cores), disk_mb <= 500.  ``render_fps`` times colour + depth rendering of the
full tabletop scene with the arm moving, in one process with llvmpipe rendering
in the calling thread (LP_NUM_THREADS=0), per CPU-second of that process (so a
busy shared machine does not distort it; ``render_fps_wall`` is per wall second).  ``pipeline_fps`` is the whole per-frame cost of
a build (physics, colour + depth + segmentation renders, sensor noise, JPEG,
MCAP, labels) in one process.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGETS = {"render_fps": 200.0, "build_minutes": 10.0, "disk_mb": 500.0}

_RENDER = r"""
import os, time, json
os.environ["MUJOCO_GL"] = "egl"
import numpy as np, mujoco
from tgg_cli.corpus.generate import generate_corpus
from tgg_cli.corpus.record import placed_objects
from tgg_cli.corpus.sim import TabletopSim
from tgg_cli.corpus.render import RGBDCamera
clips, _ = generate_corpus(0, n_clips=1, n_short=0, n_long=0)
sim = TabletopSim(placed_objects(clips[0]))
cam = RGBDCamera(sim.model, 320, 240)
hand = sim._mocap["hand"]
def frame(i):
    sim.data.mocap_pos[hand] = [0.8 + 0.15 * np.sin(i / 9), 0.2 * np.cos(i / 7), 0.0]
    sim._set_arm(sim.data.mocap_pos[hand].copy())
    mujoco.mj_kinematics(sim.model, sim.data)
    return cam.render(sim.data)
for i in range(20):
    frame(i)
n = N
t, c = time.perf_counter(), time.process_time()
for i in range(n):
    frame(i)
dt, dc = time.perf_counter() - t, time.process_time() - c
print(json.dumps({"render_fps": n / dc, "render_fps_wall": n / dt}))
"""


def render_fps(n: int) -> dict:
    """Frames per CPU-second (the process, llvmpipe in the calling thread), and per wall second."""
    env = dict(os.environ, LP_NUM_THREADS="0", MUJOCO_GL="egl")
    out = subprocess.run(
        [sys.executable, "-c", _RENDER.replace("n = N", f"n = {n}")],
        env=env,
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def build(out: Path, *, episodes: int | None, workers: int) -> dict:
    from tgg_cli.corpus import build_corpus, load_index

    t = time.perf_counter()
    build_corpus(out, episodes=episodes, workers=workers, progress=False, reuse=False)
    minutes = (time.perf_counter() - t) / 60.0
    fig = load_index(out)["figures"]
    fig["build_minutes"] = round(minutes, 3)
    return fig


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="small build, extrapolated (< 1 min)")
    ap.add_argument("--json", action="store_true", help="print one JSON document")
    ap.add_argument("--corpus", type=Path, help="report the figures of an existing build")
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    os.environ.setdefault("MUJOCO_GL", "egl")
    sys.path.insert(0, str(ROOT))
    from tgg_cli.corpus import load_index, plan

    rf = render_fps(150 if args.quick else 600)
    res: dict = {
        "render_fps": round(rf["render_fps"], 1),
        "render_fps_wall": round(rf["render_fps_wall"], 1),
    }
    full_frames = _planned_frames(plan(seed=0))
    if args.corpus is not None:
        fig = load_index(args.corpus)["figures"]
        if fig.get("reused") and fig.get("first_build"):  # report the build that rendered it
            fig = {**fig["first_build"], "reused": 0}
        res.update(
            build_minutes=fig["build_minutes"],
            disk_mb=fig["disk_mb"],
            cpu_minutes=fig.get("cpu_minutes"),
            idle_2core_minutes=round(fig["cpu_minutes"] / 2.0, 2)
            if fig.get("cpu_minutes")
            else None,
            frames=fig["frames"],
            recordings=fig["recordings"],
            source=str(args.corpus),
        )
        if fig.get("reused"):
            res["note"] = f"{fig['reused']} recordings reused: build_minutes is not a full build"
    else:
        with tempfile.TemporaryDirectory(prefix="tgg-corpus-bench-") as tmp:
            n_ep = 4 if args.quick else None
            fig = build(Path(tmp) / "c", episodes=n_ep, workers=args.workers)
        scale = full_frames / max(fig["frames"], 1)
        res.update(
            build_minutes=round(fig["build_minutes"] * scale, 2),
            cpu_minutes=round(fig["cpu_minutes"] * scale, 2),
            idle_2core_minutes=round(fig["cpu_minutes"] * scale / 2.0, 2),
            disk_mb=round(fig["disk_mb"] * scale, 1),
            frames=full_frames,
            measured_frames=fig["frames"],
            measured_minutes=fig["build_minutes"],
            workers=args.workers,
            extrapolated=bool(args.quick),
        )
        res["pipeline_fps"] = round(fig["frames"] / (fig["build_minutes"] * 60.0) / args.workers, 1)
    res["cpu_load"] = round(os.getloadavg()[0], 2)
    res["meets"] = {
        k: (res[k] >= v if k == "render_fps" else res[k] <= v)
        for k, v in TARGETS.items()
        if k in res
    }
    if args.json:
        print(json.dumps(res, indent=2))
        return
    print(f"{'figure':<16}{'value':>12}{'target':>12}  ok")
    for k, v in TARGETS.items():
        if k in res:
            cmp = ">=" if k == "render_fps" else "<="
            print(
                f"{k:<16}{res[k]:>12}{cmp + ' ' + str(v):>12}  {'yes' if res['meets'][k] else 'NO'}"
            )
    for k in (
        "render_fps_wall",
        "cpu_minutes",
        "idle_2core_minutes",
        "pipeline_fps",
        "frames",
        "measured_frames",
        "measured_minutes",
        "workers",
        "extrapolated",
        "cpu_load",
        "note",
    ):
        if k in res:
            print(f"{k:<16}{res[k]!s:>12}")


def _planned_frames(p) -> int:
    from tgg_cli import scene
    from tgg_cli.corpus.agent import CLIP_SECONDS
    from tgg_cli.corpus.spec import LEAD_IN_S, TAIL_S

    fps = scene.CAMERA_FPS
    n = 0
    for e in p[0] + p[1]:
        n += round(LEAD_IN_S * fps) + round(CLIP_SECONDS * fps) * len(e.actions)
        n += round(TAIL_S * fps) if e.command else 0
    return n


if __name__ == "__main__":
    main()
