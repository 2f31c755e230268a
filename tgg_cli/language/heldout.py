"""The held-out language tables and how a parse is compared with their rows; read
by ``benchmarks/language.py`` and the tests.

**Paraphrases** (tests/data/paraphrases.tsv, :func:`evaluate`).
A row: ``category text mood action predicates facts unknown``.  ``predicates`` is a
set of canonical names (events ``NAME:TENSE``, negated events ``not-NAME:TENSE``;
``Object``/``Human``/``Robot`` never listed); ``facts``: asserted (``X``, ``¬X``) or
looked up in a command's noun phrase (``?X``, ``?¬X``); mood ``none``: the
utterance must raise ParseError naming the word in ``unknown``.

How a parse is summarised for the comparison (:func:`summary`), over all its
clauses: the mood is ``imperative`` if any clause is one; the action is the last
imperative clause's; predicates are the clauses' non-fact predicates and non-fact
assertions ("the cup is on the tray" asserts On); facts are the asserted facts and
the fact predicates of the descriptions (``?``).

Conventions normalised (the table's way -> tgg's):

* a move's direction: the table names it from the person ("I moved the mug closer
  to me" -> MoveToward); tgg, like the paper and the tracker, from the robot
  (toward the person = away from the robot: MoveAwayFrom).  Every row of the table
  is anchored on the person (or on nobody: "pushed it away" = away from the
  person), so the comparison swaps the two names in the table's column.
* action names: ``pick-up`` ... as in PLAN.json, ``slide`` for ``Slide``.

**CALVIN** (tests/data/calvin/calvin.tsv, :func:`evaluate_calvin`): human-written
tabletop instructions, ``task text action colour cls in_domain``.  An in-domain one
is understood when its last command has the row's action and its commands describe
an object of the row's class and colour (blocks are boxes); an out-of-domain one
(drawers, sliders, switches, lights, rotation) must raise ParseError.
"""

from __future__ import annotations

import csv
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

from tgg_cli.errors import ParseError
from tgg_cli.language.forms import EVENTS, ParsedUtterance, is_fact
from tgg_cli.language.lexicon import LEXICON

UNLISTED = frozenset({"Object", "Human", "Robot"})
ACTION_NAMES = {
    "PickUp": "pick-up",
    "Point": "point",
    "PackUp": "pack-up",
    "Place": "place",
    "Slide": "slide",
}
_SWAP = {"MoveToward": "MoveAwayFrom", "MoveAwayFrom": "MoveToward"}
# every fact name the lexicon can give; any other fact was made up from a word
KNOWN_FACTS = frozenset(e.name for e in LEXICON.values() if e.name is not None and is_fact(e.name))


@dataclass(frozen=True)
class Row:
    """One row of the paraphrase table."""

    category: str
    text: str
    mood: str
    action: str | None
    predicates: frozenset[str]
    facts: frozenset[str]
    unknown: str | None
    harder: bool = False


@dataclass(frozen=True)
class Summary:
    """A parse, summarised the table's way (or the ParseError it raised)."""

    mood: str
    action: str | None
    predicates: frozenset[str]
    facts: frozenset[str]
    error: str | None = None


def _field(x: str) -> str | None:
    return None if x.strip() in ("", "-") else x.strip()


def _swap_direction(name: str) -> str:
    """The table's MoveToward/MoveAwayFrom (from the person) in tgg's frame."""
    neg = name.startswith("not-")
    event, colon, tense = (name[4:] if neg else name).partition(":")
    if event not in _SWAP:
        return name
    return ("not-" if neg else "") + _SWAP[event] + colon + tense


def read_table(path: Path) -> list[Row]:
    """The rows of a paraphrase table (comments skipped; ``harder`` marks the rows
    after a "# harder" comment within a category)."""
    rows: list[Row] = []
    harder = False
    with path.open(encoding="utf-8", newline="") as f:
        for rec in csv.reader(f, delimiter="\t"):
            if not rec or rec[0] == "category":
                continue
            if rec[0].startswith("#"):
                harder = "harder" in rec[0] if not rec[0].startswith("# ---") else False
                continue
            cat, text, mood, action, preds, facts, unknown = (rec + [""] * 7)[:7]
            rows.append(
                Row(
                    cat,
                    text,
                    mood.strip(),
                    _field(action),
                    frozenset(_swap_direction(p) for p in (_field(preds) or "").split()),
                    frozenset((_field(facts) or "").split()),
                    _field(unknown),
                    harder,
                )
            )
    return rows


def summary(parsed: ParsedUtterance) -> Summary:
    """Mood, action, predicate names and facts of a parse, the table's way."""
    moods = {c.mood for c in parsed.clauses}
    mood = "imperative" if "imperative" in moods else "declarative"
    actions = [c.action for c in parsed.clauses if c.mood == "imperative"]
    action = ACTION_NAMES.get(actions[-1] or "") if actions else None
    preds: set[str] = set()
    facts: set[str] = set()
    for c in parsed.clauses:
        for p in c.predicates:
            if p.name in UNLISTED:
                continue
            if is_fact(p.name):
                facts.add(f"?{'¬' if p.negated else ''}{p.name}")
            elif p.name in EVENTS and p.tense is not None:
                preds.add(f"{'not-' if p.negated else ''}{p.name}:{p.tense}")
            else:
                preds.add(p.name)
        for a in c.asserts:
            if is_fact(a.name):
                facts.add(f"{'¬' if a.negated else ''}{a.name}")
            elif a.name not in UNLISTED:
                preds.add(a.name)
    return Summary(mood, action, frozenset(preds), frozenset(facts))


