"""MuJoCo simulation of a plan: Baxter, the table, the bin and the objects.

The MuJoCo model is generated from the example-robot-data URDF at run time: the
URDF's visual meshes (DAE, which MuJoCo cannot read) and its two mesh collision
geometries (torso, pedestal) are dropped, the arms keep the URDF's collision
primitives (cylinders, boxes), and the torso and pedestal are drawn as plain
shapes.  The compiled robot is cached as MJCF under ``~/.cache/tgg/planning`` (or
``$TGG_CACHE``), keyed by a hash of its text.  For a video only, the DAE visual
meshes are converted (``tgg_cli.viz.collada``, simplified on a 8 mm grid) and
added as geoms that show but never collide, and the primitives are hidden.

Collision bits (contype / conaffinity): robot geoms never collide with each other;
arm links collide with the table, the bin and the objects; the fingers collide with
the table and the bin only.  **Grasping is a weld**: when the plan closes the
gripper, and the gripper's tip is inside the target's box (within ``grasp_slack``),
a weld equality between the gripper and the object is switched on with their
current relative pose and the object stops colliding with the robot; opening the
gripper switches the weld off.  The electric gripper opens 4 cm at most, less than
most corpus objects, so a finger grasp would not hold them.

Every arm joint has a position actuator that tracks the plan's trajectory; the
robot's links are gravity-compensated.
"""

from __future__ import annotations

import functools
import os
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tgg_cli import scene
from tgg_cli.atomic import atomic_path
from tgg_cli.errors import InputError, TggError
from tgg_cli.recording.types import WorldObject

from . import robot as R
from .plan import Plan

os.environ.setdefault("MUJOCO_GL", "egl")

# contype / conaffinity bits
_ARM, _STATIC, _OBJECT, _FINGER, _HELD = 1, 2, 4, 8, 16


@dataclass
class SimConfig:
    """Hyper-parameters of the simulation and of its success checks."""

    timestep: float = 0.004  # physics step [s]
    settle_time: float = 0.3  # objects settle before the plan starts [s]
    end_time: float = 0.8  # the last command is held this long after the plan [s]
    kp_shoulder: float = 3000.0  # position gain of s0, s1, e0, e1 [N m / rad]
    kp_wrist: float = 800.0  # position gain of w0, w1, w2 [N m / rad]
    damping_ratio: float = 1.0  # joint damping as a fraction of critical (unit inertia)
    grasp_slack: float = 0.015  # gripper tip may be this far outside the target's box [m]
    lift_min: float = 0.10  # pick-up: object base this far above the table [m]
    place_tolerance: float = 0.03  # place: base within this distance of the destination [m]
    point_tolerance: float = 0.03  # point: axis within this distance of the centre [m]
    rest_speed: float = 0.02  # placed objects must move slower than this [m/s]
    table_penetration: float = 0.002  # robot-table contacts deeper than this count [m]
    limit_tolerance: float = 0.01  # joint values beyond the URDF range by more count [rad]


@dataclass
class SimResult:
    """What the simulation of a plan measured at its end.

    Attributes
    ----------
    success : bool
        Every check passed.
    checks : dict
        Named checks (bool) and the measurements behind them (float, metres).
    ik_error_m : float
        The largest IK position error over the plan's waypoints [m].
    times : array, shape (n_samples,)
        Simulation times [s] from the start of the plan.
    q : array, shape (n_samples, len(joint_names))
        Joint values actually simulated, same columns as ``Plan.q``.
    message : str
        One line: what succeeded or which check failed.
    """

    success: bool
    checks: dict[str, bool | float]
    ik_error_m: float
    times: np.ndarray
    q: np.ndarray
    message: str
    object_poses: dict[str, np.ndarray] = field(
        default_factory=dict
    )  # id -> (n_samples, 7) pos+quat
    sim_time: float = 0.0  # simulated seconds
    wall_time: float = 0.0  # wall-clock seconds of the physics loop
    cpu_time: float = 0.0  # CPU seconds of the physics loop

    def to_json(self) -> dict:
        return {
            "success": bool(self.success),
            "checks": {
                k: (bool(v) if isinstance(v, bool | np.bool_) else round(float(v), 4))
                for k, v in self.checks.items()
            },
            "ik_error_m": float(self.ik_error_m),
            "message": self.message,
        }


# --- the robot model ---------------------------------------------------------------


