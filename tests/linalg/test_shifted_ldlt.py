"""Factorizations of K − σI: inertia counts against numpy's eigenvalues, factors against
the engine's LDLᵀ."""

import numpy as np
import pytest

from peelcont.linalg.ldlt import band_norm_inf, ldlt_factor_banded
from peelcont.linalg.shifted_ldlt import _eliminate5, factor_growth, shifted_ldlt
from tests.linalg.matrices import banded, factor5, free_free_laplacian, random_banded


@pytest.mark.parametrize("n,kd", [(60, 5), (11, 5), (8, 5), (40, 3), (25, 1)])
@pytest.mark.parametrize("shift", [-2.0, 0.3, 4.0])
def test_shifted_ldlt_counts_and_factors(n, kd, shift):
    A = random_banded(n, kd, seed=n + kd)
    ab = banded(A, kd)
    w = np.linalg.eigvalsh(A)
    norm = band_norm_inf(ab)
    neg, growth = shifted_ldlt(ab, shift, norm, np.zeros((0, kd + 1)))
    assert neg == -1 or neg == np.count_nonzero(w < shift)
    assert growth >= 1.0
    lt = np.empty((n, kd + 1))
    neg2, growth2 = shifted_ldlt(ab, shift, norm, lt)
    assert (neg2, growth2) == (neg, growth)
    if neg >= 0:
        shifted = ab.copy()
        shifted[0] -= shift
        ref = ldlt_factor_banded(shifted, 1e8)[0]
        np.testing.assert_allclose(lt, ref, rtol=1e-10, atol=1e-12)
        assert factor_growth(lt, norm + abs(shift)) == pytest.approx(growth, rel=1e-12)


def test_shifted_ldlt_fails_on_a_zero_pivot():
    ab = banded(free_free_laplacian(20), 1)  # last pivot exactly zero
    assert shifted_ldlt(ab, 0.0, 4.0, np.zeros((0, 2)))[0] == -1


@pytest.mark.parametrize("sigma", [0.0, 0.8, -3.0])
def test_eliminate5_factors_and_counts(sigma):
    n = 80
    A = random_banded(n, 5, seed=4, shift=1.0)
    ab = banded(A, 5)
    lt = np.empty((n, 6))
    neg, _ = _eliminate5(ab, sigma, 1e8 * (band_norm_inf(ab) + abs(sigma)), lt)
    assert neg == np.count_nonzero(np.linalg.eigvalsh(A) < sigma)
    ref, _ = factor5(A, sigma)
    np.testing.assert_allclose(lt, ref, rtol=1e-10, atol=1e-12)

