"""tgg_cli.viz: build a small Rerun log, save it, read it back with rerun's own tools."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tgg_cli.errors import InputError, TggError
from tgg_cli.recording.types import Detection, WorldObject
from tgg_cli.scene import camera_pose, default_intrinsics
from tgg_cli.viz import RerunLog, detection_label, layout_grounding_graph
from tgg_cli.viz.collada import read_collada, simplify
from tgg_cli.viz.grounding_graph import FALSE_COLOUR, TRUE_COLOUR
from tgg_cli.viz.rerun_log import rrd_column, rrd_entity_paths

SEED = 7

GRAPH = {
    "phrases": [
        {"id": "p0", "kind": "VP", "words": "pick up", "children": ["p1"]},
        {"id": "p1", "kind": "NP", "words": "the red cup"},
    ],
    "candidates": [
        {"phrase": "p0", "symbol": "pick-up", "p": 0.91, "true": True},
        {"phrase": "p0", "symbol": "point", "p": 0.05, "true": False},
        {"phrase": "p1", "symbol": "o1", "p": 0.97, "true": True},
        {"phrase": "p1", "symbol": "o2", "p": 0.02, "true": False},
    ],
}

STL = """solid tri
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 0.05 0 0
  vertex 0 0.05 0
 endloop
endfacet
endsolid tri
"""

OBJ = "v 0 0 0\nv 0.04 0 0\nv 0 0.04 0\nv 0 0 0.04\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n"

# a 1 x 1 (cm) quad plus a triangle, in centimetres, translated by (10, 0, 0) cm
DAE = """<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_effects><effect id="red-effect"><profile_COMMON><technique sid="common"><phong>
    <diffuse><color sid="diffuse">1 0 0 1</color></diffuse>
  </phong></technique></profile_COMMON></effect></library_effects>
  <library_materials><material id="red"><instance_effect url="#red-effect"/></material></library_materials>
  <library_geometries><geometry id="g"><mesh>
    <source id="g-pos"><float_array id="g-pos-array" count="15">0 0 0 1 0 0 1 1 0 0 1 0 0 0 1</float_array>
      <technique_common><accessor source="#g-pos-array" count="5" stride="3"/></technique_common></source>
    <source id="g-nrm"><float_array id="g-nrm-array" count="3">0 0 1</float_array>
      <technique_common><accessor source="#g-nrm-array" count="1" stride="3"/></technique_common></source>
    <vertices id="g-vtx"><input semantic="POSITION" source="#g-pos"/></vertices>
    <polylist material="red" count="2">
      <input semantic="VERTEX" source="#g-vtx" offset="0"/>
      <input semantic="NORMAL" source="#g-nrm" offset="1"/>
      <vcount>4 3</vcount>
      <p>0 0 1 0 2 0 3 0 0 0 1 0 4 0</p>
    </polylist>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="n"><translate>10 0 0</translate><instance_geometry url="#g"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"""


def _detection(box, cls, colour, centre, score) -> Detection:
    return Detection(
        box=box,
        cls=cls,
        colour=colour,
        size={"small": 0.6, "large": 0.4},
        centre=centre,
        extent=(0.06, 0.06, 0.1),
        score=score,
    )


def _objects() -> list[WorldObject]:
    return [
        WorldObject("o1", "cup", "red", "small", (0.80, 0.05, -0.10), (0.07, 0.07, 0.10)),
        WorldObject("o2", "box", "green", "large", (0.70, -0.20, -0.08), (0.12, 0.08, 0.14)),
    ]


def _link_poses(q_row, joint_names):
    """A 2-link arm: link0 turns about z by q[0], link1 sits 0.3 m along link0's x."""
    a = float(q_row[list(joint_names).index("j0")])
    T0 = np.eye(4)
    T0[:3, :3] = [[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]]
    T1 = T0.copy()
    T1[:3, 3] = T0[:3, :3] @ [0.3, 0.0, 0.0]
    return {"link0": T0, "link1": T1, "no_mesh_link": np.eye(4)}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    print(f"seed={SEED}")
    rng = np.random.default_rng(SEED)
    tmp = tmp_path_factory.mktemp("viz")
    (tmp / "link0.stl").write_text(STL)
    (tmp / "link1.obj").write_text(OBJ)
    (tmp / "link1.dae").write_text(DAE)
    (tmp / "weird.ply").write_text("ply\n")
    log = RerunLog(app_id="tgg-test", recording_id="test-rec")
    K = default_intrinsics(64, 48)
    log.log_camera(K, camera_pose())
    log.log_scene()
    dets = [
        _detection(
            (2, 3, 20, 30),
            {"cup": 0.9, "hand": 0.1},
            {"red": 0.8, "green": 0.2},
            (0.8, 0.05, -0.1),
            0.93,
        ),
        _detection(
            (30, 5, 50, 40),
            {"hand": 0.8, "box": 0.2},
            {"yellow": 0.5, "red": 0.5},
            (0.9, 0.0, 0.0),
            0.71,
        ),
    ]
    for i in range(3):
        t = i / 15.0
        log.log_frame(
            t,
            rng.integers(0, 256, (48, 64, 3), dtype=np.uint8),
            rng.integers(0, 3000, (48, 64)).astype(np.uint16),
        )
        log.log_detections(t, dets)
    objects = _objects()
    log.log_world(objects)
    log.log_tracks({"x": [(i / 15.0, (0.8, 0.05 + 0.01 * i, -0.1)) for i in range(3)]}, t=1.0)
    log.log_utterance(1.0, "person", "Pick up the red cup.")
    log.log_parse(1.0, ["imperative: PickUp(x) ∧ Cup(x) ∧ Red(x)"])
    log.log_grounding_graph(1.0, GRAPH)
    log.log_facts(0.5, {"snack": {"o1": 0.7, "o2": 0.5}})
    log.log_facts(1.0, {"snack": {"o1": 0.9, "o2": 0.2}})
    log.log_target(1.0, ["o1"], objects, action="pick-up")
    meshes = [
        ("link0", tmp / "link0.stl", np.eye(4)),
        ("link1", tmp / "link1.obj", np.eye(4)),
        ("link1", tmp / "link1.dae", np.eye(4)),
        ("link1", tmp / "weird.ply", np.eye(4)),
    ]
    times = np.linspace(0.0, 2.0, 41)  # 20 Hz plan, 2 s
    q = np.linspace(0.0, 1.0, 41)[:, None]
    n_steps = log.log_plan(1.5, times, q, ["j0"], _link_poses, meshes)
    path = log.save(tmp / "out.rrd")
    return {
        "log": log,
        "path": path,
        "n_steps": n_steps,
        "tmp": tmp,
        "entities": rrd_entity_paths(path),
    }


