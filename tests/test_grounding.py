"""The temporal filter: the paper's worked examples (a-e) on scripted inputs, safety.

The sentence tracker and (until it lands) the parser are replaced by small
stand-ins here, so these tests check the filter's own logic: K updates, pending
future statements, pronouns, aggregation, fusion, ambiguity and no-referent.
The recordings built by the corpus module are exercised in
test_grounding_examples.py.
"""

from __future__ import annotations

import json
import re

import pytest
from helpers.grounding import ScriptedTracker
from helpers.grounding import scripted_frames as _frames
from helpers.standin import _np, _Vars, standin_parse
from typer.testing import CliRunner

from tgg_cli.cli import app
from tgg_cli.errors import ParseError
from tgg_cli.grounding import TemporalGrounder
from tgg_cli.imperative import data
from tgg_cli.imperative.dcg import DCG
from tgg_cli.imperative.training import train_dcg
from tgg_cli.knowledge import FactState
from tgg_cli.language.forms import EVENTS, Assertion, Clause, ParsedUtterance, Predicate
from tgg_cli.recording.types import Utterance, WorldObject


# -- stand-ins ---------------------------------------------------------------------------
def standin_full_parse(text: str) -> ParsedUtterance:
    """The DCG tests' stand-in plus declaratives "NP is/are mine | my N"."""
    t = text.lower().strip().rstrip(".")
    m = re.match(r"^(.*) (is|are) (mine|my \w+)$", t)
    if not m:
        return standin_parse(text)
    subj, _, pred = m.groups()
    vs, preds, plural = _Vars(), [], []
    future = " i will put down" in subj
    subj = subj.replace(" i will put down", " that i put down")
    np_ = _np(subj, vs, preds, plural)
    if future:
        preds = [Predicate(p.name, p.args, "future") if p.name in EVENTS else p for p in preds]
    fact = "Mine" if pred == "mine" else pred.split()[1].capitalize()
    if np_.kind == "CONJ":
        asserts = [Assertion(fact, (c.var,)) for c in np_.children]
    else:
        asserts = [Assertion(fact, (np_.var,))]
    return ParsedUtterance(
        text, [Clause("declarative", preds, asserts, plural=plural, tree=np_, text=text)]
    )


def _real_parser():
    try:
        from tgg_cli.language import parse as real
    except ImportError:
        try:
            from tgg_cli.language.parser import parse as real
        except ImportError:
            return None
    return real


parse = _real_parser() or standin_full_parse


def _world():
    return [
        WorldObject("o1", "box", "red", "large", (0.8, 0.2, -0.04), (0.16, 0.06, 0.22)),
        WorldObject("o2", "box", "yellow", "large", (0.7, -0.2, -0.04), (0.16, 0.06, 0.22)),
        WorldObject("o3", "can", "red", "small", (0.9, 0.0, -0.09), (0.07, 0.07, 0.12)),
        WorldObject("o4", "cup", "red", "small", (0.75, 0.05, -0.1), (0.08, 0.08, 0.1)),
        WorldObject("o5", "cup", "green", "small", (0.85, -0.1, -0.1), (0.08, 0.08, 0.1)),
        WorldObject("o6", "fruit", "green", "small", (0.7, 0.3, -0.11), (0.07, 0.07, 0.07)),
        WorldObject("o7", "fruit", "red", "small", (0.9, 0.3, -0.11), (0.07, 0.07, 0.07)),
        WorldObject("o8", "fruit", "green", "small", (0.8, 0.0, 0.1), (0.07, 0.07, 0.07), on="o1"),
    ]


@pytest.fixture(scope="module")
def dcg(tmp_path_factory):
    """The shipped DCG with the real parser; a small one trained here otherwise."""
    if parse is not standin_full_parse:
        from tgg_cli.imperative.dcg import DEFAULT_PATH

        if DEFAULT_PATH.exists():
            return DCG.load()
    d = tmp_path_factory.mktemp("dcg")
    data.write_instructions(d / "train.jsonl", data.generate_instructions(200, seed=21))
    return DCG.load(train_dcg(d, out=d / "dcg.json", parser=standin_parse))


def _run(dcg, lines, events=(), state=None, world=None):
    world = world or _world()
    g = TemporalGrounder(
        world,
        _frames(world, events),
        state=state,
        dcg=dcg,
        tracker=ScriptedTracker(list(events)),
        parser=parse,
    )
    steps = [g.step(Utterance(t, text)) for t, text in lines]
    g.finish()
    return g, steps


# -- the paper's worked examples (Fig. 4 a-e) ----------------------------------------------
def test_a_fact_then_command(dcg):
    world = [o for o in _world() if o.id != "o2"]  # one box
    g, s = _run(
        dcg, [(1.0, "The box on the table is my snack."), (3.0, "Pick up my snack.")], world=world
    )
    assert s[0].status == "ok" and s[0].facts[0]["fact"] == "Snack"
    assert (s[1].status, s[1].action, s[1].targets) == ("ok", "pick-up", ["o1"])
    assert g.state.belief("Snack")["o1"] > 0.8


