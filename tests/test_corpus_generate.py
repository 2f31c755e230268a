"""The built-in corpus plan: counts, determinism, the paper's sentences, well-posed commands."""

from __future__ import annotations

import collections
import re

import pytest

from tgg_cli import scene
from tgg_cli.corpus.generate import clip_pairings, generate_corpus, templates
from tgg_cli.corpus.spec import episode_from_json


@pytest.fixture(scope="module")
def corpus():
    return generate_corpus(0)


def _norm(s: str) -> str:
    return re.sub(r"[^a-z ]", "", s.lower()).strip()


@pytest.mark.slow
def test_counts_and_kinds(corpus):
    clips, eps = corpus
    assert len(clips) == 96
    kinds = collections.Counter(e.kind for e in eps)
    assert kinds == {"short": 180, "long": 75}
    assert len({e.id for e in eps} | {c.id for c in clips}) == 96 + 255
    for e in eps:
        n = len(e.actions)
        assert (1 <= n <= 2) if e.kind == "short" else (2 <= n <= 3), e.id


def test_deterministic_in_the_seed():
    a = generate_corpus(0, n_clips=4, n_short=4, n_long=4)
    b = generate_corpus(0, n_clips=4, n_short=4, n_long=4)
    c = generate_corpus(1, n_clips=4, n_short=4, n_long=4)
    dump = lambda x: [s.to_json() for s in x[0] + x[1]]  # noqa: E731
    assert dump(a) == dump(b)
    assert dump(a) != dump(c)


def test_every_paper_sentence_that_fits_the_scene_is_used(corpus):
    _, eps = corpus
    said = {_norm(s.text) for e in eps for s in e.sentences} | {_norm(e.command.text) for e in eps}
    for s in templates()["paper_sentences"]:
        assert _norm(s) in said, s


def test_commands_are_well_posed_and_depend_on_what_happened(corpus):
    from tgg_cli.corpus.generate import SymbolicScene  # noqa: F401 - the plan's own scene type

    _, eps = corpus
    actions = collections.Counter(e.command.action for e in eps)
    assert set(actions) == {"pick-up", "point", "pack-up"}
    assert min(actions.values()) >= 0.15 * len(eps)
    for e in eps:
        assert e.expected and e.expected["targets"], e.id
        plural = "and" in str(e.command.refer) or e.command.refer.get("plural")
        if not plural and not any("and" in (s.refer or {}) for s in e.sentences):
            assert len(e.expected["targets"]) == 1, e.id
        # every spec survives its own validation (the one-hand rule included)
        assert episode_from_json(e.to_json()).to_json() == e.to_json()
    constructions = collections.Counter(c for e in eps for c in e.command.construction)
    for c in ("past-event", "fact-lookup", "future-event", "pronoun", "aggregate", "fusion"):
        assert constructions[c] > 0, c


def test_seed_clips_cover_every_pairing_and_move_the_right_way(corpus):
    clips, eps = corpus
    covered = {
        (
            c.actions[0].action,
            next(o.kind for o in c.objects if o.id == c.actions[0].object),
            c.layout,
        )
        for c in clips
    }
    assert set(clip_pairings()) <= covered
    for c in clips:
        a = c.actions[0]
        assert c.caption and c.caption.startswith("the person ")
        if a.to is not None:
            x, y = a.to
            assert scene.WORKSPACE_X[0] - 0.01 <= x <= scene.WORKSPACE_X[1] + 0.01
            assert scene.WORKSPACE_Y[0] - 0.01 <= y <= scene.WORKSPACE_Y[1] + 0.01
        if a.action in ("move-toward", "move-away-from"):
            o = next(o for o in c.objects if o.id == a.object)
            x0 = o.at[0] if o.at else next(b.at for b in c.objects if b.id == o.on)[0]
            assert (a.to[0] < x0) == (a.action == "move-toward")
    # every episode action points at a seed clip of the same pairing
    by_id = {c.id: c for c in clips}
    for e in eps:
        for a in e.actions:
            assert a.clip in by_id and by_id[a.clip].actions[0].action == a.action


def test_committed_builtin_spec_is_the_generators_output(corpus, tmp_path):
    """corpus/builtin-seed0.json is the built-in corpus as data; it must stay in sync."""
    import json
    from pathlib import Path

    from tgg_cli.corpus.spec import load_spec

    committed = Path(__file__).resolve().parents[1] / "corpus" / "builtin-seed0.json"
    clips, eps = corpus
    c2, e2 = load_spec(committed)
    assert [c.to_json() for c in c2] == [c.to_json() for c in clips]
    assert [e.to_json() for e in e2] == [e.to_json() for e in eps]
    assert json.loads(committed.read_text())["episodes"][0]["id"] == "s001"
