"""Symmetric banded storage: the one matrix format the engine and the model exchange.

A symmetric matrix K of half-bandwidth ``kd`` is held in LAPACK *lower* banded storage,
an array ``ab`` of shape ``(kd + 1, n)`` with ``ab[i - j, j] = K[i, j]`` for
``0 <= i - j <= kd`` (the layout of :func:`scipy.linalg.eig_banded` with ``lower=True``
and of LAPACK's ``dsbtrd``/``dpbtrf`` with ``uplo='L'``). Entries of ``ab`` that fall
outside the matrix (the bottom-right triangle of rows ``1..kd``) are ignored.

These helpers are for tests, fallbacks and diagnostics; the hot path never forms a dense
matrix.
"""

from __future__ import annotations

import numpy as np


def bandwidth_of(ab: np.ndarray) -> int:
    """Half-bandwidth ``kd`` of lower banded storage ``ab`` (its number of rows minus one)."""
    return int(ab.shape[0]) - 1


def dense_to_banded(K: np.ndarray, kd: int) -> np.ndarray:
    """Lower banded storage of the symmetric matrix ``K`` (only its lower triangle is read).

    Entries of ``K`` farther than ``kd`` below the diagonal are dropped silently; use
    :func:`banded_to_dense` to check a round trip if that matters.
    """
    K = np.asarray(K, dtype=float)
    n = K.shape[0]
    ab = np.zeros((kd + 1, n))
    for i in range(min(kd, n - 1) + 1):
        ab[i, : n - i] = np.diagonal(K, -i)
    return ab


def banded_to_dense(ab: np.ndarray) -> np.ndarray:
    """The full symmetric matrix held in lower banded storage ``ab``."""
    kd = bandwidth_of(ab)
    n = ab.shape[1]
    K = np.zeros((n, n))
    for i in range(min(kd, n - 1) + 1):
        d = ab[i, : n - i]
        K += np.diag(d, -i)
        if i:
            K += np.diag(d, i)
    return K


def banded_matvec(ab: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``K @ x`` for K in lower banded storage, in O(n kd) (x may be (n,) or (n, k))."""
    kd = bandwidth_of(ab)
    x = np.asarray(x, dtype=float)
    n = ab.shape[1]
    d = ab[0] if x.ndim == 1 else ab[0][:, None]
    y = d * x
    for i in range(1, min(kd, n - 1) + 1):
        a = ab[i, : n - i] if x.ndim == 1 else ab[i, : n - i][:, None]
        y[i:] += a * x[: n - i]
        y[: n - i] += a * x[i:]
    return y


def banded_norm_inf(ab: np.ndarray) -> float:
    """Infinity norm (largest absolute row sum) of the symmetric banded matrix, O(n kd).

    It is the scale against which pivots are judged tiny and pivot growth large.
    """
    kd = bandwidth_of(ab)
    n = ab.shape[1]
    s = np.abs(ab[0]).astype(float)
    for i in range(1, min(kd, n - 1) + 1):
        a = np.abs(ab[i, : n - i])
        s[i:] += a
        s[: n - i] += a
    return float(s.max()) if n else 0.0


def symmetric_to_general_banded(ab: np.ndarray) -> np.ndarray:
    """LAPACK general banded storage with ``kl = ku = kd`` and room for LU fill-in.

    The result has shape ``(3 kd + 1, n)`` with ``out[2 kd + i - j, j] = K[i, j]``, the
    layout that ``dgbtrf`` expects (its first ``kd`` rows are workspace for the pivoting
    fill-in).
    """
    kd = bandwidth_of(ab)
    n = ab.shape[1]
    out = np.zeros((3 * kd + 1, n))
    for i in range(min(kd, n - 1) + 1):
        # K[j + i, j] (below the diagonal) sits in row 2kd + i, column j
        out[2 * kd + i, : n - i] = ab[i, : n - i]
        # K[j, j + i] (above the diagonal) sits in row 2kd - i, column j + i
        out[2 * kd - i, i:] = ab[i, : n - i]
    return out