def run_row(row: Row, parse: Callable[[str], ParsedUtterance]) -> Summary:
    try:
        return summary(parse(row.text))
    except ParseError as e:
        return Summary("none", None, frozenset(), frozenset(), str(e))


def matches(row: Row, got: Summary) -> bool:
    """True when the parse reads the row as the table says."""
    if row.mood == "none":
        return (
            got.mood == "none"
            and row.unknown is not None
            and f'"{row.unknown.lower()}"' in (got.error or "").lower()
        )
    return (
        got.mood == row.mood
        and got.action == row.action
        and got.predicates == row.predicates
        and got.facts == row.facts
    )


def unknown_as_fact(row: Row, got: Summary) -> bool:
    """True when the parse names a fact after a word the lexicon does not know."""
    names = {f.lstrip("?¬") for f in got.facts}
    if names - KNOWN_FACTS:
        return True
    return row.unknown is not None and row.unknown.capitalize() in names


def evaluate(rows: Iterable[Row], parse: Callable[[str], ParsedUtterance]) -> dict:
    """``paraphrase_accuracy`` overall and per category, ``unknown_as_fact``, and the
    rows that failed (text, what the table says, what the parse gave)."""
    per: dict[str, list[int]] = {}
    wrong: list[dict] = []
    n_unknown_fact = 0
    rows = list(rows)
    for row in rows:
        got = run_row(row, parse)
        ok = matches(row, got)
        per.setdefault(row.category, [0, 0])
        per[row.category][0] += ok
        per[row.category][1] += 1
        n_unknown_fact += unknown_as_fact(row, got)
        if not ok:
            wrong.append(
                {
                    "category": row.category,
                    "text": row.text,
                    "want": [
                        row.mood,
                        row.action,
                        sorted(row.predicates),
                        sorted(row.facts),
                        row.unknown,
                    ],
                    "got": [
                        got.mood,
                        got.action,
                        sorted(got.predicates),
                        sorted(got.facts),
                        got.error,
                    ],
                }
            )
    n_ok = sum(v[0] for v in per.values())
    return {
        "paraphrase_accuracy": n_ok / len(rows) if rows else 0.0,
        "paraphrase_rows": len(rows),
        "paraphrase_per_category": {k: v[0] / v[1] for k, v in sorted(per.items())},
        "unknown_as_fact": n_unknown_fact,
        "paraphrase_failures": wrong,
    }


@dataclass(frozen=True)
class CalvinRow:
    """One CALVIN instruction: its task, text, and the expected reading."""

    task: str
    text: str
    action: str | None
    colour: str | None
    cls: str | None
    in_domain: bool


def read_calvin(path: Path) -> list[CalvinRow]:
    rows: list[CalvinRow] = []
    with path.open(encoding="utf-8", newline="") as f:
        for rec in csv.reader(f, delimiter="\t"):
            if not rec or rec[0] in ("task", "") or rec[0].startswith("#"):
                continue
            task, text, action, colour, cls, in_domain = (rec + [""] * 6)[:6]
            rows.append(
                CalvinRow(
                    task,
                    text,
                    _field(action),
                    _field(colour),
                    _field(cls),
                    in_domain.strip() == "yes",
                )
            )
    return rows


def calvin_understood(row: CalvinRow, parsed: ParsedUtterance) -> bool:
    """The last command has the row's action; the commands name its class and colour."""
    commands = [c for c in parsed.clauses if c.mood == "imperative"]
    if not commands or ACTION_NAMES.get(commands[-1].action or "") != row.action:
        return False
    names = {p.name for c in commands for p in c.predicates if len(p.args) == 1}
    return (row.cls is None or row.cls.capitalize() in names) and (
        row.colour is None or row.colour.capitalize() in names
    )


def evaluate_calvin(rows: Iterable[CalvinRow], parse: Callable[[str], ParsedUtterance]) -> dict:
    """``calvin_understood`` (in-domain share read right) and
    ``calvin_out_of_domain_rejected`` (out-of-domain share refused as not understood),
    with the rows that failed.  A parse that dropped a modifier ("remove the stacked
    block") is refused as the grounding filter refuses it when no object is called by
    that word (``grounding.referents.unknown_modifiers``; CALVIN's scenes name no
    object)."""
    n_in = ok_in = n_out = ok_out = 0
    wrong: list[dict] = []
    for row in rows:
        try:
            parsed = parse(row.text)
        except ParseError as e:
            parsed, error = None, str(e)
        else:
            error = None
            if parsed.dropped:
                parsed, error = None, f"unknown word {parsed.dropped[0]!r}"
        if row.in_domain:
            n_in += 1
            ok = parsed is not None and calvin_understood(row, parsed)
            ok_in += ok
        else:
            n_out += 1
            ok = parsed is None
            ok_out += ok
        if not ok:
            got = (
                error
                if parsed is None
                else [(c.mood, c.action, c.logical_form) for c in parsed.clauses]
            )
            wrong.append({"task": row.task, "text": row.text, "got": got})
    return {
        "calvin_understood": ok_in / n_in if n_in else 0.0,
        "calvin_in_domain": n_in,
        "calvin_out_of_domain_rejected": ok_out / n_out if n_out else 0.0,
        "calvin_out_of_domain": n_out,
        "calvin_failures": wrong,
    }
