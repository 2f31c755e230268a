"""Baxter: the example-robot-data URDF, its kinematics in placo, and its link poses.

World frame = Baxter's base frame (x forward, y left, z up, metres), the frame of
:mod:`tgg_cli.scene`.  The URDF is read from the ``example-robot-data`` package
(``cmeel.prefix/share/example-robot-data``); placo needs ``ROS_PACKAGE_PATH`` to
point at that ``share/`` folder to resolve ``package://`` mesh paths, which
:func:`share_dir` sets.

The planner's URDF is the original one plus two fixed links, ``table`` and ``bin``,
whose collision boxes are the scene's table and bin walls, so that placo's
self-collision constraint also keeps the arm off the table and the bin.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
import hashlib
import os
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from tgg_cli import scene
from tgg_cli.atomic import write_text_atomic
from tgg_cli.errors import PlanningError

ARMS = ("left", "right")
ARM_JOINTS = ("s0", "s1", "e0", "e1", "w0", "w1", "w2")  # per arm, prefixed "left_"/"right_"
_URDF_REL = "example-robot-data/robots/baxter_description/urdf/baxter.urdf"

# Arm posture at the start and end of every plan (Baxter's "untucked" pose with the
# shoulder turned 0.6 rad outwards); the idle arm stays there.  Left arm values, the
# right arm mirrors s0, e0, w0, w2.
REST_POSTURE = {"s0": 0.68, "s1": -1.0, "e0": -1.19, "e1": 1.94, "w0": 0.67, "w1": 1.03, "w2": -0.5}
# Posture the IK is drawn towards and seeded from: Baxter's untucked pose, gripper
# over the near edge of the table.
READY_POSTURE = {
    "s0": 0.08,
    "s1": -1.0,
    "e0": -1.19,
    "e1": 1.94,
    "w0": 0.67,
    "w1": 1.03,
    "w2": -0.5,
}
_MIRRORED = frozenset({"s0", "e0", "w0", "w2"})

# finger links of each arm's electric gripper
_FINGERS = {
    "left": (
        "l_gripper_l_finger",
        "l_gripper_r_finger",
        "l_gripper_l_finger_tip",
        "l_gripper_r_finger_tip",
    ),
    "right": (
        "r_gripper_l_finger",
        "r_gripper_r_finger",
        "r_gripper_l_finger_tip",
        "r_gripper_r_finger_tip",
    ),
}


def arm_joint_names(arm: str) -> list[str]:
    """The seven revolute joints of one arm, shoulder to wrist."""
    if arm not in ARMS:
        raise ValueError(f"arm must be one of {ARMS}, got {arm!r}")
    return [f"{arm}_{j}" for j in ARM_JOINTS]


def finger_joint(arm: str) -> str:
    """The driven finger joint of an arm's electric gripper (0 closed .. 0.0208 m open)."""
    return f"{arm[0]}_gripper_l_finger_joint"


def gripper_frame(arm: str) -> str:
    """The frame between the fingertips; its z axis is the gripper's axis."""
    return f"{arm}_gripper"


def rest_posture(arm: str, posture: dict[str, float] = REST_POSTURE) -> np.ndarray:
    """Joint values of ``posture`` (left-arm values) for ``arm``, shape (7,)."""
    sign = 1.0 if arm == "left" else -1.0
    return np.array([posture[j] * (sign if j in _MIRRORED else 1.0) for j in ARM_JOINTS])


def ready_posture(arm: str) -> np.ndarray:
    """Joint values of :data:`READY_POSTURE` for ``arm``, shape (7,)."""
    return rest_posture(arm, READY_POSTURE)


@functools.lru_cache(maxsize=1)
def share_dir() -> Path:
    """The ``share/`` folder holding example-robot-data; also sets ``ROS_PACKAGE_PATH``."""
    for entry in sys.path:
        cand = Path(entry) / "cmeel.prefix" / "share"
        if (cand / _URDF_REL).is_file():
            break
    else:
        cand = (
            Path(sys.prefix)
            / "lib"
            / f"python{sys.version_info.major}.{sys.version_info.minor}"
            / "site-packages"
            / "cmeel.prefix"
            / "share"
        )
        if not (cand / _URDF_REL).is_file():
            raise PlanningError("the Baxter URDF of example-robot-data is not installed")
    paths = [p for p in os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if p]
    if str(cand) not in paths:
        os.environ["ROS_PACKAGE_PATH"] = os.pathsep.join([str(cand), *paths])
    return cand


