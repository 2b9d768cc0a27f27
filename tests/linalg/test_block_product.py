"""Banded products and the reassociated dot products against numpy."""

import numpy as np
import pytest

from peelcont.linalg import banded_matvec
from peelcont.linalg.block_product import _dot, _dots, _matvec5, _residual_sq, matvec_rows
from tests.linalg.matrices import banded, random_banded


@pytest.mark.parametrize("kd", [0, 1, 5])
def test_matvec_matches_banded_matvec(kd):
    ab = banded(random_banded(33, kd, seed=4), kd)
    X = np.array([np.sin(np.arange(33.0)), np.cos(np.arange(33.0))])
    out = np.empty_like(X)
    matvec_rows(ab, X, out)
    np.testing.assert_allclose(out, banded_matvec(ab, X.T).T, rtol=1e-14, atol=1e-14)


@pytest.mark.parametrize("n", [11, 12, 40, 301])
def test_matvec5_matches_dense(n):
    A = random_banded(n, 5, seed=n + 3)
    x = np.sin(np.arange(n) * 0.7) + 0.1
    out = np.empty(n)
    _matvec5(banded(A, 5), x, out)
    np.testing.assert_allclose(out, A @ x, rtol=1e-14, atol=1e-13)


def test_reductions():
    rng = np.random.default_rng(8)
    a, b, c, d = rng.standard_normal((4, 1001))
    np.testing.assert_allclose(_dot(a, b), a @ b, rtol=1e-13)
    np.testing.assert_allclose(_dots(a, b, c, d), (a @ c, a @ d, b @ c, b @ d),
                               rtol=1e-13)
    np.testing.assert_allclose(_residual_sq(a, b, 0.3), np.sum((b - 0.3 * a) ** 2),
                               rtol=1e-13)

