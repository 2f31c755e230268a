"""`--rrd` on `tgg simulate`: the .rrd read back with rerun's own tools."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from tgg_cli.cli import app
from tgg_cli.viz import rrd_entity_paths

runner = CliRunner()


def test_simulate_rrd_has_robot_objects_and_target(tmp_path):
    plan = tmp_path / "plan.json"
    r = runner.invoke(app, ["simulate", "--example", "point"])
    assert r.exit_code == 0, r.output
    plan.write_text(r.stdout)
    out = tmp_path / "sim.rrd"
    r = runner.invoke(app, ["simulate", str(plan), "--rrd", str(out), "--json"])
    assert r.exit_code == 0, r.output
    assert json.loads(r.stdout)["success"] is True
    paths = rrd_entity_paths(out)
    assert any(p.startswith("world/robot/") for p in paths)
    assert "world/target" in paths
    assert "world/scene/table" in paths
    objs = [p for p in paths if p.startswith("world/objects/")]
    assert objs and all(paths[p]["temporal"] for p in objs)
