"""Training the detector from several corpus folders (the can scenes beside the corpus).

Two tiny MuJoCo-rendered folders (a few frames each): one with cans, one without.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from tgg_cli.cli import app
from tgg_cli.errors import InputError
from tgg_cli.perception import Detector
from tgg_cli.perception.corpus_frames import split_of
from tgg_cli.perception.training import CANS_SPEC, ensure_can_scenes, train_detector
from tgg_cli.perception.windows import box_iou

FRAMES = 6


def _episode(eid: str, seed: int, objects: list[dict], refer: dict) -> dict:
    return {
        "id": eid,
        "seed": seed,
        "objects": objects,
        "actions": [{"action": "slide", "object": objects[-1]["id"]}],
        "command": {"text": "Point at the box.", "action": "point", "refer": refer},
    }


def _build(root, name: str, episodes: list[dict]):
    from tgg_cli.corpus.build import build_corpus

    spec = root / f"{name}.yaml"
    spec.write_text(yaml.safe_dump({"episodes": episodes}))
    out = root / name
    build_corpus(out, spec=spec, max_frames=FRAMES, progress=False)
    return out


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    root = tmp_path_factory.mktemp("corpora")
    cans = _build(
        root,
        "cans",
        [
            _episode(
                "cana",
                1,
                [
                    {"id": "o1", "kind": "red-can", "at": [0.72, 0.12]},
                    {"id": "o2", "kind": "green-cup", "at": [0.70, -0.14]},
                    {"id": "o3", "kind": "yellow-box", "at": [0.88, 0.05]},
                ],
                {"class": "box"},
            ),
            _episode(
                "canb",
                2,
                [
                    {"id": "o1", "kind": "yellow-can", "at": [0.84, -0.18]},
                    {"id": "o2", "kind": "red-apple", "at": [0.68, 0.20]},
                    {"id": "o3", "kind": "red-box", "at": [0.80, 0.16]},
                ],
                {"class": "box"},
            ),
        ],
    )
    plain = _build(
        root,
        "plain",
        [
            _episode(
                "cupa",
                3,
                [
                    {"id": "o1", "kind": "yellow-cup", "at": [0.72, 0.12]},
                    {"id": "o2", "kind": "green-lime", "at": [0.70, -0.14]},
                    {"id": "o3", "kind": "red-box", "at": [0.86, -0.02]},
                ],
                {"class": "box"},
            ),
            _episode(
                "cupb",
                4,
                [
                    {"id": "o1", "kind": "red-cup", "at": [0.84, -0.18]},
                    {"id": "o2", "kind": "yellow-lemon", "at": [0.68, 0.20]},
                    {"id": "o3", "kind": "green-box", "at": [0.80, 0.16]},
                ],
                {"class": "box"},
            ),
        ],
    )
    assert all(split_of(i) == "train" for i in ("cana", "canb", "cupa", "cupb"))
    return cans, plain


def _info(path):
    return json.loads(path.read_text())["training"]


def test_several_folders_teach_the_can_class(folders, tmp_path):
    cans, plain = folders
    both = train_detector([plain, cans], out=tmp_path / "both.json", seed=0)
    info = _info(both)
    assert info["corpus"] == [str(plain), str(cans)]
    assert info["episodes"] == 4
    # the calibration split is drawn per folder: one episode of each is held out
    assert info["calibration_episodes"] == 2
    # small folders are read every 2nd frame
    assert set(info["frame_stride"].values()) == {2}
    assert info["frames"] == 4 * FRAMES // 2
    assert "class:can" not in info["untrained_heads"]["rgbd"]
    assert "object:can" not in info["untrained_heads"]["rgbd"]
    Detector.load(both)  # the model format is unchanged

    only_plain = _info(train_detector(str(plain), out=tmp_path / "plain.json", seed=0))
    assert only_plain["corpus"] == [str(plain)]
    assert "class:can" in only_plain["untrained_heads"]["rgbd"]


def test_training_on_several_folders_is_deterministic(folders, tmp_path):
    cans, plain = folders
    a = train_detector([plain, cans], out=tmp_path / "a.json", seed=3)
    b = train_detector([plain, cans], out=tmp_path / "b.json", seed=3)
    assert a.read_text() == b.read_text()


def test_bad_folder_lists_are_refused(folders, tmp_path):
    cans, plain = folders
    with pytest.raises(InputError, match="twice"):
        train_detector([cans, cans], out=tmp_path / "x.json")
    with pytest.raises(InputError, match="no such corpus"):
        train_detector([plain, tmp_path / "missing"], out=tmp_path / "x.json")
    with pytest.raises(InputError):
        train_detector([], out=tmp_path / "x.json")
    assert not (tmp_path / "x.json").exists()
    with pytest.raises(InputError, match="spec"):
        ensure_can_scenes(tmp_path / "nowhere", spec=tmp_path / "none.yaml")


def test_cli_takes_several_folders_and_rejects_bad_ones(folders, tmp_path):
    cans, plain = folders
    r = CliRunner().invoke(
        app, ["train", "detector", str(plain), str(cans), "-o", str(tmp_path / "m.json")]
    )
    assert r.exit_code == 0, r.output
    assert _info(tmp_path / "m.json")["corpus"] == [str(plain), str(cans)]
    r = CliRunner().invoke(
        app, ["train", "detector", str(tmp_path / "missing"), "-o", str(tmp_path / "n.json")]
    )
    assert r.exit_code == 2
    assert "Traceback" not in r.output
    assert not (tmp_path / "n.json").exists()


def test_can_scene_spec_is_valid_and_has_every_can():
    from tgg_cli.corpus.catalogue import CATALOGUE
    from tgg_cli.corpus.spec import load_spec

    _, eps = load_spec(CANS_SPEC)
    assert 16 <= len(eps) <= 24
    kinds = {o.kind for e in eps for o in e.objects}
    assert {k for k, v in CATALOGUE.items() if v.cls == "can"} <= kinds
    assert {"red-cup", "green-cup", "yellow-cup"} <= kinds
    # the hand acts on a can in some episodes (occlusion), and both splits hold cans
    can_ids = {(e.id, o.id) for e in eps for o in e.objects if CATALOGUE[o.kind].cls == "can"}
    assert any((e.id, a.object) in can_ids for e in eps for a in e.actions)
    assert {split_of(e.id) for e in eps} == {"train", "test"}


def test_shipped_model_knows_cans(folders):
    """The shipped model was trained with the can scenes: its can heads are trained, a
    rendered can is called a can, cups and boxes stay right and get next to no P(can)."""
    from tgg_cli.corpus.labels import Labels
    from tgg_cli.recording import Recording

    det = Detector.load()
    assert "class:can" not in det.info["untrained_heads"]["rgbd"]
    cans, _ = folders
    called, p_can = {}, {}
    for eid in ("cana", "canb"):
        lab = Labels.load(cans / "labels" / f"{eid}.npz")
        rec = Recording(cans / "episodes" / f"{eid}.mcap")
        fr = next(iter(rec.frames()))
        dets = det.detect(fr.color, fr.depth_mm, rec.calibration(), rec.camera_pose())
        boxes = np.array([d.box for d in dets], float)
        for v in lab.seg_ids.values():
            oid = v.get("object")
            if not oid:
                continue
            iou = box_iou(boxes, lab.boxes[oid][0][None].astype(float))[:, 0]
            if iou.max() < 0.5:
                continue
            best = dets[int(iou.argmax())]
            called[(eid, v["kind"])] = max(best.cls, key=best.cls.get)
            p_can[(eid, v["kind"])] = best.cls["can"]
    # with the lid cues (a can's bright closed top, a cup's shaded inside) the cans are
    # called cans (held-out can class accuracy 0.84, docs/perception.md)
    assert called[("cana", "red-can")] == called[("canb", "yellow-can")] == "can"
    assert p_can[("cana", "red-can")] >= 0.5 and p_can[("canb", "yellow-can")] >= 0.5
    assert called[("cana", "green-cup")] == "cup"
    assert called[("cana", "yellow-box")] == called[("canb", "red-box")] == "box"
    assert max(p for (e, k), p in p_can.items() if not k.endswith("-can")) < 0.1


def test_svm_sample_weight_zero_drops_a_window_and_class_weights_balance():
    from tgg_cli.perception.svm import LinearSVM
    from tgg_cli.perception.training import _class_weights

    rng = np.random.default_rng(7)
    X = np.vstack([rng.normal(-1, 1, (40, 3)), rng.normal(1, 1, (40, 3)), [[5.0, 5.0, 5.0]]])
    y = np.r_[np.zeros(40, bool), np.ones(40, bool), False]  # one wild negative
    w = np.r_[np.ones(80), 0.0]
    a = LinearSVM().fit(X, y, sample_weight=w)
    b = LinearSVM().fit(X[:80], y[:80])
    np.testing.assert_allclose(a.coef_, b.coef_, atol=1e-4)
    c = LinearSVM().fit(X, y)
    assert not np.allclose(c.coef_, b.coef_, atol=1e-3)
    with pytest.raises(InputError):
        LinearSVM().fit(X, y, sample_weight=-w)
    cw = _class_weights(np.array(["cup"] * 30 + ["can"] * 3 + ["box"] * 7, object))
    totals = {
        k: cw[np.array(["cup"] * 30 + ["can"] * 3 + ["box"] * 7) == k].sum()
        for k in ("cup", "can", "box")
    }
    np.testing.assert_allclose(list(totals.values()), [40 / 3] * 3)


def test_lid_cues_are_left_out_of_objectness_only():
    """The shipped model's objectness heads give the lid cues weight 0 (property_only);
    the class heads use them (a can's lid is brighter than a cup's inside)."""
    from tgg_cli.perception.features import LID_NAMES

    det = Detector.load()
    hs = det.heads["rgbd"]
    cols = [hs.feature_names.index(n) for n in LID_NAMES]
    assert det.info["property_only"] == list(LID_NAMES)
    for i, name in enumerate(hs.names_):
        w = hs.W_[cols, i]
        if name.startswith("object:"):
            assert np.all(w == 0.0), name
    can = hs.names_.index("class:can")
    cup = hs.names_.index("class:cup")
    lid = hs.feature_names.index("lid_v")
    assert hs.W_[lid, can] > 0 > hs.W_[lid, cup]
