"""The kernels of :mod:`peelcont.linalg.eigen` against dense numpy: the input inspection,
the residual norms and the padding of narrow bands for the warm path."""

import numpy as np
import pytest

from peelcont.linalg.eigen import _EMPTY_ROWS, _inspect, lowest_eigenpairs, residual_norms
from peelcont.linalg.lanczos import TOLERANCE
from peelcont.linalg.ldlt import band_norm_inf, ldlt_factor_banded
from peelcont.linalg.subspace import warm_eigenpairs
from tests.linalg.matrices import banded, random_banded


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

