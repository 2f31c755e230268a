"""Property tests: no input, however random, raises anything but ParseError."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tgg_cli.errors import ParseError
from tgg_cli.language import parse
from tgg_cli.language.forms import ParsedUtterance
from tgg_cli.language.lexicon import LEXICON

VALID = [
    "The box I put down on the table is mine.",
    "pick up the red object the person put down",
    "the cup on the tray is mine and the fruit on the right is fresh",
    "the fruit and the box on the table are my snack",
    "lift the box that was placed by the person on the table",
    "The box I will put down is my snack. Pick it up.",
    "put the green cup on the tray",
    "could you point at the oldest object?",
    "pack up the box I moved toward you",
    "the cup that I didn't pick up isn't mine",
]
VOCABULARY = sorted(LEXICON) + [
    "zorp",
    "crunchy",
    "snack",
    ",",
    ".",
    "?",
    "'s",
    "n't",
    "um",
    "please",
    "can you",
    "going to",
    "-",
    "!!",
]
SETTINGS = settings(
    max_examples=150, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow]
)


def _parse_or_error(text: str) -> None:
    try:
        parsed = parse(text)
    except ParseError as e:
        assert str(e) and "\n" not in str(e)
        return
    assert isinstance(parsed, ParsedUtterance) and parsed.clauses
    for c in parsed.clauses:
        assert c.mood in ("imperative", "declarative")
        assert c.predicates
        c.to_json()


@SETTINGS
@given(st.text(max_size=80))
def test_random_text(text):
    _parse_or_error(text)


@SETTINGS
@given(st.lists(st.sampled_from(VOCABULARY), max_size=14))
def test_random_word_sequences(words):
    _parse_or_error(" ".join(words))


@st.composite
def mutated(draw):
    words = draw(st.sampled_from(VALID)).split()
    for _ in range(draw(st.integers(1, 4))):
        op = draw(st.sampled_from(["delete", "insert", "replace", "swap", "dup"]))
        i = draw(st.integers(0, max(0, len(words) - 1)))
        if op == "delete" and len(words) > 1:
            del words[i]
        elif op == "insert":
            words.insert(i, draw(st.sampled_from(VOCABULARY)))
        elif op == "replace" and words:
            words[i] = draw(st.sampled_from(VOCABULARY))
        elif op == "swap" and len(words) > 1:
            j = draw(st.integers(0, len(words) - 1))
            words[i], words[j] = words[j], words[i]
        elif op == "dup" and words:
            words.insert(i, words[i])
    return " ".join(words)


@SETTINGS
@given(mutated())
def test_mutations_of_valid_sentences(text):
    _parse_or_error(text)


def test_valid_sentences_parse():
    for s in VALID:
        assert parse(s).clauses
