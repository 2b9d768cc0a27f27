"""Random symmetric banded test matrices with controlled inertia and singularity."""

from __future__ import annotations

import numpy as np

from peelcont.linalg import dense_to_banded


def random_banded(n: int, kd: int, seed: int, shift: float = 0.0) -> np.ndarray:
    """Dense symmetric matrix of half-bandwidth kd, indefinite for shift ~ 0."""
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n))
    A = A + A.T
    i, j = np.indices((n, n))
    A[np.abs(i - j) > kd] = 0.0
    return A + shift * np.eye(n)


def free_free_laplacian(n: int) -> np.ndarray:
    """Tridiagonal 'chain of springs' with both ends free: exactly singular in floating
    point (integer entries, null vector of ones), LDLᵀ pivots 1, ..., 1, 0."""
    A = 2.0 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1)
    A[0, 0] = A[-1, -1] = 1.0
    return A


def banded(A: np.ndarray, kd: int) -> np.ndarray:
    return dense_to_banded(A, kd)
