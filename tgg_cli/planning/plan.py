"""Motion plans for Baxter: end-effector waypoints per action, placo IK, timing.

A plan turns a grounded command (action, target objects, destination) into a joint
trajectory of one arm.  Per action the gripper visits (world frame, metres):

* ``pick-up``: pre-grasp 10 cm back along the approach axis, descend to the grasp
  point (the object's top centre, ``grasp_depth`` down), close, lift 15 cm.
* ``place``: pick up, carry the object 15 cm above the destination, lower it until
  its base is ``release_height`` above the destination, open, retreat.
* ``pack-up``: ``place`` into the bin (:data:`tgg_cli.scene.BIN_CENTRE`), one target
  after another.
* ``point``: the gripper ``point_distance`` (25 cm) from the object's centre with its
  axis through the centre, coming down at 45 degrees.

The approach axis points down, tilted towards the object as seen from the shoulder
by the smallest of ``tilts`` that reaches; the arm is the one on the object's side,
else the other.  Straight segments are cut every ``segment_step`` metres and solved
one after another (each from the previous solution), so the gripper moves along
lines.  Timing: each move follows a cosine velocity profile whose peak is at most
``velocity_fraction`` of every joint's URDF velocity limit.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tgg_cli import scene
from tgg_cli.errors import InputError, PlanningError
from tgg_cli.recording.types import ROBOT_ACTIONS, WorldObject

from . import robot as R

ACTIONS = frozenset(ROBOT_ACTIONS)
MAX_DURATION_S = 120.0  # a PLAN.json longer than this is refused (the longest pack-up: ~40 s)
GRIPPER_OPEN = 0.020833  # finger joint value, fully open [m]
GRIPPER_CLOSED = 0.0


@dataclass
class PlannerConfig:
    """Hyper-parameters of the waypoint planner."""

    tilts_deg: tuple[float, ...] = (0.0, 20.0, 40.0, 60.0)  # approach tilts from vertical to try
    point_elevations_deg: tuple[float, ...] = (45.0, 30.0, 60.0)  # pointing axis below horizontal
    point_distance: float = 0.25  # gripper to object centre when pointing [m]
    pregrasp_offset: float = 0.10  # pre-grasp distance back along the approach axis [m]
    grasp_depth: float = 0.03  # grasp point below the object's top (at most half its height) [m]
    lift_height: float = 0.15  # lift and carry height of the object's base [m]
    clearance: float = 0.03  # carried object's base above every other object's top [m]
    release_height: float = 0.005  # object base above the destination when the gripper opens [m]
    segment_step: float = 0.05  # straight segments are solved every this many metres
    position_tolerance: float = 0.005  # largest IK position error accepted [m]
    axis_tolerance: float = np.radians(3.0)  # largest IK axis error accepted [rad]
    velocity_fraction: float = 0.6  # peak joint speed as a fraction of the URDF limit
    gripper_time: float = 0.4  # time to open or close the gripper [s]
    hold_time: float = 0.5  # time the final pose is held [s]
    dt: float = 0.02  # trajectory sample period [s]
    max_reach: float = 1.15  # farther from both shoulders than this is out of reach [m]

    def __post_init__(self):
        if not self.tilts_deg or self.dt <= 0 or not 0 < self.velocity_fraction <= 1:
            raise ValueError("invalid planner configuration")


@dataclass
class Plan:
    """A grounded command and the arm trajectory that carries it out.

    Attributes
    ----------
    times : array, shape (n_samples,)
        Sample times [s] from the start of the plan.
    q : array, shape (n_samples, len(joint_names))
        Joint values, per moving arm (left first): its seven joints [rad], then its
        finger joint [m] (0 closed, 0.0208 open).
    waypoints : list of dict
        ``{"name", "t", "position", "axis", "arm"}`` for every end-effector waypoint.
    events : list of dict
        ``{"t", "gripper": "close" | "open", "target", "arm"}``, when a gripper
        closes on or releases a target.
    """

    action: str
    targets: list[WorldObject]
    objects: list[WorldObject]
    destination: tuple[float, float, float] | None = None
    arm: str = "left"  # the arm that moves: "left", "right" or "both"
    joint_names: list[str] = field(default_factory=list)
    times: np.ndarray = field(default_factory=lambda: np.zeros(0))
    q: np.ndarray = field(default_factory=lambda: np.zeros((0, 8)))
    waypoints: list[dict[str, Any]] = field(default_factory=list)
    events: list[dict[str, Any]] = field(default_factory=list)
    ik_error_m: float = 0.0
    ik_ms: list[float] = field(
        default_factory=list
    )  # IK wall time per waypoint [ms] (not serialised)
    ik_cpu_ms: list[float] = field(
        default_factory=list
    )  # IK CPU time per waypoint [ms] (not serialised)

    @property
    def duration(self) -> float:
        return float(self.times[-1]) if len(self.times) else 0.0

    def to_json(self) -> dict[str, Any]:
        return {
            "action": self.action,
            "targets": [
                {
                    "id": o.id,
                    "class": o.cls,
                    "position": [float(v) for v in o.position],
                    "size": [float(v) for v in o.extent],
                }
                for o in self.targets
            ],
            "destination": None
            if self.destination is None
            else [float(v) for v in self.destination],
            "objects": [o.to_json() for o in self.objects],
            "arm": self.arm,
            "joint_names": list(self.joint_names),
            "times": [round(float(t), 4) for t in self.times],
            "q": [[round(float(v), 5) for v in row] for row in self.q],
            "waypoints": self.waypoints,
            "events": self.events,
            "ik_error_m": float(self.ik_error_m),
        }

    @classmethod
    def from_json(cls, d: Any) -> Plan:
        """Read a PLAN.json document; one without a trajectory is planned here."""
        if not isinstance(d, dict):
            raise InputError("a plan must be a JSON object")
        action = d.get("action")
        if action not in ACTIONS:
            raise InputError(f"plan action must be one of {sorted(ACTIONS)}, got {action!r}")
        try:
            objects = [WorldObject.from_json(o) for o in d.get("objects") or []]
            by_id = {o.id: o for o in objects}
            targets = []
            for t in d.get("targets") or []:
                if t.get("id") in by_id and "position" not in t:
                    targets.append(by_id[t["id"]])
                    continue
                size = t.get("size")
                extent = (
                    size
                    if isinstance(size, list | tuple)
                    else (by_id[t["id"]].extent if t.get("id") in by_id else (0.06, 0.06, 0.06))
                )
                base = by_id.get(t.get("id"))
                targets.append(
                    WorldObject(
                        id=str(t["id"]),
                        cls=str(t.get("class", base.cls if base else "object")),
                        colour=base.colour if base else None,
                        size=base.size if base else None,
                        position=tuple(float(v) for v in t["position"]),  # type: ignore[arg-type]
                        extent=tuple(float(v) for v in extent),  # type: ignore[arg-type]
                        on=base.on if base else "table",
                    )
                )
            dest = d.get("destination")
            destination = None if dest is None else tuple(float(v) for v in dest)
            if destination is not None and (
                len(destination) != 3 or not np.all(np.isfinite(destination))
            ):
                raise ValueError("destination must be 3 finite numbers [x, y, z]")
            for o in targets + objects:
                if (
                    len(o.position) != 3
                    or len(o.extent) != 3
                    or min(o.extent) <= 0
                    or not np.all(np.isfinite((*o.position, *o.extent)))
                ):
                    raise ValueError(
                        f"object {o.id}: position and size need 3 values, finite, size > 0"
                    )
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise InputError(f"bad plan: {e}") from None
        if not targets:
            raise InputError("a plan needs at least one target")
        ids = {o.id for o in objects}
        objects = objects + [t for t in targets if t.id not in ids]
        if "q" not in d:
            return make_plan(action, targets, objects, destination)  # type: ignore[arg-type]
        try:
            q = np.asarray(d["q"], float)
            times = np.asarray(d["times"], float)
            names = [str(n) for n in d["joint_names"]]
            arm = str(d.get("arm", "left"))
            if (
                arm not in (*R.ARMS, "both")
                or q.ndim != 2
                or q.shape != (len(times), len(names))
                or len(times) < 2
                or np.any(np.diff(times) <= 0)
                or not np.all(np.isfinite(q))
            ):
                raise ValueError("trajectory arrays do not match")
            want = [
                n
                for a in (R.ARMS if arm == "both" else (arm,))
                for n in (*R.arm_joint_names(a), R.finger_joint(a))
            ]
            if names != want:
                raise ValueError(f"joint_names must be {want}")
            if not np.all(np.isfinite(times)) or times[0] < 0 or times[-1] > MAX_DURATION_S:
                raise ValueError(
                    f"times must run from >= 0 s to at most {MAX_DURATION_S:g} s, "
                    f"got {times[0]:g} to {times[-1]:g} s"
                )
            events = _events(d.get("events", []), arm, float(times[-1]))
            waypoints = d.get("waypoints", [])
            if not isinstance(waypoints, list) or not all(isinstance(w, dict) for w in waypoints):
                raise ValueError("waypoints must be a list of objects")
            ik_error = float(d.get("ik_error_m", 0.0))
        except (KeyError, TypeError, ValueError) as e:
            raise InputError(f"bad plan trajectory: {e}") from None
        return cls(
            action=action,
            targets=targets,
            objects=objects,
            destination=destination,  # type: ignore[arg-type]
            arm=arm,
            joint_names=names,
            times=times,
            q=q,
            waypoints=list(waypoints),
            events=events,
            ik_error_m=ik_error,
        )


def _events(events: Any, arm: str, duration: float) -> list[dict[str, Any]]:
    """A PLAN.json's gripper events, checked: ``{"t", "gripper", "target", "arm"}``."""
    if not isinstance(events, list):
        raise ValueError("events must be a list")
    arms = R.ARMS if arm == "both" else (arm,)
    for k, e in enumerate(events):
        if not isinstance(e, dict):
            raise ValueError(f"event {k} must be an object {{t, gripper, target, arm}}")
        t = e.get("t")
        if isinstance(t, bool) or not isinstance(t, int | float) or not 0 <= t <= duration:
            raise ValueError(
                f"event {k}: t must be a time within the plan (0 to {duration:g} s), got {t!r}"
            )
        if e.get("gripper") not in ("open", "close"):
            raise ValueError(
                f"event {k}: gripper must be 'open' or 'close', got {e.get('gripper')!r}"
            )
        if not isinstance(e.get("target"), str) or e.get("arm", arms[0]) not in arms:
            raise ValueError(f"event {k}: needs a target id and one of the arms {list(arms)}")
    return [dict(e) for e in events]