def _robot_urdf_text() -> str:
    root = ET.parse(R.urdf_path()).getroot()
    for link in root.iter("link"):
        for v in link.findall("visual"):
            link.remove(v)
        for c in link.findall("collision"):
            if c.find("geometry/mesh") is not None:
                link.remove(c)
    for tag in ("transmission", "gazebo"):
        for el in root.findall(tag):
            root.remove(el)
    mj = ET.SubElement(root, "mujoco")
    ET.SubElement(mj, "compiler", fusestatic="false", discardvisual="false", balanceinertia="true")
    return ET.tostring(root, encoding="unicode")


@functools.lru_cache(maxsize=1)
def robot_mjcf() -> Path:
    """Baxter as MJCF, generated from the URDF once and cached."""
    import mujoco

    spec = mujoco.MjSpec.from_string(_robot_urdf_text())
    return R.write_cached("baxter.xml", spec.to_xml())


def _quat_from_matrix(M: np.ndarray) -> np.ndarray:
    import mujoco

    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(M, float).ravel())
    return q


def _visual_meshes(spec, cell: float = 0.008) -> None:
    """Add Baxter's visual meshes (converted from DAE) as geoms that only show, and
    hide the collision primitives (geom group 3)."""
    import mujoco

    from tgg_cli.viz.collada import read_collada, simplify

    for g in spec.geoms:
        g.group = 3
    for i, (link, path, M) in enumerate(R.robot_visual_meshes()):
        try:
            mesh = simplify(read_collada(path), cell)
        except TggError:
            continue
        if len(mesh.triangles) == 0:
            continue
        name = f"visual_{i}_{link}"
        spec.add_mesh(
            name=name,
            uservert=mesh.vertices.astype(float).ravel().tolist(),
            userface=mesh.triangles.astype(int).ravel().tolist(),
        )
        rgba = [c / 255 for c in mesh.colour] if mesh.colour else [0.75, 0.1, 0.1, 1.0]
        spec.body(link).add_geom(
            type=mujoco.mjtGeom.mjGEOM_MESH,
            meshname=name,
            pos=M[:3, 3].tolist(),
            quat=_quat_from_matrix(M[:3, :3]).tolist(),
            contype=0,
            conaffinity=0,
            group=1,
            rgba=rgba,
            mass=0.0,
        )


