"""Rendering a tiny corpus: recordings, labels, camera geometry, annotation, check, CLI."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest
from typer.testing import CliRunner

os.environ.setdefault("MUJOCO_GL", "egl")

from tgg_cli import scene  # noqa: E402
from tgg_cli.cli import app  # noqa: E402
from tgg_cli.corpus import build_corpus, check_corpus, load_index, load_labels  # noqa: E402
from tgg_cli.recording import Recording  # noqa: E402

SPEC = """
clips:
  - id: c1
    seed: 12
    caption: "the person slid the red fruit"
    layout: table
    objects:
      - {id: o1, kind: red-apple, at: [0.80, 0.20]}
      - {id: o2, kind: green-cup, at: [0.70, -0.20]}
    actions:
      - {action: slide, object: o1}
episodes:
  - id: tiny
    seed: 11
    objects:
      - {id: o1, kind: red-box, at: [0.80, -0.15]}
      - {id: o2, kind: green-lime, on: o1}
      - {id: o3, kind: yellow-cup, at: [0.72, 0.18], held: true}
      - {id: o4, kind: red-apple, at: [0.90, 0.25]}
    actions:
      - {action: put-down, object: o3, to: [0.70, 0.16]}
    sentences:
      - {text: "The cup I put down is mine.", after: 0, fact: mine,
         refer: {class: cup, event: put-down}}
    command:
      text: "Point at my cup."
      action: point
      refer: {fact: mine, class: cup}
    expected: {action: point, targets: [o3]}
"""


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    root = tmp_path_factory.mktemp("corpus")
    spec = root / "tiny.yaml"
    spec.write_text(SPEC)
    out = root / "out"
    index = build_corpus(out, spec=spec, progress=False)
    return out, index, spec


@pytest.mark.slow
def test_index_recording_and_annotation(built):
    out, index, _ = built
    doc = load_index(out)
    (e,) = doc["episodes"]
    assert e["expected"] == {"action": "point", "targets": ["o3"]}
    assert e["well_posed"] and e["agrees_with_spec"]
    assert {"action": "put-down", "object": "o3", "clip": 0} in e["events"]
    rec = Recording(out / e["recording"])
    assert rec.calibration() is not None and rec.calibration().width == scene.CAMERA_WIDTH
    np.testing.assert_allclose(rec.camera_pose(), scene.camera_pose(), atol=1e-6)
    world = {o.id: o for o in rec.world_model()}
    assert set(world) == {"o1", "o2", "o3", "o4"}
    assert world["o2"].on == "o1" and world["o1"].on == "table" and world["o3"].on is None
    (ann,) = rec.annotations()
    assert ann.action == "point" and ann.targets == ["o3"] and ann.episode == "tiny"
    texts = [u.text for u in rec.utterances()]
    assert texts == ["The cup I put down is mine.", "Point at my cup."]
    frames = list(rec.frames())
    assert len(frames) == e["n_frames"] == 60
    f = frames[30]
    assert f.color.shape == (240, 320, 3) and f.color.dtype == np.uint8
    assert f.depth_mm.dtype == np.uint16 and (f.depth_mm == 0).mean() < 0.2


def test_seed_clip_has_its_caption_and_action(built):
    out, _, _ = built
    (c,) = load_index(out)["clips"]
    assert c["action"] == "slide" and c["object"] == "o1" and c["caption"].endswith("red fruit")
    assert {"clip": 0, "action": "slide", "object": "o1"} in c["events"]
    (u,) = Recording(out / c["recording"]).utterances()
    assert u.speaker == "caption" and u.text == "the person slid the red fruit"
    lab = load_labels(out, "c1")
    d = lab.positions["o1"][-1] - lab.positions["o1"][0]
    assert abs(d[1]) > 0.08 and abs(d[1]) > 2 * abs(d[0])  # a slide is lateral


def test_labels_shapes_and_content(built):
    out, _, _ = built
    lab = load_labels(out, "tiny")
    n = lab.n_frames
    assert lab.object_ids == ["o1", "o2", "o3", "o4"]
    assert lab.positions["o3"].shape == (n, 3) and lab.hand.shape == (n, 3)
    # the cup ends on the table near its destination; it started held above it
    assert lab.support["o3"][-1] == "table" and lab.held[0] == "o3"
    assert np.linalg.norm(lab.positions["o3"][-1, :2] - [0.70, 0.16]) < 0.03
    top = scene.TABLE_TOP_Z + 0.095 / 2
    assert abs(lab.positions["o3"][-1, 2] - top) < 0.01
    # the hand holds the cup in view at the start and is gone (NaN) once it has retreated
    assert np.isfinite(lab.hand[0]).all() and np.isnan(lab.hand[-1]).all()
    assert np.isnan(lab.boxes["hand"][-1]).all() and np.isfinite(lab.boxes["hand"][0]).all()
    assert 0.0 <= lab.visible_fraction["o1"].min() and lab.visible_fraction["o1"].max() <= 1.0
    assert lab.segmentation(0) is not None and lab.segmentation(1) is None
    ids = lab.seg_ids
    seg = lab.segmentation(0)
    cup = next(k for k, v in ids.items() if v.get("object") == "o3")
    assert ids[cup]["class"] == "cup" and ids[cup]["colour"] == "yellow"
    assert (seg == cup).sum() > 50


def test_camera_matches_the_pinhole_the_recording_carries(built):
    """Project the box's top centre with K and the pose; back-project the depth there."""
    out, _, _ = built
    lab = load_labels(out, "tiny")
    rec = Recording(out / "episodes/tiny.mcap")
    K = rec.calibration().K
    T = rec.camera_pose()
    f = 0
    seg = lab.segmentation(f)
    box_id = next(k for k, v in lab.seg_ids.items() if v.get("object") == "o1")
    p = lab.positions["o1"][f]
    top = p + [0.03, 0.05, lab.extents["o1"][2] / 2]  # a point on the box's top face
    c = np.linalg.inv(T) @ np.append(top, 1.0)
    u, v = (K @ c[:3])[:2] / c[2]
    ui, vi = int(round(u)), int(round(v))
    assert seg[vi, ui] == box_id
    depth = next(iter(rec.frames())).depth_mm.astype(float) / 1000.0
    win = depth[vi - 2 : vi + 3, ui - 2 : ui + 3]
    z = np.median(win[win > 0])
    assert abs(z - c[2]) < 0.012  # disparity steps are ~3 mm here, noise a few mm
    back = T @ np.append(np.linalg.inv(K) @ [u, v, 1.0] * z, 1.0)
    np.testing.assert_allclose(back[:3], top, atol=0.015)


