"""The Distributed Correspondence Graph (paper §3.3.3, eq. 9; Howard et al. 2014).

For each phrase λ_i of an imperative clause, bottom-up in the parse tree, and
each candidate grounding symbol γ_ij, a binary correspondence variable φ_ij
with a log-linear factor

    p(φ_ij = true | λ_i, γ_ij, Φ_c(i), Φ_dec) = σ(w · f(λ_i, γ_ij, Φ_c(i), Φ_dec))

where Φ_c(i) are the true correspondences chosen for the phrase's children and
Φ_dec the declarative groundings of the clause's variables.  Inference is a beam
search over the joint assignment of all φ: phrases are visited in topological
(post-)order, and each hypothesis on the beam is extended by the k best
assignments of the next phrase's correspondence variables (an exact k-best
enumeration over independent binaries given the children).  The final beam's
probability mass is summed per *outcome* (action, targets, destination); the
confidence is the best outcome's mass against the runner-up's, m1 / (m1 + m2).
"""

from __future__ import annotations

import heapq
import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tgg_cli.errors import GroundingError, ModelError
from tgg_cli.imperative.features import Features, PhraseContext, factor_features
from tgg_cli.imperative.symbols import ACTION_NAMES, Symbol, candidates_for, world_symbols
from tgg_cli.language.forms import Clause, Phrase, is_fact
from tgg_cli.recording.types import WorldObject

SCHEMA_VERSION = 1
DEFAULT_PATH = Path(__file__).resolve().parent.parent / "models" / "dcg.json"
OBJECT_PHRASES = frozenset({"NP", "CONJ", "PRO"})


@dataclass
class ImperativeGrounding:
    """The DCG's answer for one imperative clause."""

    action: str | None  # "pick-up" | "point" | "pack-up" | "place"
    targets: list[str]  # object ids, sorted
    destination: str | None  # "region:table" | "region:bin" | "region:on:o2" | None
    confidence: float  # P(best outcome | best or runner-up outcome), beam mass
    runner_up: (
        dict[str, Any] | None
    )  # the next-best outcome {action, targets, destination, confidence}
    graph: dict[str, Any] = field(default_factory=dict)  # phrases, candidates, true correspondences
    constraints: list[str] = field(default_factory=list)  # true planner constraints of the VP

    def to_json(self) -> dict[str, Any]:
        return {
            "action": self.action,
            "targets": list(self.targets),
            "destination": self.destination,
            "confidence": self.confidence,
            "runner_up": self.runner_up,
            "constraints": list(self.constraints),
            "graph": self.graph,
        }


def postorder(tree: Phrase) -> list[Phrase]:
    """The phrases of a tree, children before parents (the DCG's topological order)."""
    out: list[Phrase] = []

    def visit(p: Phrase) -> None:
        for c in p.children:
            visit(c)
        out.append(p)

    visit(tree)
    return out


def set_variables(clause: Clause) -> set[str]:
    """Variables that may denote several objects: plural NPs and fact NPs ("my snack")."""
    out = set(clause.plural)
    for p in clause.predicates:
        if is_fact(p.name) and not p.negated and len(p.args) == 1:
            out.add(p.args[0])
    return out


def target_phrases(clause: Clause, tree: Phrase) -> list[Phrase]:
    """The VP's children that denote what is acted on."""
    kids = [c for c in tree.children if c.kind in OBJECT_PHRASES]
    chosen = [c for c in kids if c.var is not None and c.var in clause.target]
    return chosen or kids[:1]


def destination_phrase(clause: Clause, tree: Phrase) -> Phrase | None:
    pps = [c for c in tree.children if c.kind == "PP"]
    for pp in pps:
        if clause.destination and any(c.var == clause.destination for c in pp.children):
            return pp
    return pps[0] if pps else None