def urdf_path() -> Path:
    """The original Baxter URDF of example-robot-data."""
    return share_dir() / _URDF_REL


def cache_dir() -> Path:
    """Where generated robot files are cached (``$TGG_CACHE`` or ``~/.cache/tgg``)."""
    root = Path(os.environ.get("TGG_CACHE", Path.home() / ".cache" / "tgg")) / "planning"
    root.mkdir(parents=True, exist_ok=True)
    return root


def write_cached(name: str, text: str) -> Path:
    """Write ``text`` to the cache under a name keyed by its hash (atomic), return the path."""
    digest = hashlib.sha1(text.encode()).hexdigest()[:12]
    stem, _, ext = name.rpartition(".")
    path = cache_dir() / f"{stem}-{digest}.{ext}"
    if not path.exists():
        write_text_atomic(path, text)
    return path


def _box_xml(parent: ET.Element, tag: str, xyz, size) -> None:
    el = ET.SubElement(parent, tag)
    ET.SubElement(el, "origin", xyz=" ".join(f"{v:.5f}" for v in xyz), rpy="0 0 0")
    geo = ET.SubElement(el, "geometry")
    ET.SubElement(geo, "box", size=" ".join(f"{v:.5f}" for v in size))


def scene_boxes() -> dict[str, list[tuple[tuple[float, float, float], tuple[float, float, float]]]]:
    """Collision boxes (centre, full size) of the table top and the bin walls, world frame."""
    tx, ty = scene.TABLE_CENTRE_XY
    sx, sy = scene.TABLE_SIZE_XY
    table = [
        ((tx, ty, scene.TABLE_TOP_Z - scene.TABLE_THICKNESS / 2), (sx, sy, scene.TABLE_THICKNESS))
    ]
    bx, by, bz = scene.BIN_CENTRE
    ox, oy, h = scene.BIN_SIZE
    w = scene.BIN_WALL
    zc = bz + h / 2
    walls = [
        ((bx + (ox - w) / 2, by, zc), (w, oy, h)),
        ((bx - (ox - w) / 2, by, zc), (w, oy, h)),
        ((bx, by + (oy - w) / 2, zc), (ox, w, h)),
        ((bx, by - (oy - w) / 2, zc), (ox, w, h)),
    ]
    return {"table": table, "bin": walls}


@functools.lru_cache(maxsize=1)
def planner_urdf() -> Path:
    """The Baxter URDF with absolute mesh paths plus ``table`` and ``bin`` collision links."""
    share = share_dir()
    text = (
        urdf_path()
        .read_text()
        .replace("package://example-robot-data/", f"{share}/example-robot-data/")
    )
    root = ET.fromstring(text)
    for name, boxes in scene_boxes().items():
        link = ET.SubElement(root, "link", name=name)
        for centre, size in boxes:
            _box_xml(link, "collision", centre, size)
        joint = ET.SubElement(root, "joint", name=f"{name}_fixed", type="fixed")
        ET.SubElement(joint, "origin", xyz="0 0 0", rpy="0 0 0")
        ET.SubElement(joint, "parent", link="base")
        ET.SubElement(joint, "child", link=name)
    return write_cached("baxter_planner.urdf", ET.tostring(root, encoding="unicode"))


def collision_pairs(arm: str) -> list[tuple[str, str]]:
    """Link pairs the IK keeps apart when ``arm`` moves: its hand and fingers against
    the table and the bin, its forearm and hand against the other (resting) arm's."""
    other = "right" if arm == "left" else "left"
    hand = [f"{arm}_{n}" for n in ("wrist", "hand_link", "gripper_base_link")] + list(_FINGERS[arm])
    pairs = [(a, b) for a in hand for b in ("table", "bin")]
    mine = [f"{arm}_{n}" for n in ("lower_forearm", "wrist", "gripper_base_link")]
    theirs = [f"{other}_{n}" for n in ("lower_forearm", "wrist", "gripper_base_link")]
    pairs += [(a, b) for a in mine for b in theirs]
    return pairs


@functools.lru_cache(maxsize=1)
def urdf_joint_limits() -> dict[str, tuple[float, float, float]]:
    """joint name -> (lower, upper, max velocity) from the URDF, for movable joints."""
    root = ET.parse(urdf_path()).getroot()
    out = {}
    for j in root.iter("joint"):
        lim = j.find("limit")
        if j.get("type") in ("revolute", "prismatic") and lim is not None:
            out[j.get("name")] = (
                float(lim.get("lower")),
                float(lim.get("upper")),
                float(lim.get("velocity")),
            )
    return out


