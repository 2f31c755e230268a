"""Ingest and read-back speed, and peak memory, of the recording layer (issue 2).

    python benchmarks/ingest.py            # 640x480: 300-frame speed runs + 10,000-frame memory runs
    python benchmarks/ingest.py --quick    # smaller, under a minute
    python benchmarks/ingest.py --json     # one JSON document: ingest_fps, read_fps, peak_rss_mb, ...

Each phase runs in its own child process pinned to one CPU core (``sched_setaffinity``,
``cv2.setNumThreads(1)``), so its peak RSS is its own and the figures are one core's.
``*_fps`` are frames per CPU-second of that child (the machine is shared, so wall time
mostly measures the neighbours); ``*_fps_wall`` are given too.

The source is a TUM-style folder of 640x480 PNGs (depth at 5000 units per metre) with
textured, noisy colour so that PNG decoding costs what it costs on real TUM data
(the source's PNG sizes are printed with the results).  Its PNGs are written as
cv2.imwrite writes them (every row Sub-filtered); ``ingest_fps_adaptive_filters`` is
the same ingest from PNGs with libpng's adaptive row filters (Paeth/Average rows take
ingest's slower decoding path).  For the 10,000-frame runs rgb.txt/depth.txt list the
same 30 image files over and over at increasing times, which is valid TUM and keeps the
benchmark's disk use small; every frame is still decoded and encoded.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

TARGETS = {"ingest_fps": 100.0, "read_fps": 300.0, "peak_rss_mb": 300.0}


def make_source(
    folder: Path,
    n_frames: int,
    n_files: int,
    width: int,
    height: int,
    seed: int = 0,
    png_filter: str = "opencv",
) -> dict:
    """TUM-style folder with ``n_frames`` entries cycling over ``n_files`` image pairs.

    png_filter : "opencv" = what cv2.imwrite writes by default (every row Sub-filtered, as
                 OpenCV has always written PNGs); "adaptive" = libpng's per-row choice among
                 all five filters (mostly Paeth/Average on natural images), which ingest's
                 fast decoder hands to libpng instead of unfiltering itself
    """
    import cv2
    import numpy as np

    from tgg_cli.atomic import atomic_path, write_text_atomic

    rng = np.random.default_rng(seed)
    (folder / "rgb").mkdir(parents=True, exist_ok=True)
    (folder / "depth").mkdir(parents=True, exist_ok=True)
    yy, xx = np.mgrid[0:height, 0:width].astype(np.float32)
    sizes = []
    for k in range(n_files):
        base = np.stack(
            [
                120 + 60 * np.sin(xx / 23.0 + k * 0.2) * np.cos(yy / 31.0),
                110 + 50 * np.sin((xx + yy) / 17.0 - k * 0.1),
                90 + 40 * np.cos(xx / 41.0) * np.sin(yy / 13.0 + k * 0.3),
            ],
            axis=-1,
        )
        x0 = int((width - 120) * k / max(1, n_files - 1))
        base[200:300, x0 : x0 + 120] = (200, 40, 40)
        # sensor noise (~3 grey levels), slightly blurred like a Kinect's colour camera
        color = cv2.GaussianBlur(
            np.clip(base + rng.normal(0, 6, base.shape), 0, 255).astype(np.uint8), (3, 3), 0
        )
        color = np.clip(color + rng.normal(0, 2.5, base.shape), 0, 255).astype(np.uint8)
        depth_m = 1.6 - yy * (0.7 / height) + 0.01 * np.sin(xx / 9.0)
        depth_m[200:300, x0 : x0 + 120] -= 0.08
        # OpenNI gives whole millimetres with ~2 mm noise; TUM stores mm * 5
        mm = np.rint(depth_m * 1000 + rng.normal(0, 2.0, depth_m.shape))
        raw = np.clip(mm * 5, 0, 65535).astype(np.uint16)
        raw[:, :8] = 0
        params = (
            [] if png_filter == "opencv" else [cv2.IMWRITE_PNG_FILTER, cv2.IMWRITE_PNG_ALL_FILTERS]
        )
        for name, img in (
            (f"rgb/{k:04d}.png", cv2.cvtColor(color, cv2.COLOR_RGB2BGR)),
            (f"depth/{k:04d}.png", raw),
        ):
            with atomic_path(folder / name) as tmp:
                cv2.imwrite(str(tmp), img, params)
        sizes.append(
            (
                (folder / f"rgb/{k:04d}.png").stat().st_size,
                (folder / f"depth/{k:04d}.png").stat().st_size,
            )
        )
    t0 = 1305031102.0
    rgb = ["# timestamp filename"] + [
        f"{t0 + i / 30:.6f} rgb/{i % n_files:04d}.png" for i in range(n_frames)
    ]
    dep = ["# timestamp filename"] + [
        f"{t0 + i / 30 + 0.004:.6f} depth/{i % n_files:04d}.png" for i in range(n_frames)
    ]
    write_text_atomic(folder / "rgb.txt", "\n".join(rgb) + "\n")
    write_text_atomic(folder / "depth.txt", "\n".join(dep) + "\n")
    return {
        "color_png_kb": round(sum(s[0] for s in sizes) / len(sizes) / 1e3, 1),
        "depth_png_kb": round(sum(s[1] for s in sizes) / len(sizes) / 1e3, 1),
    }


def peak_rss_mb() -> float:
    """This process's peak resident set (VmHWM; ru_maxrss would include the parent's
    peak, which Linux carries over fork and exec)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def _pin() -> None:
    import cv2

    cv2.setNumThreads(1)
    if hasattr(os, "sched_setaffinity"):
        cpus = sorted(os.sched_getaffinity(0))
        os.sched_setaffinity(0, {cpus[-1]})


