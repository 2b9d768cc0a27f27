"""Orthonormalization of a block of rows: span kept, dependent rows replaced."""

import numpy as np
import pytest

from peelcont.linalg.orthonormal import orthonormalize_rows
from peelcont.linalg.start_vectors import fixed_vectors


def test_orthonormalize_replaces_dependent_rows():
    n = 50
    V = np.zeros((4, n))
    V[0] = np.cos(np.arange(n))
    V[1] = 2.0 * V[0]          # dependent
    V[2] = np.nan              # not finite
    V[3] = np.sin(np.arange(n))
    replaced = orthonormalize_rows(V, 0)
    assert replaced == 2
    np.testing.assert_allclose(V @ V.T, np.eye(4), atol=1e-14)


@pytest.mark.parametrize("tilt", [1e-2, 1e-6])
def test_orthonormalize_keeps_the_span(tilt):
    """A well-conditioned block (Cholesky QR) and an ill-conditioned one (Gram–Schmidt):
    orthonormal rows spanning the same space, the first row's direction kept."""
    n = 60
    V = fixed_vectors(n, 3, 4)
    V[2] = V[1] + tilt * V[2]
    V0 = V.copy()
    assert orthonormalize_rows(V, 0) == 0
    np.testing.assert_allclose(V @ V.T, np.eye(4), atol=1e-14)
    np.testing.assert_allclose(V[0], V0[0] / np.linalg.norm(V0[0]), rtol=0, atol=1e-14)
    P = V.T @ V  # projector on the new span: it reproduces the old rows
    np.testing.assert_allclose(V0 @ P, V0, rtol=0, atol=1e-12)

