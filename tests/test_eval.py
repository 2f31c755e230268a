"""`tgg eval corpus`: the same table from serial, process-pool and Ray execution."""

from __future__ import annotations

import json
import os

import pytest
from typer.testing import CliRunner

os.environ.setdefault("MUJOCO_GL", "egl")

from tgg_cli.cli import app  # noqa: E402
from tgg_cli.evaluation import evaluate_corpus, wilson_interval  # noqa: E402

runner = CliRunner()

SPEC = """
episodes:
  - id: e-pronoun
    seed: 21
    objects:
      - {id: o1, kind: red-box, at: [0.80, -0.15]}
      - {id: o2, kind: yellow-cup, at: [0.72, 0.18]}
      - {id: o3, kind: green-lime, at: [0.90, 0.25]}
    actions:
      - {action: pick-up, object: o2}
    sentences:
      - {text: "I picked up the cup.", after: 0, refer: {class: cup, event: pick-up}}
    command:
      text: "Point at it."
      action: point
      refer: {it: true}
    expected: {action: point, targets: [o2]}
  - id: e-fact
    seed: 22
    objects:
      - {id: o1, kind: red-box, at: [0.82, -0.14]}
      - {id: o2, kind: red-can, at: [0.70, 0.12]}
      - {id: o3, kind: yellow-cup, at: [0.66, -0.32]}
    actions:
      - {action: slide, object: o3, to: [0.72, -0.30]}
    sentences:
      - {text: "The box is my snack.", after: 0, fact: snack, refer: {class: box}}
    command:
      text: "Pick up my snack."
      action: pick-up
      refer: {fact: snack}
    expected: {action: pick-up, targets: [o1]}
"""


@pytest.fixture(scope="module")
def corpus(tmp_path_factory):
    from tgg_cli.corpus import build_corpus

    root = tmp_path_factory.mktemp("evalcorpus")
    spec = root / "spec.yaml"
    spec.write_text(SPEC)
    out = root / "corpus"
    build_corpus(out, spec=spec, progress=False)
    return out


def _table(report):
    return sorted(
        (e["episode"], e["correct"], json.dumps(e["got"], sort_keys=True), e["stage"])
        for e in report.episodes
    )


def test_wilson_interval_by_hand():
    lo, hi = wilson_interval(9, 10)
    assert 0.59 < lo < 0.60 and 0.98 < hi < 0.99  # textbook values 0.596, 0.982
    assert wilson_interval(0, 0) == (0.0, 1.0)


@pytest.mark.slow
def test_process_pool_and_serial_agree(corpus):
    serial = evaluate_corpus(corpus, executor="serial", simulate=False)
    pool = evaluate_corpus(corpus, executor="process", workers=2, simulate=False)
    assert len(serial.episodes) == 2
    assert _table(serial) == _table(pool)
    doc = serial.to_json()
    assert set(doc) >= {"accuracy", "episodes", "chance", "failures", "seconds"}
    assert set(doc["accuracy"]) == {"all", "short", "long"}
    assert abs(doc["chance"] - 1 / 27) < 1e-12
    assert doc["accuracy"]["all"] == sum(e["correct"] for e in serial.episodes) / 2
    for f in doc["failures"]:
        assert f["stage"] in {"perception", "parse", "tracker", "DCG", "fact state", "recording"}


@pytest.mark.slow
def test_ray_executor_gives_the_same_table(corpus):
    pytest.importorskip("ray")
    serial = evaluate_corpus(corpus, executor="serial", simulate=False)
    ray_report = evaluate_corpus(corpus, executor="ray", simulate=False)
    assert _table(ray_report) == _table(serial)


@pytest.mark.slow
def test_cli_json_with_simulation(corpus):
    r = runner.invoke(app, ["eval", "corpus", str(corpus), "--workers", "1", "--json"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["episodes"] == 2
    assert set(doc["per_action"]) == {"pick-up", "point"}
    assert all(a["n"] == 1 for a in doc["per_action"].values())
    if doc["plan_success"] is not None:
        assert 0.0 <= doc["plan_success"] <= 1.0


def test_cli_missing_corpus_is_a_clear_error(tmp_path):
    r = runner.invoke(app, ["eval", "corpus", str(tmp_path / "nothing"), "--no-build"])
    assert r.exit_code == 2
    assert "tgg corpus build" in r.output


def test_each_set_reports_refused_right_and_wrong_actions():
    from tgg_cli.evaluation.runner import EvalReport

    def ep(name, set_, well, status, correct, wrong):
        return {
            "episode": name,
            "set": set_,
            "kind": "short" if set_ == "corpus" else "spec",
            "construction": [],
            "expected": {"action": "pick-up", "targets": ["o1"]},
            "well_posed": well,
            "status": status,
            "correct": correct,
            "wrong_action": wrong,
            "stage": None,
            "seconds": 0.1,
        }

    eps = [
        ep("s1", "corpus", True, "ok", True, False),
        ep("s2", "corpus", True, "ok", False, True),  # acted on the wrong object
        ep("a1", "adversarial", False, "no-referent", True, False),
        ep("a2", "adversarial", False, "ok", False, True),  # acted: should have refused
        ep("a3", "adversarial", True, "ambiguous", False, False),
    ]
    doc = EvalReport(eps, 1.0, False, sets=["corpus", "adversarial"]).to_json()
    assert doc["accuracy"]["all"] == 0.5 and doc["episodes"] == 2  # the first set's
    adv = doc["sets"]["adversarial"]
    assert adv["refused_right"] == 0.5 and adv["wrong_actions"] == 1
    assert adv["ill_posed"] == 2 and adv["well_posed_accuracy"] == 0.0
    assert doc["sets"]["corpus"]["wrong_action_episodes"] == ["s2"]
    assert doc["wrong_actions"] == 2