def make_context(
    phrase: Phrase,
    children: list[tuple[Phrase, frozenset[Symbol]]],
    clause: Clause,
    referents: Mapping[str, Mapping[str, float]],
    set_vars: set[str],
) -> PhraseContext:
    ref = referents.get(phrase.var) if phrase.var is not None else None
    is_set = phrase.var in set_vars or phrase.kind == "CONJ"
    return PhraseContext(
        phrase,
        children,
        ref if ref else None,
        is_set=is_set,
        parser_action=clause.action if phrase.kind == "VP" else None,
    )


FIXED_CLASSES = frozenset({"Human", "Robot", "Table", "Bin"})


def fixed_variables(clause: Clause) -> set[str]:
    """Variables that denote a fixed symbol (the person, the robot, the table, the bin)."""
    return {p.args[0] for p in clause.predicates if p.name in FIXED_CLASSES and len(p.args) == 1}


def phrase_candidates(
    phrase: Phrase, clause: Clause, gamma: dict[str, list[Symbol]], fixed: set[str] | None = None
) -> list[Symbol]:
    """The candidate symbols of one phrase; none for a noun phrase of a fixed symbol."""
    fixed = fixed_variables(clause) if fixed is None else fixed
    if phrase.var is not None and phrase.var in fixed and phrase.kind != "VP":
        return []
    return candidates_for(phrase.kind, gamma)


def kbest_assignments(logits: list[float], k: int) -> list[tuple[float, frozenset[int]]]:
    """The k most probable assignments of independent binaries, by exact enumeration.

    Parameters
    ----------
    logits : list of float, length n_candidates
        log p(φ_j = true) - log p(φ_j = false).
    k : int
        How many assignments to return.

    Returns
    -------
    list of (log_prob, true_indices), best first.
    """
    n = len(logits)
    logp_true = [-_softplus(-z) for z in logits]
    logp_false = [-_softplus(z) for z in logits]
    base = sum(max(a, b) for a, b in zip(logp_true, logp_false, strict=True))
    map_true = frozenset(j for j in range(n) if logits[j] > 0)
    order = sorted(range(n), key=lambda j: abs(logits[j]))
    costs = [abs(logits[j]) for j in order]
    out: list[tuple[float, frozenset[int]]] = [(base, map_true)]
    if n == 0:
        return out
    heap: list[tuple[float, tuple[int, ...]]] = [(costs[0], (0,))]
    while heap and len(out) < k:
        c, flips = heapq.heappop(heap)
        flipped = {order[i] for i in flips}
        out.append((base - c, frozenset(map_true ^ flipped)))
        last = flips[-1]
        if last + 1 < n:
            heapq.heappush(heap, (c + costs[last + 1], flips + (last + 1,)))
            heapq.heappush(heap, (c - costs[last] + costs[last + 1], flips[:-1] + (last + 1,)))
    return out


def _softplus(z: float) -> float:
    return z + math.log1p(math.exp(-z)) if z > 0 else math.log1p(math.exp(z))