def _rerun_cli() -> str:
    exe = Path(sys.executable).with_name("rerun")
    found = str(exe) if exe.exists() else shutil.which("rerun")
    if not found:
        pytest.skip("the rerun CLI is not installed")
    return found


def test_saved_file_has_every_entity(built):
    ents = built["entities"]
    expected = [
        "world/camera",
        "world/camera/image",
        "world/camera/image/detections",
        "world/camera/depth",
        "world/detections",
        "world/scene/table",
        "world/scene/bin",
        "world/objects/o1",
        "world/objects/o2",
        "world/tracks/x",
        "world/target",
        "utterances",
        "grounding/parse",
        "grounding/graph",
        "facts/snack/o1",
        "facts/snack/o2",
        "world/robot/link0",
        "world/robot/link1",
        "world/robot/link0/visual_0",
        "world/robot/link1/visual_0",
        "world/robot/link1/visual_1",
        "world/robot/link1/visual_2",
    ]
    missing = [e for e in expected if e not in ents]
    assert not missing, f"missing {missing}; have {sorted(ents)}"
    assert "world/robot/no_mesh_link" not in ents  # only links with visuals move


def test_archetypes_and_static_context(built):
    ents = built["entities"]
    assert {"Pinhole:image_from_camera", "Transform3D:translation"} <= ents["world/camera"][
        "columns"
    ]
    assert ents["world/camera"]["static"] and not ents["world/camera"]["temporal"]
    assert "EncodedImage:blob" in ents["world/camera/image"]["columns"]
    assert "DepthImage:meter" in ents["world/camera/depth"]["columns"]
    assert "Boxes2D:labels" in ents["world/camera/image/detections"]["columns"]
    assert "Boxes3D:half_sizes" in ents["world/detections"]["columns"]
    assert ents["world/objects/o1"]["static"] and not ents["world/objects/o1"]["temporal"]
    assert "LineStrips3D:strips" in ents["world/tracks/x"]["columns"]
    assert "TextLog:text" in ents["utterances"]["columns"]
    assert {"GraphNodes:node_ids", "GraphEdges:edges"} <= ents["grounding/graph"]["columns"]
    assert "Scalars:scalars" in ents["facts/snack/o1"]["columns"]
    assert "Asset3D:blob" in ents["world/robot/link0/visual_0"]["columns"]
    assert "Asset3D:blob" in ents["world/robot/link1/visual_0"]["columns"]
    assert "Mesh3D:vertex_positions" in ents["world/robot/link1/visual_1"]["columns"]
    assert "Boxes3D:half_sizes" in ents["world/robot/link1/visual_2"]["columns"]  # .ply fallback
    assert built["log"].fallback_meshes_ == [str(built["tmp"] / "weird.ply")]
    for e in ("world/camera/image", "utterances", "facts/snack/o1", "world/robot/link0"):
        assert ents[e]["timelines"] == {"time"}, e  # one timeline: no log_time / log_tick
    assert ents["world/camera/image"]["rows"] == 3


