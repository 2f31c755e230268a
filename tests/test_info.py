"""`tgg info`, and the real-client check: Rerun reads the recordings as they are."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from tgg_cli.cli import app
from tgg_cli.recording import RecordingWriter
from tgg_cli.recording.synthetic import synthetic_frame
from tgg_cli.recording.types import WorldObject
from tgg_cli.scene import camera_pose, default_intrinsics

runner = CliRunner()
W, H = 32, 24


def make_recording(path: Path, n: int = 6, chunk_size: int = 4 << 20) -> Path:
    rng = np.random.default_rng(0)
    with RecordingWriter(path, chunk_size=chunk_size) as w:
        w.write_calibration(0.0, default_intrinsics(W, H))
        w.write_transform(0.0, camera_pose())
        w.write_world_model(
            0.0,
            [WorldObject("o1", "fruit", "green", "small", (0.8, 0.1, -0.12), (0.06, 0.06, 0.06))],
        )
        for i in range(n):
            c, d = synthetic_frame(i, W, H, n, rng)
            w.write_frame(i / 15.0, c, d)
            if i == 1:
                w.write_utterance(i / 15.0, "the green fruit is mine", "alice")
    return path


def test_info_json_keys(tmp_path):
    p = make_recording(tmp_path / "r.mcap")
    r = runner.invoke(app, ["info", str(p), "--json"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["frames"] == 6
    assert doc["duration_s"] == pytest.approx(5 / 15.0, abs=1e-6)
    assert doc["channels"]["/camera/color"] == {
        "schema": "foxglove.CompressedImage",
        "encoding": "protobuf",
        "count": 6,
    }
    assert doc["channels"]["/utterances"]["count"] == 1
    assert doc["utterances"] == [
        {
            "t": pytest.approx(1 / 15.0, abs=1e-6),
            "text": "the green fruit is mine",
            "speaker": "alice",
        }
    ]
    assert doc["objects"][0]["id"] == "o1" and doc["objects"][0]["class"] == "fruit"
    assert doc["fps"] == pytest.approx(15.0)


def test_info_table(tmp_path):
    p = make_recording(tmp_path / "r.mcap")
    r = runner.invoke(app, ["info", str(p)])
    assert r.exit_code == 0
    for text in (
        "/camera/depth",
        "foxglove.RawImage",
        "32x24",
        "15.00 fps",
        "the green fruit is mine",
        "o1",
        "fruit",
    ):
        assert text in r.output


def test_info_truncated_says_what_is_wrong_and_what_was_read(tmp_path):
    p = make_recording(tmp_path / "r.mcap", n=12, chunk_size=6000)
    data = p.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: len(data) // 2])
    r = runner.invoke(app, ["info", str(cut)])
    assert r.exit_code == 2
    assert "Traceback" not in r.output
    line = [ln for ln in r.output.splitlines() if ln.strip()][-1]
    assert "cut.mcap" in line and "truncated" in line and "could still read" in line
    assert "the green fruit" not in line and "1 utterance" in line
    r = runner.invoke(app, ["info", str(cut), "--json"])
    assert r.exit_code == 2
    doc = json.loads(r.stdout)
    assert 0 < doc["salvaged"]["frames"] < 12


def test_info_not_mcap_and_missing(tmp_path):
    bad = tmp_path / "x.mcap"
    bad.write_text("hello" * 20)
    r = runner.invoke(app, ["info", str(bad)])
    assert r.exit_code == 2 and "not an MCAP file" in r.output
    r = runner.invoke(app, ["info", str(tmp_path / "none.mcap")])
    assert r.exit_code == 2 and "none.mcap: no such file" in r.output


def _rerun_binary() -> str | None:
    exe = Path(sys.executable).with_name("rerun")
    return str(exe) if exe.exists() else shutil.which("rerun")


@pytest.mark.skipif(
    _rerun_binary() is None, reason="the rerun command (rerun-sdk) is not installed"
)
def test_rerun_converts_images_depth_and_pinhole(tmp_path):
    p = make_recording(tmp_path / "r.mcap", n=4)
    rrd = tmp_path / "r.rrd"
    exe = _rerun_binary()
    conv = subprocess.run(
        [exe, "mcap", "convert", str(p), "-o", str(rrd)],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert conv.returncode == 0, conv.stderr
    out = subprocess.run(
        [exe, "rrd", "print", str(rrd)], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stderr
    chunks = {}
    for line in out.stdout.splitlines():
        if line.startswith("Chunk(") and " - /" in line:
            entity = line.split(" - ")[1].strip()
            chunks.setdefault(entity, []).append(line)

    def has(entity, column, rows=None):
        return any(
            column in ln and (rows is None or f"with {rows} rows" in ln)
            for ln in chunks.get(entity, [])
        )

    assert has("/camera/color", "EncodedImage:blob", rows=4), chunks.get("/camera/color")
    assert has("/camera/depth", "Image:buffer", rows=4), chunks.get("/camera/depth")
    assert has("/camera/calibration", "Pinhole:image_from_camera")
    assert has("/tf", "Transform3D:translation")
    assert has("/utterances", "TextLog:text")
