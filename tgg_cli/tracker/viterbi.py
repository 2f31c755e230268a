"""Max-product inference on a factorial HMM, in log space.

The joint state at frame t is a tuple ``s = (s_0, ..., s_{K-1})``, one entry per
component (a tracker HMM or a multi-state predicate HMM).  The joint transition
score factors over components, ``log A(s, s'') = sum_k log A_k(s_k, s''_k)``, and
the emission score is a sum of *factors*, each a function of a few components
(``axes``).  :func:`factorial_viterbi` takes the max over the successor joint
state one component at a time (cost ``N * n_k`` per component and frame,
``N = prod n_k``) and never builds the ``N x N`` joint transition matrix;
:func:`naive_viterbi` does build it and exists to check the factorised one.

The recursion runs *backwards* (``beta_t``), so the max-marginals at frame 0 come
out of the same pass that stores the back-pointers; the best path is then read
forwards.  Emission factors and time-varying transitions are evaluated lazily in
chunks of frames, so memory is the back-pointers (``K`` bytes per joint state
and frame) plus one chunk.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

NEG_INF = -np.inf

# a chunk function maps a frame range [t0, t1) to an array with a leading time axis
ChunkFn = Callable[[int, int], np.ndarray]


@dataclass
class Component:
    """One chain of the factorial HMM.

    n : int
        Number of states.
    log_trans : array, shape (n, n), or callable (t0, t1) -> array, shape (t1 - t0, n, n)
        ``log_trans[i, j]`` scores moving from state i at frame t-1 to state j at
        frame t; a callable gives time-varying transitions *into* frames t0..t1-1.
    log_init : array, shape (n,)
        Score of each state at frame 0.
    log_final : array, shape (n,)
        Score of each state at the last frame (``-inf`` forbids ending there).
    """

    n: int
    log_trans: np.ndarray | ChunkFn
    log_init: np.ndarray
    log_final: np.ndarray


@dataclass
class Factor:
    """An emission factor over some components.

    axes : tuple of int
        The components it depends on, in increasing order.
    fn : callable (t0, t1) -> array, shape (t1 - t0, n_axes[0], n_axes[1], ...)
    """

    axes: tuple[int, ...]
    fn: ChunkFn


@dataclass
class ViterbiResult:
    """log_score : float — the best joint path's score.
    path : array, shape (n_frames, n_components) — best state of each component.
    max_marginal0 : array, shape (n_0, ..., n_{K-1}) — max over all paths through
        each joint state at frame 0 (its maximum equals ``log_score``)."""

    log_score: float
    path: np.ndarray
    max_marginal0: np.ndarray


def _joint_emission(
    factors: Sequence[Factor], sizes: tuple[int, ...], t0: int, t1: int
) -> np.ndarray:
    """Sum the factors of frames [t0, t1) into an array, shape (t1 - t0, N)."""
    K = len(sizes)
    E = np.zeros((t1 - t0,) + sizes)
    for f in factors:
        a = np.asarray(f.fn(t0, t1), dtype=float)
        shape = [t1 - t0] + [1] * K
        for ax in f.axes:
            shape[ax + 1] = sizes[ax]
        E += a.reshape(shape)
    return E.reshape(t1 - t0, -1)


def _chunk_len(N: int, budget: int = 1 << 21) -> int:
    return int(max(1, min(4096, budget // max(N, 1))))


def factorial_viterbi(
    components: Sequence[Component], factors: Sequence[Factor], n_frames: int
) -> ViterbiResult:
    """Best joint path and frame-0 max-marginals of a factorial HMM.

    Backward max-product, ``beta_{t-1}(s) = max_{s''} [sum_k log A_k(s_k, s''_k)
    + G_t(s'')]`` with ``G_t = E_t + beta_t``.  The max is taken one component at
    a time: with ``G`` laid out so that component k is its first axis,
    ``G'[r, s_k] = max_{s''_k} G[s''_k, r] + log A_k(s_k, s''_k)``, which moves
    component k to the last axis; after K steps the layout is back in order.
    Cost per frame: ``sum_k N * n_k`` (``2 N`` for a left-to-right chain), never
    ``N**2``.  Each step keeps its arg-max (one byte per joint state), so the
    path is read forwards with K look-ups per frame.
    """
    K = len(components)
    sizes = tuple(int(c.n) for c in components)
    N = int(np.prod(sizes))
    T = int(n_frames)
    if T < 1:
        raise ValueError("factorial_viterbi needs at least one frame")
    if max(sizes) > 255:
        raise ValueError("a component has more than 255 states")
    static = [None if callable(c.log_trans) else np.asarray(c.log_trans, float) for c in components]
    # left-to-right chains (stay or advance one state): max over two successors only
    band = [
        None
        if a is None or not _is_bidiagonal(a)
        else (np.diag(a).copy()[:, None], np.diag(a, 1).copy()[:, None])
        for a in static
    ]
    bps = [np.zeros((max(T - 1, 0), N), dtype=np.uint8) for _ in range(K)]

    beta = _outer_sum([np.asarray(c.log_final, float) for c in components], sizes)
    L = _chunk_len(N * max(sizes))
    t_hi = T
    while t_hi > 1:  # chunks from the end
        t_lo = max(1, t_hi - L)
        E = _joint_emission(factors, sizes, t_lo, t_hi)  # frames t_lo..t_hi-1
        A = [
            static[k]
            if static[k] is not None
            else np.asarray(components[k].log_trans(t_lo, t_hi), float)  # type: ignore[operator]
            for k in range(K)
        ]
        for t in range(t_hi - 1, t_lo - 1, -1):  # t = successor frame
            G = E[t - t_lo] + beta
            for k in range(K):
                n = sizes[k]
                Gk = G.reshape(n, -1)  # (s''_k, rest)
                bk = band[k]
                if bk is not None:
                    out = Gk + bk[0]
                    adv = Gk[1:] + bk[1]
                    # back-pointer of a left-to-right chain: 1 = advance, 0 = stay
                    bps[k][t - 1].reshape(-1, n)[:, :-1] = (adv > out[:-1]).T
                    np.maximum(out[:-1], adv, out=out[:-1])
                    G = out.T  # (rest, s_k)
                    continue
                Ak = A[k] if static[k] is not None else A[k][t - t_lo]
                # (rest, 1, s''_k) + (1, s_k, s''_k) -> reduce s''_k -> (rest, s_k)
                H = Gk.T[:, None, :] + Ak[None, :, :]
                bps[k][t - 1] = H.argmax(axis=2).reshape(-1)
                G = H.max(axis=2)
            beta = G.reshape(-1)
        t_hi = t_lo

    init = _outer_sum([np.asarray(c.log_init, float) for c in components], sizes)
    E0 = _joint_emission(factors, sizes, 0, 1)[0]
    mm0 = (init + E0 + beta).reshape(sizes)
    best = int(np.argmax(mm0))
    log_score = float(mm0.reshape(-1)[best])

    path = np.zeros((T, K), dtype=np.int64)
    path[0] = np.unravel_index(best, sizes)
    if T > 1:
        path[1:] = _decode(
            bps, sizes, tuple(int(v) for v in path[0]), T, [b is not None for b in band]
        )
    return ViterbiResult(log_score, path, mm0)


def _is_bidiagonal(a: np.ndarray) -> bool:
    n = a.shape[0]
    if n < 2:
        return False
    mask = np.eye(n, dtype=bool) | np.eye(n, k=1, dtype=bool)
    return bool(np.all(np.isneginf(a[~mask])))


def _outer_sum(vectors: Sequence[np.ndarray], sizes: tuple[int, ...]) -> np.ndarray:
    """sum_k v_k[s_k] over the joint state space, flattened, shape (N,)."""
    K = len(sizes)
    out = np.zeros(sizes)
    for k, v in enumerate(vectors):
        shape = [1] * K
        shape[k] = sizes[k]
        out = out + v.reshape(shape)
    return out.reshape(-1)


def _decode(
    bps: list[np.ndarray], sizes: tuple[int, ...], s0: tuple[int, ...], T: int, banded: list[bool]
) -> np.ndarray:
    """Follow the back-pointers forwards from the frame-0 state ``s0``.

    Back-pointer k at frame t is laid out as (successors of components k+1..K-1,
    current components 0..k-1, current component k), flattened; it gives the
    successor state of component k (for a left-to-right chain: the step, 0 or 1).
    """
    K = len(sizes)
    strides = []
    for k in range(K):
        layout = list(range(k + 1, K)) + list(range(0, k + 1))
        st = [0] * K
        acc = 1
        for ax in reversed(layout):
            st[ax] = acc
            acc *= sizes[ax]
        strides.append(st)
    flat = [b.reshape(-1) for b in bps]
    N = bps[0].shape[1]
    out = np.zeros((T - 1, K), dtype=np.int64)
    cur = list(s0)
    for t in range(T - 1):
        nxt = [0] * K
        base = t * N
        for k in range(K - 1, -1, -1):
            st = strides[k]
            idx = base
            for ax in range(K):
                idx += (nxt[ax] if ax > k else cur[ax]) * st[ax]
            nxt[k] = int(flat[k][idx]) + (cur[k] if banded[k] else 0)
        out[t] = nxt
        cur = nxt
    return out


def naive_viterbi(
    components: Sequence[Component], factors: Sequence[Factor], n_frames: int
) -> ViterbiResult:
    """The same answer as :func:`factorial_viterbi`, by building the N x N joint
    transition matrix at every frame.  For tests and the speed comparison only."""
    sizes = tuple(int(c.n) for c in components)
    N = int(np.prod(sizes))
    T = int(n_frames)
    idx = np.array(np.unravel_index(np.arange(N), sizes))  # (K, N)

    def joint_trans(t: int) -> np.ndarray:
        M = np.zeros((N, N))
        for k, c in enumerate(components):
            Ak = np.asarray(
                c.log_trans(t, t + 1)[0] if callable(c.log_trans) else c.log_trans, float
            )
            M += Ak[idx[k][:, None], idx[k][None, :]]
        return M

    def joint_vec(name: str) -> np.ndarray:
        v = np.zeros(N)
        for k, c in enumerate(components):
            v += np.asarray(getattr(c, name), float)[idx[k]]
        return v

    E = _joint_emission(factors, sizes, 0, T)  # (T, N)
    beta = joint_vec("log_final")
    bp = np.zeros((max(T - 1, 0), N), dtype=np.int64)
    for t in range(T - 1, 0, -1):
        H = joint_trans(t) + (E[t] + beta)[None, :]
        bp[t - 1] = H.argmax(axis=1)
        beta = H.max(axis=1)
    mm0 = joint_vec("log_init") + E[0] + beta
    s = int(np.argmax(mm0))
    flat_path = [s]
    for t in range(T - 1):
        s = int(bp[t, s])
        flat_path.append(s)
    path = np.array(np.unravel_index(np.array(flat_path), sizes)).T
    return ViterbiResult(float(mm0[flat_path[0]]), path, mm0.reshape(sizes))


def viterbi(
    log_startprob: np.ndarray, log_transmat: np.ndarray, log_frameprob: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Plain single-HMM Viterbi, vectorised over a batch of equal-length sequences.

    log_startprob : array, shape (n_states,)
    log_transmat : array, shape (n_states, n_states)
    log_frameprob : array, shape (n_sequences, n_frames, n_states) or (n_frames, n_states)

    Returns ``(log_prob, states)``: shapes (n_sequences,) and (n_sequences, n_frames)
    (without the batch axis for a 2-D input), like hmmlearn's ``decode``.
    """
    X = np.asarray(log_frameprob, float)
    single = X.ndim == 2
    if single:
        X = X[None]
    B, T, n = X.shape
    AT = np.ascontiguousarray(np.asarray(log_transmat, float).T)  # [to, from]
    delta = np.asarray(log_startprob, float)[None, :] + X[:, 0]
    bp = np.empty((max(T - 1, 0), B, n), dtype=np.int32 if n > 255 else np.uint8)
    H = np.empty((B, n, n))
    for t in range(1, T):
        np.add(delta[:, None, :], AT[None], out=H)  # (B, to, from): reduce the last axis
        bp[t - 1] = H.argmax(axis=2)
        delta = H.max(axis=2)
        delta += X[:, t]
    last = delta.argmax(axis=1)
    logp = delta[np.arange(B), last]
    states = np.empty((B, T), dtype=np.int64)
    states[:, T - 1] = last
    for t in range(T - 2, -1, -1):
        states[:, t] = bp[t][np.arange(B), states[:, t + 1]]
    if single:
        return logp[0], states[0]
    return logp, states
