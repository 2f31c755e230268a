"""EM-like training of the event HMMs from captioned clips (paper §3.4).

Only the caption's form is given, not which tracks it is about.  Hard (Viterbi)
EM on the objective

    J(theta) = sum_clips max_{tracks, event states} log score(clip | form, theta)
               + log p(theta)

E-step: with the current parameters, the sentence tracker finds the best tracks
and event-state sequence of every clip.  M-step: each state's diagonal Gaussian
is re-estimated in closed form (MAP under a Normal-inverse-gamma prior centred on
the hand-initialised model) from the features aligned to it, and each self-loop
probability (MAP under a Beta prior) from the state durations.  Both steps can
only raise J, so it never decreases (``history`` records it per iteration).
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tgg_cli.errors import InputError
from tgg_cli.language.forms import Predicate
from tgg_cli.recording.types import FrameDetections, WorldObject
from tgg_cli.tracker.lattice import DetectionLattice
from tgg_cli.tracker.model import DEFAULT_PATH, SentenceTracker
from tgg_cli.tracker.predicates import EventHMM, features_along
from tgg_cli.tracker.priors import prior_events
from tgg_cli.tracker.viterbi import factorial_viterbi


@dataclass
class Example:
    """One captioned clip: detections, its caption's form, the world model."""

    frames: Sequence[FrameDetections] | DetectionLattice
    form: list[Predicate]
    world: list[WorldObject]
    name: str = ""
    target: str | None = None  # evaluation only: the object the caption is about
    action: str | None = None  # evaluation only: the clip's event


