"""The held-out language tables (tests/data/paraphrases.tsv, tests/data/calvin/):
a fixed sample of rows per category, read as the table says, and the invariants
that hold on every row (no unknown word as a fact; ParseError for the unknown).

The full measures are ``benchmarks/language.py`` (paraphrase_accuracy,
calvin_understood); the comparison is ``tgg_cli.language.heldout``.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tgg_cli.errors import ParseError
from tgg_cli.language import parse
from tgg_cli.language.heldout import (
    evaluate,
    evaluate_calvin,
    matches,
    read_calvin,
    read_table,
    run_row,
    unknown_as_fact,
)

DATA = Path(__file__).parent / "data"
ROWS = read_table(DATA / "paraphrases.tsv")
CALVIN = read_calvin(DATA / "calvin" / "calvin.tsv")
# every 5th row of each category: a sample that covers them all (the table is ~600)
SAMPLE = [
    r
    for cat in sorted({r.category for r in ROWS})
    for r in [x for x in ROWS if x.category == cat][::5]
]


def test_tables_are_there():
    assert len(ROWS) >= 500
    assert {r.category for r in ROWS} >= {
        "robot-verbs",
        "requests",
        "person-events",
        "noun-phrases",
        "statements",
        "negation",
        "pronouns",
        "unknown",
        "fillers",
    }
    assert sum(r.in_domain for r in CALVIN) >= 100


@pytest.mark.parametrize("row", SAMPLE, ids=[r.text[:50] for r in SAMPLE])
def test_paraphrase_row(row):
    got = run_row(row, parse)
    assert matches(row, got), got


def test_no_unknown_word_is_a_fact():
    """On every row: no fact is named after a word the lexicon does not know."""
    for row in ROWS:
        assert not unknown_as_fact(row, run_row(row, parse)), row.text


def test_unknown_rows_name_the_word():
    for row in ROWS:
        if row.mood != "none":
            continue
        with pytest.raises(ParseError) as e:
            parse(row.text)
        assert f'"{row.unknown}"' in str(e.value), row.text


def test_accuracy_over_the_whole_table():
    assert evaluate(ROWS, parse)["paraphrase_accuracy"] >= 0.97


OUT_OF_DOMAIN = [r for r in CALVIN if not r.in_domain][::9]


@pytest.mark.parametrize("row", OUT_OF_DOMAIN, ids=[r.text[:50] for r in OUT_OF_DOMAIN])
def test_calvin_out_of_domain_is_not_understood(row):
    with pytest.raises(ParseError):
        parse(row.text)


def test_calvin_measures():
    res = evaluate_calvin(CALVIN, parse)
    assert res["calvin_understood"] >= 0.9
    assert res["calvin_out_of_domain_rejected"] >= 0.95


def test_calvin_push_is_a_slide_with_its_direction():
    (c,) = parse("push the pink block towards the left").clauses
    assert (c.action, c.direction, c.logical_form) == ("Slide", "left", "Pink(x) ∧ Box(x)")
    (c,) = parse("slide right the red block").clauses
    assert (c.action, c.direction) == ("Slide", "right")
