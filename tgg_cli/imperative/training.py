"""Fit the DCG's log-linear factors: L2-regularised logistic regression by L-BFGS.

``train_dcg`` reads the instructions under ``corpus/dcg/`` (``train*.jsonl`` to
fit, ``test*.jsonl`` held out), parses each with the real parser, turns it into
factor examples (:mod:`tgg_cli.imperative.data`), and minimises

    Σ_n log(1 + exp(-ỹ_n (w·f_n + b))) + l2/2 · |w|²,   ỹ_n = ±1

with scipy's L-BFGS-B.  The weights go to ``tgg_cli/models/dcg.json``.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from scipy import optimize, sparse

from tgg_cli.atomic import write_json_atomic
from tgg_cli.errors import InputError, ParseError
from tgg_cli.imperative.data import (
    FactorExample,
    factor_examples,
    imperative_clause,
    read_instructions,
    scene_of,
    simulate_referents,
)
from tgg_cli.imperative.dcg import DCG, DEFAULT_PATH

Parser = Callable[[str], Any]


def _default_parser() -> Parser:
    try:
        from tgg_cli.language import parse
    except ImportError:  # the package may not re-export it
        from tgg_cli.language.parser import parse
    return parse


def build_examples(
    instructions: list[dict[str, Any]], parser: Parser | None = None
) -> tuple[list[FactorExample], dict[str, int]]:
    """Factor examples of all instructions; counts of used / unparsed / disagreeing ones."""
    parser = parser or _default_parser()
    examples: list[FactorExample] = []
    counts = {"instructions": len(instructions), "used": 0, "not_parsed": 0, "disagree": 0}
    for inst in instructions:
        try:
            clause = imperative_clause(parser(inst["text"]))
        except ParseError:
            clause = None
        if clause is None:
            counts["not_parsed"] += 1
            continue
        got = factor_examples(inst, clause)
        if got is None:
            counts["disagree"] += 1
            continue
        examples.extend(got)
        counts["used"] += 1
    counts["factor_examples"] = len(examples)
    return examples, counts


def fit_logistic(
    examples: list[FactorExample], l2: float = 1.0, max_iter: int = 500
) -> tuple[dict[str, float], float, dict[str, Any]]:
    """Weights, bias and a fit summary for the examples' features."""
    if not examples:
        raise InputError("no factor examples to train on")
    if l2 < 0:
        raise InputError(f"l2 must be non-negative, got {l2}")
    vocab: dict[str, int] = {}
    rows, cols, vals = [], [], []
    for n, ex in enumerate(examples):
        for k, v in ex.features.items():
            j = vocab.setdefault(k, len(vocab))
            rows.append(n)
            cols.append(j)
            vals.append(v)
    X = sparse.csr_matrix((vals, (rows, cols)), shape=(len(examples), len(vocab)))
    y = np.array([1.0 if ex.label else -1.0 for ex in examples])
    d = len(vocab)

    def loss(theta: np.ndarray) -> tuple[float, np.ndarray]:
        w, b = theta[:d], theta[d]
        z = X @ w + b
        m = -y * z
        ll = np.logaddexp(0.0, m)
        s = -y * 0.5 * (1.0 + np.tanh(m / 2.0))  # d/dz log(1+exp(-y z))
        g = np.empty(d + 1)
        g[:d] = X.T @ s + l2 * w
        g[d] = s.sum()
        return float(ll.sum() + 0.5 * l2 * w @ w), g

    res = optimize.minimize(
        loss, np.zeros(d + 1), jac=True, method="L-BFGS-B", options={"maxiter": max_iter}
    )
    w, b = res.x[:d], float(res.x[d])
    acc = float(np.mean(np.sign(X @ w + b + 1e-12) == y))
    inv = {j: k for k, j in vocab.items()}
    weights = {inv[j]: float(w[j]) for j in range(d) if abs(w[j]) > 1e-6}
    return (
        weights,
        b,
        {
            "n_features": d,
            "loss": float(res.fun),
            "converged": bool(res.success),
            "iterations": int(res.nit),
            "factor_accuracy": acc,
        },
    )


def evaluate_dcg(
    dcg: DCG, instructions: list[dict[str, Any]], *, beam: int = 8, parser: Parser | None = None
) -> dict[str, Any]:
    """Exact-match accuracy (action, targets, destination) on instructions.

    An instruction the parser cannot parse counts as wrong.
    """
    parser = parser or _default_parser()
    n_ok = 0
    wrong: list[dict[str, Any]] = []
    for inst in instructions:
        truth = inst["truth"]
        try:
            clause = imperative_clause(parser(inst["text"]))
        except ParseError:
            clause = None
        if clause is None:
            wrong.append({"id": inst["id"], "text": inst["text"], "why": "not parsed"})
            continue
        scene = scene_of(inst)
        refs = simulate_referents(clause, scene, int(inst.get("seed", 0)))
        g = dcg.ground(clause, scene.world, refs, beam=beam)
        ok = (
            g.action == truth["action"]
            and sorted(g.targets) == sorted(truth["targets"])
            and g.destination == truth.get("destination")
        )
        n_ok += ok
        if not ok:
            wrong.append(
                {
                    "id": inst["id"],
                    "text": inst["text"],
                    "got": [g.action, g.targets, g.destination],
                    "want": [truth["action"], truth["targets"], truth.get("destination")],
                }
            )
    n = len(instructions)
    return {"n": n, "correct": n_ok, "accuracy": n_ok / n if n else 0.0, "wrong": wrong}


def train_dcg(
    data_dir: str | Path,
    out: str | Path | None = None,
    l2: float = 1.0,
    *,
    parser: Parser | None = None,
) -> Path:
    """Fit the DCG on ``data_dir/train*.jsonl``; write the weights; return the path."""
    data_dir = Path(data_dir)
    train = read_instructions(data_dir, "train")
    examples, counts = build_examples(train, parser)
    if counts["used"] == 0:
        raise InputError(f"none of the {len(train)} instructions in {data_dir} could be used")
    weights, bias, summary = fit_logistic(examples, l2=l2)
    meta: dict[str, Any] = {"l2": l2, "data": str(data_dir), **counts, **summary}
    dcg = DCG(weights, bias, meta)
    try:
        test = read_instructions(data_dir, "test")
    except InputError:
        test = []
    if test:
        ev = evaluate_dcg(dcg, test, parser=parser)
        dcg.meta_["heldout_accuracy"] = ev["accuracy"]
        dcg.meta_["heldout_n"] = ev["n"]
    path = Path(out) if out is not None else DEFAULT_PATH
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_json_atomic(path, dcg.to_json(), indent=1, sort_keys=True)
