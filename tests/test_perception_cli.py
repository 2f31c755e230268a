"""`tgg detect` on a tiny synthetic recording, with the shipped detector model."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from tgg_cli.cli import app
from tgg_cli.perception import detect_recording
from tgg_cli.perception.synthetic import render, standing
from tgg_cli.recording import Recording, RecordingWriter
from tgg_cli.scene import camera_pose, default_intrinsics

runner = CliRunner()
K = default_intrinsics(160, 120)


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    path = tmp_path_factory.mktemp("rec") / "tiny.mcap"
    objs = [
        standing("sphere", 0.70, 0.15, (0.08, 0.08, 0.08), "red"),
        standing("box", 0.88, -0.1, (0.16, 0.21, 0.06), "yellow"),
    ]
    with RecordingWriter(path, png=True) as w:
        w.write_calibration(0.0, K)
        w.write_transform(0.0, camera_pose())
        for i in range(3):
            color, depth, _ = render(objs, K, camera_pose(), seed=i)
            w.write_frame(i / 15.0, color, depth)
    return path


def test_detect_json_document(recording):
    r = runner.invoke(app, ["detect", str(recording), "--json"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert len(doc["frames"]) == 3
    assert [f["t"] for f in doc["frames"]] == pytest.approx([0, 1 / 15, 2 / 15], abs=1e-6)
    for f in doc["frames"]:
        for d in f["detections"]:
            assert set(d) == {"box", "class", "colour", "size", "centre", "extent", "score"}
            assert len(d["box"]) == 4 and len(d["centre"]) == 3
            assert abs(sum(d["class"].values()) - 1) < 1e-6


def test_cache_writes_a_new_recording_that_later_runs_reuse(recording, tmp_path):
    out = tmp_path / "with_dets.mcap"
    r = runner.invoke(app, ["detect", str(recording), "--cache", "-o", str(out)])
    assert r.exit_code == 0, r.output
    rec = Recording(out)
    cached = rec.detections()
    assert cached is not None and len(cached) == 3
    fresh = detect_recording(Recording(recording))
    assert [f.to_json() for f in cached] == [f.to_json() for f in fresh]
    # the cache is read back, not recomputed (a detector is not even loaded)
    assert [f.to_json() for f in detect_recording(rec, detector=object())] == [
        f.to_json() for f in cached
    ]
    again = runner.invoke(app, ["detect", str(recording), "--cache", "-o", str(out)])
    assert again.exit_code == 2 and "exists" in again.output


def test_bad_inputs_exit_2_without_traceback(tmp_path):
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not an mcap file at all")
    r = runner.invoke(app, ["detect", str(junk)])
    assert r.exit_code == 2 and "Traceback" not in r.output
    r = runner.invoke(app, ["detect", str(tmp_path / "missing.mcap")])
    assert r.exit_code == 2
    r = runner.invoke(app, ["detect", str(junk), "-o", str(tmp_path / "x.mcap")])
    assert r.exit_code == 2
    assert not (tmp_path / "x.mcap").exists()


def test_frames_without_depth_warn_once(tmp_path):
    path = tmp_path / "rgb_only.mcap"
    color, _, _ = render(
        [standing("box", 0.8, 0.0, (0.16, 0.21, 0.06), "red")], K, camera_pose(), seed=0
    )
    with RecordingWriter(path, png=True) as w:
        w.write_calibration(0.0, K)
        w.write_transform(0.0, camera_pose())
        for i in range(2):
            w.write_frame(i / 15.0, color, None)
    r = runner.invoke(app, ["detect", str(path), "--json"])
    assert r.exit_code == 0, r.output
    assert r.stderr.count("no depth") == 1
    frames = json.loads(r.stdout)["frames"]
    assert len(frames) == 2
    for d in frames[0]["detections"]:
        assert np.isfinite(d["centre"]).all()
