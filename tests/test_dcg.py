"""The DCG: k-best enumeration, training by L-BFGS, beam-search grounding.

The real parser (tgg_cli.language.parse) is used when it is importable; the
stand-in of tests/helpers/standin.py covers only the generator's templates.
"""

from __future__ import annotations

import itertools
import json
import math

import pytest
from helpers.standin import standin_parse

from tgg_cli.errors import InputError, ModelError
from tgg_cli.imperative import data
from tgg_cli.imperative.dcg import DCG, kbest_assignments, postorder
from tgg_cli.imperative.training import build_examples, evaluate_dcg, fit_logistic, train_dcg
from tgg_cli.language.forms import Phrase
from tgg_cli.recording.types import WorldObject


def _parser():
    try:
        from tgg_cli.language import parse
    except ImportError:
        try:
            from tgg_cli.language.parser import parse
        except ImportError:
            return standin_parse
    return parse


PARSE = _parser()


# -- k-best ---------------------------------------------------------------------------
def test_kbest_matches_brute_force():
    logits = [2.0, -1.0, 0.3, -0.2]
    got = kbest_assignments(logits, 16)
    brute = []
    for bits in itertools.product((0, 1), repeat=4):
        lp = sum(
            -math.log1p(math.exp(-z)) if b else -math.log1p(math.exp(z))
            for z, b in zip(logits, bits, strict=True)
        )
        brute.append((lp, frozenset(j for j, b in enumerate(bits) if b)))
    brute.sort(key=lambda x: -x[0])
    assert [s for _, s in got] == [s for _, s in brute]
    assert [round(lp, 9) for lp, _ in got] == [round(lp, 9) for lp, _ in brute]
    assert got[0][1] == frozenset({0, 2})


# -- generator and oracle -----------------------------------------------------------------
def test_generator_is_deterministic_and_truth_is_consistent():
    a = data.generate_instructions(40, seed=3)
    b = data.generate_instructions(40, seed=3)
    assert a == b
    used = 0
    for inst in a:
        clause = PARSE(inst["text"]).clauses[0]
        labels = data.phrase_labels(clause, data.scene_of(inst), inst["truth"])
        used += labels is not None
    assert used >= 36, f"only {used} of 40 instructions label consistently"


def test_shipped_corpus_size():
    train = data.read_instructions(data.Path("corpus/dcg"), "train")
    examples, counts = build_examples(train, PARSE)
    assert counts["used"] >= 50
    assert counts["factor_examples"] >= 4000


# -- training and inference -------------------------------------------------------------
@pytest.fixture(scope="module")
def small_model(tmp_path_factory):
    d = tmp_path_factory.mktemp("dcg")
    data.write_instructions(d / "train.jsonl", data.generate_instructions(150, seed=11))
    data.write_instructions(d / "test.jsonl", data.generate_instructions(40, seed=12))
    path = train_dcg(d, out=d / "dcg.json", l2=1.0, parser=PARSE)
    return DCG.load(path), d


def test_training_fits_and_generalises(small_model):
    dcg, d = small_model
    assert dcg.meta_["converged"]
    assert dcg.meta_["factor_accuracy"] > 0.97
    ev = evaluate_dcg(dcg, data.read_instructions(d, "test"), parser=PARSE)
    assert ev["accuracy"] >= 0.9, ev["wrong"][:5]


def _world():
    return [
        WorldObject("o1", "cup", "red", "small", (0.8, 0.1, -0.1), (0.08, 0.08, 0.1)),
        WorldObject("o2", "cup", "green", "small", (0.8, -0.1, -0.1), (0.08, 0.08, 0.1)),
        WorldObject("o3", "box", "yellow", "large", (0.7, 0.2, -0.05), (0.16, 0.06, 0.22)),
        WorldObject("o4", "can", "red", "small", (0.9, 0.0, -0.1), (0.07, 0.07, 0.12)),
    ]