# --- geometry of the waypoints --------------------------------------------------------


def _radial(shoulder: np.ndarray, p: np.ndarray) -> np.ndarray:
    r = np.array([p[0] - shoulder[0], p[1] - shoulder[1], 0.0])
    n = np.linalg.norm(r)
    return r / n if n > 1e-6 else np.array([1.0, 0.0, 0.0])


def approach_axis(shoulder: np.ndarray, p: np.ndarray, tilt_deg: float) -> np.ndarray:
    """Gripper axis pointing down, tilted by ``tilt_deg`` away from the shoulder, shape (3,)."""
    t = np.radians(tilt_deg)
    return np.sin(t) * _radial(shoulder, p) + np.array([0.0, 0.0, -np.cos(t)])


def _bottom(o: WorldObject) -> np.ndarray:
    return np.asarray(o.position, float) - np.array([0.0, 0.0, o.extent[2] / 2])


class _Planner:
    """Solves the waypoint chain of one arm, keeping joint knots per move."""

    def __init__(
        self, model: R.BaxterModel, arm: str, cfg: PlannerConfig, q_start: np.ndarray | None = None
    ):
        self.model, self.arm, self.cfg = model, arm, cfg
        self.q = R.rest_posture(arm) if q_start is None else np.asarray(q_start, float).copy()
        self.p = model.gripper_pose(arm, self.q)[:3, 3]
        self.moves: list[tuple[str, list[np.ndarray], float]] = []  # (kind, knots, finger)
        self.waypoints: list[dict[str, Any]] = []
        self.ik_err = 0.0
        self.ik_ms: list[float] = []
        self.ik_cpu_ms: list[float] = []
        self.finger = GRIPPER_OPEN
        self.n_lines = 0  # Cartesian lines solved so far
        self.events: list[tuple[int, str, str]] = []  # (move index, close|open, target id)

    def line(
        self, name: str, target: np.ndarray, axis: np.ndarray, orientation: np.ndarray | None = None
    ) -> None:
        """Move the gripper along a straight line to ``target`` with axis ``axis``
        (and, holding an object, the whole ``orientation``, 3x3)."""
        cfg = self.cfg
        target = np.asarray(target, float)
        n = max(1, int(np.ceil(np.linalg.norm(target - self.p) / cfg.segment_step)))
        first = self.n_lines == 0
        self.n_lines += 1
        knots = [self.q.copy()]
        t0, c0 = time.perf_counter(), time.process_time()
        for k in range(1, n + 1):
            p = self.p + (target - self.p) * k / n
            steps, iters = (10, 15) if (first and k == 1) else (3, 8)
            q, err, ang = self.model.solve(self.arm, knots[-1], p, axis, steps, iters, orientation)
            if err > cfg.position_tolerance or ang > cfg.axis_tolerance:
                raise _Unreachable(name, err)
            self.ik_err = max(self.ik_err, err)
            knots.append(q)
        self.ik_ms.append((time.perf_counter() - t0) * 1e3 / n)
        self.ik_cpu_ms.append((time.process_time() - c0) * 1e3 / n)
        self.moves.append(("line", knots, self.finger))
        self.q, self.p = knots[-1], target
        self.waypoints.append(
            {
                "name": name,
                "position": [round(float(v), 4) for v in target],
                "axis": [round(float(v), 4) for v in axis],
            }
        )

    def joint_move(self, q_target: np.ndarray) -> None:
        """Move in joint space to ``q_target`` (shape (7,)), e.g. back to the rest posture."""
        self.moves.append(
            ("line", [self.q.copy(), np.asarray(q_target, float).copy()], self.finger)
        )
        self.q = np.asarray(q_target, float).copy()
        self.p = self.model.gripper_pose(self.arm, self.q)[:3, 3]
        self.waypoints.append(
            {
                "name": "rest",
                "position": [round(float(v), 4) for v in self.p],
                "axis": [
                    round(float(v), 4) for v in self.model.gripper_pose(self.arm, self.q)[:3, 2]
                ],
            }
        )

    def gripper(self, action: str, target: str) -> None:
        self.finger = GRIPPER_CLOSED if action == "close" else GRIPPER_OPEN
        self.events.append((len(self.moves), action, target))
        self.moves.append((action, [self.q.copy(), self.q.copy()], self.finger))

    def hold(self) -> None:
        self.moves.append(("hold", [self.q.copy(), self.q.copy()], self.finger))

    # --- actions --------------------------------------------------------------
    def pick(
        self, obj: WorldObject, tilt: float, carry_z: float | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Grasp ``obj`` and lift it; returns (gripper-minus-object-base offset,
        gripper orientation at the grasp, 3x3)."""
        cfg = self.cfg
        c = np.asarray(obj.position, float)
        h = obj.extent[2]
        grasp = c + np.array([0.0, 0.0, h / 2 - min(cfg.grasp_depth, h / 2)])
        axis = approach_axis(self.model.shoulder(self.arm), c, tilt)
        self.line(f"pre-grasp {obj.id}", grasp - cfg.pregrasp_offset * axis, axis)
        self.line(f"grasp {obj.id}", grasp, axis)
        self.gripper("close", obj.id)
        R_grasp = self.model.gripper_pose(self.arm, self.q)[:3, :3]
        lift = cfg.lift_height
        if carry_z is not None:  # high enough to carry the object over the others
            lift = max(lift, carry_z - _bottom(obj)[2])
        self.line(f"lift {obj.id}", grasp + np.array([0.0, 0.0, lift]), axis, R_grasp)
        return grasp - _bottom(obj), R_grasp

    def put(
        self,
        obj: WorldObject,
        offset: np.ndarray,
        R_grasp: np.ndarray,
        base: np.ndarray,
        carry_z: float | None = None,
    ) -> None:
        """Carry the held ``obj`` so that its base comes to ``base``, release, retreat.

        The gripper keeps its grasp orientation up to a turn about the vertical (so
        the object stays upright), turned as much as the direction from the shoulder
        turns between the grasp and the destination."""
        cfg = self.cfg
        up = np.array([0.0, 0.0, 1.0])
        sh = self.model.shoulder(self.arm)
        r0, r1 = _radial(sh, self.p), _radial(sh, base)
        psi = np.arctan2(r0[0] * r1[1] - r0[1] * r1[0], r0 @ r1)
        Rz = np.array(
            [[np.cos(psi), -np.sin(psi), 0.0], [np.sin(psi), np.cos(psi), 0.0], [0.0, 0.0, 1.0]]
        )
        R_put = Rz @ R_grasp
        axis = R_put[:, 2]
        lift_z = max(max(base[2], scene.TABLE_TOP_Z) + cfg.lift_height, carry_z or -np.inf)
        above = np.array([base[0], base[1], max(lift_z, self.p[2] - offset[2])]) + offset
        self.line(f"carry {obj.id}", above, axis, R_put)
        release = base + offset + cfg.release_height * up
        self.line(f"lower {obj.id}", release, axis, R_put)
        self.gripper("open", obj.id)
        self.line(f"retreat {obj.id}", release - cfg.pregrasp_offset * axis + 0.05 * up, axis)

    def point(self, obj: WorldObject, elevation: float) -> None:
        c = np.asarray(obj.position, float)
        e = np.radians(elevation)
        axis = np.cos(e) * _radial(self.model.shoulder(self.arm), c) + np.array([0, 0, -np.sin(e)])
        p = c - self.cfg.point_distance * axis
        if p[2] < scene.TABLE_TOP_Z + 0.05:
            raise _Unreachable(f"point {obj.id}", np.inf)
        self.gripper("close", "")  # a closed gripper points
        self.events.pop()
        self.line(f"point {obj.id}", p, axis)
        self.hold()

    # --- timing -----------------------------------------------------------------
    def trajectory(self) -> tuple[np.ndarray, np.ndarray, list[dict[str, Any]], list[float]]:
        """Sample the moves; returns (times, q (n, 8), events with times, waypoint times)."""
        cfg = self.cfg
        limits = R.urdf_joint_limits()
        vmax = np.array([limits[n][2] for n in R.arm_joint_names(self.arm)]) * cfg.velocity_fraction
        times, rows, events, wp_times = [0.0], [np.r_[self.moves[0][1][0], GRIPPER_OPEN]], [], []
        finger = GRIPPER_OPEN
        t = 0.0
        for i, (kind, knots, f_end) in enumerate(self.moves):
            K = np.asarray(knots)
            seg = np.abs(np.diff(K, axis=0))  # (n_seg, 7)
            lengths = seg.max(axis=1) + 1e-9
            u = np.r_[0.0, np.cumsum(lengths)] / lengths.sum()  # path parameter at the knots
            # cosine profile s(t) = (1 - cos(pi t / T)) / 2: peak ds/dt = pi / (2 T)
            dq_du = seg / np.diff(u)[:, None]
            T = np.pi / 2 * float(np.max(dq_du / vmax)) if kind == "line" else 0.0
            if kind in ("close", "open"):
                T = cfg.gripper_time
            elif kind == "hold":
                T = cfg.hold_time
            T = max(T, 0.3)
            n = max(2, int(np.ceil(T / cfg.dt)))
            for k in range(1, n + 1):
                tau = k / n
                s = (1 - np.cos(np.pi * tau)) / 2
                qa = np.array([np.interp(s, u, K[:, j]) for j in range(K.shape[1])])
                fv = finger + (f_end - finger) * (tau if kind in ("close", "open") else 1.0)
                times.append(t + tau * T)
                rows.append(np.r_[qa, fv])
            for idx, action, target in self.events:
                if idx == i:
                    events.append({"t": round(t + T, 4), "gripper": action, "target": target})
            t += T
            finger = f_end
            if kind == "line":
                wp_times.append(round(t, 4))
        return np.asarray(times), np.asarray(rows), events, wp_times


class _Unreachable(Exception):
    def __init__(self, waypoint: str, err: float):
        super().__init__(waypoint)
        self.waypoint, self.err = waypoint, err


def _bin_slots(n: int) -> list[np.ndarray]:
    """Bases for ``n`` objects in the bin, spread along y, shape (3,) each."""
    bx, by, bz = scene.BIN_CENTRE
    inner = scene.BIN_SIZE[1] - 2 * scene.BIN_WALL
    if n == 1:
        return [np.array([bx, by, bz])]
    offs = np.linspace(-inner / 4, inner / 4, n) if n <= 3 else np.zeros(n)
    return [np.array([bx, by + o, bz]) for o in offs]


def make_plan(
    action: str,
    targets: list[WorldObject],
    objects: list[WorldObject],
    destination: tuple[float, float, float] | None = None,
    config: PlannerConfig | None = None,
) -> Plan:
    """Plan ``action`` on ``targets`` for Baxter.

    Parameters
    ----------
    action : str
        One of ``"pick-up"``, ``"place"``, ``"pack-up"``, ``"point"``.
    targets : list of WorldObject
        The grounded target objects (one for pick-up and point; place moves each
        target to ``destination``; pack-up puts every target in the bin).
    objects : list of WorldObject
        Every object in the scene (simulated as obstacles).
    destination : (x, y, z) or None
        ``place`` only: where the object's base (bottom centre) should come to rest.

    Raises
    ------
    PlanningError
        When no arm reaches every waypoint ("target 1.3 m from the shoulder, beyond reach").
    InputError
        For an unknown action, no target, or a place without destination.
    """
    cfg = config or PlannerConfig()
    if action not in ACTIONS:
        raise InputError(f"action must be one of {sorted(ACTIONS)}, got {action!r}")
    if not targets:
        raise InputError(f"{action} needs at least one target")
    if action == "place" and destination is None:
        raise InputError("place needs a destination [x, y, z]")
    if action in ("pick-up", "point") and len(targets) > 1:
        targets = targets[:1]
    model = R.baxter()
    ids = {o.id for o in objects}
    objects = list(objects) + [t for t in targets if t.id not in ids]

    # check the reach before trying the IK
    dist = {arm: model.shoulder(arm) for arm in R.ARMS}
    goals = [np.asarray(t.position, float) for t in targets]
    if action == "pack-up":
        goals.append(np.asarray(scene.BIN_CENTRE, float))
    elif action == "place":
        goals.append(np.asarray(destination, float))
    for g in goals:
        d = min(float(np.linalg.norm(g - dist[a])) for a in R.ARMS)
        if d > cfg.max_reach:
            what = "target" if any(np.allclose(g, t.position) for t in targets) else "destination"
            raise PlanningError(f"{what} {d:.1f} m from the shoulder, beyond reach")

    # one task per target (pick and place, or pick, or point), each with the arm on
    # the target's side if it reaches, else the other; the other arm rests meanwhile
    q_now = {a: R.rest_posture(a) for a in R.ARMS}
    free_slots = _bin_slots(len(targets)) if action == "pack-up" else []
    segments: list[_Planner] = []
    # pack-up: the right-most target first, so the one hardest to carry to the bin
    # (on the left) gets the bin's nearest free place
    order = sorted(targets, key=lambda o: o.position[1]) if action == "pack-up" else targets
    for tgt in order:
        side = "left" if tgt.position[1] >= 0 else "right"
        arms = [side, "right" if side == "left" else "left"]
        if action == "pack-up" and segments:
            arms.sort(key=lambda a: a != segments[-1].arm)  # keep the arm already moving
        if action == "pack-up":  # the free place in the bin nearest to the target first
            bases = sorted(free_slots, key=lambda b: float(np.hypot(*(b - tgt.position)[:2])))
        else:
            bases = [None if destination is None else np.asarray(destination, float)]
        others = [o for o in objects if o.id != tgt.id]
        carry_z = (
            max((o.position[2] + o.extent[2] / 2 for o in others), default=-np.inf) + cfg.clearance
        )
        seg, worst, base = None, None, bases[0]
        for base in bases:
            seg, worst = _task(model, cfg, action, tgt, base, arms, q_now, carry_z, worst)
            if seg is not None:
                break
        new_segs = [seg] if seg is not None else []
        if seg is None and action == "pack-up":
            # relay: one arm puts the target down in the middle of the table, the other
            # carries it from there to the bin
            new_segs, relay_worst = _relay(model, cfg, tgt, bases, others, q_now, carry_z)
            if new_segs:
                base = new_segs[-1].base_
            worst = worst or relay_worst
        if not new_segs:
            raise _beyond_reach(action, tgt, base, worst, dist)
        for seg in new_segs:
            if (
                segments
                and segments[-1].arm != seg.arm
                and not np.allclose(q_now[segments[-1].arm], R.rest_posture(segments[-1].arm))
            ):
                # the IK of one arm assumes the other at rest: put it back there first
                segments[-1].joint_move(R.rest_posture(segments[-1].arm))
                q_now[segments[-1].arm] = segments[-1].q
            q_now[seg.arm] = seg.q
            segments.append(seg)
        if action == "pack-up":
            free_slots = [b for b in free_slots if b is not base]
    return _join(action, targets, objects, destination, segments)


def _task(
    model,
    cfg: PlannerConfig,
    action: str,
    tgt: WorldObject,
    base,
    arms: list[str],
    q_now: dict[str, np.ndarray],
    carry_z: float,
    worst=None,
):
    """Plan one target's task with the first arm, start and tilt that reach.

    Returns (planner or None, worst failure (waypoint, error) so far)."""
    starts = [
        (arm, from_rest)
        for arm in arms
        for from_rest in (False, True)
        if not (from_rest and np.allclose(q_now[arm], R.rest_posture(arm)))
    ]
    options = cfg.point_elevations_deg if action == "point" else cfg.tilts_deg
    for (arm, from_rest), opt in itertools.product(starts, options):
        pl = _Planner(model, arm, cfg, q_now[arm])
        try:
            if from_rest:  # back to the rest posture first, in joint space
                pl.joint_move(R.rest_posture(arm))
            if action == "point":
                pl.point(tgt, opt)
            elif action == "pick-up":
                pl.pick(tgt, opt)
                pl.hold()
            else:
                offset, R_grasp = pl.pick(tgt, opt, carry_z)
                pl.put(tgt, offset, R_grasp, base, carry_z)
        except _Unreachable as e:
            if worst is None or not np.isfinite(worst[1]) or e.err < worst[1]:
                worst = (e.waypoint, e.err)
            continue
        pl.base_ = base
        return pl, worst
    return None, worst


# where a relay may put an object down: the middle of the table, nearest first
_RELAY_SPOTS = [
    (0.68, 0.05),
    (0.68, 0.15),
    (0.76, 0.05),
    (0.62, 0.0),
    (0.76, 0.15),
    (0.68, -0.05),
    (0.62, 0.20),
    (0.80, 0.25),
]


def _relay(
    model,
    cfg,
    tgt: WorldObject,
    bases,
    others: list[WorldObject],
    q_now: dict[str, np.ndarray],
    carry_z: float,
):
    """Pack up ``tgt`` in two hand-offs: the arm that reaches it puts it down at a
    free spot in the middle of the table, the other arm carries it to the bin."""
    worst = None
    clear = max(tgt.extent[:2]) / 2 + 0.05
    for x, y in _RELAY_SPOTS:
        if any(
            np.hypot(x - o.position[0], y - o.position[1]) < clear + max(o.extent[:2]) / 2
            for o in others
        ):
            continue
        spot = np.array([x, y, scene.TABLE_TOP_Z])
        for first in R.ARMS:
            second = "left" if first == "right" else "right"
            a, worst = _task(model, cfg, "place", tgt, spot, [first], q_now, carry_z, worst)
            if a is None:
                continue
            moved = WorldObject(
                tgt.id,
                tgt.cls,
                tgt.colour,
                tgt.size,
                (x, y, scene.TABLE_TOP_Z + tgt.extent[2] / 2),
                tgt.extent,
                "table",
            )
            q_after = {**q_now, first: R.rest_posture(first)}
            for base in bases:
                b, worst = _task(
                    model, cfg, "pack-up", moved, base, [second], q_after, carry_z, worst
                )
                if b is not None:
                    return [a, b], worst
    return [], worst


def _beyond_reach(action, tgt, base, worst, shoulders) -> PlanningError:
    waypoint = worst[0] if worst else "target"
    g = np.asarray(tgt.position, float)
    what = "target"
    if waypoint.startswith(("carry", "lower", "retreat")) and base is not None:
        g = np.asarray(base, float)
        what = "bin" if action == "pack-up" else "destination"
    d = min(float(np.linalg.norm(g - shoulders[a])) for a in R.ARMS)
    return PlanningError(f"{what} {d:.1f} m from the shoulder, beyond reach ({waypoint})")


def _join(action, targets, objects, destination, segments: list[_Planner]) -> Plan:
    """One timeline from the per-target segments; an arm that does not move holds."""
    arms = [a for a in R.ARMS if any(s.arm == a for s in segments)]
    names = [n for a in arms for n in (*R.arm_joint_names(a), R.finger_joint(a))]
    col = {a: [names.index(n) for n in (*R.arm_joint_names(a), R.finger_joint(a))] for a in arms}
    current = np.concatenate([np.r_[R.rest_posture(a), GRIPPER_OPEN] for a in arms])
    times, rows, events, waypoints = [np.zeros(1)], [current[None, :]], [], []
    t0, ik_err, ik_ms, ik_cpu_ms = 0.0, 0.0, [], []
    for seg in segments:
        ts, q, evs, wp_times = seg.trajectory()
        block = np.repeat(current[None, :], len(ts), axis=0)
        block[:, col[seg.arm]] = q
        times.append(t0 + ts[1:])
        rows.append(block[1:])
        events += [{**e, "t": round(t0 + e["t"], 4), "arm": seg.arm} for e in evs]
        waypoints += [
            {**w, "t": round(t0 + t, 4), "arm": seg.arm}
            for w, t in zip(seg.waypoints, wp_times, strict=True)
        ]
        current = block[-1]
        t0 += float(ts[-1])
        ik_err = max(ik_err, seg.ik_err)
        ik_ms += seg.ik_ms
        ik_cpu_ms += seg.ik_cpu_ms
    return Plan(
        action=action,
        targets=list(targets),
        objects=objects,
        destination=None if destination is None else tuple(float(v) for v in destination),  # type: ignore[arg-type]
        arm=arms[0] if len(arms) == 1 else "both",
        joint_names=names,
        times=np.concatenate(times),
        q=np.vstack(rows),
        waypoints=waypoints,
        events=events,
        ik_error_m=ik_err,
        ik_ms=ik_ms,
        ik_cpu_ms=ik_cpu_ms,
    )


def example_objects() -> list[WorldObject]:
    """A small scene on the default table: a red box, a green can, a yellow fruit."""
    z = scene.TABLE_TOP_Z
    return [
        WorldObject("o1", "box", "red", "large", (0.72, 0.12, z + 0.06), (0.06, 0.10, 0.12)),
        WorldObject("o2", "can", "green", "small", (0.78, -0.15, z + 0.05), (0.066, 0.066, 0.10)),
        WorldObject("o3", "fruit", "yellow", "small", (0.66, -0.02, z + 0.035), (0.07, 0.07, 0.07)),
    ]


def example_plan(action: str) -> Plan:
    """A valid plan of ``action`` in :func:`example_objects`'s scene."""
    if action not in ACTIONS:
        raise InputError(f"action must be one of {sorted(ACTIONS)}, got {action!r}")
    objs = example_objects()
    if action == "pack-up":
        return make_plan(action, [objs[0], objs[1]], objs)
    if action == "place":
        return make_plan(action, [objs[1]], objs, (0.70, -0.30, scene.TABLE_TOP_Z))
    return make_plan(action, [objs[0]], objs)