def phase_ingest(source: Path, out: Path, png: bool = False, workers: int = 1) -> dict:
    if workers == 1:
        _pin()
    from tgg_cli.recording.ingest import IngestConfig, ingest

    c0, w0 = time.process_time(), time.perf_counter()
    s = ingest(
        source,
        out,
        IngestConfig(force=True, intrinsics="525,525,319.5,239.5", png=png, workers=workers),
    )
    cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    n = s["frames"]
    return {
        "frames": n,
        "cpu_s": cpu,
        "wall_s": wall,
        "fps": n / cpu,
        "fps_wall": n / wall,
        "mb_per_frame": out.stat().st_size / n / 1e6,
        "peak_rss_mb": peak_rss_mb(),
    }


def phase_read(rec_path: Path) -> dict:
    _pin()
    from tgg_cli.recording import Recording

    c0, w0 = time.process_time(), time.perf_counter()
    rec = Recording(rec_path)
    n = 0
    checksum = 0
    for f in rec.frames():
        checksum += int(f.color[240, 320, 0]) + int(f.depth_mm[240, 320])
        n += 1
    cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    return {
        "frames": n,
        "cpu_s": cpu,
        "wall_s": wall,
        "fps": n / cpu,
        "fps_wall": n / wall,
        "checksum": checksum,
        "peak_rss_mb": peak_rss_mb(),
    }


