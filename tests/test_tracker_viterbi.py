"""Viterbi: the textbook example, hmmlearn, and factorised == naive joint-matrix."""

from __future__ import annotations

import numpy as np
import pytest

from tgg_cli.tracker.viterbi import Component, Factor, factorial_viterbi, naive_viterbi, viterbi


def test_textbook_example():
    # Wikipedia's "healthy / fever" example: normal, cold, dizzy -> H, H, F, p = 0.01512
    start = np.log([0.6, 0.4])
    trans = np.log([[0.7, 0.3], [0.4, 0.6]])
    emit = np.array([[0.5, 0.4, 0.1], [0.1, 0.3, 0.6]])
    obs = [0, 1, 2]
    logp, states = viterbi(start, trans, np.log(emit[:, obs].T))
    assert list(states) == [0, 0, 1]
    assert np.exp(logp) == pytest.approx(0.01512)


def test_matches_hmmlearn_decode():
    from hmmlearn.hmm import CategoricalHMM

    rng = np.random.default_rng(3)
    n, m, T = 4, 5, 60
    model = CategoricalHMM(n_components=n)
    model.startprob_ = rng.dirichlet(np.ones(n))
    model.transmat_ = rng.dirichlet(np.ones(n), size=n)
    model.emissionprob_ = rng.dirichlet(np.ones(m), size=n)
    model.n_features = m
    X = rng.integers(0, m, size=(T, 1))
    ref_logp, ref_states = model.decode(X, algorithm="viterbi")
    logp, states = viterbi(
        np.log(model.startprob_), np.log(model.transmat_), np.log(model.emissionprob_[:, X[:, 0]].T)
    )
    assert logp == pytest.approx(ref_logp)
    assert list(states) == list(ref_states)
    # batched: the same sequence twice gives the same answer twice
    logp2, states2 = viterbi(
        np.log(model.startprob_),
        np.log(model.transmat_),
        np.repeat(np.log(model.emissionprob_[:, X[:, 0]].T)[None], 2, 0),
    )
    assert np.allclose(logp2, ref_logp) and (states2 == ref_states).all()


def _random_lattice(rng, sizes, T, banded):
    comps = []
    for k, n in enumerate(sizes):
        init = np.log(rng.dirichlet(np.ones(n)))
        if banded[k]:
            A = np.full((n, n), -np.inf)
            for i in range(n - 1):
                p = rng.uniform(0.3, 0.9)
                A[i, i], A[i, i + 1] = np.log(p), np.log1p(-p)
            A[-1, -1] = 0.0
            final = np.full(n, -np.inf)
            final[-1] = 0.0
            init = np.full(n, -np.inf)
            init[0] = 0.0
            comps.append(Component(n, A, init, final))
        else:
            At = np.log(rng.dirichlet(np.ones(n), size=(T, n)))
            At[:, :, 0] = -np.inf if k == 0 else At[:, :, 0]  # some impossible moves
            comps.append(Component(n, lambda t0, t1, At=At: At[t0:t1], init, np.zeros(n)))
    factors = []
    axes_list = [(0,), (0, 1)] + ([(1, 2)] if len(sizes) > 2 else [])
    for axes in axes_list:
        arr = rng.normal(size=(T,) + tuple(sizes[a] for a in axes))
        factors.append(Factor(axes, lambda t0, t1, arr=arr: arr[t0:t1]))
    return comps, factors


def _path_score(comps, factors, path):
    T = path.shape[0]
    s = sum(
        float(np.asarray(c.log_init)[path[0, k]]) + float(np.asarray(c.log_final)[path[-1, k]])
        for k, c in enumerate(comps)
    )
    for t in range(T):
        for f in factors:
            s += float(f.fn(t, t + 1)[0][tuple(path[t, a] for a in f.axes)])
        if t:
            for k, c in enumerate(comps):
                A = c.log_trans(t, t + 1)[0] if callable(c.log_trans) else c.log_trans
                s += float(A[path[t - 1, k], path[t, k]])
    return s


@pytest.mark.parametrize("seed", range(6))
def test_factorised_equals_naive(seed):
    rng = np.random.default_rng(seed)
    sizes = [(3, 4), (3, 4, 3), (2, 3, 4), (4, 2, 5)][seed % 4]
    banded = [False] * (len(sizes) - 1) + [True]
    T = int(rng.integers(1, 12))
    comps, factors = _random_lattice(rng, sizes, T, banded)
    a = factorial_viterbi(comps, factors, T)
    b = naive_viterbi(comps, factors, T)
    print("seed", seed, sizes, T)
    assert a.log_score == pytest.approx(b.log_score, abs=1e-9)
    assert np.allclose(a.max_marginal0, b.max_marginal0, equal_nan=True)
    assert _path_score(comps, factors, a.path) == pytest.approx(a.log_score, abs=1e-9)
    assert _path_score(comps, factors, b.path) == pytest.approx(b.log_score, abs=1e-9)


def test_long_sequence_in_chunks():
    # more frames than one emission chunk: the chunk seams must not change the answer
    rng = np.random.default_rng(7)
    comps, factors = _random_lattice(rng, (3, 3), 40, [False, True])
    import tgg_cli.tracker.viterbi as v

    whole = v.factorial_viterbi(comps, factors, 40)
    old = v._chunk_len
    v._chunk_len = lambda N, budget=0: 7
    try:
        chunked = v.factorial_viterbi(comps, factors, 40)
    finally:
        v._chunk_len = old
    assert chunked.log_score == pytest.approx(whole.log_score)
    assert (chunked.path == whole.path).all()
