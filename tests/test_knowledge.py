"""The fact state K: Bayes-filter arithmetic, fusion, negation, persistence."""

from __future__ import annotations

import json

import pytest

from tgg_cli.errors import InputError
from tgg_cli.knowledge import FactState


def test_certain_statement_gives_reliability_from_uniform_prior():
    k = FactState(reliability=0.9, forgetting=0.0)
    k.update("Mine", {"o1": 1.0})
    # odds 1 * (0.9 / 0.1) = 9  ->  0.9
    assert k.belief("Mine")["o1"] == pytest.approx(0.9)
    # closed world: an object nobody said the (now known) fact of has the prior β/(1+β)
    assert k.belief("Mine", ["o1", "o2"])["o2"] == pytest.approx(0.25 / 1.25)
    assert k.belief("Unheard", ["o1"])["o1"] == 0.5


def test_likelihood_ratio_by_hand():
    k = FactState(reliability=0.9, closed_world=1.0)
    # r = 0.5: (0.45 + 0.25) / (0.05 + 0.25) = 7/3
    assert k.likelihood_ratio(0.5) == pytest.approx(7 / 3)
    assert k.likelihood_ratio(0.5, negated=True) == pytest.approx(3 / 7)
    assert k.likelihood_ratio(0.0) == pytest.approx(1.0)
    # closed world, β = 0.25: (0.45 + 0.5·0.5·0.25) / (0.05 + 0.25); not named: β
    c = FactState(reliability=0.9)
    assert c.likelihood_ratio(0.5) == pytest.approx((0.45 + 0.0625) / 0.3)
    assert c.likelihood_ratio(0.0) == pytest.approx(0.25)
    assert c.likelihood_ratio(0.0, negated=True) == pytest.approx(1.0)


def test_aggregate_fact_holds_of_several_objects():
    k = FactState()
    k.update("Snack", {"box": 1.0, "can": 1.0})
    b = k.belief("Snack", ["box", "can", "cup"])
    assert b["box"] > 0.9 and b["can"] > 0.9 and b["cup"] == pytest.approx(0.2)


def test_partial_statements_fuse_on_the_intersection():
    k = FactState(closed_world=1.0)  # the paper's uniform prior
    k.update("Mine", {"f1": 0.5, "f2": 0.5})  # the fruit on the table
    k.update("Mine", {"f1": 0.5, "f3": 0.5})  # the green fruit
    b = k.belief("Mine")
    assert b["f1"] > b["f2"] and b["f1"] > b["f3"]
    assert b["f1"] > 0.8 > b["f2"]


def test_negation_lowers_and_a_later_statement_overrides():
    k = FactState()
    k.update("Mine", {"o1": 1.0})
    k.update("Mine", {"o1": 1.0})
    high = k.belief("Mine")["o1"]
    k.update("Mine", {"o1": 1.0}, negated=True)
    k.update("Mine", {"o1": 1.0}, negated=True)
    k.update("Mine", {"o1": 1.0}, negated=True)
    assert high > 0.95
    assert k.belief("Mine")["o1"] < 0.5


def test_bad_referent_is_input_error():
    with pytest.raises(InputError):
        FactState().update("Mine", {"o1": 1.5})


def test_save_load_roundtrip_and_schema(tmp_path):
    k = FactState()
    k.update("Mine", {"o1": 1.0})
    k.update("Fresh", {"o2": 0.7}, negated=True)
    p = k.save(tmp_path / "K.json")
    doc = json.loads(p.read_text())
    assert doc["schema_version"] == 1
    k2 = FactState.load(p)
    assert k2.facts() == k.facts()
    assert list(tmp_path.iterdir()) == [p]  # no temp file left behind


@pytest.mark.parametrize(
    "text",
    [
        "not json",
        "[1, 2]",
        '{"schema_version": 99}',
        '{"schema_version": 1, "facts": {"Mine": {"o1": "x"}}}',
        '{"schema_version": 1, "facts": {"Mine": {"o1": 3}}}',
    ],
)
def test_bad_state_file_is_input_error(tmp_path, text):
    p = tmp_path / "K.json"
    p.write_text(text)
    with pytest.raises(InputError):
        FactState.load(p)


def test_missing_state_file_is_input_error(tmp_path):
    with pytest.raises(InputError):
        FactState.load(tmp_path / "nope.json")


def test_closed_world_an_object_not_named_loses_belief():
    k = FactState(reliability=0.95, forgetting=0.0)
    k.update("Fragile", {"o1": 1.0, "o2": 0.0})
    b = k.belief("Fragile", ["o1", "o2", "o3"])
    assert b["o1"] == pytest.approx(0.95)
    assert b["o2"] == pytest.approx(0.2) and b["o3"] == pytest.approx(0.2)


def test_negated_statement_lowers_only_its_referent():
    k = FactState(reliability=0.95, forgetting=0.0)
    k.update("Mine", {"o1": 1.0, "o2": 1.0})
    k.update("Mine", {"o1": 1.0, "o2": 0.0}, negated=True)
    b = k.belief("Mine", ["o1", "o2"])
    assert b["o1"] == pytest.approx(0.5)
    assert b["o2"] == pytest.approx(0.95)


def test_open_world_is_the_papers_uniform_prior():
    k = FactState(reliability=0.9, forgetting=0.0, closed_world=1.0)
    k.update("Mine", {"o1": 1.0, "o2": 0.0})
    assert k.belief("Mine", ["o2"])["o2"] == 0.5
