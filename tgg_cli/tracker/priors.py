"""Hand-initialised event HMMs: the prior that EM training refines.

Each core state names the few features that characterise it; in every other
feature it equals the background (before/after) state, so it scores them as
the background does and training leaves them alone.  Each row gives the mean
and standard deviation of EVENT_FEATURES in one state:
height above the table [m], patient velocity z, x, y [m/s], lateral speed |vy|
[m/s], hand–object distance [m], its rate of change [m/s] (negative = closing).
World frame: x forward from the robot, so "toward" the robot is ``vx < 0``.
"""

from __future__ import annotations

import numpy as np

from tgg_cli.tracker.predicates import EVENT_FEATURES, EventHMM

# background: any frame, before or after the event (never trained)
#            height       vz          vx          vy          lateral     distance    closing
BROAD = [(0.03, 0.10), (0.0, 0.20), (0.0, 0.20), (0.0, 0.20), (0.06, 0.20), (0.30, 0.30), (0.0, 0.30)]
F = {n: i for i, n in enumerate(EVENT_FEATURES)}


def _state(**informative: tuple[float, float]) -> list[tuple[float, float]]:
    """A state that differs from the background only in the named features."""
    row = list(BROAD)
    for name, v in informative.items():
        row[F[name]] = v
    return row


REACH = _state(closing=(-0.40, 0.30))
RELEASE = _state(closing=(0.40, 0.30))
LIFT = _state(height=(0.05, 0.05), vz=(0.20, 0.12), distance=(0.07, 0.04))
HELD = _state(height=(0.16, 0.06))
LOWER = _state(height=(0.05, 0.05), vz=(-0.20, 0.12), distance=(0.07, 0.04))
PUSH = _state(lateral=(0.20, 0.10), distance=(0.07, 0.04))
TOWARD = _state(vx=(-0.20, 0.10), distance=(0.07, 0.04))
AWAY = _state(vx=(0.20, 0.10), distance=(0.07, 0.04))
CLOSING = _state(distance=(0.25, 0.15), closing=(-0.25, 0.15))
CLOSE = _state(distance=(0.06, 0.04))

EVENT_STATES: dict[str, list[tuple[str, list[tuple[float, float]]]]] = {
    "PickUp": [("before", BROAD), ("reach", REACH), ("lift", LIFT), ("held", HELD),
               ("after", BROAD)],
    "PutDown": [("before", BROAD), ("held", HELD), ("lower", LOWER), ("release", RELEASE),
                ("after", BROAD)],
    "Slide": [("before", BROAD), ("reach", REACH), ("push", PUSH), ("release", RELEASE),
              ("after", BROAD)],
    "MoveToward": [("before", BROAD), ("reach", REACH), ("move", TOWARD), ("release", RELEASE),
                   ("after", BROAD)],
    "MoveAwayFrom": [("before", BROAD), ("reach", REACH), ("move", AWAY), ("release", RELEASE),
                     ("after", BROAD)],
    "Approach": [("before", BROAD), ("closing", CLOSING), ("close", CLOSE), ("after", BROAD)],
}


def prior_events() -> dict[str, EventHMM]:
    """The hand-initialised event models, one per event predicate."""
    out = {}
    for name, states in EVENT_STATES.items():
        ms = np.array([[m for m, _ in rows] for _, rows in states])
        ss = np.array([[s for _, s in rows] for _, rows in states])
        loop = np.array([0.97] + [0.9] * (len(states) - 2) + [1.0])
        out[name] = EventHMM(name, [n for n, _ in states], ms, ss, loop)
    return out
