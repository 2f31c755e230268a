"""The grounding graph of an utterance (paper Fig. 3), built and laid out for display.

A graph is the dict the DCG produces (``ImperativeGrounding.graph``), one node per
phrase λ with its candidate groundings γ and the true correspondences φ::

    {"phrases": [{"id": 1, "kind": "VP", "words": ["pack", "up"], "var": None,
                  "children": [0],
                  "candidates": [{"symbol": "action:pack-up", "p": 0.97}, ...],
                  "true": ["action:pack-up", "constraint:inside"]}, ...],
     "root": 1, "targets": ["o1", "o2"]}

A candidate may carry its own ``"label"``.  The older flat form (``"candidates"`` at
the top level, each naming its ``"phrase"`` and whether it is ``"true"``) is read too.

:func:`utterance_graph` builds such a graph for every utterance, statements included:
a command's DCG graph, or the phrase tree of the parse, with the declarative
groundings added — the objects each noun phrase refers to (with the referent
probability), the facts in K it was grounded on or asserts, the event it describes
(with the interval the evidence came from) — and the chosen target(s).

:func:`layout_grounding_graph` turns a graph into plain lists (node ids, labels,
colours, positions, edges) for ``rr.GraphNodes`` / ``rr.GraphEdges``; no rerun import
here, so both are testable on their own.  Layout: an outline of the phrase tree,
one row per phrase (the root first, children indented under their parent), each
phrase's candidate groundings to its right on its row.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from tgg_cli.language.forms import EVENTS, is_fact

PHRASE_COLOUR = (70, 130, 230, 255)  # phrases (λ)
TRUE_COLOUR = (40, 200, 80, 255)  # an object with a true correspondence
TARGET_COLOUR = (255, 0, 255, 255)  # the chosen target(s) of a command
FACT_COLOUR = (245, 150, 30, 255)  # a fact in K (Snack, Mine, ...)
EVENT_COLOUR = (160, 90, 220, 255)  # an event the phrase describes, with its interval
ACTION_COLOUR = (0, 170, 170, 255)  # actions, constraints, regions that are true
FALSE_COLOUR = (150, 150, 150, 160)  # other candidates
REFUSED_COLOUR = (230, 60, 60, 255)  # the root phrase of a refused utterance

MEMBER = 0.5  # a statement's referent at least this is drawn as grounded
MIN_CANDIDATE = 0.01  # a statement's objects below this are not drawn (but the best)

_ROW_DY = 60.0  # one row per phrase
_INDENT = 40.0  # a child phrase is indented this much under its parent
_CANDIDATES_DX = 200.0  # the first candidate sits this far right of its phrase
_CANDIDATE_DX = 105.0  # horizontal spacing of candidates


@dataclass
class GraphLayout:
    """Nodes and edges ready for ``rr.GraphNodes`` / ``rr.GraphEdges``.

    node_ids, labels : list[str], length n_nodes
    colours : list of RGBA tuples, length n_nodes
    positions : list of (x, y), length n_nodes (graph-view units, y down)
    edges : list of (from_id, to_id)
    true_nodes : ids of the candidate nodes whose correspondence is true
    """

    node_ids: list[str] = field(default_factory=list)
    labels: list[str] = field(default_factory=list)
    colours: list[tuple[int, int, int, int]] = field(default_factory=list)
    positions: list[tuple[float, float]] = field(default_factory=list)
    radii: list[float] = field(default_factory=list)
    edges: list[tuple[str, str]] = field(default_factory=list)
    true_nodes: list[str] = field(default_factory=list)

    def add(self, node_id: str, label: str, colour, xy, radius: float) -> None:
        self.node_ids.append(node_id)
        self.labels.append(label)
        self.colours.append(tuple(colour))  # type: ignore[arg-type]
        self.positions.append((float(xy[0]), float(xy[1])))
        self.radii.append(float(radius))


def _truthy(v: Any) -> bool:
    if isinstance(v, str):
        return v.strip().lower() in ("true", "1", "yes")
    return bool(v)


def _words(w: Any) -> str:
    return " ".join(str(x) for x in w) if isinstance(w, (list, tuple)) else str(w or "")


def symbol_label(symbol: str, p: float | None = None) -> str:
    """``"object:o3"`` -> ``"o3 0.97"``; ``"action:pack-up"`` -> ``"pack-up"``."""
    kind, _, name = str(symbol).partition(":")
    if not name:
        kind, name = "", str(symbol)
    if kind in ("", "object") and p is not None:
        return f"{name} {float(p):.2f}"
    return name


def _colour(symbol: str, true: bool, targets: set[str]) -> tuple[int, int, int, int]:
    kind, _, name = str(symbol).partition(":")
    if not true:
        return FALSE_COLOUR
    if kind == "object" or not name:
        return TARGET_COLOUR if (name or kind) in targets else TRUE_COLOUR
    return {"fact": FACT_COLOUR, "event": EVENT_COLOUR}.get(kind, ACTION_COLOUR)


def _normalise(
    graph: dict[str, Any],
) -> tuple[dict[str, dict[str, Any]], dict[str, list[dict[str, Any]]], list[str]]:
    """Phrases by id, their candidates ({symbol, p, true, label}) and the root ids,
    from either graph form."""
    phrases_in = [p for p in (graph.get("phrases") or []) if isinstance(p, dict) and "id" in p]
    phrases: dict[str, dict[str, Any]] = {}
    for p in phrases_in:
        phrases.setdefault(str(p["id"]), p)
    for p in phrases_in:
        for ch in p.get("children") or []:
            phrases.setdefault(str(ch), {"id": str(ch)})
    flat = [c for c in (graph.get("candidates") or []) if isinstance(c, dict)]
    for c in flat:
        if "phrase" in c:
            phrases.setdefault(str(c["phrase"]), {"id": str(c["phrase"])})
    cands: dict[str, list[dict[str, Any]]] = {pid: [] for pid in phrases}
    for pid, p in phrases.items():  # the DCG's form: candidates per phrase
        true = {str(s) for s in p.get("true") or []}
        for c in p.get("candidates") or []:
            if isinstance(c, dict) and "symbol" in c:
                cands[pid].append(
                    {**c, "true": _truthy(c.get("true", False)) or str(c["symbol"]) in true}
                )
    for c in flat:  # the flat form
        pid = str(c.get("phrase", ""))
        if pid in cands and "symbol" in c:
            cands[pid].append(c)
    root = graph.get("root")
    roots = [
        str(r)
        for r in (root if isinstance(root, list) else [root])
        if r is not None and str(r) in phrases
    ]
    if not roots:
        child_ids = {str(ch) for p in phrases.values() for ch in p.get("children") or []}
        roots = [pid for pid in phrases if pid not in child_ids] or list(phrases)[:1]
    return phrases, cands, roots


def layout_grounding_graph(graph: dict[str, Any], max_candidates: int = 5) -> GraphLayout:
    """Turn a grounding graph (either form, see the module doc) into nodes and edges.

    max_candidates : per phrase, keep the true candidates and the most probable
        others up to this many in all (a DCG scores every symbol for every phrase).

    Phrases referenced as children or by candidates but not listed are added with
    their id as label; phrases without a kind or words are labelled by what they have.
    True objects that are ``graph["targets"]`` are drawn magenta; facts orange, events
    purple, true actions and constraints teal, the rest grey.  The root of a refused
    utterance (``graph["status"]`` not ``ok``) is drawn red.
    """
    phrases, raw, roots = _normalise(graph)
    targets = {str(t) for t in graph.get("targets") or []}
    children = {
        pid: [str(ch) for ch in (p.get("children") or []) if str(ch) in phrases]
        for pid, p in phrases.items()
    }

    # candidates per phrase: one node per symbol (first wins), true ones first, then by p
    per_phrase: dict[str, list[dict[str, Any]]] = {}
    for pid, cs in raw.items():
        unique = {str(c["symbol"]): c for c in reversed(cs)}
        cs = list(unique.values())
        cs.sort(key=lambda c: (not _truthy(c.get("true", False)), -float(c.get("p", 0.0) or 0.0)))
        n_true = sum(_truthy(c.get("true", False)) for c in cs)
        per_phrase[pid] = cs[: max(max_candidates, n_true)]

    # outline layout: one row per phrase in depth-first order, indented by its depth;
    # its candidate groundings to its right on the same row
    rows: list[tuple[str, int]] = []
    seen: set[str] = set()

    def place(pid: str, d: int) -> None:
        if pid in seen:  # shared child or a cycle: place once
            return
        seen.add(pid)
        rows.append((pid, d))
        for ch in children[pid]:
            place(ch, d + 1)

    for r in roots:
        place(r, 0)
    for pid in phrases:  # anything unreachable (e.g. a cycle without a root)
        place(pid, 0)
    xy = {pid: (d * _INDENT, k * _ROW_DY) for k, (pid, d) in enumerate(rows)}

    refused = str(graph.get("status", "ok")) != "ok"
    out = GraphLayout()
    for pid, p in phrases.items():
        kind, words = str(p.get("kind", "") or ""), _words(p.get("words"))
        label = f"{kind}: {words}" if kind and words else (words or kind or pid)
        x, y = xy[pid]
        colour = REFUSED_COLOUR if refused and pid in roots else PHRASE_COLOUR
        out.add(pid, label, colour, (x, y), 14.0)
        cs = per_phrase[pid]
        x0 = x + _CANDIDATES_DX
        for k, c in enumerate(cs):
            sym = str(c["symbol"])
            nid = f"{pid}:{sym}"
            true = _truthy(c.get("true", False))
            prob = c.get("p")
            label = str(c["label"]) if c.get("label") else symbol_label(sym, prob)
            out.add(
                nid,
                label,
                _colour(sym, true, targets),
                (x0 + k * _CANDIDATE_DX, y),
                10.0 if true else 6.0,
            )
            out.edges.append((pid, nid))
            if true:
                out.true_nodes.append(nid)
        for ch in children[pid]:
            out.edges.append((pid, ch))
    return out


# --- the graph of an utterance ------------------------------------------------------------
def utterance_graph(step: Any, clauses: Sequence[Any]) -> dict[str, Any]:
    """The grounding graph of one grounding step (a ``GroundingStep``), every mood.

    clauses : the utterance's parsed clauses (``ParsedUtterance.clauses``); empty for an
        utterance that was not understood (the graph is then its one root node).
    A command grounded by the DCG keeps the DCG's phrases and candidates; every other
    clause is drawn from its phrase tree, each noun phrase grounded to the objects of
    ``step.referents`` for its variable.  To both are added, per noun phrase, the
    facts of its description and, per relative clause, the event it describes (with
    ``step.evidence``'s interval when the evidence is an event); a statement's root
    grounds the facts it asserts.
    """
    out: dict[str, Any] = {
        "phrases": [],
        "root": [],
        "status": step.status,
        "targets": list(step.targets or []),
    }
    ev = step.evidence or {}
    span = (
        f" {ev['t0']:.1f}–{ev['t1']:.1f} s"
        if ev.get("t0") is not None and ev.get("t1") is not None
        else ""
    )
    for ci, clause in enumerate(clauses):
        pre = f"c{ci}."
        if clause.mood == "imperative" and step.graph:
            nodes = _dcg_nodes(step.graph, pre)
            roots = [pre + str(step.graph.get("root", len(nodes) - 1))]
        else:
            nodes, roots = _tree_nodes(clause.tree, pre), []
            if nodes:
                roots = [nodes[0]["id"]]
            for n in nodes:
                ref = (step.referents or {}).get(n.get("var") or "")
                if ref and n["kind"] in ("NP", "PRO", "CONJ"):
                    # the objects it may refer to (an object with no chance is no candidate)
                    ranked = sorted(ref.items(), key=lambda kv: (-kv[1], kv[0]))
                    n["candidates"] = [
                        {"symbol": f"object:{o}", "p": round(float(p), 3)}
                        for k, (o, p) in enumerate(ranked)
                        if k == 0 or p >= MIN_CANDIDATE
                    ]
                    n["true"] = [f"object:{o}" for o, p in ref.items() if p >= MEMBER]
        preds = list(clause.predicates)
        for n in nodes:
            v = n.get("var")
            if not v:
                continue
            if n["kind"] in ("NP", "PRO") and any(
                p.name == "Human" and p.args == (v,) for p in preds
            ):
                n.setdefault("candidates", []).insert(0, {"symbol": "person", "p": 1.0})
                n.setdefault("true", []).append("person")
            if n["kind"] in ("NP", "PRO"):
                for p in preds:
                    if p.args == (v,) and is_fact(p.name):
                        sym = f"fact:{'¬' if p.negated else ''}{p.name}"
                        n.setdefault("candidates", []).insert(0, {"symbol": sym, "p": 1.0})
                        n.setdefault("true", []).append(sym)
            if n["kind"] == "RC":
                for p in preds:
                    if p.name in EVENTS and v in p.args:
                        sym = f"event:{'¬' if p.negated else ''}{p.name}"
                        seen = ev.get("source") == "event"
                        n.setdefault("candidates", []).insert(
                            0, {"symbol": sym, "p": 1.0, "label": p.name + (span if seen else "")}
                        )
                        if seen:
                            n.setdefault("true", []).append(sym)
        if clause.mood == "declarative" and clause.asserts:
            rid = f"{pre}S"
            facts = [f"fact:{'¬' if a.negated else ''}{a.name}" for a in clause.asserts]
            facts = list(dict.fromkeys(facts))
            nodes.insert(
                0,
                {
                    "id": rid,
                    "kind": "S",
                    "words": ["asserts"] + [f.split(":", 1)[1] for f in facts],
                    "children": roots,
                    "var": None,
                    "candidates": [{"symbol": f, "p": 1.0} for f in facts],
                    "true": facts if step.status == "ok" else [],
                },
            )
            roots = [rid]
        out["phrases"] += nodes
        out["root"] += roots
    if not out["phrases"]:
        out["phrases"] = [
            {"id": "u", "kind": step.status, "words": [step.utterance], "children": []}
        ]
        out["root"] = ["u"]
    return out


def _dcg_nodes(graph: dict[str, Any], pre: str) -> list[dict[str, Any]]:
    nodes = []
    for p in graph.get("phrases") or []:
        if not isinstance(p, dict) or "id" not in p:
            continue
        n = dict(p)
        n["id"] = pre + str(p["id"])
        n["children"] = [pre + str(c) for c in p.get("children") or []]
        n["candidates"] = list(p.get("candidates") or [])
        n["true"] = list(p.get("true") or [])
        nodes.append(n)
    return nodes


def _tree_nodes(tree: Any, pre: str) -> list[dict[str, Any]]:
    """A parse's phrase tree as graph nodes, the root first."""
    if tree is None:
        return []
    nodes: list[dict[str, Any]] = []

    def visit(ph: Any) -> str:
        nid = f"{pre}{len(nodes)}"
        node = {"id": nid, "kind": ph.kind, "words": list(ph.words), "var": ph.var, "children": []}
        nodes.append(node)
        node["children"] = [visit(c) for c in ph.children]
        return nid

    visit(tree)
    return nodes