class DCG:
    """Log-linear correspondence factors with beam-search inference.

    Parameters
    ----------
    weights : mapping feature name -> weight
        w, learned by :func:`tgg_cli.imperative.training.train_dcg`.
    bias : float
        The intercept shared by all factors.
    """

    def __init__(
        self,
        weights: Mapping[str, float] | None = None,
        bias: float = 0.0,
        meta: dict[str, Any] | None = None,
    ) -> None:
        self.weights_ = dict(weights or {})
        self.bias_ = float(bias)
        self.meta_ = dict(meta or {})

    # -- factors --------------------------------------------------------------------
    def logit(self, feats: Features) -> float:
        w = self.weights_
        return self.bias_ + sum(w.get(k, 0.0) * v for k, v in feats.items())

    def probability(self, feats: Features) -> float:
        """p(φ = true | features)."""
        z = self.logit(feats)
        return 1.0 / (1.0 + math.exp(-z)) if z > -700 else 0.0

    # -- inference ------------------------------------------------------------------
    def ground(
        self,
        clause: Clause,
        world: list[WorldObject],
        referents: Mapping[str, Mapping[str, float]] | None = None,
        *,
        beam: int = 8,
    ) -> ImperativeGrounding:
        """Ground an imperative clause's phrase tree in Γ of ``world``.

        Parameters
        ----------
        clause : Clause
            An imperative clause with its phrase ``tree``.
        world : list of WorldObject
            The object symbols.
        referents : mapping variable -> (object id -> probability)
            Declarative groundings of the clause's variables (sentence tracker
            and fact state); a variable without an entry is grounded from the
            words alone.
        beam : int
            Beam width (hypotheses kept after each phrase).
        """
        if beam < 1:
            raise GroundingError(f"beam width must be at least 1, got {beam}")
        if clause.tree is None:
            raise GroundingError(f"no phrase tree for {clause.text!r}")
        if clause.action is not None and clause.action not in ACTION_NAMES:
            # a command the robot has no action symbol for ("push the block left" is
            # a Slide): nothing to ground, never another action
            return ImperativeGrounding(None, [], None, 0.0, None)
        referents = referents or {}
        objs = {o.id: o for o in world}
        gamma = world_symbols(world)
        set_vars = set_variables(clause)
        phrases = postorder(clause.tree)
        index = {id(p): i for i, p in enumerate(phrases)}
        fixed = fixed_variables(clause)
        cands = [phrase_candidates(p, clause, gamma, fixed) for p in phrases]
        cache: dict[tuple[int, tuple[frozenset[Symbol], ...]], list[float]] = {}

        # a hypothesis: (log score, tuple of true-index sets, one per visited phrase)
        hyps: list[tuple[float, tuple[frozenset[int], ...]]] = [(0.0, ())]
        for i, p in enumerate(phrases):
            new: list[tuple[float, tuple[frozenset[int], ...]]] = []
            for score, assign in hyps:
                kids = [
                    (c, frozenset(cands[index[id(c)]][j] for j in assign[index[id(c)]]))
                    for c in p.children
                ]
                key = (i, tuple(t for _, t in kids))
                if key not in cache:
                    ctx = make_context(p, kids, clause, referents, set_vars)
                    cache[key] = [self.logit(factor_features(ctx, s, objs)) for s in cands[i]]
                for lp, true in self._phrase_assignments(p, cands[i], cache[key], beam):
                    new.append((score + lp, assign + (true,)))
            new.sort(key=lambda h: -h[0])
            hyps = new[:beam]

        def logits_of(assign: tuple[frozenset[int], ...], i: int) -> list[float]:
            p = phrases[i]
            kids = tuple(
                frozenset(cands[index[id(c)]][j] for j in assign[index[id(c)]]) for c in p.children
            )
            return cache[(i, kids)]

        root = len(phrases) - 1
        tphr = [index[id(p)] for p in target_phrases(clause, clause.tree)]
        dp = destination_phrase(clause, clause.tree)
        dphr = index[id(dp)] if dp is not None else None

        def outcome(
            assign: tuple[frozenset[int], ...],
        ) -> tuple[str | None, tuple[str, ...], str | None]:
            zs = logits_of(assign, root)
            acts = [
                (zs[j], cands[root][j].name)
                for j in range(len(zs))
                if cands[root][j].kind == "action"
            ]
            true_acts = [
                (zs[j], cands[root][j].name)
                for j in assign[root]
                if cands[root][j].kind == "action"
            ]
            action = max(true_acts or acts)[1] if acts else None
            targets = sorted(
                {cands[i][j].ref for i in tphr for j in assign[i] if cands[i][j].kind == "object"}
            )
            dest = None
            if dphr is not None:
                dz = logits_of(assign, dphr)
                regs = [(dz[j], cands[dphr][j].key) for j in assign[dphr]]
                dest = max(regs)[1] if regs else None
            return action, tuple(t for t in targets if t is not None), dest

        scores = [s for s, _ in hyps]
        m = max(scores)
        z = sum(math.exp(s - m) for s in scores)
        mass: dict[tuple[str | None, tuple[str, ...], str | None], float] = {}
        for s, a in hyps:
            o = outcome(a)
            mass[o] = mass.get(o, 0.0) + math.exp(s - m) / z
        ranked = sorted(mass.items(), key=lambda kv: -kv[1])
        (act, targets, dest), m1 = ranked[0]
        conf, runner = 1.0, None
        if len(ranked) > 1:
            (a2, t2, d2), m2 = ranked[1]
            conf = m1 / (m1 + m2)
            runner = {
                "action": a2,
                "targets": list(t2),
                "destination": d2,
                "confidence": m2 / (m1 + m2),
            }
        best = hyps[0][1]
        constraints = sorted(
            cands[root][j].name for j in best[root] if cands[root][j].kind == "constraint"
        )
        graph = self._graph(phrases, cands, best, logits_of, index)
        return ImperativeGrounding(act, list(targets), dest, conf, runner, graph, constraints)

    @staticmethod
    def _phrase_assignments(
        phrase: Phrase, cands: list[Symbol], logits: list[float], k: int
    ) -> list[tuple[float, frozenset[int]]]:
        """The k best assignments of one phrase; a noun phrase denotes at least one object."""
        if phrase.kind not in OBJECT_PHRASES:
            return kbest_assignments(logits, k)
        objects = {j for j, s in enumerate(cands) if s.kind == "object"}
        if not objects:
            return kbest_assignments(logits, k)
        out = [a for a in kbest_assignments(logits, 4 * k + len(objects)) if a[1] & objects]
        return out[:k]

    def _graph(
        self,
        phrases: list[Phrase],
        cands: list[list[Symbol]],
        best: tuple[frozenset[int], ...],
        logits_of: Any,
        index: dict[int, int],
    ) -> dict[str, Any]:
        nodes = []
        for i, p in enumerate(phrases):
            zs = logits_of(best, i)
            cl = sorted(
                (
                    (1.0 / (1.0 + math.exp(-max(min(z, 50.0), -50.0))), cands[i][j].key)
                    for j, z in enumerate(zs)
                ),
                reverse=True,
            )
            nodes.append(
                {
                    "id": i,
                    "kind": p.kind,
                    "words": list(p.words),
                    "var": p.var,
                    "children": [index[id(c)] for c in p.children],
                    "candidates": [{"symbol": k, "p": round(pr, 4)} for pr, k in cl],
                    "true": sorted(cands[i][j].key for j in best[i]),
                }
            )
        return {"phrases": nodes, "root": len(phrases) - 1}

    # -- persistence ----------------------------------------------------------------
    def to_json(self) -> dict[str, Any]:
        return {
            "schema_version": SCHEMA_VERSION,
            "model": "dcg",
            "bias": self.bias_,
            "meta": self.meta_,
            "weights": {k: round(v, 6) for k, v in sorted(self.weights_.items()) if v != 0.0},
        }

    @classmethod
    def load(cls, path: str | Path | None = None) -> DCG:
        """Read DCG weights (default: the shipped tgg_cli/models/dcg.json)."""
        path = Path(path) if path is not None else DEFAULT_PATH
        try:
            doc = json.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise ModelError(f"DCG weights {path} not found (run `tgg train dcg`)") from None
        except (OSError, ValueError) as e:
            raise ModelError(f"cannot read DCG weights {path}: {e}") from None
        if (
            not isinstance(doc, dict)
            or doc.get("model") != "dcg"
            or doc.get("schema_version") != SCHEMA_VERSION
        ):
            raise ModelError(f"{path} is not a DCG weight file of schema {SCHEMA_VERSION}")
        try:
            weights = {str(k): float(v) for k, v in doc["weights"].items()}
            return cls(weights, float(doc.get("bias", 0.0)), doc.get("meta", {}))
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise ModelError(f"{path}: malformed DCG weights ({e})") from None


def action_name(parser_action: str | None) -> str | None:
    """Parser action (PickUp, ...) -> PLAN.json name (pick-up, ...)."""
    return ACTION_NAMES.get(parser_action) if parser_action else None
