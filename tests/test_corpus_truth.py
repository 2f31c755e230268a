"""Ground truth from trajectories and reference resolution (tgg_cli.corpus.truth)."""

from __future__ import annotations

import numpy as np
import pytest

from tgg_cli.corpus.catalogue import CATALOGUE
from tgg_cli.corpus.truth import Event, GroundTruth, check_refer, detect_events
from tgg_cli.errors import InputError


def _traj(n, start, end, lift=0.0):
    s = np.linspace(0.0, 1.0, n)[:, None]
    p = np.asarray(start) + (np.asarray(end) - np.asarray(start)) * s
    p[:, 2] += lift * np.sin(np.pi * s[:, 0])
    return p


def test_detect_events_from_positions_and_grasp():
    n = 10
    t = np.arange(2 * n) / 15.0
    still = np.tile([0.8, 0.0, -0.1], (2 * n, 1))
    slid = np.vstack(
        [_traj(n, [0.7, 0.2, -0.1], [0.7, 0.05, -0.1]), np.tile([0.7, 0.05, -0.1], (n, 1))]
    )
    toward = np.vstack(
        [np.tile([0.9, -0.2, -0.1], (n, 1)), _traj(n, [0.9, -0.2, -0.1], [0.75, -0.2, -0.1], 0.03)]
    )
    picked = np.vstack(
        [_traj(n, [0.8, 0.3, -0.1], [0.8, 0.3, 0.1]), np.tile([0.8, 0.3, 0.1], (n, 1))]
    )
    # "p" is grasped during clip 0 and released during clip 1
    held = [None] + ["p"] * n + [None] * (n - 1)
    pos = {"still": still, "slid": slid, "toward": toward, "p": picked}
    ev = detect_events(t, pos, held, [(0, n - 1), (n, 2 * n - 1)])
    got = {(e.clip, e.action, e.object) for e in ev}
    assert (0, "slide", "slid") in got
    assert (1, "move-toward", "toward") in got
    assert (0, "pick-up", "p") in got
    assert (1, "put-down", "p") in got
    assert not any(e.object == "still" for e in ev)


def _gt():
    kinds = {
        "o1": CATALOGUE["red-apple"],
        "o2": CATALOGUE["green-lime"],
        "o3": CATALOGUE["red-cup"],
        "o4": CATALOGUE["red-box"],
        "o5": CATALOGUE["green-cup"],
    }
    t = np.array([0.0, 3.4, 6.4])
    support = {
        "o1": ["table", "table", "table"],
        "o2": ["o4", "o4", "table"],
        "o3": ["table", None, "table"],
        "o4": ["table"] * 3,
        "o5": ["table"] * 3,
    }
    events = [
        Event(0, "pick-up", "o3", 0.4, 3.4),
        Event(1, "put-down", "o3", 3.4, 6.4),
        Event(1, "slide", "o5", 3.4, 6.4),
    ]
    return GroundTruth(kinds, t, support, events)


def test_resolve_attributes_events_relations():
    gt = _gt()
    assert gt.resolve({"class": "object", "colour": "red"}, 7.0) == {"o1", "o3", "o4"}
    assert gt.resolve({"class": "object", "colour": "red", "event": "put-down"}, 7.0) == {"o3"}
    # before the put-down happened, nothing was put down yet
    assert gt.resolve({"class": "cup", "event": "put-down"}, 2.0) == set()
    # a future reference made at the start resolves to what happens later
    assert gt.resolve({"class": "cup", "event": "put-down", "tense": "future"}, 0.3) == {"o3"}
    # "on the table" depends on the time: the lime is on the box until the end
    assert gt.resolve({"class": "fruit", "on": "table"}, 3.5) == {"o1"}
    assert gt.resolve({"class": "fruit", "on": "table"}, 6.5) == {"o1", "o2"}
    assert gt.resolve({"class": "fruit", "on": "box"}, 1.0) == {"o2"}
    assert gt.resolve({"kind": "red-box"}, 1.0) == {"o4"}


def test_facts_fuse_by_intersection_and_aggregate_by_union():
    gt = _gt()
    gt.state("mine", {"class": "fruit", "on": "table"}, 6.5)  # apple, lime
    gt.state("mine", {"class": "object", "colour": "green"}, 6.5)  # lime, green cup
    assert gt.command({"fact": "mine"}, 7.0) == {"o2"}
    gt.state("snack", {"and": [{"class": "box"}, {"class": "cup", "colour": "green"}]}, 6.5)
    assert gt.command({"fact": "snack"}, 7.0) == {"o4", "o5"}
    # a pronoun refers to the last referent
    gt.state("oldest", {"class": "cup", "event": "put-down"}, 6.5)
    assert gt.command({"it": True}, 7.0) == {"o3"}


def test_negated_statement_removes_its_referents_from_the_fact():
    gt = _gt()
    gt.state("mine", {"class": "cup", "on": "table"}, 6.5)  # red cup, green cup
    gt.state("mine", {"class": "cup", "colour": "red"}, 6.5, negated=True)  # not the red one
    assert gt.command({"fact": "mine", "class": "cup"}, 7.0) == {"o5"}
    gt.state("mine", {"class": "cup", "colour": "green"}, 6.5, negated=True)  # nor the green one
    assert gt.command({"fact": "mine"}, 7.0) == set()
    # a denial said first still holds against a later affirmative statement
    gt2 = _gt()
    gt2.state("snack", {"class": "fruit"}, 6.5, negated=True)
    gt2.state("snack", {"class": "object", "colour": "red"}, 6.5)  # apple, cup, box
    assert gt2.command({"fact": "snack"}, 7.0) == {"o3", "o4"}


@pytest.mark.parametrize(
    "bad",
    [{"colr": "red"}, {"event": "jump"}, {"tense": "later"}, {"and": [{"clas": "cup"}]}, "red"],
)
def test_check_refer_rejects_bad_references(bad):
    with pytest.raises(InputError):
        check_refer(bad, "episode 'x' command.refer")


def test_annotate_expected_empty_targets_agrees_with_an_ill_posed_command():
    from tgg_cli.corpus.record import annotate
    from tgg_cli.corpus.spec import episode_from_json

    def spec(refer, targets):
        return episode_from_json(
            {
                "id": "e",
                "objects": [
                    {"id": "o1", "kind": "red-cup", "at": [0.7, 0.2]},
                    {"id": "o2", "kind": "green-cup", "at": [0.9, -0.2]},
                ],
                "actions": [
                    {"action": "slide", "object": "o1"},
                    {"action": "slide", "object": "o2"},
                ],
                "command": {"text": "x", "action": "point", "refer": refer},
                "expected": {"action": "point", "targets": targets},
            }
        )

    t = np.array([0.0, 3.4, 6.4])
    support = {"o1": ["table"] * 3, "o2": ["table"] * 3}
    events = [Event(0, "slide", "o1", 0.4, 3.4), Event(1, "slide", "o2", 3.4, 6.4)]
    both = {"class": "cup", "event": "slide"}  # two cups: ambiguous
    none = {"class": "box", "event": "slide"}  # no box: no referent
    one = {"class": "cup", "colour": "green", "event": "slide"}  # well-posed
    for refer, targets, agrees, ok in [
        (both, [], True, False),
        (none, [], True, False),
        (one, [], False, True),
        (one, ["o2"], True, True),
    ]:
        ann, info = annotate(spec(refer, targets), t, support, events)
        assert info == {"well_posed": ok, "agrees_with_spec": agrees}, refer
