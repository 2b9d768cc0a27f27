"""Block solves with LDLᵀ factors of K − σI against numpy's dense solves."""

import numpy as np
import pytest

from peelcont.linalg.block_solve import _sweeps, invert_rows, solve_rows
from peelcont.linalg.ldlt import ldlt_factor_banded
from tests.linalg.matrices import banded, factor5, random_banded


@pytest.mark.parametrize("n,kd", [(40, 5), (300, 5), (7, 5), (50, 2), (30, 1)])
def test_solves_match_dense(n, kd):
    A = random_banded(n, kd, seed=n, shift=3.0 * kd + 3.0)  # diagonally dominant: SPD
    ab = banded(A, kd)
    lt = ldlt_factor_banded(ab, 1e8)[0]
    rng = np.random.default_rng(n)
    B = rng.standard_normal((4, n))
    X = B.copy()
    solve_rows(lt, X)  # four rows: two pairs
    np.testing.assert_allclose(X, np.linalg.solve(A, B.T).T, rtol=1e-12, atol=1e-14)
    for i in range(4):  # each row gets the same bits as when solved alone
        y = B[i:i + 1].copy()
        solve_rows(lt, y)
        assert np.array_equal(y[0], X[i])
    # the shift nearest each row's Ritz value picks its factor; locked rows are copied
    shifted = ab.copy()
    shifted[0] -= 0.5
    lt2 = ldlt_factor_banded(shifted, 1e8)[0]
    XW = np.empty((8, n))
    op = invert_rows(lt, np.array([lt, lt2]), np.array([0.0, 0.5]),
                     np.array([9.0, 0.1, 0.4, 0.2]), B, XW, 1)
    assert list(op) == [1, 0, 1, 0]
    assert np.array_equal(XW[0], B[0])
    for r in (1, 2, 3):
        sigma = 0.5 if op[r] else 0.0
        Ar = A - sigma * np.eye(n)
        np.testing.assert_allclose(XW[r], np.linalg.solve(Ar, B[r]), rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(XW[4 + r], A @ XW[r], rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("n", [11, 12, 57, 300])
def test_sweeps_match_dense_solves(n):
    """Rows from ``lo`` on, two at a time with different factors (and an odd one with
    the scratch row), against numpy's solves of K − σI; earlier rows are untouched."""
    A = random_banded(n, 5, seed=n, shift=0.5)
    sigmas = (0.0, 0.37, -1.1)
    factors = [factor5(A, s)[0] for s in sigmas]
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

