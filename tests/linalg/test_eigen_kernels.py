"""The numba kernels of the warm eigenpath (half-bandwidth 5) against dense numpy and
LAPACK: the two-row sweeps, the banded product, the shifted factorization, the p × p
Rayleigh–Ritz reduction, one whole step (products, reduction, update, test), the input
inspection and the padding of narrow bands."""

import numpy as np
import pytest
import scipy.linalg

from peelcont.linalg.eigen import _EMPTY_ROWS, _inspect, lowest_eigenpairs, residual_norms
from peelcont.linalg.lanczos import TOLERANCE
from peelcont.linalg.ldlt import band_norm_inf, ldlt_factor_banded
from peelcont.linalg.subspace import (_dot, _dots, _eliminate5, _matvec5, _passes,
                                      _products, _reduce, _residual_sq, _sweeps, _update,
                                      warm_eigenpairs)
from tests.linalg.matrices import banded, random_banded
from tests.linalg.test_subspace import beam_like


def _factor(A, sigma=0.0):
    ab = banded(A - sigma * np.eye(A.shape[0]), 5)
    lt, status, _, neg, _, _, _ = ldlt_factor_banded(ab, 1e8)
    assert status == -1
    return lt, neg


@pytest.mark.parametrize("n", [11, 12, 57, 300])
def test_sweeps_match_dense_solves(n):
    """Rows from ``lo`` on, two at a time with different factors (and an odd one with
    the scratch row), against numpy's solves of K − σI; earlier rows are untouched."""
    A = random_banded(n, 5, seed=n, shift=0.5)
    sigmas = (0.0, 0.37, -1.1)
    factors = [_factor(A, s)[0] for s in sigmas]
    lts = np.array(factors)
    rng = np.random.default_rng(n)
    B = rng.standard_normal((6, n))
    op = np.array([2, 0, 1, 1, 2, 0])
    for lo, p in ((0, 6), (1, 6), (2, 5)):
        X = B.copy()
        scratch = np.zeros(n)
        _sweeps(factors[0], lts, op, X, lo, p, scratch)
        np.testing.assert_array_equal(X[:lo], B[:lo])
        np.testing.assert_array_equal(X[p:], B[p:])
        for r in range(lo, p):
            ref = np.linalg.solve(A - sigmas[op[r]] * np.eye(n), B[r])
            np.testing.assert_allclose(X[r], ref, rtol=0, atol=1e-11 * np.abs(ref).max())


@pytest.mark.parametrize("n", [11, 12, 40, 301])
def test_matvec5_matches_dense(n):
    A = random_banded(n, 5, seed=n + 3)
    x = np.sin(np.arange(n) * 0.7) + 0.1
    out = np.empty(n)
    _matvec5(banded(A, 5), x, out)
    np.testing.assert_allclose(out, A @ x, rtol=1e-14, atol=1e-13)


@pytest.mark.parametrize("sigma", [0.0, 0.8, -3.0])
def test_eliminate5_factors_and_counts(sigma):
    n = 80
    A = random_banded(n, 5, seed=4, shift=1.0)
    ab = banded(A, 5)
    lt = np.empty((n, 6))
    neg, _ = _eliminate5(ab, sigma, 1e8 * (band_norm_inf(ab) + abs(sigma)), lt)
    assert neg == np.count_nonzero(np.linalg.eigvalsh(A) < sigma)
    ref, _ = _factor(A, sigma)
    np.testing.assert_allclose(lt, ref, rtol=1e-10, atol=1e-12)


def _spd(p, seed, scales):
    rng = np.random.default_rng(seed)
    X = rng.standard_normal((p, p + 3)) * np.asarray(scales)[:, None]
    return X @ X.T


@pytest.mark.parametrize("p", [1, 2, 5, 8])
def test_reduce_matches_lapack(p):
    """θ and C of H c = θ M c against scipy's generalized symmetric eigensolver, with
    rows of very different scales (inverse iteration's X): C is M-orthonormal and
    diagonalizes H; the last column of C is left alone."""
    scales = np.logspace(0, 6, p)
    M = _spd(p, p, scales)
    G = np.random.default_rng(p + 1).standard_normal((p, p))
    H = (G + G.T) * np.outer(scales, scales)
    theta = np.zeros(p)
    C = np.full((p, p + 1), 7.0)
    assert _reduce(np.triu(M), np.triu(H), theta, C)
    w = scipy.linalg.eigh(H, M, eigvals_only=True)
    np.testing.assert_allclose(theta, w, rtol=1e-12, atol=1e-12 * np.abs(w).max())
    Cp = C[:, :p]
    np.testing.assert_allclose(Cp.T @ M @ Cp, np.eye(p), rtol=0, atol=1e-10)
    np.testing.assert_allclose(Cp.T @ H @ Cp, np.diag(theta), rtol=0,
                               atol=1e-10 * np.abs(w).max())
    assert np.all(C[:, p] == 7.0)