def _column(path, entity: str, column: str) -> list:
    """All (time, value) rows of one component column, from rerun's chunk reader."""
    return rrd_column(path, entity, column)


def _seconds(t) -> float:
    return float(t)


def test_fact_beliefs_are_time_series(built):
    rows = _column(built["path"], "facts/snack/o1", "Scalars:scalars")
    assert [(round(_seconds(t), 6), v) for t, v in rows] == [(0.5, [0.7]), (1.0, [0.9])]
    rows = _column(built["path"], "facts/snack/o2", "Scalars:scalars")
    assert [v for _, v in rows] == [[0.5], [0.2]]


def test_graph_highlights_true_correspondences(built):
    ids = _column(built["path"], "grounding/graph", "GraphNodes:node_ids")[0][1]
    colours = _column(built["path"], "grounding/graph", "GraphNodes:colors")[0][1]
    by_id = dict(zip(ids, colours, strict=True))
    packed = lambda c: (c[0] << 24) | (c[1] << 16) | (c[2] << 8) | c[3]  # noqa: E731
    assert by_id["p1:o1"] == packed(TRUE_COLOUR)
    assert by_id["p0:pick-up"] == packed(TRUE_COLOUR)
    assert by_id["p1:o2"] == packed(FALSE_COLOUR)
    edges = _column(built["path"], "grounding/graph", "GraphEdges:edges")[0][1]
    pairs = {(e["first"], e["second"]) for e in edges}
    assert ("p0", "p1") in pairs and ("p1", "p1:o1") in pairs


def test_detection_labels_and_target(built):
    labels = _column(built["path"], "world/camera/image/detections", "Boxes2D:labels")[0][1]
    assert labels == ["cup red 0.93", "hand 0.71"]
    target = _column(built["path"], "world/target", "Boxes3D:labels")
    assert [(round(_seconds(t), 6), v) for t, v in target] == [(1.0, ["pick-up o1"])]


