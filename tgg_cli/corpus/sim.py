"""Physics of one episode: objects as free bodies, the person's arm as mocap bodies.

:class:`TabletopSim` advances the world one camera frame at a time
(``1 / scene.CAMERA_FPS`` s, several physics steps), moves the arm along a
:class:`~tgg_cli.corpus.agent.HandScript` and applies the kinematic grasp
attachment.  It also answers ground-truth questions from the simulator's state:
where each object is, what it rests on, which object the hand holds.
"""

from __future__ import annotations

import os

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco  # noqa: E402

from tgg_cli import scene  # noqa: E402
from tgg_cli.corpus.agent import REST_X, REST_Z, HandScript  # noqa: E402
from tgg_cli.corpus.world import (  # noqa: E402
    FOREARM_LENGTH,
    HAND_SIZE,
    PlacedObject,
    build_mjcf,
    quat_z_to,
)

SUPPORT_TOL = 0.012  # an object rests on a surface when its bottom is this close [m]


class TabletopSim:
    """The simulated tabletop for one episode.

    Parameters
    ----------
    objects : list of PlacedObject, initial bbox centres (an object with
        ``held=True`` in ``held`` starts attached to the hand).
    light : diffuse light scale (light variation).
    held : id of an object that starts in the person's hand, or None.
    """

    def __init__(
        self,
        objects: list[PlacedObject],
        *,
        light: float = 1.0,
        held: str | None = None,
        width: int = scene.CAMERA_WIDTH,
        height: int = scene.CAMERA_HEIGHT,
        settle_s: float = 0.6,
    ):
        self.objects = list(objects)
        self.ids = [o.id for o in objects]
        self.kinds = {o.id: o.kind for o in objects}
        self.width, self.height = width, height
        self.model = mujoco.MjModel.from_xml_string(
            build_mjcf(objects, width=width, height=height, light=light)
        )
        self.data = mujoco.MjData(self.model)
        m = self.model
        self._body = {i: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, i) for i in self.ids}
        self._qadr = {i: m.jnt_qposadr[m.body_jntadr[b]] for i, b in self._body.items()}
        self._vadr = {i: m.jnt_dofadr[m.body_jntadr[b]] for i, b in self._body.items()}
        self._mocap = {
            n: m.body_mocapid[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, n)]
            for n in ("hand", "forearm", "upperarm")
        }
        self.substeps = max(1, int(round(1.0 / scene.CAMERA_FPS / m.opt.timestep)))
        self.frame_dt = self.substeps * m.opt.timestep
        self.hand_pos = np.array([REST_X, 0.25, REST_Z])
        self._hand_vel = np.zeros(3)
        self.attached: str | None = None
        self._offset = np.zeros(3)
        self._set_arm(self.hand_pos)
        mujoco.mj_forward(m, self.data)
        if held is not None:
            p = self.position(held)
            from tgg_cli.corpus.agent import grasp_height

            self.hand_pos = np.array(
                [p[0], p[1], grasp_height(p[2] + self.kinds[held].half_height)]
            )
            self._set_arm(self.hand_pos)
            self.attach(held)
        for _ in range(int(settle_s / m.opt.timestep)):
            self._hold_attached()
            mujoco.mj_step(m, self.data)
        self.t = 0.0

    # --- state ------------------------------------------------------------------
    def position(self, obj_id: str) -> np.ndarray:
        """Bbox centre (3,) of an object in the world frame [m]."""
        a = self._qadr[obj_id]
        return self.data.qpos[a : a + 3].copy()

    def positions(self) -> np.ndarray:
        """(n_objects, 3) bbox centres in the order of ``ids``."""
        return np.array([self.position(i) for i in self.ids])

    def world_extent(self, obj_id: str) -> np.ndarray:
        """(3,) axis-aligned extent of the object now (rotation taken into account)."""
        a = self._qadr[obj_id]
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, self.data.qpos[a + 3 : a + 7])
        return np.abs(R.reshape(3, 3)) @ np.asarray(self.kinds[obj_id].extent)

    def support(self, obj_id: str) -> str | None:
        """What the object rests on: "table", "bin", another object's id, or None (held/air)."""
        if obj_id == self.attached:
            return None
        p = self.position(obj_id)
        bottom = p[2] - self.world_extent(obj_id)[2] / 2
        bx, by, bz = scene.BIN_CENTRE
        if (
            abs(p[0] - bx) < scene.BIN_SIZE[0] / 2
            and abs(p[1] - by) < scene.BIN_SIZE[1] / 2
            and bottom < bz + scene.BIN_SIZE[2]
        ):
            return "bin"
        best, gap = None, SUPPORT_TOL
        for other in self.ids:
            if other == obj_id:
                continue
            q = self.position(other)
            e = self.world_extent(other)
            if abs(p[0] - q[0]) < e[0] / 2 and abs(p[1] - q[1]) < e[1] / 2:
                g = abs(bottom - (q[2] + e[2] / 2))
                if g < gap:
                    best, gap = other, g
        if best is not None:
            return best
        if abs(bottom - scene.TABLE_TOP_Z) < SUPPORT_TOL:
            return "table"
        return None

    # --- the arm ------------------------------------------------------------------
    def _set_arm(self, hand: np.ndarray) -> None:
        d = self.data
        d.mocap_pos[self._mocap["hand"]] = hand
        d.mocap_quat[self._mocap["hand"]] = (1.0, 0.0, 0.0, 0.0)
        wrist = hand + np.array([HAND_SIZE[0] * 0.8, 0.0, 0.01])
        side = np.sign(hand[1] + 1e-6)
        fdir = np.array([0.72, 0.10 * side, 0.62])
        fdir /= np.linalg.norm(fdir)
        elbow = wrist + FOREARM_LENGTH * fdir
        udir = np.array([0.55, 0.12 * side, 0.83])
        udir /= np.linalg.norm(udir)
        d.mocap_pos[self._mocap["forearm"]] = wrist
        d.mocap_quat[self._mocap["forearm"]] = quat_z_to(fdir)
        d.mocap_pos[self._mocap["upperarm"]] = elbow
        d.mocap_quat[self._mocap["upperarm"]] = quat_z_to(udir)

    def attach(self, obj_id: str) -> None:
        """Close the hand on ``obj_id``: it follows the hand rigidly from now on."""
        self.attached = obj_id
        self._offset = self.position(obj_id) - self.hand_pos

    def release(self) -> None:
        """Open the hand: physics takes the attached object over (with the hand's velocity)."""
        self.attached = None

    def _hold_attached(self) -> None:
        if self.attached is None:
            return
        a, v = self._qadr[self.attached], self._vadr[self.attached]
        self.data.qpos[a : a + 3] = self.hand_pos + self._offset
        self.data.qvel[v : v + 3] = self._hand_vel
        self.data.qvel[v + 3 : v + 6] = 0.0

    # --- time -------------------------------------------------------------------------
    def step_frame(self, script: HandScript | None, t_clip: float) -> None:
        """Advance one camera frame; ``t_clip`` is the clip time at the frame's end.

        The hand follows ``script`` (or stays where it is), grasping at
        ``script.grasp_t`` and releasing at ``script.release_t``.
        """
        m, d = self.model, self.data
        dt = m.opt.timestep
        t0 = t_clip - self.frame_dt
        for k in range(1, self.substeps + 1):
            tk = t0 + k * dt
            if script is not None:
                new = script.position(tk)
                self._hand_vel = (new - self.hand_pos) / dt
                self.hand_pos = new
                if (
                    script.grasp_t is not None
                    and self.attached is None
                    and tk - dt < script.grasp_t <= tk
                    and script.object is not None
                ):
                    self.attach(script.object)
                if (
                    script.release_t is not None
                    and self.attached is not None
                    and tk - dt < script.release_t <= tk
                ):
                    self.release()
            else:
                self._hand_vel[:] = 0.0
            self.data.mocap_pos[self._mocap["hand"]] = self.hand_pos
            self._hold_attached()
            mujoco.mj_step(m, d)
        self._set_arm(self.hand_pos)  # the arm is only seen, never felt: once a frame
        mujoco.mj_kinematics(m, d)  # so the rendered arm is this frame's, not the last
        self.t += self.frame_dt