def test_reduce_detects_rank_deficiency_and_non_finite_entries():
    p = 4
    X = np.random.default_rng(0).standard_normal((p, 9))
    X[3] = X[1] + 1e-9 * X[2]  # squared relative pivot ~1e-18
    M = X @ X.T
    H = M.copy()
    theta = np.full(p, 5.0)
    C = np.zeros((p, p + 1))
    assert not _reduce(np.triu(M), np.triu(H), theta, C)
    assert np.all(theta == 5.0)  # untouched
    M2 = _spd(p, 1, np.ones(p))
    H2 = M2.copy()
    H2[0, 2] = np.nan
    assert not _reduce(np.triu(M2), np.triu(H2), theta, C)


def test_one_step_against_dense_rayleigh_ritz():
    """_products (inverse iteration of every row with the nearest of two shifts), then
    _reduce and _update: the Ritz values and vectors of span X against a dense
    Rayleigh–Ritz, K V[:k] and the residuals against dense products."""
    n, k, p = 90, 3, 5
    A = beam_like(n, seed=3)
    ab = banded(A, 5)
    factors = [_factor(A, s)[0] for s in (0.0, 2e-4)]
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
    lt = _factor(A)[0]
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


def test_reductions():
    rng = np.random.default_rng(8)
    a, b, c, d = rng.standard_normal((4, 1001))
    np.testing.assert_allclose(_dot(a, b), a @ b, rtol=1e-13)
    np.testing.assert_allclose(_dots(a, b, c, d), (a @ c, a @ d, b @ c, b @ d),
                               rtol=1e-13)
    np.testing.assert_allclose(_residual_sq(a, b, 0.3), np.sum((b - 0.3 * a) ** 2),
                               rtol=1e-13)


@pytest.mark.parametrize("kd", [0, 1, 3, 5, 7])
@pytest.mark.parametrize("n", [1, 2, 6, 61])
def test_inspect(kd, n):
    ab = np.random.default_rng(kd + n).standard_normal((kd + 1, n))
    lt = np.random.default_rng(n).standard_normal((n, kd + 1))
    guess = np.ones((2, n))
    norm, negative, finite = _inspect(ab, lt, guess)
    assert norm == band_norm_inf(ab)  # the same additions in the same order
    assert negative == np.count_nonzero(lt[:, 0] < 0) and finite
    assert _inspect(ab, _EMPTY_ROWS, _EMPTY_ROWS)[:2] == (norm, 0)
    guess[1, -1] = np.inf
    assert not _inspect(ab, lt, guess)[2]


def test_residual_norms_match_dense():
    for kd in (2, 5):
        A = random_banded(64, kd, seed=kd)
        Y = np.random.default_rng(kd).standard_normal((3, 64))
        values = np.array([0.1, -2.0, 3.0])
        ref = np.linalg.norm(Y @ A - values[:, None] * Y, axis=1)
        np.testing.assert_allclose(residual_norms(banded(A, kd), values, Y), ref,
                                   rtol=1e-13)


@pytest.mark.parametrize("kd", [1, 2, 4])
def test_narrow_bands_are_padded_for_the_warm_path(kd):
    """kd < 5: the warm path runs on zero-padded storage and matches LAPACK."""
    n = 150
    A = random_banded(n, kd, seed=kd, shift=2.0 * kd + 2.5)  # diagonally dominant
    ab = banded(A, kd)
    lt, status, norm, neg, _, _, _ = ldlt_factor_banded(ab, 1e8)
    assert status == -1
    w, V = np.linalg.eigh(A)
    guess = (V[:, :3] + 1e-4 * np.cos(np.arange(n))[:, None]).T.copy()
    res = warm_eigenpairs(ab, 3, guess, (lt, 0.0, neg), norm, TOLERANCE)
    assert res is not None
    np.testing.assert_allclose(res.values, w[:3], rtol=0, atol=1e-13 * norm)
    values, _ = lowest_eigenpairs(ab, 3, lt=lt, negative=neg, guess=guess)
    np.testing.assert_allclose(values, w[:3], rtol=0, atol=1e-13 * norm)


def test_wider_bands_leave_the_warm_path_to_the_other_methods():
    n = 100
    A = random_banded(n, 7, seed=3, shift=20.0)
    ab = banded(A, 7)
    lt, status, norm, neg, _, _, _ = ldlt_factor_banded(ab, 1e8)
    w, V = np.linalg.eigh(A)
    guess = V[:, :3].T.copy()
    assert warm_eigenpairs(ab, 3, guess, (lt, 0.0, neg), norm, TOLERANCE) is None
    values, vectors = lowest_eigenpairs(ab, 3, lt=lt, negative=neg, guess=guess)
    np.testing.assert_allclose(values, w[:3], rtol=0, atol=1e-12 * norm)
