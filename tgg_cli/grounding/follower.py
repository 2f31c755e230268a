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

UNSEEN_FRAMES = 3  # unseen this many frames before a window -> the object starts it unseen
REACH = 0.05  # a hand detection within this of an object's side (horizontally) and
# not below it can hold it [m]
REACH_ABOVE = 0.3  # ... and at most this far above its centre (holding it from above) [m]
REACH_FRAMES = 3  # frames around going out of sight in which the hand may take it
GRASP_SPEED = 0.5  # a hand faster than this is passing by, not grasping [m/s]
MIN_FIT = 0.02  # P(class)·P(colour) below this: the detection is not the object (both
# wrong: at the 0.05 floors, 0.0025), whatever the distance


def objects_at(
    world: list[WorldObject],
    frames: Sequence[FrameDetections],
    t: float,
    *,
    gate: float = 0.08,
    gate_growth: float = 0.03,
    hand_radius: float = 0.12,
) -> dict[str, WorldObject]:
    """The world's objects with their poses at time ``t`` (see :func:`object_states`)."""
    return object_states(
        world, frames, t, gate=gate, gate_growth=gate_growth, hand_radius=hand_radius
    )[0]


def object_states(
    world: list[WorldObject],
    frames: Sequence[FrameDetections],
    t: float,
    *,
    gate: float = 0.08,
    gate_growth: float = 0.03,
    hand_radius: float = 0.12,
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
    assignment on a distance divided by √(P(class) · P(colour)) of the detection being
    the object as the world model describes it; a second detection inside an object's
    box is a piece of it, not another object). An object that goes out of sight with a
    hand at it (within ``reach`` of its side horizontally, not below it and at most
    ``REACH_ABOVE`` above, within ``REACH_FRAMES`` of going, slower than ``GRASP_SPEED``,
    holding nothing else, and nearer it than any other object, its centre to the hand) is in the hand (``held_``): it comes back where the hand
    puts it, so it is looked for around the hand's last position (the gate widening by
    ``gate_growth`` for every frame the hand went unseen) and where it was taken from
    (within ``gate``), and no stray detection elsewhere (a piece of another object, half
    hidden by the arm) takes its place. An object that goes out of sight with no hand at
    it is occluded (the arm, or a carried object, between it and the camera), or moved
    by a hand not seen: its gate widens by ``gate_growth`` for every frame it went
    unseen. An object in the hand at the recording's start (the world model puts it on
    nothing) starts held. The plan needs where the objects are now, not where they
    started; a description of the present ties tracks to symbols where the objects are
    now. :meth:`advance` only reads frames it has not seen, so following an accruing
    recording costs O(new frames).

    pos_ : array, shape (n_objects, 3) — last seen centres [m], world frame.
    missed_ : array, shape (n_objects,) — frames unseen since.
    held_ : array of bool, shape (n_objects,) — unseen and in the hand.
    hand_ : array, shape (n_objects, 3) — where the hand holding each held object was
        last seen (NaN when not known).
    t_ : time of the last frame read [s].
    """

    def __init__(
        self,
        world: list[WorldObject],
        *,
        gate: float = 0.08,
        gate_growth: float = 0.03,
        hand_radius: float = 0.12,
        reach: float = REACH,
    ) -> None:
        self.world = list(world)
        self.gate, self.gate_growth, self.hand_radius = gate, gate_growth, hand_radius
        self.reach = reach
        self.pos_ = np.array([o.position for o in self.world], dtype=float).reshape(-1, 3)
        # horizontal size: the world model's (a detection's grows where the arm merges)
        self._ext = np.array([o.extent for o in self.world], dtype=float).reshape(-1, 3)
        self._size = self._ext[:, :2].max(axis=1)
        self._prev_hands = np.zeros((0, 3))
        self._prev_t = -np.inf
        self.missed_ = np.zeros(len(self.world))
        self.held_ = np.array([o.on is None for o in self.world], bool)
        self.hand_ = np.full((len(self.world), 3), np.nan)  # the holding hand, last seen
        self._hand_missed = np.zeros(len(self.world))  # frames since it was seen
        self.t_ = -np.inf
        self._n = 0  # frames of the last sequence read

    def advance(self, frames: Sequence[FrameDetections], t: float) -> ObjectFollower:
        """Read the frames of ``frames`` (sorted by time) after the last one read, up to ``t``."""
        start = (
            self._n
            if self._n <= len(frames) and (self._n == 0 or frames[self._n - 1].t == self.t_)
            else 0
        )
        if start == 0 and self._n:
            self.__init__(
                self.world,
                gate=self.gate,
                gate_growth=self.gate_growth,
                hand_radius=self.hand_radius,
                reach=self.reach,
            )
        k = start
        for f in frames[start:]:
            if f.t > t:
                break
            k += 1
            self.t_ = f.t
            self._step(f)
        self._n = k
        return self

    def _step(self, f: FrameDetections) -> None:
        world, pos = self.world, self.pos_
        hands = np.array(
            [d.centre for d in f.detections if d.cls.get("hand", 0.0) >= 0.5], dtype=float
        ).reshape(-1, 3)
        busy = self._follow_hands(hands)
        # a hand that grasps stops at what it takes: one passing by does not take it
        dt = max(f.t - self._prev_t, 1e-3)
        if len(self._prev_hands) and len(hands):
            speed = np.linalg.norm(hands[:, None] - self._prev_hands[None], axis=2).min(1) / dt
        else:
            speed = np.zeros(len(hands))
        self._prev_hands, self._prev_t = hands, f.t
        # a carried object merges with the hand into one detection: nothing within
        # hand_radius of a hand is trusted as a resting object's pose
        dets = [
            d
            for d in f.detections
            if d.cls.get("hand", 0.0) < 0.5
            and all(np.linalg.norm(np.asarray(d.centre) - h) > self.hand_radius for h in hands)
        ]
        seen = np.zeros(len(world), bool)
        if dets and len(world):
            c = np.array([d.centre for d in dets], dtype=float)
            # the world model's class and colour of each object against each detection's
            # (an unknown colour does not constrain)
            pc = np.array(
                [
                    [
                        max(d.cls.get(o.cls, 0.0), 0.05)
                        * (
                            max(d.colour.get(o.colour, 0.0), 0.05)
                            if o.colour and d.colour and o.colour in d.colour
                            else 1.0
                        )
                        for d in dets
                    ]
                    for o in world
                ]
            )
            dist = np.linalg.norm(pos[:, None, :] - c[None, :, :], axis=2)
            # in the hand: it comes back under the hand, wherever that went, or where it
            # was taken from; out of sight otherwise, the gate widens (it may have been
            # moved by a hand not seen)
            near_hand = np.linalg.norm(self.hand_[:, None, :2] - c[None, :, :2], axis=2)
            held = self.held_ & np.isfinite(self.hand_[:, 0])
            hand_limit = self.gate + self.gate_growth * self._hand_missed
            use_hand = held[:, None] & (near_hand <= hand_limit[:, None])
            dist = np.where(use_hand, np.minimum(dist, near_hand), dist)
            limit = np.where(held, self.gate, self.gate + self.gate_growth * self.missed_)
            cost = dist / np.sqrt(pc)
            used = np.zeros(len(dets), bool)
            for flat in np.argsort(cost, axis=None):
                i, j = divmod(int(flat), len(dets))
                if (
                    seen[i]
                    or used[j]
                    or pc[i, j] < MIN_FIT
                    or not (dist[i, j] <= limit[i] or use_hand[i, j])
                ):
                    continue
                pos[i], seen[i], used[j] = c[j], True, True
                # another detection inside this object's box is a piece of it (objects
                # do not interpenetrate), not a different object
                used |= (np.abs(c - c[j]) <= 0.5 * self._ext[i]).all(axis=1)
        self.missed_ = np.where(seen, 0, self.missed_ + 1)
        # taken: out of sight with a hand at it, now or within REACH_FRAMES of going
        if len(hands):
            # (a hand already holding something takes nothing else: one object a hand)
            d, can = self._within_reach(hands)
            can &= (~busy & (speed <= GRASP_SPEED))[None, :]
            # a hand reaches for one object: the one it is nearest to, seen or not (one
            # the arm hides on the way is not it; of a stack, the top one)
            d3 = np.linalg.norm(pos[:, None, :] - hands[None], axis=2)
            can &= np.arange(len(pos))[:, None] == np.argmin(d3, axis=0)[None, :]
            at = (
                can.any(axis=1)
                & (self.missed_ >= 1)
                & (self.missed_ <= REACH_FRAMES + 1)
                & ~self.held_
            )
            for i in np.flatnonzero(at):
                self.hand_[i] = hands[int(np.argmin(np.where(can[i], d[i], np.inf)))]
                self._hand_missed[i] = 0
            self.held_ |= at
        self.held_ &= ~seen

    def _follow_hands(self, hands: np.ndarray) -> np.ndarray:
        """The hand holding each held object: the nearest hand detection to where it
        was (a hand unseen this frame keeps its last position).  Returns which of
        ``hands`` hold something."""
        self._hand_missed += 1
        busy = np.zeros(len(hands), bool)
        if not len(hands):
            return busy
        d_xy, at = self._within_reach(hands)
        for i in np.flatnonzero(self.held_):
            if np.isfinite(self.hand_[i, 0]):
                d = np.linalg.norm(hands - self.hand_[i], axis=1)
                ok = d <= self.gate + self.gate_growth * self._hand_missed[i] + 0.1
            else:  # in the hand from the start: the hand found at it
                d, ok = d_xy[i], at[i]
            j = int(np.argmin(np.where(ok, d, np.inf)))
            if ok[j]:
                self.hand_[i], self._hand_missed[i] = hands[j], 0
                busy[j] = True
        return busy

    def _within_reach(self, hands: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Objects × hands: each hand's horizontal distance from each object's centre,
        and whether it is where it could hold the object (within ``reach`` of its side
        horizontally, not below it, at most ``REACH_ABOVE`` above its centre)."""
        d = np.linalg.norm(self.pos_[:, None, :2] - hands[None, :, :2], axis=2)
        up = hands[None, :, 2] - self.pos_[:, None, 2]
        ok = (
            (d <= self.reach + 0.5 * self._size[:, None])
            & (up >= -self.reach)
            & (up <= REACH_ABOVE)
        )
        return d, ok

    def objects(self) -> dict[str, WorldObject]:
        return {
            o.id: dataclasses.replace(o, position=tuple(float(v) for v in self.pos_[k]))
            for k, o in enumerate(self.world)
        }

    def missed(self) -> dict[str, int]:
        return {o.id: int(m) for o, m in zip(self.world, self.missed_, strict=True)}