def test_plan_is_subsampled_and_animated(built):
    rows = _column(built["path"], "world/robot/link1", "Transform3D:translation")
    times = [_seconds(t) for t, _ in rows]
    # a 20 Hz, 2 s plan from t0=1.5 at <= 10 Hz: 0.0 (pre-plan pose), 1.5, 1.6, ..., 3.5
    assert len(rows) == built["n_steps"] == 22
    assert times[0] == pytest.approx(0.0) and times[1] == pytest.approx(1.5)
    assert times[-1] == pytest.approx(3.5)
    assert min(np.diff(times[1:])) >= 0.1 - 1e-6
    # link1 swings round with q: at q=0 it is at (0.3, 0, 0), at q=1 rad at 0.3*(cos 1, sin 1)
    np.testing.assert_allclose(rows[1][1][0], [0.3, 0.0, 0.0], atol=1e-6)
    np.testing.assert_allclose(
        rows[-1][1][0], [0.3 * np.cos(1.0), 0.3 * np.sin(1.0), 0.0], atol=1e-5
    )


def test_rerun_cli_reads_the_file(built):
    exe = _rerun_cli()
    env = {**os.environ, "RERUN_ANALYTICS": "0"}
    v = subprocess.run(
        [exe, "rrd", "verify", str(built["path"])],
        capture_output=True,
        text=True,
        timeout=60,
        env=env,
    )
    assert v.returncode == 0, v.stderr
    p = subprocess.run(
        [exe, "rrd", "print", str(built["path"])],
        capture_output=True,
        text=True,
        timeout=60,
        env=env,
    )
    assert p.returncode == 0, p.stderr
    printed = set(re.findall(r" - (/\S*) - data columns", p.stdout))
    for e in (
        "world/camera/image",
        "world/camera/depth",
        "world/objects/o1",
        "utterances",
        "grounding/graph",
        "facts/snack/o1",
        "world/robot/link0",
    ):
        assert "/" + e in printed, e


def test_blueprint_store_is_saved(built):
    from rerun.chunk import RrdReader

    reader = RrdReader(str(built["path"]))
    assert [s.recording_id for s in reader.recordings()] == ["test-rec"]
    assert reader.blueprints(), "no default blueprint in the file"
    views = []
    for chunk in reader.stream(store=reader.blueprints()[0]):
        rb = chunk.to_record_batch()
        if "ViewBlueprint:class_identifier" in rb.schema.names:
            views.append(
                tuple(
                    rb.column(f"ViewBlueprint:{c}").to_pylist()[0][0]
                    for c in ("class_identifier", "space_origin", "display_name")
                )
            )
    assert sorted(views) == [
        ("2D", "world/camera", "camera"),
        ("2D", "world/camera", "depth [mm]"),
        ("3D", "world", "world"),
        ("Graph", "grounding/graph", "grounding graph"),
        ("StateTimeline", "evidence", "evidence"),
        ("TextLog", "/", "utterances & grounding"),
        ("TimeSeries", "facts", "fact beliefs P(σ(o))"),
    ]


def test_save_is_atomic_and_final(tmp_path):
    log = RerunLog(blueprint=False)
    log.log_utterance(0.0, "person", "hello")
    out = log.save(tmp_path / "new-dir" / "x.rrd")  # missing folders are made
    assert out == tmp_path / "new-dir" / "x.rrd" and out.stat().st_size > 0
    assert sorted(p.name for p in out.parent.iterdir()) == ["x.rrd"]  # no temp left
    with pytest.raises(TggError):
        log.log_utterance(1.0, "person", "too late")
    with pytest.raises(TggError):
        log.save(tmp_path / "y.rrd")
    assert "utterances" in rrd_entity_paths(out)


def test_bad_inputs_raise_input_errors(tmp_path):
    log = RerunLog(blueprint=False)
    with pytest.raises(InputError):
        log.log_frame(0.0, np.zeros((4, 4), np.uint8))
    with pytest.raises(InputError):
        log.log_frame(0.0, None, np.zeros((4, 4), np.float32))
    with pytest.raises(InputError):
        log.log_target(0.0, ["o9"], _objects())
    with pytest.raises(InputError):
        log.log_camera(default_intrinsics(), np.eye(3))
    with pytest.raises(InputError):
        log.log_plan(0.0, [0.0, 1.0], np.zeros((3, 1)), ["j0"], _link_poses, [])
    with pytest.raises(InputError):
        log.log_utterance(0.0, "person", "x", level="LOUD")
    with pytest.raises(InputError):
        RerunLog(jpeg_quality=0)
    with pytest.raises(InputError):
        rrd_entity_paths(tmp_path / "nothing.rrd")