def build_model(
    objects: list[WorldObject], cfg: SimConfig | None = None, visual_meshes: bool = False
):
    """The MuJoCo model of Baxter, the table, the bin and ``objects`` (mujoco.MjModel).

    ``visual_meshes`` adds Baxter's DAE meshes for rendering (about 2 s more)."""
    import mujoco

    cfg = cfg or SimConfig()
    spec = mujoco.MjSpec.from_file(str(robot_mjcf()))
    spec.option.timestep = cfg.timestep
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    spec.visual.global_.offwidth = 640
    spec.visual.global_.offheight = 480
    fingers = {n for arm in R.ARMS for n in R._FINGERS[arm]}
    head_spheres = {
        "collision_head_link_1",
        "collision_head_link_2",
        "head",
        "sonar_ring",
        "screen",
    }
    for body in spec.bodies:
        if body.name == "world":
            continue
        body.gravcomp = 1.0
        for g in body.geoms:
            g.rgba = [0.75, 0.1, 0.1, 1] if "gripper" not in body.name else [0.3, 0.3, 0.3, 1]
            if body.name in head_spheres:
                g.contype = g.conaffinity = 0
                g.group = 3
            elif body.name in fingers or "gripper" in body.name:
                g.contype, g.conaffinity = _FINGER, _STATIC
            else:
                g.contype, g.conaffinity = _ARM, _STATIC | _OBJECT
    torso = spec.body("torso")
    torso.add_geom(
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[0.13, 0.15, 0.30],
        pos=[-0.06, 0, 0.25],
        rgba=[0.75, 0.1, 0.1, 1],
        contype=0,
        conaffinity=0,
    )
    torso.add_geom(
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[0.15, 0.35],
        pos=[-0.06, 0, -0.40],
        rgba=[0.2, 0.2, 0.2, 1],
        contype=0,
        conaffinity=0,
    )
    head = spec.body("head")
    head.add_geom(
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[0.01, 0.11, 0.08],
        pos=[0.12, 0, 0.0],
        rgba=[0.1, 0.1, 0.1, 1],
        contype=0,
        conaffinity=0,
    )
    if visual_meshes:
        _visual_meshes(spec)
    limits = R.urdf_joint_limits()
    for j in spec.joints:
        if j.name in limits:
            j.range = list(limits[j.name][:2])
            j.limited = mujoco.mjtLimited.mjLIMITED_TRUE
            j.armature = 0.05 if "finger" not in j.name else 0.01
            j.damping = [0.5, 0.0, 0.0]
        kp = _gain(j.name, cfg)
        a = spec.add_actuator(name=j.name, target=j.name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        a.set_to_position(kp=kp, kv=_kv(j.name, cfg))
    world = spec.worldbody
    world.add_light(pos=[0.5, 0, 2.0], dir=[0, 0, -1], castshadow=False)
    world.add_geom(
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[3, 3, 0.1],
        pos=[0, 0, -0.93],
        rgba=[0.6, 0.6, 0.6, 1],
        contype=0,
        conaffinity=0,
    )
    boxes = R.scene_boxes()
    for name, rgba in (("table", [0.55, 0.4, 0.25, 1]), ("bin", [0.2, 0.3, 0.6, 1])):
        for i, (c, s) in enumerate(boxes[name]):
            world.add_geom(
                name=f"{name}_{i}",
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[v / 2 for v in s],
                pos=list(c),
                rgba=rgba,
                contype=_STATIC,
                conaffinity=_ARM | _OBJECT | _FINGER | _HELD,
                friction=[1.0, 0.005, 0.0001],
            )
    for o in objects:
        b = world.add_body(name=f"obj_{o.id}", pos=list(o.position))
        b.add_freejoint(name=f"obj_{o.id}")
        ex = np.asarray(o.extent, float) / 2
        rgba = {
            "red": [0.85, 0.15, 0.1, 1],
            "green": [0.1, 0.7, 0.2, 1],
            "yellow": [0.95, 0.85, 0.1, 1],
        }.get(o.colour or "", [0.7, 0.7, 0.7, 1])
        if o.cls == "fruit":
            gt, size = mujoco.mjtGeom.mjGEOM_ELLIPSOID, list(ex)
        elif o.cls in ("cup", "can"):
            gt, size = mujoco.mjtGeom.mjGEOM_CYLINDER, [float(min(ex[:2])), float(ex[2]), 0]
        else:
            gt, size = mujoco.mjtGeom.mjGEOM_BOX, list(ex)
        b.add_geom(
            name=f"obj_{o.id}",
            type=gt,
            size=size,
            rgba=rgba,
            mass=0.15,
            contype=_OBJECT,
            conaffinity=_ARM | _STATIC | _OBJECT | _HELD,
            friction=[1.0, 0.01, 0.01],
            condim=6,
        )
        for arm in R.ARMS:
            spec.add_equality(
                name=f"grasp_{arm}_{o.id}",
                type=mujoco.mjtEq.mjEQ_WELD,
                objtype=mujoco.mjtObj.mjOBJ_BODY,
                name1=R.gripper_frame(arm),
                name2=f"obj_{o.id}",
                active=False,
            )
    try:
        return spec.compile()
    except Exception as e:  # mujoco raises ValueError for a bad model
        raise InputError(f"cannot build the simulation: {e}") from None


def _kv(joint: str, cfg: SimConfig) -> float:
    """Velocity gain: ``damping_ratio`` of critical for a unit (0.02 for fingers) inertia."""
    inertia = 0.02 if "finger" in joint else 1.0
    return 2 * cfg.damping_ratio * float(np.sqrt(_gain(joint, cfg) * inertia))


def _gain(joint: str, cfg: SimConfig) -> float:
    if "finger" in joint:
        return 200.0
    if joint == "head_pan":
        return 50.0
    return cfg.kp_wrist if joint.split("_")[-1].startswith("w") else cfg.kp_shoulder


# --- simulation ----------------------------------------------------------------------


def _axis_distance(tip: np.ndarray, axis: np.ndarray, point: np.ndarray) -> float:
    """Distance [m] from ``point`` to the ray from ``tip`` along ``axis``."""
    v = point - tip
    along = max(0.0, float(v @ axis))
    return float(np.linalg.norm(v - along * axis))


def simulate(
    plan: Plan,
    *,
    video: Path | None = None,
    config: SimConfig | None = None,
    video_size: tuple[int, int] = (320, 240),
) -> SimResult:
    """Run ``plan`` in MuJoCo and check the outcome from the final state.

    Checks: ``pick-up`` — the target's base at least 10 cm above the table and held;
    ``place`` — each target released and resting with its base within 3 cm of the
    destination; ``pack-up`` — each target released inside the bin; ``point`` — the
    gripper's axis passes within 3 cm of the target's centre.  For all: no robot–table
    contact deeper than 2 mm and joint values within the URDF limits.  The ``video``
    appears only when the simulation finished (:func:`tgg_cli.atomic.atomic_path`).
    """
    if video is None:
        return _simulate(plan, None, config, video_size)
    with atomic_path(video) as tmp:
        return _simulate(plan, tmp, config, video_size)


def _simulate(
    plan: Plan, video: Path | None, config: SimConfig | None, video_size: tuple[int, int]
) -> SimResult:
    import mujoco

    cfg = config or SimConfig()
    model = build_model(plan.objects, cfg, visual_meshes=video is not None)
    data = mujoco.MjData(model)
    arms = [a for a in R.ARMS if R.finger_joint(a) in plan.joint_names]
    if not arms:
        raise InputError("plan moves no arm (no finger joint in joint_names)")
    jid = {model.joint(i).name: i for i in range(model.njnt)}
    aid = {model.actuator(i).name: i for i in range(model.nu)}
    rest = {a: R.rest_posture(a) for a in R.ARMS}
    for a in R.ARMS:
        for n, v in zip(R.arm_joint_names(a), rest[a], strict=True):
            data.qpos[model.jnt_qposadr[jid[n]]] = v
            data.ctrl[aid[n]] = v
    cols = [jid[n] for n in plan.joint_names]
    act_cols = [aid[n] for n in plan.joint_names]
    mimic = [
        (
            plan.joint_names.index(R.finger_joint(a)),
            aid[R.finger_joint(a).replace("_l_finger", "_r_finger")],
        )
        for a in arms
    ]
    arm_cols = [c for c, n in zip(cols, plan.joint_names, strict=True) if "finger" not in n]
    for c, v in zip(cols, plan.q[0], strict=True):
        data.qpos[model.jnt_qposadr[c]] = v
    mujoco.mj_forward(model, data)

    grip_body = {a: model.body(R.gripper_frame(a)).id for a in arms}
    obj_body = {o.id: model.body(f"obj_{o.id}").id for o in plan.objects}
    obj_geom = {o.id: model.geom(f"obj_{o.id}").id for o in plan.objects}
    table_geom = model.geom("table_0").id
    robot_bodies = set(range(1, min(obj_body.values(), default=model.nbody)))
    lo = model.jnt_range[arm_cols, 0]
    hi = model.jnt_range[arm_cols, 1]

    renderer, writer = None, None
    if video is not None:
        renderer, writer = _open_video(model, video, video_size)
    frame_dt = 1.0 / scene.CAMERA_FPS
    next_frame = 0.0

    events = sorted(plan.events, key=lambda e: e["t"])
    held: dict[str, str | None] = dict.fromkeys(arms)  # arm -> object it holds
    grasp_ok: dict[str, bool] = {}
    max_pen, max_limit = 0.0, 0.0
    n_steps_plan = int(np.ceil(plan.duration / cfg.timestep))
    n_settle = int(round(cfg.settle_time / cfg.timestep))
    n_end = int(round(cfg.end_time / cfg.timestep))
    sample_every = max(1, int(round(0.02 / cfg.timestep)))
    out_t, out_q = [], []
    poses: dict[str, list[np.ndarray]] = {o.id: [] for o in plan.objects}
    t_plan = plan.times
    qd_ref = np.diff(plan.q, axis=0) / np.diff(t_plan)[:, None]  # (n - 1, n_joints)
    kv_over_kp = np.array([_kv(n, cfg) / _gain(n, cfg) for n in plan.joint_names])
    ff = np.vstack([qd_ref, qd_ref[-1:] * 0]) * kv_over_kp
    wall0, cpu0 = time.perf_counter(), time.process_time()
    ev_i = 0
    for step in range(n_settle + n_steps_plan + n_end):
        t = (step - n_settle) * cfg.timestep
        tc = min(max(t, 0.0), plan.duration)
        k = int(np.clip(np.searchsorted(t_plan, tc) - 1, 0, len(t_plan) - 2))
        w = (tc - t_plan[k]) / (t_plan[k + 1] - t_plan[k])
        target = plan.q[k] * (1 - w) + plan.q[k + 1] * w
        # PD with velocity feed-forward: kp (q_ref - q) + kv (qd_ref - qd)
        data.ctrl[act_cols] = target + ff[k] * (0.0 <= t <= plan.duration)
        for col, act in mimic:
            data.ctrl[act] = -target[col]
        while ev_i < len(events) and t >= events[ev_i]["t"]:
            ev = events[ev_i]
            ev_i += 1
            oid = ev.get("target", "")
            arm = ev.get("arm", arms[0])
            if oid not in obj_body or arm not in arms:
                continue
            gb = grip_body[arm]
            if ev["gripper"] == "close" and held[arm] is None:
                ok = _inside(data.xpos[gb], plan, oid, data, obj_body, cfg.grasp_slack)
                grasp_ok[oid] = ok
                if ok:
                    _weld(model, data, f"grasp_{arm}_{oid}", gb, obj_body[oid], True)
                    model.geom_contype[obj_geom[oid]] = _HELD
                    model.geom_conaffinity[obj_geom[oid]] = _STATIC | _OBJECT
                    held[arm] = oid
            elif ev["gripper"] == "open" and held[arm] == oid:
                _weld(model, data, f"grasp_{arm}_{oid}", gb, obj_body[oid], False)
                model.geom_contype[obj_geom[oid]] = _OBJECT
                model.geom_conaffinity[obj_geom[oid]] = _ARM | _STATIC | _OBJECT | _HELD
                held[arm] = None
        mujoco.mj_step(model, data)
        if step % sample_every == 0:
            for ci in range(data.ncon):
                con = data.contact[ci]
                g1, g2 = con.geom1, con.geom2
                if table_geom in (g1, g2):
                    other_g = g2 if g1 == table_geom else g1
                    if model.geom_bodyid[other_g] in robot_bodies:
                        max_pen = max(max_pen, -float(con.dist))
            qa = data.qpos[model.jnt_qposadr[arm_cols]]
            max_limit = max(max_limit, float(np.max(np.r_[lo - qa, qa - hi])))
            if t >= 0:
                out_t.append(t)
                out_q.append(data.qpos[model.jnt_qposadr[cols]].copy())
                for oid, b in obj_body.items():
                    poses[oid].append(np.r_[data.xpos[b], data.xquat[b]])
        if renderer is not None and t >= next_frame:
            next_frame += frame_dt
            _write_frame(renderer, writer, data)
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
    if writer is not None:
        writer.release()
        renderer.close()

    checks: dict[str, bool | float] = {}
    tip = data.xpos[grip_body[arms[0]]].copy()
    axis = data.xmat[grip_body[arms[0]]].reshape(3, 3)[:, 2].copy()
    holding = set(held.values())
    for tgt in plan.targets:
        oid = tgt.id
        pos = data.xpos[obj_body[oid]].copy()
        base_z = _lowest_point(model, data, obj_geom[oid])
        if plan.action == "pick-up":
            checks[f"{oid}_height_m"] = base_z - scene.TABLE_TOP_Z
            checks[f"{oid}_lifted"] = base_z - scene.TABLE_TOP_Z >= cfg.lift_min
            checks[f"{oid}_held"] = oid in holding
        elif plan.action == "place":
            base = np.array([pos[0], pos[1], base_z])
            err = float(np.linalg.norm(base - np.asarray(plan.destination, float)))
            speed = float(np.linalg.norm(data.cvel[obj_body[oid]][3:]))
            checks[f"{oid}_place_error_m"] = err
            checks[f"{oid}_placed"] = (
                err <= cfg.place_tolerance and oid not in holding and speed < cfg.rest_speed
            )
        elif plan.action == "pack-up":
            bx, by, bz = scene.BIN_CENTRE
            inner = np.array(scene.BIN_SIZE[:2]) / 2 - scene.BIN_WALL
            inside = bool(
                np.all(np.abs(pos[:2] - (bx, by)) <= inner)
                and base_z < bz + scene.BIN_SIZE[2]
                and oid not in holding
            )
            checks[f"{oid}_in_bin"] = inside
        elif plan.action == "point":
            d = _axis_distance(tip, axis, pos)
            checks[f"{oid}_axis_distance_m"] = d
            checks[f"{oid}_gripper_distance_m"] = float(np.linalg.norm(pos - tip))
            checks[f"{oid}_pointed"] = d <= cfg.point_tolerance
        if plan.action != "point":
            checks[f"{oid}_grasped"] = grasp_ok.get(oid, False)
    checks["table_penetration_m"] = max_pen
    checks["no_table_collision"] = max_pen <= cfg.table_penetration
    checks["joint_limit_excess_rad"] = max(max_limit, 0.0)
    checks["joint_limits_respected"] = max_limit <= cfg.limit_tolerance
    failed = [k for k, v in checks.items() if isinstance(v, bool) and not v]
    success = not failed
    names = ", ".join(t.id for t in plan.targets)
    message = (
        f"{plan.action} {names}: success"
        if success
        else f"{plan.action} {names}: failed ({', '.join(failed)})"
    )
    return SimResult(
        success=success,
        checks=checks,
        ik_error_m=float(plan.ik_error_m),
        times=np.asarray(out_t),
        q=np.asarray(out_q),
        message=message,
        object_poses={k: np.asarray(v) for k, v in poses.items()},
        sim_time=(n_settle + n_steps_plan + n_end) * cfg.timestep,
        wall_time=wall,
        cpu_time=cpu,
    )


def _inside(tip: np.ndarray, plan: Plan, oid: str, data, obj_body: dict, slack: float) -> bool:
    """Is the gripper tip within the object's (current, axis-aligned) box plus ``slack``?"""
    o = next(o for o in plan.objects if o.id == oid)
    c = data.xpos[obj_body[oid]]
    half = np.asarray(o.extent, float) / 2 + slack
    return bool(np.all(np.abs(tip - c) <= half))


def _weld(model, data, name: str, b1: int, b2: int, on: bool) -> None:
    """Switch a weld on (holding the bodies' current relative pose) or off."""
    import mujoco

    eq = model.equality(name).id
    if on:
        # weld data: anchor (3), pose of body2 in body1's frame (3 + 4), torque scale
        q1_inv = np.zeros(4)
        mujoco.mju_negQuat(q1_inv, data.xquat[b1])
        rel_q = np.zeros(4)
        mujoco.mju_mulQuat(rel_q, q1_inv, data.xquat[b2])
        R1 = data.xmat[b1].reshape(3, 3)
        model.eq_data[eq, 0:3] = 0.0
        model.eq_data[eq, 3:6] = R1.T @ (data.xpos[b2] - data.xpos[b1])
        model.eq_data[eq, 6:10] = rel_q
        model.eq_data[eq, 10] = 1.0
    data.eq_active[eq] = 1 if on else 0


def _lowest_point(model, data, geom: int) -> float:
    """World z of the lowest point of a box, cylinder or ellipsoid geom [m]."""
    import mujoco

    R_ = data.geom_xmat[geom].reshape(3, 3)
    s = model.geom_size[geom]
    c = data.geom_xpos[geom]
    t = model.geom_type[geom]
    if t == mujoco.mjtGeom.mjGEOM_BOX:
        return float(c[2] - np.abs(R_[2]) @ s)
    if t == mujoco.mjtGeom.mjGEOM_CYLINDER:
        ax = R_[2, 2]
        return float(c[2] - abs(ax) * s[1] - np.sqrt(max(0.0, 1 - ax * ax)) * s[0])
    if t == mujoco.mjtGeom.mjGEOM_ELLIPSOID:
        return float(c[2] - np.sqrt(np.sum((R_[2] * s) ** 2)))
    return float(c[2] - s[0])


# --- video ---------------------------------------------------------------------------


def _open_video(model, path: Path, size: tuple[int, int]):
    import cv2
    import mujoco

    try:
        renderer = mujoco.Renderer(model, height=size[1], width=size[0])
    except Exception as e:
        raise TggError(
            f"offscreen rendering is not available (MUJOCO_GL={os.environ.get('MUJOCO_GL')}): {e}"
        ) from None
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), scene.CAMERA_FPS, size)
    if not writer.isOpened():
        renderer.close()
        raise TggError(f"cannot write video {path} (give it an .mp4 name)")
    cam = mujoco.MjvCamera()
    cam.lookat[:] = (0.55, 0.05, -0.05)  # from the front-right, across the table
    cam.distance, cam.azimuth, cam.elevation = 2.4, 150.0, -30.0
    renderer._tgg_camera = cam
    return renderer, writer


def _write_frame(renderer, writer, data) -> None:
    import cv2

    renderer.update_scene(data, camera=renderer._tgg_camera)
    rgb = renderer.render()
    writer.write(cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
