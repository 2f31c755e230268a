"""`tgg ground --rrd` on a corpus episode: what the .rrd holds, read back with rerun's reader.

The episode is the paper's Fig. 2(d) (corpus/examples/d_box_i_will_put_down.yaml):
"The box I will put down is my snack." is said before the person puts the yellow
box o2 down (a future-tense statement, resolved when the next utterance comes),
then "Pick it up."
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from tgg_cli.cli import app
from tgg_cli.recording import Recording
from tgg_cli.viz import rrd_column, rrd_entity_paths
from tgg_cli.viz.grounding_graph import EVENT_COLOUR, FACT_COLOUR, TARGET_COLOUR

SPEC = Path(__file__).resolve().parent.parent / "corpus" / "examples" / "d_box_i_will_put_down.yaml"
runner = CliRunner()

pytestmark = pytest.mark.slow  # one corpus episode built and grounded for all


def _packed(c) -> int:
    return (c[0] << 24) | (c[1] << 16) | (c[2] << 8) | c[3]


@pytest.fixture(scope="module")
def grounded(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("viz-ground")
    r = runner.invoke(app, ["corpus", "build", "--spec", str(SPEC), "-o", str(tmp / "corpus")])
    assert r.exit_code == 0, r.output
    episode = tmp / "corpus" / "episodes" / "example-d.mcap"
    out = tmp / "d.rrd"
    r = runner.invoke(app, ["ground", str(episode), "--rrd", str(out), "--json"])
    assert r.exit_code == 0, r.output
    rec = Recording(episode)
    return {
        "rrd": out,
        "report": json.loads(r.stdout),
        "frame_times": rec.frame_times(),
        "world": rec.world_model(),
        "entities": rrd_entity_paths(out),
    }


def test_detections_on_every_frame(grounded):
    rows = rrd_column(grounded["rrd"], "world/camera/image/detections", "Boxes2D:half_sizes")
    times = [t for t, _ in rows]
    np.testing.assert_allclose(times, grounded["frame_times"], atol=1e-6)
    assert all(boxes for _, boxes in rows[:5])  # the scene's objects from the first frame
    labels = rrd_column(grounded["rrd"], "world/camera/image/detections", "Boxes2D:labels")
    assert any(any(lab.startswith("box yellow") for lab in ls) for _, ls in labels)
    hand = rrd_column(grounded["rrd"], "world/hand", "Ellipsoids3D:centers")
    assert len(hand) == len(times) and any(c for _, c in hand)  # the hand comes and goes


def test_objects_move_frame_by_frame(grounded):
    ents = grounded["entities"]
    for o in grounded["world"]:
        e = ents[f"world/objects/{o.id}"]
        assert e["static"] and e["temporal"], o.id  # shape once, pose per frame
        rows = rrd_column(grounded["rrd"], f"world/objects/{o.id}", "Transform3D:translation")
        np.testing.assert_allclose([t for t, _ in rows], grounded["frame_times"], atol=1e-6)
    shapes = {
        o.id: {c.split(":")[0] for c in ents[f"world/objects/{o.id}"]["columns"]}
        for o in grounded["world"]
    }
    assert "Boxes3D" in shapes["o2"] and "Cylinders3D" in shapes["o3"]  # box, cup
    assert "Ellipsoids3D" in shapes["o4"]  # apple

    def travel(oid: str) -> float:
        p = np.array(
            [
                v[0]
                for _, v in rrd_column(
                    grounded["rrd"], f"world/objects/{oid}", "Transform3D:translation"
                )
            ]
        )
        return float(np.linalg.norm(p[-1] - p[0]))

    assert travel("o2") > 0.03  # the box the person put down
    assert travel("o1") < 0.02  # the box nobody touched
    # o2 starts in the hand (the spec holds it): it is drawn where the hand is
    hand = rrd_column(grounded["rrd"], "world/hand", "Ellipsoids3D:centers")
    o2 = rrd_column(grounded["rrd"], "world/objects/o2", "Transform3D:translation")
    k = next(k for k, (_, c) in enumerate(hand) if c)
    np.testing.assert_allclose(o2[k][1][0], hand[k][1][0], atol=1e-6)


def test_tracks_of_the_statement_on_the_image(grounded):
    ents = grounded["entities"]
    tracks = sorted(
        e
        for e in ents
        if e.startswith("world/camera/image/tracks/u1/") and not e.endswith(("/trail", "/id"))
    )
    assert len(tracks) >= 2  # the person's hand and the box
    ev = grounded["report"]["steps"][0]["evidence"]
    for e in tracks:
        assert "Boxes2D:half_sizes" in ents[e]["columns"]
        assert f"{e}/trail" in ents
        labels = [v for _, v in rrd_column(grounded["rrd"], f"{e}/id", "Points2D:labels") if v]
        assert labels and labels[0][0].startswith("u1 ")
        radii = rrd_column(grounded["rrd"], e, "Boxes2D:radii")
        thick = [t for t, r in radii if r and r[0] > 2.0]
        assert thick and min(thick) >= ev["t0"] - 1e-3 and max(thick) <= ev["t1"] + 1e-3
    assert any(e.startswith("world/tracks/u1/") for e in ents)  # and in 3-D


def test_belief_of_every_object_at_every_utterance(grounded):
    steps = grounded["report"]["steps"]
    times = [s["t"] for s in steps]
    final = grounded["report"]["facts"]["Snack"]
    for o in grounded["world"]:
        rows = rrd_column(grounded["rrd"], f"facts/Snack/{o.id}", "Scalars:scalars")
        assert [round(t, 3) for t, _ in rows[: len(times)]] == times
        assert len(rows) == len(times) + 1  # held to the end of the recording
        values = [v[0] for _, v in rows]
        assert values[0] == pytest.approx(0.5)  # pending: nothing is known yet
        assert values[-1] == pytest.approx(final[o.id], abs=1e-4)
    interp = rrd_column(grounded["rrd"], "facts/Snack/o2", "SeriesLines:interpolation_mode")
    assert interp and interp[0][0] is None  # static: a step line, not a ramp


def test_grounding_graph_for_every_utterance(grounded):
    steps = grounded["report"]["steps"]
    ids = rrd_column(grounded["rrd"], "grounding/graph", "GraphNodes:node_ids")
    assert [round(t, 3) for t, _ in ids] == [s["t"] for s in steps]
    colours = rrd_column(grounded["rrd"], "grounding/graph", "GraphNodes:colors")
    statement = dict(zip(ids[0][1], colours[0][1], strict=True))
    assert statement["c0.S:fact:Snack"] == _packed(FACT_COLOUR)
    assert any(
        n.endswith(":event:PutDown") and c == _packed(EVENT_COLOUR) for n, c in statement.items()
    )
    command = dict(zip(ids[1][1], colours[1][1], strict=True))
    assert [n for n, c in command.items() if c == _packed(TARGET_COLOUR)] == [
        n for n in command if n.endswith(":object:o2")
    ]


def test_evidence_lane_and_text(grounded):
    rows = rrd_column(grounded["rrd"], "evidence/u1", "StateChange:state")
    ev = grounded["report"]["steps"][0]["evidence"]
    assert [round(t, 3) for t, _ in rows] == [ev["t0"], ev["t1"]]
    assert rows[0][1][0].startswith("u1: event") and rows[1][1] == [""]
    text = [v[0] for _, v in rrd_column(grounded["rrd"], "grounding/result", "TextLog:text")]
    assert text[0].startswith("u1 → Snack: o2") and text[1].startswith("u2 → pick-up o2")