def test_declarative_grounding_disambiguates(small_model):
    """'pick up the cup that I put down': the words fit two cups, the event one."""
    dcg, _ = small_model
    clause = PARSE("pick up the cup that I put down").clauses[0]
    var = clause.target[0]
    for winner in ("o1", "o2"):
        refs = {var: {"o1": 0.05, "o2": 0.05, "o3": 0.02, "o4": 0.02}}
        refs[var][winner] = 0.86
        g = dcg.ground(clause, _world(), refs, beam=8)
        assert g.action == "pick-up" and g.targets == [winner]
        assert g.confidence > 0.5
        assert g.runner_up is not None and g.runner_up["targets"] != [winner]


def test_actions_destinations_and_aggregates(small_model):
    dcg, _ = small_model
    w = _world()
    g = dcg.ground(PARSE("put the red can on the box").clauses[0], w, {}, beam=8)
    assert (g.action, g.targets, g.destination) == ("place", ["o4"], "region:on:o3")
    g = dcg.ground(PARSE("pack up the box and the red can").clauses[0], w, {}, beam=8)
    assert (g.action, g.targets) == ("pack-up", ["o3", "o4"])
    assert "inside" in g.constraints
    g = dcg.ground(PARSE("point at the green cup").clauses[0], w, {}, beam=4)
    assert (g.action, g.targets) == ("point", ["o2"])
    nodes = g.graph["phrases"]
    assert nodes[g.graph["root"]]["kind"] == "VP"
    assert "action:point" in nodes[g.graph["root"]]["true"]
    json.dumps(g.to_json())


def test_fact_set_gives_several_targets(small_model):
    dcg, _ = small_model
    clause = PARSE("pack up my snack").clauses[0]
    refs = {clause.target[0]: {"o1": 0.4, "o2": 0.45, "o3": 0.93, "o4": 0.9}}
    g = dcg.ground(clause, _world(), refs, beam=8)
    assert (g.action, g.targets) == ("pack-up", ["o3", "o4"])


def test_new_verbs_reach_their_action(small_model):
    """The action comes from the parsed action and the verb's lexeme, not its word."""
    dcg, _ = small_model
    w = _world()
    for text, action in (
        ("give me the yellow box", "pick-up"),
        ("hand me the red can", "pick-up"),
        ("show me the green cup", "point"),
        ("indicate the yellow box", "point"),
        ("tidy away the red can", "pack-up"),
        ("put the red can in the bin", "pack-up"),
    ):
        g = dcg.ground(PARSE(text).clauses[0], w, {}, beam=8)
        assert g.action == action, text


def test_a_command_without_an_action_symbol_grounds_to_nothing(small_model):
    dcg, _ = small_model
    clause = PARSE("push the yellow box to the left").clauses[0]
    assert clause.action == "Slide"
    g = dcg.ground(clause, _world(), {}, beam=8)
    assert (g.action, g.targets) == (None, [])


def test_beam_width_one_still_grounds(small_model):
    dcg, _ = small_model
    g = dcg.ground(PARSE("lift the yellow box").clauses[0], _world(), {}, beam=1)
    assert g.targets == ["o3"]


def test_fit_logistic_separates_a_toy_problem():
    ex = [data.FactorExample({"a": 1.0}, 1, "t"), data.FactorExample({"b": 1.0}, 0, "t")] * 5
    w, b, s = fit_logistic(ex, l2=0.1)
    assert w["a"] > 1.0 > -1.0 > w["b"] and s["factor_accuracy"] == 1.0


def test_bad_inputs(tmp_path):
    with pytest.raises(ModelError):
        DCG.load(tmp_path / "missing.json")
    (tmp_path / "bad.json").write_text('{"model": "x"}')
    with pytest.raises(ModelError):
        DCG.load(tmp_path / "bad.json")
    with pytest.raises(InputError):
        train_dcg(tmp_path / "nope", out=tmp_path / "w.json")
    assert postorder(Phrase("VP", ("a",), [Phrase("NP", ("b",))]))[0].kind == "NP"
