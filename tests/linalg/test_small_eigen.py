"""The p × p Rayleigh–Ritz pencil against scipy's generalized symmetric eigensolver."""

import numpy as np
import pytest
import scipy.linalg

from peelcont.linalg.small_eigen import _reduce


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

