"""Random symmetric banded test matrices with controlled inertia and singularity."""

from __future__ import annotations

import numpy as np

from peelcont.linalg import dense_to_banded
from peelcont.linalg.ldlt import ldlt_factor_banded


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


def beam_like(n, seed, lowest=1e-5, noise=1e-7):
    """A stiff, beam-like SPD matrix of half-bandwidth 5 (a squared chain of springs plus
    a little band noise) with lowest eigenvalue ``lowest``: well separated lowest
    eigenvalues, like the tangent of a bent strip."""
    L = free_free_laplacian(n)
    B = L @ L + 0.05 * L + noise * random_banded(n, 5, seed)
    return B + (lowest - np.linalg.eigvalsh(B)[0]) * np.eye(n)


def factor5(A, sigma=0.0):
    """(LDLᵀ factor, negative pivots) of A − σI in half-bandwidth-5 storage."""
    ab = banded(A - sigma * np.eye(A.shape[0]), 5)
    lt, status, _, neg, _, _, _ = ldlt_factor_banded(ab, 1e8)
    assert status == -1
    return lt, neg
