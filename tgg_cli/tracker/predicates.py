"""Predicate models over track features.

* Event predicates (``PickUp``, ``PutDown``, ``Slide``, ``MoveToward``,
  ``MoveAwayFrom``, ``Approach``) are left-to-right HMMs with diagonal-Gaussian
  emissions over the features of an (agent, patient) pair of tracks.  The first
  state is "before" and the last "after", so the event can happen anywhere in
  the window.  Their parameters are learned (:mod:`tgg_cli.tracker.training`).
* Static predicates (properties, classes, relations, superlatives) are one-state
  HMMs: a per-frame log-score of the argument tracks' detections.

Features of a pair at one frame (``EVENT_FEATURES``): the patient's bottom height
above the table, its velocity (z, x, y) and lateral speed |vy|, the agent–patient
centre distance and its rate of change (negative = closing in), and the agent's
own centre height above the table, velocity (z, x) and lateral speed.  The
agent's (the hand's) features matter because a held object is mostly hidden by
the hand that holds it: while it is carried, the hand's motion is the object's.
World frame: x forward from the robot, so "toward" the robot is ``vx < 0``.  A
feature of an unseen track is missing and contributes 0 to the log-likelihood.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from tgg_cli.errors import ModelError
from tgg_cli.recording.types import COLOUR_NAMES, COLOURS, DETECTOR_CLASSES, SIZES
from tgg_cli.scene import BIN_CENTRE, BIN_SIZE, TABLE_TOP_Z
from tgg_cli.tracker.lattice import HAND, DetectionLattice

EVENT_FEATURES = (
    "height",
    "vz",
    "vx",
    "vy",
    "lateral",
    "distance",
    "closing",
    "hand_height",
    "hand_vz",
    "hand_vx",
    "hand_lateral",
)
N_PATIENT = 5  # the first five read the patient alone
N_PAIR = 2  # the next two read agent and patient
N_AGENT = 4  # the last four read the agent alone
ACTIONS = ("PickUp", "PutDown", "Slide", "MoveToward", "MoveAwayFrom")

CLASS_OF = {
    "Fruit": "fruit",
    "Cup": "cup",
    "Box": "box",
    "Block": "box",
    "Can": "can",
    "Human": "hand",
}
COLOUR_OF = {c.capitalize(): c for c in COLOUR_NAMES}  # "Red" -> "red", "Grey" -> "grey"
SIZE_OF = {"Small": "small", "Large": "large"}
FIXED_SYMBOLS = {"Table": "table", "Robot": "robot", "Bin": "bin"}
P_FLOOR = 1e-3
_LOG_2PI = float(np.log(2 * np.pi))


def _log_sigmoid(x: np.ndarray) -> np.ndarray:
    return -np.logaddexp(0.0, -x)


@dataclass
class EventHMM:
    """A left-to-right Gaussian HMM for one event predicate.

    state_names : list of str, length n_base (first "before", last "after")
    means_, stds_ : arrays, shape (n_base, n_features) over EVENT_FEATURES
    self_loop_ : array, shape (n_base,) — P(stay); the last state always stays
    hidden_ : array, shape (n_base,) or None — P(the patient is unseen | state): a
        held object is mostly hidden by the hand holding it, so "unseen" is
        evidence for the states where it is held (None: the background's 0.1
        everywhere)
    agent_hidden_ : array, shape (n_base,) or None — P(the agent is unseen | state):
        the person is in view while acting, not necessarily before or after, so
        an event cannot happen, unobserved, where the hand is out of view
        (None: 0.3 everywhere)
    min_duration : frames each core (not before/after) state lasts at least; the
        chain is expanded into ``min_duration`` sub-states per core state (the
        first ones advance surely), so ``n_states`` counts the expanded chain

    State 0 (before) is the background; the last state (after) must equal it.
    Emissions are log-likelihood *ratios* against the background, so the before
    and after states score 0 and models compete on the frames of the event.
    """

    name: str
    state_names: list[str]
    means_: np.ndarray
    stds_: np.ndarray
    self_loop_: np.ndarray
    min_duration: int = 3
    min_std: float = 0.005
    hidden_: np.ndarray | None = None
    agent_hidden_: np.ndarray | None = None

    def __post_init__(self) -> None:
        self.means_ = np.asarray(self.means_, float)
        if self.hidden_ is None:
            self.hidden_ = np.full(self.means_.shape[0], 0.1)
        self.hidden_ = np.clip(np.asarray(self.hidden_, float), 1e-3, 1 - 1e-3)
        if self.agent_hidden_ is None:
            self.agent_hidden_ = np.full(self.means_.shape[0], 0.3)
        self.agent_hidden_ = np.clip(np.asarray(self.agent_hidden_, float), 1e-3, 1 - 1e-3)
        self.stds_ = np.maximum(np.asarray(self.stds_, float), self.min_std)
        self.self_loop_ = np.asarray(self.self_loop_, float)
        Q, F = self.means_.shape
        if (
            Q < 3
            or F != len(EVENT_FEATURES)
            or self.stds_.shape != (Q, F)
            or self.self_loop_.shape != (Q,)
            or self.hidden_.shape != (Q,)
            or self.agent_hidden_.shape != (Q,)
            or self.min_duration < 1
        ):
            raise ModelError(f"event model {self.name}: parameter shapes do not match")
        m = int(self.min_duration)
        base = [0] + [q for q in range(1, Q - 1) for _ in range(m)] + [Q - 1]
        self.base_of = np.array(base, dtype=np.int64)  # expanded -> base state
        # the expanded state whose self-loop carries each base state's P(stay)
        self.loop_state = np.array([int(np.flatnonzero(self.base_of == q)[-1]) for q in range(Q)])

    @property
    def n_base(self) -> int:
        return int(self.means_.shape[0])

    @property
    def n_states(self) -> int:
        return int(self.base_of.shape[0])

    @property
    def log_transmat(self) -> np.ndarray:
        """shape (n_states, n_states): stay or advance one (expanded) state."""
        n = self.n_states
        A = np.full((n, n), -np.inf)
        p = np.clip(self.self_loop_, 1e-6, 1 - 1e-6)
        for j in range(n - 1):
            q = self.base_of[j]
            if j == self.loop_state[q]:
                A[j, j] = np.log(p[q])
                A[j, j + 1] = np.log1p(-p[q])
            else:
                A[j, j + 1] = 0.0
        A[n - 1, n - 1] = 0.0
        return A

    @property
    def log_init(self) -> np.ndarray:
        v = np.full(self.n_states, -np.inf)
        v[0] = 0.0
        return v

    @property
    def log_final(self) -> np.ndarray:
        v = np.full(self.n_states, -np.inf)
        v[-1] = 0.0
        return v

    def log_emission(
        self,
        patient: np.ndarray,
        pair: np.ndarray | None,
        agent: np.ndarray | None = None,
        hidden: np.ndarray | None = None,
        agent_hidden: np.ndarray | None = None,
    ) -> np.ndarray:
        """Per-(expanded-)state log-likelihood ratio against the background state.

        patient : array, shape (..., Sb, 5) — NaN where unseen
        pair : array, shape (..., Sa, Sb, 2) or None (no agent)
        agent : array, shape (..., Sa, 4) or None — the agent's own features
        hidden : bool array, shape (..., Sb) or None — the patient slot is not a
            detection of the frame (unseen, coasting); None: the NaN rows of ``patient``
        agent_hidden : bool array, shape (..., Sa) or None — the same for the agent
            (None: the NaN rows of ``agent``; no agent: not scored)
        Returns shape (..., Sa, Sb, n_states) (``Sa`` = 1 without an agent).
        """
        mu, sd = self.means_, self.stds_
        # features where a state equals the background cancel in the ratio: skip them
        used = np.flatnonzero(((mu != mu[:1]) | (sd != sd[:1])).any(axis=0))
        if hidden is None:
            hidden = np.isnan(patient[..., 0])
        h = self.hidden_
        out = np.where(hidden[..., None], np.log(h), np.log1p(-h))
        for f in used[used < N_PATIENT]:
            out += _gauss(patient[..., f, None], mu[:, f], sd[:, f])
        out = out[..., None, :, :]
        if pair is not None:
            extra = np.zeros(pair.shape[:-1] + (self.n_base,))
            for f in used[(used >= N_PATIENT) & (used < N_PATIENT + N_PAIR)]:
                extra += _gauss(pair[..., f - N_PATIENT, None], mu[:, f], sd[:, f])
            out = out + extra
        if agent is not None:
            if agent_hidden is None:
                agent_hidden = np.isnan(agent[..., 0])
            g = self.agent_hidden_
            own = np.where(agent_hidden[..., None], np.log(g), np.log1p(-g))
            for f in used[used >= N_PATIENT + N_PAIR]:
                own += _gauss(agent[..., f - N_PATIENT - N_PAIR, None], mu[:, f], sd[:, f])
            out = out + own[..., :, None, :]
        out = out - out[..., :1]
        return out[..., self.base_of]

    def to_json(self) -> dict[str, Any]:
        return {
            "states": self.state_names,
            "min_duration": int(self.min_duration),
            "means": self.means_.round(6).tolist(),
            "stds": self.stds_.round(6).tolist(),
            "self_loop": self.self_loop_.round(6).tolist(),
            "hidden": self.hidden_.round(6).tolist(),
            "agent_hidden": self.agent_hidden_.round(6).tolist(),
        }

    @classmethod
    def from_json(cls, name: str, d: dict[str, Any]) -> EventHMM:
        try:
            return cls(
                name,
                list(d["states"]),
                np.array(d["means"]),
                np.array(d["stds"]),
                np.array(d["self_loop"]),
                int(d.get("min_duration", 3)),
                hidden_=None if d.get("hidden") is None else np.array(d["hidden"]),
                agent_hidden_=(
                    None if d.get("agent_hidden") is None else np.array(d["agent_hidden"])
                ),
            )
        except (KeyError, TypeError, ValueError) as e:
            raise ModelError(f"event model {name}: {e}") from None


def _gauss(x: np.ndarray, mu: np.ndarray, sd: np.ndarray) -> np.ndarray:
    """Diagonal-Gaussian log density with missing (NaN) values scoring 0."""
    z = (x - mu) / sd
    ll = -0.5 * z * z - np.log(sd) - 0.5 * _LOG_2PI
    return np.where(np.isnan(ll), 0.0, ll)


# ---------------------------------------------------------------------------
# features of tracks


def patient_features(lat: DetectionLattice, t0: int, t1: int) -> np.ndarray:
    """Per-detection patient features, shape (t1-t0, D+1, 5); the unseen row is NaN."""
    Tc, D = t1 - t0, lat.n_detections
    out = np.full((Tc, D + 1, N_PATIENT), np.nan)
    out[:, :D, 0] = (lat.centre[t0:t1, :, 2] - 0.5 * lat.extent[t0:t1, :, 2]) - TABLE_TOP_Z
    v = lat.velocity[t0:t1]
    out[:, :D, 1] = v[..., 2]
    out[:, :D, 2] = v[..., 0]
    out[:, :D, 3] = v[..., 1]
    out[:, :D, 4] = np.abs(v[..., 1])
    return out


def pair_features(lat_a: DetectionLattice, lat_b: DetectionLattice, t0: int, t1: int) -> np.ndarray:
    """Agent x patient features, shape (t1-t0, Da+1, Db+1, 2): centre distance and
    its rate of change; NaN where either is unseen."""
    Da, Db = lat_a.n_detections, lat_b.n_detections
    ca, va = lat_a.centre[t0:t1], lat_a.velocity[t0:t1]
    cb, vb = lat_b.centre[t0:t1], lat_b.velocity[t0:t1]
    diff = ca[:, :, None, :] - cb[:, None, :, :]  # (Tc, Da, Db, 3)
    dist = np.sqrt((diff * diff).sum(-1))
    dv = va[:, :, None, :] - vb[:, None, :, :]
    closing = (diff * dv).sum(-1) / np.maximum(dist, 1e-3)
    out = np.full((t1 - t0, Da + 1, Db + 1, 2), np.nan)
    out[:, :Da, :Db, 0] = dist
    out[:, :Da, :Db, 1] = closing
    return out


def agent_features(lat: DetectionLattice, t0: int, t1: int) -> np.ndarray:
    """Per-detection agent features, shape (t1-t0, D+1, 4): centre height above the
    table, velocity z and x, lateral speed |vy|; the unseen row is NaN."""
    D = lat.n_detections
    out = np.full((t1 - t0, D + 1, N_AGENT), np.nan)
    v = lat.velocity[t0:t1]
    out[:, :D, 0] = lat.centre[t0:t1, :, 2] - TABLE_TOP_Z
    out[:, :D, 1] = v[..., 2]
    out[:, :D, 2] = v[..., 0]
    out[:, :D, 3] = np.abs(v[..., 1])
    return out


def features_along(
    lat_a: DetectionLattice | None,
    lat_b: DetectionLattice,
    agent: np.ndarray | None,
    patient: np.ndarray,
) -> np.ndarray:
    """EVENT_FEATURES along given tracks (slot index per frame in each variable's
    lattice, the slot count = unseen), shape (T, 11), NaN where unseen."""
    T = lat_b.n_frames
    ts = np.arange(T)
    pf = patient_features(lat_b, 0, T)[ts, patient]  # (T, 5)
    out = np.full((T, len(EVENT_FEATURES)), np.nan)
    out[:, :N_PATIENT] = pf
    if agent is not None and lat_a is not None:
        Da, Db = lat_a.n_detections, lat_b.n_detections
        seen = (agent < Da) & (patient < Db)
        a, b = np.minimum(agent, Da - 1), np.minimum(patient, Db - 1)
        diff = lat_a.centre[ts, a] - lat_b.centre[ts, b]
        dist = np.linalg.norm(diff, axis=-1)
        dv = lat_a.velocity[ts, a] - lat_b.velocity[ts, b]
        closing = np.einsum("tk,tk->t", diff, dv) / np.maximum(dist, 1e-3)
        out[:, N_PATIENT] = np.where(seen, dist, np.nan)
        out[:, N_PATIENT + 1] = np.where(seen, closing, np.nan)
        out[:, N_PATIENT + N_PAIR :] = agent_features(lat_a, 0, T)[ts, agent]
    return out


# ---------------------------------------------------------------------------
# one-state (static) predicates


def attribute_log_prob(
    lat: DetectionLattice, name: str, negated: bool = False
) -> np.ndarray | None:
    """log P(attribute) of every detection, shape (T, D); None if ``name`` is not
    a detector attribute (class, colour, size, "Object") — or is a colour beyond the
    corpus's three that no detection names (a detector that does not know a colour
    does not constrain by it)."""
    if name in CLASS_OF:
        p = lat.cls[..., DETECTOR_CLASSES.index(CLASS_OF[name])]
    elif name in COLOUR_OF:
        k = COLOUR_NAMES.index(COLOUR_OF[name])
        if COLOUR_OF[name] not in COLOURS and not lat.colour[..., k].any():
            return None  # detections that never name this colour (the corpus detector's)
        p = lat.colour[..., k]
    elif name in SIZE_OF:
        p = lat.size[..., SIZES.index(SIZE_OF[name])]
    elif name in ("Object", "Tray"):
        p = 1.0 - lat.cls[..., HAND]
    else:
        return None
    if negated:
        p = 1.0 - p
    return np.log(np.clip(p, P_FLOOR, 1.0))


def superlative_log_score(lat: DetectionLattice, name: str, scale: float) -> np.ndarray:
    """Per-detection log-score of a superlative among the frame's objects, shape (T, D).

    Compared with the other non-hand detections of the same frame: Leftmost/First
    = largest y, Rightmost/Last = smallest y, Nearest/Farthest = distance to the
    robot, Biggest/Smallest = volume, Middle = neither extreme (robot's view).
    """
    obj = lat.valid & (lat.cls[..., HAND] < 0.5)
    c = lat.centre
    if name in ("Leftmost", "First", "Rightmost", "Last", "Middle"):
        key = c[..., 1]
    elif name in ("Nearest", "Farthest"):
        key = -np.linalg.norm(c[..., :2], axis=-1)
    else:
        key = np.log(np.maximum(np.prod(lat.extent, axis=-1), 1e-9)) * 0.05
    if name in ("Rightmost", "Last", "Farthest", "Smallest"):
        key = -key

    def margin(k: np.ndarray) -> np.ndarray:
        T, D = k.shape
        # others[t, i, j]: detection j's key as a rival of detection i (not itself)
        others = np.broadcast_to(np.where(obj, k, -np.inf)[:, None, :], (T, D, D)).copy()
        others[:, np.arange(D), np.arange(D)] = -np.inf
        best_other = others.max(axis=2)
        m = k - best_other
        return np.where(np.isfinite(m), m, 1.0)  # alone: trivially extreme

    if name == "Middle":
        ll = _log_sigmoid(-margin(key) / scale) + _log_sigmoid(-margin(-key) / scale)
    else:
        ll = _log_sigmoid(margin(key) / scale)
    return ll


def relation_log_score(
    name: str, a: dict[str, np.ndarray], b: dict[str, np.ndarray], scale: float
) -> np.ndarray:
    """Per-frame log-score of a binary relation between two sets of boxes.

    a, b : dicts with "centre", "extent" arrays, shapes broadcastable to (..., 3)
    Returns the broadcast shape without the last axis.
    """
    ca, ea, cb, eb = a["centre"], a["extent"], b["centre"], b["extent"]
    if name == "Under":
        return relation_log_score("On", b, a, scale)
    d = ca - cb
    if name == "On":
        gap = (ca[..., 2] - 0.5 * ea[..., 2]) - (cb[..., 2] + 0.5 * eb[..., 2])
        reach = 0.5 * np.maximum(eb[..., 0], eb[..., 1]) + 0.02
        xy = np.linalg.norm(d[..., :2], axis=-1)
        return _log_sigmoid((0.03 - np.abs(gap)) / scale) + _log_sigmoid((reach - xy) / scale)
    if name == "Near":
        return _log_sigmoid((0.20 - np.linalg.norm(d, axis=-1)) / (2 * scale))
    if name == "LeftOf":
        return _log_sigmoid(d[..., 1] / scale)
    if name == "RightOf":
        return _log_sigmoid(-d[..., 1] / scale)
    if name == "InFrontOf":  # nearer the robot, which is at x = 0
        return _log_sigmoid(-d[..., 0] / scale)
    if name == "Behind":
        return _log_sigmoid(d[..., 0] / scale)
    return np.zeros(np.broadcast_shapes(ca.shape, cb.shape)[:-1])


def fixed_box(symbol: str) -> dict[str, np.ndarray]:
    """Centre and extent of a fixed, untracked symbol (table top, bin, robot)."""
    from tgg_cli.scene import TABLE_CENTRE_XY, TABLE_SIZE_XY, TABLE_TOP_Z

    if symbol == "table":
        return {
            "centre": np.array([*TABLE_CENTRE_XY, TABLE_TOP_Z]),
            "extent": np.array([*TABLE_SIZE_XY, 0.0]),
        }
    if symbol == "bin":
        return {"centre": np.array(BIN_CENTRE), "extent": np.array([*BIN_SIZE[:2], 0.0])}
    return {"centre": np.zeros(3), "extent": np.zeros(3)}