def _origin(el: ET.Element | None) -> np.ndarray:
    T = np.eye(4)
    if el is None:
        return T
    xyz = [float(v) for v in el.get("xyz", "0 0 0").split()]
    r, p, y = (float(v) for v in el.get("rpy", "0 0 0").split())
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    T[:3, :3] = np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )
    T[:3, 3] = xyz
    return T


def robot_visual_meshes() -> list[tuple[str, Path, np.ndarray]]:
    """Baxter's visual meshes: (link name, DAE mesh file, 4x4 mesh-to-link transform)."""
    share = share_dir()
    root = ET.parse(urdf_path()).getroot()
    out = []
    for link in root.iter("link"):
        for vis in link.findall("visual"):
            mesh = vis.find("geometry/mesh")
            if mesh is None:
                continue
            fn = mesh.get("filename", "").replace("package://", f"{share}/")
            out.append((link.get("name"), Path(fn), _origin(vis.find("origin"))))
    return out


@contextlib.contextmanager
def _quiet_stdout():
    """Silence what C++ code (placo's load-time self-collision report) writes on the
    standard streams: stdout must carry nothing but ``--json`` output."""
    libc = ctypes.CDLL(None)
    sys.stdout.flush()
    sys.stderr.flush()
    libc.fflush(None)
    saved = [os.dup(1), os.dup(2)]
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
    finally:
        libc.fflush(None)
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, devnull):
            os.close(fd)


