"""Never act on a guess (issue 14): references that nothing or several things fit are
refused with their reason; pronouns need an antecedent of their number; facts are
closed-world; negations lower exactly their referent.

The real parser and the shipped DCG; the sentence tracker is scripted
(helpers/grounding.py), and the frames show each scripted event as a motion of its
object, which is what the filter's event test looks for first.
"""

from __future__ import annotations

import pytest
from helpers.grounding import ScriptedTracker, scripted_frames

from tgg_cli.grounding import REFUSALS, TemporalGrounder
from tgg_cli.recording.types import Utterance, WorldObject

pytest.importorskip("lark")


def _world():
    return [
        WorldObject(
            "o1", "box", "red", "large", (0.8, 0.2, -0.04), (0.16, 0.06, 0.22), name="cracker box"
        ),
        WorldObject(
            "o2",
            "box",
            "yellow",
            "large",
            (0.7, -0.2, -0.04),
            (0.16, 0.06, 0.22),
            name="gelatin box",
        ),
        WorldObject("o4", "cup", "red", "small", (0.75, 0.05, -0.1), (0.08, 0.08, 0.1), name="mug"),
        WorldObject(
            "o5", "cup", "green", "small", (0.85, -0.1, -0.1), (0.08, 0.08, 0.1), name="cup"
        ),
        WorldObject(
            "o6", "fruit", "green", "small", (0.7, 0.3, -0.11), (0.07, 0.07, 0.07), name="lime"
        ),
        WorldObject(
            "o7", "fruit", "red", "small", (0.9, 0.3, -0.11), (0.07, 0.07, 0.07), name="apple"
        ),
    ]


def _run(lines, events=()):
    from tgg_cli.imperative.dcg import DCG

    world = _world()
    g = TemporalGrounder(
        world,
        scripted_frames(world, events),
        dcg=DCG.load(),
        tracker=ScriptedTracker(list(events)),
        plan=False,
    )
    steps = [g.step(Utterance(t, text)) for t, text in lines]
    g.finish()
    for s in steps:
        if s.status in REFUSALS:
            assert s.message and not s.targets and s.plan is None
    return g, steps


def test_an_event_that_did_not_happen_to_the_described_object_is_no_referent():
    _, s = _run([(5.0, "Lift the box I slid.")], events=[("Slide", "o4", 1.0, 2.5)])
    assert s[0].status == "no-referent"
    assert "no box" in s[0].message and "red cup slid" in s[0].message
    assert s[0].evidence["event_test"]["did"] == []
    _, s = _run([(5.0, "Lift the cup I slid.")], events=[("Slide", "o4", 1.0, 2.5)])
    assert (s[0].status, s[0].targets) == ("ok", ["o4"])


def test_a_relation_the_chosen_object_does_not_stand_in_is_no_referent():
    # no cup is on a box: the tracker still ranks one cup first
    _, s = _run([(5.0, "Pick up the cup on the red box.")])
    assert s[0].status == "no-referent" and "no cup on a red box" in s[0].message
    assert s[0].evidence["relation"] == "On" and s[0].evidence["p_relation"] < 0.5
    _, s = _run([(5.0, "Pick up the red cup on the table.")])
    assert (s[0].status, s[0].targets) == ("ok", ["o4"])


def test_a_statement_about_the_objects_on_the_table_leaves_out_one_on_a_box():
    from tgg_cli.imperative.dcg import DCG

    # the lime lies on the red box; the (scripted) tracker ranks it with the fruit on
    # the table, as the sentence tracker does when a box is flat
    world = _world()
    world[4] = WorldObject(
        "o6", "fruit", "green", "small", (0.8, 0.2, 0.105), (0.07, 0.07, 0.07), name="lime"
    )
    g = TemporalGrounder(
        world, scripted_frames(world, []), dcg=DCG.load(), tracker=ScriptedTracker([]), plan=False
    )
    s = g.step(Utterance(5.0, "The fruit on the table is mine."))
    assert s.status == "ok" and set(s.facts[0]["referent"]) == {"o7"}
    s = g.step(Utterance(5.5, "Lift my fruit."))
    assert (s.status, s.targets) == ("ok", ["o7"])
    s = g.step(Utterance(6.0, "The fruit on the cup is mine."))
    assert s.status == "no-referent" and "no fruit on a cup" in s.message and not s.facts


