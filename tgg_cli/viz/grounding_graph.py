"""Lay out a grounding graph (the DCG's phrases and candidate groundings) for display.

Input is the dict the imperative-grounding stage produces (tolerant of missing keys)::

    {"phrases": [{"id": "p0", "kind": "VP", "words": "pick up", "children": ["p1"]}, ...],
     "candidates": [{"phrase": "p1", "symbol": "o3", "p": 0.97, "true": true}, ...]}

Output is plain lists (node ids, labels, colours, positions, edges) that
:class:`tgg_cli.viz.RerunLog` hands to ``rr.GraphNodes`` / ``rr.GraphEdges``; no
rerun import here, so it is testable on its own.

Layout: a tree, root phrase on top; each phrase's candidate groundings in a row just
below it (the correspondence variables φ of the paper's Fig. 3), the phrase's
children one level further down.  A candidate whose correspondence is true is
drawn green, the others grey; edges phrase → child phrase and phrase → candidate.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

PHRASE_COLOUR = (70, 130, 230, 255)      # phrases (λ)
TRUE_COLOUR = (40, 200, 80, 255)         # candidate with a true correspondence
FALSE_COLOUR = (150, 150, 150, 160)      # other candidates

_LEVEL_DY = 120.0        # vertical distance between phrase levels
_CANDIDATE_DY = 55.0     # candidates sit this far below their phrase
_CANDIDATE_DX = 70.0     # horizontal spacing of candidates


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


def layout_grounding_graph(graph: dict[str, Any], max_candidates: int = 6) -> GraphLayout:
    """Turn a grounding-graph dict into nodes and edges.

    max_candidates : per phrase, keep the true candidates and the most probable
        others up to this many in all (a DCG scores every symbol for every phrase).

    Phrases referenced as children or by candidates but not listed are added with
    their id as label; phrases without a kind or words are labelled by what they have.
    """
    phrases_in = [p for p in (graph.get("phrases") or []) if isinstance(p, dict) and "id" in p]
    cands_in = [c for c in (graph.get("candidates") or []) if isinstance(c, dict)]
    phrases: dict[str, dict[str, Any]] = {}
    for p in phrases_in:
        phrases.setdefault(str(p["id"]), p)
    for p in phrases_in:
        for ch in p.get("children") or []:
            phrases.setdefault(str(ch), {"id": str(ch)})
    for c in cands_in:
        if "phrase" in c:
            phrases.setdefault(str(c["phrase"]), {"id": str(c["phrase"])})

    children = {pid: [str(ch) for ch in (p.get("children") or []) if str(ch) in phrases]
                for pid, p in phrases.items()}
    child_ids = {ch for chs in children.values() for ch in chs}
    roots = [pid for pid in phrases if pid not in child_ids] or list(phrases)[:1]

    # candidates per phrase: true ones first, then by probability
    per_phrase: dict[str, list[dict[str, Any]]] = {pid: [] for pid in phrases}
    for c in cands_in:
        pid = str(c.get("phrase", ""))
        if pid in per_phrase and "symbol" in c:
            per_phrase[pid].append(c)
    for pid, cs in per_phrase.items():
        unique = {str(c["symbol"]): c for c in reversed(cs)}   # one node per symbol: first wins
        cs = list(unique.values())
        cs.sort(key=lambda c: (not _truthy(c.get("true", False)), -float(c.get("p", 0.0) or 0.0)))
        n_true = sum(_truthy(c.get("true", False)) for c in cs)
        per_phrase[pid] = cs[: max(max_candidates, n_true)]

    # tree layout: x from the order of leaves, a phrase centred over its children
    width = {pid: max(1, len(per_phrase[pid])) * _CANDIDATE_DX + _CANDIDATE_DX for pid in phrases}
    xs: dict[str, float] = {}
    depth: dict[str, int] = {}
    cursor = [0.0]
    visiting: set[str] = set()

    def place(pid: str, d: int) -> None:
        if pid in xs or pid in visiting:    # shared child or a cycle: place once
            return
        visiting.add(pid)
        depth[pid] = d
        kids = [ch for ch in children[pid] if ch not in xs and ch not in visiting]
        for ch in kids:
            place(ch, d + 1)
        placed = [xs[ch] for ch in kids if ch in xs]
        if placed:
            xs[pid] = (min(placed) + max(placed)) / 2.0
        else:
            xs[pid] = cursor[0] + width[pid] / 2.0
            cursor[0] += width[pid]
        visiting.discard(pid)

    for r in roots:
        place(r, 0)
    for pid in phrases:         # anything unreachable (e.g. a cycle without a root)
        place(pid, 0)

    out = GraphLayout()
    for pid, p in phrases.items():
        kind, words = str(p.get("kind", "") or ""), str(p.get("words", "") or "")
        label = f"{kind}: {words}" if kind and words else (words or kind or pid)
        y = depth[pid] * _LEVEL_DY
        out.add(pid, label, PHRASE_COLOUR, (xs[pid], y), 14.0)
        cs = per_phrase[pid]
        x0 = xs[pid] - (len(cs) - 1) * _CANDIDATE_DX / 2.0
        for k, c in enumerate(cs):
            nid = f"{pid}:{c['symbol']}"
            true = _truthy(c.get("true", False))
            prob = c.get("p")
            label = str(c["symbol"]) if prob is None else f"{c['symbol']} {float(prob):.2f}"
            out.add(nid, label, TRUE_COLOUR if true else FALSE_COLOUR,
                    (x0 + k * _CANDIDATE_DX, y + _CANDIDATE_DY), 10.0 if true else 6.0)
            out.edges.append((pid, nid))
            if true:
                out.true_nodes.append(nid)
        for ch in children[pid]:
            out.edges.append((pid, ch))
    return out