class BaxterModel:
    """Baxter loaded by placo, with two IK solvers per arm.

    Each solver masks every joint but its arm's seven, enforces joint limits, keeps
    the collision pairs of :func:`collision_pairs` apart by ``collision_margin``
    (a hard constraint, so also the arm off the table and the bin) and has a
    position task on the gripper frame.  The free-gripper solver adds an
    axis-alignment task (the roll about the gripper axis is left free, which widens
    the reach); the holding solver adds a full orientation task, so that a held
    object stays upright.  An optional posture task draws towards
    :data:`READY_POSTURE` (off by default: it shortens the reach).

    Parameters
    ----------
    collision_margin : float
        Minimum distance [m] the IK keeps between the paired links.
    posture_weight : float
        Weight of the posture task relative to the gripper tasks (1).
    """

    def __init__(self, collision_margin: float = 0.005, posture_weight: float = 0.0):
        import placo

        self.collision_margin = collision_margin
        self.posture_weight = posture_weight
        self._placo = placo
        self.robots_ = {}
        self.solvers_ = {}
        self.tasks_ = {}
        for arm in ARMS:
            with _quiet_stdout():
                robot = placo.RobotWrapper(
                    str(planner_urdf()), int(placo.Flags.collision_as_visual)
                )
            pairs_path = write_cached(
                f"pairs_{arm}.json",
                "[" + ",".join(f'["{a}","{b}"]' for a, b in collision_pairs(arm)) + "]",
            )
            robot.load_collision_pairs(str(pairs_path))
            self.robots_[arm] = robot
            self.set_posture(robot, {a: rest_posture(a) for a in ARMS})
            mine = set(arm_joint_names(arm))
            frame = gripper_frame(arm)
            for mode in ("axis", "frame"):
                solver = placo.KinematicsSolver(robot)
                solver.mask_fbase(True)
                solver.enable_joint_limits(True)
                for j in robot.joint_names():
                    if j not in mine:
                        solver.mask_dof(j)
                pos = solver.add_position_task(frame, robot.get_T_world_frame(frame)[:3, 3])
                pos.configure("gripper_position", "soft", 1.0)
                if mode == "axis":  # free gripper: only its axis is set
                    ori = solver.add_axisalign_task(
                        frame, np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, -1.0])
                    )
                    ori.configure("gripper_axis", "soft", 1.0)
                else:  # holding an object: the whole orientation is set
                    ori = solver.add_orientation_task(frame, np.eye(3))
                    ori.configure("gripper_orientation", "soft", 1.0)
                if posture_weight > 0:
                    posture = solver.add_joints_task()
                    posture.set_joints(
                        dict(zip(arm_joint_names(arm), ready_posture(arm), strict=True))
                    )
                    posture.configure("posture", "soft", posture_weight)
                coll = solver.add_avoid_self_collisions_constraint()
                coll.self_collisions_margin = collision_margin
                coll.self_collisions_trigger = 0.05
                coll.configure("avoid_collisions", "hard")
                solver.add_regularization_task(1e-5)
                self.solvers_[arm, mode] = solver
                self.tasks_[arm, mode] = (pos, ori)

    @staticmethod
    def set_posture(robot, arms: dict[str, np.ndarray]) -> None:
        for arm, q in arms.items():
            for name, v in zip(arm_joint_names(arm), q, strict=True):
                robot.set_joint(name, float(v))
        robot.update_kinematics()

    def shoulder(self, arm: str) -> np.ndarray:
        """World position of the arm's shoulder pitch joint (s1), shape (3,)."""
        return self.robots_[arm].get_T_world_frame(f"{arm}_lower_shoulder")[:3, 3].copy()

    def gripper_pose(self, arm: str, q: np.ndarray) -> np.ndarray:
        """4x4 world pose of the gripper frame for arm joints ``q`` (shape (7,))."""
        robot = self.robots_[arm]
        self.set_posture(robot, {arm: q})
        return robot.get_T_world_frame(gripper_frame(arm)).copy()

    def solve(
        self,
        arm: str,
        q_start: np.ndarray,
        position: np.ndarray,
        axis: np.ndarray,
        steps: int = 1,
        iterations: int = 12,
        orientation: np.ndarray | None = None,
    ) -> tuple[np.ndarray, float, float]:
        """IK for one waypoint, from ``q_start`` (shape (7,)).

        The gripper frame goes to ``position`` (shape (3,)) with its z axis along
        ``axis`` (shape (3,)); with ``orientation`` (3x3, whose third column must be
        ``axis``) the whole frame orientation is set.  The target moves from the
        current gripper position to ``position`` over ``steps`` solver steps
        (continuation), then ``iterations`` more steps settle.
        Returns (q, position error [m], axis error [rad]).
        """
        mode = "axis" if orientation is None else "frame"
        robot, solver = self.robots_[arm], self.solvers_[arm, mode]
        pos, ori = self.tasks_[arm, mode]
        self.set_posture(robot, {arm: q_start})
        frame = gripper_frame(arm)
        p0 = robot.get_T_world_frame(frame)[:3, 3].copy()
        if orientation is None:
            ori.targetAxis_world = np.asarray(axis, float)
        else:
            ori.R_world_frame = np.asarray(orientation, float)
        for k in range(1, steps + iterations + 1):
            pos.target_world = p0 + (position - p0) * min(1.0, k / steps)
            try:
                solver.solve(True)
            except RuntimeError:  # placo's QPError: the collision constraint is infeasible
                return q_start.copy(), float("inf"), float("inf")
            robot.update_kinematics()
        T = robot.get_T_world_frame(frame)
        names = arm_joint_names(arm)
        q = np.array([robot.get_joint(n) for n in names])
        err = float(np.linalg.norm(T[:3, 3] - position))
        ang = float(np.arccos(np.clip(T[:3, 2] @ axis, -1.0, 1.0)))
        return q, err, ang

    def min_distance(self, arm: str) -> float:
        """Smallest distance [m] over the collision pairs at the current posture."""
        d = self.robots_[arm].distances()
        return min((x.min_distance for x in d), default=np.inf)


@functools.lru_cache(maxsize=1)
def baxter() -> BaxterModel:
    """The process-wide Baxter model (loading takes about a second)."""
    share_dir()
    return BaxterModel()


def link_poses(q: np.ndarray, joint_names) -> dict[str, np.ndarray]:
    """World pose (4x4) of every Baxter link for joint values ``q`` (shape (n_joints,)).

    Joints not named stay at :data:`REST_POSTURE` (fingers closed).
    """
    model = baxter()
    robot = model.robots_["left"]
    model.set_posture(robot, {a: rest_posture(a) for a in ARMS})
    for name, v in zip(joint_names, np.asarray(q, float), strict=True):
        robot.set_joint(str(name), float(v))
        if name.endswith("gripper_l_finger_joint"):
            robot.set_joint(name.replace("_l_finger", "_r_finger"), -float(v))
    robot.update_kinematics()
    return {n: robot.get_T_world_frame(n).copy() for n in _visual_links()}


@functools.lru_cache(maxsize=1)
def _visual_links() -> tuple[str, ...]:
    return tuple(sorted({link for link, _, _ in robot_visual_meshes()}))