def test_max_fps_skips_frames():
    log = RerunLog(blueprint=False, max_fps=5.0, jpeg_quality=None)
    img = np.zeros((4, 4, 3), np.uint8)
    kept = [log.log_frame(i / 15.0, img) for i in range(15)]  # 15 fps for 1 s
    assert sum(kept) == 5 and kept[0] and kept[3] and not kept[1]


def test_plan_without_meshes_shows_link_axes(tmp_path):
    log = RerunLog(blueprint=False)
    n = log.log_plan(0.0, [0.0, 0.05, 0.3], np.zeros((3, 1)), ["j0"], _link_poses, [])
    assert n == 2  # 0.05 s step dropped at 10 Hz, the last step kept
    ents = rrd_entity_paths(log.save(tmp_path / "p.rrd"))
    assert "TransformAxes3D:axis_length" in ents["world/robot/link0"]["columns"]
    assert "world/robot/no_mesh_link" in ents


def test_detection_label_format():
    d = _detection(
        (0, 0, 1, 1), {"fruit": 0.2, "can": 0.8}, {"green": 0.9, "red": 0.1}, (0, 0, 0), 0.456
    )
    assert detection_label(d) == "can green 0.46"


# --- grounding-graph layout ------------------------------------------------------
def test_layout_keeps_true_candidates_and_tolerates_missing_keys():
    g = {
        "phrases": [{"id": "p0", "children": ["p1", "p2"]}, {"id": "p1", "words": "it"}],
        "candidates": [
            {"phrase": "p1", "symbol": f"o{k}", "p": k / 10, "true": k == 0} for k in range(9)
        ]
        + [{"phrase": "p3", "symbol": "o1"}, {"bad": 1}],
    }
    lay = layout_grounding_graph(g, max_candidates=3)
    assert "p2" in lay.node_ids and "p3" in lay.node_ids  # referenced, not listed
    p1_cands = [n for n in lay.node_ids if n.startswith("p1:")]
    assert len(p1_cands) == 3 and "p1:o0" in p1_cands  # true one kept despite p=0
    assert {"p1:o8", "p1:o7"} <= set(p1_cands)  # then the most probable
    assert lay.true_nodes == ["p1:o0"]
    assert lay.labels[lay.node_ids.index("p1")] == "it"
    assert len(set(lay.node_ids)) == len(lay.node_ids)
    xy = dict(zip(lay.node_ids, lay.positions, strict=True))
    assert xy["p0"][1] < xy["p1"][1] == xy["p1:o0"][1]  # root on top, candidates on its row
    assert xy["p0"][0] < xy["p1"][0] < xy["p1:o0"][0]  # children indented, candidates right
    assert layout_grounding_graph({}).node_ids == []


def test_layout_survives_cycles_and_duplicates():
    g = {
        "phrases": [{"id": "a", "children": ["b"]}, {"id": "b", "children": ["a"]}],
        "candidates": [
            {"phrase": "a", "symbol": "o1", "p": 0.5, "true": "true"},
            {"phrase": "a", "symbol": "o1", "p": 0.4},
        ],
    }
    lay = layout_grounding_graph(g)
    assert sorted(lay.node_ids) == ["a", "a:o1", "b"]
    assert lay.true_nodes == ["a:o1"]


