"""Benchmark: the language front end — parse speed (target: >= 200 utterances/s),
template coverage, and the held-out tables.

* ``utterances_per_s``: utterances parsed per second with the parse-tree cache off,
  so that every utterance runs the whole pipeline (normalise, tokenise, Earley
  parse, semantics) — the speed on utterances of a shape never seen before.  Timed
  in this process's CPU time (the parser is single-threaded), i.e. the speed on one
  free core; ``utterances_per_s_wall`` is the same by the wall clock, which on a
  shared machine also counts the time other processes held the core.
* ``utterances_per_s_cached``: the same stream with the cache on (cleared first):
  a tree is reused when an utterance has the same sequence of word categories as
  an earlier one ("pick up the red cup" / "lift the green box"), as in a corpus.
* ``mean_ms_wall`` / ``p95_ms_wall`` / ``max_ms_wall``: per-utterance wall-clock
  latency without the cache.
* ``coverage``: share of the utterances that parse (all should): the template
  coverage, target 100 %.
* ``paraphrase_accuracy`` (target >= 0.97), per category, and ``unknown_as_fact``
  (target 0): tests/data/paraphrases.tsv, compared row by row as
  ``tgg_cli/language/heldout.py`` documents (with the conventions it normalises).
* ``calvin_understood`` (target >= 0.9) and ``calvin_out_of_domain_rejected``:
  the CALVIN instructions of tests/data/calvin/calvin.tsv.

The utterances: every sentence the paper quotes, sentences built from templates
(commands, relative clauses with varied agents and tenses, passives, copular
facts, pronouns, coordination), and the DCG corpus instructions
(``corpus/dcg/*.jsonl``) when present.

    python benchmarks/language.py [--quick] [--json] [--repeat N]
"""

from __future__ import annotations

import argparse
import itertools
import json
import random
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TARGET = 200.0
PARAPHRASES = ROOT / "tests" / "data" / "paraphrases.tsv"
CALVIN = ROOT / "tests" / "data" / "calvin" / "calvin.tsv"
TARGETS = {"paraphrase_accuracy": 0.97, "unknown_as_fact": 0, "calvin_understood": 0.9}

PAPER = [
    "The fruit I placed on the table is my snack.",
    "Pack up my snack.",
    "the cup on the tray is mine and the fruit on the right is fresh",
    "the fruit and the box on the table are my snack",
    "Pick up the block on the table",
    "the can that I put down is my snack",
    "lift the box that was placed by the person on the table",
    "The person put down the block on the table",
    "lift the farthest block on the right",
    "pick up the can and the box",
    "pick up the block that the human put down",
    "the block on the table is mine",
    "The cracker box on the table is my snack.",
    "Pick up my snack.",
    "Lift the box that I put down.",
    "The box and the can are my snack.",
    "The box I will put down is my snack.",
    "Pick it up.",
    "The fruit on the table is mine.",
    "The green fruit is mine.",
    "Point at my fruit.",
    "pick up the red object the person put down",
    "the green object is the oldest",
    "the fruit on the table is the oldest",
    "point at the oldest object",
    "The box I put down on the table is mine.",
]
COMMANDS = [
    "pick up",
    "lift",
    "grab",
    "point at",
    "point to",
    "pack up",
    "put away",
    "can you pick up",
    "please point at",
    "could you lift",
]
MODS = [
    "",
    "red ",
    "green ",
    "yellow ",
    "small ",
    "large ",
    "oldest ",
    "leftmost ",
    "big red ",
    "fresh ",
]
HEADS = ["object", "cup", "mug", "box", "carton", "can", "fruit", "block", "one"]
AGENTS = ["I", "the person", "the human", "he", "she", "you"]
VERBS = [
    "put down",
    "picked up",
    "slid",
    "moved toward you",
    "moved away from the robot",
    "placed on the table",
    "lifted",
    "pushed",
    "will put down",
    "am going to pick up",
    "did not pick up",
]
PASSIVES = [
    "that was picked up",
    "that was slid",
    "that was placed on the table by the person",
    "picked up by the human",
    "that was moved toward the robot",
]
FACTS = [
    "is mine",
    "is my snack",
    "is the oldest",
    "is fresh",
    "is not mine",
    "belongs to me",
    "is my favourite",
]
PPS = [
    "",
    " on the table",
    " on the tray",
    " next to the cup",
    " to the left of the box",
    " on the right",
    " behind the can",
]


def utterances(n: int, seed: int = 0) -> list[str]:
    """``n`` utterances: the paper's, the DCG corpus's, then template sentences."""
    rng = random.Random(seed)
    out = list(PAPER)
    for f in sorted((ROOT / "corpus" / "dcg").glob("*.jsonl")):
        out += [json.loads(line)["text"] for line in f.read_text("utf-8").splitlines()]
    makers = [
        lambda: (
            f"{rng.choice(COMMANDS)} the {rng.choice(MODS)}{rng.choice(HEADS)}{rng.choice(PPS)}"
        ),
        lambda: (
            f"{rng.choice(COMMANDS)} the {rng.choice(MODS)}{rng.choice(HEADS)} "
            f"{rng.choice(['', 'that '])}{rng.choice(AGENTS)} {rng.choice(VERBS)}"
        ),
        lambda: f"{rng.choice(COMMANDS)} the {rng.choice(HEADS)} {rng.choice(PASSIVES)}",
        lambda: f"the {rng.choice(MODS)}{rng.choice(HEADS)}{rng.choice(PPS)} {rng.choice(FACTS)}",
        lambda: (
            f"the {rng.choice(HEADS)} {rng.choice(AGENTS)} {rng.choice(VERBS)} "
            f"{rng.choice(FACTS)}. {rng.choice(['pick it up', 'point at it', 'pack it up'])}"
        ),
        lambda: (
            f"the {rng.choice(HEADS)} and the {rng.choice(MODS)}{rng.choice(HEADS)} are my snack"
        ),
        lambda: (
            f"um, {rng.choice(COMMANDS)} the {rng.choice(HEADS)} and the "
            f"{rng.choice(HEADS)}, please"
        ),
        lambda: (
            f"put the {rng.choice(MODS)}{rng.choice(HEADS)} on the "
            f"{rng.choice(['tray', 'table', 'box'])}"
        ),
    ]
    for maker in itertools.cycle(makers):
        if len(out) >= n:
            break
        out.append(maker())
    rng.shuffle(out)
    return out[:n]