class GaussianPrior:
    """Normal-inverse-gamma prior on a diagonal Gaussian, with its mode at
    (``mu0``, ``var0``): ``kappa0`` pseudo-observations behind the mean, shape
    ``alpha0`` of the inverse-gamma prior on each variance; truncated to a trust
    region (mean within ``mean_radius`` prior std of ``mu0``, std within
    ``std_range`` times the prior std) so that training refines a state without
    letting it drift into describing generic, motionless frames."""

    def __init__(
        self,
        mu0: np.ndarray,
        var0: np.ndarray,
        kappa0: float = 2.0,
        alpha0: float = 5.0,
        mean_radius: float = 0.1,
        std_range: tuple[float, float] = (0.6, 1.4),
    ) -> None:
        self.mu0, self.var0 = np.asarray(mu0, float), np.asarray(var0, float)
        self.kappa0, self.alpha0 = kappa0, alpha0
        self.beta0 = self.var0 * (2 * alpha0 + 3) / 2
        # support of the (truncated) prior: a trust region around the hand prior
        sd0 = np.sqrt(self.var0)
        self.mu_lo, self.mu_hi = self.mu0 - mean_radius * sd0, self.mu0 + mean_radius * sd0
        self.var_lo, self.var_hi = (std_range[0] * sd0) ** 2, (std_range[1] * sd0) ** 2

    def log_prob(self, mu: np.ndarray, var: np.ndarray) -> float:
        return float(
            (
                -0.5 * np.log(var / self.kappa0)
                - self.kappa0 * (mu - self.mu0) ** 2 / (2 * var)
                - (self.alpha0 + 1) * np.log(var)
                - self.beta0 / var
            ).sum()
        )

    def map(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """MAP mean and variance from X, shape (n, F) (NaN = missing)."""
        ok = ~np.isnan(X)
        n = ok.sum(axis=0)
        mu = (self.kappa0 * self.mu0 + np.where(ok, X, 0.0).sum(axis=0)) / (self.kappa0 + n)
        # the mean's optimum does not depend on the variance, so clipping one and
        # then the other gives the maximum over the prior's support
        mu = np.clip(mu, self.mu_lo, self.mu_hi)
        ss = (np.where(ok, X - mu, 0.0) ** 2).sum(axis=0)
        var = (2 * self.beta0 + self.kappa0 * (mu - self.mu0) ** 2 + ss) / (n + 2 * self.alpha0 + 3)
        return mu, np.clip(var, self.var_lo, self.var_hi)


class EventPrior:
    """Conjugate prior of one event HMM, centred on the hand-initialised model:
    a :class:`GaussianPrior` over the informative features of each core state
    (those where the hand prior differs from the background) and a Beta prior
    per core self-loop (``stay_strength`` pseudo-transitions, mode at the
    hand-set probability).  The background (before/after) state is fixed, and so
    are the visibility probabilities (``hidden_``, ``agent_hidden_``): they
    describe the detector and occlusion, and fitted to the true captions alone
    they drift toward whatever lets an event happen unobserved."""

    def __init__(
        self,
        model: EventHMM,
        kappa0: float = 10.0,
        alpha0: float = 20.0,
        stay_strength: float = 10.0,
        mean_radius: float = 0.1,
        std_range: tuple[float, float] = (1.0, 1.0),
    ) -> None:
        self.mask = (model.means_ != model.means_[:1]) | (model.stds_ != model.stds_[:1])
        self.mask[0] = self.mask[-1] = False
        self.states = [
            GaussianPrior(
                model.means_[q], model.stds_[q] ** 2, kappa0, alpha0, mean_radius, std_range
            )
            for q in range(model.n_base)
        ]
        p = np.clip(model.self_loop_, 0.05, 0.95)
        self.stay_a = 1.0 + stay_strength * p
        self.stay_b = 1.0 + stay_strength * (1 - p)

    def log_prob(self, model: EventHMM) -> float:
        """Log prior of the informative core-state features and the self-loops."""
        lp = 0.0
        for q in range(1, model.n_base - 1):
            m = self.mask[q]
            g = self.states[q]
            lp += GaussianPrior(g.mu0[m], g.var0[m], g.kappa0, g.alpha0, 0.0).log_prob(
                model.means_[q, m], model.stds_[q, m] ** 2
            )
        p = np.clip(model.self_loop_[1:-1], 1e-6, 1 - 1e-6)  # core states
        lp += ((self.stay_a[1:-1] - 1) * np.log(p) + (self.stay_b[1:-1] - 1) * np.log1p(-p)).sum()
        return float(lp)

    def m_step(self, model: EventHMM, X: list[np.ndarray], q: list[np.ndarray]) -> EventHMM:
        """MAP core-state Gaussians (informative features) and core self-loops
        given aligned features X (frames, F) and expanded state paths q (frames,)."""
        Xa = np.concatenate(X)
        qb = model.base_of[np.concatenate(q)]
        means, stds = model.means_.copy(), model.stds_.copy()
        for s in range(1, model.n_base - 1):
            m = self.mask[s]
            mu, var = self.states[s].map(Xa[qb == s])
            means[s, m], stds[s, m] = mu[m], np.sqrt(var[m])
        loop = model.self_loop_.copy()
        for s in range(1, model.n_base - 1):  # "before" is the background: fixed
            j = model.loop_state[s]
            stay = sum(int(((qq[:-1] == j) & (qq[1:] == j)).sum()) for qq in q)
            leave = sum(int(((qq[:-1] == j) & (qq[1:] != j)).sum()) for qq in q)
            a, b = self.stay_a[s], self.stay_b[s]
            loop[s] = (stay + a - 1) / (stay + leave + a + b - 2)
        return EventHMM(
            model.name,
            list(model.state_names),
            means,
            stds,
            loop,
            model.min_duration,
            model.min_std,
            model.hidden_,
            model.agent_hidden_,
        )


def fit_events(
    tracker: SentenceTracker,
    examples: Sequence[Example],
    n_iter: int = 8,
    tol: float = 1e-3,
    priors: dict[str, EventPrior] | None = None,
) -> tuple[SentenceTracker, list[float]]:
    """Hard-EM fit of the event HMMs that the examples' forms use.

    Returns the fitted tracker (a copy) and J per iteration (the first entry is J
    at the starting parameters); iteration stops when J gains less than ``tol``.
    """
    if not examples:
        raise InputError("no captioned clips to train the tracker on")
    st = copy.copy(tracker)
    st.events = dict(tracker.events)
    st._lattice_cache = None
    priors = priors or {n: EventPrior(m) for n, m in prior_events().items()}
    lattices = [st.lattice(e.frames) for e in examples]
    history: list[float] = []
    for _ in range(n_iter + 1):
        total = 0.0
        X: dict[str, list[np.ndarray]] = {}
        Q: dict[str, list[np.ndarray]] = {}
        for ex, lat in zip(examples, lattices, strict=True):
            prob = st.build(lat, ex.form, ex.world)
            vit = factorial_viterbi(prob.components, prob.factors, prob.lat.n_frames)
            total += vit.log_score
            comp = {v: k for k, v in enumerate(prob.tracked)}
            for ev in prob.events:
                agent = None if ev.agent is None else vit.path[:, comp[ev.agent]]
                lat_a = None if ev.agent is None else prob.var_lat[ev.agent]
                feats = features_along(
                    lat_a, prob.var_lat[ev.patient], agent, vit.path[:, comp[ev.patient]]
                )
                X.setdefault(ev.model.name, []).append(feats)
                Q.setdefault(ev.model.name, []).append(vit.path[:, ev.component])
        total += sum(priors[n].log_prob(m) for n, m in st.events.items() if n in priors)
        history.append(float(total))
        if len(history) > 1 and history[-1] - history[-2] < tol:
            break
        if len(history) == n_iter + 1:
            break
        for name in X:
            if name in priors:
                st.events[name] = priors[name].m_step(st.events[name], X[name], Q[name])
    return st, history


def synthetic_examples(
    n_clips: int, seed: int = 0, actions: Sequence[str] | None = None
) -> list[Example]:
    """Captioned synthetic clips (:mod:`tgg_cli.tracker.synthetic`), actions in turn."""
    from tgg_cli.tracker.predicates import ACTIONS
    from tgg_cli.tracker.synthetic import caption_form, generate_clip

    acts = list(actions or ACTIONS)
    out = []
    for i in range(n_clips):
        a = acts[i % len(acts)]
        clip = generate_clip(a, seed=seed * 10007 + i)
        target = next(o for o in clip.world if o.id == clip.script[0][1])
        out.append(Example(clip.frames, caption_form(a, target), clip.world, f"synthetic-{i}"))
    return out


def train_tracker(corpus_dir: str | Path, out: str | Path | None = None, seed: int = 0) -> Path:
    """Learn the event HMMs by hard EM from the corpus's captioned seed clips.

    Starts from the hand-initialised prior, writes tgg_cli/models/tracker.json
    (or ``out``) atomically and returns its path.
    """
    from tgg_cli.tracker.corpus_data import corpus_examples

    examples, source = corpus_examples(Path(corpus_dir), seed=seed)
    st, history = fit_events(SentenceTracker(), examples)
    path = Path(out) if out is not None else DEFAULT_PATH
    return st.save(
        path,
        extra={
            "training": {
                "clips": len(examples),
                "source": source,
                "objective": history,
                "seed": seed,
            }
        },
    )