# --- COLLADA reader ------------------------------------------------------------------
def test_collada_reader_triangulates_scales_and_colours(tmp_path):
    f = tmp_path / "m.dae"
    f.write_text(DAE)
    m = read_collada(f)
    assert m.triangles.shape == (3, 3)  # quad -> 2, plus 1 triangle
    lo, hi = m.bounds
    np.testing.assert_allclose(lo, [0.10, 0.0, 0.0], atol=1e-7)  # cm -> m, translated
    np.testing.assert_allclose(hi, [0.11, 0.01, 0.01], atol=1e-7)
    assert m.colour == (255, 0, 0, 255)
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-5)
    # the quad's 4 corners and the apex: 5 welded vertices
    assert len(m.vertices) == 5


def test_collada_errors(tmp_path):
    with pytest.raises(InputError):
        read_collada(tmp_path / "none.dae")
    bad = tmp_path / "bad.dae"
    bad.write_text("<COLLADA><library_geometries/></COLLADA>")
    with pytest.raises(InputError):
        read_collada(bad)
    broken = tmp_path / "broken.dae"
    broken.write_text("<COLLADA>")
    with pytest.raises(InputError):
        read_collada(broken)


def test_simplify_merges_close_vertices():
    # a 21 x 21 grid on a 1 cm plate, 800 triangles
    n = 21
    xs, ys = np.meshgrid(np.linspace(0, 0.01, n), np.linspace(0, 0.01, n))
    v = np.c_[xs.ravel(), ys.ravel(), np.zeros(n * n)].astype(np.float32)
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = (
        idx[:-1, :-1].ravel(),
        idx[:-1, 1:].ravel(),
        idx[1:, 1:].ravel(),
        idx[1:, :-1].ravel(),
    )
    tri = np.r_[np.c_[a, b, c], np.c_[a, c, d]].astype(np.uint32)
    from tgg_cli.viz.collada import TriangleMesh, vertex_normals

    mesh = TriangleMesh(v, tri, vertex_normals(v, tri))
    s = simplify(mesh, 0.0026)
    assert 0 < len(s.triangles) < len(tri) // 4
    t = s.triangles
    assert np.all((t[:, 0] != t[:, 1]) & (t[:, 1] != t[:, 2]) & (t[:, 0] != t[:, 2]))
    assert t.max() < len(s.vertices)
    np.testing.assert_allclose(s.normals[:, 2], 1.0, atol=1e-5)  # still facing +z
    assert simplify(mesh, 0.0) is mesh


def test_importing_viz_does_not_import_rerun():
    code = "import sys, tgg_cli.viz; assert 'rerun' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True, timeout=60)


def test_log_recording_streams_a_whole_mcap(tmp_path):
    from tgg_cli.recording import RecordingWriter
    from tgg_cli.recording.reader import Recording
    from tgg_cli.recording.types import FrameDetections

    rng = np.random.default_rng(SEED)
    K = default_intrinsics(32, 24)
    with RecordingWriter(tmp_path / "r.mcap") as w:
        w.write_calibration(0.0, K)
        w.write_transform(0.0, camera_pose())
        w.write_world_model(0.0, _objects())
        for i in range(6):
            w.write_frame(
                i / 15.0,
                rng.integers(0, 256, (24, 32, 3), dtype=np.uint8),
                np.full((24, 32), 900, np.uint16),
            )
        w.write_detections(
            FrameDetections(
                0.0, [_detection((1, 1, 9, 9), {"cup": 1.0}, {"red": 1.0}, (0.8, 0, -0.1), 0.9)]
            )
        )
        w.write_utterance(0.3, "The cup is my snack.")
    log = RerunLog(blueprint=False, max_fps=7.5)
    n = log.log_recording(Recording(tmp_path / "r.mcap"))
    assert n == 3  # 15 fps halved by max_fps
    ents = rrd_entity_paths(log.save(tmp_path / "r.rrd"))
    assert ents["world/camera/image"]["rows"] == 3
    assert ents["world/camera/depth"]["rows"] == 3
    for e in (
        "world/camera",
        "world/objects/o1",
        "world/objects/o2",
        "utterances",
        "world/camera/image/detections",
        "world/scene/table",
    ):
        assert e in ents, e
    assert "Transform3D:translation" in ents["world/camera"]["columns"]
