"""Lowest eigenvalues and negative counts against numpy's dense eigvalsh."""

import numpy as np
import pytest

from peelcont.linalg import count_negative_eigenvalues, eigenvalue, lowest_eigenvalues
from tests.linalg.matrices import banded, random_banded


@pytest.mark.parametrize("n,kd", [(1, 0), (9, 0), (30, 1), (50, 5)])
def test_lowest_eigenvalues(n, kd):
    A = random_banded(n, kd, seed=2, shift=0.5)
    ab = banded(A, kd)
    w = np.linalg.eigvalsh(A)
    k = min(3, n)
    np.testing.assert_allclose(lowest_eigenvalues(ab, k), w[:k], rtol=0, atol=1e-12)
    assert eigenvalue(ab, n - 1) == pytest.approx(w[-1], abs=1e-12)
    assert lowest_eigenvalues(ab, 0).size == 0
    assert lowest_eigenvalues(ab, n + 5).size == n
    assert count_negative_eigenvalues(ab) == np.count_nonzero(w < 0)
