"""`tgg parse` on the command line."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from tgg_cli.cli import app

runner = CliRunner()


def test_parse_json():
    r = runner.invoke(app, ["parse", "The box I put down on the table is mine.", "--json"])
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["text"] == "The box I put down on the table is mine."
    (clause,) = doc["clauses"]
    assert clause["mood"] == "declarative"
    assert clause["logical_form"] == "Human(x) ∧ PutDown(x,y) ∧ Box(y) ∧ On(y,z) ∧ Table(z)"
    assert clause["asserts"][0]["name"] == "Mine"


def test_parse_json_command():
    r = runner.invoke(app, ["parse", "put the cup on the tray. the box is mine", "--json"])
    assert r.exit_code == 0, r.output
    imp, dec = json.loads(r.stdout)["clauses"]
    assert (imp["action"], imp["target"], imp["destination"]) == ("Place", ["x"], "y")
    assert dec["mood"] == "declarative" and "action" not in dec


def test_parse_readable():
    r = runner.invoke(app, ["parse", "pick up the red object the person put down"])
    assert r.exit_code == 0, r.output
    assert "imperative" in r.stdout
    assert "Human(x) ∧ PutDown(x,y) ∧ Red(y) ∧ Object(y)" in r.stdout
    assert "PickUp" in r.stdout


def test_parse_warns_on_dropped_modifier_on_stderr():
    r = runner.invoke(app, ["parse", "pick up the shiny cup", "--json"])
    assert r.exit_code == 0
    json.loads(r.stdout)  # stdout is only the JSON document
    assert "shiny" in r.stderr


def test_parse_error_exit_2_one_line():
    r = runner.invoke(app, ["parse", "pick up the box quickly zorp"])
    assert r.exit_code == 2
    assert "error:" in r.stderr and "Traceback" not in r.output
    assert len(r.stderr.strip().splitlines()) <= 2
    assert r.stdout == ""
