"""Baxter planning: IK reach, waypoints, timing, MuJoCo outcome checks, the CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from tgg_cli import scene
from tgg_cli.cli import app
from tgg_cli.errors import InputError, PlanningError
from tgg_cli.planning import (
    Plan,
    example_objects,
    example_plan,
    link_poses,
    make_plan,
    robot_visual_meshes,
    simulate,
)
from tgg_cli.planning import robot as R
from tgg_cli.planning.plan import approach_axis
from tgg_cli.planning.sim import _axis_distance
from tgg_cli.recording.types import Annotation, WorldObject

runner = CliRunner()


@pytest.fixture(scope="module")
def pick_plan() -> Plan:
    return example_plan("pick-up")


@pytest.fixture(scope="module")
def pick_result(pick_plan):
    return simulate(pick_plan)


def _can(x, y, oid="c1"):
    return WorldObject(
        oid, "can", "green", "small", (x, y, scene.TABLE_TOP_Z + 0.05), (0.066, 0.066, 0.10)
    )


# --- robot model --------------------------------------------------------------------


def test_urdf_is_found_and_ros_package_path_points_at_share():
    import os

    share = R.share_dir()
    assert R.urdf_path().is_file()
    assert str(share) in os.environ["ROS_PACKAGE_PATH"].split(os.pathsep)


def test_rest_posture_mirrors_between_arms():
    left, right = R.rest_posture("left"), R.rest_posture("right")
    assert left.shape == (7,)
    np.testing.assert_allclose(left[[1, 3, 5]], right[[1, 3, 5]])  # s1, e1, w1 equal
    np.testing.assert_allclose(left[[0, 2, 4, 6]], -right[[0, 2, 4, 6]])


def test_link_poses_follow_the_joints():
    names = R.arm_joint_names("left")
    q = R.rest_posture("left")
    a = link_poses(q, names)
    q2 = q.copy()
    q2[0] += 0.3  # turn the left shoulder
    b = link_poses(q2, names)
    assert np.allclose(a["right_wrist"], b["right_wrist"])  # other arm still
    assert not np.allclose(a["left_wrist"][:3, 3], b["left_wrist"][:3, 3])
    for T in a.values():
        assert T.shape == (4, 4)
        np.testing.assert_allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3), atol=1e-9)


def test_visual_meshes_are_dae_files_on_disk():
    meshes = robot_visual_meshes()
    assert len(meshes) > 10
    links = {m[0] for m in meshes}
    assert {"left_upper_shoulder", "right_wrist", "torso"} <= links
    for _, path, M in meshes:
        assert path.is_file() and path.suffix.lower() == ".dae"
        assert M.shape == (4, 4)


def test_ik_reaches_a_point_with_the_asked_axis():
    m = R.baxter()
    p = np.array([0.70, 0.20, -0.05])
    axis = approach_axis(m.shoulder("left"), p, 20.0)
    q, err, ang = m.solve("left", R.ready_posture("left"), p, axis, steps=10, iterations=15)
    assert err < 1e-3 and ang < 1e-2
    T = m.gripper_pose("left", q)
    np.testing.assert_allclose(T[:3, 3], p, atol=1e-3)
    lim = R.urdf_joint_limits()
    for name, v in zip(R.arm_joint_names("left"), q, strict=True):
        assert lim[name][0] - 1e-6 <= v <= lim[name][1] + 1e-6


def test_approach_axis_tilts_away_from_the_shoulder():
    sh = np.array([0.0, 0.3, 0.4])
    a = approach_axis(sh, np.array([1.0, 0.3, 0.0]), 30.0)
    np.testing.assert_allclose(np.linalg.norm(a), 1.0)
    assert a[2] == pytest.approx(-np.cos(np.radians(30)))
    assert a[0] == pytest.approx(np.sin(np.radians(30)))


# --- plans --------------------------------------------------------------------------


def test_pick_up_plan_waypoints_and_velocity_limits(pick_plan):
    p = pick_plan
    assert p.joint_names[:7] == R.arm_joint_names(p.arm)
    assert p.q.shape == (len(p.times), 8)
    names = [w["name"] for w in p.waypoints]
    assert names == ["pre-grasp o1", "grasp o1", "lift o1"]
    target = np.asarray(p.targets[0].position)
    grasp = np.asarray(p.waypoints[1]["position"])
    lift = np.asarray(p.waypoints[2]["position"])
    assert grasp[2] < target[2] + p.targets[0].extent[2] / 2  # inside the object's top
    assert lift[2] - grasp[2] == pytest.approx(0.15)
    # the joint speed stays within the URDF velocity limits
    lim = R.urdf_joint_limits()
    vmax = np.array([lim[n][2] for n in p.joint_names[:7]])
    speed = np.abs(np.diff(p.q[:, :7], axis=0)) / np.diff(p.times)[:, None]
    assert np.all(speed <= vmax * 1.001)
    # gripper closes once, before the lift, after the grasp waypoint
    assert [e["gripper"] for e in p.events] == ["close"]
    assert p.waypoints[1]["t"] <= p.events[0]["t"] <= p.waypoints[2]["t"]
    assert p.ik_error_m < 0.005


def test_plan_json_round_trip(pick_plan):
    d = json.loads(json.dumps(pick_plan.to_json()))
    assert {
        "action",
        "targets",
        "destination",
        "objects",
        "arm",
        "times",
        "joint_names",
        "q",
        "waypoints",
    } <= set(d)
    assert set(d["targets"][0]) >= {"id", "position", "size"}
    back = Plan.from_json(d)
    assert back.action == "pick-up" and back.arm == pick_plan.arm
    np.testing.assert_allclose(back.q, pick_plan.q, atol=1e-5)
    assert [o.id for o in back.objects] == [o.id for o in pick_plan.objects]


@pytest.mark.parametrize(
    "doc, match",
    [
        ([], "JSON object"),
        ({"action": "fly", "targets": [{"id": "a", "position": [0.7, 0, -0.1]}]}, "action"),
        ({"action": "pick-up", "targets": []}, "target"),
        ({"action": "pick-up", "targets": [{"id": "a", "position": [0.7, 0]}]}, "3 values"),
        (
            {
                "action": "pick-up",
                "targets": [{"id": "a", "position": [0.7, 0, -0.1]}],
                "q": [[0.0]],
                "times": [0.0],
                "joint_names": ["x"],
            },
            "trajectory",
        ),
    ],
)
def test_bad_plan_json_is_an_input_error(doc, match):
    with pytest.raises(InputError, match=match):
        Plan.from_json(doc)


def test_plan_json_without_trajectory_is_planned():
    d = {
        "action": "point",
        "targets": [{"id": "c1", "position": [0.7, -0.1, -0.1], "size": [0.06, 0.06, 0.1]}],
        "destination": None,
        "objects": [],
    }
    p = Plan.from_json(d)
    assert p.action == "point" and p.arm == "right" and len(p.times) > 10


def test_out_of_reach_target_raises_planning_error():
    with pytest.raises(PlanningError, match=r"target 1\.\d m from the shoulder, beyond reach"):
        make_plan("pick-up", [_can(1.6, 0.0)], [])


def test_place_needs_a_destination():
    with pytest.raises(InputError, match="destination"):
        make_plan("place", [_can(0.7, 0.1)], [])


def test_arm_is_chosen_by_side():
    assert make_plan("point", [_can(0.75, 0.25)], []).arm == "left"
    assert make_plan("point", [_can(0.75, -0.25)], []).arm == "right"


# --- simulation ---------------------------------------------------------------------


def test_pick_up_succeeds_in_simulation(pick_result, pick_plan):
    r = pick_result
    assert r.success, r.message
    assert r.checks["o1_lifted"] and r.checks["o1_held"] and r.checks["o1_grasped"]
    assert r.checks["o1_height_m"] >= 0.10
    assert r.checks["no_table_collision"] and r.checks["joint_limits_respected"]
    assert r.q.shape == (len(r.times), len(pick_plan.joint_names))
    # the simulated arm tracks the planned trajectory
    planned = np.array([np.interp(r.times, pick_plan.times, pick_plan.q[:, j]) for j in range(7)]).T
    assert np.max(np.abs(planned - r.q[:, :7])) < 0.05
    # the objects that were not touched stay put
    for oid in ("o2", "o3"):
        P = r.object_poses[oid]
        assert np.linalg.norm(P[-1, :3] - P[0, :3]) < 0.005


def test_a_plan_that_misses_the_object_fails():
    plan = example_plan("pick-up")
    moved = [
        WorldObject(
            o.id,
            o.cls,
            o.colour,
            o.size,
            (o.position[0], o.position[1] - 0.2, o.position[2]) if o.id == "o1" else o.position,
            o.extent,
        )
        for o in plan.objects
    ]
    plan.objects = moved  # the object is elsewhere than the plan believed
    r = simulate(plan)
    assert not r.success
    assert r.checks["o1_grasped"] is False and r.checks["o1_lifted"] is False
    assert "failed" in r.message


def test_point_and_place_succeed():
    objs = example_objects()
    pt = simulate(make_plan("point", [objs[2]], objs))
    assert pt.success, pt.message
    assert pt.checks["o3_axis_distance_m"] <= 0.03
    assert 0.20 <= pt.checks["o3_gripper_distance_m"] <= 0.30
    dest = (0.68, -0.30, scene.TABLE_TOP_Z)
    pl = simulate(make_plan("place", [objs[1]], objs, dest))
    assert pl.success, pl.message
    assert pl.checks["o2_place_error_m"] <= 0.03


@pytest.mark.slow
def test_pack_up_two_targets_go_into_the_bin():
    plan = example_plan("pack-up")
    assert [e["gripper"] for e in plan.events] == ["close", "open", "close", "open"]
    r = simulate(plan)
    assert r.success, r.message
    assert r.checks["o1_in_bin"] and r.checks["o2_in_bin"]


def test_axis_distance():
    tip = np.zeros(3)
    axis = np.array([1.0, 0.0, 0.0])
    assert _axis_distance(tip, axis, np.array([0.25, 0.02, 0.0])) == pytest.approx(0.02)
    assert _axis_distance(tip, axis, np.array([-0.1, 0.0, 0.0])) == pytest.approx(0.1)


# --- command line -------------------------------------------------------------------


def test_cli_example_then_simulate_json(tmp_path):
    res = runner.invoke(app, ["simulate", "--example", "point"])
    assert res.exit_code == 0, res.output
    plan_path = tmp_path / "plan.json"
    plan_path.write_text(res.stdout)
    res = runner.invoke(app, ["simulate", str(plan_path), "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["success"] is True and doc["checks"]["o1_pointed"] is True
    assert isinstance(doc["ik_error_m"], float)


def test_cli_unreachable_exits_1(tmp_path):
    p = tmp_path / "far.json"
    p.write_text(
        json.dumps(
            {
                "action": "pick-up",
                "objects": [],
                "targets": [{"id": "a", "position": [1.9, 0.0, -0.1], "size": [0.06, 0.06, 0.1]}],
            }
        )
    )
    res = runner.invoke(app, ["simulate", str(p), "--json"])
    assert res.exit_code == 1
    doc = json.loads(res.stdout)
    assert doc["success"] is False and "beyond reach" in doc["message"]


def test_cli_bad_input_exits_2(tmp_path):
    p = tmp_path / "bad.json"
    p.write_text("{not json")
    res = runner.invoke(app, ["simulate", str(p)])
    assert res.exit_code == 2
    assert "not a JSON plan" in res.output and "Traceback" not in res.output
    res = runner.invoke(app, ["simulate", str(tmp_path / "missing.json")])
    assert res.exit_code == 2
    res = runner.invoke(app, ["simulate", "--example", "dance"])
    assert res.exit_code == 2


def test_cli_recording_annotation(tmp_path):
    from tgg_cli.recording import RecordingWriter

    objs = example_objects()
    path = tmp_path / "rec.mcap"
    with RecordingWriter(path) as w:
        w.write_world_model(0.0, objs)
        w.write_annotation(1.0, Annotation(1.0, "point at the fruit", "point", ["o3"]))
    res = runner.invoke(app, ["simulate", str(path), "--json"])
    assert res.exit_code == 0, res.output
    doc = json.loads(res.stdout)
    assert doc["success"] is True
    assert doc["commands"][0]["command"] == "point at the fruit"


@pytest.mark.slow
def test_video_is_written_atomically(tmp_path):
    import cv2

    from tgg_cli.errors import TggError

    out = tmp_path / "sim.mp4"
    try:
        r = simulate(example_plan("point"), video=out, video_size=(96, 72))
    except TggError as e:  # no offscreen GL on this machine
        pytest.skip(str(e))
    assert r.success
    cap = cv2.VideoCapture(str(out))
    n = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
    ok, frame = cap.read()
    cap.release()
    assert ok and frame.shape == (72, 96, 3)
    assert n >= int(r.sim_time * 15 * 0.8)
    assert [p.name for p in tmp_path.iterdir()] == ["sim.mp4"]  # no temp file left


def test_pack_up_from_the_far_right_relays_between_the_arms():
    """No single arm takes this can from the far right corner to the bin (on the
    left): one arm puts it down mid-table, the other packs it from there."""
    can = WorldObject(
        "c1", "can", "green", "large", (0.90, -0.38, scene.TABLE_TOP_Z + 0.06), (0.07, 0.07, 0.12)
    )
    plan = make_plan("pack-up", [can], [can])
    assert plan.arm == "both" and len(plan.joint_names) == 16
    ev = [(e["arm"], e["gripper"]) for e in plan.events]
    assert [g for _, g in ev] == ["close", "open", "close", "open"]
    assert ev[0][0] == ev[1][0] != ev[2][0] == ev[3][0]
    put_down = plan.waypoints[[w["name"] for w in plan.waypoints].index("lower c1")]["position"]
    assert abs(put_down[1]) < 0.3  # put down mid-table, not in the bin
    d = Plan.from_json(json.loads(json.dumps(plan.to_json())))
    assert d.arm == "both" and d.q.shape == plan.q.shape
    r = simulate(plan)
    assert r.success, r.message
    assert r.checks["c1_in_bin"]


def test_robot_table_contact_is_detected(monkeypatch):
    """Raise the table under a finished plan: the gripper now digs into it."""
    plan = example_plan("pick-up")  # grasp point 9 cm above the table
    target = plan.targets[0]
    monkeypatch.setattr(scene, "TABLE_TOP_Z", scene.TABLE_TOP_Z + 0.12)
    plan.objects = [
        WorldObject(
            o.id,
            o.cls,
            o.colour,
            o.size,
            (o.position[0], o.position[1], o.position[2] + 0.12),
            o.extent,
        )
        for o in plan.objects
    ]
    plan.targets = [o for o in plan.objects if o.id == target.id]
    r = simulate(plan)
    assert r.checks["no_table_collision"] is False
    assert r.checks["table_penetration_m"] > 0.002
    assert not r.success