def test_coordinated_singular_subjects_are_distinct_objects():
    from tgg_cli.imperative.dcg import DCG

    class Peaked(ScriptedTracker):
        """Prefers the green cup for every cup, as a tracker's one best track does."""

        def ground(self, frames, predicates, world, window):
            r = super().ground(frames, predicates, world, window)
            for v, d in r.distributions.items():
                w = {o: p * (100.0 if o == "o5" else 1.0) for o, p in d.items()}
                r.distributions[v] = {o: p / sum(w.values()) for o, p in w.items()}
            return r

    world = _world()
    g = TemporalGrounder(
        world, scripted_frames(world, []), dcg=DCG.load(), tracker=Peaked([]), plan=False
    )
    s = g.step(Utterance(5.0, "The mug and the glass are fragile."))
    assert {o for o, p in s.facts[0]["referent"].items() if p > 0.9} == {"o4", "o5"}
    s = g.step(Utterance(5.5, "Put them away."))
    assert (s.status, sorted(s.targets)) == ("ok", ["o4", "o5"])


def test_an_unknown_word_that_would_narrow_the_reference_is_not_understood():
    _, s = _run([(5.0, "Pick up the stacked box.")])
    assert s[0].status == "not-understood" and "'stacked'" in s[0].message
    _, s = _run([(5.0, "Pick up the cracker box.")])  # part of o1's name
    assert (s[0].status, s[0].targets) == ("ok", ["o1"])


def test_the_same_event_on_two_objects_is_a_question():
    _, s = _run(
        [(8.0, "Pick up the cup I slid.")],
        events=[("Slide", "o4", 1.0, 2.5), ("Slide", "o5", 4.0, 5.5)],
    )
    assert s[0].status == "ambiguous"
    assert "red" in s[0].question and "green" in s[0].question
    assert sorted(s[0].evidence["event_test"]["did"]) == ["o4", "o5"]
    # the twin: one cup slid, the other picked up
    _, s = _run(
        [(8.0, "Pick up the cup I slid.")],
        events=[("Slide", "o4", 1.0, 2.5), ("PickUp", "o5", 4.0, 5.5)],
    )
    assert (s[0].status, s[0].targets) == ("ok", ["o4"])


def test_them_is_the_aggregate_and_never_everything():
    _, s = _run([(1.0, "The apple and the lime are my snack."), (2.0, "Pack them up.")])
    assert (s[1].status, sorted(s[1].targets)) == ("ok", ["o6", "o7"])


def test_pronouns_need_an_antecedent_of_their_number():
    _, s = _run([(1.0, "Pick it up.")])
    assert s[0].status == "no-referent" and "'it'" in s[0].message
    _, s = _run([(1.0, "Pack them up.")])
    assert s[0].status == "no-referent"
    _, s = _run(
        [(3.0, "I slid the lime."), (4.0, "Pack them up.")], events=[("Slide", "o6", 1.0, 2.5)]
    )
    assert s[1].status in REFUSALS
    _, s = _run(
        [(3.0, "I slid the lime."), (4.0, "Pick it up.")], events=[("Slide", "o6", 1.0, 2.5)]
    )
    assert (s[1].status, s[1].targets) == ("ok", ["o6"])


def test_facts_are_closed_world():
    g, s = _run(
        [(3.0, "The box the person put down is fragile."), (4.0, "Put away the fragile box.")],
        events=[("PutDown", "o2", 1.0, 2.5)],
    )
    assert (s[1].status, s[1].targets) == ("ok", ["o2"])
    b = g.state.belief("Fragile", ["o1", "o2"])
    assert b["o2"] > 0.9 and b["o1"] < 0.3  # nobody said the red box is fragile


def test_a_fact_nobody_stated_is_no_referent():
    _, s = _run([(1.0, "Put away the fragile box.")])
    assert s[0].status == "no-referent" and "Fragile" in s[0].message


def test_a_negation_lowers_exactly_its_referent():
    g, s = _run(
        [
            (1.0, "The cup on the table is mine."),
            (2.0, "The red cup is not mine."),
            (3.0, "Lift my cup."),
        ]
    )
    assert (s[2].status, s[2].targets) == ("ok", ["o5"])
    b = g.state.belief("Mine", ["o4", "o5"])
    assert b["o4"] < 0.5 < b["o5"]
    # and a correction: every cup denied leaves nothing to lift
    _, s = _run(
        [
            (1.0, "The cup on the table is mine."),
            (2.0, "The red cup is not mine."),
            (3.0, "No, the green cup isn't mine either."),
            (4.0, "Lift my cup."),
        ]
    )
    assert s[3].status == "no-referent"


def test_an_action_the_robot_cannot_do_is_not_understood():
    _, s = _run([(1.0, "Push the red box to the left.")])
    assert s[0].status == "not-understood" and "cannot" in s[0].message


def test_an_excluded_object_is_never_the_target():
    _, s = _run([(1.0, "Point at the cup, not the green one.")])
    assert (s[0].status, s[0].targets) == ("ok", ["o4"])
