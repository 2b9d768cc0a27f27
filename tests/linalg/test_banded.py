"""Storage helpers: round trips and O(n kd) products against dense arithmetic."""

import numpy as np
import pytest

from peelcont.linalg import banded_matvec, banded_norm_inf, banded_to_dense, dense_to_banded
from peelcont.linalg.banded import symmetric_to_general_banded
from tests.linalg.matrices import random_banded


@pytest.mark.parametrize("n,kd", [(1, 0), (5, 0), (7, 2), (30, 5), (4, 6)])
def test_round_trip_and_products(n, kd):
    A = random_banded(n, kd, seed=n + kd)
    ab = dense_to_banded(A, kd)
    assert ab.shape == (kd + 1, n)
    np.testing.assert_array_equal(banded_to_dense(ab), A)
    x = np.linspace(-1, 2, n)
    np.testing.assert_allclose(banded_matvec(ab, x), A @ x, rtol=0, atol=1e-13)
    X = np.column_stack([x, x ** 2])
    np.testing.assert_allclose(banded_matvec(ab, X), A @ X, rtol=0, atol=1e-13)
    assert banded_norm_inf(ab) == pytest.approx(np.abs(A).sum(axis=1).max(), rel=1e-15)


def test_general_storage_matches_lapack_layout():
    kd, n = 2, 6
    A = random_banded(n, kd, seed=3)
    gen = symmetric_to_general_banded(dense_to_banded(A, kd))
    for i in range(n):
        for j in range(max(0, i - kd), min(n, i + kd + 1)):
            assert gen[2 * kd + i - j, j] == A[i, j]