def test_b_past_event_disambiguates(dcg):
    g, s = _run(dcg, [(5.0, "Lift the box that I put down.")], events=[("PutDown", "o2", 1.0, 2.5)])
    assert (s[0].status, s[0].action, s[0].targets) == ("ok", "pick-up", ["o2"])
    assert s[0].evidence == {"t0": 1.0, "t1": 2.5, "source": "event"}
    assert g._tracker.calls[0] == (0.0, 5.0)  # the whole past, nothing after


def test_c_aggregate_fact(dcg):
    _, s = _run(
        dcg, [(1.0, "The yellow box and the can are my snack."), (3.0, "Pack up my snack.")]
    )
    assert (s[1].status, s[1].action, s[1].targets) == ("ok", "pack-up", ["o2", "o3"])


def test_d_future_statement_then_pronoun(dcg):
    g, s = _run(
        dcg,
        [(1.0, "The box I will put down is my snack."), (6.0, "Pick it up.")],
        events=[("PutDown", "o1", 2.0, 4.0)],
    )
    assert s[0].pending is False and s[0].resolved_at == 6.0
    assert g.state.belief("Snack")["o1"] > 0.8
    assert (s[1].status, s[1].action, s[1].targets) == ("ok", "pick-up", ["o1"])


def test_d_pronoun_before_the_event_is_not_a_guess(dcg):
    _, s = _run(
        dcg,
        [(1.0, "The box I will put down is my snack."), (1.5, "Pick it up.")],
        events=[("PutDown", "o1", 2.0, 4.0)],
    )
    assert s[1].status == "no-referent" and not s[1].targets
    assert s[0].resolved_at is not None  # resolved at the end of the recording


def test_e_partial_statements_fuse(dcg):
    lines = [
        (1.0, "The fruit on the table is mine."),
        (2.0, "The green fruit is mine."),
        (3.0, "Point at my fruit."),
    ]
    _, s = _run(dcg, lines)
    assert (s[2].status, s[2].action, s[2].targets) == ("ok", "point", ["o6"])


def test_e_one_partial_statement_is_ambiguous(dcg):
    _, s = _run(dcg, [(1.0, "The fruit on the table is mine."), (3.0, "Point at my fruit.")])
    assert s[1].status == "ambiguous" and not s[1].targets
    assert (
        s[1].question == "Which fruit: the green one or the red one?"
        or s[1].question == "Which fruit: the red one or the green one?"
    )


# -- safety ------------------------------------------------------------------------------
def test_ambiguous_reference_asks(dcg):
    _, s = _run(dcg, [(1.0, "Pick up the cup.")])
    assert s[0].status == "ambiguous" and s[0].plan is None
    assert s[0].question in (
        "Which cup: the red one or the green one?",
        "Which cup: the green one or the red one?",
    )


def test_nothing_matches_is_no_referent(dcg):
    _, s = _run(dcg, [(1.0, "Pick up my snack.")])
    assert s[0].status == "no-referent"
    _, s = _run(dcg, [(4.0, "Lift the yellow can.")])
    assert s[0].status == "no-referent" and not s[0].targets
    _, s = _run(dcg, [(4.0, "Lift the cup that I put down.")])  # no event seen
    assert s[0].status in ("ambiguous", "no-referent") and not s[0].targets


def test_unparsable_is_not_understood(dcg):
    _, s = _run(dcg, [(1.0, "Colourless green ideas sleep furiously.")])
    assert s[0].status == "not-understood" and s[0].mood is None


def test_negation_and_state_carry_over(dcg, tmp_path):
    k = FactState()
    world = [o for o in _world() if o.id != "o2"]
    _run(dcg, [(1.0, "The box is my snack.")], state=k, world=world)
    k.save(tmp_path / "K.json")
    k2 = FactState.load(tmp_path / "K.json")
    _, s = _run(dcg, [(1.0, "Pick up my snack.")], state=k2, world=world)
    assert s[0].targets == ["o1"]


def test_step_json_shape(dcg):
    g, _ = _run(dcg, [(1.0, "Pick up the green cup."), (2.0, "Pick up the cup.")])
    doc = g.report().to_json()
    json.dumps(doc)
    st = doc["steps"][0]
    for key in (
        "t",
        "utterance",
        "mood",
        "status",
        "action",
        "targets",
        "confidence",
        "runner_up",
        "evidence",
    ):
        assert key in st
    assert st["targets"] == ["o5"] and doc["steps"][1]["question"]


def test_parse_error_stand_in_raises():
    with pytest.raises(ParseError):
        standin_full_parse("hello there")


# -- the command line ----------------------------------------------------------------------
def test_cli_bad_inputs(tmp_path):
    r = CliRunner().invoke(app, ["ground", str(tmp_path / "missing.mcap")])
    assert r.exit_code == 2
    bad = tmp_path / "x.mcap"
    bad.write_bytes(b"not an mcap")
    r = CliRunner().invoke(app, ["ground", str(bad), "--json"])
    assert r.exit_code == 2 and "Traceback" not in r.output


