"""The scripted human agent: one hand trajectory per action (reach, grasp, motion, release, retreat).

The person stands at the far side of the table (+x) and reaches towards the
robot.  Five actions (the paper's): ``pick-up``, ``put-down``, ``slide``,
``move-toward`` and ``move-away-from``; "toward"/"away from" are relative to
the robot, i.e. the camera: decreasing / increasing world x.

* pick-up: reach above the object, close the hand on it, lift it 12-22 cm, hold.
  The clip ends with the object in the hand.
* put-down: the clip starts with the object in the hand above the destination
  (the table or the top of another object); lower, release, retreat.
* slide: reach the object, close on it, push it 12-20 cm along y keeping it on
  its support, release, retreat.
* move-toward / move-away-from: reach, grasp, lift 2-5 cm, carry it 12-20 cm
  along -x / +x, lower onto the table, release, retreat.

Grasping is a kinematic attachment, toggled when the hand closes: while
attached the object's free joint follows the hand's pose rigidly (its offset
from the hand frozen at the moment of grasp), with the hand's velocity, and on
release physics takes over again and settles it.

The seed varies speed (±15 %), start delay (0-0.25 s), the side the hand comes
from and returns to, the via point of the path, lift heights and distances.
Times are seconds from the start of the clip; a clip lasts ``CLIP_SECONDS``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tgg_cli.corpus.world import HAND_SIZE

CLIP_SECONDS = 3.0
ACTIONS = ("pick-up", "put-down", "slide", "move-toward", "move-away-from")
REST_X = 1.50  # where the hand waits, out of the camera's view [m]
REST_Z = 0.28


@dataclass
class HandScript:
    """A hand trajectory as keyframes, with the grasp and release times.

    keys : list of (t, position (3,)) — hand palm centre in the world [m]; between
        keys the hand moves along a minimum-jerk profile.
    grasp_t / release_t : time the hand closes on / opens from ``object`` (None: never).
    """

    keys: list[tuple[float, np.ndarray]] = field(default_factory=list)
    object: str | None = None
    grasp_t: float | None = None
    release_t: float | None = None
    side: float = 1.0  # +1 the hand comes from the robot's left (+y), -1 right

    def position(self, t: float) -> np.ndarray:
        """Hand position (3,) at time ``t``."""
        ks = self.keys
        if t <= ks[0][0]:
            return ks[0][1].copy()
        for (t0, p0), (t1, p1) in zip(ks[:-1], ks[1:], strict=True):
            if t <= t1:
                s = (t - t0) / max(t1 - t0, 1e-9)
                s = s * s * s * (10 - 15 * s + 6 * s * s)  # minimum jerk
                return p0 + (p1 - p0) * s
        return ks[-1][1].copy()


def grasp_height(top_z: float) -> float:
    """Hand palm-centre height when resting on an object whose top is at ``top_z``."""
    return top_z + HAND_SIZE[2] / 2 + 0.004


def script_action(
    action: str,
    *,
    obj_id: str,
    obj_pos: np.ndarray,
    obj_half_height: float,
    dest: np.ndarray | None,
    rng: np.random.Generator,
    hand_start: np.ndarray | None = None,
) -> HandScript:
    """Hand keyframes for one action on one object.

    obj_pos : (3,) object bbox centre now [m] (for put-down: where it is held).
    dest : (3,) bbox centre the object should end at (put-down, slide, move-*).
    hand_start : (3,) where the hand is at the clip's start (None: at rest, off view).
    """
    if action not in ACTIONS:
        raise ValueError(f"unknown action {action!r}; expected one of {ACTIONS}")
    speed = rng.uniform(0.85, 1.15)
    delay = rng.uniform(0.0, 0.25)
    side = float(rng.choice((-1.0, 1.0)))
    rest = np.array([REST_X, obj_pos[1] * 0.5 + side * rng.uniform(0.1, 0.3), REST_Z])
    rest_end = np.array([REST_X, obj_pos[1] * 0.5 + side * rng.uniform(0.0, 0.3), REST_Z])
    top = obj_pos[2] + obj_half_height
    grip = np.array([obj_pos[0], obj_pos[1], grasp_height(top)])
    hand_off = grip - obj_pos

    def via_of(a: np.ndarray, b: np.ndarray) -> np.ndarray:  # a bulge in the reaching path
        return (a + b) / 2 + np.array([0.0, side * rng.uniform(0.0, 0.06), rng.uniform(0.06, 0.14)])

    s = HandScript(object=obj_id, side=side)
    t = delay
    if action == "put-down":
        assert dest is not None
        start = hand_start if hand_start is not None else grip
        s.keys.append((0.0, start.copy()))
        s.keys.append((t, start.copy()))
        down = dest + hand_off
        t += rng.uniform(0.75, 1.0) / speed
        s.keys.append((t, down))
        t += 0.12
        s.keys.append((t, down.copy()))
        s.release_t = t
        up = down + np.array([0.02, 0.0, rng.uniform(0.07, 0.11)])
        t += 0.35 / speed
        s.keys.append((t, up))
        t = max(t + 0.8 / speed, CLIP_SECONDS - 0.35)
        s.keys.append((min(t, CLIP_SECONDS), rest_end))
        return _fit(s)
    start = hand_start if hand_start is not None else rest
    s.keys.append((0.0, start.copy()))
    s.keys.append((t, start.copy()))
    pre = grip + np.array([0.03, 0.0, rng.uniform(0.05, 0.08)])
    t += rng.uniform(0.25, 0.35) / speed
    s.keys.append((t, via_of(start, pre)))
    t += rng.uniform(0.4, 0.5) / speed
    s.keys.append((t, pre))
    t += 0.22 / speed
    s.keys.append((t, grip.copy()))
    t += 0.08
    s.keys.append((t, grip.copy()))
    s.grasp_t = t
    if action == "pick-up":
        lifted = grip + np.array(
            [rng.uniform(0.0, 0.08), rng.uniform(-0.03, 0.03), rng.uniform(0.12, 0.22)]
        )
        t += rng.uniform(0.6, 0.8) / speed
        s.keys.append((t, lifted))
        s.keys.append((CLIP_SECONDS, lifted + rng.normal(0.0, 0.01, 3)))
        return _fit(s)
    assert dest is not None
    goal = dest + hand_off
    if action == "slide":
        t += rng.uniform(0.7, 0.9) / speed
        s.keys.append((t, goal))
    else:
        lift = rng.uniform(0.02, 0.05)
        up0 = grip + np.array([0.0, 0.0, lift + max(0.0, goal[2] - grip[2])])
        t += 0.2 / speed
        s.keys.append((t, up0))
        t += rng.uniform(0.55, 0.7) / speed
        s.keys.append((t, goal + np.array([0.0, 0.0, lift])))
        t += 0.2 / speed
        s.keys.append((t, goal))
    t += 0.08
    s.keys.append((t, goal.copy()))
    s.release_t = t
    t += 0.3 / speed
    s.keys.append((t, goal + np.array([0.03, 0.0, 0.08])))
    s.keys.append((max(t + 0.5, CLIP_SECONDS), rest_end))
    return _fit(s)


def _fit(s: HandScript) -> HandScript:
    """Compress the timeline so the release (and the retreat's start) fall inside the clip."""
    end = s.keys[-1][0]
    if end > CLIP_SECONDS:
        k = (CLIP_SECONDS - 0.02) / end
        s.keys = [(t * k, p) for t, p in s.keys]
        s.grasp_t = None if s.grasp_t is None else s.grasp_t * k
        s.release_t = None if s.release_t is None else s.release_t * k
    return s
