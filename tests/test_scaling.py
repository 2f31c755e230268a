"""The Table 2 scaling benchmark: scenario, the three strategies, fits, CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from tgg_cli.cli import app
from tgg_cli.errors import InputError
from tgg_cli.evaluation.scaling import (
    STRATEGIES,
    FullStateStrategy,
    LazyPerception,
    NoStateStrategy,
    Query,
    build_scenario,
    clause_queries,
    loglog_slope,
    run_scaling,
)
from tgg_cli.language import parse
from tgg_cli.language.forms import Assertion, Predicate
from tgg_cli.tracker import SentenceTracker

SEED = 0


@pytest.fixture(scope="module")
def tiny():
    """Four utterances over four objects: statements, a fact lookup, an event command."""
    return run_scaling(
        4, n_objects=4, seed=SEED, repeats=1, tuple_objects=(2, 3, 5), tuple_utterances=1
    )


def test_scenario_parses_and_cycles():
    sc = build_scenario(7, n_objects=4, seed=SEED)
    ids = {o.id for o in sc.world}
    assert len(sc.utterances) == len(sc.truth) == len(sc.kinds) == 7
    assert set(sc.truth) <= ids
    assert sc.kinds[:3] == ["statement", "statement", "command-fact"]
    assert sc.kinds[5] == "command-event"
    ts = [u.t for u in sc.utterances]
    assert ts == sorted(ts) and ts[-1] <= sc.frames[-1].t + 1.0
    # each utterance comes after its clip's frames and before the next clip's
    for u, (_a, _o, t0, t1) in zip(sc.utterances, sc.script, strict=True):
        assert t0 < u.t < t1
    for u, kind in zip(sc.utterances, sc.kinds, strict=True):
        (q,) = clause_queries(parse(u.text))
        if kind == "statement":
            assert q.mood == "declarative" and q.asserts and q.has_event
        elif kind == "command-fact":
            assert q.mood == "imperative" and q.facts and not q.perceptual
        else:
            assert q.mood == "imperative" and q.has_event
    # the fact lookup asks for what the statement before last asserted, of that object
    (q3,) = clause_queries(parse(sc.utterances[2].text))
    (q1,) = clause_queries(parse(sc.utterances[0].text))
    assert q3.facts[0].name == q1.asserts[0].name and sc.truth[2] == sc.truth[0]


def test_scenario_rejects_bad_sizes():
    with pytest.raises(InputError):
        build_scenario(0)
    with pytest.raises(InputError):
        build_scenario(3, n_objects=1)


@pytest.mark.slow
def test_strategies_agree_with_each_other_and_the_truth(tiny):
    print("seed", SEED, tiny.utterances)
    for s in STRATEGIES:
        assert tiny.referents[s] == tiny.truth, s


def test_state_sizes_order_as_table_2(tiny):
    ns, tgg, full = (tiny.state_bytes[s] for s in STRATEGIES)
    assert ns == [0] * len(tiny.t)  # nothing carried
    assert all(f > g > 0 for f, g in zip(full, tgg, strict=True))
    assert all(b > a for a, b in zip(full, full[1:], strict=False))  # grows every step
    assert all(b >= a for a, b in zip(tgg, tgg[1:], strict=False))
    # TGG's K: one fact per statement, a belief per object
    assert tiny.state_entries["tgg"][-1] == 3 * 4
    # full state: per stretch unary x objects + relations x (ordered pairs + fixed) + events
    per_stretch = tiny.state_entries["full_state"][0] - tiny.state_entries["tgg"][0]
    assert per_stretch == 10 * 4 + 7 * (4 * 3 + 4 * 3) + 6 * 4
    # raw observations: no state keeps L and Z, TGG keeps Z, full state keeps nothing
    r = tiny.retained_bytes
    assert all(a > b > 0 for a, b in zip(r["no_state"], r["tgg"], strict=True))
    assert r["full_state"] == [0] * len(tiny.t)


def test_full_state_storage_grows_with_tuples(tiny):
    tu = tiny.tuples
    assert tu["tuples"] == [o + o * (o - 1) + 3 * o + o for o in tu["objects"]]
    assert all(
        b > a for a, b in zip(tu["full_state_bytes"], tu["full_state_bytes"][1:], strict=False)
    )
    assert 0.7 < tiny.slopes["full_state_bytes_vs_tuples"] < 1.3


def test_no_state_enumerates_the_whole_joint(tiny):
    assert tiny.joint_size == [4**t for t in tiny.t]
    assert tiny.joint_enumerated == tiny.joint_size  # under the cap
    doc = tiny.to_json()
    assert set(doc) >= {"t", "no_state", "tgg", "full_state", "slopes", "plot"}
    for s in STRATEGIES:
        assert len(doc[s]["ms"]) == len(doc[s]["state_bytes"]) == len(tiny.t)
        assert all(m > 0 for m in doc[s]["ms"])
    json.dumps(doc)


def _queries():
    """Statement: Snack of v0 (perception favours o1); command: "my snack" (uniform)."""
    stmt = Query(
        "declarative", "y", [Predicate("Box", ("y",))], [], [Assertion("Snack", ("y",))], False
    )
    cmd = Query("imperative", "x", [], [Predicate("Snack", ("x",))], [], False)
    return stmt, cmd


def test_joint_map_follows_the_asserted_fact():
    stmt, cmd = _queries()
    ns = NoStateStrategy(perception=None, parser=parse)  # type: ignore[arg-type]
    logp = [np.log([0.1, 0.7, 0.2]), np.log([1 / 3] * 3)]
    assert ns.joint_map(logp, [stmt, cmd]) == [1, 1]
    # the fact pulls a weak statement referent toward the command's own evidence
    logp = [np.log([0.45, 0.55, 1e-6]), np.log([0.9, 0.05, 0.05])]
    a = ns.joint_map(logp, [stmt, cmd])
    score = {
        (i, j): np.log([0.45, 0.55, 1e-6][i])
        + np.log([0.9, 0.05, 0.05][j])
        + (np.log(0.95) if i == j else np.log(0.5))
        for i in range(3)
        for j in range(3)
    }
    assert tuple(a) == max(score, key=score.get) == (0, 0)
    assert ns.last_enumerated_ == ns.last_joint_size_ == 9


def test_joint_cap_drops_the_least_probable_candidates():
    stmt, cmd = _queries()
    ns = NoStateStrategy(perception=None, parser=parse, joint_cap=4)  # type: ignore[arg-type]
    logp = [np.log([1e-9, 0.98, 0.02 - 1e-9]), np.log([1 / 3] * 3)]
    assert ns.joint_map(logp, [stmt, cmd]) == [1, 1]
    assert ns.last_enumerated_ <= 4 < ns.last_joint_size_ == 9
    with pytest.raises(InputError):
        NoStateStrategy(perception=None, parser=parse, joint_cap=0)  # type: ignore[arg-type]


def test_full_state_lookup_finds_the_event_without_frames():
    sc = build_scenario(2, n_objects=3, seed=1)
    tr = SentenceTracker.load()
    full = FullStateStrategy(tr, sc.world, parse)
    a = 0
    for u, g in zip(sc.utterances, sc.truth, strict=True):
        b = sc.frames_until(u.t)
        full.observe(sc.frames[a:b])
        a = b
        assert full.step(u) == g
    # the event tables alone (no attributes) pick the object that was acted on
    (action, target, _t0, _t1) = sc.script[1]
    j = full.ids.index(target)
    assert int(np.argmax([full.segments_[1]["event"][action][o] for o in full.ids])) == j
    # lazy perception over the kept frames agrees
    lp = LazyPerception(tr, sc.world)
    (q,) = clause_queries(parse(sc.utterances[1].text))
    d = lp.distribution(lp.lattice(sc.frames[:a]), q, sc.utterances[1].t)
    assert sc.world[int(np.argmax(d))].id == target


def test_loglog_slope():
    t = np.arange(1, 9)
    assert loglog_slope(t, 3 * t**2) == pytest.approx(2.0)
    assert loglog_slope(t, 5 + 0 * t) == pytest.approx(0.0, abs=1e-9)
    assert np.isnan(loglog_slope([1], [1]))


@pytest.mark.slow
def test_plot_written(tiny, tmp_path):
    from tgg_cli.evaluation.scaling import plot_scaling

    out = plot_scaling(tiny, tmp_path / "s.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [p.name for p in tmp_path.iterdir()] == ["s.png"]  # no temp file left
    assert plot_scaling(tiny, tmp_path / "new" / "s.png").is_file()  # missing folders are made
    (tmp_path / "f").write_text("a file")
    with pytest.raises(InputError):
        plot_scaling(tiny, tmp_path / "f" / "s.png")


@pytest.mark.slow
def test_cli_json_and_bad_input(tmp_path):
    runner = CliRunner()
    png = tmp_path / "scaling.png"
    r = runner.invoke(
        app,
        [
            "bench",
            "scaling",
            "--utterances",
            "2",
            "--objects",
            "3",
            "--repeats",
            "1",
            "--tuple-objects",
            "2,3",
            "--json",
            "--plot",
            str(png),
        ],
    )
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["t"] == [1, 2] and doc["plot"] == str(png) and png.exists()
    assert set(doc["no_state"]) >= {"ms", "state_bytes"}
    assert "full_state_bytes_vs_tuples" in doc["slopes"]
    r = runner.invoke(app, ["bench", "scaling", "--plot", str(tmp_path / "x.txt")])
    assert r.exit_code == 2 and "PNG" in r.output
    r = runner.invoke(app, ["bench", "scaling", "--tuple-objects", "a,b"])
    assert r.exit_code == 2 and "Traceback" not in r.output