def _real_parser_or_skip():
    try:
        from tgg_cli.language import parse
    except ImportError:
        pytest.skip("the parser (tgg_cli.language.parse) is not importable yet")
    return parse


def _recording(tmp_path, lines):
    from tgg_cli.recording import RecordingWriter
    from tgg_cli.tracker.synthetic import generate_episode

    ep = generate_episode(["PutDown", "Slide"], seed=5, n_objects=4, clip_seconds=2.5)
    path = tmp_path / "rec.mcap"
    with RecordingWriter(path) as w:
        w.write_world_model(0.0, ep.world)
        for f in ep.frames:
            w.write_detections(f)
        for t, text in lines:
            w.write_utterance(t, text)
    return path, ep


def test_cli_end_to_end_with_state_and_plans(tmp_path):
    _real_parser_or_skip()
    from tgg_cli.imperative.dcg import DEFAULT_PATH

    if not DEFAULT_PATH.exists():
        pytest.skip("no shipped DCG weights yet")
    path, ep = _recording(tmp_path, [(5.0, "Pick up the thing."), (5.1, "Point at my snack.")])
    target = next(o for o in ep.world if o.id == ep.script[0][1])
    k = FactState()
    k.update("Snack", {target.id: 1.0})
    k.save(tmp_path / "K.json")
    r = CliRunner().invoke(
        app, ["ground", str(path), "--json", "--state", str(tmp_path / "K.json")]
    )
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert [s["status"] for s in doc["steps"]][1] == "ok"
    assert doc["steps"][1]["targets"] == [target.id]
    assert "Snack" in json.loads((tmp_path / "K.json").read_text())["facts"]
    r = CliRunner().invoke(app, ["ground", str(path)])
    assert r.exit_code == 0 and "Point at my snack" in r.stdout


def test_objects_at_follows_a_moved_object():
    from tgg_cli.grounding import objects_at
    from tgg_cli.recording.types import Detection, FrameDetections, WorldObject

    def det(c, cls="cup"):
        p = dict.fromkeys(("fruit", "cup", "box", "can", "hand"), 0.0)
        p[cls] = 1.0
        return Detection((0, 0, 1, 1), p, {"red": 1.0}, {"small": 1.0}, c, (0.05,) * 3, 0.9)

    world = [
        WorldObject("o1", "cup", "red", "small", (0.7, 0.0, -0.1), (0.06,) * 3),
        WorldObject("o2", "box", "red", "large", (0.8, 0.2, -0.1), (0.1,) * 3),
    ]
    frames = []
    for k in range(20):
        y = 0.0 - 0.01 * k  # o1 slides 19 cm to the right
        dets = [det((0.7, y, -0.1)), det((0.8, 0.2, -0.1), "box")]
        if 8 <= k < 12:  # occluded by the hand for four frames
            dets = [dets[1], det((0.7, y, 0.0), "hand")]
        frames.append(FrameDetections(k / 15, dets))
    now = objects_at(world, frames, t=10.0)
    assert abs(now["o1"].position[1] - (-0.19)) < 1e-6
    assert now["o2"].position == (0.8, 0.2, -0.1)
    early = objects_at(world, frames, t=0.2)
    assert abs(early["o1"].position[1] - (-0.03)) < 1e-6


def test_narration_becomes_the_antecedent_of_it():
    from tgg_cli.grounding import TemporalGrounder
    from tgg_cli.language.forms import Clause, Predicate

    g = TemporalGrounder([], [])
    clause = Clause(
        "declarative",
        [
            Predicate("Human", ("x",)),
            Predicate("PickUp", ("x", "y"), "past"),
            Predicate("Fruit", ("y",)),
        ],
    )
    assert g._subject_vars(clause) == ["y"]
    static = Clause("declarative", [Predicate("Red", ("x",)), Predicate("Cup", ("x",))])
    assert g._subject_vars(static) == ["x"]


def test_objects_at_ignores_what_rides_with_the_hand():
    from tgg_cli.grounding import objects_at
    from tgg_cli.recording.types import Detection, FrameDetections, WorldObject

    def det(c, cls):
        p = dict.fromkeys(("fruit", "cup", "box", "can", "hand"), 0.0)
        p[cls] = 1.0
        return Detection((0, 0, 1, 1), p, {"red": 1.0}, {"small": 1.0}, c, (0.05,) * 3, 0.9)

    world = [WorldObject("o1", "fruit", "red", "small", (0.7, 0.1, -0.11), (0.06,) * 3)]
    frames = [FrameDetections(0.0, [det((0.7, 0.1, -0.11), "fruit")])]
    # the hand carries a (merged) fruit-looking blob past o1's resting place
    frames += [
        FrameDetections(
            0.1 * k,
            [det((0.7, 0.1 + 0.01 * k, 0.0), "fruit"), det((0.7, 0.1 + 0.01 * k, 0.05), "hand")],
        )
        for k in range(1, 6)
    ]
    assert objects_at(world, frames, t=1.0)["o1"].position == (0.7, 0.1, -0.11)
