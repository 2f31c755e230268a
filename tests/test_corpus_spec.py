"""Spec files: parsing, validation messages, dry runs (no rendering)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tgg_cli.cli import app
from tgg_cli.corpus.spec import episode_from_json, load_spec
from tgg_cli.errors import InputError

EXAMPLES = Path(__file__).resolve().parents[1] / "corpus" / "examples"


def _episode(**over):
    d = {
        "id": "e1",
        "objects": [
            {"id": "o1", "kind": "red-box", "at": [0.8, -0.1]},
            {"id": "o2", "kind": "green-lime", "on": "o1"},
            {"id": "o3", "kind": "yellow-cup", "at": [0.7, 0.2], "held": True},
        ],
        "actions": [{"action": "put-down", "object": "o3", "to": [0.7, 0.2]}],
        "command": {
            "text": "Lift the cup that I put down.",
            "action": "pick-up",
            "refer": {"class": "cup", "event": "put-down"},
        },
    }
    d.update(over)
    return d


def test_a_good_episode_parses_with_times():
    e = episode_from_json(
        _episode(
            sentences=[
                {
                    "text": "The cup I will put down is mine.",
                    "before": 0,
                    "fact": "mine",
                    "refer": {"class": "cup", "event": "put-down", "tense": "future"},
                }
            ]
        )
    )
    assert e.id == "e1" and e.objects[1].on == "o1" and e.objects[2].held
    assert e.duration == pytest.approx(0.4 + 3.0 + 0.6)
    assert e.sentence_time(e.sentences[0]) < e.clip_start(0)
    assert e.command_time < e.duration


@pytest.mark.parametrize(
    "over, words",
    [
        (
            {"objects": [{"id": "o1", "kind": "teapot", "at": [0.8, 0]}]},
            ["objects[0].kind", "teapot"],
        ),
        ({"actions": [{"action": "juggle", "object": "o3"}]}, ["actions[0].action", "juggle"]),
        ({"actions": [{"action": "slide", "object": "o9"}]}, ["actions[0].object", "o9"]),
        ({"actions": [{"action": "slide", "object": "o1"}]}, ["actions[0]", "free hand"]),
        ({"command": {"text": "x", "action": "dance", "refer": {}}}, ["command.action"]),
        (
            {"command": {"text": "x", "action": "point", "refer": {"colr": "red"}}},
            ["command.refer"],
        ),
        (
            {"objects": [{"id": "o1", "kind": "red-box", "at": [3.0, 0]}]},
            ["objects[0].at", "off the table"],
        ),
        ({"expected": {"action": "point", "targets": ["o7"]}}, ["expected.targets", "o7"]),
    ],
)
def test_malformed_episodes_name_the_episode_and_field(over, words):
    with pytest.raises(InputError) as e:
        episode_from_json(_episode(**over))
    msg = str(e.value)
    assert "episode 'e1'" in msg
    for w in words:
        assert w in msg


def test_negated_sentence_and_empty_targets_round_trip():
    e = episode_from_json(
        _episode(
            sentences=[
                {
                    "text": "The cup is not mine.",
                    "fact": "mine",
                    "negated": True,
                    "refer": {"class": "cup"},
                }
            ],
            command={"text": "Lift my cup.", "action": "pick-up", "refer": {"fact": "mine"}},
            expected={"action": "pick-up", "targets": []},
        )
    )
    assert e.sentences[0].negated is True and e.expected == {"action": "pick-up", "targets": []}
    again = episode_from_json(e.to_json())
    assert again.sentences[0].negated is True and again.expected["targets"] == []
    # an affirmative sentence's JSON is unchanged (no "negated" key)
    plain = episode_from_json(
        _episode(
            sentences=[{"text": "The cup is mine.", "fact": "mine", "refer": {"class": "cup"}}]
        )
    )
    assert "negated" not in plain.to_json()["sentences"][0]
    with pytest.raises(InputError, match="negated"):
        episode_from_json(
            _episode(
                sentences=[
                    {"text": "x", "fact": "mine", "negated": "yes", "refer": {"class": "cup"}}
                ]
            )
        )


def test_yaml_on_key_is_not_a_boolean(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text(
        "episodes:\n  - id: y\n    objects:\n      - {id: o1, kind: red-box, at: [0.8, 0]}\n"
        "      - {id: o2, kind: green-lime, on: o1}\n    actions: []\n"
        "    command: {text: Point at the fruit on the box., action: point,\n"
        "              refer: {class: fruit, on: box}}\n"
    )
    _, eps = load_spec(p)
    assert eps[0].objects[1].on == "o1"
    assert eps[0].command.refer == {"class": "fruit", "on": "box"}


def test_cli_malformed_spec_exits_2_without_traceback(tmp_path):
    p = tmp_path / "bad.json"
    p.write_text(json.dumps({"episodes": [_episode(actions=[{"action": "fly", "object": "o3"}])]}))
    r = CliRunner().invoke(app, ["corpus", "build", "--spec", str(p), "-o", str(tmp_path / "out")])
    assert r.exit_code == 2
    assert "episode 'e1'" in r.output and "actions[0].action" in r.output
    assert "Traceback" not in r.output
    assert not (tmp_path / "out" / "index.json").exists()


def test_worked_examples_dry_run_with_expected_answers():
    want = {
        "example-a": ("pick-up", 1),
        "example-b": ("pick-up", 1),
        "example-c": ("pack-up", 2),
        "example-d": ("pick-up", 1),
        "example-e": ("point", 1),
    }
    files = sorted(EXAMPLES.glob("*.yaml"))
    assert len(files) == 5
    for f in files:
        r = CliRunner().invoke(app, ["corpus", "build", "--spec", str(f), "--dry-run", "--json"])
        assert r.exit_code == 0, r.output
        doc = json.loads(r.stdout)
        (e,) = doc["episodes"]
        action, n = want[e["id"]]
        assert e["expected"]["action"] == action and len(e["expected"]["targets"]) == n
        assert {"id", "kind", "clips", "sentences", "command", "expected"} <= set(e)


@pytest.mark.slow
def test_builtin_dry_run_json_has_both_kinds():
    r = CliRunner().invoke(app, ["corpus", "build", "--dry-run", "--json", "--episodes", "2"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert len(doc["clips"]) == 2 and len(doc["episodes"]) == 2
    assert {e["kind"] for e in doc["episodes"]} == {"short", "long"}
    for e in doc["episodes"]:
        assert e["expected"]["action"] in ("pick-up", "point", "pack-up")
        assert all(c.startswith("c") for c in e["clips"])
    assert doc["clips"][0]["caption"].startswith("the person ")