def run(n: int, repeat: int) -> dict:
    from tgg_cli.errors import ParseError
    from tgg_cli.language import parse
    from tgg_cli.language import parser as parser_module

    texts = utterances(n)
    parser_module.grammar()  # build the parser outside the timing
    failures = 0
    per: list[float] = []
    best_cold = best_cold_wall = float("inf")
    for _ in range(repeat):
        c0, t0 = time.process_time(), time.perf_counter()
        for s in texts:
            t = time.perf_counter()
            try:
                parse(s, cache=False)
            except ParseError:
                failures += 1
            per.append(time.perf_counter() - t)
        best_cold = min(best_cold, time.process_time() - c0)
        best_cold_wall = min(best_cold_wall, time.perf_counter() - t0)
    best_cached = float("inf")
    for _ in range(repeat):
        parser_module._parse_categories.cache_clear()
        c0 = time.process_time()
        for s in texts:
            try:
                parse(s)
            except ParseError:
                pass
        best_cached = min(best_cached, time.process_time() - c0)
    shapes = parser_module._parse_categories.cache_info().currsize
    per_ms = sorted(1000 * x for x in per)
    return {
        "utterances_per_s": len(texts) / best_cold,
        "utterances_per_s_wall": len(texts) / best_cold_wall,
        "utterances_per_s_cached": len(texts) / best_cached,
        "target_utterances_per_s": TARGET,
        "meets_target": len(texts) / best_cold >= TARGET,
        "n_utterances": len(texts),
        "n_distinct_shapes": shapes,
        "mean_ms_wall": statistics.fmean(per_ms),
        "p95_ms_wall": per_ms[int(0.95 * (len(per_ms) - 1))],
        "max_ms_wall": per_ms[-1],
        "coverage": 1.0 - failures / (len(texts) * repeat),
        "repeat": repeat,
    }


def held_out() -> dict:
    """The paraphrase and CALVIN measures (the tables' failing rows included)."""
    from tgg_cli.language import parse
    from tgg_cli.language.heldout import evaluate, evaluate_calvin, read_calvin, read_table

    out: dict = {}
    if PARAPHRASES.exists():
        out.update(evaluate(read_table(PARAPHRASES), parse))
    if CALVIN.exists():
        out.update(evaluate_calvin(read_calvin(CALVIN), parse))
    out["targets"] = TARGETS
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer utterances (< 1 min)")
    ap.add_argument("--json", action="store_true", help="print one JSON document")
    ap.add_argument("--repeat", type=int, default=None, help="timing repeats (best kept)")
    a = ap.parse_args(argv)
    n = 300 if a.quick else 1500
    repeat = a.repeat or (1 if a.quick else 3)
    res = run(n, repeat)
    res.update(held_out())
    if a.json:
        print(json.dumps(res, indent=2, ensure_ascii=False))
        return 0
    print(f"{'utterances':<28}{res['n_utterances']:>10d}")
    print(f"{'distinct category shapes':<28}{res['n_distinct_shapes']:>10d}")
    print(f"{'coverage':<28}{res['coverage']:>10.3f}")
    print(
        f"{'utterances/s (no cache, CPU)':<28}{res['utterances_per_s']:>10.1f}   "
        f"(target >= {TARGET:.0f})"
    )
    print(f"{'utterances/s (no cache, wall)':<28}{res['utterances_per_s_wall']:>10.1f}")
    print(f"{'utterances/s (cached, CPU)':<28}{res['utterances_per_s_cached']:>10.1f}")
    print(
        f"{'wall ms mean / p95 / max':<28}{res['mean_ms_wall']:>10.2f} / "
        f"{res['p95_ms_wall']:.2f} / {res['max_ms_wall']:.2f}"
    )
    if "paraphrase_accuracy" in res:
        print(
            f"{'paraphrase accuracy':<28}{res['paraphrase_accuracy']:>10.3f}   "
            f"(target >= 0.97; {res['paraphrase_rows']} rows)"
        )
        for cat, acc in res["paraphrase_per_category"].items():
            print(f"{'  ' + cat:<28}{acc:>10.3f}")
        print(f"{'unknown word as a fact':<28}{res['unknown_as_fact']:>10d}   (target 0)")
        for w in res["paraphrase_failures"]:
            print(f"  wrong: {w['text']!r}\n    want {w['want']}\n    got  {w['got']}")
    if "calvin_understood" in res:
        print(
            f"{'CALVIN understood':<28}{res['calvin_understood']:>10.3f}   "
            f"(target >= 0.9; {res['calvin_in_domain']} in domain)"
        )
        print(
            f"{'CALVIN out of domain refused':<28}"
            f"{res['calvin_out_of_domain_rejected']:>10.3f}   "
            f"({res['calvin_out_of_domain']} out of domain)"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
