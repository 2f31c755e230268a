"""Baxter planning figures: success over random placements, IK time, plan+sim time.

    python benchmarks/planning.py [--quick] [--json] [--n N] [--seed S]

For each action (pick-up, place, pack-up, point) it draws ``--n`` random scenes on
the default table (2–4 objects of random class and size in the workspace, targets
among them, a free destination for place), plans with placo and simulates in
MuJoCo.  Placements the planner reports as out of reach are counted separately;
``success_rate`` is over the reachable ones.  ``--json`` prints one JSON document
with ``success_rate`` (per action), ``reach_rate``, ``ik_ms`` (mean and max IK time
per waypoint), ``plan_and_sim_s`` (one pick up, wall clock, median) and
``realtime_factor`` (simulated / wall seconds of the physics); wall-clock figures
are also given as CPU time, which a loaded machine disturbs less.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

import numpy as np

from tgg_cli import scene
from tgg_cli.errors import PlanningError
from tgg_cli.planning import make_plan, simulate
from tgg_cli.planning import robot as R
from tgg_cli.recording.types import WorldObject

EXTENTS = {
    "fruit": [(0.06, 0.06, 0.06), (0.08, 0.08, 0.08)],
    "cup": [(0.07, 0.07, 0.08), (0.09, 0.09, 0.11)],
    "box": [(0.05, 0.08, 0.10), (0.07, 0.12, 0.16)],
    "can": [(0.066, 0.066, 0.10), (0.07, 0.07, 0.12)],
}
COLOURS = ("red", "green", "yellow")


def _clear_of_bin(x: float, y: float, half: float) -> bool:
    bx, by, _ = scene.BIN_CENTRE
    return abs(x - bx) > scene.BIN_SIZE[0] / 2 + half or abs(y - by) > scene.BIN_SIZE[1] / 2 + half


def random_scene(rng: np.random.Generator, n_objects: int) -> list[WorldObject]:
    objs: list[WorldObject] = []
    while len(objs) < n_objects:
        cls = str(rng.choice(list(EXTENTS)))
        si = int(rng.integers(2))
        ext = EXTENTS[cls][si]
        x = rng.uniform(*scene.WORKSPACE_X)
        y = rng.uniform(*scene.WORKSPACE_Y)
        if any(
            np.hypot(x - o.position[0], y - o.position[1]) < 0.14 for o in objs
        ) or not _clear_of_bin(x, y, max(ext[:2]) / 2 + 0.01):
            continue
        objs.append(
            WorldObject(
                f"o{len(objs) + 1}",
                cls,
                str(rng.choice(COLOURS)),
                ("small", "large")[si],
                (x, y, scene.TABLE_TOP_Z + ext[2] / 2),
                ext,
            )
        )
    return objs


def free_spot(rng: np.random.Generator, objs: list[WorldObject]) -> tuple[float, float, float]:
    while True:
        x = rng.uniform(*scene.WORKSPACE_X)
        y = rng.uniform(*scene.WORKSPACE_Y)
        if all(
            np.hypot(x - o.position[0], y - o.position[1]) > 0.16 for o in objs
        ) and _clear_of_bin(x, y, 0.08):
            return (x, y, scene.TABLE_TOP_Z)


def run(n: int, seed: int, log=print) -> dict:
    rng = np.random.default_rng(seed)
    R.baxter()
    out: dict = {
        "n_per_action": n,
        "seed": seed,
        "success_rate": {},
        "reach_rate": {},
        "failures": {},
    }
    ik_ms: list[float] = []
    ik_cpu: list[float] = []
    pick_wall: list[float] = []
    pick_cpu: list[float] = []
    sim_s = wall_s = cpu_s = 0.0
    for action in ("pick-up", "place", "pack-up", "point"):
        ok = reached = 0
        fails: dict[str, int] = {}
        for _ in range(n):
            objs = random_scene(rng, int(rng.integers(2, 5)))
            n_t = int(rng.integers(1, 3)) if action == "pack-up" else 1
            targets = objs[:n_t]
            dest = free_spot(rng, objs) if action == "place" else None
            t0, c0 = time.perf_counter(), time.process_time()
            try:
                plan = make_plan(action, targets, objs, dest)
            except PlanningError:
                continue
            reached += 1
            res = simulate(plan)
            wall, cpu = time.perf_counter() - t0, time.process_time() - c0
            ik_ms += plan.ik_ms
            ik_cpu += plan.ik_cpu_ms
            sim_s += res.sim_time
            wall_s += res.wall_time
            cpu_s += res.cpu_time
            if action == "pick-up":
                pick_wall.append(wall)
                pick_cpu.append(cpu)
            if res.success:
                ok += 1
            else:
                for k, v in res.checks.items():
                    if isinstance(v, bool) and not v:
                        key = k.split("_", 1)[1] if k.startswith("o") else k
                        fails[key] = fails.get(key, 0) + 1
        out["success_rate"][action] = ok / reached if reached else 0.0
        out["reach_rate"][action] = reached / n
        out["failures"][action] = fails
        log(f"{action:8s} success {ok}/{reached} reachable ({reached}/{n} placements)  {fails}")
    out["ik_ms"] = {
        "mean": float(np.mean(ik_ms)),
        "p99": float(np.percentile(ik_ms, 99)),
        "max": float(np.max(ik_ms)),
        "cpu_mean": float(np.mean(ik_cpu)),
        "cpu_p99": float(np.percentile(ik_cpu, 99)),
    }
    out["plan_and_sim_s"] = (
        {
            "median": float(np.median(pick_wall)),
            "max": float(np.max(pick_wall)),
            "cpu_median": float(np.median(pick_cpu)),
        }
        if pick_wall
        else None
    )
    out["realtime_factor"] = {"wall": sim_s / wall_s, "cpu": sim_s / cpu_s} if wall_s else None
    out["load_average"] = os.getloadavg()[0]
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="20 placements per action")
    ap.add_argument("--json", action="store_true", help="print one JSON document")
    ap.add_argument("--n", type=int, default=None, help="placements per action (default 200)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    n = args.n or (20 if args.quick else 200)
    log = (lambda s: print(s, file=sys.stderr)) if args.json else print
    res = run(n, args.seed, log)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"\n{'action':10s}{'success':>10s}{'reach':>8s}")
        for a, v in res["success_rate"].items():
            print(f"{a:10s}{v:10.1%}{res['reach_rate'][a]:8.0%}")
        ik, ps, rt = res["ik_ms"], res["plan_and_sim_s"], res["realtime_factor"]
        print(
            f"IK per waypoint: mean {ik['mean']:.2f} ms, p99 {ik['p99']:.2f} ms, max "
            f"{ik['max']:.2f} ms wall; mean {ik['cpu_mean']:.2f} ms CPU"
        )
        print(
            f"plan + sim of one pick up: median {ps['median']:.2f} s, max {ps['max']:.2f} s "
            f"wall; median {ps['cpu_median']:.2f} s CPU"
        )
        print(f"simulation: {rt['wall']:.0f}x real time (wall), {rt['cpu']:.0f}x (CPU)")
        print(f"(1-minute load average {res['load_average']:.1f})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
