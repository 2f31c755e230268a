"""Hand-initialised event HMMs: the prior that EM training refines.

Each core state names the few features that characterise it; in every other
feature it equals the background (before/after) state, so it scores them as
the background does and training leaves them alone.  Each row gives the mean
and standard deviation of EVENT_FEATURES in one state: patient bottom height
above the table [m], patient velocity z, x, y [m/s], its lateral speed |vy|
[m/s], hand–object distance [m], its rate of change [m/s] (negative = closing),
the hand's centre height above the table [m], its velocity z, x and lateral
speed [m/s].  World frame: x forward from the robot, so "toward" the robot is
``vx < 0``.

The numbers follow how a person does the five actions (the corpus's scripted
hand, tgg_cli/corpus/agent.py, is one such person): the hand comes down onto
the object (reach), and while it holds the object — which it mostly hides from
the camera — the hand's own motion says what happens: up 12-22 cm and stays
there (pick up); starts high and comes down (put down); moves sideways, flat,
low over the table (slide); carries it a few cm above its support along -x /
+x (move toward / away from the robot); then it opens and rises (release).
"""

from __future__ import annotations

import numpy as np

from tgg_cli.tracker.predicates import EVENT_FEATURES, EventHMM

# background: any frame, before or after the event (never trained)
BROAD = [
    (0.03, 0.10),
    (0.0, 0.20),
    (0.0, 0.20),
    (0.0, 0.20),
    (0.06, 0.20),  # patient
    (0.30, 0.30),
    (0.0, 0.30),  # pair
    (0.18, 0.10),
    (0.0, 0.25),
    (0.0, 0.30),
    (0.06, 0.12),
]  # hand
F = {n: i for i, n in enumerate(EVENT_FEATURES)}
CONTACT = (0.07, 0.04)  # hand-object centre distance when held


def _state(**informative: tuple[float, float]) -> list[tuple[float, float]]:
    """A state that differs from the background only in the named features."""
    row = list(BROAD)
    for name, v in informative.items():
        row[F[name]] = v
    return row


REACH = _state(closing=(-0.40, 0.30), hand_vz=(-0.20, 0.15))
RELEASE = _state(closing=(0.40, 0.30), hand_vz=(0.20, 0.12))
LIFT = _state(
    height=(0.05, 0.05),
    vz=(0.20, 0.12),
    distance=CONTACT,
    hand_vz=(0.22, 0.12),
    hand_lateral=(0.01, 0.04),
)
HELD = _state(
    height=(0.16, 0.06), hand_height=(0.27, 0.07), hand_vz=(0.0, 0.06), hand_vx=(0.0, 0.06)
)
LOWER = _state(height=(0.08, 0.06), vz=(-0.18, 0.10), distance=CONTACT, hand_vz=(-0.17, 0.10))
PUSH = _state(
    lateral=(0.20, 0.10),
    distance=CONTACT,
    hand_height=(0.09, 0.04),
    hand_vz=(0.0, 0.05),
    hand_lateral=(0.18, 0.08),
)
TOWARD = _state(
    vx=(-0.20, 0.10),
    distance=CONTACT,
    hand_height=(0.125, 0.04),
    hand_vz=(0.0, 0.08),
    hand_vx=(-0.18, 0.10),
    hand_lateral=(0.01, 0.04),
)
AWAY = _state(
    vx=(0.20, 0.10),
    distance=CONTACT,
    hand_height=(0.125, 0.04),
    hand_vz=(0.0, 0.08),
    hand_vx=(0.18, 0.10),
    hand_lateral=(0.01, 0.04),
)
CLOSING = _state(distance=(0.25, 0.15), closing=(-0.25, 0.15))
CLOSE = _state(distance=(0.06, 0.04))

EVENT_STATES: dict[str, list[tuple[str, list[tuple[float, float]]]]] = {
    "PickUp": [
        ("before", BROAD),
        ("reach", REACH),
        ("lift", LIFT),
        ("held", HELD),
        ("after", BROAD),
    ],
    "PutDown": [
        ("before", BROAD),
        ("held", HELD),
        ("lower", LOWER),
        ("release", RELEASE),
        ("after", BROAD),
    ],
    "Slide": [
        ("before", BROAD),
        ("reach", REACH),
        ("push", PUSH),
        ("release", RELEASE),
        ("after", BROAD),
    ],
    "MoveToward": [
        ("before", BROAD),
        ("reach", REACH),
        ("move", TOWARD),
        ("release", RELEASE),
        ("after", BROAD),
    ],
    "MoveAwayFrom": [
        ("before", BROAD),
        ("reach", REACH),
        ("move", AWAY),
        ("release", RELEASE),
        ("after", BROAD),
    ],
    "Approach": [("before", BROAD), ("closing", CLOSING), ("close", CLOSE), ("after", BROAD)],
}


# P(patient unseen | state): a held object is often hidden by the hand
P_HIDDEN_BACKGROUND = 0.1
P_HIDDEN: dict[str, float] = dict.fromkeys(("lift", "held", "lower", "push", "move"), 0.85)
# P(agent unseen | state): the hand is out of view much of the time, not while acting
P_AGENT_HIDDEN_BACKGROUND = 0.3
P_AGENT_HIDDEN_CORE = 0.05
# ... except a hand holding an object high, which the detector often misses
P_AGENT_HIDDEN: dict[str, float] = {}


def prior_events() -> dict[str, EventHMM]:
    """The hand-initialised event models, one per event predicate."""
    out = {}
    for name, states in EVENT_STATES.items():
        ms = np.array([[m for m, _ in rows] for _, rows in states])
        ss = np.array([[s for _, s in rows] for _, rows in states])
        loop = np.array([0.97] + [0.9] * (len(states) - 2) + [1.0])
        hidden = np.array(
            [
                P_HIDDEN.get(n, P_HIDDEN_BACKGROUND)
                if 0 < k < len(states) - 1
                else P_HIDDEN_BACKGROUND
                for k, (n, _) in enumerate(states)
            ]
        )
        agent_hidden = np.array(
            [
                P_AGENT_HIDDEN.get(n, P_AGENT_HIDDEN_CORE)
                if 0 < k < len(states) - 1
                else P_AGENT_HIDDEN_BACKGROUND
                for k, (n, _) in enumerate(states)
            ]
        )
        out[name] = EventHMM(
            name, [n for n, _ in states], ms, ss, loop, hidden_=hidden, agent_hidden_=agent_hidden
        )
    return out
