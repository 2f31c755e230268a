"""Where the world's objects are at a time: each object followed through the detections.

The plan needs where the objects are now, not where they started, and a
description of the present ("the fruit on the table") ties tracks to symbols where
the objects are at the window's start.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from tgg_cli.recording.types import FrameDetections, WorldObject

UNSEEN_FRAMES = 3    # unseen this many frames before a window -> the object starts it unseen
MIN_FIT = 0.01       # P(class)·P(colour) below this: the detection is not the object (both
                     # wrong: at the 0.05 floors, 0.0025), whatever the distance


def objects_at(world: list[WorldObject], frames: Sequence[FrameDetections], t: float, *,
               gate: float = 0.08, gate_growth: float = 0.03,
               hand_radius: float = 0.12) -> dict[str, WorldObject]:
    """The world's objects with their poses at time ``t`` (see :func:`object_states`)."""
    return object_states(world, frames, t, gate=gate, gate_growth=gate_growth,
                         hand_radius=hand_radius)[0]


def object_states(world: list[WorldObject], frames: Sequence[FrameDetections], t: float, *,
                  gate: float = 0.08, gate_growth: float = 0.03, hand_radius: float = 0.12
                  ) -> tuple[dict[str, WorldObject], dict[str, int]]:
    """The world's objects with their poses at time ``t``, followed through the detections.

    Returns (objects, missed): each object with its last seen pose, and for each the
    number of frames up to ``t`` it has gone unseen since (0 = seen in the last frame).
    See :class:`ObjectFollower`.
    """
    follower = ObjectFollower(world, gate=gate, gate_growth=gate_growth, hand_radius=hand_radius)
    follower.advance(frames, t)
    return follower.objects(), follower.missed()


class ObjectFollower:
    """Follows each world object through the detections, frame by frame.

    Each object starts at its known initial pose and is associated with the nearest
    unclaimed non-hand detection whose class and colour are compatible (greedy
    assignment on a distance divided by √(P(class) · P(colour)) of the detection
    being the object as the world model describes it).  The gate widens by ``gate_growth``
    for every frame the object went unseen (occluded by the hand, carried), so an
    object put down elsewhere is picked up again.  The plan needs where the objects
    are now, not where they started; a description of the present ties tracks to
    symbols where the objects are now.  :meth:`advance` only reads frames it has not
    seen, so following an accruing recording costs O(new frames).

    pos_ : array, shape (n_objects, 3) — last seen centres [m], world frame.
    missed_ : array, shape (n_objects,) — frames unseen since.
    t_ : time of the last frame read [s].
    """

    def __init__(self, world: list[WorldObject], *, gate: float = 0.08,
                 gate_growth: float = 0.03, hand_radius: float = 0.12) -> None:
        self.world = list(world)
        self.gate, self.gate_growth, self.hand_radius = gate, gate_growth, hand_radius
        self.pos_ = np.array([o.position for o in self.world], dtype=float).reshape(-1, 3)
        self.missed_ = np.zeros(len(self.world))
        self.t_ = -np.inf
        self._n = 0            # frames of the last sequence read

    def advance(self, frames: Sequence[FrameDetections], t: float) -> ObjectFollower:
        """Read the frames of ``frames`` (sorted by time) after the last one read, up to ``t``."""
        start = self._n if self._n <= len(frames) and (
            self._n == 0 or frames[self._n - 1].t == self.t_) else 0
        if start == 0 and self._n:
            self.__init__(self.world, gate=self.gate, gate_growth=self.gate_growth,
                          hand_radius=self.hand_radius)
        world, pos = self.world, self.pos_
        k = start
        for f in frames[start:]:
            if f.t > t:
                break
            k += 1
            self.t_ = f.t
            hands = [np.asarray(d.centre) for d in f.detections if d.cls.get("hand", 0.0) >= 0.5]
            # a carried object merges with the hand into one detection: nothing within
            # hand_radius of a hand is trusted as a resting object's pose
            dets = [d for d in f.detections if d.cls.get("hand", 0.0) < 0.5
                    and all(np.linalg.norm(np.asarray(d.centre) - h) > self.hand_radius
                            for h in hands)]
            if not dets or not len(world):
                self.missed_ += 1
                continue
            c = np.array([d.centre for d in dets], dtype=float)
            # the world model's class and colour of each object against each detection's
            # (an unknown colour does not constrain)
            pc = np.array([[max(d.cls.get(o.cls, 0.0), 0.05)
                            * (max(d.colour.get(o.colour, 0.0), 0.05)
                               if o.colour and d.colour and o.colour in d.colour else 1.0)
                            for d in dets] for o in world])
            dist = np.linalg.norm(pos[:, None, :] - c[None, :, :], axis=2)
            cost = dist / np.sqrt(pc)
            limit = self.gate + self.gate_growth * self.missed_
            seen = np.zeros(len(world), bool)
            used = np.zeros(len(dets), bool)
            for flat in np.argsort(cost, axis=None):
                i, j = divmod(int(flat), len(dets))
                if seen[i] or used[j] or dist[i, j] > limit[i] or pc[i, j] < MIN_FIT:
                    continue
                pos[i], seen[i], used[j] = c[j], True, True
            self.missed_ = np.where(seen, 0, self.missed_ + 1)
        self._n = k
        return self

    def objects(self) -> dict[str, WorldObject]:
        return {o.id: dataclasses.replace(o, position=tuple(float(v) for v in self.pos_[k]))
                for k, o in enumerate(self.world)}

    def missed(self) -> dict[str, int]:
        return {o.id: int(m) for o, m in zip(self.world, self.missed_, strict=True)}