def _child(phase: str, *paths: Path, png: bool = False, workers: int = 1) -> dict:
    cmd = [sys.executable, __file__, "--phase", phase, *map(str, paths), "--workers", str(workers)]
    if png:
        cmd.append("--png")
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"{phase} phase failed:\n{r.stderr}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def _png_decoder() -> str:
    """Which PNG decoder ingest uses here (the fast one needs the isal package)."""
    from tgg_cli.recording import png

    return "isal+numpy (libpng for Average/Paeth rows)" if png.available() else "opencv"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller runs, under a minute")
    ap.add_argument("--json", action="store_true", help="print one JSON document")
    ap.add_argument("--phase", help=argparse.SUPPRESS)
    ap.add_argument("paths", nargs="*", help=argparse.SUPPRESS)
    ap.add_argument("--png", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--workers", type=int, default=1, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.phase == "ingest":
        print(
            json.dumps(
                phase_ingest(Path(args.paths[0]), Path(args.paths[1]), args.png, args.workers)
            )
        )
        return
    if args.phase == "read":
        print(json.dumps(phase_read(Path(args.paths[0]))))
        return

    speed_n = 60 if args.quick else 300
    memory_n = 500 if args.quick else 10_000
    log = (lambda *a: print(*a, file=sys.stderr)) if args.json else print
    with tempfile.TemporaryDirectory(prefix="tgg-bench-") as tmp:
        tmp = Path(tmp)
        log(f"making a {speed_n}-frame 640x480 TUM-style folder ...")
        png = make_source(tmp / "speed", speed_n, 30 if args.quick else 100, 640, 480)
        make_source(tmp / "memory", memory_n, 30, 640, 480, seed=1)
        png_adaptive = make_source(
            tmp / "adaptive", speed_n, 30, 640, 480, seed=2, png_filter="adaptive"
        )
        runs = {}
        for name, n in (("speed", speed_n), ("memory", memory_n)):
            log(f"ingest {n} frames ...")
            ing = _child("ingest", tmp / name, tmp / f"{name}.mcap")
            log(f"read {n} frames back ...")
            rd = _child("read", tmp / f"{name}.mcap")
            runs[name] = {"ingest": ing, "read": rd}
            os.remove(tmp / f"{name}.mcap")
        log(f"ingest {speed_n} frames whose PNGs use libpng's adaptive row filters ...")
        adaptive_run = _child("ingest", tmp / "adaptive", tmp / "adaptive.mcap")
        log(f"ingest {speed_n} frames with --png (colour PNGs stored as they are) ...")
        png_run = _child("ingest", tmp / "speed", tmp / "png.mcap", png=True)
        log(f"read {speed_n} PNG frames back ...")
        png_read = _child("read", tmp / "png.mcap")
        log(f"ingest {speed_n} frames with --workers 2 (two cores, wall time) ...")
        workers_run = _child("ingest", tmp / "speed", tmp / "w.mcap", workers=2)
    speed, memory = runs["speed"], runs["memory"]
    doc = {
        "ingest_fps": round(speed["ingest"]["fps"], 1),
        "read_fps": round(speed["read"]["fps"], 1),
        "peak_rss_mb": round(
            max(memory["ingest"]["peak_rss_mb"], memory["read"]["peak_rss_mb"]), 1
        ),
        "ingest_fps_wall": round(speed["ingest"]["fps_wall"], 1),
        "read_fps_wall": round(speed["read"]["fps_wall"], 1),
        "ingest_fps_adaptive_filters": round(adaptive_run["fps"], 1),
        "ingest_fps_png": round(png_run["fps"], 1),
        "read_fps_png": round(png_read["fps"], 1),
        "ingest_fps_wall_workers2": round(workers_run["fps_wall"], 1),
        "speed_frames": speed_n,
        "memory_frames": memory_n,
        "ingest_peak_rss_mb": {
            "speed": round(speed["ingest"]["peak_rss_mb"], 1),
            "memory": round(memory["ingest"]["peak_rss_mb"], 1),
        },
        "read_peak_rss_mb": {
            "speed": round(speed["read"]["peak_rss_mb"], 1),
            "memory": round(memory["read"]["peak_rss_mb"], 1),
        },
        "recording_mb_per_frame": round(speed["ingest"]["mb_per_frame"], 3),
        "source_png_kb": png,
        "source_png_kb_adaptive_filters": png_adaptive,
        "frame_size": [640, 480],
        "targets": TARGETS,
        "quick": bool(args.quick),
        "png_decoder": _png_decoder(),
    }
    doc["meets_targets"] = (
        doc["ingest_fps"] >= TARGETS["ingest_fps"]
        and doc["read_fps"] >= TARGETS["read_fps"]
        and doc["peak_rss_mb"] < TARGETS["peak_rss_mb"]
    )
    if args.json:
        print(json.dumps(doc, indent=2))
        return
    print()
    print(f"{'':28}{'measured':>12}{'target':>10}")
    print(
        f"{'ingest  [frames/cpu-s]':28}{doc['ingest_fps']:>12.1f}{'>= 100':>10}   "
        f"(wall {doc['ingest_fps_wall']:.1f}, {speed_n} frames)"
    )
    print(
        f"{'read    [frames/cpu-s]':28}{doc['read_fps']:>12.1f}{'>= 300':>10}   "
        f"(wall {doc['read_fps_wall']:.1f}, {speed_n} frames)"
    )
    print(
        f"{'peak RSS [MB]':28}{doc['peak_rss_mb']:>12.1f}{'< 300':>10}   "
        f"(ingest {doc['ingest_peak_rss_mb']['memory']}, read "
        f"{doc['read_peak_rss_mb']['memory']} at {memory_n} frames; ingest "
        f"{doc['ingest_peak_rss_mb']['speed']}, read {doc['read_peak_rss_mb']['speed']} at "
        f"{speed_n})"
    )
    print(
        f"{'ingest, adaptive-filter PNGs':28}{doc['ingest_fps_adaptive_filters']:>12.1f}{'':>10}   "
        f"(source PNGs {png_adaptive['color_png_kb']} kB colour, "
        f"{png_adaptive['depth_png_kb']} kB depth)"
    )
    print(
        f"{'ingest --png [frames/cpu-s]':28}{doc['ingest_fps_png']:>12.1f}{'':>10}   "
        f"(read back {doc['read_fps_png']:.1f} frames/cpu-s)"
    )
    print(
        f"{'ingest --workers 2 [fr/s]':28}{doc['ingest_fps_wall_workers2']:>12.1f}{'':>10}   "
        f"(wall time, 2 threads, shared machine)"
    )
    print(
        f"recording size {doc['recording_mb_per_frame'] * 1e3:.0f} kB/frame; source PNGs "
        f"{png['color_png_kb']} kB colour, {png['depth_png_kb']} kB depth"
    )
    print(f"PNG decoder: {doc['png_decoder']}")
    print("meets targets:", "yes" if doc["meets_targets"] else "NO")


if __name__ == "__main__":
    main()
