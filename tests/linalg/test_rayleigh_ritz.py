"""One whole Rayleigh–Ritz step (products, pencil, update, test) against a dense
Rayleigh–Ritz."""

import numpy as np

from peelcont.linalg.rayleigh_ritz import _passes, _products, _update
from peelcont.linalg.small_eigen import _reduce
from tests.linalg.matrices import banded, beam_like, factor5


def test_one_step_against_dense_rayleigh_ritz():
    """_products (inverse iteration of every row with the nearest of two shifts), then
    _reduce and _update: the Ritz values and vectors of span X against a dense
    Rayleigh–Ritz, K V[:k] and the residuals against dense products."""
    n, k, p = 90, 3, 5
    A = beam_like(n, seed=3)
    ab = banded(A, 5)
    factors = [factor5(A, s)[0] for s in (0.0, 2e-4)]
    lts = np.array(factors)
    sigmas = np.array([0.0, 2e-4, 0.0, 0.0, 0.0])
    exact = np.array([True, False, False, False, False])  # slot 1: explicit products
    V = np.linalg.qr(np.random.default_rng(5).standard_normal((n, p)))[0].T.copy()
    theta = np.array([1e-5, 1e-4, 3e-4, 1.0, 2.0])  # θ_1 halfway: the first slot
    XW = np.empty((2 * p, n))
    M, H = np.empty((p, p)), np.empty((p, p))
    op = np.zeros(p, dtype=np.int64)
    KV = np.zeros((k, n))
    _products(ab, factors[0], lts, sigmas, 2, exact, V, theta, KV, XW, M, H, op, 0, False,
              np.zeros(n))
    assert list(op) == [0, 0, 1, 1, 1]  # nearest shift, the first of equals
    X = np.array([np.linalg.solve(A - sigmas[o] * np.eye(n), v) for o, v in zip(op, V)])
    np.testing.assert_allclose(XW[:p], X, rtol=1e-9, atol=0)
    np.testing.assert_allclose(XW[p:], X @ A, rtol=0, atol=1e-9 * np.abs(X @ A).max())
    iu = np.triu_indices(p)
    Xc, Wc = XW[:p], XW[p:]
    np.testing.assert_allclose(M[iu], (Xc @ Xc.T)[iu], rtol=1e-13)
    np.testing.assert_allclose(H[iu], (Xc @ Wc.T)[iu], rtol=1e-13,
                               atol=1e-14 * np.abs(Xc @ Wc.T).max())
    C = np.zeros((p, p + 1))
    assert _reduce(M, H, theta, C)
    residual = np.full(p, np.inf)
    KY = np.full((k, n), np.nan)
    XW0, C0, theta0 = XW.copy(), C.copy(), theta.copy()
    lead, passed, confirmed = _update(XW, C, k, V, KV, theta, residual, np.zeros(n),
                                      sigmas, -1, 1e-7, 0.0, ab, KY)
    assert not passed and not confirmed and np.isnan(KY).all()  # (not yet converged)
    Q = np.linalg.qr(X.T)[0]
    w, Z = np.linalg.eigh(Q.T @ A @ Q)
    np.testing.assert_allclose(theta, w, rtol=1e-8)
    np.testing.assert_allclose(V @ V.T, np.eye(p), rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.abs(np.sum(V * (Q @ Z).T, axis=1)), 1.0, rtol=0,
                               atol=1e-8)
    np.testing.assert_allclose(KV, V[:k] @ A, rtol=0, atol=1e-9 * np.abs(A).max())
    ref = np.linalg.norm(V[:k] @ A - theta[:k, None] * V[:k], axis=1)
    np.testing.assert_allclose(residual[:k], ref, rtol=1e-6, atol=1e-14)
    ok = ref <= 1e-7 * np.abs(theta[:k])  # the test against the origin's shift, σ = 0
    assert passed == ok.all() and lead == (k if ok.all() else np.argmin(ok))
    # all passing (a loose tolerance): the test again, Rayleigh quotients and residuals
    # from explicit products with K
    th, V2 = theta0.copy(), V.copy()
    lead, passed, confirmed = _update(XW0, C0, k, V2, KV, th, residual, np.zeros(n),
                                      sigmas, -1, 1e12, 0.0, ab, KY)
    assert (lead, passed, confirmed) == (k, True, True)
    np.testing.assert_array_equal(V2, V)
    np.testing.assert_allclose(KY, V[:k] @ A, rtol=0, atol=1e-14 * np.abs(A).sum(1).max())
    rq = np.einsum("ij,ij->i", V[:k] @ A, V[:k]) / np.einsum("ij,ij->i", V[:k], V[:k])
    np.testing.assert_allclose(th[:k], rq, rtol=0, atol=1e-14 * np.abs(A).sum(1).max())
    ref = np.linalg.norm(V[:k] @ A - rq[:, None] * V[:k], axis=1)
    np.testing.assert_allclose(residual[:k], ref, rtol=1e-6, atol=1e-14)