def test_check_confirms_and_detects_a_wrong_annotation(built, tmp_path):
    out, _, _ = built
    assert check_corpus(out)["ok"]
    import shutil

    bad = tmp_path / "bad"
    shutil.copytree(out, bad)
    doc = json.loads((bad / "index.json").read_text())
    doc["episodes"][0]["spec"]["command"]["refer"] = {"class": "box", "size": "large"}
    (bad / "index.json").write_text(json.dumps(doc))
    rep = check_corpus(bad)
    assert not rep["ok"] and "o1" in rep["problems"][0]
    r = CliRunner().invoke(app, ["corpus", "check", str(bad)])
    assert r.exit_code == 1


def test_same_seed_same_recording_and_reuse(built, tmp_path):
    out, _, spec = built
    again = build_corpus(tmp_path / "again", spec=spec, progress=False, clips=0)
    a, b = load_labels(out, "tiny"), load_labels(again.parent, "tiny")
    np.testing.assert_allclose(a.positions["o3"], b.positions["o3"], atol=1e-9)
    np.testing.assert_array_equal(a.seg, b.seg)
    # building into the same folder again keeps the unchanged recording
    build_corpus(tmp_path / "again", spec=spec, progress=False)
    assert load_index(tmp_path / "again")["figures"]["reused"] == 1


def test_cli_build_json(tmp_path, built):
    _, _, spec = built
    r = CliRunner().invoke(
        app,
        [
            "corpus",
            "build",
            "--spec",
            str(spec),
            "-o",
            str(tmp_path / "c"),
            "--max-frames",
            "8",
            "--json",
        ],
    )
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["recordings"] == 2 and doc["frames"] == 16


@pytest.mark.slow
def test_reuse_only_when_the_frame_count_matches(tmp_path, built):
    """A full build over a --max-frames build renders again; the same cut is reused."""
    _, _, spec = built
    out = tmp_path / "c"
    build_corpus(out, spec=spec, progress=False, clips=0, max_frames=6)
    build_corpus(out, spec=spec, progress=False, clips=0, max_frames=6)
    assert load_index(out)["figures"]["reused"] == 1  # same settings: kept
    build_corpus(out, spec=spec, progress=False, clips=0)
    doc = load_index(out)
    assert doc["figures"]["reused"] == 0 and doc["max_frames"] is None
    assert (
        doc["episodes"][0]["n_frames"] == Recording(out / "episodes" / "tiny.mcap").n_frames() > 6
    )
    # an index of an older build (no max_frames key) whose recording was cut short
    doc["episodes"][0]["n_frames"] = 6
    del doc["max_frames"]
    (out / "index.json").write_text(json.dumps(doc))
    build_corpus(out, spec=spec, progress=False, clips=0)
    assert load_index(out)["figures"]["reused"] == 0
