"""Banded LDLᵀ: inertia against numpy's eigvalsh, solves against dense, LU fallback."""

import numpy as np
import pytest

from peelcont.linalg import (banded_matvec, count_negative_eigenvalues,
                             factor_symmetric_banded)
from tests.linalg.matrices import banded, free_free_laplacian, random_banded

CASES = [(n, kd, seed, shift) for seed, (n, kd) in enumerate([(1, 0), (8, 0), (12, 1), (40, 2),
                                                               (60, 5), (25, 7), (200, 5)])
         for shift in (-2.0, 0.0, 3.0, 12.0)]


@pytest.mark.parametrize("n,kd,seed,shift", CASES)
def test_inertia_and_solve_match_dense(n, kd, seed, shift):
    A = random_banded(n, kd, seed, shift)
    ab = banded(A, kd)
    fact = factor_symmetric_banded(ab)
    w = np.linalg.eigvalsh(A)
    assert fact.negative_count == np.count_nonzero(w < 0)
    assert fact.det_sign == (-1) ** np.count_nonzero(w < 0)
    b = np.cos(np.arange(n) + 1.0)
    x = fact.solve(b)
    cond = np.abs(w).max() / np.abs(w).min()
    # backward-stable solve: residual at rounding level relative to |A||x|
    res = np.abs(banded_matvec(ab, x) - b).max() / (np.abs(A).sum(1).max() * np.abs(x).max())
    assert res < 1e-13
    np.testing.assert_allclose(x, np.linalg.solve(A, b), rtol=0,
                               atol=1e-13 * cond * np.abs(x).max())
    B = np.column_stack([b, b[::-1]])
    np.testing.assert_allclose(fact.solve(B)[:, 1], fact.solve(b[::-1]), rtol=1e-14, atol=0)


def test_factorization_does_not_modify_input():
    A = random_banded(20, 3, 1)
    ab = banded(A, 3)
    before = ab.copy()
    factor_symmetric_banded(ab)
    np.testing.assert_array_equal(ab, before)


def test_zero_leading_pivot_falls_back_to_lu():
    # [[0, 1], [1, 0]]-type leading block: LDLᵀ without pivoting must not divide by zero
    A = free_free_laplacian(30)
    A[0, 0] = 0.0
    ab = banded(A, 1)
    fact = factor_symmetric_banded(ab)
    assert fact.method == "lu"
    assert fact.negative_count == np.count_nonzero(np.linalg.eigvalsh(A) < 0)
    b = np.linspace(0.0, 1.0, 30)
    np.testing.assert_allclose(fact.solve(b), np.linalg.solve(A, b), rtol=1e-12, atol=1e-12)
    assert fact.det_sign == np.sign(np.linalg.det(A))


def test_tiny_pivot_growth_is_caught():
    A = random_banded(15, 2, 7, 4.0)
    A[0, 0] = 1e-14 * np.abs(A).max()  # eliminating column 0 would blow up the band
    fact = factor_symmetric_banded(banded(A, 2))
    assert fact.method == "lu"
    with pytest.raises(np.linalg.LinAlgError):
        factor_symmetric_banded(banded(A, 2), method="ldlt")


def test_exactly_singular_last_pivot_is_kept():
    A = free_free_laplacian(20)
    fact = factor_symmetric_banded(banded(A, 1))
    assert fact.method == "ldlt"
    assert fact.regularized == 1 and fact.negative_count == 0
    assert np.all(np.isfinite(fact.solve(np.ones(20))))
    phi = fact.null_vector()
    np.testing.assert_allclose(np.abs(phi), 1 / np.sqrt(20), rtol=1e-14)


def test_lu_inertia_by_eigenvalue_count_matches_ldlt():
    A = random_banded(50, 4, 11, 1.0)
    ab = banded(A, 4)
    assert factor_symmetric_banded(ab, method="lu").negative_count == \
        factor_symmetric_banded(ab).negative_count == count_negative_eigenvalues(ab)


def test_unknown_method_is_rejected():
    with pytest.raises(ValueError):
        factor_symmetric_banded(np.ones((1, 3)), method="cholesky")