def test_step0_is_the_rayleigh_ritz_of_the_block_itself():
    n, k, p = 70, 2, 4
    A = beam_like(n, seed=6)
    ab = banded(A, 5)
    lt = factor5(A)[0]
    V = np.random.default_rng(2).standard_normal((p, n))
    V0 = V.copy()
    theta, XW = np.zeros(p), np.empty((2 * p, n))
    M, H, C = np.empty((p, p)), np.empty((p, p)), np.zeros((p, p + 1))
    _products(ab, lt, lt[None], np.zeros(1), 1, np.ones(1, bool), V, theta,
              np.zeros((k, n)), XW, M, H, np.zeros(p, dtype=np.int64), 0, True, np.zeros(n))
    np.testing.assert_array_equal(XW[:p], V0)
    assert _reduce(M, H, theta, C)
    _update(XW, C, k, V, np.zeros((k, n)), theta, np.zeros(p), np.zeros(n), np.zeros(1),
            -1, -1.0, 0.0, ab, np.zeros((k, n)))
    Q = np.linalg.qr(V0.T)[0]
    np.testing.assert_allclose(theta, np.linalg.eigvalsh(Q.T @ A @ Q), rtol=1e-10)


def test_passes_counts_the_leading_pairs_and_takes_the_nearer_scale():
    """r_i ≤ tol · max(|θ_i − s|, floor) with s the origin's shift (slot 0) or the low
    shift's (slot ``low``) if nearer; m counts the leading passes."""
    sigmas = np.array([0.0, -0.5])
    theta = np.array([-0.4, 0.3, 0.5, 0.6])
    tol, floor = 0.1, 1e-3
    # scales: |−0.4 − (−0.5)| = 0.1 (the low shift is nearer), 0.3, 0.5 (origin)
    assert _passes(theta, np.array([0.011, 0.01, 0.01, 9.0]), 3, sigmas, 1, tol,
                   floor) == (0, False)
    assert _passes(theta, np.array([0.009, 0.01, 0.06, 9.0]), 3, sigmas, 1, tol,
                   floor) == (2, False)
    assert _passes(theta, np.array([0.009, 0.04, 0.01, 9.0]), 3, sigmas, 1, tol,
                   floor) == (1, False)
    assert _passes(theta, np.array([0.009, 0.01, 0.01, 9.0]), 3, sigmas, 1, tol,
                   floor) == (3, True)
    # without the low slot the scale of θ_0 is 0.4; the floor rules near the shift
    assert _passes(theta, np.array([0.03, 0.0, 0.0, 0.0]), 1, sigmas, -1, tol,
                   floor) == (1, True)
    assert _passes(np.array([1e-9]), np.array([2e-4]), 1, sigmas, -1, tol,
                   floor) == (0, False)
    assert _passes(np.array([1e-9]), np.array([1e-4]), 1, sigmas, -1, tol,
                   floor) == (1, True)

