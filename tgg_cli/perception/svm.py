"""Binary linear SVMs and Platt scaling.

The paper (§4) used binary SVMs on colour-histogram features.  The OpenCV the
project depends on (5.x) no longer ships ``cv2.ml`` (it moved to opencv_contrib),
so the SVM is trained here in the primal, as LIBLINEAR's L2-regularised
squared-hinge SVC: minimise ``0.5 |w|^2 + C sum_i c_i max(0, 1 - y_i (w.x_i + b))^2``
with L-BFGS (scipy).  A linear decision function is one dot product per window,
which is what makes a whole frame cost a fraction of a millisecond to score.

Decision values become probabilities with Platt scaling (Platt 1999; Lin, Lin &
Weng 2007), fitted on windows held out from the SVM's training set.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize

from tgg_cli.errors import InputError


class LinearSVM:
    """One binary linear SVM (labels 0/1), trained in the primal.

    Parameters
    ----------
    C : inverse regularisation strength.
    balanced : weight each class by ``n / (2 n_class)`` so rare positives count.
    max_iter : L-BFGS iterations.
    """

    def __init__(self, C: float = 1.0, balanced: bool = True, max_iter: int = 500):
        self.C = C
        self.balanced = balanced
        self.max_iter = max_iter

    def fit(
        self, X: np.ndarray, y: np.ndarray, sample_weight: np.ndarray | None = None
    ) -> LinearSVM:
        """X : array, shape (n, d) (already standardised); y : array, shape (n,), 0/1;
        sample_weight : array, shape (n,), non-negative, or None (all 1)."""
        X = np.asarray(X, np.float64)
        y = np.asarray(y).astype(bool)
        if X.ndim != 2 or len(X) != len(y) or len(X) == 0:
            raise InputError("LinearSVM.fit needs X of shape (n, d) and y of shape (n,)")
        if y.all() or not y.any():
            raise InputError("LinearSVM.fit needs both positive and negative examples")
        s = np.where(y, 1.0, -1.0)
        c = np.ones(len(y)) if sample_weight is None else np.asarray(sample_weight, np.float64)
        if c.shape != y.shape or (c < 0).any():
            raise InputError("LinearSVM.fit: sample_weight must be (n,) and non-negative")
        if self.balanced:
            w_pos, w_neg = c[y].sum(), c[~y].sum()
            if w_pos <= 0 or w_neg <= 0:
                raise InputError("LinearSVM.fit needs positive weight on both sides")
            c = c * np.where(y, c.sum() / (2.0 * w_pos), c.sum() / (2.0 * w_neg))
        Cc = self.C * c
        d = X.shape[1]

        def loss(wb: np.ndarray) -> tuple[float, np.ndarray]:
            w, b = wb[:d], wb[d]
            m = 1.0 - s * (X @ w + b)
            act = m > 0
            ma = m * act
            f = 0.5 * w @ w + float(Cc @ (ma * ma))
            g_marg = -2.0 * Cc * ma * s  # d f / d (w.x + b)
            gw = w + X.T @ g_marg
            gb = g_marg.sum()
            return f, np.append(gw, gb)

        res = minimize(
            loss,
            np.zeros(d + 1),
            jac=True,
            method="L-BFGS-B",
            options={"maxiter": self.max_iter, "gtol": 1e-6},
        )
        self.coef_ = res.x[:d]
        self.intercept_ = float(res.x[d])
        self.n_iter_ = int(res.nit)
        return self

    def decision_function(self, X: np.ndarray) -> np.ndarray:
        """Signed distance-like score, shape (n,); positive means class 1."""
        return np.asarray(X) @ self.coef_ + self.intercept_


class PlattScaler:
    """``P(y=1 | f) = 1 / (1 + exp(A f + B))`` fitted by Newton's method with Platt's targets."""

    def __init__(self, max_iter: int = 100):
        self.max_iter = max_iter

    def fit(self, f: np.ndarray, y: np.ndarray) -> PlattScaler:
        """f : array, shape (n,), decision values on held-out data; y : array, shape (n,), 0/1."""
        f = np.asarray(f, np.float64)
        y = np.asarray(y).astype(bool)
        n_pos, n_neg = int(y.sum()), int((~y).sum())
        if n_pos == 0 or n_neg == 0:
            raise InputError("Platt scaling needs held-out positives and negatives")
        t = np.where(y, (n_pos + 1.0) / (n_pos + 2.0), 1.0 / (n_neg + 2.0))
        A, B = 0.0, float(np.log((n_neg + 1.0) / (n_pos + 1.0)))
        sigma = 1e-12

        def nll(a: float, b: float) -> float:
            z = a * f + b
            # -sum t log p + (1-t) log(1-p), p = 1/(1+exp(z)), computed stably
            return float(np.sum(t * np.logaddexp(0, z) + (1 - t) * np.logaddexp(0, -z)))

        cur = nll(A, B)
        for _ in range(self.max_iter):
            z = A * f + B
            p = np.exp(-np.logaddexp(0, z))  # 1/(1+e^z)
            q = 1 - p
            d2 = p * q
            h11 = sigma + float(np.sum(f * f * d2))
            h22 = sigma + float(np.sum(d2))
            h21 = float(np.sum(f * d2))
            d1 = t - p
            g1, g2 = float(np.sum(f * d1)), float(np.sum(d1))
            if abs(g1) < 1e-6 and abs(g2) < 1e-6:
                break
            det = h11 * h22 - h21 * h21
            dA = -(h22 * g1 - h21 * g2) / det
            dB = -(-h21 * g1 + h11 * g2) / det
            gd = g1 * dA + g2 * dB
            step = 1.0
            while step >= 1e-10:
                na, nb = A + step * dA, B + step * dB
                new = nll(na, nb)
                if new < cur + 1e-4 * step * gd:
                    A, B, cur = na, nb, new
                    break
                step /= 2
            else:
                break
        self.A_, self.B_ = float(A), float(B)
        return self

    def predict_proba(self, f: np.ndarray) -> np.ndarray:
        """P(y=1) for decision values f, shape (n,)."""
        z = self.A_ * np.asarray(f, np.float64) + self.B_
        return np.exp(-np.logaddexp(0, z))
